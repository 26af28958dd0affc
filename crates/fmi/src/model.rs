//! The one trait a model implements to become an FMU. Everything else of the FMI layer — the
//! state machine, the call-order, NULL and NaN checks, the panic boundary, the logger, the
//! GUID, the serialized state, the modelDescription and the documentation's variable table —
//! is written once against this trait (as the FMI project's Reference-FMUs share all plumbing
//! and give each model a variable table and its equations).
//!
//! A model provides:
//! - its static variable table ([`FmuModel::variables`]): parameters are fields of
//!   [`FmuModel::Params`] read and written through the table's accessors, inputs are dense
//!   indices, outputs and calculated parameters are [`FmuModel::Output`] selectors;
//! - its [`ModelInfo`]: identifier, descriptions, units, default experiment, capabilities,
//!   the limits it warns about and its documentation text;
//! - its equations: [`instantiate`](FmuModel::instantiate) from the parameters,
//!   [`do_step`](FmuModel::do_step), [`output`](FmuModel::output), output derivatives, tunable
//!   parameters and the limit checks;
//! - its run state in a fixed field order for the serialized FMU state.

use super::state::{Reader, StateError, Writer};
use super::variables::{Unit, Value, Variable};
use ballscrew_decl::ParamError;
use ballscrew_solver::SolverError;
use std::fmt;
use thiserror::Error;

/// Why a model refused or failed a step, in the words a host acts on. The model maps its own
/// errors onto these: its integrator's ([`SolverError`]), its work budget per call, and
/// anything else it refuses (an input out of range, an overflowing value, the validity
/// domain) as its own message.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum StepError {
    /// The integration failed.
    #[error(transparent)]
    Solver(SolverError),
    /// The step would need more work than one call may take; nothing was run.
    #[error(
        "this step needs {needed:.3e} {unit}, more than the budget of {budget} per call \
         (about 0.1 s of work); use shorter communication steps"
    )]
    Budget {
        /// What is counted (e.g. "RK4 steps", "controller samples").
        unit: &'static str,
        /// How many the step would need (at least).
        needed: f64,
        /// How many one call may take.
        budget: u64,
    },
    /// The model refused the step for a reason of its own, explained.
    #[error("{0}")]
    Refused(String),
}

impl From<SolverError> for StepError {
    fn from(e: SolverError) -> Self {
        match e {
            SolverError::Budget {
                unit,
                needed,
                budget,
            } => StepError::Budget {
                unit,
                needed,
                budget,
            },
            e => StepError::Solver(e),
        }
    }
}

/// Model-wide facts for the modelDescription, the documentation and the log.
pub struct ModelInfo {
    /// FMI `modelIdentifier` (and `modelName`): names the binary inside the FMU.
    pub identifier: &'static str,
    /// The modelDescription's `description` attribute.
    pub description: &'static str,
    /// One line for the documentation's title paragraph.
    pub summary: &'static str,
    /// Every unit the variables use (the UnitDefinitions, in this order).
    pub units: &'static [Unit],
    /// DefaultExperiment: start time, stop time, step size (s).
    pub default_experiment: [f64; 3],
    /// `maxOutputDerivativeOrder` (0 or 1).
    pub max_output_derivative_order: u32,
    /// Description of the logStatusWarning category: what the model warns about.
    pub warnings: &'static str,
    /// Limits warned about once per run, by index (see [`FmuModel::limit_exceeded`]).
    pub limits: &'static [&'static str],
    /// The documentation's model-specific HTML sections (equations, behaviour, limits),
    /// placed before the generated variable table.
    pub documentation: &'static str,
}

