//! The FMI 2.0 C API: every common and co-simulation function under its standard name.
//!
//! Each function is a short shim: the panic boundary ([`with_instance`]), the instance and
//! pointer checks, one call of a safe [`Instance`] method, and the status. Errors become a
//! status and a logger message in [`Instance::report`] only. This is the only module with
//! `unsafe` code: the pointers come from the importer and are trusted as the FMI standard says,
//! after the NULL checks.
#![allow(non_snake_case, clippy::missing_safety_doc)]
#![allow(unsafe_code)]

use super::instance::{Api, Component, FmiError, FmuState, Logger, Status};
use super::types::*;
use std::any::Any;
use std::cell::Cell;
use std::ffi::{c_char, c_int, CStr, CString};
use std::panic::{self, catch_unwind, AssertUnwindSafe};
use std::ptr;
use std::sync::Once;

/// Marks a live instance, so a stale or foreign pointer is refused rather than used.
const INSTANCE_TAG: u64 = 0x4253_4655_494e_5354;
/// Marks a live FMU state.
const STATE_TAG: u64 = 0x4253_4655_5354_4154;

/// What an fmi2Component points to: an instance of any model.
struct Handle {
    tag: u64,
    instance: Box<dyn Component>,
}

/// What an fmi2FMUstate points to.
struct SavedState {
    tag: u64,
    state: FmuState,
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

thread_local! {
    /// Depth of FMI calls on this thread: a panic inside one goes to the importer's logger.
    static IN_FMI_CALL: Cell<u32> = const { Cell::new(0) };
    /// Message of the last panic caught on this thread.
    static LAST_PANIC: Cell<Option<String>> = const { Cell::new(None) };
}

/// Keeps panics inside FMI calls off stderr (their message is logged instead); other panics of
/// the process still reach the previous hook.
pub(super) fn install_panic_hook() {
    static HOOK: Once = Once::new();
    HOOK.call_once(|| {
        let previous = panic::take_hook();
        panic::set_hook(Box::new(move |info| {
            if IN_FMI_CALL.with(Cell::get) > 0 {
                LAST_PANIC.with(|m| m.set(Some(info.to_string())));
            } else {
                previous(info);
            }
        }));
    });
}

/// Runs `f` inside the panic boundary, with the hook diverting panic messages.
pub(super) fn guarded<T>(f: impl FnOnce() -> T) -> Result<T, String> {
    IN_FMI_CALL.with(|d| d.set(d.get() + 1));
    let result = catch_unwind(AssertUnwindSafe(f));
    IN_FMI_CALL.with(|d| d.set(d.get() - 1));
    result.map_err(|payload: Box<dyn Any + Send>| {
        LAST_PANIC.with(|m| m.take()).unwrap_or_else(|| {
            payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "panic".into())
        })
    })
}

/// The instance behind `c`, if it is one.
unsafe fn handle<'a>(c: fmi2Component) -> Option<&'a mut Handle> {
    let h = (c as *mut Handle).as_mut()?;
    (h.tag == INSTANCE_TAG).then_some(h)
}

/// The panic boundary and error mapping of every instance function: NULL or foreign instance →
/// fmi2Error; `Err` → [`Instance::report`]; panic → fmi2Fatal and the instance unusable.
pub(super) fn with_instance(
    c: fmi2Component,
    api: Api,
    body: impl FnOnce(&mut dyn Component) -> Result<Status, FmiError>,
) -> fmi2Status {
    // SAFETY: a non-NULL component is a pointer returned by fmi2Instantiate (FMI contract).
    let Some(h) = (unsafe { handle(c) }) else {
        return fmi2Status::fmi2Error;
    };
    let instance: *mut dyn Component = &mut *h.instance;
    // SAFETY: `instance` is valid for this call and only one reference is used at a time.
    let outcome = guarded(|| {
        let instance = unsafe { &mut *instance };
        match body(instance) {
            Ok(status) => status,
            Err(error) => instance.report(api, &error),
        }
    });
    match outcome {
        Ok(status) => to_c(status),
        Err(why) => {
            let _ = guarded(|| unsafe { &mut *instance }.set_fatal(api, &why));
            fmi2Status::fmi2Fatal
        }
    }
}

/// `n` elements at `p`; NULL is accepted only for `n == 0`.
pub(super) unsafe fn slice<'a, T>(
    p: *const T,
    n: usize,
    what: &'static str,
) -> Result<&'a [T], FmiError> {
    match n {
        0 => Ok(&[]),
        _ if p.is_null() => Err(FmiError::Null(what)),
        _ => Ok(std::slice::from_raw_parts(p, n)),
    }
}

