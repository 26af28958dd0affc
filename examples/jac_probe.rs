use ballscrew::analysis::orbit::{BallScrew, ForcedSystem};
use ballscrew::model::{Model, Params};
use std::hint::black_box;
fn main() {
    let m = Model::new(Params { exc_F0: 6000.0, exc_omega: 1000.0, ..Params::default() }).unwrap();
    let sys = BallScrew::new(m.clone());
    let mut y = sys.equilibrium();
    y[0] += 3e-6; y[2] += 2e-6;
    let q = [y[0], y[1], y[2], y[3], y[4]];
    let n = 2_000_000;
    let t = std::time::Instant::now();
    let mut acc = 0.0;
    for _ in 0..n { acc += black_box(m.jacobian(black_box(&q)))[(0, 0)]; }
    println!("jacobian {:.1} ns", t.elapsed().as_nanos() as f64 / n as f64);
    let mut dy = [0.0; 10];
    let t = std::time::Instant::now();
    for _ in 0..n { sys.rhs(0.1, black_box(&y), &mut dy); acc += dy[5]; }
    println!("rhs {:.1} ns", t.elapsed().as_nanos() as f64 / n as f64);
    let cols = vec![0.5; 100]; let mut d = vec![0.0; 100];
    let t = std::time::Instant::now();
    for _ in 0..n { sys.variational(0.1, black_box(&y), black_box(&cols), &mut d); acc += d[7]; }
    println!("variational {:.1} ns {acc}", t.elapsed().as_nanos() as f64 / n as f64);
}
