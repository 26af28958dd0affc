"""Ecos (PyPI ecospy, a third co-simulation master) on the rig's package
target/system/shaker_rig.ssp and on a single BallScrew.fmu, against fmpy and libcosim.

Ecos's fixed-step algorithm is the same Jacobi coupling with zero-order hold as the fmpy
master's, and it calls fmi2DoStep with the same step size h every step (its clock t += h
drifts from t0 + n*h in the last bits, the step sizes do not), so its states equal fmpy's bit
for bit. libcosim's integer-nanosecond clock changes the step sizes in the last bits, which
the adaptive ball-screw solver follows: close, not identical.

Ecos's native library needs libtbb.so.12 (Debian's libtbb12, which .ci/run installs); a
missing library is a test failure, not a skip.
"""

import math

import numpy as np
import pytest

import rig_checks as rc
import system_master as sm
from reference_model import STATE_NAMES


@pytest.fixture(scope="module")
def ecospy():
    try:
        import ecospy
    except OSError as e:  # the bundled libecosc.so did not load
        pytest.fail(f"ecospy's native library does not load ({e}); install Debian's libtbb12", pytrace=False)
    ecospy.EcosLib.set_log_level("warn")
    return ecospy


@pytest.fixture(scope="module")
def system():
    sysd = sm.read_ssd(rc.SSD)
    rc.require_fmus(sysd)
    rc.require_ssp()
    return sysd


@pytest.fixture(scope="module")
def fmpy_rig(system):
    """fmpy master on the .ssd, without row 0 (as the other masters)."""
    return {k: v[1:] for k, v in sm.run(rc.SSD, record=rc.RECORDED).items()}


@pytest.fixture(scope="module")
def ecos_rig(system, ecospy):
    return sm.run_ecos(rc.SSP, rc.ECOS_RECORDED, parameter_set="rig")


@pytest.fixture(scope="module")
def default_preload(system):
    key = "BallScrew.F_preload"
    default = rc.fmu_defaults(system)[key]
    res = sm.run(rc.SSD, record=rc.RECORDED, parameters={key: default})
    return default, rc.consequences(res, system)["compliance"]


def test_ecos_takes_the_rig_values_from_the_named_parameter_set(system, ecos_rig, default_preload):
    rc.check_readback(ecos_rig, system)
    assert rc.failures(ecos_rig, system, default_preload, force="BallScrew.F_z") == {}


def test_ecos_drops_the_rig_values_when_no_parameter_set_is_named(system, ecospy, default_preload):
    """Ecos 0.7.2 applies an .ssd's ParameterSet only when init() names it: without, every FMU
    runs on its defaults, silently. Pinned down here, so that the `rig` above is known to
    matter (and a change in Ecos shows)."""
    res = sm.run_ecos(rc.SSP, rc.ECOS_RECORDED, parameter_set=None)
    defaults = rc.fmu_defaults(system)
    for key in rc.RIG_VALUES:
        assert np.unique(res[key]).tolist() == [defaults[key]], key
    failed = rc.failures(res, system, default_preload, force="BallScrew.F_z")
    assert {"amplitude", "m_a", "compliance"} <= set(failed), failed


def test_ecos_states_equal_fmpy_bit_for_bit(ecos_rig, fmpy_rig):
    for key in rc.COMPARED + list(rc.RIG_VALUES):
        assert np.array_equal(ecos_rig[key], fmpy_rig[key]), f"{key}: max |diff| {np.max(np.abs(ecos_rig[key] - fmpy_rig[key])):.3e}"
    # The force the screw was driven with, as transferred at each t_n (Ecos reads Shaker.F
    # itself after the transfer, when its direct feedthrough already sees the new z_load).
    assert np.array_equal(ecos_rig["BallScrew.F_z"], fmpy_rig["Shaker.F"])
    assert np.ptp(fmpy_rig["BallScrew.z"]) > 1e-7  # the screw moves: the comparison means something


def test_ecos_agrees_with_libcosim_on_the_ssp(ecos_rig):
    cosim = sm.run_libcosim(rc.SSP, rc.RECORDED)
    d = rc.distance(ecos_rig, cosim, keys=["BallScrew.F_z"] + rc.COMPARED, b_keys=["Shaker.F"] + rc.COMPARED)
    # As libcosim against fmpy (test_system.py): measured 3.4e-9 of the span at most (v_z).
    assert max(d.values()) < 1e-8, d


