//! A safe FMU instance: the FMI 2.0 co-simulation state machine around any [`FmuModel`].
//!
//! Every API method first checks that it may be called in the current [`Phase`] (as the
//! Reference-FMUs do) and returns `Result<Status, FmiError>`; the C shims in `export.rs` turn an
//! error into a status and one logger message through [`Instance::report`].
//!
//! Calculated parameters and outputs are available from initialization mode on: the first read
//! builds a provisional model from the parameters set so far (any later set discards it), and
//! `fmi2ExitInitializationMode` keeps that model for the run.
//!
//! Recoverable errors (bad value reference, NaN, fixed parameter, wrong communication point, …)
//! leave the instance unchanged and in its phase, so a master can correct the call and go on.
//! Only a failed integration changes the phase (to `StepFailed`), and a panic (to `Fatal`).

use super::model::FmuModel;
use super::state;
use super::variables::{find, Access, Causality, Kind, Value, Variability, Variable};
use crate::model::ParamError;
use crate::solver::SolverError;
use std::any::Any;
use std::fmt;
use thiserror::Error;

/// Outcome of an FMI call (the safe counterpart of `fmi2Status`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    /// All well.
    Ok,
    /// Done, but something deserves attention (logged).
    Warning,
    /// The step could not be completed; the instance keeps its last good state.
    Discard,
    /// The call was refused.
    Error,
    /// The instance is unusable.
    Fatal,
}

/// States of the FMI 2.0 co-simulation state machine.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    /// After fmi2Instantiate or fmi2Reset.
    Instantiated,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    InitializationMode,
    /// Ready for fmi2DoStep.
    StepComplete,
    /// The last fmi2DoStep returned fmi2Discard.
    StepFailed,
    /// After fmi2Terminate.
    Terminated,
    /// After a panic: only fmi2FreeInstance is useful.
    Fatal,
}

impl fmt::Display for Phase {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(self, f)
    }
}

impl Phase {
    /// Code in the serialized FMU state.
    pub(crate) fn code(self) -> u8 {
        self as u8
    }

    /// Inverse of [`Phase::code`]; `Fatal` is never saved.
    pub(crate) fn from_code(code: u8) -> Option<Phase> {
        use Phase::*;
        [
            Instantiated,
            InitializationMode,
            StepComplete,
            StepFailed,
            Terminated,
        ]
        .get(code as usize)
        .copied()
    }
}

/// Log categories (the modelDescription's LogCategories), with descriptions; the warning
/// category's description is the model's ([`log_categories`]).
pub const LOG_CATEGORIES: [(&str, &str); 6] = [
    (
        "logEvents",
        "lifecycle events: instantiation, initialization, termination, reset, state restore",
    ),
    ("logStatusWarning", "warnings"),
    ("logStatusDiscard", "failed integration steps (fmi2Discard)"),
    ("logStatusError", "refused calls (fmi2Error); always logged"),
    (
        "logStatusFatal",
        "internal failures (fmi2Fatal); always logged",
    ),
    ("logAll", "all of the above"),
];

/// The log categories of model `M`: [`LOG_CATEGORIES`] with the model's warnings described.
pub fn log_categories<M: FmuModel>() -> [(&'static str, &'static str); 6] {
    let mut c = LOG_CATEGORIES;
    c[1].1 = M::INFO.warnings;
    c
}

/// A message category; the index into [`LOG_CATEGORIES`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    /// logEvents.
    Events = 0,
    /// logStatusWarning.
    Warning = 1,
    /// logStatusDiscard.
    Discard = 2,
    /// logStatusError.
    Error = 3,
    /// logStatusFatal.
    Fatal = 4,
}

impl Category {
    /// The category name.
    pub fn name(self) -> &'static str {
        LOG_CATEGORIES[self as usize].0
    }
}

