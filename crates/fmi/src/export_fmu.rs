//! [`export_fmu!`]: the C symbols of an FMU's shared library. The FMI layer defines no
//! `#[no_mangle]` function itself (so a crate that links it, or several model crates, never
//! get clashing symbols); the one crate that builds the shared library invokes this macro once
//! with its registries, and the macro defines every `fmi2*` and `fmi3*` symbol there as a
//! forwarder to the layer's function of the same name.
//!
//! Generated from the signatures of [`crate::export`], [`crate::export_me`] and
//! [`crate::export3`]; `tests/layout.rs` checks that every function there has its forwarder.
//! A forwarder that passes its arguments on unchanged is one signature in a list that
//! `__fmi_forwarders!` expands (its one `SAFETY` argument covers them all); only the
//! instantiate functions, which add the registries, and the three safe inquiry functions are
//! written out.

/// The `#[no_mangle]` forwarders [`export_fmu!`] defines: for each signature listed, a C
/// function of that name passing its arguments unchanged to the function of the same name in
/// the layer's module `$layer` (`export`, `export_me` or `export3`).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi_forwarders {
    ($layer:ident; $($(#[$doc:meta])* fn $name:ident($($arg:ident: $ty:ty),* $(,)?) $(-> $ret:ty)?;)*) => {$(
        $(#[$doc])*
        #[no_mangle]
        pub unsafe extern "C" fn $name($($arg: $ty),*) $(-> $ret)? {
            // SAFETY: the arguments are passed on unchanged; the callee has this function's
            // contract, the FMI standard's.
            unsafe { $crate::$layer::$name($($arg),*) }
        }
    )*};
}

/// Defines the FMI 2.0 and 3.0 C symbols of the shared library in three modules `export`,
/// `export_me` and `export3` at the call site, each re-exporting the layer's module of the
/// same name with the `#[no_mangle]` forwarders in place of its functions.
///
/// `$models` is the FMI 2.0 registry (`&'static [Entry]`), `$models3` the FMI 3.0 one
/// (`&'static [Entry3]`); fmi2Instantiate and fmi3Instantiate* pick a model from them by its
/// GUID. Invoke it once per shared library, as `ballscrew-fmus` does:
///
/// ```ignore
/// pub mod c_api {
///     ballscrew_fmi::export_fmu!(crate::MODELS, crate::fmi3::MODELS3);
/// }
/// ```
#[macro_export]
macro_rules! export_fmu {
    ($models:expr, $models3:expr) => {
        /// The FMI layer's `export` module with this library's C symbols.
        #[allow(
            non_snake_case,
            unsafe_code,
            clippy::missing_safety_doc,
            clippy::too_many_arguments
        )]
        pub mod export {
            #[allow(unused_imports)]
            use ::std::ffi::{c_char, c_int, c_void};
            pub use $crate::export::*;
            #[allow(unused_imports)]
            use $crate::types::*;

            /// fmi2GetTypesPlatform: "default".
            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                $crate::export::fmi2GetTypesPlatform()
            }

            /// fmi2GetVersion: "2.0".
            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const c_char {
                $crate::export::fmi2GetVersion()
            }

            $crate::__fmi_forwarders! {
                export;
                /// fmi2SetDebugLogging: switch log categories on or off (none listed: all).
                fn fmi2SetDebugLogging(
                    c: fmi2Component,
                    loggingOn: fmi2Boolean,
                    nCategories: usize,
                    categories: *const fmi2String,
                ) -> fmi2Status;
            }
            /// fmi2Instantiate: a co-simulation instance of the model whose GUID is given, or NULL (logged)
            /// for an unknown GUID, a wrong fmuType or name.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                instanceName: fmi2String,
                fmuType: c_int,
                fmuGUID: fmi2String,
                _fmuResourceLocation: fmi2String,
                functions: *const fmi2CallbackFunctions,
                _visible: fmi2Boolean,
                loggingOn: fmi2Boolean,
            ) -> fmi2Component {
                // SAFETY: the arguments are passed on unchanged; the callee has this
                // function's contract, the FMI standard's.
                unsafe {
                    $crate::export::fmi2Instantiate(
                        $models,
                        instanceName,
                        fmuType,
                        fmuGUID,
                        _fmuResourceLocation,
                        functions,
                        _visible,
                        loggingOn,
                    )
                }
            }

            $crate::__fmi_forwarders! {
                export;
                /// fmi2FreeInstance: releases the instance and every FMU state it created that the host has
                /// not freed (NULL, freed and foreign pointers are ignored: there is no status to return).
                fn fmi2FreeInstance(c: fmi2Component);
                /// fmi2SetupExperiment: start and stop time (the tolerance is not used).
                fn fmi2SetupExperiment(
                    c: fmi2Component,
                    toleranceDefined: fmi2Boolean,
                    tolerance: fmi2Real,
                    startTime: fmi2Real,
                    stopTimeDefined: fmi2Boolean,
                    stopTime: fmi2Real,
                ) -> fmi2Status;
                /// fmi2EnterInitializationMode.
                fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status;
                /// fmi2ExitInitializationMode: builds the model and its equilibrium.
                fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status;
                /// fmi2Terminate.
                fn fmi2Terminate(c: fmi2Component) -> fmi2Status;
                /// fmi2Reset: back to the instantiated state with the start values.
                fn fmi2Reset(c: fmi2Component) -> fmi2Status;
                /// fmi2GetReal.
                fn fmi2GetReal(
                    c: fmi2Component,
                    vr: *const fmi2ValueReference,
                    nvr: usize,
                    value: *mut fmi2Real,
                ) -> fmi2Status;
                /// fmi2GetInteger.
                fn fmi2GetInteger(
                    c: fmi2Component,
                    vr: *const fmi2ValueReference,
                    nvr: usize,
                    value: *mut fmi2Integer,
                ) -> fmi2Status;
                /// fmi2GetBoolean.
                fn fmi2GetBoolean(
                    c: fmi2Component,
                    vr: *const fmi2ValueReference,
                    nvr: usize,
                    value: *mut fmi2Boolean,
                ) -> fmi2Status;
                /// fmi2GetString: there are no String variables.
                fn fmi2GetString(
                    c: fmi2Component,
                    vr: *const fmi2ValueReference,
                    nvr: usize,
                    value: *mut fmi2String,
                ) -> fmi2Status;
                /// fmi2SetReal: all values are checked before any is applied.
                fn fmi2SetReal(
                    c: fmi2Component,
                    vr: *const fmi2ValueReference,
                    nvr: usize,
                    value: *const fmi2Real,
                ) -> fmi2Status;
                /// fmi2SetInteger: all values are checked before any is applied.
                fn fmi2SetInteger(
                    c: fmi2Component,
                    vr: *const fmi2ValueReference,
                    nvr: usize,
                    value: *const fmi2Integer,
                ) -> fmi2Status;
                /// fmi2SetBoolean: all values are checked before any is applied.
                fn fmi2SetBoolean(
                    c: fmi2Component,
                    vr: *const fmi2ValueReference,
                    nvr: usize,
                    value: *const fmi2Boolean,
                ) -> fmi2Status;
                /// fmi2SetString: there are no String variables.
                fn fmi2SetString(
                    c: fmi2Component,
                    vr: *const fmi2ValueReference,
                    nvr: usize,
                    value: *const fmi2String,
                ) -> fmi2Status;
                /// fmi2GetFMUstate: a new state, or the given one overwritten.
                fn fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status;
                /// fmi2SetFMUstate.
                fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status;
                /// fmi2FreeFMUstate: frees `*FMUstate` and sets it to NULL (NULL is ignored).
                fn fmi2FreeFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status;
                /// fmi2SerializedFMUstateSize.
                fn fmi2SerializedFMUstateSize(
                    c: fmi2Component,
                    FMUstate: fmi2FMUstate,
                    size: *mut usize,
                ) -> fmi2Status;
                /// fmi2SerializeFMUstate: writes the state into `serializedState` (at least
                /// fmi2SerializedFMUstateSize bytes).
                fn fmi2SerializeFMUstate(
                    c: fmi2Component,
                    FMUstate: fmi2FMUstate,
                    serializedState: *mut fmi2Byte,
                    size: usize,
                ) -> fmi2Status;
                /// fmi2DeSerializeFMUstate: validates the bytes and returns a new state in `*FMUstate`.
                fn fmi2DeSerializeFMUstate(
                    c: fmi2Component,
                    serializedState: *const fmi2Byte,
                    size: usize,
                    FMUstate: *mut fmi2FMUstate,
                ) -> fmi2Status;
                /// fmi2SetRealInputDerivatives: first derivatives of inputs.
                fn fmi2SetRealInputDerivatives(
                    c: fmi2Component,
                    vr: *const fmi2ValueReference,
                    nvr: usize,
                    order: *const fmi2Integer,
                    value: *const fmi2Real,
                ) -> fmi2Status;
                /// fmi2GetRealOutputDerivatives: first derivatives of Real outputs.
                fn fmi2GetRealOutputDerivatives(
                    c: fmi2Component,
                    vr: *const fmi2ValueReference,
                    nvr: usize,
                    order: *const fmi2Integer,
                    value: *mut fmi2Real,
                ) -> fmi2Status;
                /// fmi2DoStep: integrates to currentCommunicationPoint + communicationStepSize.
                fn fmi2DoStep(
                    c: fmi2Component,
                    currentCommunicationPoint: fmi2Real,
                    communicationStepSize: fmi2Real,
                    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
                ) -> fmi2Status;
                /// fmi2CancelStep: steps are synchronous, so there is nothing to cancel (error).
                fn fmi2CancelStep(c: fmi2Component) -> fmi2Status;
                /// fmi2GetStatus: fmi2DoStepStatus only (always fmi2OK).
                fn fmi2GetStatus(c: fmi2Component, s: c_int, value: *mut fmi2Status) -> fmi2Status;
                /// fmi2GetRealStatus: fmi2LastSuccessfulTime.
                fn fmi2GetRealStatus(
                    c: fmi2Component,
                    s: c_int,
                    value: *mut fmi2Real,
                ) -> fmi2Status;
                /// fmi2GetIntegerStatus: none available (error).
                fn fmi2GetIntegerStatus(
                    c: fmi2Component,
                    s: c_int,
                    value: *mut fmi2Integer,
                ) -> fmi2Status;
                /// fmi2GetBooleanStatus: fmi2Terminated (always false).
                fn fmi2GetBooleanStatus(
                    c: fmi2Component,
                    s: c_int,
                    value: *mut fmi2Boolean,
                ) -> fmi2Status;
                /// fmi2GetStringStatus: none available (error).
                fn fmi2GetStringStatus(
                    c: fmi2Component,
                    s: c_int,
                    value: *mut fmi2String,
                ) -> fmi2Status;
            }
        }
        /// The FMI layer's `export_me` module with this library's C symbols.
        #[allow(
            non_snake_case,
            unsafe_code,
            clippy::missing_safety_doc,
            clippy::too_many_arguments
        )]
        pub mod export_me {
            #[allow(unused_imports)]
            use ::std::ffi::{c_char, c_int, c_void};
            pub use $crate::export_me::*;
            #[allow(unused_imports)]
            use $crate::types::*;

            $crate::__fmi_forwarders! {
                export_me;
                /// fmi2SetTime.
                fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status;
                /// fmi2SetContinuousStates: all nx states at once.
                fn fmi2SetContinuousStates(
                    c: fmi2Component,
                    x: *const fmi2Real,
                    nx: usize,
                ) -> fmi2Status;
                /// fmi2GetContinuousStates.
                fn fmi2GetContinuousStates(
                    c: fmi2Component,
                    x: *mut fmi2Real,
                    nx: usize,
                ) -> fmi2Status;
                /// fmi2GetDerivatives.
                fn fmi2GetDerivatives(
                    c: fmi2Component,
                    derivatives: *mut fmi2Real,
                    nx: usize,
                ) -> fmi2Status;
                /// fmi2GetNominalsOfContinuousStates.
                fn fmi2GetNominalsOfContinuousStates(
                    c: fmi2Component,
                    x_nominal: *mut fmi2Real,
                    nx: usize,
                ) -> fmi2Status;
                /// fmi2GetEventIndicators: there are none (ni must be 0).
                fn fmi2GetEventIndicators(
                    c: fmi2Component,
                    eventIndicators: *mut fmi2Real,
                    ni: usize,
                ) -> fmi2Status;
                /// fmi2EnterEventMode.
                fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status;
                /// fmi2NewDiscreteStates: nothing is ever pending (no discrete states, no time events).
                fn fmi2NewDiscreteStates(
                    c: fmi2Component,
                    eventInfo: *mut fmi2EventInfo,
                ) -> fmi2Status;
                /// fmi2EnterContinuousTimeMode.
                fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status;
                /// fmi2CompletedIntegratorStep: never asks for an event or for termination.
                fn fmi2CompletedIntegratorStep(
                    c: fmi2Component,
                    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
                    enterEventMode: *mut fmi2Boolean,
                    terminateSimulation: *mut fmi2Boolean,
                ) -> fmi2Status;
                /// fmi2GetDirectionalDerivative: dvUnknown = (∂unknowns/∂knowns)·dvKnown from the model's
                /// analytic Jacobian. Model Exchange: unknowns are state derivatives and outputs, knowns
                /// states and inputs; co-simulation: outputs with respect to inputs.
                fn fmi2GetDirectionalDerivative(
                    c: fmi2Component,
                    vUnknown_ref: *const fmi2ValueReference,
                    nUnknown: usize,
                    vKnown_ref: *const fmi2ValueReference,
                    nKnown: usize,
                    dvKnown: *const fmi2Real,
                    dvUnknown: *mut fmi2Real,
                ) -> fmi2Status;
            }
        }
        /// The FMI layer's `export3` module with this library's C symbols.
        #[allow(
            non_snake_case,
            unsafe_code,
            clippy::missing_safety_doc,
            clippy::too_many_arguments
        )]
        pub mod export3 {
            #[allow(unused_imports)]
            use ::std::ffi::{c_char, c_int, c_void};
            pub use $crate::export3::*;
            #[allow(unused_imports)]
            use $crate::types::*;

            /// fmi3GetVersion: "3.0".
            #[no_mangle]
            pub extern "C" fn fmi3GetVersion() -> *const c_char {
                $crate::export3::fmi3GetVersion()
            }

            $crate::__fmi_forwarders! {
                export3;
                /// fmi3SetDebugLogging: switch log categories on or off (none listed: all).
                fn fmi3SetDebugLogging(
                    c: fmi3Instance,
                    loggingOn: fmi3Boolean,
                    nCategories: usize,
                    categories: *const fmi3String,
                ) -> fmi3Status;
            }
            /// fmi3InstantiateCoSimulation: a co-simulation instance of the model whose
            /// instantiationToken is given, or NULL (logged). Early return is never used
            /// (`earlyReturnAllowed` is ignored); event mode is not supported.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                instanceName: fmi3String,
                instantiationToken: fmi3String,
                _resourcePath: fmi3String,
                _visible: fmi3Boolean,
                loggingOn: fmi3Boolean,
                eventModeUsed: fmi3Boolean,
                _earlyReturnAllowed: fmi3Boolean,
                _requiredIntermediateVariables: *const fmi3ValueReference,
                _nRequiredIntermediateVariables: usize,
                instanceEnvironment: fmi3InstanceEnvironment,
                logMessage: Option<fmi3LogMessageCallback>,
                _intermediateUpdate: *const c_void,
            ) -> fmi3Instance {
                // SAFETY: the arguments are passed on unchanged; the callee has this
                // function's contract, the FMI standard's.
                unsafe {
                    $crate::export3::fmi3InstantiateCoSimulation(
                        $models3,
                        instanceName,
                        instantiationToken,
                        _resourcePath,
                        _visible,
                        loggingOn,
                        eventModeUsed,
                        _earlyReturnAllowed,
                        _requiredIntermediateVariables,
                        _nRequiredIntermediateVariables,
                        instanceEnvironment,
                        logMessage,
                        _intermediateUpdate,
                    )
                }
            }

            /// fmi3InstantiateModelExchange: a Model Exchange instance (BallScrew and Shaker), or NULL.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                instanceName: fmi3String,
                instantiationToken: fmi3String,
                _resourcePath: fmi3String,
                _visible: fmi3Boolean,
                loggingOn: fmi3Boolean,
                instanceEnvironment: fmi3InstanceEnvironment,
                logMessage: Option<fmi3LogMessageCallback>,
            ) -> fmi3Instance {
                // SAFETY: the arguments are passed on unchanged; the callee has this
                // function's contract, the FMI standard's.
                unsafe {
                    $crate::export3::fmi3InstantiateModelExchange(
                        $models3,
                        instanceName,
                        instantiationToken,
                        _resourcePath,
                        _visible,
                        loggingOn,
                        instanceEnvironment,
                        logMessage,
                    )
                }
            }

            $crate::__fmi_forwarders! {
                export3;
                /// fmi3InstantiateScheduledExecution: not supported; logs and returns NULL.
                fn fmi3InstantiateScheduledExecution(
                    _instanceName: fmi3String,
                    _instantiationToken: fmi3String,
                    _resourcePath: fmi3String,
                    _visible: fmi3Boolean,
                    _loggingOn: fmi3Boolean,
                    instanceEnvironment: fmi3InstanceEnvironment,
                    logMessage: Option<fmi3LogMessageCallback>,
                    _clockUpdate: *const c_void,
                    _lockPreemption: *const c_void,
                    _unlockPreemption: *const c_void,
                ) -> fmi3Instance;
                /// fmi3FreeInstance: releases the instance (NULL is ignored).
                fn fmi3FreeInstance(c: fmi3Instance);
                /// fmi3EnterInitializationMode: tolerance (sets the model's tolerance parameter unless set
                /// explicitly), start and stop time, then Initialization Mode.
                fn fmi3EnterInitializationMode(
                    c: fmi3Instance,
                    toleranceDefined: fmi3Boolean,
                    tolerance: f64,
                    startTime: f64,
                    stopTimeDefined: fmi3Boolean,
                    stopTime: f64,
                ) -> fmi3Status;
                /// fmi3ExitInitializationMode: co-simulation → Step Mode, Model Exchange → Event Mode.
                fn fmi3ExitInitializationMode(c: fmi3Instance) -> fmi3Status;
                /// fmi3EnterEventMode: Model Exchange only (co-simulation has no event mode here).
                fn fmi3EnterEventMode(c: fmi3Instance) -> fmi3Status;
                /// fmi3Terminate.
                fn fmi3Terminate(c: fmi3Instance) -> fmi3Status;
                /// fmi3Reset: back to Instantiated with the start values (and out of Configuration Mode).
                fn fmi3Reset(c: fmi3Instance) -> fmi3Status;
                /// fmi3GetFloat64.
                fn fmi3GetFloat64(
                    c: fmi3Instance,
                    valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    values: *mut f64,
                    nValues: usize,
                ) -> fmi3Status;
                /// fmi3GetInt32.
                fn fmi3GetInt32(
                    c: fmi3Instance,
                    valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    values: *mut i32,
                    nValues: usize,
                ) -> fmi3Status;
                /// fmi3GetBoolean.
                fn fmi3GetBoolean(
                    c: fmi3Instance,
                    valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    values: *mut fmi3Boolean,
                    nValues: usize,
                ) -> fmi3Status;
                /// fmi3SetFloat64.
                fn fmi3SetFloat64(
                    c: fmi3Instance,
                    valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    values: *const f64,
                    nValues: usize,
                ) -> fmi3Status;
                /// fmi3SetInt32.
                fn fmi3SetInt32(
                    c: fmi3Instance,
                    valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    values: *const i32,
                    nValues: usize,
                ) -> fmi3Status;
                /// fmi3SetBoolean: the values are read as bytes, any non-zero byte is true.
                fn fmi3SetBoolean(
                    c: fmi3Instance,
                    valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    values: *const fmi3Boolean,
                    nValues: usize,
                ) -> fmi3Status;
                /// fmi3GetBinary: there are no Binary variables.
                fn fmi3GetBinary(
                    c: fmi3Instance,
                    _valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    _valueSizes: *mut usize,
                    _values: *mut c_void,
                    _nValues: usize,
                ) -> fmi3Status;
                /// fmi3SetBinary: there are no Binary variables.
                fn fmi3SetBinary(
                    c: fmi3Instance,
                    _valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    _valueSizes: *const usize,
                    _values: *const c_void,
                    _nValues: usize,
                ) -> fmi3Status;
                /// fmi3GetFMUState: a new state, or the given one overwritten.
                fn fmi3GetFMUState(c: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status;
                /// fmi3SetFMUState.
                fn fmi3SetFMUState(c: fmi3Instance, FMUState: fmi3FMUState) -> fmi3Status;
                /// fmi3FreeFMUState: frees `*FMUState` and sets it to NULL (NULL is ignored).
                fn fmi3FreeFMUState(c: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status;
                /// fmi3SerializedFMUStateSize.
                fn fmi3SerializedFMUStateSize(
                    c: fmi3Instance,
                    FMUState: fmi3FMUState,
                    size: *mut usize,
                ) -> fmi3Status;
                /// fmi3SerializeFMUState: writes the state into `serializedState` (at least
                /// fmi3SerializedFMUStateSize bytes). The bytes are those of the FMI 2.0 API.
                fn fmi3SerializeFMUState(
                    c: fmi3Instance,
                    FMUState: fmi3FMUState,
                    serializedState: *mut u8,
                    size: usize,
                ) -> fmi3Status;
                /// fmi3DeserializeFMUState: validates the bytes and returns a new state in `*FMUState`.
                fn fmi3DeserializeFMUState(
                    c: fmi3Instance,
                    serializedState: *const u8,
                    size: usize,
                    FMUState: *mut fmi3FMUState,
                ) -> fmi3Status;
                /// fmi3GetDirectionalDerivative: `sensitivity = J·seed` from the analytic Jacobian (scalars:
                /// nSeed = nKnowns, nSensitivity = nUnknowns).
                fn fmi3GetDirectionalDerivative(
                    c: fmi3Instance,
                    unknowns: *const fmi3ValueReference,
                    nUnknowns: usize,
                    knowns: *const fmi3ValueReference,
                    nKnowns: usize,
                    seed: *const f64,
                    nSeed: usize,
                    sensitivity: *mut f64,
                    nSensitivity: usize,
                ) -> fmi3Status;
                /// fmi3GetAdjointDerivative: `sensitivity = seedᵀ·J` (nSeed = nUnknowns, nSensitivity =
                /// nKnowns), one column of J per known from the same analytic Jacobian.
                fn fmi3GetAdjointDerivative(
                    c: fmi3Instance,
                    unknowns: *const fmi3ValueReference,
                    nUnknowns: usize,
                    knowns: *const fmi3ValueReference,
                    nKnowns: usize,
                    seed: *const f64,
                    nSeed: usize,
                    sensitivity: *mut f64,
                    nSensitivity: usize,
                ) -> fmi3Status;
                /// fmi3GetOutputDerivatives: order 1, as the model provides them (co-simulation).
                fn fmi3GetOutputDerivatives(
                    c: fmi3Instance,
                    valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    orders: *const i32,
                    values: *mut f64,
                    nValues: usize,
                ) -> fmi3Status;
                /// fmi3DoStep: advances to the next communication point; never returns early and never
                /// asks for event handling or termination.
                fn fmi3DoStep(
                    c: fmi3Instance,
                    currentCommunicationPoint: f64,
                    communicationStepSize: f64,
                    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
                    eventHandlingNeeded: *mut fmi3Boolean,
                    terminateSimulation: *mut fmi3Boolean,
                    earlyReturn: *mut fmi3Boolean,
                    lastSuccessfulTime: *mut f64,
                ) -> fmi3Status;
                /// fmi3EnterStepMode: only after event mode, which co-simulation does not offer here.
                fn fmi3EnterStepMode(c: fmi3Instance) -> fmi3Status;
                /// fmi3SetTime.
                fn fmi3SetTime(c: fmi3Instance, time: f64) -> fmi3Status;
                /// fmi3SetContinuousStates: all nx states at once.
                fn fmi3SetContinuousStates(c: fmi3Instance, x: *const f64, nx: usize) -> fmi3Status;
                /// fmi3GetContinuousStates.
                fn fmi3GetContinuousStates(c: fmi3Instance, x: *mut f64, nx: usize) -> fmi3Status;
                /// fmi3GetContinuousStateDerivatives.
                fn fmi3GetContinuousStateDerivatives(
                    c: fmi3Instance,
                    derivatives: *mut f64,
                    nx: usize,
                ) -> fmi3Status;
                /// fmi3GetNominalsOfContinuousStates.
                fn fmi3GetNominalsOfContinuousStates(
                    c: fmi3Instance,
                    nominals: *mut f64,
                    nx: usize,
                ) -> fmi3Status;
                /// fmi3GetEventIndicators: there are none (ni must be 0).
                fn fmi3GetEventIndicators(
                    c: fmi3Instance,
                    _eventIndicators: *mut f64,
                    ni: usize,
                ) -> fmi3Status;
                /// fmi3GetNumberOfEventIndicators: 0.
                fn fmi3GetNumberOfEventIndicators(
                    c: fmi3Instance,
                    nEventIndicators: *mut usize,
                ) -> fmi3Status;
                /// fmi3GetNumberOfContinuousStates: the model's number of states (0 for co-simulation-only
                /// models).
                fn fmi3GetNumberOfContinuousStates(
                    c: fmi3Instance,
                    nContinuousStates: *mut usize,
                ) -> fmi3Status;
                /// fmi3EnterContinuousTimeMode.
                fn fmi3EnterContinuousTimeMode(c: fmi3Instance) -> fmi3Status;
                /// fmi3CompletedIntegratorStep: checks the model's limits; never asks for an event or for
                /// termination.
                fn fmi3CompletedIntegratorStep(
                    c: fmi3Instance,
                    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
                    enterEventMode: *mut fmi3Boolean,
                    terminateSimulation: *mut fmi3Boolean,
                ) -> fmi3Status;
                /// fmi3UpdateDiscreteStates: the model's event update (the controller's due samples) and its
                /// next time event; a second pass is never needed.
                fn fmi3UpdateDiscreteStates(
                    c: fmi3Instance,
                    discreteStatesNeedUpdate: *mut fmi3Boolean,
                    terminateSimulation: *mut fmi3Boolean,
                    nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
                    valuesOfContinuousStatesChanged: *mut fmi3Boolean,
                    nextEventTimeDefined: *mut fmi3Boolean,
                    nextEventTime: *mut f64,
                ) -> fmi3Status;
                /// fmi3EnterConfigurationMode: from Instantiated, for models with structural parameters
                /// (the ball screw's `N_balls`).
                fn fmi3EnterConfigurationMode(c: fmi3Instance) -> fmi3Status;
                /// fmi3ExitConfigurationMode: back to Instantiated.
                fn fmi3ExitConfigurationMode(c: fmi3Instance) -> fmi3Status;
                /// fmi3EvaluateDiscreteStates: not offered (providesEvaluateDiscreteStates = false).
                fn fmi3EvaluateDiscreteStates(c: fmi3Instance) -> fmi3Status;
                /// fmi3GetNumberOfVariableDependencies: not offered (the ModelStructure lists them).
                fn fmi3GetNumberOfVariableDependencies(
                    c: fmi3Instance,
                    _valueReference: fmi3ValueReference,
                    _nDependencies: *mut usize,
                ) -> fmi3Status;
                /// fmi3GetVariableDependencies: not offered (the ModelStructure lists them).
                fn fmi3GetVariableDependencies(
                    c: fmi3Instance,
                    _dependent: fmi3ValueReference,
                    _elementIndicesOfDependent: *mut usize,
                    _independents: *mut fmi3ValueReference,
                    _elementIndicesOfIndependents: *mut usize,
                    _dependencyKinds: *mut c_void,
                    _nDependencies: usize,
                ) -> fmi3Status;
                /// fmi3ActivateModelPartition: scheduled execution is not offered.
                fn fmi3ActivateModelPartition(
                    c: fmi3Instance,
                    _clockReference: fmi3ValueReference,
                    _activationTime: f64,
                ) -> fmi3Status;
                /// `fmi3GetFloat32`: see the FMI layer.
                fn fmi3GetFloat32(
                    c: fmi3Instance,
                    valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    values: *mut ::std::ffi::c_void,
                    nValues: usize,
                ) -> fmi3Status;
                /// `fmi3GetInt8`: see the FMI layer.
                fn fmi3GetInt8(
                    c: fmi3Instance,
                    valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    values: *mut ::std::ffi::c_void,
                    nValues: usize,
                ) -> fmi3Status;
                /// `fmi3GetUInt8`: see the FMI layer.
                fn fmi3GetUInt8(
                    c: fmi3Instance,
                    valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    values: *mut ::std::ffi::c_void,
                    nValues: usize,
                ) -> fmi3Status;
                /// `fmi3GetInt16`: see the FMI layer.
                fn fmi3GetInt16(
                    c: fmi3Instance,
                    valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    values: *mut ::std::ffi::c_void,
                    nValues: usize,
                ) -> fmi3Status;
                /// `fmi3GetUInt16`: see the FMI layer.
                fn fmi3GetUInt16(
                    c: fmi3Instance,
                    valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    values: *mut ::std::ffi::c_void,
                    nValues: usize,
                ) -> fmi3Status;
                /// `fmi3GetUInt32`: see the FMI layer.
                fn fmi3GetUInt32(
                    c: fmi3Instance,
                    valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    values: *mut ::std::ffi::c_void,
                    nValues: usize,
                ) -> fmi3Status;
                /// `fmi3GetInt64`: see the FMI layer.
                fn fmi3GetInt64(
                    c: fmi3Instance,
                    valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    values: *mut ::std::ffi::c_void,
                    nValues: usize,
                ) -> fmi3Status;
                /// `fmi3GetUInt64`: see the FMI layer.
                fn fmi3GetUInt64(
                    c: fmi3Instance,
                    valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    values: *mut u64,
                    nValues: usize,
                ) -> fmi3Status;
                /// `fmi3GetString`: see the FMI layer.
                fn fmi3GetString(
                    c: fmi3Instance,
                    valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    values: *mut ::std::ffi::c_void,
                    nValues: usize,
                ) -> fmi3Status;
                /// `fmi3SetFloat32`: see the FMI layer.
                fn fmi3SetFloat32(
                    c: fmi3Instance,
                    valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    values: *mut ::std::ffi::c_void,
                    nValues: usize,
                ) -> fmi3Status;
                /// `fmi3SetInt8`: see the FMI layer.
                fn fmi3SetInt8(
                    c: fmi3Instance,
                    valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    values: *mut ::std::ffi::c_void,
                    nValues: usize,
                ) -> fmi3Status;
                /// `fmi3SetUInt8`: see the FMI layer.
                fn fmi3SetUInt8(
                    c: fmi3Instance,
                    valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    values: *mut ::std::ffi::c_void,
                    nValues: usize,
                ) -> fmi3Status;
                /// `fmi3SetInt16`: see the FMI layer.
                fn fmi3SetInt16(
                    c: fmi3Instance,
                    valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    values: *mut ::std::ffi::c_void,
                    nValues: usize,
                ) -> fmi3Status;
                /// `fmi3SetUInt16`: see the FMI layer.
                fn fmi3SetUInt16(
                    c: fmi3Instance,
                    valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    values: *mut ::std::ffi::c_void,
                    nValues: usize,
                ) -> fmi3Status;
                /// `fmi3SetUInt32`: see the FMI layer.
                fn fmi3SetUInt32(
                    c: fmi3Instance,
                    valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    values: *mut ::std::ffi::c_void,
                    nValues: usize,
                ) -> fmi3Status;
                /// `fmi3SetInt64`: see the FMI layer.
                fn fmi3SetInt64(
                    c: fmi3Instance,
                    valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    values: *mut ::std::ffi::c_void,
                    nValues: usize,
                ) -> fmi3Status;
                /// `fmi3SetUInt64`: see the FMI layer.
                fn fmi3SetUInt64(
                    c: fmi3Instance,
                    valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    values: *const u64,
                    nValues: usize,
                ) -> fmi3Status;
                /// `fmi3SetString`: see the FMI layer.
                fn fmi3SetString(
                    c: fmi3Instance,
                    valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    values: *mut ::std::ffi::c_void,
                    nValues: usize,
                ) -> fmi3Status;
                /// `fmi3GetClock`: see the FMI layer.
                fn fmi3GetClock(
                    c: fmi3Instance,
                    valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    a: *mut ::std::ffi::c_void,
                    b: *mut ::std::ffi::c_void,
                ) -> fmi3Status;
                /// `fmi3SetClock`: see the FMI layer.
                fn fmi3SetClock(
                    c: fmi3Instance,
                    valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    a: *mut ::std::ffi::c_void,
                    b: *mut ::std::ffi::c_void,
                ) -> fmi3Status;
                /// `fmi3GetIntervalDecimal`: see the FMI layer.
                fn fmi3GetIntervalDecimal(
                    c: fmi3Instance,
                    valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    a: *mut ::std::ffi::c_void,
                    b: *mut ::std::ffi::c_void,
                ) -> fmi3Status;
                /// `fmi3GetIntervalFraction`: see the FMI layer.
                fn fmi3GetIntervalFraction(
                    c: fmi3Instance,
                    valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    a: *mut ::std::ffi::c_void,
                    b: *mut ::std::ffi::c_void,
                ) -> fmi3Status;
                /// `fmi3GetShiftDecimal`: see the FMI layer.
                fn fmi3GetShiftDecimal(
                    c: fmi3Instance,
                    valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    a: *mut ::std::ffi::c_void,
                    b: *mut ::std::ffi::c_void,
                ) -> fmi3Status;
                /// `fmi3GetShiftFraction`: see the FMI layer.
                fn fmi3GetShiftFraction(
                    c: fmi3Instance,
                    valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    a: *mut ::std::ffi::c_void,
                    b: *mut ::std::ffi::c_void,
                ) -> fmi3Status;
                /// `fmi3SetIntervalDecimal`: see the FMI layer.
                fn fmi3SetIntervalDecimal(
                    c: fmi3Instance,
                    valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    a: *mut ::std::ffi::c_void,
                    b: *mut ::std::ffi::c_void,
                ) -> fmi3Status;
                /// `fmi3SetIntervalFraction`: see the FMI layer.
                fn fmi3SetIntervalFraction(
                    c: fmi3Instance,
                    valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    a: *mut ::std::ffi::c_void,
                    b: *mut ::std::ffi::c_void,
                ) -> fmi3Status;
                /// `fmi3SetShiftDecimal`: see the FMI layer.
                fn fmi3SetShiftDecimal(
                    c: fmi3Instance,
                    valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    a: *mut ::std::ffi::c_void,
                    b: *mut ::std::ffi::c_void,
                ) -> fmi3Status;
                /// `fmi3SetShiftFraction`: see the FMI layer.
                fn fmi3SetShiftFraction(
                    c: fmi3Instance,
                    valueReferences: *const fmi3ValueReference,
                    nValueReferences: usize,
                    a: *mut ::std::ffi::c_void,
                    b: *mut ::std::ffi::c_void,
                ) -> fmi3Status;
            }
        }
    };
}
