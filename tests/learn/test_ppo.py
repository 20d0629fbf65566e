"""MAPPO and IPPO: PPO's pieces against hand-computed values, a cooperative matrix game with
a known optimum, the centralised value, and an exact resume."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch
from learn_helpers import killed_and_resumed

from toolkit.learn.config import LearnerConfig, preset
from toolkit.learn.onpolicy.ppo import PPOLearner, sample
from toolkit.learn.onpolicy.ppo_math import (
    ValueNormaliser,
    clipped_surrogate,
    clipped_value_loss,
    gae,
)
from toolkit.learn.protocol import Episodes
from toolkit.learn.spec import EnvSpec
from toolkit.learn.toy import MatrixGameBatch
from toolkit.learn.train import Trainer

F64 = torch.float64


def test_gae_matches_the_hand_computed_advantages() -> None:
    """γ = 0.9, λ = 0.8; rewards 1, 0, 2 and values 0.5, 0.2, 0.1 (+ 0.4 after the end).
    Terminated: δ = (0.68, −0.11, 1.9), A_2 = 1.9, A_1 = −0.11 + 0.72·1.9 = 1.258,
    A_0 = 0.68 + 0.72·1.258 = 1.58576. Truncated: the last step bootstraps 0.9·0.4, so
    A_2 = 2.26, A_1 = 1.5172, A_0 = 1.772384. Two steps then terminated (one step padding):
    A_1 = −0.2, A_0 = 0.68 − 0.72·0.2 = 0.536, A_2 = 0."""
    reward = torch.tensor([[1.0, 0.0, 2.0], [1.0, 0.0, 2.0], [1.0, 0.0, 0.0]], dtype=F64)
    value = torch.tensor([[0.5, 0.2, 0.1, 0.4]] * 3, dtype=F64).unsqueeze(-1)
    terminated = torch.tensor([[0, 0, 1], [0, 0, 0], [0, 1, 0]], dtype=torch.bool)
    mask = torch.tensor([[1, 1, 1], [1, 1, 1], [1, 1, 0]], dtype=torch.bool)
    adv, target = gae(reward, value, terminated, mask, gamma=0.9, lam=0.8)
    want = torch.tensor([[1.58576, 1.258, 1.9], [1.772384, 1.5172, 2.26], [0.536, -0.2, 0.0]],
                        dtype=F64)
    torch.testing.assert_close(adv[..., 0], want, rtol=0, atol=1e-12)
    torch.testing.assert_close(target[..., 0], (want + value[:, :3, 0]) * mask, rtol=0,
                               atol=1e-12)


def test_clipped_surrogate_matches_the_hand_computed_loss() -> None:
    """Ratios 1.5, 0.5, 1.1 with advantages 1, −1, 2 and ε = 0.2: the terms are
    min(1.5, 1.2) = 1.2, min(−0.5, −0.8) = −0.8 and 2.2; the loss is minus their mean."""
    logp_old = torch.zeros(3, dtype=F64)
    logp = torch.log(torch.tensor([1.5, 0.5, 1.1], dtype=F64))
    adv = torch.tensor([1.0, -1.0, 2.0], dtype=F64)
    loss = clipped_surrogate(logp, logp_old, adv, 0.2, torch.ones(3, dtype=F64))
    assert float(loss) == pytest.approx(-(1.2 - 0.8 + 2.2) / 3, abs=1e-12)
    masked = clipped_surrogate(logp, logp_old, adv, 0.2, torch.tensor([1.0, 1.0, 0.0], dtype=F64))
    assert float(masked) == pytest.approx(-0.2, abs=1e-12)


def test_clipped_value_loss_takes_the_worse_of_clipped_and_unclipped() -> None:
    """v_old 1, v 2, target 1.5: (0.5² vs 0.3²) → 0.25; v_old 1, v 1.1, target 2: inside the
    clip → 0.81; v_old 0, v 1, target 1: unclipped 0, clipped to 0.2 → 0.64."""
    v_old = torch.tensor([1.0, 1.0, 0.0], dtype=F64)
    v = torch.tensor([2.0, 1.1, 1.0], dtype=F64)
    target = torch.tensor([1.5, 2.0, 1.0], dtype=F64)
    ones = torch.ones(3, dtype=F64)
    assert float(clipped_value_loss(v, v_old, target, 0.2, ones)) == pytest.approx(
        (0.25 + 0.81 + 0.64) / 3, abs=1e-12)
    assert float(clipped_value_loss(v, v_old, target, 0.0, ones)) == pytest.approx(
        (0.25 + 0.81 + 0.0) / 3, abs=1e-12)


def test_value_normalisation_standardises_by_the_running_moments() -> None:
    """Targets 1, 2, 3, 4 (mean 2.5, variance 1.25) folded into the prior (mean 0, variance
    1, count 1e-4): mean 10 / 4.0001, variance (1e-4·1 + 4·1.25 + 2.5²·1e-4·4 / 4.0001) /
    4.0001 (Chan et al.); 4 normalises to (4 − mean) / √variance, and back exactly."""
    norm = ValueNormaliser()
    norm.update(torch.tensor([1.0, 2.0, 3.0, 4.0]))
    total = 4.0001
    mean, var = 10.0 / total, (1e-4 + 5.0 + 6.25 * 4e-4 / total) / total
    assert float(norm.stats.mean) == pytest.approx(mean, rel=1e-12)
    assert float(norm.stats.var) == pytest.approx(var, rel=1e-12)
    assert var == pytest.approx(1.25, rel=2e-4)
    x = torch.tensor([4.0, -3.0], dtype=F64)
    assert float(norm.normalise(x)[0]) == pytest.approx((4.0 - mean) / math.sqrt(var),
                                                        rel=1e-12)
    torch.testing.assert_close(norm.denormalise(norm.normalise(x)), x, rtol=0, atol=1e-12)


def test_sampling_follows_the_probabilities_and_never_draws_a_zero() -> None:
    logp = torch.log(torch.tensor([[[0.2, 0.0, 0.8]]])).expand(4000, 1, 3)
    draws = sample(logp, np.random.default_rng(0))
    assert not (draws == 1).any()
    assert (draws == 2).mean() == pytest.approx(0.8, abs=0.03)  # 4.7 s.d. of 4000 draws


#: Coordination game with its optimum at (0, 0) paying 5 (the others pay 1 or 2).
PAYOFF = np.array([[5.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 2.0]])


def _cfg(method: str, **changes) -> LearnerConfig:
    opts = dict(method=method, lr=0.001, lr_min=0.001, lr_decay=1.0, hidden=16,
                rollout_episodes=16, eval_every=0, checkpoint_every=10**6)
    opts.update(changes)
    return LearnerConfig(**opts)


@pytest.mark.parametrize("method", ["mappo", "ippo"])
def test_ppo_finds_the_optimum_of_a_cooperative_matrix_game(tmp_path, method) -> None:
    trainer = Trainer(_cfg(method), MatrixGameBatch(PAYOFF, 8), tmp_path, seed=0)
    result = trainer.run(episodes=800, progress=False)
    policy = trainer.learner.policy()
    actions, _ = policy.act(np.ones((1, 2, 1), np.float32), np.full((1, 2), -1),
                            policy.initial_hidden(1))
    assert tuple(actions[0]) == (0, 0)
    # sampled actions: above the 2 of the next-best equilibrium (uniform play earns 8 / 9)
    assert np.mean(result.returns[-80:]) > 3.0


@pytest.mark.parametrize("method", ["mappo", "ippo"])
def test_the_paper_preset_takes_forty_adam_steps_per_update(tmp_path, method) -> None:
    """Preset ``paper``: 10 epochs × 4 minibatches of the 16 waiting episodes (4 each),
    every episode in one minibatch per epoch; EPyMARL's preset keeps its 4 × 1."""
    cfg = preset("paper", method).replace("test", rollout_episodes=16, eval_every=0,
                                           checkpoint_every=10**6, hidden=16)
    trainer = Trainer(cfg, MatrixGameBatch(PAYOFF, 8), tmp_path, seed=0)
    sizes: list[int] = []
    step = trainer.learner._step

    def counted(mb, *args):
        sizes.append(len(mb["length"]))
        return step(mb, *args)

    trainer.learner._step = counted
    trainer.run(episodes=16, progress=False)
    assert trainer.learner.updates == 1 and sizes == [4] * 40
    assert preset("epymarl", method).ppo_epochs * preset("epymarl", method).ppo_minibatches == 4


