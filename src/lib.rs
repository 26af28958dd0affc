//! BallScrew: a nonlinear 5-DOF dynamic model of a preloaded single-nut ball screw
//! (`shared/MODEL.md`), its integrators, an FMI 2.0 co-simulation layer and analysis tools.
#![warn(missing_docs)]

pub mod companions;
pub mod model;
pub mod simulation;
pub mod solver;
