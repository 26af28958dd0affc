//! The FMI 3.0 C API in the same shared library as the FMI 2.0 one (the `fmi3` names differ
//! from the `fmi2` ones), over the same safe instances and state machine ([`Component`]).
//!
//! Each function is a short shim like those of [`super::export`]: the panic boundary, the
//! instance and pointer checks, one call of a safe [`Component`] method, and the status.
//! Refused calls are logged here under their FMI 3.0 name. Mapping onto the FMI 2.0 machine:
//! fmi3EnterInitializationMode = fmi2SetupExperiment + fmi2EnterInitializationMode; Step Mode
//! is the co-simulation `StepComplete` phase; Model Exchange's Event and Continuous-Time Modes
//! are the same as in FMI 2.0. A scalar has one value, so without arrays `nValues` = `nvr`.
//!
//! Configuration Mode sets the structural parameters (the ball screw's `N_balls`, which sizes
//! the per-ball arrays `delta` and `Q`); fmi3GetFloat64 returns arrays element by element.
//!
//! Not offered (each present, refusing with fmi3Error and a logged reason): scheduled
//! execution, clocks, event mode in co-simulation (`hasEventMode="false"`; `eventModeUsed`
//! is refused), early return
//! (`earlyReturnAllowed` is ignored, `*earlyReturn` is always false), intermediate update,
//! variable types other than Float64, Int32, UInt64 (the structural parameters) and Boolean,
//! variable dependencies at run time. The independent variable `time` is read by
//! fmi3GetFloat64 like any Float64 output.
#![allow(non_snake_case, non_camel_case_types, clippy::missing_safety_doc)]
#![allow(unsafe_code)]
#![deny(unsafe_op_in_unsafe_fn)]

use super::export_boundary::{
    c_string, call, category_names, check_interface, find_model, guarded, install_panic_hook,
    instance_name, out, slice, slice_mut, Handle, Handles,
};
use super::instance::fmi3::{self, equal_counts, not_structural};
use super::instance::{Api, Component, EventInfo, FmiError, Logger, Phase, Status};
use crate::Entry3;
use std::ffi::{c_char, c_void, CString};
use std::ptr;

/// `fmi3Instance`.
pub type fmi3Instance = *mut c_void;
/// `fmi3InstanceEnvironment`.
pub type fmi3InstanceEnvironment = *mut c_void;
/// `fmi3FMUState`.
pub type fmi3FMUState = *mut c_void;
/// `fmi3ValueReference`.
pub type fmi3ValueReference = u32;
/// `fmi3String`.
pub type fmi3String = *const c_char;
/// `fmi3Boolean` (C `bool`, one byte); read as a byte so any non-zero value is true.
pub type fmi3Boolean = bool;

/// `fmi3Status`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum fmi3Status {
    /// All well.
    fmi3OK = 0,
    /// Done, with a warning logged.
    fmi3Warning = 1,
    /// The step was not completed.
    fmi3Discard = 2,
    /// The call was refused.
    fmi3Error = 3,
    /// The instance is unusable.
    fmi3Fatal = 4,
}

/// `fmi3LogMessageCallback`: not variadic, the message is plain text.
pub type fmi3LogMessageCallback =
    unsafe extern "C" fn(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String);

/// The live FMI 3.0 handles, in a registry of their own (an FMI 2.0 handle is not among them,
/// so a handle of one API is refused by the other).
static HANDLES: Handles<Extra3> =
    Handles::new(0x4253_4633_494e_5354, 0x4253_4633_5354_4154, "FMUState");

/// What an FMI 3.0 handle keeps beside its instance.
struct Extra3 {
    /// A copy of the logger, for the messages logged under FMI 3.0 names.
    logger: CallbackLogger3,
    entry: &'static Entry3,
}

/// The instance behind `c`, if it is a live FMI 3.0 instance.
fn handle<'a>(c: fmi3Instance) -> Option<&'a mut Handle<Extra3>> {
    HANDLES.instance(c)
}

/// The importer's log callback with its environment.
#[derive(Clone)]
struct CallbackLogger3 {
    callback: fmi3LogMessageCallback,
    environment: fmi3InstanceEnvironment,
}

fn c_text(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).unwrap_or_default()
}

impl Logger for CallbackLogger3 {
    fn log(&self, status: Status, category: &'static str, message: &str) {
        let category = c_text(category);
        let message = c_text(message);
        // SAFETY: the callback and its environment were given to fmi3Instantiate* for this
        // instance's lifetime; both strings are NUL-terminated and outlive the call.
        unsafe {
            (self.callback)(
                self.environment,
                to_c(status),
                category.as_ptr(),
                message.as_ptr(),
            )
        }
    }
}

fn to_c(status: Status) -> fmi3Status {
    match status {
        Status::Ok => fmi3Status::fmi3OK,
        Status::Warning => fmi3Status::fmi3Warning,
        Status::Discard => fmi3Status::fmi3Discard,
        Status::Error => fmi3Status::fmi3Error,
        Status::Fatal => fmi3Status::fmi3Fatal,
    }
}

