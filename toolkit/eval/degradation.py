"""Degradation curves of a suite with a disturbance axis (``axis:`` in the suite file):
success, time to all detected and energy against the disturbance level, one line per method,
as a figure and as a markdown table, both read from the report's summary."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

__all__ = ["CURVE_METRICS", "degradation_figure", "degradation_table"]

#: The metrics drawn against the disturbance level.
CURVE_METRICS: tuple[str, ...] = ("success", "time_to_all_detected_s", "energy_J")

_COLOURS = plt.get_cmap("tab10").colors


def _curve(summary: pd.DataFrame, points: dict[str, float], method: str,
           metric: str) -> pd.DataFrame:
    """Rows (level, mean, ci_low, ci_high, k, n) of one method and metric, by level."""
    part = summary[(summary["method"] == method) & (summary["metric"] == metric)
                   & summary["scenario"].isin(list(points))].copy()
    part["level"] = part["scenario"].map(points)
    return part.sort_values("level")[["level", "mean", "ci_low", "ci_high", "k", "n"]]


def _methods(summary: pd.DataFrame, points: dict[str, float]) -> list[str]:
    """Methods that ran on at least one point of the axis, in summary order."""
    on_axis = summary[summary["scenario"].isin(list(points))]
    return list(dict.fromkeys(on_axis["method"]))


def degradation_figure(run: Path, summary: pd.DataFrame, label: str,
                       points: dict[str, float]) -> str:
    """Draw the curves into ``run/figures/degradation.png``; return the path relative to
    ``run``. Error bars: the summary's 95 % bootstrap intervals."""
    methods = _methods(summary, points)
    fig, axes = plt.subplots(1, len(CURVE_METRICS), figsize=(4.2 * len(CURVE_METRICS), 3.8))
    levels = sorted(set(points.values()))
    gap = min(np.diff(levels)) if len(levels) > 1 else 1.0
    # methods side by side at each level, so equal values do not hide each other
    dodge = 0.25 * gap / max(1, len(methods) - 1)
    for ax, metric in zip(np.atleast_1d(axes), CURVE_METRICS, strict=True):
        for k, method in enumerate(methods):
            c = _curve(summary, points, method, metric)
            ok = np.isfinite(c["mean"].to_numpy(float))
            if not ok.any():
                continue
            x = c["level"].to_numpy(float)[ok] + (k - (len(methods) - 1) / 2) * dodge
            y = c["mean"].to_numpy(float)[ok]
            err = np.clip(np.vstack([y - c["ci_low"].to_numpy(float)[ok],
                                     c["ci_high"].to_numpy(float)[ok] - y]), 0.0, None)
            ax.errorbar(x, y, yerr=err, marker="o", capsize=3, label=method,
                        color=_COLOURS[k % len(_COLOURS)])
        ax.set_xlabel(label, fontsize=8)
        ax.set_title(metric, fontsize=9)
        ax.grid(alpha=0.3)
    handles, labels = np.atleast_1d(axes)[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=min(len(labels), 7), fontsize=7,
               frameon=False)
    fig.tight_layout(rect=(0.0, 0.09, 1.0, 1.0))
    out = run / "figures"
    out.mkdir(parents=True, exist_ok=True)
    fig.savefig(out / "degradation.png", dpi=110)
    plt.close(fig)
    return "figures/degradation.png"


def _fmt(value: float, k: int, n: int) -> str:
    """A table cell: the mean, with ``(k/n)`` where only some episodes define it."""
    if not np.isfinite(value):
        return "n/a"
    text = f"{value:.3g}"
    return text if k == n else f"{text} ({k}/{n})"


def degradation_table(summary: pd.DataFrame, label: str, points: dict[str, float]) -> list[str]:
    """Markdown lines: one row per method and metric, one column per level."""
    levels = sorted(set(points.values()))
    head = " | ".join(f"{v:g}" for v in levels)
    lines = [f"| method | metric | {head} |", "|---|---|" + "---|" * len(levels)]
    for method in _methods(summary, points):
        for metric in CURVE_METRICS:
            c = _curve(summary, points, method, metric).set_index("level")
            cells = []
            for v in levels:
                if v in c.index:
                    row = c.loc[v]
                    cells.append(_fmt(float(row["mean"]), int(row["k"]), int(row["n"])))
                else:
                    cells.append("")
            lines.append(f"| {method} | {metric} | " + " | ".join(cells) + " |")
    return [f"Against {label} (means over seeds):", "", *lines, ""]
