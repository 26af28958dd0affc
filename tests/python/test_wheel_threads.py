"""Long calls of the wheel release the GIL (another Python thread runs meanwhile), report
progress from the calling thread, and stop on Ctrl-C (SIGINT) with KeyboardInterrupt long
before the work would have ended, leaving the module usable.
"""

from __future__ import annotations

import signal
import threading
import time

import numpy as np

import ballscrew

FORCED = ballscrew.Model(exc_F0=6000.0, exc_omega=9800.0)


def sweep(points: int = 8, progress=None):
    return ballscrew.bifurcation(FORCED, 9000.0, 10000.0, points, mode="up", transient_periods=150,
                                 periods=10, progress=progress)


def counted_during(call):
    """`call()`'s result, its wall time, and how far another Python thread counted meanwhile."""
    counts = []
    stop = threading.Event()

    def count():
        n = 0
        while not stop.is_set():
            n += 1
        counts.append(n)

    t = threading.Thread(target=count)
    t.start()
    try:
        start = time.perf_counter()
        res = call()
        elapsed = time.perf_counter() - start
    finally:
        stop.set()
        t.join()
    return res, elapsed, counts[0]


def test_a_long_call_releases_the_gil():
    res, elapsed, count = counted_during(sweep)
    assert elapsed > 0.3, elapsed
    # A thread holding the GIL for the whole call would leave the counter near 0; with the
    # GIL released the counter runs all along (millions of increments per second).
    assert count > 100_000 * elapsed, (count, elapsed)
    assert res["poincare"].shape == (8, 10, 10)


def test_the_search_for_every_orbit_releases_the_gil():
    m = ballscrew.Model(exc_F0=6000.0, exc_omega=11100.0)
    res, elapsed, count = counted_during(lambda: m.all_orbits(sweep_steps=0, random=0, transient_periods=400))
    assert elapsed > 0.3 and res["seeds"] >= 2, (elapsed, res["seeds"])
    assert count > 100_000 * elapsed, (count, elapsed)


def test_two_python_threads_get_the_results_of_one():
    one = sweep(4)
    results = [None, None]

    def run(i):
        results[i] = sweep(4)

    threads = [threading.Thread(target=run, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r in results:
        assert np.array_equal(r["poincare"], one["poincare"])


def test_progress_is_reported_up_to_the_total():
    seen = []
    sweep(4, progress=lambda done, total: seen.append((done, total)))
    assert seen and all(total == 4 for _, total in seen)
    dones = [d for d, _ in seen]
    assert dones == sorted(dones) and dones[-1] == 4


def test_ctrl_c_stops_a_sweep_and_the_module_stays_usable():
    start = time.perf_counter()
    sweep(2)
    per_point = (time.perf_counter() - start) / 2
    timer = threading.Timer(0.2, signal.raise_signal, args=(signal.SIGINT,))
    timer.start()
    start = time.perf_counter()
    try:
        sweep(200)
        raise AssertionError("the sweep ran to its end")
    except KeyboardInterrupt:
        stopped = time.perf_counter() - start
    finally:
        timer.cancel()
    # Stopped at the points in flight, not after 200 of them.
    assert stopped < 0.2 + 10 * per_point + 1.0, (stopped, per_point)
    assert FORCED.simulate(1e-3, 1e-4)["z"].shape == (11,)


def test_ctrl_c_stops_a_simulation():
    timer = threading.Timer(0.2, signal.raise_signal, args=(signal.SIGINT,))
    timer.start()
    start = time.perf_counter()
    try:
        FORCED.simulate(100.0, 1e-4)
        raise AssertionError("the simulation ran to its end")
    except KeyboardInterrupt:
        stopped = time.perf_counter() - start
    finally:
        timer.cancel()
    assert stopped < 2.0, stopped
