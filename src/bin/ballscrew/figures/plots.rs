//! The plots of `ballscrew figures`: per study and ω range a grid of bifurcation diagrams, RMS
//! curves and spectrum waterfalls; the RMS curves of the ball-number study; the parameter sweeps
//! at fixed ω; the four-panel figure of each single operating point.

use super::jobs::{Continued, ParamJob, Runs};
use super::{find, OmegaSweep, Point, Range, Study, FP};
use crate::plot::{self, Panel, Series};
use crate::{run_err, simulate::response_plot, CliResult};
use ballscrew::model::Params;
use rayon::prelude::*;
use std::f64::consts::TAU;

/// Writes every figure into the directory `out`.
pub(super) fn write_all(out: &str, studies: &[Study], runs: &Runs) -> CliResult {
    let find_c = |c: &super::Config, r: Range| find_continued(runs, c, r);
    runs.points
        .par_iter()
        .map(|p| {
            let path = format!("{out}/{}.png", p.name);
            response_plot(
                &path,
                (960, 680),
                &p.model,
                &p.trajectory,
                2,
                "z",
                p.samples_per_period,
                true,
            )
        })
        .collect::<CliResult<Vec<()>>>()?;
    // Plots.
    for s in studies {
        for range in [Range::Paper, Range::Own] {
            let rows: Vec<&OmegaSweep> = s
                .configs
                .iter()
                .map(|(_, c)| find(&runs.sweeps, c, range))
                .collect();
            let cont: Vec<&Continued> = s.configs.iter().map(|(_, c)| find_c(c, range)).collect();
            overview_plot(
                &format!("{}/{}_{}.png", out, s.key, range.name()),
                s,
                &rows,
                &cont,
            )?;
        }
    }
    for range in [Range::Paper, Range::Own] {
        continuation_plot(
            &format!("{}/continuation_{}.png", out, range.name()),
            &studies[0],
            runs,
            range,
        )?;
    }
    let balls_rows = |range: Range| -> Vec<(&str, &OmegaSweep)> {
        studies[2]
            .configs
            .iter()
            .map(|(l, c)| (l.as_str(), find(&runs.sweeps, c, range)))
            .collect()
    };
    rms_plot(
        &format!("{}/fig15_rms_balls.png", out),
        &balls_rows(Range::Paper),
        &balls_rows(Range::Own),
    )?;
    param_plot(
        &format!("{}/fig11_tilt_sweeps.png", out),
        &runs.param_jobs[..2],
        &runs.param_sweeps[..2],
        "deflection angle (°)",
        180.0 / std::f64::consts::PI,
    )?;
    param_plot(
        &format!("{}/fig20_preload_sweeps.png", out),
        &runs.param_jobs[2..],
        &runs.param_sweeps[2..],
        "preload / F_p",
        1.0 / FP,
    )?;
    Ok(())
}

/// The continued period-1 branches of a configuration as RMS curves of coordinate `coord`
/// (display units: µm, rotations times d_m/2): stable stretches bold black, unstable ones dashed
/// grey, each in the legend once; with `marks`, the bifurcations where the orbit gains or loses
/// stability (the located ones) as markers by type. `name` starts the legend labels.
fn branch_series(
    c: &Continued,
    x: &dyn Fn(f64) -> f64,
    coord: usize,
    name: &str,
    marks: bool,
) -> Vec<Series> {
    let scale = 1e6
        * if coord >= 3 {
            0.5 * Params::default().d_m
        } else {
            1.0
        };
    let mut out: Vec<Series> = Vec::new();
    let mut labelled = [false; 2];
    for b in &c.found.branches {
        for (stable, start, end) in b.stability_runs() {
            let label = if labelled[stable as usize] {
                String::new()
            } else if stable {
                format!("{name}continued, stable")
            } else {
                format!("{name}continued, unstable")
            };
            labelled[stable as usize] = true;
            out.push(Series {
                label,
                points: b.points[start..=end]
                    .iter()
                    .map(|p| (x(p.param), scale * p.orbit.rms[coord]))
                    .collect(),
                style: if stable {
                    plot::Style::Bold
                } else {
                    plot::Style::Dashed
                },
                color: if stable {
                    plot::BLACK_INDEX
                } else {
                    plot::GREY
                },
            });
        }
    }
    if marks {
        use ballscrew::analysis::continuation::BifurcationKind as K;
        for (kind, label, color) in [
            (K::Fold, "fold", plot::RED),
            (K::PeriodDoubling, "period doubling", 2),
            (K::NeimarkSacker, "Neimark–Sacker", 4),
            (K::BranchPoint, "branch point", 5),
        ] {
            let points: Vec<(f64, f64)> = c
                .found
                .branches
                .iter()
                .flat_map(|b| &b.bifurcations)
                .filter(|f| f.kind == kind && f.located)
                .map(|f| (x(f.param), scale * f.orbit.rms[coord]))
                .collect();
            if !points.is_empty() {
                out.push(Series::markers(label, points, color));
            }
        }
    }
    out
}

