use ballscrew::model::*;
fn main() {
    for sf in [1.0, 0.5, 0.125, 0.004] {
        let m = Model::new(Params { stiffness_factor: sf, ..Params::default() }).unwrap();
        let d = m.derived();
        println!("sf={sf} K={:.4e} z_p={:.4e} f={:?}", d.K, d.z_p, d.f_nat.map(|f| (f * 10.0).round() / 10.0));
    }
}
