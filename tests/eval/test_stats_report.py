"""The statistics section of a report: its files, its numbers, where it sits."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import pandas as pd
import pytest
import yaml

from toolkit.eval.report import write_report
from toolkit.eval.stats.section import floor_label

DATA = Path(__file__).parent / "data"


@pytest.fixture
def run_dir(tmp_path: Path) -> Path:
    shutil.copy(DATA / "results.csv", tmp_path / "results.csv")
    return tmp_path


def test_files_numbers_and_placement(run_dir):
    text = write_report(run_dir).read_text()
    assert text.index("## Verdict") < text.index("## Aggregates over scenarios") < text.index(
        "## Overall")
    embedded = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", text)
    assert "figures/performance_profile.png" in embedded
    assert (run_dir / "figures" / "performance_profile.png").stat().st_size > 1000

    verdict = pd.read_csv(run_dir / "verdict.csv").set_index(["scenario", "metric"])
    assert len(verdict) == 8  # 2 scenarios x 4 metrics
    energy = verdict.loc[("alpha", "energy_J")]
    assert (energy["best"], energy["runner_up"], energy["difference"]) == (
        "classical", "sweep", -1000.0)
    assert bool(energy["significant"])
    # beta success: classical 0, 1, 0 vs sweep 0, 0, 0 -> interval [0, 1], not significant
    assert not bool(verdict.loc[("beta", "success"), "significant"])

    agg = pd.read_csv(run_dir / "aggregate.csv").set_index(["metric", "method", "statistic"])
    # energy: classical's alpha scores 1, 0.9, 1.1 and beta's 1, 1, 1 (floor sweep, ceiling
    # classical's mean); the sweep's alpha scores 0, -0.1, 0.1 and beta's 0
    assert agg.loc[("energy_J", "classical", "mean"), "value"] == pytest.approx(1.0)
    assert agg.loc[("energy_J", "classical", "iqm"), "value"] == pytest.approx(1.0)
    assert agg.loc[("energy_J", "sweep", "mean"), "value"] == pytest.approx(0.0, abs=1e-12)
    assert agg.loc[("success", "classical", "mean"), "value"] == pytest.approx(4 / 6)
    assert (agg["scenarios"] == 2).all() and (agg["runs"] == 6).all()

    poi = pd.read_csv(run_dir / "poi.csv").set_index(["metric", "method", "other"])
    # alpha: (6 wins + 3 ties / 2) / 9; beta: (3 wins + 6 ties / 2) / 9; mean 0.75
    assert poi.loc[("success", "classical", "sweep"), "p"] == pytest.approx(0.75)
    assert poi.loc[("success", "sweep", "classical"), "p"] == pytest.approx(0.25)
    low = poi.loc[("success", "classical", "sweep"), "ci_low"]
    assert poi.loc[("success", "sweep", "classical"), "ci_high"] == pytest.approx(1 - low)

    scales = pd.read_csv(run_dir / "normalisation.csv").set_index(["scenario", "metric"])
    assert scales.loc[("alpha", "threat_exposure_s"), "rule"] == "worst"  # the sweep is best
    assert (run_dir / "marl_eval.json").is_file()


def test_the_sweep_is_found_by_its_name_in_the_suite(run_dir):
    suite = {"methods": [{"name": "classical"}, {"name": "sweep", "label": "lawnmower"}]}
    assert floor_label(suite, ["classical", "lawnmower"]) == "lawnmower"
    assert floor_label({}, ["classical", "sweep"]) == "sweep"
    assert floor_label({}, ["classical", "vdn"]) is None
    df = pd.read_csv(run_dir / "results.csv")
    df["method"] = df["method"].replace({"sweep": "lawnmower"})
    df.to_csv(run_dir / "results.csv", index=False)
    (run_dir / "suite.resolved.yaml").write_text(yaml.safe_dump(
        {"name": "t", "scenarios": [], "methods": suite["methods"], "seeds": 3}))
    write_report(run_dir, figures=False)
    scales = pd.read_csv(run_dir / "normalisation.csv").set_index(["scenario", "metric"])
    assert scales.loc[("alpha", "energy_J"), "floor_method"] == "lawnmower"
    assert scales.loc[("alpha", "energy_J"), "rule"] == "sweep"