/// Where an instance's messages go: the importer's logger callback.
pub trait Logger {
    /// Delivers one message.
    fn log(&self, status: Status, category: &'static str, message: &str);
}

/// The FMI functions with their allowed phases.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[allow(missing_docs)]
pub enum Api {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

use Phase::{InitializationMode, Instantiated, StepComplete, StepFailed, Terminated};
const ALIVE: &[Phase] = &[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
];
const READABLE: &[Phase] = &[InitializationMode, StepComplete, StepFailed, Terminated];
const SETTABLE: &[Phase] = &[Instantiated, InitializationMode, StepComplete];
const AFTER_STEP: &[Phase] = &[StepComplete, StepFailed, Terminated];

impl Api {
    /// The C function name.
    pub fn name(self) -> &'static str {
        use Api::*;
        match self {
            SetDebugLogging => "fmi2SetDebugLogging",
            SetupExperiment => "fmi2SetupExperiment",
            EnterInitializationMode => "fmi2EnterInitializationMode",
            ExitInitializationMode => "fmi2ExitInitializationMode",
            Terminate => "fmi2Terminate",
            Reset => "fmi2Reset",
            GetReal => "fmi2GetReal",
            GetInteger => "fmi2GetInteger",
            GetBoolean => "fmi2GetBoolean",
            GetString => "fmi2GetString",
            SetReal => "fmi2SetReal",
            SetInteger => "fmi2SetInteger",
            SetBoolean => "fmi2SetBoolean",
            SetString => "fmi2SetString",
            GetFMUstate => "fmi2GetFMUstate",
            SetFMUstate => "fmi2SetFMUstate",
            FreeFMUstate => "fmi2FreeFMUstate",
            SerializedFMUstateSize => "fmi2SerializedFMUstateSize",
            SerializeFMUstate => "fmi2SerializeFMUstate",
            DeSerializeFMUstate => "fmi2DeSerializeFMUstate",
            GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            DoStep => "fmi2DoStep",
            CancelStep => "fmi2CancelStep",
            GetStatus => "fmi2GetStatus",
            GetRealStatus => "fmi2GetRealStatus",
            GetIntegerStatus => "fmi2GetIntegerStatus",
            GetBooleanStatus => "fmi2GetBooleanStatus",
            GetStringStatus => "fmi2GetStringStatus",
        }
    }

    /// The phases in which the function may be called (Reference-FMUs' masks, without the
    /// model-exchange and asynchronous states this FMU does not have).
    pub fn allowed(self) -> &'static [Phase] {
        use Api::*;
        match self {
            SetDebugLogging
            | Reset
            | GetFMUstate
            | SetFMUstate
            | FreeFMUstate
            | SerializedFMUstateSize
            | SerializeFMUstate
            | DeSerializeFMUstate => ALIVE,
            SetupExperiment | EnterInitializationMode => &[Instantiated],
            ExitInitializationMode => &[InitializationMode],
            Terminate => &[StepComplete, StepFailed],
            GetReal | GetInteger | GetBoolean | GetString | GetDirectionalDerivative => READABLE,
            SetReal | SetInteger | SetBoolean | SetString | SetRealInputDerivatives => SETTABLE,
            GetRealOutputDerivatives
            | GetStatus
            | GetRealStatus
            | GetIntegerStatus
            | GetBooleanStatus
            | GetStringStatus => AFTER_STEP,
            DoStep => &[StepComplete],
            // Steps are never asynchronous, so there is never a step to cancel.
            CancelStep => &[],
        }
    }
}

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
        /// The solver's error.
        error: SolverError,
        /// Last successful time (s).
        t_last: f64,
    },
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
            FmiError::Solver { .. } => Status::Discard,
            _ => Status::Error,
        }
    }
}

fn invalid<T>(message: String) -> Result<T, FmiError> {
    Err(FmiError::Invalid(message))
}

/// Relative time tolerance for communication points and the stop time: time values come from
/// the master's own arithmetic, equal only to rounding.
fn time_tolerance(t: f64) -> f64 {
    1e-9 * t.abs().max(1.0)
}

