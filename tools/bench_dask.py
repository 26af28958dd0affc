"""Benchmark of tools/ballscrew_dask on this machine: one sharded `ballscrew map` run directly
(shards one after the other, no Dask), on a LocalCluster of 1 worker and of 2 workers
(each shard single-threaded, RAYON_NUM_THREADS=1); and the per-task overhead of Dask against a
shard's own time, from the same shards run directly and through a 1-worker cluster, plus tiny
shards (one point, one period) where the overhead is nearly all there is.

Configurations are measured side by side in each repeat (interleaved), medians printed.

    cargo build --release --bin ballscrew
    .venv/bin/python tools/bench_dask.py [--repeats 3] [--shards 8]
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.path.join(ROOT, "target", "release", "ballscrew")
# tools/ is this script's directory: the package is tools/ballscrew_dask/ballscrew_dask.
sys.path.insert(0, os.path.join(ROOT, "tools", "ballscrew_dask"))

MAP = ["map", "--x", "exc_omega:1500:6000:8", "--y", "exc_F0:500:4000:4",
       "--transient-periods", "150", "--periods", "30", "--lyapunov-periods", "60"]
TINY = ["map", "--x", "exc_omega:3000:3000:1", "--y", "exc_F0:1:1:1",
        "--transient-periods", "1", "--periods", "2", "--lyapunov-periods", "0"]


def cpu_model() -> str:
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return "unknown"


def direct(args, shards, d, tag):
    """Runs the shards one after the other; returns (wall s, per-shard s)."""
    args = args + ["--set", f"F_preload={tag}"]
    env = dict(os.environ, RAYON_NUM_THREADS="1")
    times = []
    t0 = time.perf_counter()
    for k in range(1, shards + 1):
        t = time.perf_counter()
        subprocess.run([BIN, *args, "--shard", f"{k}/{shards}", "--out", os.path.join(d, f"s{k}.csv")],
                       check=True, env=env, capture_output=True)
        times.append(time.perf_counter() - t)
    return time.perf_counter() - t0, times


def dask_run(client, args, shards, d, tag):
    from ballscrew_dask import run_sweep

    # A distinct --set per call gives distinct task keys, so nothing is reused from a repeat.
    t0 = time.perf_counter()
    results = run_sweep(client, args + ["--set", f"F_preload={tag}"], os.path.join(d, "m.csv"),
                        shards=shards, binary=BIN, threads=1, progress=False, log=None)
    return time.perf_counter() - t0, sum(r.seconds for r in results)


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--shards", type=int, default=8)
    ap.add_argument("--tiny", type=int, default=40, help="number of tiny shards")
    a = ap.parse_args()
    if not os.access(BIN, os.X_OK):
        sys.exit(f"{BIN} missing: cargo build --release --bin ballscrew")
    from distributed import Client, LocalCluster

    print(f"CPU: {cpu_model()}, {os.cpu_count()} logical cores; map 8 x 4 points in {a.shards} shards, "
          f"{a.repeats} repeats; {a.tiny} tiny shards (1 point, 1+2 periods); "
          f"load average {os.getloadavg()[0]:.1f}")
    clusters = {}
    for n in (1, 2):
        t = time.perf_counter()
        cl = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, host="127.0.0.1",
                          dashboard_address=None)
        clusters[n] = (cl, Client(cl))
        print(f"LocalCluster of {n} worker(s) started in {time.perf_counter() - t:.2f} s")
    res = {k: [] for k in ("direct", "dask1", "dask2", "shard", "tiny_direct", "tiny_dask1",
                           "over1", "tiny_over1")}
    tag = 1500.0
    with tempfile.TemporaryDirectory() as d:
        for r in range(a.repeats):
            # The same map for the three configurations of a repeat; a new F_preload (by 1 mN)
            # per repeat gives new task keys, so no cluster reuses a result.
            tag += 1e-3
            wall, per = direct(MAP, a.shards, d, tag)
            res["direct"].append(wall)
            res["shard"].extend(per)
            for n in (1, 2):
                wall_n, inside = dask_run(clusters[n][1], MAP, a.shards, d, tag)
                res[f"dask{n}"].append(wall_n)
                if n == 1:
                    # One worker runs the shards one after the other: what the run took beyond
                    # the shards' own ballscrew times (measured in the tasks) is Dask's.
                    res["over1"].append((wall_n - inside) / a.shards)
            # tiny shards: each shard of a 1-point map holds the point or nothing; use a map of
            # `tiny` points in `tiny` shards so each shard runs one point.
            tiny = TINY[:]
            tiny[2] = f"exc_omega:3000:3100:{a.tiny}"
            res["tiny_direct"].append(direct(tiny, a.tiny, d, tag)[0])
            wall_t, inside_t = dask_run(clusters[1][1], tiny, a.tiny, d, tag)
            res["tiny_dask1"].append(wall_t)
            res["tiny_over1"].append((wall_t - inside_t) / a.tiny)
            print(f"repeat {r + 1}: direct {wall:.2f} s, 1 worker {res['dask1'][-1]:.2f} s, "
                  f"2 workers {res['dask2'][-1]:.2f} s; tiny direct {res['tiny_direct'][-1]:.2f} s, "
                  f"tiny 1 worker {res['tiny_dask1'][-1]:.2f} s", flush=True)
    print(f"load average at the end {os.getloadavg()[0]:.1f}")
    for cl, c in clusters.values():
        c.close()
        cl.close()
    med = {k: statistics.median(v) for k, v in res.items()}
    shard = med["shard"]
    over = med["over1"]
    tiny_over = med["tiny_over1"]
    print()
    print(f"median shard time (direct, 1 thread): {shard:.3f} s")
    print(f"median wall: direct {med['direct']:.2f} s, 1 worker {med['dask1']:.2f} s, "
          f"2 workers {med['dask2']:.2f} s")
    print(f"speed-up 2 workers / 1 worker: {med['dask1'] / med['dask2']:.2f}x; "
          f"1 worker / direct: {med['dask1'] / med['direct']:.3f}")
    print(f"per-task overhead (1-worker wall - shards' own time inside the tasks, per shard): "
          f"{1e3 * over:.1f} ms = {100 * over / shard:.2f} % of a {shard:.2f} s shard")
    print(f"per-task overhead, tiny shards: {1e3 * tiny_over:.1f} ms per task "
          f"(a tiny shard's own time, direct: {1e3 * med['tiny_direct'] / a.tiny:.1f} ms); "
          f"1 worker / direct for tiny shards: {med['tiny_dask1'] / med['tiny_direct']:.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
