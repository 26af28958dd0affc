//! `ballscrew map` and `analysis::map`: grid order, shards merging to the unsharded bytes at
//! any thread count, the linear limit (period-1 with the linearised amplitude), error exits.

use ballscrew::analysis::classify::Motion;
use ballscrew::analysis::map::{Axis, ClassifyOptions, MapSpec};
use ballscrew::analysis::poincare::RunSpec;
use ballscrew::analysis::sweep::{linspace, shard_range};
use ballscrew::model::{Model, Params};
use nalgebra::{Complex, Matrix5, Vector5};

mod command;
use command::ballscrew;

fn tmp(name: &str) -> String {
    command::tmp("map", name)
}

/// A 4 × 3 map with short runs; the Lyapunov estimate is kept short but on.
const MAP: [&str; 13] = [
    "map",
    "--x",
    "exc_omega:2000:5000:4",
    "--y",
    "exc_F0:500:3000:3",
    "--transient-periods",
    "20",
    "--periods",
    "8",
    "--lyapunov-periods",
    "20",
    "--out",
    "",
];

fn map_args(out: &str) -> Vec<&str> {
    let mut a = MAP.to_vec();
    *a.last_mut().unwrap() = out;
    a
}

#[test]
fn rows_are_in_grid_order_x_fastest_and_shards_merge_to_the_unsharded_bytes() {
    let full = tmp("full.csv");
    let out = ballscrew(&map_args(&full), Some("2"));
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&full).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("point,ix,iy,exc_omega,exc_F0,motion,period,lyapunov_per_s,amplitude_m,drift")
    );
    let rows: Vec<Vec<String>> = lines
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect();
    assert_eq!(rows.len(), 12);
    let (xs, ys) = (linspace(2000.0, 5000.0, 4), linspace(500.0, 3000.0, 3));
    for (k, r) in rows.iter().enumerate() {
        assert_eq!(r.len(), 10);
        assert_eq!(r[0], k.to_string());
        assert_eq!(r[1], (k % 4).to_string());
        assert_eq!(r[2], (k / 4).to_string());
        assert_eq!(r[3].parse::<f64>().unwrap().to_bits(), xs[k % 4].to_bits());
        assert_eq!(r[4].parse::<f64>().unwrap().to_bits(), ys[k / 4].to_bits());
        let motion = &r[5];
        assert!(
            motion.starts_with("period-")
                || ["quasi-periodic", "chaotic"].contains(&motion.as_str()),
            "{motion}"
        );
        // A period is written exactly for periodic points, a Lyapunov exponent for the others.
        assert_eq!(motion.starts_with("period-"), !r[6].is_empty());
        assert_eq!(motion.starts_with("period-"), r[7].is_empty());
        let amp: f64 = r[8].parse().unwrap();
        assert!(amp > 0.0 && amp < 1e-2, "amplitude {amp}");
    }

    let one = tmp("one.csv");
    assert!(ballscrew(&map_args(&one), Some("1")).status.success());
    assert_eq!(
        std::fs::read(&one).unwrap(),
        text.as_bytes(),
        "RAYON_NUM_THREADS=1 differs from 2"
    );

    // 5 shards of 12 points: blocks of 2 or 3 that split the rows of constant F0.
    let mut shards = Vec::new();
    for k in [4, 2, 5, 1, 3] {
        let s = tmp(&format!("shard{k}.csv"));
        let shard = format!("{k}/5");
        let mut a = map_args(&s);
        a.extend(["--shard", shard.as_str()]);
        let out = ballscrew(&a, Some("1"));
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let n = std::fs::read_to_string(&s).unwrap().lines().count() - 1;
        assert_eq!(n, shard_range(12, k, 5).len());
        shards.push(s);
    }
    let merged = tmp("merged.csv");
    let mut args = vec!["merge", "--out", merged.as_str()];
    args.extend(shards.iter().map(|s| s.as_str()));
    let out = ballscrew(&args, None);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(std::fs::read_to_string(&merged).unwrap(), text);

    // The chart, drawn from the merged CSV.
    let png = tmp("map.png");
    let out = ballscrew(&["map", "--from-csv", &merged, "--plot", &png], None);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
}