/// Everything an FMU state saves: the whole evolving part of an instance (not its name, logger
/// or logging settings).
#[derive(Clone, Debug)]
pub struct Core<M: FmuModel> {
    pub(crate) phase: Phase,
    /// Parameters as set (tunable changes included).
    pub(crate) params: M::Params,
    /// Inputs as last set.
    pub(crate) inputs: Vec<f64>,
    /// Input derivatives as last set.
    pub(crate) input_rates: Vec<f64>,
    pub(crate) start_time: f64,
    pub(crate) stop_time: Option<f64>,
    /// DoSteps since initialisation.
    pub(crate) steps: u64,
    /// The communication step of all steps so far, while they are all equal.
    pub(crate) uniform_step: Option<f64>,
    /// Present from the first read in initialization mode on.
    pub(crate) sim: Option<M>,
    /// Bit k: limit k of the model has been exceeded (warned once).
    pub(crate) warned: u8,
}

impl<M: FmuModel> Core<M> {
    fn new() -> Self {
        Core {
            phase: Phase::Instantiated,
            params: M::Params::default(),
            inputs: vec![0.0; M::N_INPUTS],
            input_rates: vec![0.0; M::N_INPUTS],
            start_time: 0.0,
            stop_time: None,
            steps: 0,
            uniform_step: None,
            sim: None,
            warned: 0,
        }
    }
}

/// A saved FMU state (fmi2GetFMUstate / fmi2DeSerializeFMUstate) of any model.
pub struct FmuState(Box<dyn Any>);

impl FmuState {
    /// The saved core, if it belongs to model `M`.
    fn core<M: FmuModel>(&self) -> Result<&Core<M>, FmiError> {
        self.0.downcast_ref::<Core<M>>().ok_or_else(|| {
            FmiError::Invalid(format!(
                "FMUstate was saved by another model, not by {}",
                M::INFO.identifier
            ))
        })
    }
}

/// One FMU instance of model `M`.
pub struct Instance<M: FmuModel> {
    name: String,
    logger: Box<dyn Logger>,
    /// Per [`Category`]: forward messages of this category. Errors and fatal ones always are.
    log_on: [bool; 5],
    core: Core<M>,
}

impl<M: FmuModel> Instance<M> {
    /// A new instance in phase `Instantiated` with the start values.
    pub fn new(name: &str, logger: Box<dyn Logger>, logging_on: bool) -> Self {
        let instance = Instance {
            name: name.to_string(),
            logger,
            log_on: [logging_on, true, true, true, true],
            core: Core::new(),
        };
        instance.log_event(&format!(
            "instantiated `{}` of {}, GUID {}",
            instance.name,
            M::INFO.identifier,
            super::guid_of::<M>()
        ));
        instance
    }

    /// The running model, once built.
    pub fn run(&self) -> Option<&M> {
        self.core.sim.as_ref()
    }

    fn log(&self, status: Status, category: Category, message: &str) {
        let forced = matches!(category, Category::Error | Category::Fatal);
        if forced || self.log_on[category as usize] {
            self.logger.log(status, category.name(), message);
        }
    }

    fn log_event(&self, message: &str) {
        self.log(Status::Ok, Category::Events, message);
    }

    fn require(&self, api: Api) -> Result<(), FmiError> {
        if api.allowed().contains(&self.core.phase) {
            Ok(())
        } else {
            Err(FmiError::IllegalCall {
                api,
                phase: self.core.phase,
            })
        }
    }

    /// The run, building the provisional one in initialization mode if needed.
    fn simulation_mut(&mut self) -> Result<&mut M, FmiError> {
        let core = &mut self.core;
        if core.sim.is_none() {
            let mut sim = M::instantiate(&core.params, core.start_time).map_err(FmiError::Model)?;
            for i in 0..M::N_INPUTS {
                sim.set_input(i, core.inputs[i]);
                if core.input_rates[i] != 0.0 {
                    sim.set_input_rate(i, core.input_rates[i]);
                }
            }
            core.sim = Some(sim);
        }
        Ok(core.sim.as_mut().expect("just built"))
    }