/// The panic boundary and error mapping of every instance function: NULL or foreign
/// instance → fmi3Error; `Err` → one logged message under `name`; panic → fmi3Fatal and the
/// instance unusable.
fn with3(
    c: fmi3Instance,
    api: Api,
    name: &'static str,
    body: impl FnOnce(&mut dyn Component, &'static Entry3) -> Result<Status, FmiError>,
) -> fmi3Status {
    let Some(h) = handle(c) else {
        return fmi3Status::fmi3Error;
    };
    let entry = h.extra.entry;
    let logger = h.extra.logger.clone();
    let configuration = h.instance.phase() == Phase::ConfigurationMode;
    if !fmi3::allowed_in(h.instance.phase(), name) {
        logger.log(
            Status::Error,
            "logStatusError",
            &format!("Illegal call sequence: {name} called in state ConfigurationMode"),
        );
        return fmi3Status::fmi3Error;
    }
    to_c(call(&mut *h.instance, api, |instance| {
        // A getter or setter is refused in a phase that forbids it whatever its sizes (in
        // Configuration Mode the list above has decided).
        let checked = if configuration || !is_get_or_set(api) {
            Ok(())
        } else {
            instance.check_call(api)
        };
        match checked.and_then(|()| body(instance, entry)) {
            Ok(status) => status,
            Err(error) => {
                let status = error.status();
                let category = if status == Status::Discard {
                    "logStatusDiscard"
                } else {
                    "logStatusError"
                };
                logger.log(
                    status,
                    category,
                    &fmi3::message(name, entry.structural_vrs, &error),
                );
                status
            }
        }
    }))
}

fn is_get_or_set(api: Api) -> bool {
    matches!(
        api,
        Api::GetReal
            | Api::GetInteger
            | Api::GetBoolean
            | Api::GetString
            | Api::SetReal
            | Api::SetInteger
            | Api::SetBoolean
            | Api::SetString
    )
}

/// Refuses a function this FMU does not offer, with the reason logged.
fn unsupported(c: fmi3Instance, name: &'static str, why: &str) -> fmi3Status {
    with3(c, Api::SetDebugLogging, name, |_, _| {
        Err(FmiError::Invalid(why.to_string()))
    })
}

// ---------------------------------------------------------------------------------------------
// Inquiry, logging, instantiation.

/// fmi3GetVersion: "3.0".
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

/// fmi3SetDebugLogging: switch log categories on or off (none listed: all).
pub unsafe extern "C" fn fmi3SetDebugLogging(
    c: fmi3Instance,
    loggingOn: fmi3Boolean,
    nCategories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    with3(c, Api::SetDebugLogging, "fmi3SetDebugLogging", |inst, _| {
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let names = unsafe { category_names(slice(categories, nCategories, "categories")?) }?;
        inst.set_debug_logging(loggingOn, &names)
    })
}

/// The common part of fmi3InstantiateCoSimulation and fmi3InstantiateModelExchange.
///
/// # Safety
/// The strings are NULL or NUL-terminated; the callback is NULL or valid (FMI contract).
#[allow(clippy::too_many_arguments)] // the FMI arguments both instantiate functions share
unsafe fn instantiate(
    models: &'static [Entry3],
    function: &str,
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    loggingOn: bool,
    environment: fmi3InstanceEnvironment,
    logMessage: Option<fmi3LogMessageCallback>,
    model_exchange: bool,
    event_mode_used: bool,
) -> fmi3Instance {
    install_panic_hook();
    guarded(|| {
        // Without a logger nothing could ever be reported: refuse.
        let Some(callback) = logMessage else {
            return ptr::null_mut();
        };
        let logger = CallbackLogger3 {
            callback,
            environment,
        };
        let refuse = |message: String| {
            logger.log(
                Status::Error,
                "logStatusError",
                &format!("{function}: {message}"),
            );
            ptr::null_mut()
        };
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let (name, token) = unsafe { (c_string(instanceName), c_string(instantiationToken)) };
        let name = match instance_name(name) {
            Ok(n) => n,
            Err(why) => return refuse(why),
        };
        let entry = match find_model(models, "instantiationToken", token)
            .and_then(|e| check_interface(&e.entry, model_exchange, "Model Exchange").map(|()| e))
        {
            Ok(e) => e,
            Err(why) => return refuse(why),
        };
        if event_mode_used {
            return refuse(
                "eventModeUsed = true is not supported (hasEventMode=\"false\": the models \
                 have no events)"
                    .into(),
            );
        }
        let mut instance = (entry.entry.instantiate)(&name, Box::new(logger.clone()), loggingOn);
        if model_exchange {
            if let Err(e) = instance.use_model_exchange() {
                return refuse(e.to_string());
            }
        }
        HANDLES.adopt(instance, Extra3 { logger, entry })
    })
    .unwrap_or(ptr::null_mut())
}

/// fmi3InstantiateCoSimulation: a co-simulation instance of the model whose
/// instantiationToken is given, or NULL (logged). Early return is never used
/// (`earlyReturnAllowed` is ignored); event mode is not supported.
#[allow(clippy::too_many_arguments)] // the FMI arguments and the registry
pub unsafe fn fmi3InstantiateCoSimulation(
    models: &'static [Entry3],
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
    // SAFETY: the arguments come from the importer as the FMI contract says.
    unsafe {
        instantiate(
            models,
            "fmi3InstantiateCoSimulation",
            instanceName,
            instantiationToken,
            loggingOn,
            instanceEnvironment,
            logMessage,
            false,
            eventModeUsed,
        )
    }
}

/// fmi3InstantiateModelExchange: a Model Exchange instance (BallScrew and Shaker), or NULL.
#[allow(clippy::too_many_arguments)] // the FMI arguments and the registry
pub unsafe fn fmi3InstantiateModelExchange(
    models: &'static [Entry3],
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: Option<fmi3LogMessageCallback>,
) -> fmi3Instance {
    // SAFETY: the arguments come from the importer as the FMI contract says.
    unsafe {
        instantiate(
            models,
            "fmi3InstantiateModelExchange",
            instanceName,
            instantiationToken,
            loggingOn,
            instanceEnvironment,
            logMessage,
            true,
            false,
        )
    }
}

/// fmi3InstantiateScheduledExecution: not supported; logs and returns NULL.
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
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
) -> fmi3Instance {
    if let Some(callback) = logMessage {
        let logger = CallbackLogger3 {
            callback,
            environment: instanceEnvironment,
        };
        let _ = guarded(|| {
            logger.log(
                Status::Error,
                "logStatusError",
                "fmi3InstantiateScheduledExecution: scheduled execution is not supported",
            )
        });
    }
    ptr::null_mut()
}

