//! The companion FMUs (Shaker, Controller) through the same exported C functions as the ball
//! screw, picked by their GUIDs: call order, NULL pointers, NaN inputs, state round trips bit
//! for bit, wrong GUIDs, committed model descriptions.

mod common;

use ballscrew::fmi::export::*;
use ballscrew::fmi::types::*;
use ballscrew::fmi::variables::find_by_name;
use ballscrew::fmus::{controller, shaker};
use ballscrew::fmus::{model, model_description_xml_for, MODELS};
use common::{event_info, instantiate, Log, ERROR, OK};
use std::ptr;

struct Companion {
    c: fmi2Component,
    log: Box<Log>,
    vr: fn(&str) -> u32,
}

fn shaker_vr(name: &str) -> u32 {
    find_by_name(&shaker::VARIABLES, name).unwrap().vr
}

fn controller_vr(name: &str) -> u32 {
    find_by_name(&controller::VARIABLES, name).unwrap().vr
}

impl Companion {
    fn new(identifier: &str) -> Self {
        let guid = (model(identifier).unwrap().guid)();
        let (c, log) = instantiate(guid, fmi2CoSimulation);
        assert!(!c.is_null(), "{:?}", log.0.lock().unwrap());
        let vr = if identifier == "Shaker" {
            shaker_vr
        } else {
            controller_vr
        };
        Companion { c, log, vr }
    }
    fn logged(&self, fragment: &str) -> bool {
        self.log
            .0
            .lock()
            .unwrap()
            .iter()
            .any(|m| m.2.contains(fragment))
    }
    fn init(&self) {
        unsafe {
            assert_eq!(fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(fmi2EnterInitializationMode(self.c), OK);
            assert_eq!(fmi2ExitInitializationMode(self.c), OK);
        }
    }
    fn set(&self, name: &str, v: f64) -> fmi2Status {
        unsafe { fmi2SetReal(self.c, &(self.vr)(name), 1, &v) }
    }
    fn get(&self, name: &str) -> f64 {
        let mut v = f64::NAN;
        assert_eq!(
            unsafe { fmi2GetReal(self.c, &(self.vr)(name), 1, &mut v) },
            OK
        );
        v
    }
    fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { fmi2DoStep(self.c, t, h, fmi2True) }
    }
    /// n steps of h from t0 with a driving input, recording the outputs.
    fn run(&self, t0: f64, h: f64, n: usize, drive: &str, outputs: &[&str]) -> Vec<f64> {
        let mut rec = Vec::new();
        for k in 0..n {
            let t = t0 + k as f64 * h;
            assert_eq!(
                self.set(
                    drive,
                    2.0 * (300.0 * t).sin() + 10.0 * (1.0 - (-50.0 * t).exp())
                ),
                OK
            );
            assert_eq!(self.step(t, h), OK, "{:?}", self.log.0.lock().unwrap());
            rec.extend(outputs.iter().map(|o| self.get(o)));
        }
        rec
    }
    fn serialize(&self) -> Vec<u8> {
        let mut s: fmi2FMUstate = ptr::null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(self.c, &mut s) }, OK);
        let mut size = 0;
        assert_eq!(
            unsafe { fmi2SerializedFMUstateSize(self.c, s, &mut size) },
            OK
        );
        let mut bytes = vec![0u8; size];
        assert_eq!(
            unsafe { fmi2SerializeFMUstate(self.c, s, bytes.as_mut_ptr() as *mut fmi2Byte, size) },
            OK
        );
        assert_eq!(unsafe { fmi2FreeFMUstate(self.c, &mut s) }, OK);
        bytes
    }
    fn restore(&self, bytes: &[u8]) -> fmi2Status {
        let mut s: fmi2FMUstate = ptr::null_mut();
        let st = unsafe {
            fmi2DeSerializeFMUstate(
                self.c,
                bytes.as_ptr() as *const fmi2Byte,
                bytes.len(),
                &mut s,
            )
        };
        if st != OK {
            return st;
        }
        let st = unsafe { fmi2SetFMUstate(self.c, s) };
        assert_eq!(unsafe { fmi2FreeFMUstate(self.c, &mut s) }, OK);
        st
    }
}

