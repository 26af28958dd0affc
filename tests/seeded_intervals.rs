//! The seeded search's stable period-1 intervals against brute-force sweeps up and down, at the
//! five excitation amplitudes of the paper's amplitude study (F0 = 3000 … 15000 N, our ω range
//! [500, 12000] rad/s): equal within one sweep step.
//!
//! The brute force is `frf`'s: each sweep point continues from its neighbour's end state, here
//! with a transient of the larger of 20 periods and 1 s (five slowest decay times: the start
//! error falls to e^−5) and 12 sampled periods; period-1 when the Poincaré points repeat to 1e-3
//! of the amplitude. The seeded search is `continue --seeds 24 --locate stability` given the
//! sweeps' settling end states as further start states (`seeded_search_from`).
//!
//! Two lists must come out right (`compare_intervals`):
//! - **missed**: no sweep point of period 1 lies farther than one step from a stable interval;
//! - **unseen**: where a stable interval holds a grid point with no period-1 sweep point within
//!   one step, the sweeps either sit next to that orbit, still settling (their end state within
//!   10 % of its amplitude, and carried on for five more decay times, nearer to it by the
//!   factor its largest multiplier predicts, or within 1e-3 of it), or are on another
//!   attractor. Then the orbit (at each such grid point) is checked to be one too by
//!   simulation: started on it, disturbed by 1 % of its amplitude, the motion comes back to it
//!   as fast as its largest multiplier says (or within 1e-3 of the amplitude after five decay
//!   times), while the sweeps' states there are far from it: two coexisting motions.
//!
//! Grid: 60 points (a step of 195 rad/s), sweeps at rel_tol 1e-6 (as `figures` runs them), the
//! search at the model's default 1e-8.

use ballscrew::analysis::attractor;
use ballscrew::analysis::branches::{self, compare_intervals, Branches};
use ballscrew::analysis::classify::{self, Metric};
use ballscrew::analysis::continuation::{BallScrewFamily, ContOptions, Family, Locate};
use ballscrew::analysis::orbit::{self, BallScrew, ForcedSystem, ShootOptions, BALLSCREW_AUG};
use ballscrew::analysis::poincare::{self, RunSpec};
use ballscrew::analysis::sweep::{linspace, Mode, PointResult, SweepSpec};
use ballscrew::model::{Model, Params, State, N_STATE};
use ballscrew::simulation::Simulation;

const FROM: f64 = 500.0;
const TO: f64 = 12000.0;
const POINTS: usize = 60;

fn period_1(r: &PointResult) -> bool {
    let d = r.model.derived();
    let m = Metric::new(
        &r.trajectory.poincare,
        &d.q_eq,
        r.value,
        0.5 * r.model.params().d_m,
    );
    classify::period(&r.trajectory.poincare, &m, 1e-3, 16) == Some(1)
}

/// A stable orbit of `found` at `w`: Newton from the state interpolated between two neighbours
/// that bracket `w` on some branch, one of them at least stable (an interval may end at the
/// stability change inside a step).
fn stable_orbit_at(
    fam: &BallScrewFamily,
    found: &Branches<N_STATE>,
    w: f64,
    shoot: &ShootOptions,
) -> Option<orbit::Orbit<N_STATE>> {
    let sys = fam.at(w).ok()?;
    for b in &found.branches {
        for p in b.points.windows(2) {
            let (a, e) = (&p[0], &p[1]);
            let (lo, hi) = (a.param.min(e.param), a.param.max(e.param));
            if !((a.orbit.stable || e.orbit.stable) && lo <= w && w <= hi && hi > lo) {
                continue;
            }
            let x = (w - a.param) / (e.param - a.param);
            let y: State = std::array::from_fn(|i| {
                a.orbit.state[i] + x * (e.orbit.state[i] - a.orbit.state[i])
            });
            let direct = ShootOptions {
                transient_periods: 0,
                ..*shoot
            };
            match orbit::shoot::<BallScrew, N_STATE, BALLSCREW_AUG>(&sys, &y, &direct) {
                Ok(o) if o.converged && o.stable => return Some(o),
                _ => {}
            }
        }
    }
    None
}

/// Weighted distance of `y` from the orbit's phase-0 state, relative to its amplitude.
fn off_orbit(sys: &BallScrew, o: &orbit::Orbit<N_STATE>, y: &State) -> f64 {
    let w = sys.weights();
    let d: State = std::array::from_fn(|i| y[i] - o.state[i]);
    orbit::weighted_norm(&w, &d) / orbit::weighted_norm(&w, &o.amplitude).max(1e-300)
}

