//! The FMI 2.0 C API: every common and co-simulation function under its standard name.
//!
//! Each function is a short shim: the instance lookup and the panic boundary
//! ([`with_instance`]), the pointer checks, one call of a safe
//! [`Instance`](super::instance::Instance) method, and the status. Errors become a status and a
//! logger message in `Instance::report` only.
//!
//! The handles, the panic boundary, the instantiation checks and the pointer helpers are
//! those of [`export_boundary`](crate::export_boundary), shared with Model Exchange and
//! FMI 3.0; its module doc argues once why the pointer conversions are sound. These functions
//! define no C symbol: [`export_fmu!`](crate::export_fmu) does, in the FMU crate.
#![allow(non_snake_case, clippy::missing_safety_doc)]
#![allow(unsafe_code)]
#![deny(unsafe_op_in_unsafe_fn)]
#![warn(clippy::undocumented_unsafe_blocks)]

pub use super::export_boundary::install_panic_hook;
use super::export_boundary::{
    c_string, category_names, check_interface, find_model, instance_name, out, slice, slice_mut,
    Handles,
};
use super::instance::{Api, Component, FmiError, Logger, Status};
use super::types::*;
use super::Entry;
use std::ffi::{c_char, c_int, CString};
use std::ptr;

/// The live FMI 2.0 handles (the FMI 3.0 boundary keeps its own, so a handle of one API is
/// refused by the other).
static HANDLES: Handles<()> =
    Handles::new(0x4253_4632_494e_5354, 0x4253_4632_5354_4154, "FMUstate");

/// Whether `c` is a live instance of this library.
pub fn is_live_instance(c: fmi2Component) -> bool {
    HANDLES.is_live(c)
}

/// The importer's logger callback with its environment and the instance name.
struct CallbackLogger {
    logger: fmi2CallbackLogger,
    environment: fmi2ComponentEnvironment,
    name: CString,
}

/// A C string for the logger: no interior NUL, and `%` doubled since the logger treats the
/// message as a printf format.
fn c_message(s: &str) -> CString {
    CString::new(s.replace('\0', " ").replace('%', "%%")).unwrap_or_default()
}

impl Logger for CallbackLogger {
    fn log(&self, status: Status, category: &'static str, message: &str) {
        let category = c_message(category);
        let message = c_message(message);
        // SAFETY: the callback and its environment were given to fmi2Instantiate for this
        // instance's lifetime; all strings are NUL-terminated and outlive the call.
        unsafe {
            (self.logger)(
                self.environment,
                self.name.as_ptr(),
                to_c(status),
                category.as_ptr(),
                message.as_ptr(),
            )
        }
    }
}

fn to_c(status: Status) -> fmi2Status {
    match status {
        Status::Ok => fmi2Status::fmi2OK,
        Status::Warning => fmi2Status::fmi2Warning,
        Status::Discard => fmi2Status::fmi2Discard,
        Status::Error => fmi2Status::fmi2Error,
        Status::Fatal => fmi2Status::fmi2Fatal,
    }
}

/// The panic boundary and error mapping of every instance function: NULL or foreign instance →
/// fmi2Error; `Err` → [`Component::report`]; panic → fmi2Fatal and the instance unusable.
pub fn with_instance(
    c: fmi2Component,
    api: Api,
    body: impl FnOnce(&mut dyn Component) -> Result<Status, FmiError>,
) -> fmi2Status {
    let Some(h) = HANDLES.instance(c) else {
        return fmi2Status::fmi2Error;
    };
    to_c(super::export_boundary::call(
        &mut *h.instance,
        api,
        |instance| match body(instance) {
            Ok(status) => status,
            Err(error) => instance.report(api, &error),
        },
    ))
}

// ---------------------------------------------------------------------------------------------
// Inquiry, logging, lifecycle.

/// fmi2GetTypesPlatform: "default".
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// fmi2GetVersion: "2.0".
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// fmi2SetDebugLogging: switch log categories on or off (none listed: all).
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    with_instance(c, Api::SetDebugLogging, |inst| {
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let names = unsafe { category_names(slice(categories, nCategories, "categories")?) }?;
        inst.set_debug_logging(loggingOn != fmi2False, &names)
    })
}

