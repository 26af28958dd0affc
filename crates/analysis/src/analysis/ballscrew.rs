//! The ball screw as a forced system, a one-parameter family and a multi-start search: the
//! adapters of the generic shooting ([`orbit`]), continuation
//! ([`continuation`](super::continuation)) and seeded search ([`branches`]) to the model, in
//! one place. The old paths (`orbit::BallScrew`, `continuation::BallScrewFamily`,
//! `branches::seeded_search`, …) are re-exports of these.

use super::attractor;
use super::branches::{self, Branches, SeedOptions};
use super::classify::Metric;
use super::continuation::{ContError, ContOptions, Family};
use super::orbit::{self, ForcedSystem, Orbit, OrbitError, ShootOptions};
use super::setter;
use crate::model::{Applied, Model, Params, State, N_STATE};
use crate::simulation::absolute_tolerances;

/// Augmented dimension of the ball screw: 10 + 10·10.
pub const BALLSCREW_AUG: usize = N_STATE * (N_STATE + 1);

/// The ball-screw model as a forced system: zero inputs, excitation F0·sin(ω·t), tolerances and
/// largest step from the model's parameters, amplitudes from the held equilibrium q_eq.
#[derive(Clone, Debug)]
pub struct BallScrew {
    model: Model,
    inv_mass: [f64; 5],
    damping: [f64; 5],
}

impl BallScrew {
    /// Wraps a model; `exc_omega` must be > 0 for a forcing period to exist.
    pub fn new(model: Model) -> Self {
        let p = model.params();
        let d = model.derived();
        let inv_mass = [1.0 / p.m, 1.0 / p.m, 1.0 / p.m, 1.0 / p.I_x, 1.0 / p.I_y];
        let damping = [d.c_r, d.c_r, d.c_a, d.c_phi_x, d.c_phi_y];
        BallScrew {
            model,
            inv_mass,
            damping,
        }
    }

    /// The model.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The held equilibrium at rest: the start of the default transient.
    pub fn equilibrium(&self) -> [f64; N_STATE] {
        let mut y = [0.0; N_STATE];
        y[..5].copy_from_slice(&self.model.derived().q_eq);
        y
    }
}

impl ForcedSystem<N_STATE> for BallScrew {
    fn omega(&self) -> f64 {
        self.model.params().exc_omega
    }

    #[inline]
    fn rhs(&self, t: f64, y: &[f64; N_STATE], dy: &mut [f64; N_STATE]) {
        let applied = Applied {
            inputs: [0.0; 5],
            phase: self.omega() * t,
        };
        self.model.rhs(y, &applied, dy);
    }

    fn jacobian(&self, _t: f64, y: &[f64; N_STATE]) -> [[f64; N_STATE]; N_STATE] {
        let k = self.model.jacobian(&[y[0], y[1], y[2], y[3], y[4]]);
        let mut j = [[0.0; N_STATE]; N_STATE];
        for i in 0..5 {
            j[i][i + 5] = 1.0;
            for c in 0..5 {
                j[i + 5][c] = -k[(i, c)] * self.inv_mass[i];
            }
            j[i + 5][i + 5] = -self.damping[i] * self.inv_mass[i];
        }
        j
    }

    #[inline]
    fn variational(&self, _t: f64, y: &[f64; N_STATE], cols: &[f64], dcols: &mut [f64]) {
        let k = self.model.jacobian(&[y[0], y[1], y[2], y[3], y[4]]);
        for c in 0..N_STATE {
            let col = &cols[c * N_STATE..(c + 1) * N_STATE];
            let out = &mut dcols[c * N_STATE..(c + 1) * N_STATE];
            for i in 0..5 {
                out[i] = col[i + 5];
                let mut f = 0.0;
                for m in 0..5 {
                    f += k[(i, m)] * col[m];
                }
                out[i + 5] = -(f + self.damping[i] * col[i + 5]) * self.inv_mass[i];
            }
        }
    }

    fn tolerances(&self) -> ([f64; N_STATE], f64) {
        (
            absolute_tolerances(&self.model),
            self.model.params().rel_tol,
        )
    }

    fn max_step(&self) -> f64 {
        self.model.params().max_step
    }

    fn weights(&self) -> [f64; N_STATE] {
        let r = 0.5 * self.model.params().d_m;
        let w = 1.0 / self.omega();
        [1.0, 1.0, 1.0, r, r, w, w, w, r * w, r * w]
    }

    fn reference(&self) -> [f64; N_STATE] {
        self.equilibrium()
    }
}

