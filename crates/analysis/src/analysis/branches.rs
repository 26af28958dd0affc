//! The stable periodic branches over a parameter range by multi-start continuation.
//!
//! One branch followed from one end of a range can wind for ever through a band where the
//! period-n orbit is unstable (at F0 = 6000 N the period-1 branch of the ball screw passes
//! 775 bifurcations between 9000 and 1217 rad/s, at the cost of a brute-force sweep).
//! What a user of a frequency response wants there is the periodic motion that can be seen:
//! the stable branches, where each one begins and ends, and the jumps between them. So:
//!
//! 1. **Seeds**: `seeds` parameter values evenly spaced over the range; at each, shooting from
//!    the system's start state, once after the shooting transient (the orbit nearest rest, e.g.
//!    the non-resonant branch of a hysteresis loop) and once after a transient of
//!    `transient_time` (at least the shooting transient's periods: the attractor reached from
//!    rest); one attempt each, no restarts, all in parallel. The transient is a time,
//!    not a number of periods, because the decay of a start error is: a lightly damped system
//!    needs a few of its slowest decay times to come near its attractor at any forcing
//!    frequency. The long transient runs at tolerances loosened [`TRANSIENT_LOOSENING`]-fold
//!    (it only brings the state near the attractor; Newton then works at the system's own),
//!    tries Newton early once it has settled into the orbit's linear neighbourhood
//!    ([`shoot_settled`]), and a transient still moving by more than [`NOT_SETTLING`] of its
//!    amplitude in its last period (chaotic, quasi-periodic or of another period) is not shot.
//! 2. **Branches**: from each stable seed not already on a computed branch, continuation in both
//!    directions, each run ending at the range's end or once the branch has been unstable over
//!    `unstable_span` of scaled arclength (the folds, period doublings and Neimark–Sacker points
//!    where it loses stability are on the way and located), or once it reaches a stable stretch
//!    of a branch computed from an earlier seed (a run enters another's curve through one of
//!    its ends, having traced what lies beyond: stopping there leaves no gap, and no stretch,
//!    nor its bifurcations, is reported twice).
//!
//! A stable branch that no seed lands on is missed (as a brute-force sweep misses a window
//! narrower than its grid step); more seeds find narrower ones.

use super::continuation::{self, Branch, ContError, ContOptions, Family};
use super::orbit::{self, ForcedSystem, OrbitError, Work};
use rayon::prelude::*;

/// What became of one seed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SeedOutcome {
    /// Shooting found no orbit (chaotic or quasi-periodic motion, or a slow transient).
    NotConverged,
    /// The long transient had not settled onto a periodic motion of the period sought (its
    /// stroboscopic map moved the state by more than [`NOT_SETTLING`] of the amplitude in the
    /// last period): no shooting was tried.
    NotSettling,
    /// An unstable orbit: not a start for a stable branch.
    Unstable,
    /// A stable orbit on a branch already computed from an earlier seed.
    Covered,
    /// A stable orbit: the branches were continued from it.
    Started,
    /// The system or the solver failed there.
    Failed,
}

impl SeedOutcome {
    /// A short name for reports.
    pub fn name(&self) -> &'static str {
        match self {
            SeedOutcome::NotConverged => "no orbit",
            SeedOutcome::NotSettling => "not settling",
            SeedOutcome::Unstable => "unstable",
            SeedOutcome::Covered => "on a branch",
            SeedOutcome::Started => "start",
            SeedOutcome::Failed => "failed",
        }
    }
}

/// The result of [`stable_branches`].
#[derive(Clone, Debug)]
pub struct Branches<const N: usize> {
    /// Each seed's parameter and outcome, in parameter order, two per value: from the shooting
    /// transient, then from the long transient; then one per further start state of
    /// [`stable_branches_from`], in their order.
    pub seeds: Vec<(f64, SeedOutcome)>,
    /// The continued runs, two per started seed (towards `from`, then towards `to`; one for a
    /// seed at an end of the range).
    pub branches: Vec<Branch<N>>,
    /// Integrator work, seeds included.
    pub work: Work,
    /// The part of `work` spent shooting at the seeds (transients included).
    pub seed_work: Work,
}