/// `n` writable elements at `p`; NULL is accepted only for `n == 0`.
pub(super) unsafe fn slice_mut<'a, T>(
    p: *mut T,
    n: usize,
    what: &'static str,
) -> Result<&'a mut [T], FmiError> {
    match n {
        0 => Ok(&mut []),
        _ if p.is_null() => Err(FmiError::Null(what)),
        _ => Ok(std::slice::from_raw_parts_mut(p, n)),
    }
}

/// A writable out-parameter.
pub(super) unsafe fn out<'a, T>(p: *mut T, what: &'static str) -> Result<&'a mut T, FmiError> {
    p.as_mut().ok_or(FmiError::Null(what))
}

/// The saved state behind `s`, if it is one.
unsafe fn saved<'a>(s: fmi2FMUstate) -> Result<&'a mut SavedState, FmiError> {
    match (s as *mut SavedState).as_mut() {
        None => Err(FmiError::Null("FMUstate")),
        Some(st) if st.tag == STATE_TAG => Ok(st),
        Some(_) => Err(FmiError::Invalid(
            "FMUstate is not a state of this FMU".into(),
        )),
    }
}

fn new_state(state: FmuState) -> fmi2FMUstate {
    Box::into_raw(Box::new(SavedState {
        tag: STATE_TAG,
        state,
    })) as fmi2FMUstate
}

// ---------------------------------------------------------------------------------------------
// Inquiry, logging, lifecycle.

/// fmi2GetTypesPlatform: "default".
#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// fmi2GetVersion: "2.0".
#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// fmi2SetDebugLogging: switch log categories on or off (none listed: all).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    with_instance(c, Api::SetDebugLogging, |inst| {
        let ptrs = slice(categories, nCategories, "categories")?;
        let mut names = Vec::with_capacity(ptrs.len());
        for &p in ptrs {
            if p.is_null() {
                return Err(FmiError::Null("categories[i]"));
            }
            names.push(
                CStr::from_ptr(p)
                    .to_str()
                    .map_err(|_| FmiError::Invalid("category is not UTF-8".into()))?,
            );
        }
        inst.set_debug_logging(loggingOn != fmi2False, &names)
    })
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
    install_panic_hook();
    guarded(|| {
        // Without a logger nothing could ever be reported: refuse.
        let Some(functions) = functions.as_ref() else { return ptr::null_mut() };
        let Some(logger) = functions.logger else { return ptr::null_mut() };
        let name = instanceName.as_ref().map(|_| CStr::from_ptr(instanceName).to_string_lossy().into_owned());
        let logger = CallbackLogger {
            logger,
            environment: functions.componentEnvironment,
            name: c_message(name.as_deref().unwrap_or("")),
        };
        let refuse = |message: String| {
            logger.log(Status::Error, "logStatusError", &format!("fmi2Instantiate: {message}"));
            ptr::null_mut()
        };
        let name = match name {
            Some(n) if !n.is_empty() => n,
            _ => return refuse("instanceName must be a non-empty string".into()),
        };
        if fmuType != fmi2CoSimulation && fmuType != fmi2ModelExchange {
            return refuse(format!(
                "fmuType {fmuType} is not supported (fmi2ModelExchange = 0, fmi2CoSimulation = 1)"
            ));
        }
        let known = || {
            crate::fmus::MODELS
                .iter()
                .map(|e| format!("{} {}", e.identifier, (e.guid)()))
                .collect::<Vec<_>>()
                .join(", ")
        };
        if fmuGUID.is_null() {
            return refuse(format!("fmuGUID must not be NULL (expected one of: {})", known()));
        }
        let given = CStr::from_ptr(fmuGUID).to_string_lossy();
        let Some(entry) = crate::fmus::model_by_guid(&given) else {
            return refuse(format!(
                "fmuGUID {given} does not match any model of this binary ({}): the modelDescription.xml belongs to another build",
                known()
            ));
        };
        if fmuType == fmi2ModelExchange && !entry.model_exchange {
            return refuse(format!(
                "{} is a co-simulation FMU only: fmuType fmi2ModelExchange is not supported",
                entry.identifier
            ));
        }
        let mut instance = (entry.instantiate)(&name, Box::new(logger), loggingOn != fmi2False);
        if fmuType == fmi2ModelExchange
            && super::instance::ModelExchange::use_model_exchange(&mut *instance).is_err()
        {
            return ptr::null_mut();
        }
        Box::into_raw(Box::new(Handle { tag: INSTANCE_TAG, instance })) as fmi2Component
    })
    .unwrap_or(ptr::null_mut())
}

/// fmi2FreeInstance: releases the instance (NULL is ignored).
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    if let Some(h) = handle(c) {
        h.tag = 0;
        let boxed = Box::from_raw(h as *mut Handle);
        let _ = guarded(move || drop(boxed));
    }
}

