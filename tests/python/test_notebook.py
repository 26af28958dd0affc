"""docs/notebooks/quickstart.ipynb: committed without outputs, and it runs from top to bottom
(nbclient, the venv's ipykernel) against the installed wheel, drawing its five figures."""

from __future__ import annotations

import base64
import os
import pathlib

import nbformat
import pytest
from nbclient import NotebookClient

NOTEBOOK = pathlib.Path(__file__).resolve().parents[2] / "docs" / "notebooks" / "quickstart.ipynb"


def test_notebook_is_committed_without_outputs():
    nb = nbformat.read(NOTEBOOK, as_version=4)
    code = [c for c in nb.cells if c.cell_type == "code"]
    assert len(code) >= 5
    for c in code:
        assert c.outputs == [] and c.execution_count is None, c.source[:60]


def test_notebook_runs_and_draws_its_figures(tmp_path):
    nb = nbformat.read(NOTEBOOK, as_version=4)
    # The kernel runs in a scratch folder: the notebook needs no repository path.
    NotebookClient(nb, timeout=900, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}}).execute()
    images, text = [], []
    for c in nb.cells:
        for o in c.get("outputs", []):
            assert o.output_type != "error", o
            if "data" in o and "image/png" in o.data:
                images.append(base64.b64decode(o.data["image/png"]))
            if o.output_type == "stream":
                text.append(o.text)
    # One figure each: the four panels, the bifurcation diagram, the multipliers, the branch,
    # the feed drive's compliance and stiffness.
    assert len(images) == 5 and all(i.startswith(b"\x89PNG") and len(i) > 10_000 for i in images)
    out = "".join(text)
    assert "converged: True  stable: True" in out, out
    assert "progress reached 31" in out, out
    assert "k_axial = 2.3975e+08 N/m" in out, out
    keep = os.environ.get("BALLSCREW_NOTEBOOK_PNG")
    if keep:  # to look at the figures: BALLSCREW_NOTEBOOK_PNG=dir
        for k, i in enumerate(images, 1):
            pathlib.Path(keep, f"quickstart_{k}.png").write_bytes(i)
