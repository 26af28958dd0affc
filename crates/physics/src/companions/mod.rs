//! Companion models for co-simulation next to the ball screw: an electrodynamic [`shaker`], a
//! discrete [`controller`] (PID, or sine-amplitude control for force-controlled sine tests), and
//! for the feed drive a [`servo_motor`] with its current loop and an [`axis`] controller
//! (move profile, position and velocity loop), and the whole [`feed_axis`] in one loop with
//! the feed drive's physics.
//!
//! Like the ball screw, each model is pure physics (no I/O, no `unsafe`, no FMI): its
//! parameters are declared once with [`crate::declare_params!`] (name, unit, default, range,
//! description, value reference), and are read and set by name. Their FMI faces are in
//! the crate `ballscrew-fmus`.

use crate::error::RunError;
use crate::solver::SolverError;

pub mod axis;
pub mod controller;
pub mod feed_axis;
pub mod servo_motor;
pub mod shaker;

/// Why a variable could not be read or written (by name or by value reference).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum VarAccessError {
    /// No variable of this model has that name or value reference.
    #[error("no variable `{0}`")]
    Unknown(String),
    /// The variable exists but may not be set now (an output, a calculated parameter, or a
    /// fixed parameter after initialisation).
    #[error("variable `{0}` cannot be set here")]
    NotSettable(&'static str),
    /// The value is out of the variable's allowed range.
    #[error(transparent)]
    Invalid(#[from] crate::model::ParamError),
}

impl From<crate::model::decl::SetError> for VarAccessError {
    fn from(e: crate::model::decl::SetError) -> Self {
        use crate::model::decl::SetError;
        match e {
            SetError::Unknown(n) => VarAccessError::Unknown(n),
            SetError::NotTunable(n) => VarAccessError::NotSettable(n),
            SetError::Invalid(p) => VarAccessError::Invalid(p),
        }
    }
}

/// Number of sample instants t0 + k·ts (k = 0, 1, …) strictly before `t`, treating instants
/// within a relative 1e-9 of `t` as equal to it, so that a sum of communication steps that
/// should land on a sample instant (0.1 + 0.2) does not run that sample one step early.
pub(crate) fn samples_before(t0: f64, ts: f64, t: f64) -> u64 {
    let r = (t - t0) / ts;
    if r <= 0.0 {
        return 0;
    }
    let n = r.round();
    if (r - n).abs() <= 1e-9 * n.max(1.0) {
        n as u64
    } else {
        r.ceil() as u64
    }
}

/// The number of sample instants t0 + k·ts at or before t (k = 0, 1, …), with the same
/// tolerance as [`samples_before`]: the instants a time event at t has executed.
pub(crate) fn samples_through(t0: f64, ts: f64, t: f64) -> u64 {
    let n = samples_before(t0, ts, t);
    let r = (t - t0) / ts;
    if r >= 0.0 && (r - n as f64).abs() <= 1e-9 * (n as f64).max(1.0) {
        n.saturating_add(1)
    } else {
        n
    }
}

/// What a sampled companion checks before any work of a step from `t0` to `t_end`: a finite,
/// forward span.
pub(crate) fn check_span(t0: f64, t_end: f64) -> Result<(), RunError> {
    if t0.is_finite() && t_end.is_finite() && t_end >= t0 {
        Ok(())
    } else {
        Err(RunError::Solver(SolverError::InvalidSpan { t0, t1: t_end }))
    }
}

/// A step that would run `n` samples (`unit`) is refused when `n` exceeds `max_samples`;
/// `needed` (at least `n`) is what the error reports.
pub(crate) fn check_samples(
    n: u64,
    max_samples: u64,
    needed: f64,
    unit: &'static str,
) -> Result<(), RunError> {
    if n > max_samples {
        Err(RunError::Solver(SolverError::Budget {
            unit,
            needed: (n as f64).max(needed),
            budget: max_samples,
        }))
    } else {
        Ok(())
    }
}

/// `Ok` if `value` is finite and `ok`, else the error naming `name` and what is `allowed`.
pub fn check(
    name: &'static str,
    value: f64,
    ok: bool,
    allowed: &'static str,
) -> Result<(), crate::model::ParamError> {
    if value.is_finite() && ok {
        Ok(())
    } else {
        Err(crate::model::ParamError::new(name, value, allowed))
    }
}
