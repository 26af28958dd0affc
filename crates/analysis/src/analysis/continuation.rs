//! Pseudo-arclength continuation of periodic orbits in one real parameter, with their Floquet
//! multipliers, and the detection and location of folds, branch points, period doublings and
//! Neimark–Sacker points along the branch.
//!
//! Unknowns z = (y0, p): the state at forcing phase 0 and the parameter, in scaled coordinates
//! ŷ_i = w_i·y_i / L_y (w the system's weights, L_y the largest weighted amplitude seen so far)
//! and p̂ = p / L_p (L_p = |to − from|, or the width of `bounds` when set). Predictor: a step
//! h along the unit tangent; corrector: Newton on [φ(y, p) − y = 0, t·(ẑ − ẑ_pred) = 0], with
//! ∂φ/∂y the monodromy matrix from the variational equations and ∂φ/∂p by central differences
//! (those two integrations run in parallel with the variational one). The step grows after
//! easy corrections and is halved after failed ones.
//!
//! Test functions between consecutive points: fold, the sign of dp/ds (a real multiplier
//! through +1 where the branch turns back); branch point, the sign of det(Φ − I) changing while
//! dp/ds keeps its sign (a real multiplier through +1 where the branch goes on: a pitchfork in a
//! system with a symmetry, a transcritical point otherwise); period doubling, the sign of
//! det(Φ + I) (a real multiplier through −1); Neimark–Sacker, a change in the number of
//! non-real multipliers outside the unit circle, located on the product of |μ| − 1 over the
//! complex pairs. Each is located by the Illinois variant of regula falsi on the arclength from
//! the previous point, except branch points, where the corrector is singular: those along the
//! parameter, with trials kept away from the point (`branch_point`). All of them are located,
//! or with [`Locate::StabilityChanges`] only those where the orbit gains or loses stability.

mod branch_point;

use super::orbit::{self, ForcedSystem, MapResult, Orbit, OrbitError, ShootOptions, Work};
use crate::solver::SolverError;
use nalgebra::{Complex, DMatrix, DVector, SMatrix};
use std::f64::consts::TAU;

/// A one-parameter family of forced systems.
pub trait Family<const N: usize>: Sync {
    /// The system type.
    type System: ForcedSystem<N>;
    /// The system at parameter value p, or why there is none.
    fn at(&self, p: f64) -> Result<Self::System, String>;
}

/// Settings of the continuation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContOptions {
    /// First parameter value (the start orbit is computed there).
    pub from: f64,
    /// The branch is followed until p passes `to`.
    pub to: f64,
    /// Initial step in the scaled arclength.
    pub h0: f64,
    /// Smallest step: below it the continuation stops.
    pub h_min: f64,
    /// Largest step.
    pub h_max: f64,
    /// Most points on the branch.
    pub max_points: usize,
    /// Corrector iterations per step.
    pub max_corrector: u32,
    /// Shooting settings (period, tolerance, samples, start transient).
    pub shoot: ShootOptions,
    /// Bifurcation points are located to this relative accuracy in the parameter.
    pub locate_tol: f64,
    /// Whether to detect and locate bifurcations.
    pub detect: bool,
    /// Which detected bifurcations are located to `locate_tol`.
    pub locate: Locate,
    /// Relative step of the central difference ∂φ/∂p (times L_p).
    pub fd_step: f64,
    /// The parameter interval the branch may use (default: between `from` and `to`); the
    /// continuation stops when it leaves it.
    pub bounds: Option<(f64, f64)>,
    /// Stop once the branch has been unstable without a break over this much scaled arclength
    /// (a straight run over the whole parameter range is at least 1 long). Where the period-n
    /// orbit is unstable over a wide band (chaotic or quasi-periodic motion), the branch can
    /// wind through many folds there at the cost of a brute-force sweep while telling nothing
    /// about the attractor; this ends the run with the parameter where the stability was lost.
    /// `None` (default): follow the branch regardless of stability.
    pub stop_unstable: Option<f64>,
    /// Check the middle of each step that ends near the unit circle (see [`WINDOW_MARGIN`]) for
    /// a stability window the step's two ends do not show, and halve the step if it has one
    /// (default on; about one more correction per such step).
    pub window_check: bool,
    /// Start each correction with chord iterations (the extended Jacobian of the point the
    /// step starts from, integrations of the state alone) while they converge, and integrate
    /// the variational equations only at the converged point and where the chord stalls
    /// (default on; off: Newton with the monodromy of every iterate).
    pub chord: bool,
}

/// A step ending with a multiplier within this distance of the unit circle has its middle
/// checked for a hidden stability window ([`ContOptions::window_check`]).
pub const WINDOW_MARGIN: f64 = 0.02;

impl Default for ContOptions {
    fn default() -> Self {
        ContOptions {
            from: 0.0,
            to: 1.0,
            h0: 0.01,
            h_min: 1e-6,
            h_max: 0.05,
            max_points: 5000,
            max_corrector: 7,
            shoot: ShootOptions::default(),
            locate_tol: 1e-6,
            detect: true,
            locate: Locate::All,
            fd_step: 1e-4,
            bounds: None,
            stop_unstable: None,
            window_check: true,
            chord: true,
        }
    }
}

