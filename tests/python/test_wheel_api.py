"""The Python wheel (`import ballscrew`, built by `cargo xtask wheel`, installed by `cargo xtask
test`) against the command and the FMU: every entry point equals the `ballscrew` command's CSV
or JSON bit for bit on the same points (the command prints shortest round-trip floats, so
parsing them gives the exact doubles), and `Model.simulate` equals BallScrew.fmu stepped by
fmpy, with and without an input.
"""

from __future__ import annotations

import csv
import json
import pathlib
import subprocess

import numpy as np
import pytest

import ballscrew
from fmu_support import OUTPUT_REALS, Slave

FORCED = {"exc_F0": 6000.0, "exc_omega": 9800.0}
SETS = [a for k, v in FORCED.items() for a in ("--set", f"{k}={v!r}")]


def cli(bin_path: str, *args: str) -> str:
    p = subprocess.run([bin_path, *args], capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr
    return p.stdout


def read_csv(path: pathlib.Path) -> dict[str, list[str]]:
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return {name: [r[i] for r in body] for i, name in enumerate(header)}


def floats(col: list[str]) -> np.ndarray:
    return np.array([float(v) if v != "" else np.nan for v in col])


def same(a, b) -> bool:
    """Bitwise equality of float arrays (NaN equal to NaN)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return a.shape == b.shape and np.array_equal(a.view(np.int64), b.view(np.int64))


def test_wheel_is_installed_not_the_source_tree():
    # No repository path needed: the package comes from site-packages, with its stubs.
    root = pathlib.Path(ballscrew.__file__).resolve().parent
    assert "site-packages" in root.parts, root
    assert (root / "py.typed").is_file() and (root / "_ballscrew.pyi").is_file()
    assert ballscrew.__version__ == "0.1.0"


def test_model_parameters_equilibrium_and_modes():
    m = ballscrew.Model()
    assert m.params["N_balls"] == 23 and m.params["start_at_equilibrium"] is True
    assert [p["name"] for p in ballscrew.parameters()] == list(m.params)
    modes = m.modes()
    f = modes["frequencies"]
    assert f.shape == (5,) and np.all(np.diff(f) > 0)
    # README: 201 and 202 Hz rocking, 1098 and 1100 Hz radial, 1581 Hz axial.
    assert np.allclose(f, [201.0, 202.0, 1098.4, 1100.5, 1580.8], atol=0.6), f
    assert modes["shapes"].shape == (5, 5)
    calc = m.calculated()
    assert [calc[f"f_nat_{i + 1}"] for i in range(5)] == list(f)
    assert abs(calc["K"] - 6.518e9) < 1e6 and abs(calc["z_p"] - 8.868e-6) < 1e-9
    q = m.equilibrium()
    assert q.shape == (10,) and np.all(q[5:] == 0) and list(q[:5]) == list(modes["equilibrium"])
    # A parameter proven to reach the model: a softer contact lowers every mode by about the
    # cube root of the factor (README).
    soft = ballscrew.Model(stiffness_factor=0.125).modes()["frequencies"]
    assert abs(soft[4] / f[4] - 812.0 / 1581.0) < 0.01


def test_simulate_equals_the_fmu_stepped_by_fmpy(fmu_path):
    model = ballscrew.Model(**FORCED)
    h, n = 2e-4, 100
    res = model.simulate(n * h, h)
    assert list(res) == ["time", *ballscrew.STATE_NAMES, *ballscrew.OUTPUT_NAMES]
    assert same(res["time"], np.arange(n + 1) * h)
    with Slave(fmu_path) as s:
        s.initialize(**FORCED)
        rows = [s.reals()] + s.run(h, n)
        n_contact = s.get("n_contact")[0]
    fmu = np.array(rows)
    for i, name in enumerate(OUTPUT_REALS):
        assert same(res[name], fmu[:, i]), name
    assert res["n_contact"][-1] == n_contact
    # The forcing reached the model: the axial motion is far from the equilibrium.
    assert np.ptp(res["z"]) > 1e-6


def test_simulate_inputs_are_held_over_each_step_as_a_host_sets_them(fmu_path):
    model = ballscrew.Model()
    h, n = 1e-4, 60
    t = np.arange(n + 1) * h
    f_z = 500.0 * np.sin(2 * np.pi * 400.0 * t)
    by_array = model.simulate(n * h, h, inputs={"F_z": f_z, "M_x": 3.0})
    by_callable = model.simulate(n * h, h, inputs={"F_z": lambda tk: 500.0 * np.sin(2 * np.pi * 400.0 * tk),
                                                   "M_x": lambda tk: 3.0})
    with Slave(fmu_path) as s:
        s.initialize()
        rows = [s.reals()]
        for k in range(n):
            s.set(F_z=float(f_z[k]), M_x=3.0)
            s.step(h)
            rows.append(s.reals())
    fmu = np.array(rows)
    for i, name in enumerate(OUTPUT_REALS):
        assert same(by_array[name], fmu[:, i]), name
        assert same(by_callable[name], fmu[:, i]), name
    assert np.ptp(by_array["z"]) > 1e-8 and np.ptp(by_array["phi_x"]) > 0


def test_response_equals_ballscrew_simulate(bin_path, tmp_path):
    out = tmp_path / "sim.csv"
    cli(bin_path, "simulate", *SETS, "--transient-periods", "20", "--periods", "5",
        "--samples-per-period", "16", "--out", str(out))
    ref = read_csv(out)
    res = ballscrew.Model(**FORCED).response(transient_periods=20, periods=5, samples_per_period=16)
    assert same(res["time"], floats(ref["t"]))
    for name in [*ballscrew.STATE_NAMES, *ballscrew.OUTPUT_NAMES]:
        assert same(res[name], floats(ref[name])), name
    assert res["poincare"].shape == (5, 10) and same(res["poincare"][-1], [res[n][-1] for n in ballscrew.STATE_NAMES])


def test_orbit_equals_ballscrew_orbit_json(bin_path):
    ref = json.loads(cli(bin_path, "orbit", "--json", *SETS))
    o = ballscrew.Model(**FORCED).orbit(period=1)
    for key in ["converged", "period", "iterations", "stable"]:
        assert o[key] == ref[key], key
    for key in ["residual", "max_abs_multiplier"]:
        assert same(o[key], ref[key]), key
    assert same(o["state"], ref["state"])
    mu = o["floquet_multipliers"]
    assert mu.dtype == np.complex128
    assert same(mu.real, [z["re"] for z in ref["floquet_multipliers"]])
    assert same(mu.imag, [z["im"] for z in ref["floquet_multipliers"]])
    for key in ["amplitude", "rms"]:
        assert sorted(o[key]) == sorted(ref[key]) == sorted(ballscrew.STATE_NAMES[:5])
        assert same([o[key][n] for n in ref[key]], list(ref[key].values())), key
    assert o["converged"] and o["stable"] and max(abs(mu)) < 1


def test_frf_equals_ballscrew_frf(bin_path, tmp_path):
    out = tmp_path / "frf.csv"
    opts = ["--from", "9000", "--to", "10000", "--points", "3", "--transient-periods", "30",
            "--periods", "8", "--samples-per-period", "16"]
    cli(bin_path, "frf", *opts, *SETS, "--out", str(out))
    ref = read_csv(out)
    res = ballscrew.frf(ballscrew.Model(**FORCED), 9000.0, 10000.0, 3, transient_periods=30,
                        periods=8, samples_per_period=16)
    assert res["direction"] == ref["direction"]
    for name in ["exc_omega", "rms_x", "rms_y", "rms_z", "rms_phi_x", "rms_phi_y"]:
        assert same(res[name], floats(ref[name])), name


def test_bifurcation_and_classify_equal_the_command(bin_path, tmp_path):
    sweep = ["--from", "9000", "--to", "10000", "--points", "3", "--transient-periods", "20",
             "--periods", "4"]
    out = tmp_path / "bif.csv"
    cli(bin_path, "bifurcation", *sweep, *SETS, "--out", str(out))
    ref = read_csv(out)
    res = ballscrew.bifurcation(ballscrew.Model(**FORCED), 9000.0, 10000.0, 3,
                                transient_periods=20, periods=4)
    assert same(res["param"], floats(ref["param"])) and list(res["sample"]) == [int(v) for v in ref["sample"]]
    for name in ballscrew.STATE_NAMES:
        assert same(res[name], floats(ref[name])), name
    assert res["poincare"].shape == (3, 4, 10) and same(res["poincare"][:, :, 2].ravel(), res["z"])
    out = tmp_path / "cls.csv"
    cli(bin_path, "classify", *sweep, "--lyapunov-periods", "20", *SETS, "--out", str(out))
    ref = read_csv(out)
    res = ballscrew.classify(ballscrew.Model(**FORCED), 9000.0, 10000.0, 3, transient_periods=20,
                             periods=4, lyapunov_periods=20)
    assert res["motion"] == ref["motion"]
    assert [str(p) if p else "" for p in res["period"]] == ref["period"]
    for name in ["param", "lyapunov_per_s", "amplitude_m", "drift"]:
        assert same(res[name], floats(ref[name])), name


def test_map_equals_ballscrew_map(bin_path, tmp_path):
    out = tmp_path / "map.csv"
    cli(bin_path, "map", "--x", "exc_omega:9000:10000:2", "--y", "exc_F0:3000:6000:2",
        "--transient-periods", "20", "--periods", "6", "--lyapunov-periods", "20", "--out", str(out))
    ref = read_csv(out)
    res = ballscrew.map(None, ("exc_omega", 9000.0, 10000.0, 2), ("exc_F0", 3000.0, 6000.0, 2),
                        transient_periods=20, periods=6, lyapunov_periods=20)
    assert res["motion"] == ref["motion"]
    for name in ["point", "ix", "iy"]:
        assert list(res[name]) == [int(v) for v in ref[name]], name
    for name in ["exc_omega", "exc_F0", "lyapunov_per_s", "amplitude_m", "drift"]:
        assert same(res[name], floats(ref[name])), name


def test_continue_branch_equals_ballscrew_continue(bin_path, tmp_path):
    out, bif = tmp_path / "branch.csv", tmp_path / "bif.json"
    cli(bin_path, "continue", "--from", "9000", "--to", "9600", *SETS, "--out", str(out),
        "--bifurcations", str(bif))
    ref = read_csv(out)
    ref_bif = json.loads(bif.read_text())
    res = ballscrew.continue_branch(ballscrew.Model(**FORCED), 9000.0, 9600.0)
    assert len(res["param"]) == len(ref["param"]) > 5
    for name in ref:
        if name == "stable":
            assert [str(int(v)) for v in res[name]] == ref[name]
        else:
            assert same(res[name], floats(ref[name])), name
    assert len(res["bifurcations"]) == len(ref_bif)
    for b, r in zip(res["bifurcations"], ref_bif):
        assert (b["type"], b["period"], b["located"]) == (r["type"], r["period"], r["located"])
        assert same(b["param"], r["param"]) and same(b["state"], r["state"])
        assert same(b["multipliers"].real, [z["re"] for z in r["multipliers"]])
    assert res["branches"][0]["points"] == len(res["param"])
    assert np.all(np.diff(res["arclength"]) > 0)


def test_seeded_search_with_sweep_points_equals_ballscrew_continue(bin_path, tmp_path):
    # The multi-start search seeded from brute-force sweeps too (`--sweep-points`): the same
    # branches as the command, point for point.
    out = tmp_path / "seeded.csv"
    cli(bin_path, "continue", "--from", "9000", "--to", "9600", *SETS, "--seeds", "2",
        "--sweep-points", "6", "--locate", "stability", "--out", str(out))
    ref = read_csv(out)
    res = ballscrew.continue_branch(ballscrew.Model(**FORCED), 9000.0, 9600.0, seeds=2,
                                    sweep_points=6, locate="stability")
    assert len(res["param"]) == len(ref["param"]) > 5
    for name in ("param", "max_abs_multiplier", "rms_z", "x", "v_z"):
        assert same(res[name], floats(ref[name])), name
    # The sweeps' end states are outcomes after the seeds': 2 seeds × 2 starts, then up to 12.
    assert len(res["seeds"]) > 4


def test_spectrum3d_equals_ballscrew_spectrum3d(bin_path, tmp_path):
    out = tmp_path / "spec.csv"
    opts = ["--from", "9000", "--to", "9800", "--points", "3", "--transient-periods", "30",
            "--periods", "16", "--samples-per-period", "16", "--coord", "x", "--window", "hann",
            "--fmax-hz", "4000"]
    cli(bin_path, "spectrum3d", *opts, *SETS, "--out", str(out))
    ref = read_csv(out)
    res = ballscrew.spectrum3d(ballscrew.Model(**FORCED), 9000.0, 9800.0, 3, transient_periods=30,
                               periods=16, samples_per_period=16, coord="x", window="hann", fmax_hz=4000.0)
    for name in ["param", "freq_hz", "amplitude"]:
        assert same(res[name], floats(ref[name])), name
    assert [s["value"] for s in res["spectra"]] == [9000.0, 9400.0, 9800.0]
    # 16 periods sampled: bin 16 is the forcing frequency ω/2π, and a strong line there.
    for s in res["spectra"]:
        assert abs(s["freq_hz"][16] / (s["value"] / (2 * np.pi)) - 1) < 1e-12 and s["freq_hz"][-1] <= 4000.0
        assert s["amplitude"][16] > 10 * np.median(s["amplitude"])


def test_continue_branch_switch_equals_ballscrew_continue_switch(bin_path, tmp_path):
    out, bif = tmp_path / "branch.csv", tmp_path / "bif.json"
    cli(bin_path, "continue", "--from", "1515", "--to", "1530", "--set", "exc_F0=6000.0", "--switch",
        "--out", str(out), "--bifurcations", str(bif))
    ref = read_csv(out)
    ref_bif = json.loads(bif.read_text())
    res = ballscrew.continue_branch(ballscrew.Model(exc_F0=6000.0), 1515.0, 1530.0, switch=True)
    assert res["switch"] == "continued"
    assert [b["period"] for b in res["branches"]] == [1, 2]
    assert len(res["param"]) == len(ref["param"])
    for name in ref:
        if name == "stable":
            assert [str(int(v)) for v in res[name]] == ref[name]
        else:
            assert same(res[name], floats(ref[name])), name
    assert [(b["type"], b["period"], b["branch"]) for b in res["bifurcations"]][0] == ("period_doubling", 1, 0)
    assert len(res["bifurcations"]) == len(ref_bif)
    for b, r in zip(res["bifurcations"], ref_bif):
        assert same(b["param"], r["param"]) and same(b["state"], r["state"])
    # Without a period doubling the switch says so and the one branch stays.
    none = ballscrew.continue_branch(ballscrew.Model(**FORCED), 9000.0, 9100.0, switch=True, locate="stability")
    assert none["switch"] == "no period doubling on the branch" and len(none["branches"]) == 1
    assert ballscrew.continue_branch(ballscrew.Model(**FORCED), 9000.0, 9050.0)["switch"] is None


def test_the_stubs_name_every_entry_point_with_its_arguments():
    import ast
    import inspect

    stub = ast.parse((pathlib.Path(ballscrew.__file__).parent / "_ballscrew.pyi").read_text())
    declared = {}
    for node in stub.body:
        if isinstance(node, ast.FunctionDef):
            declared[node.name] = node
        elif isinstance(node, ast.ClassDef):
            declared[node.name] = node
            for item in node.body:
                if isinstance(item, ast.FunctionDef):
                    declared[f"{node.name}.{item.name}"] = item
        elif isinstance(node, ast.AnnAssign):
            declared[node.target.id] = node
    public = [n for n in ballscrew.__all__]
    for cls in (ballscrew.Model, ballscrew.DriveModel):
        public += [f"{cls.__name__}.{m}" for m in dir(cls) if not m.startswith("_")]
    missing = [n for n in public if n not in declared]
    assert missing == [], missing
    for name in public:
        obj = ballscrew
        for part in name.split("."):
            obj = getattr(obj, part)
        if not callable(obj) or isinstance(obj, type) or isinstance(obj, property):
            continue
        try:
            sig = inspect.signature(obj)
        except (TypeError, ValueError):
            continue
        got = [p for p in sig.parameters if p not in ("self",)]
        args = declared[name].args
        want = [a.arg for a in args.posonlyargs + args.args + args.kwonlyargs if a.arg != "self"]
        want += [args.vararg.arg] if args.vararg else []
        want += [args.kwarg.arg] if args.kwarg else []
        assert got == want, (name, got, want)