/// fmi2Instantiate: a co-simulation instance of the model whose GUID is given, or NULL (logged)
/// for an unknown GUID, a wrong fmuType or name.
#[allow(clippy::too_many_arguments)] // the FMI arguments and the registry
pub unsafe fn fmi2Instantiate(
    models: &'static [Entry],
    instanceName: fmi2String,
    fmuType: c_int,
    fmuGUID: fmi2String,
    _fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    install_panic_hook();
    super::export_boundary::guarded(|| {
        // Without a logger nothing could ever be reported: refuse.
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`); the
        // callback table need not outlive fmi2Instantiate, its entries do.
        let (functions, name, guid) = unsafe {
            (
                functions.as_ref(),
                c_string(instanceName),
                c_string(fmuGUID),
            )
        };
        let Some(functions) = functions else {
            return ptr::null_mut();
        };
        let Some(logger) = functions.logger else {
            return ptr::null_mut();
        };
        let logger = CallbackLogger {
            logger,
            environment: functions.componentEnvironment,
            name: c_message(name.as_deref().unwrap_or("")),
        };
        let refuse = |message: String| {
            logger.log(
                Status::Error,
                "logStatusError",
                &format!("fmi2Instantiate: {message}"),
            );
            ptr::null_mut()
        };
        let name = match instance_name(name) {
            Ok(n) => n,
            Err(why) => return refuse(why),
        };
        if fmuType != fmi2CoSimulation && fmuType != fmi2ModelExchange {
            return refuse(format!(
                "fmuType {fmuType} is not supported (fmi2ModelExchange = 0, fmi2CoSimulation = 1)"
            ));
        }
        let model_exchange = fmuType == fmi2ModelExchange;
        let entry = match find_model(models, "fmuGUID", guid).and_then(|e| {
            check_interface(e, model_exchange, "fmuType fmi2ModelExchange").map(|()| e)
        }) {
            Ok(e) => e,
            Err(why) => return refuse(why),
        };
        let mut instance = (entry.instantiate)(&name, Box::new(logger), loggingOn != fmi2False);
        if model_exchange && instance.use_model_exchange().is_err() {
            return ptr::null_mut();
        }
        HANDLES.adopt(instance, ())
    })
    .unwrap_or(ptr::null_mut())
}

/// fmi2FreeInstance: releases the instance and every FMU state it created that the host has
/// not freed (NULL, freed and foreign pointers are ignored: there is no status to return).
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    HANDLES.free(c)
}

/// fmi2SetupExperiment: start and stop time (the tolerance is not used).
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    with_instance(c, Api::SetupExperiment, |inst| {
        let tolerance = (toleranceDefined != fmi2False).then_some(tolerance);
        inst.setup_experiment(
            tolerance,
            startTime,
            (stopTimeDefined != fmi2False).then_some(stopTime),
        )
    })
}

/// fmi2EnterInitializationMode.
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    with_instance(c, Api::EnterInitializationMode, |inst| {
        inst.enter_initialization_mode()
    })
}

/// fmi2ExitInitializationMode: builds the model and its equilibrium.
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    with_instance(c, Api::ExitInitializationMode, |inst| {
        inst.exit_initialization_mode()
    })
}

/// fmi2Terminate.
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    with_instance(c, Api::Terminate, |inst| inst.terminate())
}

/// fmi2Reset: back to the instantiated state with the start values.
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    with_instance(c, Api::Reset, |inst| inst.reset())
}

// ---------------------------------------------------------------------------------------------
// Values.

/// fmi2GetReal.
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    with_instance(c, Api::GetReal, |inst| {
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let (vrs, values) = unsafe { (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?) };
        inst.get_real(vrs, values)
    })
}

/// fmi2GetInteger.
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    with_instance(c, Api::GetInteger, |inst| {
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let (vrs, values) = unsafe { (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?) };
        inst.get_integer(vrs, values)
    })
}

/// fmi2GetBoolean.
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    with_instance(c, Api::GetBoolean, |inst| {
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let (vrs, values) = unsafe { (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?) };
        inst.get_boolean(vrs, values)
    })
}

/// fmi2GetString: there are no String variables.
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    with_instance(c, Api::GetString, |inst| {
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let vrs = unsafe {
            slice_mut(value, nvr, "value")?;
            slice(vr, nvr, "vr")?
        };
        inst.strings(Api::GetString, vrs)
    })
}

/// fmi2SetReal: all values are checked before any is applied.
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    with_instance(c, Api::SetReal, |inst| {
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let (vrs, values) = unsafe { (slice(vr, nvr, "vr")?, slice(value, nvr, "value")?) };
        inst.set_real(vrs, values)
    })
}

/// fmi2SetInteger: all values are checked before any is applied.
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    with_instance(c, Api::SetInteger, |inst| {
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let (vrs, values) = unsafe { (slice(vr, nvr, "vr")?, slice(value, nvr, "value")?) };
        inst.set_integer(vrs, values)
    })
}

/// fmi2SetBoolean: all values are checked before any is applied.
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    with_instance(c, Api::SetBoolean, |inst| {
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let (vrs, values) = unsafe { (slice(vr, nvr, "vr")?, slice(value, nvr, "value")?) };
        inst.set_boolean(vrs, values)
    })
}

/// fmi2SetString: there are no String variables.
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    with_instance(c, Api::SetString, |inst| {
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let vrs = unsafe {
            slice(value, nvr, "value")?;
            slice(vr, nvr, "vr")?
        };
        inst.strings(Api::SetString, vrs)
    })
}

// ---------------------------------------------------------------------------------------------
// FMU state.

/// fmi2GetFMUstate: a new state, or the given one overwritten.
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    with_instance(c, Api::GetFMUstate, |inst| {
        // SAFETY: FMUstate is the importer's pointer to one fmi2FMUstate (FMI contract).
        let slot = unsafe { out(FMUstate, "FMUstate") }?;
        if slot.is_null() {
            *slot = HANDLES.new_state(c, inst.get_fmu_state()?);
        } else {
            let target = HANDLES.state(*slot)?;
            target.state = inst.get_fmu_state()?;
        }
        Ok(Status::Ok)
    })
}

/// fmi2SetFMUstate.
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    with_instance(c, Api::SetFMUstate, |inst| {
        inst.set_fmu_state(&HANDLES.state(FMUstate)?.state)
    })
}

/// fmi2FreeFMUstate: frees `*FMUstate` and sets it to NULL (NULL is ignored).
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    with_instance(c, Api::FreeFMUstate, |inst| {
        inst.free_fmu_state()?;
        // SAFETY: the importer's argument, by the FMI contract (see `export_boundary`).
        HANDLES.free_slot(unsafe { FMUstate.as_mut() })
    })
}

/// fmi2SerializedFMUstateSize.
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    with_instance(c, Api::SerializedFMUstateSize, |inst| {
        // SAFETY: `size` points to one writable usize (FMI contract).
        let size = unsafe { out(size, "size") }?;
        *size = inst
            .serialize_fmu_state(Api::SerializedFMUstateSize, &HANDLES.state(FMUstate)?.state)?
            .len();
        Ok(Status::Ok)
    })
}

/// fmi2SerializeFMUstate: writes the state into `serializedState` (at least
/// fmi2SerializedFMUstateSize bytes).
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    with_instance(c, Api::SerializeFMUstate, |inst| {
        let bytes =
            inst.serialize_fmu_state(Api::SerializeFMUstate, &HANDLES.state(FMUstate)?.state)?;
        if size < bytes.len() {
            return Err(FmiError::Invalid(format!(
                "buffer of {size} bytes is too small: {} needed",
                bytes.len()
            )));
        }
        // SAFETY: the importer's buffer holds `size` >= bytes.len() bytes (checked above).
        let buffer =
            unsafe { slice_mut(serializedState as *mut u8, bytes.len(), "serializedState") }?;
        buffer.copy_from_slice(&bytes);
        Ok(Status::Ok)
    })
}

/// fmi2DeSerializeFMUstate: validates the bytes and returns a new state in `*FMUstate`.
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    with_instance(c, Api::DeSerializeFMUstate, |inst| {
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let (slot, bytes) = unsafe {
            (
                out(FMUstate, "FMUstate")?,
                slice(serializedState as *const u8, size, "serializedState")?,
            )
        };
        *slot = HANDLES.new_state(c, inst.deserialize_fmu_state(bytes)?);
        Ok(Status::Ok)
    })
}

// ---------------------------------------------------------------------------------------------
// Derivatives.

/// fmi2SetRealInputDerivatives: first derivatives of inputs.
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    with_instance(c, Api::SetRealInputDerivatives, |inst| {
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let (vrs, orders, values) = unsafe {
            (
                slice(vr, nvr, "vr")?,
                slice(order, nvr, "order")?,
                slice(value, nvr, "value")?,
            )
        };
        inst.set_input_derivatives(vrs, orders, values)
    })
}

/// fmi2GetRealOutputDerivatives: first derivatives of Real outputs.
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    with_instance(c, Api::GetRealOutputDerivatives, |inst| {
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let (vrs, orders, values) = unsafe {
            (
                slice(vr, nvr, "vr")?,
                slice(order, nvr, "order")?,
                slice_mut(value, nvr, "value")?,
            )
        };
        inst.get_output_derivatives(vrs, orders, values)
    })
}

// ---------------------------------------------------------------------------------------------
// Stepping and status.

/// fmi2DoStep: integrates to currentCommunicationPoint + communicationStepSize.
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    with_instance(c, Api::DoStep, |inst| {
        inst.do_step(currentCommunicationPoint, communicationStepSize)
    })
}

/// fmi2CancelStep: steps are synchronous, so there is nothing to cancel (error).
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    with_instance(c, Api::CancelStep, |inst| inst.cancel_step())
}

/// fmi2GetStatus: fmi2DoStepStatus only (always fmi2OK).
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: c_int,
    value: *mut fmi2Status,
) -> fmi2Status {
    with_instance(c, Api::GetStatus, |inst| {
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let value = unsafe { out(value, "value") }?;
        *value = to_c(inst.status(s)?);
        Ok(Status::Ok)
    })
}

/// fmi2GetRealStatus: fmi2LastSuccessfulTime.
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: c_int,
    value: *mut fmi2Real,
) -> fmi2Status {
    with_instance(c, Api::GetRealStatus, |inst| {
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let value = unsafe { out(value, "value") }?;
        *value = inst.real_status(s)?;
        Ok(Status::Ok)
    })
}

/// fmi2GetIntegerStatus: none available (error).
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: c_int,
    value: *mut fmi2Integer,
) -> fmi2Status {
    with_instance(c, Api::GetIntegerStatus, |inst| {
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        unsafe { out(value, "value") }?;
        inst.no_status(Api::GetIntegerStatus, s)
    })
}

/// fmi2GetBooleanStatus: fmi2Terminated (always false).
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: c_int,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    with_instance(c, Api::GetBooleanStatus, |inst| {
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let value = unsafe { out(value, "value") }?;
        *value = inst.boolean_status(s)? as fmi2Boolean;
        Ok(Status::Ok)
    })
}

/// fmi2GetStringStatus: none available (error).
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: c_int,
    value: *mut fmi2String,
) -> fmi2Status {
    with_instance(c, Api::GetStringStatus, |inst| {
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        unsafe { out(value, "value") }?;
        inst.no_status(Api::GetStringStatus, s)
    })
}

/// Registers `instance` as a live fmi2Component, as fmi2Instantiate does (for tests of the
/// panic boundary with an instance made in Rust).
#[doc(hidden)]
pub fn adopt_instance(instance: Box<dyn Component>) -> fmi2Component {
    HANDLES.adopt(instance, ())
}
