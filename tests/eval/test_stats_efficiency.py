"""Sample-efficiency curves from the training runs' ``eval.csv``: IQM over seeds at each
evaluation, intervals over seeds, runs on other step grids interpolated, and the pooled
curve over scenarios."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from toolkit.eval.stats.aggregate import iqm
from toolkit.eval.stats.efficiency import ALL, efficiency_frame, eval_runs

BOOT = {"n_boot": 2000, "level": 0.95, "seed": 0}


def _run(base: Path, parts: str, seed: int, table: dict) -> None:
    folder = base / "train" / parts
    folder.mkdir(parents=True)
    pd.DataFrame(table).to_csv(folder / "eval.csv", index=False)
    (folder / "trained.json").write_text(json.dumps({"train": {"seed": seed}}))


def test_curves_per_scenario_and_pooled(tmp_path):
    success = {0: [0.1, 0.4], 1: [0.5, 0.6], 2: [0.9, 1.0], 3: [0.3, 0.3]}
    for k, values in success.items():
        _run(tmp_path, f"vdn/alpha/seed{k}", k, {"episode": [100, 200], "eval_success": values})
        _run(tmp_path, f"vdn/beta/seed{k}", k, {"episode": [100, 200],
                                                "eval_success": [v / 2 for v in values]})
    _run(tmp_path, "qmix/alpha", 7, {"episode": [100, 200], "eval_success": [0.2, 0.8]})
    runs = eval_runs(tmp_path)
    assert [(r.label, r.scenario, r.seed) for r in runs][:5] == [
        ("qmix", "alpha", 7), ("vdn", "alpha", 0), ("vdn", "alpha", 1), ("vdn", "alpha", 2),
        ("vdn", "alpha", 3)]
    curves = efficiency_frame(runs, **BOOT).set_index(["scenario", "method", "x"])
    # four seeds: IQM cuts one at each end, the mean of the middle two
    at = curves.loc[("alpha", "vdn", 100.0)]
    assert at["iqm"] == pytest.approx(0.4) and at["runs"] == 4 and at["axis"] == "episode"
    assert 0.1 <= at["ci_low"] <= at["iqm"] <= at["ci_high"] <= 0.9
    assert curves.loc[("alpha", "vdn", 200.0), "iqm"] == pytest.approx(0.5)
    # one seed: its value, no interval
    one = curves.loc[("alpha", "qmix", 200.0)]
    assert one["iqm"] == 0.8 and math.isnan(one["ci_low"])
    # pooled over alpha and beta: the IQM of all eight runs at each point
    pooled = curves.loc[(ALL, "vdn", 100.0)]
    eight = np.array([0.1, 0.5, 0.9, 0.3, 0.05, 0.25, 0.45, 0.15])
    assert pooled["iqm"] == pytest.approx(iqm(eight)) and pooled["runs"] == 8
    assert (ALL, "qmix", 100.0) not in curves.index  # one scenario: nothing to pool


def test_env_steps_axis_and_runs_on_other_grids_interpolated(tmp_path):
    _run(tmp_path, "vdn/alpha/seed0", 0, {"episode": [1, 2], "env_steps": [0, 100],
                                          "eval_success": [0.0, 1.0]})
    _run(tmp_path, "vdn/alpha/seed1", 1, {"episode": [1, 2], "env_steps": [0, 200],
                                          "eval_success": [0.0, 1.0]})
    curves = efficiency_frame(eval_runs(tmp_path), **BOOT)
    assert set(curves["axis"]) == {"env_steps"}
    # the common range is [0, 100]: at 50 steps seed 0 reads 0.5 and seed 1 0.25
    mid = curves[np.isclose(curves["x"], 50.0)].iloc[0]
    assert mid["iqm"] == pytest.approx(0.375)
    assert curves["x"].max() == 100.0
