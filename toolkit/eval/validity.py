"""Whether a row can be trusted: no NaN or infinity reaches ``results.csv`` unflagged.

A few metrics are empty by definition (no detection yet, one UAV, no decision step); every
other metric of an episode is a finite number. :func:`mark_row` sets the row's ``status``:

- ``failed`` when the episode ended because its method misbehaved (the reason from
  :mod:`toolkit.eval.guest`); ``success`` is then 0;
- ``invalid`` when a metric is infinite, or NaN where it always has a value: the cell is
  left empty and ``reason`` names each such metric;
- ``ok`` otherwise.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

#: Row status values.
OK, INVALID, FAILED = "ok", "invalid", "failed"

#: Metrics that may be empty (NaN) in a sound episode (see :mod:`toolkit.eval.metrics`).
EMPTY_ALLOWED: frozenset[str] = frozenset({
    "time_to_first_detection_s", "time_to_all_detected_s", "min_separation_m",
    "decision_ms_mean", "decision_cpu_ms_max", "setup_ms",
})


def not_finite(row: Mapping[str, Any]) -> list[str]:
    """``"name (value)"`` for each float cell of ``row`` that is infinite, or NaN where
    the metric always has a value."""
    bad = []
    for name, value in row.items():
        if not isinstance(value, float) or math.isfinite(value):
            continue
        if math.isnan(value) and name in EMPTY_ALLOWED:
            continue
        bad.append(f"{name} ({value})")
    return bad


def mark_row(row: dict[str, Any], failure: str = "") -> dict[str, Any]:
    """``row`` with its status set (module doc) and non-finite metrics emptied."""
    bad = not_finite(row)
    out = {k: (math.nan if isinstance(v, float) and not math.isfinite(v) else v)
           for k, v in row.items()}
    notes = []
    if failure:
        notes.append(failure)
        out["success"] = 0
    if bad:
        notes.append("not finite, left empty: " + ", ".join(bad))
    out["status"] = FAILED if failure else INVALID if bad else OK
    out["reason"] = "; ".join(notes)
    return out


def is_ok(row: Mapping[str, Any]) -> bool:
    """Whether a row's status is ``ok`` (rows of earlier versions have none: ok)."""
    return row.get("status", OK) in (OK, "")
