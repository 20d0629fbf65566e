"""A suite entry trained once over a family (`train: {family: F}`): one run, in its own
folder, whose policy flies every scenario of the entry; located errors for a bad family."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from training_helpers import fake_runner, write_tiny_family

from toolkit.errors import ScenarioError, SuiteError
from toolkit.eval.suite import suite_from_dict
from toolkit.eval.training import train_methods
from toolkit.learn.run import train_for_bench
from toolkit.resources import shipped_path


@pytest.fixture()
def tiny_scenario() -> Path:
    """The shipped fast-test scenario."""
    return shipped_path("scenarios") / "tiny.yaml"


def _suite(folder: Path, family: str, only: list[str] | None = None):
    entry = {"name": "vdn", "train": {"episodes": 4, "family": family, "seeds": [0, 1]}}
    shielded = {**entry, "name": "vdn-shield"}
    if only:
        shielded["scenarios"] = only
    return suite_from_dict({
        "name": "fam", "scenarios": ["tiny", "open_field"], "seeds": 1,
        "methods": ["sweep", entry, shielded],
    }, folder / "fam.yaml")


def test_one_run_per_seed_over_the_family_flies_every_scenario(tmp_path, tiny_scenario):
    write_tiny_family(tmp_path, tiny_scenario)
    suite = _suite(tmp_path, "tinyfam.yaml", only=["tiny"])
    names = {p: Path(p).stem for p in suite.scenarios}
    calls: list = []
    specs = train_methods(suite, tmp_path, names, runner=fake_runner(calls))
    assert sorted(job.train_seed for job in calls) == [0, 1]  # vdn-shield shares the runs
    assert {Path(job.run_dir).relative_to(tmp_path).as_posix() for job in calls} == {
        "train/vdn/family-tinyfam/seed0", "train/vdn/family-tinyfam/seed1"}
    for seed in (0, 1):
        ckpt = str((tmp_path / f"train/vdn/family-tinyfam/seed{seed}/policy_best.pt").resolve())
        for path in suite.scenarios:
            assert specs[("vdn", path, seed)] == f"vdn={ckpt}"
        tiny = next(p for p in suite.scenarios if names[p] == "tiny")
        assert specs[("vdn-shield", tiny, seed)] == f"vdn-shield={ckpt}"
        assert not any(k[0] == "vdn-shield" and k[1] != tiny for k in specs)
        marker = json.loads((tmp_path / f"train/vdn/family-tinyfam/seed{seed}/trained.json"
                             ).read_text())
        assert marker["train"]["family"].endswith("tinyfam.yaml")
    again: list = []
    assert train_methods(suite, tmp_path, names, runner=fake_runner(again)) == specs
    assert again == []  # both runs reused


def test_a_bad_train_family_is_a_located_error(tmp_path, tiny_scenario):
    with pytest.raises(SuiteError) as err:
        _suite(tmp_path, "nofam")
    assert err.value.field == "methods.1.train.family" and "nofam" in err.value.reason
    write_tiny_family(tmp_path, tiny_scenario, splits={"train": [0, 100], "test": [100, 110]})
    with pytest.raises(SuiteError) as err:
        _suite(tmp_path, "tinyfam.yaml")
    assert err.value.field == "methods.1.train.family" and "validation" in err.value.reason
    (tmp_path / "tinyfam.yaml").write_text("name: tinyfam\nbase: tiny\nparameters: {x: 1}\n")
    with pytest.raises(ScenarioError) as bad:
        _suite(tmp_path, "tinyfam.yaml")
    assert bad.value.field.startswith("parameters")


def test_the_bench_hook_trains_over_thewrite_tiny_family(tmp_path, tiny_scenario):
    family = write_tiny_family(tmp_path, tiny_scenario)
    options = {"preset": "fast", "network": "deepsets", "agent_id_input": False,
               "num_envs": 2, "hidden": 16, "eval_every": 2, "eval_episodes": 2,
               "learning_starts": 10**6}
    ckpt = train_for_bench("vdn", "ignored.yaml", tmp_path / "run", 2, 0, options,
                           family=str(family))
    config = json.loads((tmp_path / "run" / "config.json").read_text())
    assert ckpt.is_file() and config["env"]["kind"] == "family"
    assert config["env"]["family"] == str(family) and config["episodes"] == 2
