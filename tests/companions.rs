//! Physics and behaviour of the companion models (shaker, controller) and of the rig they form
//! with the ball screw in a fixed-step co-simulation written in Rust.

use ballscrew::companions::controller::{
    AntiWindup, Controller, ControllerInput, ControllerMode, ControllerParams,
};
use ballscrew::companions::shaker::{Shaker, ShakerInput, ShakerParams};
use ballscrew::fmi::variables::Value;
use ballscrew::fmi::variables::{find_by_name as find_var_by_name, Causality, Initial, Variable};
use ballscrew::fmus::{controller as controller_fmu, shaker as shaker_fmu};

/// A start value as f64 (Integer and Boolean as whole numbers).
fn start_f64<P: Default, O: Copy>(v: &Variable<P, O>) -> Option<f64> {
    v.start().map(|s| match s {
        Value::Real(x) => x,
        Value::Integer(n) => n as f64,
        Value::Boolean(b) => b as i32 as f64,
    })
}

/// Causality and start value of a companion variable by component and name.
fn companion_var(component: &str, name: &str) -> Option<Option<(Causality, Option<f64>)>> {
    let row = |c, s| Some((c, s));
    match component {
        "Shaker" => Some(
            find_var_by_name(&shaker_fmu::VARIABLES, name)
                .and_then(|v| row(v.causality, start_f64(v))),
        ),
        "Controller" => Some(
            find_var_by_name(&controller_fmu::VARIABLES, name)
                .and_then(|v| row(v.causality, start_f64(v))),
        ),
        _ => None,
    }
}
use ballscrew::model::{Model, Params};
use ballscrew::simulation::Simulation;
use nalgebra::Matrix3;
use std::collections::HashSet;
use std::f64::consts::TAU;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

// ---------------------------------------------------------------- variable tables

fn check_table<P: Default, O: Copy>(
    table: &'static [Variable<P, O>],
    value: impl Fn(u32) -> Option<f64>,
) {
    let names: HashSet<_> = table.iter().map(|v| v.name).collect();
    let vrs: HashSet<_> = table.iter().map(|v| v.vr).collect();
    assert_eq!(names.len(), table.len(), "duplicate names");
    assert_eq!(vrs.len(), table.len(), "duplicate value references");
    for v in table {
        let now =
            value(v.vr).unwrap_or_else(|| panic!("{} is not readable by value reference", v.name));
        match v.causality {
            Causality::Input => assert_eq!(v.initial, None, "{}", v.name),
            Causality::Output | Causality::CalculatedParameter | Causality::Local => {
                assert_eq!(v.initial, Some(Initial::Calculated), "{}", v.name);
                assert_eq!(start_f64(v), None, "{}", v.name);
            }
            Causality::Parameter => assert_eq!(v.initial, Some(Initial::Exact), "{}", v.name),
        }
        if let Some(start) = start_f64(v) {
            // The table's start values are the defaults the model runs with.
            assert_eq!(
                now, start,
                "start value of {} differs from the model's default",
                v.name
            );
        }
        assert!(!v.description.is_empty(), "{}", v.name);
    }
}

#[test]
fn variable_tables_match_the_models() {
    let s = Shaker::new(ShakerParams::default(), 0.0).unwrap();
    check_table(&shaker_fmu::VARIABLES, |vr| shaker_fmu::value(&s, vr));
    let c = Controller::new(ControllerParams::default(), 0.0).unwrap();
    check_table(&controller_fmu::VARIABLES, |vr| {
        controller_fmu::value(&c, vr)
    });
    // The names the rig's connections use.
    for n in ["u", "z_load", "v_load", "F", "i", "x_a", "v_a"] {
        assert!(find_var_by_name(&shaker_fmu::VARIABLES, n).is_some(), "{n}");
    }
    for n in [
        "measurement",
        "setpoint",
        "u",
        "amplitude_measured",
        "amplitude_command",
    ] {
        assert!(
            find_var_by_name(&controller_fmu::VARIABLES, n).is_some(),
            "{n}"
        );
    }
}

