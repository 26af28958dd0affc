//! A small harness for the FMI tests: an instance driven through the exported C functions,
//! with a logger that records every message.
#![allow(dead_code)]

use ballscrew::fmi::export::*;
use ballscrew::fmi::export_me::fmi2EventInfo;
use ballscrew::fmi::types::*;
use ballscrew::fmi::variables::{Causality, Kind};
use ballscrew::fmus::ballscrew::{by_name, VARIABLES};
use std::ffi::{c_void, CStr, CString};
use std::ptr;
use std::sync::Mutex;

/// Messages received by the logger: status, category, message.
#[derive(Default)]
pub struct Log(pub Mutex<Vec<(fmi2Status, String, String)>>);

unsafe extern "C" fn record(
    env: fmi2ComponentEnvironment,
    _name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    message: fmi2String,
) {
    let log = &*(env as *const Log);
    let text = |p: fmi2String| CStr::from_ptr(p).to_string_lossy().into_owned();
    log.0
        .lock()
        .unwrap()
        .push((status, text(category), text(message)));
}

/// The recording logger as the (variadic) FMI logger type; it reads only the fixed arguments.
pub fn logger() -> fmi2CallbackLogger {
    type Fixed = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
    );
    unsafe { std::mem::transmute::<Fixed, fmi2CallbackLogger>(record) }
}

pub fn callbacks(log: &Log) -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: Some(logger()),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: log as *const Log as *mut c_void,
    }
}

/// Instantiates with this GUID and type; returns the component (maybe NULL) and its log.
pub fn instantiate(guid: &str, fmu_type: i32) -> (fmi2Component, Box<Log>) {
    let log = Box::new(Log::default());
    let functions = callbacks(&log);
    let name = CString::new("test").unwrap();
    let guid = CString::new(guid).unwrap();
    let c = unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            fmu_type,
            guid.as_ptr(),
            ptr::null(),
            &functions,
            fmi2False,
            fmi2True,
        )
    };
    (c, log)
}

pub const OK: fmi2Status = fmi2Status::fmi2OK;
pub const ERROR: fmi2Status = fmi2Status::fmi2Error;

/// Value reference of a variable, by name.
pub fn vr(name: &str) -> u32 {
    by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

/// Names of all Real outputs.
pub fn real_outputs() -> Vec<&'static str> {
    VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output && v.kind() == Kind::Real)
        .map(|v| v.name)
        .collect()
}

/// One instance, freed on drop.
pub struct Fmu {
    pub c: fmi2Component,
    pub log: Box<Log>,
}

impl Fmu {
    pub fn new() -> Self {
        let (c, log) = instantiate(ballscrew::fmus::guid(), fmi2CoSimulation);
        assert!(
            !c.is_null(),
            "instantiate failed: {:?}",
            log.0.lock().unwrap()
        );
        Fmu { c, log }
    }

    pub fn messages(&self) -> Vec<String> {
        self.log
            .0
            .lock()
            .unwrap()
            .iter()
            .map(|m| m.2.clone())
            .collect()
    }

    pub fn entries(&self) -> Vec<(fmi2Status, String, String)> {
        self.log.0.lock().unwrap().clone()
    }

    pub fn clear_log(&self) {
        self.log.0.lock().unwrap().clear();
    }

    /// True if some message contains all the fragments.
    pub fn logged(&self, fragments: &[&str]) -> bool {
        self.messages()
            .iter()
            .any(|m| fragments.iter().all(|f| m.contains(f)))
    }

    pub fn setup(&self, start: f64, stop: Option<f64>) -> fmi2Status {
        unsafe {
            fmi2SetupExperiment(
                self.c,
                fmi2False,
                0.0,
                start,
                stop.is_some() as i32,
                stop.unwrap_or(0.0),
            )
        }
    }

    pub fn enter(&self) -> fmi2Status {
        unsafe { fmi2EnterInitializationMode(self.c) }
    }

    pub fn exit(&self) -> fmi2Status {
        unsafe { fmi2ExitInitializationMode(self.c) }
    }

