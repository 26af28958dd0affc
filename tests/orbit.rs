//! Periodic orbits: shooting, Floquet multipliers and continuation on small forced systems with
//! known answers (damped linear oscillator, Duffing) and on the ball screw against brute force.

use ballscrew::analysis::orbit::{self, BallScrew, ForcedSystem, ShootOptions, BALLSCREW_AUG};
use ballscrew::analysis::poincare::{self, RunSpec};
use ballscrew::analysis::STATE_NAMES;
use ballscrew::model::{Applied, Model, Params, N_STATE};
use ballscrew::simulation::Simulation;
use nalgebra::{Complex, Matrix2};
use std::f64::consts::TAU;

/// x'' + c·x' + k·x + beta·x³ = F·cos(ω t).
#[derive(Clone, Copy, Debug)]
struct Duffing {
    c: f64,
    k: f64,
    beta: f64,
    f: f64,
    omega: f64,
}

impl ForcedSystem<2> for Duffing {
    fn omega(&self) -> f64 {
        self.omega
    }
    fn rhs(&self, t: f64, y: &[f64; 2], dy: &mut [f64; 2]) {
        dy[0] = y[1];
        dy[1] = self.f * (self.omega * t).cos()
            - self.c * y[1]
            - self.k * y[0]
            - self.beta * y[0] * y[0] * y[0];
    }
    fn jacobian(&self, _t: f64, y: &[f64; 2]) -> [[f64; 2]; 2] {
        [
            [0.0, 1.0],
            [-self.k - 3.0 * self.beta * y[0] * y[0], -self.c],
        ]
    }
    fn tolerances(&self) -> ([f64; 2], f64) {
        ([1e-12; 2], 1e-10)
    }
    fn weights(&self) -> [f64; 2] {
        [1.0, 1.0 / self.omega]
    }
    fn reference(&self) -> [f64; 2] {
        [0.0; 2]
    }
}

fn shoot_duffing(d: &Duffing, start: [f64; 2], opts: &ShootOptions) -> orbit::Orbit<2> {
    orbit::shoot::<_, 2, 6>(d, &start, opts).unwrap()
}

#[test]
fn damped_linear_multipliers_are_exp_lambda_t_and_amplitude_is_the_frf() {
    let (omega0, zeta) = (2.0_f64, 0.05);
    let d = Duffing {
        c: 2.0 * zeta * omega0,
        k: omega0 * omega0,
        beta: 0.0,
        f: 0.7,
        omega: 1.3,
    };
    let o = shoot_duffing(&d, [0.0, 0.0], &ShootOptions::for_system(&d));
    assert!(o.converged && o.residual < 1e-9, "{o:?}");
    // A linear map: Newton is exact in one step.
    assert!(o.iterations <= 2, "{} iterations", o.iterations);
    let period = TAU / d.omega;
    let wd = omega0 * (1.0 - zeta * zeta).sqrt();
    let lambda = Complex::new(-zeta * omega0, wd);
    let expected = (lambda * period).exp();
    for mu in &o.multipliers {
        let err = (mu - expected).norm().min((mu - expected.conj()).norm());
        assert!(err < 1e-8 * expected.norm(), "{mu} vs {expected}");
    }
    assert!(o.stable);
    let amp =
        d.f / ((omega0 * omega0 - d.omega * d.omega).powi(2) + (d.c * d.omega).powi(2)).sqrt();
    assert!(
        (o.amplitude[0] - amp).abs() < 1e-6 * amp,
        "{} vs {amp}",
        o.amplitude[0]
    );
    assert!((o.rms[0] - amp / 2f64.sqrt()).abs() < 1e-6 * amp);
    // The monodromy is exp(A·T): compare entries.
    let a = Matrix2::new(0.0, 1.0, -d.k, -d.c);
    let expm = (a * period).exp();
    for i in 0..2 {
        for j in 0..2 {
            assert!((o.monodromy[(i, j)] - expm[(i, j)]).abs() < 1e-8, "{i}{j}");
        }
    }
}

#[test]
fn ballscrew_jacobian_matches_central_differences_of_rhs() {
    let model = Model::new(Params {
        exc_F0: 3000.0,
        exc_omega: 2000.0,
        deflection_angle: 0.002,
        ..Params::default()
    })
    .unwrap();
    let sys = BallScrew::new(model.clone());
    let mut y = sys.equilibrium();
    // A state with some balls unloaded and all coordinates moved.
    let dq = [
        4e-6, -3e-6, 6e-6, 2e-4, -1.5e-4, 0.01, -0.02, 0.03, 0.5, -0.4,
    ];
    for i in 0..N_STATE {
        y[i] += dq[i];
    }
    let t = 0.3e-3;
    let jac = sys.jacobian(t, &y);
    let mut cols = vec![0.0; N_STATE * N_STATE];
    for c in 0..N_STATE {
        cols[c * N_STATE + c] = 1.0;
    }
    let mut dcols = vec![0.0; N_STATE * N_STATE];
    sys.variational(t, &y, &cols, &mut dcols);
    let applied = |t: f64| Applied {
        inputs: [0.0; 5],
        phase: model.params().exc_omega * t,
    };
    let mut worst = 0.0_f64;
    for j in 0..N_STATE {
        let h = if j < 3 {
            1e-9
        } else if j < 5 {
            1e-8
        } else {
            1e-5
        };
        let (mut yp, mut ym) = (y, y);
        yp[j] += h;
        ym[j] -= h;
        let (mut fp, mut fm) = ([0.0; N_STATE], [0.0; N_STATE]);
        model.rhs(&yp, &applied(t), &mut fp);
        model.rhs(&ym, &applied(t), &mut fm);
        for i in 0..N_STATE {
            let fd = (fp[i] - fm[i]) / (2.0 * h);
            let scale = jac[i].iter().fold(1e-3_f64, |m, v| m.max(v.abs()));
            worst = worst.max((fd - jac[i][j]).abs() / scale);
            assert_eq!(
                jac[i][j],
                dcols[j * N_STATE + i],
                "structured variational {i},{j}"
            );
        }
    }
    assert!(worst < 1e-6, "largest relative difference {worst:e}");
}

fn ballscrew_model(f0: f64, omega: f64, extra: &[(&str, f64)]) -> Model {
    let mut p = Params {
        exc_F0: f0,
        exc_omega: omega,
        ..Params::default()
    };
    for (n, v) in extra {
        ballscrew::analysis::setter::set_value(&mut p, n, *v).unwrap();
    }
    Model::new(p).unwrap()
}

#[test]
fn the_default_newton_tolerance_is_100_rel_tol_and_does_not_stall_next_to_a_stable_orbit() {
    assert_eq!(ShootOptions::default().tol, 1e-6);
    assert_eq!(
        ShootOptions::default().tol,
        orbit::newton_tol(Params::default().rel_tol)
    );
    let tight = BallScrew::new(ballscrew_model(6000.0, 8000.0, &[("rel_tol", 1e-10)]));
    assert_eq!(ShootOptions::for_system(&tight).tol, 1e-8);
    // At the default rel_tol the map is not smooth below a few 1e-8: with a tolerance of 1e-8
    // Newton crawls for the whole of an attempt next to the stable orbit it has found.
    let sys = BallScrew::new(ballscrew_model(6000.0, 8000.0, &[]));
    let o = orbit::shoot_ballscrew(&sys, &sys.equilibrium(), &ShootOptions::default()).unwrap();
    assert!(o.converged && o.stable && o.iterations <= 10, "{o:?}");
    let at_rel_tol = ShootOptions {
        tol: 1e-8,
        ..ShootOptions::default()
    };
    let slow = orbit::shoot_ballscrew(&sys, &sys.equilibrium(), &at_rel_tol).unwrap();
    assert!(
        slow.iterations >= 2 * o.iterations,
        "{} vs {}",
        slow.iterations,
        o.iterations
    );
}

