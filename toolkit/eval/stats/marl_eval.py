"""``marl_eval.json``: ``results.csv`` in the raw-data layout of marl-eval.

marl-eval (instadeepai/marl-eval, the tools of Gorsane et al. 2022, "Towards a
Standardised Performance Evaluation Protocol for Cooperative MARL", NeurIPS) reads one
JSON file laid out, per its README ("Data Structure for Raw Experiment data"), as::

    {environment_name: {task_name: {algorithm_name: {run: {
        "step_k": {"step_count": <int>, metric: [<number>, ...], ...},   # k = 0, 1, ...
        "absolute_metrics": {metric: [<number>, ...], ...}}}}}}

with a run named after its seed (its own ``JsonLogger`` writes ``seed_<seed>`` and
``step_<k>``). Here: environment ``recon``; task = scenario; algorithm = method label;
run = ``seed_<seed>``, one evaluation episode of the method; one logging step ``step_0``
whose ``step_count`` is the episode's decision steps; ``absolute_metrics`` the same
metrics (the bench evaluates each learner's best checkpoint, which is what marl-eval's
absolute metric stands for). Every list holds one number, the episode's value.

Metrics: every ranked column of ``results.csv`` (``steps``, ``sim_time_s`` and the target
counts are descriptive and left out). Missing detection times are censored as in
:mod:`toolkit.eval.stats.scores`, so that every run has every metric, as marl-eval
requires; any other metric missing from some episode (``min_separation_m`` with one UAV)
is left out. All keys are lower case (``energy_J`` is written ``energy_j``): marl-eval
lower-cases every key it reads and every name it is asked for.

marl-eval also expects every algorithm on every task with the same number of runs; a
suite whose methods run on some scenarios only (``scenarios:`` in the suite) is exported
as it ran, and marl-eval's ``DiagnoseData`` names what is missing.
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
from toolkit.eval.stats.scores import run_values

#: The environment name of the export.
ENV_NAME = "recon"

#: The one logging step of each run.
STEP = "step_0"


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


def to_marl_eval(df: pd.DataFrame, source: str = "results.csv") -> dict[str, Any]:
    """The marl-eval raw-data dictionary of a results frame (module doc)."""
    metrics = exported_metrics(df)
    values = {m: run_values(df, m) for m in metrics}
    for column in ("scenario", "method"):
        names = pd.Series(df[column].unique()).astype(str)
        clash = names[names.str.lower().duplicated(keep=False)]
        if len(clash):
            raise ConfigError(source, column, f"names {sorted(clash)} differ only in case, "
                              "and marl-eval lower-cases names")
    tasks: dict[str, Any] = {}
    for i, row in enumerate(df[["scenario", "method", "seed", "steps"]].itertuples(index=False)):
        record = {m.lower(): [_number(m, values[m][i])] for m in metrics}
        run = {STEP: {"step_count": int(row.steps), **record}, "absolute_metrics": dict(record)}
        algos = tasks.setdefault(str(row.scenario).lower(), {})
        algos.setdefault(str(row.method).lower(), {})[f"seed_{int(row.seed)}"] = run
    return {ENV_NAME: tasks}


def write_marl_eval(df: pd.DataFrame, path: str | os.PathLike[str]) -> Path:
    """Write :func:`to_marl_eval` of ``df`` as strict JSON (no NaN) to ``path``."""
    path = Path(path)
    text = json.dumps(to_marl_eval(df), indent=1, allow_nan=False)
    # one line per metric: the one-number lists written inline
    text = re.sub(r"\[\s+([^\[\]{}\s]+)\s+\]", r"[\1]", text)
    path.write_text(text + "\n")
    return path
