//! Periodic orbits of periodically forced ODEs and their stability: Newton shooting on the
//! stroboscopic (period-n) map, the monodromy matrix from the variational equations integrated
//! together with the state, Floquet multipliers, amplitude and RMS over the orbit.
//!
//! The core is generic over [`ForcedSystem`], a system dy/dt = f(t, y) whose forcing has period
//! 2π/ω with phase ω·t (phase 0 at t = 0); the ball screw ([`BallScrew`]) is one implementation.
//! The solver is the project's adaptive Dormand–Prince 5(4) ([`Dopri5`]), run fresh (no step
//! history) on every map evaluation so that the map is a function of its argument.
//!
//! The variational part of the augmented system (N + N² components) is left out of the step-size
//! control: it is integrated on the steps chosen for the state, with the same Runge–Kutta
//! formulas, so the monodromy matrix is the derivative of the discrete map the solver computes
//! (internal numerical differentiation). Newton then converges quadratically on that map.

use crate::solver::{Dopri5, Dopri5Options, OdeSystem, SolverError, Stats};
use nalgebra::{Complex, DMatrix, DVector, SMatrix};
use std::f64::consts::TAU;
use thiserror::Error;

/// A periodically forced system of N first-order ODEs with its Jacobian.
pub trait ForcedSystem<const N: usize>: Sync {
    /// Forcing angular frequency ω (rad/s), > 0: the forcing phase is ω·t.
    fn omega(&self) -> f64;
    /// Writes f(t, y) into `dy`.
    fn rhs(&self, t: f64, y: &[f64; N], dy: &mut [f64; N]);
    /// ∂f/∂y at (t, y): `jac[i][j]` = ∂f_i/∂y_j.
    fn jacobian(&self, t: f64, y: &[f64; N]) -> [[f64; N]; N];
    /// The variational right-hand side: `dcols` = J(t, y)·`cols` for N columns of N stored one
    /// column after the other. The default forms the Jacobian; systems with structure override.
    fn variational(&self, t: f64, y: &[f64; N], cols: &[f64], dcols: &mut [f64]) {
        let jac = self.jacobian(t, y);
        for c in 0..N {
            let col = &cols[c * N..(c + 1) * N];
            for i in 0..N {
                dcols[c * N + i] = (0..N).map(|k| jac[i][k] * col[k]).sum();
            }
        }
    }
    /// Absolute tolerances per component and the relative tolerance of the solver.
    fn tolerances(&self) -> ([f64; N], f64);
    /// Largest solver step (s).
    fn max_step(&self) -> f64 {
        f64::INFINITY
    }
    /// Weights that make the components comparable (e.g. all in metres): residuals, amplitudes
    /// used for scaling and the continuation metric are measured as max_i w_i·|y_i|.
    fn weights(&self) -> [f64; N];
    /// The state amplitudes are measured from (e.g. the static equilibrium).
    fn reference(&self) -> [f64; N];
}

/// Integrator work.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Work {
    /// Right-hand-side evaluations of the state alone.
    pub rhs: u64,
    /// Evaluations of the augmented system (one right-hand side plus one Jacobian each).
    pub augmented: u64,
}

impl std::ops::AddAssign for Work {
    fn add_assign(&mut self, o: Work) {
        self.rhs += o.rhs;
        self.augmented += o.augmented;
    }
}

impl Work {
    /// Right-hand sides in all (the augmented evaluations each contain one).
    pub fn total_rhs(&self) -> u64 {
        self.rhs + self.augmented
    }
}

struct Plain<'a, S, const N: usize>(&'a S);

impl<S: ForcedSystem<N>, const N: usize> OdeSystem<N> for Plain<'_, S, N> {
    #[inline]
    fn rhs(&self, t: f64, y: &[f64; N], dy: &mut [f64; N]) {
        self.0.rhs(t, y, dy);
    }
}

