//! FMI 2.0 Model Exchange through the exported C functions: the state machine, the
//! derivatives against the library, the excitation phase as a state, refused states, FMU
//! states, directional derivatives and the co-simulation tolerance.

mod common;

use ballscrew::fmi::export::*;
use ballscrew::fmi::export_me::*;
use ballscrew::fmi::types::*;
use ballscrew::fmus::ballscrew::N_ME;
use ballscrew::model::{Applied, Model, Params, N_STATE};
use common::*;
use std::ptr;

const NX: usize = N_ME;

/// A Model Exchange instance of the ball screw.
fn me() -> Fmu {
    let (c, log) = instantiate(ballscrew::fmus::guid(), fmi2ModelExchange);
    assert!(!c.is_null(), "{:?}", log.0.lock().unwrap());
    Fmu { c, log }
}

/// Instantiated → … → ContinuousTimeMode with the given parameters set before initialization.
fn running(params: &[(&str, f64)]) -> Fmu {
    let fmu = me();
    assert_eq!(fmu.setup(0.0, None), OK);
    assert_eq!(fmu.set_reals(params), OK);
    assert_eq!(fmu.enter(), OK);
    assert_eq!(fmu.exit(), OK);
    let mut info = event_info();
    assert_eq!(unsafe { fmi2NewDiscreteStates(fmu.c, &mut info) }, OK);
    assert_eq!(info.newDiscreteStatesNeeded, fmi2False);
    assert_eq!(unsafe { fmi2EnterContinuousTimeMode(fmu.c) }, OK);
    fmu
}

fn states(fmu: &Fmu) -> [f64; NX] {
    let mut x = [0.0; NX];
    assert_eq!(
        unsafe { fmi2GetContinuousStates(fmu.c, x.as_mut_ptr(), NX) },
        OK
    );
    x
}

fn set_states(fmu: &Fmu, x: &[f64; NX]) -> fmi2Status {
    unsafe { fmi2SetContinuousStates(fmu.c, x.as_ptr(), NX) }
}

fn derivatives(fmu: &Fmu) -> [f64; NX] {
    let mut dx = [0.0; NX];
    assert_eq!(
        unsafe { fmi2GetDerivatives(fmu.c, dx.as_mut_ptr(), NX) },
        OK
    );
    dx
}

#[test]
fn derivatives_are_the_library_rhs_bit_for_bit() {
    let fmu = running(&[("exc_F0", 3000.0), ("exc_omega", 1000.0)]);
    let p = Params {
        exc_F0: 3000.0,
        exc_omega: 1000.0,
        ..Params::default()
    };
    let model = Model::new(p).unwrap();
    let x0 = states(&fmu);
    assert_eq!(x0[..5], model.derived().q_eq[..]);
    assert_eq!(x0[10], 0.0, "the phase starts at 0");
    // Any state, time and input: the FMU's derivatives are Model::rhs.
    let mut x = x0;
    x[0] += 2e-7;
    x[4] -= 1e-6;
    x[7] = 3e-3;
    x[10] = 0.7;
    assert_eq!(set_states(&fmu, &x), OK);
    assert_eq!(unsafe { fmi2SetTime(fmu.c, 0.0125) }, OK);
    assert_eq!(fmu.set_real("F_z", -250.0), OK);
    let dx = derivatives(&fmu);
    let mut expected = [0.0; N_STATE];
    let y: [f64; N_STATE] = x[..N_STATE].try_into().unwrap();
    let applied = Applied {
        inputs: [0.0, 0.0, -250.0, 0.0, 0.0],
        phase: 0.7,
    };
    model.rhs(&y, &applied, &mut expected);
    assert_eq!(dx[..N_STATE], expected[..]);
    assert_eq!(dx[10], 1000.0, "d(exc_phase)/dt = exc_omega");
    // The state outputs and the derivative variables read the same numbers.
    assert_eq!(fmu.real("z"), x[2]);
    assert_eq!(fmu.real("exc_phase"), 0.7);
    assert_eq!(fmu.real("der(v_z)"), expected[7]);
    let mut enter = 7;
    let mut terminate = 7;
    let status =
        unsafe { fmi2CompletedIntegratorStep(fmu.c, fmi2True, &mut enter, &mut terminate) };
    assert_eq!((status, enter, terminate), (OK, fmi2False, fmi2False));
}

