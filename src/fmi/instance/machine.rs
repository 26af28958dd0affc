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