#[test]
fn setting_by_name_and_value_reference_reaches_the_model() {
    fn vr<P, O>(t: &'static [Variable<P, O>], n: &str) -> u32 {
        find_var_by_name(t, n).unwrap().vr
    }
    let mut p = ShakerParams::default();
    p.set("R", 2.5).unwrap();
    assert_eq!(p.R, 2.5);
    assert!(p.set("F", 1.0).is_err(), "an output is not a parameter");
    assert!(p.set("L", f64::NAN).is_err());
    let mut s = Shaker::new(p, 0.0).unwrap();
    shaker_fmu::set(&mut s, vr(&shaker_fmu::VARIABLES, "u"), 3.0).unwrap();
    assert_eq!(s.input_now(ShakerInput::U), 3.0);
    assert!(shaker_fmu::set(&mut s, vr(&shaker_fmu::VARIABLES, "u"), f64::INFINITY).is_err());
    assert_eq!(
        s.input_now(ShakerInput::U),
        3.0,
        "a refused value leaves the input unchanged"
    );
    assert!(
        shaker_fmu::set(&mut s, vr(&shaker_fmu::VARIABLES, "Bl"), 1.0).is_err(),
        "fixed after initialisation"
    );

    let mut cp = ControllerParams::default();
    cp.set("mode", 1.0).unwrap();
    assert_eq!(cp.mode, ControllerMode::Pid);
    assert!(cp.set("mode", 3.0).is_err());
    assert!(cp.set("anti_windup", 1.5).is_err());
    let mut c = Controller::new(cp, 0.0).unwrap();
    controller_fmu::set(&mut c, vr(&controller_fmu::VARIABLES, "k_p"), 7.0).unwrap();
    assert_eq!(c.params().k_p, 7.0);
    assert!(
        controller_fmu::set(&mut c, vr(&controller_fmu::VARIABLES, "Ts"), 1e-3).is_err(),
        "Ts is fixed"
    );
}

#[test]
fn invalid_parameters_are_named() {
    let bad = ShakerParams {
        R: -1.0,
        ..Default::default()
    };
    assert_eq!(bad.validate().unwrap_err().name, "R");
    // An RK4 step far beyond the electrical time constant would blow up: refused up front.
    let bad = ShakerParams {
        step_size: 1e-3,
        ..Default::default()
    };
    assert_eq!(bad.validate().unwrap_err().name, "step_size");
    let bad = ControllerParams {
        u_max: -20.0,
        ..Default::default()
    };
    assert_eq!(bad.validate().unwrap_err().name, "u_max");
    let bad = ControllerParams {
        f_sine: 5000.0,
        ..Default::default()
    };
    assert_eq!(bad.validate().unwrap_err().name, "f_sine");
}

// ---------------------------------------------------------------- shaker physics

/// Steps a shaker with fixed inputs in steps of `h` up to `t_end`, recording (t, i, x_a, v_a, F).
fn record(s: &mut Shaker, h: f64, t_end: f64) -> Vec<[f64; 5]> {
    let t0 = s.time();
    let n = ((t_end - t0) / h).round() as u64;
    let mut out = vec![[t0, s.current(), s.x_a(), s.v_a(), s.force()]];
    for k in 1..=n {
        s.advance(t0 + k as f64 * h).unwrap();
        out.push([s.time(), s.current(), s.x_a(), s.v_a(), s.force()]);
    }
    out
}

#[test]
fn blocked_armature_steady_state() {
    // Screw held at z = 0: in the steady state v_a = 0, so i = u/R, and the armature rests where
    // Bl·i = (k_susp + k_stinger)·x_a. The force on the screw is the stinger's share of Bl·i,
    // F = Bl·i·k_stinger/(k_susp + k_stinger): Bl·i only for an infinitely stiff stinger.
    let p = ShakerParams::default();
    let d = p.derived();
    let mut s = Shaker::new(p.clone(), 0.0).unwrap();
    let u = 2.0;
    s.set_input(ShakerInput::U, u);
    s.advance(0.5).unwrap();
    let i = u / p.R;
    assert!(
        rel(s.current(), i) < 1e-9,
        "i = {} vs u/R = {i}",
        s.current()
    );
    let f = p.Bl * i * p.k_stinger / (d.k_susp + p.k_stinger);
    assert!(rel(s.force(), f) < 1e-9, "F = {} vs {f}", s.force());
    assert!(rel(s.x_a(), p.Bl * i / (d.k_susp + p.k_stinger)) < 1e-9);
    assert!(s.v_a().abs() < 1e-9);
    // And the stinger takes almost all of the coil force (98 %), as a stinger should.
    assert!(s.force() / (p.Bl * i) > 0.98);
}

