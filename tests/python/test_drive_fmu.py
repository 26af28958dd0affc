"""BallScrewDrive.fmu (target/fmu/, `cargo xtask fmu --all`) against the independent NumPy/SciPy
implementation of MODEL.md's feed drive (reference_model.DriveModel), through fmpy (co-simulation
with both solvers, Model Exchange with CVode), libcosim and Ecos.

The calculated parameters and the statics (start state, f_nat_1 … f_nat_7, k_axial) agree to
1e-9; forced runs (all seven inputs, excitation, Coulomb friction) to 1e-8 of each state's range.
"""

import math
import pathlib

import numpy as np
import pytest
from fmpy import simulate_fmu

import reference_model as ref
from fmu_support import Slave

STATES = ref.DRIVE_STATE_NAMES
SCREW_CALC = ["A", "K", "z_p", "c_r", "c_a", "c_phi_x", "c_phi_y", "M_hold"]
FREQS = [f"f_nat_{i}" for i in range(1, 8)]

#: A non-default drive, so that parameter plumbing cannot hide behind the defaults.
OTHER_DRIVE = dict(
    d_m=0.040, lead=0.010, F_preload=2200.0, N_balls=21, ball_layout=2, deflection_angle=1.5e-4,
    m=4.9, I_x=0.21, I_y=0.23, m_t=160.0, J_s=7.1e-4, J_m=2.1e-3, k_b=3.2e8, c_b=1500.0,
    k_c=2.2e4, c_c=0.8, c_s=2e-3, c_t=700.0, F_c=40.0, v_c=2e-3, phi_m_start=12.5,
)

#: A forced run: every input, the excitation, friction.
FORCED = dict(exc_F0=400.0, exc_omega=2500.0, F_c=60.0)
INPUTS = dict(F_x=50.0, F_y=-30.0, F_z=-120.0, M_x=0.8, M_y=1.2, T_m=0.6, F_t=350.0)


@pytest.fixture(scope="module")
def drive_path(fmu_path):
    path = pathlib.Path(fmu_path).with_name("BallScrewDrive.fmu")
    if not path.is_file():
        pytest.fail(f"{path} is missing: `cargo xtask fmu --all` writes it", pytrace=False)
    return str(path)


def reference_params(**params) -> ref.DriveParams:
    return ref.DriveParams(**{k: v for k, v in params.items() if k in ref.DriveParams.__dataclass_fields__})


@pytest.mark.parametrize("design", ["default", "other"])
def test_calculated_parameters_and_statics_match_the_reference(drive_path, design):
    params = {} if design == "default" else OTHER_DRIVE
    with Slave(drive_path) as s:
        s.initialize(**params)
        calc = dict(zip(SCREW_CALC + FREQS + ["k_axial", "p"], s.get(*SCREW_CALC, *FREQS, "k_axial", "p")))
        y0 = np.array(s.get(*STATES))
    p = reference_params(**params)
    model = ref.DriveModel(p)  # K, z_p, statics computed independently
    c = model.contact
    assert abs(calc["K"] - c.K) <= 1e-10 * c.K
    assert abs(calc["z_p"] - c.z_p) <= 1e-10 * c.z_p
    assert abs(calc["A"] - c.A) <= 1e-18
    for name in ["c_r", "c_a", "c_phi_x", "c_phi_y"]:
        assert abs(calc[name] - getattr(c, name)) <= 1e-13 * getattr(c, name), name
    assert calc["p"] == p.lead / (2 * math.pi)
    if design == "default":
        assert calc["M_hold"] == 0.0
    else:
        assert abs(calc["M_hold"] - model.M_hold) <= 1e-9 * abs(model.M_hold), (calc["M_hold"], model.M_hold)
        assert abs(model.M_hold) > 1.0
    # The start state: the contract's statics (phi_m held at phi_m_start).
    y_ref = model.initial_state()
    delta0 = (p.F_preload / (p.N_balls * c.K * math.sin(p.alpha_0))) ** (2 / 3)
    scale = np.array([delta0, delta0, delta0, delta0 / (0.5 * p.d_m), delta0 / (0.5 * p.d_m), 1.0, 1.0, delta0])
    scale = np.maximum(np.concatenate([scale, np.ones(8)]), np.abs(y_ref))
    err = np.abs(y0 - y_ref) / scale
    assert np.all(err <= 1e-9), dict(zip(STATES, err))
    assert y0[6] == p.phi_m_start and y0[5] == p.phi_m_start and y0[2] == 0.0
    # Natural frequencies with phi_m held, and the axial stiffness, from the analytic Hessian.
    f_ref = model.natural_frequencies()
    f_fmu = np.array([calc[n] for n in FREQS])
    np.testing.assert_allclose(f_fmu, f_ref, rtol=1e-9)
    assert abs(calc["k_axial"] - model.k_axial()) <= 1e-9 * model.k_axial()
    if design == "default":
        np.testing.assert_allclose(f_fmu, [201.038, 202.000, 242.832, 690.965, 1098.950, 1100.548, 2193.326], rtol=1e-5)
        assert abs(calc["k_axial"] - 2.3975e8) < 1e4


