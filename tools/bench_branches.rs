//! Benchmark of the seeded search (run by tools/bench_branches.sh): the stable period-1
//! branches over ω ∈ [500, 12000] rad/s at F0 = 6000 N by `ballscrew frf --method continuation
//! --seeds 24` (the same library call, `analysis::branches::seeded_search`, with the command's
//! options), against the brute-force FRF of `ballscrew frf --points 500` (up and down sweeps of
//! 500 points, 300 transient and 100 sampled periods each, the two sweeps side by side: the
//! same computation as `SweepSpec::run`, done here so that the right-hand sides can be counted).
//! Prints the right-hand sides of each part of the search (seeds, continuation steps, window
//! checks, location of bifurcations), the stable intervals found, and the ratios against the
//! brute force. Wall times of the two whole commands side by side: see tools/bench_branches.sh.
//!
//!     cargo run --release --example bench_branches -- [--skip-brute-force] [--seeds 24] [--f0 6000] [--no-chord]

use ballscrew::analysis::branches;
use ballscrew::analysis::continuation::{BallScrewFamily, ContOptions, Locate};
use ballscrew::analysis::orbit::{newton_tol, ShootOptions, Work};
use ballscrew::analysis::poincare::{self, RunSpec};
use ballscrew::analysis::sweep::linspace;
use ballscrew::model::{Model, Params};
use ballscrew::simulation::Simulation;
use std::time::Instant;

fn arg<T: std::str::FromStr>(args: &[String], name: &str, default: T) -> T {
    args.iter()
        .position(|a| a == name)
        .and_then(|i| args.get(i + 1))
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

fn mrhs(w: Work) -> String {
    format!("{:.2} M", w.total_rhs() as f64 * 1e-6)
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let skip_bf = args.iter().any(|a| a == "--skip-brute-force");
    let seeds: usize = arg(&args, "--seeds", 24);
    let points: usize = arg(&args, "--points", 500);
    let f0: f64 = arg(&args, "--f0", 6000.0);
    let (from, to) = (arg(&args, "--from", 500.0), arg(&args, "--to", 12000.0));
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .map(|l| l.split(':').nth(1).unwrap_or("").trim().to_string())
        })
        .unwrap_or_else(|| "unknown".into());
    println!(
        "CPU: {cpu}, {} threads; F0 = {f0} N, ω ∈ [{from}, {to}] rad/s",
        rayon::current_num_threads()
    );
    let base = Params {
        exc_F0: f0,
        exc_omega: from,
        ..Params::default()
    };
    // The options of `frf --method continuation --seeds N`.
    let fam = BallScrewFamily::new(base.clone(), "exc_omega").unwrap();
    let opts = ContOptions {
        from,
        to,
        shoot: ShootOptions {
            tol: newton_tol(base.rel_tol),
            transient_periods: 20,
            ..ShootOptions::default()
        },
        locate: Locate::StabilityChanges,
        chord: !args.iter().any(|a| a == "--no-chord"),
        ..ContOptions::default()
    };
    let t = Instant::now();
    let found = branches::seeded_search(&fam, seeds, None, &opts, &|_| {}).unwrap();
    let wall = t.elapsed().as_secs_f64();
    let sum = |f: &dyn Fn(&ballscrew::analysis::continuation::Branch<10>) -> Work| {
        let mut w = Work::default();
        for b in &found.branches {
            w += f(b);
        }
        w
    };
    let locate = sum(&|b| b.locate_work);
    let window = sum(&|b| b.window_work);
    let runs = sum(&|b| b.work);
    let steps = Work {
        rhs: runs.rhs - locate.rhs - window.rhs,
        augmented: runs.augmented - locate.augmented - window.augmented,
    };
    let mut outcomes: Vec<(&str, usize)> = Vec::new();
    for (_, o) in &found.seeds {
        match outcomes.iter_mut().find(|(n, _)| *n == o.name()) {
            Some(e) => e.1 += 1,
            None => outcomes.push((o.name(), 1)),
        }
    }
    println!(
        "seeded search, {seeds} seeds: {wall:.2} s wall, {} right-hand sides ({} of them with the variational equations)",
        mrhs(found.work),
        found.work.augmented
    );
    println!(
        "  seeds (transients and shooting): {} ({:.0} %); outcomes {outcomes:?}",
        mrhs(found.seed_work),
        100.0 * found.seed_work.total_rhs() as f64 / found.work.total_rhs() as f64
    );
    println!(
        "  continuation steps: {} ({:.0} %), {} runs, {} points",
        mrhs(steps),
        100.0 * steps.total_rhs() as f64 / found.work.total_rhs() as f64,
        found.branches.len(),
        found.branches.iter().map(|b| b.points.len()).sum::<usize>()
    );
    println!(
        "  window checks: {} ({:.0} %)",
        mrhs(window),
        100.0 * window.total_rhs() as f64 / found.work.total_rhs() as f64
    );
    println!(
        "  location of bifurcations: {} ({:.0} %), {} located",
        mrhs(locate),
        100.0 * locate.total_rhs() as f64 / found.work.total_rhs() as f64,
        found
            .branches
            .iter()
            .flat_map(|b| &b.bifurcations)
            .filter(|b| b.located)
            .count()
    );
    let iv = branches::stable_intervals(&found, from, to);
    println!(
        "  stable intervals: {}",
        iv.iter()
            .map(|(a, b)| format!("{a:.1}–{b:.1}"))
            .collect::<Vec<_>>()
            .join(", ")
    );
    if skip_bf {
        return;
    }
    // The brute-force FRF: up and down sweeps side by side, each point continuing from the
    // previous one's end state.
    let spec = RunSpec {
        transient_periods: 300,
        periods: 100,
        samples_per_period: 32,
        ..RunSpec::default()
    };
    let grid = linspace(from, to, points);
    let sweep = |up: bool| -> u64 {
        let order: Vec<f64> = if up {
            grid.clone()
        } else {
            grid.iter().rev().copied().collect()
        };
        let mut state = None;
        let mut evals = 0;
        for w in order {
            let model = Model::new(Params {
                exc_omega: w,
                ..base.clone()
            })
            .unwrap();
            let mut sim = Simulation::new(model, 0.0);
            if let Some(y) = state {
                sim.set_state(y);
            }
            poincare::run(&mut sim, &spec).unwrap();
            evals += sim.stats().evaluations;
            state = Some(*sim.state());
        }
        evals
    };
    let t = Instant::now();
    let (up, down) = rayon::join(|| sweep(true), || sweep(false));
    let t_bf = t.elapsed().as_secs_f64();
    let bf = up + down;
    println!(
        "brute force, {points} points up and down: {t_bf:.2} s wall, {:.2} M right-hand sides",
        bf as f64 * 1e-6
    );
    println!(
        "ratio brute force / seeded search: right-hand sides {:.1}x, wall {:.1}x",
        bf as f64 / found.work.total_rhs() as f64,
        t_bf / wall
    );
}
