"""The shaker rig (systems/shaker_rig.ssd): Controller -> Shaker -> BallScrew, run from the SSP
file in libcosim and in the fmpy master of tools/system_master.py, and from the package
target/system/shaker_rig.ssp (`cargo xtask system`) in both; Ecos: test_ecos.py. The rig
values that differ from the FMUs' defaults are checked in every master (rig_checks.py).

Needs target/fmu/{Controller,Shaker,BallScrew}.fmu (`cargo xtask fmu --all`); a missing FMU
is a test failure, not a skip.
"""

import os
import pathlib

import numpy as np
import pytest
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimObserver import CosimObserver

import rig_checks as rc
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
    rc.check_ssd_matches_fmus(system)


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


# ---------------------------------------------------------------------------------------------
# Parameters that provably arrive, and the .ssp package


@pytest.fixture(scope="module")
def recorded(system):
    """The fmpy run recording the compared signals and the rig values."""
    return sm.run(SSD, record=rc.RECORDED)


@pytest.fixture(scope="module")
def default_preload(system):
    """(F_preload's FMU default, the screw's axial compliance z/F in the rig run with it)."""
    key = "BallScrew.F_preload"
    default = rc.fmu_defaults(system)[key]
    res = sm.run(SSD, record=rc.RECORDED, parameters={key: default})
    return default, rc.consequences(res, system)["compliance"]


@pytest.fixture(scope="module")
def package():
    rc.require_ssp()
    return rc.SSP


def test_the_rig_sets_values_that_differ_from_the_fmu_defaults(system):
    """Exactly the values rig_checks.py checks differ from the defaults; the rest of the
    .ssd restates them."""
    defaults = rc.fmu_defaults(system)
    changed = {
        f"{c}.{n}": v
        for c, comp in system.components.items()
        for n, (_, v) in comp.parameters.items()
        if v != defaults[f"{c}.{n}"]
    }
    assert changed == rc.RIG_VALUES
    assert all(defaults[k] != v for k, v in rc.RIG_VALUES.items())


def test_the_ssp_packs_the_ssd_and_the_fmus(system, package):
    import zipfile

    with zipfile.ZipFile(package) as z:
        names = sorted(z.namelist())
        assert names == ["SystemStructure.ssd", "resources/BallScrew.fmu", "resources/Controller.fmu", "resources/Shaker.fmu"]
        for comp in system.components.values():
            with open(comp.fmu, "rb") as fh:
                assert z.read(f"resources/{os.path.basename(comp.fmu)}") == fh.read(), comp.fmu
    packed = sm.read_ssd(package)
    assert packed.connections == system.connections
    assert (packed.start_time, packed.stop_time, packed.step) == (system.start_time, system.stop_time, system.step)
    for name, comp in system.components.items():
        p = packed.components[name]
        assert p.fmu == os.path.join(os.path.abspath(package), "resources", os.path.basename(comp.fmu))
        assert (p.connectors, p.parameters) == (comp.connectors, comp.parameters)


@pytest.mark.parametrize("master", ["fmpy .ssd", "fmpy .ssp", "libcosim .ssd", "libcosim .ssp"])
def test_rig_values_arrive(master, system, recorded, default_preload, request):
    """Each master reads the rig values back as the .ssd sets them, and the rig behaves as
    they make it (rig_checks.failures: one check per value)."""
    if master == "fmpy .ssd":
        res = {k: v[1:] for k, v in recorded.items()}
    elif master == "fmpy .ssp":
        res = {k: v[1:] for k, v in sm.run(request.getfixturevalue("package"), record=rc.RECORDED).items()}
    else:
        path = SSD if master.endswith(".ssd") else request.getfixturevalue("package")
        res = sm.run_libcosim(path, rc.RECORDED)
    rc.check_readback(res, system)
    assert rc.failures(res, system, default_preload) == {}


@pytest.mark.parametrize("key", list(rc.RIG_VALUES))
def test_a_dropped_rig_value_fails_its_check(key, system, recorded, default_preload):
    """A master that ran one rig value at the FMU's default would fail the readback and the
    check of that value (so the checks above can fail)."""
    default = rc.fmu_defaults(system)[key]
    res = sm.run(SSD, record=rc.RECORDED, parameters={key: default})
    res = {k: v[1:] for k, v in res.items()}
    with pytest.raises(AssertionError, match=key):
        rc.check_readback(res, system)
    failed = rc.failures(res, system, default_preload)
    assert rc.CHECK_OF[key] in failed, f"{key} = {default} passed every check: {failed}"
    # And far outside the agreement between the masters (below: 1e-8 of the span).
    assert max(rc.distance(res, {k: v[1:] for k, v in recorded.items()}).values()) > 1e-3


def test_libcosim_runs_the_ssp_as_the_ssd_and_agrees_with_fmpy(system, recorded, package):
    from_ssd = sm.run_libcosim(SSD, rc.RECORDED)
    from_ssp = sm.run_libcosim(package, rc.RECORDED)
    for k in rc.RECORDED:
        assert np.array_equal(from_ssd[k], from_ssp[k]), k
    # libcosim's clock counts integer nanoseconds, so its doStep sizes differ from fmpy's in
    # the last bits, and the adaptive solver follows every bit (test_libcosim.py): not
    # bit-identical, but within 1e-8 of each signal's span (measured: 3.4e-9 at most, v_z;
    # 2.3e-13 for the force).
    ours = {k: v[1:] for k, v in recorded.items()}
    d = rc.distance(from_ssp, ours, keys=["Shaker.F"] + rc.COMPARED)
    assert max(d.values()) < 1e-8, d