/// State and N variational columns: M = N + N² components.
struct Augmented<'a, S, const N: usize>(&'a S);

impl<S: ForcedSystem<N>, const N: usize, const M: usize> OdeSystem<M> for Augmented<'_, S, N> {
    #[inline]
    fn rhs(&self, t: f64, y: &[f64; M], dy: &mut [f64; M]) {
        const { assert!(M == N * (N + 1)) };
        let mut x = [0.0; N];
        x.copy_from_slice(&y[..N]);
        let mut dx = [0.0; N];
        self.0.rhs(t, &x, &mut dx);
        dy[..N].copy_from_slice(&dx);
        let (_, dcols) = dy.split_at_mut(N);
        self.0.variational(t, &x, &y[N..], dcols);
    }
}

/// Why an orbit computation failed outright (a non-convergence is an [`Orbit`] with
/// `converged == false`, not an error).
#[derive(Clone, Debug, PartialEq, Error)]
pub enum OrbitError {
    /// The integration failed.
    #[error(transparent)]
    Solver(#[from] SolverError),
    /// An option is out of range.
    #[error("{0}")]
    Options(String),
}

/// The stroboscopic map over n periods with samples along the way.
#[derive(Clone, Debug, PartialEq)]
pub struct MapResult<const N: usize> {
    /// The state after n periods.
    pub end: [f64; N],
    /// The monodromy matrix ∂end/∂start, when asked for.
    pub monodromy: Option<SMatrix<f64, N, N>>,
    /// S·n states evenly spaced in time, the last at t = n·T.
    pub samples: Vec<[f64; N]>,
    /// Work done.
    pub work: Work,
}

fn solver_options<S: ForcedSystem<N>, const N: usize, const M: usize>(sys: &S) -> Dopri5Options<M> {
    let (abs, rel) = sys.tolerances();
    let mut abs_tol = [f64::INFINITY; M];
    abs_tol[..N].copy_from_slice(&abs);
    Dopri5Options {
        rel_tol: rel,
        abs_tol,
        max_step: sys.max_step(),
        ..Dopri5Options::default()
    }
}

/// The state after `periods` forcing periods from `y0` at t = 0, with `samples_per_period`
/// (≥ 1) evenly spaced samples per period.
pub fn map<S: ForcedSystem<N>, const N: usize>(
    sys: &S,
    y0: &[f64; N],
    periods: u32,
    samples_per_period: u32,
) -> Result<MapResult<N>, SolverError> {
    let spp = samples_per_period.max(1);
    let period = TAU / sys.omega();
    let mut solver = Dopri5::new(solver_options::<S, N, N>(sys));
    let mut y = *y0;
    let mut samples = Vec::with_capacity((spp * periods) as usize);
    let mut stats = Stats::default();
    let mut t = 0.0;
    for j in 0..periods {
        for m in 1..=spp {
            let t1 = (j as f64 + m as f64 / spp as f64) * period;
            stats += solver.integrate(&Plain(sys), t, t1, &mut y)?;
            samples.push(y);
            t = t1;
        }
    }
    Ok(MapResult {
        end: y,
        monodromy: None,
        samples,
        work: Work {
            rhs: stats.evaluations,
            augmented: 0,
        },
    })
}

/// As [`map`], with the monodromy matrix from the variational equations. `M` must be N·(N+1).
pub fn map_with_monodromy<S: ForcedSystem<N>, const N: usize, const M: usize>(
    sys: &S,
    y0: &[f64; N],
    periods: u32,
    samples_per_period: u32,
) -> Result<MapResult<N>, SolverError> {
    const { assert!(M == N * (N + 1)) };
    let spp = samples_per_period.max(1);
    let period = TAU / sys.omega();
    let mut solver = Dopri5::new(solver_options::<S, N, M>(sys));
    let mut z = [0.0; M];
    z[..N].copy_from_slice(y0);
    for c in 0..N {
        z[N + c * N + c] = 1.0;
    }
    let mut samples = Vec::with_capacity((spp * periods) as usize);
    let mut stats = Stats::default();
    let mut t = 0.0;
    for j in 0..periods {
        for m in 1..=spp {
            let t1 = (j as f64 + m as f64 / spp as f64) * period;
            stats += solver.integrate(&Augmented(sys), t, t1, &mut z)?;
            let mut y = [0.0; N];
            y.copy_from_slice(&z[..N]);
            samples.push(y);
            t = t1;
        }
    }
    let mut end = [0.0; N];
    end.copy_from_slice(&z[..N]);
    let monodromy = SMatrix::<f64, N, N>::from_column_slice(&z[N..]);
    Ok(MapResult {
        end,
        monodromy: Some(monodromy),
        samples,
        work: Work {
            rhs: 0,
            augmented: stats.evaluations,
        },
    })
}

/// Newton's tolerance per unit of the solver's relative tolerance ([`newton_tol`]): the period
/// map is reproducible but only as smooth as the integration (its step sequence changes with
/// the start state), so Newton stalls at a few rel_tol and must stop above that.
pub const TOL_PER_REL_TOL: f64 = 100.0;

/// The Newton tolerance for a solver relative tolerance `rel_tol`: [`TOL_PER_REL_TOL`]·rel_tol
/// within [1e-12, 1e-3]; 1e-6 at the model's default rel_tol of 1e-8. What `ballscrew orbit`,
/// `continue` and the Python wheel use unless told otherwise.
pub fn newton_tol(rel_tol: f64) -> f64 {
    (TOL_PER_REL_TOL * rel_tol).clamp(1e-12, 1e-3)
}

/// Settings of the shooting method.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShootOptions {
    /// The orbit's period in forcing periods (n ≥ 1).
    pub period: u32,
    /// Convergence: the weighted residual |φ(y) − y| relative to the weighted amplitude.
    /// Relative to the solver's tolerance: default [`newton_tol`] of the model's default
    /// rel_tol (1e-6); [`ShootOptions::for_system`] takes a system's own rel_tol. Much below
    /// 100·rel_tol Newton stalls next to a converged orbit.
    pub tol: f64,
    /// Newton iterations per attempt.
    pub max_iter: u32,
    /// Forcing periods integrated from the start state before the first Newton step.
    pub transient_periods: u64,
    /// Further attempts after a stall, each after a transient twice as long as the last.
    pub max_restarts: u32,
    /// Samples per forcing period for amplitude and RMS.
    pub samples_per_period: u32,
    /// Line-search halvings per Newton step.
    pub max_halvings: u32,
}

