"""Known-answer checks of the three learners on one-state cooperative matrix games."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from toolkit.learn.adapters import PettingZooAdapter
from toolkit.learn.config import LearnerConfig
from toolkit.learn.toy import ADDITIVE, NON_ADDITIVE, MatrixGame, MatrixGameBatch, additive_fit
from toolkit.learn.train import Trainer

EPISODES = 51_200
COPIES = 512


def uniform_config(method: str, **changes: object) -> LearnerConfig:
    """ε = 1 throughout (uniform exploration); lr decays to a low floor to settle the fit."""
    opts: dict[str, object] = dict(
        method=method, max_steps=1, replay_size=EPISODES, batch_size=1024, train_every=COPIES,
        updates_per_train=4, learning_starts=1024, epsilon_max=1.0, epsilon_min=1.0,
        lr=0.01, lr_decay=0.99985, lr_min=0.0001, hidden=32, checkpoint_every=10**6,
        loss="mse",  # the least-squares fits below are minimisers of the squared error
    )
    opts.update(changes)
    return LearnerConfig(**opts)


def train(cfg: LearnerConfig, payoff: np.ndarray, tmp_path, episodes: int = EPISODES) -> Trainer:
    trainer = Trainer(cfg, MatrixGameBatch(payoff, COPIES), tmp_path, seed=0)
    trainer.run(episodes=episodes, progress=False)
    return trainer


def agent_q(trainer: Trainer) -> np.ndarray:
    """Q_i(a) at the game's only state (first step: no previous action), shape (N, A)."""
    with torch.no_grad():
        q, _ = trainer.learner.agent(
            torch.ones(1, 2, 1), torch.full((1, 2), -1), trainer.learner.initial_hidden(1)
        )
    return q[0].numpy().astype(np.float64)


def test_additive_fit_is_least_squares() -> None:
    fit = additive_fit(NON_ADDITIVE)
    rows = np.repeat(np.arange(3), 3)
    cols = np.tile(np.arange(3), 3)
    design = np.zeros((9, 6))
    design[np.arange(9), rows] = 1.0
    design[np.arange(9), 3 + cols] = 1.0
    beta = np.linalg.lstsq(design, NON_ADDITIVE.reshape(-1), rcond=None)[0]
    np.testing.assert_allclose((design @ beta).reshape(3, 3), fit, atol=1e-9)


@pytest.mark.parametrize("network", ["mlp", "gru"])
def test_vdn_sum_matches_least_squares_additive_fit(tmp_path, network: str) -> None:
    trainer = train(uniform_config("vdn", network=network), NON_ADDITIVE, tmp_path)
    q = agent_q(trainer)
    q_sum = q[0][:, None] + q[1][None, :]
    err = np.abs(q_sum - additive_fit(NON_ADDITIVE)).max()
    assert err <= 0.02 * np.ptp(NON_ADDITIVE), (q_sum, err)
    # The additive fit cannot represent the optimum (0, 0): VDN's greedy choice is (2, 2).
    assert tuple(q.argmax(axis=1)) == (2, 2)


def test_idqn_learns_mean_payoff_over_partner(tmp_path) -> None:
    trainer = train(uniform_config("idqn"), NON_ADDITIVE, tmp_path)
    q = agent_q(trainer)
    expected = np.stack([NON_ADDITIVE.mean(axis=1), NON_ADDITIVE.mean(axis=0)])
    err = np.abs(q - expected).max()
    assert err <= 0.02 * np.ptp(NON_ADDITIVE), (q, expected)


@pytest.mark.parametrize("method", ["vdn", "qmix"])
def test_reaches_optimum_of_additive_game(tmp_path, method: str) -> None:
    cfg = uniform_config(method, epsilon_min=0.05, epsilon_decay=1.0 / 10_000)
    trainer = train(cfg, ADDITIVE, tmp_path, episodes=COPIES * 30)
    q = agent_q(trainer)
    best = np.unravel_index(ADDITIVE.argmax(), ADDITIVE.shape)
    assert tuple(q.argmax(axis=1)) == tuple(best)
    if method == "vdn":  # an additive game is represented exactly by the sum
        q_sum = q[0][:, None] + q[1][None, :]
        assert np.abs(q_sum - ADDITIVE).max() <= 0.02 * np.ptp(ADDITIVE)


def test_pettingzoo_adapter_trains_to_the_additive_optimum(tmp_path) -> None:
    """The generic ParallelEnv path (one copy at a time) learns the same game."""
    cfg = LearnerConfig(
        method="vdn", max_steps=1, replay_size=2000, batch_size=64, train_every=8,
        updates_per_train=1, learning_starts=64, epsilon_decay=1.0 / 1500,
        epsilon_min=0.05, hidden=16, checkpoint_every=10**6,
    )
    env = PettingZooAdapter(MatrixGame(ADDITIVE), max_steps=1)
    trainer = Trainer(cfg, env, tmp_path, seed=0)
    trainer.run(episodes=1500, progress=False)
    q = agent_q(trainer)
    assert tuple(q.argmax(axis=1)) == (2, 0)
