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
from pathlib import Path

from toolkit.perf import Figure

PAPER = Path(__file__).resolve().parents[2] / "scenarios" / "paper.yaml"

#: Episodes per measurement (each ~0.2 s of work on one core).
EPISODES = 40

#: Method of the fixed suite.
METHOD = "sweep"


def _timed_task(task: object) -> int:
    """Run one episode; return the worker's process id."""
    from toolkit.eval.benchmark import run_task

    run_task(task)  # type: ignore[arg-type]
    return os.getpid()


def _time_run(workers: int, episodes: int) -> tuple[float, float]:
    """Run the fixed suite; return (steady episodes/s, end-to-end episodes/s).

    Steady: the episodes that end after every worker has finished its first one (which
    carries the process start and the first-call costs), over the time they took.
    """
    from toolkit.eval.benchmark import Task, run_local
    from toolkit.scenario import load_scenario

    name = load_scenario(PAPER).name
    tasks = [Task(str(PAPER), name, METHOD, METHOD, seed) for seed in range(episodes)]
    start = time.perf_counter()
    ends: list[tuple[float, int]] = []
    for pid in run_local(_timed_task, tasks, workers):
        ends.append((time.perf_counter(), pid))
    first: dict[int, float] = {}
    for t, pid in ends:
        first.setdefault(pid, t)
    warm = max(first.values())
    after = [t for t, _ in ends if t > warm]
    steady = len(after) / (after[-1] - warm) if after else math.nan
    return steady, len(ends) / (ends[-1][0] - start)


def measure() -> list[Figure]:
    """``bench_episodes_per_s_workers1``, ``_workers2`` and their ratio (target >= 1.7)."""
    _time_run(1, 2)  # warm the numba cache so neither measurement pays for compiling
    one, one_e2e = _time_run(1, EPISODES)
    two, two_e2e = _time_run(2, EPISODES)
    how = (
        f"recon bench runner, local spawn pool, {EPISODES} episodes of paper.yaml x {METHOD}; "
        "steady rate = episodes that end after every worker has ended its first one, over "
        "the time from that moment to the last end"
    )
    e2e = "end-to-end, pool start included"
    return [
        Figure("bench_episodes_per_s_workers1", one, "episodes/s", how + ", --workers 1"),
        Figure("bench_episodes_per_s_workers2", two, "episodes/s", how + ", --workers 2"),
        Figure("bench_speedup_workers2", two / one, "x", "workers2 / workers1 steady rates"),
        Figure("bench_episodes_per_s_workers1_e2e", one_e2e, "episodes/s", f"{e2e}, -j 1"),
        Figure("bench_episodes_per_s_workers2_e2e", two_e2e, "episodes/s", f"{e2e}, -j 2"),
    ]