/// fmi3FreeInstance: releases the instance (NULL is ignored).
pub unsafe extern "C" fn fmi3FreeInstance(c: fmi3Instance) {
    HANDLES.free(c)
}

// ---------------------------------------------------------------------------------------------
// Lifecycle.

/// fmi3EnterInitializationMode: tolerance (sets the model's tolerance parameter unless set
/// explicitly), start and stop time, then Initialization Mode.
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    c: fmi3Instance,
    toleranceDefined: fmi3Boolean,
    tolerance: f64,
    startTime: f64,
    stopTimeDefined: fmi3Boolean,
    stopTime: f64,
) -> fmi3Status {
    with3(
        c,
        Api::EnterInitializationMode,
        "fmi3EnterInitializationMode",
        |inst, _| {
            if toleranceDefined && !(tolerance.is_finite() && tolerance > 0.0) {
                return Err(FmiError::Invalid(format!(
                    "tolerance = {tolerance} must be finite and > 0"
                )));
            }
            let tolerance = toleranceDefined.then_some(tolerance);
            let stop = stopTimeDefined.then_some(stopTime);
            inst.setup_experiment(tolerance, startTime, stop)?;
            inst.enter_initialization_mode()
        },
    )
}

/// fmi3ExitInitializationMode: co-simulation → Step Mode, Model Exchange → Event Mode.
pub unsafe extern "C" fn fmi3ExitInitializationMode(c: fmi3Instance) -> fmi3Status {
    with3(
        c,
        Api::ExitInitializationMode,
        "fmi3ExitInitializationMode",
        |inst, _| inst.exit_initialization_mode(),
    )
}

/// fmi3EnterEventMode: Model Exchange only (co-simulation has no event mode here).
pub unsafe extern "C" fn fmi3EnterEventMode(c: fmi3Instance) -> fmi3Status {
    with3(c, Api::EnterEventMode, "fmi3EnterEventMode", |inst, _| {
        inst.enter_event_mode()
    })
}

/// fmi3Terminate.
pub unsafe extern "C" fn fmi3Terminate(c: fmi3Instance) -> fmi3Status {
    with3(c, Api::Terminate, "fmi3Terminate", |inst, _| {
        inst.terminate()
    })
}

/// fmi3Reset: back to Instantiated with the start values (also from Configuration Mode).
pub unsafe extern "C" fn fmi3Reset(c: fmi3Instance) -> fmi3Status {
    with3(c, Api::Reset, "fmi3Reset", |inst, _| inst.reset())
}

/// Enters (`on`) or leaves Configuration Mode, for a model with structural parameters.
fn configuration(c: fmi3Instance, on: bool, api: Api) -> fmi3Status {
    with3(c, api, api.name(), |inst, entry| {
        fmi3::configuration(inst, entry.entry.identifier, entry.structural_vrs, on)
    })
}

// ---------------------------------------------------------------------------------------------
// Getting and setting values (Float64, Int32, UInt64, Boolean; scalars, so nValues = nvr).

/// fmi3GetFloat64.
pub unsafe extern "C" fn fmi3GetFloat64(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut f64,
    nValues: usize,
) -> fmi3Status {
    with3(c, Api::GetReal, "fmi3GetFloat64", |inst, entry| {
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let (vrs, values) = unsafe {
            (
                slice(valueReferences, nValueReferences, "valueReferences")?,
                slice_mut(values, nValues, "values")?,
            )
        };
        fmi3::get_float64(inst, entry.extras.arrays, vrs, values)
    })
}

