use ballscrew::model::*;
fn main() {
    let m = Model::new(Params::default()).unwrap();
    let d = m.derived();
    println!("K={:.6e} A={:e} z_p={:.6e}", d.K, d.A, d.z_p);
    println!("q_eq={:?}", d.q_eq);
    println!("f_nat={:?}", d.f_nat);
    println!("screw kappa={} nut kappa={}", d.contact.screw.kappa, d.contact.nut.kappa);
    let c = m.contact_state(&d.q_eq);
    println!("n_contact={} qmax={} p={:e}", c.n_contact, c.q_max, m.max_pressure(c.q_max));
}
