#!/usr/bin/env python3
"""Benchmark: Model Exchange (fmpy + CVode) against co-simulation (the FMU's own adaptive
Dormand-Prince 5(4)) on the same 0.1 s forced run (exc_F0 = 6000 N, exc_omega = 1000 rad/s,
results every 1e-4 s), side by side in one run:

  wall time          median of --reps runs of fmpy.simulate_fmu for each interface
  rhs evaluations    ME: fmi2GetDerivatives calls (counted in one extra run with fmpy's call
                     logger); CS: the library's solver counters for the identical run
                     (tools/bench_me_work.rs, which integrates it as the FMU does)
  one rhs            fmi2GetDerivatives through ctypes (median of batches, after
                     fmi2SetContinuousStates) against the library's Model::rhs (same example)

    cargo xtask fmu && cargo build --release --example bench_me_work
    .venv/bin/python tools/bench_me.py [--fmu target/fmu/BallScrew.fmu] [--reps 5]

Not a test: it prints numbers and their ratios, nothing is asserted.
"""

from __future__ import annotations

import argparse
import ctypes
import pathlib
import platform
import statistics
import subprocess
import time

import numpy as np
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Model

ROOT = pathlib.Path(__file__).resolve().parents[1]
FORCED = {"exc_F0": 6000.0, "exc_omega": 1000.0}
STOP = 0.1


def cpu_model() -> str:
    try:
        for line in pathlib.Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def run(fmu, fmi_type, **kw):
    return simulate_fmu(fmu, stop_time=STOP, output_interval=1e-4, start_values=FORCED,
                        output=["z", "x"], fmi_type=fmi_type, **kw)


def count_derivative_calls(fmu) -> int:
    calls = [0]

    def log(message):
        if message.startswith("fmi2GetDerivatives"):
            calls[0] += 1

    run(fmu, "ModelExchange", solver="CVode", relative_tolerance=1e-8, fmi_call_logger=log)
    return calls[0]


def derivative_call_cost(fmu, batches=31, n=20000) -> float:
    md = read_model_description(fmu)
    model = FMU2Model(guid=md.guid, unzipDirectory=extract(fmu), modelIdentifier="BallScrew",
                      instanceName="bench")
    model.instantiate()
    model.setupExperiment(startTime=0.0)
    model.enterInitializationMode()
    model.exitInitializationMode()
    model.newDiscreteStates()
    model.enterContinuousTimeMode()
    nx = 11
    x = (ctypes.c_double * nx)()
    dx = (ctypes.c_double * nx)()
    model.getContinuousStates(x, nx)
    raw = model.dll.fmi2GetDerivatives
    raw.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_double), ctypes.c_size_t]
    raw.restype = ctypes.c_int
    set_x = model.dll.fmi2SetContinuousStates
    set_x.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_double), ctypes.c_size_t]
    set_x.restype = ctypes.c_int
    c = model.component
    per_call = []
    for _ in range(batches):
        t = time.perf_counter()
        for _ in range(n):
            set_x(c, x, nx)  # invalidates the FMU's cached derivative, as an integrator does
            raw(c, dx, nx)
        per_call.append((time.perf_counter() - t) / n)
    # The floor: fmi2SetContinuousStates alone.
    floor = []
    for _ in range(batches):
        t = time.perf_counter()
        for _ in range(n):
            set_x(c, x, nx)
        floor.append((time.perf_counter() - t) / n)
    model.terminate()
    model.freeInstance()
    return statistics.median(per_call), statistics.median(floor)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu", default=str(ROOT / "target/fmu/BallScrew.fmu"))
    ap.add_argument("--reps", type=int, default=5)
    args = ap.parse_args()
    if not 1 <= args.reps <= 100:
        ap.error("--reps must be in 1..100")
    fmu = args.fmu
    work = subprocess.run(["cargo", "run", "--quiet", "--release", "--example", "bench_me_work"],
                          cwd=ROOT, check=True, capture_output=True, text=True).stdout
    lib = dict(kv.split("=") for kv in work.split())
    print(f"CPU: {cpu_model()}")
    print(f"run: {STOP} s, exc_F0 = 6000 N, exc_omega = 1000 rad/s, outputs every 1e-4 s; "
          f"median of {args.reps} runs\n")
    walls = {"me": [], "cs": []}
    results = {}
    for _ in range(args.reps):  # interleaved, so a busy machine disturbs both alike
        t = time.perf_counter()
        results["me"] = run(fmu, "ModelExchange", solver="CVode", relative_tolerance=1e-8)
        walls["me"].append(time.perf_counter() - t)
        t = time.perf_counter()
        results["cs"] = run(fmu, "CoSimulation")
        walls["cs"].append(time.perf_counter() - t)
    n_me = count_derivative_calls(fmu)
    n_cs = int(lib["evaluations"])
    me_wall, cs_wall = statistics.median(walls["me"]), statistics.median(walls["cs"])
    dz = np.max(np.abs(results["me"]["z"] - results["cs"]["z"])) / np.ptp(results["cs"]["z"])
    print(f"{'':34}{'ME + CVode 1e-8':>18}{'CS adaptive 1e-8':>18}{'ME/CS':>8}")
    print(f"{'wall time (s)':34}{me_wall:18.3f}{cs_wall:18.3f}{me_wall / cs_wall:8.2f}")
    print(f"{'rhs evaluations':34}{n_me:18d}{n_cs:18d}{n_me / n_cs:8.2f}")
    print(f"{'wall time per rhs (us)':34}{me_wall / n_me * 1e6:18.2f}{cs_wall / n_cs * 1e6:18.2f}")
    print(f"(CS run natively in the library: {float(lib['wall_s']):.3f} s, "
          f"{lib['accepted']} accepted / {lib['rejected']} rejected steps)")
    print(f"max |z_ME − z_CS| / span z = {dz:.2e}\n")
    call, floor = derivative_call_cost(fmu)
    rhs = float(lib["rhs_s"])
    print(f"fmi2SetContinuousStates + fmi2GetDerivatives via ctypes: {call * 1e9:8.0f} ns")
    print(f"fmi2SetContinuousStates alone via ctypes:                {floor * 1e9:8.0f} ns")
    print(f"library Model::rhs (46 balls):                           {rhs * 1e9:8.0f} ns")
    print(f"GetDerivatives beyond SetContinuousStates / Model::rhs:  {(call - floor) / rhs:8.2f}")


if __name__ == "__main__":
    main()