def reference_run(model, y0, h, n, inputs=(0.0,) * 7):
    t = h * np.arange(n + 1)
    return ref.integrate_drive(model, y0, t, inputs=tuple(inputs))


def compare(rows, y_ref, tol):
    span = np.ptp(y_ref, axis=0)
    err = np.max(np.abs(np.array(rows) - y_ref[1:]), axis=0) / np.where(span > 0, span, 1.0)
    return {STATES[i]: (err[i], span[i]) for i in range(16) if not err[i] <= tol}


@pytest.fixture(scope="module")
def forced_reference(drive_path):
    h, n = 1e-4, 100
    with Slave(drive_path) as s:
        s.initialize(**FORCED)
        y0 = np.array(s.get(*STATES))
    model = ref.DriveModel(reference_params(**FORCED))
    inputs = [INPUTS[k] for k in ref.DRIVE_INPUT_NAMES]
    return dict(h=h, n=n, y0=y0, model=model, inputs=inputs, y_ref=reference_run(model, y0, h, n, inputs))


@pytest.mark.parametrize("solver", ["adaptive", "rk4"])
def test_forced_runs_match_the_reference_to_1e_8(drive_path, forced_reference, solver):
    r = forced_reference
    settings = dict(rel_tol=1e-12, abs_tol=1e-17) if solver == "adaptive" else dict(solver=1, step_size=2.5e-7)
    extra = ["F_Nx", "F_Ny", "F_Nz", "M_Nx", "M_Ny", "F_a", "T_c", "u", "a_t", "alpha_m", "n_contact"]
    with Slave(drive_path) as s:
        s.initialize(**FORCED, **settings)
        s.set(**INPUTS)
        rows, outs = [], []
        for _ in range(r["n"]):
            s.step(r["h"])
            rows.append(s.get(*STATES))
            outs.append(s.get(*extra))
    bad = compare(rows, r["y_ref"], 1e-8)
    assert bad == {}, f"FMU ({solver}) differs from solve_ivp: {bad}"
    y_ref = r["y_ref"]
    # It is a forced run: the table moved, the screw turned, the shaft vibrated.
    assert np.ptp(y_ref[:, 7]) > 1e-5 and np.ptp(y_ref[:, 5]) > 1e-2 and np.ptp(y_ref[:, 4]) > 1e-7
    # Outputs are the contract's functions of the FMU's state.
    model = r["model"]
    for k in range(0, r["n"], 9):
        y = np.array(rows[k])
        o = model.outputs(y)
        dy = model.rhs((k + 1) * r["h"], y, tuple(r["inputs"]))
        expect = [o[n] for n in ["F_Nx", "F_Ny", "F_Nz", "M_Nx", "M_Ny", "F_a", "T_c", "u"]] + [dy[15], dy[14]]
        scale = [1.0] * 6 + [1.0, 1e-9] + [1.0, 1.0]
        for name, got, want, sc in zip(extra, outs[k], expect, scale):
            assert abs(got - want) <= 1e-9 * max(abs(want), sc), (k, name, got, want)
        _, _, _, delta, _ = model.contact.balls(model.contact_coords(y))
        assert outs[k][-1] == np.count_nonzero(delta > 0)


