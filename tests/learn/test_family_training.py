"""Training over a family: `recon train --family F` trains on the train split, selects on
validation, and resumes bit for bit (the world of an episode is a function of its seed)."""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch
import yaml
from learn_helpers import TINY_OPTIONS, assert_same_segments
from training_helpers import write_tiny_family

from toolkit.errors import ConfigError, ScenarioError
from toolkit.families import DrawSource, load_family
from toolkit.learn.checkpoint import load_checkpoint
from toolkit.learn.config import LearnerConfig
from toolkit.learn.run import make_env, make_eval_env, resume_training, start_training
from toolkit.learn.train import CHECKPOINT_FILE, CURVE_CSV, EVAL_CSV, Trainer

ENTITY_OPTIONS = TINY_OPTIONS + ("network=entities", "agent_id_input=false")


@pytest.fixture()
def tiny_family(tmp_path, tiny_scenario):
    """1-2 UAVs of tiny, the target anywhere 6 m from the start, entity observations."""
    return write_tiny_family(tmp_path, tiny_scenario)


def test_the_family_env_fields_replace_the_base_ones_and_are_checked(tiny_family) -> None:
    fam = load_family(tiny_family)
    scenario = DrawSource(fam, "train").scenario(0)
    assert scenario.env.observation == "entities" and scenario.env.max_teammates == 2
    data = yaml.safe_load(tiny_family.read_text())
    data["env"]["observation"] = "sets"
    tiny_family.write_text(yaml.safe_dump(data))
    with pytest.raises(ScenarioError) as err:
        load_family(tiny_family)
    assert err.value.file == str(tiny_family) and "observation" in err.value.field


def test_evaluations_fly_validation_worlds_and_training_train_worlds(tiny_family) -> None:
    info = {"kind": "family", "family": str(tiny_family), "split": "train",
            "selection_split": "validation"}
    cfg = LearnerConfig(method="vdn", network="entities", agent_id_input=False,
                        num_envs=2, hidden=16, eval_episodes=4)
    env, eval_env = make_env(info, cfg), make_eval_env(info, cfg)
    fam = load_family(tiny_family)
    trainer = Trainer(cfg, env, tiny_family.parent / "run", seed=3, eval_env=eval_env)
    first = trainer.evaluate()
    worlds = list(eval_env.worlds)
    again = trainer.evaluate()
    assert first == again and eval_env.worlds == worlds  # the same worlds every time
    valid, train = fam.model.split_range("validation"), fam.model.split_range("train")
    assert all(eval_env.source.index(w) in valid for w in worlds)
    trainer.collect(2)
    assert all(env.source.index(w) in train for w in env.worlds)
    assert trainer.episodes == 2 and not np.isnan(first["eval_success"])
    assert first["eval_agents_lost"] >= 0  # padded agents are not counted as lost


def test_a_family_run_resumes_bit_for_bit(tmp_path, tiny_family) -> None:
    full, cut = tmp_path / "full", tmp_path / "cut"
    for out, stop in ((full, None), (cut, 6)):
        start_training("vdn", out, family=tiny_family, episodes=8, overrides=ENTITY_OPTIONS,
                       progress=False, stop_after=stop)
    config = json.loads((full / "config.json").read_text())
    assert config["env"]["kind"] == "family" and len(config["env"]["family_sha256"]) == 64
    resume_training(cut, progress=False)
    assert (cut / CURVE_CSV).read_bytes() == (full / CURVE_CSV).read_bytes()
    assert (cut / EVAL_CSV).read_bytes() == (full / EVAL_CSV).read_bytes()
    wf, wc = load_checkpoint(full / CHECKPOINT_FILE), load_checkpoint(cut / CHECKPOINT_FILE)
    for key, value in wf["learner"]["agent"].items():
        assert torch.equal(value, wc["learner"]["agent"][key])
    assert_same_segments(full, cut)


def test_a_family_without_a_validation_split_is_refused(tmp_path, tiny_family) -> None:
    data = yaml.safe_load(tiny_family.read_text())
    data["splits"] = {"train": [0, 1000], "test": [1000, 1100]}
    tiny_family.write_text(yaml.safe_dump(data))
    with pytest.raises(ConfigError, match="validation"):
        start_training("vdn", tmp_path / "run", family=tiny_family, episodes=2,
                       overrides=ENTITY_OPTIONS, progress=False)
    assert not (tmp_path / "run").exists()
