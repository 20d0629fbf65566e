"""The options EPyMARL's value-based algorithms need, and the preset that sets them."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from foreign_envs import MASKED_BEST, countdown_aec, masked_game

from toolkit.learn.adapters import PettingZooAdapter
from toolkit.learn.buffer import Batch
from toolkit.learn.config import LearnerConfig, preset
from toolkit.learn.learner import ValueDecompositionLearner
from toolkit.learn.normalise import RunningMeanStd
from toolkit.learn.schedule import epsilon_at
from toolkit.learn.spec import EnvSpec
from toolkit.learn.train import Trainer


def test_linear_epsilon_over_t_steps() -> None:
    cfg = LearnerConfig(epsilon_max=1.0, epsilon_min=0.05, epsilon_anneal_steps=50_000)
    assert epsilon_at(cfg, 0) == 1.0
    assert epsilon_at(cfg, 25_000) == pytest.approx(0.525)
    assert epsilon_at(cfg, 50_000) == pytest.approx(0.05)
    assert epsilon_at(cfg, 10**7) == pytest.approx(0.05)


def test_running_mean_std_matches_the_pooled_moments() -> None:
    rng = np.random.default_rng(0)
    parts = [rng.normal(3.0, 2.0, size=n) for n in (5, 40, 1, 200)]
    stats = RunningMeanStd(epsilon=0.0 + 1e-12)
    for p in parts:
        stats.update(torch.from_numpy(p))
    pooled = np.concatenate(parts)
    assert float(stats.mean) == pytest.approx(pooled.mean(), rel=1e-9)
    assert float(stats.var) == pytest.approx(pooled.var(), rel=1e-9)
    x = torch.tensor([1.0, 5.0])
    expected = (x.double() - pooled.mean()) / pooled.std()
    np.testing.assert_allclose(stats.standardise(x).numpy(), expected.numpy(), rtol=1e-6)


def one_step_batch(rewards: list[float]) -> Batch:
    """Terminal one-step transitions of one agent with one observation feature."""
    b = len(rewards)
    return Batch(
        obs=torch.ones(b, 2, 1, 1), state=torch.ones(b, 2, 1),
        alive=torch.ones(b, 2, 1, dtype=torch.bool),
        last_action=torch.full((b, 2, 1), -1), actions=torch.zeros(b, 1, 1, dtype=torch.long),
        reward=torch.tensor(rewards).reshape(b, 1), terminated=torch.ones(b, 1, dtype=torch.bool),
        mask=torch.ones(b, 1, dtype=torch.bool))


def test_standardised_rewards_enter_the_td_target() -> None:
    spec = EnvSpec(n_agents=1, obs_dim=1, state_dim=1, n_actions=2, max_steps=1)
    cfg = LearnerConfig(method="vdn", max_steps=1, loss="mse", standardise_rewards=True,
                        agent_id_input=False, last_action_input=False, hidden=4)
    learner = ValueDecompositionLearner(cfg, spec, seed=0)
    rewards = [10.0, 20.0, 60.0]
    with torch.no_grad():
        q = float(learner.agent(torch.ones(1, 1, 1), torch.full((1, 1), -1))[0][0, 0, 0])
    r = np.array(rewards)
    z = (r - r.mean()) / r.std()  # the first batch all but replaces the prior
    expected = float(np.mean((q - z) ** 2))
    loss = float(learner.td_loss(one_step_batch(rewards)).detach())
    assert loss == pytest.approx(expected, rel=1e-3)
    state = learner.state_dict()["reward_stats"]
    assert float(state["mean"]) == pytest.approx(r.mean(), rel=1e-4)


def test_hard_target_update_every_k_updates() -> None:
    spec = EnvSpec(n_agents=1, obs_dim=1, state_dim=1, n_actions=2, max_steps=1)
    cfg = LearnerConfig(method="vdn", max_steps=1, target_update_every=3, hidden=4, lr=0.05)
    learner = ValueDecompositionLearner(cfg, spec, seed=0)

    def same() -> bool:
        return all(torch.equal(a, b) for a, b in zip(
            learner.agent.parameters(), learner.target_agent.parameters(), strict=True))

    history = []
    for _ in range(7):
        learner.update(one_step_batch([1.0, 2.0]))
        history.append(same())
    assert history == [False, False, True, False, False, True, False]


def test_learning_after_the_episode_is_stored_waits_for_a_minibatch(tmp_path) -> None:
    """One update per episode, the first once the replay holds ``episode_batch`` episodes,
    each on whole episodes drawn without replacement (MLP included)."""
    cfg = LearnerConfig(method="vdn", max_steps=3, episode_batch=4, learn_after_store=True,
                        updates_per_train=1, learning_starts=0, replay_episodes=50,
                        checkpoint_every=10**6, eval_every=0, hidden=8)
    trainer = Trainer(cfg, PettingZooAdapter(countdown_aec(3), None), tmp_path, seed=0)
    seen: list[tuple[int, ...]] = []
    draw = trainer.replay.sample_episodes

    def spy(count: int) -> Batch:
        batch = draw(count)
        seen.append(tuple(batch.actions.shape[:2]))
        return batch

    trainer.replay.sample_episodes = spy  # type: ignore[method-assign]
    trainer.run(episodes=10, progress=False)
    assert trainer.learner.updates == 7  # after episodes 4, 5, …, 10
    assert seen == [(4, 3)] * 7  # 4 whole episodes of 3 steps each time
    assert trainer.replay.capacity == 50


def test_epymarl_preset_values_are_epymarls() -> None:
    vdn = preset("epymarl", "vdn")
    expect = dict(network="mlp", hidden=64, lr=0.0005, lr_decay=1.0, optimizer="adam",
                  grad_clip=10.0, gamma=0.99, double_q=True, loss="mse",
                  target_update_every=200, epsilon_max=1.0, epsilon_min=0.05,
                  epsilon_anneal_steps=50_000, replay_episodes=5000, episode_batch=32,
                  standardise_rewards=True, learn_after_store=True, updates_per_train=1,
                  agent_id_input=True, last_action_input=False, num_envs=1)
    assert {k: getattr(vdn, k) for k in expect} == expect
    iql = preset("epymarl", "idqn")
    assert (iql.network, iql.hidden, iql.lr, iql.epsilon_anneal_steps) == (
        "gru", 128, 0.0003, 200_000)
    qmix = preset("epymarl", "qmix")
    assert (qmix.mixer_embed, qmix.hypernet_hidden, qmix.network) == (32, 64, "mlp")


def test_epymarl_preset_learns_the_masked_game(tmp_path) -> None:
    cfg = preset("epymarl", "vdn").replace(epsilon_anneal_steps=400, target_update_every=20,
                                           eval_every=0, checkpoint_every=10**6, max_steps=1)
    env = PettingZooAdapter(masked_game(), max_steps=1)
    trainer = Trainer(cfg, env, tmp_path, seed=0)
    trainer.run(episodes=600, progress=False)
    obs, _, _ = env.reset(0)
    policy = trainer.learner.policy()
    acts, _ = policy.act(obs, np.full((1, 2), -1), policy.initial_hidden(1), env.action_mask())
    assert tuple(acts[0]) == MASKED_BEST
