"""The FMU against an independent NumPy/SciPy implementation of MODEL.md (reference_model.py).

Calculated parameters are recomputed from the contract's formulas (Hertz theory with SciPy's
elliptic integrals, Brent's method for κ and z_p); trajectories are integrated with
solve_ivp (DOP853, rtol 1e-11) and compared at the communication points.
"""

import math

import numpy as np
import pytest

import reference_model as ref
from fmu_support import LOAD_NAMES, STATE_NAMES, Slave

CALC = ["A", "K", "z_p", "c_r", "c_a", "c_phi_x", "c_phi_y", "M_hold"] + [f"f_nat_{i}" for i in range(1, 6)]

#: A non-default design, so that parameter plumbing cannot hide behind the defaults.
OTHER_DESIGN = dict(
    d_m=0.050, lead=0.010, D_ball=0.00635, alpha_0=math.radians(40.0), N_c=1.5, N_balls=20,
    m=7.2, I_x=0.41, I_y=0.39, F_preload=2500.0, f_s=0.52, f_n=0.56, E=2.1e11, nu=0.29,
    stiffness_factor=0.8, ball_layout=2, zeta_r=0.02, f_r=80.0, zeta_a=0.03, f_a=120.0, g=9.0,
)


def calculated(fmu_path, **params):
    with Slave(fmu_path) as s:
        s.initialize(**params)
        return dict(zip(CALC, s.get(*CALC))), s.get(*STATE_NAMES), s.get(*LOAD_NAMES)


def natural_frequencies(model, q):
    jac = model.jacobian(q)
    jac = 0.5 * (jac + jac.T)
    ev = np.linalg.eigvals(np.linalg.solve(np.diag(model.mass), jac))
    return np.sort(np.sqrt(ev.real)) / (2 * math.pi)


@pytest.mark.parametrize("design", ["default", "other"])
def test_calculated_parameters_match_independent_formulas(fmu_path, design):
    params = {} if design == "default" else OTHER_DESIGN
    calc, state, load = calculated(fmu_path, **params)
    p = ref.Params(**params)
    K = ref.hertz_K(p)
    z_p = ref.preload_offset(p, K)
    if design == "default":
        assert abs(K - 6.518e9) / 6.518e9 < 5e-4 and abs(z_p - 8.868e-6) / 8.868e-6 < 5e-4
    # K from the exact Hertz solution: both sides solve to machine precision.
    assert abs(calc["K"] - K) / K < 1e-10, (calc["K"], K)
    assert abs(calc["z_p"] - z_p) / z_p < 1e-10, (calc["z_p"], z_p)
    assert abs(calc["A"] - ref.A_of(p)) < 1e-18
    model = ref.Model(p, K=K, z_p=z_p)
    for name, expect in [("c_r", model.c_r), ("c_a", model.c_a), ("c_phi_x", model.c_phi_x),
                         ("c_phi_y", model.c_phi_y)]:
        assert abs(calc[name] - expect) <= 1e-13 * expect, (name, calc[name], expect)
    assert calc["M_hold"] == 0.0

    # The start state is the static equilibrium of the independent model.
    q_fmu = np.array(state[:5])
    assert state[5:] == [0.0] * 5
    residual = model.load(q_fmu) - np.array([p.m * p.g, 0, 0, 0, 0])
    assert np.all(np.abs(residual[:3]) < 1e-8 * p.F_preload), residual
    assert np.all(np.abs(residual[3:]) < 1e-8 * p.F_preload * p.d_m), residual
    q_ref = model.static_equilibrium(q_fmu)
    assert np.all(np.abs(q_fmu[:3] - q_ref[:3]) < 1e-13), (q_fmu, q_ref)
    assert np.all(np.abs(q_fmu[3:] - q_ref[3:]) < 1e-11), (q_fmu, q_ref)
    # The FMU's load outputs at that state.
    np.testing.assert_allclose(load, model.load(q_fmu), rtol=0, atol=1e-9 * p.F_preload)

    # Natural frequencies of the linearisation (numerical Jacobian: ~1e-6 relative).
    f_ref = natural_frequencies(model, q_fmu)
    f_fmu = [calc[f"f_nat_{i}"] for i in range(1, 6)]
    np.testing.assert_allclose(f_fmu, f_ref, rtol=2e-5)
    if design == "default":
        np.testing.assert_allclose(f_fmu, [201.04, 202.01, 1098.39, 1100.53, 1580.78], rtol=1e-4)


def test_deflection_angle_is_held_at_the_equilibrium(fmu_path):
    tilt = 2e-4
    calc0, state0, _ = calculated(fmu_path)
    calc, state, load = calculated(fmu_path, deflection_angle=tilt)
    assert state[4] - state0[4] == pytest.approx(tilt, rel=1e-9, abs=1e-15)
    assert state[5:] == [0.0] * 5
    p = ref.Params()
    model = ref.Model(p, K=calc["K"], z_p=calc["z_p"], M_hold=calc["M_hold"])
    residual = model.load(np.array(state[:5])) - np.array([p.m * p.g, 0, 0, 0, calc["M_hold"]])
    assert np.all(np.abs(residual) < 1e-8 * p.F_preload), residual
    assert abs(calc["M_hold"]) > 10.0  # 2e-4 rad against ~4.7e5 N·m/rad of rocking stiffness
    # The held state stays at rest: a short run does not move it.
    with Slave(fmu_path) as s:
        s.initialize(deflection_angle=tilt)
        rows = s.run(1e-3, 20, STATE_NAMES)
    drift = np.abs(np.array(rows) - np.array(state))
    assert drift[:, :3].max() < 1e-12 and drift[:, 3:5].max() < 1e-10, drift.max(axis=0)