impl ContOptions {
    /// Checks the ranges.
    pub fn check(&self) -> Result<(), OrbitError> {
        let bad = |m: &str| Err(OrbitError::Options(m.to_string()));
        self.shoot.check()?;
        if !(self.from.is_finite() && self.to.is_finite()) || self.from == self.to {
            return bad("--from and --to must be finite and different");
        }
        if !(self.h_min > 0.0
            && self.h_min <= self.h0
            && self.h0 <= self.h_max
            && self.h_max <= 1.0)
        {
            return bad("steps must satisfy 0 < h_min <= h0 <= h_max <= 1");
        }
        if self.max_points == 0 || self.max_points > 1_000_000 {
            return bad("max points must be 1..=1000000");
        }
        if !(self.locate_tol > 0.0 && self.locate_tol < 0.1) {
            return bad("--locate-tol must be in (0, 0.1)");
        }
        if let Some(span) = self.stop_unstable {
            if !(span > 0.0 && span.is_finite()) {
                return bad("--stop-unstable must be a positive arclength");
            }
        }
        if !(self.fd_step > 0.0 && self.fd_step < 0.01) || self.max_corrector == 0 {
            return bad("the difference step must be in (0, 0.01), corrector iterations >= 1");
        }
        Ok(())
    }
}

/// Which detected bifurcations are located to `locate_tol`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Locate {
    /// Every one (the default).
    All,
    /// Only those where the orbit gains or loses stability: the jumps and onsets a
    /// simulation or a test rig can see. A bifurcation between two unstable (or two stable)
    /// neighbours is reported at the regula-falsi estimate from its two neighbours with
    /// `located: false`: on a branch that winds through a chaotic band, locating each costs
    /// more than following the branch.
    StabilityChanges,
}

/// One point of a branch.
#[derive(Clone, Debug, PartialEq)]
pub struct BranchPoint<const N: usize> {
    /// Parameter value.
    pub param: f64,
    /// Scaled arclength from the start.
    pub arclength: f64,
    /// The orbit (state, multipliers, amplitude, RMS).
    pub orbit: Orbit<N>,
    /// Unit tangent in scaled coordinates (ŷ, p̂).
    pub tangent: Vec<f64>,
}

/// Kinds of bifurcation detected.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BifurcationKind {
    /// A real multiplier through +1 (dp/ds changes sign).
    Fold,
    /// A real multiplier through +1 while the branch goes on in the same direction (dp/ds keeps
    /// its sign): another branch crosses this one (pitchfork or transcritical).
    BranchPoint,
    /// A real multiplier through −1.
    PeriodDoubling,
    /// A complex pair through the unit circle.
    NeimarkSacker,
}

impl BifurcationKind {
    /// The JSON name.
    pub fn name(&self) -> &'static str {
        match self {
            BifurcationKind::Fold => "fold",
            BifurcationKind::BranchPoint => "branch_point",
            BifurcationKind::PeriodDoubling => "period_doubling",
            BifurcationKind::NeimarkSacker => "neimark_sacker",
        }
    }
}

/// A located bifurcation point.
#[derive(Clone, Debug, PartialEq)]
pub struct Bifurcation<const N: usize> {
    /// What it is.
    pub kind: BifurcationKind,
    /// Parameter value.
    pub param: f64,
    /// Orbit at the point.
    pub orbit: Orbit<N>,
    /// Whether the location met `locate_tol` (else the best bracket found).
    pub located: bool,
    /// Index of the branch point before it.
    pub after_point: usize,
    /// For a period doubling: the eigenvector of the multiplier nearest −1 (state space).
    pub eigenvector: Option<[f64; N]>,
}

/// A continued branch.
#[derive(Clone, Debug, PartialEq)]
pub struct Branch<const N: usize> {
    /// Points in arclength order.
    pub points: Vec<BranchPoint<N>>,
    /// Bifurcations in arclength order.
    pub bifurcations: Vec<Bifurcation<N>>,
    /// Why the continuation ended.
    pub stop: String,
    /// Set when it ended on reaching an earlier branch (see [`continue_branch_until`]): that
    /// branch's index, as the caller numbers them.
    pub joined: Option<usize>,
    /// Integrator work.
    pub work: Work,
    /// The part of `work` spent locating bifurcations.
    pub locate_work: Work,
    /// The part of `work` spent checking steps for hidden stability windows.
    pub window_work: Work,
}

impl<const N: usize> Branch<N> {
    /// The stretches of equal stability, in order, as (stable, first index, last index); each
    /// shares its last point with the next one's first, so curves drawn from them join up. A
    /// stretch takes the stability of its points after the first.
    pub fn stability_runs(&self) -> Vec<(bool, usize, usize)> {
        let mut runs = Vec::new();
        let mut start = 0;
        while start + 1 < self.points.len() {
            let stable = self.points[start + 1].orbit.stable;
            let mut end = start + 1;
            while end + 1 < self.points.len() && self.points[end + 1].orbit.stable == stable {
                end += 1;
            }
            runs.push((stable, start, end));
            start = end;
        }
        runs
    }
}

