//! `ballscrew frf`: the RMS frequency response by brute-force sweeps (up, down) or by the seeded continuation search.

use super::{
    coord_index, orbit_cli, param, plot, plot_result, progress_bar, run_err, sweep_spec,
    write_file, CliResult, FrfArgs, ModeArg, SweepArgs,
};
use ballscrew::analysis::rms::rms;
use ballscrew::analysis::sweep::{Mode, PointResult, SweepSpec};
use plot::Series;
use std::fmt::Write as _;

pub fn run(a: FrfArgs) -> CliResult {
    let coord = coord_index(&a.coord, "--coord")?;
    match a.method.as_str() {
        "brute" => {}
        "continuation" => {
            return orbit_cli::frf_continuation(
                &a.model,
                a.from,
                a.to,
                &a.coord,
                &a.out,
                &a.plot,
                (a.seeds, a.sweep_points),
            )
        }
        m => return param(format!("--method `{m}` must be brute or continuation")),
    }
    if a.seeds.is_some() || a.sweep_points > 0 {
        return param("--seeds and --sweep-points need --method continuation");
    }
    let sweep_args = SweepArgs {
        param: "exc_omega".into(),
        from: a.from,
        to: a.to,
        points: a.points,
        mode: ModeArg::Up,
        shard: None,
        run: a.run.clone(),
        model: a.model.clone(),
    };
    if a.samples_per_period < 2 {
        return param("--samples-per-period must be >= 2");
    }
    let (up, range) = sweep_spec(&sweep_args, a.samples_per_period)?;
    let down = SweepSpec {
        mode: Mode::Down,
        ..up.clone()
    };
    let bar = progress_bar(2 * range.len() as u64);
    let tick = || bar.inc(1);
    // The two continuations are independent: run them side by side.
    let (ru, rd) = rayon::join(
        || up.run(range.clone(), &tick),
        || down.run(range.clone(), &tick),
    );
    bar.finish_and_clear();
    let (ru, rd) = (ru.map_err(run_err)?, rd.map_err(run_err)?);
    let rms_of = |r: &PointResult| -> [f64; 5] {
        std::array::from_fn(|i| rms(&r.trajectory.dense.iter().map(|y| y[i]).collect::<Vec<_>>()))
    };
    let mut csv = String::from("direction,exc_omega,rms_x,rms_y,rms_z,rms_phi_x,rms_phi_y\n");
    let mut series = Vec::new();
    for (name, rs, color) in [("up", &ru, 0), ("down", &rd, 1)] {
        let mut pts = Vec::new();
        for r in rs {
            let v = rms_of(r);
            let _ = writeln!(
                csv,
                "{name},{},{:e},{:e},{:e},{:e},{:e}",
                r.value, v[0], v[1], v[2], v[3], v[4]
            );
            if coord < 5 {
                pts.push((r.value, plot::state_unit(&a.coord).0 * v[coord]));
            }
        }
        series.push(Series::line(format!("sweep {name}"), pts, color));
    }
    match &a.out {
        Some(path) => write_file(path, &csv)?,
        None if a.plot.is_none() => print!("{csv}"),
        None => {}
    }
    if let Some(path) = &a.plot {
        if coord >= 5 {
            return param("--coord for frf must be a displacement (x, y, z, phi_x, phi_y)");
        }
        plot_result(
            plot::chart(
                path,
                &format!("RMS amplitude-frequency curve of {}", a.coord),
                "ω (rad/s)",
                &format!("RMS {} ({})", a.coord, plot::state_unit(&a.coord).1),
                &series,
            ),
            path,
        )?;
    }
    Ok(())
}