# ---------------------------------------------------------------------------------------------
# One BallScrew.fmu, forced by its built-in harmonic excitation

H = 1e-4
N_STEPS = 500  # 0.05 s: four periods of the 80 Hz excitation
FORCED = {"F_preload": 2500.0, "exc_F0": 1500.0, "exc_omega": 2 * math.pi * 80.0}
SINGLE = STATE_NAMES + ["F_Nz", "M_Ny", "p_max"]


def fmpy_single(fmu, params):
    comp = sm.Component(name="bs", fmu=fmu, connectors={}, parameters={k: ("Real", v) for k, v in params.items()})
    s = sm._Slave(comp, 0.0)
    try:
        s.fmu.exitInitializationMode()
        rows = []
        for n in range(N_STEPS):
            s.fmu.doStep(currentCommunicationPoint=n * H, communicationStepSize=H)
            rows.append([s.get_real(v) for v in SINGLE + list(params)])
        return np.array(rows)
    finally:
        s.close()


def ecos_single(ecospy, fmu, params):
    from ecospy import EcosSimulation, EcosSimulationStructure, SimulationListener

    rows = []
    with EcosSimulationStructure() as ss:
        ss.add_model("bs", fmu)
        assert ss.add_parameter_set("forced", {f"bs::{k}": float(v) for k, v in params.items()})
        sim = EcosSimulation(structure=ss, step_size=H)
    try:

        class Recorder(SimulationListener):
            def post(self, info):
                rows.append([sim.get_real(f"bs::{v}") for v in SINGLE + list(params)])

        sim.add_listener("recorder", Recorder())
        assert sim.init(parameter_set="forced")
        sim.step(N_STEPS)
        sim.terminate()
    finally:
        sim.free()
    return np.array(rows)


def libcosim_single(fmu, params):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_step_size(step_size=int(round(H * 1e9)))
    idx = execution.add_local_slave(local_slave=CosimLocalSlave(fmu_path=fmu, instance_name="bs"))
    refs = {v.name.decode(): v.reference for v in execution.slave_variables(idx)}
    for k, v in params.items():
        assert execution.real_initial_value(idx, refs[k], v)
    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer=observer)
    rows = []
    for _ in range(N_STEPS):
        assert execution.step()
        rows.append(observer.last_real_values(slave_index=idx, variable_references=[refs[v] for v in SINGLE + list(params)]))
    return np.array(rows)


def test_ecos_runs_a_single_ball_screw_like_fmpy_and_libcosim(system, ecospy):
    fmu = system.components["BallScrew"].fmu
    ecos = ecos_single(ecospy, fmu, FORCED)
    ref = fmpy_single(fmu, FORCED)
    cosim = libcosim_single(fmu, FORCED)
    n = len(SINGLE)
    # The parameters arrived (read back), and they matter: F_preload at its default moves the
    # shaft differently by far more than any tolerance below.
    assert np.all(ecos[:, n:] == np.array(list(FORCED.values()))), ecos[0, n:]
    span = np.ptp(ref[:, :n], axis=0)
    moving = span > 0
    assert {"x", "z", "phi_y", "v_z"} <= {v for v, m in zip(SINGLE, moving) if m}
    for i, v in enumerate(SINGLE):
        assert np.array_equal(ecos[:, i], ref[:, i]), f"{v}: Ecos vs fmpy max |diff| {np.max(np.abs(ecos[:, i] - ref[:, i])):.3e}"
    err = np.max(np.abs(ecos[:, :n] - cosim[:, :n]), axis=0)[moving] / span[moving]
    # libcosim's nanosecond clock: step sizes that differ in the last bits, the adaptive
    # solver's step sequence follows (rel_tol 1e-8 over the run). Measured: 2.0e-7 of the
    # span at most (v_x), 1.7e-9 at least (phi_x).
    assert np.max(err) < 5e-7, dict(zip(np.array(SINGLE)[moving], err))
    default = fmpy_single(fmu, {**FORCED, "F_preload": rc.fmu_defaults(system)["BallScrew.F_preload"]})
    dropped = np.max(np.abs(default[:, :n] - ref[:, :n]), axis=0)[moving] / span[moving]
    assert np.max(dropped) > 1e-2, dict(zip(np.array(SINGLE)[moving], dropped))
