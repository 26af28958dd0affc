//! Random FMI 3.0 call sequences on all six models, co-simulation or Model Exchange, through
//! the exported fmi3* functions with a logger callback: every call in any phase with any
//! arguments, including Configuration Mode with any `N_balls`, the per-ball arrays with wrong
//! sizes, event updates, directional and adjoint derivatives and corrupted FMU states.
//! Invariants: no crash or abort, every call returns promptly, nothing leaks, and nothing read
//! with fmi3OK is NaN or infinite.
#![no_main]

use ballscrew::fmi::export3::*;
use ballscrew::fmi::variables::Causality;
use ballscrew::fmus::fmi3::{model3, N_BALLS_VR};
use ballscrew_fuzz::{input_ok, pick_var, Bytes, IDENTIFIERS};
use libfuzzer_sys::fuzz_target;
use std::ffi::{c_char, c_void, CStr, CString};
use std::ptr;

const MAX_CALLS: usize = 200;
/// Most steps and event updates (each bounded by the models' budgets of about 0.1 s).
const MAX_WORK: usize = 8;
const OK: fmi3Status = fmi3Status::fmi3OK;

unsafe extern "C" fn log_message(
    env: *mut c_void,
    _status: fmi3Status,
    category: *const c_char,
    message: *const c_char,
) {
    // Read both strings in full, as a host would.
    let n = CStr::from_ptr(category).to_bytes().len() + CStr::from_ptr(message).to_bytes().len();
    let count = &mut *(env as *mut usize);
    *count = count.wrapping_add(n);
}