/// fmi3GetInt32.
pub unsafe extern "C" fn fmi3GetInt32(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut i32,
    nValues: usize,
) -> fmi3Status {
    with3(c, Api::GetInteger, "fmi3GetInt32", |inst, entry| {
        equal_counts(nValueReferences, nValues)?;
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let vrs = unsafe { slice(valueReferences, nValueReferences, "valueReferences") }?;
        not_structural(entry.structural_vrs, vrs, "fmi3GetUInt64")?;
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let values = unsafe { slice_mut(values, nValues, "values") }?;
        inst.get_integer(vrs, values)
    })
}

/// fmi3GetBoolean.
pub unsafe extern "C" fn fmi3GetBoolean(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    with3(c, Api::GetBoolean, "fmi3GetBoolean", |inst, _| {
        equal_counts(nValueReferences, nValues)?;
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let (vrs, values) = unsafe {
            (
                slice(valueReferences, nValueReferences, "valueReferences")?,
                slice_mut(values, nValues, "values")?,
            )
        };
        let mut ints = vec![0i32; vrs.len()];
        let status = inst.get_boolean(vrs, &mut ints)?;
        for (v, i) in values.iter_mut().zip(ints) {
            *v = i != 0;
        }
        Ok(status)
    })
}

/// fmi3SetFloat64.
pub unsafe extern "C" fn fmi3SetFloat64(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const f64,
    nValues: usize,
) -> fmi3Status {
    with3(c, Api::SetReal, "fmi3SetFloat64", |inst, _| {
        equal_counts(nValueReferences, nValues)?;
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let vrs = unsafe { slice(valueReferences, nValueReferences, "valueReferences") }?;
        fmi3::not_time(vrs)?;
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let values = unsafe { slice(values, nValues, "values") }?;
        inst.set_real(vrs, values)
    })
}

/// fmi3SetInt32.
pub unsafe extern "C" fn fmi3SetInt32(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const i32,
    nValues: usize,
) -> fmi3Status {
    with3(c, Api::SetInteger, "fmi3SetInt32", |inst, entry| {
        equal_counts(nValueReferences, nValues)?;
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let vrs = unsafe { slice(valueReferences, nValueReferences, "valueReferences") }?;
        not_structural(entry.structural_vrs, vrs, "fmi3SetUInt64")?;
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let values = unsafe { slice(values, nValues, "values") }?;
        inst.set_integer(vrs, values)
    })
}

/// fmi3GetUInt64: the structural parameters (the ball screw's `N_balls`), in Configuration
/// Mode and wherever fmi3GetInt32 may be called.
pub unsafe extern "C" fn fmi3GetUInt64(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut u64,
    nValues: usize,
) -> fmi3Status {
    with3(c, Api::GetInteger, "fmi3GetUInt64", |inst, entry| {
        equal_counts(nValueReferences, nValues)?;
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let (vrs, values) = unsafe {
            (
                slice(valueReferences, nValueReferences, "valueReferences")?,
                slice_mut(values, nValues, "values")?,
            )
        };
        let in_configuration = inst.phase() == Phase::ConfigurationMode;
        fmi3::get_uint64(inst, entry.structural_vrs, in_configuration, vrs, values)
    })
}

/// fmi3SetUInt64: the structural parameters, in Configuration Mode only.
pub unsafe extern "C" fn fmi3SetUInt64(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const u64,
    nValues: usize,
) -> fmi3Status {
    with3(c, Api::SetInteger, "fmi3SetUInt64", |inst, entry| {
        equal_counts(nValueReferences, nValues)?;
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let (vrs, values) = unsafe {
            (
                slice(valueReferences, nValueReferences, "valueReferences")?,
                slice(values, nValues, "values")?,
            )
        };
        let in_configuration = inst.phase() == Phase::ConfigurationMode;
        fmi3::set_uint64(inst, entry.structural_vrs, in_configuration, vrs, values)
    })
}

/// fmi3SetBoolean: the values are read as bytes, any non-zero byte is true.
pub unsafe extern "C" fn fmi3SetBoolean(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    with3(c, Api::SetBoolean, "fmi3SetBoolean", |inst, _| {
        equal_counts(nValueReferences, nValues)?;
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let (vrs, bytes) = unsafe {
            (
                slice(valueReferences, nValueReferences, "valueReferences")?,
                slice(values as *const u8, nValues, "values")?,
            )
        };
        let ints: Vec<i32> = bytes.iter().map(|&b| (b != 0) as i32).collect();
        inst.set_boolean(vrs, &ints)
    })
}

/// The getters and setters of the types no variable has: nvr = 0 is fine, anything else is
/// refused (an unknown value reference, or a variable of another type).
macro_rules! no_variables_of_type {
    ($($name:ident, $api:expr, $type:literal;)*) => {$(
        #[doc = concat!("`", stringify!($name), "`: there are no ", $type, " variables.")]
        pub unsafe extern "C" fn $name(
            c: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            _values: *mut c_void,
            nValues: usize,
        ) -> fmi3Status {
            with3(c, $api, stringify!($name), |inst, _| {
                equal_counts(nValueReferences, nValues)?;
                // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
                let vrs = unsafe { slice(valueReferences, nValueReferences, "valueReferences") }?;
                match vrs.first() {
                    None => Ok(Status::Ok),
                    Some(&vr) => {
                        // Let the getter name the variable's own type (or report an
                        // unknown reference); nothing is read or written.
                        let mut probe = [0.0];
                        match inst.get_real(&[vr], &mut probe) {
                            Err(e) => Err(e),
                            Ok(_) => Err(FmiError::Invalid(format!(
                                "value reference {vr} is a Float64, not a {}", $type
                            ))),
                        }
                    }
                }
            })
        }
    )*};
}

