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

import pandas as pd
import pytest

from toolkit.errors import ConfigError
from toolkit.eval.report import write_report
from toolkit.eval.results import read_results
from toolkit.eval.stats.marl_eval import exported_metrics, to_marl_eval

DATA = Path(__file__).parent / "data"


@pytest.fixture
def frame() -> pd.DataFrame:
    return pd.DataFrame.from_records(read_results(DATA / "results.csv"))


def _strict(text: str) -> dict:
    def no_constant(name: str) -> None:
        raise AssertionError(f"non-JSON constant {name}")

    return json.loads(text, parse_constant=no_constant)


def test_layout_keys_nesting_and_types(frame, tmp_path):
    shutil.copy(DATA / "results.csv", tmp_path / "results.csv")
    write_report(tmp_path, figures=False)
    data = _strict((tmp_path / "marl_eval.json").read_text())
    assert list(data) == ["recon"]
    tasks = data["recon"]
    assert sorted(tasks) == ["alpha", "beta"]
    metrics = {m.lower() for m in exported_metrics(frame)}
    for task, algorithms in tasks.items():
        assert sorted(algorithms) == ["classical", "sweep"]
        for algorithm, runs in algorithms.items():
            assert sorted(runs) == ["seed_0", "seed_1", "seed_2"]
            for run, steps in runs.items():
                # one logging step, then the absolute metrics, last
                assert list(steps) == ["step_0", "absolute_metrics"]
                step, absolute = steps["step_0"], steps["absolute_metrics"]
                assert isinstance(step["step_count"], int)
                assert set(step) - {"step_count"} == set(absolute) == metrics
                for name, values in absolute.items():
                    assert isinstance(values, list) and len(values) == 1
                    assert isinstance(values[0], int | float) and math.isfinite(values[0])
                    assert step[name] == values
                # the values are the episode's
                row = frame[(frame["scenario"] == task) & (frame["method"] == algorithm)
                            & (frame["seed"] == int(run.removeprefix("seed_")))].iloc[0]
                assert step["step_count"] == row["steps"]
                assert absolute["energy_j"] == [row["energy_J"]]
                assert absolute["success"] == [row["success"]]
                assert all(k == k.lower() for k in (task, algorithm, run, *absolute))


def test_every_run_has_every_metric_and_times_are_censored(frame):
    data = to_marl_eval(frame)["recon"]
    counts = {len(runs) for algos in data.values() for runs in algos.values()}
    assert counts == {3}  # the same number of runs everywhere
    names = {tuple(sorted(run["absolute_metrics"])) for algos in data.values()
             for runs in algos.values() for run in runs.values()}
    assert len(names) == 1
    # beta's sweep never found both targets: its time counts as beta's longest episode
    assert data["beta"]["sweep"]["seed_0"]["absolute_metrics"]["time_to_all_detected_s"] == [40.0]
    assert data["alpha"]["sweep"]["seed_1"]["absolute_metrics"]["time_to_all_detected_s"] == [30.0]
    # descriptive columns are not metrics
    assert "steps" not in names.pop() and "targets_total" not in exported_metrics(frame)


def test_a_metric_missing_from_an_episode_is_left_out_and_case_clashes_refused(frame):
    frame.loc[0, "min_separation_m"] = math.nan  # e.g. a one-UAV scenario
    assert "min_separation_m" not in exported_metrics(frame)
    assert "min_separation_m" in exported_metrics(frame.iloc[1:])
    frame.loc[frame.index[-1], "method"] = "Sweep"
    with pytest.raises(ConfigError, match="differ only in case"):
        to_marl_eval(frame)