    /// Logs a warning the first time each of the model's limits is exceeded in a run.
    fn check_limits(&mut self) -> Result<Status, FmiError> {
        let mut status = Status::Ok;
        for k in 0..M::INFO.limits.len() {
            if self.core.warned & (1 << k) != 0 {
                continue;
            }
            let params = self.core.params.clone();
            if let Some(message) = self.simulation_mut()?.limit_exceeded(&params, k) {
                self.core.warned |= 1 << k;
                let t = self.time();
                self.log(
                    Status::Warning,
                    Category::Warning,
                    &format!("{message} at t = {t} s (warned once per run)"),
                );
                status = Status::Warning;
            }
        }
        Ok(status)
    }

    /// Current time (s): the run's, or the start time before there is one.
    pub fn time(&self) -> f64 {
        self.core.sim.as_ref().map_or(self.core.start_time, M::time)
    }

    fn variable(vr: u32, kind: Kind) -> Result<&'static Variable<M::Params, M::Output>, FmiError> {
        let var = find(M::variables(), vr).ok_or(FmiError::BadValueReference(vr))?;
        if var.kind() != kind {
            return Err(FmiError::WrongType {
                name: var.name,
                vr,
                actual: var.kind(),
                expected: kind,
            });
        }
        Ok(var)
    }

    fn value(&mut self, var: &Variable<M::Params, M::Output>) -> Result<Value, FmiError> {
        if let Some(v) = var.param_value(&self.core.params) {
            return Ok(v);
        }
        Ok(match var.access {
            Access::Input(i) => Value::Real(self.core.inputs[i]),
            Access::Output(_, o) => self.simulation_mut()?.output(o),
            _ => unreachable!("parameters are handled above"),
        })
    }

    fn get_values(
        &mut self,
        api: Api,
        kind: Kind,
        vrs: &[u32],
        mut put: impl FnMut(usize, Value),
    ) -> Result<Status, FmiError> {
        self.require(api)?;
        for (i, &vr) in vrs.iter().enumerate() {
            let var = Self::variable(vr, kind)?;
            put(i, self.value(var)?);
        }
        Ok(Status::Ok)
    }

    /// Checks every value first, then applies them all, so a refused element changes nothing.
    fn set_values(
        &mut self,
        api: Api,
        kind: Kind,
        vrs: &[u32],
        value_at: impl Fn(usize) -> Value,
    ) -> Result<Status, FmiError> {
        self.require(api)?;
        let running = self.core.phase == Phase::StepComplete;
        let mut params = None::<M::Params>;
        let mut inputs = self.core.inputs.clone();
        let mut inputs_set = vec![false; M::N_INPUTS];
        for (k, &vr) in vrs.iter().enumerate() {
            let var = Self::variable(vr, kind)?;
            match var.causality {
                Causality::Parameter | Causality::Input => {}
                causality => {
                    return Err(FmiError::NotSettable {
                        name: var.name,
                        causality,
                    })
                }
            }
            if running
                && var.causality == Causality::Parameter
                && var.variability == Variability::Fixed
            {
                return Err(FmiError::Fixed(var.name));
            }
            let value = value_at(k);
            if let Value::Real(x) = value {
                if !x.is_finite() {
                    return Err(FmiError::NonFinite {
                        name: var.name,
                        value: x,
                    });
                }
            }
            if let (Access::Input(i), Value::Real(x)) = (var.access, value) {
                inputs[i] = x;
                inputs_set[i] = true;
                continue;
            }
            let p = params.get_or_insert_with(|| self.core.params.clone());
            match (var.access, value) {
                (Access::Real(_, set), Value::Real(x)) => set(p, x),
                (Access::Integer(_, set), Value::Integer(n)) => set(p, n)?,
                (Access::Boolean(_, set), Value::Boolean(b)) => set(p, b),
                _ => return invalid(format!("variable `{}` cannot be set", var.name)),
            }
        }
        if let Some(p) = &params {
            // The current parameters are valid, so any range error is in the new values.
            M::validate(p)?;
        }
        // Apply.
        if let Some(p) = params {
            if running {
                self.simulation_mut()?.set_tunables(&p)?;
            } else {
                self.core.sim = None;
            }
            self.core.params = p;
        }
        for i in (0..M::N_INPUTS).filter(|&i| inputs_set[i]) {
            self.core.inputs[i] = inputs[i];
            self.core.input_rates[i] = 0.0;
            if running {
                self.simulation_mut()?.set_input(i, inputs[i]);
            } else {
                self.core.sim = None;
            }
        }
        Ok(Status::Ok)
    }

    fn input_index(vr: u32) -> Result<(usize, &'static str), FmiError> {
        let var = Self::variable(vr, Kind::Real)?;
        match var.access {
            Access::Input(i) => Ok((i, var.name)),
            _ => invalid(format!("variable `{}` is not an input", var.name)),
        }
    }
}