/// Why a continuation could not start.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ContError {
    /// Bad options.
    #[error(transparent)]
    Orbit(#[from] OrbitError),
    /// No system at the start value.
    #[error("at the start value: {0}")]
    Family(String),
    /// No orbit at the start.
    #[error("no periodic orbit at the start value {param}: {iterations} Newton iterations, residual {residual:.3e}")]
    NoStart {
        /// Start value.
        param: f64,
        /// Iterations used.
        iterations: u32,
        /// Residual reached.
        residual: f64,
    },
}

/// Scaling between physical and scaled coordinates.
#[derive(Clone, Copy)]
struct Scale<const N: usize> {
    w: [f64; N],
    ly: f64,
    lp: f64,
}

impl<const N: usize> Scale<N> {
    fn hat(&self, y: &[f64; N], p: f64) -> DVector<f64> {
        DVector::from_fn(N + 1, |i, _| {
            if i < N {
                self.w[i] * y[i] / self.ly
            } else {
                p / self.lp
            }
        })
    }
    fn unhat(&self, z: &DVector<f64>) -> ([f64; N], f64) {
        (
            std::array::from_fn(|i| z[i] * self.ly / self.w[i]),
            z[N] * self.lp,
        )
    }
}

/// One evaluation at (y, p): the map with monodromy, ∂φ/∂p, the residual.
struct PointEval<const N: usize> {
    y: [f64; N],
    p: f64,
    map: MapResult<N>,
    g_p: [f64; N],
    residual: f64,
    amplitude: f64,
}

fn solver_err(e: SolverError) -> String {
    e.to_string()
}

fn evaluate<F: Family<N>, const N: usize, const M: usize>(
    fam: &F,
    y: &[f64; N],
    p: f64,
    opts: &ContOptions,
    work: &mut Work,
) -> Result<PointEval<N>, String> {
    let n = opts.shoot.period;
    let s = opts.shoot.samples_per_period;
    let eps = opts.fd_step * (opts.to - opts.from).abs();
    let sys = fam.at(p)?;
    let (sp, sm) = (fam.at(p + eps)?, fam.at(p - eps)?);
    let (main, (plus, minus)) = rayon::join(
        || orbit::map_with_monodromy::<F::System, N, M>(&sys, y, n, s),
        || rayon::join(|| orbit::map(&sp, y, n, 1), || orbit::map(&sm, y, n, 1)),
    );
    let (main, plus, minus) = (
        main.map_err(solver_err)?,
        plus.map_err(solver_err)?,
        minus.map_err(solver_err)?,
    );
    *work += main.work;
    *work += plus.work;
    *work += minus.work;
    let g_p = std::array::from_fn(|i| (plus.end[i] - minus.end[i]) / (2.0 * eps));
    let g: [f64; N] = std::array::from_fn(|i| main.end[i] - y[i]);
    let amplitude = orbit::weighted_amplitude(&sys, &main.samples);
    let residual = orbit::weighted_norm(&sys.weights(), &g) / amplitude;
    Ok(PointEval {
        y: *y,
        p,
        map: main,
        g_p,
        residual,
        amplitude,
    })
}

/// The (N+1)×(N+1) scaled Jacobian [Ĝ_ŷ Ĝ_p̂; tᵀ] and the scaled residual Ĝ.
fn bordered<const N: usize>(
    e: &PointEval<N>,
    sc: &Scale<N>,
    t: &DVector<f64>,
) -> (DMatrix<f64>, DVector<f64>) {
    let phi = e.map.monodromy.unwrap_or_else(SMatrix::zeros);
    let mut a = DMatrix::zeros(N + 1, N + 1);
    for i in 0..N {
        for j in 0..N {
            let d = if i == j { 1.0 } else { 0.0 };
            a[(i, j)] = sc.w[i] * (phi[(i, j)] - d) / sc.w[j];
        }
        a[(i, N)] = sc.w[i] * e.g_p[i] * sc.lp / sc.ly;
    }
    for j in 0..=N {
        a[(N, j)] = t[j];
    }
    let g = DVector::from_fn(N + 1, |i, _| {
        if i < N {
            sc.w[i] * (e.map.end[i] - e.y[i]) / sc.ly
        } else {
            0.0
        }
    });
    (a, g)
}

/// The unit tangent at a converged evaluation, oriented along `prev`.
fn tangent<const N: usize>(
    e: &PointEval<N>,
    sc: &Scale<N>,
    prev: &DVector<f64>,
) -> Option<DVector<f64>> {
    let (a, _) = bordered(e, sc, prev);
    let mut rhs = DVector::zeros(N + 1);
    rhs[N] = 1.0;
    let t = a.lu().solve(&rhs)?;
    let norm = t.norm();
    if !(norm.is_finite() && norm > 0.0) {
        return None;
    }
    let t = t / norm;
    Some(if t.dot(prev) < 0.0 { -t } else { t })
}

