"""The statistics figures: performance profiles (Agarwal et al. 2021, Fig. 5 style: one
panel per metric, the fraction of runs with normalised score above τ, one line and band per
method) and sample-efficiency curves (one panel per scenario and one pooling them)."""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

from toolkit.eval.stats.tables import Profile  # noqa: E402

#: Pixels per inch (as the other report figures).
DPI = 110

#: Where the figure goes, relative to the benchmark directory.
PROFILE_FIGURE = "figures/performance_profile.png"


def profile_figure(run: Path, profiles: list[Profile], methods: list[str], level: float) -> str:
    """Draw ``profiles`` into ``run/figures/performance_profile.png``; returns the relative
    path. Each band is the pointwise stratified-bootstrap interval at ``level``."""
    colours = plt.get_cmap("tab10").colors
    n = len(profiles)
    cols = 2 if n == 4 else min(n, 3)
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.3 * cols, 3.3 * rows), squeeze=False)
    for ax in axes.flat[n:]:
        ax.set_visible(False)
    for ax, prof in zip(axes.flat, profiles, strict=False):
        for k, method in enumerate(methods):
            if method not in prof.fraction:
                continue
            c = colours[k % len(colours)]
            ax.plot(prof.taus, prof.fraction[method], color=c, lw=1.4, label=method)
            ax.fill_between(prof.taus, prof.low[method], prof.high[method], color=c, alpha=0.1,
                            lw=0)
        for x in (0.0, 1.0):
            ax.axvline(x, color="0.6", lw=0.7, ls=":")
        ax.set_xlim(prof.taus[0], prof.taus[-1])
        ax.set_ylim(-0.02, 1.02)
        ax.set_title(prof.metric, fontsize=9)
        ax.set_xlabel("normalised score τ (0 = floor, 1 = best mean)", fontsize=8)
        ax.set_ylabel("fraction of runs with score > τ", fontsize=8)
        ax.tick_params(labelsize=7)
    shown = [m for m in methods if any(m in p.fraction for p in profiles)]
    handles = [Line2D([], [], color=colours[methods.index(m) % len(colours)], lw=1.4, label=m)
               for m in shown]
    fig.legend(handles=handles, fontsize=7, loc="center left", bbox_to_anchor=(1.0, 0.5))
    fig.suptitle(f"Performance profiles ({level:.0%} stratified-bootstrap bands)", fontsize=10)
    fig.tight_layout()
    (run / "figures").mkdir(parents=True, exist_ok=True)
    fig.savefig(run / PROFILE_FIGURE, dpi=DPI, bbox_inches="tight")
    plt.close(fig)
    return PROFILE_FIGURE


#: Where the sample-efficiency figure goes, relative to the benchmark directory.
EFFICIENCY_FIGURE = "figures/sample_efficiency.png"

_AXIS_LABEL = {"env_steps": "environment steps", "episode": "training episodes"}


def efficiency_figure(run: Path, curves: pd.DataFrame, level: float) -> str:
    """Draw the sample-efficiency curves (IQM over seeds and its band) into
    ``run/figures/sample_efficiency.png``, one panel per scenario and one pooling them;
    returns the relative path."""
    colours = plt.get_cmap("tab10").colors
    panels = [s for s in dict.fromkeys(curves["scenario"]) if s != "ALL"]
    panels = sorted(panels) + (["ALL"] if "ALL" in set(curves["scenario"]) else [])
    methods = list(dict.fromkeys(curves["method"]))
    cols = min(len(panels), 4)
    rows = math.ceil(len(panels) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(3.1 * cols, 2.4 * rows), squeeze=False)
    for ax in axes.flat[len(panels):]:
        ax.set_visible(False)
    for ax, scenario in zip(axes.flat, panels, strict=False):
        part = curves[curves["scenario"] == scenario]
        for k, method in enumerate(methods):
            line = part[part["method"] == method]
            if line.empty:
                continue
            c = colours[k % len(colours)]
            ax.plot(line["x"], line["iqm"], color=c, lw=1.3)
            ax.fill_between(line["x"], line["ci_low"], line["ci_high"], color=c, alpha=0.15,
                            lw=0)
        ax.set_ylim(-0.03, 1.03)
        ax.set_title("all scenarios" if scenario == "ALL" else scenario, fontsize=8)
        ax.set_xlabel(_AXIS_LABEL.get(str(part["axis"].iloc[0]), "x"), fontsize=7)
        ax.set_ylabel("eval success (IQM)", fontsize=7)
        ax.tick_params(labelsize=6)
        ax.xaxis.get_offset_text().set_fontsize(6)
    handles = [Line2D([], [], color=colours[k % len(colours)], lw=1.3, label=m)
               for k, m in enumerate(methods)]
    fig.legend(handles=handles, fontsize=7, loc="center left", bbox_to_anchor=(1.0, 0.5))
    fig.suptitle(f"Sample efficiency: greedy evaluation success, IQM over training seeds "
                 f"({level:.0%} bootstrap bands)", fontsize=9)
    fig.tight_layout()
    (run / "figures").mkdir(parents=True, exist_ok=True)
    fig.savefig(run / EFFICIENCY_FIGURE, dpi=DPI, bbox_inches="tight")
    plt.close(fig)
    return EFFICIENCY_FIGURE