fn check_order(order: i32, name: &str) -> Result<(), FmiError> {
    if order == 1 {
        Ok(())
    } else {
        invalid(format!(
            "derivative order {order} of `{name}` is not supported (only order 1)"
        ))
    }
}

/// The FMI API of one instance, whatever its model: what the C shims in `export.rs` call.
/// Every method first checks that it may be called in the current [`Phase`].
pub trait Component {
    /// The instance name given to fmi2Instantiate.
    fn name(&self) -> &str;
    /// The current phase.
    fn phase(&self) -> Phase;
    /// The one place where a refused call becomes a logger message: returns its status.
    fn report(&self, api: Api, error: &FmiError) -> Status;
    /// Marks the instance unusable after a panic inside `api` and logs why.
    fn set_fatal(&mut self, api: Api, why: &str);
    /// fmi2SetDebugLogging: switches the listed categories (all if none listed) on or off.
    /// Errors and fatal messages are always logged.
    fn set_debug_logging(
        &mut self,
        logging_on: bool,
        categories: &[&str],
    ) -> Result<Status, FmiError>;
    /// fmi2SetupExperiment: start and stop time. The tolerance is not used: the model's own
    /// parameters set its steps and tolerances.
    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<Status, FmiError>;
    /// fmi2EnterInitializationMode.
    fn enter_initialization_mode(&mut self) -> Result<Status, FmiError>;
    /// fmi2ExitInitializationMode: builds the run if not done yet. If that fails the instance
    /// stays in initialization mode, so parameters can be corrected.
    fn exit_initialization_mode(&mut self) -> Result<Status, FmiError>;
    /// fmi2Terminate.
    fn terminate(&mut self) -> Result<Status, FmiError>;
    /// fmi2Reset: back to `Instantiated` with the start values; every value set is discarded.
    fn reset(&mut self) -> Result<Status, FmiError>;
    /// fmi2GetReal.
    fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<Status, FmiError>;
    /// fmi2GetInteger.
    fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<Status, FmiError>;
    /// fmi2GetBoolean (values as fmi2Boolean: 1 true, 0 false).
    fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<Status, FmiError>;
    /// fmi2GetString / fmi2SetString: there are no String variables.
    fn strings(&mut self, api: Api, vrs: &[u32]) -> Result<Status, FmiError>;
    /// fmi2SetReal.
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<Status, FmiError>;
    /// fmi2SetInteger.
    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<Status, FmiError>;
    /// fmi2SetBoolean (any non-zero fmi2Boolean is true).
    fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> Result<Status, FmiError>;
    /// fmi2SetRealInputDerivatives: first derivatives only; the inputs are then extrapolated
    /// linearly inside the following steps, until the input is set again.
    fn set_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<Status, FmiError>;
    /// fmi2GetRealOutputDerivatives, order 1, as the model provides them.
    fn get_output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> Result<Status, FmiError>;
    /// fmi2GetDirectionalDerivative: not provided (providesDirectionalDerivative = false).
    fn directional_derivative(&mut self) -> Result<Status, FmiError>;
    /// fmi2DoStep: advances from the current time to the next communication point. While all
    /// steps are equal the time is t_start + n·h exactly; afterwards steps accumulate.
    fn do_step(&mut self, current: f64, h: f64) -> Result<Status, FmiError>;
    /// fmi2GetStatus: only fmi2DoStepStatus, which is always fmi2OK (steps are synchronous).
    fn status(&mut self, kind: i32) -> Result<Status, FmiError>;
    /// fmi2GetRealStatus: fmi2LastSuccessfulTime (s).
    fn real_status(&mut self, kind: i32) -> Result<f64, FmiError>;
    /// fmi2GetBooleanStatus: fmi2Terminated, always false (the FMU never ends a run itself).
    fn boolean_status(&mut self, kind: i32) -> Result<bool, FmiError>;
    /// fmi2GetIntegerStatus / fmi2GetStringStatus: none available.
    fn no_status(&mut self, api: Api, kind: i32) -> Result<Status, FmiError>;
    /// fmi2CancelStep: steps are synchronous, so this is always an illegal call.
    fn cancel_step(&mut self) -> Result<Status, FmiError>;
    /// fmi2GetFMUstate.
    fn get_fmu_state(&self) -> Result<FmuState, FmiError>;
    /// fmi2SetFMUstate.
    fn set_fmu_state(&mut self, saved: &FmuState) -> Result<Status, FmiError>;
    /// Checks that fmi2FreeFMUstate may be called.
    fn free_fmu_state(&self) -> Result<Status, FmiError>;
    /// fmi2SerializedFMUstateSize / fmi2SerializeFMUstate: the portable byte form.
    fn serialize_fmu_state(&self, api: Api, saved: &FmuState) -> Result<Vec<u8>, FmiError>;
    /// fmi2DeSerializeFMUstate: validates and rebuilds a saved state.
    fn deserialize_fmu_state(&self, bytes: &[u8]) -> Result<FmuState, FmiError>;
}