/// Newton shooting on the ball screw from `start` (e.g. [`BallScrew::equilibrium`]).
///
/// ```
/// use ballscrew_analysis::analysis::orbit::{shoot_ballscrew, BallScrew, ShootOptions};
/// use ballscrew_physics::model::{Model, Params};
///
/// // Far above the resonances a small forcing gives one stable period-1 orbit.
/// let model = Model::new(Params { exc_F0: 500.0, exc_omega: 15000.0, ..Params::default() })?;
/// let sys = BallScrew::new(model);
/// let opts = ShootOptions { tol: 1e-6, ..ShootOptions::default() };
/// let orbit = shoot_ballscrew(&sys, &sys.equilibrium(), &opts)?;
/// assert!(orbit.converged && orbit.stable);
/// assert!(orbit.multipliers.iter().all(|m| m.norm() < 1.0));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn shoot_ballscrew(
    sys: &BallScrew,
    start: &[f64; N_STATE],
    opts: &ShootOptions,
) -> Result<Orbit<N_STATE>, OrbitError> {
    orbit::shoot::<_, N_STATE, BALLSCREW_AUG>(sys, start, opts)
}

/// The ball screw with one parameter (any real MODEL.md parameter, by its contract name) varied
/// from a base parameter set. `exc_omega` and `exc_F0` change the excitation of one prebuilt
/// model; any other parameter rebuilds the model (statics and modes) at each value.
#[derive(Clone, Debug)]
pub struct BallScrewFamily {
    base: Params,
    param: String,
    model: Model,
}

impl BallScrewFamily {
    /// A family through `base`, varying `param`.
    pub fn new(base: Params, param: &str) -> Result<Self, String> {
        match setter::kind(param) {
            Some(setter::Kind::Real) => {}
            Some(_) => return Err(format!("parameter `{param}` is not real")),
            None => {
                return Err(format!(
                    "unknown parameter `{param}` (see docs/model.md for the names)"
                ))
            }
        }
        let model = Model::new(base.clone()).map_err(|e| e.to_string())?;
        Ok(BallScrewFamily {
            base,
            param: param.to_string(),
            model,
        })
    }
}

impl Family<{ N_STATE }> for BallScrewFamily {
    type System = BallScrew;
    fn at(&self, p: f64) -> Result<BallScrew, String> {
        let b = &self.base;
        let model = match self.param.as_str() {
            "exc_omega" | "exc_F0" => {
                let mut m = self.model.clone();
                let (f0, w) = if self.param == "exc_omega" {
                    (b.exc_F0, p)
                } else {
                    (p, b.exc_omega)
                };
                m.set_excitation(f0, w).map_err(|e| e.to_string())?;
                m
            }
            _ => {
                let mut q = b.clone();
                setter::set_value(&mut q, &self.param, p).map_err(|e| e.to_string())?;
                Model::new(q).map_err(|e| e.to_string())?
            }
        };
        if model.params().exc_omega.is_nan() || model.params().exc_omega <= 0.0 {
            return Err(format!(
                "exc_omega = {} must be > 0",
                model.params().exc_omega
            ));
        }
        Ok(BallScrew::new(model))
    }
}

/// The unstable arclength after which a run from a seed of [`seeded_search`] ends when not
/// given: the unstable stretch of a hysteresis loop between two Neimark–Sacker points of the
/// F0 = 6000 N resonance of the ball screw is about 0.25 long.
pub const DEFAULT_UNSTABLE_SPAN: f64 = 0.3;

/// The multi-start search on the ball screw (`continue --seeds`, `frf --method continuation
/// --seeds`, the wheel's `continue_branch(seeds=…)`): [`stable_branches`](branches::stable_branches) with each seed shot
/// from its equilibrium, runs ending after [`DEFAULT_UNSTABLE_SPAN`] of unstable branch, and a
/// seed transient of `transient` seconds (default
/// [`default_transient_time`](attractor::default_transient_time) of the model at
/// `opts.from`).
pub fn seeded_search(
    fam: &BallScrewFamily,
    seeds: usize,
    transient: Option<f64>,
    opts: &ContOptions,
    progress: &(dyn Fn(f64) + Sync),
) -> Result<Branches<{ N_STATE }>, ContError> {
    seeded_search_from(fam, seeds, transient, &[], opts, progress)
}

