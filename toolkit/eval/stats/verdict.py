"""The verdict: per scenario and headline metric, the best method, the runner-up, and
whether the difference between them is significant, over training runs.

The unit is a run (:mod:`toolkit.eval.stats.runs`): a trained network's mean over the
suite's episode seeds, or the one run of a method without training. Methods are ranked by
their mean over runs on the scenario, in the metric's direction (missing detection times
censored, so "not every target found" ranks below any time; costs among successful
episodes only, so a method that never succeeded has no cost and cannot be best on it);
equal means keep the suite's order. The difference is ``mean(best) - mean(runner-up)`` in
the metric's unit (negative for a lower-is-better metric) with a percentile-bootstrap
interval over runs (seeded). When both methods were trained on the same training seeds,
the runs are **paired by training seed** (run ``k`` of one with run ``k`` of the other) and
resampled in pairs; else each method's runs are resampled on their own, and a method with
one run (no training, or one seed) stays at its value, so the interval comes from the other
method's runs alone. The difference is *significant* when its interval excludes zero; with
one run on each side there is no interval (``n/a``). Where every run of both methods has
the same value the interval is a point: the verdict says so (``no_spread``).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
import pandas as pd
from scipy import stats

from toolkit.eval.metrics import DIRECTIONS
from toolkit.eval.stats.aggregate import Estimate, keyed_rng
from toolkit.eval.stats.runs import UNTRAINED, run_frame
from toolkit.eval.stats.scores import signed

#: The metrics the verdict judges.
VERDICT_METRICS: tuple[str, ...] = (
    "success",
    "time_to_all_detected_s",
    "energy_J",
    "threat_exposure_s",
)


@dataclass(frozen=True)
class Verdict:
    """Best and runner-up on one (scenario, metric), and their difference."""

    scenario: str
    metric: str
    direction: str
    best: str
    best_mean: float
    best_n: int
    """The best method's runs."""
    runner_up: str
    runner_up_mean: float
    runner_up_n: int
    """The runner-up's runs."""
    difference: float
    ci_low: float
    ci_high: float
    paired: bool
    significant: bool
    no_spread: bool
    """Every run of both methods has the same value: the interval is a point, and
    "significant" only says the observed runs all differ alike."""

    def as_row(self) -> dict[str, object]:
        """The verdict as a CSV row."""
        return asdict(self)


def _mean_difference(x: np.ndarray, y: np.ndarray, axis: int = -1) -> np.ndarray:
    return np.mean(x, axis=axis) - np.mean(y, axis=axis)


def _mean_of(x: np.ndarray, axis: int = -1) -> np.ndarray:
    return np.mean(x, axis=axis)


def difference_estimate(a: np.ndarray, b: np.ndarray, *, paired: bool, n_boot: int,
                        level: float, rng: np.random.Generator) -> Estimate:
    """``mean(a) - mean(b)`` with its percentile-bootstrap interval.

    ``paired``: ``a[k]`` and ``b[k]`` belong together and are resampled together (needs
    equal lengths). Unpaired, a side of one value stays fixed and the other is resampled;
    NaN bounds when both sides have one value.
    """
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    point = float(a.mean() - b.mean())
    common = dict(n_resamples=n_boot, vectorized=True, axis=-1, confidence_level=level,
                  method="percentile", rng=rng)
    if paired and a.size >= 2:
        res = stats.bootstrap((a, b), _mean_difference, paired=True, **common)
    elif a.size >= 2 and b.size >= 2:
        res = stats.bootstrap((a, b), _mean_difference, paired=False, **common)
    elif a.size >= 2 or b.size >= 2:
        free, fixed, sign = (a, float(b[0]), 1.0) if a.size >= 2 else (b, float(a[0]), -1.0)
        res = stats.bootstrap((free,), _mean_of, **common)
        lo, hi = sorted((sign * (res.confidence_interval.low - fixed),
                         sign * (res.confidence_interval.high - fixed)))
        return Estimate(point, float(lo), float(hi))
    else:
        return Estimate(point, np.nan, np.nan)
    ci = res.confidence_interval
    return Estimate(point, float(ci.low), float(ci.high))


def _runs(frame: pd.DataFrame) -> dict[str, pd.Series]:
    """Per method (in order of appearance), its run values indexed by run."""
    return {str(method): pd.Series(g["value"].to_numpy(), index=g["run"].to_numpy()).sort_index()
            for method, g in frame.groupby("method", sort=False)}


def pairs_by_seed(a: pd.Series, b: pd.Series) -> bool:
    """Whether two methods' runs pair by training seed: both trained, on the same seeds,
    two or more of them."""
    return (len(a) >= 2 and a.index.equals(b.index) and a.index.is_unique
            and UNTRAINED not in a.index)


def verdicts(
    df: pd.DataFrame,
    *,
    n_boot: int,
    level: float,
    seed: int,
    metrics: tuple[str, ...] = VERDICT_METRICS,
) -> list[Verdict]:
    """One :class:`Verdict` per (scenario, metric) with at least two methods that have a
    value there, sorted by scenario then in ``metrics`` order."""
    out = []
    for metric in metrics:
        if metric not in df:  # a results file from before the column existed
            continue
        runs = run_frame(df, metric)
        for scenario in sorted(runs["scenario"].unique()):
            found = _runs(runs[runs["scenario"] == scenario])
            if len(found) < 2:
                continue
            ranked = sorted(found,
                            key=lambda m: -float(signed(found[m].to_numpy(), metric).mean()))
            best, runner = found[ranked[0]], found[ranked[1]]
            paired = pairs_by_seed(best, runner)
            est = difference_estimate(
                best.to_numpy(), runner.to_numpy(), paired=paired, n_boot=n_boot, level=level,
                rng=keyed_rng(seed, "verdict", str(scenario), metric),
            )
            out.append(Verdict(
                scenario=str(scenario), metric=metric, direction=DIRECTIONS[metric],
                best=ranked[0], best_mean=float(best.mean()), best_n=len(best),
                runner_up=ranked[1], runner_up_mean=float(runner.mean()),
                runner_up_n=len(runner), difference=est.value, ci_low=est.low,
                ci_high=est.high, paired=paired, significant=est.excludes_zero(),
                no_spread=bool(np.ptp(best.to_numpy()) == 0 and np.ptp(runner.to_numpy()) == 0),
            ))
    out.sort(key=lambda v: (v.scenario, metrics.index(v.metric)))
    return out
