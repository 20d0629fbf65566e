"""Perf provider: the benchmark runner's episodes/s on the Ray backend against the local one,
on the same cores, in one run, and Ray's overhead per episode (1 - ray / local).

Both runs are the same suite (the paper scenario × the scripted sweep × :data:`EPISODES`
seeds, one log kept) through :func:`~toolkit.eval.benchmark.run_benchmark` with
:data:`WORKERS` workers: the local process pool, and a local Ray instance of as many CPUs
(batched tasks, rows and logs sent back through the object store). Each episode is stamped
with the wall clock and process id of the worker that ran it, and both rates are the same
steady rate: the episodes that end after every worker has ended its first one (which carries
the process start and first-call costs), over the time from that moment to the last end.
The end-to-end rates (the Ray instance's start excluded, reported on its own) are given too.
"""

from __future__ import annotations

import math
import os
import tempfile
import time
from pathlib import Path
from typing import Any

import ray  # at the top: without the [ray] extra `recon perf` skips this provider

from toolkit.perf import Figure

PAPER = Path(__file__).resolve().parents[2] / "scenarios" / "paper.yaml"
#: Episodes per measurement.
EPISODES = 40
#: Workers of both backends (the local pool's processes; the Ray instance's CPUs).
WORKERS = 2


def stamped(task: Any) -> dict[str, Any]:
    """Run one episode (in a worker) and stamp its row with the end time and process id."""
    from toolkit.eval.workers import run_task

    row = run_task(task)
    row["_end"] = time.time()
    row["_pid"] = os.getpid()
    return row


def steady_rate(rows: list[dict[str, Any]]) -> float:
    """Episodes/s after every worker's first episode ended (see the module doc)."""
    ends = sorted((r["_end"], r["_pid"]) for r in rows)
    first: dict[int, float] = {}
    for t, pid in ends:
        first.setdefault(pid, t)
    warm = max(first.values())
    after = [t for t, _ in ends if t > warm]
    if len(after) < 2:
        return math.nan
    return len(after) / (after[-1] - warm)


def _suite(episodes: int) -> Any:
    from toolkit.eval.suite import suite_from_dict

    return suite_from_dict({"name": "perf", "scenarios": [str(PAPER)], "methods": ["sweep"],
                            "seeds": episodes, "keep_logs": 1}, "perf.yaml")


def _timed(backend: str, episodes: int, folder: Path) -> tuple[float, float]:
    """(steady, end-to-end) episodes/s of one run of the fixed suite on ``backend``."""
    from toolkit.eval.benchmark import run_benchmark

    start = time.perf_counter()
    run = run_benchmark(_suite(episodes), folder / backend, workers=WORKERS, backend=backend,
                        fn=stamped)
    wall = time.perf_counter() - start
    return steady_rate(run.rows), len(run.rows) / wall


def measure() -> list[Figure]:
    """``bench_ray_episodes_per_s``, ``bench_local_episodes_per_s``, the ratio and the
    overhead (target: overhead < 0.10)."""
    from toolkit.eval.workers import worker_pythonpath

    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        _timed("local", 2, folder / "warm")  # numba's cache, so neither run compiles
        local, local_e2e = _timed("local", EPISODES, folder)
        start = time.perf_counter()
        ray.init(num_cpus=WORKERS, include_dashboard=False, log_to_driver=False,
                 object_store_memory=100 * 1024 * 1024,
                 runtime_env={"env_vars": {"PYTHONPATH": worker_pythonpath(),
                                           "OMP_NUM_THREADS": "1"}})
        started = time.perf_counter() - start
        try:
            remote, remote_e2e = _timed("ray", EPISODES, folder)
        finally:
            ray.shutdown()
    how = (f"recon bench runner, {EPISODES} episodes of paper.yaml x sweep (1 log kept), "
           f"{WORKERS} workers; steady rate = episodes that end after every worker has ended "
           "its first one, over the time from that moment to the last end")
    e2e = "end-to-end through run_benchmark (the Ray instance's start excluded)"
    return [
        Figure("bench_local_episodes_per_s", local, "episodes/s", how + ", local pool"),
        Figure("bench_ray_episodes_per_s", remote, "episodes/s",
               how + f", local Ray instance of {WORKERS} CPUs, batched tasks"),
        Figure("bench_ray_over_local", remote / local, "x", "ray / local steady rates"),
        Figure("bench_ray_overhead", 1.0 - remote / local, "fraction",
               "1 - ray / local: Ray's overhead per episode (target < 0.10)"),
        Figure("bench_local_episodes_per_s_e2e", local_e2e, "episodes/s", e2e + ", local"),
        Figure("bench_ray_episodes_per_s_e2e", remote_e2e, "episodes/s", e2e + ", ray"),
        Figure("bench_ray_start_s", started, "s", "ray.init of a local instance"),
    ]