#[test]
fn tuning_exc_omega_in_event_mode_keeps_the_force_continuous() {
    // Integrate the phase by hand to 0.01 s at ω1, switch to ω2 in event mode: the force
    // (through v̇) is the same just before and just after, and the phase keeps its value;
    // with a phase ω·t it would jump from ω1·t to ω2·t.
    let (w1, w2, t1) = (1000.0, 1700.0, 0.01);
    let fmu = running(&[("exc_F0", 6000.0), ("exc_omega", w1)]);
    let mut x = states(&fmu);
    x[10] = w1 * t1;
    assert_eq!(unsafe { fmi2SetTime(fmu.c, t1) }, OK);
    assert_eq!(set_states(&fmu, &x), OK);
    let before = derivatives(&fmu);
    assert_eq!(unsafe { fmi2EnterEventMode(fmu.c) }, OK);
    assert_eq!(fmu.set_real("exc_omega", w2), OK);
    let mut info = event_info();
    assert_eq!(unsafe { fmi2NewDiscreteStates(fmu.c, &mut info) }, OK);
    assert_eq!(info.valuesOfContinuousStatesChanged, fmi2False);
    assert_eq!(unsafe { fmi2EnterContinuousTimeMode(fmu.c) }, OK);
    let after = derivatives(&fmu);
    assert_eq!(
        states(&fmu),
        x,
        "the phase is a state: unchanged by the tuning"
    );
    assert_eq!(before[..N_STATE], after[..N_STATE]);
    assert_eq!((before[10], after[10]), (w1, w2));
    // The excitation is really there: v̇_x differs from the unforced one by F0·sin(ω1·t1)/m.
    let m = Params::default().m;
    let forced = 6000.0 * (w1 * t1).sin() / m;
    let fmu0 = running(&[]);
    assert_eq!(set_states(&fmu0, &x), OK);
    let unforced = derivatives(&fmu0);
    assert!(((before[5] - unforced[5]) / forced - 1.0).abs() < 1e-9);
    // A parameter cannot be changed in continuous-time mode.
    assert_eq!(fmu.set_real("exc_omega", w1), ERROR);
    assert!(fmu.logged(&["event mode only"]));
}

#[test]
fn states_beyond_the_contact_law_are_refused_and_change_nothing() {
    let fmu = running(&[]);
    let x0 = states(&fmu);
    let d0 = derivatives(&fmu);
    let a = fmu.real("A");
    for (k, bad) in [(2usize, 1.5 * a), (0, -2.0 * a), (3, 1.0), (7, f64::NAN)] {
        let mut x = x0;
        x[k] = bad;
        assert_eq!(set_states(&fmu, &x), ERROR, "state {k} = {bad}");
        assert_eq!(states(&fmu), x0);
        assert_eq!(derivatives(&fmu), d0);
    }
    assert!(fmu.logged(&[
        "fmi2SetContinuousStates",
        "`z`",
        "beyond the contact law",
        "step is too large"
    ]));
    assert!(fmu.logged(&["fmi2SetContinuousStates", "state 7 = NaN is not finite"]));
    // Just inside the range: finite derivatives.
    let mut x = x0;
    x[2] = 0.99 * a;
    assert_eq!(set_states(&fmu, &x), OK);
    assert!(derivatives(&fmu).iter().all(|d| d.is_finite()));
}

