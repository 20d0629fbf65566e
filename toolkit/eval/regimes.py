"""Families in a report: per-family tables, and the regime map of a family's sweep.

:func:`by_family` turns the rows of family draws into rows of their family, so the report's
tables aggregate per family rather than per draw: ``scenario`` becomes the family name and
``seed`` a unit number unique to (sweep cell, draw, seed), which keeps every pairing by seed
between methods intact. ``results.csv`` keeps the per-draw rows.

:func:`regime_maps` draws, for each family that was run over its sweep, per method the
success (and the time to all detected) in every cell of the grid with a 95 % percentile-
bootstrap interval, and the **winner map**: the method with the best mean success in each
cell (ties go to the faster mean time to all detected; ``none`` where no method
succeeded), marked ``*`` where its lead over the runner-up is significant: the 95 %
bootstrap interval of the mean difference, paired by draw and seed over the episodes both
flew, excludes zero; fewer than :data:`MIN_PAIRS` such episodes are never significant.

A method trained on several seeds (rows with a ``train_seed``) counts each (draw, seed)
episode once, as the mean over its training runs: a cell's success is then the mean over
runs, its interval resamples draws (not training runs times draws, which would claim
independent worlds that were flown several times), and the pairing with another method is
by draw and seed as before.
"""

from __future__ import annotations

import math
import zlib
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

__all__ = ["Cell", "by_family", "family_view", "regime_maps", "sweeps_of"]

#: Bootstrap resamples of every interval here.
N_BOOT = 2000
#: Confidence level of the intervals.
LEVEL = 0.95
_UNIT_DRAWS = 1_000_000  # draw indices below this (the shipped splits end at 120 000)
_UNIT_SEEDS = 1000  # harness seeds below this
#: Fewest paired episodes whose lead can count as significant: below it the percentile
#: bootstrap of a mean difference is degenerate (one pair gives the interval [d, d]).
MIN_PAIRS = 5
#: The winner of a cell where no method ever succeeded.
NONE = "none"
#: Recorded counts that follow from the drawn parameters; never the axes of a map.
_DERIVED = ("p_n_uavs", "p_n_targets", "p_n_obstacles")


def _has_families(df: pd.DataFrame) -> bool:
    """Whether some rows come from family draws."""
    return "family" in df and bool((df["family"].fillna("") != "").any())


def by_family(df: pd.DataFrame) -> pd.DataFrame:
    """Rows of family draws relabelled as rows of their family (see the module doc)."""
    if not _has_families(df):
        return df
    out = df.copy()
    drawn = out["family"].fillna("") != ""
    cell = out.loc[drawn, "cell"].fillna(-1).astype(np.int64) + 1
    draw = out.loc[drawn, "draw"].astype(np.int64)
    seed = out.loc[drawn, "seed"].astype(np.int64)
    out.loc[drawn, "seed"] = (cell * _UNIT_DRAWS + draw) * _UNIT_SEEDS + seed
    out.loc[drawn, "scenario"] = out.loc[drawn, "family"]
    return out


def _draw_groups(paths: list[str]) -> tuple[list[str], dict[str, int]]:
    """Plain scenario paths, and the count of draw files per family folder."""
    plain, groups = [], {}
    for p in paths:
        parts = Path(p).parts
        if len(parts) >= 3 and parts[-3] == "draws":
            key = str(Path(*parts[:-1]))
            groups[key] = groups.get(key, 0) + 1
        else:
            plain.append(p)
    return plain, groups


def family_view(suite: dict) -> dict:
    """The suite as a report shows it: the draws of each family as one entry (its folder
    and count), not one file name per draw."""
    if not suite.get("families"):
        return suite
    plain, groups = _draw_groups(list(suite.get("scenarios", [])))
    shown = plain + [f"{folder}/ ({n} draws)" for folder, n in groups.items()]
    methods = []
    for m in suite.get("methods", []):
        if m.get("scenarios"):
            kept, counts = _draw_groups(list(m["scenarios"]))
            m = {**m, "scenarios": kept + [f"{f}/ ({n} draws its shapes fit)"
                                           for f, n in counts.items()]}
        methods.append(m)
    return {**suite, "scenarios": shown, "methods": methods}


def _boot(values: np.ndarray, key: str) -> tuple[float, float]:
    """Percentile-bootstrap interval of the mean (seeded by ``key``)."""
    if values.size <= 1 or np.all(values == values[0]):
        v = float(values[0]) if values.size else math.nan
        return v, v
    rng = np.random.default_rng(zlib.crc32(key.encode()))
    means = values[rng.integers(0, values.size, (N_BOOT, values.size))].mean(axis=1)
    a = (1 - LEVEL) / 2
    lo, hi = np.quantile(means, [a, 1 - a])
    return float(lo), float(hi)


@dataclass(frozen=True)
class Cell:
    """One method in one sweep cell."""

    n: int
    success: float
    success_ci: tuple[float, float]
    time: float
    """Mean time to all detected over the episodes that detected all, s (NaN: none)."""
    runs: int = 1
    """Training runs pooled in the cell (1: an untrained method or one run)."""


