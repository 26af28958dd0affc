//! The variable table against the contract (MODEL.md), the FMI 2.0 rules, and the committed
//! modelDescription/BallScrew.xml.

use ballscrew::fmi::variables::{Causality, Initial, Kind, Variability};
use ballscrew::fmus::ballscrew::{by_name, UNITS, VARIABLES};

use ballscrew::fmi::fnv1a_128;
use ballscrew::fmus::{documentation_html, guid, model_description_xml};
use ballscrew::model::{Params, START_NAMES};

#[test]
fn committed_model_description_is_the_generated_one() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/modelDescription/BallScrew.xml"
    );
    let committed =
        std::fs::read_to_string(path).expect("modelDescription/BallScrew.xml is committed");
    assert!(
        committed == ballscrew::fmi::xml::without_commit(&model_description_xml()),
        "modelDescription/BallScrew.xml differs from ballscrew::fmus::model_description_xml(): \
         run `cargo xtask fmu --update-descriptions` and commit the file"
    );
}

/// Every name of MODEL.md with its causality and type.
const CONTRACT: &[(&str, Causality, Kind)] = {
    use Causality::*;
    use Kind::*;
    &[
        ("F_x", Input, Real),
        ("F_y", Input, Real),
        ("F_z", Input, Real),
        ("M_x", Input, Real),
        ("M_y", Input, Real),
        ("x", Output, Real),
        ("y", Output, Real),
        ("z", Output, Real),
        ("phi_x", Output, Real),
        ("phi_y", Output, Real),
        ("v_x", Output, Real),
        ("v_y", Output, Real),
        ("v_z", Output, Real),
        ("w_x", Output, Real),
        ("w_y", Output, Real),
        ("F_Nx", Output, Real),
        ("F_Ny", Output, Real),
        ("F_Nz", Output, Real),
        ("M_Nx", Output, Real),
        ("M_Ny", Output, Real),
        ("n_contact", Output, Integer),
        ("Q_max", Output, Real),
        ("p_max", Output, Real),
        ("d_m", Parameter, Real),
        ("lead", Parameter, Real),
        ("D_ball", Parameter, Real),
        ("alpha_0", Parameter, Real),
        ("L_nut", Parameter, Real),
        ("N_c", Parameter, Real),
        ("N_balls", Parameter, Integer),
        ("m", Parameter, Real),
        ("I_x", Parameter, Real),
        ("I_y", Parameter, Real),
        ("F_preload", Parameter, Real),
        ("f_s", Parameter, Real),
        ("f_n", Parameter, Real),
        ("E", Parameter, Real),
        ("nu", Parameter, Real),
        ("stiffness_factor", Parameter, Real),
        ("ball_layout", Parameter, Integer),
        ("p_limit", Parameter, Real),
        ("zeta_r", Parameter, Real),
        ("f_r", Parameter, Real),
        ("zeta_a", Parameter, Real),
        ("f_a", Parameter, Real),
        ("g", Parameter, Real),
        ("deflection_angle", Parameter, Real),
        ("exc_F0", Parameter, Real),
        ("exc_omega", Parameter, Real),
        ("exc_arm", Parameter, Real),
        ("start_at_equilibrium", Parameter, Boolean),
        ("x_start", Parameter, Real),
        ("y_start", Parameter, Real),
        ("z_start", Parameter, Real),
        ("phi_x_start", Parameter, Real),
        ("phi_y_start", Parameter, Real),
        ("v_x_start", Parameter, Real),
        ("v_y_start", Parameter, Real),
        ("v_z_start", Parameter, Real),
        ("w_x_start", Parameter, Real),
        ("w_y_start", Parameter, Real),
        ("solver", Parameter, Integer),
        ("step_size", Parameter, Real),
        ("max_step", Parameter, Real),
        ("rel_tol", Parameter, Real),
        ("abs_tol", Parameter, Real),
        ("A", CalculatedParameter, Real),
        ("K", CalculatedParameter, Real),
        ("z_p", CalculatedParameter, Real),
        ("c_r", CalculatedParameter, Real),
        ("c_a", CalculatedParameter, Real),
        ("c_phi_x", CalculatedParameter, Real),
        ("c_phi_y", CalculatedParameter, Real),
        ("M_hold", CalculatedParameter, Real),
        ("f_nat_1", CalculatedParameter, Real),
        ("f_nat_2", CalculatedParameter, Real),
        ("f_nat_3", CalculatedParameter, Real),
        ("f_nat_4", CalculatedParameter, Real),
        ("f_nat_5", CalculatedParameter, Real),
    ]
};

