"""Runs, normalised scores and the verdict on small tables worked out by hand: a run is a
training run, the verdict pairs runs by training seed, and a cost counts successes only."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from toolkit.eval.report import summarize
from toolkit.eval.stats.aggregate import keyed_rng
from toolkit.eval.stats.runs import UNTRAINED, episode_values, run_frame, run_values
from toolkit.eval.stats.scores import normalise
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


def _runs_table(rows: list[tuple]) -> pd.DataFrame:
    """(scenario, method, train_seed, seed, energy_J, time_to_all_detected_s, success,
    sim_time_s); train_seed NaN for a method without training."""
    cols = ["scenario", "method", "train_seed", "seed", "energy_J", "time_to_all_detected_s",
            "success", "sim_time_s"]
    return pd.DataFrame.from_records(rows, columns=cols)


NAN = math.nan
#: The sweep never succeeds; classical and x are "trained" on seeds 0 and 1, two episodes
#: each; x's run 1 fails cheaply on episode 0 (2 J), which no cost may count.
RUNS = _runs_table([
    ("a", "sweep", NAN, 0, 10.0, NAN, 0, 40.0), ("a", "sweep", NAN, 1, 10.0, NAN, 0, 40.0),
    ("a", "classical", 0, 0, 4.0, 10.0, 1, 12.0), ("a", "classical", 0, 1, 6.0, 20.0, 1, 22.0),
    ("a", "classical", 1, 0, 6.0, 20.0, 1, 22.0), ("a", "classical", 1, 1, 8.0, 30.0, 1, 32.0),
    ("a", "x", 0, 0, 8.0, NAN, 0, 5.0), ("a", "x", 0, 1, 8.0, 30.0, 1, 31.0),
    ("a", "x", 1, 0, 2.0, NAN, 0, 3.0), ("a", "x", 1, 1, 9.0, 35.0, 1, 36.0),
])


def test_a_run_is_a_training_run_and_its_value_the_mean_over_its_episodes():
    success = run_frame(RUNS, "success")
    assert success[["method", "run", "value", "episodes"]].values.tolist() == [
        ["sweep", UNTRAINED, 0.0, 2], ["classical", 0, 1.0, 2], ["classical", 1, 1.0, 2],
        ["x", 0, 0.5, 2], ["x", 1, 0.5, 2]]
    # costs among successful episodes only: the sweep has none, x's failures do not count
    energy = run_frame(RUNS, "energy_J")
    assert energy[["method", "run", "value", "episodes"]].values.tolist() == [
        ["classical", 0, 5.0, 2], ["classical", 1, 7.0, 2], ["x", 0, 8.0, 1], ["x", 1, 9.0, 1]]
    assert episode_values(RUNS, "energy_J")[8] != episode_values(RUNS, "energy_J")[8]  # NaN


def test_sweep_floor_best_ceiling_flipped_for_lower_is_better():
    exposed = TABLE.assign(threat_exposure_s=[10.0, 10.0, 4.0, 6.0, 8.0, 8.0])
    runs, (scale,) = normalise(exposed, "threat_exposure_s")
    # no training: one run per method, its mean: sweep 10, classical 5, x 8; floor the
    # sweep, ceiling classical; lower is better, so (v - 10) / (5 - 10)
    assert (scale.rule, scale.floor, scale.ceiling) == ("sweep", 10.0, 5.0)
    assert runs["score"].tolist() == pytest.approx([0.0, 1.0, 0.4])
    # time to all detected is a cost: the sweep never succeeded, so the floor is the worst
    # method with a value, x (its one success, 30 s); classical's mean 15 the ceiling
    runs, (scale,) = normalise(TABLE, "time_to_all_detected_s")
    assert (scale.rule, scale.floor_method, scale.floor, scale.ceiling) == (
        "worst", "x", 30.0, 15.0)
    assert runs["score"].tolist() == pytest.approx([1.0, 0.0])
    # energy: the sweep never succeeded, so it has no energy and the floor is the worst
    # run mean, x's 8.5; classical's runs 5 and 7 around its ceiling 6
    runs, (scale,) = normalise(RUNS, "energy_J")
    assert (scale.rule, scale.floor_method, scale.floor) == ("worst", "x", 8.5)
    assert (scale.ceiling_method, scale.ceiling) == ("classical", 6.0)
    assert runs["score"].tolist() == pytest.approx([1.4, 0.6, 0.2, -0.2])


def test_success_keeps_its_rate():
    runs, (scale,) = normalise(RUNS, "success")
    assert scale.rule == "fixed" and (scale.floor, scale.ceiling) == (0.0, 1.0)
    assert runs["score"].tolist() == [0.0, 1.0, 1.0, 0.5, 0.5]


def test_worst_floor_when_the_sweep_is_best_or_absent_and_constant_left_out():
    best_sweep = TABLE.assign(threat_exposure_s=[1.0, 1.0, 4.0, 6.0, 8.0, 8.0])
    runs, (scale,) = normalise(best_sweep, "threat_exposure_s")
    # sweep best (mean 1): floor is the worst mean (x, 8); (v - 8) / (1 - 8)
    assert (scale.rule, scale.floor_method, scale.ceiling_method) == ("worst", "x", "sweep")
    assert runs["score"].tolist() == pytest.approx([1, 3 / 7, 0])  # classical mean 5
    no_sweep = best_sweep[best_sweep["method"] != "sweep"]
    _, (scale,) = normalise(no_sweep, "threat_exposure_s")
    assert (scale.rule, scale.floor_method, scale.floor) == ("worst", "x", 8.0)
    same = TABLE.assign(energy_J=[3.0, 5.0, 3.0, 5.0, 2.0, 4.0])  # every successful mean 4
    runs, (scale,) = normalise(same, "energy_J")
    assert scale.rule == "constant" and runs["score"].isna().all()


def test_paired_difference_uses_the_pairing():
    base = np.array([0.0, 100.0, 7.0, 50.0, 3.0, 80.0])
    rng = keyed_rng(0, "d")
    paired = difference_estimate(base + 1.0, base, paired=True, n_boot=2000, level=0.95, rng=rng)
    assert (paired.value, paired.low, paired.high) == pytest.approx((1.0, 1.0, 1.0))
    apart = difference_estimate(base + 1.0, base, paired=False, n_boot=2000, level=0.95, rng=rng)
    assert apart.value == pytest.approx(1.0) and apart.low < 0 < apart.high


def test_verdict_pairs_runs_by_training_seed():
    found = {v.metric: v for v in verdicts(RUNS, n_boot=2000, level=0.95, seed=0)}
    energy = found["energy_J"]
    assert (energy.best, energy.runner_up) == ("classical", "x") and energy.paired
    assert (energy.best_n, energy.runner_up_n) == (2, 2)
    # per-seed differences 5 - 8 and 7 - 9: the paired resamples' means are -3, -2.5, -2
    assert energy.difference == pytest.approx(-2.5)
    assert (energy.ci_low, energy.ci_high) == pytest.approx((-3.0, -2.0))
    assert energy.significant and not energy.no_spread
    success = found["success"]
    assert (success.best, success.runner_up, success.difference) == ("classical", "x", 0.5)
    assert success.paired and success.no_spread and success.significant
    # the same values with x on other seeds: no pairing, runs redrawn apart
    other = RUNS.assign(train_seed=RUNS["train_seed"].where(RUNS["method"] != "x", 7.0))
    apart = {v.metric: v for v in verdicts(other, n_boot=2000, level=0.95, seed=0)}
    assert not apart["energy_J"].paired


def test_pairing_by_seed_removes_the_seed_effect():
    # seed k shifts both learners alike (a hard and an easy draw): paired, the difference
    # is exactly 1 on every seed; apart, the seed effect swamps it
    base = [0.0, 100.0, 7.0, 50.0]
    rows = [("a", m, k, 0, b + d, 1.0, 1, 9.0) for m, d in (("p", 1.0), ("q", 0.0))
            for k, b in enumerate(base)]
    v = next(v for v in verdicts(_runs_table(rows), n_boot=2000, level=0.95, seed=0)
             if v.metric == "energy_J")
    assert v.best == "q" and v.paired and (v.ci_low, v.ci_high) == pytest.approx((-1.0, -1.0))
    shuffled = _runs_table([(s, m, (k + 1) % 4 if m == "p" else k, *rest)
                            for s, m, k, *rest in rows])
    w = next(v for v in verdicts(shuffled, n_boot=2000, level=0.95, seed=0)
             if v.metric == "energy_J")
    assert w.paired and w.ci_low < -1.0 < w.ci_high and not w.significant


def test_a_method_with_no_success_cannot_win_a_cost():
    # "crash" spends 1 J and fails every episode; classical spends 50 J and succeeds
    rows = [("a", "crash", NAN, k, 1.0, NAN, 0, 2.0) for k in range(3)]
    rows += [("a", "classical", NAN, k, 50.0, 20.0, 1, 21.0) for k in range(3)]
    rows += [("a", "vdn", k, 0, 60.0 + k, 25.0, 1, 26.0) for k in range(3)]
    df = _runs_table(rows)
    found = {v.metric: v for v in verdicts(df, n_boot=500, level=0.95, seed=0)}
    for metric in ("energy_J", "time_to_all_detected_s"):
        assert found[metric].best == "classical" and found[metric].runner_up == "vdn"
    # classical's one run stays fixed; vdn's runs 60, 61, 62 give the interval
    energy = found["energy_J"]
    assert energy.difference == pytest.approx(-11.0)
    assert (energy.ci_low, energy.ci_high) == pytest.approx((-12.0, -10.0))
    assert found["success"].best != "crash"
    summary = summarize(df).set_index(["scenario", "method", "metric"])
    assert not summary.loc[("a", "crash", "energy_J"), "best"]
    assert summary.loc[("a", "classical", "energy_J"), "best"]
    assert summary.loc[("a", "crash", "energy_J"), "k"] == 0
    # with no success anywhere, nobody wins energy
    only = {v.metric for v in verdicts(df[df["method"] == "crash"].assign(
        method=["crash", "crash2", "crash2"]), n_boot=200, level=0.95, seed=0)}
    assert "energy_J" not in only


def test_one_run_on_each_side_has_no_interval():
    df = _table([
        ("a", "p", 0, 2.0, 1.0, 1, 9.0), ("a", "p", 1, 2.0, 1.0, 1, 9.0),
        ("a", "q", 0, 3.0, 1.0, 1, 9.0), ("a", "q", 1, 3.0, 1.0, 1, 9.0),
    ])
    found = {v.metric: v for v in verdicts(df, n_boot=500, level=0.95, seed=0)}
    e = found["energy_J"]
    assert e.best == "p" and (e.best_n, e.runner_up_n) == (1, 1) and not e.paired
    assert math.isnan(e.ci_low) and not e.significant
    s = found["success"]
    assert s.difference == 0.0 and s.best == "p"  # a tie keeps the order