no_variables_of_type! {
    fmi3GetFloat32, Api::GetReal, "Float32";
    fmi3GetInt8, Api::GetInteger, "Int8";
    fmi3GetUInt8, Api::GetInteger, "UInt8";
    fmi3GetInt16, Api::GetInteger, "Int16";
    fmi3GetUInt16, Api::GetInteger, "UInt16";
    fmi3GetUInt32, Api::GetInteger, "UInt32";
    fmi3GetInt64, Api::GetInteger, "Int64";
    fmi3GetString, Api::GetString, "String";
    fmi3SetFloat32, Api::SetReal, "Float32";
    fmi3SetInt8, Api::SetInteger, "Int8";
    fmi3SetUInt8, Api::SetInteger, "UInt8";
    fmi3SetInt16, Api::SetInteger, "Int16";
    fmi3SetUInt16, Api::SetInteger, "UInt16";
    fmi3SetUInt32, Api::SetInteger, "UInt32";
    fmi3SetInt64, Api::SetInteger, "Int64";
    fmi3SetString, Api::SetString, "String";
}

/// fmi3GetBinary: there are no Binary variables.
pub unsafe extern "C" fn fmi3GetBinary(
    c: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _valueSizes: *mut usize,
    _values: *mut c_void,
    _nValues: usize,
) -> fmi3Status {
    if nValueReferences == 0 {
        return with3(c, Api::GetReal, "fmi3GetBinary", |_, _| Ok(Status::Ok));
    }
    unsupported(c, "fmi3GetBinary", "there are no Binary variables")
}

/// fmi3SetBinary: there are no Binary variables.
pub unsafe extern "C" fn fmi3SetBinary(
    c: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _valueSizes: *const usize,
    _values: *const c_void,
    _nValues: usize,
) -> fmi3Status {
    if nValueReferences == 0 {
        return with3(c, Api::SetReal, "fmi3SetBinary", |_, _| Ok(Status::Ok));
    }
    unsupported(c, "fmi3SetBinary", "there are no Binary variables")
}

// ---------------------------------------------------------------------------------------------
// FMU state.

/// fmi3GetFMUState: a new state, or the given one overwritten.
pub unsafe extern "C" fn fmi3GetFMUState(
    c: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    with3(c, Api::GetFMUstate, "fmi3GetFMUState", |inst, _| {
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let slot = unsafe { out(FMUState, "FMUState") }?;
        let state = inst.get_fmu_state()?;
        if slot.is_null() {
            *slot = HANDLES.new_state(c, state);
        } else {
            HANDLES.state(*slot)?.state = state;
        }
        Ok(Status::Ok)
    })
}

/// fmi3SetFMUState.
pub unsafe extern "C" fn fmi3SetFMUState(c: fmi3Instance, FMUState: fmi3FMUState) -> fmi3Status {
    with3(c, Api::SetFMUstate, "fmi3SetFMUState", |inst, _| {
        let st = HANDLES.state(FMUState)?;
        inst.set_fmu_state(&st.state)
    })
}

/// fmi3FreeFMUState: frees `*FMUState` and sets it to NULL (NULL is ignored).
pub unsafe extern "C" fn fmi3FreeFMUState(
    c: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    with3(c, Api::FreeFMUstate, "fmi3FreeFMUState", |inst, _| {
        inst.free_fmu_state()?;
        // SAFETY: the importer's argument, by the FMI contract (see `export_boundary`).
        HANDLES.free_slot(unsafe { FMUState.as_mut() })
    })
}

/// fmi3SerializedFMUStateSize.
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    c: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    with3(
        c,
        Api::SerializedFMUstateSize,
        "fmi3SerializedFMUStateSize",
        |inst, _| {
            // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
            let size = unsafe { out(size, "size") }?;
            let st = HANDLES.state(FMUState)?;
            *size = inst
                .serialize_fmu_state(Api::SerializedFMUstateSize, &st.state)?
                .len();
            Ok(Status::Ok)
        },
    )
}

/// fmi3SerializeFMUState: writes the state into `serializedState` (at least
/// fmi3SerializedFMUStateSize bytes). The bytes are those of the FMI 2.0 API.
pub unsafe extern "C" fn fmi3SerializeFMUState(
    c: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut u8,
    size: usize,
) -> fmi3Status {
    with3(
        c,
        Api::SerializeFMUstate,
        "fmi3SerializeFMUState",
        |inst, _| {
            let st = HANDLES.state(FMUState)?;
            let bytes = inst.serialize_fmu_state(Api::SerializeFMUstate, &st.state)?;
            if size < bytes.len() {
                return Err(FmiError::Invalid(format!(
                    "buffer of {size} bytes is too small: {} needed",
                    bytes.len()
                )));
            }
            // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
            let buffer = unsafe { slice_mut(serializedState, bytes.len(), "serializedState") }?;
            buffer.copy_from_slice(&bytes);
            Ok(Status::Ok)
        },
    )
}

