//! `ballscrew summary`: the default model's derived quantities and a short forced run.

use super::{model_from, run_err, CliResult};
use ballscrew::analysis::rms::rms;
use ballscrew::model::Params;
use ballscrew::simulation::Simulation;
use std::io::Write as _;

pub fn run() -> CliResult {
    let started = std::time::Instant::now();
    let p = Params {
        exc_F0: 6000.0,
        exc_omega: 1000.0,
        ..Params::default()
    };
    let model = model_from(p)?;
    let d = model.derived();
    println!("BallScrew default model (the defaults of docs/model.md)");
    println!("  Hertz constant K     = {:.4e} N/m^1.5", d.K);
    println!("  preload offset z_p   = {:.4e} m", d.z_p);
    println!(
        "  natural frequencies  = {} Hz",
        d.f_nat
            .iter()
            .map(|f| format!("{f:.1}"))
            .collect::<Vec<_>>()
            .join(", ")
    );
    let mut sim = Simulation::new(model, 0.0);
    let n = 500;
    let (mut xs, mut zs, mut min_contact) =
        (Vec::with_capacity(n), Vec::with_capacity(n), i32::MAX);
    for k in 1..=n {
        sim.advance(k as f64 * 1e-4).map_err(run_err)?;
        xs.push(sim.state()[0]);
        zs.push(sim.state()[2]);
        min_contact = min_contact.min(sim.outputs().n_contact);
    }
    println!(
        "  0.05 s at exc_F0 = 6000 N, exc_omega = 1000 rad/s (from equilibrium, adaptive solver):"
    );
    println!(
        "    RMS x = {:.4e} m, RMS z = {:.4e} m, balls in contact min {} of {}",
        rms(&xs),
        rms(&zs),
        min_contact,
        2 * Params::default().N_balls
    );
    println!(
        "    {} steps, {:.0} ms",
        sim.stats().accepted,
        started.elapsed().as_secs_f64() * 1e3
    );
    let _ = std::io::stdout().flush();
    Ok(())
}
