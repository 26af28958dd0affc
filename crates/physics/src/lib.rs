//! The physics of BallScrew: the ball screw model, its simulation and the companion models
//! that run beside it. Pure: no FMI, no I/O, no `unsafe`. The FMI layer cannot be named from
//! here (this crate does not depend on it); the FMI faces of these models live in
//! `ballscrew-fmus`.
//!
//! - [`model`]: parameters, exact Hertz contact, forces, equations of motion, statics, modes,
//!   and the feed drive `BallScrewDrive` built around the same contact ([`model::drive`]);
//! - [`simulation`]: a running model with inputs and excitation, as the FMU and the tools use it;
//! - [`companions`]: the models that run beside the ball screw or the feed drive: the shaker,
//!   the controller, the servo motor and the feed axis's position control;
//! - [`solver`]: the integrators (the crate `ballscrew-solver`), re-exported.
//!
//! The model, its variables, parameters and equations are described in `docs/model.md` of the
//! repository.
#![deny(missing_docs)]
#![deny(unsafe_code)]

pub mod companions;
pub mod model;
pub mod simulation;

pub use ballscrew_decl::declare_params;
pub use ballscrew_solver as solver;