    /// Setup at t = 0 (no stop time), enter and exit initialization mode, all OK.
    pub fn init(&self) {
        assert_eq!(self.setup(0.0, None), OK);
        assert_eq!(self.enter(), OK);
        assert_eq!(self.exit(), OK, "{:?}", self.messages());
    }

    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { fmi2DoStep(self.c, t, h, fmi2True) }
    }

    pub fn set_reals(&self, values: &[(&str, f64)]) -> fmi2Status {
        let vrs: Vec<u32> = values.iter().map(|(n, _)| vr(n)).collect();
        let vals: Vec<f64> = values.iter().map(|(_, v)| *v).collect();
        unsafe { fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), vals.as_ptr()) }
    }

    pub fn set_real(&self, name: &str, value: f64) -> fmi2Status {
        self.set_reals(&[(name, value)])
    }

    pub fn set_integer(&self, name: &str, value: i32) -> fmi2Status {
        unsafe { fmi2SetInteger(self.c, &vr(name), 1, &value) }
    }

    pub fn set_boolean(&self, name: &str, value: bool) -> fmi2Status {
        unsafe { fmi2SetBoolean(self.c, &vr(name), 1, &(value as i32)) }
    }

    pub fn try_reals(&self, names: &[&str]) -> (fmi2Status, Vec<f64>) {
        let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
        let mut out = vec![f64::NAN; names.len()];
        let status = unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (status, out)
    }

    pub fn reals(&self, names: &[&str]) -> Vec<f64> {
        let (status, out) = self.try_reals(names);
        assert_eq!(status, OK, "{:?}", self.messages());
        out
    }

    pub fn real(&self, name: &str) -> f64 {
        self.reals(&[name])[0]
    }

    pub fn integer(&self, name: &str) -> i32 {
        let mut v = -1;
        assert_eq!(unsafe { fmi2GetInteger(self.c, &vr(name), 1, &mut v) }, OK);
        v
    }

    pub fn boolean(&self, name: &str) -> bool {
        let mut v = -1;
        assert_eq!(unsafe { fmi2GetBoolean(self.c, &vr(name), 1, &mut v) }, OK);
        v != 0
    }

    pub fn last_successful_time(&self) -> f64 {
        let mut t = f64::NAN;
        assert_eq!(
            unsafe { fmi2GetRealStatus(self.c, fmi2LastSuccessfulTime, &mut t) },
            OK
        );
        t
    }

    pub fn get_state(&self) -> fmi2FMUstate {
        let mut s: fmi2FMUstate = ptr::null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(self.c, &mut s) }, OK);
        assert!(!s.is_null());
        s
    }

    pub fn free_state(&self, mut s: fmi2FMUstate) {
        assert_eq!(unsafe { fmi2FreeFMUstate(self.c, &mut s) }, OK);
        assert!(s.is_null());
    }

    pub fn serialize(&self, s: fmi2FMUstate) -> Vec<u8> {
        let mut size = 0usize;
        assert_eq!(
            unsafe { fmi2SerializedFMUstateSize(self.c, s, &mut size) },
            OK
        );
        let mut bytes = vec![0u8; size];
        assert_eq!(
            unsafe { fmi2SerializeFMUstate(self.c, s, bytes.as_mut_ptr() as *mut fmi2Byte, size) },
            OK
        );
        bytes
    }

    pub fn deserialize(&self, bytes: &[u8]) -> (fmi2Status, fmi2FMUstate) {
        let mut s: fmi2FMUstate = ptr::null_mut();
        let status = unsafe {
            fmi2DeSerializeFMUstate(
                self.c,
                bytes.as_ptr() as *const fmi2Byte,
                bytes.len(),
                &mut s,
            )
        };
        (status, s)
    }

    /// `n` steps of `h` from `t0`, returning all Real outputs after each step (bit patterns).
    pub fn run(&self, t0: f64, h: f64, n: usize) -> Vec<Vec<u64>> {
        let outputs = real_outputs();
        (0..n)
            .map(|k| {
                assert_eq!(self.step(t0 + k as f64 * h, h), OK, "{:?}", self.messages());
                self.reals(&outputs).iter().map(|v| v.to_bits()).collect()
            })
            .collect()
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) }
    }
}

/// An `fmi2EventInfo` filled with values no FMU writes (7), so a test sees that every field was
/// set.
pub fn event_info() -> fmi2EventInfo {
    fmi2EventInfo {
        newDiscreteStatesNeeded: 7,
        terminateSimulation: 7,
        nominalsOfContinuousStatesChanged: 7,
        valuesOfContinuousStatesChanged: 7,
        nextEventTimeDefined: 7,
        nextEventTime: 7.0,
    }
}
