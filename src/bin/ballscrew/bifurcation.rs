//! `ballscrew bifurcation`: a brute-force sweep's Poincaré points of one coordinate, as CSV and a plot.

use super::{
    coord_index, plot, plot_result, run_sweep, sweep_spec, write_file, BifurcationArgs, CliResult,
};
use ballscrew::analysis::sweep::PointResult;
use plot::Series;
use std::fmt::Write as _;

/// The bifurcation CSV header (the contract of `--out`).
const BIFURCATION_HEADER: &str = "param,sample,x,y,z,phi_x,phi_y,v_x,v_y,v_z,w_x,w_y";

fn bifurcation_csv(results: &[PointResult]) -> String {
    let mut s = String::with_capacity(
        results.len() * results.first().map_or(0, |r| r.trajectory.poincare.len()) * 250,
    );
    s.push_str(BIFURCATION_HEADER);
    s.push('\n');
    for r in results {
        for (k, y) in r.trajectory.poincare.iter().enumerate() {
            let _ = write!(s, "{},{}", r.value, k + 1);
            for v in y {
                let _ = write!(s, ",{v:e}");
            }
            s.push('\n');
        }
    }
    s
}

pub fn run(a: BifurcationArgs) -> CliResult {
    let coord = coord_index(&a.coord, "--coord")?;
    let (spec, range) = sweep_spec(&a.sweep, 0)?;
    let results = run_sweep(&spec, range)?;
    let csv = bifurcation_csv(&results);
    match &a.out {
        Some(path) => write_file(path, &csv)?,
        None if a.plot.is_none() => print!("{csv}"),
        None => {}
    }
    if let Some(path) = &a.plot {
        let (kp, pl) = plot::param_axis(&spec.param);
        let (k, unit) = plot::state_unit(&a.coord);
        let pts = results
            .iter()
            .flat_map(|r| {
                r.trajectory
                    .poincare
                    .iter()
                    .map(move |y| (kp * r.value, k * y[coord]))
            })
            .collect();
        let s = [Series::dots("", pts, 0)];
        plot_result(
            plot::chart(
                path,
                &format!("Bifurcation diagram, Poincaré samples of {}", a.coord),
                &pl,
                &format!("{} ({unit})", a.coord),
                &s,
            ),
            path,
        )?;
    }
    Ok(())
}
