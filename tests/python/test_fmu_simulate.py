"""fmpy.simulate_fmu, the way a user first runs the FMU: defaults, then with input signals."""

import math

import numpy as np
from fmpy import simulate_fmu

import reference_model as ref
from reference_model import LOAD_NAMES, STATE_NAMES

MG = 5.84 * 9.81


def test_simulate_with_defaults_stays_at_the_equilibrium(fmu_path):
    out = STATE_NAMES + LOAD_NAMES + ["n_contact", "Q_max", "p_max", "K", "z_p"]
    res = simulate_fmu(fmu_path, output=out)
    assert len(res) >= 10 and res["time"][-1] > 0
    for n in STATE_NAMES[:5]:
        assert np.ptp(res[n]) < 1e-12, (n, np.ptp(res[n]))
    for n in STATE_NAMES[5:]:
        assert np.max(np.abs(res[n])) < 1e-9, (n, np.max(np.abs(res[n])))
    assert np.max(np.abs(res["F_Nx"] / MG - 1.0)) < 1e-6
    for n in ("F_Ny", "F_Nz"):
        assert np.max(np.abs(res[n])) < 1e-6 * MG, n
    assert np.all(res["n_contact"] == 46)
    assert abs(res["K"][0] - 6.518e9) / 6.518e9 < 1e-4
    assert abs(res["z_p"][0] - 8.868e-6) / 8.868e-6 < 1e-4
    # Each section carries the preload: the largest ball load is near F_preload/(N·sin α0).
    assert 0.9 < res["Q_max"][0] / (1690.0 / (23 * math.sin(math.pi / 4))) < 1.3
    assert 1e9 < res["p_max"][0] < 4.2e9


def test_simulate_with_axial_step_input_settles_at_the_static_displacement(fmu_path):
    """F_z = 100 N from t = 0: after ~20 axial decay times (2m/c_a = 73 ms) the shaft rests at
    the static solution of the independent model."""
    F = 100.0
    signals = np.array([(0.0, F), (2.0, F)], dtype=[("time", np.double), ("F_z", np.double)])
    res = simulate_fmu(fmu_path, stop_time=1.5, output_interval=1e-3, input=signals,
                       output=STATE_NAMES + ["F_Nz", "K", "z_p"])
    model = ref.Model(ref.Params())
    y0 = [res[n][0] for n in STATE_NAMES]
    q_eq = model.static_equilibrium(np.zeros(5))
    q_loaded = model.static_equilibrium(q_eq, inputs=(0, 0, F, 0, 0))
    dz_ref = q_loaded[2] - q_eq[2]
    dz_fmu = res["z"][-1] - res["z"][0]
    assert abs(res["z"][0] - q_eq[2]) < 1e-13 and y0[7] == 0.0
    assert abs(dz_fmu - dz_ref) < 1e-4 * abs(dz_ref), (dz_fmu, dz_ref)
    # Linear estimate F/k_axial (k_axial = ∂F_Nz/∂z at rest): the preload keeps it close.
    k_axial = model.jacobian(q_eq)[2, 2]
    assert abs(dz_fmu / (F / k_axial) - 1.0) < 0.02
    assert abs(res["F_Nz"][-1] - F) < 1e-3 * F
    # It did vibrate on the way (first axial swing overshoots the static value).
    assert np.max(res["z"] - res["z"][0]) > 1.3 * dz_ref


def test_ramp_input_with_input_derivatives_follows_the_ramp(fmu_path):
    """A linear F_z ramp set with fmi2SetRealInputDerivatives: the FMU extrapolates inputs
    inside each step to first order, so with exact derivatives its trajectory is the
    continuous ramp's; without them the input is held over each step.

    (Through the low-level API: fmpy 0.3.32's simulate_fmu(set_input_derivatives=True) only
    works for FMUs with exactly 9 continuous inputs — its derivative buffer has a fixed size.)"""
    from fmu_support import Slave

    rate, h, n = 5e4, 5e-4, 20  # 0 → 500 N over 10 ms
    runs = {}
    for with_derivatives in (True, False):
        with Slave(fmu_path) as s:
            s.initialize(rel_tol=1e-10, abs_tol=1e-14)
            y0 = s.get(*STATE_NAMES)
            rows = []
            for k in range(n):
                s.set(F_z=rate * s.time)
                if with_derivatives:
                    s.fmu.setRealInputDerivatives([s.vr("F_z")], [1], [rate])
                s.step(h)
                rows.append(s.get(*STATE_NAMES))
            runs[with_derivatives] = np.array(rows)
    model = ref.Model(ref.Params())
    t = h * np.arange(n + 1)
    y_ref = ref.integrate(model, y0, t, inputs=lambda tt: (0.0, 0.0, rate * tt, 0.0, 0.0))[1:]
    z_span = np.ptp(y_ref[:, 2])
    err = np.max(np.abs(runs[True][:, 2] - y_ref[:, 2])) / z_span
    err_held = np.max(np.abs(runs[False][:, 2] - y_ref[:, 2])) / z_span
    assert err < 1e-6, err
    assert err_held > 100 * err, (err_held, err)
