//! Analysis-layer tests: Poincaré timing, the linear limit, Lyapunov exponents, continuation
//! jumps, sharding, thread-count independence and the CLI's parameter errors.

use ballscrew::analysis::classify::{self, Metric};
use ballscrew::analysis::lyapunov::{largest_exponent, Lorenz, LyapunovOptions};
use ballscrew::analysis::poincare::{self, sample_time, RunSpec};
use ballscrew::analysis::rms::rms;
use ballscrew::analysis::spectrum::{amplitude_spectrum, Window};
use ballscrew::analysis::sweep::{Mode, SweepSpec};
use ballscrew::model::{Model, Params};
use ballscrew::simulation::Simulation;
use nalgebra::{Complex, Matrix5, Vector5};
use std::f64::consts::TAU;

fn model(f0: f64, omega: f64) -> Model {
    Model::new(Params {
        exc_F0: f0,
        exc_omega: omega,
        ..Params::default()
    })
    .unwrap()
}

#[test]
fn poincare_samples_land_exactly_on_t0_plus_k_periods() {
    let (t0, omega) = (0.123, 2345.6);
    let mut sim = Simulation::new(model(100.0, omega), t0);
    let spec = RunSpec {
        transient_periods: 7,
        transient_time: 0.0,
        periods: 9,
        samples_per_period: 4,
        tail: 3,
    };
    let traj = poincare::run(&mut sim, &spec).unwrap();
    let period = TAU / omega;
    for k in 1..=9u64 {
        let expected = t0 + (7 + k) as f64 * period;
        assert_eq!(
            traj.dense_times[(4 * k - 1) as usize].to_bits(),
            expected.to_bits()
        );
        assert_eq!(
            traj.dense[(4 * k - 1) as usize],
            traj.poincare[(k - 1) as usize]
        );
    }
    assert_eq!(sim.time().to_bits(), (t0 + 16.0 * period).to_bits());
    // And through Simulation::time() at every sample, formula computed independently.
    let mut sim = Simulation::new(model(100.0, omega), t0);
    for j in 1..=50u64 {
        sim.advance(sample_time(t0, omega, j)).unwrap();
        assert_eq!(
            sim.time().to_bits(),
            (t0 + j as f64 * (TAU / omega)).to_bits(),
            "sample {j}"
        );
    }
}

/// |(K − ω²M + iωC)⁻¹ f| at the equilibrium, f the excitation pattern (1, 1, 1, l, l)·F0.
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
fn weak_forcing_is_period_one_with_the_linear_amplitude() {
    let (f0, omega) = (1.0, 3000.0);
    let m = model(f0, omega);
    let expected = linear_amplitudes(&m, f0, omega);
    let mut sim = Simulation::new(m.clone(), 0.0);
    let spec = RunSpec {
        transient_periods: 0,
        transient_time: 2.5,
        periods: 20,
        samples_per_period: 32,
        tail: 5,
    };
    let traj = poincare::run(&mut sim, &spec).unwrap();
    let metric = Metric::new(
        &traj.poincare,
        &m.derived().q_eq,
        omega,
        0.5 * m.params().d_m,
    );
    assert_eq!(classify::period(&traj.poincare, &metric, 1e-3, 8), Some(1));
    let dt = TAU / omega / 32.0;
    for i in 0..5 {
        let x: Vec<f64> = traj.dense.iter().map(|y| y[i]).collect();
        let amp = amplitude_spectrum(&x, dt, Window::Rectangular).amplitude[20];
        assert!(
            (amp / expected[i] - 1.0).abs() < 0.01,
            "coord {i}: {amp:e} vs linear {:e}",
            expected[i]
        );
        // eq. 25 of a sine: amplitude/√2
        assert!((rms(&x) * 2f64.sqrt() / expected[i] - 1.0).abs() < 0.01);
    }
}

#[test]
fn lyapunov_positive_for_lorenz_negative_for_damped_periodic_screw() {
    let lorenz = Lorenz {
        sigma: 10.0,
        rho: 28.0,
        beta: 8.0 / 3.0,
    };
    let opts = LyapunovOptions {
        max_step: 0.005,
        interval: 0.5,
        intervals: 2000,
        skip: 20,
        scale: [1.0; 3],
        d0: 1e-8,
    };
    let l = largest_exponent(&lorenz, 0.0, &[1.0, 1.0, 20.0], &opts).unwrap();
    assert!((l - 0.906).abs() < 0.08, "Lorenz λ1 = {l}");

    // Weakly forced screw: every lateral mode decays at c_r/(2m), the slowest rate.
    let (f0, omega) = (1.0, 3000.0);
    let m = model(f0, omega);
    let mut sim = Simulation::new(m.clone(), 0.0);
    let spec = RunSpec {
        transient_periods: 0,
        transient_time: 1.0,
        periods: 10,
        samples_per_period: 0,
        tail: 0,
    };
    let traj = poincare::run(&mut sim, &spec).unwrap();
    let metric = Metric::new(
        &traj.poincare,
        &m.derived().q_eq,
        omega,
        0.5 * m.params().d_m,
    );
    let l = classify::model_lyapunov(&m, sim.state(), metric.amplitude, 300).unwrap();
    let slowest = -m.derived().c_r / (2.0 * m.params().m);
    assert!(
        (l / slowest - 1.0).abs() < 0.1,
        "screw λ = {l}, slowest decay {slowest}"
    );
}

