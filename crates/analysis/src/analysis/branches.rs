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
//!    frequency.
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
    /// transient, then from the long transient.
    pub seeds: Vec<(f64, SeedOutcome)>,
    /// The continued runs, two per started seed (towards `from`, then towards `to`; one for a
    /// seed at an end of the range).
    pub branches: Vec<Branch<N>>,
    /// Integrator work, seeds included.
    pub work: Work,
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
    opts.check()?;
    seed.check()?;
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
    let shot: Vec<Option<orbit::Orbit<N>>> = starts
        .par_iter()
        .map(|&(p, long)| {
            let sys = fam.at(p).ok()?;
            let periods = if long {
                let n = (seed.transient_time * sys.omega() / std::f64::consts::TAU).ceil();
                opts.shoot
                    .transient_periods
                    .max(n.min(MAX_SEED_PERIODS as f64) as u64)
            } else {
                opts.shoot.transient_periods
            };
            let seed_shoot = orbit::ShootOptions {
                max_restarts: 0,
                transient_periods: periods,
                ..opts.shoot
            };
            orbit::shoot::<F::System, N, M>(&sys, &start(&sys), &seed_shoot).ok()
        })
        .collect();
    let mut work = Work::default();
    let mut outcomes = Vec::with_capacity(seeds);
    let mut branches: Vec<Branch<N>> = Vec::new();
    let run = ContOptions {
        bounds: Some((from.min(to), from.max(to))),
        stop_unstable: opts.stop_unstable.or(Some(seed.unstable_span)),
        ..*opts
    };
    for (&(p, _), s) in starts.iter().zip(&shot) {
        let (Some(o), Ok(sys)) = (s, fam.at(p)) else {
            outcomes.push((p, SeedOutcome::Failed));
            continue;
        };
        work += o.work;
        let outcome = if !o.converged {
            SeedOutcome::NotConverged
        } else if !o.stable {
            SeedOutcome::Unstable
        } else if branches.iter().any(|b| on_branch(&sys, b, p, &o.state)) {
            SeedOutcome::Covered
        } else {
            // Both directions from the seed; a seed at an end of the range runs one way.
            let ends: Vec<f64> = [from, to].into_iter().filter(|&e| e != p).collect();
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
                        ..run
                    };
                    continuation::continue_branch_until::<F, N, M>(
                        fam,
                        &o.state,
                        &o2,
                        progress,
                        &|pt| joins(fam, &branches, pt),
                    )
                })
                .collect();
            for r in runs {
                let b = r?;
                work += b.work;
                branches.push(b);
            }
            SeedOutcome::Started
        };
        outcomes.push((p, outcome));
    }
    Ok(Branches {
        seeds: outcomes,
        branches,
        work,
    })
}

/// The unstable arclength after which a run from a seed of [`seeded_search`] ends when not
/// given: the unstable stretch of a hysteresis loop between two Neimark–Sacker points of the
/// F0 = 6000 N resonance of the ball screw is about 0.25 long.
pub const DEFAULT_UNSTABLE_SPAN: f64 = 0.3;

/// The multi-start search on the ball screw (`continue --seeds`, `frf --method continuation
/// --seeds`, the wheel's `continue_branch(seeds=…)`): [`stable_branches`] with each seed shot
/// from its equilibrium, runs ending after [`DEFAULT_UNSTABLE_SPAN`] of unstable branch, and a
/// seed transient of `transient` seconds (default
/// [`default_transient_time`](super::attractor::default_transient_time) of the model at
/// `opts.from`).
pub fn seeded_search(
    fam: &continuation::BallScrewFamily,
    seeds: usize,
    transient: Option<f64>,
    opts: &ContOptions,
    progress: &(dyn Fn(f64) + Sync),
) -> Result<Branches<{ crate::model::N_STATE }>, ContError> {
    use super::orbit::{BallScrew, BALLSCREW_AUG};
    let sys0 = fam.at(opts.from).map_err(ContError::Family)?;
    stable_branches::<_, { crate::model::N_STATE }, BALLSCREW_AUG>(
        fam,
        &|s: &BallScrew| s.equilibrium(),
        &SeedOptions {
            seeds,
            unstable_span: DEFAULT_UNSTABLE_SPAN,
            transient_time: transient
                .unwrap_or_else(|| super::attractor::default_transient_time(&sys0)),
        },
        opts,
        progress,
    )
}
