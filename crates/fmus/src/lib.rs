//! The FMI faces of the models, one file each, and the registry of the shared library.
//!
//! - [`ballscrew`]: the ball screw (`BallScrew.fmu`), around [`crate::simulation::Simulation`];
//! - [`shaker`]: the electrodynamic exciter (`Shaker.fmu`), around [`crate::companions::shaker`];
//! - [`controller`]: the discrete controller (`Controller.fmu`), around
//!   [`crate::companions::controller`];
//! - [`servo_motor`]: the servo motor with its current loop (`ServoMotor.fmu`), around
//!   [`crate::companions::servo_motor`];
//! - [`axis_controller`]: the feed axis's profile, position and velocity loop
//!   (`FeedAxisController.fmu`), around [`crate::companions::axis`].
//! - [`drive`]: the feed drive (`BallScrewDrive.fmu`), around
//!   [`crate::simulation::DriveSimulation`].
//!
//! Each face holds its variable table (parameter rows generated from the model's parameter
//! declarations; inputs, outputs and calculated parameters declared here), its units, its
//! documentation page (`doc/*.html`, pulled in with `include_str!`) and its
//! [`FmuModel`](crate::fmi::FmuModel) implementation. What the companions' faces share (the
//! wrapper around the physics' model, reading and setting by value reference, the input range
//! check, a sampled controller's time events) is written once in `face.rs`.
//!
//! The generic FMI layer ([`crate::fmi`]) names no model; it finds them in [`MODELS`] and [`fmi3::MODELS3`], which this crate hands
//! to [`export_fmu!`](ballscrew_fmi::export_fmu) in [`c_api`]: the only place the `fmi2*` /
//! `fmi3*` C symbols of the FMUs' shared library are defined.
#![deny(missing_docs)]
#![deny(unsafe_code)]

pub mod axis_controller;
pub mod ballscrew;
pub mod controller;
pub mod drive;
pub(crate) mod face;
pub mod fmi3;
pub mod servo_motor;
pub mod shaker;

use crate::fmi::{Entry, Tool};
use ballscrew::BallScrewFmu;

// The layers this crate joins, under the paths its modules use (`crate::model`, ...).
pub(crate) use ballscrew_fmi as fmi;
pub(crate) use ballscrew_physics::{companions, model, simulation, solver};

/// A model's or companion's refusal in the FMI layer's terms: the integrator's errors and the
/// work budget as the layer words them, anything else with the model's own message.
pub(crate) fn step_error(e: ballscrew_physics::error::RunError) -> fmi::StepError {
    match e {
        ballscrew_physics::error::RunError::Solver(s) => s.into(),
        e => fmi::StepError::Refused(e.to_string()),
    }
}

/// The git commit this library was built from (`unknown` outside a checkout); see build.rs.
pub const GIT_COMMIT: &str = env!("BALLSCREW_GIT_COMMIT");

/// The tool the FMUs name as their `generationTool` and on their documentation pages.
pub const TOOL: Tool = Tool {
    name: "ballscrew",
    version: env!("CARGO_PKG_VERSION"),
    commit: GIT_COMMIT,
};

/// The C symbols of the FMUs' shared library: every `fmi2*` and `fmi3*` function, serving
/// [`MODELS`] and [`fmi3::MODELS3`].
pub mod c_api {
    ballscrew_fmi::export_fmu!(crate::MODELS, crate::fmi3::MODELS3);
}

/// Every model of the shared library; `cargo xtask fmu --all` packages one FMU for each, and
/// fmi2Instantiate picks one by its GUID.
pub const MODELS: &[Entry] = &[
    Entry::of::<BallScrewFmu>(),
    Entry::of::<shaker::ShakerFmu>(),
    Entry::of::<controller::ControllerFmu>(),
    Entry::of::<servo_motor::ServoMotorFmu>(),
    Entry::of::<axis_controller::FeedAxisControllerFmu>(),
    Entry::of::<drive::DriveFmu>(),
];

/// The model with this modelIdentifier.
pub fn model(identifier: &str) -> Option<&'static Entry> {
    MODELS.iter().find(|e| e.identifier == identifier)
}

/// The model with this GUID.
pub fn model_by_guid(guid: &str) -> Option<&'static Entry> {
    MODELS.iter().find(|e| (e.guid)() == guid)
}

/// The modelDescription.xml of the model with this identifier.
pub fn model_description_xml_for(identifier: &str) -> Option<String> {
    model(identifier).map(|e| (e.model_description)(&TOOL))
}

/// documentation/index.html of the model with this identifier.
pub fn documentation_html_for(identifier: &str) -> Option<String> {
    model(identifier).map(|e| (e.documentation)(&TOOL))
}

/// The ball screw's GUID (the crate's primary FMU, `BallScrew`).
pub fn guid() -> &'static str {
    fmi::guid_of::<BallScrewFmu>()
}

/// The text the ball screw's GUID is computed from.
pub fn canonical_table() -> String {
    fmi::canonical_table_of::<BallScrewFmu>()
}

/// The ball screw's modelDescription.xml.
pub fn model_description_xml() -> String {
    fmi::xml::model_description::<BallScrewFmu>(&TOOL)
}

/// The ball screw's documentation/index.html.
pub fn documentation_html() -> String {
    fmi::documentation_html_of::<BallScrewFmu>(&TOOL)
}

#[cfg(test)]
mod step_error_tests {
    use super::step_error;
    use crate::fmi::StepError;
    use crate::solver::SolverError;
    use ballscrew_physics::error::RunError;

    #[test]
    fn a_budget_reads_as_advice_to_the_host_and_other_reasons_keep_their_message() {
        let budget = SolverError::Budget {
            unit: "RK4 steps",
            needed: 2.5e6,
            budget: 1_000_000,
        };
        // The integrator speaks of its span only; the host is told what to do.
        assert!(!budget.to_string().contains("communication"));
        let host = step_error(RunError::Solver(budget)).to_string();
        assert_eq!(
            host,
            "this step needs 2.500e6 RK4 steps, more than the budget of 1000000 per call \
             (about 0.1 s of work); use shorter communication steps"
        );
        let input = RunError::InputRange {
            name: "u",
            value: 1e9,
            allowed: "|u| <= 1e5 V",
        };
        assert_eq!(step_error(input), StepError::Refused(input.to_string()));
        let underflow = SolverError::StepUnderflow { t: 1.0, h: 1e-20 };
        assert_eq!(
            step_error(RunError::Solver(underflow)),
            StepError::Solver(underflow)
        );
    }
}
