//! Times the restoring-force kernel alone: `rhs_loop [N]` prints ns per evaluation.
use ballscrew::model::*;
fn main() {
    let balls = BallSet::new(
        23,
        2.5,
        0.016,
        BallLayout::OneTurn,
        0.042,
        7.144e-4,
        std::f64::consts::FRAC_PI_4,
        8.868e-6,
        6.518e9,
    );
    let q = [2.78e-7, 2.18e-7, 9.0e-10, -1.78e-5, 3.95e-6];
    let n: usize = std::env::args()
        .nth(1)
        .map(|s| s.parse().unwrap())
        .unwrap_or(1_000_000);
    let t = std::time::Instant::now();
    let mut sink = 0.0;
    for i in 0..n {
        let mut qi = q;
        qi[0] += (i % 7) as f64 * 1e-9;
        sink += balls.load(std::hint::black_box(&qi))[0];
    }
    std::hint::black_box(sink);
    println!(
        "kernel: {:.1} ns/eval",
        t.elapsed().as_nanos() as f64 / n as f64
    );
    rhs_timing(n);
}

#[allow(dead_code)]
fn rhs_timing(n: usize) {
    let m = Model::new(Params::default()).unwrap();
    let q = m.derived().q_eq;
    let mut y = [0.0; N_STATE];
    y[..5].copy_from_slice(&q);
    let a = Applied::default();
    let mut dy = [0.0; N_STATE];
    let t = std::time::Instant::now();
    for i in 0..n {
        y[0] = q[0] + (i % 7) as f64 * 1e-9;
        m.rhs(std::hint::black_box(&y), &a, &mut dy);
        std::hint::black_box(&dy);
    }
    println!(
        "model rhs: {:.1} ns/eval",
        t.elapsed().as_nanos() as f64 / n as f64
    );
    let t = std::time::Instant::now();
    let mut sink = 0.0;
    for i in 0..n {
        let mut qi = q;
        qi[0] += (i % 7) as f64 * 1e-9;
        sink += m.restoring(std::hint::black_box(&qi))[0];
    }
    std::hint::black_box(sink);
    println!(
        "model restoring at q_eq: {:.1} ns/eval  q_eq={:?}",
        t.elapsed().as_nanos() as f64 / n as f64,
        q
    );
    let balls = m.balls();
    let qq = [2.78e-7, 2.18e-7, 9.0e-10, -1.78e-5, 3.95e-6];
    let t = std::time::Instant::now();
    for i in 0..n {
        let mut qi = qq;
        qi[0] += (i % 7) as f64 * 1e-9;
        sink += balls.load(std::hint::black_box(&qi))[0];
    }
    std::hint::black_box(sink);
    println!(
        "model balls at rounded q: {:.1} ns/eval",
        t.elapsed().as_nanos() as f64 / n as f64
    );
}
