"""The learner registry and protocol: a plug-in learner trains, resumes exactly and is
flown through the registry, and every method composes from a learner's name."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from toolkit.errors import ConfigError
from toolkit.learn.config import LearnerConfig
from toolkit.learn.policy import LearnedPolicy
from toolkit.learn.protocol import learner_class
from toolkit.learn.toy import MatrixGameBatch
from toolkit.learn.train import CURVE_CSV, POLICY_FILE, Trainer
from toolkit.methods import builtin, known_names

PLUGIN = "plugin_learner:TabularLearner"
#: A coordination game: (0, 0) pays 10, (1, 1) pays 4, a miscoordination nothing.
PAYOFF = np.array([[10.0, 0.0], [0.0, 4.0]])


def _cfg(**changes) -> LearnerConfig:
    opts = dict(method=PLUGIN, epsilon_max=1.0, epsilon_min=0.1, epsilon_anneal_steps=60,
                eval_every=6, eval_episodes=3, checkpoint_every=6)
    opts.update(changes)
    return LearnerConfig(**opts)


def test_a_plugin_learner_trains_to_the_best_joint_action(tmp_path) -> None:
    trainer = Trainer(_cfg(), MatrixGameBatch(PAYOFF, 3), tmp_path, seed=0)
    result = trainer.run(episodes=90, progress=False)
    assert result.updates > 0 and result.best_eval == pytest.approx(10.0)
    flown = LearnedPolicy(tmp_path / POLICY_FILE)  # rebuilt through the registry
    actions, _ = flown.policy.act(np.ones((1, 2, 1), np.float32), np.full((1, 2), -1), None)
    assert tuple(actions[0]) == (0, 0)
    assert torch.equal(flown.policy.q, trainer.learner.q)


def test_a_plugin_learner_resumes_exactly(tmp_path) -> None:
    full, cut = tmp_path / "full", tmp_path / "cut"
    Trainer(_cfg(), MatrixGameBatch(PAYOFF, 3), full, seed=1).run(episodes=24, progress=False)
    Trainer(_cfg(), MatrixGameBatch(PAYOFF, 3), cut, seed=1).run(
        episodes=24, progress=False, stop_after=15)  # killed after the checkpoint at 12
    resumed = Trainer(_cfg(), MatrixGameBatch(PAYOFF, 3), cut, seed=1)
    resumed.run(episodes=24, resume=True, progress=False)
    assert (full / CURVE_CSV).read_text() == (cut / CURVE_CSV).read_text()


def test_unknown_or_wrong_learners_are_user_errors() -> None:
    with pytest.raises(ConfigError, match="unknown learner 'vdm'"):
        LearnerConfig.from_dict({"method": "vdm"}, "train.yaml")
    with pytest.raises(ConfigError, match="is not a Learner"):
        learner_class("toolkit.scripted:ScriptedSweep")
    with pytest.raises(ConfigError, match="cannot import module"):
        learner_class("nosuch_module:Learner")


def test_methods_compose_from_any_learner() -> None:
    assert builtin("assign-qmix-shield").trains == "assign-qmix"
    assert builtin("idqn-shield").trains == "idqn"
    assert builtin("assign-idqn").trains is None
    assert {"vdn", "qmix-shield", "assign-qmix-shield", "assign-idqn"} <= set(known_names())
    plugin_shield = builtin(f"{PLUGIN}-shield")
    assert plugin_shield is not None and plugin_shield.trains == PLUGIN
    assert builtin(f"assign-{PLUGIN}").target == "baselines.hybrid:AssignedPolicy"
    assert builtin("sweep-shield") is None and builtin("toolkit.scripted:ScriptedSweep") is None
