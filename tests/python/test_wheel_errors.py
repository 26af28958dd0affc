"""Every error path of the Python wheel raises the documented exception with its message
(ValueError for a bad name or value, naming it, its value and its range; TypeError for a wrong
type; RuntimeError for a failed run; a callback's own exception), and no argument crashes the
interpreter: a bounded random loop (fixed seed) over hostile arguments to every entry point.
"""

from __future__ import annotations

import random

import numpy as np
import pytest

import ballscrew

FORCED = {"exc_F0": 6000.0, "exc_omega": 9800.0}


@pytest.mark.parametrize(
    "params, message",
    [
        ({"foo": 1.0}, r"unknown parameter `foo` \(see docs/model.md for the names: d_m, lead, "),
        ({"m": -1.0}, r"parameter `m` = -1 is invalid: must be in \[0\.001, 1000000\]"),
        ({"m": float("nan")}, r"parameter `m` = NaN is invalid: must be in"),
        ({"m": "heavy"}, r"parameter `m` = 'heavy' is invalid: must be a number"),
        ({"N_balls": 23.5}, r"parameter `N_balls` = 23\.5 is invalid: must be a whole number"),
        ({"N_balls": 2}, r"parameter `N_balls` = 2 is invalid: must be in \[3, 10000\]"),
        ({"start_at_equilibrium": 2}, r"parameter `start_at_equilibrium` = 2 is invalid: must be True or False"),
        ({"solver": 7}, r"parameter `solver`"),
        ({"d_m": 0.007}, r"parameter `d_m` = 0\.007 is invalid: must be > D_ball"),
        ({"exc_omega": float("inf")}, r"parameter `exc_omega` = inf is invalid"),
    ],
)
def test_bad_parameter_raises_value_error_naming_it(params, message):
    with pytest.raises(ValueError, match=message):
        ballscrew.Model(**params)
    with pytest.raises(ValueError, match=message):
        ballscrew.Model().replace(**params)


def test_a_good_value_reaches_the_model_and_replace_keeps_the_rest():
    m = ballscrew.Model(N_balls=20, start_at_equilibrium=False, exc_F0=10)
    assert m.params["N_balls"] == 20 and m.params["start_at_equilibrium"] is False
    r = m.replace(exc_omega=5.0)
    assert r.params["N_balls"] == 20 and r.params["exc_omega"] == 5.0 and m.params["exc_omega"] == 0.0


def _raise(*_):
    raise ZeroDivisionError("from the callback")


@pytest.mark.parametrize(
    "call, error, message",
    [
        (lambda m: m.simulate(0.0, 1e-4), ValueError, r"t_end = 0 s and dt_out = 0\.0001 s must be > 0"),
        (lambda m: m.simulate(1e-3, 3e-4), ValueError, r"not a whole number of dt_out"),
        (lambda m: m.simulate(1e3, 1e-5), ValueError, r"output steps is more than 2000000"),
        (lambda m: m.simulate(float("nan"), 1e-4), ValueError, r"t_end = NaN must be finite"),
        (lambda m: m.simulate("1", 1e-4), TypeError, r"t_end must be a number, not str"),
        (lambda m: m.simulate(1e-3, 1e-4, inputs={"F_q": 1.0}), ValueError, r"unknown input `F_q` \(one of F_x, F_y, F_z, M_x, M_y\)"),
        (lambda m: m.simulate(1e-3, 1e-4, inputs={"F_z": [1.0, 2.0]}), ValueError, r"input `F_z`: 2 values; give a number, an array of len\(time\) = 11"),
        (lambda m: m.simulate(1e-3, 1e-4, inputs={"F_z": np.zeros((11, 2))}), ValueError, r"input `F_z`: not a 1-D array"),
        (lambda m: m.simulate(1e-3, 1e-4, inputs={"F_z": float("nan")}), ValueError, r"input `F_z`: NaN is not finite"),
        (lambda m: m.simulate(1e-3, 1e-4, inputs={"F_z": lambda t: "x"}), ValueError, r"the callable returned 'x' at t = 0"),
        (lambda m: m.simulate(1e-3, 1e-4, inputs={"F_z": _raise}), ZeroDivisionError, r"from the callback"),
        (lambda m: m.simulate(1e-3, 1e-4, inputs=[1.0]), TypeError, r"inputs must be a dict"),
        (lambda m: m.simulate(1e-3, 1e-4, progress=_raise), ZeroDivisionError, r"from the callback"),
        (lambda m: m.simulate(1e-3, 1e-4, inputs={"F_x": 1e300}), RuntimeError, r"non-finite|underflow|steps"),
        (lambda m: m.response(), ValueError, r"parameter `exc_omega` = 0 is invalid: this needs exc_omega > 0"),
        (lambda m: m.orbit(), ValueError, r"exc_omega"),
    ],
)
def test_model_call_errors(call, error, message):
    with pytest.raises(error, match=message):
        call(ballscrew.Model())