/// Settings of the multi-start search.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SeedOptions {
    /// Seeds over the range, 2 to 100000.
    pub seeds: usize,
    /// `stop_unstable` of each run when the continuation options leave it unset.
    pub unstable_span: f64,
    /// Transient before shooting at a seed (s of the system's time), at most 1e4 periods.
    pub transient_time: f64,
}

impl SeedOptions {
    fn check(&self) -> Result<(), OrbitError> {
        let bad = |m: &str| Err(OrbitError::Options(m.to_string()));
        if !(2..=100_000).contains(&self.seeds) {
            return bad("seeds must be 2..=100000");
        }
        if !(self.unstable_span > 0.0 && self.unstable_span.is_finite()) {
            return bad("the unstable span must be a positive arclength");
        }
        if !(self.transient_time >= 0.0 && self.transient_time.is_finite()) {
            return bad("the seed transient must be a time >= 0");
        }
        Ok(())
    }
}

/// Most transient periods at a seed, whatever `transient_time` asks.
const MAX_SEED_PERIODS: u64 = 10_000;

/// A seed's shooting: the orbit (none when its transient did not settle) and the work done.
#[derive(Clone, Debug)]
pub struct Shot<const N: usize> {
    /// The orbit Newton found (converged or not), or none for a transient not settling.
    pub orbit: Option<orbit::Orbit<N>>,
    /// Integrator work, the transient included.
    pub work: Work,
}

/// A long seed transient that moves the state by more than this share of the orbit's weighted
/// amplitude over its last period (the stroboscopic residual) has not settled onto a periodic
/// motion of the period sought: chaotic, quasi-periodic or of another period. A stable orbit
/// approached from rest is, after a few decay times, within a few per cent of the amplitude,
/// and its residual at most about twice that.
pub const NOT_SETTLING: f64 = 0.1;

/// A transient whose residual is below this share of the amplitude at a checkpoint is tried
/// by Newton before its end (see [`shoot_settled`]).
pub const SETTLED: f64 = 0.02;

/// The system with its solver tolerances loosened by [`TRANSIENT_LOOSENING`] (the relative one
/// to at most [`TRANSIENT_REL_TOL`]): the long seed transients only bring the state near the
/// attractor for Newton, which then runs at the system's own tolerances.
struct Loosened<'a, S>(&'a S);

/// Factor on the solver tolerances of a long seed transient.
pub const TRANSIENT_LOOSENING: f64 = 100.0;

/// Loosest relative tolerance of a long seed transient.
pub const TRANSIENT_REL_TOL: f64 = 1e-5;

impl<S: ForcedSystem<N>, const N: usize> ForcedSystem<N> for Loosened<'_, S> {
    fn omega(&self) -> f64 {
        self.0.omega()
    }
    #[inline]
    fn rhs(&self, t: f64, y: &[f64; N], dy: &mut [f64; N]) {
        self.0.rhs(t, y, dy)
    }
    fn jacobian(&self, t: f64, y: &[f64; N]) -> [[f64; N]; N] {
        self.0.jacobian(t, y)
    }
    fn variational(&self, t: f64, y: &[f64; N], cols: &[f64], dcols: &mut [f64]) {
        self.0.variational(t, y, cols, dcols)
    }
    fn tolerances(&self) -> ([f64; N], f64) {
        let (abs, rel) = self.0.tolerances();
        let rel_new = (rel * TRANSIENT_LOOSENING).min(TRANSIENT_REL_TOL).max(rel);
        let f = rel_new / rel;
        (abs.map(|a| a * f), rel_new)
    }
    fn max_step(&self) -> f64 {
        self.0.max_step()
    }
    fn weights(&self) -> [f64; N] {
        self.0.weights()
    }
    fn reference(&self) -> [f64; N] {
        self.0.reference()
    }
}

