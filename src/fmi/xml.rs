//! The modelDescription.xml, written from the variable table with quick-xml.

use super::instance::LOG_CATEGORIES;
use super::variables::{Causality, Initial, Kind, Value, Variability, Variable, VARIABLES};
use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;
use std::io;

/// A unit: name, SI base-unit exponents (kg, m, s, A, K, mol, cd, rad) and display units with
/// their factors (display = factor · value).
pub struct Unit {
    /// Unit name, as used by the variables.
    pub name: &'static str,
    /// Exponents of kg, m, s, A, K, mol, cd, rad; `None` where an exponent is not an integer
    /// (FMI 2.0 base-unit exponents are integers).
    pub base: Option<[i32; 8]>,
    /// Display units: name and factor.
    pub display: &'static [(&'static str, f64)],
}

const fn base(kg: i32, m: i32, s: i32, rad: i32) -> Option<[i32; 8]> {
    Some([kg, m, s, 0, 0, 0, 0, rad])
}

/// Every unit the variables use.
pub const UNITS: &[Unit] = &[
    Unit {
        name: "m",
        base: base(0, 1, 0, 0),
        display: &[("mm", 1e3), ("um", 1e6)],
    },
    Unit {
        name: "rad",
        base: base(0, 0, 0, 1),
        display: &[("deg", 57.29577951308232)],
    },
    Unit {
        name: "N",
        base: base(1, 1, -2, 0),
        display: &[],
    },
    Unit {
        name: "N.m",
        base: base(1, 2, -2, 0),
        display: &[],
    },
    Unit {
        name: "kg",
        base: base(1, 0, 0, 0),
        display: &[],
    },
    Unit {
        name: "kg.m2",
        base: base(1, 2, 0, 0),
        display: &[],
    },
    Unit {
        name: "s",
        base: base(0, 0, 1, 0),
        display: &[("ms", 1e3)],
    },
    Unit {
        name: "Pa",
        base: base(1, -1, -2, 0),
        display: &[("MPa", 1e-6), ("GPa", 1e-9)],
    },
    Unit {
        name: "Hz",
        base: base(0, 0, -1, 0),
        display: &[("kHz", 1e-3)],
    },
    // The Hertz constant has m^-0.5: not expressible with integer exponents.
    Unit {
        name: "N/m1.5",
        base: None,
        display: &[],
    },
    Unit {
        name: "N.s/m",
        base: base(1, 0, -1, 0),
        display: &[],
    },
    Unit {
        name: "N.m.s/rad",
        base: base(1, 2, -1, -1),
        display: &[],
    },
    Unit {
        name: "m/s",
        base: base(0, 1, -1, 0),
        display: &[],
    },
    Unit {
        name: "rad/s",
        base: base(0, 0, -1, 1),
        display: &[("rpm", 9.549296585513721)],
    },
    Unit {
        name: "m/s2",
        base: base(0, 1, -2, 0),
        display: &[],
    },
];

/// Shortest round-trip decimal form of a double, valid as xs:double.
pub fn format_real(v: f64) -> String {
    let a = v.abs();
    if v == 0.0 || (1e-4..1e15).contains(&a) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

fn format_value(v: Value) -> String {
    match v {
        Value::Real(x) => format_real(x),
        Value::Integer(n) => n.to_string(),
        Value::Boolean(b) => b.to_string(),
    }
}

/// FMI attribute spelling of a causality.
pub fn causality_name(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
    }
}

/// FMI attribute spelling of a variability.
pub fn variability_name(v: Variability) -> &'static str {
    match v {
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

/// FMI attribute spelling of `initial`.
pub fn initial_name(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Calculated => "calculated",
    }
}

/// FMI element name of a type.
pub fn kind_name(k: Kind) -> &'static str {
    match k {
        Kind::Real => "Real",
        Kind::Integer => "Integer",
        Kind::Boolean => "Boolean",
    }
}

/// Model-wide facts shared by the XML and the documentation.
pub const DEFAULT_START_TIME: f64 = 0.0;
/// Default stop time (s).
pub const DEFAULT_STOP_TIME: f64 = 0.1;
/// Default communication step (s).
pub const DEFAULT_STEP_SIZE: f64 = 1e-4;

const DESCRIPTION: &str = "Nonlinear 5-DOF dynamic model of a preloaded single-nut ball screw \
    (exact Hertz contact of every ball, held deflection angle, harmonic excitation)";

fn scalar_variable(w: &mut Writer<Vec<u8>>, v: &Variable) -> io::Result<()> {
    let vr = v.vr.to_string();
    let mut el = w
        .create_element("ScalarVariable")
        .with_attribute(("name", v.name))
        .with_attribute(("valueReference", vr.as_str()))
        .with_attribute(("description", v.description))
        .with_attribute(("causality", causality_name(v.causality)))
        .with_attribute(("variability", variability_name(v.variability)));
    if let Some(initial) = v.initial {
        el = el.with_attribute(("initial", initial_name(initial)));
    }
    el.write_inner_content(|w| {
        let mut t = w.create_element(kind_name(v.kind()));
        if let Some(unit) = v.unit {
            t = t.with_attribute(("unit", unit));
        }
        if let Some(display) = v.display_unit {
            t = t.with_attribute(("displayUnit", display));
        }
        let start = v.start().map(format_value);
        if let Some(start) = &start {
            t = t.with_attribute(("start", start.as_str()));
        }
        t.write_empty()?;
        Ok(())
    })?;
    Ok(())
}

