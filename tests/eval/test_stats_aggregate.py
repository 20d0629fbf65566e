"""Aggregates over scenarios (Agarwal et al. 2021) against hand-computed values, against
the analytic spread of a stratified mean and against the brute-force bootstrap over runs."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from scipy import stats

from toolkit.eval.stats.aggregate import (
    iqm,
    iqm_estimate,
    keyed_rng,
    mean_estimate,
    performance_profile,
    poi_estimate,
    pooled_iqm,
    pooled_mean,
    probability_of_improvement,
    profile_estimate,
    stratified_interval,
)

BOOT = {"n_boot": 2000, "level": 0.95}


def test_iqm_of_known_arrays():
    # 8 values: 2 cut at each end, mean of 3, 4, 5, 6
    assert iqm(np.arange(1.0, 9.0)) == pytest.approx(4.5)
    # 5 values: floor(5/4) = 1 cut at each end; the outlier is gone
    assert iqm(np.array([0.0, 1.0, 2.0, 3.0, 100.0])) == pytest.approx(2.0)
    # pooled over strata: the same as the IQM of the concatenation
    assert pooled_iqm(np.array([1.0, 2, 3, 4]), np.array([5.0, 6, 7, 8])) == pytest.approx(4.5)
    # vectorised: one IQM per row
    rows = np.array([[1.0, 2, 3, 4, 5, 6, 7, 8], [8.0, 7, 6, 5, 4, 3, 2, 100]])
    # (second row sorted: 2 3 [4 5 6 7] 8 100)
    assert np.allclose(pooled_iqm(rows[:, :4], rows[:, 4:]), [4.5, 5.5])


def test_probability_of_improvement_by_hand():
    # X = [1, 2, 3] vs Y = [2, 2]: of 6 pairs X wins 2 (3 > 2 twice), ties 2 (2 = 2)
    assert probability_of_improvement([np.array([1.0, 2, 3])], [np.array([2.0, 2])]) == 0.5
    # X = [3, 4] vs Y = [1, 3, 5]: wins 3 > 1, 4 > 1, 4 > 3; tie 3 = 3 -> (3 + 0.5) / 6
    x2, y2 = np.array([3.0, 4]), np.array([1.0, 3, 5])
    assert probability_of_improvement([x2], [y2]) == pytest.approx(7 / 12)
    # the Mann-Whitney U statistic of scipy, divided by n_x n_y
    u = stats.mannwhitneyu(x2, y2).statistic
    assert u / (x2.size * y2.size) == pytest.approx(7 / 12)
    # over two scenarios: the mean of the two
    both = probability_of_improvement([np.array([1.0, 2, 3]), x2], [np.array([2.0, 2]), y2])
    assert both == pytest.approx((0.5 + 7 / 12) / 2)
    # P(X > Y) + P(Y > X) = 1
    assert probability_of_improvement([y2], [x2]) == pytest.approx(5 / 12)


def test_performance_profile_at_given_taus():
    a = np.array([0.0, 0.5, 1.0, 1.5])
    b = np.array([0.0, 0.0])
    taus = np.array([-0.5, 0.25, 1.0, 2.0])
    assert np.allclose(performance_profile([a], taus), [1.0, 0.75, 0.25, 0.0])
    # the mean over scenarios of each scenario's fraction (b: 1, 0, 0, 0)
    assert np.allclose(performance_profile([a, b], taus), [1.0, 0.375, 0.125, 0.0])


def test_interval_contains_the_estimate_and_shrinks_with_more_data():
    rng = np.random.default_rng(3)
    widths = []
    for n in (10, 200):
        strata = [rng.normal(0.0, 1.0, n), rng.normal(2.0, 1.0, n)]
        for fn in (iqm_estimate, mean_estimate):
            est = fn(strata, **BOOT, rng=keyed_rng(0, "t", str(n)))
            assert est.low <= est.value <= est.high
        widths.append(est.high - est.low)
    assert widths[1] < 0.4 * widths[0]  # ~ 1/sqrt(20) in theory


def test_resampling_is_stratified():
    # each scenario constant: resampling within a scenario changes nothing, so a
    # stratified interval of the pooled mean is a point (an unstratified one would not be)
    zeros, ones = np.zeros(4), np.ones(4)
    est = mean_estimate([zeros, ones], **BOOT, rng=keyed_rng(0, "s"))
    assert (est.value, est.low, est.high) == (0.5, 0.5, 0.5)
    # with spread: the 95 % half-width is 1.96 times the stratified standard error
    # sqrt(sum_s (n_s/N)^2 var_s / n_s), not the pooled one, whose between-scenario part
    # (means 0 and 10) would make it five times as wide
    rng = np.random.default_rng(1)
    strata = [rng.normal(0.0, 1.0, 200), rng.normal(10.0, 1.0, 200)]
    est = mean_estimate(strata, n_boot=4000, level=0.95, rng=keyed_rng(0, "w"))
    se = np.sqrt(sum((s.size / 400) ** 2 * s.var() / s.size for s in strata))
    assert (est.high - est.low) / 2 == pytest.approx(1.96 * se, rel=0.1)
    pooled_se = np.concatenate(strata).std() / np.sqrt(400)
    assert pooled_se > 4 * se


def test_poi_interval_known_cases():
    x = [np.array([5.0, 6, 7]), np.array([1.0, 2])]
    y = [np.array([1.0, 2, 3]), np.array([0.0, 0.5])]
    est = poi_estimate(x, y, **BOOT, rng=keyed_rng(0, "p"))
    assert (est.value, est.low, est.high) == (1.0, 1.0, 1.0)  # X beats Y in every pair
    # overlapping samples: the estimate lies in its interval, which lies in [0, 1]
    rng = np.random.default_rng(2)
    x = [rng.normal(0.3, 1, 20), rng.normal(0.3, 1, 20)]
    y = [rng.normal(0.0, 1, 20), rng.normal(0.0, 1, 20)]
    est = poi_estimate(x, y, **BOOT, rng=keyed_rng(0, "q"))
    assert 0.0 <= est.low <= est.value <= est.high <= 1.0
    assert est.value == pytest.approx(probability_of_improvement(x, y))


def test_profile_band_brackets_the_profile():
    rng = np.random.default_rng(4)
    strata = [rng.uniform(0, 1, 30), rng.uniform(0.5, 1.5, 30)]
    taus = np.linspace(-0.5, 2.0, 26)
    point, lo, hi = profile_estimate(strata, taus, **BOOT, rng=keyed_rng(0, "f"))
    assert point.shape == lo.shape == hi.shape == taus.shape
    assert np.all(lo <= point + 1e-12) and np.all(point <= hi + 1e-12)
    assert point[0] == 1.0 and point[-1] == 0.0 and hi[-1] == 0.0
    assert np.all(np.diff(point) <= 0)  # a survival function


def test_a_seed_fixes_the_interval():
    rng = np.random.default_rng(5)
    strata = [rng.normal(size=12), rng.normal(size=9)]
    a = iqm_estimate(strata, **BOOT, rng=keyed_rng(7, "iqm", "m"))
    b = iqm_estimate(strata, **BOOT, rng=keyed_rng(7, "iqm", "m"))
    c = iqm_estimate(strata, **BOOT, rng=keyed_rng(8, "iqm", "m"))
    assert a == b
    assert (a.low, a.high) != (c.low, c.high)


def _exact_bootstrap(strata, statistic) -> np.ndarray:
    """The statistic on every equally likely stratified resample (brute force)."""
    per = [list(itertools.product(s, repeat=len(s))) for s in strata]
    return np.array([float(statistic(*[np.array(r) for r in pick], axis=-1))
                     for pick in itertools.product(*per)])


@pytest.mark.parametrize("statistic", [pooled_mean, pooled_iqm])
def test_stratified_interval_is_the_exact_bootstrap_quantile_with_a_run_seen_once(statistic):
    # three scenarios: 3 runs, 2 runs and 1 run (a method without training); the one-run
    # stratum resamples to itself. Every one of the 27 * 4 resamples is equally likely:
    # the percentile interval must be the exact distribution's 2.5 % and 97.5 % quantiles.
    strata = [np.array([0.0, 0.3, 1.0]), np.array([0.2, 0.9]), np.array([0.5])]
    exact = _exact_bootstrap(strata, statistic)
    lo, hi = stratified_interval(strata, statistic, n_boot=20000, level=0.95,
                                 rng=keyed_rng(0, "exact"))
    want = np.quantile(exact, [0.025, 0.975], method="inverted_cdf")
    for q, got, target in ((0.025, lo, want[0]), (0.975, hi, want[1])):
        # the quantile sits on a wide step of the exact CDF, far from Monte Carlo noise
        below, at = np.mean(exact < target - 1e-12), np.mean(exact <= target + 1e-12)
        assert below < q - 0.002 and at > q + 0.002
        assert float(got) == pytest.approx(target, abs=1e-9)


def test_a_method_seen_once_per_scenario_has_no_interval_and_stays_fixed():
    # every stratum one run: no spread between runs, no interval
    lo, hi = stratified_interval([np.array([1.0]), np.array([2.0])], pooled_iqm, **BOOT,
                                 rng=keyed_rng(0, "one"))
    assert np.isnan(lo) and np.isnan(hi)
    est = mean_estimate([np.array([1.0]), np.array([2.0])], **BOOT, rng=keyed_rng(0, "o"))
    assert est.value == 1.5 and np.isnan(est.low) and not est.excludes_zero()
    # a one-run method against a learner's runs: P(X > Y) is the share of X's runs above
    # Y's value, and its interval comes from X's runs alone (resamples of [0.2, 0.6, 0.9]
    # above 0.5: 0, 1/3, 2/3 or 1 of them)
    est = poi_estimate([np.array([0.2, 0.6, 0.9])], [np.array([0.5])], n_boot=20000,
                       level=0.95, rng=keyed_rng(0, "poi1"))
    assert est.value == pytest.approx(2 / 3) and (est.low, est.high) == (0.0, 1.0)
