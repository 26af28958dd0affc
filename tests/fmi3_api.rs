//! The FMI 3.0 C API called through the rlib: co-simulation bit for bit against the library,
//! illegal calls refused and logged under their FMI 3.0 names, FMU state round trips, Model
//! Exchange with directional and adjoint derivatives, and the FMI 3.0 modelDescription.

use ballscrew::fmi::export3::*;
use ballscrew::fmus;
use ballscrew::model::{Model, Params};
use ballscrew::simulation::Simulation;
use std::ffi::{c_char, c_void, CStr, CString};
use std::ptr;
use std::sync::Mutex;

const OK: fmi3Status = fmi3Status::fmi3OK;
const ERROR: fmi3Status = fmi3Status::fmi3Error;
const H: f64 = 1e-4;

/// Messages logged through an instance, as (status, message).
type Log = Mutex<Vec<(fmi3Status, String)>>;

unsafe extern "C" fn log_message(
    env: *mut c_void,
    status: fmi3Status,
    _category: *const c_char,
    message: *const c_char,
) {
    let log = unsafe { &*(env as *const Log) };
    let text = unsafe { CStr::from_ptr(message) }
        .to_string_lossy()
        .into_owned();
    log.lock().unwrap().push((status, text));
}

struct Fmu {
    c: fmi3Instance,
    log: Box<Log>,
}

fn token(identifier: &str) -> CString {
    let entry = fmus::fmi3::model3(identifier).unwrap();
    CString::new((entry.entry.guid)()).unwrap()
}

impl Fmu {
    fn new(identifier: &str, model_exchange: bool) -> Option<Fmu> {
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        let env = &*log as *const Log as *mut c_void;
        let name = c"test";
        let tok = token(identifier);
        let c = unsafe {
            if model_exchange {
                fmi3InstantiateModelExchange(
                    name.as_ptr(),
                    tok.as_ptr(),
                    ptr::null(),
                    false,
                    false,
                    env,
                    Some(log_message),
                )
            } else {
                fmi3InstantiateCoSimulation(
                    name.as_ptr(),
                    tok.as_ptr(),
                    ptr::null(),
                    false,
                    false,
                    false,
                    true,
                    ptr::null(),
                    0,
                    env,
                    Some(log_message),
                    ptr::null(),
                )
            }
        };
        (!c.is_null()).then_some(Fmu { c, log })
    }

    fn vr(name: &str) -> u32 {
        fmus::ballscrew::by_name(name).unwrap().vr
    }

    fn init(&self, f_z: f64) {
        unsafe {
            assert_eq!(
                fmi3EnterInitializationMode(self.c, false, 0.0, 0.0, false, 0.0),
                OK
            );
            assert_eq!(fmi3SetFloat64(self.c, &Self::vr("F_z"), 1, &f_z, 1), OK);
            assert_eq!(fmi3ExitInitializationMode(self.c), OK);
        }
    }

    fn reals(&self, vrs: &[u32]) -> Vec<f64> {
        let mut out = vec![0.0; vrs.len()];
        let status =
            unsafe { fmi3GetFloat64(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len()) };
        assert_eq!(status, OK);
        out
    }

    fn step(&self, t: f64, h: f64) -> (fmi3Status, f64) {
        let (mut event, mut terminate, mut early, mut last) = (true, true, true, -1.0);
        let status = unsafe {
            fmi3DoStep(
                self.c,
                t,
                h,
                false,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        };
        assert!(!event && !terminate && !early);
        (status, last)
    }

    fn last_message(&self) -> String {
        self.log
            .lock()
            .unwrap()
            .last()
            .map(|m| m.1.clone())
            .unwrap_or_default()
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi3FreeInstance(self.c) };
    }
}

const STATES: [&str; 10] = [
    "x", "y", "z", "phi_x", "phi_y", "v_x", "v_y", "v_z", "w_x", "w_y",
];

fn state_vrs() -> Vec<u32> {
    STATES.iter().map(|n| Fmu::vr(n)).collect()
}

