"""``marl_eval.json``: ``results.csv`` in the raw-data layout of marl-eval.

marl-eval (instadeepai/marl-eval, the tools of Gorsane et al. 2022, "Towards a
Standardised Performance Evaluation Protocol for Cooperative MARL", NeurIPS) reads one
JSON file laid out, per its README ("Data Structure for Raw Experiment data"), as::

    {environment_name: {task_name: {algorithm_name: {run: {
        "step_k": {"step_count": <int>, metric: [<number>, ...], ...},   # k = 0, 1, ...
        "absolute_metrics": {metric: [<number>, ...], ...}}}}}}

with a run named after its seed (its own ``JsonLogger`` writes ``seed_<seed>`` and
``step_<k>``), the same metrics in every step and in ``absolute_metrics``, and the same
number of steps everywhere. Here: environment ``recon``; task = scenario; algorithm =
method label; **run = one training run** (:mod:`toolkit.eval.stats.runs`), named
``seed_<train_seed>``; a method the suite did not train has the one run ``run_0`` per
scenario. Two files:

- ``marl_eval.json``, the final evaluation: each run has one logging step ``step_0``
  whose lists hold the run's evaluation episodes, one number per episode seed in seed
  order, and whose ``step_count`` is those episodes' decision steps summed;
  ``absolute_metrics`` the same lists (the bench evaluates each learner's selected
  checkpoint, which is what marl-eval's absolute metric stands for);
- ``marl_eval_curves.json``, for marl-eval's sample-efficiency plot: the learners whose
  training folders have ``eval.csv`` (:mod:`toolkit.eval.stats.efficiency`), one step per
  greedy evaluation during training, ``step_count`` its environment steps (training
  episodes where steps were not recorded) and ``success`` the evaluation's success rate
  (a list of one number: ``eval.csv`` keeps the mean); ``absolute_metrics.success`` the
  run's final evaluation episodes. Written only where there are such runs.

Metrics: every ranked column of ``results.csv`` (``steps``, ``sim_time_s`` and the target
counts are descriptive and left out). Missing detection times are censored as in
:mod:`toolkit.eval.stats.scores`, so that every run has every metric, as marl-eval
requires; any other metric missing from some episode (``min_separation_m`` with one UAV)
is left out. All keys are lower case (``energy_J`` is written ``energy_j``): marl-eval
lower-cases every key it reads and every name it is asked for.

marl-eval also expects every algorithm on every task with the same number of runs; a
method without training has one, and a suite whose methods run on some scenarios only
(``scenarios:`` in the suite) is exported as it ran: marl-eval's ``DiagnoseData`` names
what differs.
"""

from __future__ import annotations

import json
import os
import re
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from toolkit.errors import ConfigError
from toolkit.eval.metrics import COLUMNS, DIRECTIONS, INTEGER_COLUMNS
from toolkit.eval.stats.efficiency import EvalRun
from toolkit.eval.stats.runs import UNTRAINED, run_ids, run_values

#: The environment name of the export.
ENV_NAME = "recon"

#: The one logging step of each run of the final evaluation.
STEP = "step_0"

#: The sample-efficiency export, beside ``marl_eval.json``.
CURVES_FILE = "marl_eval_curves.json"


def exported_metrics(df: pd.DataFrame) -> list[str]:
    """The columns exported: ranked, present, and with a value in every episode."""
    out = []
    for column in COLUMNS:
        if column not in df or DIRECTIONS.get(column, "none") == "none":
            continue
        if not np.isnan(run_values(df, column)).any():
            out.append(column)
    return out


def _number(metric: str, value: float) -> int | float:
    return int(value) if metric in INTEGER_COLUMNS else float(value)


def _run_name(run: int) -> str:
    return "run_0" if run == UNTRAINED else f"seed_{run}"


def _check_case(df: pd.DataFrame, source: str) -> None:
    for column in ("scenario", "method"):
        names = pd.Series(df[column].unique()).astype(str)
        clash = names[names.str.lower().duplicated(keep=False)]
        if len(clash):
            raise ConfigError(source, column, f"names {sorted(clash)} differ only in case, "
                              "and marl-eval lower-cases names")