/// [`seeded_search`] with further start states (parameter, state at phase 0), e.g. from
/// [`sweep_start_states`]: see [`stable_branches_from`](branches::stable_branches_from).
pub fn seeded_search_from(
    fam: &BallScrewFamily,
    seeds: usize,
    transient: Option<f64>,
    states: &[(f64, State)],
    opts: &ContOptions,
    progress: &(dyn Fn(f64) + Sync),
) -> Result<Branches<{ N_STATE }>, ContError> {
    let sys0 = fam.at(opts.from).map_err(ContError::Family)?;
    branches::stable_branches_from::<_, N_STATE, BALLSCREW_AUG>(
        fam,
        &|s: &BallScrew| s.equilibrium(),
        states,
        &SeedOptions {
            seeds,
            unstable_span: DEFAULT_UNSTABLE_SPAN,
            transient_time: transient.unwrap_or_else(|| attractor::default_transient_time(&sys0)),
        },
        opts,
        progress,
    )
}

/// A sweep point whose Poincaré points moved by less than this share of their amplitude
/// between the last two sampled periods is settling onto a periodic motion: its end state is
/// a start for Newton (see [`sweep_start_states`]).
pub const SWEEP_SETTLING: f64 = 0.1;

/// Pairs of Poincaré points `period` apart that [`sweep_start_states`] compares.
pub const SWEEP_PAIRS: usize = 4;

/// The start states a brute-force sweep gives the seeded search: the points of `results`
/// (any [`SweepSpec`](super::sweep::SweepSpec) run over `exc_omega`, up, down or fresh, each
/// run ending at phase 0) whose motion repeats every `period` forcing periods or is settling
/// onto such a motion (each of the last [`SWEEP_PAIRS`] Poincaré points within
/// [`SWEEP_SETTLING`] of the amplitude of the one `period` periods later), as (ω, end state). Chaotic and quasi-periodic points, and
/// those of another period, give none: Newton from there would not converge.
pub fn sweep_start_states(results: &[super::sweep::PointResult], period: u32) -> Vec<(f64, State)> {
    let n = period.max(1) as usize;
    results
        .iter()
        .filter_map(|r| {
            let pc = &r.trajectory.poincare;
            let first = pc.len().checked_sub(n + SWEEP_PAIRS)?;
            let d = r.model.derived();
            let p = r.model.params();
            let metric = Metric::new(pc, &d.q_eq, p.exc_omega, 0.5 * p.d_m);
            let settling = (first..pc.len() - n)
                .all(|k| metric.distance(&pc[k], &pc[k + n]) <= SWEEP_SETTLING);
            settling.then_some((p.exc_omega, r.last_state))
        })
        .collect()
}

/// Branch switching at a period doubling (`continue --switch`, the wheel's
/// `continue_branch(switch=True)`): the period-2n branch from the first period doubling of
/// `first`, continued from there towards the farther end of [from, to] and kept within it,
/// with a perturbation of 1e-2 of the amplitude and a parameter offset of 1e-3 of the range.
/// The error says why there is none (no period doubling, no period-2n orbit next to it, or
/// the continuation's failure); `param` names the parameter in it.
pub fn switch_branch(
    fam: &BallScrewFamily,
    first: &super::continuation::Branch<N_STATE>,
    opts: &ContOptions,
    (from, to): (f64, f64),
    param: &str,
    progress: &(dyn Fn(f64) + Sync),
) -> Result<super::continuation::Branch<N_STATE>, String> {
    use super::continuation::{self, BifurcationKind};
    let Some(pd) = first
        .bifurcations
        .iter()
        .find(|b| b.kind == BifurcationKind::PeriodDoubling)
    else {
        return Err("no period doubling on the branch".into());
    };
    let dp = 1e-3 * (to - from).abs();
    let Some((p2, o2)) = continuation::switch_period_doubling::<_, N_STATE, BALLSCREW_AUG>(
        fam,
        pd,
        &opts.shoot,
        1e-2,
        dp,
    ) else {
        return Err(format!(
            "no period-{} orbit found next to the period doubling at {param} = {}",
            2 * opts.shoot.period,
            pd.param
        ));
    };
    let mut o = *opts;
    o.from = p2;
    o.to = if (to - p2).abs() > (from - p2).abs() {
        to
    } else {
        from
    };
    o.shoot.period = 2 * opts.shoot.period;
    o.shoot.transient_periods = 0;
    o.bounds = Some((from, to));
    continuation::continue_branch::<_, N_STATE, BALLSCREW_AUG>(fam, &o2.state, &o, progress)
        .map_err(|e| e.to_string())
}