#[test]
fn co_simulation_matches_the_library_bit_for_bit() {
    let fmu = Fmu::new("BallScrew", false).unwrap();
    fmu.init(500.0);
    let mut sim = Simulation::new(Model::new(Params::default()).unwrap(), 0.0);
    sim.set_input(2, 500.0);
    for n in 0..100 {
        let (status, last) = fmu.step(n as f64 * H, H);
        assert_eq!(status, OK);
        sim.advance((n + 1) as f64 * H).unwrap();
        assert_eq!(last, (n + 1) as f64 * H, "t0 + n h exactly");
        let got: Vec<u64> = fmu
            .reals(&state_vrs())
            .iter()
            .map(|v| v.to_bits())
            .collect();
        let want: Vec<u64> = sim.state()[..10].iter().map(|v| v.to_bits()).collect();
        assert_eq!(got, want, "step {n}");
    }
    let z = fmu.reals(&[Fmu::vr("z")])[0];
    assert!(z > 1e-7 && z < 1e-5, "z = {z}");
    let mut n_contact = 0;
    let vr = Fmu::vr("n_contact");
    assert_eq!(
        unsafe { fmi3GetInt32(fmu.c, &vr, 1, &mut n_contact, 1) },
        OK
    );
    assert_eq!(n_contact, sim.outputs().n_contact);
    assert_eq!(unsafe { fmi3Terminate(fmu.c) }, OK);
    assert_eq!(fmu.step(100.0 * H, H).0, ERROR);
    assert!(
        fmu.last_message()
            .contains("fmi3DoStep called in state Terminated"),
        "{}",
        fmu.last_message()
    );
}

#[test]
fn illegal_calls_are_refused_and_logged_under_fmi3_names() {
    // Every model has both interfaces (the controller's Model Exchange has time events and
    // no states); an unknown token gives no instance.
    assert!(Fmu::new("Controller", true).is_some());
    assert!(Fmu::new("Controller", false).is_some());
    let bad = unsafe {
        fmi3InstantiateCoSimulation(
            c"x".as_ptr(),
            c"{00000000-0000-0000-0000-000000000000}".as_ptr(),
            ptr::null(),
            false,
            false,
            false,
            false,
            ptr::null(),
            0,
            ptr::null_mut(),
            None,
            ptr::null(),
        )
    };
    assert!(bad.is_null());

    let fmu = Fmu::new("BallScrew", false).unwrap();
    assert_eq!(fmu.step(0.0, H).0, ERROR, "no step before initialization");
    assert!(
        fmu.last_message().contains("fmi3DoStep"),
        "{}",
        fmu.last_message()
    );
    unsafe {
        // Configuration Mode only for models with structural parameters.
        let controller = Fmu::new("Controller", false).unwrap();
        assert_eq!(fmi3EnterConfigurationMode(controller.c), ERROR);
        assert!(controller
            .last_message()
            .contains("no structural parameters"));
        assert_eq!(fmi3EnterStepMode(fmu.c), ERROR);
        assert_eq!(
            fmi3GetClock(fmu.c, ptr::null(), 0, ptr::null_mut(), ptr::null_mut()),
            ERROR
        );
        assert!(fmu.last_message().contains("clocks"));
    }
    fmu.init(0.0);
    unsafe {
        // Configuration Mode is entered from Instantiated only.
        assert_eq!(fmi3EnterConfigurationMode(fmu.c), ERROR);
        // nValues must equal nvr (scalars).
        let vrs = [Fmu::vr("x"), Fmu::vr("y")];
        let mut out = [0.0; 3];
        assert_eq!(
            fmi3GetFloat64(fmu.c, vrs.as_ptr(), 2, out.as_mut_ptr(), 3),
            ERROR
        );
        // Model Exchange functions on a co-simulation instance.
        let x = [0.0; 11];
        assert_eq!(fmi3SetContinuousStates(fmu.c, x.as_ptr(), 11), ERROR);
        assert!(fmu.last_message().contains("fmi3SetContinuousStates"));
        // Outputs cannot be set; a fixed parameter cannot change in Step Mode.
        assert_eq!(fmi3SetFloat64(fmu.c, &Fmu::vr("x"), 1, &1.0, 1), ERROR);
        let n = 30;
        assert_eq!(fmi3SetInt32(fmu.c, &Fmu::vr("N_balls"), 1, &n, 1), ERROR);
        assert!(fmu.last_message().contains("structural parameter"));
        let code = 1;
        assert_eq!(fmi3SetInt32(fmu.c, &Fmu::vr("solver"), 1, &code, 1), ERROR);
        assert!(
            fmu.last_message().contains("fixed"),
            "{}",
            fmu.last_message()
        );
        // A Float64 read through the Int32 getter, and an unknown reference.
        let mut i = 0;
        assert_eq!(fmi3GetInt32(fmu.c, &Fmu::vr("x"), 1, &mut i, 1), ERROR);
        let mut v = 0.0;
        assert_eq!(fmi3GetFloat64(fmu.c, &9999, 1, &mut v, 1), ERROR);
        assert!(fmu.last_message().contains("9999"));
        // Types without variables: nvr = 0 is fine.
        assert_eq!(fmi3GetUInt8(fmu.c, ptr::null(), 0, ptr::null_mut(), 0), OK);
        assert_eq!(
            fmi3GetString(fmu.c, &Fmu::vr("x"), 1, ptr::null_mut(), 1),
            ERROR
        );
    }
    // A NULL or foreign instance.
    assert_eq!(unsafe { fmi3Terminate(ptr::null_mut()) }, ERROR);
}

