//! The FMI 2.0 Model Exchange C API and fmi2GetDirectionalDerivative (both interfaces).
//!
//! The same short shims as in [`super::export`]: the panic boundary and the instance check
//! ([`with_instance`]), the pointer checks, one call of a safe [`ModelExchange`](super::instance::ModelExchange) method. The
//! state machine, the checks and the messages live in `instance::me`.
#![allow(non_snake_case, clippy::missing_safety_doc)]
#![allow(unsafe_code)]
#![deny(unsafe_op_in_unsafe_fn)]

use super::export::with_instance;
use super::export_boundary::{out, slice, slice_mut};
use super::instance::{Api, EventInfo};
use super::types::*;

/// `fmi2EventInfo` of fmi2FunctionTypes.h.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct fmi2EventInfo {
    /// Another fmi2NewDiscreteStates is needed.
    pub newDiscreteStatesNeeded: fmi2Boolean,
    /// The FMU asks to end the simulation.
    pub terminateSimulation: fmi2Boolean,
    /// The nominals of the states changed.
    pub nominalsOfContinuousStatesChanged: fmi2Boolean,
    /// The values of the states changed.
    pub valuesOfContinuousStatesChanged: fmi2Boolean,
    /// `nextEventTime` is defined.
    pub nextEventTimeDefined: fmi2Boolean,
    /// The next time event (s).
    pub nextEventTime: fmi2Real,
}

fn boolean(b: bool) -> fmi2Boolean {
    if b {
        fmi2True
    } else {
        fmi2False
    }
}

/// fmi2SetTime.
pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    with_instance(c, Api::SetTime, |inst| inst.set_time(time))
}

/// fmi2SetContinuousStates: all nx states at once.
pub unsafe extern "C" fn fmi2SetContinuousStates(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    with_instance(c, Api::SetContinuousStates, |inst| {
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let x = unsafe { slice(x, nx, "x") }?;
        inst.set_continuous_states(x)
    })
}

/// fmi2GetContinuousStates.
pub unsafe extern "C" fn fmi2GetContinuousStates(
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    with_instance(c, Api::GetContinuousStates, |inst| {
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let x = unsafe { slice_mut(x, nx, "x") }?;
        inst.get_continuous_states(x)
    })
}

/// fmi2GetDerivatives.
pub unsafe extern "C" fn fmi2GetDerivatives(
    c: fmi2Component,
    derivatives: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    with_instance(c, Api::GetDerivatives, |inst| {
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let dx = unsafe { slice_mut(derivatives, nx, "derivatives") }?;
        inst.get_derivatives(dx)
    })
}

/// fmi2GetNominalsOfContinuousStates.
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: fmi2Component,
    x_nominal: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    with_instance(c, Api::GetNominalsOfContinuousStates, |inst| {
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let x = unsafe { slice_mut(x_nominal, nx, "x_nominal") }?;
        inst.get_nominals(x)
    })
}

/// fmi2GetEventIndicators: there are none (ni must be 0).
pub unsafe extern "C" fn fmi2GetEventIndicators(
    c: fmi2Component,
    eventIndicators: *mut fmi2Real,
    ni: usize,
) -> fmi2Status {
    with_instance(c, Api::GetEventIndicators, |inst| {
        // SAFETY: the importer passes ni writable values (FMI contract); NULL is refused.
        unsafe { slice_mut(eventIndicators, ni, "eventIndicators") }?;
        inst.get_event_indicators(ni)
    })
}

/// fmi2EnterEventMode.
pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
    with_instance(c, Api::EnterEventMode, |inst| inst.enter_event_mode())
}

/// fmi2NewDiscreteStates: nothing is ever pending (no discrete states, no time events).
pub unsafe extern "C" fn fmi2NewDiscreteStates(
    c: fmi2Component,
    eventInfo: *mut fmi2EventInfo,
) -> fmi2Status {
    with_instance(c, Api::NewDiscreteStates, |inst| {
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let slot = unsafe { out(eventInfo, "fmi2eventInfo") }?;
        let mut info = EventInfo::default();
        let status = inst.new_discrete_states(&mut info)?;
        *slot = fmi2EventInfo {
            newDiscreteStatesNeeded: boolean(info.new_discrete_states_needed),
            terminateSimulation: boolean(info.terminate_simulation),
            nominalsOfContinuousStatesChanged: boolean(info.nominals_of_continuous_states_changed),
            valuesOfContinuousStatesChanged: boolean(info.values_of_continuous_states_changed),
            nextEventTimeDefined: boolean(info.next_event_time.is_some()),
            nextEventTime: info.next_event_time.unwrap_or(0.0),
        };
        Ok(status)
    })
}

/// fmi2EnterContinuousTimeMode.
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
    with_instance(c, Api::EnterContinuousTimeMode, |inst| {
        inst.enter_continuous_time_mode()
    })
}

/// fmi2CompletedIntegratorStep: never asks for an event or for termination.
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: fmi2Component,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    enterEventMode: *mut fmi2Boolean,
    terminateSimulation: *mut fmi2Boolean,
) -> fmi2Status {
    with_instance(c, Api::CompletedIntegratorStep, |inst| {
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let (enter, terminate) = unsafe {
            (
                out(enterEventMode, "enterEventMode")?,
                out(terminateSimulation, "terminateSimulation")?,
            )
        };
        let (status, e, t) = inst.completed_integrator_step()?;
        *enter = boolean(e);
        *terminate = boolean(t);
        Ok(status)
    })
}

/// fmi2GetDirectionalDerivative: dvUnknown = (∂unknowns/∂knowns)·dvKnown from the model's
/// analytic Jacobian. Model Exchange: unknowns are state derivatives and outputs, knowns
/// states and inputs; co-simulation: outputs with respect to inputs.
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    with_instance(c, Api::GetDirectionalDerivative, |inst| {
        // SAFETY: the importer's arguments, by the FMI contract (see `export_boundary`).
        let (unknowns, knowns, seed, result) = unsafe {
            (
                slice(vUnknown_ref, nUnknown, "vUnknown_ref")?,
                slice(vKnown_ref, nKnown, "vKnown_ref")?,
                slice(dvKnown, nKnown, "dvKnown")?,
                slice_mut(dvUnknown, nUnknown, "dvUnknown")?,
            )
        };
        inst.get_directional_derivative(unknowns, knowns, seed, result)
    })
}
