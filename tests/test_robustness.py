"""The robustness scenarios are the paper scenario plus their disturbances, and the report's
degradation table reads the summary it is given."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from toolkit.eval.degradation import CURVE_METRICS, degradation_table
from toolkit.eval.suite import load_suite
from toolkit.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]
VARIANTS = sorted((ROOT / "scenarios" / "robustness").glob("*.yaml"))


@pytest.mark.parametrize("path", VARIANTS, ids=[p.stem for p in VARIANTS])
def test_variants_are_the_paper_scenario_with_disturbances(path: Path) -> None:
    paper = load_scenario(ROOT / "scenarios" / "paper.yaml").model_dump()
    variant = load_scenario(path).model_dump()
    for key in ("name", "description", "disturbances"):
        paper.pop(key)
        variant.pop(key)
    assert variant == paper


def test_the_wind_levels_are_the_suite_axis() -> None:
    suite = load_suite(ROOT / "scenarios" / "suites" / "robustness.yaml")
    assert suite.axis is not None
    for name, level in suite.axis.points.items():
        sc = load_scenario(ROOT / "scenarios" / "robustness" / f"{name}.yaml")
        assert np.hypot(*sc.disturbances.wind.mean[:2]) == pytest.approx(level, abs=1e-3)
        assert sc.disturbances.wind.turbulence.w20 == level


def test_degradation_table_rows_follow_the_summary() -> None:
    rows = []
    for scenario, level in (("calm", 0.0), ("windy", 4.0)):
        for metric in CURVE_METRICS:
            mean = level + {"success": 0.5, "time_to_all_detected_s": 10.0,
                            "energy_J": 100.0}[metric]
            rows.append({"scenario": scenario, "method": "m", "metric": metric,
                         "mean": mean, "ci_low": mean, "ci_high": mean,
                         "k": 3 if metric == "time_to_all_detected_s" else 5, "n": 5})
    rows.append({"scenario": "other", "method": "m", "metric": "success", "mean": 9.0,
                 "ci_low": 9.0, "ci_high": 9.0, "k": 5, "n": 5})
    lines = degradation_table(pd.DataFrame(rows), "wind", {"calm": 0.0, "windy": 4.0})
    assert "| method | metric | 0 | 4 |" in lines
    assert "| m | success | 0.5 | 4.5 |" in lines
    assert "| m | time_to_all_detected_s | 10 (3/5) | 14 (3/5) |" in lines
    assert "| m | energy_J | 100 | 104 |" in lines