impl Default for ShootOptions {
    fn default() -> Self {
        ShootOptions {
            period: 1,
            tol: newton_tol(crate::model::Params::default().rel_tol),
            max_iter: 20,
            transient_periods: 20,
            max_restarts: 3,
            samples_per_period: 64,
            max_halvings: 8,
        }
    }
}

impl ShootOptions {
    /// The defaults with the Newton tolerance derived from `sys`'s solver tolerance
    /// ([`newton_tol`]).
    pub fn for_system<S: ForcedSystem<N>, const N: usize>(sys: &S) -> Self {
        ShootOptions {
            tol: newton_tol(sys.tolerances().1),
            ..ShootOptions::default()
        }
    }

    /// Checks the ranges (a bounded allocation: period × samples_per_period ≤ 10⁶).
    pub fn check(&self) -> Result<(), OrbitError> {
        let bad = |m: &str| Err(OrbitError::Options(m.to_string()));
        if self.period == 0 || self.period > 1000 {
            return bad("the period must be 1..=1000 forcing periods");
        }
        if !(self.tol > 0.0 && self.tol < 1.0) {
            return bad("the Newton tolerance must be in (0, 1)");
        }
        if self.samples_per_period == 0 || self.samples_per_period > 10_000 {
            return bad("samples per period must be 1..=10000");
        }
        if self.period as u64 * self.samples_per_period as u64 > 1_000_000 {
            return bad("period × samples per period must be <= 1e6");
        }
        if self.max_iter == 0 || self.max_iter > 1000 {
            return bad("Newton iterations must be 1..=1000");
        }
        if self.transient_periods > 100_000_000 || self.max_restarts > 20 {
            return bad("transient periods must be <= 1e8 and restarts <= 20");
        }
        Ok(())
    }
}