/// The scaled residual Ĝ = [w·(φ(y, p) − y)/L_y, t·(ẑ − ẑ_pred)] and the relative residual of
/// the state map alone (no monodromy, no ∂φ/∂p): one chord iteration's evaluation.
fn evaluate_plain<F: Family<N>, const N: usize>(
    fam: &F,
    z: &DVector<f64>,
    z_pred: &DVector<f64>,
    t: &DVector<f64>,
    sc: &Scale<N>,
    opts: &ContOptions,
    work: &mut Work,
) -> Result<(DVector<f64>, f64), String> {
    let (y, p) = sc.unhat(z);
    let sys = fam.at(p)?;
    let m = orbit::map(&sys, &y, opts.shoot.period, opts.shoot.samples_per_period)
        .map_err(solver_err)?;
    *work += m.work;
    let g: [f64; N] = std::array::from_fn(|i| m.end[i] - y[i]);
    let residual =
        orbit::weighted_norm(&sys.weights(), &g) / orbit::weighted_amplitude(&sys, &m.samples);
    let mut gh = DVector::zeros(N + 1);
    for i in 0..N {
        gh[i] = sc.w[i] * g[i] / sc.ly;
    }
    gh[N] = t.dot(&(z - z_pred));
    Ok((gh, residual))
}

/// Chord iterations of the corrector: each is one integration of the state alone, the extended
/// Jacobian being the one at the previous point `base` (its monodromy and ∂φ/∂p). Converges
/// linearly, at a rate of order of the step; iterations stop once the residual falls by less
/// than half in one. Returns the iterate and whether it met the tolerance.
#[allow(clippy::too_many_arguments)]
fn chord<F: Family<N>, const N: usize>(
    fam: &F,
    base: &PointEval<N>,
    z_pred: &DVector<f64>,
    t: &DVector<f64>,
    sc: &Scale<N>,
    opts: &ContOptions,
    work: &mut Work,
    iterations: &mut u32,
) -> (DVector<f64>, bool) {
    let mut z = z_pred.clone();
    let (a, _) = bordered(base, sc, t);
    let lu = a.lu();
    let mut last = f64::INFINITY;
    for _ in 0..CHORD_ITERATIONS {
        let Ok((g, residual)) = evaluate_plain(fam, &z, z_pred, t, sc, opts, work) else {
            break;
        };
        if residual <= opts.shoot.tol {
            return (z, true);
        }
        if !(residual < 0.5 * last) {
            break;
        }
        last = residual;
        let Some(dz) = lu.solve(&(-g)) else { break };
        if !dz.iter().all(|v| v.is_finite()) {
            break;
        }
        z += dz;
        *iterations += 1;
    }
    (z, false)
}

/// Most chord iterations per correction before Newton takes over.
const CHORD_ITERATIONS: u32 = 8;

/// Corrector from the prediction `z_pred` with the hyperplane normal `t`: chord iterations
/// with the extended Jacobian of `base` (the point the prediction starts from) while they
/// converge, Newton with the monodromy of each iterate after, and one evaluation with the
/// monodromy at the converged point (its multipliers and tangent). Returns the evaluation and
/// the corrector's iteration count in Newton-step equivalents (two chord steps count one).
fn correct<F: Family<N>, const N: usize, const M: usize>(
    fam: &F,
    base: Option<&PointEval<N>>,
    z_pred: &DVector<f64>,
    t: &DVector<f64>,
    sc: &Scale<N>,
    opts: &ContOptions,
    work: &mut Work,
) -> Result<(PointEval<N>, u32), String> {
    let mut chord_steps = 0;
    let mut z = match base {
        Some(b) if opts.chord => chord(fam, b, z_pred, t, sc, opts, work, &mut chord_steps).0,
        _ => z_pred.clone(),
    };
    let equivalent = chord_steps.div_ceil(2);
    for it in 0..=opts.max_corrector {
        let (y, p) = sc.unhat(&z);
        let e = evaluate::<F, N, M>(fam, &y, p, opts, work)?;
        if e.residual <= opts.shoot.tol {
            return Ok((e, it + equivalent));
        }
        if it == opts.max_corrector {
            break;
        }
        let (a, mut g) = bordered(&e, sc, t);
        g[N] = t.dot(&(&z - z_pred));
        let Some(dz) = a.lu().solve(&(-g)) else {
            return Err("singular corrector matrix".into());
        };
        if !dz.iter().all(|v| v.is_finite()) {
            return Err("non-finite corrector step".into());
        }
        z += dz;
    }
    Err("corrector did not converge".into())
}

/// det(Φ + I) sign: the product of (1 + μ) over the multipliers, real.
fn pd_test(mu: &[Complex<f64>]) -> f64 {
    mu.iter()
        .fold(Complex::new(1.0, 0.0), |acc, m| acc * (m + 1.0))
        .re
}

/// det(Φ − I): the product of (μ − 1) over the multipliers, real. Changes sign when a real
/// multiplier passes +1 (at a fold and at a branch point alike).
fn bp_test(mu: &[Complex<f64>]) -> f64 {
    mu.iter()
        .fold(Complex::new(1.0, 0.0), |acc, m| acc * (m - 1.0))
        .re
}

fn is_complex(m: &Complex<f64>) -> bool {
    m.im.abs() > 1e-9 * m.norm().max(1e-300)
}

/// Non-real multipliers outside the unit circle.
fn ns_count(mu: &[Complex<f64>]) -> usize {
    mu.iter()
        .filter(|m| is_complex(m) && m.norm() > 1.0)
        .count()
}