/// |(K − ω²M + iωC)⁻¹ f| at the equilibrium, f the excitation pattern (1, 1, 1, l, l)·F0
/// (the same linearisation as tests/analysis.rs).
fn linear_amplitudes(m: &Model, f0: f64, omega: f64) -> [f64; 5] {
    let p = m.params();
    let d = m.derived();
    let k = m.jacobian(&d.q_eq);
    let mass = [p.m, p.m, p.m, p.I_x, p.I_y];
    let damp = [d.c_r, d.c_r, d.c_a, d.c_phi_x, d.c_phi_y];
    let mut a = Matrix5::<Complex<f64>>::zeros();
    for i in 0..5 {
        for j in 0..5 {
            a[(i, j)] = Complex::new(k[(i, j)], 0.0);
        }
        a[(i, i)] += Complex::new(-omega * omega * mass[i], omega * damp[i]);
    }
    let f =
        Vector5::from([f0, f0, f0, p.exc_arm * f0, p.exc_arm * f0].map(|v| Complex::new(v, 0.0)));
    let x = a.lu().solve(&f).unwrap();
    std::array::from_fn(|i| x[i].norm())
}

#[test]
fn weak_forcing_is_period_one_with_the_linearised_amplitude() {
    // Two F0 values in the linear limit, two frequencies away from resonance.
    let spec = MapSpec {
        base: Params::default(),
        x: Axis::linspace("exc_omega", 3000.0, 6000.0, 2),
        y: Axis::linspace("exc_F0", 1.0, 2.0, 2),
        run: RunSpec {
            transient_periods: 0,
            transient_time: 2.5,
            periods: 20,
            samples_per_period: 0,
            tail: 5,
        },
        classify: ClassifyOptions {
            tol: 1e-3,
            ..ClassifyOptions::default()
        },
    };
    let points = spec.run(0..spec.len(), &|| {}).unwrap();
    assert_eq!(points.len(), 4);
    for p in &points {
        assert_eq!(
            p.motion,
            Motion::Periodic(1),
            "at ω = {}, F0 = {}",
            p.x,
            p.y
        );
        assert_eq!(p.lyapunov, None);
        let m = Model::new(Params {
            exc_omega: p.x,
            exc_F0: p.y,
            ..Params::default()
        })
        .unwrap();
        // The map's amplitude is the largest harmonic amplitude over the coordinates,
        // rotations times d_m/2.
        let lin = linear_amplitudes(&m, p.y, p.x);
        let rot = 0.5 * m.params().d_m;
        let expected = (0..5)
            .map(|i| if i < 3 { lin[i] } else { rot * lin[i] })
            .fold(0.0, f64::max);
        assert!(
            (p.amplitude / expected - 1.0).abs() < 0.01,
            "at ω = {}, F0 = {}: amplitude {:e} vs linear {expected:e}",
            p.x,
            p.y,
            p.amplitude
        );
        assert!(p.drift < 1e-3, "drift {}", p.drift);
    }
    // Linear: doubling F0 doubles the amplitude (same ω, rows iy = 0 and 1).
    for ix in 0..2 {
        let ratio = points[2 + ix].amplitude / points[ix].amplitude;
        assert!((ratio - 2.0).abs() < 0.02, "ratio {ratio}");
    }
}

#[test]
fn grid_indices_and_shards_cover_every_point_once() {
    let spec = MapSpec {
        base: Params::default(),
        x: Axis::linspace("exc_omega", 1000.0, 2000.0, 7),
        y: Axis::linspace("N_balls", 20.0, 22.0, 3),
        run: RunSpec::default(),
        classify: ClassifyOptions::default(),
    };
    assert_eq!(spec.len(), 21);
    assert_eq!(spec.coords(0), (0, 0));
    assert_eq!(spec.coords(6), (6, 0));
    assert_eq!(spec.coords(7), (0, 1));
    assert_eq!(spec.coords(20), (6, 2));
    assert_eq!(spec.corners(), vec![0, 6, 14, 20]);
    // Integer parameters take integer values.
    assert_eq!(spec.point_params(20).unwrap().N_balls, 22);
    assert_eq!(spec.point_params(20).unwrap().exc_omega, 2000.0);
    let mut seen = [0; 21];
    for k in 1..=4 {
        for i in shard_range(21, k, 4) {
            seen[i] += 1;
        }
    }
    assert!(seen.iter().all(|&n| n == 1));
}

