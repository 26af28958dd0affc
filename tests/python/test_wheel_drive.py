"""`ballscrew.DriveModel`, the feed drive BallScrewDrive in the wheel, against BallScrewDrive.fmu
stepped by fmpy and against `ballscrew drive` (modes, stiffness, frf, move): equal bit for bit
on the same points, with parameters that differ from the defaults so that a value that does not
reach the model shows.
"""

from __future__ import annotations

import csv
import pathlib
import re

import numpy as np
import pytest

import ballscrew
from fmu_support import Slave

# The non-default drive, the forcing and the inputs of the FMU's own tests, and its fixture.
from test_drive_fmu import FORCED, INPUTS, drive_path  # noqa: F401 - drive_path is a fixture
from test_drive_fmu import OTHER_DRIVE as OTHER
from test_wheel_api import cli, same

CALCULATED = ["A", "K", "z_p", "c_r", "c_a", "c_phi_x", "c_phi_y", "M_hold",
              *[f"f_nat_{i}" for i in range(1, 8)], "k_axial", "p"]


def sets(params: dict, flag: str = "--set") -> list[str]:
    return [a for k, v in params.items() for a in (flag, f"{k}={v!r}")]


def read_csv(path: pathlib.Path) -> dict[str, np.ndarray]:
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return {name: np.array([float(r[i]) for r in rows[1:]]) for i, name in enumerate(rows[0])}


def test_parameters_and_calculated_parameters_are_the_fmus(drive_path):
    names = [p["name"] for p in ballscrew.drive_parameters()]
    d = ballscrew.DriveModel(**OTHER)
    assert names == list(d.params) and {"m_t", "k_b", "phi_m_start", "d_m", "exc_omega"} <= set(names)
    assert d.params["N_balls"] == 21 and d.params["phi_m_start"] == 12.5
    calc = d.calculated()
    with Slave(drive_path) as s:
        s.initialize(**OTHER)
        fmu = dict(zip(CALCULATED, s.get(*CALCULATED)))
        y0 = s.get(*ballscrew.DRIVE_STATE_NAMES)
    for name in CALCULATED:
        assert same(calc[name], fmu[name]), name
    assert same(d.equilibrium(), y0)
    modes = d.modes()
    f = modes["frequencies"]
    assert same(f, [fmu[f"f_nat_{i}"] for i in range(1, 8)]) and np.all(np.diff(f) > 0)
    assert modes["coordinates"] == ["x", "y", "z", "phi_x", "phi_y", "phi_s", "z_t"]
    assert modes["shapes"].shape == (7, 7)
    np.testing.assert_allclose(modes["energy_shares"].sum(axis=1), 1.0, rtol=1e-12)
    # The default drive differs: the parameters reached the model.
    assert ballscrew.DriveModel().calculated()["k_axial"] != calc["k_axial"]


def test_modes_print_what_ballscrew_drive_modes_prints(bin_path):
    out = cli(bin_path, "drive", "modes", *sets(OTHER))
    d = ballscrew.DriveModel(**OTHER)
    modes = d.modes()
    printed = [float(v) for v in re.findall(r"f_nat_\d\s+([0-9.]+)", out)]
    assert np.allclose(printed, modes["frequencies"], rtol=0, atol=0.005 + 1e-9), (printed, modes["frequencies"])
    m = re.search(r"table axial mode: f_nat_(\d) = ([0-9.]+) Hz \(([0-9.]+) %", out)
    assert int(m.group(1)) == modes["table_mode"] + 1
    assert abs(float(m.group(3)) - 100 * modes["table_share"]) <= 0.05 + 1e-9
    k = float(re.search(r"k_axial = ([0-9.e+]+) N/m", out).group(1))
    assert abs(k / modes["k_axial"] - 1) < 5e-5


@pytest.mark.parametrize("solver", ["adaptive", "rk4"])
def test_simulate_equals_the_fmu_stepped_by_fmpy(drive_path, solver):
    settings = dict(rel_tol=1e-9) if solver == "adaptive" else dict(solver=1, step_size=2.5e-7)
    params = {**OTHER, **FORCED, **settings}
    h, n = 1e-4, 40
    t = h * np.arange(n + 1)
    f_t = 350.0 + 200.0 * np.sin(2 * np.pi * 300.0 * t)
    inputs = {**INPUTS, "F_t": f_t, "T_m": lambda tk: 0.6 + 40.0 * tk}
    res = ballscrew.DriveModel(**params).simulate(n * h, h, inputs=inputs)
    names = [*ballscrew.DRIVE_STATE_NAMES, *ballscrew.DRIVE_OUTPUT_NAMES]
    assert list(res) == ["time", *names]
    assert same(res["time"], t)
    with Slave(drive_path) as s:
        s.initialize(**params)
        rows = []
        # As a host: set the inputs at t_k, (read at t_0,) step, read after the step.
        for k in range(n):
            s.set(**{**INPUTS, "F_t": float(f_t[k]), "T_m": 0.6 + 40.0 * float(t[k])})
            if k == 0:
                rows.append(s.get(*names))
            s.step(h)
            rows.append(s.get(*names))
    fmu = np.array(rows, dtype=float)
    for i, name in enumerate(names):
        assert same(res[name], fmu[:, i]), name
    # A forced run: the table moved, the screw turned, the shaft vibrated, friction acted.
    assert np.ptp(res["z_t"]) > 1e-7 and np.ptp(res["phi_s"]) > 1e-4 and np.ptp(res["x"]) > 1e-9
    assert res["n_contact"].dtype == np.int64 and np.all(res["n_contact"] > 0)


