"""Which metric columns a report shows, and in which order its methods come.

The report's tables and its figures both read these, so they live below both.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from toolkit.eval.metrics import COLUMNS, STATUS_COLUMNS

#: Metrics shown in the tables, in order (constant scenario counts are left out).
METRICS: tuple[str, ...] = tuple(
    c for c in COLUMNS[3:]
    if c not in ("targets_total", "high_total", "low_total", *STATUS_COLUMNS)
)

#: Metrics of the overall table.
OVERALL: tuple[str, ...] = (
    "success",
    "coverage",
    "redundant_coverage",
    "value_detected",
    "targets_detected",
    "time_to_first_detection_s",
    "time_to_all_detected_s",
    "energy_J",
    "path_length_m",
    "collisions",
    "out_of_bounds",
    "min_separation_m",
    "threat_exposure_s",
    "team_return",
    "decision_ms_mean",
    "decision_cpu_ms_max",
    "setup_ms",
    "fallbacks",
    "interventions",
    "brakes",
    "rescues",
    "clock_stops",
)

#: The ``scenario`` of a summary row that pools every scenario.
ALL = "ALL"


def in_suite_order(df: pd.DataFrame, suite: dict) -> pd.DataFrame:
    """Rows reordered (stably) so methods come in the suite's order; others after them."""
    labels = [m.get("label") or m["name"] for m in suite.get("methods", [])]
    rank = {label: i for i, label in enumerate(labels)}
    key = df["method"].map(lambda m: rank.get(m, len(rank)))
    return df.iloc[np.argsort(key.to_numpy(), kind="stable")].reset_index(drop=True)


def method_order(df: pd.DataFrame) -> list[str]:
    """Methods in the order they first appear in the results."""
    return list(dict.fromkeys(df["method"].tolist()))