fn unit_definitions(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    const BASE_NAMES: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];
    w.create_element("UnitDefinitions")
        .write_inner_content(|w| {
            for unit in UNITS {
                let element = w.create_element("Unit").with_attribute(("name", unit.name));
                if unit.base.is_none() && unit.display.is_empty() {
                    element.write_empty()?;
                    continue;
                }
                element.write_inner_content(|w| {
                    if let Some(exponents) = unit.base {
                        let values: Vec<(&str, String)> = BASE_NAMES
                            .iter()
                            .zip(exponents)
                            .filter(|(_, e)| *e != 0)
                            .map(|(n, e)| (*n, e.to_string()))
                            .collect();
                        w.create_element("BaseUnit")
                            .with_attributes(values.iter().map(|(n, e)| (*n, e.as_str())))
                            .write_empty()?;
                    }
                    for (name, factor) in unit.display {
                        let factor = format_real(*factor);
                        w.create_element("DisplayUnit")
                            .with_attribute(("name", *name))
                            .with_attribute(("factor", factor.as_str()))
                            .write_empty()?;
                    }
                    Ok(())
                })?;
            }
            Ok(())
        })?;
    Ok(())
}

fn model_structure(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    // ModelVariables indices are 1-based positions in the table.
    let index = |v: &Variable| (v.vr + 1).to_string();
    w.create_element("ModelStructure")
        .write_inner_content(|w| {
            w.create_element("Outputs").write_inner_content(|w| {
                // No output depends directly on an input: inputs act only through the integration.
                for v in VARIABLES
                    .iter()
                    .filter(|v| v.causality == Causality::Output)
                {
                    let i = index(v);
                    w.create_element("Unknown")
                        .with_attribute(("index", i.as_str()))
                        .with_attribute(("dependencies", ""))
                        .write_empty()?;
                }
                Ok(())
            })?;
            w.create_element("InitialUnknowns")
                .write_inner_content(|w| {
                    // Dependencies left out: each may depend on every parameter.
                    for v in VARIABLES.iter().filter(|v| {
                        matches!(
                            v.causality,
                            Causality::Output | Causality::CalculatedParameter
                        ) && v.initial == Some(Initial::Calculated)
                    }) {
                        let i = index(v);
                        w.create_element("Unknown")
                            .with_attribute(("index", i.as_str()))
                            .write_empty()?;
                    }
                    Ok(())
                })?;
            Ok(())
        })?;
    Ok(())
}

fn write(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let generation_tool = format!("ballscrew {} (Rust, quick-xml)", env!("CARGO_PKG_VERSION"));
    w.create_element("fmiModelDescription")
        .with_attribute(("fmiVersion", "2.0"))
        .with_attribute(("modelName", "BallScrew"))
        .with_attribute(("guid", super::guid()))
        .with_attribute(("description", DESCRIPTION))
        .with_attribute(("version", env!("CARGO_PKG_VERSION")))
        .with_attribute(("generationTool", generation_tool.as_str()))
        .with_attribute(("variableNamingConvention", "flat"))
        .with_attribute(("numberOfEventIndicators", "0"))
        .write_inner_content(|w| {
            w.create_element("CoSimulation")
                .with_attribute(("modelIdentifier", "BallScrew"))
                .with_attribute(("needsExecutionTool", "false"))
                .with_attribute(("canHandleVariableCommunicationStepSize", "true"))
                .with_attribute(("canInterpolateInputs", "true"))
                .with_attribute(("maxOutputDerivativeOrder", "1"))
                .with_attribute(("canRunAsynchronuously", "false"))
                .with_attribute(("canBeInstantiatedOnlyOncePerProcess", "false"))
                .with_attribute(("canNotUseMemoryManagementFunctions", "true"))
                .with_attribute(("canGetAndSetFMUstate", "true"))
                .with_attribute(("canSerializeFMUstate", "true"))
                .with_attribute(("providesDirectionalDerivative", "false"))
                .write_empty()?;
            unit_definitions(w)?;
            w.create_element("LogCategories").write_inner_content(|w| {
                for (name, description) in LOG_CATEGORIES {
                    w.create_element("Category")
                        .with_attribute(("name", name))
                        .with_attribute(("description", description))
                        .write_empty()?;
                }
                Ok(())
            })?;
            let (start, stop, step) = (
                format_real(DEFAULT_START_TIME),
                format_real(DEFAULT_STOP_TIME),
                format_real(DEFAULT_STEP_SIZE),
            );
            w.create_element("DefaultExperiment")
                .with_attribute(("startTime", start.as_str()))
                .with_attribute(("stopTime", stop.as_str()))
                .with_attribute(("stepSize", step.as_str()))
                .write_empty()?;
            w.create_element("ModelVariables")
                .write_inner_content(|w| {
                    for v in VARIABLES.iter() {
                        scalar_variable(w, v)?;
                    }
                    Ok(())
                })?;
            model_structure(w)
        })?;
    Ok(())
}

/// The complete modelDescription.xml.
pub fn model_description() -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    write(&mut w).expect("writing to a Vec cannot fail");
    let mut xml = String::from_utf8(w.into_inner()).expect("quick-xml writes UTF-8");
    xml.push('\n');
    xml
}