def _axes(rows: pd.DataFrame, sweep: list[str] | None = None) -> list[str]:
    """The swept parameters: the family's ``sweep`` names when known, else the drawn
    ``p_`` columns constant within a cell and varying across."""
    if sweep:
        return [f"p_{name}" for name in sweep if f"p_{name}" in rows][:2]
    axes = []
    for col in [c for c in rows.columns if c.startswith("p_") and c not in _DERIVED]:
        per_cell = rows.groupby("cell")[col].nunique(dropna=False)
        if (per_cell == 1).all() and rows[col].nunique() > 1:
            axes.append(col)
    return axes[:2]


def _per_episode(part: pd.DataFrame) -> pd.Series:
    """A method's success per (draw, seed) in one cell: the mean over its training runs
    (one run: the episode's own success)."""
    return part.groupby(["draw", "seed"])["success"].mean()


def _cells(rows: pd.DataFrame, methods: list[str], family: str
           ) -> dict[tuple[int, str], Cell]:
    """Success and time per (cell, method)."""
    out = {}
    for (cell, method), part in rows.groupby(["cell", "method"]):
        s = _per_episode(part).to_numpy(dtype=float)
        t = part["time_to_all_detected_s"].to_numpy(dtype=float)
        t = t[np.isfinite(t)]
        runs = part["train_seed"].nunique() if "train_seed" in part else 0
        out[(int(cell), str(method))] = Cell(
            len(s), float(s.mean()), _boot(s, f"{family}|{cell}|{method}"),
            float(t.mean()) if t.size else math.nan, max(int(runs), 1))
    return {k: v for k, v in out.items() if k[1] in methods}


def _winner(rows: pd.DataFrame, cell: int, stats: dict[tuple[int, str], Cell],
            methods: list[str], family: str) -> tuple[str, bool] | None:
    """The best method of a cell and whether its lead over the runner-up is significant."""
    here = [(m, stats[(cell, m)]) for m in methods if (cell, m) in stats]
    if not here:
        return None
    here.sort(key=lambda mc: (-mc[1].success,
                              mc[1].time if math.isfinite(mc[1].time) else math.inf))
    best = here[0][0]
    if here[0][1].success == 0.0:
        return NONE, False
    if len(here) == 1:
        return best, False
    second = here[1][0]
    part = rows[rows["cell"] == cell]
    a = _per_episode(part[part["method"] == best])
    b = _per_episode(part[part["method"] == second])
    both = a.index.intersection(b.index)
    diff = (a.loc[both] - b.loc[both]).to_numpy(dtype=float)
    if diff.size < MIN_PAIRS:
        return best, False
    lo, hi = _boot(diff, f"{family}|{cell}|{best}-{second}")
    return best, bool(lo > 0 or hi < 0)


def _cell_label(label: str, width: int = 10) -> str:
    """A method label broken after ``-`` into lines of about ``width`` characters, so that
    a long label stays inside its cell of the winner map."""
    lines, line = [], ""
    for part in label.split("-"):
        piece = part if not line else "-" + part
        if line and len(line) + len(piece) > width:
            lines.append(line + "-")
            line = part
        else:
            line += piece
    return "\n".join([*lines, line])


def _fmt(v: float) -> str:
    """A parameter value for an axis label."""
    return f"{v:g}"


def _grid(rows: pd.DataFrame, axes: list[str]) -> tuple[list[float], list[float],
                                                        dict[int, tuple[int, int]]]:
    """Values of each axis and the (row, column) of every cell."""
    ys = sorted(rows[axes[0]].unique())
    xs = sorted(rows[axes[1]].unique()) if len(axes) > 1 else [math.nan]
    where = {}
    for cell, part in rows.groupby("cell"):
        y = ys.index(part[axes[0]].iloc[0])
        x = xs.index(part[axes[1]].iloc[0]) if len(axes) > 1 else 0
        where[int(cell)] = (y, x)
    return ys, xs, where


