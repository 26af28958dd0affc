//! The feed axis in closed loop at library level: the drive's physics (`BallScrewDrive`), the
//! servo motor with its current loop and the axis controller, coupled as the SSP system
//! couples their FMUs. A 100 mm move ends on its target; under a constant table force the
//! semi-closed loop leaves the table offset by F_t/k_axial and the full-closed loop does not.

use ballscrew::companions::axis::{AxisParams, Feedback};
use ballscrew::companions::feed_axis::{FeedAxis, FeedAxisOptions};
use ballscrew::companions::servo_motor::ServoMotorParams;
use ballscrew::model::drive::DriveParams;

fn axis(feedback: Feedback, distance: f64) -> FeedAxis {
    FeedAxis::new(
        DriveParams::default(),
        ServoMotorParams::default(),
        AxisParams {
            feedback,
            distance,
            ..AxisParams::default()
        },
        FeedAxisOptions::default(),
    )
    .unwrap()
}

#[test]
fn a_100_mm_move_ends_within_a_micrometre_of_its_target_in_full_closed_loop() {
    let mut a = axis(Feedback::FullClosed, 0.1);
    let rec = a.run(0.5, 16).unwrap();
    let last = rec.last().unwrap();
    assert!((last.z_t - 0.1).abs() < 1e-6, "z_t = {} m", last.z_t);
    // The move really was made at speed: peak table speed near v_max, the following error
    // during the move well above the final one, the current within the limit.
    let v_peak = rec.iter().map(|s| s.v_t).fold(0.0, f64::max);
    assert!((v_peak - 0.5).abs() < 0.02, "peak speed {v_peak}");
    let e_max = rec.iter().map(|s| s.e_pos.abs()).fold(0.0, f64::max);
    assert!(
        e_max > 1e-5 && e_max < 2e-3,
        "largest following error {e_max}"
    );
    assert!(rec.iter().all(|s| s.i.abs() <= 18.0 + 1e-9));
    // The preload holds: every ball stays in contact.
    assert!(rec.iter().all(|s| s.n_contact == 46));
}

#[test]
fn under_a_table_force_the_semi_closed_loop_yields_by_f_over_k_axial_and_the_full_closed_does_not()
{
    let f_t = 300.0;
    let mut semi = axis(Feedback::SemiClosed, 0.0);
    let k_axial = semi.drive().derived().k_axial;
    let p = semi.drive().derived().p;
    let q_eq = semi.drive().derived().q_eq;
    let offset0 = q_eq[7] - p * q_eq[6];
    semi.start_loaded(f_t).unwrap();
    let rec = semi.run(0.3, 64).unwrap();
    let last = rec.last().unwrap();
    // The motor angle is back on the target (p·phi_m = 0), the table yielded.
    assert!(
        (p * last.phi_m).abs() < 1e-9,
        "p phi_m = {}",
        p * last.phi_m
    );
    let yielded = last.z_t - p * last.phi_m - offset0;
    let expected = f_t / k_axial;
    assert!(
        (yielded - expected).abs() < 0.01 * expected,
        "yielded {yielded} m, F_t/k_axial = {expected} m"
    );
    let mut full = axis(Feedback::FullClosed, 0.0);
    full.start_loaded(f_t).unwrap();
    let rec = full.run(0.3, 64).unwrap();
    let last = rec.last().unwrap();
    assert!(
        (last.z_t - 0.0).abs() < 0.01 * expected,
        "full-closed z_t = {} m against the semi-closed offset {expected} m",
        last.z_t
    );
    // The motor holds the force: T_m = −p·F_t.
    assert!(
        (last.t_m + p * f_t).abs() < 1e-3 * p * f_t,
        "T_m {}",
        last.t_m
    );
}

#[test]
fn the_held_compliance_frf_peaks_at_the_table_axial_mode() {
    use ballscrew::analysis::feed_drive::{held_compliance, peak, table_mode};
    use ballscrew::model::drive::DriveModel;
    for preload in [800.0, 1690.0, 3000.0] {
        let d = DriveModel::new(DriveParams {
            F_preload: preload,
            ..DriveParams::default()
        })
        .unwrap();
        let (_, f_table, share) = table_mode(&d);
        assert!(
            share > 0.5,
            "the table's mode has {share} of its energy in z_t"
        );
        let f: Vec<f64> = (0..4000)
            .map(|k| 0.5 * f_table + k as f64 * f_table / 4000.0)
            .collect();
        let h = held_compliance(&d, &f);
        let (f_peak, h_peak) = peak(&f, &h);
        assert!(
            (f_peak / f_table - 1.0).abs() < 0.01,
            "preload {preload} N: peak {f_peak} Hz, mode {f_table} Hz"
        );
        // A resonance: far above the static compliance 1/k_axial.
        assert!(h_peak > 5.0 / d.derived().k_axial, "{h_peak}");
        // The static limit of the FRF is 1/k_axial.
        let h0 = held_compliance(&d, &[1e-3])[0];
        assert!((h0.re * d.derived().k_axial - 1.0).abs() < 1e-6, "{h0}");
    }
}

#[test]
fn the_closed_loop_compliance_is_settled_and_goes_over_to_the_free_motor_above_the_velocity_loop() {
    // The simulated closed-loop points change by less than 1e-3 when the settling time
    // quadruples (0.15 -> 0.6 s) and the fitted window grows fourfold, and by less than 1 %
    // with a ten times smaller force (linear): neither a transient, nor the window, nor
    // leakage. Measured: 2e-4 and 0.7 % at most, 20 to 462 Hz.
    use ballscrew::analysis::feed_drive::{closed_loop_compliance, free_compliance};
    use ballscrew::model::drive::DriveModel;
    let d = DriveParams::default();
    let m = ServoMotorParams::default();
    let model = DriveModel::new(d.clone()).unwrap();
    let point = |f: f64, f0: f64, settle: f64, window: f64| {
        let periods = ((window * f).ceil() as u32).max(4);
        closed_loop_compliance(&d, &m, Feedback::FullClosed, f, f0, settle, periods).unwrap()
    };
    for f in [142.3, 280.0, 462.0] {
        let short = point(f, 200.0, 0.15, 0.05);
        let long = point(f, 200.0, 0.6, 0.2);
        let small = point(f, 20.0, 0.6, 0.2);
        let free = free_compliance(&model, &[f])[0].norm();
        eprintln!("{f} Hz: {short:.5e} (settle 0.15 s) {long:.5e} (0.6 s) {small:.5e} (20 N); motor free {free:.5e} m/N");
        assert!(
            (short / long - 1.0).abs() < 1e-3,
            "{f} Hz: {short:e} vs {long:e}"
        );
        assert!(
            (small / long - 1.0).abs() < 1e-2,
            "{f} Hz: {small:e} vs {long:e}"
        );
        // Above the velocity loop's bandwidth the controller hardly acts: the closed loop is
        // the drive train with the motor free (measured within 1 % at 312 and 462 Hz).
        if f > 400.0 {
            assert!(
                (long / free - 1.0).abs() < 0.02,
                "{f} Hz: {long:e} vs free {free:e}"
            );
        }
    }
    // The free drive train's anti-resonance near 142 Hz (the rotor, 322 kg reflected through
    // the lead, swings against the table): there the free compliance nearly vanishes, and the
    // closed loop's is the controller's, two orders of magnitude above it.
    let f_anti = free_compliance(&model, &[142.3])[0].norm();
    assert!(point(142.3, 200.0, 0.15, 0.05) > 50.0 * f_anti);
}
