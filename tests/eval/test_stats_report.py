"""The statistics section of a report: its files, its numbers, where it sits."""

from __future__ import annotations

import math
import re
import shutil
from pathlib import Path

import pandas as pd
import pytest
import yaml

from toolkit.eval.metrics import COLUMNS, INTEGER_COLUMNS
from toolkit.eval.report import write_report
from toolkit.eval.results import read_results, write_sorted
from toolkit.eval.stats.section import floor_label
from toolkit.eval.stats.spread import learner_groups, seed_spread, seed_spread_lines

DATA = Path(__file__).parent / "data"


@pytest.fixture
def run_dir(tmp_path: Path) -> Path:
    shutil.copy(DATA / "results.csv", tmp_path / "results.csv")
    return tmp_path


@pytest.fixture
def trained_dir(tmp_path: Path) -> Path:
    """The fixture with classical as if trained on seeds 0 and 1: run 0 the fixture's
    rows, run 1 the same with 100 J more in every episode; the sweep untrained."""
    # columns newer than the fixture: empty, or 0 where a column takes integers
    blank = {c: 0 if c in INTEGER_COLUMNS else math.nan for c in COLUMNS}
    rows = [{**blank, **r} for r in read_results(DATA / "results.csv")]
    out = [{**r, "train_seed": 0 if r["method"] == "classical" else None} for r in rows]
    out += [{**r, "train_seed": 1, "energy_J": r["energy_J"] + 100.0}
            for r in rows if r["method"] == "classical"]
    write_sorted(tmp_path / "results.csv", out)
    return tmp_path


def test_files_numbers_and_placement(trained_dir):
    text = write_report(trained_dir).read_text()
    assert (text.index("## Runs") < text.index("## Verdict")
            < text.index("## Aggregates over scenarios") < text.index("## Seed spread")
            < text.index("## Overall"))
    assert "Trained on several seeds: classical (2 seeds)" in text
    embedded = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", text)
    assert "figures/performance_profile.png" in embedded
    assert (trained_dir / "figures" / "performance_profile.png").stat().st_size > 1000

    verdict = pd.read_csv(trained_dir / "verdict.csv").set_index(["scenario", "metric"])
    # beta: the sweep never succeeded, so it has no energy or time: only classical is left
    assert len(verdict) == 6 and ("beta", "energy_J") not in verdict.index
    energy = verdict.loc[("alpha", "energy_J")]
    # classical's runs 2000 and 2100 J; the sweep's one success 3100 J, its one run fixed:
    # resampled run means 2000, 2050, 2100, so the interval is [-1100, -1000]
    assert (energy["best"], energy["runner_up"], energy["difference"]) == (
        "classical", "sweep", -1050.0)
    assert (energy["ci_low"], energy["ci_high"]) == (-1100.0, -1000.0)
    assert (energy["best_n"], energy["runner_up_n"]) == (2, 1) and not energy["paired"]
    assert bool(energy["significant"])
    # beta success: classical 1/3 on both runs against the sweep's 0
    beta = verdict.loc[("beta", "success")]
    assert beta["difference"] == pytest.approx(1 / 3) and bool(beta["no_spread"])

    agg = pd.read_csv(trained_dir / "aggregate.csv").set_index(["metric", "method", "statistic"])
    # success: classical's runs 1, 1 (alpha) and 1/3, 1/3 (beta)
    assert agg.loc[("success", "classical", "mean"), "value"] == pytest.approx(2 / 3)
    assert agg.loc[("success", "classical", "iqm"), "value"] == pytest.approx(2 / 3)
    assert agg.loc[("success", "classical", "mean"), "runs"] == 4
    assert agg.loc[("success", "sweep", "mean"), "runs"] == 2
    # energy on alpha only (beta has one method with a value): (v - 3100) / (2050 - 3100)
    assert agg.loc[("energy_J", "classical", "mean"), "value"] == pytest.approx(1.0)
    assert agg.loc[("energy_J", "classical", "mean"), "scenarios"] == 1

    poi = pd.read_csv(trained_dir / "poi.csv").set_index(["metric", "method", "other"])
    assert poi.loc[("success", "classical", "sweep"), "p"] == pytest.approx(1.0)
    assert poi.loc[("success", "sweep", "classical"), "p"] == pytest.approx(0.0)

    spread = pd.read_csv(trained_dir / "seed_spread.csv")
    assert spread[["scenario", "train_seed"]].values.tolist() == [
        ["alpha", 0], ["alpha", 1], ["beta", 0], ["beta", 1]]
    assert spread["value"].tolist() == pytest.approx([1.0, 1.0, 1 / 3, 1 / 3])
    scales = pd.read_csv(trained_dir / "normalisation.csv").set_index(["scenario", "metric"])
    assert scales.loc[("alpha", "threat_exposure_s"), "rule"] == "worst"  # the sweep is best
    assert (trained_dir / "marl_eval.json").is_file()


def test_untrained_methods_are_one_run_each_and_have_no_interval(run_dir):
    text = write_report(run_dir, figures=False).read_text()
    assert "Not trained by the suite (one run each): sweep, classical." in text
    verdict = pd.read_csv(run_dir / "verdict.csv")
    assert (verdict["best_n"] == 1).all() and verdict["ci_low"].isna().all()
    assert not verdict["significant"].any()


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


def test_entries_trained_alike_but_for_the_seed_are_one_learner_in_the_seed_spread():
    train = {"episodes": 50, "options": {}}
    suite = {"methods": [
        {"name": "sweep"},
        *({"name": "vdn", "label": f"vdn-s{k}", "train": {**train, "seed": k}} for k in (0, 1)),
        {"name": "vdn", "label": "vdn-long", "train": {"episodes": 99, "seed": 0}},
        {"name": "qmix", "train": {**train, "seeds": [0, 1]}},
    ]}
    groups = learner_groups(suite)
    # two vdn groups: each keeps its first label; qmix's one group is named qmix
    assert groups == {"vdn-s0": "vdn-s0", "vdn-s1": "vdn-s0", "vdn-long": "vdn-long",
                      "qmix": "qmix"}
    suite["methods"].pop(3)
    assert learner_groups(suite)["vdn-s1"] == "vdn"
    rows = [{"scenario": "a", "method": f"vdn-s{k}", "train_seed": k, "seed": e,
             "success": float(k == e)} for k in (0, 1) for e in (0, 1, 2)]
    spread = seed_spread(pd.DataFrame(rows), learner_groups(suite))
    assert spread[["learner", "train_seed", "value"]].values.tolist() == [
        ["vdn", 0, 1 / 3], ["vdn", 1, 1 / 3]]
    text = "\n".join(seed_spread_lines(spread))
    assert "**vdn (vdn-s0, vdn-s1)**" in text and "| a | 0.33 | 0.33 | 0.33 | 0.00 |" in text
