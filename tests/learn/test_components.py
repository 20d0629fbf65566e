"""Networks, mixers, replay and the PettingZoo adapter, checked against direct computation."""

from __future__ import annotations

import copy
import sys

import numpy as np
import pandas as pd
import pytest
import torch
from learn_helpers import ROOT

from toolkit.errors import ConfigError
from toolkit.learn.adapters import PettingZooAdapter, load_factory
from toolkit.learn.buffer import EpisodeReplay
from toolkit.learn.mixers import QMixer, VDNMixer
from toolkit.learn.networks import AgentNetwork
from toolkit.learn.toy import ADDITIVE, MatrixGame


def test_gru_sequence_equals_stepwise_forward() -> None:
    torch.manual_seed(0)
    net = AgentNetwork(obs_dim=5, n_agents=3, n_actions=4, hidden=8, kind="gru")
    obs = torch.randn(2, 6, 3, 5)
    last = torch.randint(-1, 4, (2, 6, 3))
    seq = net.sequence(obs, last)
    h = net.initial_hidden(2)
    steps = []
    for t in range(6):
        q, h = net(obs[:, t], last[:, t], h)
        torch.testing.assert_close(seq[:, t], q)
        steps.append(q)
    # the unrolled pass trains as the stepwise one does: the same gradients, to float32
    # rounding (its input projection is one product over all steps)
    weights = torch.randn_like(seq)
    params = list(net.parameters())
    by_sequence = torch.autograd.grad((seq * weights).sum(), params)
    by_steps = torch.autograd.grad((torch.stack(steps, dim=1) * weights).sum(), params)
    for a, b in zip(by_sequence, by_steps, strict=True):
        torch.testing.assert_close(a, b)


def test_inputs_carry_agent_id_and_previous_action() -> None:
    net = AgentNetwork(obs_dim=2, n_agents=3, n_actions=4, hidden=8)
    x = net.inputs(torch.zeros(1, 3, 2), torch.tensor([[-1, 0, 3]]))
    np.testing.assert_array_equal(x[0, :, 2:5].numpy(), np.eye(3))
    np.testing.assert_array_equal(
        x[0, :, 5:].numpy(), [[0, 0, 0, 0], [1, 0, 0, 0], [0, 0, 0, 1]])


def test_vdn_mixer_sums_and_qmix_is_monotonic() -> None:
    q = torch.randn(7, 3)
    torch.testing.assert_close(VDNMixer()(q, torch.zeros(7, 2)), q.sum(-1))
    torch.manual_seed(1)
    mixer = QMixer(n_agents=3, state_dim=4, embed=8, hyper_hidden=16)
    q = torch.randn(50, 3, requires_grad=True)
    state = torch.randn(50, 4)
    (grad,) = torch.autograd.grad(mixer(q, state).sum(), q)
    assert (grad >= 0).all() and (grad > 0).any()


def fill(replay: EpisodeReplay, lengths: list[int]) -> None:
    e, t = len(lengths), replay.max_steps
    n, d = replay.obs.shape[2], replay.obs.shape[3]
    base = np.arange(e, dtype=np.float32)[:, None, None, None] * 1000
    steps = np.arange(t + 1, dtype=np.float32)[None, :, None, None]
    obs = np.broadcast_to(base + steps, (e, t + 1, n, d)).copy()
    acts = np.broadcast_to(np.arange(t)[None, :, None] % 3, (e, t, n)).copy()
    replay.add(obs, np.zeros((e, t + 1, 1)), np.ones((e, t + 1, n), bool), acts,
               np.ones((e, t)), np.zeros((e, t), bool), np.array(lengths))


def test_replay_transitions_are_uniform_over_stored_steps() -> None:
    replay = EpisodeReplay(4, 5, 2, 1, 1, np.random.default_rng(0))
    fill(replay, [1, 5, 2, 4])
    assert replay.transitions == 12
    batch = replay.sample_transitions(60_000)
    ep = (batch.obs[:, 0, 0, 0] // 1000).long().numpy()
    t = (batch.obs[:, 0, 0, 0] % 1000).long().numpy()
    counts = np.bincount(ep, minlength=4) / 60_000
    np.testing.assert_allclose(counts, np.array([1, 5, 2, 4]) / 12, atol=0.01)
    assert np.all(t < np.array([1, 5, 2, 4])[ep])  # never a padded step
    np.testing.assert_array_equal(batch.obs[:, 1, 0, 0].numpy() % 1000, t + 1)  # next obs
    prev = batch.last_action[:, 0, 0].numpy()
    np.testing.assert_array_equal(prev, np.where(t == 0, -1, (t - 1) % 3))


def test_replay_episodes_are_padded_and_masked_and_fifo() -> None:
    replay = EpisodeReplay(3, 5, 2, 1, 1, np.random.default_rng(0))
    fill(replay, [2, 5, 3])
    fill(replay, [4])  # overwrites the oldest episode (length 2)
    assert replay.size == 3 and sorted(replay.length.tolist()) == [3, 4, 5]
    batch = replay.sample_episodes(3)
    lengths = batch.mask.sum(dim=1).numpy()
    assert sorted(lengths.tolist()) == [3, 4, 5]
    for row, n in enumerate(lengths):
        assert np.all(batch.obs[row, n + 1:].numpy() == 0)  # zero padding beyond the end


def test_replay_state_round_trip() -> None:
    a = EpisodeReplay(3, 4, 2, 1, 1, np.random.default_rng(0))
    fill(a, [2, 3])
    state = a.state_dict()
    assert state["obs"].shape[1] == 4 and state["actions"].shape[1] == 3  # cut after 3 steps
    b = EpisodeReplay(3, 4, 2, 1, 1, np.random.default_rng(0))
    b.obs[:] = 7.0  # whatever was there before is overwritten, the cut-off part with zeros
    b.load_state_dict(state)
    for name in ("obs", "state", "alive", "actions", "reward", "terminated", "length"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))
    assert (a.ptr, a.size, a.added) == (b.ptr, b.size, b.added)
    with pytest.raises(ValueError):  # three agents, not two
        EpisodeReplay(3, 4, 3, 1, 1, np.random.default_rng(0)).load_state_dict(state)


