"""The feed drive's system (systems/feed_drive.ssd): FeedAxisController (profile, position loop,
velocity loop) -> ServoMotor (current loop, motor) -> BallScrewDrive, with the drive train's
motion fed back, run from the .ssd in the fmpy master (tools/system_master.py) and in libcosim,
and from the package target/system/feed_drive.ssp (`cargo xtask system`) in both and in Ecos.

The masters agree (Ecos with fmpy bit for bit, libcosim to 1e-9 of each signal's span), the
20 mm move ends within 1 µm of its target and stays there, the values the .ssd changes from
the FMUs' defaults arrive in every master (read back, and each seen by its own check in
feed_drive_checks.py, which fails when the value is dropped), and the fmpy run is the
library's closed loop (`ballscrew drive move` with the same values) to round-off.

Needs target/fmu/{FeedAxisController,ServoMotor,BallScrewDrive}.fmu and the package; a
missing one is a test failure, not a skip.
"""

import csv
import os
import pathlib
import subprocess
import zipfile

import numpy as np
import pytest

import feed_drive_checks as fc
import rig_checks as rc
import system_master as sm

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def system():
    sysd = sm.read_ssd(fc.SSD)
    rc.require_fmus(sysd)
    return sysd


@pytest.fixture(scope="module")
def defaults(system):
    return rc.fmu_defaults(system)


@pytest.fixture(scope="module")
def package(system):
    fc.require_ssp()
    return fc.SSP


@pytest.fixture(scope="module")
def ecospy():
    try:
        import ecospy
    except OSError as e:  # the bundled libecosc.so did not load
        pytest.fail(f"ecospy's native library does not load ({e}); install Debian's libtbb12", pytrace=False)
    ecospy.EcosLib.set_log_level("warn")
    return ecospy


def fmpy_run(path, **kw):
    """The fmpy master, without row 0 (as the other masters)."""
    return {k: v[1:] for k, v in sm.run(path, record=fc.RECORDED, **kw).items()}


@pytest.fixture(scope="module")
def runs(system, package, ecospy):
    """Each master's run of the system, keyed by master."""
    return {
        "fmpy .ssd": fmpy_run(fc.SSD),
        "fmpy .ssp": fmpy_run(package),
        "libcosim .ssd": sm.run_libcosim(fc.SSD, fc.RECORDED),
        "libcosim .ssp": sm.run_libcosim(package, fc.RECORDED),
        "Ecos .ssp": sm.run_ecos(package, fc.RECORDED, parameter_set=fc.PARAMETER_SET),
    }


def test_ssd_matches_the_fmus(system):
    rc.check_ssd_matches_fmus(system)
    # profile -> position loop -> velocity loop (one FMU, one clock) -> motor -> drive, and back.
    assert set(system.connections) == {
        ("FeedAxisController", "i_cmd", "ServoMotor", "i_cmd"),
        ("ServoMotor", "T_m", "BallScrewDrive", "T_m"),
        ("BallScrewDrive", "z_t", "FeedAxisController", "z_t"),
        ("BallScrewDrive", "phi_m", "FeedAxisController", "phi_m"),
        ("BallScrewDrive", "w_m", "FeedAxisController", "w_m"),
        ("BallScrewDrive", "w_m", "ServoMotor", "w_m"),
    }


def test_the_axis_sets_values_that_differ_from_the_fmu_defaults(system, defaults):
    """Exactly the values feed_drive_checks.py checks differ from the defaults (the rest of the
    .ssd restates them), all in one parameter set."""
    changed = {
        f"{c}.{n}": v
        for c, comp in system.components.items()
        for n, (_, v) in comp.parameters.items()
        if v != defaults[f"{c}.{n}"]
    }
    assert changed == fc.AXIS_VALUES
    assert all(defaults[k] != v for k, v in fc.AXIS_VALUES.items())
    import xml.etree.ElementTree as ET

    sets = {s.get("name") for s in ET.parse(fc.SSD).getroot().iter(f"{{{sm.NS['ssv']}}}ParameterSet")}
    assert sets == {fc.PARAMETER_SET}


def test_the_default_experiment_covers_a_move_of_10_mm_and_its_settling(system, runs):
    ctrl = system.components["FeedAxisController"].parameters
    assert abs(ctrl["distance"][1]) >= 0.01
    # The profile's end: ramps of v_max/a_max and the distance left at constant speed.
    v, a, d = ctrl["v_max"][1], ctrl["a_max"][1], ctrl["distance"][1]
    t_profile = 2 * v / a + (d - v * v / a) / v
    s = fc.consequences(runs["fmpy .ssd"], system, rc.fmu_defaults(system))
    res = runs["fmpy .ssd"]
    off = np.abs(res["BallScrewDrive.z_t"] - s["target"]) > 1e-6
    settled = res["time"][np.nonzero(off)[0][-1] + 1]
    # Measured: the profile ends at 0.1425 s, the table is within 1 µm from 0.262 s on.
    assert t_profile < settled < system.stop_time - 0.1, (t_profile, settled, system.stop_time)