@pytest.mark.parametrize(
    "call, error, message",
    [
        (lambda m: m.response(samples_per_period=1), ValueError, r"samples_per_period = 1 must be an integer in 2\.\.="),
        (lambda m: m.response(periods=0), ValueError, r"periods = 0 must be an integer in 1\.\.="),
        (lambda m: m.response(periods=2.5), TypeError, r"periods must be an integer, not float"),
        (lambda m: m.response(transient_time=-1.0), ValueError, r"transient_time = -1 must be finite and >= 0"),
        (lambda m: m.response(transient_time=1e9), ValueError, r"more than 10000000 forcing periods"),
        (lambda m: m.response(periods=10**6, samples_per_period=64), ValueError, r"more than 2000000 samples"),
        (lambda m: m.orbit(period=0), ValueError, r"period = 0 must be an integer in 1\.\.=1000"),
        (lambda m: m.orbit(start=[1.0, 2.0]), ValueError, r"start must be 10 finite numbers"),
        (lambda m: m.orbit(start=[np.nan] * 10), ValueError, r"start must be 10 finite numbers"),
        (lambda m: m.orbit(tol=-1.0), ValueError, r"tol"),
    ],
)
def test_forced_model_call_errors(call, error, message):
    with pytest.raises(error, match=message):
        call(ballscrew.Model(**FORCED))


F = ballscrew.Model(**FORCED)


@pytest.mark.parametrize(
    "call, error, message",
    [
        (lambda: ballscrew.bifurcation(F, 1.0, 2.0, param="foo"), ValueError, r"param: unknown parameter `foo`"),
        (lambda: ballscrew.bifurcation(F, 1.0, 2.0, param="start_at_equilibrium"), ValueError, r"is a boolean and cannot be swept"),
        (lambda: ballscrew.bifurcation(F, 1.0, 2.0, mode="sideways"), ValueError, r"mode `sideways` must be fresh, up or down"),
        (lambda: ballscrew.bifurcation(F, 1.0, 2.0, 0), ValueError, r"points = 0 must be an integer in 1\.\.="),
        (lambda: ballscrew.bifurcation(F, 1.0, 2.0, 1.5), TypeError, r"points must be an integer, not float"),
        (lambda: ballscrew.bifurcation(F, float("nan"), 2.0), ValueError, r"from_ = NaN must be finite"),
        (lambda: ballscrew.bifurcation(F, 9000.0, 9100.0, shard=(3, 2)), ValueError, r"shard k = 3 must be an integer in 1\.\.=2"),
        (lambda: ballscrew.bifurcation(F, 9000.0, 9100.0, shard="1/2"), ValueError, r"shard must be a pair"),
        (lambda: ballscrew.bifurcation(F, 9000.0, 9100.0, 100000), ValueError, r"more than 2000000 samples"),
        (lambda: ballscrew.bifurcation(F, -1.0, 9100.0), ValueError, r"parameter `exc_omega` = -1 is invalid"),
        (lambda: ballscrew.bifurcation(F), TypeError, r"from_ and to are required"),
        (lambda: ballscrew.frf(F, 9000.0, 9100.0, method="magic"), ValueError, r"method `magic` must be brute or continuation"),
        (lambda: ballscrew.frf(F, 9000.0, 9100.0, seeds=3), ValueError, r"seeds needs method=\"continuation\""),
        (lambda: ballscrew.frf(F, 0.0, 9100.0, method="continuation"), ValueError, r"from_ and to must be finite, > 0 and different"),
        (lambda: ballscrew.classify(F, 9000.0, 9100.0, tol=0.0), ValueError, r"tol = 0 must be > 0"),
        (lambda: ballscrew.map(F, ("exc_omega", 1.0, 2.0, 2), ("exc_omega", 1.0, 2.0, 2)), ValueError, r"x and y are both `exc_omega`"),
        (lambda: ballscrew.map(F, ("foo", 1.0, 2.0, 2), ("exc_F0", 1.0, 2.0, 2)), ValueError, r"x: unknown parameter `foo`"),
        (lambda: ballscrew.map(F, ("exc_omega", 1.0, 2.0), ("exc_F0", 1.0, 2.0, 2)), ValueError, r"x must be \(name, from, to, points\)"),
        (lambda: ballscrew.continue_branch(F, 9000.0, 9000.0), ValueError, r"from_ and to must be finite and different"),
        (lambda: ballscrew.continue_branch(F, 9000.0, 9100.0, param="N_balls"), ValueError, r"param `N_balls` is not a real parameter"),
        (lambda: ballscrew.continue_branch(F, 9000.0, 9100.0, locate="some"), ValueError, r"locate `some` must be all or stability"),
        (lambda: ballscrew.continue_branch(F, 9000.0, 9100.0, step=2.0), ValueError, r"steps must satisfy 0 < h_min <= h0 <= h_max <= 1"),
        (lambda: ballscrew.continue_branch(F, 9000.0, 9100.0, seeds=0), ValueError, r"seeds = 0 must be an integer in 1\.\.="),
        (lambda: ballscrew.continue_branch(F, 9000.0, 9100.0, seeds=2, start=[0.0] * 10), ValueError, r"seeds starts from each seed's equilibrium"),
        (lambda: ballscrew.continue_branch(F, 9000.0, 9100.0, sweep_points=4), ValueError, r"sweep_points seeds the multi-start search: it needs seeds"),
        (lambda: ballscrew.continue_branch(F, 9000.0, 9100.0, seeds=2, sweep_points=1), ValueError, r"sweep_points: sweep points must be 2\.\.=10000"),
        (lambda: ballscrew.frf(F, 9000.0, 9100.0, method="continuation", sweep_points=-1), ValueError, r"sweep_points = -1 must be an integer in 0\.\.="),
        (lambda: ballscrew.lyapunov(ballscrew.Model()), ValueError, r"exc_omega"),
        (lambda: ballscrew.bifurcation(F, 9000.0, 9100.0, 2, periods=1, transient_periods=0, progress=_raise), ZeroDivisionError, r"from the callback"),
    ],
)
def test_study_errors(call, error, message):
    with pytest.raises(error, match=message):
        call()