#[test]
fn errors_exit_2_with_one_line_naming_the_culprit() {
    let out = tmp("err.csv");
    for (args, name) in [
        (
            vec!["map", "--x", "exc_omgea:1:2:3", "--y", "exc_F0:1:2:2"],
            "exc_omgea",
        ),
        (
            vec![
                "map",
                "--x",
                "exc_omega:1000:2000:3",
                "--y",
                "no_such:1:2:2",
            ],
            "no_such",
        ),
        (
            vec!["map", "--x", "exc_omega:1000:2000", "--y", "exc_F0:1:2:2"],
            "--x",
        ),
        (
            vec!["map", "--x", "exc_omega:1000:2000:0", "--y", "exc_F0:1:2:2"],
            "POINTS",
        ),
        (
            vec!["map", "--x", "exc_omega:1000:abc:3", "--y", "exc_F0:1:2:2"],
            "abc",
        ),
        (
            vec!["map", "--x", "exc_F0:1000:2000:3", "--y", "exc_F0:1:2:2"],
            "exc_F0",
        ),
        (
            vec!["map", "--x", "exc_omega:0:2000:3", "--y", "exc_F0:1:2:2"],
            "exc_omega",
        ),
        (
            vec![
                "map",
                "--x",
                "exc_omega:1000:2000:3",
                "--y",
                "N_balls:2:20:2",
            ],
            "N_balls",
        ),
        (
            vec![
                "map",
                "--x",
                "exc_omega:1000:2000:3",
                "--y",
                "exc_F0:1:2:2",
                "--set",
                "F_preload=abc",
            ],
            "F_preload",
        ),
        (
            vec![
                "map",
                "--x",
                "exc_omega:1000:2000:3",
                "--y",
                "exc_F0:1:2:2",
                "--shard",
                "3/2",
            ],
            "--shard",
        ),
        (
            vec![
                "map",
                "--x",
                "exc_omega:1:2:100000",
                "--y",
                "exc_F0:1:2:1000",
            ],
            "in shards (--shard",
        ),
        (
            vec![
                "map",
                "--x",
                "exc_omega:1:2:100000",
                "--y",
                "exc_F0:1:2:100000",
            ],
            "more than 1000000000",
        ),
        (vec!["map", "--y", "exc_F0:1:2:2"], "--x"),
        (vec!["map", "--from-csv", "x.csv"], "--plot"),
    ] {
        let mut a = args.clone();
        a.extend(["--out", out.as_str()]);
        let o = ballscrew(&a, None);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(name), "{args:?}: {err}");
        assert!(
            !std::path::Path::new(&out).exists(),
            "{args:?} wrote a file"
        );
    }
}

#[test]
fn a_one_row_map_classifies_exactly_as_classify() {
    let run = [
        "--transient-periods",
        "20",
        "--periods",
        "8",
        "--lyapunov-periods",
        "20",
    ];
    let c = tmp("classify.csv");
    let mut a = vec![
        "classify",
        "--param",
        "exc_omega",
        "--from",
        "2000",
        "--to",
        "5000",
        "--points",
        "4",
        "--set",
        "exc_F0=2500",
        "--out",
        c.as_str(),
    ];
    a.extend(run);
    assert!(ballscrew(&a, None).status.success());
    let m = tmp("row.csv");
    let mut a = vec![
        "map",
        "--x",
        "exc_omega:2000:5000:4",
        "--y",
        "exc_F0:2500:2500:1",
        "--out",
        m.as_str(),
    ];
    a.extend(run);
    assert!(ballscrew(&a, None).status.success());
    let ct = std::fs::read_to_string(&c).unwrap();
    let mt = std::fs::read_to_string(&m).unwrap();
    let (cl, ml): (Vec<&str>, Vec<&str>) =
        (ct.lines().skip(1).collect(), mt.lines().skip(1).collect());
    assert_eq!(cl.len(), 4);
    assert_eq!(ml.len(), 4);
    for (c, m) in cl.iter().zip(&ml) {
        // classify: param,motion,period,lyapunov_per_s,amplitude_m,drift
        // map:      point,ix,iy,x,y,motion,period,lyapunov_per_s,amplitude_m,drift
        let c: Vec<&str> = c.split(',').collect();
        let m: Vec<&str> = m.split(',').collect();
        assert_eq!(c[0], m[3]);
        assert_eq!(&c[1..], &m[5..], "classify {c:?} vs map {m:?}");
    }
}