#[test]
fn every_contract_name_is_in_the_table_with_its_causality_and_type() {
    for &(name, causality, kind) in CONTRACT {
        let v = by_name(name).unwrap_or_else(|| panic!("MODEL.md name `{name}` missing"));
        assert_eq!((v.causality, v.kind()), (causality, kind), "{name}");
    }
    let tunable: Vec<&str> = VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Parameter && v.variability == Variability::Tunable)
        .map(|v| v.name)
        .collect();
    assert_eq!(tunable, ["zeta_r", "zeta_a", "exc_F0", "exc_omega"]);
}

#[test]
fn names_and_value_references_are_unique() {
    for (i, v) in VARIABLES.iter().enumerate() {
        assert_eq!(v.vr as usize, i);
        assert_eq!(
            VARIABLES.iter().filter(|w| w.name == v.name).count(),
            1,
            "{}",
            v.name
        );
        assert!(!v.description.is_empty(), "{} needs a description", v.name);
    }
}

#[test]
fn every_params_field_has_a_variable() {
    // Field names from the Debug form of Params: the table must cover each one.
    let debug = format!("{:?}", Params::default());
    let body = &debug[debug.find('{').unwrap() + 1..debug.rfind('}').unwrap()];
    let mut fields = Vec::new();
    let mut depth = 0;
    let mut start = 0;
    for (i, ch) in body.char_indices() {
        match ch {
            '[' | '(' | '{' => depth += 1,
            ']' | ')' | '}' => depth -= 1,
            ',' if depth == 0 => {
                fields.push(body[start..i].trim().split(':').next().unwrap().to_string());
                start = i + 1;
            }
            _ => {}
        }
    }
    fields.push(body[start..].trim().split(':').next().unwrap().to_string());
    assert_eq!(fields.len(), 44, "{fields:?}");
    for f in &fields {
        if f == "start" {
            START_NAMES
                .iter()
                .for_each(|n| assert!(by_name(n).is_some(), "{n}"));
        } else {
            let v = by_name(f).unwrap_or_else(|| panic!("Params field `{f}` has no variable"));
            assert_eq!(v.causality, Causality::Parameter, "{f}");
        }
    }
    let parameters = VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
        .count();
    assert_eq!(parameters, fields.len());
    assert!(START_NAMES.iter().all(|n| fields.iter().any(|f| f == n)));
    assert_eq!(
        Params::DECLS.len(),
        fields.len(),
        "one declaration per field"
    );
}

#[test]
fn causality_variability_initial_combinations_are_legal() {
    for v in VARIABLES.iter() {
        let legal = match v.causality {
            Causality::Parameter => {
                matches!(v.variability, Variability::Fixed | Variability::Tunable)
                    && v.initial == Some(Initial::Exact)
            }
            Causality::CalculatedParameter => {
                matches!(v.variability, Variability::Fixed | Variability::Tunable)
                    && v.initial == Some(Initial::Calculated)
            }
            Causality::Input => {
                matches!(
                    v.variability,
                    Variability::Continuous | Variability::Discrete
                ) && v.initial.is_none()
            }
            Causality::Output | Causality::Local => {
                matches!(
                    v.variability,
                    Variability::Continuous | Variability::Discrete
                ) && v.initial == Some(Initial::Calculated)
            }
        };
        assert!(
            legal,
            "{}: {:?} {:?} {:?}",
            v.name, v.causality, v.variability, v.initial
        );
        // Only Real variables can be continuous; inputs and exact ones need a start value.
        assert!(
            v.variability != Variability::Continuous || v.kind() == Kind::Real,
            "{}",
            v.name
        );
        let needs_start = v.causality == Causality::Input || v.initial == Some(Initial::Exact);
        assert_eq!(v.start().is_some(), needs_start, "{}", v.name);
    }
    // Damping coefficients follow the tunable damping ratios, so they are tunable too.
    for name in ["c_r", "c_a", "c_phi_x", "c_phi_y"] {
        assert_eq!(by_name(name).unwrap().variability, Variability::Tunable);
    }
}

