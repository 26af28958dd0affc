"""Sanity checks of the Python test environment and the packaged FMU."""

import zipfile


def test_fmpy_and_libcosimpy_import():
    import fmpy  # noqa: F401
    import libcosimpy  # noqa: F401
    from libcosimpy.CosimExecution import CosimExecution

    execution = CosimExecution.from_step_size(step_size=int(1e6))  # 1 ms in ns
    assert execution is not None


def test_fmu_layout(fmu_path):
    with zipfile.ZipFile(fmu_path) as z:
        names = set(z.namelist())
    assert "modelDescription.xml" in names
    assert any(n.startswith("binaries/") and n.split("/")[-1].startswith("BallScrew.") for n in names), names


def test_model_description(fmu_path):
    import fmpy

    md = fmpy.read_model_description(fmu_path)  # validates against the FMI 2.0 schema
    assert md.fmiVersion == "2.0"
    assert md.coSimulation is not None, "FMU must support co-simulation"
    assert md.coSimulation.modelIdentifier == "BallScrew"


def test_cli_binary(bin_path):
    import os

    assert os.access(bin_path, os.X_OK)
