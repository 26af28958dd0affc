//! Companion models for co-simulation next to the ball screw: an electrodynamic [`shaker`] and a
//! discrete [`controller`] (PID, or sine-amplitude control for force-controlled sine tests).
//!
//! Like the ball screw, each model is pure physics (no I/O, no `unsafe`) plus one variable table
//! ([`shaker::VARIABLES`], [`controller::VARIABLES`]) that is the single source of truth for its
//! FMI variables: names, value references, causality, variability, start values, units and
//! descriptions. [`CompanionVar`] is plain data so that the FMI layer can map it to its own
//! table type; every model also reads any variable by value reference (`value(vr)`) and sets
//! parameters and inputs by value reference, so the dispatch needs no per-model code.

pub mod controller;
pub mod shaker;

/// The FMI 2.0 base type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VarType {
    /// `fmi2Real`.
    Real,
    /// `fmi2Integer` (the value is carried as an `f64` holding an integer).
    Integer,
    /// `fmi2Boolean` (carried as 0.0 / 1.0).
    Boolean,
}

/// FMI 2.0 causality.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    /// Set by the user before (fixed) or between (tunable) steps.
    Parameter,
    /// Computed from parameters during initialisation.
    CalculatedParameter,
    /// Set by the master at communication points.
    Input,
    /// Read by the master at communication points.
    Output,
}

/// FMI 2.0 variability.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    /// Set only before initialisation ends.
    Fixed,
    /// May change at communication points; the model takes the new value from then on.
    Tunable,
    /// Changes only at discrete instants (the controller's sample times).
    Discrete,
    /// Changes continuously in time.
    Continuous,
}

/// FMI 2.0 `initial` attribute.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    /// The start value is the value.
    Exact,
    /// Computed by the model; no start value in the modelDescription.
    Calculated,
}

/// One row of a companion model's variable table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CompanionVar {
    /// FMI variable name (part of the external interface: never rename).
    pub name: &'static str,
    /// Value reference, unique per model and per type.
    pub vr: u32,
    /// Base type.
    pub ty: VarType,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// `initial`; `None` where FMI forbids the attribute (inputs).
    pub initial: Option<Initial>,
    /// Start value (SI; Integer and Boolean as f64); `None` for calculated variables.
    pub start: Option<f64>,
    /// SI unit as written in the modelDescription ("1" for dimensionless, "" for none).
    pub unit: &'static str,
    /// One-line description.
    pub description: &'static str,
}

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
pub fn find_var(table: &'static [CompanionVar], vr: u32) -> Option<&'static CompanionVar> {
    table.iter().find(|v| v.vr == vr)
}

/// The row of `table` named `name`.
pub fn find_var_by_name(
    table: &'static [CompanionVar],
    name: &str,
) -> Option<&'static CompanionVar> {
    table.iter().find(|v| v.name == name)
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
