"""Aggregate statistics over scenarios with stratified-bootstrap intervals.

The estimators of Agarwal et al. 2021 ("Deep Reinforcement Learning at the Edge of the
Statistical Precipice", NeurIPS), which the marl-eval protocol of Gorsane et al. 2022
("Towards a Standardised Performance Evaluation Protocol for Cooperative MARL", NeurIPS)
adopts, written on :func:`scipy.stats.bootstrap`:

A run is one training run (:mod:`toolkit.eval.stats.runs`), its score the mean over its
evaluation episodes.

- **IQM**, the interquartile mean: the mean of the middle 50 % of all runs' scores pooled
  over scenarios (``scipy.stats.trim_mean(x, 0.25)``: ``floor(n/4)`` runs cut at each end,
  as ``rliable`` does).
- **Probability of improvement** ``P(X > Y)``: for each scenario the Mann-Whitney
  statistic ``U / (n_x n_y)``, the fraction of run pairs (one of X, one of Y) where X's
  score is higher, ties counted half; then the mean over the scenarios both methods ran.
- **Performance profile** ``F(τ)``: for each scenario the fraction of runs whose score
  exceeds ``τ``; then the mean over scenarios.

Intervals are **stratified** percentile-bootstrap intervals: each resample keeps every
scenario and redraws that scenario's runs with replacement, independently per scenario
(and per method). That is exactly what ``scipy.stats.bootstrap`` does when it is given
one sample per scenario with ``paired=False``: it resamples each sample on its own, then
calls the statistic on all of them (``vectorized=True``: every sample arrives with the
resamples on a leading axis and the runs on the last, ``axis=-1``). The input is a list
of strata, one 1-D array of run scores per scenario; every function here is pure. A
stratum of one run is held fixed (it resamples to itself), so a method without training
(one run per scenario) has no interval of its own, and a comparison with it gets its
interval from the other method's runs alone.
"""

from __future__ import annotations

import zlib
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from scipy import stats

Strata = Sequence[np.ndarray]
"""One 1-D array of run scores per scenario."""


@dataclass(frozen=True)
class Estimate:
    """A point estimate and its interval (NaN bounds when the interval cannot be formed)."""

    value: float
    low: float
    high: float

    def excludes_zero(self) -> bool:
        """True when the interval lies strictly above or strictly below zero."""
        return bool(self.low > 0.0 or self.high < 0.0)


def keyed_rng(seed: int, *names: str) -> np.random.Generator:
    """A generator for one estimate, fixed by the seed and the estimate's names alone."""
    return np.random.default_rng([seed, zlib.crc32("|".join(names).encode())])


def iqm(scores: np.ndarray, axis: int | None = None) -> np.ndarray | float:
    """Interquartile mean: the 25 %-trimmed mean (``floor(n/4)`` cut at each end)."""
    return stats.trim_mean(scores, 0.25, axis=axis)


def _pooled(strata: Strata, axis: int) -> np.ndarray:
    return np.concatenate([np.asarray(s, dtype=np.float64) for s in strata], axis=axis)


def pooled_iqm(*strata: np.ndarray, axis: int = -1) -> np.ndarray:
    """IQM of every run of every stratum pooled (the statistic the bootstrap calls)."""
    return iqm(_pooled(strata, axis), axis=axis)


def pooled_mean(*strata: np.ndarray, axis: int = -1) -> np.ndarray:
    """Mean of every run of every stratum pooled."""
    return np.mean(_pooled(strata, axis), axis=axis)


