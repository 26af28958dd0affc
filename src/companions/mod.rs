//! Companion models for co-simulation next to the ball screw: an electrodynamic [`shaker`] and a
//! discrete [`controller`] (PID, or sine-amplitude control for force-controlled sine tests).
//!
//! Like the ball screw, each model is pure physics (no I/O, no `unsafe`) plus one variable table
//! ([`shaker::VARIABLES`], [`controller::VARIABLES`]) that is the single source of truth for its
//! FMI variables: names, value references, causality, variability, start values (from the
//! parameters' `Default`), units and descriptions, in the FMI layer's own table type
//! [`Variable`]. Each model implements [`crate::fmi::FmuModel`], so it is an FMU with no FMI
//! code of its own; it also reads any variable by value reference (`value(vr)`) and sets
//! parameters and inputs by value reference for use outside an FMU.

pub mod controller;
pub mod shaker;

pub use crate::fmi::variables::{Causality, Initial, Kind, Variability, Variable};

/// Why a variable could not be read or written by value reference.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum VarAccessError {
    /// No variable of this model has that value reference.
    #[error("no variable with value reference {0}")]
    Unknown(u32),
    /// The variable exists but may not be set now (an output, a calculated parameter, or a
    /// fixed parameter after initialisation).
    #[error("variable `{0}` cannot be set here")]
    NotSettable(&'static str),
    /// The value is out of the variable's allowed range.
    #[error(transparent)]
    Invalid(#[from] crate::model::ParamError),
}

/// The row of `table` with value reference `vr`.
pub fn find_var<P, O>(
    table: &'static [Variable<P, O>],
    vr: u32,
) -> Option<&'static Variable<P, O>> {
    crate::fmi::variables::find(table, vr)
}

/// The row of `table` named `name`.
pub fn find_var_by_name<P, O>(
    table: &'static [Variable<P, O>],
    name: &str,
) -> Option<&'static Variable<P, O>> {
    crate::fmi::variables::find_by_name(table, name)
}

/// A parameter's value as f64 (Integer and Boolean as whole numbers), if `var` is one.
pub(crate) fn param_get<P, O>(var: &Variable<P, O>, p: &P) -> Option<f64> {
    use crate::fmi::variables::Access;
    match var.access {
        Access::Real(get, _) => Some(get(p)),
        Access::Integer(get, _) => Some(get(p) as f64),
        Access::Boolean(get, _) => Some(get(p) as i32 as f64),
        _ => None,
    }
}

/// Sets a parameter from an f64 (Integer ones must be whole numbers); only finiteness and
/// codes are checked here, ranges by the model's `validate`.
pub(crate) fn param_set<P, O>(
    var: &'static Variable<P, O>,
    p: &mut P,
    value: f64,
) -> Result<(), VarAccessError> {
    use crate::fmi::variables::Access;
    check(var.name, value, true, "finite")?;
    match var.access {
        Access::Real(_, set) => set(p, value),
        Access::Integer(_, set) => {
            check(var.name, value, value.fract() == 0.0, "a whole number")?;
            set(p, value as i32)?
        }
        Access::Boolean(_, set) => set(p, value != 0.0),
        _ => return Err(VarAccessError::NotSettable(var.name)),
    }
    Ok(())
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

pub(crate) fn check(
    name: &'static str,
    value: f64,
    ok: bool,
    allowed: &'static str,
) -> Result<(), crate::model::ParamError> {
    if value.is_finite() && ok {
        Ok(())
    } else {
        Err(crate::model::ParamError {
            name,
            value,
            allowed,
        })
    }
}
