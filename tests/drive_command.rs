//! `ballscrew drive`: the command run as a user runs it, its numbers checked against the
//! library and the physics (the table's axial mode, k_axial, the move's end, the loss of
//! preload).

mod command;

use command::{ballscrew, tmp};

fn stdout(args: &[&str]) -> String {
    let out = ballscrew(args, None);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// The number after `key` in `text`.
fn number_after(text: &str, key: &str) -> f64 {
    let rest = &text[text
        .find(key)
        .unwrap_or_else(|| panic!("`{key}` not in\n{text}"))
        + key.len()..];
    let s: String = rest
        .trim_start()
        .chars()
        .take_while(|c| c.is_ascii_digit() || "+-.e".contains(*c))
        .collect();
    s.parse()
        .unwrap_or_else(|_| panic!("no number after `{key}` in\n{text}"))
}

#[test]
fn modes_name_the_table_mode_and_k_axial_of_the_drive() {
    let text = stdout(&["drive", "modes", "--set", "m_t=150"]);
    let d = ballscrew::model::drive::DriveModel::new(ballscrew::model::drive::DriveParams {
        m_t: 150.0,
        ..Default::default()
    })
    .unwrap();
    let (i, f, _) = ballscrew::analysis::feed_drive::table_mode(&d);
    let f_cmd = number_after(&text, &format!("table axial mode: f_nat_{} =", i + 1));
    assert!((f_cmd / f - 1.0).abs() < 1e-5, "{f_cmd} vs {f}");
    let k = number_after(&text, "k_axial =");
    assert!((k / d.derived().k_axial - 1.0).abs() < 1e-4);
    // A heavier table lowers the mode (243 Hz at 100 kg).
    assert!(f < 230.0 && f > 150.0, "{f}");
}

#[test]
fn frf_peaks_at_the_axial_mode_and_writes_its_files() {
    let dir = tmp("drive_command", "frf");
    let text = stdout(&["drive", "frf", "--preloads", "1000,2500", "--out", &dir]);
    for line in text.lines().filter(|l| l.starts_with("F_preload")) {
        let diff = number_after(line, "difference");
        assert!(diff.abs() < 1.0, "peak off the mode by {diff} %: {line}");
    }
    let csv = std::fs::read_to_string(format!("{dir}/compliance_frf.csv")).unwrap();
    assert_eq!(csv.lines().next().unwrap().split(',').count(), 5);
    assert!(
        std::fs::metadata(format!("{dir}/compliance_frf.png"))
            .unwrap()
            .len()
            > 10_000
    );
}

#[test]
fn a_move_ends_on_its_target_and_the_semi_closed_loop_yields_under_a_force() {
    let text = stdout(&["drive", "move", "--axis", "distance=0.02", "--time", "0.3"]);
    let off = number_after(&text, "s:");
    assert!(off.abs() < 1.0, "{off} um from the target\n{text}");
    let e = number_after(&text, "largest following error");
    assert!(e > 1.0 && e < 500.0, "{e} um");
    // Semi-closed under 300 N: the table stays off its target by about F_t/k_axial (1.25 um).
    let text = stdout(&[
        "drive",
        "move",
        "--axis",
        "distance=0",
        "--axis",
        "feedback=2",
        "--force",
        "300",
        "--time",
        "0.3",
    ]);
    let off = number_after(&text, "s:");
    let expected = 1e6 * 300.0 / 2.3975e8;
    assert!(
        (off - expected).abs() < 0.02 * expected,
        "{off} um vs {expected} um\n{text}"
    );
}

#[test]
fn stiffness_finds_where_the_first_ball_unloads() {
    let dir = tmp("drive_command", "stiffness");
    let text = stdout(&[
        "drive",
        "stiffness",
        "--f-max",
        "6000",
        "--points",
        "121",
        "--out",
        &dir,
    ]);
    // tests/drive.rs finds the first ball unloading at 3764 N (the helix tilts the shaft
    // under axial load), before Hertz's 2^1.5·F_preload = 4780 N of an untilted pair.
    let lo = number_after(&text, "first ball unloads between");
    let hi = number_after(&text, "and");
    assert!(lo <= 3764.0 && 3764.0 <= hi, "{lo} … {hi}\n{text}");
    let csv = std::fs::read_to_string(format!("{dir}/stiffness.csv")).unwrap();
    assert_eq!(csv.lines().count(), 122);
}

#[test]
fn bad_parameters_are_refused_with_status_2() {
    let out = ballscrew(&["drive", "modes", "--set", "m_t=-1"], None);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("m_t"));
    let out = ballscrew(&["drive", "move", "--axis", "nonsense=1"], None);
    assert_eq!(out.status.code(), Some(2));
    // The same words as every other unknown name, pointing at the reference.
    assert!(
        String::from_utf8_lossy(&out.stderr).contains(
            "--axis `nonsense=1`: unknown parameter `nonsense` (see docs/model.md for the names)"
        ),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}