def _pair_win_rate(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """``U / (n_x n_y)`` along the last axis: P(x > y) with ties counted half."""
    xa, ya = x[..., :, None], y[..., None, :]
    return np.mean(xa > ya, axis=(-2, -1)) + 0.5 * np.mean(xa == ya, axis=(-2, -1))


def probability_of_improvement(x_strata: Strata, y_strata: Strata) -> float:
    """P(X > Y): the mean over scenarios of the Mann-Whitney win rate of X's runs over Y's.

    ``x_strata[i]`` and ``y_strata[i]`` are the two methods' runs on the same scenario.
    """
    if len(x_strata) != len(y_strata) or not x_strata:
        raise ValueError("x and y need the same, non-zero number of scenarios")
    rates = [_pair_win_rate(np.asarray(x, float), np.asarray(y, float))
             for x, y in zip(x_strata, y_strata, strict=True)]
    return float(np.mean(rates))


def performance_profile(strata: Strata, taus: np.ndarray) -> np.ndarray:
    """``F(τ)`` for each ``τ``: the mean over scenarios of the fraction of runs with score > τ."""
    taus = np.asarray(taus, dtype=np.float64)
    return np.mean([np.mean(np.asarray(s, float)[None, :] > taus[:, None], axis=-1)
                    for s in strata], axis=0)


def _profile_statistic(taus: np.ndarray) -> Callable[..., np.ndarray]:
    """The vectorised profile statistic for the bootstrap: resamples on the last axis out."""

    def statistic(*strata: np.ndarray, axis: int = -1) -> np.ndarray:
        fracs = [np.mean(s[..., None, :] > taus[:, None], axis=-1) for s in strata]
        mean = np.mean(fracs, axis=0)  # (T,) or (B, T)
        return mean.T if mean.ndim == 2 else mean

    return statistic


def _with_fixed(arrays: list[np.ndarray], free: list[int],
                statistic: Callable[..., np.ndarray]) -> Callable[..., np.ndarray]:
    """``statistic`` of every stratum, called with the resampled ``free`` strata only: the
    one-run strata are put back unchanged (a sample of one resamples to itself)."""

    def on_free(*samples: np.ndarray, axis: int = -1) -> np.ndarray:
        lead = samples[0].shape[:-1]
        full = [np.broadcast_to(a, (*lead, a.size)) for a in arrays]
        for i, sample in zip(free, samples, strict=True):
            full[i] = sample
        return statistic(*full, axis=axis)

    return on_free


def stratified_interval(
    strata: Strata,
    statistic: Callable[..., np.ndarray],
    *,
    n_boot: int,
    level: float,
    rng: np.random.Generator,
) -> tuple[np.ndarray, np.ndarray]:
    """Percentile interval of ``statistic(*strata)``, resampling runs within each stratum.

    ``statistic`` takes one array per stratum and ``axis`` (vectorised, as
    :func:`scipy.stats.bootstrap` calls it). A stratum of one run (a method without
    training, or one training seed) resamples to itself, so it stays fixed while the others
    are redrawn; NaN bounds when every stratum has one run: there is no spread between runs
    to say anything about.
    """
    if not strata:
        raise ValueError("no strata")
    arrays = [np.asarray(s, dtype=np.float64) for s in strata]
    free = [i for i, a in enumerate(arrays) if a.size >= 2]
    if not free:
        point = np.asarray(statistic(*arrays, axis=-1))
        nan = np.full(point.shape, np.nan)
        return nan, nan.copy()
    res = stats.bootstrap(
        tuple(arrays[i] for i in free),
        _with_fixed(arrays, free, statistic),
        n_resamples=n_boot,
        vectorized=True,
        paired=False,
        axis=-1,
        confidence_level=level,
        method="percentile",
        rng=rng,
    )
    return np.asarray(res.confidence_interval.low), np.asarray(res.confidence_interval.high)


def _estimate(strata: Strata, statistic: Callable[..., np.ndarray], n_boot: int, level: float,
              rng: np.random.Generator) -> Estimate:
    point = float(statistic(*[np.asarray(s, float) for s in strata], axis=-1))
    lo, hi = stratified_interval(strata, statistic, n_boot=n_boot, level=level, rng=rng)
    return Estimate(point, float(lo), float(hi))


def iqm_estimate(strata: Strata, *, n_boot: int, level: float,
                 rng: np.random.Generator) -> Estimate:
    """IQM of the pooled runs with its stratified-bootstrap interval."""
    return _estimate(strata, pooled_iqm, n_boot, level, rng)


def mean_estimate(strata: Strata, *, n_boot: int, level: float,
                  rng: np.random.Generator) -> Estimate:
    """Mean of the pooled runs with its stratified-bootstrap interval."""
    return _estimate(strata, pooled_mean, n_boot, level, rng)


def poi_estimate(x_strata: Strata, y_strata: Strata, *, n_boot: int, level: float,
                 rng: np.random.Generator) -> Estimate:
    """P(X > Y) with a stratified-bootstrap interval (X's and Y's runs redrawn apart)."""
    m = len(x_strata)
    if m != len(y_strata) or m == 0:
        raise ValueError("x and y need the same, non-zero number of scenarios")

    def statistic(*samples: np.ndarray, axis: int = -1) -> np.ndarray:
        rates = [_pair_win_rate(samples[i], samples[m + i]) for i in range(m)]
        return np.mean(rates, axis=0)

    return _estimate([*x_strata, *y_strata], statistic, n_boot, level, rng)


def profile_estimate(strata: Strata, taus: np.ndarray, *, n_boot: int, level: float,
                     rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``F(τ)`` on the grid ``taus`` and its pointwise stratified-bootstrap band."""
    taus = np.asarray(taus, dtype=np.float64)
    point = performance_profile(strata, taus)
    lo, hi = stratified_interval(strata, _profile_statistic(taus), n_boot=n_boot, level=level,
                                 rng=rng)
    return point, lo, hi
