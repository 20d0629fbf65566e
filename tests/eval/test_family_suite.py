"""Suites over families: disjoint splits, draw columns in results.csv, per-family reports,
the regime map's winners, and checkpoints kept to the draws whose shapes they fit."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from toolkit.errors import ScenarioError, SuiteError
from toolkit.eval.benchmark import run_benchmark
from toolkit.eval.metrics import COLUMNS
from toolkit.eval.regimes import by_family, regime_maps
from toolkit.eval.report import write_report
from toolkit.eval.results import RESULT_COLUMNS, read_results
from toolkit.eval.suite import suite_from_dict
from toolkit.eval.workers import Task
from toolkit.families import load_family

ROOT = Path(__file__).resolve().parents[2]
CHECKPOINT = ROOT / "reports" / "checkpoints" / "vdn_paper_seed0.pt"


def fake_episode(task: Task) -> dict:
    """A stand-in episode: success is 1 for 'good', 0 for 'bad' (fixed answers to find)."""
    rng = np.random.default_rng([task.seed, len(task.label)])
    row = {c: float(rng.random()) for c in COLUMNS}
    row.update(scenario=task.scenario, method=task.label, seed=task.seed)
    for c in ("steps", "targets_detected", "targets_total", "high_detected", "high_total",
              "low_detected", "low_total", "collisions", "out_of_bounds"):
        row[c] = int(rng.integers(0, 5))
    row["success"] = 1 if task.label == "good" else 0
    row["time_to_all_detected_s"] = 10.0 if task.label == "good" else float("nan")
    return row


def _suite(families: list, methods: list | None = None, seeds: int = 2) -> object:
    data = {"name": "fam", "families": families, "seeds": seeds, "keep_logs": 0,
            "methods": methods or [{"name": "sweep", "label": "good"},
                                   {"name": "sweep", "label": "bad"}]}
    return suite_from_dict(data, str(ROOT / "t.yaml"))


def test_train_and_test_draws_are_disjoint() -> None:
    fam = load_family("clutter")
    train, test = fam.model.split_range("train"), fam.model.split_range("test")
    assert not set(train[-50:]) & set(test) and train.stop <= test.start
    suite = _suite([{"family": "clutter", "draws": 3, "split": "train", "sweep": False},
                    {"family": "clutter", "draws": 3, "split": "test", "sweep": False}])
    from toolkit.eval.family_suite import expand_families

    found = expand_families(suite, Path("out"))
    idx = {(d.index, d.family) for d in found.draws.values()}
    assert {i for i, _ in idx} == {0, 1, 2, test.start, test.start + 1, test.start + 2}
    names = [d.scenario.name for d in found.draws.values()]
    assert len(set(names)) == 6


def test_a_family_suite_writes_draw_columns_and_reports_per_family(tmp_path: Path) -> None:
    suite = _suite([{"family": "report_uncertainty", "draws": 2, "split": "test"}], seeds=3)
    run = run_benchmark(suite, tmp_path, workers=1, fn=fake_episode)
    assert run.ran == 5 * 2 * 3 * 2  # cells × draws × seeds × methods
    rows = read_results(tmp_path / "results.csv")
    header = (tmp_path / "results.csv").read_text().splitlines()[0].split(",")
    assert header[:len(RESULT_COLUMNS)] == list(RESULT_COLUMNS)
    assert {"family", "draw", "cell", "p_report_sigma", "p_n_uavs"} <= set(header)
    name = "report_uncertainty-c03-110001"
    row = next(r for r in rows if r["scenario"] == name)
    assert row["family"] == "report_uncertainty" and row["draw"] == 110001
    assert row["cell"] == 3
    assert row["p_report_sigma"] == load_family("report_uncertainty").model.cells[3][
        "report_sigma"]
    assert (tmp_path / "draws" / "report_uncertainty" / f"{name}.yaml").is_file()
    # the report aggregates per family; the regime map finds the one right winner per cell
    text = write_report(tmp_path, figures=False).read_text()
    before_maps = text.split("## Regime")[0]
    assert "## Scenario: report_uncertainty" in before_maps and "-c03-" not in before_maps
    assert "## Regime map: report_uncertainty" in text
    assert text.count("**good** *") == 5
    regime_maps(tmp_path, pd.DataFrame(rows), ["good", "bad"], figures=True)
    assert (tmp_path / "figures" / "regimes_report_uncertainty.png").is_file()
    # resuming the same suite runs nothing again
    again = run_benchmark(suite, tmp_path, workers=1, fn=fake_episode, resume=True)
    assert again.ran == 0


def test_the_per_family_frame_keeps_every_episode_a_unit() -> None:
    df = pd.DataFrame({"scenario": ["f-c00-00001", "f-c01-00001", "f-c00-00001", "p"],
                       "method": ["a", "a", "b", "a"], "seed": [0, 0, 0, 0],
                       "family": ["f", "f", "f", ""], "draw": [1, 1, 1, np.nan],
                       "cell": [0, 1, 0, np.nan]})
    out = by_family(df)
    assert list(out["scenario"]) == ["f", "f", "f", "p"]
    a = out[out["method"] == "a"]
    assert a["seed"].iloc[0] != a["seed"].iloc[1]  # other cell, other unit
    assert out["seed"].iloc[0] == out["seed"].iloc[2]  # same unit for both methods
    assert out["seed"].iloc[3] == 0


def test_a_tie_is_no_significant_lead(tmp_path: Path) -> None:
    rows = []
    for cell in range(4):
        for draw in range(5):
            for m in ("a", "b"):
                rows.append({"scenario": f"f-c{cell:02d}-{draw:05d}", "method": m, "seed": 0,
                             "family": "f", "draw": draw, "cell": cell,
                             "p_x": float(cell // 2), "p_y": float(cell % 2),
                             "success": float(draw % 2 if m == "a" else (draw + cell) % 2),
                             "time_to_all_detected_s": 5.0})
    text = "\n".join(regime_maps(tmp_path, pd.DataFrame(rows), ["a", "b"], figures=False))
    assert "**a** *" not in text and "**b** *" not in text  # 3/5 against 2/5 is no lead
    assert "| p_x \\ p_y |" not in text and "| x \\ y |" in text  # the axes, found
    # a clear lead on too few paired episodes is no significant one either
    few = pd.DataFrame([{**r, "success": float(r["method"] == "a")} for r in rows
                        if r["draw"] < 4])
    text = "\n".join(regime_maps(tmp_path, few, ["a", "b"], figures=False))
    assert "| a | a |" in text and "**a** *" not in text
    many = pd.DataFrame([{**r, "success": float(r["method"] == "a")} for r in rows])
    text = "\n".join(regime_maps(tmp_path, many, ["a", "b"], figures=False))
    assert text.count("**a** *") == 4


def test_training_runs_pool_per_draw_and_draws_stay_the_unit(tmp_path: Path) -> None:
    """A learner on 3 training seeds: its cell success is the mean over runs, and its rows
    count once per draw in the interval and the pairing (not three times)."""
    rows = []
    for cell in range(4):
        for draw in range(6):
            plan = {"scenario": f"f-c{cell:02d}-{draw:05d}", "method": "plan", "seed": 0,
                    "train_seed": None, "family": "f", "draw": draw, "cell": cell,
                    "p_x": float(cell // 2), "p_y": float(cell % 2), "success": 0.0,
                    "time_to_all_detected_s": math.nan}
            rows.append(plan)
            for run in range(3):
                # run 0 succeeds on every draw, runs 1 and 2 on none: 1/3 per draw
                rows.append({**plan, "method": "learn", "train_seed": run,
                             "success": float(run == 0), "time_to_all_detected_s": 9.0})
    df = pd.DataFrame(rows)
    text = "\n".join(regime_maps(tmp_path, df, ["plan", "learn"], figures=False))
    # every draw's pooled value is 1/3, so the interval is the point itself; n counts draws
    assert text.count("0.33 [0.33, 0.33], 9.0 s (n=6, 3 training runs)") == 4
    assert text.count("0.00 [0.00, 0.00] (n=6)") == 4
    assert text.count("**learn** *") == 4  # six paired draws, each +1/3


def test_a_checkpoint_flies_only_the_draws_it_fits(tmp_path: Path) -> None:
    from toolkit.eval.family_suite import expand_families

    family = (ROOT / "scenarios" / "families" / "team_size.yaml").read_text()
    family = family.split("sweep:")[0] + "sweep: {team_size: [3, 4]}\n"
    (tmp_path / "teams.yaml").write_text(family)
    suite = suite_from_dict({
        "name": "fit", "seeds": 1, "families": [{"family": "teams.yaml", "draws": 1}],
        "methods": ["sweep", {"name": "vdn", "checkpoint": str(CHECKPOINT)}]},
        str(tmp_path / "s.yaml"))
    said: list[str] = []
    found = expand_families(suite, tmp_path, say=said.append)
    vdn = next(m for m in found.suite.methods if m.name == "vdn")
    assert [found.draws[p].scenario.n_uavs for p in vdn.scenarios] == [3]  # the paper's team
    sweep = next(m for m in found.suite.methods if m.name == "sweep")
    assert sweep.scenarios is None  # flies every draw
    assert any("left out of 1 draws" in line for line in said)
    assert "trained for 3 UAVs" in found.skipped["vdn"][0]


def test_bad_family_entries_name_the_field() -> None:
    with pytest.raises(SuiteError) as exc:
        _suite([{"family": "nowhere", "draws": 2}])
    assert exc.value.field == "families.0.family"
    with pytest.raises(SuiteError) as exc:
        _suite([{"family": "clutter", "draws": 2, "split": "holdout"}])
    assert exc.value.field == "families.0.split" and "has no split 'holdout'" in exc.value.reason
    with pytest.raises(SuiteError) as exc:
        _suite([{"family": "clutter", "draws": 20000, "split": "test"}])
    assert exc.value.field == "families.0.draws"
    with pytest.raises(SuiteError):
        suite_from_dict({"name": "x", "methods": ["sweep"], "seeds": 1}, "x.yaml")


def test_a_broken_family_file_is_reported_in_its_own_file(tmp_path: Path) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: b\nbase: paper\nparameters: {team_size: 0}\n")
    with pytest.raises(ScenarioError) as exc:
        suite_from_dict({"name": "x", "methods": ["sweep"], "seeds": 1,
                         "families": [{"family": "bad.yaml", "draws": 1}]},
                        str(tmp_path / "s.yaml"))
    assert exc.value.file == str(bad) and exc.value.field == "parameters.team_size"