def _figure(run: Path, family: str, axes: list[str], grid: tuple, methods: list[str],
            stats: dict[tuple[int, str], Cell], winners: dict[int, tuple[str, bool]]) -> str:
    """The regime map figure: per method success with intervals, and the winner map."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ys, xs, where = grid
    n = len(methods) + 1
    fig, panels = plt.subplots(1, n, figsize=(3.3 * n, 3.4), squeeze=False)
    label_y = axes[0].removeprefix("p_")
    label_x = axes[1].removeprefix("p_") if len(axes) > 1 else ""
    for ax, method in zip(panels[0], methods, strict=False):
        img = np.full((len(ys), len(xs)), np.nan)
        for cell, (y, x) in where.items():
            c = stats.get((cell, method))
            if c is None:
                continue
            img[y, x] = c.success
            ax.text(x, y, f"{c.success:.2f}\n[{c.success_ci[0]:.1f}, {c.success_ci[1]:.1f}]",
                    ha="center", va="center", fontsize=7)
        ax.imshow(img, origin="lower", vmin=0, vmax=1, cmap="viridis", aspect="auto",
                  alpha=0.85)
        ax.set_title(f"{method}: success", fontsize=9)
    colours = plt.get_cmap("tab10")
    win = np.full((len(ys), len(xs)), np.nan)
    ax = panels[0][-1]
    for cell, (y, x) in where.items():
        if cell not in winners:
            continue
        best, sig = winners[cell]
        win[y, x] = methods.index(best) if best in methods else np.nan
        ax.text(x, y, _cell_label(best) + (" *" if sig else ""), ha="center", va="center",
                fontsize=7, fontweight="bold" if sig else "normal")
    ax.imshow(win, origin="lower", cmap=colours, vmin=0, vmax=9, aspect="auto", alpha=0.5)
    ax.set_title("winner (* significant)", fontsize=9)
    for ax in panels[0]:
        ax.set_yticks(range(len(ys)), [_fmt(v) for v in ys])
        ax.set_xticks(range(len(xs)), [_fmt(v) for v in xs] if label_x else [""])
        ax.set_ylabel(label_y)
        ax.set_xlabel(label_x)
    fig.suptitle(f"Regime map: {family}", fontsize=10)
    fig.tight_layout()
    folder = run / "figures"
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"regimes_{family}.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return str(path.relative_to(run))


def _tables(family: str, axes: list[str], grid: tuple, methods: list[str],
            stats: dict[tuple[int, str], Cell], winners: dict[int, tuple[str, bool]]
            ) -> list[str]:
    """Markdown: the winner map and each method's success (interval) and time per cell."""
    ys, xs, where = grid
    at = {v: k for k, v in where.items()}
    label_y = axes[0].removeprefix("p_")
    label_x = axes[1].removeprefix("p_") if len(axes) > 1 else ""
    head = f"| {label_y} \\ {label_x} | " + " | ".join(_fmt(x) if label_x else "all"
                                                       for x in xs) + " |"
    rule = "|---" * (len(xs) + 1) + "|"

    def table(text: Callable[[int], str]) -> list[str]:
        lines = [head, rule]
        for y, yv in enumerate(ys):
            cells = [text(at[(y, x)]) if (y, x) in at else "" for x in range(len(xs))]
            lines.append(f"| {_fmt(yv)} | " + " | ".join(cells) + " |")
        return lines + [""]

    def win(cell: int) -> str:
        if cell not in winners:
            return ""
        best, sig = winners[cell]
        return f"**{best}** *" if sig else best

    out = [f"## Regime map: {family}", "",
           "Winner by mean success (ties: faster to all detected; none: no method "
           "succeeded); **bold *** where the lead "
           "over the runner-up is significant (95 % bootstrap interval of the paired "
           f"difference excludes 0, over at least {MIN_PAIRS} paired episodes):", "",
           *table(win)]
    for method in methods:
        def cell_text(cell: int, m: str = method) -> str:
            c = stats.get((cell, m))
            if c is None:
                return "–"
            t = f", {c.time:.1f} s" if math.isfinite(c.time) else ""
            runs = f", {c.runs} training runs" if c.runs > 1 else ""
            return (f"{c.success:.2f} [{c.success_ci[0]:.2f}, {c.success_ci[1]:.2f}]{t} "
                    f"(n={c.n}{runs})")
        out += [f"{method}: success [95 % interval], time to all detected, episodes:", "",
                *table(cell_text)]
    return out


def sweeps_of(suite: dict) -> dict[str, list[str]]:
    """The swept parameter names of each family entry of a resolved suite, by family name
    (a family file that cannot be read any more is left to the columns' inference)."""
    from toolkit.errors import ScenarioError
    from toolkit.families import load_family

    out = {}
    for entry in suite.get("families", []) or []:
        try:
            fam = load_family(entry["family"])
        except (ScenarioError, KeyError, TypeError):
            continue
        out[fam.name] = list(fam.model.sweep)
    return out


def regime_maps(run: Path, df: pd.DataFrame, methods: list[str], figures: bool = True,
                sweeps: dict[str, list[str]] | None = None) -> list[str]:
    """The markdown sections (with figures) of every swept family in ``df`` (raw rows);
    ``sweeps`` names each family's swept parameters (:func:`sweeps_of`)."""
    if not _has_families(df) or "cell" not in df:
        return []
    out: list[str] = []
    for family in sorted(df["family"].dropna().unique()):
        rows = df[(df["family"] == family) & df["cell"].notna()]
        if rows.empty or rows["cell"].nunique() < 2:
            continue
        axes = _axes(rows, (sweeps or {}).get(family))
        if not axes:
            continue
        present = [m for m in methods if m in set(rows["method"])]
        stats = _cells(rows, present, family)
        grid = _grid(rows, axes)
        winners = {}
        for cell in grid[2]:
            w = _winner(rows, cell, stats, present, family)
            if w is not None:
                winners[cell] = w
        out += _tables(family, axes, grid, present, stats, winners)
        if figures:
            path = _figure(run, family, axes, grid, present, stats, winners)
            out += [f"![regime map {family}]({path})", ""]
    return out
