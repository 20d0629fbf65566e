"""The TD loss equals the paper's formula computed by hand (VDN, IDQN, double-Q, masks,
squared and Huber errors)."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from toolkit.learn.buffer import EpisodeReplay
from toolkit.learn.config import LearnerConfig
from toolkit.learn.learner import ValueDecompositionLearner
from toolkit.learn.spec import EnvSpec

SPEC = EnvSpec(n_agents=2, obs_dim=3, state_dim=2, n_actions=4, max_steps=3)


def batch_and_learner(method: str, double_q: bool, terminal: bool, dead_next: bool,
                      loss: str = "mse"):
    rng = np.random.default_rng(0)
    learner = ValueDecompositionLearner(
        LearnerConfig(method=method, double_q=double_q, hidden=8, gamma=0.9, loss=loss), SPEC,
        seed=1)
    with torch.no_grad():  # make the target network differ from the online one
        for p in learner.target_agent.parameters():
            p.add_(0.3 * torch.randn(p.shape, generator=torch.Generator().manual_seed(2)))
    replay = EpisodeReplay(1, 3, 2, 3, 2, rng)
    obs = rng.normal(size=(1, 4, 2, 3)).astype(np.float32)
    alive = np.ones((1, 4, 2), bool)
    if dead_next:
        alive[0, 2, 1] = False
    term = np.array([[False, terminal, False]])
    replay.add(obs, rng.normal(size=(1, 4, 2)), alive, np.array([[[1, 2], [3, 0], [0, 0]]]),
               np.array([[0.5, 2.0, 0.0]]), term, np.array([2]))
    batch = replay.sample_episodes(1)
    return learner, batch, obs


def q_of(net, obs_t, last):
    q, _ = net(torch.from_numpy(obs_t[None]), torch.tensor([last]))
    return q[0].detach().numpy().astype(np.float64)


@pytest.mark.parametrize("method", ["vdn", "idqn"])
@pytest.mark.parametrize("double_q", [False, True])
@pytest.mark.parametrize("terminal", [False, True])
@pytest.mark.parametrize("loss_kind", ["mse", "huber"])
def test_td_loss_matches_hand_computation(method, double_q, terminal, loss_kind) -> None:
    learner, batch, obs = batch_and_learner(method, double_q, terminal, dead_next=True,
                                            loss=loss_kind)
    loss = float(learner.td_loss(batch).detach())
    gamma, acts, rewards = 0.9, [[1, 2], [3, 0]], [0.5, 2.0]
    lasts = [[-1, -1], [1, 2], [3, 0]]
    alive_next = [[1, 1], [1, 0], [1, 1]]  # alive at steps 1 and 2 (UAV 1 lost at step 2)
    errors = []
    for t in range(2):
        q = q_of(learner.agent, obs[0, t], lasts[t])
        chosen = np.array([q[i, acts[t][i]] for i in range(2)])
        q_next = q_of(learner.target_agent, obs[0, t + 1], lasts[t + 1])
        if double_q:
            online_next = q_of(learner.agent, obs[0, t + 1], lasts[t + 1])
            v = np.array([q_next[i, online_next[i].argmax()] for i in range(2)])
        else:
            v = q_next.max(axis=1)
        v = v * np.array(alive_next[t])
        not_done = 0.0 if (terminal and t == 1) else 1.0
        if method == "vdn":
            errors.append(chosen.sum() - (rewards[t] + gamma * not_done * v.sum()))
        else:
            errors.extend(chosen - (rewards[t] + gamma * not_done * v))
    e = np.abs(np.array(errors))
    per = np.square(e) if loss_kind == "mse" else np.where(e <= 1.0, 0.5 * e * e, e - 0.5)
    assert loss == pytest.approx(float(np.mean(per)), rel=1e-5)
