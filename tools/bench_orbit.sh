#!/bin/sh
# Periodic branch by continuation against the 500-point brute-force sweep, side by side:
# F0 = 6000 N, omega in [500, 12000] rad/s, default tolerances (rel_tol 1e-8). Prints wall
# times, right-hand-side counts and the CPU. Pass --skip-brute-force for the continuation only.
set -e
cd "$(dirname "$0")/.."
grep -m1 "model name" /proc/cpuinfo
echo "cores: $(nproc)"
cargo build --release --example bench_orbit 2>/dev/null
exec ./target/release/examples/bench_orbit "$@"