impl Drop for Companion {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) }
    }
}

const CASES: [(&str, &str, &[&str]); 2] = [
    ("Shaker", "u", &["i", "x_a", "v_a", "F", "P_el"]),
    (
        "Controller",
        "measurement",
        &["u", "amplitude_measured", "amplitude_command"],
    ),
];

#[test]
fn committed_model_descriptions_are_the_generated_ones() {
    for e in MODELS {
        let path = format!(
            "{}/modelDescription/{}.xml",
            env!("CARGO_MANIFEST_DIR"),
            e.identifier
        );
        let committed =
            std::fs::read_to_string(&path).unwrap_or_else(|_| panic!("{path} is committed"));
        assert!(
            committed == ballscrew::fmi::xml::without_commit(&(e.model_description)(&ballscrew::fmus::TOOL)),
            "{path} differs from the generated one: run `cargo xtask fmu --update-descriptions` and commit it"
        );
    }
    for e in ballscrew::fmus::fmi3::MODELS3 {
        let path = format!(
            "{}/modelDescription/fmi3/{}.xml",
            env!("CARGO_MANIFEST_DIR"),
            e.entry.identifier
        );
        let committed =
            std::fs::read_to_string(&path).unwrap_or_else(|_| panic!("{path} is committed"));
        assert!(
            committed == ballscrew::fmi::xml::without_commit(&(e.model_description)(&ballscrew::fmus::TOOL)),
            "{path} differs from the generated one: run `cargo xtask fmu --update-descriptions` and commit it"
        );
    }
}

#[test]
fn every_model_has_its_own_guid_and_identifier() {
    let guids: std::collections::HashSet<_> = MODELS.iter().map(|e| (e.guid)()).collect();
    assert_eq!(guids.len(), MODELS.len());
    for e in MODELS {
        let xml = (e.model_description)(&ballscrew::fmus::TOOL);
        assert!(xml.contains(&format!("modelIdentifier=\"{}\"", e.identifier)));
        assert!(xml.contains(&format!("guid=\"{}\"", (e.guid)())));
    }
}

#[test]
fn shaker_force_declares_its_direct_feedthrough() {
    let xml = model_description_xml_for("Shaker").unwrap();
    let index = |name: &str| {
        shaker::VARIABLES
            .iter()
            .position(|v| v.name == name)
            .unwrap()
            + 1
    };
    // Direct feedthrough from the inputs, and (for Model Exchange) the states it reads.
    let expected = format!(
        "<Unknown index=\"{}\" dependencies=\"{} {} {} {}\"/>",
        index("F"),
        index("z_load"),
        index("v_load"),
        index("x_a"),
        index("v_a")
    );
    assert!(xml.contains(&expected), "{expected} not in\n{xml}");
    let p_el = format!(
        "<Unknown index=\"{}\" dependencies=\"{} {}\"/>",
        index("P_el"),
        index("u"),
        index("i")
    );
    assert!(xml.contains(&p_el));
    let ctrl = model_description_xml_for("Controller").unwrap();
    assert!(ctrl.contains("maxOutputDerivativeOrder=\"0\""));
    assert_eq!(ctrl.matches("dependencies=\"\"").count(), 3);
}

#[test]
fn a_wrong_guid_is_refused_and_names_every_model() {
    let (c, log) = instantiate("{00000000-0000-0000-0000-000000000000}", fmi2CoSimulation);
    assert!(c.is_null());
    let messages: Vec<String> = log.0.lock().unwrap().iter().map(|m| m.2.clone()).collect();
    for e in MODELS {
        assert!(
            messages
                .iter()
                .any(|m| m.contains("does not match") && m.contains((e.guid)())),
            "{messages:?}"
        );
    }
}

