"""Live progress of Ray training tasks: their run files, mirrored into the driver's folders.

A Ray training task trains in a sandbox on its node and sends its run folder back only when
it ends. While it trains, a :class:`FileFollower` thread in the task reads what the trainer
appended to the files the progress display reads (``config.json``, ``curve.csv``,
``eval.csv``, see :mod:`toolkit.eval.training_progress`) and puts those bytes on a
``ray.util.queue.Queue`` once a second. The driver drains the queue between its waits for
finished tasks (:class:`Mirror`) and writes each piece at its offset into the run's driver
folder, so the bench's :class:`~toolkit.eval.training_progress.TrainingWatcher` shows Ray
runs as it shows local ones. The follower only reads the trainer's files: no result changes,
and the returned folder replaces the mirrored one when the run ends.
"""

from __future__ import annotations

import os
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from toolkit.eval.training_progress import CONFIG, CURVE, EVAL

#: The files followed (written whole: config.json; appended: the CSVs).
FOLLOWED = (CONFIG, CURVE, EVAL)
#: Seconds between two reads of a task's files.
PERIOD_S = 1.0


@dataclass(frozen=True)
class Piece:
    """Bytes of one run file: the file's path in the run folder, where they start, and them.

    The file ends after them (a rewritten file is sent again from offset 0)."""

    run: int  #: the run's number among the driver's training jobs
    path: str  #: POSIX path relative to the run folder
    offset: int
    data: bytes


def new_queue() -> Any:
    """A Ray queue for progress pieces (its actor takes no CPU from the tasks)."""
    from ray.util.queue import Queue

    return Queue(actor_options={"num_cpus": 0})


class FileFollower:
    """Reads what was written to a run folder's followed files since the last read."""

    def __init__(self, folder: Path, run: int) -> None:
        self.folder = Path(folder)
        self.run = run
        self._sent: dict[Path, tuple[int, int]] = {}  # file -> (bytes sent, config's mtime)

    def pieces(self) -> list[Piece]:
        """New bytes of every followed file (config.json whole when it changed)."""
        out = []
        for path in sorted(p for name in FOLLOWED for p in self.folder.rglob(name)):
            try:
                with open(path, "rb") as fh:
                    stat = os.fstat(fh.fileno())
                    sent, mtime = self._sent.get(path, (0, -1))
                    whole = path.name == CONFIG or stat.st_size < sent
                    if whole and (stat.st_size, stat.st_mtime_ns) == (sent, mtime):
                        continue
                    start = 0 if whole else sent
                    fh.seek(start)
                    data = fh.read(stat.st_size - start)
            except OSError:
                continue
            if data or whole:
                rel = path.relative_to(self.folder).as_posix()
                out.append(Piece(self.run, rel, start, data))
                self._sent[path] = (start + len(data), stat.st_mtime_ns)
        return out


@contextmanager
def follow(folder: Path, run: int, queue: Any | None,
           period_s: float = PERIOD_S) -> Iterator[None]:
    """While the block runs, put the new bytes of ``folder``'s followed files on ``queue``
    every ``period_s`` seconds (nothing without a queue); a last read when it ends, so every
    piece is on the queue before the task returns. A queue that fails ends the following,
    never the training."""
    if queue is None:
        yield
        return
    follower = FileFollower(folder, run)
    stop = threading.Event()
    broken: list[bool] = []

    def send() -> None:
        if broken:
            return
        try:
            pieces = follower.pieces()
            if pieces:
                queue.put_nowait_batch(pieces)
        except Exception:  # the lines are a courtesy: a lost queue never fails the training
            broken.append(True)
            stop.set()

    def loop() -> None:
        while not stop.wait(period_s):
            send()

    thread = threading.Thread(target=loop, name="recon-progress", daemon=True)
    thread.start()
    try:
        yield
    finally:
        stop.set()
        thread.join()
        send()


class Mirror:
    """The driver's side: writes the pieces on the queue into the runs' driver folders."""

    def __init__(self, queue: Any, folders: dict[int, Path]) -> None:
        self.queue = queue
        self.folders = folders
        self.closed: set[int] = set()

    def close(self, run: int) -> None:
        """Stop mirroring ``run`` (its folder came back whole)."""
        self.closed.add(run)

    def drain(self) -> int:
        """Write every piece on the queue; return how many there were."""
        n = self.queue.qsize()
        pieces: list[Piece] = self.queue.get_nowait_batch(n) if n else []
        for piece in pieces:
            folder = self.folders.get(piece.run)
            if folder is None or piece.run in self.closed or ".." in piece.path.split("/"):
                continue
            write_piece(folder / piece.path, piece.offset, piece.data)
        return len(pieces)


def write_piece(path: Path, offset: int, data: bytes) -> None:
    """Write ``data`` at ``offset`` of ``path`` and end the file there (a piece from offset 0
    replaces the file through a temporary one, so a reader never sees it half-written)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    if offset == 0:
        tmp = path.with_name(path.name + ".tmp")
        tmp.write_bytes(data)
        tmp.replace(path)
        return
    with open(path, "r+b" if path.exists() else "wb") as fh:
        fh.seek(offset)
        fh.write(data)
        fh.truncate()
