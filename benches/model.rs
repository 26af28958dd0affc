//! Criterion benches of the model core: one right-hand-side evaluation with the default 46 balls,
//! the analytic Jacobian, and simulated time per wall-clock time for RK4 and the adaptive solver
//! at the paper's strongly forced operating point (F0 = 6000 N, ω = 1000 rad/s).

use ballscrew::model::{Applied, Model, Params, SolverKind, N_STATE};
use ballscrew::simulation::Simulation;
use criterion::{black_box, criterion_group, criterion_main, Criterion, Throughput};
use std::time::Duration;

fn rhs(c: &mut Criterion) {
    let model = Model::new(Params::default()).unwrap();
    let mut y = [0.0; N_STATE];
    let q = model.derived().q_eq;
    y[..5].copy_from_slice(&[q[0] + 1e-7, q[1], q[2] - 1e-7, q[3] + 1e-6, q[4]]);
    let applied = Applied {
        inputs: [0.0; 5],
        phase: 0.3,
    };
    let mut dy = [0.0; N_STATE];
    c.bench_function("rhs_46_balls", |b| {
        b.iter(|| {
            model.rhs(black_box(&y), black_box(&applied), &mut dy);
            black_box(&dy);
        })
    });
    let qy = [y[0], y[1], y[2], y[3], y[4]];
    c.bench_function("restoring_46_balls", |b| {
        b.iter(|| black_box(model.restoring(black_box(&qy))))
    });
    // The hardware floor of the kernel: per ball, two square roots and one division, nothing else.
    let data: Vec<f64> = (0..46).map(|i| 1.0 + i as f64 * 1e-3).collect();
    c.bench_function("floor_2sqrt_1div_x46", |b| {
        b.iter(|| {
            let mut acc = [0.0_f64; 2];
            for pair in black_box(&data).chunks_exact(2) {
                for l in 0..2 {
                    let rho = pair[l].sqrt();
                    acc[l] += (rho - 0.5).sqrt() / rho;
                }
            }
            black_box(acc)
        })
    });
    c.bench_function("jacobian_46_balls", |b| {
        b.iter(|| black_box(model.jacobian(black_box(&q))))
    });
}

fn simulated_time(c: &mut Criterion) {
    let mut group = c.benchmark_group("simulate_F0_6000N_omega_1000");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(8));
    let span = 0.01;
    // Throughput in "elements" = simulated microseconds, so criterion's rate reads as µs/s.
    group.throughput(Throughput::Elements((span * 1e6) as u64));
    for (name, solver) in [
        ("rk4_dt_5e-6", SolverKind::Rk4),
        ("adaptive_rtol_1e-8", SolverKind::Adaptive),
    ] {
        let p = Params {
            exc_F0: 6000.0,
            exc_omega: 1000.0,
            solver,
            ..Params::default()
        };
        let model = Model::new(p).unwrap();
        group.bench_function(name, |b| {
            b.iter(|| {
                let mut sim = Simulation::new(model.clone(), 0.0);
                sim.advance(span).unwrap();
                black_box(sim.state()[0])
            })
        });
    }
    group.finish();
}

criterion_group!(benches, rhs, simulated_time);
criterion_main!(benches);