/// Shooting after a long transient of `periods` forcing periods from `start`, in five stages.
/// After the second, third and fourth, when the stroboscopic residual is below [`SETTLED`],
/// Newton is tried; its orbit is taken if it is stable, within [`SETTLED`] of the amplitude of
/// the transient's state, and one more period of the transient follows its linearisation (the
/// deviation of the transient from y* + Φ·(y − y*) is at most a quarter of the predicted
/// change (Φ − I)·(y − y*)): the transient is then inside the orbit's basin, in its linear
/// neighbourhood, and would have converged to it. Otherwise the transient goes on. At the end,
/// a transient still moving by more than [`NOT_SETTLING`] in a period is not shot at all (none
/// returned); else Newton from its end, as [`orbit::shoot`] would.
pub fn shoot_settled<S: ForcedSystem<N>, const N: usize, const M: usize>(
    sys: &S,
    start: &[f64; N],
    periods: u64,
    opts: &orbit::ShootOptions,
) -> Result<Shot<N>, OrbitError> {
    opts.check()?;
    let n = opts.period as u64;
    let w = sys.weights();
    let mut work = Work::default();
    let stages: Vec<u64> = if periods >= 10 * n {
        (2..=5).map(|k| periods * k / 5).collect()
    } else {
        vec![periods]
    };
    let mut y = *start;
    let mut done = 0u64;
    for (i, &stage) in stages.iter().enumerate() {
        let last = i + 1 == stages.len();
        // The transient up to the stage, its last n periods sampled for the residual.
        let ahead = stage.saturating_sub(done + n);
        y = orbit::transient(&Loosened(sys), &y, ahead, &mut work)?;
        let m = orbit::map(&Loosened(sys), &y, opts.period, opts.samples_per_period)?;
        work += m.work;
        done += ahead + n;
        let amp = orbit::weighted_amplitude(sys, &m.samples);
        let step: [f64; N] = std::array::from_fn(|k| m.end[k] - y[k]);
        let residual = orbit::weighted_norm(&w, &step) / amp;
        y = m.end;
        if last {
            if !(residual <= NOT_SETTLING) {
                return Ok(Shot { orbit: None, work });
            }
            let mut o = orbit::refine::<S, N, M>(sys, &y, opts)?;
            work += o.work;
            o.work = work;
            o.transient_periods = done;
            return Ok(Shot {
                orbit: Some(o),
                work,
            });
        }
        if residual > SETTLED {
            continue;
        }
        let mut o = orbit::refine::<S, N, M>(sys, &y, opts)?;
        work += o.work;
        if !o.stable {
            continue;
        }
        let e: [f64; N] = std::array::from_fn(|k| y[k] - o.state[k]);
        if orbit::weighted_norm(&w, &e) > SETTLED * amp {
            continue;
        }
        let next = orbit::map(&Loosened(sys), &y, opts.period, 1)?;
        work += next.work;
        done += n;
        let phi = o.monodromy;
        let pe = phi * nalgebra::SVector::<f64, N>::from_column_slice(&e);
        let dev: [f64; N] = std::array::from_fn(|k| next.end[k] - o.state[k] - pe[k]);
        let change: [f64; N] = std::array::from_fn(|k| pe[k] - e[k]);
        let linear = orbit::weighted_norm(&w, &dev) <= 0.25 * orbit::weighted_norm(&w, &change);
        y = next.end;
        if linear {
            o.work = work;
            o.transient_periods = done;
            return Ok(Shot {
                orbit: Some(o),
                work,
            });
        }
    }
    unreachable!("the last stage returns")
}

/// Whether the orbit `state` at `p` lies on a stable stretch of `b`: two neighbouring points,
/// one of them at least stable, bracket p and the state is within 1 % of the orbit's weighted
/// amplitude of the linear interpolation between them. (One stable end is enough: the stretch
/// next to a stability change, where seeds and runs arrive, counts.)
fn on_branch<S: ForcedSystem<N>, const N: usize>(
    sys: &S,
    b: &Branch<N>,
    p: f64,
    state: &[f64; N],
) -> bool {
    let w = sys.weights();
    b.points.windows(2).any(|ab| {
        let (a, c) = (&ab[0], &ab[1]);
        if !(a.orbit.stable || c.orbit.stable) {
            return false;
        }
        let (lo, hi) = (a.param.min(c.param), a.param.max(c.param));
        if p < lo || p > hi || hi == lo {
            return false;
        }
        let x = (p - a.param) / (c.param - a.param);
        let d: [f64; N] = std::array::from_fn(|i| {
            state[i] - (a.orbit.state[i] + x * (c.orbit.state[i] - a.orbit.state[i]))
        });
        let amp = orbit::weighted_norm(&w, &a.orbit.amplitude).max(1e-300);
        orbit::weighted_norm(&w, &d) <= 1e-2 * amp
    })
}

