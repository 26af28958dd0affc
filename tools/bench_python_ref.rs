//! The Rust side of tools/bench_python.py: the same work as the Python calls it times, done by
//! the library in-process, so the script can print the binding's overhead. Prints one line
//! `CASE SECONDS` per case (the median of `--repeat` runs of each).
//!
//!     cargo run --release --example bench_python_ref -- [--repeat 15]
//!
//! Cases: `simulate_10` and `simulate_500` (Simulation::new, 10 or 500 output steps of
//! 1e-4 s with the outputs of each sample, as `Model.simulate`), `sweep_8` (an 8-point fresh
//! bifurcation sweep over ω, 100 transient and 10 sampled periods, as `ballscrew.bifurcation`),
//! `drive_simulate_500` (DriveSimulation, 500 steps of 1e-4 s with a motor torque set before
//! each and the outputs and accelerations of each sample, as `DriveModel.simulate`).

use ballscrew::analysis::poincare::RunSpec;
use ballscrew::analysis::sweep::{linspace, Mode, SweepSpec};
use ballscrew::fmus::drive::BALL_EVALUATIONS_PER_STEP;
use ballscrew::model::drive::{DriveModel, DriveParams};
use ballscrew::model::{Model, Params};
use ballscrew::simulation::{DriveSimulation, Simulation};
use std::hint::black_box;
use std::time::Instant;

fn forced() -> Params {
    Params {
        exc_F0: 6000.0,
        exc_omega: 9800.0,
        ..Params::default()
    }
}

fn simulate(model: &Model, steps: usize) -> f64 {
    let mut sim = Simulation::new(model.clone(), 0.0);
    let mut acc = 0.0;
    for k in 1..=steps {
        sim.advance(k as f64 * 1e-4).expect("run");
        let y = sim.state();
        let c = model.contact_state(&[y[0], y[1], y[2], y[3], y[4]]);
        acc += c.load[2] + model.max_pressure(c.q_max.max(1e-9));
    }
    acc
}

fn simulate_drive(model: &DriveModel, steps: usize) -> f64 {
    let mut sim = DriveSimulation::new(model.clone(), 0.0);
    let mut acc = 0.0;
    for k in 1..=steps {
        sim.set_input(5, 0.5);
        sim.advance_within(k as f64 * 1e-4, BALL_EVALUATIONS_PER_STEP)
            .expect("run");
        let o = sim.outputs();
        acc += o.contact.load[2] + o.loads.f_a + sim.derivative()[15];
    }
    acc
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn time(repeat: usize, mut f: impl FnMut()) -> f64 {
    f();
    median(
        (0..repeat)
            .map(|_| {
                let t = Instant::now();
                f();
                t.elapsed().as_secs_f64()
            })
            .collect(),
    )
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let repeat: usize = args
        .iter()
        .position(|a| a == "--repeat")
        .and_then(|i| args.get(i + 1))
        .and_then(|s| s.parse().ok())
        .unwrap_or(15);
    let model = Model::new(forced()).expect("model");
    for steps in [10, 500] {
        let s = time(repeat * 10, || {
            black_box(simulate(&model, steps));
        });
        println!("simulate_{steps} {s:e}");
    }
    let spec = SweepSpec {
        base: forced(),
        param: "exc_omega".into(),
        values: linspace(9000.0, 10000.0, 8),
        mode: Mode::Fresh,
        run: RunSpec {
            transient_periods: 100,
            periods: 10,
            ..RunSpec::default()
        },
    };
    let s = time(repeat.div_ceil(3), || {
        black_box(spec.run(0..8, &|| {}).expect("sweep"));
    });
    println!("sweep_8 {s:e}");
    let drive = DriveModel::new(DriveParams {
        exc_F0: 400.0,
        exc_omega: 2500.0,
        ..DriveParams::default()
    })
    .expect("drive");
    let s = time(repeat * 10, || {
        black_box(simulate_drive(&drive, 500));
    });
    println!("drive_simulate_500 {s:e}");
}
