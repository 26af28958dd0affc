"""What the axis values in systems/feed_drive.ssd must do, checked the same way in every master
(the fmpy master, libcosim from the .ssd and from the .ssp, Ecos from the .ssp).

The .ssd sets six values that differ from the FMUs' own defaults. For each, one check on the
recorded signals fails when the master runs the FMU's default instead
(test_feed_drive_system.py drops them one at a time):

  FeedAxisController.distance 0.02 m (0.1)   the table ends within 1 µm of z_0 + distance and
                                             stays there over the last 0.1 s
  FeedAxisController.v_max 0.25 m/s (0.5)    the reference speed's plateau is v_max (1e-9), and
                                             the table's peak speed is within 5 % of it
                                             (measured +3.7 %, the corner's overshoot)
  FeedAxisController.a_max 4 m/s² (5)        the reference speed ramps at a_max (1e-4)
  ServoMotor.k_t 0.95 N·m/A (0.8)            T_m = k_t·i at every step (1e-12)
  ServoMotor.k_e 0.95 V·s/rad (0.8)          the back-EMF identified from the recorded voltage,
                                             current and speed through L·di/dt = u − R·i − k_e·w
                                             is k_e within 1e-3 (measured 8e-8)
  BallScrewDrive.m_t 150 kg (100)            the table mass identified from the angular
                                             momentum the motor's torque gave the drive train
                                             by the speed peak, ∫(T_m − friction)dt =
                                             J_m·w_m + J_s·w_s + p·m_t·v_t, is m_t within 1e-3
                                             (measured 1.3e-6)

Besides, every master reads the six values back (recorded like signals) and they equal the
.ssd's exactly.
"""

from __future__ import annotations

import os
import pathlib

import numpy as np

import rig_checks as rc
import system_master as sm

ROOT = pathlib.Path(__file__).resolve().parents[2]
SSD = str(ROOT / "systems" / "feed_drive.ssd")
SSP = str(ROOT / "target" / "system" / "feed_drive.ssp")
#: The .ssd's one parameter set (Ecos applies it only when named).
PARAMETER_SET = "axis"

#: The values the axis changes from the FMUs' defaults (the .ssd must agree).
AXIS_VALUES = {
    "FeedAxisController.distance": 0.02,
    "FeedAxisController.v_max": 0.25,
    "FeedAxisController.a_max": 4.0,
    "ServoMotor.k_t": 0.95,
    "ServoMotor.k_e": 0.95,
    "BallScrewDrive.m_t": 150.0,
}

#: Which check each value is seen by (the keys of failures()).
CHECK_OF = {
    "FeedAxisController.distance": "target",
    "FeedAxisController.v_max": "speed",
    "FeedAxisController.a_max": "acceleration",
    "ServoMotor.k_t": "k_t",
    "ServoMotor.k_e": "k_e",
    "BallScrewDrive.m_t": "m_t",
}

#: States and outputs compared between masters (none with direct feedthrough).
COMPARED = [
    "BallScrewDrive.z_t",
    "BallScrewDrive.v_t",
    "BallScrewDrive.w_m",
    "BallScrewDrive.w_s",
    "FeedAxisController.z_ref",
    "FeedAxisController.v_ref",
    "FeedAxisController.e_pos",
    "FeedAxisController.i_cmd",
    "ServoMotor.T_m",
    "ServoMotor.i",
    "ServoMotor.u",
]
RECORDED = COMPARED + list(AXIS_VALUES)


def require_ssp() -> None:
    rc.require_ssp(SSD, SSP)


def value(sysd, defaults: dict, key: str):
    """The .ssd's value of `key`, or the FMU's default where the .ssd does not set it."""
    comp, name = key.split(".", 1)
    params = sysd.components[comp].parameters
    return params[name][1] if name in params else defaults[key]


def check_readback(res: dict, sysd) -> None:
    """Every axis value, as the master reads it back at every step, equals the .ssd's."""
    for key in AXIS_VALUES:
        want = rc.ssd_value(sysd, key)
        got = np.unique(res[key])
        assert got.tolist() == [want], f"{key}: the master reads {got} back, the .ssd sets {want}"


def _cumulative(t: np.ndarray, y: np.ndarray) -> np.ndarray:
    return np.concatenate([[0.0], np.cumsum(0.5 * (y[1:] + y[:-1]) * np.diff(t))])


