#!/usr/bin/env python3
"""Benchmark: the cost of one fmi2DoStep of BallScrew.fmu driven from fmpy, side by side with
the native integration of the same span and the floor of an (almost) empty FMI call.

    BALLSCREW_FMU=target/fmu/BallScrew.fmu .venv/bin/python tools/bench_fmu.py [--steps N]

Not a test (it lives in tools/, outside pytest's tests/python); `cargo xtask bench` runs it. It prints, for
communication steps of h = 1e-4 s over 0.2 s simulated (2000 doSteps):

  doStep via fmpy        FMU2Slave.doStep (fmpy's wrapper: argument logging hook, status check)
  doStep via ctypes      the same exported function called directly through ctypes
  native integration     the same span integrated inside the library without the per-step FMI
                         work: with RK4 one doStep over the whole 0.2 s does exactly the same
                         substeps (h/step_size = 20 per span) as 2000 doSteps of 1e-4 s, so
                         (its time)/2000 is the native cost of one span
  empty-call floor       fmi2GetRealStatus (a trivial exported function) via fmpy and via ctypes

and the FMU's own overhead per doStep beyond the integration:
  overhead = doStep via ctypes − native integration − ctypes call floor.

The adaptive solver is reported too, but its native figure is only indicative: one long
doStep lets the step size grow past the 1e-4 s communication points it otherwise lands on.
Per doStep the median over a run, then the best of several interleaved runs (the machine may
be busy); the run-to-run spread is printed so a disturbed measurement shows.
"""

from __future__ import annotations

import argparse
import ctypes
import os
import statistics
import subprocess
import sys
import time

# fmu_support (the fmpy wrapper the tests use) lives in tests/python.
sys.path.insert(
    0,
    os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "tests", "python"),
)

from fmpy.fmi2 import fmi2LastSuccessfulTime, fmi2Real  # noqa: E402

from fmu_support import Slave  # noqa: E402

H = 1e-4
#: This thread's CPU time: on a shared machine wall time also counts the time the scheduler
#: gives other processes, which a median of short calls filters out but a long call cannot.
CLOCK = time.thread_time_ns
T_END = 0.2
EXCITATION = dict(exc_F0=3000.0, exc_omega=1000.0)


def timer_overhead_ns(n=20000) -> float:
    pc = CLOCK
    samples = []
    for _ in range(n):
        t0 = pc()
        t1 = pc()
        samples.append(t1 - t0)
    return statistics.median(samples)


def raw(slave: Slave, name: str, argtypes, restype=ctypes.c_int):
    f = getattr(slave.fmu.dll, name)
    f.argtypes = argtypes
    f.restype = restype
    return f


def stepping_run(fmu_path, params, n_steps, overhead, via_ctypes: bool) -> float:
    """Median cost (ns) of one doStep of h over one run of n_steps."""
    name = "bench-ctypes" if via_ctypes else "bench-fmpy"
    samples = []
    with Slave(fmu_path, name=name, logging_on=False) as s:
        s.initialize(**params)
        pc = CLOCK
        if via_ctypes:
            do_step = raw(s, "fmi2DoStep", [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int])
            comp = s.fmu.component
            for k in range(n_steps):
                t = k * H
                t0 = pc()
                status = do_step(comp, t, H, 1)
                t1 = pc()
                if status > 1:  # fmi2Warning: the p_max > p_limit notice
                    raise RuntimeError(f"fmi2DoStep returned {status} at t = {t}")
                samples.append(t1 - t0 - overhead)
        else:
            do_step = s.fmu.doStep
            for k in range(n_steps):
                t = k * H
                t0 = pc()
                do_step(currentCommunicationPoint=t, communicationStepSize=H)
                t1 = pc()
                samples.append(t1 - t0 - overhead)
    return statistics.median(samples)


def native_run(fmu_path, params, n_steps) -> float:
    """Cost (ns) per span of h when one doStep integrates all n_steps spans at once."""
    with Slave(fmu_path, name="bench-native", logging_on=False) as s:
        s.initialize(**params)
        t0 = CLOCK()
        s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=n_steps * H)
        t1 = CLOCK()
        assert abs(s.fmu.getRealStatus(fmi2LastSuccessfulTime) - n_steps * H) < 1e-12
    return (t1 - t0) / n_steps


def bench_solver(fmu_path: str, solver: int, n_steps: int, repeats: int, overhead: float) -> dict:
    """The three measurements interleaved run by run (so a burst of load on a shared machine
    hits all of them alike); per measurement the best of the runs, the usual estimate of the
    undisturbed cost."""
    params = dict(solver=solver, **EXCITATION)
    runs = {"fmpy": [], "ctypes": [], "native": []}
    for _ in range(repeats):
        runs["fmpy"].append(stepping_run(fmu_path, params, n_steps, overhead, via_ctypes=False))
        runs["ctypes"].append(stepping_run(fmu_path, params, n_steps, overhead, via_ctypes=True))
        runs["native"].append(native_run(fmu_path, params, n_steps))
    return {k: min(v) for k, v in runs.items()} | {k + "_runs": v for k, v in runs.items()}