#[test]
fn call_order_is_enforced() {
    for (id, drive, _) in CASES {
        let f = Companion::new(id);
        assert_eq!(f.step(0.0, 1e-4), ERROR, "{id}");
        assert!(f.logged("Illegal call sequence: fmi2DoStep called in state Instantiated"));
        assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, ERROR);
        f.init();
        assert_eq!(
            unsafe { fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 0, 0.0) },
            ERROR
        );
        assert_eq!(f.step(0.0, 1e-4), OK);
        assert_eq!(f.step(0.0, 1e-4), ERROR, "{id}: wrong communication point");
        assert!(f.logged("is not the FMU's time"));
        assert_eq!(f.set(drive, 1.0), OK);
        assert_eq!(unsafe { fmi2Terminate(f.c) }, OK);
        assert_eq!(f.step(1e-4, 1e-4), ERROR);
        assert!(f.logged("fmi2DoStep called in state Terminated"));
        assert_eq!(unsafe { fmi2Reset(f.c) }, OK);
        f.init();
    }
}

#[test]
fn null_pointers_and_nan_inputs_are_refused() {
    for (id, drive, outs) in CASES {
        let f = Companion::new(id);
        f.init();
        let vr = (f.vr)(outs[0]);
        assert_eq!(
            unsafe { fmi2GetReal(f.c, ptr::null(), 1, &mut 0.0) },
            ERROR,
            "{id}"
        );
        assert!(f.logged("`vr` must not be NULL"));
        assert_eq!(unsafe { fmi2GetReal(f.c, &vr, 1, ptr::null_mut()) }, ERROR);
        assert_eq!(unsafe { fmi2SetReal(f.c, &vr, 1, ptr::null()) }, ERROR);
        assert_eq!(unsafe { fmi2GetFMUstate(f.c, ptr::null_mut()) }, ERROR);
        assert_eq!(unsafe { fmi2DoStep(ptr::null_mut(), 0.0, 1e-4, 1) }, ERROR);
        assert_eq!(f.set(drive, 3.0), OK);
        let before = f.get(drive);
        assert_eq!(f.set(drive, f64::NAN), ERROR);
        assert!(f.logged("is not finite"));
        assert_eq!(f.set(drive, f64::INFINITY), ERROR);
        assert_eq!(
            f.get(drive),
            before,
            "{id}: a refused value changes nothing"
        );
        assert_eq!(f.set(outs[0], 1.0), ERROR, "{id}: outputs cannot be set");
        assert_eq!(f.step(0.0, 1e-4), OK);
    }
}

#[test]
fn fixed_parameters_are_refused_during_the_run_and_tunables_taken() {
    let f = Companion::new("Shaker");
    f.init();
    assert_eq!(f.set("R", 1.0), ERROR);
    assert!(f.logged("`R` is fixed"));
    let c = Companion::new("Controller");
    c.init();
    assert_eq!(c.set("Ts", 1e-3), ERROR);
    assert_eq!(c.set("amplitude_target", 20.0), OK);
    assert_eq!(c.get("amplitude_target"), 20.0);
    assert_eq!(
        c.set("k_i", f64::NEG_INFINITY),
        ERROR,
        "infinite gain refused"
    );
}

#[test]
fn serialized_state_continues_bit_for_bit_in_another_instance() {
    for (id, drive, outs) in CASES {
        let a = Companion::new(id);
        a.init();
        let h = 1e-4;
        a.run(0.0, h, 137, drive, outs);
        let bytes = a.serialize();
        assert_eq!(&bytes[..5], b"BSFMU");
        let expected = a.run(137.0 * h, h, 250, drive, outs);
        let b = Companion::new(id);
        assert_eq!(b.restore(&bytes), OK, "{id}: {:?}", b.log.0.lock().unwrap());
        let got = b.run(137.0 * h, h, 250, drive, outs);
        assert_eq!(got, expected, "{id}: restored run differs");
        assert!(
            expected.iter().any(|&x| x != 0.0),
            "{id}: the run did nothing"
        );
        // Damaged and foreign buffers are refused, the instance runs on.
        let mut bad = bytes.clone();
        let n = bad.len();
        bad[n / 2] ^= 0x20;
        assert_eq!(b.restore(&bad), ERROR);
        assert!(b.logged("corrupted"));
        let other = Companion::new(if id == "Shaker" {
            "Controller"
        } else {
            "Shaker"
        });
        other.init();
        assert_eq!(b.restore(&other.serialize()), ERROR);
        assert!(b.logged("GUID"));
    }
}

