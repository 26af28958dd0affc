"""The nonlinear 5-DOF ball screw of docs/model.md, its simulation and analyses, in Python.

Everything is SI (m, rad, N, N·m, kg, s) and named as in the model reference (docs/model.md) and
the FMU: parameters, states (``x`` … ``w_y``), inputs (``F_x`` … ``M_y``) and outputs
(``F_Nx`` … ``M_Ny``, ``n_contact``, ``Q_max``, ``p_max``). Results are dicts of numpy arrays
with the column names of the ``ballscrew`` command's CSV and JSON files, and equal them bit
for bit on the same points.

Errors: a bad parameter name or value, or a bad option value, raises ``ValueError`` (naming
the parameter, its value and its range); an argument of the wrong type raises ``TypeError``; a
run that fails (the solver, shooting) raises ``RuntimeError``; Ctrl-C during a long call raises
``KeyboardInterrupt`` once the work in flight has stopped, and an exception raised by a
``progress`` callback ends the call and is raised.

Long calls (sweeps, maps, continuation, simulations) release the GIL, so other Python threads
run meanwhile, and run their points on the library's thread pool (``RAYON_NUM_THREADS`` sets
its size). ``progress(done, total)`` is called from the calling thread about every 50 ms.
"""

from ._ballscrew import (
    DRIVE_INPUT_NAMES,
    DRIVE_OUTPUT_NAMES,
    DRIVE_STATE_NAMES,
    GIT_COMMIT,
    INPUT_NAMES,
    MAX_SAMPLES,
    OUTPUT_NAMES,
    STATE_NAMES,
    DriveModel,
    Model,
    bifurcation,
    classify,
    continue_branch,
    drive_parameters,
    float_text,
    frf,
    lyapunov,
    map,
    parameters,
    spectrum3d,
)

try:
    from importlib.metadata import version as _version

    __version__ = _version("ballscrew")
except Exception:  # pragma: no cover - not installed as a distribution
    __version__ = "0+unknown"

__all__ = [
    "DRIVE_INPUT_NAMES",
    "DRIVE_OUTPUT_NAMES",
    "DRIVE_STATE_NAMES",
    "GIT_COMMIT",
    "INPUT_NAMES",
    "MAX_SAMPLES",
    "OUTPUT_NAMES",
    "STATE_NAMES",
    "DriveModel",
    "Model",
    "bifurcation",
    "classify",
    "continue_branch",
    "drive_parameters",
    "float_text",
    "frf",
    "lyapunov",
    "map",
    "parameters",
    "spectrum3d",
]
