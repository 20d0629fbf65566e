"""Runner: parallel episodes, append-as-you-go results, resume after a kill, no duplicates."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from toolkit.errors import ConfigError
from toolkit.eval.benchmark import run_benchmark
from toolkit.eval.metrics import COLUMNS, TIMING_COLUMNS
from toolkit.eval.results import read_results, row_key
from toolkit.eval.suite import suite_from_dict
from toolkit.eval.workers import Task
from toolkit.folder_lock import LOCK_FILE

PAPER = Path(__file__).resolve().parents[2] / "scenarios" / "paper.yaml"


def fake_episode(task: Task) -> dict:
    """A deterministic stand-in episode: every value drawn from the task's seed."""
    rng = np.random.default_rng([task.seed, len(task.label)])
    row = {c: float(rng.random()) for c in COLUMNS}
    row.update(scenario=task.scenario, method=task.label, seed=task.seed)
    for c in ("steps", "targets_detected", "targets_total", "high_detected", "high_total",
              "low_detected", "low_total", "collisions", "out_of_bounds", "success"):
        row[c] = int(rng.integers(0, 5))
    row["time_to_all_detected_s"] = float("nan")
    row.update(status="ok", reason="")
    return row


def _suite(seeds: int = 3):
    data = {"name": "t", "scenarios": [str(PAPER)], "methods": ["sweep", {"name": "sweep",
            "label": "sweep2"}], "seeds": seeds, "keep_logs": 0}
    return suite_from_dict(data, "t.yaml")


def _scored(rows):
    return sorted(
        [{k: v for k, v in r.items() if k not in TIMING_COLUMNS} for r in rows], key=row_key
    )


def _same(a, b):
    assert len(a) == len(b)
    for x, y in zip(_scored(a), _scored(b), strict=True):
        assert x.keys() == y.keys()
        for k in x:
            if isinstance(x[k], float) and np.isnan(x[k]):
                assert np.isnan(y[k])
            else:
                assert x[k] == y[k], k


def test_killed_run_resumes_to_the_uninterrupted_result(tmp_path):
    suite = _suite()
    full = run_benchmark(suite, tmp_path / "full", workers=2, fn=fake_episode)
    assert full.ran == 6

    part_dir = tmp_path / "part"
    first = run_benchmark(suite, part_dir, workers=1, fn=fake_episode, limit=2)
    assert first.ran == 2
    assert len(read_results(part_dir / "results.csv")) == 2
    # a kill in the middle of a write leaves a partial line: it must be dropped, not parsed
    with open(part_dir / "results.csv", "a") as fh:
        fh.write("paper,sweep,2,17,0.3")
    assert len(read_results(part_dir / "results.csv")) == 2

    with pytest.raises(ConfigError, match="not empty"):
        run_benchmark(suite, part_dir, workers=1, fn=fake_episode)
    second = run_benchmark(suite, part_dir, workers=2, fn=fake_episode, resume=True)
    assert second.ran == 4 and second.skipped == 2
    resumed = read_results(part_dir / "results.csv")
    _same(resumed, read_results(tmp_path / "full" / "results.csv"))
    keys = [row_key(r) for r in resumed]
    assert len(keys) == len(set(keys)) == 6
    assert keys == sorted(keys)  # a finished run leaves the file sorted

    again = run_benchmark(suite, part_dir, workers=1, fn=fake_episode, resume=True)
    assert again.ran == 0
    assert len(read_results(part_dir / "results.csv")) == 6


def test_resume_refuses_another_suite(tmp_path):
    run_benchmark(_suite(2), tmp_path, workers=1, fn=fake_episode)
    with pytest.raises(ConfigError, match="suite differs"):
        run_benchmark(_suite(3), tmp_path, workers=1, fn=fake_episode, resume=True)


def _grown(methods: list, scenarios: list[str] | None = None):
    data = {"name": "t", "scenarios": scenarios or [str(PAPER)], "methods": methods,
            "seeds": 2, "keep_logs": 0}
    return suite_from_dict(data, "t.yaml")


def test_resume_runs_only_what_a_grown_suite_adds(tmp_path):
    run_benchmark(_grown(["sweep"]), tmp_path, workers=1, fn=fake_episode)
    before = read_results(tmp_path / "results.csv")
    heard = []
    grown = _grown(["sweep", {"name": "sweep", "label": "sweep2"}],
                   [str(PAPER), str(PAPER.parent / "tiny.yaml")])
    run = run_benchmark(grown, tmp_path, workers=1, fn=fake_episode, resume=True,
                        say=heard.append)
    # the two old episodes kept as they were; the new method on both scenarios, the old
    # method on the new scenario
    assert run.skipped == 2 and run.ran == 6
    rows = read_results(tmp_path / "results.csv")
    old = {row_key(r): r for r in before}
    _same([r for r in rows if row_key(r) in old], before)
    assert {r["method"] for r in rows} == {"sweep", "sweep2"}
    assert any("method sweep2" in note and "tiny" in note for note in heard)
    import yaml
    resolved = yaml.safe_load((tmp_path / "suite.resolved.yaml").read_text())
    assert [m.get("label", m["name"]) for m in resolved["methods"]] == ["sweep", "sweep2"]


