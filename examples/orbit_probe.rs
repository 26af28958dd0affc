use ballscrew::analysis::orbit::{self, BallScrew, ForcedSystem, ShootOptions};
use ballscrew::analysis::poincare::{self, RunSpec};
use ballscrew::model::{Model, Params, N_STATE};
use ballscrew::simulation::Simulation;
fn main() {
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .map(|a| a.parse().unwrap())
        .collect();
    let (f0, omega, rt_o, rt_b, ntr) = (args[0], args[1], args[2], args[3], args[4] as u64);
    let mk = |rt: f64| {
        Model::new(Params {
            exc_F0: f0,
            exc_omega: omega,
            rel_tol: rt,
            ..Params::default()
        })
        .unwrap()
    };
    let mo = mk(rt_o);
    let sys = BallScrew::new(mo.clone());
    let t = std::time::Instant::now();
    let o = orbit::shoot_ballscrew(&sys, &sys.equilibrium(), &ShootOptions::default()).unwrap();
    println!(
        "orbit {:?} conv {} it {} res {:e} max|mu| {} work {:?}",
        t.elapsed(),
        o.converged,
        o.iterations,
        o.residual,
        o.max_abs_multiplier,
        o.work
    );
    println!("amp {:?}", &o.amplitude[..5]);
    let mb = mk(rt_b);
    let mut sim = Simulation::new(mb, 0.0);
    let t = std::time::Instant::now();
    let traj = poincare::run(
        &mut sim,
        &RunSpec {
            transient_periods: ntr,
            periods: 3,
            ..RunSpec::default()
        },
    )
    .unwrap();
    let p = traj.poincare.last().unwrap();
    let w = sys.weights();
    let amp = (0..5).fold(0.0_f64, |m, i| m.max(w[i] * o.amplitude[i]));
    let diff: [f64; N_STATE] = std::array::from_fn(|i| p[i] - o.state[i]);
    let d2: [f64; N_STATE] = std::array::from_fn(|i| traj.poincare[1][i] - p[i]);
    println!(
        "bf {:?} rel diff {:e}  bf settle {:e} stats {:?}",
        t.elapsed(),
        orbit::weighted_norm(&w, &diff) / amp,
        orbit::weighted_norm(&w, &d2) / amp,
        sim.stats()
    );
}