/// ∏ (|μ| − 1) over the non-real multipliers with Im μ > 0 (one per pair): changes sign when
/// one pair crosses the unit circle (1 if there are none).
fn ns_test(mu: &[Complex<f64>]) -> f64 {
    mu.iter()
        .filter(|m| is_complex(m) && m.im > 0.0)
        .map(|m| m.norm() - 1.0)
        .product()
}

/// The signs of the four test functions at a node (fold, branch point, period doubling,
/// Neimark–Sacker count).
fn signature<const N: usize>(n: &Node<N>) -> (bool, bool, bool, usize) {
    let mu = &n.orbit.multipliers;
    (
        n.t[N] > 0.0,
        bp_test(mu) > 0.0,
        pd_test(mu) > 0.0,
        ns_count(mu),
    )
}

/// Whether the middle `m` of the step from `a` to `b` shows a stability window that the ends
/// do not: a test function or the stability differs from both ends there, or the largest
/// multiplier's modulus departs from the mean of the ends' by more than half their distance
/// from the unit circle (at least 1e-3: a window whose multiplier leaves the circle by less
/// can still be stepped over).
fn hides_window<const N: usize>(a: &Node<N>, m: &Node<N>, b: &Node<N>) -> bool {
    if signature(m) != signature(a) || m.orbit.stable != a.orbit.stable {
        return true;
    }
    let (ra, rm, rb) = (
        a.orbit.max_abs_multiplier,
        m.orbit.max_abs_multiplier,
        b.orbit.max_abs_multiplier,
    );
    let margin = (ra - 1.0).abs().min((rb - 1.0).abs()).max(1e-3);
    (rm - 0.5 * (ra + rb)).abs() > 0.5 * margin
}

fn point_from<S: ForcedSystem<N>, const N: usize>(
    fam_sys: &S,
    e: &PointEval<N>,
    opts: &ContOptions,
    iterations: u32,
) -> Orbit<N> {
    let monodromy = e.map.monodromy.unwrap_or_else(SMatrix::zeros);
    let mu = orbit::multipliers(&monodromy);
    let max_abs = mu.first().map_or(0.0, |m| m.norm());
    let duration = opts.shoot.period as f64 * TAU / fam_sys.omega();
    let (amplitude, rms) = orbit::amplitude_rms(fam_sys, &e.map.samples, duration);
    Orbit {
        converged: true,
        period: opts.shoot.period,
        iterations,
        residual: e.residual,
        state: e.y,
        monodromy,
        multipliers: mu,
        max_abs_multiplier: max_abs,
        stable: max_abs < 1.0,
        amplitude,
        rms,
        work: Work::default(),
        transient_periods: 0,
    }
}

/// A converged point with what the test functions need.
struct Node<const N: usize> {
    e: PointEval<N>,
    orbit: Orbit<N>,
    t: DVector<f64>,
    z: DVector<f64>,
}

fn node<F: Family<N>, const N: usize>(
    fam: &F,
    e: PointEval<N>,
    sc: &Scale<N>,
    prev_t: &DVector<f64>,
    opts: &ContOptions,
    iterations: u32,
) -> Result<Node<N>, String> {
    let t = tangent(&e, sc, prev_t).ok_or("no tangent (singular extended Jacobian)")?;
    let sys = fam.at(e.p)?;
    let orbit = point_from(&sys, &e, opts, iterations);
    let z = sc.hat(&e.y, e.p);
    Ok(Node { e, orbit, t, z })
}

/// Continues the branch through the orbit `start` at `opts.from` (state at phase 0, need not be
/// converged: it is refined first), in the direction of `opts.to`. `M` must be N·(N+1).
/// `progress` is called with each new point's parameter.
pub fn continue_branch<F: Family<N>, const N: usize, const M: usize>(
    fam: &F,
    start: &[f64; N],
    opts: &ContOptions,
    progress: &(dyn Fn(f64) + Sync),
) -> Result<Branch<N>, ContError> {
    continue_branch_until::<F, N, M>(fam, start, opts, progress, &|_| None)
}

