//! The FMI 2.0 state machine: the phases an instance goes through, the outcome of a call, and
//! for every API function the phases it may be called in.

use std::fmt;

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
    /// Model Exchange: after fmi2ExitInitializationMode or fmi2EnterEventMode.
    EventMode,
    /// Model Exchange: after fmi2EnterContinuousTimeMode, while the host integrates.
    ContinuousTimeMode,
    /// After a panic: only fmi2FreeInstance is useful.
    Fatal,
    /// FMI 3.0: between fmi3EnterConfigurationMode and fmi3ExitConfigurationMode, where the
    /// structural parameters are set (never saved in an FMU state).
    ConfigurationMode,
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
            EventMode,
            ContinuousTimeMode,
        ]
        .get(code as usize)
        .copied()
    }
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
    SetTime,
    SetContinuousStates,
    GetContinuousStates,
    GetDerivatives,
    GetNominalsOfContinuousStates,
    GetEventIndicators,
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    EnterConfigurationMode,
    ExitConfigurationMode,
}

use Phase::{
    ConfigurationMode, ContinuousTimeMode, EventMode, InitializationMode, Instantiated,
    StepComplete, StepFailed, Terminated,
};
const ALIVE: &[Phase] = &[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    EventMode,
    ContinuousTimeMode,
];
/// Every phase but `Fatal`: what fmi3Reset may leave.
const ALIVE_OR_CONFIGURING: &[Phase] = &[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    EventMode,
    ContinuousTimeMode,
    ConfigurationMode,
];
const READABLE: &[Phase] = &[
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    EventMode,
    ContinuousTimeMode,
];
/// ConfigurationMode: FMI 3.0 sets only its structural parameters there (the other setters
/// are refused by name, [`super::fmi3::allowed_in`]).
const SETTABLE: &[Phase] = &[
    Instantiated,
    ConfigurationMode,
    InitializationMode,
    StepComplete,
    EventMode,
    ContinuousTimeMode,
];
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
            SetTime => "fmi2SetTime",
            SetContinuousStates => "fmi2SetContinuousStates",
            GetContinuousStates => "fmi2GetContinuousStates",
            GetDerivatives => "fmi2GetDerivatives",
            GetNominalsOfContinuousStates => "fmi2GetNominalsOfContinuousStates",
            GetEventIndicators => "fmi2GetEventIndicators",
            EnterEventMode => "fmi2EnterEventMode",
            NewDiscreteStates => "fmi2NewDiscreteStates",
            EnterContinuousTimeMode => "fmi2EnterContinuousTimeMode",
            CompletedIntegratorStep => "fmi2CompletedIntegratorStep",
            EnterConfigurationMode => "fmi3EnterConfigurationMode",
            ExitConfigurationMode => "fmi3ExitConfigurationMode",
        }
    }

    /// The phases in which the function may be called (Reference-FMUs' masks, without the
    /// model-exchange and asynchronous states this FMU does not have).
    pub fn allowed(self) -> &'static [Phase] {
        use Api::*;
        match self {
            Reset => ALIVE_OR_CONFIGURING,
            SetDebugLogging
            | GetFMUstate
            | SetFMUstate
            | FreeFMUstate
            | SerializedFMUstateSize
            | SerializeFMUstate
            | DeSerializeFMUstate => ALIVE,
            SetupExperiment | EnterInitializationMode => &[Instantiated],
            ExitInitializationMode => &[InitializationMode],
            Terminate => &[StepComplete, StepFailed, EventMode, ContinuousTimeMode],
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
            // Model Exchange (the Reference-FMUs' masks; their error state is not a phase
            // here: a refused call leaves the instance in its phase).
            SetTime | EnterEventMode => &[EventMode, ContinuousTimeMode],
            SetContinuousStates | CompletedIntegratorStep => &[ContinuousTimeMode],
            NewDiscreteStates | EnterContinuousTimeMode => &[EventMode],
            GetEventIndicators | GetContinuousStates => &[
                InitializationMode,
                EventMode,
                ContinuousTimeMode,
                Terminated,
            ],
            GetDerivatives => &[EventMode, ContinuousTimeMode, Terminated],
            GetNominalsOfContinuousStates => {
                &[Instantiated, EventMode, ContinuousTimeMode, Terminated]
            }
            // FMI 3.0 (§3.2: the structural parameters are set between these two).
            EnterConfigurationMode => &[Instantiated],
            ExitConfigurationMode => &[ConfigurationMode],
        }
    }

    /// The interface the function belongs to: `Some(true)` Model Exchange only, `Some(false)`
    /// co-simulation only, `None` both.
    pub fn model_exchange_only(self) -> Option<bool> {
        use Api::*;
        match self {
            SetTime
            | SetContinuousStates
            | GetContinuousStates
            | GetDerivatives
            | GetNominalsOfContinuousStates
            | GetEventIndicators
            | EnterEventMode
            | NewDiscreteStates
            | EnterContinuousTimeMode
            | CompletedIntegratorStep => Some(true),
            SetRealInputDerivatives
            | GetRealOutputDerivatives
            | DoStep
            | CancelStep
            | GetStatus
            | GetRealStatus
            | GetIntegerStatus
            | GetBooleanStatus
            | GetStringStatus => Some(false),
            _ => None,
        }
    }
}