def consequences(res: dict, sysd, defaults: dict) -> dict[str, float]:
    """The measured quantities the checks are made on. `res`: rows at t_1 … t_N (row 0, at
    rest, is prepended here: every master starts from the static equilibrium at rest)."""
    v = lambda key: value(sysd, defaults, key)  # noqa: E731
    t = np.concatenate([[sysd.start_time], res["time"]])
    r = {k: np.concatenate([[0.0], res[k]]) for k in COMPARED}
    target = v("FeedAxisController.z_0") + v("FeedAxisController.distance")
    z = r["BallScrewDrive.z_t"]
    last = t >= t[-1] - 0.1
    v_ref = r["FeedAxisController.v_ref"]
    # The first ramp: reference speed between 5 % and 95 % of its plateau.
    peak = np.max(v_ref)
    first = np.nonzero(v_ref >= 0.95 * peak)[0][0]
    ramp = np.nonzero(v_ref[:first] > 0.05 * peak)[0]
    slope = np.polyfit(t[ramp], v_ref[ramp], 1)[0]
    i, T = r["ServoMotor.i"], r["ServoMotor.T_m"]
    on = np.abs(i) > 1e-2
    # L·di/dt = u − R·i − k_e·w over each communication step: u is held over the step after
    # the row that reports it, i integrates exactly, i and w taken at the step's midpoint.
    h = np.diff(t)
    i_mid = 0.5 * (i[1:] + i[:-1])
    w_mid = 0.5 * (r["BallScrewDrive.w_m"][1:] + r["BallScrewDrive.w_m"][:-1])
    emf = r["ServoMotor.u"][1:] - v("ServoMotor.R") * i_mid - v("ServoMotor.L") * np.diff(i) / h
    k_e = float(np.dot(emf, w_mid) / np.dot(w_mid, w_mid))
    # Angular momentum about the motor axis at the table's speed peak.
    p = v("BallScrewDrive.lead") / (2 * np.pi)
    w_m, w_s, v_t = r["BallScrewDrive.w_m"], r["BallScrewDrive.w_s"], r["BallScrewDrive.v_t"]
    impulse = _cumulative(t, T) - v("BallScrewDrive.c_s") * _cumulative(t, w_s) - p * v("BallScrewDrive.c_t") * _cumulative(t, v_t)
    k = int(np.argmax(v_t))
    m_t = (impulse[k] - v("BallScrewDrive.J_m") * w_m[k] - v("BallScrewDrive.J_s") * w_s[k]) / (p * v_t[k])
    return dict(
        target=target,
        end_error=float(np.max(np.abs(z[last] - target))),
        v_plateau=float(peak),
        v_table=float(np.max(v_t)),
        ramp=float(slope),
        k_t=float(np.max(np.abs(T[on] / i[on]))),
        k_t_min=float(np.min(np.abs(T[on] / i[on]))),
        k_e=k_e,
        m_t=float(m_t),
    )


def failures(res: dict, sysd, defaults: dict) -> dict[str, str]:
    """The consequence of each axis value (see the module's docstring) that does not hold,
    check name -> message; empty when all hold."""
    c = consequences(res, sysd, defaults)
    want = {k: rc.ssd_value(sysd, k) for k in AXIS_VALUES}
    out = {}
    if not c["end_error"] < 1e-6:
        out["target"] = f"the table is up to {1e6 * c['end_error']:.3f} um from {c['target']} m over the last 0.1 s"
    v_max = want["FeedAxisController.v_max"]
    if not (abs(c["v_plateau"] / v_max - 1) < 1e-9 and abs(c["v_table"] / v_max - 1) < 0.05):
        out["speed"] = f"reference speed plateau {c['v_plateau']} m/s, table speed peak {c['v_table']} m/s, v_max {v_max}"
    a_max = want["FeedAxisController.a_max"]
    if not abs(c["ramp"] / a_max - 1) < 1e-4:
        out["acceleration"] = f"the reference speed ramps at {c['ramp']} m/s^2, a_max {a_max}"
    k_t = want["ServoMotor.k_t"]
    if not (abs(c["k_t"] / k_t - 1) < 1e-12 and abs(c["k_t_min"] / k_t - 1) < 1e-12):
        out["k_t"] = f"T_m/i between {c['k_t_min']} and {c['k_t']} N m/A, k_t {k_t}"
    k_e = want["ServoMotor.k_e"]
    if not abs(c["k_e"] / k_e - 1) < 1e-3:
        out["k_e"] = f"back-EMF constant from u, i and w_m {c['k_e']:.6f} V s/rad, k_e {k_e}"
    m_t = want["BallScrewDrive.m_t"]
    if not abs(c["m_t"] / m_t - 1) < 1e-3:
        out["m_t"] = f"table mass from the angular momentum {c['m_t']:.4f} kg, m_t {m_t}"
    return out