/// The state every Model Exchange function can be called in, by name, as a row of the
/// call-order matrix: which functions return fmi2OK there.
#[test]
fn call_order_matrix() {
    use ballscrew::fmi::instance::Phase;
    type Call = fn(&Fmu) -> fmi2Status;
    let calls: [(&str, Call); 10] = [
        ("fmi2SetTime", |f| unsafe { fmi2SetTime(f.c, 0.0) }),
        ("fmi2SetContinuousStates", |f| {
            let x = [0.0; NX];
            unsafe { fmi2SetContinuousStates(f.c, x.as_ptr(), NX) }
        }),
        ("fmi2GetContinuousStates", |f| {
            let mut x = [0.0; NX];
            unsafe { fmi2GetContinuousStates(f.c, x.as_mut_ptr(), NX) }
        }),
        ("fmi2GetDerivatives", |f| {
            let mut x = [0.0; NX];
            unsafe { fmi2GetDerivatives(f.c, x.as_mut_ptr(), NX) }
        }),
        ("fmi2GetNominalsOfContinuousStates", |f| {
            let mut x = [0.0; NX];
            unsafe { fmi2GetNominalsOfContinuousStates(f.c, x.as_mut_ptr(), NX) }
        }),
        ("fmi2GetEventIndicators", |f| unsafe {
            fmi2GetEventIndicators(f.c, ptr::null_mut(), 0)
        }),
        ("fmi2EnterEventMode", |f| unsafe { fmi2EnterEventMode(f.c) }),
        ("fmi2NewDiscreteStates", |f| {
            let mut info = event_info();
            unsafe { fmi2NewDiscreteStates(f.c, &mut info) }
        }),
        ("fmi2EnterContinuousTimeMode", |f| unsafe {
            fmi2EnterContinuousTimeMode(f.c)
        }),
        ("fmi2CompletedIntegratorStep", |f| {
            let (mut e, mut t) = (0, 0);
            unsafe { fmi2CompletedIntegratorStep(f.c, fmi2True, &mut e, &mut t) }
        }),
    ];
    // Phase → the functions allowed in it (Reference-FMUs' masks).
    let phases: [(Phase, &[&str]); 5] = [
        (Phase::Instantiated, &["fmi2GetNominalsOfContinuousStates"]),
        (
            Phase::InitializationMode,
            &["fmi2GetContinuousStates", "fmi2GetEventIndicators"],
        ),
        (
            Phase::EventMode,
            &[
                "fmi2SetTime",
                "fmi2GetContinuousStates",
                "fmi2GetDerivatives",
                "fmi2GetNominalsOfContinuousStates",
                "fmi2GetEventIndicators",
                "fmi2EnterEventMode",
                "fmi2NewDiscreteStates",
                "fmi2EnterContinuousTimeMode",
            ],
        ),
        (
            Phase::ContinuousTimeMode,
            &[
                "fmi2SetTime",
                "fmi2SetContinuousStates",
                "fmi2GetContinuousStates",
                "fmi2GetDerivatives",
                "fmi2GetNominalsOfContinuousStates",
                "fmi2GetEventIndicators",
                "fmi2EnterEventMode",
                "fmi2CompletedIntegratorStep",
            ],
        ),
        (
            Phase::Terminated,
            &[
                "fmi2GetContinuousStates",
                "fmi2GetDerivatives",
                "fmi2GetNominalsOfContinuousStates",
                "fmi2GetEventIndicators",
            ],
        ),
    ];
    let reach = |phase: Phase| {
        let fmu = me();
        if phase != Phase::Instantiated {
            assert_eq!(fmu.enter(), OK);
        }
        if matches!(
            phase,
            Phase::EventMode | Phase::ContinuousTimeMode | Phase::Terminated
        ) {
            assert_eq!(fmu.exit(), OK);
        }
        if phase == Phase::ContinuousTimeMode {
            assert_eq!(unsafe { fmi2EnterContinuousTimeMode(fmu.c) }, OK);
        }
        if phase == Phase::Terminated {
            assert_eq!(unsafe { fmi2Terminate(fmu.c) }, OK);
        }
        fmu
    };
    for (phase, allowed) in phases {
        for (name, call) in calls {
            let fmu = reach(phase);
            fmu.clear_log();
            let status = call(&fmu);
            if allowed.contains(&name) {
                assert_eq!(status, OK, "{name} in {phase}: {:?}", fmu.messages());
            } else {
                assert_eq!(status, ERROR, "{name} in {phase}");
                assert!(
                    fmu.logged(&[name, &format!("called in state {phase}")]),
                    "{name} in {phase}: {:?}",
                    fmu.messages()
                );
            }
        }
    }
    // Co-simulation functions in a Model Exchange instance and the converse.
    let fmu = reach(Phase::EventMode);
    assert_eq!(fmu.step(0.0, 1e-4), ERROR);
    assert!(fmu.logged(&["fmi2DoStep is a co-simulation function", "Model Exchange"]));
    let cs = Fmu::new();
    cs.init();
    assert_eq!(unsafe { fmi2EnterEventMode(cs.c) }, ERROR);
    assert!(cs.logged(&["fmi2EnterEventMode is a Model Exchange function"]));
    // Wrong sizes.
    let fmu = reach(Phase::ContinuousTimeMode);
    let mut x = [0.0; 4];
    assert_eq!(
        unsafe { fmi2GetDerivatives(fmu.c, x.as_mut_ptr(), 4) },
        ERROR
    );
    assert!(fmu.logged(&["nx = 4, but BallScrew has 11 continuous states"]));
    assert_eq!(
        unsafe { fmi2GetEventIndicators(fmu.c, x.as_mut_ptr(), 1) },
        ERROR
    );
    assert!(fmu.logged(&["no event indicators"]));
}

