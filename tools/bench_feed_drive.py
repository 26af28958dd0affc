"""Benchmark: the cost of one simulated second of the feed drive's move
(systems/feed_drive.ssd, FeedAxisController -> ServoMotor -> BallScrewDrive, 62.5 µs
communication step) in each co-simulation master: the fmpy master of system_master.py, libcosim
and Ecos (both from the package target/system/feed_drive.ssp, `cargo xtask system`).

The masters run in turn (fmpy, libcosim, Ecos, fmpy, ...) in this one process, so a drift in
the machine's speed touches all three alike; each run is timed whole (loading and
instantiating the FMUs, every step, recording the compared signals, freeing) with
time.perf_counter. Printed: per master the median, min and max seconds of wall-clock time per
simulated second, and the medians' ratios to fmpy's. A measurement, not a test: nothing here
passes or fails.

    .venv/bin/python tools/bench_feed_drive.py [--runs N] [--ssp PATH]
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
import feed_drive_master as fdm  # noqa: E402
import system_master as sm  # noqa: E402


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5, help="timed runs per master (after one warm-up each)")
    ap.add_argument("--ssp", default=os.path.join(here, "..", "target", "system", "feed_drive.ssp"))
    args = ap.parse_args(argv)
    if not os.path.isfile(args.ssp):
        print(f"{args.ssp} is missing: run `cargo xtask system`", file=sys.stderr)
        return 2
    sysd = sm.read_ssd(args.ssp)
    simulated = sysd.stop_time - sysd.start_time
    times = {m: [] for m in fdm.MASTERS}
    for k in range(args.runs + 1):
        for m in fdm.MASTERS:
            t0 = time.perf_counter()
            fdm.run_master(m, args.ssp)
            dt = time.perf_counter() - t0
            if k > 0:  # the first round warms the caches and the extracted FMUs
                times[m].append(dt / simulated)
    steps = int(round(simulated / sysd.step))
    print(f"feed drive move, {simulated} s simulated in {steps} communication steps of {sysd.step} s, {args.runs} runs each")
    print(f"{'master':10s} {'median s/sim-s':>15s} {'min':>9s} {'max':>9s} {'vs fmpy':>8s}")
    ref = statistics.median(times["fmpy"])
    for m, ts in times.items():
        med = statistics.median(ts)
        print(f"{m:10s} {med:15.3f} {min(ts):9.3f} {max(ts):9.3f} {med / ref:8.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
