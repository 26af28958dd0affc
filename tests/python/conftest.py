"""Shared pytest fixtures for the ballscrew FMU / CLI tests.

Run through `cargo xtask test`, which builds and packages everything and sets:

  BALLSCREW_FMU  absolute path to target/fmu/BallScrew.fmu
  BALLSCREW_BIN  absolute path to target/release/ballscrew (the CLI)

A missing or wrong variable is a test *error*, never a skip: a run that silently
skipped the FMU tests would look green while testing nothing.
"""

import os
import pathlib
import sys

import pytest

# tools/system_master.py (the rig's fmpy master, also run by `cargo xtask system`) is
# imported by the system tests as `system_master`. It is loaded from its file rather than by
# putting tools/ on sys.path, where the folder tools/ballscrew_dask/ would shadow the installed
# ballscrew_dask package as an empty namespace package.
def _load_system_master():
    import importlib.util

    path = pathlib.Path(__file__).resolve().parents[2] / "tools" / "system_master.py"
    spec = importlib.util.spec_from_file_location("system_master", path)
    module = importlib.util.module_from_spec(spec)
    sys.modules["system_master"] = module
    spec.loader.exec_module(module)


_load_system_master()


def _required_file(var: str, what: str) -> str:
    value = os.environ.get(var)
    if not value:
        pytest.fail(
            f"{var} is not set: it must point to {what}. "
            "Run the Python tests via `cargo xtask test` (or `cargo xtask test --python-only`), "
            f"or export {var} yourself.",
            pytrace=False,
        )
    path = pathlib.Path(value)
    if not path.is_file():
        pytest.fail(f"{var}={value!r} does not exist or is not a file (expected {what})", pytrace=False)
    return str(path.resolve())


@pytest.fixture(scope="session")
def fmu_path() -> str:
    """Absolute path (str) of the packaged FMI 2.0 co-simulation FMU."""
    return _required_file("BALLSCREW_FMU", "the packaged BallScrew.fmu")


@pytest.fixture(scope="session")
def bin_path() -> str:
    """Absolute path (str) of the release `ballscrew` CLI binary."""
    path = _required_file("BALLSCREW_BIN", "the release `ballscrew` CLI binary")
    if not os.access(path, os.X_OK):
        pytest.fail(f"BALLSCREW_BIN={path!r} is not executable", pytrace=False)
    return path
