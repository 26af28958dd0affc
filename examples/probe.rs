use ballscrew::model::*;
use ballscrew::simulation::Simulation;
fn main() {
    for rtol in [1e-6, 1e-8, 1e-10, 1e-12] {
        let p = Params {
            exc_F0: 3000.0,
            exc_omega: 1000.0,
            rel_tol: rtol,
            ..Params::default()
        };
        let mut s = Simulation::new(Model::new(p).unwrap(), 0.0);
        for k in 1..=40 {
            s.advance(k as f64 * 2.5e-4).unwrap();
        }
        println!(
            "{rtol:e} {:?} x={:e} vx={:e}",
            s.stats(),
            s.state()[0],
            s.state()[5]
        );
    }
}