def test_pettingzoo_adapter_reads_state_and_rewards() -> None:
    env = PettingZooAdapter(MatrixGame(ADDITIVE), max_steps=3)
    assert (env.spec.n_agents, env.spec.n_actions, env.spec.state_dim) == (2, 3, 1)
    env.reset(0)
    res = env.step(np.array([[2, 1]]))
    np.testing.assert_allclose(res.rewards.sum(), ADDITIVE[2, 1])
    assert res.terminated[0] and not res.truncated[0] and not res.alive.any()


def test_load_factory_errors() -> None:
    with pytest.raises(ConfigError, match="module:factory"):
        load_factory("nonsense")
    with pytest.raises(ConfigError, match="cannot import"):
        load_factory("no_such_module_xyz:f")
    with pytest.raises(ConfigError, match="no callable"):
        load_factory("toolkit.learn.toy:nothing_here")


def test_cli_trains_any_pettingzoo_factory(tmp_path, monkeypatch) -> None:
    from toolkit.cli.app import main

    out = tmp_path / "pz"
    monkeypatch.chdir(ROOT)
    monkeypatch.setattr(sys, "argv", [
        "recon", "train", "--method", "qmix", "--env", "toolkit.learn.toy:additive_game",
        "--episodes", "40", "--out", str(out), "--no-progress", "--set", "max_steps=1",
        "--set", "learning_starts=8", "--set", "batch_size=8", "--set", "train_every=4"])
    main()
    curve = pd.read_csv(out / "curve.csv")
    assert len(curve) == 40 and "coverage" not in curve.columns  # no recon-only columns
    assert set(curve["team_return"].round(6)) <= set(ADDITIVE.reshape(-1).round(6))


@pytest.mark.parametrize(("agent_id", "last_action"), [(True, True), (False, True), (True, False)])
def test_numpy_acting_equals_the_torch_forward(agent_id, last_action) -> None:
    torch.manual_seed(0)
    net = AgentNetwork(5, 3, 4, 16, "mlp", agent_id, last_action)
    rng = np.random.default_rng(0)
    obs = rng.normal(size=(2, 3, 5)).astype(np.float32)
    last = np.array([[-1, 0, 3], [2, -1, 1]])
    with torch.no_grad():
        ref = net(torch.from_numpy(obs), torch.from_numpy(last))[0].numpy()
    np.testing.assert_allclose(net.numpy_q(obs, last), ref, rtol=1e-5, atol=1e-6)
    with torch.no_grad():  # the views follow in-place weight changes
        for p in net.parameters():
            p.mul_(0.5)
        ref = net(torch.from_numpy(obs), torch.from_numpy(last))[0].numpy()
    np.testing.assert_allclose(net.numpy_q(obs, last), ref, rtol=1e-5, atol=1e-6)
    twin = copy.deepcopy(net)  # a copy gets views of its own weights
    with torch.no_grad():
        for p in twin.parameters():
            p.mul_(2.0)
        ref = twin(torch.from_numpy(obs), torch.from_numpy(last))[0].numpy()
    np.testing.assert_allclose(twin.numpy_q(obs, last), ref, rtol=1e-5, atol=1e-6)
    assert not np.allclose(twin.numpy_q(obs, last), net.numpy_q(obs, last))


@pytest.mark.parametrize(("agent_id", "last_action"),
                         [(True, True), (False, True), (True, False), (False, False)])
def test_blockwise_first_layer_equals_the_layer_on_concatenated_inputs(agent_id,
                                                                       last_action) -> None:
    torch.manual_seed(0)
    net = AgentNetwork(5, 3, 4, 16, "mlp", agent_id, last_action)
    obs = torch.randn(7, 2, 3, 5)
    last = torch.randint(-1, 4, (7, 2, 3))

    def reference() -> torch.Tensor:
        return torch.relu(net.encoder(net.inputs(obs, last)))

    got = net.encode(obs, last)
    torch.testing.assert_close(got, reference(), rtol=1e-6, atol=1e-6)
    grads = torch.autograd.grad(got.square().sum(), list(net.encoder.parameters()))
    want = torch.autograd.grad(reference().square().sum(), list(net.encoder.parameters()))
    for g, w in zip(grads, want, strict=True):
        torch.testing.assert_close(g, w, rtol=1e-5, atol=1e-5)
    with torch.no_grad():  # the table kept between gradient-free calls follows the weights
        torch.testing.assert_close(net.encode(obs, last), reference(), rtol=1e-6, atol=1e-6)
        for p in net.encoder.parameters():
            p.mul_(-0.5)
        torch.testing.assert_close(net.encode(obs, last), reference(), rtol=1e-6, atol=1e-6)
