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
import itertools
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
    """One episode to run: where the scenario is, which method (label + spec), which seed,
    and which training run built the method (``train_seed``; None: not trained here)."""

    scenario_path: str
    scenario: str
    label: str
    spec: str
    seed: int
    log_path: str | None = None
    train_seed: int | None = None

    @property
    def key(self) -> Key:
        """The (scenario, method, training seed, seed) identity of this episode."""
        return (self.scenario, self.label, self.train_seed, self.seed)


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


#: The reason a piece whose worker process died is given.
WORKER_DIED = "the worker process died (killed by a signal or out of memory)"


class WorkerDiedError(ReconError):
    """A piece of work whose worker process died, also when run alone."""


def run_local_growing(
    work: Sequence[Work],
    workers: int,
    more: Callable[[Work, Any], Sequence[Work]] | None = None,
    died: Callable[[Work], Any] | None = None,
) -> Iterator[tuple[Callable[[Any], Any], Any, Any]]:
    """Run ``work`` on a spawn-started pool, yielding ``(fn, arg, result)`` as each ends.

    ``more(piece, result)``, called in this process as each piece ends, returns further work,
    queued behind what is already queued (the pool starts work in the order it was given).

    A worker that dies (a signal, memory) breaks the pool. The pieces that may have been
    running then (the first ``workers + 1`` unfinished ones: the pool starts work in order
    and queues one ahead) run again one at a time, each in a pool of its own, and the rest
    on a new pool. A piece whose lone worker dies too gets ``died(piece)`` as its result
    (an episode's failed row), or, without ``died``, stops the run with one line.
    """
    order = itertools.count()
    todo = [(next(order), piece) for piece in work]
    finished = False
    pool = None
    try:
        while todo:
            pool = _pool(workers)
            ended = _until_broken(pool, todo, order, more)
            todo = []
            for item in ended:
                if isinstance(item, list):  # the pool broke: what is left, in order
                    todo = item
                    break
                yield item
            _close(pool, finished=not todo)
            pool = None
            suspects, todo = todo[: workers + 1], todo[workers + 1:]
            for _, piece in suspects:
                result = _alone(piece, died)
                todo += [(next(order), new) for new in (more(piece, result) if more else ())]
                yield piece[0], piece[1], result
        finished = True
    finally:
        if pool is not None:
            _close(pool, finished)


def _until_broken(
    pool: Any, todo: list[tuple[int, Work]], order: Iterator[int],
    more: Callable[[Work, Any], Sequence[Work]] | None,
) -> Iterator[Any]:
    """Yield ``(fn, arg, result)`` from ``pool`` as pieces end; if the pool breaks, yield
    last the list of ``(index, piece)`` left unfinished, in submission order."""
    from concurrent.futures import FIRST_COMPLETED, wait
    from concurrent.futures.process import BrokenProcessPool

    pending = {pool.submit(fn, arg): (i, (fn, arg)) for i, (fn, arg) in todo}
    while pending:
        done, _ = wait(pending, return_when=FIRST_COMPLETED)
        broken = False
        for fut in sorted(done, key=lambda f: pending[f][0]):
            i, piece = pending[fut]
            try:
                result = fut.result()
            except BrokenProcessPool:
                broken = True
                continue
            del pending[fut]
            for new in more(piece, result) if more else ():
                pending[pool.submit(*new)] = (next(order), new)
            yield piece[0], piece[1], result
        if broken:
            wait(pending)  # every unfinished future of a broken pool ends at once
            left = []
            for fut, (i, piece) in sorted(pending.items(), key=lambda kv: kv[1][0]):
                if fut.exception() is None:  # it ended well just before the break
                    result = fut.result()
                    left += [(next(order), new) for new in (more(piece, result) if more else ())]
                    yield piece[0], piece[1], result
                elif isinstance(fut.exception(), BrokenProcessPool):
                    left.append((i, piece))
                else:
                    fut.result()  # its own error
            yield sorted(left, key=lambda item: item[0])
            return


def _alone(piece: Work, died: Callable[[Work], Any] | None) -> Any:
    """Run one piece in a pool of its own; ``died(piece)`` (or one line) if its worker dies."""
    from concurrent.futures.process import BrokenProcessPool

    pool = _pool(1)
    ok = False
    try:
        result = pool.submit(*piece).result()
        ok = True
        return result
    except BrokenProcessPool:
        if died is None:
            raise WorkerDiedError(f"{_describe(piece)}: {WORKER_DIED}") from None
        return died(piece)
    finally:
        _close(pool, ok)


def _describe(piece: Work) -> str:
    """A piece of work in a few words: its task's key or description, else its function."""
    arg = piece[1]
    if isinstance(arg, Task):
        return f"{arg.scenario} / {arg.label} / seed {arg.seed}"
    describe = getattr(arg, "describe", None)
    return describe() if callable(describe) else getattr(piece[0], "__name__", "work")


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