#[test]
fn fmu_state_round_trips_through_bytes() {
    let fmu = Fmu::new("BallScrew", false).unwrap();
    fmu.init(300.0);
    for n in 0..20 {
        assert_eq!(fmu.step(n as f64 * H, H).0, OK);
    }
    let mut state: fmi3FMUState = ptr::null_mut();
    let mut size = 0;
    unsafe {
        assert_eq!(fmi3GetFMUState(fmu.c, &mut state), OK);
        assert_eq!(fmi3SerializedFMUStateSize(fmu.c, state, &mut size), OK);
    }
    assert!(size > 100, "size {size}");
    let mut bytes = vec![0u8; size];
    unsafe {
        assert_eq!(
            fmi3SerializeFMUState(fmu.c, state, bytes.as_mut_ptr(), size),
            OK
        );
        assert_eq!(fmi3FreeFMUState(fmu.c, &mut state), OK);
    }
    assert!(state.is_null());
    let run = |fmu: &Fmu| {
        for n in 20..40 {
            assert_eq!(fmu.step(n as f64 * H, H).0, OK);
        }
        fmu.reals(&state_vrs())
    };
    let first = run(&fmu);
    let mut restored: fmi3FMUState = ptr::null_mut();
    unsafe {
        assert_eq!(
            fmi3DeserializeFMUState(fmu.c, bytes.as_ptr(), size, &mut restored),
            OK
        );
        assert_eq!(fmi3SetFMUState(fmu.c, restored), OK);
        assert_eq!(fmi3FreeFMUState(fmu.c, &mut restored), OK);
    }
    assert_eq!(fmu.reals(&[Fmu::vr("z")]).len(), 1);
    let second = run(&fmu);
    assert_eq!(
        first.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
        second.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
    );
    assert!(first[2] != 0.0);
    // A truncated state is refused.
    let mut bad: fmi3FMUState = ptr::null_mut();
    assert_eq!(
        unsafe { fmi3DeserializeFMUState(fmu.c, bytes.as_ptr(), size / 2, &mut bad) },
        ERROR
    );
}