/// A value reference: the model's variables, the arrays, `time`, or any number.
fn pick_vr(m: usize, b: &mut Bytes) -> (u32, Option<Causality>, Option<usize>) {
    match b.u8() % 8 {
        0 => (100 + (b.u8() % 2) as u32, None, None),
        1 => (
            [999_999, N_BALLS_VR, b.u32()][(b.u8() % 3) as usize],
            None,
            None,
        ),
        _ => {
            let v = pick_var(m, b);
            (v.vr, Some(v.causality), v.input)
        }
    }
}

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes(data);
    let m = b.u8() as usize % IDENTIFIERS.len();
    let me = b.u8() & 1 == 1;
    let mut log = Box::new(0usize);
    let env = &mut *log as *mut usize as *mut c_void;
    let name = CString::new("fuzz").unwrap();
    let token = CString::new((model3(IDENTIFIERS[m]).unwrap().entry.guid)()).unwrap();
    let c = unsafe {
        if me {
            fmi3InstantiateModelExchange(
                name.as_ptr(),
                token.as_ptr(),
                ptr::null(),
                false,
                true,
                env,
                Some(log_message),
            )
        } else {
            fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                ptr::null(),
                false,
                true,
                false,
                false,
                ptr::null(),
                0,
                env,
                Some(log_message),
                ptr::null(),
            )
        }
    };
    assert!(!c.is_null(), "{} refused", IDENTIFIERS[m]);
    let mut states: Vec<fmi3FMUState> = Vec::new();
    let mut buffer = vec![0.0f64; 4096];
    let (mut work, mut t) = (0, 0.0);
    for _ in 0..MAX_CALLS {
        if !b.more() {
            break;
        }
        // Sizes the host claims: usually right for small requests, sometimes anything.
        let n = if b.u8() & 7 == 0 {
            b.u8() as usize * 16
        } else {
            (b.u8() % 12) as usize
        };
        let n = n.min(buffer.len());
        unsafe {
            match b.u8() % 18 {
                0 => {
                    let (tol, start) = (b.real(), b.real());
                    fmi3EnterInitializationMode(c, b.u8() & 1 == 1, tol, start, false, 0.0);
                }
                1 => {
                    fmi3ExitInitializationMode(c);
                }
                2 => {
                    fmi3EnterConfigurationMode(c);
                    let k = b.int() as u64;
                    fmi3SetUInt64(c, &N_BALLS_VR, 1, &k, 1);
                    fmi3ExitConfigurationMode(c);
                }
                3 => {
                    let (vr, causality, input) = pick_vr(m, &mut b);
                    let x = b.real();
                    if causality == Some(Causality::Input) && !input_ok(m, input.unwrap(), x) {
                        continue;
                    }
                    buffer[..n].fill(x);
                    fmi3SetFloat64(c, &vr, 1, buffer.as_ptr(), n);
                }
                4 | 5 => {
                    let (vr, _, _) = pick_vr(m, &mut b);
                    if fmi3GetFloat64(c, &vr, 1, buffer.as_mut_ptr(), n) == OK {
                        assert!(buffer[..n].iter().all(|v| v.is_finite()), "vr {vr}");
                    }
                }
                6 => {
                    if work >= MAX_WORK {
                        continue;
                    }
                    work += 1;
                    let h = match b.u8() % 4 {
                        0 => b.real(),
                        1 => 1e-3,
                        _ => 1e-4,
                    };
                    let (mut ev, mut term, mut early, mut last) = (false, false, false, 0.0);
                    if fmi3DoStep(c, t, h, true, &mut ev, &mut term, &mut early, &mut last) == OK {
                        t += h;
                    }
                }
                7 => {
                    t += (b.u8() as f64 + 1.0) * 1e-6;
                    fmi3SetTime(c, if b.u8() & 15 == 0 { b.real() } else { t });
                }
                8 => {
                    if fmi3GetContinuousStates(c, buffer.as_mut_ptr(), n) == OK {
                        assert!(buffer[..n].iter().all(|v| v.is_finite()));
                    }
                    if b.u8() & 1 == 0 && n > 0 {
                        buffer[b.u8() as usize % n] = b.real();
                    }
                    fmi3SetContinuousStates(c, buffer.as_ptr(), n);
                }
                9 => {
                    if fmi3GetContinuousStateDerivatives(c, buffer.as_mut_ptr(), n) == OK {
                        assert!(buffer[..n].iter().all(|v| v.is_finite()));
                    }
                    fmi3GetNominalsOfContinuousStates(c, buffer.as_mut_ptr(), n);
                    fmi3GetEventIndicators(c, buffer.as_mut_ptr(), n);
                }
                10 => {
                    fmi3EnterEventMode(c);
                }
                11 => {
                    if work >= MAX_WORK {
                        continue;
                    }
                    work += 1;
                    let (mut a, mut b2, mut c2, mut d, mut defined) =
                        (false, false, false, false, false);
                    let mut next = 0.0;
                    if fmi3UpdateDiscreteStates(
                        c,
                        &mut a,
                        &mut b2,
                        &mut c2,
                        &mut d,
                        &mut defined,
                        &mut next,
                    ) == OK
                        && defined
                    {
                        assert!(next.is_finite());
                    }
                }
                12 => {
                    fmi3EnterContinuousTimeMode(c);
                    let (mut enter, mut term) = (false, false);
                    fmi3CompletedIntegratorStep(c, true, &mut enter, &mut term);
                }
                13 => {
                    let (unknown, _, _) = pick_vr(m, &mut b);
                    let (known, _, _) = pick_vr(m, &mut b);
                    let seed = b.real();
                    let mut out = 0.0;
                    let adjoint = b.u8() & 1 == 1;
                    let f = if adjoint {
                        fmi3GetAdjointDerivative
                    } else {
                        fmi3GetDirectionalDerivative
                    };
                    if f(c, &unknown, 1, &known, 1, &seed, 1, &mut out, 1) == OK {
                        assert!(out.is_finite(), "{out}");
                    }
                }
                14 => {
                    let mut s: fmi3FMUState = ptr::null_mut();
                    if fmi3GetFMUState(c, &mut s) == OK && !s.is_null() {
                        states.push(s);
                    }
                }
                15 => {
                    if !states.is_empty() {
                        let k = b.u8() as usize % states.len();
                        if b.u8() & 1 == 0 {
                            fmi3SetFMUState(c, states[k]);
                        } else {
                            let mut s = states.swap_remove(k);
                            fmi3FreeFMUState(c, &mut s);
                        }
                    }
                }
                16 => {
                    // Serialize a state, flip one byte (or none), read it back and set it.
                    let mut s: fmi3FMUState = ptr::null_mut();
                    if fmi3GetFMUState(c, &mut s) != OK || s.is_null() {
                        continue;
                    }
                    let mut size = 0;
                    fmi3SerializedFMUStateSize(c, s, &mut size);
                    let mut bytes = vec![0u8; size];
                    fmi3SerializeFMUState(c, s, bytes.as_mut_ptr(), size);
                    fmi3FreeFMUState(c, &mut s);
                    let (at, x) = (b.u32() as usize, b.u8());
                    if !bytes.is_empty() && x != 0 {
                        let k = at % bytes.len();
                        bytes[k] ^= x;
                    }
                    let mut back: fmi3FMUState = ptr::null_mut();
                    if fmi3DeserializeFMUState(c, bytes.as_ptr(), bytes.len(), &mut back) == OK {
                        fmi3SetFMUState(c, back);
                        states.push(back);
                    }
                }
                _ => match b.u8() % 3 {
                    0 => {
                        fmi3Terminate(c);
                    }
                    1 => {
                        fmi3Reset(c);
                        t = 0.0;
                    }
                    _ => {
                        fmi3EnterStepMode(c);
                    }
                },
            }
        }
    }
    unsafe {
        for mut s in states.drain(..) {
            fmi3FreeFMUState(c, &mut s);
        }
        fmi3FreeInstance(c);
    }
    drop(log);
});