#[test]
fn shaker_output_derivatives_match_finite_differences() {
    let f = Companion::new("Shaker");
    f.init();
    let h = 1e-5;
    for k in 0..300 {
        assert_eq!(f.set("u", 5.0), OK);
        assert_eq!(f.step(k as f64 * h, h), OK);
    }
    let names = ["i", "x_a", "v_a", "F", "P_el"];
    let vrs: Vec<u32> = names.iter().map(|n| shaker_vr(n)).collect();
    let mut d = vec![0.0; names.len()];
    let orders = vec![1; names.len()];
    assert_eq!(
        unsafe {
            fmi2GetRealOutputDerivatives(
                f.c,
                vrs.as_ptr(),
                vrs.len(),
                orders.as_ptr(),
                d.as_mut_ptr(),
            )
        },
        OK
    );
    let before: Vec<f64> = names.iter().map(|n| f.get(n)).collect();
    let dt = 1e-8;
    assert_eq!(f.step(300.0 * h, dt), OK);
    for (j, n) in names.iter().enumerate() {
        let fd = (f.get(n) - before[j]) / dt;
        assert!(
            (fd - d[j]).abs() <= 1e-4 * d[j].abs().max(1e-6),
            "{n}: {fd} vs {}",
            d[j]
        );
    }
    let c = Companion::new("Controller");
    c.init();
    assert_eq!(c.step(0.0, 1e-4), OK);
    let mut v = 0.0;
    assert_eq!(
        unsafe { fmi2GetRealOutputDerivatives(c.c, &controller_vr("u"), 1, &1, &mut v) },
        ERROR
    );
    assert!(c.logged("not provided"));
}

#[test]
fn shaker_current_limit_is_warned_once() {
    let f = Companion::new("Shaker");
    f.init();
    assert_eq!(f.set("u", 100.0), OK); // 100 V / 0.6 Ohm far above the 30 A rating
    let mut statuses = Vec::new();
    for k in 0..50 {
        statuses.push(f.step(k as f64 * 1e-4, 1e-4));
    }
    // Logged as a warning; the steps return OK.
    assert!(statuses.iter().all(|&s| s == OK), "{statuses:?}");
    let current_warnings = f
        .log
        .0
        .lock()
        .unwrap()
        .iter()
        .filter(|m| m.2.contains("exceeds i_max = 30 A"))
        .count();
    assert_eq!(current_warnings, 1, "warned once per run");
}

#[test]
fn every_unit_a_variable_names_is_defined_by_its_model() {
    for e in MODELS {
        let xml = model_description_xml_for(e.identifier).unwrap();
        let defined: Vec<&str> = xml
            .split("<Unit name=\"")
            .skip(1)
            .map(|s| &s[..s.find('"').unwrap()])
            .collect();
        for used in xml
            .split(" unit=\"")
            .skip(1)
            .map(|s| &s[..s.find('"').unwrap()])
        {
            assert!(
                defined.contains(&used),
                "{}: unit `{used}` is not in its UnitDefinitions {defined:?}",
                e.identifier
            );
        }
    }
}

/// The measurement the controller tests below drive: a 100 Hz sine of 30 N with an offset.
fn measurement_at(t: f64) -> f64 {
    30.0 * (std::f64::consts::TAU * 100.0 * t + 0.3).sin() + 2.0
}

