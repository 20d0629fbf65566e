"""Sample-efficiency curves: greedy evaluation success against training progress, over seeds.

Every training run writes ``eval.csv`` (one row per greedy evaluation during training) in
its folder, ``DIR/train/LABEL/SCENARIO/`` or, for a ``seeds`` list,
``DIR/train/LABEL/SCENARIO/seedK/``; ``trained.json`` there names its training seed. The
curve of one (learner, scenario) is, at each evaluation point, the **IQM over training
seeds** of the evaluation success with a 95 % percentile-bootstrap interval over seeds
(marl-eval's sample-efficiency plot, Gorsane et al. 2022). The x axis is environment steps
where ``eval.csv`` has an ``env_steps`` column, else training episodes. Runs evaluated at
different points are interpolated onto a common grid (linear, within the range every run
covers).

The aggregate curve of a learner pools its scenarios against training episodes (every
scenario of a suite trains for the same episode budget, whose steps differ): at each point
the IQM of all runs' success pooled over scenarios with a stratified bootstrap (runs
redrawn within each scenario), as :mod:`toolkit.eval.stats.aggregate` does for the final
scores. With one seed a curve has no interval.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from toolkit.eval.stats.aggregate import iqm_estimate, keyed_rng

#: A training run's evaluation file.
EVAL_FILE = "eval.csv"

#: The evaluation column drawn.
CURVE_METRIC = "eval_success"

#: Points of an interpolated grid.
GRID_POINTS = 21

#: The ``scenario`` of an aggregate curve.
ALL = "ALL"


@dataclass(frozen=True)
class EvalRun:
    """One training run's evaluations: learner label (its folder), scenario, seed, table."""

    label: str
    scenario: str
    seed: int
    table: pd.DataFrame

    @property
    def steps_axis(self) -> str:
        """The x column: ``env_steps`` where recorded, else ``episode``."""
        return "env_steps" if "env_steps" in self.table else "episode"


def _seed_of(folder: Path) -> int:
    try:
        return int(json.loads((folder / "trained.json").read_text())["train"]["seed"])
    except (OSError, ValueError, KeyError, TypeError):
        name = folder.name
        return int(name.removeprefix("seed")) if name.startswith("seed") and name[4:].isdigit() \
            else 0


def eval_runs(run_dir: Path) -> list[EvalRun]:
    """Every training run with an ``eval.csv`` under ``run_dir/train``, sorted."""
    base = Path(run_dir) / "train"
    if not base.is_dir():
        return []
    out = []
    for path in sorted(base.glob(f"*/*/{EVAL_FILE}")) + sorted(base.glob(f"*/*/seed*/{EVAL_FILE}")):
        folder = path.parent
        nested = folder.name.startswith("seed") and folder.parent.parent.parent == base
        label, scenario = ((folder.parent.parent.name, folder.parent.name) if nested
                           else (folder.parent.name, folder.name))
        table = pd.read_csv(path)
        if table.empty or CURVE_METRIC not in table or "episode" not in table:
            continue
        out.append(EvalRun(label, scenario, _seed_of(folder), table))
    return sorted(out, key=lambda r: (r.label, r.scenario, r.seed))


def _on_grid(runs: list[EvalRun], axis: str) -> tuple[np.ndarray, np.ndarray]:
    """(x, values[run, point]): the runs' own points when they all share them, else a
    linear grid over the range every run covers."""
    xs = [r.table[axis].to_numpy(dtype=np.float64) for r in runs]
    ys = [r.table[CURVE_METRIC].to_numpy(dtype=np.float64) for r in runs]
    if all(x.shape == xs[0].shape and np.array_equal(x, xs[0]) for x in xs):
        return xs[0], np.vstack(ys)
    lo, hi = max(x.min() for x in xs), min(x.max() for x in xs)
    grid = np.linspace(lo, hi, GRID_POINTS) if hi > lo else np.array([lo])
    return grid, np.vstack([np.interp(grid, x, y) for x, y in zip(xs, ys, strict=True)])


def _records(scenario: str, label: str, axis: str, x: np.ndarray,
             strata: list[np.ndarray], n_boot: int, level: float, seed: int) -> list[dict]:
    """One record per point: IQM of the strata's values there and its interval."""
    out = []
    for j, xj in enumerate(x):
        at = [s[:, j] for s in strata]
        est = iqm_estimate(at, n_boot=n_boot, level=level,
                           rng=keyed_rng(seed, "efficiency", scenario, label, str(j)))
        out.append({"scenario": scenario, "method": label, "axis": axis, "x": float(xj),
                    "iqm": est.value, "ci_low": est.low, "ci_high": est.high,
                    "runs": int(sum(s.shape[0] for s in strata))})
    return out


def efficiency_frame(runs: list[EvalRun], *, n_boot: int, level: float,
                     seed: int) -> pd.DataFrame:
    """Columns scenario (or ``ALL``), method, axis, x, iqm, ci_low, ci_high, runs: every
    learner's curve per scenario and its aggregate over scenarios (module doc)."""
    records: list[dict] = []
    by: dict[tuple[str, str], list[EvalRun]] = {}
    for r in runs:
        by.setdefault((r.label, r.scenario), []).append(r)
    for label in dict.fromkeys(r.label for r in runs):
        scenarios = sorted(s for (lab, s) in by if lab == label)
        for scenario in scenarios:
            group = by[(label, scenario)]
            axis = "env_steps" if all(r.steps_axis == "env_steps" for r in group) else "episode"
            x, values = _on_grid(group, axis)
            records += _records(scenario, label, axis, x, [values], n_boot, level, seed)
        if len(scenarios) > 1:
            grids = [_on_grid(by[(label, s)], "episode") for s in scenarios]
            x = grids[0][0]
            if all(g[0].shape == x.shape and np.array_equal(g[0], x) for g in grids):
                strata = [g[1] for g in grids]
            else:
                x = np.linspace(max(g[0].min() for g in grids), min(g[0].max() for g in grids),
                                GRID_POINTS)
                strata = [np.vstack([np.interp(x, g[0], row) for row in g[1]]) for g in grids]
            records += _records(ALL, label, "episode", x, strata, n_boot, level, seed)
    return pd.DataFrame.from_records(records, columns=[
        "scenario", "method", "axis", "x", "iqm", "ci_low", "ci_high", "runs"])
