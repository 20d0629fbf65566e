"""How long a benchmark folder took to fill, resumes included: ``DIR/timing.json``.

Every ``recon bench`` invocation on a folder appends one entry: when it started, its
workers and backend, the training runs it finished and the wall time they took, the
episodes it ran and their wall time (from the first episode handed to a worker to the last
row), how long the two overlapped (``overlap_s``: the local backend runs episodes on
workers that no training run needs), and its whole wall time. The entry is rewritten as the
invocation goes (after each training run, and at most every :data:`SAVE_EVERY_S` seconds
of episodes), so a killed invocation still leaves what it had done. The report adds the
entries up (:func:`timing_summary`).

While training runs the main process only waits for its workers, so a heartbeat thread
saves the entry every :data:`SAVE_EVERY_S` seconds: an invocation killed in the middle of a
long training run (a session that ends, a machine that is shut down) loses at most that
much of its wall and training time, not everything since the last run that finished.
"""

from __future__ import annotations

import json
import threading
import time
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

#: The ledger's file name in the benchmark folder.
TIMING_FILE = "timing.json"
#: Longest wait between two saves, s.
SAVE_EVERY_S = 30.0


class RunClock:
    """The entry of one invocation in ``DIR/timing.json``, kept up to date."""

    def __init__(self, out_dir: Path, workers: int, backend: str) -> None:
        self.path = Path(out_dir) / TIMING_FILE
        self.entries = read_timing(Path(out_dir))
        self.entry: dict[str, Any] = {
            "started": datetime.now(UTC).isoformat(timespec="seconds"),
            "workers": int(workers), "backend": backend,
            "trained": 0, "training_s": 0.0, "episodes": 0, "episodes_s": 0.0, "overlap_s": 0.0,
            "wall_s": 0.0,
        }
        self.entries.append(self.entry)
        self._start = time.perf_counter()
        self._phase = self._start
        self._training = False
        self._episodes_from: float | None = None
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self.save()
        self._beat = threading.Thread(target=self._heartbeat, name="recon-timing", daemon=True)
        self._beat.start()

    def _heartbeat(self) -> None:
        """Save every :data:`SAVE_EVERY_S` s until :meth:`close`, training time included."""
        while not self._stop.wait(SAVE_EVERY_S):
            with self._lock:
                if self._training:
                    self.entry["training_s"] = time.perf_counter() - self._phase
            self.save()

    def training_started(self) -> None:
        """The training phase begins now."""
        with self._lock:
            self._phase = time.perf_counter()
            self._training = True

    def trained_one(self) -> None:
        """A training run finished."""
        with self._lock:
            self.entry["trained"] += 1
            self.entry["training_s"] = time.perf_counter() - self._phase
        self.save()

    def training_done(self) -> None:
        """The last training run ended (its time is final). Nothing trained: waiting for
        reused runs is not training time. Episodes that began before now overlapped it."""
        with self._lock:
            if not self._training:
                return
            now = time.perf_counter()
            self.entry["training_s"] = now - self._phase if self.entry["trained"] else 0.0
            if self._episodes_from is not None and self.entry["trained"]:
                self.entry["overlap_s"] = now - max(self._episodes_from, self._phase)
            self._training = False
        self.save()

    def episodes_started(self) -> None:
        """The first episode is handed to a worker now (later calls change nothing)."""
        with self._lock:
            if self._episodes_from is None:
                self._episodes_from = time.perf_counter()
        self.save()

    def episode_done(self) -> None:
        """An episode's row arrived."""
        with self._lock:
            self.entry["episodes"] += 1
            assert self._episodes_from is not None, "episodes_started() comes first"
            self.entry["episodes_s"] = time.perf_counter() - self._episodes_from

    def save(self) -> None:
        """Write the ledger (atomically: a kill never leaves half a file)."""
        with self._lock:
            now = time.perf_counter()
            self.entry["wall_s"] = now - self._start
            text = json.dumps(self.entries, indent=2) + "\n"
            tmp = self.path.with_name(self.path.name + ".tmp")
            tmp.write_text(text)
            tmp.replace(self.path)

    def close(self) -> None:
        """Stop the heartbeat and write the final entry."""
        self._stop.set()
        self._beat.join()
        self.save()


def read_timing(run_dir: Path) -> list[dict[str, Any]]:
    """The ledger's entries (empty when the folder has none or it cannot be read)."""
    try:
        data = json.loads((Path(run_dir) / TIMING_FILE).read_text())
    except (OSError, ValueError):
        return []
    return [e for e in data if isinstance(e, dict)] if isinstance(data, list) else []


def timing_summary(run_dir: Path) -> dict[str, float] | None:
    """Totals over the ledger: invocations, wall, training and episode seconds, training
    runs and episodes; None without a ledger."""
    entries = read_timing(run_dir)
    if not entries:
        return None

    def total(key: str) -> float:
        return float(sum(float(e.get(key, 0.0)) for e in entries))

    return {"invocations": float(len(entries)), "wall_s": total("wall_s"),
            "training_s": total("training_s"), "episodes_s": total("episodes_s"),
            "overlap_s": total("overlap_s"),
            "trained": total("trained"), "episodes": total("episodes")}


def hours(seconds: float) -> str:
    """``1 h 05 min``, ``12 min 30 s`` or ``42 s``."""
    s = int(round(seconds))
    if s >= 3600:
        return f"{s // 3600} h {s % 3600 // 60:02d} min"
    if s >= 60:
        return f"{s // 60} min {s % 60:02d} s"
    return f"{s} s"


def timing_line(run_dir: Path) -> str | None:
    """One sentence for the report's setup section, or None without a ledger."""
    t = timing_summary(run_dir)
    if t is None:
        return None
    n = int(t["invocations"])
    return (
        f"Run time: {hours(t['wall_s'])} of wall time over {n} invocation"
        f"{'s' if n != 1 else ''} of `recon bench` (`timing.json`): {int(t['trained'])} "
        f"training runs in {hours(t['training_s'])}, {int(t['episodes'])} episodes in "
        f"{hours(t['episodes_s'])}"
        + (f", {hours(t['overlap_s'])} of them beside the training runs" if t["overlap_s"] else "")
        + "."
    )