mod command;
use command::ballscrew;

fn tmp(name: &str) -> String {
    command::tmp("analysis", name)
}

const SWEEP: [&str; 16] = [
    "bifurcation",
    "--param",
    "exc_omega",
    "--from",
    "2000",
    "--to",
    "4000",
    "--points",
    "7",
    "--transient-periods",
    "30",
    "--periods",
    "5",
    "--set",
    "exc_F0=3000",
    "--out",
];

#[test]
fn shards_merge_to_the_unsharded_sweep_and_threads_do_not_matter() {
    let full = tmp("full.csv");
    let out = ballscrew(&[&SWEEP[..], &[full.as_str()]].concat(), Some("2"));
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let full_text = std::fs::read_to_string(&full).unwrap();
    let mut lines = full_text.lines();
    assert_eq!(
        lines.next(),
        Some("param,sample,x,y,z,phi_x,phi_y,v_x,v_y,v_z,w_x,w_y")
    );
    assert_eq!(lines.count(), 7 * 5);

    let one = tmp("one.csv");
    assert!(
        ballscrew(&[&SWEEP[..], &[one.as_str()]].concat(), Some("1"))
            .status
            .success()
    );
    assert_eq!(
        std::fs::read(&one).unwrap(),
        full_text.as_bytes(),
        "RAYON_NUM_THREADS=1 differs from 2"
    );

    let mut shards = Vec::new();
    for k in [3, 1, 2] {
        let s = tmp(&format!("shard{k}.csv"));
        let shard = format!("{k}/3");
        let out = ballscrew(
            &[&SWEEP[..], &[s.as_str(), "--shard", shard.as_str()]].concat(),
            None,
        );
        assert!(out.status.success());
        shards.push(s);
    }
    let merged = tmp("merged.csv");
    let mut args = vec!["merge", "--out", merged.as_str()];
    args.extend(shards.iter().map(|s| s.as_str()));
    assert!(ballscrew(&args, None).status.success());
    assert_eq!(std::fs::read(&merged).unwrap(), full_text.as_bytes());
}

#[test]
fn parameter_errors_exit_2_with_one_line_naming_the_parameter() {
    for (args, name) in [
        (
            vec![
                "bifurcation",
                "--param",
                "exc_omegaa",
                "--from",
                "1",
                "--to",
                "2",
            ],
            "exc_omegaa",
        ),
        (vec!["modes", "--set", "exc_F0=abc"], "exc_F0"),
        (vec!["modes", "--set", "N_balls=2"], "N_balls"),
        (vec!["modes", "--set", "N_balls=2.5"], "N_balls"),
        (vec!["modes", "--set", "no_such=1"], "no_such"),
        (vec!["simulate", "--set", "exc_omega=0"], "exc_omega"),
        (
            vec!["bifurcation", "--from", "1", "--to", "2", "--shard", "4/3"],
            "--shard",
        ),
        (
            vec!["simulate", "--coord", "v_z", "--plot", "never_written.png"],
            "--coord",
        ),
        (
            vec!["figures", "--quick", "--omega-points", "1"],
            "--omega-points",
        ),
    ] {
        let out = ballscrew(&args, None);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(name), "{args:?}: {err}");
    }
}