/// A model that the FMI layer can run as a co-simulation FMU. `Self` is the run state: built
/// from the parameters at the end of initialisation (or at the first read in initialization
/// mode), advanced by `do_step`, saved and restored as a whole.
pub trait FmuModel: Sized + Clone + fmt::Debug + 'static {
    /// The parameters, with `Default` = the start values of the modelDescription.
    type Params: Clone + Default + PartialEq + fmt::Debug + 'static;
    /// Selects one output or calculated parameter (the payload of `Access::Output`).
    type Output: Copy + fmt::Debug + 'static;

    /// Model-wide facts.
    const INFO: ModelInfo;
    /// Number of Real inputs (`Access::Input(0 .. N_INPUTS)`).
    const N_INPUTS: usize;

    /// The variable table, in modelDescription order.
    fn variables() -> &'static [Variable<Self::Params, Self::Output>];

    /// Checks a whole parameter set; the first invalid parameter is returned.
    fn validate(params: &Self::Params) -> Result<(), ParamError>;

    /// The run at `t_start` with zero inputs, built from valid parameters.
    fn instantiate(params: &Self::Params, t_start: f64) -> Result<Self, String>;

    /// Current time (s).
    fn time(&self) -> f64;

    /// Sets input `i` at the current time (its derivative back to 0).
    fn set_input(&mut self, i: usize, value: f64);

    /// Checks a value for input `i` before it is taken (fmi2SetReal, and the value an input
    /// derivative extrapolates to): the model's physical range of the input. `Ok` by default.
    /// The instance layer should call it for every input value and refuse the call with
    /// fmi2Error and this message, nothing changed, on `Err`.
    fn check_input(_i: usize, _value: f64) -> Result<(), String> {
        Ok(())
    }

    /// Sets the first derivative of input `i` from the current time on.
    fn set_input_rate(&mut self, i: usize, rate: f64);

    /// Advances to exactly `t_end`; on error the run is unchanged.
    fn do_step(&mut self, t_end: f64) -> Result<(), StepError>;

    /// The value of an output or calculated parameter now.
    fn output(&mut self, o: Self::Output) -> Value;

    /// The first time derivative of a Real output now, `None` if not provided for it.
    fn output_derivative(&mut self, o: Self::Output) -> Option<f64>;

    /// Takes the tunable parameters of `params` (already validated) during the run.
    fn set_tunables(&mut self, params: &Self::Params) -> Result<(), ParamError>;

    /// If limit `k` of [`ModelInfo::limits`] is exceeded now, the warning's text (the layer
    /// adds the time and logs it once per run).
    fn limit_exceeded(&mut self, params: &Self::Params, k: usize) -> Option<String>;

    /// Whether leaving a limit is an error for these parameters (the ball screw's
    /// `on_invalid` = 2) rather than a warning; `false` by default.
    fn limits_are_errors(_params: &Self::Params) -> bool {
        false
    }

    /// The names of the inputs that output `name` depends on directly (direct feedthrough),
    /// for the ModelStructure; empty by default.
    fn output_dependencies(_name: &str) -> &'static [&'static str] {
        &[]
    }

    /// Writes the run state, every field in a fixed order.
    fn write_run(&self, w: &mut Writer);

    /// Reads what [`write_run`](FmuModel::write_run) wrote and rebuilds the run with `params`
    /// (already validated).
    fn read_run(params: &Self::Params, r: &mut Reader) -> Result<Self, StateError>;
    // -----------------------------------------------------------------------------------------
    // Model Exchange and directional derivatives. The defaults mean "co-simulation only, no
    // partial derivatives".

    /// Number of continuous states for Model Exchange.
    const N_STATES: usize = 0;

    /// Whether the model has a Model Exchange interface: by default when it has continuous
    /// states; a model without them has one if it has time events (a sampled controller).
    const MODEL_EXCHANGE: bool = Self::N_STATES > 0;

    /// The value references of the continuous states and of their derivatives, in state
    /// order (`N_STATES` pairs).
    fn state_refs() -> &'static [(u32, u32)] {
        &[]
    }

    /// The structural dependencies of the derivative of state `k`: the indices of the states
    /// and of the inputs it depends on (for the ModelStructure's `Derivatives`).
    fn derivative_dependencies(_k: usize) -> (Vec<usize>, Vec<usize>) {
        (Vec::new(), Vec::new())
    }

    /// The indices of the states output `name` depends on (besides the inputs of
    /// [`output_dependencies`](FmuModel::output_dependencies)).
    fn output_state_dependencies(_name: &str) -> Vec<usize> {
        Vec::new()
    }

    /// Writes the `N_STATES` continuous states.
    fn me_states(&self, _x: &mut [f64]) {}

    /// Writes the nominal values of the states (for the host's error control).
    fn me_nominals(&self, x: &mut [f64]) {
        x.fill(1.0);
    }

    /// Takes states from the host's integrator; refuses states the equations cannot be
    /// evaluated at (the run is then unchanged).
    fn me_set_states(&mut self, _x: &[f64]) -> Result<(), String> {
        Err(format!(
            "{} has no continuous states",
            Self::INFO.identifier
        ))
    }

    /// Takes the time from the host's integrator.
    fn me_set_time(&mut self, _t: f64) {}

    /// Model Exchange event update (fmi2NewDiscreteStates): executes what is due at the
    /// current time (a sampled model's samples); `Ok(true)` if anything ran. The error is the
    /// reason the update was refused (the run is then unchanged).
    fn me_time_event(&mut self) -> Result<bool, String> {
        Ok(false)
    }

    /// The next time event after the current update, if any.
    fn me_next_time_event(&self) -> Option<f64> {
        None
    }

    /// Writes the derivatives of the states at the current time, states and inputs; an error
    /// rather than a non-finite value.
    fn me_derivatives(&mut self, _dx: &mut [f64]) -> Result<(), String> {
        Err(format!(
            "{} has no continuous states",
            Self::INFO.identifier
        ))
    }

    /// The partial derivatives of the state derivatives now: ∂ẋ/∂x (`N_STATES`², row-major)
    /// and ∂ẋ/∂u (`N_STATES` × `N_INPUTS`, row-major); `None` if not provided.
    fn me_jacobian(&mut self) -> Option<(Vec<f64>, Vec<f64>)> {
        None
    }

    /// The partial derivatives of output (or local) `o` now with respect to the states
    /// (`N_STATES` values, empty without states) and the inputs (`N_INPUTS`); `None` if `o`
    /// is not differentiable.
    fn output_partials(&mut self, _o: Self::Output) -> Option<(Vec<f64>, Vec<f64>)> {
        None
    }

    /// The elements of the Real array output `name` now (FMI 3.0 arrays, e.g. the ball
    /// screw's per-ball loads); `None` if the model has no such array.
    fn array_output(&mut self, _name: &str) -> Option<Vec<f64>> {
        None
    }

    /// The name of the Real parameter that fmi2SetupExperiment's tolerance sets, unless the
    /// parameter was set explicitly; `None`: the tolerance is not used.
    fn tolerance_parameter() -> Option<&'static str> {
        None
    }
}