HOSTILE = [None, -1, 0, 2**70, -(2**70), 1.5, float("nan"), float("inf"), float("-inf"), "x", b"x",
           [], [1.0, 2.0], {}, (), object(), True, 1 + 1j, np.zeros((3, 3)), np.full(10**6, 1.0),
           np.float32(2.5), np.int64(-3), lambda *a: 1.0, _raise]

#: Cheap valid calls; the fuzz replaces some arguments with hostile values.
TEMPLATES = {
    "simulate": (lambda **k: F.simulate(**k), {"t_end": 2e-4, "dt_out": 1e-4, "inputs": None}),
    "response": (lambda **k: F.response(**k), {"transient_periods": 0, "periods": 1, "samples_per_period": 4}),
    "orbit": (lambda **k: F.orbit(**k), {"transient_periods": 0, "max_iter": 1, "restarts": 0, "period": 1, "start": None}),
    "all_orbits": (lambda **k: F.all_orbits(**k), {"transient_periods": 0, "max_iter": 1, "sweep_steps": 0, "random": 0, "box_size": 2.0, "rng_seed": 1}),
    "bifurcation": (lambda **k: ballscrew.bifurcation(**k), {"model": F, "from_": 9000.0, "to": 9100.0, "points": 2, "transient_periods": 0, "periods": 1, "mode": "fresh", "shard": None}),
    "classify": (lambda **k: ballscrew.classify(**k), {"model": F, "from_": 9000.0, "to": 9100.0, "points": 1, "transient_periods": 0, "periods": 2, "lyapunov_periods": 0, "tol": 1e-4}),
    "frf": (lambda **k: ballscrew.frf(**k), {"model": F, "from_": 9000.0, "to": 9100.0, "points": 1, "transient_periods": 0, "periods": 1, "samples_per_period": 4}),
    "map": (lambda **k: ballscrew.map(**k), {"model": F, "x": ("exc_omega", 9000.0, 9100.0, 1), "y": ("exc_F0", 10.0, 20.0, 1), "transient_periods": 0, "periods": 1, "lyapunov_periods": 0}),
    "lyapunov": (lambda **k: ballscrew.lyapunov(**k), {"model": F, "periods": 2, "transient_periods": 0, "sampled_periods": 1}),
    "continue_branch": (lambda **k: ballscrew.continue_branch(**k), {"model": F, "from_": 9000.0, "to": 9010.0, "max_points": 2, "transient_periods": 0, "max_iter": 2, "restarts": 0, "locate": "stability"}),
}