def test_resume_refuses_a_suite_that_drops_or_changes_what_ran(tmp_path):
    run_benchmark(_grown(["sweep", {"name": "sweep", "label": "sweep2"}]), tmp_path,
                  workers=1, fn=fake_episode)
    with pytest.raises(ConfigError, match="method 'sweep2' was run there"):
        run_benchmark(_grown(["sweep"]), tmp_path, workers=1, fn=fake_episode, resume=True)
    with pytest.raises(ConfigError, match="method 'sweep2' is not the entry run there"):
        run_benchmark(_grown(["sweep", {"name": "classical", "label": "sweep2"}]), tmp_path,
                      workers=1, fn=fake_episode, resume=True)
    with pytest.raises(ConfigError, match="seeds differs"):
        run_benchmark(_suite(3), tmp_path, workers=1, fn=fake_episode, resume=True)
    assert len(read_results(tmp_path / "results.csv")) == 4  # nothing written by refusals


def test_resume_reads_an_older_resolved_suite_with_todays_defaults(tmp_path):
    """A suite.resolved.yaml written before ``families`` existed lacks the key: that is
    no difference, and neither is the free-text description."""
    import yaml
    run_benchmark(_grown(["sweep"]), tmp_path, workers=1, fn=fake_episode)
    resolved = tmp_path / "suite.resolved.yaml"
    data = yaml.safe_load(resolved.read_text())
    data.pop("families", None)
    data["description"] = "said otherwise when it ran"
    resolved.write_text(yaml.safe_dump(data))
    again = run_benchmark(_grown(["sweep"]), tmp_path, workers=1, fn=fake_episode,
                          resume=True)
    assert again.ran == 0 and again.skipped == 2


def test_bad_runner_options(tmp_path):
    with pytest.raises(ConfigError, match="backend"):
        run_benchmark(_suite(1), tmp_path / "a", backend="slurm", fn=fake_episode)
    with pytest.raises(ConfigError, match="workers"):
        run_benchmark(_suite(1), tmp_path / "b", workers=0, fn=fake_episode)


def test_versions_and_resolved_suite_are_written(tmp_path):
    run_benchmark(_suite(1), tmp_path, workers=1, fn=fake_episode)
    import json

    import yaml

    v = json.loads((tmp_path / "versions.json").read_text())
    assert {"python", "numpy", "torch", "ompl", "casadi", "cvxpy", "python-fcl"} <= v.keys()
    resolved = yaml.safe_load((tmp_path / "suite.resolved.yaml").read_text())
    assert resolved["seeds"] == [0]
    assert [m["name"] for m in resolved["methods"]] == ["sweep", "sweep"]


def test_real_episodes_resume_to_the_uninterrupted_rows(tmp_path):
    tiny = PAPER.parent / "tiny.yaml"
    suite = suite_from_dict(
        {"name": "t", "scenarios": [str(tiny)], "methods": ["sweep"], "seeds": 3}, "t.yaml"
    )
    full = run_benchmark(suite, tmp_path / "full", workers=2)
    run_benchmark(suite, tmp_path / "part", workers=1, limit=1)
    rest = run_benchmark(suite, tmp_path / "part", workers=2, resume=True)
    assert rest.ran == 2
    _same(read_results(tmp_path / "part" / "results.csv"), full.rows)
    assert (tmp_path / "part" / "logs" / "tiny__sweep__seed0.npz").is_file()


def test_resume_refuses_a_results_file_with_other_columns(tmp_path):
    run_benchmark(_suite(1), tmp_path, workers=1, fn=fake_episode)
    path = tmp_path / "results.csv"
    lines = path.read_text().splitlines()
    path.write_text("\n".join([lines[0].replace(",setup_ms", "")] + lines[1:]) + "\n")
    with pytest.raises(ConfigError, match="columns differ"):
        run_benchmark(_suite(1), tmp_path, workers=1, fn=fake_episode, resume=True)


def test_a_method_limited_to_a_scenario_runs_only_there(tmp_path):
    tiny = PAPER.parent / "tiny.yaml"
    suite = suite_from_dict({"name": "t", "scenarios": [str(PAPER), str(tiny)], "seeds": 2,
                             "keep_logs": 0,
                             "methods": ["sweep", {"name": "sweep", "label": "only",
                                                   "scenarios": [str(tiny)]}]}, "t.yaml")
    run = run_benchmark(suite, tmp_path, workers=1, fn=fake_episode)
    keys = {(r["scenario"], r["method"]) for r in run.rows}
    assert keys == {("paper", "sweep"), ("tiny", "sweep"), ("tiny", "only")}
    assert run.ran == 6