def test_stiffness_equals_ballscrew_drive_stiffness(bin_path, tmp_path):
    cli(bin_path, "drive", "stiffness", *sets(OTHER), "--f-max", "9000", "--points", "31", "--out", str(tmp_path))
    ref = read_csv(tmp_path / "stiffness.csv")
    got = ballscrew.DriveModel(**OTHER).stiffness(f_max=9000.0, points=31)
    for name in ["F_t", "deflection", "k_tangent", "n_contact", "Q_max"]:
        assert same(got[name], ref[name]), name
    # Past the preload balls unload: fewer in contact, softer.
    assert got["n_contact"][-1] < got["n_contact"][0] and got["k_tangent"][-1] < got["k_tangent"][0]
    # At F_t = 0 the statics solved anew give the held equilibrium's k_axial (to rounding).
    assert abs(got["k_tangent"][0] / ballscrew.DriveModel(**OTHER).calculated()["k_axial"] - 1) < 1e-12
    mine = ballscrew.DriveModel(**OTHER).stiffness([0.0, 4500.0])
    assert same(mine["deflection"], ref["deflection"][[0, 15]])


def test_frf_equals_ballscrew_drive_frf(bin_path, tmp_path):
    cli(bin_path, "drive", "frf", *sets(OTHER), "--f-min", "30", "--f-max", "1200", "--points", "400",
        "--out", str(tmp_path))
    ref = read_csv(tmp_path / "compliance_frf.csv")
    frf = ballscrew.DriveModel(**OTHER).frf(f_min=30.0, f_max=1200.0, points=400)
    assert same(frf["f_Hz"], ref["f_Hz"])
    held = [k for k in ref if k.startswith("held_zt_over_Ft")]
    assert held == ["held_zt_over_Ft_m_per_N_Fp2200"]
    assert same(frf["held_abs"], ref[held[0]])
    assert same(frf["torque_to_table_abs"], ref["zt_over_Tm_m_per_Nm"])
    assert np.allclose(np.abs(frf["held"]), frf["held_abs"], rtol=1e-15, atol=0)
    # The peak of the held compliance lies near the table's axial mode.
    assert abs(frf["peak_Hz"] / frf["table_mode_Hz"] - 1) < 0.2
    # At low frequency the held compliance tends to 1/k_axial.
    low = ballscrew.DriveModel(**OTHER).frf([1e-3])["held"][0]
    assert abs(abs(low) * ballscrew.DriveModel(**OTHER).calculated()["k_axial"] - 1) < 1e-6


def test_closed_loop_compliance_equals_ballscrew_drive_frf(bin_path, tmp_path):
    motor = dict(k_t=1.1)
    cli(bin_path, "drive", "frf", *sets(OTHER), *sets(motor, "--motor"), "--f-min", "20", "--f-max", "400",
        "--points", "3", "--closed-loop-points", "3", "--out", str(tmp_path))
    ref = read_csv(tmp_path / "compliance_closed_loop.csv")
    d = ballscrew.DriveModel(**OTHER)
    got = d.closed_loop_compliance(ref["f_Hz"], motor=motor)
    assert same(got["f_Hz"], ref["f_Hz"])
    assert same(got["compliance"], ref["closed_loop_zt_over_Ft_m_per_N"])
    assert np.all(np.isfinite(got["compliance"])) and np.all(got["compliance"] > 0)
    # The feedback reaches the loop: the motor's encoder holds the table less well than its scale.
    semi = d.closed_loop_compliance(ref["f_Hz"][:1], motor=motor, feedback="semi-closed")
    assert semi["compliance"][0] != got["compliance"][0]


def test_move_equals_ballscrew_drive_move(bin_path, tmp_path):
    motor = dict(k_t=1.1, L=2.2e-3)
    axis = dict(distance=0.02, v_max=0.25)
    cli(bin_path, "drive", "move", *sets(OTHER), *sets(motor, "--motor"), *sets(axis, "--axis"),
        "--time", "0.12", "--force", "800", "--out", str(tmp_path))
    ref = read_csv(tmp_path / "move.csv")
    got = ballscrew.DriveModel(**OTHER).move(0.12, F_t=800.0, motor=motor, axis=axis)
    assert list(got) == ["t", "z_ref", "z_t", "e_pos", "v_t", "w_m", "i_cmd", "i", "T_m", "F_a", "n_contact"]
    for name in ref:
        assert same(got[name], ref[name]), name
    assert got["z_ref"][-1] > 0.01 and got["z_t"][-1] > 0.01


