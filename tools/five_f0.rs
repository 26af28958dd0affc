//! Prototype: brute-force sweeps vs seeded search with sweep start states.
use ballscrew::analysis::branches;
use ballscrew::analysis::classify::{self, Metric};
use ballscrew::analysis::continuation::{BallScrewFamily, ContOptions, Locate};
use ballscrew::analysis::orbit::ShootOptions;
use ballscrew::analysis::poincare::RunSpec;
use ballscrew::analysis::sweep::{linspace, Mode, SweepSpec};
use ballscrew::model::Params;
use std::time::Instant;

fn arg<T: std::str::FromStr>(args: &[String], name: &str, default: T) -> T {
    args.iter()
        .position(|a| a == name)
        .and_then(|i| args.get(i + 1))
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let points: usize = arg(&args, "--points", 150);
    let t_tr: f64 = arg(&args, "--time", 0.2);
    let use_states = !args.iter().any(|a| a == "--no-states");
    let f0s: Vec<f64> = arg::<String>(&args, "--f0", "3000,6000,9000,12000,15000".into())
        .split(',')
        .map(|s| s.parse().unwrap())
        .collect();
    let (from, to) = (500.0, 12000.0);
    let grid = linspace(from, to, points);
    let step = grid[1] - grid[0];
    for f0 in f0s {
        let base = Params {
            exc_F0: f0,
            exc_omega: from,
            ..Params::default()
        };
        let t = Instant::now();
        let spec = |mode| SweepSpec {
            base: base.clone(),
            param: "exc_omega".into(),
            values: grid.clone(),
            mode,
            run: RunSpec {
                transient_periods: 0,
                transient_time: t_tr,
                periods: 12,
                samples_per_period: 0,
                tail: 0,
            },
        };
        let (up, down) = rayon::join(
            || spec(Mode::Up).run(0..points, &|| {}).unwrap(),
            || spec(Mode::Down).run(0..points, &|| {}).unwrap(),
        );
        let t_bf = t.elapsed().as_secs_f64();
        let p1 = |r: &ballscrew::analysis::sweep::PointResult| {
            let d = r.model.derived();
            let m = Metric::new(
                &r.trajectory.poincare,
                &d.q_eq,
                r.value,
                0.5 * r.model.params().d_m,
            );
            classify::period(&r.trajectory.poincare, &m, 1e-3, 16) == Some(1)
        };
        let mut states = branches::sweep_start_states(&up, 1);
        states.extend(branches::sweep_start_states(&down, 1));
        let fam = BallScrewFamily::new(base.clone(), "exc_omega").unwrap();
        let opts = ContOptions {
            from,
            to,
            shoot: ShootOptions {
                tol: 100.0 * base.rel_tol,
                transient_periods: 20,
                ..ShootOptions::default()
            },
            locate: Locate::StabilityChanges,
            ..ContOptions::default()
        };
        let t = Instant::now();
        let found = branches::seeded_search_from(
            &fam,
            24,
            None,
            if use_states { &states } else { &[] },
            &opts,
            &|_| {},
        )
        .unwrap();
        let t_s = t.elapsed().as_secs_f64();
        let iv = branches::stable_intervals(&found, from, to);
        let inside = |w: f64, tol: f64| iv.iter().any(|&(a, b)| a - tol <= w && w <= b + tol);
        let pu: Vec<bool> = up.iter().map(p1).collect();
        let pd: Vec<bool> = down.iter().map(p1).collect();
        let mut miss = vec![];
        let mut extra = vec![];
        for (k, &w) in grid.iter().enumerate() {
            if (pu[k] || pd[k]) && !inside(w, step) {
                miss.push(format!(
                    "{w:.0}{}{}",
                    if pu[k] { "u" } else { "" },
                    if pd[k] { "d" } else { "" }
                ));
            }
            let near =
                (0..points).any(|j| (grid[j] - w).abs() <= 1.0001 * step && (pu[j] || pd[j]));
            if inside(w, 0.0) && !near {
                extra.push(format!("{w:.0}"));
            }
        }
        println!(
            "F0 {f0}: bf {t_bf:.1} s, {} states, seeded {t_s:.1} s ({:.1} M rhs)",
            states.len(),
            found.work.total_rhs() as f64 * 1e-6
        );
        println!(
            "  intervals: {}",
            iv.iter()
                .map(|(a, b)| format!("{a:.0}–{b:.0}"))
                .collect::<Vec<_>>()
                .join(", ")
        );
        println!("  BF period-1 off the stable intervals: {miss:?}");
        println!("  stable with no BF period-1 within a step: {extra:?}");
    }
}