/// A periodic orbit found (or the last iterate when not converged).
#[derive(Clone, Debug, PartialEq)]
pub struct Orbit<const N: usize> {
    /// Whether Newton met the tolerance.
    pub converged: bool,
    /// Period in forcing periods.
    pub period: u32,
    /// Newton iterations in all attempts.
    pub iterations: u32,
    /// Weighted residual relative to the weighted amplitude.
    pub residual: f64,
    /// State at forcing phase 0.
    pub state: [f64; N],
    /// The monodromy matrix at `state`.
    pub monodromy: SMatrix<f64, N, N>,
    /// Floquet multipliers, largest modulus first.
    pub multipliers: Vec<Complex<f64>>,
    /// Largest modulus of the multipliers.
    pub max_abs_multiplier: f64,
    /// All multipliers inside the unit circle.
    pub stable: bool,
    /// max |y_i − reference_i| over the samples of the orbit.
    pub amplitude: [f64; N],
    /// RMS of y_i about its mean over the samples (the paper's eq. 25).
    pub rms: [f64; N],
    /// Integrator work, transients included.
    pub work: Work,
    /// Transient periods integrated in all.
    pub transient_periods: u64,
}

/// Weighted maximum norm max_i w_i·|v_i|.
pub fn weighted_norm<const N: usize>(w: &[f64; N], v: &[f64; N]) -> f64 {
    (0..N).fold(0.0_f64, |m, i| m.max((w[i] * v[i]).abs()))
}

/// The weighted amplitude of the samples: max over samples of the weighted norm of y − reference,
/// with a floor of 10⁴ weighted absolute tolerances so the trivial orbit has a finite scale.
pub fn weighted_amplitude<S: ForcedSystem<N>, const N: usize>(
    sys: &S,
    samples: &[[f64; N]],
) -> f64 {
    let w = sys.weights();
    let r = sys.reference();
    let (abs, _) = sys.tolerances();
    let floor = 1e4 * weighted_norm(&w, &abs);
    samples
        .iter()
        .map(|y| weighted_norm(&w, &std::array::from_fn(|i| y[i] - r[i])))
        .fold(floor, f64::max)
}

/// Floquet multipliers of a monodromy matrix, largest modulus first.
pub fn multipliers<const N: usize>(monodromy: &SMatrix<f64, N, N>) -> Vec<Complex<f64>> {
    let m = DMatrix::from_column_slice(N, N, monodromy.as_slice());
    let mut mu: Vec<Complex<f64>> = m.complex_eigenvalues().iter().copied().collect();
    mu.sort_by(|a, b| b.norm().total_cmp(&a.norm()).then(b.im.total_cmp(&a.im)));
    mu
}

