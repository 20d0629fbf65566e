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


@pytest.fixture(scope="module")
def tiny_moving(make_variant):
    """tiny.yaml with a moving target, range noise and start jitter: every piece of a copy's
    state (clock, target motion, generator draws) must follow that copy alone."""
    return make_variant("tiny.yaml", {
        "uavs": {"start_jitter": 0.3, "range_sensors": {"noise_std": 0.05}},
        "targets": [{"id": "car", "value_class": "low", "value": 1.0,
                     "position": [11.0, 9.0, 0.0], "threat_radius": 1.0,
                     "report": {"position": None, "sigma": 0.5},
                     "motion": {"type": "constant_velocity", "velocity": [-0.6, -0.4, 0.0]}}],
        "env": {"end_on_loss": True},
    })


def _single_step(env, actions: np.ndarray):
    """Step a single env with one copy's (N,) actions; return its outputs as arrays."""
    obs, rew, term, trunc, _ = env.step({a: int(actions[i]) for i, a in
                                         enumerate(env.possible_agents) if a in env.agents})
    return obs, rew, any(term.values()) and not env.agents, any(trunc.values()) and not env.agents


def _first_obs(first: dict, n: int) -> np.ndarray:
    return np.stack([first[f"uav_{i}"] for i in range(n)])


def test_auto_reset_copies_replay_single_envs(tiny_moving):
    """In auto mode each copy restarts at once, and copy b still replays, bit for bit, the
    episodes of a single env seeded seed + b (then reset without a seed)."""
    B, seed = 3, 21
    vec = ReconVectorEnv(tiny_moving, B, seed=seed, reset_mode="auto")
    singles = [recon_v0.parallel_env(scenario=tiny_moving) for _ in range(B)]
    obs, state, _ = vec.reset()
    n = vec.n_agents
    for b, e in enumerate(singles):
        np.testing.assert_array_equal(obs[b], _first_obs(e.reset(seed=seed + b)[0], n))
        np.testing.assert_array_equal(state[b], e.state())
    rng = np.random.default_rng(5)
    ends: list[list[int]] = [[] for _ in range(B)]
    for step in range(4 * tiny_moving.timing.max_steps):
        # mostly north-east towards the target, so some episodes end early, some run out
        acts = np.where(rng.random((B, n)) < 0.6, 2, rng.integers(0, 9, size=(B, n)))
        obs, state, rew, term, trunc, info = vec.step(acts)
        assert info["was_active"].all() and info["active"].all()
        for b, e in enumerate(singles):
            so, sr, st, su = _single_step(e, acts[b])
            for a, o in so.items():
                i = int(a.split("_")[1])
                np.testing.assert_array_equal(info["next_obs"][b, i], o)
                assert rew[b, i] == sr[a]
            np.testing.assert_array_equal(info["next_state"][b], e.state())
            assert (term[b], trunc[b]) == (st, su)
            assert info["reset"][b] == (st or su)
            if st or su:
                ends[b].append(step + 1)
                np.testing.assert_array_equal(obs[b], _first_obs(e.reset()[0], n))
                np.testing.assert_array_equal(state[b], e.state())
                assert vec.episode_seeds[b] == e.episode_seed
            else:
                shown = info["next_obs"][b] * info["alive"][b][:, None]
                np.testing.assert_array_equal(obs[b], shown)
    assert all(len(e) >= 3 for e in ends)
    # the copies really ran out of step: their episodes ended at different steps
    assert len({tuple(e) for e in ends}) == B
    assert any(e[0] < tiny_moving.timing.max_steps for e in ends)


def test_restart_mask_and_reset_copies_with_given_seeds(tiny_moving):
    vec = ReconVectorEnv(tiny_moving, 2, seed=0, reset_mode="auto")
    vec.reset()
    hold = np.zeros((2, 2), dtype=int)
    for _ in range(tiny_moving.timing.max_steps):
        obs, _, _, _, trunc, info = vec.step(hold, restart=np.array([True, False]))
    assert trunc.all() and info["reset"].tolist() == [True, False]
    assert info["active"].tolist() == [True, False]
    # the idle copy waits, frozen, while copy 0 flies its second episode
    obs2, _, rew, term, trunc, info = vec.step(hold)
    assert not info["was_active"][1] and rew[1].sum() == 0.0 and not (term[1] or trunc[1])
    np.testing.assert_array_equal(obs2[1], obs[1])
    # restarted with a given seed, copy 1 replays that single episode
    obs3, state3, info = vec.reset_copies(np.array([False, True]), seeds=[777])
    single = recon_v0.parallel_env(scenario=tiny_moving)
    np.testing.assert_array_equal(obs3[1], _first_obs(single.reset(seed=777)[0], 2))
    np.testing.assert_array_equal(state3[1], single.state())
    np.testing.assert_array_equal(obs3[0], obs2[0])
    assert info["active"].all() and vec.episode_seeds[1] == 777
    _, _, rew, _, _, info = vec.step(np.full((2, 2), 2))
    so, sr, _, _ = _single_step(single, np.full(2, 2))
    np.testing.assert_array_equal(info["next_obs"][1, 0], so["uav_0"])
    assert rew[1, 1] == sr["uav_1"]
    with pytest.raises(ValueError, match="seeds"):
        vec.reset_copies(np.array([True, True]), seeds=[1])
    with pytest.raises(ConfigError, match="reset_mode"):
        ReconVectorEnv(tiny_moving, 2, reset_mode="sometimes")