#[test]
fn controller_model_exchange_samples_at_its_time_events_as_a_co_simulation_step_does() {
    use ballscrew::fmi::export_me::*;
    // Tuned away from the defaults, so that the values must reach the instance.
    let tuned = [("amplitude_target", 80.0), ("k_i", 2.0), ("k_p", 0.01)];
    let ts = 1e-4;
    let n = 400; // four periods of the 100 Hz reference: three amplitude updates
                 // Co-simulation: steps of Ts, the measurement set at each step's start; after the step
                 // ending at t_(k+1), u is the command of sample k.
    let cs = Companion::new("Controller");
    for (name, v) in tuned {
        assert_eq!(cs.set(name, v), OK);
    }
    cs.init();
    let mut u_cs = Vec::new();
    for k in 0..n {
        let t = k as f64 * ts;
        assert_eq!(cs.set("measurement", measurement_at(t)), OK);
        assert_eq!(cs.step(t, ts), OK);
        u_cs.push(cs.get("u"));
    }
    // Model Exchange: the host stops at each time event the FMU announces, sets the time and
    // the measurement there and updates; u after the update at t_k is the command of sample k.
    let guid = (model("Controller").unwrap().guid)();
    let (c, log) = instantiate(guid, fmi2ModelExchange);
    assert!(!c.is_null(), "{:?}", log.0.lock().unwrap());
    let me = Companion {
        c,
        log,
        vr: controller_vr,
    };
    for (name, v) in tuned {
        assert_eq!(me.set(name, v), OK);
    }
    me.init();
    let mut u_me = Vec::new();
    let mut t = 0.0;
    assert_eq!(me.set("measurement", measurement_at(t)), OK);
    for k in 0..n {
        let mut info = event_info();
        assert_eq!(unsafe { fmi2NewDiscreteStates(me.c, &mut info) }, OK);
        assert_eq!(
            (
                info.newDiscreteStatesNeeded,
                info.terminateSimulation,
                info.valuesOfContinuousStatesChanged,
                info.nextEventTimeDefined
            ),
            (fmi2False, fmi2False, fmi2False, fmi2True)
        );
        // The sample grid t0 + k·Ts, exactly as the controller computes it.
        assert_eq!(info.nextEventTime, (k + 1) as f64 * ts);
        u_me.push(me.get("u"));
        // A second update at the same instant runs nothing more.
        assert_eq!(unsafe { fmi2NewDiscreteStates(me.c, &mut info) }, OK);
        assert_eq!(me.get("u"), *u_me.last().unwrap());
        assert_eq!(unsafe { fmi2EnterContinuousTimeMode(me.c) }, OK);
        if k == 0 {
            // No states: the host's empty calls are valid, a non-empty one is refused.
            let mut none = [0.0; 1];
            unsafe {
                assert_eq!(fmi2GetContinuousStates(me.c, none.as_mut_ptr(), 0), OK);
                assert_eq!(fmi2GetDerivatives(me.c, none.as_mut_ptr(), 0), OK);
                assert_eq!(fmi2SetContinuousStates(me.c, none.as_ptr(), 0), OK);
                assert_eq!(fmi2GetDerivatives(me.c, none.as_mut_ptr(), 1), ERROR);
            }
        }
        t = info.nextEventTime;
        assert_eq!(unsafe { fmi2SetTime(me.c, t) }, OK);
        assert_eq!(me.set("measurement", measurement_at(t)), OK);
        // Between events the command is held.
        assert_eq!(me.get("u"), *u_me.last().unwrap());
        assert_eq!(unsafe { fmi2EnterEventMode(me.c) }, OK);
    }
    assert_eq!(u_me, u_cs, "bit for bit");
    // The amplitude loop ran (and with the tuned target: the measured 30 N is below 80 N, so
    // the command amplitude grows from period to period).
    let peak = |p: usize| {
        u_me[p * 100..(p + 1) * 100]
            .iter()
            .fold(0.0f64, |m, u| m.max(u.abs()))
    };
    assert!(peak(3) > peak(2) && peak(2) > peak(1) && peak(1) > 0.0);
    assert_eq!(me.get("amplitude_measured"), cs.get("amplitude_measured"));
    assert!((me.get("amplitude_measured") - 30.0).abs() < 1e-9);
    // A host that jumps far past the events: the update would need 1e10 samples, more than
    // one update may run; refused with the reason, nothing run.
    let mut info = event_info();
    assert_eq!(unsafe { fmi2NewDiscreteStates(me.c, &mut info) }, OK);
    let held = me.get("amplitude_command");
    assert_eq!(unsafe { fmi2EnterContinuousTimeMode(me.c) }, OK);
    assert_eq!(unsafe { fmi2SetTime(me.c, 1e6) }, OK);
    assert_eq!(unsafe { fmi2EnterEventMode(me.c) }, OK);
    assert_eq!(unsafe { fmi2NewDiscreteStates(me.c, &mut info) }, ERROR);
    assert!(me.logged("samples past the last one run"));
    assert_eq!(me.get("amplitude_command"), held);
    assert!(held > 0.0);
}