#[test]
fn model_exchange_derivatives_and_their_jacobian() {
    let fmu = Fmu::new("BallScrew", true).unwrap();
    fmu.init(400.0);
    let mut nx = 0;
    let mut ni = 7;
    unsafe {
        assert_eq!(fmi3GetNumberOfContinuousStates(fmu.c, &mut nx), OK);
        assert_eq!(fmi3GetNumberOfEventIndicators(fmu.c, &mut ni), OK);
    }
    assert_eq!((nx, ni), (11, 0));
    let (mut a, mut b, mut c, mut d, mut e, mut t) = (true, true, true, true, true, 1.0);
    unsafe {
        assert_eq!(
            fmi3UpdateDiscreteStates(fmu.c, &mut a, &mut b, &mut c, &mut d, &mut e, &mut t),
            OK
        );
        assert!(!(a || b || c || d || e));
        assert_eq!(fmi3EnterContinuousTimeMode(fmu.c), OK);
        assert_eq!(fmu.step(0.0, H).0, ERROR, "no DoStep in Model Exchange");
    }
    let mut x = vec![0.0; nx];
    let mut dx = vec![0.0; nx];
    unsafe {
        assert_eq!(fmi3GetContinuousStates(fmu.c, x.as_mut_ptr(), nx), OK);
        assert_eq!(
            fmi3GetContinuousStateDerivatives(fmu.c, dx.as_mut_ptr(), nx),
            OK
        );
    }
    // The state derivative's value references, in state order.
    let derivs: Vec<u32> = (0..nx)
        .map(|k| {
            let name = if k < 10 {
                format!("der({})", STATES[k])
            } else {
                "der(exc_phase)".into()
            };
            Fmu::vr(&name)
        })
        .collect();
    let mut states = state_vrs();
    states.push(Fmu::vr("exc_phase"));
    // Directional derivative columns against adjoint rows: the same Jacobian.
    let mut jac = vec![vec![0.0; nx]; nx];
    for j in 0..nx {
        let mut column = vec![0.0; nx];
        let status = unsafe {
            fmi3GetDirectionalDerivative(
                fmu.c,
                derivs.as_ptr(),
                nx,
                &states[j],
                1,
                &1.0,
                1,
                column.as_mut_ptr(),
                nx,
            )
        };
        assert_eq!(status, OK);
        for i in 0..nx {
            jac[i][j] = column[i];
        }
    }
    // seed · ∂der/∂states, all states as knowns.
    let adjoint = |seed: &[f64], row: &mut [f64]| unsafe {
        fmi3GetAdjointDerivative(
            fmu.c,
            derivs.as_ptr(),
            nx,
            states.as_ptr(),
            nx,
            seed.as_ptr(),
            nx,
            row.as_mut_ptr(),
            nx,
        )
    };
    for i in 0..nx {
        let mut seed = vec![0.0; nx];
        seed[i] = 1.0;
        let mut row = vec![0.0; nx];
        assert_eq!(adjoint(&seed, &mut row), OK);
        assert_eq!(row, jac[i], "row {i}");
    }
    // A seed so large that a sensitivity overflows: an error, the output untouched.
    let mut seed = vec![0.0; nx];
    seed[5] = 1e305; // der(v_x): its row holds the radial stiffness over the mass
    let mut row = vec![7.0; nx];
    assert_eq!(adjoint(&seed, &mut row), ERROR);
    assert!(
        fmu.last_message().contains("is not finite"),
        "{}",
        fmu.last_message()
    );
    assert!(row.iter().all(|&v| v == 7.0));
    // der(z) = v_z exactly.
    assert_eq!(jac[2][7], 1.0);
    // The axial stiffness term against a central difference of the derivatives in z.
    let dz = 1e-9;
    let at = |z: f64| {
        let mut xs = x.clone();
        xs[2] = z;
        let mut out = vec![0.0; nx];
        unsafe {
            assert_eq!(fmi3SetContinuousStates(fmu.c, xs.as_ptr(), nx), OK);
            assert_eq!(
                fmi3GetContinuousStateDerivatives(fmu.c, out.as_mut_ptr(), nx),
                OK
            );
        }
        out[7]
    };
    let fd = (at(x[2] + dz) - at(x[2] - dz)) / (2.0 * dz);
    assert!(jac[7][2] < 0.0, "restoring: {}", jac[7][2]);
    assert!(
        (fd / jac[7][2] - 1.0).abs() < 1e-4,
        "d der(v_z)/dz: analytic {} finite difference {fd}",
        jac[7][2]
    );
    // Event mode and back.
    let (mut enter, mut term) = (true, true);
    unsafe {
        assert_eq!(
            fmi3CompletedIntegratorStep(fmu.c, true, &mut enter, &mut term),
            OK
        );
        assert!(!enter && !term);
        assert_eq!(fmi3EnterEventMode(fmu.c), OK);
        assert_eq!(fmi3SetContinuousStates(fmu.c, x.as_ptr(), nx), ERROR);
        assert!(fmu.last_message().contains("called in state EventMode"));
    }
}