/// fmi3DeserializeFMUState: validates the bytes and returns a new state in `*FMUState`.
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    c: fmi3Instance,
    serializedState: *const u8,
    size: usize,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    with3(
        c,
        Api::DeSerializeFMUstate,
        "fmi3DeserializeFMUState",
        |inst, _| {
            // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
            let (slot, bytes) = unsafe {
                (
                    out(FMUState, "FMUState")?,
                    slice(serializedState, size, "serializedState")?,
                )
            };
            *slot = HANDLES.new_state(c, inst.deserialize_fmu_state(bytes)?);
            Ok(Status::Ok)
        },
    )
}

// ---------------------------------------------------------------------------------------------
// Partial derivatives.

/// fmi3GetDirectionalDerivative: `sensitivity = J·seed` from the analytic Jacobian (scalars:
/// nSeed = nKnowns, nSensitivity = nUnknowns).
pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
    c: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    seed: *const f64,
    nSeed: usize,
    sensitivity: *mut f64,
    nSensitivity: usize,
) -> fmi3Status {
    with3(
        c,
        Api::GetDirectionalDerivative,
        "fmi3GetDirectionalDerivative",
        |inst, _| {
            equal_counts(nKnowns, nSeed)?;
            equal_counts(nUnknowns, nSensitivity)?;
            // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
            let (unknowns, knowns, seed, out) = unsafe {
                (
                    slice(unknowns, nUnknowns, "unknowns")?,
                    slice(knowns, nKnowns, "knowns")?,
                    slice(seed, nSeed, "seed")?,
                    slice_mut(sensitivity, nSensitivity, "sensitivity")?,
                )
            };
            inst.get_directional_derivative(unknowns, knowns, seed, out)
        },
    )
}

/// fmi3GetAdjointDerivative: `sensitivity = seedᵀ·J` (nSeed = nUnknowns, nSensitivity =
/// nKnowns), one column of J per known from the same analytic Jacobian.
pub unsafe extern "C" fn fmi3GetAdjointDerivative(
    c: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    seed: *const f64,
    nSeed: usize,
    sensitivity: *mut f64,
    nSensitivity: usize,
) -> fmi3Status {
    with3(
        c,
        Api::GetDirectionalDerivative,
        "fmi3GetAdjointDerivative",
        |inst, _| {
            equal_counts(nUnknowns, nSeed)?;
            equal_counts(nKnowns, nSensitivity)?;
            // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
            let (unknowns, knowns, seed, out) = unsafe {
                (
                    slice(unknowns, nUnknowns, "unknowns")?,
                    slice(knowns, nKnowns, "knowns")?,
                    slice(seed, nSeed, "seed")?,
                    slice_mut(sensitivity, nSensitivity, "sensitivity")?,
                )
            };
            fmi3::adjoint(unknowns, knowns, seed, out, |u, k, s, r| {
                inst.get_directional_derivative(u, k, s, r)
            })
        },
    )
}

/// fmi3GetOutputDerivatives: order 1, as the model provides them (co-simulation).
pub unsafe extern "C" fn fmi3GetOutputDerivatives(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    orders: *const i32,
    values: *mut f64,
    nValues: usize,
) -> fmi3Status {
    with3(
        c,
        Api::GetRealOutputDerivatives,
        "fmi3GetOutputDerivatives",
        |inst, _| {
            equal_counts(nValueReferences, nValues)?;
            // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
            let (vrs, orders, values) = unsafe {
                (
                    slice(valueReferences, nValueReferences, "valueReferences")?,
                    slice(orders, nValueReferences, "orders")?,
                    slice_mut(values, nValues, "values")?,
                )
            };
            inst.get_output_derivatives(vrs, orders, values)
        },
    )
}

// ---------------------------------------------------------------------------------------------
// Co-simulation.

/// fmi3DoStep: advances to the next communication point; never returns early and never
/// asks for event handling or termination.
pub unsafe extern "C" fn fmi3DoStep(
    c: fmi3Instance,
    currentCommunicationPoint: f64,
    communicationStepSize: f64,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut f64,
) -> fmi3Status {
    with3(c, Api::DoStep, "fmi3DoStep", |inst, _| {
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let (event, terminate, early, last) = unsafe {
            (
                out(eventHandlingNeeded, "eventHandlingNeeded")?,
                out(terminateSimulation, "terminateSimulation")?,
                out(earlyReturn, "earlyReturn")?,
                out(lastSuccessfulTime, "lastSuccessfulTime")?,
            )
        };
        *event = false;
        *terminate = false;
        *early = false;
        let result = inst.do_step(currentCommunicationPoint, communicationStepSize);
        // Whether the step succeeded or not, the FMU is at its last successful time.
        *last = inst.real_status(2).unwrap_or(currentCommunicationPoint);
        result
    })
}

