//! The periodic orbit a run from rest settles to, with its Floquet multipliers: shooting after
//! the default transient (5 slowest decay times of the linearised model), and when that orbit
//! is unstable, the brute-force check that looks for the attracting motion (what
//! `ballscrew orbit` does).
//!
//! `cargo run --release -p ballscrew-analysis --example find_orbit [F0 omega]`
//! (default 3000 N at 983.19 rad/s, where a stable and an unstable period-1 orbit coexist).

use ballscrew_analysis::analysis::attractor::{self, AttractorOptions};
use ballscrew_analysis::analysis::orbit::{BallScrew, ForcedSystem, ShootOptions};
use ballscrew_physics::model::{Model, Params};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .map(|a| a.parse::<f64>())
        .collect::<Result<_, _>>()?;
    let (f0, omega) = match args[..] {
        [] => (3000.0, 983.1932773109244),
        [f, w] => (f, w),
        _ => return Err("give no arguments or two: F0 (N) and omega (rad/s)".into()),
    };
    let model = Model::new(Params {
        exc_F0: f0,
        exc_omega: omega,
        ..Params::default()
    })?;
    let sys = BallScrew::new(model);
    let transient = attractor::default_transient_time(&sys);
    let periods = attractor::periods_for(transient, sys.omega());
    // The period map is only as smooth as the integrator's tolerance: Newton's tolerance is
    // 100·rel_tol of this system (`ShootOptions::for_system`), as in `ballscrew orbit`.
    let shoot = ShootOptions {
        transient_periods: periods,
        ..ShootOptions::for_system(&sys)
    };
    let report = attractor::find_attractor(
        &sys,
        &sys.equilibrium(),
        &AttractorOptions {
            shoot,
            check: true,
            check_periods: 2 * periods,
        },
    )?;
    println!("F0 = {f0} N, omega = {omega} rad/s, transient {transient:.3} s ({periods} periods)");
    println!("found by: {}", report.found_by);
    let o = &report.orbit;
    println!(
        "converged {} in {} iterations, stable {}, max |mu| = {:.4}",
        o.converged, o.iterations, o.stable, o.max_abs_multiplier
    );
    println!(
        "state at phase 0: x = {:.4e} m, y = {:.4e} m, z = {:.4e} m",
        o.state[0], o.state[1], o.state[2]
    );
    println!(
        "amplitudes: x = {:.4e} m, z = {:.4e} m",
        o.amplitude.x, o.amplitude.z
    );
    match (&report.verdict, report.attracting) {
        (_, true) => println!("this is the motion a simulation from rest settles to"),
        (Some(v), false) => println!("{v}"),
        (None, false) => println!("no attracting period-1 orbit was found"),
    }
    // A reported stable orbit has every multiplier inside the unit circle.
    if o.stable && o.max_abs_multiplier >= 1.0 {
        return Err("a stable orbit with a multiplier outside the unit circle".into());
    }
    Ok(())
}