fn find_continued<'a>(runs: &'a Runs, c: &super::Config, range: Range) -> &'a Continued {
    runs.continued
        .iter()
        .find(|k| k.config == *c && k.range == range)
        .expect("every configuration was continued on both ranges")
}

/// The amplitude study's RMS z against ω: brute-force up and down sweeps as dots, the continued
/// period-1 branches over them, and the bifurcations where the orbit gains or loses stability.
fn continuation_plot(path: &str, s: &Study, runs: &Runs, range: Range) -> CliResult {
    let mut panels: Vec<Panel> = Vec::new();
    for (label, c) in &s.configs {
        let sw = find(&runs.sweeps, c, range);
        let x = |w: f64| w;
        let mut series = vec![
            Series::dots(
                "brute force up",
                sw.up.iter().map(|p| (p.value, 1e6 * p.rms[2])).collect(),
                0,
            ),
            Series::dots(
                "brute force down",
                sw.down.iter().map(|p| (p.value, 1e6 * p.rms[2])).collect(),
                1,
            ),
        ];
        series.extend(branch_series(
            find_continued(runs, c, range),
            &x,
            2,
            "",
            true,
        ));
        panels.push((
            format!("F0 = {label}: RMS z, brute force and continuation"),
            "ω (rad/s)".into(),
            "RMS z (µm)".into(),
            series,
        ));
    }
    plot::grid(path, 2, (640, 440), &panels).map_err(|e| run_err(format!("plotting {path}: {e}")))
}