@pytest.mark.parametrize(
    "call, error, message",
    [
        (lambda: ballscrew.DriveModel(foo=1.0), ValueError, r"unknown parameter `foo` \(see docs/model.md for the names: d_m, .*m_t, "),
        (lambda: ballscrew.DriveModel(m_t=-1.0), ValueError, r"parameter `m_t` = -1 is invalid: must be in \[0\.001, 1000000\]"),
        (lambda: ballscrew.DriveModel(k_b=float("nan")), ValueError, r"parameter `k_b` = NaN is invalid"),
        (lambda: ballscrew.DriveModel(v_c="slow"), ValueError, r"parameter `v_c` = 'slow' is invalid: must be a number"),
        (lambda: ballscrew.DriveModel(start_at_equilibrium=False, z_t_start=0.01), ValueError, r"parameter `z_t_start` = 0\.01 is invalid"),
        (lambda: ballscrew.DriveModel(solver=1, step_size=3e-4), ValueError, r"parameter `step_size` = 0\.0003 is invalid: must be <= 2\.5 / \(2π·f_max\)"),
        (lambda: ballscrew.DriveModel().simulate(1e-3, 1e-4, inputs={"F_q": 1.0}), ValueError, r"unknown input `F_q` \(one of F_x, F_y, F_z, M_x, M_y, T_m, F_t\)"),
        (lambda: ballscrew.DriveModel().simulate(1e-3, 1e-4, inputs={"T_m": 1e9}), ValueError, r"input `T_m` = 1e9 is outside its range \[-1e8, 1e8\]"),
        (lambda: ballscrew.DriveModel().simulate(1e-3, 1e-4, inputs={"F_t": [1.0] * 3}), ValueError, r"input `F_t`: 3 values"),
        (lambda: ballscrew.DriveModel().simulate(1e-3, 3e-4), ValueError, r"not a whole number of dt_out"),
        (lambda: ballscrew.DriveModel().equilibrium(F_t=float("nan")), ValueError, r"F_t = NaN must be finite"),
        (lambda: ballscrew.DriveModel().equilibrium(shaft=[1.0, 2.0]), ValueError, r"shaft must be 5 finite numbers"),
        (lambda: ballscrew.DriveModel(k_b=0.0).equilibrium(F_t=10.0), ValueError, r"nothing holds the table axially"),
        (lambda: ballscrew.DriveModel().stiffness(points=1), ValueError, r"points = 1 must be an integer in 2\.\.=100000"),
        (lambda: ballscrew.DriveModel().stiffness([np.inf]), ValueError, r"forces must be 1 to 100000 finite"),
        (lambda: ballscrew.DriveModel().frf(f_min=10.0, f_max=5.0), ValueError, r"must satisfy 0 < f_min < f_max"),
        (lambda: ballscrew.DriveModel().frf(np.zeros((2, 2))), ValueError, r"f must be a 1-D array"),
        (lambda: ballscrew.DriveModel().closed_loop_compliance([0.0]), ValueError, r"f must be a 1-D array of frequencies in \(0, 1e5\] Hz"),
        (lambda: ballscrew.DriveModel().closed_loop_compliance([50.0], feedback="open"), ValueError, r"feedback `open` must be full-closed or semi-closed"),
        (lambda: ballscrew.DriveModel().closed_loop_compliance([0.01]), ValueError, r"at f = 0\.01 Hz, settle \+ 4 periods is more than 100 s"),
        (lambda: ballscrew.DriveModel().closed_loop_compliance([50.0], force=0.0), ValueError, r"force = 0 N must be finite, non-zero"),
        (lambda: ballscrew.DriveModel().closed_loop_compliance([50.0], motor={"k_t": -1.0}), ValueError, r"parameter `k_t` = -1 is invalid"),
        (lambda: ballscrew.DriveModel().move(0.0), ValueError, r"time = 0 s must be in \(0, 100\]"),
        (lambda: ballscrew.DriveModel().move(0.01, motor={"k_q": 1.0}), ValueError, r"unknown parameter `k_q`"),
        (lambda: ballscrew.DriveModel().move(0.01, axis={"v_max": -1.0}), ValueError, r"parameter `v_max` = -1 is invalid"),
    ],
)
def test_drive_errors(call, error, message):
    with pytest.raises(error, match=message):
        call()


def test_the_static_equilibrium_under_a_table_force_is_held_by_minus_p_f_t():
    d = ballscrew.DriveModel(**OTHER)
    f_t = 1500.0
    y = d.equilibrium(F_t=f_t)
    p = d.calculated()["p"]
    # At rest there with T_m = -p F_t: every acceleration is zero (to the statics' tolerance).
    res = d.replace(start_at_equilibrium=False, **{f"{n}_start": float(v) for n, v in zip(ballscrew.DRIVE_STATE_NAMES[:8], y[:8])}).simulate(
        1e-4, 1e-4, inputs={"F_t": f_t, "T_m": -p * f_t})
    assert abs(res["a_t"][0]) < 1e-6 and abs(res["alpha_m"][0]) < 1e-3
    assert abs(res["T_c"][0] - (-p * f_t)) < 1e-6 * p * f_t