def test_the_ray_backend_without_ray_says_how_to_get_it(tmp_path, monkeypatch):
    import importlib.util

    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec",
                        lambda name, *a: None if name == "ray" else real(name, *a))
    with pytest.raises(ConfigError, match=r"not installed; run pip install 'recon-uav\[ray\]'"):
        run_benchmark(_suite(1), tmp_path / "r", backend="ray", fn=fake_episode)
    assert not (tmp_path / "r").exists()


def test_a_staged_run_gives_the_whole_suite_result(tmp_path):
    """``only`` runs some methods now; a resumed run adds the rest, same rows as one run."""
    suite = _suite()
    run_benchmark(suite, tmp_path / "whole", workers=1, fn=fake_episode)
    staged = tmp_path / "staged"
    first = run_benchmark(suite, staged, workers=1, fn=fake_episode, only=["sweep2"])
    assert first.ran == 3
    assert {r["method"] for r in read_results(staged / "results.csv")} == {"sweep2"}
    rest = run_benchmark(suite, staged, workers=1, fn=fake_episode, resume=True)
    assert rest.ran == 3 and rest.skipped == 3
    _same(read_results(staged / "results.csv"), read_results(tmp_path / "whole" / "results.csv"))
    with pytest.raises(ConfigError, match="not a method of suite 't'.*sweep, sweep2"):
        run_benchmark(suite, tmp_path / "bad", workers=1, fn=fake_episode, only=["vdn"])
    assert not (tmp_path / "bad").exists()  # nothing written for a bad label


def test_timing_ledger_adds_up_the_invocations(tmp_path):
    """Each invocation, resumes included, leaves one entry in timing.json; the report adds
    them up."""
    import json

    from toolkit.eval.report import write_report
    from toolkit.eval.timing import hours, timing_summary

    run_benchmark(_suite(), tmp_path, workers=1, fn=fake_episode, limit=2)
    run_benchmark(_suite(), tmp_path, workers=2, fn=fake_episode, resume=True)
    entries = json.loads((tmp_path / "timing.json").read_text())
    assert [e["episodes"] for e in entries] == [2, 4]
    assert [e["workers"] for e in entries] == [1, 2]
    assert all(e["wall_s"] >= e["episodes_s"] >= 0.0 for e in entries)
    total = timing_summary(tmp_path)
    assert total["invocations"] == 2 and total["episodes"] == 6
    assert total["wall_s"] == sum(e["wall_s"] for e in entries)
    text = write_report(tmp_path, figures=False).read_text()
    assert f"Run time: {hours(total['wall_s'])} of wall time over 2 invocations" in text
    assert hours(3725) == "1 h 02 min" and hours(75) == "1 min 15 s" and hours(4.4) == "4 s"


def test_timing_ledger_keeps_the_time_of_a_run_still_training(tmp_path, monkeypatch):
    """The heartbeat saves training and wall time while a training run goes on, so an
    invocation killed before any run finishes still leaves its time."""
    import json
    import time

    from toolkit.eval import timing

    monkeypatch.setattr(timing, "SAVE_EVERY_S", 0.05)
    clock = timing.RunClock(tmp_path, 2, "local")
    clock.training_started()
    time.sleep(0.4)  # no run finishes, nothing calls save
    entry = json.loads((tmp_path / "timing.json").read_text())[-1]
    assert entry["trained"] == 0 and 0.2 <= entry["training_s"] <= entry["wall_s"]
    clock.close()
    assert not clock._beat.is_alive()


def test_resume_into_an_older_versions_folder_writes_nothing(tmp_path):
    """A folder whose results.csv has another version's columns is refused before the run
    writes anything there: its versions.json, suite file and rows stay as they were, and no
    timing.json appears."""
    run_benchmark(_suite(), tmp_path, workers=1, fn=fake_episode, limit=1)
    (tmp_path / "timing.json").unlink()
    results = tmp_path / "results.csv"
    lines = results.read_text().splitlines()
    old_header = lines[0].replace(",brakes", "")  # a column this version added
    results.write_text("\n".join([old_header, *lines[1:]]) + "\n")
    (tmp_path / "versions.json").write_text('{"recon": "older"}\n')
    def files() -> dict[str, bytes]:  # the lock file holds the last holder's note, no data
        return {p.name: p.read_bytes() for p in tmp_path.iterdir()
                if p.is_file() and p.name != LOCK_FILE}

    before = files()
    with pytest.raises(ConfigError, match="header: columns differ"):
        run_benchmark(_suite(), tmp_path, workers=1, fn=fake_episode, resume=True)
    after = files()
    assert after == before