/// fmi3EnterStepMode: only after event mode, which co-simulation does not offer here.
pub unsafe extern "C" fn fmi3EnterStepMode(c: fmi3Instance) -> fmi3Status {
    unsupported(
        c,
        "fmi3EnterStepMode",
        "event mode is not used in co-simulation (hasEventMode=\"false\"): the instance \
         enters Step Mode at fmi3ExitInitializationMode",
    )
}

// ---------------------------------------------------------------------------------------------
// Model Exchange.

/// fmi3SetTime.
pub unsafe extern "C" fn fmi3SetTime(c: fmi3Instance, time: f64) -> fmi3Status {
    with3(c, Api::SetTime, "fmi3SetTime", |inst, _| {
        inst.set_time(time)
    })
}

/// fmi3SetContinuousStates: all nx states at once.
pub unsafe extern "C" fn fmi3SetContinuousStates(
    c: fmi3Instance,
    x: *const f64,
    nx: usize,
) -> fmi3Status {
    with3(
        c,
        Api::SetContinuousStates,
        "fmi3SetContinuousStates",
        |inst, _| {
            // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
            let x = unsafe { slice(x, nx, "continuousStates") }?;
            inst.set_continuous_states(x)
        },
    )
}

/// fmi3GetContinuousStates.
pub unsafe extern "C" fn fmi3GetContinuousStates(
    c: fmi3Instance,
    x: *mut f64,
    nx: usize,
) -> fmi3Status {
    with3(
        c,
        Api::GetContinuousStates,
        "fmi3GetContinuousStates",
        |inst, _| {
            // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
            let x = unsafe { slice_mut(x, nx, "continuousStates") }?;
            inst.get_continuous_states(x)
        },
    )
}

/// fmi3GetContinuousStateDerivatives.
pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
    c: fmi3Instance,
    derivatives: *mut f64,
    nx: usize,
) -> fmi3Status {
    with3(
        c,
        Api::GetDerivatives,
        "fmi3GetContinuousStateDerivatives",
        |inst, _| {
            // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
            let dx = unsafe { slice_mut(derivatives, nx, "derivatives") }?;
            inst.get_derivatives(dx)
        },
    )
}

/// fmi3GetNominalsOfContinuousStates.
pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
    c: fmi3Instance,
    nominals: *mut f64,
    nx: usize,
) -> fmi3Status {
    with3(
        c,
        Api::GetNominalsOfContinuousStates,
        "fmi3GetNominalsOfContinuousStates",
        |inst, _| {
            // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
            let x = unsafe { slice_mut(nominals, nx, "nominals") }?;
            inst.get_nominals(x)
        },
    )
}

/// fmi3GetEventIndicators: there are none (ni must be 0).
pub unsafe extern "C" fn fmi3GetEventIndicators(
    c: fmi3Instance,
    _eventIndicators: *mut f64,
    ni: usize,
) -> fmi3Status {
    with3(
        c,
        Api::GetEventIndicators,
        "fmi3GetEventIndicators",
        |inst, _| inst.get_event_indicators(ni),
    )
}

/// fmi3GetNumberOfEventIndicators: 0.
pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
    c: fmi3Instance,
    nEventIndicators: *mut usize,
) -> fmi3Status {
    with3(
        c,
        Api::SetDebugLogging,
        "fmi3GetNumberOfEventIndicators",
        |_, _| {
            // SAFETY: a writable out-parameter (FMI contract); NULL is refused.
            *unsafe { out(nEventIndicators, "nEventIndicators") }? = 0;
            Ok(Status::Ok)
        },
    )
}

/// fmi3GetNumberOfContinuousStates: the model's number of states (0 for co-simulation-only
/// models).
pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
    c: fmi3Instance,
    nContinuousStates: *mut usize,
) -> fmi3Status {
    with3(
        c,
        Api::SetDebugLogging,
        "fmi3GetNumberOfContinuousStates",
        |_, entry| {
            // SAFETY: a writable out-parameter (FMI contract); NULL is refused.
            *unsafe { out(nContinuousStates, "nContinuousStates") }? = entry.n_states;
            Ok(Status::Ok)
        },
    )
}

/// fmi3EnterContinuousTimeMode.
pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(c: fmi3Instance) -> fmi3Status {
    with3(
        c,
        Api::EnterContinuousTimeMode,
        "fmi3EnterContinuousTimeMode",
        |inst, _| inst.enter_continuous_time_mode(),
    )
}

/// fmi3CompletedIntegratorStep: checks the model's limits; never asks for an event or for
/// termination.
pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
    c: fmi3Instance,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    enterEventMode: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
) -> fmi3Status {
    with3(
        c,
        Api::CompletedIntegratorStep,
        "fmi3CompletedIntegratorStep",
        |inst, _| {
            // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
            let (enter, terminate) = unsafe {
                (
                    out(enterEventMode, "enterEventMode")?,
                    out(terminateSimulation, "terminateSimulation")?,
                )
            };
            let (status, e, t) = inst.completed_integrator_step()?;
            *enter = e;
            *terminate = t;
            Ok(status)
        },
    )
}