#[test]
fn electrical_time_constant_in_a_step_response() {
    // With the mechanical coupling switched off (Bl → 0) the coil is a plain RL circuit:
    // i(t) = u/R·(1 − exp(−t·R/L)).
    let p = ShakerParams {
        Bl: 1e-9,
        ..Default::default()
    };
    let tau = p.L / p.R;
    let mut s = Shaker::new(p.clone(), 0.0).unwrap();
    s.set_input(ShakerInput::U, 1.0);
    let h = tau / 200.0;
    let rec = record(&mut s, h, 5.0 * tau);
    for r in &rec[1..] {
        let exact = 1.0 / p.R * (1.0 - (-r[0] / tau).exp());
        assert!(
            (r[1] - exact).abs() < 1e-9 * (1.0 / p.R),
            "t = {}: {} vs {exact}",
            r[0],
            r[1]
        );
    }
    // The time to reach 1 − 1/e of the final current is L/R.
    let target = (1.0 - (-1.0f64).exp()) / p.R;
    let k = rec.iter().position(|r| r[1] >= target).unwrap();
    let (a, b) = (rec[k - 1], rec[k]);
    let t63 = a[0] + (target - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
    assert!(rel(t63, tau) < 1e-4, "t63 = {t63}, L/R = {tau}");
}

/// Zero crossings of column `col` after `t_from`, linearly interpolated.
fn zero_crossings(rec: &[[f64; 5]], col: usize, t_from: f64) -> Vec<f64> {
    rec.windows(2)
        .filter(|w| w[0][0] >= t_from && w[0][col] * w[1][col] < 0.0)
        .map(|w| w[0][0] - w[0][col] * (w[1][0] - w[0][0]) / (w[1][col] - w[0][col]))
        .collect()
}

fn mean_half_period(z: &[f64]) -> f64 {
    (z[z.len() - 1] - z[0]) / (z.len() - 1) as f64
}

#[test]
fn suspension_resonance_from_a_free_decay() {
    // Free armature (no stinger), coupling off: a damped oscillator, ω_d = sqrt(k/m)·sqrt(1−ζ²).
    // (With the default Bl and a voltage source the back-EMF adds Bl²/R = 282 N·s/m, ζ ≈ 1:
    // the free armature would not ring at all.)
    let p = ShakerParams {
        Bl: 1e-9,
        k_stinger: 0.0,
        c_stinger: 0.0,
        x_a_start: 1e-3,
        step_size: 1e-6,
        ..Default::default()
    };
    let d = p.derived();
    let omega_n = (d.k_susp / p.m_a).sqrt();
    assert!(rel(omega_n, TAU * p.f_susp) < 1e-12);
    let mut s = Shaker::new(p.clone(), 0.0).unwrap();
    let rec = record(&mut s, 1e-6, 0.2);
    let z = zero_crossings(&rec, 2, 0.0);
    assert!(z.len() >= 6, "{} crossings", z.len());
    let omega_d = std::f64::consts::PI / mean_half_period(&z);
    let expected = omega_n * (1.0 - p.zeta_susp * p.zeta_susp).sqrt();
    assert!(
        rel(omega_d, expected) < 1e-5,
        "ω_d = {omega_d}, expected {expected}"
    );
    // Hence the undamped resonance recovered from the decay is sqrt(k/m) = 2π·f_susp.
    let recovered = omega_d / (1.0 - p.zeta_susp * p.zeta_susp).sqrt();
    assert!(rel(recovered / TAU, p.f_susp) < 1e-5);
}

#[test]
fn coupled_free_decay_matches_the_eigenvalues() {
    // With a moderate Bl the electrical and mechanical parts interact; the ringing frequency is
    // then the imaginary part of the complex eigenvalue pair of the 3×3 system matrix.
    let p = ShakerParams {
        Bl: 3.0,
        k_stinger: 0.0,
        c_stinger: 0.0,
        x_a_start: 1e-3,
        step_size: 1e-6,
        ..Default::default()
    };
    let d = p.derived();
    #[rustfmt::skip]
    let a = Matrix3::new(
        -p.R / p.L, 0.0, -p.Bl / p.L,
        0.0, 0.0, 1.0,
        p.Bl / p.m_a, -d.k_susp / p.m_a, -d.c_susp / p.m_a,
    );
    let ev = a.complex_eigenvalues();
    let pair = ev.iter().find(|l| l.im > 0.0).expect("an oscillating mode");
    let mut s = Shaker::new(p, 0.0).unwrap();
    let rec = record(&mut s, 1e-6, 0.15);
    // After the fast electrical pole (−R/L ≈ −2000/s) has died out, crossings are π/ω apart.
    let z = zero_crossings(&rec, 2, 0.01);
    assert!(z.len() >= 4);
    let omega = std::f64::consts::PI / mean_half_period(&z);
    assert!(rel(omega, pair.im) < 1e-5, "ω = {omega}, eigenvalue {pair}");
    // And it differs measurably from the uncoupled suspension (the test is sensitive to Bl).
    assert!(rel(omega, TAU * 20.0 * (1.0f64 - 0.01).sqrt()) > 1e-3);
}

/// Composite Simpson integral of samples on a uniform grid (even number of intervals).
fn simpson(y: &[f64], h: f64) -> f64 {
    assert!(y.len() % 2 == 1);
    let n = y.len() - 1;
    let mut s = y[0] + y[n];
    for (k, v) in y.iter().enumerate().take(n).skip(1) {
        s += if k % 2 == 1 { 4.0 } else { 2.0 } * v;
    }
    s * h / 3.0
}

#[test]
fn energy_balance() {
    // Electrical energy in = resistive, suspension and stinger losses + work on the moving
    // screw + the change of stored energy, with everything computed from the outputs.
    let p = ShakerParams {
        step_size: 1e-6,
        ..Default::default()
    };
    let d = p.derived();
    let mut s = Shaker::new(p.clone(), 0.0).unwrap();
    let (u, v_load) = (1.5, 2e-3);
    s.set_input(ShakerInput::U, u);
    s.set_input(ShakerInput::VLoad, v_load);
    s.set_input_rate(ShakerInput::ZLoad, v_load); // consistent: z_load(t) = v_load·t
    let e0 = s.stored_energy();
    let h = 1e-6;
    let n = 20_000;
    let (mut p_el, mut p_r, mut p_s, mut p_t, mut p_out) = (vec![], vec![], vec![], vec![], vec![]);
    for k in 0..=n {
        if k > 0 {
            s.advance(k as f64 * h).unwrap();
        }
        let (i, v_a, f) = (s.current(), s.v_a(), s.force());
        assert_eq!(s.power_in(), u * i);
        p_el.push(u * i);
        p_r.push(p.R * i * i);
        p_s.push(d.c_susp * v_a * v_a);
        p_t.push(p.c_stinger * (v_a - v_load).powi(2));
        p_out.push(f * v_load);
    }
    let w_in = simpson(&p_el, h);
    let parts = [
        simpson(&p_r, h),
        simpson(&p_s, h),
        simpson(&p_t, h),
        simpson(&p_out, h),
    ];
    let de = s.stored_energy() - e0;
    let residual = w_in - parts.iter().sum::<f64>() - de;
    assert!(
        residual.abs() < 1e-6 * w_in,
        "residual {residual:e} of {w_in:e} J; parts {parts:?}, ΔE {de:e}"
    );
    // Every term takes part, so a wrong sign anywhere would show.
    for (name, w) in ["R", "suspension", "stinger", "load"].iter().zip(parts) {
        assert!(w.abs() > 1e-4 * w_in, "{name}: {w:e}");
    }
    assert!(de > 1e-3 * w_in);
}

#[test]
fn shaker_snapshot_round_trip() {
    let mut s = Shaker::new(ShakerParams::default(), 0.0).unwrap();
    s.set_input(ShakerInput::U, 1.0);
    s.set_input_rate(ShakerInput::U, 100.0);
    s.advance(0.003).unwrap();
    let snap = s.snapshot();
    s.advance(0.007).unwrap();
    let first = s.snapshot();
    s.restore(snap);
    s.advance(0.007).unwrap();
    assert_eq!(s.snapshot(), first);
    assert!(s.current() != 0.0);
}

// ---------------------------------------------------------------- PID

fn pid_params(ts: f64) -> ControllerParams {
    ControllerParams {
        mode: ControllerMode::Pid,
        k_p: 2.0,
        k_i: 20.0,
        k_d: 0.0,
        Ts: ts,
        u_min: -10.0,
        u_max: 10.0,
        anti_windup: AntiWindup::BackCalculation,
        T_t: 0.02,
        ..Default::default()
    }
}

/// Closed loop of a controller on the plant τ·dy/dt = −y + K·u (exact between communication
/// points, u held), Jacobi coupling with step h. Returns (t, y, u) after every step.
fn first_order_loop(
    params: ControllerParams,
    setpoint: f64,
    h: f64,
    t_end: f64,
) -> Vec<(f64, f64, f64)> {
    let (tau, gain) = (0.05, 1.0);
    let mut c = Controller::new(params, 0.0).unwrap();
    c.set_input(ControllerInput::Setpoint, setpoint);
    let mut y = 0.0;
    let n = (t_end / h).round() as u64;
    let decay = (-h / tau).exp();
    let mut out = Vec::with_capacity(n as usize);
    for k in 0..n {
        let u = c.u();
        c.set_input(ControllerInput::Measurement, y);
        let t1 = (k + 1) as f64 * h;
        c.advance(t1).unwrap();
        y = gain * u + (y - gain * u) * decay;
        out.push((t1, y, c.u()));
    }
    out
}

#[test]
fn pid_step_response_has_no_steady_state_error() {
    let ts = 1e-3;
    let run = first_order_loop(pid_params(ts), 1.0, ts / 4.0, 3.0);
    let y_end = run.last().unwrap().1;
    assert!((y_end - 1.0).abs() < 1e-6, "y = {y_end}");
    // Without integral action a P controller leaves 1/(1 + K·k_p) of the step.
    let p_only = ControllerParams {
        k_i: 0.0,
        ..pid_params(ts)
    };
    let y_p = first_order_loop(p_only, 1.0, ts / 4.0, 3.0)
        .last()
        .unwrap()
        .1;
    assert!((y_p - 2.0 / 3.0).abs() < 1e-6, "P only: y = {y_p}");
}

fn overshoot(run: &[(f64, f64, f64)], setpoint: f64) -> f64 {
    run.iter().map(|r| r.1).fold(f64::MIN, f64::max) - setpoint
}

#[test]
fn anti_windup_limits_overshoot_and_the_output_stays_within_limits() {
    // Command limit 1.3 for a steady command of 1: the loop saturates for most of the rise and
    // a plain integral winds up.
    let ts = 1e-3;
    let base = ControllerParams {
        k_p: 2.0,
        k_i: 100.0,
        u_min: -1.3,
        u_max: 1.3,
        ..pid_params(ts)
    };
    let mut results = vec![];
    for aw in [
        AntiWindup::Off,
        AntiWindup::BackCalculation,
        AntiWindup::Clamping,
    ] {
        let run = first_order_loop(
            ControllerParams {
                anti_windup: aw,
                ..base.clone()
            },
            1.0,
            ts / 2.0,
            2.0,
        );
        assert!(
            run.iter().all(|r| r.2 >= -1.3 && r.2 <= 1.3),
            "{aw:?}: output beyond limits"
        );
        assert!(
            run.iter().any(|r| r.2 == 1.3),
            "{aw:?}: never saturated, the test tests nothing"
        );
        assert!(
            (run.last().unwrap().1 - 1.0).abs() < 1e-4,
            "{aw:?} does not settle"
        );
        results.push(overshoot(&run, 1.0));
    }
    let [off, back, clamp] = [results[0], results[1], results[2]];
    // Wind-up: without anti-windup the saturated loop overshoots far more than the same loop
    // without limits.
    let unlimited = ControllerParams {
        u_min: -100.0,
        u_max: 100.0,
        ..base.clone()
    };
    let linear = overshoot(&first_order_loop(unlimited, 1.0, ts / 2.0, 2.0), 1.0);
    assert!(
        off > 1.5 * linear,
        "no wind-up? overshoot {off}, unlimited loop {linear}"
    );
    assert!(
        back < 0.3 * off && clamp < 0.3 * off,
        "overshoot off {off}, back-calculation {back}, clamping {clamp}"
    );
}

#[test]
fn output_is_held_between_samples_and_changes_exactly_at_sample_instants() {
    let ts = 1e-3;
    let params = ControllerParams {
        k_p: 1.0,
        k_i: 0.0,
        ..pid_params(ts)
    };
    let mut c = Controller::new(params.clone(), 0.0).unwrap();
    // A ramping measurement: every sample gives a new command, u_k = −t_k.
    c.set_input_rate(ControllerInput::Measurement, 1.0);
    let h = ts / 10.0;
    let mut t = 0.0;
    let mut last = c.u();
    let mut changes = vec![];
    for _ in 0..200 {
        t += h; // accumulated on purpose: 0.1 + 0.2 round-off must not move a sample
        c.advance(t).unwrap();
        if c.u() != last {
            changes.push((t, c.u()));
            last = c.u();
        }
    }
    // The sample at t_k runs in the step starting at t_k: a change is seen at t_k + h, with
    // the command from the measurement at exactly t_k.
    assert_eq!(changes.len(), 19); // samples 1 … 19 (sample 0 gives u = 0, no change)
    for (j, (t_seen, u)) in changes.iter().enumerate() {
        let t_k = (j + 1) as f64 * ts;
        assert!(
            (t_seen - (t_k + h)).abs() < 1e-12,
            "change {j} seen at {t_seen}"
        );
        assert!((u + t_k).abs() < 1e-12, "u = {u} at t_k = {t_k}");
    }
    // Steps containing several samples, or none, give the same samples.
    let mut coarse = Controller::new(params.clone(), 0.0).unwrap();
    coarse.set_input_rate(ControllerInput::Measurement, 1.0);
    for t_end in [3.5 * ts, 3.7 * ts, 3.9 * ts, 4.0 * ts, 19.5 * ts] {
        coarse.advance(t_end).unwrap();
    }
    let mut fine = Controller::new(params, 0.0).unwrap();
    fine.set_input_rate(ControllerInput::Measurement, 1.0);
    fine.advance(19.5 * ts).unwrap();
    assert_eq!(coarse.snapshot().next_sample, 20);
    assert_eq!(coarse.u(), fine.u());
    assert_eq!(coarse.u(), -0.019);
}

#[test]
fn controller_snapshot_round_trip() {
    let mut c = Controller::new(ControllerParams::default(), 0.0).unwrap();
    c.set_input(ControllerInput::Measurement, 3.0);
    c.set_input_rate(ControllerInput::Measurement, 1e3);
    c.advance(0.0234).unwrap();
    let snap = c.snapshot();
    c.advance(0.05).unwrap();
    let first = c.snapshot();
    c.restore(snap);
    c.advance(0.05).unwrap();
    assert_eq!(c.snapshot(), first);
}

// ---------------------------------------------------------------- sine-amplitude mode

/// Least-squares amplitude of a sine of frequency f in samples (t, y): y ≈ a·sin + b·cos + c.
fn fit_amplitude(samples: &[(f64, f64)], f: f64) -> f64 {
    let mut m = nalgebra::Matrix3::<f64>::zeros();
    let mut r = nalgebra::Vector3::<f64>::zeros();
    for &(t, y) in samples {
        let b = nalgebra::Vector3::new((TAU * f * t).sin(), (TAU * f * t).cos(), 1.0);
        m += b * b.transpose();
        r += b * y;
    }
    let x = m.lu().solve(&r).unwrap();
    x[0].hypot(x[1])
}

#[test]
fn sine_amplitude_settles_on_a_static_plant() {
    // force = gain·u; 130 Hz with Ts = 1e-4 is 76.9 samples per period: not a whole number.
    for (gain, f_sine) in [(20.0, 130.0), (33.0, 100.0), (5.0, 40.0)] {
        let params = ControllerParams {
            f_sine,
            k_i: 0.5 * f_sine / gain,
            k_p: 0.0,
            ..Default::default()
        };
        let mut c = Controller::new(params.clone(), 0.0).unwrap();
        let h = params.Ts;
        let mut rec = vec![];
        let n = (0.5 / h).round() as u64;
        for k in 0..n {
            let y = gain * c.u();
            c.set_input(ControllerInput::Measurement, y);
            c.advance((k + 1) as f64 * h).unwrap();
            rec.push((k as f64 * h, y));
        }
        let target = params.amplitude_target;
        assert!(
            rel(c.amplitude_measured(), target) < 0.02,
            "{f_sine} Hz: {}",
            c.amplitude_measured()
        );
        // Independently of the controller's estimate: the signal's amplitude over its last
        // ten periods.
        let last = &rec[rec.len() - (10.0 / (f_sine * h)) as usize..];
        let a = fit_amplitude(last, f_sine);
        assert!(rel(a, target) < 0.02, "{f_sine} Hz: fitted amplitude {a}");
        assert!(rel(c.amplitude_command() * gain, target) < 0.02);
    }
}

// ---------------------------------------------------------------- the rig in Rust

struct RigRun {
    /// (t, F, z, v_z, amplitude_measured) at every communication point.
    rows: Vec<[f64; 5]>,
}

/// Controller (sine amplitude) → shaker → ball screw, with z, v_z back to the shaker and F to
/// the controller: a Jacobi fixed-step co-simulation with zero-order hold. At each
/// communication point all outputs are read first, then all inputs set, then every model
/// advances by h (what libcosim's fixed-step algorithm does).
fn run_rig(h: f64, t_end: f64) -> RigRun {
    let model = Model::new(Params::default()).unwrap();
    let mut screw = Simulation::new(model, 0.0);
    let mut shaker = Shaker::new(ShakerParams::default(), 0.0).unwrap();
    let mut ctrl = Controller::new(ControllerParams::default(), 0.0).unwrap();
    let n = (t_end / h).round() as u64;
    let mut rows = Vec::with_capacity(n as usize + 1);
    for k in 0..=n {
        let t = k as f64 * h;
        let (u, f) = (ctrl.u(), shaker.force());
        let (z, v_z) = (screw.state()[2], screw.state()[7]);
        rows.push([t, f, z, v_z, ctrl.amplitude_measured()]);
        if k == n {
            break;
        }
        shaker.set_input(ShakerInput::U, u);
        shaker.set_input(ShakerInput::ZLoad, z);
        shaker.set_input(ShakerInput::VLoad, v_z);
        ctrl.set_input(ControllerInput::Measurement, f);
        screw.set_input(2, f);
        let t1 = (k + 1) as f64 * h;
        shaker.advance(t1).unwrap();
        ctrl.advance(t1).unwrap();
        screw.advance(t1).unwrap();
    }
    RigRun { rows }
}

#[test]
fn rig_force_amplitude_settles_within_two_percent() {
    let run = run_rig(1e-4, 0.3);
    let target = ControllerParams::default().amplitude_target;
    let f_sine = ControllerParams::default().f_sine;
    let last = run.rows.last().unwrap();
    assert!(
        rel(last[4], target) < 0.02,
        "controller's measured amplitude {}",
        last[4]
    );
    // The recorded force itself, over the last ten periods (0.1 s).
    let tail: Vec<_> = run
        .rows
        .iter()
        .filter(|r| r[0] >= 0.2)
        .map(|r| (r[0], r[1]))
        .collect();
    let a = fit_amplitude(&tail, f_sine);
    assert!(rel(a, target) < 0.02, "force amplitude {a}");
    // The screw responds axially: at 100 Hz, far below its axial mode, z ≈ −F/k_axial
    // (F pushes along +z; the contact stiffness about the preloaded state is ~5.8e8 N/m).
    let za: Vec<_> = run
        .rows
        .iter()
        .filter(|r| r[0] >= 0.2)
        .map(|r| (r[0], r[2]))
        .collect();
    let z_amp = fit_amplitude(&za, f_sine);
    assert!(z_amp > 5e-8 && z_amp < 1.5e-7, "z amplitude {z_amp:e}");
}

#[test]
fn rig_coupling_error_is_first_order_in_the_step() {
    // Against a run at h/16, on the communication grid of the largest h.
    let t_end = 0.1;
    let h0 = 1e-4;
    let reference = run_rig(h0 / 16.0, t_end);
    let on_grid = |run: &RigRun, h: f64| -> Vec<[f64; 5]> {
        let stride = (h0 / h).round() as usize;
        run.rows.iter().step_by(stride).copied().collect()
    };
    let ref_rows = on_grid(&reference, h0 / 16.0);
    let err = |h: f64, col: usize| -> f64 {
        let rows = on_grid(&run_rig(h, t_end), h);
        assert_eq!(rows.len(), ref_rows.len());
        let scale = ref_rows.iter().map(|r| r[col].abs()).fold(0.0, f64::max);
        rows.iter()
            .zip(&ref_rows)
            .map(|(a, b)| (a[col] - b[col]).abs())
            .fold(0.0, f64::max)
            / scale
    };
    for (col, name) in [(1, "F"), (2, "z")] {
        let e: Vec<f64> = [h0, h0 / 2.0, h0 / 4.0]
            .iter()
            .map(|&h| err(h, col))
            .collect();
        // Against the h/16 reference a first-order error is e(h) ≈ C·(h − h/16), so the
        // ratios e(h)/e(h/2) of a first-order method are 15/7 and 7/3, not exactly 2.
        let ratios: Vec<f64> = e.windows(2).map(|w| w[0] / w[1]).collect();
        let first_order: [f64; 2] = [15.0 / 7.0, 7.0 / 3.0];
        eprintln!("{name}: errors {e:?}, ratios {ratios:?} (first order: {first_order:?})");
        // The worst point is in the start-up transient; still within a tenth of the range.
        assert!(e[0] < 0.1, "{name}: coupling error at h = 1e-4 is {}", e[0]);
        for (r, r1) in ratios.iter().zip(first_order) {
            let order = (r.log2() / r1.log2()).abs();
            assert!(
                (0.9..1.1).contains(&order),
                "{name}: ratio {r} for first order {r1} (errors {e:?})"
            );
        }
    }
}

#[test]
fn the_rig_ssd_uses_the_tables_names_and_valid_values_that_differ_from_the_defaults() {
    // systems/shaker_rig.ssd is what libcosim, Ecos and the Python master run. Its names and
    // causalities must be the tables', every value must pass the parameter's declared range,
    // and several must differ from the defaults, so a master that drops them shows it.
    use quick_xml::events::Event;
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/systems/shaker_rig.ssd");
    let text = std::fs::read_to_string(path).unwrap();
    let mut reader = quick_xml::Reader::from_str(&text);
    let (mut component, mut parameter) = (String::new(), String::new());
    let (mut seen, mut differing) = (0, 0);
    loop {
        match reader.read_event().unwrap() {
            Event::Eof => break,
            Event::Start(e) | Event::Empty(e) => {
                let attr = |key: &str| {
                    e.attributes()
                        .flatten()
                        .find(|a| a.key.as_ref() == key.as_bytes())
                        .map(|a| String::from_utf8(a.value.to_vec()).unwrap())
                };
                match e.name().as_ref() {
                    b"ssd:Component" => component = attr("name").unwrap(),
                    b"ssv:Parameter" => parameter = attr("name").unwrap(),
                    b"ssd:Connector" => {
                        let name = attr("name").unwrap();
                        let Some(found) = companion_var(&component, &name) else {
                            continue;
                        };
                        let (causality, _) = found.unwrap_or_else(|| panic!("{component}.{name}"));
                        let kind = match causality {
                            Causality::Input => "input",
                            Causality::Output => "output",
                            _ => "parameter",
                        };
                        assert_eq!(attr("kind").unwrap(), kind, "{component}.{name}");
                    }
                    b"ssv:Real" | b"ssv:Integer" | b"ssv:Boolean" => {
                        let Some(found) = companion_var(&component, &parameter) else {
                            continue;
                        };
                        let (causality, start) = found.unwrap_or_else(|| {
                            panic!("{component}.{parameter} is not in its table")
                        });
                        assert_eq!(causality, Causality::Parameter, "{component}.{parameter}");
                        let value: f64 = attr("value").unwrap().parse().unwrap();
                        let valid = match component.as_str() {
                            "Shaker" => ShakerParams::default().set(&parameter, value).is_ok(),
                            _ => ControllerParams::default().set(&parameter, value).is_ok(),
                        };
                        assert!(valid, "{component}.{parameter} = {value} is out of range");
                        if Some(value) != start {
                            differing += 1;
                        }
                        seen += 1;
                    }
                    _ => {}
                }
            }
            _ => {}
        }
    }
    assert!(
        seen >= 20,
        "only {seen} companion parameters found in the .ssd"
    );
    assert!(
        differing >= 3,
        "only {differing} companion parameters differ from their defaults"
    );
}
