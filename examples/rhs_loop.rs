use ballscrew::model::*;
fn main() {
    let m = Model::new(Params::default()).unwrap();
    let q = m.derived().q_eq;
    let mut y = [0.0; N_STATE];
    y[..5].copy_from_slice(&q);
    let a = Applied::default();
    let mut dy = [0.0; N_STATE];
    let n: usize = std::env::args().nth(1).map(|s| s.parse().unwrap()).unwrap_or(1_000_000);
    let t = std::time::Instant::now();
    for i in 0..n {
        y[0] = q[0] + (i % 7) as f64 * 1e-9;
        m.rhs(std::hint::black_box(&y), &a, &mut dy);
        std::hint::black_box(&dy);
    }
    println!("{:.1} ns/eval", t.elapsed().as_nanos() as f64 / n as f64);
}