/// [`continue_branch`], ending also at the first new point for which `joins` names an earlier
/// branch (the caller's index): the run has reached a stretch computed before, and what lies
/// beyond is that branch's (used by the multi-start search, so that two runs do not trace,
/// and report, the same stretch twice). The point is kept, and the bifurcations between it and
/// the one before.
pub fn continue_branch_until<F: Family<N>, const N: usize, const M: usize>(
    fam: &F,
    start: &[f64; N],
    opts: &ContOptions,
    progress: &(dyn Fn(f64) + Sync),
    joins: &(dyn Fn(&BranchPoint<N>) -> Option<usize> + Sync),
) -> Result<Branch<N>, ContError> {
    opts.check()?;
    let mut work = Work::default();
    let sys0 = fam.at(opts.from).map_err(ContError::Family)?;
    let o0 = orbit::shoot::<F::System, N, M>(&sys0, start, &opts.shoot)?;
    work += o0.work;
    if !o0.converged {
        return Err(ContError::NoStart {
            param: opts.from,
            iterations: o0.iterations,
            residual: o0.residual,
        });
    }
    let dir = (opts.to - opts.from).signum();
    let mut sc = Scale {
        w: sys0.weights(),
        ly: 0.0,
        // The parameter scale: the interval the branch may use.
        lp: match opts.bounds {
            Some((a, b)) if a != b => (b - a).abs(),
            _ => (opts.to - opts.from).abs(),
        },
    };
    let e0 = evaluate::<F, N, M>(fam, &o0.state, opts.from, opts, &mut work)
        .map_err(ContError::Family)?;
    sc.ly = e0.amplitude;
    let mut t_init = DVector::zeros(N + 1);
    t_init[N] = dir;
    let first = node(fam, e0, &sc, &t_init, opts, o0.iterations).map_err(ContError::Family)?;
    let mut branch = Branch {
        points: vec![BranchPoint {
            param: opts.from,
            arclength: 0.0,
            orbit: first.orbit.clone(),
            tangent: first.t.iter().copied().collect(),
        }],
        bifurcations: Vec::new(),
        stop: String::new(),
        joined: None,
        work: Work::default(),
        locate_work: Work::default(),
        window_work: Work::default(),
    };
    progress(opts.from);
    let first_stable = first.orbit.stable;
    let mut cur = first;
    let mut h = opts.h0;
    let mut s = 0.0;
    // Arclength and parameter where the current unstable stretch began.
    let mut unstable_since: Option<(f64, f64)> = (!first_stable).then_some((0.0, opts.from));
    let (lo, hi) = match opts.bounds {
        Some((a, b)) => (a.min(b), a.max(b)),
        None => (opts.from.min(opts.to), opts.from.max(opts.to)),
    };
    let mut reuse: Option<(Node<N>, u32)> = None;
    // Halvings of the current step because a branch point in it could not be located.
    let mut bp_refinements = 0;
    let stop = loop {
        if branch.points.len() >= opts.max_points {
            break format!("{} points reached", opts.max_points);
        }
        // The metric follows the largest amplitude seen: rescale the current node.
        if cur.e.amplitude > sc.ly {
            let ratio = sc.ly / cur.e.amplitude;
            sc.ly = cur.e.amplitude;
            for i in 0..N {
                cur.t[i] *= ratio;
            }
            cur.t /= cur.t.norm();
            cur.z = sc.hat(&cur.e.y, cur.e.p);
        }
        // The middle of a step the window check rejected is the next attempt's point itself.
        let attempt = match reuse.take() {
            Some(found) => Ok(found),
            None => {
                let z_pred = &cur.z + &cur.t * h;
                correct::<F, N, M>(fam, Some(&cur.e), &z_pred, &cur.t, &sc, opts, &mut work)
                    .and_then(|(e, it)| node(fam, e, &sc, &cur.t, opts, it).map(|n| (n, it)))
            }
        };
        let (next, iters) = match attempt {
            Ok(v) => v,
            Err(reason) => {
                h *= 0.5;
                if h < opts.h_min {
                    break format!(
                        "step below {:e} at {} = {}: {reason}",
                        opts.h_min, "p", cur.e.p
                    );
                }
                continue;
            }
        };
        // Reject steps that turn the tangent by more than ~35°: too coarse to see what happened.
        if next.t.dot(&cur.t) < 0.8 && h > opts.h_min * 2.0 {
            h *= 0.5;
            continue;
        }
        // A step whose ends lie near the unit circle with the same test signs may have stepped
        // over a narrow stability window (two crossings in one step cancel): its middle is
        // checked and the step halved if it shows one.
        if opts.detect
            && opts.window_check
            && h > 4.0 * opts.h_min
            && signature(&cur) == signature(&next)
            && cur.orbit.stable == next.orbit.stable
            && (cur.orbit.max_abs_multiplier - 1.0)
                .abs()
                .min((next.orbit.max_abs_multiplier - 1.0).abs())
                < WINDOW_MARGIN
        {
            let z_mid = &cur.z + &cur.t * (0.5 * h);
            let mut w = Work::default();
            let mid = correct::<F, N, M>(fam, Some(&cur.e), &z_mid, &cur.t, &sc, opts, &mut w)
                .and_then(|(e, it)| node(fam, e, &sc, &cur.t, opts, it).map(|n| (n, it)));
            work += w;
            branch.window_work += w;
            match mid {
                Ok((m, _)) if !hides_window(&cur, &m, &next) => {}
                found => {
                    h *= 0.5;
                    reuse = found.ok();
                    continue;
                }
            }
        }
        let ds = (&next.z - &cur.z).norm();
        if opts.detect {
            let mut w = Work::default();
            let may_refine = bp_refinements < BP_REFINEMENTS && h > 4.0 * opts.h_min;
            let refine = locate_all::<F, N, M>(
                fam,
                &cur,
                &next,
                h,
                &sc,
                opts,
                may_refine,
                &mut w,
                &mut branch,
            );
            work += w;
            branch.locate_work += w;
            if refine {
                bp_refinements += 1;
                h *= 0.5;
                continue;
            }
        }
        bp_refinements = 0;
        s += ds;
        branch.points.push(BranchPoint {
            param: next.e.p,
            arclength: s,
            orbit: next.orbit.clone(),
            tangent: next.t.iter().copied().collect(),
        });
        progress(next.e.p);
        let p_next = next.e.p;
        cur = next;
        if let Some(k) = branch.points.last().and_then(joins) {
            branch.joined = Some(k);
            break format!("reached an earlier branch at p = {p_next}");
        }
        if iters <= 2 {
            h = (h * 1.6).min(opts.h_max);
        } else if iters >= 5 {
            h = (h * 0.6).max(opts.h_min);
        }
        if p_next < lo || p_next > hi {
            break "reached the end of the parameter range".to_string();
        }
        if cur.orbit.stable {
            unstable_since = None;
        } else if unstable_since.is_none() {
            unstable_since = Some((s, p_next));
        }
        if let (Some(span), Some((s0, p0))) = (opts.stop_unstable, unstable_since) {
            if s - s0 > span {
                break format!(
                    "unstable over more than {span} of arclength, since p = {p0}: no stable orbit on this branch there"
                );
            }
        }
    };
    branch.stop = stop;
    branch.work = work;
    Ok(branch)
}

