"""A suite entry trained on several seeds: located errors for bad seed lists, one training
run (own folder, marker, checkpoint) per seed, reused on resume, and episode rows that carry
the training seed through ``results.csv``."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from training_helpers import fake_runner

from toolkit.errors import SuiteError
from toolkit.eval.benchmark import make_tasks, run_benchmark
from toolkit.eval.metrics import COLUMNS
from toolkit.eval.results import (
    RESULT_COLUMNS,
    ResultsWriter,
    read_results,
    row_key,
    upgrade_header,
    write_sorted,
)
from toolkit.eval.suite import suite_from_dict
from toolkit.eval.training import train_methods

SEEDS = [0, 1, 2]


def _suite(train: dict | None = None):
    train = train or {"episodes": 5, "seeds": SEEDS}
    return suite_from_dict({
        "name": "seeds", "scenarios": ["tiny"], "seeds": 2, "keep_logs": 1,
        "methods": ["sweep", {"name": "vdn", "train": train},
                    {"name": "vdn-shield", "train": train}],
    }, "seeds.yaml")


@pytest.mark.parametrize(("seeds", "field", "reason"), [
    ([0, 0], "methods.1.train.seeds", "seeds repeat"),
    ([], "methods.1.train.seeds", "at least 1"),
    ([-1], "methods.1.train.seeds", "must be in 0.."),
    (True, "methods.1.train.seeds", "positive integer or a list"),
    (0, "methods.1.train.seeds", "positive integer or a list"),
    ("0-4", "methods.1.train.seeds", "positive integer or a list"),
    (["a"], "methods.1.train.seeds.0", "valid integer"),
])
def test_bad_training_seeds_are_located_errors(seeds, field, reason):
    with pytest.raises(SuiteError) as err:
        _suite({"episodes": 5, "seeds": seeds})
    assert err.value.field == field and reason in err.value.reason
    assert str(err.value).startswith("seeds.yaml: ")


def test_seed_and_seeds_together_are_refused_and_an_int_counts_seeds():
    with pytest.raises(SuiteError) as err:
        _suite({"episodes": 5, "seed": 1, "seeds": [0, 1]})
    assert err.value.field == "methods.1.train" and "not both" in err.value.reason
    assert _suite({"episodes": 5, "seeds": 3}).methods[1].train.train_seeds() == (0, 1, 2)
    one = _suite({"episodes": 5, "seed": 4}).methods[1].train
    assert one.train_seeds() == (4,) and "seeds" not in one.model_dump(exclude_none=True)


def test_one_run_per_seed_in_its_own_folder_shared_by_the_shielded_entry_and_reused(tmp_path):
    suite = _suite()
    names = {p: Path(p).stem for p in suite.scenarios}
    calls: list = []
    specs = train_methods(suite, tmp_path, names, runner=fake_runner(calls))
    assert sorted(job.train_seed for job in calls) == SEEDS  # vdn-shield shares vdn's runs
    path = suite.scenarios[0]
    for k in SEEDS:
        run = tmp_path / "train" / "vdn" / "tiny" / f"seed{k}"
        assert json.loads((run / "trained.json").read_text())["train"]["seed"] == k
        assert (run / "policy_best.pt").read_text() == str(k)
        for label in ("vdn", "vdn-shield"):
            assert specs[(label, path, k)] == f"{label}={(run / 'policy_best.pt').resolve()}"
    assert specs[("sweep", path, None)] == "sweep"
    calls.clear()
    assert train_methods(suite, tmp_path, names, runner=fake_runner(calls)) == specs
    assert calls == []

    tasks = make_tasks(suite, tmp_path, specs, names)
    keys = [t.key for t in tasks]
    assert len(keys) == len(set(keys)) == 2 * (1 + 2 * len(SEEDS))
    vdn = [t for t in tasks if t.label == "vdn"]
    assert sorted({t.train_seed for t in vdn}) == SEEDS
    assert all(t.spec == specs[("vdn", path, t.train_seed)] for t in vdn)
    kept = [(t.label, t.train_seed, t.seed) for t in tasks if t.log_path]
    assert kept == [("sweep", None, 0), ("vdn", 0, 0), ("vdn-shield", 0, 0)]


@pytest.mark.parametrize("written", [
    {"episodes": 5, "options": {}, "seed": 0},  # before train.seeds and train.family existed
    {"episodes": 5, "options": {}, "seed": 0, "seeds": None},  # seeds written as null
    {"episodes": 5, "options": {}, "seed": 0, "seeds": None, "family": None},
])
def test_a_run_marked_by_an_earlier_version_is_reused(tmp_path, written):
    suite = _suite({"episodes": 5, "seed": 0})
    names = {p: Path(p).stem for p in suite.scenarios}
    run = tmp_path / "train" / "vdn" / "tiny"
    run.mkdir(parents=True)
    (run / "policy_best.pt").write_text("old")
    marker = {"method": "vdn", "train": written, "checkpoint": "policy_best.pt"}
    (run / "trained.json").write_text(json.dumps(marker))
    calls: list = []
    specs = train_methods(suite, tmp_path, names, runner=fake_runner(calls))
    assert calls == []
    assert specs[("vdn", suite.scenarios[0], 0)] == f"vdn={(run / 'policy_best.pt').resolve()}"

    # another budget in the marker is another run: trained again
    marker["train"] = {**written, "episodes": 6}
    (run / "trained.json").write_text(json.dumps(marker))
    train_methods(suite, tmp_path, names, runner=fake_runner(calls))
    assert [job.train_seed for job in calls] == [0]


def _row(method: str, train_seed: int | None, seed: int) -> dict:
    row = {c: 0 for c in COLUMNS}
    row.update(scenario="tiny", method=method, seed=seed, energy_J=1.5)
    return row if train_seed is None else {**row, "train_seed": train_seed}


def test_train_seed_round_trips_and_an_old_file_gains_the_column(tmp_path):
    path = tmp_path / "results.csv"
    with ResultsWriter(path) as out:
        for row in (_row("vdn", 2, 0), _row("sweep", None, 0), _row("vdn", 0, 0)):
            out.write(row)
    rows = read_results(path)
    assert [row_key(r) for r in rows] == [("tiny", "vdn", 2, 0), ("tiny", "sweep", None, 0),
                                         ("tiny", "vdn", 0, 0)]
    write_sorted(path, rows)
    assert [row_key(r) for r in read_results(path)] == [
        ("tiny", "sweep", None, 0), ("tiny", "vdn", 0, 0), ("tiny", "vdn", 2, 0)]
    assert path.read_text().splitlines()[0] == ",".join(RESULT_COLUMNS)

    old = tmp_path / "old.csv"
    cells = [str(_row("vdn", None, 0)[c]) for c in COLUMNS]
    old.write_text(",".join(COLUMNS) + "\n" + ",".join(cells) + "\n")
    assert upgrade_header(old, {"vdn": 0, "sweep": None})
    assert [row_key(r) for r in read_results(old)] == [("tiny", "vdn", 0, 0)]
    assert not upgrade_header(old, {"vdn": 0})  # already upgraded: left alone


def test_a_suite_trains_one_real_run_per_seed_and_rows_carry_it(tmp_path):
    options = {"num_envs": 2, "checkpoint_every": 2, "learning_starts": 60, "train_every": 40,
               "batch_size": 64, "updates_per_train": 2, "hidden": 32, "eval_every": 2,
               "eval_episodes": 2}
    suite = suite_from_dict({
        "name": "t", "scenarios": ["tiny"], "seeds": 1, "keep_logs": 0,
        "methods": [{"name": "idqn", "train": {"episodes": 2, "seeds": [0, 1],
                                               "options": options}}],
    }, "t.yaml")
    out = tmp_path / "run"
    run = run_benchmark(suite, out, workers=1)
    assert run.ran == 2
    assert [row_key(r) for r in read_results(out / "results.csv")] == [
        ("tiny", "idqn", 0, 0), ("tiny", "idqn", 1, 0)]
    curves = []
    for k in (0, 1):
        folder = out / "train" / "idqn" / "tiny" / f"seed{k}"
        assert json.loads((folder / "config.json").read_text())["seed"] == k
        curves.append((folder / "curve.csv").read_text())
    assert curves[0] != curves[1]  # two seeds, two runs
    again = run_benchmark(suite, out, workers=1, resume=True)
    assert again.ran == 0 and len(again.rows) == 2
