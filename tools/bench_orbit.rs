//! Side-by-side benchmark (run by tools/bench_orbit.sh): the F0 = 6000 N periodic branches over
//! ω ∈ [500, 12000] rad/s by the multi-start continuation of `ballscrew continue --seeds 24
//! --locate stability`, the single branch from 500 rad/s (stopped at --max-points), and the
//! single branch over [9000, 12000] rad/s, against the 500-point brute-force sweep of
//! `ballscrew bifurcation --points 500` (300 transient + 100 sampled periods per point, fresh
//! from the equilibrium, points in parallel: the same computation as `SweepSpec::run`, done here
//! so the right-hand sides can be counted). Prints wall times and right-hand-side counts.
//!
//!     cargo run --release --example bench_orbit -- [--skip-brute-force] [--points 500] [--max-points 5000] [--bf-min W] [--segment-only] [--seeds 24]

use ballscrew::analysis::branches::{self, SeedOptions, SeedOutcome};
use ballscrew::analysis::continuation::{self, BallScrewFamily, ContOptions, Locate};
use ballscrew::analysis::orbit::{newton_tol, BallScrew, ShootOptions, BALLSCREW_AUG};
use ballscrew::analysis::poincare::{self, RunSpec};
use ballscrew::analysis::sweep::linspace;
use ballscrew::model::{Model, Params, N_STATE};
use ballscrew::simulation::Simulation;
use rayon::prelude::*;
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let skip_bf = args.iter().any(|a| a == "--skip-brute-force");
    let points: usize = args
        .iter()
        .position(|a| a == "--points")
        .and_then(|i| args.get(i + 1))
        .and_then(|s| s.parse().ok())
        .unwrap_or(500);
    let max_points: usize = args
        .iter()
        .position(|a| a == "--max-points")
        .and_then(|i| args.get(i + 1))
        .and_then(|s| s.parse().ok())
        .unwrap_or(5000);
    let (from, to, f0) = (500.0, 12000.0, 6000.0);
    let base = Params {
        exc_F0: f0,
        exc_omega: from,
        ..Params::default()
    };
    println!("threads: {}", rayon::current_num_threads());

    // Continuation, with the tolerances `ballscrew continue` uses by default.
    let fam = BallScrewFamily::new(base.clone(), "exc_omega").unwrap();
    let opts = ContOptions {
        from,
        to,
        shoot: ShootOptions {
            tol: newton_tol(base.rel_tol),
            ..ShootOptions::default()
        },
        max_points,
        ..ContOptions::default()
    };
    let start = BallScrew::new(Model::new(base.clone()).unwrap()).equilibrium();

    // The stable periodic branches by multi-start continuation (the defaults of
    // `ballscrew continue --seeds N --locate stability`).
    let seeds: usize = args
        .iter()
        .position(|a| a == "--seeds")
        .and_then(|i| args.get(i + 1))
        .and_then(|s| s.parse().ok())
        .unwrap_or(24);
    let model = Model::new(base.clone()).unwrap();
    let t = Instant::now();
    let found = branches::stable_branches::<_, N_STATE, BALLSCREW_AUG>(
        &fam,
        &|s: &BallScrew| s.equilibrium(),
        &SeedOptions {
            seeds,
            unstable_span: 0.3,
            transient_time: 2.5 * 2.0 * model.params().m / model.derived().c_r,
        },
        &ContOptions {
            locate: Locate::StabilityChanges,
            ..opts
        },
        &|_| {},
    )
    .unwrap();
    let t_seeded = t.elapsed().as_secs_f64();
    let started = found
        .seeds
        .iter()
        .filter(|s| s.1 == SeedOutcome::Started)
        .count();
    let located = found
        .branches
        .iter()
        .flat_map(|b| &b.bifurcations)
        .filter(|b| b.located)
        .count();
    println!(
        "stable branches, {seeds} seeds: {t_seeded:.2} s wall, {} right-hand sides, {started} seeds started, {} runs, {} points, {located} bifurcations located",
        found.work.total_rhs(),
        found.branches.len(),
        found.branches.iter().map(|b| b.points.len()).sum::<usize>(),
    );
    let segment_only = args.iter().any(|a| a == "--segment-only");
    let t = Instant::now();
    let full_opts = ContOptions {
        max_points: if segment_only { 1 } else { max_points },
        ..opts
    };
    let branch = continuation::continue_branch::<_, N_STATE, BALLSCREW_AUG>(
        &fam,
        &start,
        &full_opts,
        &|_| {},
    )
    .unwrap();
    let t_cont = t.elapsed().as_secs_f64();
    let stable = branch.points.iter().filter(|p| p.orbit.stable).count();
    let last = branch.points.last().map_or(from, |p| p.param);
    println!(
        "continuation: {t_cont:.2} s wall, {} right-hand sides ({} of them with the Jacobian), {} points ({stable} stable), reached ω = {last:.1}, stop: {}",
        branch.work.total_rhs(),
        branch.work.augmented,
        branch.points.len(),
        branch.stop
    );
    for b in &branch.bifurcations {
        println!("  {} at ω = {:.6}", b.kind.name(), b.param);
    }
    // The regular high-frequency part alone: continuation from 12000 down to 9000 rad/s.
    let (seg_lo, seg_hi) = (9000.0, 12000.0);
    let fam_seg = BallScrewFamily::new(
        Params {
            exc_omega: seg_hi,
            ..base.clone()
        },
        "exc_omega",
    )
    .unwrap();
    let opts_seg = ContOptions {
        from: seg_hi,
        to: seg_lo,
        ..opts
    };
    let t = Instant::now();
    let seg = continuation::continue_branch::<_, N_STATE, BALLSCREW_AUG>(
        &fam_seg,
        &start,
        &opts_seg,
        &|_| {},
    )
    .unwrap();
    let t_seg = t.elapsed().as_secs_f64();
    println!(
        "continuation [{seg_lo}, {seg_hi}] from {seg_hi} down: {t_seg:.2} s wall, {} right-hand sides, {} points, stop: {}",
        seg.work.total_rhs(),
        seg.points.len(),
        seg.stop
    );
    for b in &seg.bifurcations {
        println!("  {} at ω = {:.6}", b.kind.name(), b.param);
    }
    if skip_bf {
        return;
    }
    let spec = RunSpec {
        transient_periods: 300,
        periods: 100,
        ..RunSpec::default()
    };
    let t = Instant::now();
    // --bf-min W: brute force only on the grid points ω >= W (the same grid).
    let bf_min: f64 = args
        .iter()
        .position(|a| a == "--bf-min")
        .and_then(|i| args.get(i + 1))
        .and_then(|s| s.parse().ok())
        .unwrap_or(from);
    let grid: Vec<f64> = linspace(from, to, points)
        .into_iter()
        .filter(|w| *w >= bf_min)
        .collect();
    let per_point: Vec<(f64, u64)> = grid
        .into_par_iter()
        .map(|w| {
            let model = Model::new(Params {
                exc_omega: w,
                ..base.clone()
            })
            .unwrap();
            let mut sim = Simulation::new(model, 0.0);
            poincare::run(&mut sim, &spec).unwrap();
            (w, sim.stats().evaluations)
        })
        .collect();
    let evals: u64 = per_point.iter().map(|p| p.1).sum();
    let (seg_n, seg_evals) = per_point
        .iter()
        .filter(|p| p.0 >= seg_lo)
        .fold((0, 0), |(n, e), p| (n + 1, e + p.1));
    let t_bf = t.elapsed().as_secs_f64();
    println!(
        "brute force: {t_bf:.2} s wall, {evals} right-hand sides, {} points x 400 periods",
        per_point.len()
    );
    println!(
        "brute force on [{seg_lo}, {seg_hi}]: {seg_n} points, {seg_evals} right-hand sides; ratio to the continuation there {:.1}x",
        seg_evals as f64 / seg.work.total_rhs() as f64
    );
    println!(
        "ratio brute force / single-branch continuation (whole range): wall {:.1}x, right-hand sides {:.1}x",
        t_bf / t_cont,
        evals as f64 / branch.work.total_rhs() as f64
    );
    println!(
        "ratio brute force / stable branches by {seeds} seeds (whole range): wall {:.1}x, right-hand sides {:.1}x",
        t_bf / t_seeded,
        evals as f64 / found.work.total_rhs() as f64
    );
}