EXCITED = dict(exc_F0=3000.0, exc_omega=1000.0)


@pytest.fixture(scope="module")
def excited_reference(fmu_path):
    """The reference trajectory of the excited default model over 0.02 s (shared by tests)."""
    h, n = 1e-4, 200
    with Slave(fmu_path) as s:
        s.initialize(**EXCITED)
        y0 = np.array(s.get(*STATE_NAMES))
        calc = dict(zip(CALC, s.get(*CALC)))
    p = ref.Params(**EXCITED)
    model = ref.Model(p)  # K and z_p computed independently
    t = h * np.arange(n + 1)
    y_ref = ref.integrate(model, y0, t)
    return dict(h=h, n=n, t=t, y0=y0, model=model, y_ref=y_ref, calc=calc)


def compare_to_reference(rows, y_ref, rel_amplitude):
    """Max error of x, y, z, phi_x, phi_y and their rates relative to each one's range."""
    y_fmu = np.array(rows)[:, :10]
    span = np.ptp(y_ref, axis=0)
    err = np.max(np.abs(y_fmu - y_ref[1:]), axis=0) / span
    bad = {STATE_NAMES[i]: (err[i], span[i]) for i in range(10) if not err[i] < rel_amplitude}
    return err, bad


def test_adaptive_trajectory_equals_independent_integration(fmu_path, excited_reference):
    r = excited_reference
    with Slave(fmu_path) as s:
        s.initialize(rel_tol=1e-10, abs_tol=1e-14, **EXCITED)
        names = STATE_NAMES + LOAD_NAMES + ["Q_max", "p_max"]
        rows, contacts = [], []
        for _ in range(r["n"]):
            s.step(r["h"])
            rows.append(s.reals(names))
            contacts.append(s.get("n_contact")[0])
    rows = np.array(rows)
    # The excitation really drives the model into the nonlinear range: balls lift off.
    assert min(contacts) < 40 and np.ptp(r["y_ref"][:, 4]) > 1e-3
    err, bad = compare_to_reference(rows, r["y_ref"], 1e-6)
    assert bad == {}, f"FMU (adaptive) differs from solve_ivp: {bad}"
    # Output loads and contact statistics are the contract's functions of the FMU's own state.
    model = r["model"]
    for k in range(0, r["n"], 7):
        q = rows[k, :5]
        load = model.load(q)
        np.testing.assert_allclose(rows[k, 10:15], load, rtol=0, atol=1e-9 * np.abs(load).max() + 1e-9)
        n_c, q_max, p_max = model.contact_outputs(q)
        assert contacts[k] == n_c, (k, contacts[k], n_c)
        assert rows[k, 15] == pytest.approx(q_max, rel=1e-9)
        assert rows[k, 16] == pytest.approx(p_max, rel=1e-9)


def test_rk4_trajectory_equals_independent_integration(fmu_path, excited_reference):
    r = excited_reference
    with Slave(fmu_path) as s:
        s.initialize(solver=1, step_size=1e-6, **EXCITED)
        rows = s.run(r["h"], r["n"], STATE_NAMES)
    err, bad = compare_to_reference(rows, r["y_ref"], 1e-6)
    assert bad == {}, f"FMU (RK4, h = 1e-6 s) differs from solve_ivp: {bad}"


def test_rk4_uses_whole_steps_within_each_communication_step(fmu_path):
    # step_size 3e-6 does not divide 1e-4: the FMU must use 34 steps of 1e-4/34 (the largest
    # step <= step_size that divides the span), which is also what a step_size just above
    # 1e-4/34 gives; identical substeps give identical bits.
    a = dict(solver=1, **EXCITED)
    with Slave(fmu_path) as s1, Slave(fmu_path, name="b") as s2:
        s1.initialize(step_size=3e-6, **a)
        s2.initialize(step_size=1e-4 / 34 * (1 + 1e-12), **a)
        r1 = s1.run(1e-4, 30, STATE_NAMES)
        r2 = s2.run(1e-4, 30, STATE_NAMES)
    assert r1 == r2


def test_tunable_excitation_keeps_its_phase_continuous(fmu_path):
    """exc_F0 switched on and exc_omega changed mid-run: ϑ = ω1·t1 + ω2·(t − t1)."""
    h = 1e-4
    w1, w2, t1 = 2000.0, 1500.0, 0.004
    with Slave(fmu_path) as s:
        s.initialize(rel_tol=1e-10, abs_tol=1e-14, exc_omega=w1)
        y_eq = np.array(s.get(*STATE_NAMES))
        at_rest = s.run(h, 40, STATE_NAMES)  # F0 = 0: nothing moves, but the phase runs
        assert np.max(np.abs(np.array(at_rest) - y_eq)) < 1e-12
        s.set(exc_F0=800.0, exc_omega=w2)
        rows = s.run(h, 80, STATE_NAMES)
    p = ref.Params()
    model = ref.Model(p)
    model.excitation = lambda t: 800.0 * math.sin(w1 * t1 + w2 * (t - t1))
    t = t1 + h * np.arange(81)
    y_ref = ref.integrate(model, y_eq, t)
    err, bad = compare_to_reference(rows, y_ref, 1e-6)
    assert bad == {}, bad
    # A phase restarted at zero (or jumped to ω2·t) would be far off.
    model.excitation = lambda t: 800.0 * math.sin(w2 * t)
    y_wrong = ref.integrate(model, y_eq, t)
    assert np.max(np.abs(y_wrong[:, 0] - y_ref[:, 0])) > 100 * np.max(np.abs(np.array(rows)[:, 0] - y_ref[1:, 0]))