#[test]
fn fmu_states_work_in_model_exchange() {
    let fmu = running(&[("exc_F0", 100.0), ("exc_omega", 50.0)]);
    let mut x = states(&fmu);
    x[1] = 1e-7;
    x[10] = 2.0;
    assert_eq!(set_states(&fmu, &x), OK);
    assert_eq!(unsafe { fmi2SetTime(fmu.c, 0.5) }, OK);
    let saved = fmu.get_state();
    let bytes = fmu.serialize(saved);
    let dx = derivatives(&fmu);
    let mut other = x;
    other[1] = -3e-7;
    other[10] = 5.0;
    assert_eq!(set_states(&fmu, &other), OK);
    assert_ne!(derivatives(&fmu), dx);
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, saved) }, OK);
    assert_eq!(states(&fmu), x);
    assert_eq!(derivatives(&fmu), dx);
    // Deserialized into a fresh instance: same phase (continuous-time mode), states, time.
    let fresh = me();
    let (status, restored) = fresh.deserialize(&bytes);
    assert_eq!(status, OK);
    assert_eq!(unsafe { fmi2SetFMUstate(fresh.c, restored) }, OK);
    assert_eq!(states(&fresh), x);
    assert_eq!(derivatives(&fresh), dx);
    assert_eq!(set_states(&fresh, &x), OK, "in continuous-time mode");
    // A co-simulation instance refuses a Model Exchange state.
    let cs = Fmu::new();
    let (status, st) = cs.deserialize(&bytes);
    assert_eq!(status, OK);
    assert_eq!(unsafe { fmi2SetFMUstate(cs.c, st) }, ERROR);
    assert!(cs.logged(&["saved by a Model Exchange instance"]));
    fmu.free_state(saved);
    fresh.free_state(restored);
    cs.free_state(st);
}