#[test]
fn modes_json_has_the_contract_shape() {
    let out = ballscrew(&["modes", "--json", "--set", "F_preload=2000"], None);
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let f: Vec<f64> = v["natural_frequencies_hz"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert_eq!(f.len(), 5);
    assert!(f.windows(2).all(|w| w[0] <= w[1]));
    let m = Model::new(Params {
        F_preload: 2000.0,
        ..Params::default()
    })
    .unwrap();
    // serde_json's default float parser may be one ulp off.
    let close = |a: f64, b: f64| (a - b).abs() <= 4.0 * f64::EPSILON * b.abs();
    assert!(close(f[4], m.derived().f_nat[4]));
    assert!(close(
        v["equilibrium"]["z"].as_f64().unwrap(),
        m.derived().q_eq[2]
    ));
    assert_eq!(v["mode_shapes"].as_array().unwrap().len(), 5);
}

/// The rocking resonance (≈ 1263 rad/s linear) hardens under F0 = 1500 N: swept up, the response
/// stays on the upper branch to ≈ 1880 rad/s; swept down, it stays low until ≈ 1400 rad/s.
#[test]
fn continuation_up_and_down_jump_at_different_frequencies() {
    let base = Params {
        exc_F0: 1500.0,
        ..Params::default()
    };
    let run = RunSpec {
        transient_periods: 0,
        transient_time: 0.3,
        periods: 30,
        samples_per_period: 16,
        tail: 0,
    };
    let values: Vec<f64> = (0..16).map(|i| 1340.0 + 40.0 * i as f64).collect();
    let up = SweepSpec {
        base,
        param: "exc_omega".into(),
        values,
        mode: Mode::Up,
        run,
    };
    let down = SweepSpec {
        mode: Mode::Down,
        ..up.clone()
    };
    let (ru, rd) = rayon::join(
        || up.run(0..16, &|| ()).unwrap(),
        || down.run(0..16, &|| ()).unwrap(),
    );
    let rms_x = |r: &Vec<ballscrew::analysis::sweep::PointResult>| -> Vec<f64> {
        r.iter()
            .map(|p| rms(&p.trajectory.dense.iter().map(|y| y[0]).collect::<Vec<_>>()))
            .collect()
    };
    let (xu, xd) = (rms_x(&ru), rms_x(&rd));
    // The biggest drop between neighbours (amplitude at lower ω over the one above).
    let jump = |x: &[f64]| {
        (0..x.len() - 1)
            .max_by(|&a, &b| (x[a] / x[a + 1]).total_cmp(&(x[b] / x[b + 1])))
            .unwrap()
    };
    let (ju, jd) = (jump(&xu), jump(&xd));
    let omega = |i: usize| 1340.0 + 40.0 * i as f64;
    assert!(
        xu[ju] / xu[ju + 1] > 3.0 && xd[jd] / xd[jd + 1] > 3.0,
        "up {xu:?}\ndown {xd:?}"
    );
    assert!(omega(ju) >= 1780.0, "up jump at {} rad/s", omega(ju));
    assert!(omega(jd) <= 1420.0, "down jump at {} rad/s", omega(jd));
    // Between the jumps the two branches coexist.
    for i in jd + 1..=ju {
        assert!(
            xu[i] > 3.0 * xd[i],
            "ω = {}: up {:e}, down {:e}",
            omega(i),
            xu[i],
            xd[i]
        );
    }
}

/// `ballscrew figures --quick` writes every figure, the per-point CSV and the report, and the
/// report's natural-frequency table is the model's own (resolution-independent) numbers.
#[test]
fn figures_quick_writes_the_figures_and_a_report_with_the_models_frequencies() {
    let dir = tmp("figures");
    let report = tmp("figures/paper-comparison.md");
    let out = ballscrew(
        &["figures", "--quick", "--out", &dir, "--report", &report],
        None,
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut pngs = vec![
        "fig11_tilt_sweeps",
        "fig15_rms_balls",
        "fig20_preload_sweeps",
        "fig07_w1000_F3000",
        "fig21_w1680_F15000_Fp",
    ]
    .into_iter()
    .map(String::from)
    .collect::<Vec<_>>();
    for study in ["amplitude", "tilt", "balls", "preload", "continuation"] {
        for range in ["paper", "own"] {
            pngs.push(format!("{study}_{range}"));
        }
    }
    for name in &pngs {
        let bytes = std::fs::read(format!("{dir}/{name}.png")).unwrap();
        assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "{name}");
        // IHDR colour type 3: the indexed encoding that keeps docs/figures small.
        assert_eq!(bytes[25], 3, "{name} is not an indexed PNG");
    }
    // 13 distinct configurations × 2 ω ranges × up and down × 3 points (quick), plus header.
    let csv = std::fs::read_to_string(format!("{dir}/sweeps.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 13 * 2 * 2 * 3);
    assert!(csv.lines().any(|l| l.contains(",paper,down,1800,")));
    // The continued branches: every configuration on both ranges, in the CSV and one table row
    // each in the report.
    let branches = std::fs::read_to_string(format!("{dir}/branches.csv")).unwrap();
    assert!(branches.starts_with("config,range,run,exc_omega,stable,max_abs_multiplier,rms_x,"));
    let bif = std::fs::read_to_string(format!("{dir}/bifurcations.csv")).unwrap();
    assert!(bif.starts_with("config,range,run,type,exc_omega,located,max_abs_multiplier\n"));
    let text = std::fs::read_to_string(&report).unwrap();
    let section = text
        .split("### The period-1 branches by continuation")
        .nth(1)
        .expect("the continuation section");
    let rows = section
        .lines()
        .skip_while(|l| !l.starts_with("|---"))
        .skip(1)
        .take_while(|l| l.starts_with('|'))
        .count();
    assert_eq!(rows, 13 * 2, "one row per configuration and range");
    for n in [10, 36] {
        let m = Model::new(Params {
            N_balls: n,
            exc_F0: 6000.0,
            rel_tol: 1e-5,
            ..Params::default()
        })
        .unwrap();
        let f = m.derived().f_nat;
        let row = format!(
            "| F0 = 6000 N, N = {n} | {:.1} | {:.1} | {:.1} | {:.1} | {:.1} | {:.1} |",
            f[0], f[1], f[2], f[3], f[4], f[4]
        );
        assert!(text.contains(&row), "missing row {row}");
    }
    // The verdict sections are all there.
    for claim in [
        "number of balls",
        "preload can improve",
        "Excitation amplitude enhances",
        "deflection angle enhances",
        "Jump discontinuity",
        "chaotic motion",
    ] {
        assert!(text.contains(claim), "report lacks the claim `{claim}`");
    }
}