#[test]
fn the_fmi3_model_description_follows_the_same_table() {
    for entry in fmus::fmi3::MODELS3 {
        let xml = (entry.model_description)(&ballscrew::fmus::TOOL);
        assert!(xml.contains("fmiVersion=\"3.0\""));
        assert!(xml.contains(&format!("instantiationToken=\"{}\"", (entry.entry.guid)())));
        assert!(!xml.contains("ScalarVariable"));
        assert_eq!(
            xml.contains("<ModelExchange"),
            entry.entry.model_exchange,
            "{}",
            entry.entry.identifier
        );
        // One element per table row, and one ContinuousStateDerivative per state.
        let rows = fmus::MODELS
            .iter()
            .find(|e| e.identifier == entry.entry.identifier)
            .map(|e| {
                (e.model_description)(&ballscrew::fmus::TOOL)
                    .matches("<ScalarVariable")
                    .count()
            })
            .unwrap();
        let elements = ["<Float64 ", "<Int32 ", "<UInt64 ", "<Boolean "]
            .iter()
            .map(|t| xml.matches(t).count())
            .sum::<usize>();
        // The table's rows, the independent variable `time` and the FMI 3.0 arrays.
        assert_eq!(
            elements,
            rows + 1 + entry.extras.arrays.len(),
            "{}",
            entry.entry.identifier
        );
        assert_eq!(xml.matches("causality=\"independent\"").count(), 1);
        assert_eq!(
            xml.matches("<ContinuousStateDerivative ").count(),
            entry.n_states
        );
        assert_eq!(xml.matches(" derivative=\"").count(), entry.n_states);
    }
    let xml = (fmus::fmi3::model3("BallScrew").unwrap().model_description)(&ballscrew::fmus::TOOL);
    // der(z) (82) is the derivative of z (7) and depends on the states and F_z (2).
    assert!(xml.contains("name=\"der(z)\" valueReference=\"82\""));
    let line = xml.lines().find(|l| l.contains("name=\"der(z)\"")).unwrap();
    assert!(line.contains("derivative=\"7\""), "{line}");
    // N_balls is structural; Q and delta are [2][N_balls].
    let line = xml
        .lines()
        .find(|l| l.contains("name=\"N_balls\""))
        .unwrap();
    assert!(line.contains("causality=\"structuralParameter\" variability=\"fixed\""));
    assert_eq!(
        xml.matches("<Dimension start=\"2\"/>\n      <Dimension valueReference=\"29\"/>")
            .count(),
        2,
        "{xml}"
    );
    let terminals = (fmus::fmi3::model3("BallScrew").unwrap().terminals.unwrap())();
    assert_eq!(terminals.matches("<TerminalMemberVariable ").count(), 15);
    assert!(
        terminals.contains("variableName=\"F_x\"") && terminals.contains("variableName=\"w_y\"")
    );
}

