//! `ballscrew simulate`: one forced run, its CSV and the four-panel response plot (time history, phase diagram with Poincaré points, spectrum, Poincaré section).

use super::{
    coord_index, model_from, param, params_from, plot, plot_result, run_err, run_spec, write_file,
    CliResult, SimulateArgs, DB_RANGE, PHASE_SAMPLES,
};
use ballscrew::analysis::classify::{self, Metric};
use ballscrew::analysis::poincare::{self, RunSpec};
use ballscrew::analysis::spectrum::{amplitude_spectrum, Window};
use ballscrew::analysis::{rms::rms, STATE_NAMES};
use ballscrew::model::Model;
use ballscrew::simulation::Simulation;
use plot::Series;
use std::f64::consts::TAU;
use std::fmt::Write as _;

pub fn run(a: SimulateArgs) -> CliResult {
    let coord = coord_index(&a.coord, "--coord")?;
    if a.plot.is_some() && coord >= 5 {
        return param("--coord for --plot must be a displacement (x, y, z, phi_x, phi_y)");
    }
    let p = params_from(&a.model)?;
    if !(p.exc_omega > 0.0) {
        return param(format!("parameter `exc_omega` = {} is invalid: simulate needs exc_omega > 0 (--set exc_omega=…)", p.exc_omega));
    }
    if a.samples_per_period < 2 {
        return param("--samples-per-period must be >= 2");
    }
    let model = model_from(p)?;
    let spec = run_spec(&a.run, a.samples_per_period)?;
    let mut sim = Simulation::new(model.clone(), 0.0);
    let traj = poincare::run(&mut sim, &spec).map_err(run_err)?;
    let metric = Metric::new(
        &traj.poincare,
        &model.derived().q_eq,
        traj.omega,
        0.5 * model.params().d_m,
    );
    let period = classify::period(&traj.poincare, &metric, 1e-4, 16);
    let drift = classify::drift(&traj.tail, &traj.poincare, &metric);
    let mut line = format!(
        "omega = {} rad/s, transient {} periods; RMS:",
        traj.omega, traj.transient_periods
    );
    for i in 0..5 {
        let x: Vec<f64> = traj.dense.iter().map(|y| y[i]).collect();
        let _ = write!(line, " {}={:.4e}", STATE_NAMES[i], rms(&x));
    }
    eprintln!("{line}");
    eprintln!(
        "motion: {} (Poincaré tolerance 1e-4 of amplitude {:.3e} m); transient drift {:.2e}",
        period.map_or("not periodic up to 16 periods".to_string(), |n| format!(
            "period-{n}"
        )),
        metric.amplitude,
        drift
    );
    if drift > 1e-3 {
        eprintln!("warning: Poincaré points have not converged (drift {drift:.2e} of the amplitude); lengthen --transient-time if the motion should be periodic");
    }
    if let Some(path) = &a.out {
        let mut s = String::from("t,x,y,z,phi_x,phi_y,v_x,v_y,v_z,w_x,w_y,F_Nx,F_Ny,F_Nz,M_Nx,M_Ny,n_contact,Q_max,p_max\n");
        for (t, y) in traj.dense_times.iter().zip(&traj.dense) {
            let c = model.contact_state(&[y[0], y[1], y[2], y[3], y[4]]);
            let p_max = if c.q_max > 0.0 {
                model.max_pressure(c.q_max)
            } else {
                0.0
            };
            let _ = write!(s, "{t:e}");
            for v in y.iter().chain(c.load.iter()) {
                let _ = write!(s, ",{v:e}");
            }
            let _ = writeln!(s, ",{},{:e},{:e}", c.n_contact, c.q_max, p_max);
        }
        write_file(path, &s)?;
    }
    if let Some(path) = &a.plot {
        let (dense, spp) = if a.samples_per_period >= PHASE_SAMPLES {
            (traj, a.samples_per_period)
        } else {
            // The same point again, sampled densely for a smooth phase diagram.
            let spec = RunSpec {
                samples_per_period: PHASE_SAMPLES,
                ..spec
            };
            let mut sim = Simulation::new(model.clone(), 0.0);
            let t = poincare::run(&mut sim, &spec).map_err(run_err)?;
            (t, PHASE_SAMPLES)
        };
        response_plot(
            path,
            (1400, 1000),
            &model,
            &dense,
            coord,
            &a.coord,
            spp,
            a.db,
        )?;
    }
    Ok(())
}

