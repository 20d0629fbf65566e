"""The learning curve: one CSV row per finished episode, and its plot (paper Fig. 10)."""

from __future__ import annotations

import csv
import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from toolkit.learn.loggers import ScalarSink

#: Columns every curve has, before the reward terms; the metric columns come after them.
LEAD_COLUMNS = ("episode", "team_return")
TAIL_COLUMNS = ("coverage", "targets_detected", "epsilon", "lr", "loss")
#: Tail columns only an env with recon's metrics fills.
RECON_COLUMNS = ("coverage", "targets_detected")
#: Longer curves are drawn decimated (every k-th episode) to keep plotting fast.
MAX_PLOT_POINTS = 5000


def curve_columns(reward_terms: Sequence[str], recon_metrics: bool = True) -> list[str]:
    """Column order: episode, team_return, each reward term, then the tail columns (without
    recon's coverage and targets when the env reports no ``recon_metrics``)."""
    tail = TAIL_COLUMNS if recon_metrics else tuple(c for c in TAIL_COLUMNS
                                                    if c not in RECON_COLUMNS)
    return [*LEAD_COLUMNS, *reward_terms, *tail]


class CurveWriter:
    """Appends rows to ``curve.csv`` as episodes end (flushed, so a kill loses nothing)."""

    def __init__(self, path: Path, columns: Sequence[str], keep_rows: int | None = None,
                 sink: ScalarSink | None = None, group: str = "curve") -> None:
        """Open ``path``; ``keep_rows`` (resume) keeps that many data rows and drops the rest.

        A resumed file keeps its own header, so a run begun by a version that wrote other
        columns goes on in its own columns. Rows also go to ``sink`` (a dashboard,
        :mod:`toolkit.learn.loggers`) under ``group``.
        """
        self.path = Path(path)
        self.columns = list(columns)
        self.sink, self.group = sink, group
        if keep_rows is None or not self.path.is_file():
            with open(self.path, "w", newline="") as fh:
                csv.writer(fh, lineterminator="\n").writerow(self.columns)
        else:
            with open(self.path, newline="") as fh:
                lines = fh.read().splitlines()
            if lines:
                self.columns = next(csv.reader(lines[:1]))
            with open(self.path, "w", newline="") as fh:
                fh.write("\n".join(lines[: 1 + keep_rows]) + "\n")

    def append(self, rows: Sequence[dict[str, float]]) -> None:
        """Write ``rows`` (dicts keyed by column) and flush."""
        with open(self.path, "a", newline="") as fh:
            writer = csv.writer(fh, lineterminator="\n")
            for row in rows:
                writer.writerow([_fmt(row.get(c, math.nan)) for c in self.columns])
        if self.sink is not None:
            self.sink.log_rows(self.group, [{c: row.get(c, math.nan) for c in self.columns}
                                            for row in rows])


def _fmt(value: float) -> str:
    if isinstance(value, int | np.integer):
        return str(int(value))
    value = float(value)
    return "" if math.isnan(value) else repr(value)


def smooth(values: np.ndarray, factor: float) -> np.ndarray:
    """Exponential moving average with bias correction (TensorBoard-style smoothing)."""
    out = np.empty(len(values))
    acc, weight = 0.0, 0.0
    for i, v in enumerate(values):
        acc = factor * acc + (1.0 - factor) * float(v)
        weight = factor * weight + (1.0 - factor)
        out[i] = acc / weight
    return out


def _read_returns(csv_path: Path) -> tuple[np.ndarray, np.ndarray]:
    """The ``episode`` and ``team_return`` columns of a curve CSV."""
    with open(csv_path, newline="") as fh:
        rows = csv.reader(fh)
        header = next(rows, [])
        if "episode" not in header or "team_return" not in header:
            return np.zeros(0), np.zeros(0)
        e, r = header.index("episode"), header.index("team_return")
        pairs = [(float(row[e]), float(row[r])) for row in rows if row]
    data = np.array(pairs, dtype=float).reshape(-1, 2)
    return data[:, 0], data[:, 1]


def plot_curve(csv_path: Path, png_path: Path, smoothing: float, title: str = "") -> None:
    """Raw team return as a light band, smoothed as a solid line (paper Fig. 10)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ep, ret = _read_returns(csv_path)
    fig, ax = plt.subplots(figsize=(7, 4))
    if len(ep):
        every = max(1, len(ep) // MAX_PLOT_POINTS)
        ax.plot(ep[::every], ret[::every], color="tab:blue", alpha=0.25, linewidth=0.8,
                label="team return")
        ax.plot(ep[::every], smooth(ret, smoothing)[::every], color="tab:blue", linewidth=2.0,
                label=f"smoothed (EMA {smoothing})")
    ax.set_xlabel("episode")
    ax.set_ylabel("team return (summed reward)")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right")
    fig.tight_layout()
    fig.savefig(png_path, dpi=120)
    plt.close(fig)