/// A step over which a branch point was detected but could not be located is halved and tried
/// again up to this many times. det(Φ − I) changing sign while dp/ds does not is also what a
/// step shows that holds two events (two folds and a multiplier through +1 between them, or a
/// jump onto another orbit): the branch between its ends is then no smooth curve along which
/// the parameter runs one way, and the locator's interpolant is on no branch. A shorter step
/// separates the events, or shows a branch point that can be located.
const BP_REFINEMENTS: u32 = 4;

/// Detects sign changes of the test functions between `a` and `b` and locates each. Returns
/// true, having recorded nothing, when `may_refine` is set and a branch point it had to locate
/// could not be (the step is then to be halved, see [`BP_REFINEMENTS`]).
#[allow(clippy::too_many_arguments)]
fn locate_all<F: Family<N>, const N: usize, const M: usize>(
    fam: &F,
    a: &Node<N>,
    b: &Node<N>,
    h: f64,
    sc: &Scale<N>,
    opts: &ContOptions,
    may_refine: bool,
    work: &mut Work,
    branch: &mut Branch<N>,
) -> bool {
    let after = branch.points.len() - 1;
    type Test<const N: usize> = fn(&Node<N>) -> f64;
    let fold: Test<N> = |n| n.t[N];
    let bp: Test<N> = |n| bp_test(&n.orbit.multipliers);
    let pd: Test<N> = |n| pd_test(&n.orbit.multipliers);
    let ns: Test<N> = |n| ns_test(&n.orbit.multipliers);
    let mut found = Vec::new();
    if fold(a).signum() != fold(b).signum() {
        found.push((BifurcationKind::Fold, fold));
    } else if bp(a).signum() != bp(b).signum() {
        found.push((BifurcationKind::BranchPoint, bp));
    }
    if pd(a).signum() != pd(b).signum() {
        found.push((BifurcationKind::PeriodDoubling, pd));
    }
    if ns_count(&a.orbit.multipliers) != ns_count(&b.orbit.multipliers)
        && ns(a).signum() != ns(b).signum()
    {
        found.push((BifurcationKind::NeimarkSacker, ns));
    }
    let skip = opts.locate == Locate::StabilityChanges && a.orbit.stable == b.orbit.stable;
    for (kind, test) in found {
        let mut bif = if skip {
            estimate(a, b, test)
        } else if kind == BifurcationKind::BranchPoint {
            let bif = branch_point::locate::<F, N, M>(fam, a, b, sc, opts, work);
            // The branch point is the first event found, so nothing is recorded yet.
            if !bif.located && may_refine {
                return true;
            }
            bif
        } else {
            locate::<F, N, M>(fam, a, b, h, sc, opts, work, test)
        };
        bif.kind = kind;
        bif.after_point = after;
        if kind == BifurcationKind::PeriodDoubling {
            bif.eigenvector = pd_eigenvector(&bif.orbit.monodromy);
        }
        branch.bifurcations.push(bif);
    }
    false
}

/// The bifurcation between `a` and `b` at the linear interpolation of `test`, not located: the
/// orbit is the nearer neighbour's.
fn estimate<const N: usize>(a: &Node<N>, b: &Node<N>, test: fn(&Node<N>) -> f64) -> Bifurcation<N> {
    let (fa, fb) = (test(a), test(b));
    let x = if fa != fb && (fa - fb).is_finite() {
        (fa / (fa - fb)).clamp(0.0, 1.0)
    } else {
        0.5
    };
    Bifurcation {
        kind: BifurcationKind::Fold,
        param: a.e.p + x * (b.e.p - a.e.p),
        orbit: if x < 0.5 {
            a.orbit.clone()
        } else {
            b.orbit.clone()
        },
        located: false,
        after_point: 0,
        eigenvector: None,
    }
}

