#!/bin/sh
# The seeded search (`ballscrew frf --method continuation --seeds 24` at F0 = 6000 N over
# [500, 12000] rad/s) against the 500-point brute-force FRF (`ballscrew frf --points 500`, up and
# down sweeps), in one run: right-hand-side counts of each part of the search, the stable
# intervals, the ratios and the CPU. Pass --skip-brute-force for the search alone.
set -e
cd "$(dirname "$0")/.."
grep -m1 "model name" /proc/cpuinfo
echo "cores: $(nproc)"
cargo build --release --example bench_branches 2>/dev/null
exec ./target/release/examples/bench_branches "$@"
