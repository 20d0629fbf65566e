"""Training runs, the unit of every statistic over methods.

**A run** is one trained network evaluated on the suite's episode seeds: the episodes of
one (scenario, method, training seed). Its value of a metric is the **mean over its
evaluation episodes** (Agarwal et al. 2021; Gorsane et al. 2022: a run is an independent
training run, and the variability the intervals describe is between runs).

**A method without training** (the sweep, the classical pipeline, a checkpoint the suite
did not train) is **one run per scenario**: the mean over the same episode seeds. Every
such method is a deterministic function of the episode seed, so running it again gives the
same number: it has no run-to-run variability, and its one run is exact for these episodes.
Counting each episode seed as a run instead would (a) mix two units, episode values (0/1
for success) beside the learners' ten-episode means, in one IQM and in one
probability-of-improvement count, and (b) credit the method with a spread that no rerun of
it would show. A learner's runs all share the episode seeds, so what separates them is the
training seed alone; an untrained method's single run then sits at its value in every
bootstrap resample. The intervals are conditional on the fixed episode seeds, for every
method alike.

**Censored times.** ``time_to_all_detected_s`` is empty when an episode did not detect
every target (and ``time_to_first_detection_s`` when it detected none). For the
statistics such an episode counts as the scenario's *censoring time*: the longest episode
of that scenario over every method and seed (``max sim_time_s``; the time limit whenever
some episode ran out of time, as the sweep's always do). "Not found by the end" is thus
worse than any time at which every target was found, and every episode has a value.

**Comparable costs.** ``energy_J`` and ``time_to_all_detected_s`` are costs of getting the
job done: a UAV that crashes at take-off spends little energy. They are compared **among
successful episodes only** (:data:`COST_METRICS`): an episode that did not succeed has no
cost value, a run's cost is the mean over its successful episodes, and a run (and a method)
without a successful episode has none, so it can never be ranked best on a cost. Read a
cost beside the success rate: a method that succeeds only on the easier episode seeds is
averaged over those.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

#: The results column naming a row's training run (empty: not trained in the suite).
TRAIN_SEED = "train_seed"

#: The ``run`` of a method without training: its one run per scenario.
UNTRAINED = -1

#: Times that are empty when not reached; censored at the scenario's longest episode.
CENSORED_TIMES: tuple[str, ...] = ("time_to_first_detection_s", "time_to_all_detected_s")

#: Costs compared among successful episodes only (module doc).
COST_METRICS: tuple[str, ...] = ("energy_J", "time_to_all_detected_s")


def with_train_seeds(df: pd.DataFrame, suite: dict) -> pd.DataFrame:
    """``df`` with a ``train_seed`` column: kept where present, else (a results file from
    before the column) each trained entry's one seed from the suite, NaN for the others."""
    if TRAIN_SEED in df:
        return df
    seeds = {}
    for entry in suite.get("methods", []):
        train = entry.get("train")
        seeds[str(entry.get("label") or entry["name"])] = (
            float(train.get("seed", 0)) if train else np.nan)
    out = df.copy()
    out[TRAIN_SEED] = out["method"].map(lambda m: seeds.get(str(m), np.nan)).astype(float)
    return out


def run_ids(df: pd.DataFrame) -> np.ndarray:
    """Each row's run within its (scenario, method): the training seed, or
    :data:`UNTRAINED`."""
    if TRAIN_SEED not in df:
        return np.full(len(df), UNTRAINED, dtype=np.int64)
    seeds = pd.to_numeric(df[TRAIN_SEED], errors="coerce").to_numpy(dtype=np.float64)
    return np.where(np.isnan(seeds), UNTRAINED, seeds).astype(np.int64)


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


def episode_values(df: pd.DataFrame, metric: str) -> np.ndarray:
    """The metric's value in every episode as the statistics use it: missing detection
    times censored (:func:`run_values`), and a cost
    (:data:`COST_METRICS`) NaN in every episode that did not succeed."""
    values = run_values(df, metric)
    if metric in COST_METRICS and "success" in df:
        values = np.where(df["success"].to_numpy(dtype=np.float64) == 1.0, values, np.nan)
    return values


def run_frame(df: pd.DataFrame, metric: str) -> pd.DataFrame:
    """One row per run with a value: scenario, method, run, value (the mean over the run's
    episodes that have one), episodes (how many), in order of first appearance in ``df``."""
    frame = pd.DataFrame({
        "scenario": df["scenario"].astype(str).to_numpy(),
        "method": df["method"].astype(str).to_numpy(),
        "run": run_ids(df),
        "v": episode_values(df, metric),
    })
    grouped = frame.groupby(["scenario", "method", "run"], sort=False)["v"]
    out = pd.DataFrame({"value": grouped.mean(), "episodes": grouped.count()}).reset_index()
    return out[out["episodes"] > 0].reset_index(drop=True)


def runs_per_method(df: pd.DataFrame) -> pd.DataFrame:
    """Per (method, scenario): how many runs and whether the method was trained."""
    frame = pd.DataFrame({"scenario": df["scenario"].astype(str).to_numpy(),
                          "method": df["method"].astype(str).to_numpy(), "run": run_ids(df)})
    grouped = frame.groupby(["method", "scenario"], sort=False)["run"]
    return pd.DataFrame({"runs": grouped.nunique(),
                         "trained": grouped.max() != UNTRAINED}).reset_index()