def test_mappo_values_read_the_state_and_ippo_values_the_observation() -> None:
    spec = EnvSpec(n_agents=2, obs_dim=3, state_dim=5, n_actions=2, max_steps=2)
    batch = {"obs": torch.rand(1, 3, 2, 3), "state": torch.rand(1, 3, 5),
             "alive": torch.tensor([[[True, True], [True, False], [True, False]]])}
    rng = np.random.default_rng(0)
    mappo = PPOLearner(_cfg("mappo"), spec, rng, 0)._critic_inputs(batch)
    ippo = PPOLearner(_cfg("ippo"), spec, rng, 0)._critic_inputs(batch)
    both = PPOLearner(_cfg("mappo", critic="state_obs"), spec, rng, 0)._critic_inputs(batch)
    torch.testing.assert_close(mappo[0, 0, 1], batch["state"][0, 0])
    torch.testing.assert_close(ippo[0, 0, 1], batch["obs"][0, 0, 1])
    torch.testing.assert_close(both[0, 0, 0], torch.cat([batch["state"][0, 0],
                                                        batch["obs"][0, 0, 0]]))
    assert float(mappo[0, 1, 1].abs().sum()) == 0.0  # death masking: a lost agent sees zeros
    assert PPOLearner.uses_state(_cfg("mappo")) and not PPOLearner.uses_state(_cfg("ippo"))