def bench_floor(fmu_path: str, n: int, overhead: float) -> dict:
    """Trivial exported calls, timed inline exactly like the doStep loops (no extra Python
    call level): fmi2GetRealStatus(fmi2LastSuccessfulTime) via fmpy and via ctypes, and
    fmi2GetReal of one value via ctypes."""
    pc = CLOCK
    with Slave(fmu_path, name="bench-floor", logging_on=False) as s:
        s.initialize()
        get_status = s.fmu.getRealStatus
        samples = []
        for _ in range(n):
            t0 = pc()
            get_status(fmi2LastSuccessfulTime)
            t1 = pc()
            samples.append(t1 - t0 - overhead)
        fmpy_floor = statistics.median(samples)

        f = raw(s, "fmi2GetRealStatus", [ctypes.c_void_p, ctypes.c_int, ctypes.POINTER(fmi2Real)])
        comp = s.fmu.component
        value = fmi2Real(0.0)
        ref = ctypes.byref(value)
        kind = fmi2LastSuccessfulTime
        samples = []
        for _ in range(n):
            t0 = pc()
            f(comp, kind, ref)
            t1 = pc()
            samples.append(t1 - t0 - overhead)
        ctypes_floor = statistics.median(samples)

        vr = (ctypes.c_uint * 1)(s.vr("x"))
        out = (fmi2Real * 1)()
        get_real = raw(s, "fmi2GetReal", [ctypes.c_void_p, ctypes.POINTER(ctypes.c_uint), ctypes.c_size_t,
                                          ctypes.POINTER(fmi2Real)])
        samples = []
        for _ in range(n):
            t0 = pc()
            get_real(comp, vr, 1, out)
            t1 = pc()
            samples.append(t1 - t0 - overhead)
        get_real_floor = statistics.median(samples)
    return dict(fmpy=fmpy_floor, ctypes=ctypes_floor, get_real=get_real_floor)


def cli_note() -> str:
    binary = os.environ.get("BALLSCREW_BIN")
    if not binary or not os.access(binary, os.X_OK):
        return "BALLSCREW_BIN not set: no CLI comparison"
    try:
        help_text = subprocess.run([binary, "--help"], capture_output=True, text=True, timeout=30).stdout
    except (OSError, subprocess.SubprocessError) as e:
        return f"{binary} --help failed: {e}"
    if "bench" in help_text:
        return f"{binary} has a bench subcommand: run `{binary} bench` for its own figures"
    return f"{binary} has no timing subcommand: native cost measured through one long doStep (above)"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--fmu", default=os.environ.get("BALLSCREW_FMU"), help="path of BallScrew.fmu (default $BALLSCREW_FMU)")
    ap.add_argument("--repeats", type=int, default=7, help="runs of 0.2 s per measurement (default 7)")
    args = ap.parse_args()
    if not args.fmu or not os.path.isfile(args.fmu):
        ap.error("give --fmu or set BALLSCREW_FMU to the packaged BallScrew.fmu")
    n_steps = round(T_END / H)
    overhead = timer_overhead_ns()
    floor = bench_floor(args.fmu, 20000, overhead)
    rk4 = bench_solver(args.fmu, 1, n_steps, args.repeats, overhead)
    adaptive = bench_solver(args.fmu, 2, n_steps, args.repeats, overhead)

    us = lambda ns: f"{ns / 1000:9.3f} µs"  # noqa: E731
    print(f"BallScrew.fmu: {args.fmu}")
    print("times are CPU time of the calling thread (time.thread_time_ns)")
    print(f"{n_steps} doSteps of h = {H:g} s ({T_END:g} s simulated, exc_F0 = 3000 N, exc_omega = 1000 rad/s), "
          f"per-call medians, best of {args.repeats} interleaved runs; timer overhead {overhead:.0f} ns subtracted\n")
    print(f"{'':34s}{'RK4 (5e-6 s)':>16s}{'adaptive':>16s}")
    print(f"{'doStep via fmpy FMU2Slave':34s}{us(rk4['fmpy']):>16s}{us(adaptive['fmpy']):>16s}")
    print(f"{'doStep via ctypes':34s}{us(rk4['ctypes']):>16s}{us(adaptive['ctypes']):>16s}")
    print(f"{'native integration of the span':34s}{us(rk4['native']):>16s}{us(adaptive['native']) + ' *':>16s}")
    print(f"{'empty-call floor via fmpy':34s}{us(floor['fmpy']):>16s}")
    print(f"{'empty-call floor via ctypes':34s}{us(floor['ctypes']):>16s}")
    print(f"{'fmi2GetReal(1 value) via ctypes':34s}{us(floor['get_real']):>16s}")
    print()
    for label, r in (("RK4", rk4), ("adaptive *", adaptive)):
        bound = r["ctypes"] - r["native"]
        own = bound - floor["ctypes"]
        note = "  (< 0: below what this machine resolves)" if own < 0 else ""
        print(f"{label:11s} doStep − native = {bound / 1000:+.3f} µs per step (the call itself included); "
              f"minus the ctypes call floor: FMU overhead {own / 1000:+.3f} µs{note}")
        print(f"{'':11s} doStep/native = {r['ctypes'] / r['native']:.3f}, "
              f"fmpy wrapper adds {(r['fmpy'] - r['ctypes']) / 1000:.3f} µs per doStep")
    spread = {k: max(v) / min(v) for k, v in rk4.items() if k.endswith("_runs")}
    print("\nrun-to-run spread (max/min, RK4): " + ", ".join(f"{k[:-5]} {v:.2f}" for k, v in spread.items()))
    print("* adaptive native figure is indicative only: one long doStep takes larger steps")
    print(cli_note())
    return 0


if __name__ == "__main__":
    sys.exit(main())
