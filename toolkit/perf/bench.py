"""Perf provider: benchmark-runner throughput with 1 and 2 worker processes, and the ratio.

The fixed suite is the paper scenario × the scripted sweep × :data:`EPISODES` seeds, run
through the real runner (spawned process pool, the harness, scoring). Throughput is the
steady rate between the first and the last episode end, so it measures episodes running in
parallel, not the one-off start of the worker processes (reported separately as the
end-to-end figure).
"""

from __future__ import annotations

import math
import os
import time
from dataclasses import dataclass

from toolkit.perf import Figure
from toolkit.resources import shipped_path

PAPER = shipped_path("scenarios/paper.yaml")

#: Episodes per measurement (each ~0.2 s of work on one core).
EPISODES = 40

#: Method of the fixed suite.
METHOD = "sweep"


def _timed_task(task: object) -> tuple[int, float]:
    """Run one episode; return the worker's process id and the CPU seconds it used."""
    from toolkit.eval.workers import run_task

    cpu = time.process_time()
    run_task(task)  # type: ignore[arg-type]
    return os.getpid(), time.process_time() - cpu


@dataclass(frozen=True)
class _Run:
    """One timed run of the fixed suite."""

    steady: float  #: episodes/s after every worker's first episode
    end_to_end: float  #: episodes/s from the pool's start
    cores: float  #: CPU seconds of the steady episodes / steady wall time


def _time_run(workers: int, episodes: int) -> _Run:
    """Run the fixed suite with ``workers`` processes.

    Steady: the episodes that end after every worker has finished its first one (which
    carries the process start and the first-call costs), over the time they took.
    """
    from toolkit.eval.workers import Task, run_local
    from toolkit.scenario import load_scenario

    name = load_scenario(PAPER).name
    tasks = [Task(str(PAPER), name, METHOD, METHOD, seed) for seed in range(episodes)]
    start = time.perf_counter()
    ends: list[tuple[float, int, float]] = []
    for pid, cpu in run_local(_timed_task, tasks, workers):
        ends.append((time.perf_counter(), pid, cpu))
    first: dict[int, float] = {}
    for t, pid, _ in ends:
        first.setdefault(pid, t)
    warm = max(first.values())
    after = [(t, cpu) for t, _, cpu in ends if t > warm]
    if not after:
        return _Run(math.nan, len(ends) / (ends[-1][0] - start), math.nan)
    span = after[-1][0] - warm
    return _Run(
        steady=len(after) / span,
        end_to_end=len(ends) / (ends[-1][0] - start),
        cores=sum(cpu for _, cpu in after) / span,
    )


def measure() -> list[Figure]:
    """``bench_episodes_per_s_workers1``, ``_workers2`` and their ratio (target >= 1.7)."""
    _time_run(1, 2)  # warm the numba cache so neither measurement pays for compiling
    one = _time_run(1, EPISODES)
    two = _time_run(2, EPISODES)
    how = (
        f"recon bench runner, local spawn pool, {EPISODES} episodes of paper.yaml x {METHOD}; "
        "steady rate = episodes that end after every worker has ended its first one, over "
        "the time from that moment to the last end"
    )
    e2e = "end-to-end, pool start included"
    cores = (
        "CPU seconds the workers spent on the steady episodes / steady wall time: below the "
        "worker count when other processes (or sessions: Linux autogroup shares CPU per "
        "session) compete for the cores"
    )
    return [
        Figure("bench_episodes_per_s_workers1", one.steady, "episodes/s", how + ", --workers 1"),
        Figure("bench_episodes_per_s_workers2", two.steady, "episodes/s", how + ", --workers 2"),
        Figure("bench_speedup_workers2", two.steady / one.steady, "x",
               "workers2 / workers1 steady rates (target >= 1.7 on an idle 2-core machine)"),
        Figure("bench_episodes_per_s_workers1_e2e", one.end_to_end, "episodes/s", f"{e2e}, -j 1"),
        Figure("bench_episodes_per_s_workers2_e2e", two.end_to_end, "episodes/s", f"{e2e}, -j 2"),
        Figure("bench_cores_used_workers1", one.cores, "cores", cores),
        Figure("bench_cores_used_workers2", two.cores, "cores", cores),
        Figure("bench_per_core_efficiency_workers2",
               (two.steady / two.cores) / (one.steady / one.cores), "x",
               "episodes per CPU second with 2 workers / with 1: 1.0 = no runner overhead "
               "from parallelism; speedup on an idle machine ≈ 2 × this"),
    ]
