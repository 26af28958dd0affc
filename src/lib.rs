//! BallScrew: a nonlinear 5-DOF dynamic model of a preloaded single-nut ball screw
//! (`docs/model.md`), its integrators, FMI 2.0 / 3.0 FMUs and analysis tools.
//!
//! This package gathers the workspace's crates under one name (see `docs/ARCHITECTURE.md`):
//!
//! - [`model`], [`simulation`], [`companions`] (crate `ballscrew-physics`): parameters, exact
//!   Hertz contact, forces, equations of motion, statics, modes; the feed drive
//!   `BallScrewDrive`; a running model with inputs and excitation; the companion models
//!   (shaker, controller, servo motor, feed-axis position control);
//! - [`solver`] (crate `ballscrew-solver`): RK4 and adaptive Dormand–Prince integrators;
//! - [`fmi`] (crate `ballscrew-fmi`): the FMI 2.0 / 3.0 layer, generic over the model; its C
//!   functions `fmi::export`, `fmi::export_me`, `fmi::export3` are the ones the FMUs' shared
//!   library exports (crate `ballscrew-fmus`);
//! - [`fmus`] (crate `ballscrew-fmus`): the FMI faces of the six models (BallScrew, Shaker,
//!   Controller, ServoMotor, FeedAxisController, BallScrewDrive) and the registry of the shared
//!   library;
//! - [`analysis`], [`identify`] (crate `ballscrew-analysis`, feature `tools`): Poincaré
//!   sections, sweeps, spectra, orbits and continuation; damping identification.
#![deny(missing_docs)]
#![deny(unsafe_code)]

pub use ballscrew_physics::{companions, model, simulation, solver};

/// The FMI layer (crate `ballscrew-fmi`) with the C functions of the FMUs' shared library.
pub mod fmi {
    pub use ballscrew_fmi::*;
    pub use ballscrew_fmus::c_api::{export, export3, export_me};
}

pub use ballscrew_fmus as fmus;

#[cfg(feature = "tools")]
pub use ballscrew_analysis::{analysis, identify};

/// The git commit this library was built from (`unknown` outside a checkout); see build.rs.
pub const GIT_COMMIT: &str = env!("BALLSCREW_GIT_COMMIT");
