"""QMIX with a mixer that reads the state as sets (``mixer_state: sets``)."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from learn_helpers import assert_flag_game_solved

from toolkit.errors import ConfigError
from toolkit.learn.config import LearnerConfig
from toolkit.learn.mixers import SetQMixer, make_mixer
from toolkit.learn.spec import EnvSpec
from toolkit.learn.toy import FlagGameBatch
from toolkit.learn.train import Trainer

UAV, TARGET, SCALARS = 5, 4, 2  # slot widths (the UAV's mask in column 2) and scalars


def _sets(n: int, m: int) -> tuple[tuple[str, int, int, int, int], ...]:
    return (("uavs", 0, n, UAV, 2), ("targets", n * UAV, m, TARGET, -1))


def _mixer(n: int, m: int) -> SetQMixer:
    torch.manual_seed(0)
    return SetQMixer(n, _sets(n, m), n * UAV + m * TARGET + SCALARS, embed=8, hyper_hidden=16)


def _state(n: int, m: int, alive: int, real: int, batch: int = 6) -> torch.Tensor:
    """States of ``alive`` live UAVs then dead/padded slots (garbage but a 0 mask) and
    ``real`` targets then all-zero slots."""
    gen = torch.Generator().manual_seed(1)
    uavs = torch.randn(batch, n, UAV, generator=gen)
    uavs[:, :, 2] = (torch.arange(n) < alive).to(torch.float32)
    targets = torch.randn(batch, m, TARGET, generator=gen) * (torch.arange(m) < real)[:, None]
    return torch.cat([uavs.reshape(batch, -1), targets.reshape(batch, -1),
                      torch.randn(batch, SCALARS, generator=gen)], dim=-1)


def _permute(state: torch.Tensor, n: int, m: int, uavs: list[int], targets: list[int]
             ) -> torch.Tensor:
    b = state.shape[0]
    u = state[:, :n * UAV].reshape(b, n, UAV)[:, uavs]
    t = state[:, n * UAV:n * UAV + m * TARGET].reshape(b, m, TARGET)[:, targets]
    return torch.cat([u.reshape(b, -1), t.reshape(b, -1), state[:, n * UAV + m * TARGET:]], -1)


def test_q_tot_does_not_depend_on_the_order_of_the_slots() -> None:
    mixer, state = _mixer(4, 3), _state(4, 3, alive=4, real=3)
    q = torch.randn(6, 4)
    out = mixer(q, state)
    uavs, targets = [2, 0, 3, 1], [1, 2, 0]
    torch.testing.assert_close(mixer(q[:, uavs], _permute(state, 4, 3, uavs, targets)), out)
    # the same permutation of the slots alone, the Qs left in place, is another team
    assert (mixer(q, _permute(state, 4, 3, uavs, [0, 1, 2])) - out).abs().max() > 1e-4


def test_padded_slots_and_lost_agents_change_nothing() -> None:
    mixer, state = _mixer(4, 3), _state(4, 3, alive=2, real=2)
    q = torch.randn(6, 4)
    out = mixer(q, state)
    garbage = q.clone()
    garbage[:, 2:] = 100.0 * torch.randn(6, 2)  # the Qs of the two agents whose slot is off
    torch.testing.assert_close(mixer(garbage, state), out)
    # the same weights on a state with more padded UAV and target slots
    big = _mixer(6, 5)
    big.load_state_dict(mixer.state_dict())
    s4, s6 = state[:, :4 * UAV], torch.zeros(6, 2 * UAV)
    t3, t5 = state[:, 4 * UAV:4 * UAV + 3 * TARGET], torch.zeros(6, 2 * TARGET)
    padded = torch.cat([s4, s6, t3, t5, state[:, -SCALARS:]], dim=-1)
    q6 = torch.cat([q, torch.randn(6, 2)], dim=-1)
    torch.testing.assert_close(big(q6, padded), out)
    # a real target does matter
    assert (mixer(q, _state(4, 3, alive=2, real=3)) - out).abs().max() > 1e-4


def test_q_tot_is_monotonic_in_every_live_agents_q() -> None:
    mixer, state = _mixer(4, 3), _state(4, 3, alive=3, real=3)
    q = torch.randn(6, 4, requires_grad=True)
    mixer(q, state).sum().backward()
    assert (q.grad[:, :3] >= 0).all() and (q.grad[:, :3] > 0).any()
    assert (q.grad[:, 3] == 0).all()


def test_the_set_mixer_needs_a_state_layout_with_one_slot_per_agent() -> None:
    with pytest.raises(ConfigError, match="mixer_state.*state layout"):
        make_mixer("qmix", 2, 4, 8, 16, state="sets", state_sets=())
    with pytest.raises(ConfigError, match="mixer_state.*not one per agent"):
        make_mixer("qmix", 3, 22, 8, 16, state="sets", state_sets=_sets(2, 3))


def test_the_spec_carries_the_state_layout_and_reads_files_without_it() -> None:
    spec = EnvSpec(n_agents=2, obs_dim=3, state_dim=20, n_actions=2, max_steps=1,
                   state_sets=_sets(2, 2))
    assert EnvSpec.from_dict(spec.to_dict()) == spec
    old = {k: v for k, v in spec.to_dict().items() if k != "state_sets"}
    assert EnvSpec.from_dict(old).state_sets == ()
    assert spec.same_env(old) and spec.same_env(spec.to_dict())
    assert not spec.same_env({**spec.to_dict(), "state_sets": [list(_sets(2, 1)[0])]})


def test_recon_names_its_state_layout_with_the_alive_flags(tiny_scenario) -> None:
    from toolkit.learn.recon_adapter import ReconAdapter

    adapter = ReconAdapter(tiny_scenario, 1)
    _, state, alive = adapter.reset(seed=0)
    (_, u0, n, w, mask), (_, t0, m, tw, tmask) = adapter.spec.state_sets
    assert (n, m, tmask) == (adapter.spec.n_agents, adapter.env.scenario.n_targets, -1)
    assert t0 + m * tw == adapter.spec.state_dim - 2
    np.testing.assert_array_equal(state[:, u0:u0 + n * w].reshape(1, n, w)[..., mask], alive)
    assert (state[:, t0:t0 + m * tw].reshape(1, m, tw) != 0).any(-1).all()


def test_qmix_with_the_set_mixer_answers_for_every_team_size(tmp_path) -> None:
    cfg = LearnerConfig(
        method="qmix", mixer_state="sets", network="deepsets", agent_id_input=False,
        last_action_input=False, max_steps=1, replay_size=2048, batch_size=128,
        train_every=64, updates_per_train=4, learning_starts=128, epsilon_decay=1 / 1000,
        epsilon_min=0.05, hidden=32, mixer_embed=16, hypernet_hidden=32, lr_decay=1.0,
        gamma=0.9, checkpoint_every=10**6, eval_every=10**6,
    )
    trainer = Trainer(cfg, FlagGameBatch(64), tmp_path, seed=0)
    assert isinstance(trainer.learner.core.mixer, SetQMixer)
    trainer.run(episodes=64 * 20, progress=False)
    assert_flag_game_solved(trainer.learner.agent)