@pytest.mark.parametrize("action_dim", [0, 2])
def test_a_policy_rebuilt_from_saved_actor_weights_acts_as_the_learner_does(action_dim) -> None:
    """load_policy gives the deterministic policy of the weights it is handed: the same
    actions and recurrent states over two steps, from a fresh network built with another
    seed (so unloaded weights would show)."""
    spec = EnvSpec(n_agents=3, obs_dim=4, state_dim=5, n_actions=4, max_steps=2,
                   action_dim=action_dim)
    cfg = _cfg("mappo", network="gru")
    learner = PPOLearner(cfg, spec, np.random.default_rng(0), 7)
    own = learner.policy()
    with torch.random.fork_rng(devices=[]):
        torch.manual_seed(99)
        rebuilt = PPOLearner.load_policy(cfg, spec, own.state_dict())
    obs = np.random.default_rng(1).standard_normal((2, 3, 4)).astype(np.float32)
    last = (np.zeros((2, 3, action_dim), np.float32) if action_dim
            else np.full((2, 3), -1))
    h_own, h_new = own.initial_hidden(2), rebuilt.initial_hidden(2)
    for _ in range(2):
        a_own, h_own = own.act(obs, last, h_own)
        a_new, h_new = rebuilt.act(obs, last, h_new)
        np.testing.assert_array_equal(a_new, a_own)
        torch.testing.assert_close(h_new, h_own, rtol=0, atol=0)
        last = a_own
        obs = obs[:, ::-1].copy()
    assert not rebuilt.actor.training


@pytest.mark.parametrize("restart", ["lockstep", "auto"])
def test_a_killed_mappo_run_resumes_bit_for_bit(tmp_path, restart) -> None:
    cfg = _cfg("mappo", network="gru", rollout_episodes=5, checkpoint_every=8,
               vector_reset=restart)
    # killed after 28 episodes: the checkpoint at 24 holds 4 episodes waiting for an update
    again, resumed = killed_and_resumed(cfg, tmp_path)
    for key, value in again.learner.actor.state_dict().items():
        assert torch.equal(value, resumed.learner.actor.state_dict()[key])


def _episodes(k: int, t: int, seed: int) -> Episodes:
    """K finished episodes of T steps of a 2-agent, 3-action env, with log-probabilities."""
    g = np.random.default_rng(seed)
    return Episodes(
        obs=g.random((k, t + 1, 2, 3), np.float32), state=g.random((k, t + 1, 5), np.float32),
        alive=np.ones((k, t + 1, 2), bool), actions=g.integers(0, 3, (k, t, 2)),
        reward=g.random((k, t), np.float32), terminated=np.eye(1, t, t - 1, bool).repeat(k, 0),
        length=np.full(k, t), extras={"logp": np.full((k, t, 2), np.log(1 / 3), np.float32)})


