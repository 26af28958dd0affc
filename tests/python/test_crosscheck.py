"""The FMI cross-check folders written by `cargo xtask crosscheck` (and by `cargo xtask test`):
fmpy's own vendor-repository validator, then each `_ref.csv` re-simulated with fmpy from the
folder's FMU, `_in.csv` and `_ref.opt`, judged by fmpy's cross-check result check and by a
tighter tolerance of our own.

BALLSCREW_CROSSCHECK points to target/crosscheck (the folder holding `fmus/`).
"""

import os
import pathlib

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.cross_check import validate_result
from fmpy.cross_check.validate_vendor_repo import read_csv, validate_test_fmu
from fmpy.util import read_ref_opt_file


@pytest.fixture(scope="module")
def model_dirs():
    root = os.environ.get("BALLSCREW_CROSSCHECK")
    if not root:
        pytest.fail("BALLSCREW_CROSSCHECK is not set: run `cargo xtask test` or `cargo xtask "
                    "crosscheck` and export BALLSCREW_CROSSCHECK=target/crosscheck", pytrace=False)
    dirs = sorted(pathlib.Path(root).glob("fmus/2.0/*/linux64/*/*/BallScrew"))
    kinds = sorted(d.parts[-5] for d in dirs)
    if kinds != ["cs", "me"]:
        pytest.fail(f"expected a cs and an me folder under {root}, found {dirs}", pytrace=False)
    return {d.parts[-5]: d for d in dirs}


@pytest.mark.parametrize("kind", ["cs", "me"])
def test_folder_passes_fmpys_vendor_validator(model_dirs, kind):
    d = model_dirs[kind]
    assert validate_test_fmu(str(d)) == []
    assert sorted(p.name for p in d.iterdir()) == [
        "BallScrew.fmu", "BallScrew_in.csv", "BallScrew_ref.csv", "BallScrew_ref.opt", "ReadMe.md"]
    ref = read_csv(d / "BallScrew_ref.csv")
    assert 1 < len(ref.dtype.names) <= 11  # time and at most 10 variables


@pytest.mark.parametrize("kind", ["cs", "me"])
def test_reference_is_reproduced_by_fmpy(model_dirs, kind):
    """CS: fmpy's 1e-4 s steps are the library's run exactly (same Simulation, same
    communication points), equal to rounding (measured 7e-13 of the span): 1e-11. ME: CVode
    at RelTol 1e-8 (atol = RelTol × nominal), integration error only, accumulated over the 158
    periods of the 1.58 kHz axial mode in 0.1 s (measured 1.3e-4 of the span): 5e-4."""
    d = model_dirs[kind]
    opts = read_ref_opt_file(str(d / "BallScrew_ref.opt"))
    ref = read_csv(d / "BallScrew_ref.csv")
    inputs = read_csv(d / "BallScrew_in.csv")
    names = list(ref.dtype.names[1:])
    res = simulate_fmu(str(d / "BallScrew.fmu"), start_time=opts["StartTime"],
                       stop_time=opts["StopTime"], output_interval=opts["StepSize"],
                       relative_tolerance=opts["RelTol"], input=inputs, output=names,
                       fmi_type="CoSimulation" if kind == "cs" else "ModelExchange")
    problem = validate_result(res, ref, opts["StartTime"], opts["StopTime"])
    assert not problem, problem
    tol = 1e-11 if kind == "cs" else 5e-4
    for n in names:
        dev = np.max(np.abs(np.interp(ref["time"], res["time"], res[n]) - ref[n])) / np.ptp(ref[n])
        assert dev < tol, (n, dev)
