"""What the rig values in systems/shaker_rig.ssd must do, checked the same way in every master
(the fmpy master, libcosim from the .ssd and from the .ssp, Ecos from the .ssp).

The .ssd sets five values that differ from the FMUs' own defaults. For each, one check on the
recorded signals fails when the master runs the FMU's default instead (test_system.py shows
that for every one of them, with fmpy runs that drop one value at a time):

  Controller.amplitude_target 80 N (50)   settled force amplitude within 0.5 % of 80 N
  Controller.f_sine 80 Hz (100)           the settled force is an 80 Hz sine (fit residual)
  Controller.k_i 1 (1.5)                  the force amplitude overshoots the target by < 3 %
                                          (the default gain overshoots by ~20 %)
  Shaker.m_a 1.5 kg (1.2)                 the armature mass identified from the recorded
                                          current, force and armature motion through the
                                          shaker's equation of motion is 1.5 kg within 1 %
  BallScrew.F_preload 2500 N (1690)       the screw's axial compliance z/F is the default
                                          preload's times (2500/1690)^(-1/3) within 1.5 %
                                          (Hertz: contact stiffness ~ preload^(1/3))

Besides, every master reads the five values back (recorded like signals) and they equal the
.ssd's exactly.
"""

from __future__ import annotations

import os
import pathlib

import numpy as np
from fmpy import read_model_description

import system_master as sm

ROOT = pathlib.Path(__file__).resolve().parents[2]
SSD = str(ROOT / "systems" / "shaker_rig.ssd")
SSP = str(ROOT / "target" / "system" / "shaker_rig.ssp")

#: The values the rig changes from the FMUs' defaults (the .ssd must agree: test_system.py).
RIG_VALUES = {
    "Controller.amplitude_target": 80.0,
    "Controller.f_sine": 80.0,
    "Controller.k_i": 1.0,
    "Shaker.m_a": 1.5,
    "BallScrew.F_preload": 2500.0,
}

#: States and outputs compared between masters (all without direct feedthrough), and the
#: force as transferred to the screw at t_n (fmpy and libcosim: Shaker.F as read before the
#: transfer; Ecos reads after it, so BallScrew.F_z there: see system_master.run_ecos).
COMPARED = ["BallScrew.z", "BallScrew.v_z", "Shaker.i", "Shaker.x_a", "Controller.u", "Controller.amplitude_measured"]
RECORDED = ["Shaker.F"] + COMPARED + list(RIG_VALUES)
ECOS_RECORDED = ["BallScrew.F_z"] + COMPARED + list(RIG_VALUES)


def require_fmus(sysd) -> None:
    import pytest

    missing = [c.fmu for c in sysd.components.values() if not os.path.isfile(c.fmu)]
    if missing:
        pytest.fail(f"FMUs referenced by {sysd.path} are missing (run `cargo xtask fmu --all`): {missing}", pytrace=False)


def require_ssp(ssd: str = SSD, ssp: str = SSP) -> None:
    """The package must exist and be newer than the .ssd and the FMUs it packs: a stale one
    would test old FMUs or old values."""
    import pytest

    if not os.path.isfile(ssp):
        pytest.fail(f"{ssp} is missing: run `cargo xtask system` (or `cargo xtask test`)", pytrace=False)
    sysd = sm.read_ssd(ssd)
    newer = [p for p in [ssd] + [c.fmu for c in sysd.components.values()] if os.path.getmtime(p) > os.path.getmtime(ssp)]
    if newer:
        pytest.fail(f"{ssp} is older than {newer}: rerun `cargo xtask system`", pytrace=False)


def check_ssd_matches_fmus(sysd) -> None:
    """Every connector and parameter of the .ssd exists in its FMU with a fitting causality
    (and type), and every connection goes from an output to an input."""
    for comp in sysd.components.values():
        variables = {v.name: v for v in read_model_description(comp.fmu).modelVariables}
        for name, kind in comp.connectors.items():
            assert name in variables, f"{comp.name}.{name}"
            assert variables[name].causality == kind, f"{comp.name}.{name}: {variables[name].causality} vs {kind}"
        for name, (kind, _) in comp.parameters.items():
            assert name in variables, f"{comp.name}.{name}"
            assert variables[name].causality == "parameter", f"{comp.name}.{name}"
            assert variables[name].type == kind, f"{comp.name}.{name}: {variables[name].type} vs {kind}"
    for a, ca, b, cb in sysd.connections:
        assert sysd.components[a].connectors[ca] == "output", (a, ca)
        assert sysd.components[b].connectors[cb] == "input", (b, cb)


def fmu_defaults(sysd) -> dict[str, float | int | bool]:
    """Start values of every parameter of every component's FMU, "Component.name" -> value."""
    out = {}
    for comp in sysd.components.values():
        for v in read_model_description(comp.fmu).modelVariables:
            if v.causality == "parameter" and v.start is not None:
                out[f"{comp.name}.{v.name}"] = sm._value(v.type, str(v.start))
    return out


def ssd_value(sysd, key: str):
    comp, name = key.split(".", 1)
    return sysd.components[comp].parameters[name][1]


