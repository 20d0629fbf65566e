"""What a Ray task does on its node: a batch of episodes, or one training run.

Nothing here sees the driver's file system. A task receives its scenario as YAML text
(:class:`ScenarioData`) and any file its method needs (a checkpoint) as bytes, works in a
fresh folder of its own node's temporary directory (:func:`sandbox`), and returns what it
made as data: each episode's row and, where kept, its log as the bytes of the ``.npz``; a
training run as the bytes of its run folder (a tar archive). The driver alone writes the
output folder. Every result names the node it ran on (:class:`NodeInfo`).

A task never raises for a failed episode or training run: it returns what it finished and
a one-line ``error`` naming the task, so the driver keeps every finished row and stops with
that line.
"""

from __future__ import annotations

import io
import os
import shutil
import socket
import tarfile
import tempfile
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path, PurePosixPath
from typing import Any

from toolkit.errors import ReconError
from toolkit.eval.provenance import versions
from toolkit.eval.suite import MethodEntry
from toolkit.eval.workers import Row, Task, run_task

#: Folder (inside a task's sandbox) that shipped files are written to.
FILES_DIR = "files"
#: Folder (inside a training task's sandbox) the training run is written to.
RUN_DIR = "run"


@dataclass(frozen=True)
class ScenarioData:
    """A scenario as data: its name, where it lies in a task's folder, and its YAML text."""

    name: str
    where: str
    """Relative POSIX path the task writes the text to (the suite's own relative path when
    it has one, so a training run records the same scenario path as on the driver)."""
    text: str

    def write(self, folder: Path) -> Path:
        """Write the scenario into ``folder`` at :attr:`where`; return its path."""
        path = folder / self.where
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(self.text, encoding="utf-8")
        return path


def scenario_where(suite_path: str) -> str:
    """A task-folder path for a suite scenario path: the path itself when it is relative and
    stays below the folder, else ``scenarios/FILE``."""
    pure = PurePosixPath(Path(suite_path).as_posix())
    if pure.is_absolute() or ".." in pure.parts:
        return f"scenarios/{pure.name}"
    return str(pure)


@dataclass(frozen=True)
class NodeInfo:
    """Where a task ran: the Ray node, its host, the worker process and its folder."""

    node_id: str
    hostname: str
    pid: int
    folder: str
    versions: dict[str, str] = field(default_factory=dict)


@dataclass(frozen=True)
class EpisodeBatch:
    """Several seeds of one (scenario, method): one Ray task."""

    scenario: ScenarioData
    label: str
    spec: str
    """The method spec; with :attr:`file_name` set, ``NAME=FILE_NAME``, whose argument the
    task replaces by the path of the shipped file in its folder."""
    seeds: tuple[int, ...]
    keep: frozenset[int] = frozenset()
    """Seeds whose episode log comes back."""
    file_name: str | None = None
    train_seed: int | None = None
    """The training seed of the run that built the method (None: not trained here)."""

    def describe(self) -> str:
        """The task in one phrase: scenario / method / seeds."""
        return f"{self.scenario.name} / {self.label} / seeds {list(self.seeds)}"


@dataclass
class Episode:
    """One finished episode: its row and, when kept, its log file's bytes."""

    row: Row
    log: bytes | None = None


@dataclass
class BatchResult:
    """What an episode batch sends back."""

    episodes: list[Episode]
    node: NodeInfo
    error: str | None = None


@dataclass(frozen=True)
class TrainPayload:
    """One training run (a suite entry on one scenario): one Ray task."""

    entry: MethodEntry
    scenario: ScenarioData
    run: int = 0
    """The run's number among the driver's jobs, naming its live progress pieces."""

    def describe(self) -> str:
        """The task in one phrase."""
        return f"training {self.entry.column} on {self.scenario.name}"


@dataclass
class TrainResult:
    """What a training task sends back: its run folder as a tar archive, and the path of the
    checkpoint inside it that the method is built from."""

    archive: bytes
    checkpoint: str
    node: NodeInfo
    error: str | None = None


def node_id() -> str:
    """The Ray node this process runs on (``"local"`` outside a Ray worker)."""
    try:
        import ray

        if ray.is_initialized():
            return str(ray.get_runtime_context().get_node_id())
    except ImportError:
        pass
    return "local"