impl<M: FmuModel> Component for Instance<M> {
    fn name(&self) -> &str {
        &self.name
    }

    fn phase(&self) -> Phase {
        self.core.phase
    }

    fn report(&self, api: Api, error: &FmiError) -> Status {
        let status = error.status();
        let category = if status == Status::Discard {
            Category::Discard
        } else {
            Category::Error
        };
        match error {
            FmiError::IllegalCall { .. } => self.log(status, category, &error.to_string()),
            _ => self.log(status, category, &format!("{}: {error}", api.name())),
        }
        status
    }

    fn set_fatal(&mut self, api: Api, why: &str) {
        self.core.phase = Phase::Fatal;
        self.log(
            Status::Fatal,
            Category::Fatal,
            &format!(
                "{}: internal error: {why}; the instance is unusable",
                api.name()
            ),
        );
    }

    fn set_debug_logging(
        &mut self,
        logging_on: bool,
        categories: &[&str],
    ) -> Result<Status, FmiError> {
        let mut log_on = self.log_on;
        if categories.is_empty() {
            log_on = [logging_on; 5];
        }
        for name in categories {
            match LOG_CATEGORIES.iter().position(|(c, _)| c == name) {
                Some(5) => log_on = [logging_on; 5],
                Some(i) => log_on[i] = logging_on,
                None => {
                    let known: Vec<&str> = LOG_CATEGORIES.iter().map(|c| c.0).collect();
                    return invalid(format!(
                        "unknown log category `{name}` (known: {})",
                        known.join(", ")
                    ));
                }
            }
        }
        self.log_on = log_on;
        Ok(Status::Ok)
    }

    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<Status, FmiError> {
        self.require(Api::SetupExperiment)?;
        if !start.is_finite() {
            return invalid(format!("startTime = {start} s is not finite"));
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return invalid(format!(
                    "stopTime = {stop} s must be finite and >= startTime = {start} s"
                ));
            }
        }
        if let Some(tol) = tolerance {
            self.log_event(&format!(
                "tolerance {tol} ignored: the model's own parameters set its steps and tolerances"
            ));
        }
        self.core.start_time = start;
        self.core.stop_time = stop;
        Ok(Status::Ok)
    }

    fn enter_initialization_mode(&mut self) -> Result<Status, FmiError> {
        self.require(Api::EnterInitializationMode)?;
        self.core.phase = Phase::InitializationMode;
        self.log_event("entered initialization mode");
        Ok(Status::Ok)
    }

    fn exit_initialization_mode(&mut self) -> Result<Status, FmiError> {
        self.require(Api::ExitInitializationMode)?;
        self.simulation_mut()?;
        self.core.phase = Phase::StepComplete;
        self.core.steps = 0;
        self.core.uniform_step = None;
        self.log_event(&format!("initialized at t = {} s", self.core.start_time));
        self.check_limits()
    }

    fn terminate(&mut self) -> Result<Status, FmiError> {
        self.require(Api::Terminate)?;
        self.core.phase = Phase::Terminated;
        self.log_event("terminated");
        Ok(Status::Ok)
    }

    fn reset(&mut self) -> Result<Status, FmiError> {
        self.require(Api::Reset)?;
        self.core = Core::new();
        self.log_event("reset to the start values");
        Ok(Status::Ok)
    }

    fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<Status, FmiError> {
        self.get_values(Api::GetReal, Kind::Real, vrs, |i, v| {
            if let Value::Real(x) = v {
                out[i] = x;
            }
        })
    }

    fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<Status, FmiError> {
        self.get_values(Api::GetInteger, Kind::Integer, vrs, |i, v| {
            if let Value::Integer(x) = v {
                out[i] = x;
            }
        })
    }

    fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<Status, FmiError> {
        self.get_values(Api::GetBoolean, Kind::Boolean, vrs, |i, v| {
            if let Value::Boolean(b) = v {
                out[i] = b as i32;
            }
        })
    }

    fn strings(&mut self, api: Api, vrs: &[u32]) -> Result<Status, FmiError> {
        self.require(api)?;
        match vrs.first() {
            None => Ok(Status::Ok),
            Some(&vr) => match find(M::variables(), vr) {
                None => Err(FmiError::BadValueReference(vr)),
                Some(var) => invalid(format!(
                    "variable `{}` (value reference {vr}) is not a String",
                    var.name
                )),
            },
        }
    }

    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<Status, FmiError> {
        self.set_values(Api::SetReal, Kind::Real, vrs, |i| Value::Real(values[i]))
    }

    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<Status, FmiError> {
        self.set_values(Api::SetInteger, Kind::Integer, vrs, |i| {
            Value::Integer(values[i])
        })
    }

    fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> Result<Status, FmiError> {
        self.set_values(Api::SetBoolean, Kind::Boolean, vrs, |i| {
            Value::Boolean(values[i] != 0)
        })
    }

    fn set_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<Status, FmiError> {
        self.require(Api::SetRealInputDerivatives)?;
        for (k, &vr) in vrs.iter().enumerate() {
            let (_, name) = Self::input_index(vr)?;
            check_order(orders[k], name)?;
            if !values[k].is_finite() {
                return Err(FmiError::NonFinite {
                    name,
                    value: values[k],
                });
            }
        }
        let running = self.core.phase == Phase::StepComplete;
        for (k, &vr) in vrs.iter().enumerate() {
            let (i, _) = Self::input_index(vr)?;
            self.core.input_rates[i] = values[k];
            if running {
                self.simulation_mut()?.set_input_rate(i, values[k]);
            } else {
                self.core.sim = None;
            }
        }
        Ok(Status::Ok)
    }

    fn get_output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> Result<Status, FmiError> {
        self.require(Api::GetRealOutputDerivatives)?;
        for (k, &vr) in vrs.iter().enumerate() {
            let var = Self::variable(vr, Kind::Real)?;
            check_order(orders[k], var.name)?;
            let o = match var.access {
                Access::Output(_, o) if var.causality == Causality::Output => o,
                _ => return invalid(format!("variable `{}` is not a Real output", var.name)),
            };
            out[k] = match self.simulation_mut()?.output_derivative(o) {
                Some(d) => d,
                None => {
                    return invalid(format!(
                        "the derivative of `{}` is not provided (maxOutputDerivativeOrder = {})",
                        var.name,
                        M::INFO.max_output_derivative_order
                    ))
                }
            };
        }
        Ok(Status::Ok)
    }

    fn directional_derivative(&mut self) -> Result<Status, FmiError> {
        self.require(Api::GetDirectionalDerivative)?;
        invalid(
            "directional derivatives are not provided (providesDirectionalDerivative=\"false\")"
                .to_string(),
        )
    }

    fn do_step(&mut self, current: f64, h: f64) -> Result<Status, FmiError> {
        self.require(Api::DoStep)?;
        let t = self.time();
        if !(current.is_finite() && (current - t).abs() <= time_tolerance(t)) {
            return invalid(format!(
                "currentCommunicationPoint = {current} s is not the FMU's time {t} s"
            ));
        }
        if !(h > 0.0 && h.is_finite()) {
            return invalid(format!(
                "communicationStepSize = {h} s must be finite and > 0"
            ));
        }
        let core = &mut self.core;
        let uniform = match core.uniform_step {
            Some(h0) => h0 == h,
            None => core.steps == 0,
        };
        let t_end = if uniform {
            core.start_time + (core.steps + 1) as f64 * h
        } else {
            t + h
        };
        if let Some(stop) = core.stop_time {
            if t_end > stop + time_tolerance(stop) {
                return invalid(format!(
                    "a step to {t_end} s would pass the stop time {stop} s"
                ));
            }
        }
        let sim = self.simulation_mut()?;
        if let Err(error) = sim.do_step(t_end) {
            self.core.phase = Phase::StepFailed;
            return Err(FmiError::Solver { error, t_last: t });
        }
        let core = &mut self.core;
        core.uniform_step = if uniform { Some(h) } else { None };
        core.steps += 1;
        self.check_limits()
    }

    fn status(&mut self, kind: i32) -> Result<Status, FmiError> {
        self.require(Api::GetStatus)?;
        match kind {
            0 => Ok(Status::Ok),
            _ => invalid(format!(
                "status kind {kind} is not available (steps are never pending)"
            )),
        }
    }

    fn real_status(&mut self, kind: i32) -> Result<f64, FmiError> {
        self.require(Api::GetRealStatus)?;
        match kind {
            2 => Ok(self.time()),
            _ => invalid(format!(
                "status kind {kind} is not a Real status (only fmi2LastSuccessfulTime)"
            )),
        }
    }

    fn boolean_status(&mut self, kind: i32) -> Result<bool, FmiError> {
        self.require(Api::GetBooleanStatus)?;
        match kind {
            3 => Ok(false),
            _ => invalid(format!(
                "status kind {kind} is not a Boolean status (only fmi2Terminated)"
            )),
        }
    }

    fn no_status(&mut self, api: Api, kind: i32) -> Result<Status, FmiError> {
        self.require(api)?;
        invalid(format!(
            "status kind {kind} is not available from {}",
            api.name()
        ))
    }

    fn cancel_step(&mut self) -> Result<Status, FmiError> {
        self.require(Api::CancelStep)?;
        Ok(Status::Ok)
    }

    fn get_fmu_state(&self) -> Result<FmuState, FmiError> {
        self.require(Api::GetFMUstate)?;
        Ok(FmuState(Box::new(self.core.clone())))
    }

    fn set_fmu_state(&mut self, saved: &FmuState) -> Result<Status, FmiError> {
        self.require(Api::SetFMUstate)?;
        self.core = saved.core::<M>()?.clone();
        self.log_event(&format!(
            "FMU state restored: {} at t = {} s",
            self.core.phase,
            self.time()
        ));
        Ok(Status::Ok)
    }

    fn free_fmu_state(&self) -> Result<Status, FmiError> {
        self.require(Api::FreeFMUstate)?;
        Ok(Status::Ok)
    }

    fn serialize_fmu_state(&self, api: Api, saved: &FmuState) -> Result<Vec<u8>, FmiError> {
        self.require(api)?;
        Ok(state::serialize(saved.core::<M>()?))
    }

    fn deserialize_fmu_state(&self, bytes: &[u8]) -> Result<FmuState, FmiError> {
        self.require(Api::DeSerializeFMUstate)?;
        state::deserialize::<M>(bytes)
            .map(|core| FmuState(Box::new(core)))
            .map_err(|e| FmiError::Invalid(e.to_string()))
    }
}
