"""EPyMARL's PPO choices in recon's learner (``--preset epymarl`` for mappo and ippo): n-step
returns on a target critic, standardised rewards, a feed-forward critic beside a recurrent
actor, gradients clipped per network, and the sampled test of ``recon evaluate``."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
import torch
from cli_driver import run_recon as _recon
from learn_helpers import killed_and_resumed

from toolkit.learn.config import LearnerConfig, preset
from toolkit.learn.onpolicy.ppo import PPOLearner
from toolkit.learn.onpolicy.ppo_math import nstep_returns
from toolkit.learn.spec import EnvSpec
from toolkit.learn.toy import ADDITIVE, MatrixGameBatch
from toolkit.learn.train import Trainer

#: The options of ``--preset epymarl`` for mappo that change the update (small networks).
EPYMARL_UPDATE = dict(advantage="nstep", q_nstep=5, tau=0.01, target_update_every=0,
                      standardise_rewards=True, critic_network="mlp", value_norm=False,
                      advantage_norm=False, value_clip=0.0, value_coef=1.0,
                      grad_clip_scope="per_network")


def _cfg(method: str, **changes) -> LearnerConfig:
    opts = dict(method=method, lr=0.001, lr_min=0.001, lr_decay=1.0, hidden=16,
                rollout_episodes=16, eval_every=0, checkpoint_every=10**6)
    opts.update(changes)
    return LearnerConfig(**opts)


def test_nstep_returns_match_the_hand_computed_ones() -> None:
    # rewards 1, 2, 3; values 10, 20, 30 and 40 after the last step; γ = 0.5, n = 2
    reward = torch.tensor([[1.0, 2.0, 3.0]])
    value = torch.tensor([[10.0, 20.0, 30.0, 40.0]]).unsqueeze(-1)
    live = torch.ones(1, 3, dtype=torch.bool)
    going = torch.zeros(1, 3, dtype=torch.bool)
    # G0 = 1 + .5·2 + .25·V2, G1 = 2 + .5·3 + .25·V3, G2 = 3 + .5·V3
    out = nstep_returns(reward, value, going, live, 0.5, 2)[0, :, 0]
    assert out.tolist() == [9.5, 13.5, 23.0]
    ended = going.clone()
    ended[0, 2] = True  # the last step terminated: nothing after it is bootstrapped
    assert nstep_returns(reward, value, ended, live, 0.5, 2)[0, :, 0].tolist() == [9.5, 3.5, 3.0]
    # an episode of 2 real steps (padded to 3) bootstraps the value after its step 1
    short = torch.tensor([[True, True, False]])
    assert nstep_returns(reward, value, going, short, 0.5, 2)[0, :, 0].tolist() == [9.5, 17.0, 0.0]
    # n = 1: the one-step TD target
    assert nstep_returns(reward, value, going, live, 0.5, 1)[0, :, 0].tolist() == [11.0, 17.0, 23.0]


def _spec() -> EnvSpec:
    return EnvSpec(n_agents=2, obs_dim=3, state_dim=4, n_actions=3, max_steps=4)


def _batch(rewards: list[float], k: int = 1) -> dict[str, torch.Tensor]:
    t = len(rewards)
    return {"reward": torch.tensor([rewards] * k), "mask": torch.ones(k, t, dtype=torch.bool)}


def test_rewards_are_standardised_by_the_moments_of_every_update_so_far() -> None:
    learner = PPOLearner(_cfg("mappo", standardise_rewards=True), _spec(),
                         np.random.default_rng(0), 0)
    first = learner._rewards(_batch([1.0, 3.0]))
    # the prior (count 1e-4) all but vanishes: mean 2, variance 1 → −1, +1
    torch.testing.assert_close(first, torch.tensor([[-1.0, 1.0]]), atol=1e-3, rtol=0)
    second = learner._rewards(_batch([5.0, 7.0]))
    # every reward so far: 1, 3, 5, 7 → mean 4, std √5
    torch.testing.assert_close(second, (torch.tensor([[5.0, 7.0]]) - 4.0) / 5.0 ** 0.5,
                               atol=1e-3, rtol=0)
    plain = PPOLearner(_cfg("mappo"), _spec(), np.random.default_rng(0), 0)
    assert plain._rewards(_batch([5.0, 7.0])).tolist() == [[5.0, 7.0]]


def test_the_critic_can_be_feed_forward_beside_a_recurrent_actor() -> None:
    learner = PPOLearner(_cfg("mappo", network="gru", critic_network="mlp"), _spec(),
                         np.random.default_rng(0), 0)
    assert learner.actor.kind == "gru" and learner.critic.kind == "mlp"
    assert learner.critic.hidden == 16 and learner.critic.n_actions == 1
    same = PPOLearner(_cfg("mappo", network="gru"), _spec(), np.random.default_rng(0), 0)
    assert same.critic.kind == "gru"


def test_the_target_critic_moves_tau_towards_the_critic_after_each_update() -> None:
    learner = PPOLearner(_cfg("mappo", advantage="nstep", tau=0.25), _spec(),
                         np.random.default_rng(0), 0)
    before = {k: v.clone() for k, v in learner.target_critic.state_dict().items()}
    with torch.no_grad():
        for p in learner.critic.parameters():
            p.add_(1.0)
    learner._update_target()
    for key, value in learner.target_critic.state_dict().items():
        expected = 0.75 * before[key] + 0.25 * learner.critic.state_dict()[key]
        torch.testing.assert_close(value, expected)
    hard = PPOLearner(_cfg("mappo", advantage="nstep", target_update_every=2), _spec(),
                      np.random.default_rng(0), 0)
    with torch.no_grad():
        for p in hard.critic.parameters():
            p.add_(1.0)
    hard.updates = 1
    hard._update_target()  # not yet: a copy every second update
    assert not torch.equal(hard.target_critic.head.bias, hard.critic.head.bias)
    hard.updates = 2
    hard._update_target()
    assert torch.equal(hard.target_critic.head.bias, hard.critic.head.bias)
    assert PPOLearner(_cfg("mappo"), _spec(), np.random.default_rng(0), 0).target_critic is None


@pytest.mark.parametrize(("scope", "actor_norm"), [("per_network", 3.0),
                                                  ("joint", 3.0 * 10.0 / (3.0**2 + 400.0**2)
                                                   ** 0.5)])
def test_per_network_clipping_leaves_the_actor_alone_when_the_critic_is_clipped(
        scope, actor_norm) -> None:
    learner = PPOLearner(_cfg("mappo", grad_clip=10.0, grad_clip_scope=scope), _spec(),
                         np.random.default_rng(0), 0)

    def fill(params, norm):
        count = sum(p.numel() for p in params)
        for p in params:
            p.grad = torch.full_like(p, norm / count ** 0.5)

    fill(learner.actor_params, 3.0)
    fill(learner.critic_params, 400.0)
    learner.clip_gradients()

    def norm(params):
        return float(torch.sqrt(sum(p.grad.pow(2).sum() for p in params)))

    assert norm(learner.actor_params) == pytest.approx(actor_norm, rel=1e-5)
    critic = 10.0 if scope == "per_network" else 400.0 * 10.0 / (3.0**2 + 400.0**2) ** 0.5
    assert norm(learner.critic_params) == pytest.approx(critic, rel=1e-5)


def test_the_epymarl_preset_holds_mappo_yaml_and_ippo_yaml() -> None:
    mappo, ippo = preset("epymarl", "mappo"), preset("epymarl", "ippo")
    assert (mappo.network, mappo.hidden, mappo.critic_network) == ("gru", 128, "mlp")
    assert (mappo.lr, mappo.lr_min, mappo.entropy_coef) == (0.0003, 0.0003, 0.001)
    assert (mappo.num_envs, mappo.rollout_episodes, mappo.ppo_epochs) == (10, 10, 4)
    assert mappo.standardise_rewards and mappo.advantage == "nstep" and mappo.q_nstep == 5
    assert mappo.critic == "state" and ippo.critic == "obs"
    differ = {k for k, v in mappo.model_dump().items() if ippo.model_dump()[k] != v}
    assert differ == {"method", "critic"}


@pytest.mark.parametrize("method", ["mappo", "ippo"])
def test_the_epymarl_update_finds_the_optimum_of_a_cooperative_matrix_game(tmp_path,
                                                                            method) -> None:
    payoff = np.array([[5.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 2.0]])
    cfg = _cfg(method, entropy_coef=0.001, **EPYMARL_UPDATE)
    trainer = Trainer(cfg, MatrixGameBatch(payoff, 8), tmp_path, seed=0)
    result = trainer.run(episodes=800, progress=False)
    policy = trainer.learner.policy()
    actions, _ = policy.act(np.ones((1, 2, 1), np.float32), np.full((1, 2), -1),
                            policy.initial_hidden(1))
    assert tuple(actions[0]) == (0, 0)
    assert np.mean(result.returns[-80:]) > 3.0  # above the next-best equilibrium's 2


def test_a_killed_run_with_the_epymarl_update_resumes_bit_for_bit(tmp_path) -> None:
    """The target critic and the reward moments are in the checkpoint."""
    cfg = _cfg("mappo", network="gru", rollout_episodes=5, checkpoint_every=8,
               **EPYMARL_UPDATE)
    again, resumed = killed_and_resumed(cfg, tmp_path)
    for mine, theirs in ((again.learner.target_critic, resumed.learner.target_critic),
                         (again.learner.actor, resumed.learner.actor)):
        for key, value in mine.state_dict().items():
            assert torch.equal(value, theirs.state_dict()[key])
    assert torch.equal(again.learner.reward_stats.mean, resumed.learner.reward_stats.mean)


def _train(monkeypatch, capsys, tmp_path, method: str) -> str:
    run = tmp_path / method
    code, _, err = _recon(monkeypatch, capsys, "train", "--method", method, "--env",
                          "toolkit.learn.toy:additive_game", "--out", str(run),
                          "--no-progress", "--episodes", "16", "--set", "max_steps=1",
                          "--set", "rollout_episodes=8", "--set", "hidden=8")
    assert code == 0, err
    return str(run / "policy.pt")


def test_sampled_evaluation_draws_from_the_actor_and_a_seed_fixes_it(monkeypatch, capsys,
                                                                     tmp_path) -> None:
    checkpoint = _train(monkeypatch, capsys, tmp_path, "mappo")
    base = ["evaluate", "--env", "toolkit.learn.toy:additive_game", "--checkpoint",
            checkpoint, "--episodes", "400"]
    runs = {}
    for name, extra in (("greedy", []), ("sampled", ["--sampled"]),
                        ("again", ["--sampled"]), ("other", ["--sampled", "--seed", "1"])):
        csv = tmp_path / f"{name}.csv"
        code, out, err = _recon(monkeypatch, capsys, *base, *extra, "--out", str(csv))
        assert code == 0, err
        runs[name] = pd.read_csv(csv)["return"].to_numpy()
    assert "400 sampled episodes" in out
    assert len(set(runs["greedy"])) == 1  # one joint action, every episode
    assert np.array_equal(runs["sampled"], runs["again"])
    assert not np.array_equal(runs["sampled"], runs["other"])
    # the mean of the draws is the payoff under the actor's probabilities (an untrained-ish
    # actor: near uniform, so many joint actions appear)
    from toolkit.learn.policy import LearnedPolicy

    policy = LearnedPolicy(checkpoint).policy
    logp, _ = policy.distribution(np.ones((1, 2, 1), np.float32), np.full((1, 2), -1),
                                  policy.initial_hidden(1), None)
    p = logp.exp().numpy()[0].astype(np.float64)
    expected = float(p[0] @ ADDITIVE @ p[1])
    assert len(set(runs["sampled"])) >= 5
    assert abs(runs["sampled"].mean() - expected) < 4 * runs["sampled"].std() / 20.0


def test_sampled_evaluation_refuses_a_greedy_only_policy(monkeypatch, capsys, tmp_path) -> None:
    checkpoint = _train(monkeypatch, capsys, tmp_path, "vdn")
    code, _, err = _recon(monkeypatch, capsys, "evaluate", "--env",
                          "toolkit.learn.toy:additive_game", "--checkpoint", checkpoint,
                          "--episodes", "2", "--sampled")
    assert code == 2 and len(err.strip().splitlines()) == 1 and "Traceback" not in err
    assert "--sampled needs an on-policy" in err and checkpoint in err


def test_the_start_up_print_marks_the_other_estimator_s_options_unused() -> None:
    from toolkit.learn.describe import unused_options

    nstep = unused_options(preset("epymarl", "mappo"))
    assert "gae_lambda" in nstep and not {"q_nstep", "tau"} & nstep
    gae = unused_options(_cfg("mappo"))
    assert {"q_nstep", "tau", "target_update_every"} <= gae and "gae_lambda" not in gae
    assert "q_nstep" in unused_options(_cfg("vdn")) and "tau" not in unused_options(_cfg("vdn"))
