"""Normalised scores and the verdict on small tables worked out by hand."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from toolkit.eval.stats.aggregate import keyed_rng
from toolkit.eval.stats.scores import normalise, run_values
from toolkit.eval.stats.verdict import difference_estimate, verdicts


def _table(rows: list[tuple]) -> pd.DataFrame:
    """(scenario, method, seed, energy_J, time_to_all_detected_s, success, sim_time_s)."""
    cols = ["scenario", "method", "seed", "energy_J", "time_to_all_detected_s", "success",
            "sim_time_s"]
    return pd.DataFrame.from_records(rows, columns=cols)


TABLE = _table([
    ("a", "sweep", 0, 10.0, math.nan, 0, 40.0),
    ("a", "sweep", 1, 10.0, math.nan, 0, 40.0),
    ("a", "classical", 0, 4.0, 10.0, 1, 12.0),
    ("a", "classical", 1, 6.0, 20.0, 1, 22.0),
    ("a", "x", 0, 8.0, math.nan, 0, 5.0),
    ("a", "x", 1, 8.0, 30.0, 1, 31.0),
])


def test_missing_times_count_as_the_longest_episode():
    values = run_values(TABLE, "time_to_all_detected_s")
    assert values.tolist() == [40.0, 40.0, 10.0, 20.0, 40.0, 30.0]
    assert run_values(TABLE, "energy_J").tolist() == TABLE["energy_J"].tolist()


def test_sweep_floor_best_ceiling_flipped_for_lower_is_better():
    runs, (scale,) = normalise(TABLE, "energy_J")
    # floor: sweep mean 10; ceiling: the best mean, classical's 5; lower is better
    assert (scale.rule, scale.floor_method, scale.floor) == ("sweep", "sweep", 10.0)
    assert (scale.ceiling_method, scale.ceiling) == ("classical", 5.0)
    # (x - 10) / (5 - 10): 4 J -> 1.2, 6 J -> 0.8, 8 J -> 0.4, the sweep 0
    assert runs["score"].tolist() == pytest.approx([0.0, 0.0, 1.2, 0.8, 0.4, 0.4])
    # time: censored sweep mean 40, classical 15 the ceiling; x = (40, 30) -> 0, 0.4
    runs, (scale,) = normalise(TABLE, "time_to_all_detected_s")
    assert (scale.floor, scale.ceiling) == (40.0, 15.0)
    assert runs["score"].tolist() == pytest.approx([0, 0, 1.2, 0.8, 0.0, 0.4])


def test_success_keeps_its_rate():
    runs, (scale,) = normalise(TABLE, "success")
    assert scale.rule == "fixed" and (scale.floor, scale.ceiling) == (0.0, 1.0)
    assert runs["score"].tolist() == TABLE["success"].astype(float).tolist()


def test_worst_floor_when_the_sweep_is_best_or_absent_and_constant_left_out():
    best_sweep = TABLE.assign(energy_J=[1.0, 1.0, 4.0, 6.0, 8.0, 8.0])
    runs, (scale,) = normalise(best_sweep, "energy_J")
    # sweep best (mean 1): floor is the worst mean (x, 8); (v - 8) / (1 - 8)
    assert (scale.rule, scale.floor_method, scale.ceiling_method) == ("worst", "x", "sweep")
    assert runs["score"].tolist() == pytest.approx([1, 1, 4 / 7, 2 / 7, 0, 0])
    no_sweep = TABLE[TABLE["method"] != "sweep"]
    _, (scale,) = normalise(no_sweep, "energy_J")
    assert (scale.rule, scale.floor_method, scale.floor) == ("worst", "x", 8.0)
    same = TABLE.assign(energy_J=[3.0, 5.0, 4.0, 4.0, 2.0, 6.0])  # every mean 4
    runs, (scale,) = normalise(same, "energy_J")
    assert scale.rule == "constant" and runs["score"].isna().all()


def test_paired_difference_uses_the_pairing():
    base = np.array([0.0, 100.0, 7.0, 50.0, 3.0, 80.0])
    rng = keyed_rng(0, "d")
    paired = difference_estimate(base + 1.0, base, paired=True, n_boot=2000, level=0.95, rng=rng)
    assert (paired.value, paired.low, paired.high) == pytest.approx((1.0, 1.0, 1.0))
    apart = difference_estimate(base + 1.0, base, paired=False, n_boot=2000, level=0.95, rng=rng)
    assert apart.value == pytest.approx(1.0) and apart.low < 0 < apart.high


def test_verdict_names_best_runner_up_and_significance():
    found = {v.metric: v for v in verdicts(TABLE, n_boot=2000, level=0.95, seed=0)}
    energy = found["energy_J"]
    assert (energy.best, energy.runner_up) == ("classical", "x")
    assert energy.difference == pytest.approx(5.0 - 8.0) and energy.paired
    # per-seed differences -4 and -2: the paired interval is [-4, -2], zero excluded
    assert (energy.ci_low, energy.ci_high) == pytest.approx((-4.0, -2.0))
    assert energy.significant and not energy.no_spread
    success = found["success"]
    # classical 1, 1 vs x 0, 1: differences 1 and 0 -> interval [0, 1] touches zero
    assert (success.best, success.runner_up) == ("classical", "x")
    assert (success.ci_low, success.ci_high) == (0.0, 1.0) and not success.significant
    time = found["time_to_all_detected_s"]  # censored: x 35, sweep 40
    assert (time.best, time.best_mean, time.runner_up, time.runner_up_mean) == (
        "classical", 15.0, "x", 35.0)


def test_verdict_tie_and_no_spread_and_unpaired_seeds():
    df = _table([
        ("a", "p", 0, 2.0, 1.0, 1, 9.0), ("a", "p", 1, 2.0, 1.0, 1, 9.0),
        ("a", "q", 0, 3.0, 1.0, 1, 9.0), ("a", "q", 1, 3.0, 1.0, 1, 9.0),
        ("b", "p", 0, 2.0, 1.0, 1, 9.0), ("b", "q", 5, 2.0, 1.0, 1, 9.0),
        ("b", "q", 6, 2.0, 1.0, 1, 9.0),
    ])
    found = {(v.scenario, v.metric): v for v in verdicts(df, n_boot=500, level=0.95, seed=0)}
    e = found[("a", "energy_J")]
    assert e.best == "p" and e.no_spread and e.significant  # 2 J every time vs 3 J
    s = found[("a", "success")]
    assert s.difference == 0.0 and s.best == "p" and not s.significant  # a tie
    b = found[("b", "energy_J")]
    assert not b.paired and math.isnan(b.ci_low) and not b.significant  # p ran one episode
