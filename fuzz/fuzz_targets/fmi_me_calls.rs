//! Random fmi2 Model Exchange call sequences on all six models, through the exported C
//! functions with a logger callback: every call in any phase with any arguments (extreme times
//! and states, wrong sizes, unknown value references in directional derivatives). Invariants:
//! no crash or abort, every call returns promptly (libFuzzer's -timeout), nothing leaks, and
//! nothing read with fmi2OK (states, derivatives, the next event time, any Real) is NaN or
//! infinite.
#![no_main]

use ballscrew::fmi::export::*;
use ballscrew::fmi::export_me::*;
use ballscrew::fmi::types::*;
use ballscrew::fmi::variables::Causality;
use ballscrew::fmus::MODELS;
use ballscrew_fuzz::{input_ok, pick_var, Bytes, Fmu, IDENTIFIERS};
use libfuzzer_sys::fuzz_target;
use std::ptr;

/// Most calls decoded from one input, and most event updates among them (the controller's is
/// bounded by its budget of 1e6 samples, about 0.1 s).
const MAX_CALLS: usize = 300;
const MAX_EVENTS: usize = 8;

const OK: fmi2Status = fmi2Status::fmi2OK;

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes(data);
    let m = b.u8() as usize % IDENTIFIERS.len();
    let mut fmu = Fmu::of_type(m, fmi2ModelExchange);
    let c = fmu.c;
    let entry = MODELS
        .iter()
        .find(|e| e.identifier == IDENTIFIERS[m])
        .expect("registered");
    // The model's own state count, and the count the host claims (sometimes wrong).
    let nx_model = match m {
        0 => ballscrew::fmus::ballscrew::N_ME,
        1 => 3,
        2 => 0,
        3 => ballscrew::fmus::drive::N_ME,
        4 => 1,
        _ => 0,
    };
    assert!(entry.model_exchange);
    let mut x = vec![0.0; 32];
    let mut events = 0;
    let mut time = 0.0;
    for _ in 0..MAX_CALLS {
        if !b.more() {
            break;
        }
        let nx = if b.u8() & 15 == 0 {
            (b.u8() % 16) as usize
        } else {
            nx_model
        };
        unsafe {
            match b.u8() % 16 {
                0 => {
                    let (tol_on, tol, start) = (b.u8() & 1, b.real(), b.real());
                    fmi2SetupExperiment(c, tol_on as i32, tol, start, 0, 0.0);
                }
                1 => {
                    fmi2EnterInitializationMode(c);
                }
                2 => {
                    fmi2ExitInitializationMode(c);
                }
                3 => {
                    fmi2SetTime(c, b.real());
                }
                4 => {
                    // A small step forward in time, as an integrator makes.
                    time += (b.u8() as f64 + 1.0) * 1e-6;
                    fmi2SetTime(c, time);
                }
                5 => {
                    if fmi2GetContinuousStates(c, x.as_mut_ptr(), nx) == OK {
                        assert!(x[..nx].iter().all(|v| v.is_finite()), "{x:?}");
                    }
                }
                6 => {
                    // The states read back, perturbed by one extreme value or not at all.
                    if b.u8() & 1 == 0 && nx > 0 {
                        let k = b.u8() as usize % nx;
                        x[k] = b.real();
                    }
                    fmi2SetContinuousStates(c, x.as_ptr(), nx);
                }
                7 => {
                    let mut dx = vec![0.0; 32];
                    if fmi2GetDerivatives(c, dx.as_mut_ptr(), nx) == OK {
                        assert!(dx[..nx].iter().all(|v| v.is_finite()), "{dx:?}");
                    }
                }
                8 => {
                    let mut nominal = vec![0.0; 32];
                    if fmi2GetNominalsOfContinuousStates(c, nominal.as_mut_ptr(), nx) == OK {
                        assert!(
                            nominal[..nx].iter().all(|v| v.is_finite() && *v > 0.0),
                            "{:?}",
                            &nominal[..nx]
                        );
                    }
                }
                9 => {
                    fmi2EnterEventMode(c);
                }
                10 => {
                    if events >= MAX_EVENTS {
                        continue;
                    }
                    events += 1;
                    let mut info = fmi2EventInfo {
                        newDiscreteStatesNeeded: 0,
                        terminateSimulation: 0,
                        nominalsOfContinuousStatesChanged: 0,
                        valuesOfContinuousStatesChanged: 0,
                        nextEventTimeDefined: 0,
                        nextEventTime: 0.0,
                    };
                    if fmi2NewDiscreteStates(c, &mut info) == OK
                        && info.nextEventTimeDefined == fmi2True
                    {
                        assert!(info.nextEventTime.is_finite(), "{info:?}");
                    }
                }
                11 => {
                    fmi2EnterContinuousTimeMode(c);
                }
                12 => {
                    let (mut enter, mut terminate) = (0, 0);
                    fmi2CompletedIntegratorStep(c, fmi2True, &mut enter, &mut terminate);
                }
                13 => {
                    // SetReal of an input or a parameter (inputs the model refuses are not
                    // sent, as in fmi_calls).
                    let v = pick_var(m, &mut b);
                    let value = b.real();
                    if v.causality == Causality::Input && !input_ok(m, v.input.unwrap(), value) {
                        continue;
                    }
                    fmi2SetReal(c, &v.vr, 1, &value);
                }
                14 => fmu.check_reals(),
                _ => {
                    // A directional derivative of any variable with respect to any other.
                    let (unknown, known) = (pick_var(m, &mut b), pick_var(m, &mut b));
                    let seed = b.real();
                    let mut out = 0.0;
                    if fmi2GetDirectionalDerivative(
                        c,
                        &unknown.vr,
                        1,
                        &known.vr,
                        1,
                        &seed,
                        &mut out,
                    ) == OK
                    {
                        assert!(out.is_finite(), "{out} for seed {seed}");
                    }
                    let mut s: fmi2FMUstate = ptr::null_mut();
                    if b.u8() & 3 == 0 && fmi2GetFMUstate(c, &mut s) == OK && !s.is_null() {
                        fmu.states.push(s);
                    }
                }
            }
        }
    }
    drop(fmu);
});
