"""ReconVectorEnv replays single recon_v0 envs exactly, in lock-step episodes."""

from __future__ import annotations

import numpy as np
import pytest

from toolkit.envs import recon_v0
from toolkit.envs.actions import HOLD
from toolkit.envs.vector import ReconVectorEnv
from toolkit.errors import ConfigError


def test_vector_equals_single_envs(tiny_random):
    B, seed = 3, 10
    vec = ReconVectorEnv(tiny_random, B, seed=seed)
    singles = [recon_v0.parallel_env(scenario=tiny_random) for _ in range(B)]
    obs, state, info = vec.reset()
    first = [e.reset(seed=seed + b)[0] for b, e in enumerate(singles)]
    for b, e in enumerate(singles):
        for i, a in enumerate(e.agents):
            np.testing.assert_array_equal(obs[b, i], first[b][a])
        np.testing.assert_array_equal(state[b], e.state())
    rng = np.random.default_rng(0)
    n = len(vec.agents)
    resets = 0
    compared = 0
    for _ in range(2 * tiny_random.timing.max_steps + 5):
        acts = rng.integers(0, 9, size=(B, n))
        obs, state, rew, term, trunc, info = vec.step(acts)
        for b, e in enumerate(singles):
            if not info["was_active"][b]:
                assert rew[b].sum() == 0.0 and not term[b] and not trunc[b]
                continue
            so, sr, st, su, _ = e.step({a: int(acts[b, e.possible_agents.index(a)])
                                        for a in e.agents})
            for a in so:
                i = int(a.split("_")[1])
                np.testing.assert_array_equal(info["next_obs"][b, i], so[a])
                assert rew[b, i] == sr[a]
                compared += 1
            assert term[b] == (any(st.values()) and not e.agents)
            assert trunc[b] == (any(su.values()) and not e.agents)
            np.testing.assert_array_equal(info["next_state"][b], e.state())
        if info["reset"].any():
            resets += 1
            for b, e in enumerate(singles):
                o0, _ = e.reset()
                for i, a in enumerate(e.agents):
                    np.testing.assert_array_equal(obs[b, i], o0[a])
            assert vec.episode_seeds == [e.episode_seed for e in singles]
    assert resets >= 2 and compared > 100


def test_finished_copy_waits_frozen(paper):
    vec = ReconVectorEnv(paper, 2, seed=0)
    vec.reset()
    # copy 0 finds both targets at once; copy 1 keeps flying
    vec.sim.place_uav(0, 0, (27.0, 28.0, 5.0))
    vec.sim.place_uav(0, 2, (30.0, 12.0, 5.0))
    hold = np.zeros((2, 3), dtype=int)
    obs, _, rew, term, trunc, info = vec.step(hold)
    assert term.tolist() == [True, False] and not trunc.any()
    assert info["active"].tolist() == [False, True]
    assert rew[0].sum() > 0.0
    final = obs[0].copy()
    obs, _, rew, term, _, info = vec.step(np.full((2, 3), 3))
    assert not info["was_active"][0] and rew[0].sum() == 0.0 and not term[0]
    np.testing.assert_array_equal(obs[0], final)
    assert info["r_finish"][0].sum() == 0.0


def test_lock_step_reset_returns_new_first_observation(tiny):
    vec = ReconVectorEnv(tiny, 2, seed=0)
    first, _, _ = vec.reset()
    hold = np.zeros((2, 2), dtype=int)
    for _ in range(tiny.timing.max_steps):
        obs, state, _, term, trunc, info = vec.step(hold)
    assert trunc.all() and not term.any()
    assert info["reset"].all() and info["active"].all()
    assert info["episode_length"].tolist() == [tiny.timing.max_steps] * 2
    assert not np.array_equal(info["next_obs"], obs)  # final (hovering) vs first (on ground)
    np.testing.assert_array_equal(obs[:, :, :3], first[:, :, :3])  # same place as at start


def test_lost_uav_masks(tiny):
    vec = ReconVectorEnv(tiny, 2, seed=0)
    vec.reset()
    vec.sim.place_uav(1, 0, (-0.5, 10.0, 5.0))
    obs, _, rew, term, _, info = vec.step(np.zeros((2, 2), dtype=int))
    assert info["agent_done"].tolist() == [[False, False], [True, False]]
    assert not term.any()
    assert info["alive"].tolist() == [[True, True], [False, True]]
    assert info["avail_actions"][1, 0].tolist() == [True] + [False] * 8
    assert info["avail_actions"][0, 0].all()
    np.testing.assert_array_equal(obs[1, 0], 0.0)
    assert rew[1, 0] == -10.0
    _, _, rew, _, _, _ = vec.step(np.full((2, 2), 4))
    assert rew[1, 0] == 0.0


def test_bad_arguments(tiny):
    with pytest.raises(ConfigError, match="num_envs"):
        ReconVectorEnv(tiny, 0)
    vec = ReconVectorEnv(tiny, 2)
    vec.reset()
    with pytest.raises(ValueError, match="shape"):
        vec.step(np.zeros((3, 2), dtype=int))
    assert HOLD == 0