def test_the_semi_closed_statics_hold_a_table_force_with_minus_p_f_t(drive_path):
    """At the start equilibrium, T_m = -p F_t and a table force F_t: the accelerations the FMU
    reports for motor and table start at zero only with this sign."""
    f_t = 500.0
    with Slave(drive_path) as s:
        s.initialize()
        p = s.get("p")[0]
        s.set(F_t=f_t, T_m=-p * f_t)
        a_t, alpha_m = s.get("a_t", "alpha_m")
        s.set(T_m=p * f_t)
        alpha_wrong = s.get("alpha_m")[0]
    # F_t acts on the table at once (direct feedthrough), the motor torque on the rotor.
    assert a_t == pytest.approx(f_t / 100.0, rel=1e-12)
    assert alpha_m == pytest.approx(-p * f_t / 1.2e-3, rel=1e-9)
    assert alpha_wrong == pytest.approx(p * f_t / 1.2e-3, rel=1e-9)


def test_model_exchange_with_cvode_matches_the_reference(drive_path):
    names = STATES
    res = simulate_fmu(drive_path, stop_time=0.01, output_interval=1e-4, start_values={**FORCED, **INPUTS},
                       output=names, fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-10)
    model = ref.DriveModel(reference_params(**FORCED))
    inputs = [INPUTS[k] for k in ref.DRIVE_INPUT_NAMES]
    y0 = np.array([res[n][0] for n in names])
    y_ref = ref.integrate_drive(model, y0, res["time"], inputs=tuple(inputs))
    rows = np.array([[res[n][k] for n in names] for k in range(1, len(res))])
    # CVode's error control is the host's: 1e-10 relative, scaled by the FMU's nominals.
    bad = compare(rows, y_ref, 1e-5)
    assert bad == {}, bad
    assert np.ptp(y_ref[:, 7]) > 1e-5


def test_libcosim_runs_the_drive_as_fmpy_does(drive_path):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    step_ns, n = 100_000, 50
    execution = CosimExecution.from_step_size(step_size=step_ns)
    idx = execution.add_local_slave(local_slave=CosimLocalSlave(fmu_path=drive_path, instance_name="drive"))
    refs = {v.name.decode(): v.reference for v in execution.slave_variables(idx)}
    for name, value in {**FORCED, **INPUTS}.items():
        assert execution.real_initial_value(idx, refs[name], value), name
    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer=observer)
    rows = []
    for _ in range(n):
        assert execution.step()
        rows.append(observer.last_real_values(slave_index=idx, variable_references=[refs[s] for s in STATES]))
    with Slave(drive_path) as s:
        s.initialize(**FORCED)
        s.set(**INPUTS)
        y0 = np.array(s.get(*STATES))
        mine = []
        for k in range(n):
            t, t_next = k * step_ns / 1e9, (k + 1) * step_ns / 1e9
            s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=t_next - t)
            mine.append(s.get(*STATES))
    rows, mine = np.array(rows), np.array(mine)
    span = np.ptp(mine, axis=0)
    assert np.max(np.abs(rows - mine) / np.where(span > 0, span, 1.0)) <= 1e-12
    # And both against the reference, at the FMU's default tolerance (rel_tol 1e-8).
    model = ref.DriveModel(reference_params(**FORCED))
    y_ref = reference_run(model, y0, step_ns / 1e9, n, [INPUTS[k] for k in ref.DRIVE_INPUT_NAMES])
    bad = compare(rows, y_ref, 1e-5)
    assert bad == {}, bad


