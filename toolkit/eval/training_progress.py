"""What each training run of a bench folder has done so far, read from its files.

A suite's training runs write ``DIR/train/LABEL/SCENARIO[/...]/`` as they go (``config.json``
first, then ``curve.csv`` rows as episodes end, ``eval.csv`` rows as greedy evaluations end,
``trained.json`` once finished). The bench's progress display polls them, so it works the
same whichever process or node-local worker trains, and costs the training nothing.
"""

from __future__ import annotations

import csv
import json
import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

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


def _rows(path: Path) -> int:
    """Data rows of a CSV file with a header (0 when missing)."""
    try:
        with open(path, "rb") as fh:
            return max(0, sum(1 for line in fh if line.strip()) - 1)
    except OSError:
        return 0


def _last_success(path: Path) -> float:
    """``eval_success`` of the last row of ``eval.csv`` (NaN when none)."""
    try:
        with open(path, newline="") as fh:
            rows = list(csv.DictReader(fh))
    except OSError:
        return math.nan
    if not rows:
        return math.nan
    try:
        return float(rows[-1].get("eval_success") or "nan")
    except ValueError:
        return math.nan


class TrainingWatcher:
    """Polls the training runs under ``DIR/train`` and estimates each one's time left."""

    def __init__(self, out: Path, clock: Callable[[], float] = time.monotonic) -> None:
        self.root = Path(out) / "train"
        self.clock = clock
        self._first: dict[Path, tuple[float, int]] = {}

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
            done = _rows(run / CURVE)
            finished = (run / FINISHED).is_file()
            first = self._first.setdefault(run, (now, done))
            elapsed, gained = now - first[0], done - first[1]
            eta = ((total - done) * elapsed / gained if gained > 0 and elapsed > 0
                   else math.nan)
            parts = run.relative_to(self.root).parts
            out.append(RunProgress(
                label=parts[0], scenario="/".join(parts[1:]) or "-", done=done, total=total,
                last_success=_last_success(run / EVAL), eta_s=0.0 if finished else eta,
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