#[test]
fn per_ball_arrays_follow_n_balls_set_in_configuration_mode() {
    let fmu = Fmu::new("BallScrew", false).unwrap();
    let n_balls = Fmu::vr("N_balls");
    let n = 12;
    let n_u64 = n as u64;
    unsafe {
        // A structural parameter: a UInt64 (FMI 3.0 §2.4.7.2), refused as Int32 and refused
        // outside Configuration Mode.
        assert_eq!(fmi3SetInt32(fmu.c, &n_balls, 1, &n, 1), ERROR);
        assert!(fmu.last_message().contains("UInt64, not Int32"));
        assert_eq!(fmi3SetUInt64(fmu.c, &n_balls, 1, &n_u64, 1), ERROR);
        assert!(fmu.last_message().contains("Configuration Mode"));
        assert_eq!(fmi3EnterConfigurationMode(fmu.c), OK);
        // A phase of the instance: entered once, left by fmi3Reset (back to Instantiated).
        assert_eq!(fmi3EnterConfigurationMode(fmu.c), ERROR);
        assert_eq!(
            fmu.last_message(),
            "Illegal call sequence: fmi3EnterConfigurationMode called in state ConfigurationMode"
        );
        assert_eq!(fmi3GetFMUState(fmu.c, &mut ptr::null_mut()), ERROR);
        assert_eq!(fmi3Reset(fmu.c), OK);
        assert_eq!(fmi3ExitConfigurationMode(fmu.c), ERROR);
        assert_eq!(
            fmu.last_message(),
            "Illegal call sequence: fmi3ExitConfigurationMode called in state Instantiated"
        );
        assert_eq!(fmi3EnterConfigurationMode(fmu.c), OK);
        // Only structural parameters in Configuration Mode; no initialization from there.
        assert_eq!(
            fmi3SetUInt64(fmu.c, &Fmu::vr("solver"), 1, &n_u64, 1),
            ERROR
        );
        assert!(
            fmu.last_message()
                .contains("value reference 61 is of type Int32, not UInt64"),
            "{}",
            fmu.last_message()
        );
        assert_eq!(fmi3SetInt32(fmu.c, &Fmu::vr("solver"), 1, &n, 1), ERROR);
        assert_eq!(fmi3SetFloat64(fmu.c, &Fmu::vr("F_z"), 1, &1.0, 1), ERROR);
        assert!(fmu
            .last_message()
            .contains("called in state ConfigurationMode"));
        assert_eq!(
            fmi3EnterInitializationMode(fmu.c, false, 0.0, 0.0, false, 0.0),
            ERROR
        );
        // Beyond every max: refused, nothing changed.
        assert_eq!(fmi3SetUInt64(fmu.c, &n_balls, 1, &u64::MAX, 1), ERROR);
        assert!(fmu.last_message().contains("nothing was changed"));
        assert_eq!(fmi3SetUInt64(fmu.c, &n_balls, 1, &n_u64, 1), OK);
        // Read back in Configuration Mode, as a UInt64 only.
        let mut got = 0u64;
        assert_eq!(fmi3GetUInt64(fmu.c, &n_balls, 1, &mut got, 1), OK);
        assert_eq!(got, 12);
        assert_eq!(fmi3ExitConfigurationMode(fmu.c), OK);
        assert_eq!(fmi3ExitConfigurationMode(fmu.c), ERROR);
    }
    fmu.init(500.0);
    for k in 0..50 {
        assert_eq!(fmu.step(k as f64 * H, H).0, OK);
    }
    let (delta_vr, q_vr) = (100u32, 101u32);
    let total = 2 * n as usize;
    let read = |vrs: &[u32], n_values: usize| {
        let mut out = vec![0.0; n_values];
        let status =
            unsafe { fmi3GetFloat64(fmu.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n_values) };
        (status, out)
    };
    // The default 23 balls per section no longer fit.
    assert_eq!(read(&[q_vr], 46).0, ERROR);
    assert!(
        fmu.last_message().contains("24 values"),
        "{}",
        fmu.last_message()
    );
    let (status, all) = read(&[Fmu::vr("x"), delta_vr, q_vr, Fmu::vr("z")], 2 + 2 * total);
    assert_eq!(status, OK);
    let scalars = fmu.reals(&[Fmu::vr("x"), Fmu::vr("z"), Fmu::vr("Q_max")]);
    assert_eq!(all[0], scalars[0]);
    assert_eq!(all[1 + 2 * total], scalars[1]);
    let delta = &all[1..1 + total];
    let q = &all[1 + total..1 + 2 * total];
    // The same formulas as the scalar outputs: the largest load is Q_max to the bit, the
    // balls with δ > 0 are n_contact, and Q = 0 exactly where δ <= 0.
    let q_max = q.iter().cloned().fold(0.0, f64::max);
    assert_eq!(q_max, scalars[2]);
    let mut n_contact = 0;
    let vr = Fmu::vr("n_contact");
    assert_eq!(
        unsafe { fmi3GetInt32(fmu.c, &vr, 1, &mut n_contact, 1) },
        OK
    );
    assert_eq!(
        delta.iter().filter(|d| **d > 0.0).count(),
        n_contact as usize
    );
    for (d, l) in delta.iter().zip(q) {
        assert_eq!(*d <= 0.0, *l == 0.0);
    }
    // Preloaded: every ball carries load at this small force.
    assert_eq!(n_contact as usize, total);
    // Q = K δ^1.5 with K the calculated parameter.
    let k = fmu.reals(&[Fmu::vr("K")])[0];
    for (d, l) in delta.iter().zip(q) {
        assert!((k * d.powf(1.5) / l - 1.0).abs() < 1e-12);
    }
}