@pytest.mark.parametrize("old_format", [False, True])
def test_episodes_waiting_in_a_checkpoint_train_after_it_is_loaded(tmp_path, old_format) -> None:
    """A checkpoint taken with 3 episodes waiting (rollout 4) and loaded by a new learner:
    each waiting episode's length is one number again, and the update the 4th episode
    triggers gives the same losses as the learner that never stopped. ``old_format``: the
    lengths saved with shape (1,), as checkpoints written before the fix hold them."""
    spec = EnvSpec(n_agents=2, obs_dim=3, state_dim=5, n_actions=3, max_steps=4)
    cfg = _cfg("mappo", rollout_episodes=4)
    first = PPOLearner(cfg, spec, np.random.default_rng(1), 0)
    first.observe(_episodes(3, 4, seed=2))
    data = first.state_dict()
    if old_format:
        for item in data["pending"]:
            item["length"] = item["length"].reshape(1)
    torch.save(data, tmp_path / "learner.pt")
    second = PPOLearner(cfg, spec, np.random.default_rng(1), 0)
    second.load_state_dict(torch.load(tmp_path / "learner.pt", weights_only=False))
    assert [item["length"].shape for item in second.pending] == [()] * 3
    last = _episodes(1, 4, seed=3)
    first.observe(last)
    second.observe(last)
    expected = first.update(0, stored=True)
    assert len(expected) == cfg.ppo_epochs and second.update(0, stored=True) == expected


class ReachGame:
    """One-step continuous game, ``num_envs`` copies: each of 2 agents outputs one value
    a_i, clipped to [−1, 1]; the team earns −Σ_i (a_i − g_i)² with g = (0.5, −0.3), so the
    optimum is a = g (return 0)."""

    GOAL = np.array([0.5, -0.3])

    def __init__(self, num_envs: int) -> None:
        self.num_envs = num_envs
        self.spec = EnvSpec(n_agents=2, obs_dim=1, state_dim=1, n_actions=1, max_steps=1,
                            action_dim=1)

    def reset(self, seed: int):
        b = self.num_envs
        return np.ones((b, 2, 1), np.float32), np.ones((b, 1), np.float32), np.ones((b, 2), bool)

    def reset_copies(self, mask, seeds):
        return self.reset(0)

    def step(self, actions: np.ndarray):
        from toolkit.learn.adapters import StepResult

        b = self.num_envs
        pay = -((np.clip(actions[..., 0], -1.0, 1.0) - self.GOAL) ** 2).sum(axis=1)
        return StepResult(
            obs=np.ones((b, 2, 1), np.float32), state=np.ones((b, 1), np.float32),
            alive=np.zeros((b, 2), bool), rewards=np.repeat((pay / 2)[:, None], 2, axis=1),
            terminated=np.ones(b, bool), truncated=np.zeros(b, bool))


def test_continuous_mappo_reaches_the_known_optimum_of_a_one_step_task(tmp_path) -> None:
    cfg = _cfg("mappo", lr=0.01, lr_min=0.01, entropy_coef=0.0)
    trainer = Trainer(cfg, ReachGame(8), tmp_path, seed=0)
    result = trainer.run(episodes=800, progress=False)
    policy = trainer.learner.policy()
    actions, _ = policy.act(np.ones((1, 2, 1), np.float32), np.zeros((1, 2, 1), np.float32),
                            policy.initial_hidden(1))
    np.testing.assert_allclose(actions[0, :, 0], ReachGame.GOAL, atol=0.1)
    # the sampled returns rise from a unit-variance Gaussian's (about −2.3) towards 0
    assert np.mean(result.returns[:80]) < -0.5 < np.mean(result.returns[-80:])
    assert float(trainer.learner.log_std.detach().max()) < -0.5  # the exploration narrowed


def test_value_learners_refuse_continuous_actions(tmp_path) -> None:
    from toolkit.errors import ConfigError

    with pytest.raises(ConfigError, match="continuous"):
        Trainer(_cfg("vdn"), ReachGame(2), tmp_path, seed=0)
