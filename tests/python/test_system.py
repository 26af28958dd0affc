"""The shaker rig (systems/shaker_rig.ssd): Controller -> Shaker -> BallScrew, run from the SSP
file in libcosim and in the fmpy master of tools/system_master.py.

Needs target/fmu/{Controller,Shaker,BallScrew}.fmu (`cargo xtask fmu --all`); a missing FMU
is a test failure, not a skip.
"""

import os
import pathlib

import numpy as np
import pytest
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimObserver import CosimObserver

import system_master as sm

ROOT = pathlib.Path(__file__).resolve().parents[2]
SSD = str(ROOT / "systems" / "shaker_rig.ssd")
NS_PER_S = 1_000_000_000

# Compared and recorded signals, "Component.variable" as in the .ssd.
SIGNALS = ["Shaker.F", "BallScrew.z", "BallScrew.v_z", "Controller.u", "Controller.amplitude_measured", "Shaker.i"]


@pytest.fixture(scope="module")
def system():
    sysd = sm.read_ssd(SSD)
    missing = [c.fmu for c in sysd.components.values() if not os.path.isfile(c.fmu)]
    if missing:
        pytest.fail(f"FMUs referenced by {SSD} are missing (run `cargo xtask fmu --all`): {missing}", pytrace=False)
    return sysd


def param(sysd, comp, name):
    return sysd.components[comp].parameters[name][1]


@pytest.fixture(scope="module")
def rig(system):
    """The fmpy run with the .ssd's own step and stop time."""
    return sm.run(SSD, record=SIGNALS)


def libcosim_run(sysd, signals):
    execution = CosimExecution.from_ssp_file(SSD)
    index = {name: execution.slave_index_from_instance_name(name) for name in sysd.components}
    assert None not in index.values(), index
    refs = {}
    for name, idx in index.items():
        for v in execution.slave_variables(idx):
            refs[(name, v.name.decode())] = v.reference
    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer=observer)
    targets = [tuple(s.split(".", 1)) for s in signals]
    n_steps = int(round((sysd.stop_time - sysd.start_time) / sysd.step))
    rows = []
    for _ in range(n_steps):
        assert execution.step(), "libcosim step failed"
        rows.append([observer.last_real_values(slave_index=index[c], variable_references=[refs[(c, v)]])[0] for c, v in targets])
    status = execution.status()
    assert status.current_time == int(round(sysd.stop_time * NS_PER_S)), status.current_time
    return np.array(rows)


def test_ssd_matches_the_fmus(system):
    """Every connector and parameter of the .ssd exists in its FMU with a fitting causality."""
    from fmpy import read_model_description

    for comp in system.components.values():
        md = read_model_description(comp.fmu)
        variables = {v.name: v for v in md.modelVariables}
        for name, kind in comp.connectors.items():
            assert name in variables, f"{comp.name}.{name}"
            assert variables[name].causality == kind, f"{comp.name}.{name}: {variables[name].causality} vs {kind}"
        for name, (kind, _) in comp.parameters.items():
            assert name in variables, f"{comp.name}.{name}"
            assert variables[name].causality == "parameter", f"{comp.name}.{name}"
            assert variables[name].type == kind, f"{comp.name}.{name}: {variables[name].type} vs {kind}"
    for a, ca, b, cb in system.connections:
        assert system.components[a].connectors[ca] == "output", (a, ca)
        assert system.components[b].connectors[cb] == "input", (b, cb)


def test_libcosim_and_fmpy_agree_within_the_coupling_error(system, rig):
    cosim = libcosim_run(system, SIGNALS)
    ours = np.column_stack([rig[s] for s in SIGNALS])[1:]
    assert cosim.shape == ours.shape
    # The coupling error at this step, estimated against the fmpy master at half the step.
    half = sm.run(SSD, step=system.step / 2, record=SIGNALS)
    half_on_grid = np.column_stack([half[s] for s in SIGNALS])[2::2]
    for j, name in enumerate(SIGNALS):
        span = np.ptp(ours[:, j])
        assert span > 0, name
        diff = np.max(np.abs(cosim[:, j] - ours[:, j]))
        coupling = np.max(np.abs(half_on_grid[:, j] - ours[:, j]))
        # Same algorithm (Jacobi, zero-order hold) in both masters: they differ by far less
        # than the coupling error itself (only start-up handling may differ).
        assert diff <= 0.1 * coupling + 1e-12 * span, f"{name}: libcosim vs fmpy {diff:.3e}, coupling error {coupling:.3e}"