def test_ecos_runs_the_drive_as_fmpy_does(drive_path):
    try:
        import ecospy
    except OSError as e:  # the bundled libecosc.so did not load
        pytest.fail(f"ecospy's native library does not load ({e}); install Debian's libtbb12", pytrace=False)
    from ecospy import EcosSimulation, EcosSimulationStructure, SimulationListener

    ecospy.EcosLib.set_log_level("warn")
    h, n = 1e-4, 50
    values = {**FORCED, **INPUTS}
    rows = []
    with EcosSimulationStructure() as ss:
        ss.add_model("drive", drive_path)
        assert ss.add_parameter_set("forced", {f"drive::{k}": float(v) for k, v in values.items()})
        sim = EcosSimulation(structure=ss, step_size=h)
    try:

        class Recorder(SimulationListener):
            def post(self, info):
                rows.append([sim.get_real(f"drive::{v}") for v in STATES + list(values)])

        sim.add_listener("recorder", Recorder())
        assert sim.init(parameter_set="forced")
        sim.step(n)
        sim.terminate()
    finally:
        sim.free()
    rows = np.array(rows)
    # The values arrived (inputs and parameters alike).
    assert np.all(rows[:, 16:] == np.array(list(values.values())))
    with Slave(drive_path) as s:
        s.initialize(**FORCED)
        s.set(**INPUTS)
        mine = s.run(h, n, STATES)
    # Ecos calls fmi2DoStep with the same step h every step: the same bits as fmpy.
    assert np.array_equal(rows[:, :16], np.array(mine))
    assert np.ptp(rows[:, 7]) > 1e-6


CONTACT_OUTPUTS = ["F_Nx", "F_Ny", "F_Nz", "M_Nx", "M_Ny", "n_contact", "Q_max", "p_max"]


def test_the_contact_outputs_equal_the_ball_screw_fmus_at_the_same_contact_coordinates(drive_path, fmu_path):
    """The reduction through the packaged FMUs: BallScrewDrive.fmu evaluates BallScrew.fmu's
    contact at u = z − z_t + p·phi_s. With the table and the screw's rotation at zero (u = z
    exactly) every contact output equals BallScrew.fmu's bit for bit at the same shaft
    coordinates; with the table moved along the helix by 0.2 rad of the screw (u = z
    again, up to the rounding of z − z_t + p·phi_s) to 1e-9. The shaft's motion over time
    equals the ball screw's with table and rotation pinned (tests/drive.rs, bit for bit), which
    no FMU parameter can pin."""
    shaft = dict(x_start=2e-6, y_start=-1.5e-6, z_start=-8e-6, phi_x_start=1.2e-5, phi_y_start=-2.5e-5)
    with Slave(fmu_path, name="screw") as s:
        s.initialize(start_at_equilibrium=False, **shaft)
        screw = s.get(*CONTACT_OUTPUTS)
    assert screw[5] < 46 and abs(screw[2]) > 100.0  # a loaded, partly unloaded contact: a real test
    p = 0.016 / (2 * math.pi)
    turn = 0.2  # rad: p·turn = 0.51 mm, less than A, so each start value set alone is accepted
    for z_t, phi_s, tol in [(0.0, 0.0, 0.0), (p * turn, turn, 1e-9)]:
        with Slave(drive_path, name="drive") as d:
            # phi_s first: z_t_start is checked against the u it makes with the values already set.
            d.initialize(start_at_equilibrium=False, phi_s_start=phi_s, phi_m_start=phi_s, z_t_start=z_t, **shaft)
            drive = d.get(*CONTACT_OUTPUTS + ["u", "z"])
        assert drive[-2] == pytest.approx(drive[-1], abs=1e-15), (drive[-2], drive[-1])
        assert drive[5] == screw[5]
        for name, a, b in zip(CONTACT_OUTPUTS, drive, screw):
            assert abs(a - b) <= tol * max(abs(b), 1.0), f"{name}: drive {a!r}, ball screw {b!r} (phi_s {phi_s})"
