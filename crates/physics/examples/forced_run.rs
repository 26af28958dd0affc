//! A forced run of the ball screw: the paper's excitation F0·sin(ωt) at F0 = 6000 N and
//! ω = 1000 rad/s, from the static equilibrium, for half a second; prints the RMS response of
//! the last 0.1 s and the fewest balls in contact.
//!
//! `cargo run --release -p ballscrew-physics --example forced_run`

use ballscrew_physics::model::{Model, Params};
use ballscrew_physics::simulation::Simulation;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let params = Params {
        exc_F0: 6000.0,
        exc_omega: 1000.0,
        ..Params::default()
    };
    // Every parameter is checked against its range here; a bad one is an error, not a panic.
    let model = Model::new(params)?;
    let n_balls = 2 * model.params().N_balls;
    println!("natural frequencies (Hz): {:.1?}", model.derived().f_nat);

    let mut sim = Simulation::new(model, 0.0);
    let (dt, t_end, t_keep): (f64, f64, f64) = (1e-4, 0.5, 0.4);
    let (mut sum_x2, mut sum_z2, mut n, mut fewest) = (0.0, 0.0, 0u32, i32::MAX);
    for k in 1..=(t_end / dt).round() as u32 {
        let t = f64::from(k) * dt;
        sim.advance(t)?;
        if t > t_keep {
            let y = sim.state();
            sum_x2 += y[0] * y[0];
            sum_z2 += y[2] * y[2];
            n += 1;
            fewest = fewest.min(sim.outputs().n_contact);
        }
    }
    let (rms_x, rms_z) = (
        (sum_x2 / f64::from(n)).sqrt(),
        (sum_z2 / f64::from(n)).sqrt(),
    );
    println!("RMS over the last 0.1 s: x = {rms_x:.4e} m, z = {rms_z:.4e} m");
    println!("fewest balls in contact: {fewest} of {n_balls}");
    println!(
        "{} accepted steps, {} right-hand sides",
        sim.stats().accepted,
        sim.stats().evaluations
    );
    // The axial response of this point is tens of nanometres to micrometres: a zero or
    // non-finite RMS means the excitation did not reach the model.
    if !(rms_z > 1e-9 && rms_z < 1e-3 && rms_x.is_finite()) {
        return Err(format!("implausible RMS z = {rms_z:e} m").into());
    }
    Ok(())
}