def phasor(t: np.ndarray, y: np.ndarray, f: float) -> complex:
    """Complex amplitude P of y ≈ Re(P·e^{jωt}) + c, by least squares."""
    w = 2 * np.pi * f
    basis = np.column_stack([np.cos(w * t), np.sin(w * t), np.ones_like(t)])
    (a, b, _), *_ = np.linalg.lstsq(basis, y, rcond=None)
    return complex(a, -b)


def check_readback(res: dict, sysd) -> None:
    """Every rig value, as the master reads it back at every step, equals the .ssd's."""
    for key in RIG_VALUES:
        want = ssd_value(sysd, key)
        got = np.unique(res[key])
        assert got.tolist() == [want], f"{key}: the master reads {got} back, the .ssd sets {want}"


def consequences(res: dict, sysd, force: str = "Shaker.F") -> dict[str, float]:
    """The measured quantities the checks below are made on (settled = the last ten periods)."""
    f = ssd_value(sysd, "Controller.f_sine")
    t, F = res["time"], res[force]
    tail = t >= t[-1] - 10.0 / f - 1e-12
    before = (t >= t[-1] - 15.0 / f - 1e-12) & ~tail
    P_F = phasor(t[tail], F[tail], f)
    fit = np.real(P_F * np.exp(2j * np.pi * f * t[tail]))
    resid = F[tail] - fit - np.mean(F[tail] - fit)
    _, amps = sm.period_amplitudes(t, F, f)
    # The shaker's armature: m_a·(dv_a/dt + 2ζω_s·v_a + ω_s²·x_a) = Bl·i − F (k_susp and c_susp
    # scale with m_a), so in the steady sine m_a = (Bl·I − F) / (X·(ω_s² − ω² + 2jζω_sω)).
    shaker = sysd.components["Shaker"].parameters
    bl, ws, zeta = shaker["Bl"][1], 2 * np.pi * shaker["f_susp"][1], shaker["zeta_susp"][1]
    w = 2 * np.pi * f
    X = phasor(t[tail], res["Shaker.x_a"][tail], f)
    I = phasor(t[tail], res["Shaker.i"][tail], f)
    m_a = (bl * I - P_F) / (X * (ws**2 - w**2 + 2j * zeta * ws * w))
    Z = phasor(t[tail], res["BallScrew.z"][tail], f)
    return dict(
        amplitude=abs(P_F),
        amplitude_before=sm.sine_amplitude(t[before], F[before], f),
        residual=float(np.sqrt(np.mean(resid**2)) / abs(P_F)),
        overshoot=float(np.max(amps) / ssd_value(sysd, "Controller.amplitude_target") - 1),
        m_a=m_a.real,
        m_a_imag=m_a.imag,
        compliance=abs(Z) / abs(P_F),
    )


#: Which check each rig value is seen by (the keys of failures()).
CHECK_OF = {
    "Controller.amplitude_target": "amplitude",
    "Controller.f_sine": "sine",
    "Controller.k_i": "overshoot",
    "Shaker.m_a": "m_a",
    "BallScrew.F_preload": "compliance",
}


def failures(res: dict, sysd, default_preload: tuple[float, float], force: str = "Shaker.F") -> dict[str, str]:
    """The observable consequence of each rig value (see the module's docstring) that does
    not hold, check name -> message; empty when all hold.
    `default_preload`: (the FMU's default F_preload, the screw's z/F in the rig run with it)."""
    c = consequences(res, sysd, force)
    out = {}
    target = ssd_value(sysd, "Controller.amplitude_target")
    if not (abs(c["amplitude"] / target - 1) < 0.005 and abs(c["amplitude_before"] / target - 1) < 0.005):
        out["amplitude"] = f"settled force amplitude {c['amplitude']:.3f} N (five periods before {c['amplitude_before']:.3f} N), target {target} N"
    if not c["residual"] < 0.01:
        out["sine"] = f"the settled force is not a {ssd_value(sysd, 'Controller.f_sine')} Hz sine: rms residual {c['residual']:.3g} of the amplitude"
    if not c["overshoot"] < 0.03:
        out["overshoot"] = f"the force amplitude overshoots the target by {100 * c['overshoot']:.1f} %"
    m_a = ssd_value(sysd, "Shaker.m_a")
    if not (abs(c["m_a"] / m_a - 1) < 0.01 and abs(c["m_a_imag"]) < 0.01 * m_a):
        out["m_a"] = f"armature mass from the signals {c['m_a']:.4f}{c['m_a_imag']:+.4f}j kg, the .ssd sets {m_a} kg"
    hertz = (ssd_value(sysd, "BallScrew.F_preload") / default_preload[0]) ** (-1.0 / 3.0)
    ratio = c["compliance"] / default_preload[1]
    if not abs(ratio / hertz - 1) < 0.015:
        out["compliance"] = f"axial compliance {ratio:.4f} times the default preload's, Hertz scaling {hertz:.4f}"
    return out


def distance(a: dict, b: dict, keys=COMPARED, b_keys=None) -> dict[str, float]:
    """max |a − b| / span(b) per signal (rows aligned: both without row 0)."""
    b_keys = b_keys or keys
    return {k: float(np.max(np.abs(a[k] - b[kb])) / np.ptp(b[kb])) for k, kb in zip(keys, b_keys)}