#[test]
fn units_and_display_units_are_defined() {
    for v in VARIABLES.iter() {
        if let Some(unit) = v.unit {
            let u = UNITS
                .iter()
                .find(|u| u.name == unit)
                .unwrap_or_else(|| panic!("{}: unit {unit}", v.name));
            if let Some(d) = v.display_unit {
                assert!(
                    u.display.iter().any(|(n, _)| *n == d),
                    "{}: display unit {d} of {unit}",
                    v.name
                );
            }
        } else {
            assert!(v.display_unit.is_none());
        }
        assert!(v.kind() == Kind::Real || v.unit.is_none());
    }
    let m = UNITS.iter().find(|u| u.name == "m").unwrap();
    assert_eq!(m.display, &[("mm", 1e3), ("um", 1e6)]);
    let rad = UNITS.iter().find(|u| u.name == "rad").unwrap();
    assert_eq!(rad.display[0].1, 180.0 / std::f64::consts::PI);
    let rads = UNITS.iter().find(|u| u.name == "rad/s").unwrap();
    assert_eq!(
        rads.display[0],
        ("rpm", 60.0 / (2.0 * std::f64::consts::PI))
    );
}

#[test]
fn guid_is_a_stable_hash_of_the_table() {
    let g = guid();
    assert_eq!(g.len(), 38);
    let parts: Vec<&str> = g
        .trim_matches(|c| c == '{' || c == '}')
        .split('-')
        .collect();
    assert_eq!(
        parts.iter().map(|p| p.len()).collect::<Vec<_>>(),
        [8, 4, 4, 4, 12]
    );
    assert!(model_description_xml().contains(&format!("guid=\"{g}\"")));
    // FNV-1a 128 reference values.
    assert_eq!(fnv1a_128(b""), 0x6c62272e07bb014262b821756295c58d);
    assert_eq!(fnv1a_128(b"a"), 0xd228cb696f1a8caf78912b704e4a8964);
    let table = ballscrew::fmus::canonical_table();
    assert_eq!(
        format!("{:032x}", fnv1a_128(table.as_bytes())),
        g.replace(['{', '}', '-'], "")
    );
    // A one-character change of the table changes the GUID.
    let changed = table.replacen("pitch circle diameter", "pitch circle diameteR", 1);
    assert_ne!(fnv1a_128(changed.as_bytes()), fnv1a_128(table.as_bytes()));
}

#[test]
fn model_description_lists_every_variable_and_the_capabilities() {
    let xml = model_description_xml();
    assert_eq!(xml.matches("<ScalarVariable ").count(), VARIABLES.len());
    for v in VARIABLES.iter() {
        assert!(
            xml.contains(&format!("name=\"{}\" valueReference=\"{}\"", v.name, v.vr)),
            "{}",
            v.name
        );
    }
    for attr in [
        "modelIdentifier=\"BallScrew\"",
        "canHandleVariableCommunicationStepSize=\"true\"",
        "canInterpolateInputs=\"true\"",
        "maxOutputDerivativeOrder=\"1\"",
        "canGetAndSetFMUstate=\"true\"",
        "canSerializeFMUstate=\"true\"",
        "canNotUseMemoryManagementFunctions=\"true\"",
        "<DefaultExperiment startTime=\"0\" stopTime=\"0.1\" stepSize=\"0.0001\"/>",
        "<Category name=\"logStatusError\"",
        "<BaseUnit kg=\"1\" m=\"1\" s=\"-2\"/>",
    ] {
        assert!(xml.contains(attr), "{attr}");
    }
    let outputs = VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .count();
    // No output depends directly on an input (indices 1 … 5); each lists the states it reads
    // (Model Exchange knowns). Only der(exc_phase) depends on nothing.
    let section = &xml[xml.find("<Outputs>").unwrap()..xml.find("</Outputs>").unwrap()];
    assert_eq!(section.matches("<Unknown ").count(), outputs);
    for line in section.lines().filter(|l| l.contains("<Unknown ")) {
        let deps = line
            .split("dependencies=\"")
            .nth(1)
            .unwrap()
            .split('"')
            .next()
            .unwrap();
        assert!(!deps.is_empty(), "{line}");
        assert!(
            deps.split(' ').all(|d| d.parse::<usize>().unwrap() > 5),
            "{line}"
        );
    }
    assert_eq!(xml.matches("dependencies=\"\"").count(), 1);
    assert!(xml.contains("providesDirectionalDerivative=\"true\""));
}

#[test]
fn documentation_lists_every_variable() {
    let html = documentation_html();
    for v in VARIABLES.iter() {
        assert!(
            html.contains(&format!("<td><code>{}</code></td>", v.name)),
            "{}",
            v.name
        );
    }
    assert!(html.contains("Where this differs from the paper"));
}