/// fmi2SetupExperiment: start and stop time (the tolerance is not used).
#[no_mangle]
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
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    with_instance(c, Api::EnterInitializationMode, |inst| {
        inst.enter_initialization_mode()
    })
}

/// fmi2ExitInitializationMode: builds the model and its equilibrium.
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    with_instance(c, Api::ExitInitializationMode, |inst| {
        inst.exit_initialization_mode()
    })
}

/// fmi2Terminate.
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    with_instance(c, Api::Terminate, |inst| inst.terminate())
}

/// fmi2Reset: back to the instantiated state with the start values.
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    with_instance(c, Api::Reset, |inst| inst.reset())
}

// ---------------------------------------------------------------------------------------------
// Values.

/// fmi2GetReal.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    with_instance(c, Api::GetReal, |inst| {
        inst.get_real(slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?)
    })
}

/// fmi2GetInteger.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    with_instance(c, Api::GetInteger, |inst| {
        inst.get_integer(slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?)
    })
}

/// fmi2GetBoolean.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    with_instance(c, Api::GetBoolean, |inst| {
        inst.get_boolean(slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?)
    })
}

/// fmi2GetString: there are no String variables.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    with_instance(c, Api::GetString, |inst| {
        slice_mut(value, nvr, "value")?;
        inst.strings(Api::GetString, slice(vr, nvr, "vr")?)
    })
}

/// fmi2SetReal: all values are checked before any is applied.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    with_instance(c, Api::SetReal, |inst| {
        inst.set_real(slice(vr, nvr, "vr")?, slice(value, nvr, "value")?)
    })
}

/// fmi2SetInteger: all values are checked before any is applied.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    with_instance(c, Api::SetInteger, |inst| {
        inst.set_integer(slice(vr, nvr, "vr")?, slice(value, nvr, "value")?)
    })
}

/// fmi2SetBoolean: all values are checked before any is applied.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    with_instance(c, Api::SetBoolean, |inst| {
        inst.set_boolean(slice(vr, nvr, "vr")?, slice(value, nvr, "value")?)
    })
}

/// fmi2SetString: there are no String variables.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    with_instance(c, Api::SetString, |inst| {
        slice(value, nvr, "value")?;
        inst.strings(Api::SetString, slice(vr, nvr, "vr")?)
    })
}

// ---------------------------------------------------------------------------------------------
// FMU state.

/// fmi2GetFMUstate: a new state, or the given one overwritten.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    with_instance(c, Api::GetFMUstate, |inst| {
        let slot = out(FMUstate, "FMUstate")?;
        let state = inst.get_fmu_state()?;
        if slot.is_null() {
            *slot = new_state(state);
        } else {
            saved(*slot)?.state = state;
        }
        Ok(Status::Ok)
    })
}

/// fmi2SetFMUstate.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    with_instance(c, Api::SetFMUstate, |inst| {
        inst.set_fmu_state(&saved(FMUstate)?.state)
    })
}

/// fmi2FreeFMUstate: frees `*FMUstate` and sets it to NULL (NULL is ignored).
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    with_instance(c, Api::FreeFMUstate, |inst| {
        inst.free_fmu_state()?;
        let Some(slot) = FMUstate.as_mut() else {
            return Ok(Status::Ok);
        };
        if slot.is_null() {
            return Ok(Status::Ok);
        }
        let st = saved(*slot)?;
        st.tag = 0;
        drop(Box::from_raw(st as *mut SavedState));
        *slot = ptr::null_mut();
        Ok(Status::Ok)
    })
}

/// fmi2SerializedFMUstateSize.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    with_instance(c, Api::SerializedFMUstateSize, |inst| {
        let size = out(size, "size")?;
        *size = inst
            .serialize_fmu_state(Api::SerializedFMUstateSize, &saved(FMUstate)?.state)?
            .len();
        Ok(Status::Ok)
    })
}

/// fmi2SerializeFMUstate: writes the state into `serializedState` (at least
/// fmi2SerializedFMUstateSize bytes).
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    with_instance(c, Api::SerializeFMUstate, |inst| {
        let bytes = inst.serialize_fmu_state(Api::SerializeFMUstate, &saved(FMUstate)?.state)?;
        if size < bytes.len() {
            return Err(FmiError::Invalid(format!(
                "buffer of {size} bytes is too small: {} needed",
                bytes.len()
            )));
        }
        let buffer = slice_mut(serializedState as *mut u8, bytes.len(), "serializedState")?;
        buffer.copy_from_slice(&bytes);
        Ok(Status::Ok)
    })
}

