"""PettingZoo tasks of every kind a user brings: AEC, action masks, heterogeneous agents,
declared episode limits, factory arguments, and one-line errors for what is unsupported."""

from __future__ import annotations

import sys

import numpy as np
import pytest
import torch
from foreign_envs import (
    HET_BEST,
    MASKED_BEST,
    countdown_aec,
    hetero_game,
    masked_game,
)
from learn_helpers import ROOT

from toolkit.errors import ConfigError
from toolkit.learn.adapters import PettingZooAdapter, parse_env_args
from toolkit.learn.config import LearnerConfig
from toolkit.learn.train import Trainer


def quick_config(**changes: object) -> LearnerConfig:
    """ε from 1 to 0.05 over the first 1000 steps; small network; learning every 8 steps."""
    opts: dict[str, object] = dict(
        method="vdn", replay_size=4000, batch_size=64, train_every=8, updates_per_train=1,
        learning_starts=64, epsilon_decay=1.0 / 1000, epsilon_min=0.05, hidden=16,
        checkpoint_every=10**6, eval_every=0,
    )
    opts.update(changes)
    return LearnerConfig(**opts)


def greedy_first_actions(trainer: Trainer, avail: np.ndarray | None) -> tuple[int, ...]:
    """The greedy joint action at the first observation."""
    obs, _, _ = trainer.env.reset(0)
    policy = trainer.learner.policy()
    acts, _ = policy.act(obs, np.full((1, obs.shape[1]), -1), policy.initial_hidden(1), avail)
    return tuple(int(a) for a in acts[0])


def test_aec_factory_is_converted_and_learns_the_best_joint_action(tmp_path) -> None:
    env = PettingZooAdapter(countdown_aec(max_cycles=3), max_steps=None)
    assert env.spec.max_steps == 3 and env.limit_source == "env.max_cycles"
    trainer = Trainer(quick_config(), env, tmp_path, seed=0)
    result = trainer.run(episodes=600, progress=False)
    assert result.env_steps == 600 * 3  # every episode ran to the AEC env's own limit
    assert greedy_first_actions(trainer, None) == (2, 0)


@pytest.mark.parametrize("method", ["vdn", "idqn"])
def test_masked_actions_are_never_taken_and_the_best_available_is_learned(
        tmp_path, method) -> None:
    game = masked_game()
    env = PettingZooAdapter(game, max_steps=1)
    assert env.spec.masked
    trainer = Trainer(quick_config(method=method), env, tmp_path, seed=0)
    trainer.run(episodes=1200, progress=False)  # the game raises on any masked action
    taken = np.array(game.taken)
    assert len(taken) == 1200 and set(taken[:, 0]) == {1, 2} and set(taken[:, 1]) == {0, 1}
    env.reset(0)
    assert greedy_first_actions(trainer, env.action_mask()) == MASKED_BEST


def test_heterogeneous_agents_are_padded_and_padded_actions_unavailable(tmp_path) -> None:
    game = hetero_game()
    env = PettingZooAdapter(game, max_steps=1)
    assert (env.spec.obs_dim, env.spec.n_actions, env.spec.masked) == (3, 3, True)
    obs, _, _ = env.reset(0)
    np.testing.assert_array_equal(obs[0], [[1, 0, 0], [1, 1, 1]])  # zero-padded
    np.testing.assert_array_equal(env.action_mask()[0], [[1, 1, 0], [1, 1, 1]])
    trainer = Trainer(quick_config(), env, tmp_path, seed=0)
    trainer.run(episodes=1200, progress=False)  # the game raises on action 2 of agent 0
    assert {j[0] for j in game.taken} == {0, 1}
    env.reset(0)
    assert greedy_first_actions(trainer, env.action_mask()) == HET_BEST


def test_masked_next_action_max_in_the_td_target() -> None:
    """A two-step masked episode: the target of step 0 uses the best *available* action at
    step 1 (hand computation), under plain max and double-Q."""
    from toolkit.learn.buffer import EpisodeReplay
    from toolkit.learn.learner import ValueDecompositionLearner
    from toolkit.learn.spec import EnvSpec

    spec = EnvSpec(n_agents=1, obs_dim=2, state_dim=2, n_actions=3, max_steps=2, masked=True)
    for double_q in (False, True):
        cfg = LearnerConfig(method="vdn", max_steps=2, loss="mse", double_q=double_q,
                            hidden=8, agent_id_input=False, last_action_input=False)
        learner = ValueDecompositionLearner(cfg, spec, seed=0)
        replay = EpisodeReplay(1, 2, 1, 2, 2, np.random.default_rng(0), n_actions=3)
        obs = np.array([[[[1.0, 0.0]], [[0.0, 1.0]], [[0.0, 0.0]]]], np.float32)
        avail = np.ones((1, 3, 1, 3), bool)
        with torch.no_grad():
            q1 = learner.agent(torch.tensor([[[0.0, 1.0]]]), torch.tensor([[-1]]))[0][0, 0]
        masked_out = int(q1.argmax())  # make the best action at step 1 unavailable
        avail[0, 1, 0, masked_out] = False
        replay.add(obs, np.zeros((1, 3, 2)), np.ones((1, 3, 1), bool), np.array([[[1], [0]]]),
                   np.array([[0.5, 2.0]]), np.array([[False, True]]), np.array([2]), avail)
        batch = replay.sample_episodes(1)
        with torch.no_grad():
            q0 = learner.agent(torch.tensor([[[1.0, 0.0]]]), torch.tensor([[-1]]))[0][0, 0]
        best = q1.clone()
        best[masked_out] = -torch.inf
        target0 = 0.5 + 0.99 * float(best.max())  # online = target network before any update
        expected = ((float(q0[1]) - target0) ** 2 + (float(q1[0]) - 2.0) ** 2) / 2
        assert float(learner.td_loss(batch).detach()) == pytest.approx(expected, rel=1e-5)


