//! Why an FMI call was refused: one typed error per cause, each with its message.

use super::{Api, Phase, Status};
use crate::model::StepError;
use crate::variables::{Causality, Kind};
use ballscrew_decl::ParamError;
use thiserror::Error;

/// Why an FMI call was refused.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum FmiError {
    /// The call is not allowed in the current phase.
    #[error("Illegal call sequence: {} called in state {phase}", api.name())]
    IllegalCall {
        /// The function called.
        api: Api,
        /// The phase it was called in.
        phase: Phase,
    },
    /// A function of the other interface (co-simulation or Model Exchange).
    #[error("{} is a {} function, but this instance was instantiated for {}", api.name(), if *model_exchange { "co-simulation" } else { "Model Exchange" }, if *model_exchange { "Model Exchange" } else { "co-simulation" })]
    WrongInterface {
        /// The function called.
        api: Api,
        /// The instance's interface is Model Exchange.
        model_exchange: bool,
    },
    /// No variable has this value reference.
    #[error("unknown value reference {0}")]
    BadValueReference(u32),
    /// The variable exists but has another type.
    #[error("variable `{name}` (value reference {vr}) is of type {actual:?}, not {expected:?}")]
    WrongType {
        /// Variable name.
        name: &'static str,
        /// Its value reference.
        vr: u32,
        /// Its type.
        actual: Kind,
        /// The type of the function called.
        expected: Kind,
    },
    /// Outputs and calculated parameters cannot be set.
    #[error("variable `{name}` is {causality:?} and cannot be set")]
    NotSettable {
        /// Variable name.
        name: &'static str,
        /// Its causality.
        causality: Causality,
    },
    /// A fixed parameter set after initialisation.
    #[error("parameter `{0}` is fixed and cannot be changed after initialization")]
    Fixed(&'static str),
    /// A NaN or infinite value.
    #[error("`{name}` = {value} is not finite; nothing was changed")]
    NonFinite {
        /// Variable name.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// A parameter value out of range.
    #[error("{0}; nothing was changed")]
    Param(#[from] ParamError),
    /// The model could not be built from the parameters.
    #[error("cannot build the model: {0}")]
    Model(String),
    /// The integration failed; the instance stays at `t_last` (s).
    #[error("integration failed: {error}; the FMU stays at its last successful time {t_last} s")]
    Solver {
        /// The model's reason.
        error: StepError,
        /// Last successful time (s).
        t_last: f64,
    },
    /// The run left the model's validity domain and the parameters make that an error.
    #[error("{0}")]
    OutsideDomain(String),
    /// A NULL pointer where a value is needed.

    #[error("argument `{0}` must not be NULL")]
    Null(&'static str),
    /// Any other refused argument, explained.
    #[error("{0}")]
    Invalid(String),
}

impl FmiError {
    /// The status this error is reported with.
    pub fn status(&self) -> Status {
        match self {
            FmiError::Solver { .. } | FmiError::OutsideDomain(_) => Status::Discard,
            _ => Status::Error,
        }
    }
}

pub(crate) fn invalid<T>(message: String) -> Result<T, FmiError> {
    Err(FmiError::Invalid(message))
}