/// fmi3UpdateDiscreteStates: the model's event update (the controller's due samples) and its
/// next time event; a second pass is never needed.
pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
    c: fmi3Instance,
    discreteStatesNeedUpdate: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
    valuesOfContinuousStatesChanged: *mut fmi3Boolean,
    nextEventTimeDefined: *mut fmi3Boolean,
    nextEventTime: *mut f64,
) -> fmi3Status {
    with3(
        c,
        Api::NewDiscreteStates,
        "fmi3UpdateDiscreteStates",
        |inst, _| {
            let mut info = EventInfo::default();
            let status = inst.new_discrete_states(&mut info)?;
            // SAFETY: writable out-parameters (FMI contract); NULL is refused.
            unsafe {
                *out(discreteStatesNeedUpdate, "discreteStatesNeedUpdate")? =
                    info.new_discrete_states_needed;
                *out(terminateSimulation, "terminateSimulation")? = info.terminate_simulation;
                *out(
                    nominalsOfContinuousStatesChanged,
                    "nominalsOfContinuousStatesChanged",
                )? = info.nominals_of_continuous_states_changed;
                *out(
                    valuesOfContinuousStatesChanged,
                    "valuesOfContinuousStatesChanged",
                )? = info.values_of_continuous_states_changed;
                *out(nextEventTimeDefined, "nextEventTimeDefined")? =
                    info.next_event_time.is_some();
                *out(nextEventTime, "nextEventTime")? = info.next_event_time.unwrap_or(0.0);
            }
            Ok(status)
        },
    )
}

// ---------------------------------------------------------------------------------------------
// Not offered: configuration mode, clocks, scheduled execution, run-time dependencies.

const NO_CLOCKS: &str = "the models have no clocks";

/// fmi3EnterConfigurationMode: from Instantiated, for models with structural parameters
/// (the ball screw's `N_balls`).
pub unsafe extern "C" fn fmi3EnterConfigurationMode(c: fmi3Instance) -> fmi3Status {
    configuration(c, true, Api::EnterConfigurationMode)
}

/// fmi3ExitConfigurationMode: back to Instantiated.
pub unsafe extern "C" fn fmi3ExitConfigurationMode(c: fmi3Instance) -> fmi3Status {
    configuration(c, false, Api::ExitConfigurationMode)
}

/// fmi3EvaluateDiscreteStates: not offered (providesEvaluateDiscreteStates = false).
pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(c: fmi3Instance) -> fmi3Status {
    unsupported(
        c,
        "fmi3EvaluateDiscreteStates",
        "not provided (providesEvaluateDiscreteStates=\"false\")",
    )
}

/// fmi3GetNumberOfVariableDependencies: not offered (the ModelStructure lists them).
pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
    c: fmi3Instance,
    _valueReference: fmi3ValueReference,
    _nDependencies: *mut usize,
) -> fmi3Status {
    unsupported(
        c,
        "fmi3GetNumberOfVariableDependencies",
        "not provided: the ModelStructure of the modelDescription lists the dependencies",
    )
}

/// fmi3GetVariableDependencies: not offered (the ModelStructure lists them).
pub unsafe extern "C" fn fmi3GetVariableDependencies(
    c: fmi3Instance,
    _dependent: fmi3ValueReference,
    _elementIndicesOfDependent: *mut usize,
    _independents: *mut fmi3ValueReference,
    _elementIndicesOfIndependents: *mut usize,
    _dependencyKinds: *mut c_void,
    _nDependencies: usize,
) -> fmi3Status {
    unsupported(
        c,
        "fmi3GetVariableDependencies",
        "not provided: the ModelStructure of the modelDescription lists the dependencies",
    )
}

/// Clock functions: there are no clocks.
macro_rules! no_clocks {
    ($($name:ident;)*) => {$(
        #[doc = concat!("`", stringify!($name), "`: there are no clocks.")]
        pub unsafe extern "C" fn $name(
            c: fmi3Instance,
            _valueReferences: *const fmi3ValueReference,
            _nValueReferences: usize,
            _a: *mut c_void,
            _b: *mut c_void,
        ) -> fmi3Status {
            unsupported(c, stringify!($name), NO_CLOCKS)
        }
    )*};
}

no_clocks! {
    fmi3GetClock;
    fmi3SetClock;
    fmi3GetIntervalDecimal;
    fmi3GetIntervalFraction;
    fmi3GetShiftDecimal;
    fmi3GetShiftFraction;
    fmi3SetIntervalDecimal;
    fmi3SetIntervalFraction;
    fmi3SetShiftDecimal;
    fmi3SetShiftFraction;
}

/// fmi3ActivateModelPartition: scheduled execution is not offered.
pub unsafe extern "C" fn fmi3ActivateModelPartition(
    c: fmi3Instance,
    _clockReference: fmi3ValueReference,
    _activationTime: f64,
) -> fmi3Status {
    unsupported(
        c,
        "fmi3ActivateModelPartition",
        "scheduled execution is not supported",
    )
}
