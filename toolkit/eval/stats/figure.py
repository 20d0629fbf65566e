"""The performance-profile figure (Agarwal et al. 2021, Fig. 5 style): one panel per metric,
the fraction of runs with normalised score above τ, one line and band per method."""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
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