def test_the_ssp_packs_the_ssd_and_the_fmus(system, package):
    with zipfile.ZipFile(package) as z:
        names = sorted(z.namelist())
        assert names == ["SystemStructure.ssd", "resources/BallScrewDrive.fmu", "resources/FeedAxisController.fmu", "resources/ServoMotor.fmu"]
        for comp in system.components.values():
            with open(comp.fmu, "rb") as fh:
                assert z.read(f"resources/{os.path.basename(comp.fmu)}") == fh.read(), comp.fmu
    packed = sm.read_ssd(package)
    assert packed.connections == system.connections
    assert (packed.start_time, packed.stop_time, packed.step) == (system.start_time, system.stop_time, system.step)
    for name, comp in system.components.items():
        assert (packed.components[name].connectors, packed.components[name].parameters) == (comp.connectors, comp.parameters)


@pytest.mark.parametrize("master", ["fmpy .ssd", "fmpy .ssp", "libcosim .ssd", "libcosim .ssp", "Ecos .ssp"])
def test_axis_values_arrive_and_the_move_ends_on_target(master, system, defaults, runs):
    """Each master reads the axis values back as the .ssd sets them, and the axis behaves as
    they make it: among the checks, the table ends within 1 µm of its 20 mm target."""
    res = runs[master]
    fc.check_readback(res, system)
    assert fc.failures(res, system, defaults) == {}


@pytest.mark.parametrize("key", list(fc.AXIS_VALUES))
def test_a_dropped_axis_value_fails_its_check(key, system, defaults, runs):
    """A master that ran one axis value at the FMU's default would fail the readback and the
    check of that value (so the checks above can fail)."""
    res = fmpy_run(fc.SSD, parameters={key: defaults[key]})
    with pytest.raises(AssertionError, match=key):
        fc.check_readback(res, system)
    failed = fc.failures(res, system, defaults)
    assert fc.CHECK_OF[key] in failed, f"{key} = {defaults[key]} passed every check: {failed}"
    # And far outside the agreement between the masters (below: 1e-9 of the span).
    ours = runs["fmpy .ssd"]
    assert max(np.max(np.abs(res[k] - ours[k])) / np.ptp(ours[k]) for k in fc.COMPARED) > 1e-3


def test_the_masters_agree(runs):
    ours = runs["fmpy .ssd"]
    assert np.ptp(ours["BallScrewDrive.z_t"]) > 0.0199  # the table moves: the comparison means something
    for k in fc.RECORDED:
        # The package runs as the .ssd it was made from.
        assert np.array_equal(runs["fmpy .ssp"][k], ours[k]), k
        assert np.array_equal(runs["libcosim .ssp"][k], runs["libcosim .ssd"][k]), k
        # Ecos: the same Jacobi coupling, the same step sizes, no connected output with direct
        # feedthrough (so reading after its transfer changes nothing): bit for bit.
        assert np.array_equal(runs["Ecos .ssp"][k], ours[k]), f"{k}: Ecos vs fmpy {np.max(np.abs(runs['Ecos .ssp'][k] - ours[k])):.3e}"
    # libcosim's integer-nanosecond clock gives step sizes that differ in the last bits, which
    # the drive's adaptive solver follows: measured 1.6e-11 of a signal's span at most.
    d = {k: float(np.max(np.abs(runs["libcosim .ssd"][k] - ours[k])) / np.ptp(ours[k])) for k in fc.COMPARED}
    assert max(d.values()) < 1e-9, d


def test_ecos_drops_the_axis_values_when_no_parameter_set_is_named(system, defaults, package, ecospy):
    """Ecos applies an .ssd's ParameterSet only when init() names it (as on the shaker rig):
    without, every FMU runs on its defaults and the checks see it."""
    res = sm.run_ecos(package, fc.RECORDED, parameter_set=None)
    for key in fc.AXIS_VALUES:
        assert np.unique(res[key]).tolist() == [defaults[key]], key
    failed = fc.failures(res, system, defaults)
    assert {"target", "k_t", "m_t"} <= set(failed), failed


def test_the_system_is_the_library_loop(system, runs, tmp_path):
    """`ballscrew drive move` with the .ssd's values (the same parts coupled at library level,
    Jacobi at 62.5 µs) gives the fmpy master's table position to round-off."""
    bin_path = os.environ.get("BALLSCREW_BIN", str(ROOT / "target" / "release" / "ballscrew"))
    args = [bin_path, "drive", "move", "--time", str(system.stop_time), "--out", str(tmp_path)]
    flags = {"FeedAxisController": "--axis", "ServoMotor": "--motor", "BallScrewDrive": "--set"}
    for key, v in fc.AXIS_VALUES.items():
        comp, name = key.split(".", 1)
        args += [flags[comp], f"{name}={v}"]
    subprocess.run(args, check=True, capture_output=True)
    with open(tmp_path / "move.csv") as f:
        rows = [(float(r["t"]), float(r["z_t"]), float(r["i"])) for r in csv.DictReader(f)]
    lib = np.array(rows)[1:]  # row 0 at t = 0
    ours = runs["fmpy .ssd"]
    every = int(round((lib[1, 0] - lib[0, 0]) / system.step))
    t, z, i = ours["time"][every - 1 :: every], ours["BallScrewDrive.z_t"][every - 1 :: every], ours["ServoMotor.i"][every - 1 :: every]
    assert lib.shape[0] == t.shape[0] and np.allclose(lib[:, 0], t, atol=1e-12, rtol=0)
    assert np.max(np.abs(lib[:, 1] - z)) < 1e-12
    assert np.max(np.abs(lib[:, 2] - i)) < 1e-9 * np.ptp(i)