/// Amplitude and RMS per component of evenly spaced samples of one orbit (the last sample at the
/// end of the orbit, which is also its start). The RMS is the mean of the samples (exact for
/// trigonometric polynomials of degree below half the sample count); the amplitude is the
/// largest |y_i − reference_i| of the piecewise cubic Hermite interpolant through the samples
/// and their derivatives f(t, y), found from the roots of its derivative on each interval, so it
/// does not miss a peak between samples (error O(h⁴) instead of O(h²) for the samples alone).
pub fn amplitude_rms<S: ForcedSystem<N>, const N: usize>(
    sys: &S,
    samples: &[[f64; N]],
    duration: f64,
) -> ([f64; N], [f64; N]) {
    let reference = sys.reference();
    let mut amp = [0.0; N];
    let mut rms = [0.0; N];
    let n = samples.len();
    if n == 0 {
        return (amp, rms);
    }
    let h = duration / n as f64;
    let derivs: Vec<[f64; N]> = samples
        .iter()
        .enumerate()
        .map(|(k, y)| {
            let mut dy = [0.0; N];
            sys.rhs((k + 1) as f64 * h, y, &mut dy);
            dy
        })
        .collect();
    for i in 0..N {
        let x: Vec<f64> = samples.iter().map(|y| y[i] - reference[i]).collect();
        let mut a = x.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        for k in 0..n {
            // Interval from sample k−1 (the last one for k = 0: the orbit is periodic) to k.
            let prev = if k == 0 { n - 1 } else { k - 1 };
            let (p0, p1) = (x[prev], x[k]);
            let (m0, m1) = (derivs[prev][i] * h, derivs[k][i] * h);
            // p(s) = h00 p0 + h10 m0 + h01 p1 + h11 m1; p'(s) = A s² + B s + C.
            let qa = 6.0 * p0 + 3.0 * m0 - 6.0 * p1 + 3.0 * m1;
            let qb = -6.0 * p0 - 4.0 * m0 + 6.0 * p1 - 2.0 * m1;
            let qc = m0;
            let mut roots = [f64::NAN; 2];
            if qa.abs() > 1e-14 * (qb.abs() + qc.abs()) {
                let disc = qb * qb - 4.0 * qa * qc;
                if disc >= 0.0 {
                    let r = disc.sqrt();
                    roots = [(-qb + r) / (2.0 * qa), (-qb - r) / (2.0 * qa)];
                }
            } else if qb != 0.0 {
                roots[0] = -qc / qb;
            }
            for s in roots {
                if s > 0.0 && s < 1.0 {
                    let (s2, s3) = (s * s, s * s * s);
                    let v = (2.0 * s3 - 3.0 * s2 + 1.0) * p0
                        + (s3 - 2.0 * s2 + s) * m0
                        + (-2.0 * s3 + 3.0 * s2) * p1
                        + (s3 - s2) * m1;
                    a = a.max(v.abs());
                }
            }
        }
        amp[i] = a;
        rms[i] = super::rms::rms(&samples.iter().map(|y| y[i]).collect::<Vec<_>>());
    }
    (amp, rms)
}

/// Builds the [`Orbit`] record from a converged (or last) evaluation.
#[allow(clippy::too_many_arguments)]
fn finish<S: ForcedSystem<N>, const N: usize>(
    sys: &S,
    opts: &ShootOptions,
    y: [f64; N],
    eval: &MapResult<N>,
    converged: bool,
    iterations: u32,
    residual: f64,
    work: Work,
    transient_periods: u64,
) -> Orbit<N> {
    let monodromy = eval.monodromy.unwrap_or_else(SMatrix::zeros);
    let mu = multipliers(&monodromy);
    let max_abs = mu.first().map_or(0.0, |m| m.norm());
    let duration = opts.period as f64 * TAU / sys.omega();
    let (amplitude, rms) = amplitude_rms(sys, &eval.samples, duration);
    Orbit {
        converged,
        period: opts.period,
        iterations,
        residual,
        state: y,
        monodromy,
        multipliers: mu,
        max_abs_multiplier: max_abs,
        stable: converged && max_abs < 1.0,
        amplitude,
        rms,
        work,
        transient_periods,
    }
}

/// One evaluation of the shooting residual at y: the map with its monodromy and the residual.
struct Eval<const N: usize> {
    y: [f64; N],
    map: MapResult<N>,
    residual: f64,
}