#[test]
fn the_independent_variable_time_is_read_like_any_float64() {
    // FMI 3.0 §2.4.7.4: `time` (value reference 999999) is declared; a host reads it.
    let time_vr = ballscrew::fmi::xml3::TIME_VR;
    for model_exchange in [false, true] {
        let fmu = Fmu::new("BallScrew", model_exchange).unwrap();
        unsafe {
            assert_eq!(
                fmi3EnterInitializationMode(fmu.c, false, 0.0, 0.25, false, 0.0),
                OK
            );
        }
        assert_eq!(fmu.reals(&[time_vr]), [0.25]);
        unsafe { assert_eq!(fmi3ExitInitializationMode(fmu.c), OK) };
        if model_exchange {
            unsafe {
                assert_eq!(fmi3EnterContinuousTimeMode(fmu.c), OK);
                assert_eq!(fmi3SetTime(fmu.c, 0.2505), OK);
            }
            assert_eq!(fmu.reals(&[time_vr]), [0.2505]);
        } else {
            assert_eq!(fmu.step(0.25, 1e-3).0, OK);
            // Mixed with other variables, in the order asked.
            let got = fmu.reals(&[Fmu::vr("z"), time_vr, Fmu::vr("x")]);
            assert_eq!(got[1], 0.251);
            assert_eq!(got[0], fmu.reals(&[Fmu::vr("z")])[0]);
        }
        // Never set by fmi3SetFloat64.
        let status = unsafe { fmi3SetFloat64(fmu.c, &time_vr, 1, &1.0, 1) };
        assert_eq!(status, ERROR);
        assert!(fmu.last_message().contains("independent variable"));
    }
    // Not before initialisation, like every other read.
    let fmu = Fmu::new("BallScrew", false).unwrap();
    let mut t = -1.0;
    assert_eq!(
        unsafe { fmi3GetFloat64(fmu.c, &time_vr, 1, &mut t, 1) },
        ERROR
    );
    assert!(fmu.last_message().contains("Illegal call sequence"));
}

