"""Where episodes and training runs execute: the local process pool.

:class:`Task` is one episode (scenario, method spec, seed) and :func:`run_task` runs it in a
worker. :func:`run_local` runs any picklable function over a list of jobs on ``workers``
spawn-started processes, yielding results as they finish; :func:`run_local_growing` also
takes further work from each finished piece (a training run queues its episodes). A method
travels as its spec string and is built in the worker. The Ray backend's tasks are in
:mod:`toolkit.eval.remote` (worker side) and :mod:`toolkit.eval.cluster` (driver side).
"""

from __future__ import annotations

import importlib.util
import os
import signal
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypeVar

from toolkit.errors import ConfigError, LocatedError, ReconError
from toolkit.eval.results import Key

#: The repository root, put on the workers' ``PYTHONPATH``.
ROOT = Path(__file__).resolve().parents[2]

Row = dict[str, Any]
T = TypeVar("T")
R = TypeVar("R")

#: Where episodes can run.
BACKENDS = ("local", "ray")

#: The install that brings the Ray backend.
RAY_EXTRA = "recon-uav[ray]"


@dataclass(frozen=True)
class Task:
    """One episode to run: where the scenario is, which method (label + spec), which seed."""

    scenario_path: str
    scenario: str
    label: str
    spec: str
    seed: int
    log_path: str | None = None

    @property
    def key(self) -> Key:
        """The (scenario, method, seed) identity of this episode."""
        return (self.scenario, self.label, self.seed)


class EpisodeError(ReconError):
    """A user error (bad checkpoint, impossible plan) met while running one episode."""


def run_task(task: Task) -> Row:
    """Run one episode (in a worker) and return its row; keep its log when asked."""
    from toolkit.eval.harness import run_episode

    try:
        result = run_episode(task.scenario_path, task.spec, task.seed, label=task.label)
    except LocatedError as exc:  # re-raised as a one-argument error, which pickles
        raise EpisodeError(f"{task.scenario} / {task.label} / seed {task.seed}: {exc}") from None
    if task.log_path:
        result.log.save(task.log_path)
    return result.row


#: Seconds between a pool worker's checks that the process that started it still runs.
PARENT_CHECK_S = 0.5


def _watch_parent(parent: int) -> None:
    """Pool initializer: end this worker as soon as its parent is gone (a driver killed with
    SIGKILL cannot stop its pool, and its workers would sleep on for minutes)."""
    import threading
    import time

    def watch() -> None:
        while True:
            if os.getppid() != parent:
                os._exit(1)
            time.sleep(PARENT_CHECK_S)

    threading.Thread(target=watch, name="parent-watch", daemon=True).start()


def _pool(workers: int) -> Any:
    """A spawn-started process pool of ``workers`` single-threaded workers, each of which
    ends when this process dies (:func:`_watch_parent`)."""
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    os.environ.setdefault("OMP_NUM_THREADS", "1")
    os.environ.setdefault("MKL_NUM_THREADS", "1")
    return ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn"),
                               initializer=_watch_parent, initargs=(os.getpid(),))


def _close(pool: Any, finished: bool) -> None:
    """Shut ``pool`` down; after an error or Ctrl-C drop what is queued and stop the workers
    still running (a long training run would otherwise hold the process until it ends; a
    learner's run resumes from its last checkpoint)."""
    if finished:
        pool.shutdown(wait=True)
        return
    processes = list(getattr(pool, "_processes", None) or {})  # pid -> process, CPython's
    pool.shutdown(wait=False, cancel_futures=True)
    for pid in processes:
        try:
            os.kill(pid, signal.SIGTERM)
        except (ProcessLookupError, PermissionError):
            pass


def run_local(fn: Callable[[T], R], tasks: Sequence[T], workers: int) -> Iterator[R]:
    """Run ``fn`` over tasks on a spawn-started process pool, yielding results as they end."""
    for _, _, result in run_local_growing([(fn, t) for t in tasks], workers):
        yield result


#: One piece of work for :func:`run_local_growing`: a picklable function and its argument.
Work = tuple[Callable[[Any], Any], Any]


def run_local_growing(
    work: Sequence[Work],
    workers: int,
    more: Callable[[Work, Any], Sequence[Work]] | None = None,
) -> Iterator[tuple[Callable[[Any], Any], Any, Any]]:
    """Run ``work`` on a spawn-started pool, yielding ``(fn, arg, result)`` as each ends.

    ``more(piece, result)``, called in this process as each piece ends, returns further work,
    queued behind what is already queued (the pool starts work in the order it was given).
    """
    from concurrent.futures import FIRST_COMPLETED, wait

    pool = _pool(workers)
    finished = False
    try:
        pending = {pool.submit(fn, arg): (fn, arg) for fn, arg in work}
        while pending:
            done, _ = wait(pending, return_when=FIRST_COMPLETED)
            for fut in done:
                fn, arg = pending.pop(fut)
                result = fut.result()
                for new_fn, new_arg in more((fn, arg), result) if more else ():
                    pending[pool.submit(new_fn, new_arg)] = (new_fn, new_arg)
                yield fn, arg, result
        finished = True
    finally:
        _close(pool, finished)


def worker_pythonpath() -> str:
    """``PYTHONPATH`` of a Ray worker: the repository root, then the driver's own entries.

    A method given as ``module:Class`` or installed as a plug-in is imported in the worker,
    so whatever put it on the driver's path must reach the worker too.
    """
    extra = [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]
    return os.pathsep.join(dict.fromkeys([str(ROOT), *extra]))


def check_options(workers: int, backend: str) -> None:
    """Reject a worker count below 1, an unknown backend, and Ray where it is not installed."""
    if workers < 1:
        raise ConfigError("--workers", "workers", f"must be >= 1 (got {workers})")
    if backend not in BACKENDS:
        known = ", ".join(BACKENDS)
        raise ConfigError("--backend", "backend", f"unknown backend {backend!r} ({known})")
    if backend == "ray" and importlib.util.find_spec("ray") is None:
        raise ConfigError(
            "--backend", "backend", f"ray is not installed; run pip install '{RAY_EXTRA}'"
        )


