//! BallScrew: a nonlinear 5-DOF dynamic model of a preloaded single-nut ball screw
//! (`shared/MODEL.md`), its integrators, an FMI 2.0 co-simulation layer and analysis tools.
//!
//! - [`model`]: parameters, exact Hertz contact, forces, equations of motion, statics, modes;
//! - [`solver`]: RK4 and adaptive Dormand–Prince integrators over `[f64; N]`;
//! - [`simulation`]: a running model with inputs and excitation, as the FMU and the tools use it;
//! - [`fmi`]: the FMI 2.0 co-simulation layer, generic over the model (the only `unsafe` code,
//!   in `fmi::export`);
//! - [`fmus`]: the FMI faces of the three models and the registry of the shared library;
//! - [`analysis`]: Poincaré sections, sweeps, spectra, RMS curves, motion classification;
//! - [`companions`]: the Shaker and Controller models that run beside the ball screw;
//! - [`identify`]: damping identification from FRFs, simulated impact tests, calibration.
//!
//! The README explains the model, its units and where it deliberately differs from the paper.
#![warn(missing_docs)]
#![deny(unsafe_code)]

#[cfg(feature = "tools")]
pub mod analysis;
pub mod companions;
pub mod fmi;
pub mod fmus;
#[cfg(feature = "tools")]
pub mod identify;
pub mod model;
pub mod simulation;
pub mod solver;

/// The git commit this library was built from (`unknown` outside a checkout); see build.rs.
pub const GIT_COMMIT: &str = env!("BALLSCREW_GIT_COMMIT");