/// Illinois regula falsi on the arclength step from `a` for a zero of `test`.
#[allow(clippy::too_many_arguments)]
fn locate<F: Family<N>, const N: usize, const M: usize>(
    fam: &F,
    a: &Node<N>,
    b: &Node<N>,
    h: f64,
    sc: &Scale<N>,
    opts: &ContOptions,
    work: &mut Work,
    test: fn(&Node<N>) -> f64,
) -> Bifurcation<N> {
    let (mut ha, mut fa) = (0.0, test(a));
    let (mut hb, mut fb) = (h, test(b));
    let mut best: (f64, Orbit<N>) = if fa.abs() < fb.abs() {
        (a.e.p, a.orbit.clone())
    } else {
        (b.e.p, b.orbit.clone())
    };
    let mut best_f = fa.abs().min(fb.abs());
    let mut side = 0;
    let mut located = false;
    let tol_p = opts.locate_tol * b.e.p.abs().max(a.e.p.abs()).max(1e-300);
    for _ in 0..60 {
        if (hb - ha).abs() * sc.lp <= tol_p {
            located = true;
            break;
        }
        let hm = if fb != fa {
            let x = hb - fb * (hb - ha) / (fb - fa);
            if x > ha.min(hb) && x < ha.max(hb) {
                x
            } else {
                0.5 * (ha + hb)
            }
        } else {
            0.5 * (ha + hb)
        };
        let z_pred = &a.z + &a.t * hm;
        let Ok((e, it)) = correct::<F, N, M>(fam, Some(&a.e), &z_pred, &a.t, sc, opts, work) else {
            break;
        };
        let Ok(n) = node(fam, e, sc, &a.t, opts, it) else {
            break;
        };
        let fm = test(&n);
        if fm.abs() < best_f {
            best_f = fm.abs();
            best = (n.e.p, n.orbit.clone());
        }
        if fm == 0.0 {
            located = true;
            break;
        }
        if fm.signum() == fa.signum() {
            ha = hm;
            fa = fm;
            if side == -1 {
                fb *= 0.5;
            }
            side = -1;
        } else {
            hb = hm;
            fb = fm;
            if side == 1 {
                fa *= 0.5;
            }
            side = 1;
        }
    }
    Bifurcation {
        kind: BifurcationKind::Fold,
        param: best.0,
        orbit: best.1,
        located,
        after_point: 0,
        eigenvector: None,
    }
}

/// The real eigenvector of Φ for the multiplier nearest −1, normalised to unit maximum norm.
fn pd_eigenvector<const N: usize>(phi: &SMatrix<f64, N, N>) -> Option<[f64; N]> {
    let mu = orbit::multipliers(phi);
    let m = mu
        .iter()
        .filter(|m| !is_complex(m))
        .min_by(|a, b| (a.re + 1.0).abs().total_cmp(&(b.re + 1.0).abs()))?;
    // Null vector of Φ − μI by the SVD: the right singular vector of the smallest value.
    let a = DMatrix::from_column_slice(N, N, phi.as_slice()) - DMatrix::identity(N, N) * m.re;
    let svd = a.svd(false, true);
    let v_t = svd.v_t?;
    let (k, _) = svd
        .singular_values
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))?;
    let v: [f64; N] = std::array::from_fn(|i| v_t[(k, i)]);
    let big = v.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    (big > 0.0).then(|| v.map(|x| x / big))
}

/// Branch switching at a period doubling: the period-2n orbit near `bif`, from its state moved
/// by ±`size` (then 4 and 16 times that) along the critical eigenvector (in the weighted norm, relative to the orbit's
/// weighted amplitude) at p = bif.param ± `dp`. Returns the first period-2n orbit found that
/// differs from the period-n orbit by more than `size`/10, with its parameter value.
pub fn switch_period_doubling<F: Family<N>, const N: usize, const M: usize>(
    fam: &F,
    bif: &Bifurcation<N>,
    opts: &ShootOptions,
    size: f64,
    dp: f64,
) -> Option<(f64, Orbit<N>)> {
    let v = bif.eigenvector?;
    let mut o2 = *opts;
    o2.period = opts.period * 2;
    for dp_s in [dp, -dp] {
        let p = bif.param + dp_s;
        let Ok(sys) = fam.at(p) else { continue };
        let w = sys.weights();
        let amp = orbit::weighted_norm(
            &w,
            &std::array::from_fn(|i| {
                bif.orbit.amplitude[i].max((bif.orbit.state[i] - sys.reference()[i]).abs())
            }),
        );
        let vn = orbit::weighted_norm(&w, &v);
        for (k, sign) in [
            (1.0, 1.0),
            (1.0, -1.0),
            (4.0, 1.0),
            (4.0, -1.0),
            (16.0, 1.0),
            (16.0, -1.0),
        ] {
            let size = size * k;
            let y: [f64; N] =
                std::array::from_fn(|i| bif.orbit.state[i] + sign * size * amp / vn * v[i]);
            let Ok(o) = orbit::refine::<F::System, N, M>(&sys, &y, &o2) else {
                continue;
            };
            if !o.converged {
                continue;
            }
            // A genuine period-2n orbit: its state after n periods differs from its start.
            let Ok(half) = orbit::map(&sys, &o.state, opts.period, 1) else {
                continue;
            };
            let d: [f64; N] = std::array::from_fn(|i| half.end[i] - o.state[i]);
            if orbit::weighted_norm(&w, &d) > 0.1 * size / k * amp {
                return Some((p, o));
            }
        }
    }
    None
}

pub use super::ballscrew::BallScrewFamily;