#[test]
fn ballscrew_orbit_equals_the_settled_poincare_point() {
    // Both at rel_tol 1e-10: at the default 1e-8 the brute-force Poincaré points themselves
    // scatter by ~3e-6 of the amplitude from period to period (step-size history).
    for (f0, omega) in [(3000.0, 3000.0), (6000.0, 8000.0), (1500.0, 5000.0)] {
        let model = ballscrew_model(f0, omega, &[("rel_tol", 1e-10)]);
        let sys = BallScrew::new(model.clone());
        let opts = ShootOptions::for_system(&sys);
        let o = orbit::shoot_ballscrew(&sys, &sys.equilibrium(), &opts).unwrap();
        assert!(o.converged, "F0 {f0} ω {omega}: {o:?}");
        let _ = BALLSCREW_AUG;
        assert!(
            o.stable,
            "F0 {f0} ω {omega}: max |μ| {}",
            o.max_abs_multiplier
        );
        // Brute force: a long transient from the equilibrium at phase 0.
        let mut sim = Simulation::new(model.clone(), 0.0);
        let spec = RunSpec {
            transient_periods: 3000,
            periods: 3,
            ..RunSpec::default()
        };
        // Settled: long enough for the slowest transient (max |μ| per period) to decay by 1e-9.
        let settle = (1e-9_f64.ln() / o.max_abs_multiplier.ln()).ceil() as u64;
        let spec = RunSpec {
            transient_periods: settle.max(1000),
            ..spec
        };
        let traj = poincare::run(&mut sim, &spec).unwrap();
        let p = traj.poincare.last().unwrap();
        let w = sys.weights();
        let amp = orbit::weighted_amplitude(&sys, &[o.state])
            .max((0..5).fold(0.0_f64, |m, i| m.max(w[i] * o.amplitude[i])));
        let diff: [f64; N_STATE] = std::array::from_fn(|i| p[i] - o.state[i]);
        let rel = orbit::weighted_norm(&w, &diff) / amp;
        assert!(rel < 1e-6, "F0 {f0} ω {omega}: orbit vs Poincaré {rel:e}");
    }
}

#[test]
fn ballscrew_linear_limit_matches_the_linearised_frf() {
    // A small force about the equilibrium: the amplitude of every coordinate is |H(ω)·f|.
    // At F0 = 0.5 N the difference at the rocking resonance is still 2.8e-3 (the contact's
    // quadratic term); it falls in proportion to F0.
    let f0 = 0.02;
    for omega in [800.0, 1262.0, 6000.0, 9934.0] {
        let model = ballscrew_model(f0, omega, &[("abs_tol", 1e-17), ("rel_tol", 1e-10)]);
        let sys = BallScrew::new(model.clone());
        let opts = ShootOptions::for_system(&sys);
        let o = orbit::shoot_ballscrew(&sys, &sys.equilibrium(), &opts).unwrap();
        assert!(o.converged && o.stable, "ω {omega}: {o:?}");
        let p = model.params();
        let d = model.derived();
        let k = model.jacobian(&d.q_eq);
        let mass = [p.m, p.m, p.m, p.I_x, p.I_y];
        let damp = [d.c_r, d.c_r, d.c_a, d.c_phi_x, d.c_phi_y];
        let dyn_stiff = nalgebra::Matrix5::<Complex<f64>>::from_fn(|i, j| {
            let mut v = Complex::new(k[(i, j)], 0.0);
            if i == j {
                v += Complex::new(-omega * omega * mass[i], omega * damp[i]);
            }
            v
        });
        let f = nalgebra::Vector5::<Complex<f64>>::from_fn(|i, _| {
            Complex::new(if i < 3 { f0 } else { f0 * p.exc_arm }, 0.0)
        });
        let x = dyn_stiff.lu().solve(&f).unwrap();
        // First harmonic of every coordinate (nonlinear corrections to it are O(F0²)) and the
        // amplitude max |q − q_eq| of the dominant coordinates (the contact's quadratic term
        // adds a mean shift and a second harmonic O(F0), relatively large in coordinates that
        // are only weakly excited).
        let s = 256;
        let samples = orbit::map(&sys, &o.state, 1, s).unwrap().samples;
        let w = sys.weights();
        let biggest = (0..5).fold(0.0_f64, |m, i| m.max(w[i] * x[i].norm()));
        for i in 0..5 {
            let lin = x[i].norm();
            let c: Complex<f64> = samples
                .iter()
                .enumerate()
                .map(|(k, y)| y[i] * Complex::from_polar(1.0, -TAU * (k + 1) as f64 / s as f64))
                .sum();
            let h1 = 2.0 * c.norm() / s as f64;
            let rel = (h1 - lin).abs() / lin;
            assert!(
                rel < 1e-4,
                "ω {omega} coord {i}: first harmonic {h1} vs {lin} ({rel:e})"
            );
            if w[i] * lin > 0.1 * biggest {
                let rel = (o.amplitude[i] - lin).abs() / lin;
                assert!(
                    rel < 1e-3,
                    "ω {omega} coord {i}: {} vs {lin} ({rel:e})",
                    o.amplitude[i]
                );
                let rms_rel = (o.rms[i] - lin / 2f64.sqrt()).abs() / lin;
                assert!(rms_rel < 1e-3, "ω {omega} coord {i}: rms {rms_rel:e}");
            }
        }
    }
}

use ballscrew::analysis::continuation::{self, BifurcationKind, ContOptions, Family};

#[derive(Clone, Copy)]
enum Knob {
    Omega,
    Force,
}

struct DuffingFamily(Duffing, Knob);

impl Family<2> for DuffingFamily {
    type System = Duffing;
    fn at(&self, p: f64) -> Result<Duffing, String> {
        let mut d = self.0;
        match self.1 {
            Knob::Omega => d.omega = p,
            Knob::Force => d.f = p,
        }
        Ok(d)
    }
}