#[test]
fn directional_derivatives_match_central_differences_and_refuse_other_references() {
    // At a deflected, excited state: ∂ẋ/∂x column by column against central differences.
    let fmu = running(&[("exc_F0", 2000.0), ("exc_omega", 300.0)]);
    let mut x = states(&fmu);
    x[0] += 3e-7;
    x[3] += 2e-6;
    x[10] = 1.1;
    assert_eq!(set_states(&fmu, &x), OK);
    let mut nominal = [0.0; NX];
    assert_eq!(
        unsafe { fmi2GetNominalsOfContinuousStates(fmu.c, nominal.as_mut_ptr(), NX) },
        OK
    );
    let refs: Vec<u32> = ballscrew::fmus::ballscrew::state_refs().to_vec();
    let der: Vec<u32> = ballscrew::fmus::ballscrew::derivative_refs().to_vec();
    for j in 0..NX {
        let mut col = [0.0; NX];
        let status = unsafe {
            fmi2GetDirectionalDerivative(
                fmu.c,
                der.as_ptr(),
                NX,
                &refs[j],
                1,
                &1.0,
                col.as_mut_ptr(),
            )
        };
        assert_eq!(status, OK);
        let h = 1e-4 * nominal[j];
        let mut xp = x;
        xp[j] += h;
        assert_eq!(set_states(&fmu, &xp), OK);
        let fp = derivatives(&fmu);
        let mut xm = x;
        xm[j] -= h;
        assert_eq!(set_states(&fmu, &xm), OK);
        let fm = derivatives(&fmu);
        assert_eq!(set_states(&fmu, &x), OK);
        let scale = col.iter().fold(0.0_f64, |m, v| m.max(v.abs())).max(1e-300);
        for i in 0..NX {
            let fd = (fp[i] - fm[i]) / (2.0 * h);
            assert!(
                (col[i] - fd).abs() <= 1e-6 * scale,
                "∂ẋ{i}/∂x{j}: analytic {} central difference {fd}",
                col[i]
            );
        }
    }
    // Refused: Q_max (a maximum over the balls), a parameter as known.
    let mut d = 0.0;
    let q = vr("Q_max");
    assert_eq!(
        unsafe { fmi2GetDirectionalDerivative(fmu.c, &q, 1, &refs[0], 1, &1.0, &mut d) },
        ERROR
    );
    assert!(fmu.logged(&["`Q_max` has no partial derivatives"]));
    let m = vr("m");
    assert_eq!(
        unsafe { fmi2GetDirectionalDerivative(fmu.c, &der[5], 1, &m, 1, &1.0, &mut d) },
        ERROR
    );
    assert!(fmu.logged(&["`m`", "not a known", "continuous states and inputs"]));
    // A finite seed so large that the product overflows: an error, not an infinite value
    // with fmi2OK (∂v̇_x/∂x is the radial stiffness over the mass, above 1e5 1/s²).
    d = 7.0;
    assert_eq!(
        unsafe { fmi2GetDirectionalDerivative(fmu.c, &der[5], 1, &refs[0], 1, &1e305, &mut d) },
        ERROR
    );
    assert!(fmu.logged(&["dvUnknown[0]", "is not finite"]));
    assert_eq!(d, 7.0, "nothing written");
}

#[test]
fn declared_derivative_dependencies_cover_the_jacobian_sparsity() {
    // With a held tilt and an excitation every coupling the contact has is active.
    let fmu = running(&[
        ("exc_F0", 2000.0),
        ("exc_omega", 300.0),
        ("deflection_angle", 1e-4),
    ]);
    let mut x = states(&fmu);
    x[1] += 1e-7;
    x[10] = 0.3;
    assert_eq!(set_states(&fmu, &x), OK);
    let refs = ballscrew::fmus::ballscrew::state_refs();
    let der = ballscrew::fmus::ballscrew::derivative_refs();
    use ballscrew::fmi::FmuModel;
    type B = ballscrew::fmus::ballscrew::BallScrewFmu;
    let mut coupled_rotation_translation = false;
    for (j, known) in refs.iter().enumerate() {
        let mut col = [0.0; NX];
        let status = unsafe {
            fmi2GetDirectionalDerivative(fmu.c, der.as_ptr(), NX, known, 1, &1.0, col.as_mut_ptr())
        };
        assert_eq!(status, OK);
        for (i, &v) in col.iter().enumerate() {
            let (deps, _) = B::derivative_dependencies(i);
            if v != 0.0 {
                assert!(deps.contains(&j), "∂ẋ{i}/∂x{j} = {v} but not declared");
            }
            if (5..7).contains(&i) && (3..5).contains(&j) && v != 0.0 {
                coupled_rotation_translation = true;
            }
        }
    }
    assert!(coupled_rotation_translation);
}