def _absolute(df: pd.DataFrame, metrics: list[str]) -> dict[tuple[str, str, int], dict]:
    """Per (scenario, method, run): every metric's episode values in seed order, and the
    episodes' decision steps summed (under ``step_count``)."""
    values = {m: run_values(df, m) for m in metrics}
    frame = pd.DataFrame({"scenario": df["scenario"].astype(str).to_numpy(),
                          "method": df["method"].astype(str).to_numpy(),
                          "run": run_ids(df), "seed": df["seed"].to_numpy(dtype=np.int64)})
    out = {}
    for (scenario, method, run), g in frame.groupby(["scenario", "method", "run"], sort=True):
        rows = g.sort_values("seed").index.to_numpy()
        record = {m.lower(): [_number(m, values[m][i]) for i in rows] for m in metrics}
        record["step_count"] = int(df["steps"].to_numpy()[rows].sum())
        out[(scenario, method, int(run))] = record
    return out


def to_marl_eval(df: pd.DataFrame, source: str = "results.csv") -> dict[str, Any]:
    """The marl-eval raw-data dictionary of a results frame: runs and their final
    evaluation episodes (module doc)."""
    _check_case(df, source)
    df = df.reset_index(drop=True)
    tasks: dict[str, Any] = {}
    for (scenario, method, run), record in _absolute(df, exported_metrics(df)).items():
        absolute = {k: v for k, v in record.items() if k != "step_count"}
        algos = tasks.setdefault(scenario.lower(), {})
        algos.setdefault(method.lower(), {})[_run_name(run)] = {
            STEP: {"step_count": record["step_count"], **absolute},
            "absolute_metrics": absolute}
    return {ENV_NAME: tasks}


def to_marl_eval_curves(df: pd.DataFrame, curves: list[EvalRun],
                        source: str = "results.csv") -> dict[str, Any]:
    """The sample-efficiency export (module doc): the training runs' evaluations, with the
    final evaluation's success as absolute metric where ``df`` has that run."""
    _check_case(df, source)
    df = df.reset_index(drop=True)
    final = _absolute(df, ["success"]) if "success" in df else {}
    tasks: dict[str, Any] = {}
    for curve in curves:
        steps = {f"step_{k}": {"step_count": int(x), "success": [float(v)]}
                 for k, (x, v) in enumerate(zip(curve.table[curve.steps_axis],
                                                curve.table["eval_success"], strict=True))}
        done = final.get((curve.scenario, curve.label, curve.seed))
        if done is not None:
            steps["absolute_metrics"] = {"success": done["success"]}
        algos = tasks.setdefault(curve.scenario.lower(), {})
        algos.setdefault(curve.label.lower(), {})[_run_name(curve.seed)] = steps
    return {ENV_NAME: tasks}


def _write_json(data: dict[str, Any], path: Path) -> Path:
    text = json.dumps(data, indent=1, allow_nan=False)
    # one line per metric: the number lists written inline
    text = re.sub(r"\[\s+([^\[\]{}]+?)\s+\]",
                  lambda m: "[" + re.sub(r",\s+", ", ", m.group(1)) + "]", text)
    path.write_text(text + "\n")
    return path


def write_marl_eval(df: pd.DataFrame, path: str | os.PathLike[str],
                    curves: list[EvalRun] | None = None) -> Path:
    """Write :func:`to_marl_eval` of ``df`` as strict JSON (no NaN) to ``path`` and, where
    there are ``curves``, :func:`to_marl_eval_curves` beside it (:data:`CURVES_FILE`)."""
    path = Path(path)
    _write_json(to_marl_eval(df), path)
    beside = path.with_name(CURVES_FILE)
    if curves:
        _write_json(to_marl_eval_curves(df, curves), beside)
    elif beside.is_file():
        beside.unlink()  # from an earlier report of runs no longer there
    return path
