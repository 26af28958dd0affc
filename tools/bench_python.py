"""Benchmark of the Python wheel (not a test): the binding's overhead per `Model.simulate` and
`DriveModel.simulate` call and per sweep point against the Rust library doing the same work in-process
(tools/bench_python_ref.rs), and two Python threads against one (the GIL released), side by
side in one run. Prints medians and ratios.

    cargo build --release --example bench_python_ref
    .venv/bin/python tools/bench_python.py [--repeat 15]

Needs the wheel installed in the venv (`cargo xtask test` installs it, or
`pip install target/wheels/ballscrew-*.whl`).
"""

from __future__ import annotations

import argparse
import os
import pathlib
import platform
import statistics
import subprocess
import threading
import time

import ballscrew

ROOT = pathlib.Path(__file__).resolve().parents[1]
MODEL = ballscrew.Model(exc_F0=6000.0, exc_omega=9800.0)
DRIVE = ballscrew.DriveModel(exc_F0=400.0, exc_omega=2500.0)


def median_time(repeat: int, fn) -> float:
    fn()
    runs = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        runs.append(time.perf_counter() - t)
    return statistics.median(runs)


def rust_reference(repeat: int) -> dict[str, float]:
    exe = ROOT / "target" / "release" / "examples" / "bench_python_ref"
    if not exe.is_file():
        raise SystemExit(f"{exe} not found: cargo build --release --example bench_python_ref")
    out = subprocess.run([str(exe), "--repeat", str(repeat)], capture_output=True, text=True, check=True)
    return {k: float(v) for k, v in (line.split() for line in out.stdout.splitlines())}


def cpu() -> str:
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "?"


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("--repeat", type=int, default=15)
    a = p.parse_args()
    print(f"CPU: {cpu()}, {os.cpu_count()} cores; Python {platform.python_version()}; wheel {ballscrew.__version__}")
    rust = rust_reference(a.repeat)
    py = {
        "simulate_10": median_time(a.repeat * 10, lambda: MODEL.simulate(1e-3, 1e-4)),
        "simulate_500": median_time(a.repeat * 10, lambda: MODEL.simulate(5e-2, 1e-4)),
        "sweep_8": median_time(max(1, a.repeat // 3), lambda: ballscrew.bifurcation(
            MODEL, 9000.0, 10000.0, 8, transient_periods=100, periods=10)),
        "drive_simulate_500": median_time(a.repeat * 10, lambda: DRIVE.simulate(5e-2, 1e-4, inputs={"T_m": 0.5})),
    }
    print(f"{'case':<20}{'Rust (s)':>12}{'Python (s)':>12}{'overhead':>12}{'ratio':>8}")
    for case, per in [("simulate_10", 1), ("simulate_500", 1), ("sweep_8", 8), ("drive_simulate_500", 1)]:
        r, q = rust[case], py[case]
        unit = "per call" if per == 1 else "per point"
        print(f"{case:<20}{r:>12.3e}{q:>12.3e}{(q - r) / per:>12.3e}{q / r:>8.2f}  ({unit})")

    # Two Python threads against one: a single-threaded simulation each, so with the GIL
    # released two threads on two cores take about the time of one.
    def work():
        MODEL.simulate(0.2, 1e-4)

    one = median_time(3, work)

    def two():
        ts = [threading.Thread(target=work) for _ in range(2)]
        for t in ts:
            t.start()
        for t in ts:
            t.join()

    both = median_time(3, two)
    print(f"two threads of simulate(0.2 s): one thread {one:.3f} s, two threads {both:.3f} s "
          f"for twice the work: {2 * one / both:.2f}x the throughput of one")


if __name__ == "__main__":
    main()