D = ballscrew.DriveModel(exc_F0=400.0, exc_omega=2500.0)

#: The feed drive's entry points, fuzzed the same way.
DRIVE_TEMPLATES = {
    "DriveModel.simulate": (lambda **k: D.simulate(**k), {"t_end": 2e-4, "dt_out": 1e-4, "inputs": {"T_m": 0.5, "F_t": 10.0}}),
    "DriveModel.simulate inputs": (lambda **k: D.simulate(2e-4, 1e-4, inputs=k), {"T_m": 0.5, "F_t": np.zeros(3), "F_x": 1.0}),
    "DriveModel.equilibrium": (lambda **k: D.equilibrium(**k), {"F_t": 100.0, "shaft": [0.0] * 5}),
    "DriveModel.stiffness": (lambda **k: D.stiffness(**k), {"forces": None, "f_max": 1000.0, "points": 3}),
    "DriveModel.frf": (lambda **k: D.frf(**k), {"f": None, "f_min": 10.0, "f_max": 100.0, "points": 3}),
    "DriveModel.move": (lambda **k: D.move(**k), {"time": 2e-3, "F_t": 0.0, "motor": None, "axis": None}),
    "DriveModel.closed_loop_compliance": (lambda **k: D.closed_loop_compliance(**k), {"f": [400.0], "settle": 0.0, "periods": 1, "force": 50.0}),
    "DriveModel.replace": (lambda **k: D.replace(**k), {"m_t": 50.0, "k_c": 1e4}),
}
TEMPLATES.update(DRIVE_TEMPLATES)

#: What a hostile argument may raise: the documented errors, and the callables' own.
ALLOWED = (ValueError, TypeError, RuntimeError, ZeroDivisionError)


def test_fuzzed_arguments_never_crash_the_interpreter():
    rng = random.Random(20261221)
    calls = outcomes = 0
    for _ in range(400):
        name = rng.choice(sorted(TEMPLATES))
        fn, base = TEMPLATES[name]
        kwargs = dict(base)
        for key in rng.sample(sorted(kwargs), k=min(len(kwargs), rng.randint(1, 3))):
            kwargs[key] = rng.choice(HOSTILE)
        calls += 1
        try:
            fn(**kwargs)
        except ALLOWED:
            outcomes += 1
        except BaseException as e:  # noqa: BLE001 - a PanicException is a BaseException
            pytest.fail(f"{name}({kwargs!r}) raised {type(e).__name__}: {e}")
    # Every parameter of both models with every hostile value.
    for cls, params in [(ballscrew.Model, ballscrew.parameters()), (ballscrew.DriveModel, ballscrew.drive_parameters())]:
        for p in params:
            for v in HOSTILE:
                calls += 1
                try:
                    cls(**{p["name"]: v})
                except ValueError:
                    outcomes += 1
                except BaseException as e:  # noqa: BLE001
                    pytest.fail(f"{cls.__name__}({p['name']}={v!r}) raised {type(e).__name__}: {e}")
    assert calls > 2500 and outcomes > calls // 2


def test_fuzzed_drive_arguments_never_crash_the_interpreter():
    # Every drive entry point, each argument in turn with every hostile value, and a few
    # shapes of arrays no call takes (too long, 2-D, empty, of objects).
    shapes = [np.zeros((3, 2)), np.zeros(0), np.full(10**6, np.nan), np.array(["a", "b", "c"]),
              np.array([1.0, object(), 2.0], dtype=object), np.full(3, 1e300)]
    calls = refused = 0
    for name, (fn, base) in DRIVE_TEMPLATES.items():
        for key in base:
            for v in HOSTILE + shapes:
                kwargs = {**base, key: v}
                calls += 1
                try:
                    fn(**kwargs)
                except ALLOWED:
                    refused += 1
                except BaseException as e:  # noqa: BLE001
                    pytest.fail(f"{name}({kwargs!r}) raised {type(e).__name__}: {e}")
    assert calls > 400 and refused > calls // 2
    # The model is intact after all that: the same call gives the same numbers.
    a = D.simulate(2e-4, 1e-4, inputs={"T_m": 0.5})
    b = ballscrew.DriveModel(exc_F0=400.0, exc_omega=2500.0).simulate(2e-4, 1e-4, inputs={"T_m": 0.5})
    assert all(np.array_equal(a[k], b[k]) for k in a)
