"""Per-run values and normalised scores of one metric, scenario by scenario.

Runs and their values (missing detection times censored, costs among successful
episodes) come from :mod:`toolkit.eval.stats.runs`.

**Normalisation** (Agarwal et al. 2021 normalise each task's scores between a baseline
and a reference, e.g. random and human play). For scenario ``s`` and metric ``m`` each
run's value ``x`` becomes ``(x - floor) / (ceiling - floor)``, where

- ``ceiling`` is the best method's mean on ``s`` (the highest, or the lowest when lower is
  better: the division then flips the sign, so a higher score is better for every metric);
- ``floor`` is the scripted sweep's mean on ``s`` (rule ``sweep``). Where the sweep did not
  run on ``s`` or is itself the best, ``floor`` is the worst method's mean (rule ``worst``);
- ``success`` is already a rate in [0, 1]: floor 0, ceiling 1, the score is the value
  (rule ``fixed``);
- where every method has the same mean (rule ``constant``) the scenario says nothing about
  the metric: its scores are NaN and it is left out of that metric's aggregates.

So a score of 1 means "as good as the best method's average run", 0 "as good as the sweep's";
scores above 1 or below 0 are runs better than the best average or worse than the floor.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np
import pandas as pd

from toolkit.eval.metrics import DIRECTIONS
from toolkit.eval.stats.runs import run_frame

#: Metrics whose scale is fixed rather than read from the methods: (floor, ceiling).
FIXED_SCALE: dict[str, tuple[float, float]] = {"success": (0.0, 1.0)}

#: The method label used as floor when the results carry no suite.
SWEEP = "sweep"


@dataclass(frozen=True)
class Scale:
    """How one (scenario, metric) was normalised."""

    scenario: str
    metric: str
    rule: str
    """``fixed``, ``sweep``, ``worst`` or ``constant`` (module doc)."""
    floor_method: str
    floor: float
    ceiling_method: str
    ceiling: float

    def score(self, values: np.ndarray) -> np.ndarray:
        """Normalised scores of raw values (NaN under rule ``constant``)."""
        if self.rule == "constant":
            return np.full(np.shape(values), np.nan)
        return (np.asarray(values, dtype=np.float64) - self.floor) / (self.ceiling - self.floor)

    def as_row(self) -> dict[str, object]:
        """The scale as a CSV row."""
        return asdict(self)


def signed(values: np.ndarray, metric: str) -> np.ndarray:
    """Values turned so that higher is better (negated for lower-is-better metrics)."""
    return -values if DIRECTIONS[metric] == "lower" else values


def _scale(scenario: str, metric: str, means: dict[str, float], floor_method: str | None) -> Scale:
    if metric in FIXED_SCALE:
        lo, hi = FIXED_SCALE[metric]
        return Scale(scenario, metric, "fixed", "", lo, "", hi)
    sign = -1.0 if DIRECTIONS[metric] == "lower" else 1.0
    ranked = sorted(means, key=lambda m: -sign * means[m])  # best first, stable
    best, worst = ranked[0], ranked[-1]
    if math.isclose(means[best], means[worst], rel_tol=1e-12, abs_tol=0.0):
        return Scale(scenario, metric, "constant", worst, means[worst], best, means[best])
    floor_ok = floor_method in means and not math.isclose(
        means[floor_method], means[best], rel_tol=1e-12, abs_tol=0.0)
    if floor_ok:
        return Scale(scenario, metric, "sweep", floor_method, means[floor_method], best,
                     means[best])
    return Scale(scenario, metric, "worst", worst, means[worst], best, means[best])


def normalise(
    df: pd.DataFrame, metric: str, floor_method: str | None = SWEEP
) -> tuple[pd.DataFrame, list[Scale]]:
    """Every run's value and normalised score of ``metric``, and the scale per scenario.

    A run is one training run's episodes, its value their mean
    (:func:`toolkit.eval.stats.runs.run_frame`: costs among successful episodes only).
    Returns a frame with columns scenario, method, run, value, episodes, score (runs with
    no value left out) and one :class:`Scale` per scenario. Methods are ranked by their
    mean over their own runs; ``floor_method`` is the sweep's label.
    """
    runs = run_frame(df, metric)
    runs["score"] = np.nan
    scales = []
    for scenario in dict.fromkeys(runs["scenario"]):
        here = runs["scenario"] == scenario
        means = runs[here].groupby("method", sort=False)["value"].mean().to_dict()
        scale = _scale(str(scenario), metric, means, floor_method)
        runs.loc[here, "score"] = scale.score(runs.loc[here, "value"].to_numpy())
        scales.append(scale)
    return runs, scales