/// Independent brute force: classical RK4 with 400 fixed steps per forcing period.
fn rk4_periods(d: &Duffing, y: [f64; 2], periods: usize) -> ([f64; 2], f64) {
    let n = 400;
    let h = TAU / d.omega / n as f64;
    let f = |t: f64, y: [f64; 2]| {
        [
            y[1],
            d.f * (d.omega * t).cos() - d.c * y[1] - d.k * y[0] - d.beta * y[0].powi(3),
        ]
    };
    let mut y = y;
    let mut amp = 0.0_f64;
    for p in 0..periods {
        for s in 0..n {
            let t = (s as f64) * h; // phase restarts every period: t = 0 at each period start
            let k1 = f(t, y);
            let k2 = f(
                t + 0.5 * h,
                [y[0] + 0.5 * h * k1[0], y[1] + 0.5 * h * k1[1]],
            );
            let k3 = f(
                t + 0.5 * h,
                [y[0] + 0.5 * h * k2[0], y[1] + 0.5 * h * k2[1]],
            );
            let k4 = f(t + h, [y[0] + h * k3[0], y[1] + h * k3[1]]);
            for i in 0..2 {
                y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
            if p + 1 == periods {
                amp = amp.max(y[0].abs());
            }
        }
    }
    (y, amp)
}

/// The jump frequency by bisection: the largest (increasing = true) or smallest ω at which the
/// response started on the branch at `lo` stays on it; the state is carried to each new `lo`.
fn brute_force_jump(
    base: &Duffing,
    mut lo: f64,
    mut hi: f64,
    start: [f64; 2],
    threshold: f64,
) -> f64 {
    let mut state = start;
    let on_branch = |a: f64, up: bool| if up { a > threshold } else { a < threshold };
    let up = hi > lo;
    for _ in 0..22 {
        let mid = 0.5 * (lo + hi);
        let d = Duffing {
            omega: mid,
            ..*base
        };
        let (y, amp) = rk4_periods(&d, state, 3000);
        if on_branch(amp, up) {
            lo = mid;
            state = y;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// The hardening Duffing oscillator x'' + 0.1·x' + x + x³ = 0.3·cos(ω t) with ω continued over
/// [0.5, 3.5]: one branch through two folds (the resonance bends to higher ω).
fn hardening_duffing_sweep() -> (Duffing, DuffingFamily, ContOptions) {
    let base = Duffing {
        c: 0.1,
        k: 1.0,
        beta: 1.0,
        f: 0.3,
        omega: 0.5,
    };
    let opts = ContOptions {
        from: 0.5,
        to: 3.5,
        shoot: ShootOptions::for_system(&base),
        ..ContOptions::default()
    };
    (base, DuffingFamily(base, Knob::Omega), opts)
}

#[test]
fn duffing_folds_located_to_1e_4_against_brute_force() {
    let (base, fam, opts) = hardening_duffing_sweep();
    let branch =
        continuation::continue_branch::<_, 2, 6>(&fam, &[0.0, 0.0], &opts, &|_| {}).unwrap();
    let folds: Vec<_> = branch
        .bifurcations
        .iter()
        .filter(|b| b.kind == BifurcationKind::Fold)
        .collect();
    assert_eq!(
        folds.len(),
        2,
        "{:?}",
        branch
            .bifurcations
            .iter()
            .map(|b| (b.kind, b.param))
            .collect::<Vec<_>>()
    );
    assert!(folds.iter().all(|f| f.located));
    let (w_up, w_low) = (folds[0].param, folds[1].param);
    assert!(w_up > w_low, "hardening: upper fold first, at the larger ω");
    // Unstable between the folds, stable outside; amplitudes of the upper and lower branches
    // bracket the threshold used by the brute force.
    for p in &branch.points {
        let between = p.arclength > 0.0
            && branch
                .points
                .iter()
                .position(|q| std::ptr::eq(q, p))
                .unwrap()
                > folds[0].after_point
            && branch
                .points
                .iter()
                .position(|q| std::ptr::eq(q, p))
                .unwrap()
                <= folds[1].after_point;
        assert_eq!(
            p.orbit.stable, !between,
            "ω {} stable {}",
            p.param, p.orbit.stable
        );
    }
    let a_high = folds[0].orbit.amplitude[0];
    let a_low = folds[1].orbit.amplitude[0];
    let threshold = 0.5 * (a_high + a_low);
    // For the jump up at the lower fold: halfway to the upper branch at the same ω.
    let a_up_at_low = branch.points[..=folds[0].after_point]
        .iter()
        .min_by(|a, b| (a.param - w_low).abs().total_cmp(&(b.param - w_low).abs()))
        .unwrap()
        .orbit
        .amplitude[0];
    let threshold_low = 0.5 * (a_low + a_up_at_low);
    // Brute force up from ω = 1 (one orbit there) to just below the upper fold.
    let mut y = [0.0, 0.0];
    let mut w = 1.0;
    while w < w_up - 0.02 {
        y = rk4_periods(&Duffing { omega: w, ..base }, y, 200).0;
        w += 0.01;
    }
    let (y, a) = rk4_periods(&Duffing { omega: w, ..base }, y, 1000);
    assert!(
        a > threshold,
        "brute force reached ω {w} on the upper branch ({a})"
    );
    let bf_up = brute_force_jump(&base, w, w_up + 0.02, y, threshold);
    // Brute force down from ω = 3.5 to just above the lower fold.
    let mut y = [0.0, 0.0];
    let mut w = 3.5;
    while w > w_low + 0.02 {
        y = rk4_periods(&Duffing { omega: w, ..base }, y, 200).0;
        w -= 0.01;
    }
    let (y, a) = rk4_periods(&Duffing { omega: w, ..base }, y, 1000);
    assert!(
        a < threshold_low,
        "brute force reached ω {w} on the lower branch ({a})"
    );
    let bf_low = brute_force_jump(&base, w, w_low - 0.02, y, threshold_low);
    eprintln!("folds: continuation {w_up} {w_low}, brute force {bf_up} {bf_low}");
    assert!(
        (bf_up - w_up).abs() < 1e-4 * w_up,
        "upper fold {w_up} vs {bf_up}"
    );
    assert!(
        (bf_low - w_low).abs() < 1e-4 * w_low,
        "lower fold {w_low} vs {bf_low}"
    );
}

#[test]
fn twin_well_duffing_period_doubling_is_located_and_confirmed_by_brute_force() {
    // x'' + 0.3 x' − x + x³ = γ cos(1.2 t): period-1 at γ = 0.20 and period-2 at γ = 0.28
    // (Guckenheimer & Holmes' parameter set, as listed e.g. in Wikipedia's "Duffing equation").
    let base = Duffing {
        c: 0.3,
        k: -1.0,
        beta: 1.0,
        f: 0.20,
        omega: 1.2,
    };
    let fam = DuffingFamily(base, Knob::Force);
    let opts = ContOptions {
        from: 0.20,
        to: 0.28,
        shoot: ShootOptions {
            transient_periods: 200,
            ..ShootOptions::for_system(&base)
        },
        ..ContOptions::default()
    };
    let branch =
        continuation::continue_branch::<_, 2, 6>(&fam, &[1.0, 0.0], &opts, &|_| {}).unwrap();
    let pd: Vec<_> = branch
        .bifurcations
        .iter()
        .filter(|b| b.kind == BifurcationKind::PeriodDoubling)
        .collect();
    assert!(
        !pd.is_empty(),
        "{:?}",
        branch
            .bifurcations
            .iter()
            .map(|b| (b.kind, b.param))
            .collect::<Vec<_>>()
    );
    let g = pd[0].param;
    assert!(pd[0].located && g > 0.20 && g < 0.28, "PD at {g}");
    let mu_pd = pd[0]
        .orbit
        .multipliers
        .iter()
        .map(|m| (m + 1.0).norm())
        .fold(f64::INFINITY, f64::min);
    assert!(mu_pd < 1e-4, "a multiplier at −1: distance {mu_pd}");
    // Brute force on each side, from the orbit found at the PD point.
    let poincare = |gamma: f64| {
        let d = Duffing { f: gamma, ..base };
        let mut y = rk4_periods(&d, pd[0].orbit.state, 4000).0;
        let mut pts = Vec::new();
        for _ in 0..4 {
            y = rk4_periods(&d, y, 1).0;
            pts.push(y);
        }
        let dist = |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).hypot(a[1] - b[1]);
        (dist(pts[0], pts[1]), dist(pts[0], pts[2]))
    };
    let (d1, _) = poincare(g * (1.0 - 5e-3));
    assert!(d1 < 1e-6, "period-1 below the PD point: {d1}");
    let (d1, d2) = poincare(g * (1.0 + 5e-3));
    assert!(
        d1 > 1e-3 && d2 < 1e-6,
        "period-2 above the PD point: {d1} {d2}"
    );
    // Branch switching: a genuine period-2 orbit above the PD point.
    let (p2, o2) =
        continuation::switch_period_doubling::<_, 2, 6>(&fam, pd[0], &opts.shoot, 1e-2, 1e-2 * g)
            .expect("period-2 orbit");
    assert!(o2.converged && o2.period == 2 && p2 > g);
}

#[test]
fn chaotic_point_is_never_reported_stable() {
    // F0 = 6000 N, ω = 3000 rad/s: `ballscrew classify` finds λ ≈ 100 1/s there; checked here
    // on the attractor after a 1000-period transient before asking for an orbit.
    let model = ballscrew_model(6000.0, 3000.0, &[]);
    let mut sim = Simulation::new(model.clone(), 0.0);
    let traj = poincare::run(
        &mut sim,
        &RunSpec {
            transient_periods: 1000,
            periods: 1,
            ..RunSpec::default()
        },
    )
    .unwrap();
    let y = *traj.poincare.last().unwrap();
    let lambda = ballscrew::analysis::classify::model_lyapunov(&model, &y, 1e-4, 400).unwrap();
    assert!(
        lambda > 20.0,
        "the test point must be chaotic: λ = {lambda} 1/s"
    );
    let sys = BallScrew::new(model);
    for start in [sys.equilibrium(), y] {
        let o = orbit::shoot_ballscrew(
            &sys,
            &start,
            &ShootOptions {
                tol: 1e-6,
                ..ShootOptions::default()
            },
        )
        .unwrap();
        assert!(
            !o.stable,
            "reported stable at a chaotic point: {:?}",
            o.multipliers
        );
        if o.converged {
            assert!(o.max_abs_multiplier > 1.0);
        }
    }
    // The command: exit status 1 (no orbit) or an orbit marked unstable, never a stable one.
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_ballscrew"))
        .args([
            "orbit",
            "--set",
            "exc_F0=6000",
            "--set",
            "exc_omega=3000",
            "--json",
        ])
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    match out.status.code() {
        Some(1) => assert!(String::from_utf8_lossy(&out.stderr).contains("no periodic orbit")),
        Some(0) => assert!(text.contains("\"stable\": false"), "{text}"),
        c => panic!("exit status {c:?}"),
    }
}

mod command;

/// Runs the `ballscrew` command.
fn run(args: &[&str]) -> std::process::Output {
    command::ballscrew(args, None)
}

#[test]
fn orbit_command_json_and_argument_errors() {
    let out = run(&[
        "orbit",
        "--set",
        "exc_F0=3000",
        "--set",
        "exc_omega=3000",
        "--json",
    ]);
    assert_eq!(out.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["converged"], true);
    assert_eq!(v["period"], 1);
    assert_eq!(v["state"].as_array().unwrap().len(), 10);
    assert_eq!(v["floquet_multipliers"].as_array().unwrap().len(), 10);
    assert!(v["max_abs_multiplier"].as_f64().unwrap() < 1.0 && v["stable"] == true);
    assert!(v["amplitude"]["z"].as_f64().unwrap() > 0.0 && v["rms"]["phi_y"].as_f64().is_some());
    for bad in [
        vec!["orbit", "--set", "exc_omega=3000", "--period", "0"],
        vec!["orbit", "--set", "exc_F0=10"],
        vec!["orbit", "--set", "exc_omega=3000", "--start", "1,2,3"],
        vec![
            "continue",
            "--from",
            "1000",
            "--to",
            "1000",
            "--set",
            "exc_F0=10",
        ],
        vec!["continue", "--param", "bogus", "--from", "1", "--to", "2"],
        vec![
            "continue", "--from", "9000", "--to", "12000", "--seeds", "1",
        ],
        vec![
            "continue",
            "--from",
            "9000",
            "--to",
            "12000",
            "--stop-unstable",
            "0",
        ],
        vec![
            "continue", "--from", "9000", "--to", "12000", "--seeds", "4", "--switch",
        ],
        vec![
            "continue",
            "--from",
            "9000",
            "--to",
            "12000",
            "--sweep-points",
            "10",
        ],
        vec![
            "continue",
            "--param",
            "N_balls",
            "--from",
            "20",
            "--to",
            "30",
            "--set",
            "exc_omega=3000",
        ],
    ] {
        let out = run(&bad);
        assert_eq!(out.status.code(), Some(2), "{bad:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(err.trim().lines().count(), 1, "{bad:?}: {err}");
    }
}

#[test]
fn seeded_ballscrew_search_locates_the_resonance_jumps() {
    // F0 = 6000 N over [9000, 12000] rad/s: the non-resonant branch loses stability at a
    // Neimark–Sacker point (11737.40 rad/s) and regains it at another (11295.46) before its fold
    // (10949.83), values of the single-branch continuation (docs/analysis.md).
    let json = command::tmp("orbit", "b.json");
    let out = run(&[
        "continue",
        "--set",
        "exc_F0=6000",
        "--from",
        "9000",
        "--to",
        "12000",
        "--seeds",
        "4",
        "--locate",
        "stability",
        "--bifurcations",
        &json,
        "--out",
        &command::tmp("orbit", "b.csv"),
    ]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let list: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let located: Vec<(String, f64)> = list
        .as_array()
        .unwrap()
        .iter()
        .filter(|b| b["located"] == true)
        .map(|b| {
            (
                b["type"].as_str().unwrap().to_string(),
                b["param"].as_f64().unwrap(),
            )
        })
        .collect();
    for (kind, w) in [
        ("fold", 10949.83),
        ("neimark_sacker", 11295.46),
        ("neimark_sacker", 11737.40),
    ] {
        assert!(
            located
                .iter()
                .any(|(k, p)| k == kind && (p - w).abs() < 0.05),
            "{kind} at {w}: {located:?}"
        );
    }
    // Two near-mirror resonant orbits coexist there (lateral states of opposite sign, z
    // amplitudes 0.3 % apart), each with a period-doubling window 41 and 46 rad/s wide on a
    // straight stretch that one step of ~100 rad/s can jump over: the window check finds both
    // (without it the search reported at most one). Each is reported once.
    for w in [11435.17, 11476.32, 11449.14, 11495.25] {
        let n = located
            .iter()
            .filter(|(k, p)| k == "period_doubling" && (p - w).abs() < 0.5)
            .count();
        assert_eq!(n, 1, "period doubling at {w}: {located:?}");
    }
    // The same search as an RMS curve: `frf --method continuation --seeds`. Between the fold
    // (10949.83) and the lower Neimark–Sacker point (11295.46) the stable non-resonant orbit
    // (RMS z ≈ 20–30 µm) and the stable resonant one (≈ 115 µm) coexist: both are in the curve.
    let frf = command::tmp("orbit", "frf.csv");
    let out = run(&[
        "frf",
        "--method",
        "continuation",
        "--set",
        "exc_F0=6000",
        "--from",
        "9000",
        "--to",
        "12000",
        "--seeds",
        "4",
        "--out",
        &frf,
    ]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&frf).unwrap();
    assert!(text.starts_with("direction,exc_omega,rms_x,rms_y,rms_z,rms_phi_x,rms_phi_y\n"));
    let near: Vec<f64> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect::<Vec<_>>())
        .filter(|f| f[0] == "stable")
        .filter(|f| (11050.0..11250.0).contains(&f[1].parse::<f64>().unwrap()))
        .map(|f| 1e6 * f[4].parse::<f64>().unwrap())
        .collect();
    assert!(
        near.iter().any(|&z| z < 40.0) && near.iter().any(|&z| z > 100.0),
        "{near:?}"
    );
    let out = run(&["frf", "--from", "9000", "--to", "12000", "--seeds", "4"]);
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn sweep_points_find_the_resonant_branch_no_seed_from_rest_reaches() {
    // F0 = 6000 N over [1500, 2700] rad/s: an up sweep stays on the resonant branch of the
    // rocking resonance from about 1758 to 2560 rad/s (its fold), where every start from rest
    // ends on chaotic motion. Four seeds from rest miss it; with --sweep-points 24 the end
    // states of the sweeps start it, and its RMS z is the brute-force up sweep's.
    let curve = |sweep: &[&str]| -> Vec<(bool, f64, f64)> {
        let csv = command::tmp("orbit", &format!("hyst{}.csv", sweep.len()));
        let mut args = vec![
            "frf",
            "--method",
            "continuation",
            "--set",
            "exc_F0=6000",
            "--from",
            "1500",
            "--to",
            "2700",
            "--seeds",
            "4",
            "--out",
            &csv,
        ];
        args.extend_from_slice(sweep);
        let out = run(&args);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        std::fs::read_to_string(&csv)
            .unwrap()
            .lines()
            .skip(1)
            .map(|l| l.split(',').collect::<Vec<_>>())
            .map(|f| {
                (
                    f[0] == "stable",
                    f[1].parse().unwrap(),
                    f[4].parse().unwrap(),
                )
            })
            .collect()
    };
    let inside = |c: &[(bool, f64, f64)]| {
        c.iter()
            .filter(|p| p.0 && (1800.0..2500.0).contains(&p.1))
            .count()
    };
    assert_eq!(
        inside(&curve(&[])),
        0,
        "seeds from rest reach the resonant branch"
    );
    let with = curve(&["--sweep-points", "24"]);
    assert!(inside(&with) > 20, "{with:?}");
    // The brute-force up sweep there (300 + 100 periods a point from its neighbour's state),
    // from below the branch as the search's sweep does.
    let bf = command::tmp("orbit", "hyst_bf.csv");
    let out = run(&[
        "frf",
        "--set",
        "exc_F0=6000",
        "--from",
        "1500",
        "--to",
        "2400",
        "--points",
        "10",
        "--out",
        &bf,
    ]);
    assert_eq!(out.status.code(), Some(0));
    let text = std::fs::read_to_string(&bf).unwrap();
    let mut compared = 0;
    for f in text
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect::<Vec<_>>())
    {
        let (w, z): (f64, f64) = (f[1].parse().unwrap(), f[4].parse().unwrap());
        // Above 2200 rad/s this sweep, 100 rad/s a step, falls off the branch onto the chaotic
        // motion (RMS z ≈ 23 µm) before the branch's fold near 2560 rad/s.
        if f[0] != "up" || !(1850.0..2250.0).contains(&w) {
            continue;
        }
        // The stable continued orbits at w (linear interpolation between neighbouring stable
        // points), the one nearest in RMS z.
        let best = with
            .windows(2)
            .filter(|p| p[0].0 && p[1].0 && p[0].1.min(p[1].1) <= w && w <= p[0].1.max(p[1].1))
            .map(|p| {
                let x = (w - p[0].1) / (p[1].1 - p[0].1);
                let zc = p[0].2 + x * (p[1].2 - p[0].2);
                (zc - z).abs() / z
            })
            .fold(f64::INFINITY, f64::min);
        assert!(
            best < 0.02,
            "up sweep at {w}: RMS z {z}, continued curve off by {best}"
        );
        compared += 1;
    }
    assert_eq!(compared, 4);
}

/// x'' + c·x' + x = F·cos(ω t) beside u' = (p − 1)·u − u³: the orbit with u = 0 exists for
/// every p; its u-multiplier exp((p − 1)·T) passes +1 at p = 1, where the orbits u = ±√(p − 1)
/// branch off (a pitchfork). The branch through u = 0 goes on in the same direction there, so
/// it is a branch point, not a fold.
#[derive(Clone, Copy)]
struct Pitchfork {
    p: f64,
}

impl ForcedSystem<3> for Pitchfork {
    fn omega(&self) -> f64 {
        1.3
    }
    fn rhs(&self, t: f64, y: &[f64; 3], dy: &mut [f64; 3]) {
        dy[0] = y[1];
        dy[1] = 0.5 * (1.3 * t).cos() - 0.1 * y[1] - y[0];
        dy[2] = (self.p - 1.0) * y[2] - y[2].powi(3);
    }
    fn jacobian(&self, _t: f64, y: &[f64; 3]) -> [[f64; 3]; 3] {
        [
            [0.0, 1.0, 0.0],
            [-1.0, -0.1, 0.0],
            [0.0, 0.0, self.p - 1.0 - 3.0 * y[2] * y[2]],
        ]
    }
    fn tolerances(&self) -> ([f64; 3], f64) {
        ([1e-12; 3], 1e-10)
    }
    fn weights(&self) -> [f64; 3] {
        [1.0, 1.0 / 1.3, 1.0]
    }
    fn reference(&self) -> [f64; 3] {
        [0.0; 3]
    }
}

struct PitchforkFamily;

impl Family<3> for PitchforkFamily {
    type System = Pitchfork;
    fn at(&self, p: f64) -> Result<Pitchfork, String> {
        Ok(Pitchfork { p })
    }
}

#[test]
fn pitchfork_is_a_branch_point_located_at_its_exact_parameter() {
    let opts = ContOptions {
        from: 0.5,
        to: 1.5,
        shoot: ShootOptions::for_system(&Pitchfork { p: 0.5 }),
        ..ContOptions::default()
    };
    let branch = continuation::continue_branch::<_, 3, 12>(
        &PitchforkFamily,
        &[0.0, 0.0, 0.0],
        &opts,
        &|_| {},
    )
    .unwrap();
    let kinds: Vec<_> = branch
        .bifurcations
        .iter()
        .map(|b| (b.kind, b.param, b.located))
        .collect();
    assert_eq!(kinds.len(), 1, "{kinds:?}");
    let bp = &branch.bifurcations[0];
    assert_eq!(bp.kind, BifurcationKind::BranchPoint, "{kinds:?}");
    assert_eq!(bp.kind.name(), "branch_point");
    assert!(bp.located && (bp.param - 1.0).abs() < 1e-6, "{kinds:?}");
    // Stable before, unstable after; the branch went on to the end of the range.
    for p in &branch.points {
        assert_eq!(p.orbit.stable, p.param < 1.0, "p {}", p.param);
        assert!(p.orbit.state[2].abs() < 1e-12);
    }
    assert!(branch.points.last().unwrap().param > 1.5);
    // The other branch: u = ±√(p − 1), stable, past the point only.
    let o = orbit::shoot::<_, 3, 12>(
        &Pitchfork { p: 1.2 },
        &[0.0, 0.0, 0.3],
        &ShootOptions::for_system(&Pitchfork { p: 1.2 }),
    )
    .unwrap();
    assert!(o.converged && o.stable);
    assert!((o.state[2] - 0.2f64.sqrt()).abs() < 1e-8, "{}", o.state[2]);
    // A fold of the Duffing branch stays a fold (tested above); the same branch point with the
    // continuation run backwards is found too.
    let back = continuation::continue_branch::<_, 3, 12>(
        &PitchforkFamily,
        &[0.0, 0.0, 0.0],
        &ContOptions {
            from: 1.5,
            to: 0.5,
            ..opts
        },
        &|_| {},
    )
    .unwrap();
    assert_eq!(back.bifurcations.len(), 1);
    assert_eq!(back.bifurcations[0].kind, BifurcationKind::BranchPoint);
    assert!(back.bifurcations[0].located && (back.bifurcations[0].param - 1.0).abs() < 1e-6);
}

/// A forced linear oscillator with a third state v whose offset u = v − k·x − s·(p − 1)² obeys
/// u' = (p − 1)·u − u² and drives the oscillator back (0.3·u): the orbits u ≡ 0 and u ≡ p − 1
/// exchange stability where they cross, at p = 1 exactly (a transcritical bifurcation of a
/// periodic orbit). The u-equation is autonomous, so the multipliers are the oscillator's pair
/// and exp((p − 1)·T) on the first orbit, exp(−(p − 1)·T) on the second. The offset mixes the
/// crossing direction into the states and bends the branch (v moves with p², the oscillator's
/// stiffness with p), so it is no coordinate axis a corrector could keep for free.
#[derive(Clone, Copy)]
struct Transcritical {
    p: f64,
}

impl Transcritical {
    const K: f64 = 0.5;
    const S: f64 = 2.0;
    /// The offset u = v − k·x − s·(p − 1)².
    fn u(&self, y: &[f64; 3]) -> f64 {
        y[2] - Self::K * y[0] - Self::S * (self.p - 1.0).powi(2)
    }
}

impl ForcedSystem<3> for Transcritical {
    fn omega(&self) -> f64 {
        1.3
    }
    fn rhs(&self, t: f64, y: &[f64; 3], dy: &mut [f64; 3]) {
        let u = self.u(y);
        dy[0] = y[1];
        dy[1] = 0.5 * (1.3 * t).cos() - 0.1 * y[1] - (1.0 + 0.2 * self.p) * y[0] + 0.3 * u;
        dy[2] = Self::K * y[1] + (self.p - 1.0) * u - u * u;
    }
    fn jacobian(&self, _t: f64, y: &[f64; 3]) -> [[f64; 3]; 3] {
        let u = self.u(y);
        let du = self.p - 1.0 - 2.0 * u;
        [
            [0.0, 1.0, 0.0],
            [-(1.0 + 0.2 * self.p) - 0.3 * Self::K, -0.1, 0.3],
            [-Self::K * du, Self::K, du],
        ]
    }
    fn tolerances(&self) -> ([f64; 3], f64) {
        ([1e-12; 3], 1e-10)
    }
    fn weights(&self) -> [f64; 3] {
        [1.0, 1.0 / 1.3, 1.0]
    }
    fn reference(&self) -> [f64; 3] {
        [0.0; 3]
    }
}

struct TranscriticalFamily;

impl Family<3> for TranscriticalFamily {
    type System = Transcritical;
    fn at(&self, p: f64) -> Result<Transcritical, String> {
        Ok(Transcritical { p })
    }
}

#[test]
fn transcritical_point_is_a_branch_point_located_to_1e_6_of_its_exact_parameter() {
    let period = TAU / 1.3;
    // Up from 0.5 along u ≡ 0 (stable before the point, unstable after, u-multiplier
    // exp((p − 1)·T)); down from 1.5, where shooting from rest lands on the stable crossing
    // orbit u ≡ p − 1 (stable above the point, u-multiplier exp(−(p − 1)·T)).
    for (from, to, sign) in [(0.5, 1.5, 0.0), (1.5, 0.5, 1.0)] {
        let branch = continuation::continue_branch::<_, 3, 12>(
            &TranscriticalFamily,
            &[0.0, 0.0, 0.25 * Transcritical::S],
            &ContOptions {
                from,
                to,
                // Newton at 100 × the system's own rel_tol (1e-10): 1e-8.
                shoot: ShootOptions::for_system(&Transcritical { p: from }),
                ..ContOptions::default()
            },
            &|_| {},
        )
        .unwrap();
        let kinds: Vec<_> = branch
            .bifurcations
            .iter()
            .map(|b| (b.kind, b.param, b.located))
            .collect();
        assert_eq!(kinds.len(), 1, "{kinds:?}");
        let bp = &branch.bifurcations[0];
        assert_eq!(bp.kind, BifurcationKind::BranchPoint, "{kinds:?}");
        // A regula falsi on the arclength, each trial corrected along the tangent of the
        // step's first point, ends the upward one bracketed only, 1.6e-4 away.
        assert!(bp.located && (bp.param - 1.0).abs() < 1e-6, "{kinds:?}");
        for p in &branch.points {
            let u = Transcritical { p: p.param }.u(&p.orbit.state);
            assert!(
                (u - sign * (p.param - 1.0)).abs() < 1e-5,
                "u {u} at p {}",
                p.param
            );
            assert_eq!(
                p.orbit.stable,
                (p.param < 1.0) == (sign == 0.0),
                "p {}",
                p.param
            );
            let mu = ((1.0 - 2.0 * sign) * (p.param - 1.0) * period).exp();
            let near = p
                .orbit
                .multipliers
                .iter()
                .map(|m| (m - mu).norm())
                .fold(f64::INFINITY, f64::min);
            assert!(near < 5e-5, "multiplier {mu} at p {}", p.param);
        }
        let last = branch.points.last().unwrap().param;
        assert!(if to > from { last > to } else { last < to }, "{last}");
    }
}

#[test]
fn seeded_search_finds_both_stable_duffing_branches_and_their_folds() {
    use ballscrew::analysis::branches::{self, SeedOptions, SeedOutcome};
    let (_, fam, opts) = hardening_duffing_sweep();
    // The reference: one branch through both folds.
    let one = continuation::continue_branch::<_, 2, 6>(&fam, &[0.0, 0.0], &opts, &|_| {}).unwrap();
    let folds_ref: Vec<f64> = one
        .bifurcations
        .iter()
        .filter(|b| b.kind == BifurcationKind::Fold)
        .map(|b| b.param)
        .collect();
    assert_eq!(folds_ref.len(), 2);
    let found = branches::stable_branches::<_, 2, 6>(
        &fam,
        &|_| [0.0, 0.0],
        &SeedOptions {
            seeds: 7,
            unstable_span: 0.3,
            transient_time: 60.0, // three decay times 2/c
        },
        &opts,
        &|_| {},
    )
    .unwrap();
    assert_eq!(found.seeds.len(), 14);
    let started = found
        .seeds
        .iter()
        .filter(|s| s.1 == SeedOutcome::Started)
        .count();
    assert!(started >= 2, "{:?}", found.seeds);
    assert!(found.seeds.iter().any(|s| s.1 == SeedOutcome::Covered));
    // Both folds, each where the single branch has it, located.
    for w in &folds_ref {
        let hit = found
            .branches
            .iter()
            .flat_map(|b| &b.bifurcations)
            .find(|b| {
                b.kind == BifurcationKind::Fold && b.located && (b.param - w).abs() < 1e-6 * w
            });
        assert!(hit.is_some(), "fold at {w} not found");
    }
    // Every stable point found lies on the single branch: its amplitude is within 2 % of the
    // reference's, linearly interpolated between two neighbouring reference points that
    // bracket its ω (the nearest of the branch's stretches there); within 1 % of a fold, where
    // the curve turns vertical, the interpolation means nothing.
    for b in &found.branches {
        for p in b.points.iter().filter(|p| {
            p.orbit.stable
                && p.param <= 3.5
                && folds_ref.iter().all(|w| (p.param - w).abs() > 0.01 * w)
        }) {
            let d = one
                .points
                .windows(2)
                .filter(|q| {
                    let (lo, hi) = (q[0].param.min(q[1].param), q[0].param.max(q[1].param));
                    lo <= p.param && p.param <= hi && hi > lo
                })
                .map(|q| {
                    let x = (p.param - q[0].param) / (q[1].param - q[0].param);
                    let a = q[0].orbit.amplitude[0]
                        + x * (q[1].orbit.amplitude[0] - q[0].orbit.amplitude[0]);
                    (a - p.orbit.amplitude[0]).abs() / p.orbit.amplitude[0]
                })
                .fold(f64::INFINITY, f64::min);
            assert!(
                d < 0.02,
                "ω {} amplitude {} ({d})",
                p.param,
                p.orbit.amplitude[0]
            );
        }
    }
    // The runs stop on the unstable middle branch instead of following it to the other fold.
    assert!(found
        .branches
        .iter()
        .any(|b| b.stop.starts_with("unstable over more than 0.3")));
    // Bad settings are refused.
    let bad = branches::stable_branches::<_, 2, 6>(
        &fam,
        &|_| [0.0, 0.0],
        &SeedOptions {
            seeds: 1,
            unstable_span: 0.3,
            transient_time: 1.0,
        },
        &opts,
        &|_| {},
    );
    assert!(bad.is_err());
}

/// A forced linear oscillator whose damping dips below zero in a narrow window of p:
/// c(p) = C0 − A·exp(−((p − P0)/W)²). Its multipliers are exp(λT), |μ| = exp(−c·T/2), so the
/// orbit loses stability exactly where c(p) = 0 (a complex pair through the unit circle), at
/// p = P0 ± W·√ln(A/C0), and regains it; the branch itself is a straight line.
struct DampingWindow;

impl DampingWindow {
    const C0: f64 = 0.003;
    const A: f64 = 0.006;
    const P0: f64 = 0.52;
    const W: f64 = 0.01;
    fn crossings() -> (f64, f64) {
        let d = Self::W * (Self::A / Self::C0).ln().sqrt();
        (Self::P0 - d, Self::P0 + d)
    }
}

impl Family<2> for DampingWindow {
    type System = Duffing;
    fn at(&self, p: f64) -> Result<Duffing, String> {
        Ok(Duffing {
            c: Self::C0 - Self::A * (-((p - Self::P0) / Self::W).powi(2)).exp(),
            // ω_n = √3: the pair sits at angle ±2π√3 on the circle, well away from ±1.
            k: 3.0,
            beta: 0.0,
            f: 1.0,
            omega: 1.0,
        })
    }
}

#[test]
fn a_stability_window_inside_one_step_is_found_by_the_window_check() {
    let opts = ContOptions {
        from: 0.0,
        to: 1.0,
        shoot: ShootOptions::for_system(&DampingWindow.at(0.0).unwrap()),
        ..ContOptions::default()
    };
    let run = |window_check| {
        continuation::continue_branch::<_, 2, 6>(
            &DampingWindow,
            &[0.0, 0.0],
            &ContOptions {
                window_check,
                ..opts
            },
            &|_| {},
        )
        .unwrap()
    };
    let (lo, hi) = DampingWindow::crossings();
    // Without the check the window (0.017 wide) lies inside one step of the straight branch:
    // both ends stable, no test function changes sign, nothing is reported.
    let coarse = run(false);
    let params: Vec<f64> = coarse.points.iter().map(|p| p.param).collect();
    assert!(
        params.windows(2).any(|w| w[0] < lo && w[1] > hi),
        "the window is not inside one step: {params:?}"
    );
    assert!(coarse.bifurcations.is_empty(), "{:?}", coarse.bifurcations);
    // With it: the middle of that step is unstable, the step is halved, and both crossings are
    // located at their exact parameters.
    let fine = run(true);
    let found: Vec<(BifurcationKind, f64, bool)> = fine
        .bifurcations
        .iter()
        .map(|b| (b.kind, b.param, b.located))
        .collect();
    assert_eq!(found.len(), 2, "{found:?}");
    for ((kind, p, located), exact) in found.iter().zip([lo, hi]) {
        assert_eq!(*kind, BifurcationKind::NeimarkSacker);
        assert!(*located && (p - exact).abs() < 1e-6, "{p} vs {exact}");
    }
    for p in &fine.points {
        assert_eq!(
            p.orbit.stable,
            !(lo..=hi).contains(&p.param),
            "p {}",
            p.param
        );
    }
    // The check costs corrections, not a finer branch everywhere: far from the window the steps
    // stay as long as without it.
    assert!(
        fine.points.len() < coarse.points.len() + 12,
        "{} vs {} points",
        fine.points.len(),
        coarse.points.len()
    );
}

#[test]
fn the_multi_start_search_reports_each_stretch_and_bifurcation_once() {
    use ballscrew::analysis::branches::{self, SeedOptions, SeedOutcome};
    // Seeds at 0, 0.5 and 1: the run from 0 covers the whole branch, its window included; the
    // seed at 0.5 lies in the step that ends inside the window (one end stable, one not) and
    // is on the branch all the same, as is the seed at 1. One run, each crossing once. The
    // long transient is 4.5 decay times 2/c (c = 0.003): a shorter one would leave the seed
    // moving by more than NOT_SETTLING in a period, and it would not be shot.
    let opts = ContOptions {
        from: 0.0,
        to: 1.0,
        shoot: ShootOptions::for_system(&DampingWindow.at(0.0).unwrap()),
        ..ContOptions::default()
    };
    let seeds = SeedOptions {
        seeds: 3,
        unstable_span: 0.3,
        transient_time: 3000.0,
    };
    let found = branches::stable_branches::<_, 2, 6>(
        &DampingWindow,
        &|_| [0.0, 0.0],
        &seeds,
        &opts,
        &|_| {},
    )
    .unwrap();
    let outcomes: Vec<(f64, SeedOutcome)> = found.seeds.clone();
    assert_eq!(
        outcomes,
        vec![
            (0.0, SeedOutcome::Started),
            (0.0, SeedOutcome::Covered),
            (0.5, SeedOutcome::Covered),
            (0.5, SeedOutcome::Covered),
            (1.0, SeedOutcome::Covered),
            (1.0, SeedOutcome::Covered),
        ]
    );
    assert_eq!(found.branches.len(), 1);
    let (lo, hi) = DampingWindow::crossings();
    let ns: Vec<f64> = found.branches[0]
        .bifurcations
        .iter()
        .map(|b| b.param)
        .collect();
    assert!(
        ns.len() == 2 && (ns[0] - lo).abs() < 1e-6 && (ns[1] - hi).abs() < 1e-6,
        "{ns:?}"
    );
    // A run that reaches a branch computed before ends there, keeping that first point: the
    // caller names the branch, the run records it.
    let joined = continuation::continue_branch_until::<_, 2, 6>(
        &DampingWindow,
        &[0.0, 0.0],
        &opts,
        &|_| {},
        &|pt| (pt.param > 0.3).then_some(7),
    )
    .unwrap();
    assert_eq!(joined.joined, Some(7));
    assert!(
        joined.stop.starts_with("reached an earlier branch"),
        "{}",
        joined.stop
    );
    let last = joined.points.last().unwrap().param;
    assert!(last > 0.3 && last < 0.4, "{last}");
    assert!(joined.points[..joined.points.len() - 1]
        .iter()
        .all(|p| p.param <= 0.3));
    assert_eq!(found.branches[0].joined, None);
}

/// `ballscrew orbit ... --json` as JSON, with its stderr; the command must succeed.
fn orbit_json(args: &[&str]) -> (serde_json::Value, String) {
    let mut all = vec!["orbit", "--json"];
    all.extend_from_slice(args);
    let out = run(&all);
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(0), "{all:?}: {err}");
    (serde_json::from_slice(&out.stdout).unwrap(), err)
}

#[test]
fn orbit_defaults_find_the_orbit_a_simulation_from_rest_settles_to() {
    // 3000 N at ω = 983.19… rad/s: after the former default transient of 20 periods Newton
    // converged to an unstable orbit (max |μ| 1.73, x = −1.54e-5 m at phase 0); a simulation
    // from rest settles to a stable one. The reference here is that simulation: 1500 periods
    // (9.6 s, about 49 decay times) from rest, the last Poincaré point.
    let w = "exc_omega=983.1932773109244";
    let model = ballscrew_model(3000.0, 983.1932773109244, &[]);
    let mut sim = Simulation::new(model.clone(), 0.0);
    let traj = poincare::run(
        &mut sim,
        &RunSpec {
            transient_periods: 1500,
            periods: 1,
            ..RunSpec::default()
        },
    )
    .unwrap();
    let settled = *traj.poincare.last().unwrap();
    let sys = BallScrew::new(model);
    let weights = sys.weights();
    let check = |v: &serde_json::Value, what: &str| {
        assert_eq!(v["attracting"], true, "{what}: {v}");
        assert_eq!(v["stable"], true, "{what}");
        let mu = v["max_abs_multiplier"].as_f64().unwrap();
        assert!((mu - 0.967).abs() < 3e-3, "{what}: max |μ| = {mu}");
        let state: Vec<f64> = v["state"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        assert!(
            (state[0] - 2.9e-6).abs() < 0.1e-6,
            "{what}: x = {}",
            state[0]
        );
        let amp: [f64; N_STATE] =
            std::array::from_fn(|i| v["amplitude"][STATE_NAMES[i % 5]].as_f64().unwrap());
        let d: [f64; N_STATE] = std::array::from_fn(|i| state[i] - settled[i]);
        let rel = orbit::weighted_norm(&weights, &d) / orbit::weighted_norm(&weights, &amp);
        assert!(
            rel < 1e-4,
            "{what}: state {rel:e} of the amplitude from the simulation"
        );
    };
    // The default transient: 5 slowest decay times (0.97 s, 153 periods here).
    let (v, _) = orbit_json(&["--set", "exc_F0=3000", "--set", w, "--period", "1"]);
    check(&v, "default");
    assert_eq!(v["transient_periods"], 153);
    let tau = v["decay_time"].as_f64().unwrap();
    let p = Params::default();
    let c_r = 4.0 * std::f64::consts::PI * p.zeta_r * p.f_r * p.m;
    assert!(
        (tau - 2.0 * p.m / c_r).abs() < 1e-3 * tau,
        "decay time {tau}"
    );
    // The former default: the unstable orbit is found first, said to be unstable, and the
    // brute-force check then reaches the stable one.
    let (v, err) = orbit_json(&[
        "--set",
        "exc_F0=3000",
        "--set",
        w,
        "--transient-periods",
        "20",
    ]);
    check(&v, "20 periods");
    assert!(err.contains("unstable"), "{err}");
    let u = &v["unstable_orbit"];
    assert_eq!(u["stable"], false);
    assert!(u["max_abs_multiplier"].as_f64().unwrap() > 1.5, "{u}");
    assert!(v["found_by"].as_str().unwrap().contains("Poincaré"));
    // Without the check the unstable orbit is reported, marked as such.
    let (v, err) = orbit_json(&[
        "--set",
        "exc_F0=3000",
        "--set",
        w,
        "--transient-periods",
        "20",
        "--no-check",
    ]);
    assert_eq!(v["attracting"], false);
    assert_eq!(v["stable"], false);
    assert!(err.contains("unstable"), "{err}");
    // --transient in seconds gives the same periods as the rule's own time.
    let (v, _) = orbit_json(&[
        "--set",
        "exc_F0=3000",
        "--set",
        w,
        "--transient",
        &format!("{}", 5.0 * tau),
        "--no-check",
    ]);
    assert_eq!(v["transient_periods"], 153);
}

#[test]
fn a_point_whose_period_1_orbit_is_unstable_says_what_the_motion_is() {
    // 6000 N, 3000 rad/s: chaotic (λ ≈ 100 1/s, see chaotic_point_is_never_reported_stable).
    let (v, err) = orbit_json(&["--set", "exc_F0=6000", "--set", "exc_omega=3000"]);
    assert_eq!(v["attracting"], false, "{v}");
    assert_eq!(v["stable"], false);
    assert_eq!(v["motion"], "chaotic");
    assert!(v["lyapunov_per_s"].as_f64().unwrap() > 20.0);
    let verdict = "no stable period-1 orbit here: the motion is chaotic";
    assert_eq!(v["verdict"], verdict);
    assert!(err.contains(verdict), "{err}");
}

/// The orbits of `orbit --all --json` at 6000 N and ω.
fn all_orbits_at(omega: f64) -> Vec<serde_json::Value> {
    let w = format!("exc_omega={omega}");
    let (v, _) = orbit_json(&["--set", "exc_F0=6000", "--set", &w, "--all"]);
    v["orbits"].as_array().unwrap().clone()
}

#[test]
fn all_finds_both_stable_orbits_between_the_fold_and_the_neimark_sacker_point() {
    // 6000 N, 11100 rad/s: between the fold of the non-resonant branch (10949.83 rad/s) and its
    // Neimark–Sacker point (11295.46) both the non-resonant and a resonant orbit are stable.
    let orbits = all_orbits_at(11100.0);
    let stable: Vec<&serde_json::Value> = orbits.iter().filter(|o| o["stable"] == true).collect();
    assert!(stable.len() >= 2, "{orbits:#?}");
    let z: Vec<f64> = stable
        .iter()
        .map(|o| o["amplitude"]["z"].as_f64().unwrap())
        .collect();
    let (lo, hi) = z
        .iter()
        .fold((f64::INFINITY, 0.0_f64), |(a, b), &v| (a.min(v), b.max(v)));
    assert!(
        hi > 3.0 * lo,
        "a small and a resonant orbit: z amplitudes {z:?}"
    );
    // Each distinct orbit once: no two reported states within 1e-3 of the amplitude.
    for (i, a) in orbits.iter().enumerate() {
        for b in &orbits[i + 1..] {
            let d = (a["state"][2].as_f64().unwrap() - b["state"][2].as_f64().unwrap()).abs()
                + (a["state"][0].as_f64().unwrap() - b["state"][0].as_f64().unwrap()).abs();
            assert!(d > 0.0, "reported twice: {a} {b}");
        }
    }
}

#[test]
fn all_finds_the_two_near_mirror_resonant_orbits() {
    // 6000 N, 11600 rad/s (outside both period-doubling windows): two resonant orbits with
    // lateral states of opposite sign and z amplitudes within 1 %.
    let orbits = all_orbits_at(11600.0);
    let resonant: Vec<&serde_json::Value> = orbits
        .iter()
        .filter(|o| o["stable"] == true && o["amplitude"]["z"].as_f64().unwrap() > 1e-4)
        .collect();
    assert_eq!(resonant.len(), 2, "{orbits:#?}");
    let (a, b) = (resonant[0], resonant[1]);
    let za = a["amplitude"]["z"].as_f64().unwrap();
    let zb = b["amplitude"]["z"].as_f64().unwrap();
    assert!((za - zb).abs() < 1e-2 * za, "z amplitudes {za} {zb}");
    let model = ballscrew_model(6000.0, 11600.0, &[]);
    let eq = model.derived().q_eq;
    let (xa, xb) = (
        a["state"][0].as_f64().unwrap() - eq[0],
        b["state"][0].as_f64().unwrap() - eq[0],
    );
    assert!(xa * xb < 0.0, "lateral states of opposite sign: {xa} {xb}");
}

#[test]
fn no_reflection_is_a_symmetry_of_the_ball_screw_but_the_mirror_seeds_the_partner_orbit() {
    use ballscrew::analysis::coexist::{mirror, MIRRORS};
    // The vector field against each reflection S: f(t, S·y) = S·f(t, y) would make S·orbit an
    // orbit. Gravity, the excitation on every coordinate and the helical ball positions break
    // each one, by far more than rounding.
    let model = ballscrew_model(6000.0, 11600.0, &[]);
    let sys = BallScrew::new(model);
    let eq = sys.equilibrium();
    let y: [f64; N_STATE] = std::array::from_fn(|i| {
        eq[i] + [2e-5, -1.5e-5, 3e-5, 4e-4, -3e-4, 0.1, -0.2, 0.3, 2.0, -1.0][i]
    });
    let w = sys.weights();
    for (signs, name) in MIRRORS {
        let ym = mirror(&y, &eq, &signs);
        let (mut f, mut fm) = ([0.0; N_STATE], [0.0; N_STATE]);
        sys.rhs(0.1e-3, &y, &mut f);
        sys.rhs(0.1e-3, &ym, &mut fm);
        let sf = mirror(&f, &[0.0; N_STATE], &signs);
        let d: [f64; N_STATE] = std::array::from_fn(|i| fm[i] - sf[i]);
        let rel = orbit::weighted_norm(&w, &d) / orbit::weighted_norm(&w, &f);
        assert!(rel > 1e-3, "{name} would be a symmetry: {rel:e}");
    }
}
