"""`Model.all_orbits` of the Python wheel against `ballscrew orbit --all --json`: at 6000 N and
11100 rad/s (between the fold and the Neimark–Sacker point of the resonance, where the small
stable orbit coexists with two stable resonant ones) the same orbits, with the command's
defaults and with every option changed; bad options raise ValueError with the library's
message (the command's). The GIL is released during the search (test_wheel_threads.py).
"""

from __future__ import annotations

import json
import subprocess

import numpy as np
import pytest

import ballscrew

POINT = {"exc_F0": 6000.0, "exc_omega": 11100.0}
SETS = [a for k, v in POINT.items() for a in ("--set", f"{k}={v!r}")]
#: Every option away from its default (the command's flag, the binding's keyword, the value).
CHANGED = [
    ("--sweep-steps", "sweep_steps", 4),
    ("--sweep-span", "sweep_span", 0.05),
    ("--random", "random", 2),
    ("--box", "box_size", 1.5),
    ("--rng-seed", "rng_seed", 7),
    ("--max-iter", "max_iter", 15),
    ("--tol", "tol", 2e-6),
    ("--samples-per-period", "samples_per_period", 32),
    ("--transient", "transient_time", 0.5),
]


def command(bin_path: str, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run([bin_path, "orbit", "--all", *SETS, *args], capture_output=True,
                          text=True, timeout=600)


def close(a, b, rel: float = 1e-9) -> bool:
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return a.shape == b.shape and bool(np.all(np.abs(a - b) <= rel * np.max(np.abs(b))))


def assert_same_report(got: dict, ref: dict) -> None:
    assert sorted(k for k in got) == sorted(ref), (sorted(got), sorted(ref))
    for key in ["seeds", "not_converged", "rhs_evaluations"]:
        assert got[key] == ref[key], key
    assert len(got["orbits"]) == len(ref["orbits"])
    for o, r in zip(got["orbits"], ref["orbits"]):
        for key in ["converged", "period", "iterations", "stable", "found_from"]:
            assert o[key] == r[key], key
        assert close(o["state"], r["state"]), (o["state"], r["state"])
        assert close(o["max_abs_multiplier"], r["max_abs_multiplier"])
        assert close(o["residual"], r["residual"], 1e-6)
        mu = o["floquet_multipliers"]
        assert mu.dtype == np.complex128
        want = np.array([complex(z["re"], z["im"]) for z in r["floquet_multipliers"]])
        assert mu.shape == want.shape and np.all(np.abs(mu - want) <= 1e-9 * np.max(np.abs(want)))
        for key in ["amplitude", "rms"]:
            assert sorted(o[key]) == sorted(r[key]) == sorted(ballscrew.STATE_NAMES[:5])
            assert close([o[key][n] for n in r[key]], list(r[key].values())), key


def test_all_orbits_equal_ballscrew_orbit_all_json(bin_path):
    p = command(bin_path, "--json")
    assert p.returncode == 0, p.stderr
    ref = json.loads(p.stdout)
    got = ballscrew.Model(**POINT).all_orbits()
    assert_same_report(got, ref)
    # What makes the point worth testing: stable orbits of different size coexist, one of them
    # (the small one, z amplitude about 29 µm) reached only by the sweep tracked by Newton.
    stable = [o for o in got["orbits"] if o["stable"]]
    assert len(stable) >= 2 and all(max(abs(o["floquet_multipliers"])) < 1 for o in stable)
    z = sorted(o["amplitude"]["z"] for o in stable)
    assert 20e-6 < z[0] < 40e-6 and z[-1] > 4 * z[0], z
    small = next(o for o in stable if o["amplitude"]["z"] == z[0])
    assert not any(s.startswith("rest") for s in small["found_from"]), small["found_from"]


def test_every_option_reaches_the_search_as_the_command_takes_it(bin_path):
    flags = [a for flag, _, v in CHANGED for a in (flag, repr(v))]
    p = command(bin_path, "--json", *flags)
    assert p.returncode == 0, p.stderr
    ref = json.loads(p.stdout)
    got = ballscrew.Model(**POINT).all_orbits(**{kw: v for _, kw, v in CHANGED})
    assert_same_report(got, ref)


@pytest.mark.parametrize(
    "options, flags, message",
    [
        ({"sweep_steps": 1001}, ["--sweep-steps", "1001"], "sweep steps must be <= 1000 and the sweep span in (0, 1)"),
        ({"sweep_span": 1.0}, ["--sweep-span", "1"], "sweep steps must be <= 1000 and the sweep span in (0, 1)"),
        ({"sweep_span": float("nan")}, ["--sweep-span", "NaN"], "sweep steps must be <= 1000 and the sweep span in (0, 1)"),
        ({"random": 10001}, ["--random", "10001"], "random starts must be <= 10000 and the box size in (0, 100]"),
        ({"box_size": 0.0}, ["--box", "0"], "random starts must be <= 10000 and the box size in (0, 100]"),
        ({"box_size": 101.0}, ["--box", "101"], "random starts must be <= 10000 and the box size in (0, 100]"),
        ({"tol": 2.0}, ["--tol", "2"], "the Newton tolerance must be in (0, 1)"),
        ({"max_iter": 1001}, ["--max-iter", "1001"], "Newton iterations must be 1..=1000"),
    ],
)
def test_bad_options_raise_value_error_with_the_library_message(bin_path, options, flags, message):
    p = command(bin_path, *flags)
    assert p.returncode == 2 and message in p.stderr, p.stderr
    m = ballscrew.Model(**POINT)
    with pytest.raises(ValueError) as e:
        m.all_orbits(**options)
    assert str(e.value) == message


@pytest.mark.parametrize(
    "call, error, message",
    [
        (lambda m: m.replace(exc_omega=0.0).all_orbits(), ValueError, r"exc_omega"),
        (lambda m: m.all_orbits(transient_periods=10, transient_time=0.1), ValueError, r"transient_periods or transient_time, not both"),
        (lambda m: m.all_orbits(transient_time=-1.0), ValueError, r"transient_time = -1 must be a time >= 0 \(s\)"),
        (lambda m: m.all_orbits(transient_periods=10**8), ValueError, r"transient_periods = 100000000 must be an integer in 0\.\.=10000000"),
        (lambda m: m.all_orbits(period=0), ValueError, r"period = 0 must be an integer in 1\.\.=1000"),
        (lambda m: m.all_orbits(sweep_steps=-1), ValueError, r"sweep_steps = -1 must be an integer"),
        (lambda m: m.all_orbits(random=2.5), TypeError, r"random must be an integer, not float"),
        (lambda m: m.all_orbits(box_size="2"), TypeError, r"box_size must be a number, not str"),
        (lambda m: m.all_orbits(rng_seed=True), TypeError, r"rng_seed must be an integer, not bool"),
    ],
)
def test_bad_arguments_raise_the_documented_errors(call, error, message):
    with pytest.raises(error, match=message):
        call(ballscrew.Model(**POINT))
