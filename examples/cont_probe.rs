use ballscrew::analysis::continuation::{self, BallScrewFamily, ContOptions};
use ballscrew::model::Params;
fn main() {
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .map(|a| a.parse().unwrap())
        .collect();
    let p = Params {
        exc_F0: args[0],
        exc_omega: args[1],
        ..Params::default()
    };
    let fam = BallScrewFamily::new(p, "exc_omega").unwrap();
    let opts = ContOptions {
        from: args[1],
        to: args[2],
        fd_step: args[4],
        shoot: ballscrew::analysis::orbit::ShootOptions {
            tol: args[3],
            ..Default::default()
        },
        ..ContOptions::default()
    };
    let t = std::time::Instant::now();
    let sys = ballscrew::analysis::orbit::BallScrew::new(
        ballscrew::model::Model::new(Params {
            exc_F0: args[0],
            exc_omega: args[1],
            ..Params::default()
        })
        .unwrap(),
    );
    let eq = sys.equilibrium();
    let b = continuation::continue_branch::<_, 10, 110>(&fam, &eq, &opts, &|p| eprint!("{p:.1} "))
        .unwrap();
    eprintln!();
    println!(
        "{:?} points {} stop {} work {:?}",
        t.elapsed(),
        b.points.len(),
        b.stop,
        b.work
    );
    for bif in &b.bifurcations {
        println!(
            "{} {} located {} max|mu| {}",
            bif.kind.name(),
            bif.param,
            bif.located,
            bif.orbit.max_abs_multiplier
        );
    }
    for pt in b.points.iter().step_by(5) {
        println!(
            "{:.2} s={:.3} stable {} |mu| {:.4} amp_z {:.3e} it {}",
            pt.param,
            pt.arclength,
            pt.orbit.stable,
            pt.orbit.max_abs_multiplier,
            pt.orbit.amplitude[2],
            pt.orbit.iterations
        );
    }
}