/// fmi2DeSerializeFMUstate: validates the bytes and returns a new state in `*FMUstate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    with_instance(c, Api::DeSerializeFMUstate, |inst| {
        let slot = out(FMUstate, "FMUstate")?;
        let bytes = slice(serializedState as *const u8, size, "serializedState")?;
        *slot = new_state(inst.deserialize_fmu_state(bytes)?);
        Ok(Status::Ok)
    })
}

// ---------------------------------------------------------------------------------------------
// Derivatives.

/// fmi2SetRealInputDerivatives: first derivatives of inputs.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    with_instance(c, Api::SetRealInputDerivatives, |inst| {
        inst.set_input_derivatives(
            slice(vr, nvr, "vr")?,
            slice(order, nvr, "order")?,
            slice(value, nvr, "value")?,
        )
    })
}

/// fmi2GetRealOutputDerivatives: first derivatives of Real outputs.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    with_instance(c, Api::GetRealOutputDerivatives, |inst| {
        inst.get_output_derivatives(
            slice(vr, nvr, "vr")?,
            slice(order, nvr, "order")?,
            slice_mut(value, nvr, "value")?,
        )
    })
}

// ---------------------------------------------------------------------------------------------
// Stepping and status.

/// fmi2DoStep: integrates to currentCommunicationPoint + communicationStepSize.
#[no_mangle]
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
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    with_instance(c, Api::CancelStep, |inst| inst.cancel_step())
}

/// fmi2GetStatus: fmi2DoStepStatus only (always fmi2OK).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: c_int,
    value: *mut fmi2Status,
) -> fmi2Status {
    with_instance(c, Api::GetStatus, |inst| {
        let value = out(value, "value")?;
        *value = to_c(inst.status(s)?);
        Ok(Status::Ok)
    })
}

/// fmi2GetRealStatus: fmi2LastSuccessfulTime.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: c_int,
    value: *mut fmi2Real,
) -> fmi2Status {
    with_instance(c, Api::GetRealStatus, |inst| {
        let value = out(value, "value")?;
        *value = inst.real_status(s)?;
        Ok(Status::Ok)
    })
}

/// fmi2GetIntegerStatus: none available (error).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: c_int,
    value: *mut fmi2Integer,
) -> fmi2Status {
    with_instance(c, Api::GetIntegerStatus, |inst| {
        out(value, "value")?;
        inst.no_status(Api::GetIntegerStatus, s)
    })
}

/// fmi2GetBooleanStatus: fmi2Terminated (always false).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: c_int,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    with_instance(c, Api::GetBooleanStatus, |inst| {
        let value = out(value, "value")?;
        *value = inst.boolean_status(s)? as fmi2Boolean;
        Ok(Status::Ok)
    })
}

/// fmi2GetStringStatus: none available (error).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: c_int,
    value: *mut fmi2String,
) -> fmi2Status {
    with_instance(c, Api::GetStringStatus, |inst| {
        out(value, "value")?;
        inst.no_status(Api::GetStringStatus, s)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::RefCell;
    use std::rc::Rc;

    struct Recorder(Rc<RefCell<Vec<(Status, String)>>>);

    impl Logger for Recorder {
        fn log(&self, status: Status, _category: &'static str, message: &str) {
            self.0.borrow_mut().push((status, message.to_string()));
        }
    }

    #[test]
    fn a_panic_becomes_fatal_and_is_logged_not_printed() {
        install_panic_hook();
        let messages = Rc::new(RefCell::new(Vec::new()));
        let instance: Box<dyn Component> =
            Box::new(crate::fmi::instance::Instance::<
                crate::fmus::ballscrew::BallScrewFmu,
            >::new(
                "p", Box::new(Recorder(messages.clone())), false
            ));
        let c = Box::into_raw(Box::new(Handle {
            tag: INSTANCE_TAG,
            instance,
        })) as fmi2Component;
        let status = with_instance(c, Api::DoStep, |_| panic!("boom in the model"));
        assert_eq!(status, fmi2Status::fmi2Fatal);
        let logged = messages.borrow().last().cloned().unwrap();
        assert_eq!(logged.0, Status::Fatal);
        assert!(
            logged.1.contains("fmi2DoStep: internal error")
                && logged.1.contains("boom in the model"),
            "{logged:?}"
        );
        // Everything but FreeInstance is refused from now on.
        assert_eq!(
            unsafe { fmi2EnterInitializationMode(c) },
            fmi2Status::fmi2Error
        );
        assert!(messages
            .borrow()
            .last()
            .unwrap()
            .1
            .contains("called in state Fatal"));
        unsafe { fmi2FreeInstance(c) };
    }
}
