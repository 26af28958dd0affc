"""Run sharded `ballscrew` sweeps on a Dask cluster: each shard one task, outputs joined with
`ballscrew merge` into the file the single-machine sweep writes. See runner.py and README.md."""

from .runner import (
    SHARDABLE,
    ShardFailed,
    ShardKilled,
    ShardResult,
    SweepError,
    check_sweep_args,
    merge,
    run_shard,
    run_sweep,
)

__all__ = [
    "SHARDABLE",
    "ShardFailed",
    "ShardKilled",
    "ShardResult",
    "SweepError",
    "check_sweep_args",
    "merge",
    "run_shard",
    "run_sweep",
]
