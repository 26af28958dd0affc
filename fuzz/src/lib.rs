//! The harness the fuzz targets share: an FMU instance of any of the six models driven
//! through the exported C functions with a logger callback, and the invariants every call
//! must keep (no crash, no hang, no leak, no non-finite value behind fmi2OK).
#![allow(clippy::missing_safety_doc)]

use ballscrew::fmi::export::*;
use ballscrew::fmi::types::*;
use ballscrew::fmi::variables::{Causality, Kind, Variable};
use ballscrew::fmus::{
    axis_controller, ballscrew as bs, controller, drive, servo_motor, shaker, MODELS,
};
use std::ffi::{c_void, CStr, CString};
use std::ptr;

/// The six models, by identifier (the first four in the order the seed corpora were made
/// for: a seed's model byte keeps choosing the same model).
pub const IDENTIFIERS: [&str; 6] = [
    "BallScrew",
    "Shaker",
    "Controller",
    "BallScrewDrive",
    "ServoMotor",
    "FeedAxisController",
];

unsafe extern "C" fn logger(
    env: fmi2ComponentEnvironment,
    _name: fmi2String,
    _status: fmi2Status,
    category: fmi2String,
    message: fmi2String,
) {
    // Read both strings in full, as a host would (catches dangling or unterminated ones).
    let n = CStr::from_ptr(category).to_bytes().len() + CStr::from_ptr(message).to_bytes().len();
    let count = &mut *(env as *mut usize);
    *count = count.wrapping_add(n);
}

fn callback_logger() -> fmi2CallbackLogger {
    type Fixed = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
    );
    unsafe { std::mem::transmute::<Fixed, fmi2CallbackLogger>(logger) }
}

/// One variable as the harness sees it.
#[derive(Clone, Copy, Debug)]
pub struct Var {
    /// Value reference.
    pub vr: u32,
    /// Type.
    pub kind: Kind,
    /// Causality.
    pub causality: Causality,
    /// Input index, for inputs.
    pub input: Option<usize>,
}

fn vars_of<P: Default, O: Copy>(table: &[Variable<P, O>]) -> Vec<Var> {
    let mut inputs = 0;
    table
        .iter()
        .map(|v| {
            let input = (v.causality == Causality::Input).then(|| {
                inputs += 1;
                inputs - 1
            });
            Var {
                vr: v.vr,
                kind: v.kind(),
                causality: v.causality,
                input,
            }
        })
        .collect()
}

/// The variables of model `m` (index into [`IDENTIFIERS`]).
pub fn variables(m: usize) -> Vec<Var> {
    match m {
        0 => vars_of(&bs::VARIABLES),
        1 => vars_of(&shaker::VARIABLES),
        2 => vars_of(&controller::VARIABLES),
        3 => vars_of(&drive::VARIABLES),
        4 => vars_of(&servo_motor::VARIABLES),
        _ => vars_of(&axis_controller::VARIABLES),
    }
}

/// Whether the model's own input check accepts `value` for input `i` (the FMI instance layer
/// is to call it in fmi2SetReal; until then the harness does not send what it refuses).
pub fn input_ok(m: usize, i: usize, value: f64) -> bool {
    use ballscrew::fmi::model::FmuModel;
    match m {
        0 => <bs::BallScrewFmu as FmuModel>::check_input(i, value).is_ok(),
        1 => <shaker::ShakerFmu as FmuModel>::check_input(i, value).is_ok(),
        2 => <controller::ControllerFmu as FmuModel>::check_input(i, value).is_ok(),
        3 => <drive::DriveFmu as FmuModel>::check_input(i, value).is_ok(),
        4 => <servo_motor::ServoMotorFmu as FmuModel>::check_input(i, value).is_ok(),
        _ => <axis_controller::FeedAxisControllerFmu as FmuModel>::check_input(i, value).is_ok(),
    }
}

/// An instance with its logger, freed (with every FMU state it handed out) on drop.
pub struct Fmu {
    /// The component.
    pub c: fmi2Component,
    /// The model's index.
    pub model: usize,
    /// States obtained and not yet freed.
    pub states: Vec<fmi2FMUstate>,
    _log: Box<usize>,
    _functions: Box<fmi2CallbackFunctions>,
}

impl Fmu {
    /// Instantiates model `m` (co-simulation), logging on.
    pub fn new(m: usize) -> Fmu {
        Fmu::of_type(m, fmi2CoSimulation)
    }

