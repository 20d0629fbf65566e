"""Per-run values and normalised scores of one metric, scenario by scenario.

**Censored times.** ``time_to_all_detected_s`` is empty when an episode did not detect
every target (and ``time_to_first_detection_s`` when it detected none). For the
statistics such an episode counts as the scenario's *censoring time*: the longest episode
of that scenario over every method and seed (``max sim_time_s``; the time limit whenever
some episode ran out of time, as the sweep's always do). "Not found by the end" is thus
worse than any time at which every target was found, and every episode has a value.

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

So a score of 1 means "as good as the best method's average", 0 "as good as the sweep's";
scores above 1 or below 0 are runs better than the best average or worse than the floor.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np
import pandas as pd

from toolkit.eval.metrics import DIRECTIONS

#: Times that are empty when not reached; censored at the scenario's longest episode.
CENSORED_TIMES: tuple[str, ...] = ("time_to_first_detection_s", "time_to_all_detected_s")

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


def censoring_times(df: pd.DataFrame) -> dict[str, float]:
    """Per scenario, the time a missing detection time counts as: its longest episode."""
    return {str(s): float(t) for s, t in df.groupby("scenario")["sim_time_s"].max().items()}


def run_values(df: pd.DataFrame, metric: str) -> np.ndarray:
    """The metric's value for every row of ``df``; missing detection times censored."""
    values = df[metric].to_numpy(dtype=np.float64).copy()
    if metric in CENSORED_TIMES:
        limit = df["scenario"].map(censoring_times(df)).to_numpy(dtype=np.float64)
        missing = np.isnan(values)
        values[missing] = limit[missing]
    return values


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

    Returns a frame with columns scenario, method, seed, value, score (rows in ``df``'s
    order; runs with no value are dropped) and one :class:`Scale` per scenario. Methods
    are ranked by their mean over their own runs; ``floor_method`` is the sweep's label.
    """
    values = run_values(df, metric)
    runs = pd.DataFrame({"scenario": df["scenario"].to_numpy(), "method": df["method"].to_numpy(),
                         "seed": df["seed"].to_numpy(), "value": values})
    runs = runs[~np.isnan(values)].reset_index(drop=True)
    runs["score"] = np.nan
    scales = []
    for scenario in dict.fromkeys(runs["scenario"]):
        here = runs["scenario"] == scenario
        means = runs[here].groupby("method", sort=False)["value"].mean().to_dict()
        scale = _scale(str(scenario), metric, means, floor_method)
        runs.loc[here, "score"] = scale.score(runs.loc[here, "value"].to_numpy())
        scales.append(scale)
    return runs, scales