/// One motion class's points: (class index, label, points).
type ClassGroup = (usize, &'static str, Vec<(f64, f64)>);

fn class_series(points: &[Point], x: impl Fn(f64) -> f64, scale: f64) -> Vec<Series> {
    let mut groups: Vec<ClassGroup> = Vec::new();
    for p in points {
        let (c, label) = p.class.group();
        let i = match groups.iter().position(|g| g.0 == c) {
            Some(i) => i,
            None => {
                groups.push((c, label, Vec::new()));
                groups.len() - 1
            }
        };
        groups[i]
            .2
            .extend(p.pc_z.iter().map(|z| (x(p.value), z * scale)));
    }
    groups.sort_by_key(|g| g.0);
    groups
        .into_iter()
        .map(|(color, label, points)| Series {
            label: label.into(),
            points,
            style: plot::Style::Dots,
            color,
        })
        .collect()
}

/// The z spectra of a sweep as a waterfall in dB (100 dB up to the largest amplitude, rising
/// four point spacings), against frequency / forcing frequency; and the title's height note.
fn waterfall(points: &[Point], x_of: impl Fn(f64) -> f64) -> (Vec<Series>, String) {
    let spectra: Vec<(f64, Vec<(f64, f64)>)> = points
        .iter()
        .map(|p| {
            let s = p.spectrum_z.iter().map(|(f, a)| (*f, 1e6 * a)).collect();
            (x_of(p.value), s)
        })
        .collect();
    let (series, _) = plot::waterfall(&spectra, 4.0, Some(crate::DB_RANGE), "µm");
    let top = spectra
        .iter()
        .flat_map(|(_, p)| p.iter().map(|q| q.1))
        .fold(0.0, f64::max);
    (
        series,
        format!(
            "f / forcing f (height: {:.0} dB up to {} µm)",
            crate::DB_RANGE,
            plot::sig3(top)
        ),
    )
}

/// Rows: the study's configurations; columns: bifurcation diagram of z (up, down, points
/// coloured by motion type), RMS curves up and down, z spectrum waterfall (up).
fn overview_plot(path: &str, s: &Study, rows: &[&OmegaSweep], cont: &[&Continued]) -> CliResult {
    let mut panels: Vec<Panel> = Vec::new();
    for ((sw, (label, _)), c) in rows.iter().zip(&s.configs).zip(cont) {
        let w_a = TAU * sw.f_axial;
        let (x, xl): (Box<dyn Fn(f64) -> f64>, String) = match sw.range {
            Range::Own => (
                Box::new(move |w| w / w_a),
                format!("ω / ω_axial (ω_axial = {:.0} rad/s)", w_a),
            ),
            Range::Paper => (Box::new(|w| w), "ω (rad/s)".into()),
        };
        for (dir, pts) in [("up", &sw.up), ("down", &sw.down)] {
            panels.push((
                format!("{label}: Poincaré z, sweep {dir}"),
                xl.clone(),
                "z (µm)".into(),
                class_series(pts, &x, 1e6),
            ));
        }
        let rot = 0.5 * Params::default().d_m;
        let mut rms_series = Vec::new();
        for (dir, pts, c) in [("up", &sw.up, 0), ("down", &sw.down, 1)] {
            rms_series.push(Series {
                label: format!("z {dir}"),
                points: pts.iter().map(|p| (x(p.value), 1e6 * p.rms[2])).collect(),
                style: plot::Style::Line,
                color: c,
            });
            rms_series.push(Series {
                label: format!("φ_y·d_m/2 {dir}"),
                points: pts
                    .iter()
                    .map(|p| (x(p.value), 1e6 * rot * p.rms[4]))
                    .collect(),
                style: plot::Style::Line,
                color: c + 2,
            });
        }
        rms_series.extend(branch_series(c, &x, 2, "z ", false));
        panels.push((
            format!("{label}: RMS (eq. 25)"),
            xl.clone(),
            "RMS (µm)".into(),
            rms_series,
        ));
        let (series, xlabel) = waterfall(&sw.up, &x);
        panels.push((format!("{label}: z spectrum (up), dB"), xlabel, xl, series));
    }
    plot::grid(path, 4, (440, 310), &panels).map_err(|e| run_err(format!("plotting {path}: {e}")))
}

fn rms_plot(path: &str, paper: &[(&str, &OmegaSweep)], own: &[(&str, &OmegaSweep)]) -> CliResult {
    let series = |rows: &[(&str, &OmegaSweep)], normalise: bool, coord: usize| -> Vec<Series> {
        let mut out = Vec::new();
        for (i, (label, sw)) in rows.iter().enumerate() {
            let w_a = TAU * sw.f_axial;
            for (dir, pts) in [("up", &sw.up), ("down", &sw.down)] {
                out.push(Series {
                    label: format!("{label} {dir}"),
                    points: pts
                        .iter()
                        .map(|p| {
                            let x = if normalise { p.value / w_a } else { p.value };
                            (x, 1e6 * p.rms[coord] * if coord >= 3 { 0.021 } else { 1.0 })
                        })
                        .collect(),
                    style: if dir == "down" {
                        plot::Style::Dots
                    } else {
                        plot::Style::Line
                    },
                    color: i,
                });
            }
        }
        out
    };
    let panels: Vec<Panel> = vec![
        (
            "RMS z, paper's range (lines up, dots down)".into(),
            "ω (rad/s)".into(),
            "RMS z (µm)".into(),
            series(paper, false, 2),
        ),
        (
            "RMS φ_y·d_m/2, paper's range".into(),
            "ω (rad/s)".into(),
            "RMS (µm)".into(),
            series(paper, false, 4),
        ),
        (
            "RMS z, our model's range".into(),
            "ω (rad/s)".into(),
            "RMS z (µm)".into(),
            series(own, false, 2),
        ),
        (
            "RMS z against ω / ω_axial of each N".into(),
            "ω / ω_axial".into(),
            "RMS z (µm)".into(),
            series(own, true, 2),
        ),
    ];
    plot::grid(path, 2, (600, 420), &panels).map_err(|e| run_err(format!("plotting {path}: {e}")))
}

fn param_plot(
    path: &str,
    jobs: &[ParamJob],
    results: &[Vec<Point>],
    xl: &str,
    scale: f64,
) -> CliResult {
    let mut panels: Vec<Panel> = Vec::new();
    for ((_, omega, c, _), pts) in jobs.iter().zip(results) {
        let x = |v: f64| v * scale;
        panels.push((
            format!("{} at ω = {omega} rad/s: Poincaré z", c.label()),
            xl.into(),
            "z (µm)".into(),
            class_series(pts, x, 1e6),
        ));
        let (series, xlabel) = waterfall(pts, x);
        panels.push((
            format!("ω = {omega} rad/s: z spectrum, dB"),
            xlabel,
            xl.into(),
            series,
        ));
    }
    plot::grid(path, 2, (600, 420), &panels).map_err(|e| run_err(format!("plotting {path}: {e}")))
}
