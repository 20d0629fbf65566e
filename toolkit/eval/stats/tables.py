"""The tables of the statistics section: aggregates, probability of improvement, profiles.

Every estimate draws its resamples from a generator keyed by the report seed and the
estimate's names (:func:`~toolkit.eval.stats.aggregate.keyed_rng`), so the same results
give the same numbers, and one estimate does not depend on which others are computed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from toolkit.eval.stats.aggregate import (
    iqm_estimate,
    keyed_rng,
    mean_estimate,
    poi_estimate,
    profile_estimate,
)
from toolkit.eval.stats.runs import run_frame
from toolkit.eval.stats.scores import SWEEP, Scale, normalise, signed
from toolkit.eval.stats.verdict import VERDICT_METRICS

#: Metrics aggregated over scenarios: the verdict's, and the env's team return.
AGGREGATE_METRICS: tuple[str, ...] = (*VERDICT_METRICS, "team_return")

#: Points of the τ grid of a performance profile.
N_TAU = 121


def headline_statistic(metric: str) -> str:
    """The aggregate the report shows: the IQM, for every metric (a run's success is a rate
    over its episodes, not 0/1); ``aggregate.csv`` has the mean too."""
    return "iqm"


@dataclass(frozen=True)
class MetricScores:
    """One metric's normalised runs (scenario, method, run, value, episodes, score) and
    scales."""

    metric: str
    runs: pd.DataFrame
    scales: list[Scale]

    def strata(self, method: str) -> list[np.ndarray]:
        """The method's scores, one array per scenario it ran (constant scenarios left out)."""
        part = self.runs[(self.runs["method"] == method) & self.runs["score"].notna()]
        return [g["score"].to_numpy() for _, g in part.groupby("scenario", sort=True)]


def score_all(df: pd.DataFrame, floor_method: str | None = SWEEP,
              metrics: tuple[str, ...] = AGGREGATE_METRICS) -> dict[str, MetricScores]:
    """Normalised scores of every aggregated metric present in ``df``."""
    return {m: MetricScores(m, *normalise(df, m, floor_method)) for m in metrics if m in df}


def aggregate_frame(scores: dict[str, MetricScores], methods: list[str], *, n_boot: int,
                    level: float, seed: int) -> pd.DataFrame:
    """Per (metric, method): IQM and mean of the normalised scores with stratified intervals.

    Columns: metric, method, statistic (``iqm`` or ``mean``), value, ci_low, ci_high,
    scenarios (how many strata), runs.
    """
    records = []
    for metric, ms in scores.items():
        for method in methods:
            strata = ms.strata(method)
            if not strata:
                continue
            for name, fn in (("iqm", iqm_estimate), ("mean", mean_estimate)):
                est = fn(strata, n_boot=n_boot, level=level,
                         rng=keyed_rng(seed, name, metric, method))
                records.append({
                    "metric": metric, "method": method, "statistic": name, "value": est.value,
                    "ci_low": est.low, "ci_high": est.high, "scenarios": len(strata),
                    "runs": int(sum(s.size for s in strata)),
                })
    return pd.DataFrame.from_records(records)


def _signed_strata(df: pd.DataFrame, metric: str) -> dict[str, dict[str, np.ndarray]]:
    """``[method][scenario]``: direction-signed run values."""
    runs = run_frame(df, metric)
    runs["v"] = signed(runs["value"].to_numpy(dtype=np.float64), metric)
    out: dict[str, dict[str, np.ndarray]] = {}
    for (method, scenario), g in runs.groupby(["method", "scenario"], sort=True):
        out.setdefault(str(method), {})[str(scenario)] = g["v"].to_numpy()
    return out


def poi_frame(df: pd.DataFrame, methods: list[str], *, n_boot: int, level: float, seed: int,
              metrics: tuple[str, ...] = AGGREGATE_METRICS) -> pd.DataFrame:
    """P(X > Y) for every ordered pair of methods and metric, over their common scenarios.

    Computed on the direction-signed values: a per-scenario normalisation is increasing,
    so it leaves every comparison, and so P(X > Y), unchanged. Columns: metric, method
    (X), other (Y), scenarios, p, ci_low, ci_high. ``P(Y > X) = 1 - P(X > Y)`` with the
    interval mirrored (ties count half either way), so each pair is resampled once.
    """
    records = []
    for metric in metrics:
        if metric not in df:
            continue
        by = _signed_strata(df, metric)
        for i, x in enumerate(methods):
            for y in methods[i + 1:]:
                common = sorted(set(by.get(x, {})) & set(by.get(y, {})))
                if not common:
                    continue
                est = poi_estimate([by[x][s] for s in common], [by[y][s] for s in common],
                                   n_boot=n_boot, level=level,
                                   rng=keyed_rng(seed, "poi", metric, x, y))
                base = {"metric": metric, "scenarios": len(common)}
                records.append({**base, "method": x, "other": y, "p": est.value,
                                "ci_low": est.low, "ci_high": est.high})
                records.append({**base, "method": y, "other": x, "p": 1.0 - est.value,
                                "ci_low": 1.0 - est.high, "ci_high": 1.0 - est.low})
    return pd.DataFrame.from_records(records)


@dataclass(frozen=True)
class Profile:
    """One metric's performance profiles: ``fraction[method]`` (and bands) over ``taus``."""

    metric: str
    taus: np.ndarray
    fraction: dict[str, np.ndarray]
    low: dict[str, np.ndarray]
    high: dict[str, np.ndarray]


#: The widest τ range drawn: scores far outside [0, 1] still count, off the axis.
TAU_LIMITS = (-1.0, 2.0)


def tau_grid(scores: np.ndarray, n: int = N_TAU) -> np.ndarray:
    """τ from the lowest to the highest score, always spanning [0, 1] (floor to ceiling)
    and at most :data:`TAU_LIMITS`."""
    finite = scores[np.isfinite(scores)]
    lo = min(0.0, float(finite.min())) if finite.size else 0.0
    hi = max(1.0, float(finite.max())) if finite.size else 1.0
    return np.linspace(max(lo, TAU_LIMITS[0]), min(hi, TAU_LIMITS[1]), n)


def profiles(scores: dict[str, MetricScores], methods: list[str], *, n_boot: int, level: float,
             seed: int) -> list[Profile]:
    """Performance profiles with pointwise stratified bands, of every scored metric."""
    out = []
    for metric, ms in scores.items():
        taus = tau_grid(ms.runs["score"].to_numpy(dtype=np.float64))
        frac, low, high = {}, {}, {}
        for method in methods:
            strata = ms.strata(method)
            if not strata:
                continue
            frac[method], low[method], high[method] = profile_estimate(
                strata, taus, n_boot=n_boot, level=level,
                rng=keyed_rng(seed, "profile", metric, method))
        if frac:
            out.append(Profile(metric, taus, frac, low, high))
    return out
