//! The continued period-1 branches in the written results: `branches.csv` (every continued
//! point) and `bifurcations.csv` (every bifurcation on the way) beside the figures, and the
//! report's section that sets them next to the brute-force sweeps (stable ω intervals,
//! the points where the orbit gains or loses stability, and how the two methods' RMS agree).

use super::jobs::{Continued, Runs};
use super::{find, Point, Range, Resolution, Study};
use ballscrew::analysis::branches::{compare_intervals, SeedOutcome};
use ballscrew::analysis::continuation::Bifurcation;
use ballscrew::model::N_STATE;
use std::fmt::Write as _;

/// Every continued point: configuration, range, run, ω, stability, largest |μ|, RMS of the five
/// displacements (SI).
pub(super) fn branches_csv(runs: &Runs) -> String {
    let mut s = String::from(
        "config,range,run,exc_omega,stable,max_abs_multiplier,rms_x,rms_y,rms_z,rms_phi_x,rms_phi_y\n",
    );
    for c in &runs.continued {
        for (k, b) in c.found.branches.iter().enumerate() {
            for p in &b.points {
                let _ = write!(
                    s,
                    "\"{}\",{},{k},{},{},{:.6e}",
                    c.config.label(),
                    c.range.name(),
                    p.param,
                    p.orbit.stable as u8,
                    p.orbit.max_abs_multiplier
                );
                for r in &p.orbit.rms[..5] {
                    let _ = write!(s, ",{r:.6e}");
                }
                s.push('\n');
            }
        }
    }
    s
}

/// Every bifurcation detected on the continued branches: configuration, range, run, type, ω,
/// whether it was located to 1e-6 (only those where the stability changes are), the orbit's
/// largest |μ| there.
pub(super) fn bifurcations_csv(runs: &Runs) -> String {
    let mut s = String::from("config,range,run,type,exc_omega,located,max_abs_multiplier\n");
    for c in &runs.continued {
        for (k, b) in c.found.branches.iter().enumerate() {
            for f in &b.bifurcations {
                let _ = writeln!(
                    s,
                    "\"{}\",{},{k},{},{},{},{:.6e}",
                    c.config.label(),
                    c.range.name(),
                    f.kind.name(),
                    f.param,
                    f.located as u8,
                    f.orbit.max_abs_multiplier
                );
            }
        }
    }
    s
}

/// The ω intervals within the range where some continued orbit is stable (stretches of
/// neighbouring stable points, merged; a run's last step may pass the end of the range).
fn stable_intervals(c: &Continued) -> Vec<(f64, f64)> {
    let (lo, hi) = c.range.bounds();
    ballscrew::analysis::branches::stable_intervals(&c.found, lo, hi)
}

/// The located bifurcations (where the orbit gains or loses stability), in ω order, the same
/// point found from two seeds counted once.
fn located(c: &Continued) -> Vec<&Bifurcation<N_STATE>> {
    let mut v: Vec<&Bifurcation<N_STATE>> = c
        .found
        .branches
        .iter()
        .flat_map(|b| &b.bifurcations)
        .filter(|f| f.located)
        .collect();
    v.sort_by(|a, b| a.param.total_cmp(&b.param));
    v.dedup_by(|a, b| a.kind == b.kind && (a.param - b.param).abs() <= 1e-6 * b.param);
    v
}

/// RMS z of the stable continued orbits at ω, one per stable stretch bracketing it (linear
/// interpolation between neighbouring points).
fn rms_z_at(c: &Continued, w: f64) -> Vec<f64> {
    let mut v = Vec::new();
    for b in &c.found.branches {
        for p in b.points.windows(2) {
            let (a, e) = (&p[0], &p[1]);
            let (lo, hi) = (a.param.min(e.param), a.param.max(e.param));
            if a.orbit.stable && e.orbit.stable && lo <= w && w <= hi && hi > lo {
                let x = (w - a.param) / (e.param - a.param);
                v.push(a.orbit.rms[2] + x * (e.orbit.rms[2] - a.orbit.rms[2]));
            }
        }
    }
    v
}