fn evaluate<S: ForcedSystem<N>, const N: usize, const M: usize>(
    sys: &S,
    y: [f64; N],
    opts: &ShootOptions,
    work: &mut Work,
) -> Result<Eval<N>, SolverError> {
    let m = map_with_monodromy::<S, N, M>(sys, &y, opts.period, opts.samples_per_period)?;
    *work += m.work;
    let g: [f64; N] = std::array::from_fn(|i| m.end[i] - y[i]);
    let residual = weighted_norm(&sys.weights(), &g) / weighted_amplitude(sys, &m.samples);
    Ok(Eval {
        y,
        map: m,
        residual,
    })
}

/// Integrates `periods` forcing periods from `y` (state only).
pub fn transient<S: ForcedSystem<N>, const N: usize>(
    sys: &S,
    y: &[f64; N],
    periods: u64,
    work: &mut Work,
) -> Result<[f64; N], SolverError> {
    let period = TAU / sys.omega();
    let mut solver = Dopri5::new(solver_options::<S, N, N>(sys));
    let mut y = *y;
    for j in 0..periods {
        let s = solver.integrate(
            &Plain(sys),
            j as f64 * period,
            (j + 1) as f64 * period,
            &mut y,
        )?;
        work.rhs += s.evaluations;
    }
    Ok(y)
}

/// Newton shooting for an n-periodic orbit from `start` (state at phase 0): a transient of
/// `opts.transient_periods`, then damped Newton on φ_nT(y) − y = 0 (line search halving the
/// step until the residual decreases); when Newton stalls, a transient twice as long from the
/// best iterate and a new attempt, up to `opts.max_restarts` times. `M` must be N·(N+1).
pub fn shoot<S: ForcedSystem<N>, const N: usize, const M: usize>(
    sys: &S,
    start: &[f64; N],
    opts: &ShootOptions,
) -> Result<Orbit<N>, OrbitError> {
    opts.check()?;
    let mut work = Work::default();
    let mut transient_total = opts.transient_periods;
    let mut y = transient(sys, start, opts.transient_periods, &mut work)?;
    let mut iterations = 0;
    let mut best: Option<Eval<N>> = None;
    for attempt in 0..=opts.max_restarts {
        if attempt > 0 {
            let len = opts.transient_periods.max(10) << attempt;
            let from = best.as_ref().map_or(y, |b| b.y);
            y = transient(sys, &from, len, &mut work)?;
            transient_total += len;
        }
        let (result, iters) = newton::<S, N, M>(sys, y, opts, &mut work)?;
        iterations += iters;
        let converged = result.residual <= opts.tol;
        if converged {
            return Ok(finish(
                sys,
                opts,
                result.y,
                &result.map,
                true,
                iterations,
                result.residual,
                work,
                transient_total,
            ));
        }
        if best.as_ref().map_or(true, |b| result.residual < b.residual) {
            best = Some(result);
        }
    }
    let b = best.expect("at least one attempt");
    Ok(finish(
        sys,
        opts,
        b.y,
        &b.map,
        false,
        iterations,
        b.residual,
        work,
        transient_total,
    ))
}

/// The residual at y from the state map alone (no monodromy): a line-search trial or a chord
/// iterate.
fn evaluate_plain<S: ForcedSystem<N>, const N: usize>(
    sys: &S,
    y: [f64; N],
    opts: &ShootOptions,
    work: &mut Work,
) -> Result<Eval<N>, SolverError> {
    let m = map(sys, &y, opts.period, opts.samples_per_period)?;
    *work += m.work;
    let g: [f64; N] = std::array::from_fn(|i| m.end[i] - y[i]);
    let residual = weighted_norm(&sys.weights(), &g) / weighted_amplitude(sys, &m.samples);
    Ok(Eval {
        y,
        map: m,
        residual,
    })
}

/// A Newton step whose residual falls by less than this factor has the monodromy integrated
/// anew at its end; below it the next step reuses the last monodromy (a chord step).
const CHORD_RATE: f64 = 0.25;