def node_temp_dir() -> Path:
    """This node's temporary folder: Ray's ``--temp-dir`` of the node in a Ray worker, else
    the system's."""
    try:
        import ray

        if ray.is_initialized():  # no public API names it; the system's is the fallback
            return Path(ray._private.worker.global_worker.node.get_temp_dir_path())
    except (ImportError, AttributeError):
        pass
    return Path(tempfile.gettempdir())


@contextmanager
def sandbox() -> Iterator[Path]:
    """A fresh folder under this node's temporary folder, the working directory while the
    task runs; removed afterwards."""
    base = node_temp_dir() / f"recon-tasks-{node_id()[:16]}"
    base.mkdir(parents=True, exist_ok=True)
    folder = Path(tempfile.mkdtemp(prefix="task-", dir=base))
    before = os.getcwd()
    os.chdir(folder)
    try:
        yield folder
    finally:
        os.chdir(before)
        shutil.rmtree(folder, ignore_errors=True)


def _node(folder: Path) -> NodeInfo:
    return NodeInfo(node_id(), socket.gethostname(), os.getpid(), str(folder), versions())


def one_line(exc: BaseException) -> str:
    """An exception as one line: a user error's own message, else its type and message."""
    text = str(exc) if isinstance(exc, ReconError) else f"{type(exc).__name__}: {exc}"
    return " ".join(text.split())


def run_batch(
    batch: EpisodeBatch, file: bytes | None = None, fn: Callable[[Task], Row] = run_task
) -> BatchResult:
    """Run a batch's episodes (in a Ray worker) with ``fn`` (default: the real episode)."""
    with sandbox() as here:
        node = _node(here)
        scenario = batch.scenario.write(here)
        spec = batch.spec
        if batch.file_name is not None and file is not None:
            path = here / FILES_DIR / batch.file_name
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_bytes(file)
            spec = f"{spec.partition('=')[0]}={path}"
        done: list[Episode] = []
        for seed in batch.seeds:
            log = here / "logs" / f"seed{seed}.npz" if seed in batch.keep else None
            task = Task(str(scenario), batch.scenario.name, batch.label, spec, seed,
                        str(log) if log else None, batch.train_seed)
            try:
                row = fn(task)
            except Exception as exc:  # the driver stops the run with this line
                error = f"{batch.describe()}: seed {seed} failed: {one_line(exc)}"
                return BatchResult(done, node, error)
            done.append(Episode(row, log.read_bytes() if log and log.is_file() else None))
        return BatchResult(done, node)


def pack(folder: Path) -> bytes:
    """A folder's files as an uncompressed tar archive (checkpoints compress poorly)."""
    buf = io.BytesIO()
    with tarfile.open(fileobj=buf, mode="w") as tar:
        for path in sorted(folder.rglob("*")):
            tar.add(path, arcname=str(path.relative_to(folder)), recursive=False)
    return buf.getvalue()


def unpack(archive: bytes, folder: Path) -> None:
    """Extract a :func:`pack` archive into ``folder`` (plain files and folders only)."""
    folder.mkdir(parents=True, exist_ok=True)
    with tarfile.open(fileobj=io.BytesIO(archive), mode="r") as tar:
        tar.extractall(folder, filter="data")


def run_training(job: TrainPayload, progress: Any = None) -> TrainResult:
    """Run one training job (in a Ray worker) through its method's train hook; with a
    ``progress`` queue, what the trainer writes to its progress files goes there as it
    goes (:mod:`toolkit.eval.live_training`)."""
    from toolkit.eval.live_training import follow
    from toolkit.eval.training import train_one

    with sandbox() as here:
        node = _node(here)
        job.scenario.write(here)
        run_dir = here / RUN_DIR
        try:
            with follow(run_dir, job.run, progress):
                # the scenario path is relative, as the suite gives it on the driver
                ckpt = train_one(job.entry, job.scenario.where, run_dir).resolve()
        except Exception as exc:  # the driver stops the run with this line
            return TrainResult(b"", "", node, f"{job.describe()} failed: {one_line(exc)}")
        if not ckpt.is_relative_to(run_dir.resolve()):
            error = f"{job.describe()}: the train hook returned {ckpt}, outside its run folder"
            return TrainResult(b"", "", node, error)
        return TrainResult(pack(run_dir), str(ckpt.relative_to(run_dir.resolve())), node)