def test_force_amplitude_settles_within_two_percent(system, rig):
    target = param(system, "Controller", "amplitude_target")
    f = param(system, "Controller", "f_sine")
    t = rig["time"]
    tail = t >= t[-1] - 10.0 / f  # the last ten periods
    a = sm.sine_amplitude(t[tail], rig["Shaker.F"][tail], f)
    assert abs(a - target) < 0.02 * target, f"force amplitude {a} N, target {target} N"
    measured = rig["Controller.amplitude_measured"][-1]
    assert abs(measured - target) < 0.02 * target, f"controller's estimate {measured}"
    # Settled, not just passing through: the amplitude of the five periods before agrees.
    before = (t >= t[-1] - 15.0 / f) & (t < t[-1] - 10.0 / f)
    assert abs(sm.sine_amplitude(t[before], rig["Shaker.F"][before], f) - a) < 0.01 * target


def screw_alone(system, force, h):
    """The BallScrew FMU alone with the .ssd's parameters, F_z held at force[n] over the n-th
    step of h; returns z at every communication point."""
    comp = system.components["BallScrew"]
    s = sm._Slave(comp, system.start_time)
    try:
        s.fmu.exitInitializationMode()
        z = [s.get_real("z")]
        for n, f in enumerate(force[:-1]):
            s.set("F_z", f)
            s.fmu.doStep(currentCommunicationPoint=system.start_time + n * h, communicationStepSize=h)
            z.append(s.get_real("z"))
        return np.array(z)
    finally:
        s.close()


def test_ball_screw_alone_driven_by_the_recorded_force_matches(system, rig):
    h = system.step
    # Replaying the force exactly as the rig held it reproduces the rig's screw response: the
    # ball screw in the rig is the same FMU with the same inputs.
    z_replay = screw_alone(system, rig["Shaker.F"], h)
    z_rig = rig["BallScrew.z"]
    span = np.ptp(z_rig)
    assert span > 1e-8, "the screw hardly moved: the test would test nothing"
    assert np.max(np.abs(z_replay - z_rig)) <= 1e-9 * span
    # Driven by the settled force as a smooth sine (the force a real sensor records), the
    # screw's steady axial amplitude matches the rig's to within the coupling error (~1 %).
    f = param(system, "Controller", "f_sine")
    t = rig["time"]
    tail = t >= t[-1] - 10.0 / f
    basis = np.column_stack([np.sin(2 * np.pi * f * t), np.cos(2 * np.pi * f * t), np.ones_like(t)])
    coef, *_ = np.linalg.lstsq(basis[tail], rig["Shaker.F"][tail], rcond=None)
    fine = 10
    t_fine = system.start_time + (h / fine) * np.arange(len(t) * fine)
    f_fine = np.column_stack([np.sin(2 * np.pi * f * t_fine), np.cos(2 * np.pi * f * t_fine), np.ones_like(t_fine)]) @ coef
    z_sine = screw_alone(system, np.append(f_fine, 0.0), h / fine)[::fine][: len(t)]
    a_rig = sm.sine_amplitude(t[tail], z_rig[tail], f)
    a_alone = sm.sine_amplitude(t[tail], z_sine[tail], f)
    assert abs(a_alone - a_rig) < 0.02 * a_rig, f"z amplitude alone {a_alone:.4e} m vs rig {a_rig:.4e} m"


def test_coupling_error_is_first_order_in_the_step(system):
    """Runs at h, h/2, h/4 against h/16 (all dividing the controller's sample time): the error
    of an explicit Jacobi coupling with zero-order hold is O(h), so against the h/16 reference
    the ratios e(h)/e(h/2) are 15/7 and 7/3."""
    h0 = system.step
    t_end = 0.1
    signals = ["Shaker.F", "BallScrew.z"]
    runs = {k: sm.run(SSD, step=h0 / k, stop_time=t_end, record=signals) for k in (1, 2, 4, 16)}
    for name in signals:
        ref = runs[16][name][::16]
        scale = np.max(np.abs(ref))
        e = [np.max(np.abs(runs[k][name][::k] - ref)) / scale for k in (1, 2, 4)]
        ratios = [e[0] / e[1], e[1] / e[2]]
        expected = [15 / 7, 7 / 3]
        for r, r1 in zip(ratios, expected):
            order = np.log2(r) / np.log2(r1)
            assert 0.9 < order < 1.1, f"{name}: errors {e}, ratios {ratios} (first order: {expected})"
        assert e[0] < 0.1, f"{name}: coupling error at h = {h0} is {e[0]}"