/// Newton from y without a transient; returns the best evaluation (with its monodromy) and the
/// iterations used. The monodromy (the variational equations, N + 1 times the work of the state
/// alone) is integrated at the start and after a step that contracts the residual by less than
/// [`CHORD_RATE`]; the other steps reuse it (chord steps), and line-search trials integrate the
/// state alone. The result's monodromy is that at its state.
fn newton<S: ForcedSystem<N>, const N: usize, const M: usize>(
    sys: &S,
    y: [f64; N],
    opts: &ShootOptions,
    work: &mut Work,
) -> Result<(Eval<N>, u32), SolverError> {
    let mut cur = evaluate::<S, N, M>(sys, y, opts, work)?;
    // The monodromy the steps use and whether it is the current iterate's.
    let mut base = cur.map.monodromy;
    let mut fresh = true;
    let mut iters = 0;
    while iters < opts.max_iter && cur.residual > opts.tol {
        iters += 1;
        let step = base.and_then(|phi| newton_step(&phi, &cur));
        let mut accepted = None;
        if let Some(step) = step {
            let mut lambda = 1.0;
            for _ in 0..=opts.max_halvings {
                let trial: [f64; N] = std::array::from_fn(|i| cur.y[i] + lambda * step[i]);
                match evaluate_plain(sys, trial, opts, work) {
                    Ok(e) if e.residual < cur.residual => {
                        accepted = Some(e);
                        break;
                    }
                    // A diverging trial (non-finite state) counts as no decrease.
                    Ok(_)
                    | Err(SolverError::NonFinite { .. })
                    | Err(SolverError::StepUnderflow { .. }) => {}
                    Err(e) => return Err(e),
                }
                lambda *= 0.5;
                if !fresh {
                    // A chord step that does not decrease at once: Newton from here.
                    break;
                }
            }
        }
        match accepted {
            Some(e) => {
                let rate = e.residual / cur.residual;
                cur = e;
                fresh = false;
                if rate > CHORD_RATE && cur.residual > opts.tol {
                    cur = evaluate::<S, N, M>(sys, cur.y, opts, work)?;
                    base = cur.map.monodromy;
                    fresh = true;
                }
            }
            None if !fresh => {
                cur = evaluate::<S, N, M>(sys, cur.y, opts, work)?;
                base = cur.map.monodromy;
                fresh = true;
            }
            None => break,
        }
    }
    if cur.map.monodromy.is_none() {
        cur = evaluate::<S, N, M>(sys, cur.y, opts, work)?;
    }
    Ok((cur, iters))
}

/// The Newton step Δ solving (Φ − I)·Δ = −(φ(y) − y), or None when Φ − I is singular.
fn newton_step<const N: usize>(phi: &SMatrix<f64, N, N>, e: &Eval<N>) -> Option<[f64; N]> {
    let a = DMatrix::from_column_slice(N, N, phi.as_slice()) - DMatrix::identity(N, N);
    let g = DVector::from_fn(N, |i, _| e.y[i] - e.map.end[i]);
    let d = a.lu().solve(&g)?;
    if d.iter().all(|v| v.is_finite()) {
        Some(std::array::from_fn(|i| d[i]))
    } else {
        None
    }
}

/// Newton shooting from a given state, with no transient and no restarts.
pub fn refine<S: ForcedSystem<N>, const N: usize, const M: usize>(
    sys: &S,
    y: &[f64; N],
    opts: &ShootOptions,
) -> Result<Orbit<N>, OrbitError> {
    opts.check()?;
    let mut work = Work::default();
    let (e, iters) = newton::<S, N, M>(sys, *y, opts, &mut work)?;
    let conv = e.residual <= opts.tol;
    Ok(finish(
        sys, opts, e.y, &e.map, conv, iters, e.residual, work, 0,
    ))
}

// The ball screw's adapter lives beside the other ball-screw adapters; the old paths stay.
pub use super::ballscrew::{shoot_ballscrew, BallScrew, BALLSCREW_AUG};
