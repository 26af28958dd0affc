//! The feed drive `BallScrewDrive` under a constant table force: its natural frequencies and
//! axial stiffness, the static equilibrium under F_t = 300 N with the motor holding
//! T_m = −p·F_t, and a run from that equilibrium with those inputs, which must stay there.
//!
//! `cargo run --release --example feed_drive_statics`

use ballscrew::model::drive::{idx, DriveModel, DriveParams};
use ballscrew::simulation::DriveSimulation;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let model = DriveModel::new(DriveParams::default())?;
    let d = model.derived();
    println!("natural frequencies, motor held (Hz): {:.1?}", d.f_nat);
    println!(
        "axial stiffness of the table, motor held: {:.4e} N/m",
        d.k_axial
    );

    let f_t = 300.0;
    let rest = model.equilibrium_under(0.0, &[0.0; 5])?;
    let loaded = model.equilibrium_under(f_t, &[0.0; 5])?;
    let dz = loaded[idx::Z_T] - rest[idx::Z_T];
    // k_axial is the tangent stiffness at rest: 300 N is small against the preload, so the
    // secant stiffness is within a few per cent of it.
    println!(
        "table moves {:.4} µm under {f_t} N: secant stiffness {:.4e} N/m",
        dz * 1e6,
        f_t / dz.abs()
    );

    let t_m = -d.p * f_t;
    let mut sim = DriveSimulation::new(model, 0.0);
    sim.set_state(loaded);
    sim.set_input(5, t_m); // T_m
    sim.set_input(6, f_t); // F_t
    let mut drift = 0.0_f64;
    for k in 1..=100 {
        sim.advance(f64::from(k) * 1e-3)?;
        drift = drift.max((sim.state()[idx::Z_T] - loaded[idx::Z_T]).abs());
    }
    println!("largest table drift over 0.1 s at rest under the same loads: {drift:.3e} m");
    if drift > 1e-3 * dz.abs() {
        return Err("the static equilibrium is not at rest".into());
    }
    Ok(())
}