/// The earlier branch whose stable stretch the stable point `pt` lies on (see [`on_branch`]).
fn joins<F: Family<N>, const N: usize>(
    fam: &F,
    earlier: &[Branch<N>],
    pt: &continuation::BranchPoint<N>,
) -> Option<usize> {
    if !pt.orbit.stable {
        return None;
    }
    let sys = fam.at(pt.param).ok()?;
    earlier
        .iter()
        .position(|b| on_branch(&sys, b, pt.param, &pt.orbit.state))
}

/// What a seed's orbit `o` at `p` starts: nothing when it did not converge, is unstable or lies
/// on a branch computed so far; else the runs from it both ways (one way at an end of the
/// range), appended to `branches`, their work added to `work`.
#[allow(clippy::too_many_arguments)]
fn start_runs<F: Family<N>, const N: usize, const M: usize>(
    fam: &F,
    sys: &F::System,
    p: f64,
    o: &orbit::Orbit<N>,
    run: &ContOptions,
    branches: &mut Vec<Branch<N>>,
    work: &mut Work,
    progress: &(dyn Fn(f64) + Sync),
) -> Result<SeedOutcome, ContError> {
    if !o.converged {
        return Ok(SeedOutcome::NotConverged);
    }
    if !o.stable {
        return Ok(SeedOutcome::Unstable);
    }
    if branches.iter().any(|b| on_branch(sys, b, p, &o.state)) {
        return Ok(SeedOutcome::Covered);
    }
    let ends: Vec<f64> = [run.from, run.to].into_iter().filter(|&e| e != p).collect();
    let earlier: &[Branch<N>] = branches;
    let runs: Vec<Result<Branch<N>, ContError>> = ends
        .par_iter()
        .map(|&end| {
            let o2 = ContOptions {
                from: p,
                to: end,
                shoot: orbit::ShootOptions {
                    transient_periods: 0,
                    ..run.shoot
                },
                ..*run
            };
            continuation::continue_branch_until::<F, N, M>(fam, &o.state, &o2, progress, &|pt| {
                joins(fam, earlier, pt)
            })
        })
        .collect();
    for r in runs {
        let b = r?;
        *work += b.work;
        branches.push(b);
    }
    Ok(SeedOutcome::Started)
}

/// The stable periodic branches of `fam` over [opts.from, opts.to] (see the module text).
/// `start` gives each seed's start state (e.g. the equilibrium); `opts.stop_unstable`, when
/// unset, becomes `unstable_span`. `progress` is called with each new branch point's
/// parameter.
pub fn stable_branches<F: Family<N>, const N: usize, const M: usize>(
    fam: &F,
    start: &(dyn Fn(&F::System) -> [f64; N] + Sync),
    seed: &SeedOptions,
    opts: &ContOptions,
    progress: &(dyn Fn(f64) + Sync),
) -> Result<Branches<N>, ContError> {
    stable_branches_from::<F, N, M>(fam, start, &[], seed, opts, progress)
}

/// Most start states [`stable_branches_from`] takes besides its seeds.
pub const MAX_START_STATES: usize = 100_000;

