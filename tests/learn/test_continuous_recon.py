"""MAPPO on recon_v0's continuous actions: the spec, a known optimum of the command map,
the value learners' refusal, and a continuous checkpoint flown by the harness."""

from __future__ import annotations

import numpy as np
import pytest
import yaml
from learn_helpers import TINY

from toolkit.envs.actions import ContinuousScale, continuous_commands
from toolkit.errors import ConfigError
from toolkit.learn.adapters import StepResult
from toolkit.learn.config import LearnerConfig
from toolkit.learn.policy import LearnedPolicy
from toolkit.learn.recon_adapter import ReconAdapter
from toolkit.learn.spec import EnvSpec
from toolkit.learn.train import POLICY_FILE, Trainer
from toolkit.scenario import load_scenario


@pytest.fixture()
def continuous_tiny(tmp_path):
    """tiny.yaml with ``env.actions: continuous``, written to a file."""
    data = yaml.safe_load(TINY.read_text())
    data["env"] = {"actions": "continuous"}
    path = tmp_path / "tiny_continuous.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


class SetpointGame:
    """One step: each of 2 UAVs sends a continuous recon command, mapped to a set-point by
    recon_v0's own map (tiny's scale); the team earns −Σ of the squared set-point errors
    from a goal (velocity in cruise speeds, altitude in spans; the heading is free).
    Optimum: the first three values of GOAL."""

    GOAL = np.array([[0.3, -0.2, 0.5, 0.0], [-0.2, 0.4, -0.6, 0.0]])

    def __init__(self, num_envs: int, scale: ContinuousScale) -> None:
        self.num_envs, self.scale = num_envs, scale
        self.spec = EnvSpec(n_agents=2, obs_dim=1, state_dim=1, n_actions=4, max_steps=1,
                            action_dim=4)
        self.want = continuous_commands(self.GOAL, np.zeros(2), scale).values[:, :3]

    def reset(self, seed: int):
        b = self.num_envs
        return np.ones((b, 2, 1), np.float32), np.ones((b, 1), np.float32), np.ones((b, 2), bool)

    def reset_copies(self, mask, seeds):
        return self.reset(0)

    def step(self, actions: np.ndarray) -> StepResult:
        b, s = self.num_envs, self.scale
        got = continuous_commands(actions, np.zeros((b, 2)), s).values[..., :3]
        unit = np.array([s.cruise_speed, s.cruise_speed, s.altitude_span])
        pay = -(((got - self.want) / unit) ** 2).sum(axis=(1, 2))
        return StepResult(
            obs=np.ones((b, 2, 1), np.float32), state=np.ones((b, 1), np.float32),
            alive=np.zeros((b, 2), bool), rewards=np.repeat((pay / 2)[:, None], 2, axis=1),
            terminated=np.ones(b, bool), truncated=np.zeros(b, bool))


def _cfg(**changes) -> LearnerConfig:
    opts = dict(method="mappo", lr=0.01, lr_min=0.01, lr_decay=1.0, hidden=16,
                rollout_episodes=16, eval_every=0, checkpoint_every=10**6, entropy_coef=0.0)
    opts.update(changes)
    return LearnerConfig(**opts)


def test_mappo_finds_the_set_points_of_a_known_optimum(tmp_path, continuous_tiny) -> None:
    sc = load_scenario(continuous_tiny)
    scale = ContinuousScale.of(sc.uavs, sc.env, sc.timing.decision_dt, 3.0)
    trainer = Trainer(_cfg(lr=0.02, lr_min=0.02), SetpointGame(8, scale), tmp_path, seed=0)
    result = trainer.run(episodes=800, progress=False)
    policy = trainer.learner.policy()
    actions, _ = policy.act(np.ones((1, 2, 1), np.float32), np.zeros((1, 2, 4), np.float32),
                            policy.initial_hidden(1))
    np.testing.assert_allclose(actions[0, :, :3], SetpointGame.GOAL[:, :3], atol=0.1)
    assert np.mean(result.returns[:80]) < -1.0 and np.mean(result.returns[-80:]) > -0.3


def test_the_recon_adapter_describes_continuous_actions(continuous_tiny) -> None:
    spec = ReconAdapter(continuous_tiny, 2).spec
    assert spec.continuous and spec.action_dim == 4 and not spec.masked
    assert EnvSpec.from_dict(spec.to_dict()) == spec


@pytest.mark.parametrize("method", ["vdn", "qmix", "idqn"])
def test_value_learners_refuse_a_continuous_scenario_in_one_located_line(
        tmp_path, continuous_tiny, method) -> None:
    from toolkit.learn.run import start_training

    with pytest.raises(ConfigError) as caught:
        start_training(method, tmp_path / "run", scenario=continuous_tiny, episodes=2,
                       progress=False)
    err = caught.value
    assert err.file == str(continuous_tiny) and err.field == "env.actions"
    assert method in err.reason and "mappo" in err.reason and "\n" not in str(err)
    assert not (tmp_path / "run" / "checkpoint.pt").exists()


def test_the_harness_flies_a_continuous_checkpoint_as_the_env_does(tmp_path,
                                                                   continuous_tiny) -> None:
    from toolkit.envs.vector import ReconVectorEnv
    from toolkit.eval.harness import run_episode

    cfg = _cfg(num_envs=2, eval_episodes=1, lr=0.001, lr_min=0.001)
    Trainer(cfg, ReconAdapter(continuous_tiny, 2), tmp_path, seed=0).run(
        episodes=4, progress=False)
    checkpoint = tmp_path / POLICY_FILE
    for seed in (0, 1):  # two harness episodes, each against the env flown by the policy
        flown = run_episode(continuous_tiny, LearnedPolicy(checkpoint), seed)
        assert flown.row["status"] == "ok" and flown.row["path_length_m"] > 1.0
        env = ReconVectorEnv(continuous_tiny, 1, seed=seed)
        obs, _, info = env.reset()
        policy = LearnedPolicy(checkpoint).policy
        hidden, last = policy.initial_hidden(1), np.zeros((1, 2, 4), np.float32)
        done = False
        while not done:
            last, hidden = policy.act(obs, last, hidden)
            obs, _, _, term, trunc, info = env.step(last)
            done = bool(term[0] or trunc[0])
        assert flown.row["steps"] == info["episode_length"][0]
        assert flown.row["team_return"] == pytest.approx(info["episode_return"][0], rel=1e-9)
