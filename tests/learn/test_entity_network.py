"""The entity agent networks (network: entities, deepsets): sets in, order and padding out."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from learn_helpers import assert_flag_game_solved

from toolkit.learn.config import ENTITY_NETWORKS, LearnerConfig
from toolkit.learn.entity_network import POOLS, EntityAgentNetwork
from toolkit.learn.toy import FlagGameBatch
from toolkit.learn.train import Trainer

OWN = 5


@pytest.fixture(params=POOLS)
def pool(request) -> str:
    """Both ways of reading the sets: attention (entities) and Deep Sets (deepsets)."""
    return request.param


def _net(rows: tuple[int, int], seed: int = 0, pool: str = "attention") -> EntityAgentNetwork:
    torch.manual_seed(seed)
    sets = (("teammates", OWN, rows[0], 4), ("targets", OWN + 4 * rows[0], rows[1], 3))
    dim = OWN + 4 * rows[0] + 3 * rows[1]
    return EntityAgentNetwork(dim, 3, 6, 16, sets, agent_id_input=True, pool=pool)


def _obs(rows: tuple[int, int], real: tuple[int, int], seed: int = 1) -> np.ndarray:
    """(2, 3, D) observations: real rows first with mask 1, padded rows zero."""
    rng = np.random.default_rng(seed)
    parts = [rng.normal(size=(2, 3, OWN))]
    for width, count, n in ((4, rows[0], real[0]), (3, rows[1], real[1])):
        block = np.zeros((2, 3, count, width))
        block[:, :, :n, :-1] = rng.normal(size=(2, 3, n, width - 1))
        block[:, :, :n, -1] = 1.0
        parts.append(block.reshape(2, 3, -1))
    return np.concatenate(parts, axis=-1).astype(np.float32)


def _q(net: EntityAgentNetwork, obs: np.ndarray) -> torch.Tensor:
    with torch.no_grad():
        return net(torch.from_numpy(obs), torch.tensor([[0, -1, 5]] * 2))[0]


def test_output_does_not_depend_on_the_order_of_a_sets_rows(pool) -> None:
    net = _net((4, 3), pool=pool)
    obs = _obs((4, 3), (3, 3))
    moved = obs.copy()
    mates = moved[..., OWN:OWN + 16].reshape(2, 3, 4, 4)
    mates[:] = mates[:, :, [2, 0, 3, 1]]  # a padded row moves between real ones too
    targets = moved[..., OWN + 16:].reshape(2, 3, 3, 3)
    targets[:] = targets[:, :, [1, 2, 0]]
    assert not np.array_equal(moved, obs)
    torch.testing.assert_close(_q(net, moved), _q(net, obs), rtol=0, atol=1e-5)


def test_masked_rows_change_nothing_and_padding_is_free(pool) -> None:
    small, large = _net((2, 2), pool=pool), _net((5, 4), pool=pool)
    large.load_state_dict(small.state_dict())  # the weights do not depend on the rows
    obs_small = _obs((2, 2), (2, 1))
    q = _q(small, obs_small)
    # garbage in the features of a masked row changes nothing
    noisy = obs_small.copy()
    noisy[..., OWN + 8 + 3:OWN + 8 + 5] = (7.0, -3.0)  # target row 1: features, mask 0
    torch.testing.assert_close(_q(small, noisy), q, rtol=0, atol=1e-6)
    # the same entities with more padded rows
    obs_large = np.zeros((2, 3, large.obs_dim), np.float32)
    obs_large[..., :OWN + 8] = obs_small[..., :OWN + 8]
    obs_large[..., OWN + 20:OWN + 26] = obs_small[..., OWN + 8:]
    torch.testing.assert_close(_q(large, obs_large), q, rtol=0, atol=1e-5)
    # a real row does change the output (the test above could not pass trivially)
    obs_small[..., OWN + 8 + 5] = 1.0
    assert (_q(small, obs_small) - q).abs().max() > 1e-4


@pytest.mark.parametrize("network", ENTITY_NETWORKS)
def test_vdn_with_entity_sets_answers_for_every_team_size(tmp_path, network) -> None:
    cfg = LearnerConfig(
        method="vdn", network=network, agent_id_input=False, last_action_input=False,
        max_steps=1, replay_size=2048, batch_size=128, train_every=64, updates_per_train=4,
        learning_starts=128, epsilon_decay=1 / 1000, epsilon_min=0.05, hidden=32,
        lr_decay=1.0, gamma=0.9, checkpoint_every=10**6, eval_every=10**6,
    )
    trainer = Trainer(cfg, FlagGameBatch(64), tmp_path, seed=0)
    trainer.run(episodes=64 * 25, progress=False)
    assert_flag_game_solved(trainer.learner.agent)


def test_a_flat_observation_or_an_odd_width_is_one_located_line() -> None:
    from toolkit.errors import ConfigError
    from toolkit.learn.learner import build_agent
    from toolkit.learn.spec import EnvSpec

    flat = EnvSpec(n_agents=2, obs_dim=4, state_dim=1, n_actions=2, max_steps=1)
    with pytest.raises(ConfigError, match="learner: network: 'entities' needs an observation"):
        build_agent(LearnerConfig(network="entities"), flat)
    with pytest.raises(ConfigError, match="learner: hidden: must be a multiple of the 4"):
        EntityAgentNetwork(9, 2, 2, 18, (("teammates", 5, 2, 2),))