/// [`stable_branches`] with more start states: `states` are (parameter, state at phase 0)
/// pairs, e.g. the end states of the points of a brute-force sweep up and down the range
/// where it found period-n motion. After the seeds, each state in order that is not within 1 %
/// of a stable stretch of a branch computed so far is shot at directly (Newton from the state,
/// no transient: it is already the attractor of a long run, one attempt, all of them in
/// parallel), and from each stable orbit not yet on a branch the branches are continued as
/// from a seed. This finds the stable branches that a sweep follows and runs from the start
/// state do not reach: the resonant branch of a hysteresis loop that only an up sweep stays
/// on, or a branch whose whole stable stretch lies between two seeds. Their outcomes follow
/// the seeds' in [`Branches::seeds`]. States outside the range are left out (outcome
/// `Failed`); at most [`MAX_START_STATES`].
pub fn stable_branches_from<F: Family<N>, const N: usize, const M: usize>(
    fam: &F,
    start: &(dyn Fn(&F::System) -> [f64; N] + Sync),
    states: &[(f64, [f64; N])],
    seed: &SeedOptions,
    opts: &ContOptions,
    progress: &(dyn Fn(f64) + Sync),
) -> Result<Branches<N>, ContError> {
    opts.check()?;
    seed.check()?;
    if states.len() > MAX_START_STATES {
        return Err(OrbitError::Options(format!(
            "at most {MAX_START_STATES} start states besides the seeds"
        ))
        .into());
    }
    let seeds = seed.seeds;
    let (from, to) = (opts.from, opts.to);
    let values: Vec<f64> = (0..seeds)
        .map(|i| from + (to - from) * i as f64 / (seeds - 1) as f64)
        .collect();
    // Two starts per value: the shooting transient from the start state (the orbit nearest
    // rest, e.g. the non-resonant branch of a hysteresis loop), and the long transient (the
    // attractor reached from rest).
    let starts: Vec<(f64, bool)> = values
        .iter()
        .flat_map(|&p| [(p, false), (p, true)])
        .collect();
    let shot: Vec<Option<Shot<N>>> = starts
        .par_iter()
        .map(|&(p, long)| {
            let sys = fam.at(p).ok()?;
            let seed_shoot = orbit::ShootOptions {
                max_restarts: 0,
                ..opts.shoot
            };
            if long {
                let n = (seed.transient_time * sys.omega() / std::f64::consts::TAU).ceil();
                let periods = opts
                    .shoot
                    .transient_periods
                    .max(n.min(MAX_SEED_PERIODS as f64) as u64);
                shoot_settled::<F::System, N, M>(&sys, &start(&sys), periods, &seed_shoot).ok()
            } else {
                orbit::shoot::<F::System, N, M>(&sys, &start(&sys), &seed_shoot)
                    .ok()
                    .map(|o| Shot {
                        work: o.work,
                        orbit: Some(o),
                    })
            }
        })
        .collect();
    let mut work = Work::default();
    let mut seed_work = Work::default();
    let mut outcomes = Vec::with_capacity(seeds);
    let mut branches: Vec<Branch<N>> = Vec::new();
    let run = ContOptions {
        bounds: Some((from.min(to), from.max(to))),
        stop_unstable: opts.stop_unstable.or(Some(seed.unstable_span)),
        ..*opts
    };
    for (&(p, _), s) in starts.iter().zip(&shot) {
        let (Some(shot), Ok(sys)) = (s, fam.at(p)) else {
            outcomes.push((p, SeedOutcome::Failed));
            continue;
        };
        work += shot.work;
        seed_work += shot.work;
        let Some(o) = &shot.orbit else {
            outcomes.push((p, SeedOutcome::NotSettling));
            continue;
        };
        let outcome =
            start_runs::<F, N, M>(fam, &sys, p, o, &run, &mut branches, &mut work, progress)?;
        outcomes.push((p, outcome));
    }
    // The further start states: those off the branches so far shot at in parallel, then taken
    // in order as the seeds are.
    let (lo, hi) = (from.min(to), from.max(to));
    let off: Vec<Option<orbit::Orbit<N>>> = states
        .par_iter()
        .map(|(p, y)| {
            if !(*p >= lo && *p <= hi) {
                return None;
            }
            let sys = fam.at(*p).ok()?;
            if branches.iter().any(|b| on_branch(&sys, b, *p, y)) {
                return None;
            }
            let direct = orbit::ShootOptions {
                max_restarts: 0,
                transient_periods: 0,
                ..opts.shoot
            };
            orbit::shoot::<F::System, N, M>(&sys, y, &direct).ok()
        })
        .collect();
    for ((p, y), shot) in states.iter().zip(off) {
        let sys = match fam.at(*p) {
            Ok(sys) if *p >= lo && *p <= hi => sys,
            _ => {
                outcomes.push((*p, SeedOutcome::Failed));
                continue;
            }
        };
        let Some(o) = shot else {
            let on = branches.iter().any(|b| on_branch(&sys, b, *p, y));
            outcomes.push((
                *p,
                if on {
                    SeedOutcome::Covered
                } else {
                    SeedOutcome::NotConverged
                },
            ));
            continue;
        };
        work += o.work;
        seed_work += o.work;
        let outcome =
            start_runs::<F, N, M>(fam, &sys, *p, &o, &run, &mut branches, &mut work, progress)?;
        outcomes.push((*p, outcome));
    }
    Ok(Branches {
        seeds: outcomes,
        branches,
        work,
        seed_work,
    })
}