fn check(f0: f64) {
    let base = Params {
        exc_F0: f0,
        exc_omega: FROM,
        ..Params::default()
    };
    let grid = linspace(FROM, TO, POINTS);
    let step = grid[1] - grid[0];
    let sweep = |mode| {
        SweepSpec {
            base: Params {
                rel_tol: 1e-6,
                ..base.clone()
            },
            param: "exc_omega".into(),
            values: grid.clone(),
            mode,
            run: RunSpec {
                transient_periods: 20,
                transient_time: 1.0,
                periods: 12,
                samples_per_period: 0,
                tail: 0,
            },
        }
        .run(0..POINTS, &|| {})
        .unwrap()
    };
    let (up, down) = rayon::join(|| sweep(Mode::Up), || sweep(Mode::Down));
    let mut states = branches::sweep_start_states(&up, 1);
    states.extend(branches::sweep_start_states(&down, 1));
    let fam = BallScrewFamily::new(base.clone(), "exc_omega").unwrap();
    let opts = ContOptions {
        from: FROM,
        to: TO,
        shoot: ShootOptions {
            tol: orbit::newton_tol(base.rel_tol),
            transient_periods: 20,
            ..ShootOptions::default()
        },
        locate: Locate::StabilityChanges,
        ..ContOptions::default()
    };
    let found = branches::seeded_search_from(&fam, 24, None, &states, &opts, &|_| {}).unwrap();
    let iv = branches::stable_intervals(&found, FROM, TO);
    let table: Vec<(f64, bool, bool)> = (0..POINTS)
        .map(|k| (grid[k], period_1(&up[k]), period_1(&down[k])))
        .collect();
    let cmp = compare_intervals(&iv, &table, step);
    let text = |v: &[(f64, f64)]| {
        v.iter()
            .map(|(a, b)| format!("{a:.0}–{b:.0}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let p1: Vec<String> = table
        .iter()
        .filter(|t| t.1 || t.2)
        .map(|t| {
            format!(
                "{:.0}{}{}",
                t.0,
                if t.1 { "u" } else { "" },
                if t.2 { "d" } else { "" }
            )
        })
        .collect();
    eprintln!(
        "F0 = {f0} N: stable intervals {}; brute-force period-1 at {p1:?}; {} start states",
        text(&iv),
        states.len()
    );
    assert!(
        cmp.missed.is_empty(),
        "F0 = {f0} N: brute-force period-1 points more than a step ({step:.0} rad/s) from every \
         stable interval: {:?}",
        cmp.missed
    );
    // Every unseen grid point checked.
    eprintln!("  unseen: {:?}", cmp.unseen);
    for &w in &cmp.unseen {
        let k = grid.iter().position(|&g| g == w).unwrap();
        let sys = fam.at(w).unwrap();
        let o = stable_orbit_at(&fam, &found, w, &opts.shoot)
            .unwrap_or_else(|| panic!("F0 = {f0} N: no stable orbit at {w} inside {}", text(&iv)));
        let (du, dd) = (
            off_orbit(&sys, &o, &up[k].last_state),
            off_orbit(&sys, &o, &down[k].last_state),
        );
        // Five decay times more from `y`: how far off the orbit the motion ends, and how far
        // at most if it approaches the orbit as the orbit's largest multiplier says (three
        // times the start distance times |μ|max to the periods run, at least 1e-3: next to a
        // bifurcation the approach is slower than the linear decay time).
        let t_settle = attractor::default_transient_time(&sys);
        let periods = (t_settle * w / std::f64::consts::TAU).ceil();
        let settle = |y: &State| {
            let model = Model::new(Params {
                exc_omega: w,
                ..base.clone()
            })
            .unwrap();
            let mut sim = Simulation::new(model, 0.0);
            sim.set_state(*y);
            let run = RunSpec {
                transient_periods: 0,
                transient_time: t_settle,
                periods: 1,
                samples_per_period: 0,
                tail: 0,
            };
            poincare::run(&mut sim, &run).unwrap();
            let d0 = off_orbit(&sys, &o, y);
            let bound = (3.0 * d0 * o.max_abs_multiplier.powf(periods)).max(1e-3);
            (
                off_orbit(&sys, &o, sim.state()),
                bound.min(0.5 * d0.max(2e-3)),
            )
        };
        if du.min(dd) <= 0.1 {
            // A sweep is next to the orbit, not yet within the period test's 1e-3: carried on,
            // it must settle onto it (else the sweep's motion there is another one, a small
            // torus, and the interval would be wrong).
            let near = if du <= dd { &up[k] } else { &down[k] };
            let (end, bound) = settle(&near.last_state);
            eprintln!(
                "  {w:.0}: a sweep was settling onto the orbit ({du:.3}, {dd:.3} of its \
                 amplitude); five decay times later it is {end:.1e} off (bound {bound:.1e})"
            );
            assert!(
                end <= bound,
                "F0 = {f0} N, ω = {w}: the sweep next to the stable orbit does not settle onto \
                 it ({end:.2e} off after five more decay times)"
            );
            continue;
        }
        // The sweeps are on another attractor. The orbit is one too: a simulation from it,
        // disturbed by 1 % of its amplitude, returns.
        let y0: State = std::array::from_fn(|i| o.state[i] + 1e-2 * o.amplitude[i]);
        let (back, bound) = settle(&y0);
        eprintln!(
            "  {w:.0}: coexisting attractors: the sweeps are {du:.2} and {dd:.2} of the orbit's \
             amplitude from it; disturbed by 1 %, the orbit comes back to {back:.1e} (bound \
             {bound:.1e})"
        );
        assert!(
            back <= bound,
            "F0 = {f0} N, ω = {w}: the stable orbit does not attract ({back:.2e} off after five \
             decay times)"
        );
    }
}

#[test]
fn seeded_intervals_equal_brute_force_at_3000_n() {
    check(3000.0);
}

#[test]
fn seeded_intervals_equal_brute_force_at_6000_n() {
    check(6000.0);
}

#[test]
fn seeded_intervals_equal_brute_force_at_9000_n() {
    check(9000.0);
}

#[test]
fn seeded_intervals_equal_brute_force_at_12000_n() {
    check(12000.0);
}

#[test]
fn seeded_intervals_equal_brute_force_at_15000_n() {
    check(15000.0);
}
