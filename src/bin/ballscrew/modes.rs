//! `ballscrew modes`: the natural frequencies and mode shapes of the model linearised at its equilibrium.

use super::{model_from, params_from, run_err, CliResult, ModesArgs};
use ballscrew::analysis::STATE_NAMES;

pub fn run(a: ModesArgs) -> CliResult {
    let model = model_from(params_from(&a.model)?)?;
    let d = model.derived();
    if a.json {
        #[derive(serde::Serialize)]
        struct Equilibrium {
            x: f64,
            y: f64,
            z: f64,
            phi_x: f64,
            phi_y: f64,
        }
        #[derive(serde::Serialize)]
        struct ModesJson {
            equilibrium: Equilibrium,
            natural_frequencies_hz: [f64; 5],
            mode_shapes: [[f64; 5]; 5],
        }
        let q = d.q_eq;
        let v = ModesJson {
            equilibrium: Equilibrium {
                x: q[0],
                y: q[1],
                z: q[2],
                phi_x: q[3],
                phi_y: q[4],
            },
            natural_frequencies_hz: d.f_nat,
            mode_shapes: d.mode_shapes,
        };
        println!("{}", serde_json::to_string_pretty(&v).map_err(run_err)?);
    } else {
        println!("static equilibrium (x, y, z m; phi_x, phi_y rad):");
        for (name, q) in STATE_NAMES.iter().zip(&d.q_eq).take(5) {
            println!("  {name:6} = {q:+.6e}");
        }
        println!("M_hold = {:.6e} N·m", d.M_hold);
        println!("natural frequencies and mass-normalised mode shapes (x, y, z, phi_x, phi_y):");
        for i in 0..5 {
            let s: Vec<String> = d.mode_shapes[i]
                .iter()
                .map(|v| format!("{v:+.4e}"))
                .collect();
            println!("  {:9.3} Hz  [{}]", d.f_nat[i], s.join(", "));
        }
    }
    Ok(())
}
