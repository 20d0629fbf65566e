"""MAPPO and IPPO with the set-reading networks (``network: entities`` / ``deepsets``)."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from toolkit.errors import ConfigError
from toolkit.learn.config import ENTITY_NETWORKS, LearnerConfig
from toolkit.learn.entity_network import EntityAgentNetwork
from toolkit.learn.onpolicy.ppo import PPOLearner
from toolkit.learn.set_state import SetStateCritic
from toolkit.learn.toy import FlagGameBatch
from toolkit.learn.train import Trainer


def _cfg(method: str, network: str, **changes) -> LearnerConfig:
    opts = dict(method=method, network=network, agent_id_input=False, last_action_input=False,
                hidden=32, lr=0.003, lr_min=0.003, lr_decay=1.0, rollout_episodes=64,
                max_steps=1, gamma=0.9, eval_every=0, checkpoint_every=10**6)
    opts.update(changes)
    return LearnerConfig(**opts)


def _distribution(learner: PPOLearner, obs: np.ndarray) -> torch.Tensor:
    policy = learner.policy()
    logp, _ = policy.distribution(obs, np.full(obs.shape[:2], -1), policy.initial_hidden(1),
                                  None)
    return logp


@pytest.mark.parametrize("network", ENTITY_NETWORKS)
@pytest.mark.parametrize("method", ["mappo", "ippo"])
def test_the_actors_distribution_ignores_the_order_of_rows_and_padding(method, network
                                                                       ) -> None:
    env = FlagGameBatch(1, max_agents=5)
    learner = PPOLearner(_cfg(method, network), env.spec, np.random.default_rng(0), 0)
    assert isinstance(learner.actor, EntityAgentNetwork)
    rng = np.random.default_rng(3)
    obs = np.zeros((1, 5, env.spec.obs_dim), np.float32)
    obs[..., :2] = rng.random((1, 5, 2))
    rows = obs[..., 2:].reshape(1, 5, 4, 2)
    rows[..., 0] = rng.random((1, 5, 4))
    rows[..., :3, 1] = 1.0  # three real teammate rows, the last padded
    out = _distribution(learner, obs)
    shuffled = obs.copy()
    shuffled[..., 2:] = rows[:, :, [2, 0, 1, 3]].reshape(1, 5, 8)
    torch.testing.assert_close(_distribution(learner, shuffled), out)
    garbage = obs.copy()
    garbage[..., 2 + 3 * 2] = 50.0  # the padded row's feature; its mask stays 0
    torch.testing.assert_close(_distribution(learner, garbage), out)
    real = obs.copy()
    real[..., 2 + 3 * 2:] = (50.0, 1.0)
    assert (_distribution(learner, real) - out).abs().max() > 1e-4


def test_mappos_set_critic_gives_each_agent_its_slots_value() -> None:
    env = FlagGameBatch(8, max_agents=4)
    learner = PPOLearner(_cfg("mappo", "deepsets"), env.spec, np.random.default_rng(0), 0)
    assert isinstance(learner.critic, SetStateCritic)
    obs, state, alive = env.reset(seed=5)
    b = {"state": torch.from_numpy(state)[:, None], "obs": torch.from_numpy(obs)[:, None],
         "alive": torch.from_numpy(alive)[:, None]}
    v = learner._values(b)[:, 0]
    order = [3, 1, 0, 2]
    swapped = dict(b, state=b["state"].reshape(8, 1, 4, 2)[:, :, order].reshape(8, 1, 8),
                   alive=b["alive"][..., order])
    torch.testing.assert_close(learner._values(swapped)[:, 0], v[:, order])
    # death masking: every absent agent has the value of an all-zero state
    gone = v[~torch.from_numpy(alive)]
    assert len(gone) > 1 and torch.allclose(gone, gone[:1].expand_as(gone))
    with pytest.raises(ConfigError, match="critic.*state_obs"):
        PPOLearner(_cfg("mappo", "entities", critic="state_obs"), env.spec,
                   np.random.default_rng(0), 0)


def test_mappo_with_deep_sets_answers_for_every_team_size(tmp_path) -> None:
    trainer = Trainer(_cfg("mappo", "deepsets", num_envs=64), FlagGameBatch(64), tmp_path,
                      seed=0)
    trainer.run(episodes=64 * 10, progress=False)  # every answer right after 8 updates
    env = FlagGameBatch(512)
    obs, _, present = env.reset(seed=10**6)
    policy = trainer.learner.policy()
    actions, _ = policy.act(obs, np.full((512, 4), -1), policy.initial_hidden(512))
    right = (actions == env.answer()) | ~present
    for size in (2, 3, 4):
        team = env._size == size
        assert team.sum() > 50
        assert right[team].all(axis=1).mean() >= 0.95, size  # optimum 1, constant ~0.6
