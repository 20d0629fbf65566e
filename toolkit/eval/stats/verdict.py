"""The verdict: per scenario and headline metric, the best method, the runner-up, and
whether the difference between them is significant.

Methods are ranked by their mean over their episodes on the scenario, in the metric's
direction (missing detection times censored as in :mod:`toolkit.eval.stats.scores`, so
"not every target found" ranks below any time); equal means keep the suite's order. The
difference is ``mean(best) - mean(runner-up)`` in the metric's unit (negative for a
lower-is-better metric) with a percentile-bootstrap interval (seeded). When both methods
ran the same seeds the episodes are resampled in pairs (seed ``k`` of one with seed ``k``
of the other: a seed fixes the episode's random draws, start jitter, target reports and
sensor noise, for every method, so the pair shares them), else
each method's episodes are resampled on their own. The difference is *significant* when
its interval excludes zero. Where every episode of both methods has the same value (a
deterministic method on a scenario whose seeds change nothing) the interval is a point:
the verdict says so (``no_spread``).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
import pandas as pd
from scipy import stats

from toolkit.eval.metrics import DIRECTIONS
from toolkit.eval.stats.aggregate import Estimate, keyed_rng
from toolkit.eval.stats.scores import run_values, signed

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
    runner_up: str
    runner_up_mean: float
    runner_up_n: int
    difference: float
    ci_low: float
    ci_high: float
    paired: bool
    significant: bool
    no_spread: bool
    """Every episode of both methods has the same value: the interval is a point, and
    "significant" only says the observed episodes all differ alike."""

    def as_row(self) -> dict[str, object]:
        """The verdict as a CSV row."""
        return asdict(self)


def _mean_difference(x: np.ndarray, y: np.ndarray, axis: int = -1) -> np.ndarray:
    return np.mean(x, axis=axis) - np.mean(y, axis=axis)


def difference_estimate(a: np.ndarray, b: np.ndarray, *, paired: bool, n_boot: int,
                        level: float, rng: np.random.Generator) -> Estimate:
    """``mean(a) - mean(b)`` with its percentile-bootstrap interval.

    ``paired``: ``a[k]`` and ``b[k]`` belong together and are resampled together (needs
    equal lengths). NaN bounds when either side has fewer than two episodes.
    """
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    point = float(a.mean() - b.mean())
    if a.size < 2 or b.size < 2:
        return Estimate(point, np.nan, np.nan)
    res = stats.bootstrap((a, b), _mean_difference, n_resamples=n_boot, vectorized=True,
                          paired=paired, axis=-1, confidence_level=level,
                          method="percentile", rng=rng)
    ci = res.confidence_interval
    return Estimate(point, float(ci.low), float(ci.high))


def _episodes(rows: pd.DataFrame, values: np.ndarray) -> dict[str, pd.Series]:
    """Per method (in order of appearance), its values indexed by seed, NaN dropped."""
    out = {}
    for method in dict.fromkeys(rows["method"]):
        here = (rows["method"] == method).to_numpy()
        series = pd.Series(values[here], index=rows["seed"].to_numpy()[here]).dropna()
        if len(series):
            out[str(method)] = series.sort_index()
    return out


def verdicts(
    df: pd.DataFrame,
    *,
    n_boot: int,
    level: float,
    seed: int,
    metrics: tuple[str, ...] = VERDICT_METRICS,
) -> list[Verdict]:
    """One :class:`Verdict` per (scenario, metric) with at least two methods, sorted by
    scenario then in ``metrics`` order."""
    out = []
    for metric in metrics:
        if metric not in df:  # a results file from before the column existed
            continue
        values = run_values(df, metric)
        for scenario in sorted(df["scenario"].unique()):
            here = (df["scenario"] == scenario).to_numpy()
            eps = _episodes(df[here], values[here])
            if len(eps) < 2:
                continue
            ranked = sorted(eps, key=lambda m: -float(signed(eps[m].to_numpy(), metric).mean()))
            best, runner = eps[ranked[0]], eps[ranked[1]]
            paired = best.index.equals(runner.index) and best.index.is_unique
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