/// The four panels of the paper's single-point figures (waveform, spectrum, phase diagram with
/// the Poincaré points, Poincaré section) of coordinate `coord` from a run with dense samples,
/// in display units (µm, mm/s, deg, deg/s); the spectrum in dB re 1 display unit when `db`.
#[allow(clippy::too_many_arguments)]
pub fn response_plot(
    path: &str,
    size: (u32, u32),
    model: &Model,
    traj: &poincare::Trajectory,
    coord: usize,
    coord_name: &str,
    samples_per_period: u32,
    db: bool,
) -> CliResult {
    let (k, unit) = plot::state_unit(coord_name);
    let vname = STATE_NAMES[coord + 5];
    let (kv, vunit) = plot::state_unit(vname);
    let x: Vec<f64> = traj.dense.iter().map(|y| y[coord]).collect();
    let dt = TAU / traj.omega / samples_per_period as f64;
    let spec_ = amplitude_spectrum(&x, dt, Window::Rectangular);
    let wave_short: Vec<(f64, f64)> = traj
        .dense_times
        .iter()
        .zip(&x)
        .map(|(t, v)| (*t, k * v))
        .take((20 * samples_per_period) as usize)
        .collect();
    let fmax = 3.0 * model.derived().f_nat[4].max(traj.omega / TAU);
    let amp: Vec<(f64, f64)> = spec_
        .freq_hz
        .iter()
        .zip(&spec_.amplitude)
        .skip(1)
        .filter(|(f, _)| **f <= fmax)
        .map(|(f, a)| (*f, k * a))
        .collect();
    let (spectrum_pts, spectrum_label) = if db {
        let top = amp.iter().map(|p| p.1).fold(0.0, f64::max);
        let floor = plot::to_db(top, 1.0, -300.0) - DB_RANGE;
        (
            amp.iter()
                .map(|(f, a)| (*f, plot::to_db(*a, 1.0, floor)))
                .collect(),
            format!("{coord_name} amplitude (dB re 1 {unit})"),
        )
    } else {
        (amp, format!("{coord_name} amplitude ({unit})"))
    };
    let phase: Vec<(f64, f64)> = traj
        .dense
        .iter()
        .map(|y| (k * y[coord], kv * y[coord + 5]))
        .collect();
    let pc: Vec<(f64, f64)> = traj
        .poincare
        .iter()
        .map(|y| (k * y[coord], kv * y[coord + 5]))
        .collect();
    let xl = format!("{coord_name} ({unit})");
    let vl = format!("{vname} ({vunit})");
    let panels = [
        (
            "Waveform (first 20 sampled periods)",
            "t (s)",
            xl.as_str(),
            vec![Series::line("", wave_short, 0)],
        ),
        (
            "Amplitude spectrum",
            "f (Hz)",
            spectrum_label.as_str(),
            vec![Series::line("", spectrum_pts, 0)],
        ),
        (
            "Phase diagram with Poincaré points",
            xl.as_str(),
            vl.as_str(),
            vec![
                Series::line(
                    format!("trajectory ({samples_per_period} samples per period)"),
                    phase,
                    0,
                ),
                Series::markers("Poincaré points", pc.clone(), plot::RED),
            ],
        ),
        (
            "Poincaré section",
            xl.as_str(),
            vl.as_str(),
            vec![Series::markers("", pc, plot::RED)],
        ),
    ];
    plot_result(plot::four_panels(path, size, panels), path)
}