#[test]
fn getters_and_setters_in_a_forbidding_state_are_refused_whatever_their_sizes() {
    // The hostile host's finding: nValueReferences = 0 with nValues > 0 returned OK in
    // Instantiated, where the same call with a value reference is an illegal call.
    let fmu = Fmu::new("BallScrew", false).unwrap();
    let mut buf = [0u8; 64];
    let p = buf.as_mut_ptr() as *mut c_void;
    let vr = ptr::null::<u32>();
    type Getter =
        unsafe extern "C" fn(fmi3Instance, *const u32, usize, *mut c_void, usize) -> fmi3Status;
    let getters: [(&str, Getter); 4] = unsafe {
        [
            (
                "fmi3GetFloat64",
                std::mem::transmute::<*const (), Getter>(fmi3GetFloat64 as *const ()),
            ),
            (
                "fmi3GetInt32",
                std::mem::transmute::<*const (), Getter>(fmi3GetInt32 as *const ()),
            ),
            (
                "fmi3GetUInt8",
                std::mem::transmute::<*const (), Getter>(fmi3GetUInt8 as *const ()),
            ),
            (
                "fmi3GetUInt64",
                std::mem::transmute::<*const (), Getter>(fmi3GetUInt64 as *const ()),
            ),
        ]
    };
    for (name, get) in getters {
        for n_values in [0, 3] {
            let status = unsafe { get(fmu.c, vr, 0, p, n_values) };
            assert_eq!(status, ERROR, "{name} nValues {n_values}");
            assert!(
                fmu.last_message()
                    .contains(&format!("{name} called in state Instantiated")),
                "{}",
                fmu.last_message()
            );
        }
    }
    unsafe {
        let (mut size, mut bin) = (0usize, ptr::null::<u8>());
        let status = fmi3GetBinary(
            fmu.c,
            vr,
            0,
            &mut size,
            &mut bin as *mut *const u8 as *mut c_void,
            2,
        );
        assert_eq!(status, ERROR);
        // Terminated: setters refused whatever the sizes.
        assert_eq!(
            fmi3EnterInitializationMode(fmu.c, false, 0.0, 0.0, false, 0.0),
            OK
        );
        assert_eq!(fmi3ExitInitializationMode(fmu.c), OK);
        assert_eq!(fmi3Terminate(fmu.c), OK);
        assert_eq!(fmi3SetFloat64(fmu.c, vr, 0, ptr::null(), 2), ERROR);
        assert!(fmu
            .last_message()
            .contains("fmi3SetFloat64 called in state Terminated"));
        assert_eq!(fmi3SetInt8(fmu.c, vr, 0, p, 0), ERROR);
        // Where the call is allowed, empty calls are fine and wrong sizes are refused.
        let mut x = 0.0;
        assert_eq!(fmi3GetFloat64(fmu.c, vr, 0, &mut x, 0), OK);
        assert_eq!(fmi3GetInt8(fmu.c, vr, 0, p, 0), OK);
        assert_eq!(fmi3GetInt8(fmu.c, vr, 0, p, 2), ERROR);
    }
}

#[test]
fn fmi3_refuses_a_start_beyond_the_time_resolution_and_a_step_time_absorbs() {
    use ballscrew::fmi::instance::MAX_START_TIME;
    for model_exchange in [false, true] {
        let fmu = Fmu::new("Shaker", model_exchange).unwrap();
        let st = unsafe { fmi3EnterInitializationMode(fmu.c, false, 0.0, 1e17, false, 0.0) };
        assert_eq!(st, ERROR);
        assert!(fmu.last_message().contains("shift the time origin"));
    }
    let fmu = Fmu::new("BallScrew", false).unwrap();
    // Refusals are logged with debug logging off (fmi3SetDebugLogging all off).
    assert_eq!(
        unsafe { fmi3SetDebugLogging(fmu.c, false, 0, ptr::null()) },
        OK
    );
    unsafe {
        assert_eq!(
            fmi3EnterInitializationMode(fmu.c, false, 0.0, MAX_START_TIME, false, 0.0),
            OK
        );
        assert_eq!(fmi3ExitInitializationMode(fmu.c), OK);
    }
    let (status, last) = fmu.step(MAX_START_TIME, 1e-12);
    assert_eq!((status, last), (ERROR, MAX_START_TIME));
    assert!(
        fmu.last_message().contains("t + h == t"),
        "{}",
        fmu.last_message()
    );
    let (status, last) = fmu.step(MAX_START_TIME, 1e-4);
    assert_eq!((status, last), (OK, MAX_START_TIME + 1e-4));
}