/// The parameter intervals within [lo, hi] where some branch of `found` is stable, merged, in
/// increasing order: stretches between neighbouring stable points, and on a step from a stable
/// point to an unstable one, the stretch from the stable point to the bifurcation nearest it in
/// the step (where the orbit loses stability: located when the search locates stability
/// changes, else the regula-falsi estimate between the two). A run's last step may pass the
/// end of the range: it is cut there.
pub fn stable_intervals<const N: usize>(found: &Branches<N>, lo: f64, hi: f64) -> Vec<(f64, f64)> {
    let (lo, hi) = (lo.min(hi), lo.max(hi));
    let mut iv: Vec<(f64, f64)> = Vec::new();
    for b in &found.branches {
        for (i, w) in b.points.windows(2).enumerate() {
            let (s0, s1) = (w[0].orbit.stable, w[1].orbit.stable);
            let ends = if s0 && s1 {
                Some((w[0].param, w[1].param))
            } else if s0 != s1 {
                // The stability change in this step: the first bifurcation after a stable start,
                // the last one before a stable end (bifurcations are in arclength order).
                let mut inside = b.bifurcations.iter().filter(|f| f.after_point == i);
                let change = if s0 {
                    inside.next()
                } else {
                    inside.next_back()
                };
                change.map(|f| (if s0 { w[0].param } else { w[1].param }, f.param))
            } else {
                None
            };
            if let Some((x, y)) = ends {
                let (a, e) = (x.min(y), x.max(y));
                if e > lo && a < hi {
                    iv.push((a.max(lo), e.min(hi)));
                }
            }
        }
    }
    iv.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut merged: Vec<(f64, f64)> = Vec::new();
    for (a, b) in iv {
        match merged.last_mut() {
            Some(m) if a <= m.1 => m.1 = m.1.max(b),
            _ => merged.push((a, b)),
        }
    }
    merged
}

pub use super::ballscrew::{
    seeded_search, seeded_search_from, sweep_seed_states, sweep_start_states, DEFAULT_UNSTABLE_SPAN,
};

/// Stable intervals against the period-n points of brute-force sweeps on a grid of spacing
/// `step` (see [`compare_intervals`]).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct IntervalComparison {
    /// Sweep points (up or down) of period n farther than one step from every stable interval:
    /// a stable motion the search missed.
    pub missed: Vec<f64>,
    /// Grid points inside a stable interval with no period-n sweep point (up or down) within one
    /// step: a stable orbit the sweeps did not reach (they are on another attractor there, or
    /// the interval is wrong).
    pub unseen: Vec<f64>,
}

/// Compares `intervals` (from [`stable_intervals`]) with brute-force sweeps: `points` are the
/// grid values, each with whether the up and the down sweep found period-n motion there, and
/// `step` the grid spacing. Equal within one sweep step when both lists are empty.
pub fn compare_intervals(
    intervals: &[(f64, f64)],
    points: &[(f64, bool, bool)],
    step: f64,
) -> IntervalComparison {
    let near = |w: f64, tol: f64| intervals.iter().any(|&(a, b)| a - tol <= w && w <= b + tol);
    let tol = step * (1.0 + 1e-9);
    let mut c = IntervalComparison::default();
    for &(w, up, down) in points {
        if (up || down) && !near(w, tol) {
            c.missed.push(w);
        }
        let seen = points
            .iter()
            .any(|&(v, u, d)| (u || d) && (v - w).abs() <= tol);
        if near(w, 0.0) && !seen {
            c.unseen.push(w);
        }
    }
    c
}
