"""What each training run of a bench folder has done so far, read from its files.

A suite's training runs write ``DIR/train/LABEL/SCENARIO[/...]/`` as they go (``config.json``
first, then ``curve.csv`` rows as episodes end, ``eval.csv`` rows as greedy evaluations end,
``trained.json`` once finished). The bench's progress display polls them, so it works the
same whichever process or node-local worker trains, and costs the training nothing; each
poll reads only the bytes appended since the one before (:class:`CsvTail`).
"""

from __future__ import annotations

import csv
import json
import math
import os
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import BinaryIO

#: Files of a training run folder read here.
CONFIG, CURVE, EVAL, FINISHED = "config.json", "curve.csv", "eval.csv", "trained.json"


@dataclass(frozen=True)
class RunProgress:
    """One training run: who, where, how far, the last greedy evaluation and time left."""

    label: str  #: the suite's method label
    scenario: str  #: the scenario (and any sub-folder, such as a training seed)
    done: int  #: training episodes finished
    total: int  #: training episodes asked for
    last_success: float  #: success rate of the last greedy evaluation (NaN: none yet)
    eta_s: float  #: seconds left at the rate seen so far (NaN: not known yet)
    finished: bool  #: trained.json written


#: Bytes kept from just before the read offset, to tell an appended file from a rewritten one.
_MARK_BYTES = 64


class CsvTail:
    """Follows a CSV file with a header as rows are appended, reading only the new bytes.

    It remembers how far it has read (up to the last complete line), how many data rows it
    has seen and the last one. A file that shrank, or whose bytes before that offset
    changed (rewritten, as a resumed run rewrites its curve), is read again from the start;
    a missing file reads as no rows.
    """

    def __init__(self, path: Path) -> None:
        self.path = Path(path)
        self._reset()

    def _reset(self) -> None:
        """Forget everything read."""
        self.offset = 0
        self.header: list[str] | None = None
        self.rows = 0
        self.last: list[str] | None = None
        self._mark = b""

    def _unchanged(self, fh: BinaryIO, size: int) -> bool:
        """Whether the bytes read so far are still where they were."""
        if size < self.offset:
            return False
        fh.seek(self.offset - len(self._mark))
        return fh.read(len(self._mark)) == self._mark

    def update(self) -> CsvTail:
        """Read what was appended since the last call (everything, after a rewrite)."""
        try:
            with open(self.path, "rb") as fh:
                size = os.fstat(fh.fileno()).st_size
                if not self._unchanged(fh, size):
                    self._reset()
                fh.seek(self.offset)
                chunk = fh.read(size - self.offset)
        except OSError:
            self._reset()
            return self
        end = chunk.rfind(b"\n") + 1  # a line still being written waits for the next call
        if end == 0:
            return self
        lines = chunk[:end].decode("utf-8", errors="replace").splitlines()
        for row in csv.reader(line for line in lines if line.strip()):
            if self.header is None:
                self.header = row
                continue
            self.rows += 1
            self.last = row
        self.offset += end
        self._mark = chunk[max(0, end - _MARK_BYTES):end]
        return self

    def last_value(self, column: str) -> float:
        """``column`` of the last data row as a number (NaN: no row, no such column, empty or
        not a number)."""
        if self.last is None or self.header is None or column not in self.header:
            return math.nan
        k = self.header.index(column)
        try:
            return float((self.last[k] if k < len(self.last) else "") or "nan")
        except ValueError:
            return math.nan


class TrainingWatcher:
    """Polls the training runs under ``DIR/train`` and estimates each one's time left."""

    def __init__(self, out: Path, clock: Callable[[], float] = time.monotonic) -> None:
        self.root = Path(out) / "train"
        self.clock = clock
        self._first: dict[Path, tuple[float, int]] = {}
        self._tails: dict[Path, CsvTail] = {}

    def _tail(self, path: Path) -> CsvTail:
        """``path``'s follower, brought up to date."""
        tail = self._tails.get(path)
        if tail is None:
            tail = self._tails[path] = CsvTail(path)
        return tail.update()

    def poll(self) -> list[RunProgress]:
        """Every run folder found, in path order."""
        if not self.root.is_dir():
            return []
        out = []
        now = self.clock()
        for config in sorted(self.root.rglob(CONFIG)):
            run = config.parent
            try:
                total = int(json.loads(config.read_text()).get("episodes", 0))
            except (OSError, ValueError, TypeError, AttributeError):
                continue
            done = self._tail(run / CURVE).rows
            finished = (run / FINISHED).is_file()
            first = self._first.setdefault(run, (now, done))
            elapsed, gained = now - first[0], done - first[1]
            eta = ((total - done) * elapsed / gained if gained > 0 and elapsed > 0
                   else math.nan)
            parts = run.relative_to(self.root).parts
            out.append(RunProgress(
                label=parts[0], scenario="/".join(parts[1:]) or "-", done=done, total=total,
                last_success=self._tail(run / EVAL).last_value("eval_success"),
                eta_s=0.0 if finished else eta,
                finished=finished,
            ))
        return out


def status_text(run: RunProgress) -> str:
    """The last greedy evaluation's success and the time left, as one short phrase."""
    success = ("eval -" if math.isnan(run.last_success)
               else f"eval success {run.last_success:.0%}")
    if run.finished:
        return f"{success}, done"
    if math.isnan(run.eta_s):
        return f"{success}, ETA -"
    minutes, seconds = divmod(int(round(run.eta_s)), 60)
    return f"{success}, ETA {minutes}:{seconds:02d}"


def describe(run: RunProgress) -> str:
    """One line: label, scenario, episodes done of total, last success, time left."""
    return (f"train {run.label} on {run.scenario}: {run.done}/{run.total} episodes, "
            f"{status_text(run)}")
