//! `ballscrew spectrum3d`: the amplitude spectra of a sweep as a waterfall plot.

use super::{
    coord_index, param, plot, plot_result, run_sweep, sweep_spec, write_file, CliResult,
    Spectrum3dArgs, DB_RANGE,
};
use ballscrew::analysis::spectrum::{amplitude_spectrum, Window};
use std::f64::consts::TAU;
use std::fmt::Write as _;

pub fn run(a: Spectrum3dArgs) -> CliResult {
    let coord = coord_index(&a.coord, "--coord")?;
    let window = match a.window.as_str() {
        "rect" => Window::Rectangular,
        "hann" => Window::Hann,
        w => return param(format!("--window `{w}` must be rect or hann")),
    };
    if a.samples_per_period < 2 {
        return param("--samples-per-period must be >= 2");
    }
    let (spec, range) = sweep_spec(&a.sweep, a.samples_per_period)?;
    let results = run_sweep(&spec, range)?;
    let mut csv = String::from("param,freq_hz,amplitude\n");
    let mut spectra = Vec::new();
    for r in &results {
        let x: Vec<f64> = r.trajectory.dense.iter().map(|y| y[coord]).collect();
        let dt = TAU / r.trajectory.omega / a.samples_per_period as f64;
        let s = amplitude_spectrum(&x, dt, window);
        let pts: Vec<(f64, f64)> = s
            .freq_hz
            .iter()
            .zip(&s.amplitude)
            .filter(|(f, _)| a.fmax_hz <= 0.0 || **f <= a.fmax_hz)
            .map(|(f, a)| (*f, *a))
            .collect();
        for (f, amp) in &pts {
            let _ = writeln!(csv, "{},{f:e},{amp:e}", r.value);
        }
        spectra.push((r.value, pts));
    }
    match &a.out {
        Some(path) => write_file(path, &csv)?,
        None if a.plot.is_none() => print!("{csv}"),
        None => {}
    }
    if let Some(path) = &a.plot {
        // Waterfall: each spectrum drawn at its swept value, heights up to 3 point spacings.
        let (kp, pl) = plot::param_axis(&spec.param);
        let (k, unit) = plot::state_unit(&a.coord);
        let shown: Vec<(f64, Vec<(f64, f64)>)> = spectra
            .iter()
            .map(|(v, pts)| {
                let p = pts.iter().skip(1).map(|(f, amp)| (*f, k * amp)).collect();
                (kp * v, p)
            })
            .collect();
        let (series, height) = plot::waterfall(&shown, 3.0, a.db.then_some(DB_RANGE), unit);
        let title = format!("3-D spectrum of {} ({height})", a.coord);
        plot_result(plot::chart(path, &title, "f (Hz)", &pl, &series), path)?;
    }
    Ok(())
}
