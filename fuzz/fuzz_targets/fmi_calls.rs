//! Random fmi2 call sequences on all six models, through the exported C functions with a
//! logger callback: every call in any phase with any arguments (extreme reals, unknown value
//! references, NULL-free but nonsensical sizes). Invariants: no crash or abort, every call
//! returns promptly (libFuzzer's -timeout), nothing leaks (-detect_leaks=1), and no Real read
//! with fmi2OK is NaN or infinite.
#![no_main]

use ballscrew::fmi::export::*;
use ballscrew::fmi::types::*;
use ballscrew::fmi::variables::{Causality, Kind};
use ballscrew_fuzz::{input_ok, pick_var, Bytes, Fmu, IDENTIFIERS};
use libfuzzer_sys::fuzz_target;
use std::ptr;

/// Most calls decoded from one input, and most fmi2DoStep calls among them (each is bounded
/// by the models' work budgets of about 0.1 s).
const MAX_CALLS: usize = 200;
const MAX_STEPS: usize = 8;

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes(data);
    let m = b.u8() as usize % IDENTIFIERS.len();
    let mut fmu = Fmu::new(m);
    let c = fmu.c;
    let mut steps = 0;
    for _ in 0..MAX_CALLS {
        if !b.more() {
            break;
        }
        unsafe {
            match b.u8() % 20 {
                0 => {
                    let (tol_on, tol, start, stop_on, stop) =
                        (b.u8() & 1, b.real(), b.real(), b.u8() & 1, b.real());
                    fmi2SetupExperiment(c, tol_on as i32, tol, start, stop_on as i32, stop);
                }
                1 => {
                    fmi2EnterInitializationMode(c);
                }
                2 => {
                    fmi2ExitInitializationMode(c);
                }
                3 | 4 | 5 => {
                    // SetReal of up to 3 variables at once.
                    let n = 1 + b.u8() as usize % 3;
                    let mut vrs = Vec::new();
                    let mut vals = Vec::new();
                    for _ in 0..n {
                        let v = pick_var(m, &mut b);
                        let x = b.real();
                        // Inputs the model refuses (FmuModel::check_input) are not sent: the
                        // FMI layer is to refuse them in fmi2SetReal (hand-off in the report).
                        if v.causality == Causality::Input && !input_ok(m, v.input.unwrap(), x) {
                            continue;
                        }
                        vrs.push(v.vr);
                        vals.push(x);
                    }
                    fmi2SetReal(c, vrs.as_ptr(), vrs.len(), vals.as_ptr());
                }
                6 => {
                    let v = pick_var(m, &mut b);
                    let x = b.int();
                    fmi2SetInteger(c, &v.vr, 1, &x);
                }
                7 => {
                    let v = pick_var(m, &mut b);
                    let x = b.int();
                    fmi2SetBoolean(c, &v.vr, 1, &x);
                }
                8 | 9 => fmu.check_reals(),
                10 => {
                    let v = pick_var(m, &mut b);
                    let mut x = 0;
                    match v.kind {
                        Kind::Boolean => fmi2GetBoolean(c, &v.vr, 1, &mut x),
                        _ => fmi2GetInteger(c, &v.vr, 1, &mut x),
                    };
                }
                11..=13 => {
                    if steps >= MAX_STEPS {
                        continue;
                    }
                    steps += 1;
                    let mut t = 0.0;
                    fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut t);
                    let current = if b.u8() & 7 == 0 { b.real() } else { t };
                    let h = match b.u8() % 4 {
                        0 => b.real(),
                        1 => 1e-3,
                        _ => 1e-4,
                    };
                    if fmi2DoStep(c, current, h, fmi2True) == fmi2Status::fmi2OK {
                        fmu.check_reals();
                    }
                }
                14 => {
                    let mut s: fmi2FMUstate = ptr::null_mut();
                    if fmi2GetFMUstate(c, &mut s) == fmi2Status::fmi2OK && !s.is_null() {
                        fmu.states.push(s);
                    }
                }
                15 => {
                    if !fmu.states.is_empty() {
                        let k = b.u8() as usize % fmu.states.len();
                        fmi2SetFMUstate(c, fmu.states[k]);
                    }
                }
                16 => {
                    if !fmu.states.is_empty() {
                        let k = b.u8() as usize % fmu.states.len();
                        let mut s = fmu.states.swap_remove(k);
                        fmi2FreeFMUstate(c, &mut s);
                    }
                }
                17 => {
                    // Serialize a state, flip one byte (or none), read it back.
                    let mut s: fmi2FMUstate = ptr::null_mut();
                    if fmi2GetFMUstate(c, &mut s) != fmi2Status::fmi2OK || s.is_null() {
                        continue;
                    }
                    let mut size = 0;
                    fmi2SerializedFMUstateSize(c, s, &mut size);
                    let mut bytes = vec![0u8; size];
                    fmi2SerializeFMUstate(c, s, bytes.as_mut_ptr() as *mut fmi2Byte, size);
                    fmi2FreeFMUstate(c, &mut s);
                    let (at, x) = (b.u32() as usize, b.u8());
                    if !bytes.is_empty() && x != 0 {
                        let k = at % bytes.len();
                        bytes[k] ^= x;
                    }
                    fmu.restore(&bytes);
                }
                18 => {
                    let v = pick_var(m, &mut b);
                    // Rates are sent as they come: the models check what they extrapolate to.
                    let (order, x) = (b.int(), b.real());
                    fmi2SetRealInputDerivatives(c, &v.vr, 1, &order, &x);
                    let mut out = 0.0;
                    let v = pick_var(m, &mut b);
                    let order = b.int();
                    fmi2GetRealOutputDerivatives(c, &v.vr, 1, &order, &mut out);
                }
                _ => match b.u8() % 3 {
                    0 => {
                        fmi2Terminate(c);
                    }
                    1 => {
                        fmi2Reset(c);
                    }
                    _ => {
                        let mut x = 0;
                        fmi2GetBooleanStatus(c, fmi2Terminated, &mut x);
                        let mut st = fmi2Status::fmi2OK;
                        fmi2GetStatus(c, b.int(), &mut st);
                    }
                },
            }
        }
    }
    drop(fmu);
});