/// Brute-force period-1 points (both sweeps) against the continued stable orbits at their ω:
/// (points with a stable orbit there, median and largest relative RMS-z difference to the
/// nearest one).
fn agreement(c: &Continued, points: &[&Point]) -> (usize, f64, f64) {
    let mut d: Vec<f64> = Vec::new();
    for p in points
        .iter()
        .filter(|p| p.class == ballscrew::analysis::verdict::Class::P1)
    {
        let v = rms_z_at(c, p.value);
        if let Some(x) = v
            .iter()
            .map(|r| (r - p.rms[2]).abs() / p.rms[2].abs().max(1e-300))
            .min_by(|a, b| a.total_cmp(b))
        {
            d.push(x);
        }
    }
    d.sort_by(|a, b| a.total_cmp(b));
    let median = if d.is_empty() {
        f64::NAN
    } else {
        d[d.len() / 2]
    };
    let max = d.last().copied().unwrap_or(f64::NAN);
    (d.len(), median, max)
}

/// Grid points in increasing order, neighbours one grid `step` apart joined into ranges
/// ("none" when empty).
fn points_text(v: &[f64], step: f64) -> String {
    if v.is_empty() {
        return "none".into();
    }
    let mut runs: Vec<(f64, f64)> = Vec::new();
    for &w in v {
        match runs.last_mut() {
            Some(r) if w - r.1 <= 1.5 * step => r.1 = w,
            _ => runs.push((w, w)),
        }
    }
    runs.iter()
        .map(|&(a, b)| {
            if a == b {
                format!("{a:.0}")
            } else {
                format!("{a:.0}–{b:.0}")
            }
        })
        .collect::<Vec<_>>()
        .join(", ")
}

fn ranges_text(iv: &[(f64, f64)]) -> String {
    if iv.is_empty() {
        return "none".into();
    }
    // Stretches narrower than 1 rad/s in tenths, so they do not read "297–297".
    iv.iter()
        .map(|(a, b)| {
            if b - a < 1.0 {
                format!("{a:.1}–{b:.1}")
            } else {
                format!("{a:.0}–{b:.0}")
            }
        })
        .collect::<Vec<_>>()
        .join(", ")
}