    /// Instantiates model `m` for `fmu_type` (`fmi2CoSimulation` or `fmi2ModelExchange`),
    /// logging on.
    pub fn of_type(m: usize, fmu_type: std::ffi::c_int) -> Fmu {
        let mut log = Box::new(0usize);
        let functions = Box::new(fmi2CallbackFunctions {
            logger: Some(callback_logger()),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: &mut *log as *mut usize as *mut c_void,
        });
        let entry = MODELS
            .iter()
            .find(|e| e.identifier == IDENTIFIERS[m])
            .expect("registered");
        let name = CString::new("fuzz").unwrap();
        let guid = CString::new((entry.guid)()).unwrap();
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                fmu_type,
                guid.as_ptr(),
                ptr::null(),
                &*functions,
                fmi2False,
                fmi2True,
            )
        };
        assert!(!c.is_null(), "instantiation of {} failed", IDENTIFIERS[m]);
        Fmu {
            c,
            model: m,
            states: Vec::new(),
            _log: log,
            _functions: functions,
        }
    }

    /// fmi2DeSerializeFMUstate, then (if it was accepted) fmi2SetFMUstate and a read of every
    /// Real; returns whether the state was accepted.
    pub fn restore(&mut self, bytes: &[u8]) -> bool {
        let mut s: fmi2FMUstate = ptr::null_mut();
        let st = unsafe {
            fmi2DeSerializeFMUstate(
                self.c,
                bytes.as_ptr() as *const fmi2Byte,
                bytes.len(),
                &mut s,
            )
        };
        if st != fmi2Status::fmi2OK {
            assert!(s.is_null() || st == fmi2Status::fmi2Warning);
            if !s.is_null() {
                self.states.push(s);
            }
            return false;
        }
        self.states.push(s);
        let st = unsafe { fmi2SetFMUstate(self.c, s) };
        assert_eq!(
            st,
            fmi2Status::fmi2OK,
            "a deserialized state must be settable"
        );
        self.check_reals();
        true
    }

    /// Reads every Real variable; if the call says OK, every value must be finite.
    pub fn check_reals(&self) {
        let vrs: Vec<u32> = variables(self.model)
            .iter()
            .filter(|v| v.kind == Kind::Real)
            .map(|v| v.vr)
            .collect();
        let mut out = vec![0.0; vrs.len()];
        let st = unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        if st == fmi2Status::fmi2OK {
            for (vr, v) in vrs.iter().zip(&out) {
                assert!(
                    v.is_finite(),
                    "{}: value reference {vr} = {v} with fmi2OK",
                    IDENTIFIERS[self.model]
                );
            }
        }
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        for mut s in self.states.drain(..) {
            unsafe {
                fmi2FreeFMUstate(self.c, &mut s);
            }
        }
        unsafe { fmi2FreeInstance(self.c) }
    }
}

/// Reads the fuzz input as a stream of small decisions.
pub struct Bytes<'a>(pub &'a [u8]);

impl Bytes<'_> {
    /// The next byte (0 when the input is used up).
    pub fn u8(&mut self) -> u8 {
        match self.0.split_first() {
            Some((&b, rest)) => {
                self.0 = rest;
                b
            }
            None => 0,
        }
    }
    /// Whether input is left.
    pub fn more(&self) -> bool {
        !self.0.is_empty()
    }
    /// A u32 from 4 bytes.
    pub fn u32(&mut self) -> u32 {
        u32::from_le_bytes([self.u8(), self.u8(), self.u8(), self.u8()])
    }
    /// A real: one of the extreme values a hostile host sends, or raw bits.
    pub fn real(&mut self) -> f64 {
        const SPECIAL: [f64; 24] = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            1e-300,
            -1e-300,
            1e300,
            -1e300,
            1e308,
            -1e308,
            f64::MAX,
            f64::MIN,
            f64::MIN_POSITIVE,
            5e-324,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            1e-4,
            1e-3,
            0.5,
            100.0,
            1e6,
            1e12,
            i32::MAX as f64,
        ];
        let b = self.u8();
        if (b as usize) < SPECIAL.len() * 8 {
            SPECIAL[b as usize % SPECIAL.len()]
        } else {
            let mut x = [0u8; 8];
            x.iter_mut().for_each(|v| *v = self.u8());
            f64::from_le_bytes(x)
        }
    }
    /// An integer: small values, the extremes, or raw bits.
    pub fn int(&mut self) -> i32 {
        match self.u8() % 8 {
            0 => i32::MAX,
            1 => i32::MIN,
            2 => -1,
            3..=5 => (self.u8() % 8) as i32,
            _ => self.u32() as i32,
        }
    }
}

/// Every Real value reference of model `m` and one that no model has.
pub fn pick_var(m: usize, b: &mut Bytes) -> Var {
    let vars = variables(m);
    let k = b.u8() as usize;
    if k == 255 {
        return Var {
            vr: b.u32(),
            kind: Kind::Real,
            causality: Causality::Parameter,
            input: None,
        };
    }
    vars[k % vars.len()]
}