#[test]
fn co_simulation_tolerance_sets_rel_tol_unless_set_explicitly() {
    let fmu = Fmu::new();
    let setup = |fmu: &Fmu, tol: f64| unsafe {
        fmi2SetupExperiment(fmu.c, fmi2True, tol, 0.0, fmi2False, 0.0)
    };
    assert_eq!(setup(&fmu, 1e-6), OK);
    assert_eq!(fmu.enter(), OK);
    assert_eq!(fmu.real("rel_tol"), 1e-6);
    assert!(fmu.logged(&["tolerance 1e-6 sets `rel_tol`"]));
    // Set explicitly before: the explicit value wins.
    let fmu = Fmu::new();
    assert_eq!(fmu.set_real("rel_tol", 1e-10), OK);
    assert_eq!(setup(&fmu, 1e-6), OK);
    assert_eq!(fmu.enter(), OK);
    assert_eq!(fmu.real("rel_tol"), 1e-10);
    assert!(fmu.logged(&["`rel_tol` was set explicitly and wins"]));
    // Set explicitly after: it wins too.
    let fmu = Fmu::new();
    assert_eq!(setup(&fmu, 1e-6), OK);
    assert_eq!(fmu.enter(), OK);
    assert_eq!(fmu.set_real("rel_tol", 1e-9), OK);
    assert_eq!(fmu.real("rel_tol"), 1e-9);
    // The solver uses it: a run with tolerance 1e-4 is the run with rel_tol = 1e-4, bit for
    // bit, and not the default run.
    let run = |tolerance: Option<f64>, rel_tol: Option<f64>| {
        let fmu = Fmu::new();
        if let Some(t) = tolerance {
            assert_eq!(setup(&fmu, t), OK);
        }
        if let Some(r) = rel_tol {
            assert_eq!(fmu.set_real("rel_tol", r), OK);
        }
        assert_eq!(fmu.enter(), OK);
        assert_eq!(fmu.set_real("F_z", 800.0), OK);
        assert_eq!(fmu.exit(), OK);
        for n in 0..50 {
            assert_eq!(fmu.step(n as f64 * 1e-4, 1e-4), OK);
        }
        fmu.reals(&["z", "v_z"])
    };
    let by_tolerance = run(Some(1e-4), None);
    assert_eq!(by_tolerance, run(None, Some(1e-4)));
    assert_ne!(by_tolerance, run(None, None));
    // Out of range: ignored with a warning, the default stays.
    let fmu = Fmu::new();
    assert_eq!(setup(&fmu, 2.0), OK);
    assert!(fmu.logged(&["tolerance 2e0 not used for `rel_tol`"]));
    assert_eq!(fmu.enter(), OK);
    assert_eq!(fmu.real("rel_tol"), Params::default().rel_tol);
    // Reset forgets what was set explicitly.
    let fmu = Fmu::new();
    assert_eq!(fmu.set_real("rel_tol", 1e-10), OK);
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, OK);
    assert_eq!(setup(&fmu, 1e-5), OK);
    assert_eq!(fmu.enter(), OK);
    assert_eq!(fmu.real("rel_tol"), 1e-5);
}

#[test]
fn shaker_model_exchange_is_the_companion_rhs() {
    let entry = ballscrew::fmus::model("Shaker").unwrap();
    let (c, log) = instantiate((entry.guid)(), fmi2ModelExchange);
    assert!(!c.is_null(), "{:?}", log.0.lock().unwrap());
    let fmu = Fmu { c, log };
    assert_eq!(fmu.enter(), OK);
    assert_eq!(fmu.exit(), OK);
    assert_eq!(unsafe { fmi2EnterContinuousTimeMode(fmu.c) }, OK);
    let x = [2.0, 1e-5, -0.01];
    assert_eq!(unsafe { fmi2SetContinuousStates(fmu.c, x.as_ptr(), 3) }, OK);
    let vrs = [30u32, 31, 32];
    let u = [1.5, 2e-6, 0.003];
    assert_eq!(
        unsafe { fmi2SetReal(fmu.c, vrs.as_ptr(), 3, u.as_ptr()) },
        OK
    );
    let mut dx = [0.0; 3];
    assert_eq!(unsafe { fmi2GetDerivatives(fmu.c, dx.as_mut_ptr(), 3) }, OK);
    let p = ballscrew::companions::shaker::ShakerParams::default();
    let d = p.derived();
    let f = p.k_stinger * (x[1] - (u[1] - p.z_ref)) + p.c_stinger * (x[2] - u[2]);
    let expected = [
        (u[0] - p.R * x[0] - p.Bl * x[2]) / p.L,
        x[2],
        (p.Bl * x[0] - d.k_susp * x[1] - d.c_susp * x[2] - f) / p.m_a,
    ];
    for k in 0..3 {
        assert!(
            (dx[k] - expected[k]).abs() <= 1e-12 * expected[k].abs(),
            "{k}"
        );
    }
    // ∂F/∂z_load = −k_stinger, from the directional derivative.
    let mut dfdz = 0.0;
    assert_eq!(
        unsafe { fmi2GetDirectionalDerivative(fmu.c, &43, 1, &31, 1, &1.0, &mut dfdz) },
        OK
    );
    assert_eq!(dfdz, -p.k_stinger);
}