fn bifurcations_text(v: &[&Bifurcation<N_STATE>]) -> String {
    if v.is_empty() {
        return "none".into();
    }
    let short = |k: &str| match k {
        "fold" => "F",
        "period_doubling" => "PD",
        "neimark_sacker" => "NS",
        _ => "BP",
    };
    v.iter()
        .map(|f| format!("{} {:.2}", short(f.kind.name()), f.param))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The report's section on the continued branches.
pub(super) fn section(res: &Resolution, studies: &[Study], runs: &Runs) -> String {
    let mut r = String::new();
    let wall = runs.continuation_wall;
    let rhs: u64 = runs
        .continued
        .iter()
        .map(|c| c.found.work.total_rhs())
        .sum();
    let _ = writeln!(
        r,
        "### The period-1 branches by continuation, next to the brute-force sweeps\n\n\
         Each configuration's stable period-1 branches were also computed directly, by the multi-start \
         continuation of `ballscrew continue --seeds N --locate stability` (docs/analysis.md): {} seeds over our \
         range and {} over the paper's, each shot once from rest after 20 periods and once after the default \
         transient (5 slowest decay times, about 0.97 s); then the end states of every brute-force point \
         classified period-1 (up and down sweeps, settling included) not already on a computed branch, shot \
         at directly: a stable orbit a sweep settled on starts branches too. From each stable orbit not \
         already on a branch, pseudo-arclength continuation both ways until \
         the range ends or the branch has been unstable for 0.3 of scaled arclength, or after {} points \
         per run on our range and {} on the paper's; rel_tol = {:e} on our range and {:e} on the paper's \
         (there the motion is impacting, each map costs many small steps and the branches wind), Newton \
         tolerance 100·rel_tol. The bifurcations where the orbit gains or loses stability are located to 1e-6 in ω \
         (F fold, PD period doubling, NS Neimark–Sacker, BP branch point), and the stable intervals end there; the \
         others on the way are only \
         bracketed (all of them are in `bifurcations.csv`, the curves in `branches.csv`). All these searches took {:.0} s of \
         wall time, two at a time ({:.1} M right-hand sides). Figures: `continuation_own.png`, \
         `continuation_paper.png` (amplitude study) and the RMS panels of every overview figure (black: stable, \
         dashed grey: unstable).\n\n\
         The last three columns compare the methods where both should see the same orbit: at each brute-force \
         point classified period-1 (up and down sweeps), the RMS z of the nearest stable continued orbit at \
         that ω, linearly interpolated between branch points, against the sweep's; the brute-force period-1 \
         points (settling included) more than one sweep step from every stable interval (a stable motion the \
         search missed); and the grid points inside a stable interval with no brute-force period-1 point \
         within one step (a stable orbit neither sweep reached: they are on another attractor there, the \
         coexistence of a stable orbit with chaotic or quasi-periodic motion).\n\n\
         | configuration | range | stable period-1 by continuation (ω, rad/s) | where stability changes (located) | brute force: largest neighbour steps | period-1 points compared: median / max RMS-z difference | brute-force period-1 more than a step off (ω) | stable with no brute-force period-1 within a step (ω) |\n\
         |---|---|---|---|---|---|---|---|",
        res.seeds_own,
        res.seeds_paper,
        res.cont_max_points,
        res.cont_max_points_paper,
        Range::Own.continuation(res).0,
        Range::Paper.continuation(res).0,
        wall,
        rhs as f64 / 1e6,
    );
    let mut seen = Vec::new();
    for s in studies {
        for (_, c) in &s.configs {
            if seen.contains(c) {
                continue;
            }
            seen.push(*c);
            for range in [Range::Own, Range::Paper] {
                let Some(k) = runs
                    .continued
                    .iter()
                    .find(|k| k.config == *c && k.range == range)
                else {
                    continue;
                };
                let sw = find(&runs.sweeps, c, range);
                let pts: Vec<&Point> = sw.up.iter().chain(&sw.down).collect();
                let (n, med, max) = agreement(k, &pts);
                let grid: Vec<(f64, bool, bool)> = sw
                    .up
                    .iter()
                    .zip(&sw.down)
                    .map(|(u, d)| (u.value, u.class.periodic(), d.class.periodic()))
                    .collect();
                let step = grid.get(1).map_or(0.0, |g| g.0 - grid[0].0);
                let cmp = compare_intervals(&stable_intervals(k), &grid, step);
                let steps = super::report::largest_steps(sw, &|w| format!("{w:.0}"));
                let _ = writeln!(
                    r,
                    "| {} | {} | {} | {} | {} | {} | {} | {} |",
                    c.label(),
                    range.name(),
                    ranges_text(&stable_intervals(k)),
                    bifurcations_text(&located(k)),
                    steps,
                    if n > 0 {
                        format!("{n}: {:.2} % / {:.1} %", 100.0 * med, 100.0 * max)
                    } else {
                        "none".into()
                    },
                    points_text(&cmp.missed, step),
                    points_text(&cmp.unseen, step)
                );
            }
        }
    }
    let started: usize = runs
        .continued
        .iter()
        .map(|c| {
            c.found
                .seeds
                .iter()
                .filter(|s| s.1 == SeedOutcome::Started)
                .count()
        })
        .sum();
    let _ = writeln!(
        r,
        "\n{started} seeds started branches in all. Where the brute force jumps (the largest neighbour \
         steps), continuation says why: at a fold the stable orbit ends and the response must jump; at a \
         period doubling or a Neimark–Sacker point it loses stability to period-2 or torus motion, which the \
         sweep then follows. A difference of a few per cent at a brute-force period-1 point means the sweep's \
         transient had not settled (the orbit's largest multiplier, in `branches.csv`, tells how slowly it \
         decays) or that it sits on another coexisting orbit.\n"
    );
    r
}