def test_env_args_are_yaml_scalars_and_reach_the_factory() -> None:
    args = parse_env_args(["max_cycles=5", "n_agents=3", "name=abc", "flag=false", "x=0.5"])
    assert args == {"max_cycles": 5, "n_agents": 3, "name": "abc", "flag": False, "x": 0.5}
    with pytest.raises(ConfigError, match="NAME=VALUE"):
        parse_env_args(["5"])


def recon(monkeypatch, capsys, *args: str) -> tuple[int, str, str]:
    from toolkit.cli.app import main

    monkeypatch.setattr(sys, "argv", ["recon", *args])
    monkeypatch.chdir(ROOT)
    code = 0
    try:
        main()
    except SystemExit as exc:
        code = int(exc.code or 0)
    out = capsys.readouterr()
    return code, out.out, out.err


def test_cli_reads_the_limit_passes_args_and_flags_recon_defaults(
        tmp_path, monkeypatch, capsys) -> None:
    code, out, _ = recon(monkeypatch, capsys, "train", "--env", "foreign_envs:countdown_aec",
                         "--env-arg", "max_cycles=4", "--env-arg", "n_agents=3",
                         "--episodes", "4", "--out", str(tmp_path / "a"), "--no-progress")
    assert code == 0
    assert "max_steps" in out and "= 4 " in out.split("max_steps")[1].split("\n")[0]
    assert "[env.max_cycles]" in out
    assert "replay: 25000 episodes of up to 4 steps" in out  # 100,000 transitions / 4
    assert "lr" in out.split("warning:")[1] and "RECON DEFAULT" in out
    assert "trained 4 episodes (16 env steps" in out  # 3 agents, 4 cycles each
    code, out, _ = recon(monkeypatch, capsys, "train", "--env", "foreign_envs:countdown_aec",
                         "--preset", "epymarl", "--episodes", "2",
                         "--out", str(tmp_path / "b"), "--no-progress")
    assert code == 0 and "RECON DEFAULT" not in out and "warning:" not in out


@pytest.mark.parametrize(("args", "expect"), [
    (("--env", "foreign_envs:continuous_game"), "actions are continuous (try mappo or ippo)"),
    (("--env", "foreign_envs:masked_game", "--env-arg", "nope=1"), "does not take"),
    (("--env", "foreign_envs:masked_game", "--preset", "nope"), "unknown preset"),
])
def test_unsupported_envs_and_bad_args_are_one_line_errors(
        tmp_path, monkeypatch, capsys, args, expect) -> None:
    code, _, err = recon(monkeypatch, capsys, "train", *args, "--episodes", "2",
                         "--out", str(tmp_path / "x"), "--no-progress")
    assert code == 2 and err.count("\n") == 1 and expect in err, err


def test_preset_help_lists_every_preset(monkeypatch, capsys) -> None:
    from toolkit.learn.config import PRESETS

    _, out, _ = recon(monkeypatch, capsys, "train", "--help")
    flat = " ".join(out.split())
    for name in PRESETS:
        assert name in flat
    assert {"paper", "fast", "literal", "epymarl"} <= set(PRESETS)


def test_box_actions_are_scaled_onto_the_bounds_and_mappo_learns_the_reach_game(tmp_path) -> None:
    from foreign_envs import REACH_GOAL, reach_game

    env = PettingZooAdapter(reach_game(), max_steps=None)
    assert env.spec.continuous and env.spec.action_dim == 1 and not env.spec.masked
    lay = env.layouts[0]
    assert lay.env_action(np.array([-1.0]))[0] == 0.0 and lay.env_action(np.array([3.0]))[0] == 2.0
    assert lay.env_action(np.array([0.5]))[0] == pytest.approx(1.5)
    cfg = LearnerConfig(method="mappo", lr=0.01, lr_min=0.01, lr_decay=1.0, hidden=16,
                        rollout_episodes=16, entropy_coef=0.0, max_steps=1, eval_every=0,
                        checkpoint_every=10**6)
    trainer = Trainer(cfg, env, tmp_path, seed=0)
    trainer.run(episodes=800, progress=False)
    policy = trainer.learner.policy()
    obs, _, _ = env.reset(0)
    actions, _ = policy.act(obs, np.zeros((1, 2, 1), np.float32), policy.initial_hidden(1))
    flown = np.array([lay.env_action(actions[0, i])[0] for i, lay in enumerate(env.layouts)])
    np.testing.assert_allclose(flown, REACH_GOAL, atol=0.15)
