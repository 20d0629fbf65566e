"""The marl-eval export against marl-eval's documented raw-data layout.

The layout, quoted from the README of instadeepai/marl-eval ("Usage", "Data Structure for
Raw Experiment data"):

    {
        "environment_name" : {
            "task_name" : {
                "algorithm_name": {
                    "run_1": {
                        "step_1" : {
                            "step_count": <int>,
                            "metric_1": [<number_evaluation_episodes>],
                            "metric_2": [<number_evaluation_episodes>],
                        }
                        ...
                        "absolute_metrics": {
                            "metric_1": [<number_evaluation_episodes>*10],
                            "metric_2": [<number_evaluation_episodes>*10]
                        }
                    }
                    ...

"We do not require an independent run to explicitly be named run, users may also name a
run using the value of a particular seed" (its ``JsonLogger`` writes ``seed_<seed>`` and
``step_<k>``); "the values logged for each relevant metric for a given logging step should
be a list"; "it is required that all data contain the same number of data points"; and its
``DiagnoseData.check_metric`` requires the same metrics in every step and in
``absolute_metrics`` (``step_count`` and ``elapsed_time`` aside). marl-eval lower-cases
every key it reads (``lower_case_dictionary_keys``).
"""

from __future__ import annotations

import json
import math
import shutil
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from toolkit.errors import ConfigError
from toolkit.eval.report import write_report
from toolkit.eval.results import read_results
from toolkit.eval.stats.efficiency import EvalRun
from toolkit.eval.stats.marl_eval import exported_metrics, to_marl_eval, to_marl_eval_curves

DATA = Path(__file__).parent / "data"


@pytest.fixture
def frame() -> pd.DataFrame:
    return pd.DataFrame.from_records(read_results(DATA / "results.csv"))


def _strict(text: str) -> dict:
    def no_constant(name: str) -> None:
        raise AssertionError(f"non-JSON constant {name}")

    return json.loads(text, parse_constant=no_constant)


def _trained(frame: pd.DataFrame) -> pd.DataFrame:
    """The fixture with classical as if trained on seeds 0 and 1 (run 1: 10 J more)."""
    seeds = np.where(frame["method"] == "classical", 0.0, np.nan)
    one = frame.assign(train_seed=seeds)
    two = one[one["method"] == "classical"].assign(train_seed=1.0,
                                                   energy_J=lambda d: d["energy_J"] + 10.0)
    return pd.concat([one, two], ignore_index=True)


def test_layout_keys_nesting_and_types(frame, tmp_path):
    shutil.copy(DATA / "results.csv", tmp_path / "results.csv")
    write_report(tmp_path, figures=False)
    assert _strict((tmp_path / "marl_eval.json").read_text()) == to_marl_eval(frame)
    df = _trained(frame)
    data = _strict(json.dumps(to_marl_eval(df), allow_nan=False))
    assert list(data) == ["recon"]
    tasks = data["recon"]
    assert sorted(tasks) == ["alpha", "beta"]
    metrics = {m.lower() for m in exported_metrics(df)}
    for task, algorithms in tasks.items():
        assert sorted(algorithms) == ["classical", "sweep"]
        # a run is a training run: classical's two seeds, the untrained sweep's one run
        assert sorted(algorithms["classical"]) == ["seed_0", "seed_1"]
        assert sorted(algorithms["sweep"]) == ["run_0"]
        for algorithm, runs in algorithms.items():
            for run, steps in runs.items():
                # one logging step, then the absolute metrics, last
                assert list(steps) == ["step_0", "absolute_metrics"]
                step, absolute = steps["step_0"], steps["absolute_metrics"]
                assert set(step) - {"step_count"} == set(absolute) == metrics
                train = np.nan if run == "run_0" else float(run.removeprefix("seed_"))
                rows = df[(df["scenario"] == task) & (df["method"] == algorithm)
                          & (df["train_seed"].fillna(-1) == (-1 if run == "run_0" else train))]
                rows = rows.sort_values("seed")
                assert step["step_count"] == int(rows["steps"].sum())
                for name, values in absolute.items():
                    assert isinstance(values, list) and len(values) == 3  # the episode seeds
                    assert all(math.isfinite(v) for v in values)
                    assert step[name] == values
                assert absolute["energy_j"] == rows["energy_J"].tolist()
                assert absolute["success"] == rows["success"].tolist()
                assert all(k == k.lower() for k in (task, algorithm, run, *absolute))


def test_curves_export_one_step_per_evaluation_and_the_final_success(frame):
    df = _trained(frame)
    table = pd.DataFrame({"episode": [100, 200], "eval_success": [0.25, 0.5]})
    curves = [EvalRun("classical", "alpha", k, table.assign(env_steps=[900 + k, 1800]))
              for k in (0, 1)]
    data = to_marl_eval_curves(df, curves)["recon"]
    run = data["alpha"]["classical"]["seed_1"]
    assert list(run) == ["step_0", "step_1", "absolute_metrics"]
    assert run["step_0"] == {"step_count": 901, "success": [0.25]}
    assert run["absolute_metrics"] == {"success": df[
        (df["scenario"] == "alpha") & (df["train_seed"] == 1)]["success"].tolist()}
    assert sorted(data) == ["alpha"] and sorted(data["alpha"]) == ["classical"]


def test_every_run_has_every_metric_and_times_are_censored(frame):
    data = to_marl_eval(frame)["recon"]
    counts = {len(runs) for algos in data.values() for runs in algos.values()}
    assert counts == {1}  # one run per untrained method and scenario
    names = {tuple(sorted(run["absolute_metrics"])) for algos in data.values()
             for runs in algos.values() for run in runs.values()}
    assert len(names) == 1
    # beta's sweep never found both targets: its time counts as beta's longest episode
    times = data["beta"]["sweep"]["run_0"]["absolute_metrics"]["time_to_all_detected_s"]
    assert times == [40.0, 40.0, 40.0]
    assert data["alpha"]["sweep"]["run_0"]["absolute_metrics"]["time_to_all_detected_s"][1] \
        == 30.0
    # descriptive columns are not metrics
    assert "steps" not in names.pop() and "targets_total" not in exported_metrics(frame)


def test_a_metric_missing_from_an_episode_is_left_out_and_case_clashes_refused(frame):
    frame.loc[0, "min_separation_m"] = math.nan  # e.g. a one-UAV scenario
    assert "min_separation_m" not in exported_metrics(frame)
    assert "min_separation_m" in exported_metrics(frame.iloc[1:])
    frame.loc[frame.index[-1], "method"] = "Sweep"
    with pytest.raises(ConfigError, match="differ only in case"):
        to_marl_eval(frame)
