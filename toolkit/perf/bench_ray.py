"""Perf provider: the benchmark runner's episodes/s on the Ray backend against the local one,
on the same cores, in one run, and Ray's overhead per episode (1 - ray / local).

Both runs are the same suite (the paper scenario × the scripted sweep × :data:`EPISODES`
seeds, one log kept) through :func:`~toolkit.eval.benchmark.run_benchmark` with
:data:`WORKERS` workers: the local process pool, and a local Ray instance of as many CPUs
(batched tasks, rows and logs sent back through the object store). Each episode is stamped
with the wall clock and process id of the worker that ran it, and both rates are the same
steady rate: the episodes that end after every worker has ended its first one (which carries
the process start and first-call costs), over the time from that moment to the last end.
On a shared machine the other load takes a varying share of the cores, so the runs
alternate, and the rates per CPU second of the worker processes are given beside the wall
rates. The end-to-end rates (the Ray instance's start excluded, reported on its own) too.
"""

from __future__ import annotations

import math
import os
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import ray  # at the top: without the [ray] extra `recon perf` skips this provider

from toolkit.perf import Figure
from toolkit.resources import shipped_path

PAPER = shipped_path("scenarios/paper.yaml")
#: Episodes per measurement.
EPISODES = 40
#: Workers of both backends (the local pool's processes; the Ray instance's CPUs).
WORKERS = 2


#: Alternating rounds (local, ray, local, ray, ...): the machine's other load drifts.
ROUNDS = 2


def stamped(task: Any) -> dict[str, Any]:
    """Run one episode (in a worker) and stamp its row with the end time, the process id and
    the process's CPU seconds so far."""
    from toolkit.eval.workers import run_task

    row = run_task(task)
    row["_end"] = time.time()
    row["_pid"] = os.getpid()
    row["_cpu"] = time.process_time()
    return row


@dataclass(frozen=True)
class Steady:
    """The steady part of one run: episodes, wall seconds, worker CPU seconds and episodes."""

    episodes: int  #: episodes that ended after every worker had ended its first one
    wall: float  #: from that moment to the last end
    cpu: float  #: CPU seconds of each worker between its first and last end, summed
    cpu_episodes: int  #: episodes in those spans (each worker's first one excluded)


def steady(rows: list[dict[str, Any]]) -> Steady:
    """The steady part of a run's stamped rows (see the module doc)."""
    ends = sorted((r["_end"], r["_pid"], r["_cpu"]) for r in rows)
    by_pid: dict[int, list[tuple[float, float]]] = {}
    for t, pid, cpu in ends:
        by_pid.setdefault(pid, []).append((t, cpu))
    warm = max(v[0][0] for v in by_pid.values())
    after = [t for t, _, _ in ends if t > warm]
    cpu = sum(v[-1][1] - v[0][1] for v in by_pid.values())
    n_cpu = sum(len(v) - 1 for v in by_pid.values())
    return Steady(len(after), after[-1] - warm if after else math.nan, cpu, n_cpu)


def _suite(episodes: int) -> Any:
    from toolkit.eval.suite import suite_from_dict

    return suite_from_dict({"name": "perf", "scenarios": [str(PAPER)], "methods": ["sweep"],
                            "seeds": episodes, "keep_logs": 1}, "perf.yaml")


def _timed(backend: str, episodes: int, folder: Path) -> tuple[Steady, float]:
    """The steady part and the end-to-end rate of one run of the fixed suite."""
    from toolkit.eval.benchmark import run_benchmark

    start = time.perf_counter()
    run = run_benchmark(_suite(episodes), folder, workers=WORKERS, backend=backend,
                        fn=stamped)
    wall = time.perf_counter() - start
    return steady(run.rows), len(run.rows) / wall


def _rates(runs: list[tuple[Steady, float]]) -> tuple[float, float, float, float]:
    """Steady episodes/s, episodes per worker CPU second, cores used and end-to-end
    episodes/s, over all rounds of one backend."""
    parts = [s for s, _ in runs]
    wall = sum(s.wall for s in parts)
    cpu = sum(s.cpu for s in parts)
    rate = sum(s.episodes for s in parts) / wall
    per_cpu = sum(s.cpu_episodes for s in parts) / cpu
    return rate, per_cpu, rate / per_cpu, sum(e for _, e in runs) / len(runs)


def measure() -> list[Figure]:
    """``bench_local_episodes_per_s``, ``bench_ray_episodes_per_s``, their ratio and Ray's
    overhead per episode (target < 0.10), by wall clock and by worker CPU time."""
    from toolkit.eval.workers import worker_pythonpath

    runs: dict[str, list[tuple[Steady, float]]] = {"local": [], "ray": []}
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        _timed("local", 2, folder / "warm")  # numba's cache, so no run compiles
        start = time.perf_counter()
        ray.init(address="local", num_cpus=WORKERS, include_dashboard=False, log_to_driver=False,
                 object_store_memory=100 * 1024 * 1024,
                 runtime_env={"env_vars": {"PYTHONPATH": worker_pythonpath(),
                                           "OMP_NUM_THREADS": "1"}})
        started = time.perf_counter() - start
        try:
            for i in range(ROUNDS):
                for backend in runs:
                    runs[backend].append(_timed(backend, EPISODES, folder / f"{backend}{i}"))
        finally:
            ray.shutdown()
    local, local_cpu, local_cores, local_e2e = _rates(runs["local"])
    remote, remote_cpu, remote_cores, remote_e2e = _rates(runs["ray"])
    how = (f"recon bench runner, {ROUNDS} alternating rounds of {EPISODES} episodes of "
           f"paper.yaml x sweep (1 log kept), {WORKERS} workers; steady rate = episodes "
           "that end after every worker has ended its first one, over the time from that "
           "moment to the last end")
    cpu = ("episodes per CPU second of the worker processes (each worker's CPU time from "
           "its first episode's end to its last, all it did in between: the episodes and "
           "the backend's work per task); immune to how the machine's other load shares "
           "the cores")
    e2e = "end-to-end through run_benchmark, mean of the rounds (the Ray start excluded)"
    return [
        Figure("bench_local_episodes_per_s", local, "episodes/s", how + ", local pool"),
        Figure("bench_ray_episodes_per_s", remote, "episodes/s",
               how + f", local Ray instance of {WORKERS} CPUs, batched tasks"),
        Figure("bench_ray_over_local", remote / local, "x", "ray / local steady rates"),
        Figure("bench_ray_overhead", 1.0 - remote / local, "fraction",
               "1 - ray / local steady rates: Ray's overhead per episode (target < 0.10)"),
        Figure("bench_local_episodes_per_cpu_s", local_cpu, "episodes/CPU s", cpu),
        Figure("bench_ray_episodes_per_cpu_s", remote_cpu, "episodes/CPU s", cpu),
        Figure("bench_ray_overhead_cpu", 1.0 - remote_cpu / local_cpu, "fraction",
               "1 - ray / local episodes per worker CPU second (target < 0.10)"),
        Figure("bench_local_cores_used", local_cores, "cores", "steady rate / per-CPU rate"),
        Figure("bench_ray_cores_used", remote_cores, "cores", "steady rate / per-CPU rate"),
        Figure("bench_local_episodes_per_s_e2e", local_e2e, "episodes/s", e2e + ", local"),
        Figure("bench_ray_episodes_per_s_e2e", remote_e2e, "episodes/s", e2e + ", ray"),
        Figure("bench_ray_start_s", started, "s", "ray.init of a local instance"),
    ]
