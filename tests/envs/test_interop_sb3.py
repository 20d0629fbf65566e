"""The Stable-Baselines3 recipes of ``examples/sb3_recon_v0.py``: recon_v0 through SuperSuit
with parameter sharing (a lost UAV kept as black death), and PPO on the centralised team; and
the SuperSuit failures that the recipe steers around, with their messages."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from tests.envs.conftest import TINY
from tests.envs.interop_examples import load_example
from toolkit.envs import recon_v0

ss = pytest.importorskip("supersuit")  # the interop extra; CI installs it
PPO = pytest.importorskip("stable_baselines3").PPO
recipe = load_example("sb3_recon_v0")
WEST, HOLD = 5, 0  # uav_0 flies out of the arena's west side; uav_1 hovers
MAX_CYCLES = 20


def test_shared_vec_env_keeps_a_lost_uav_and_ends_every_copy_together() -> None:
    vec = recipe.shared_vec_env(scenario=str(TINY), copies=2, max_cycles=MAX_CYCLES, seed=0)
    d = vec.observation_space.shape[0]
    assert vec.num_envs == 4 and vec.action_space.n == 9
    obs = vec.reset()
    assert obs.shape == (4, d)
    actions = np.array([WEST, HOLD, WEST, HOLD])
    lost_at: list[int] = []
    for t in range(2 * MAX_CYCLES):
        obs, rew, dones, infos = vec.step(actions)
        end = (t + 1) % MAX_CYCLES == 0
        assert dones.tolist() == [end] * 4  # uav_1 hovers on: only the step limit ends
        assert [info["alive"] for info in infos[1::2]] == [True, True]
        for slot in (0, 2):
            if not infos[slot]["alive"]:
                if infos[slot]["r_out"] < 0:  # the step of the loss: the penalty, final obs
                    lost_at.append(t)
                    assert rew[slot] < 0 and obs[slot].any()
                elif not end:
                    assert rew[slot] == 0.0 and not obs[slot].any()
        if end:  # SuperSuit merges the next episode's reset infos over the last step's
            assert all("terminal_observation" in info for info in infos)
            assert all(info["alive"] and info["reward"] == 0.0 for info in infos)
    assert len(lost_at) == 4  # each copy loses uav_0 in each of its two episodes
    assert all(0 < t % MAX_CYCLES < MAX_CYCLES - 1 for t in lost_at)


def test_shared_ppo_trains_reproducibly() -> None:
    args = {"scenario": str(TINY), "max_cycles": MAX_CYCLES}
    a = recipe.train_shared_ppo(steps=256, seed=0, **args)
    b = recipe.train_shared_ppo(steps=256, seed=0, **args)
    c = recipe.train_shared_ppo(steps=256, seed=1, **args)
    assert a.num_timesteps == 256  # 2 updates of 32 steps × 2 copies × 2 UAVs
    pa, pb, pc = (m.policy.state_dict() for m in (a, b, c))
    assert all(torch.equal(pa[k], pb[k]) for k in pa)
    assert not all(torch.equal(pa[k], pc[k]) for k in pa)
    actions, _ = a.predict(a.env.reset(), deterministic=True)
    assert actions.shape == (4,) and set(actions.tolist()) <= set(range(9))


def test_team_ppo_passes_check_env_and_trains() -> None:
    model = recipe.train_team_ppo(steps=128, seed=0, scenario=str(TINY), max_cycles=MAX_CYCLES)
    assert model.num_timesteps == 128
    assert model.action_space.nvec.tolist() == [9, 9]


def markov_vec_env(env):
    return ss.concat_vec_envs_v1(ss.pettingzoo_env_to_vec_env_v1(env), 1, num_cpus=0,
                                 base_class="stable_baselines3")


def test_without_keep_lost_supersuit_rejects_the_first_loss() -> None:
    vec = markov_vec_env(recon_v0.parallel_env(scenario=TINY, max_cycles=MAX_CYCLES))
    vec.reset()
    with pytest.raises(AssertionError, match="MarkovVectorEnv does not support environments "
                       "with varying numbers of active agents unless black_death is set"):
        for _ in range(MAX_CYCLES):
            vec.step(np.array([WEST, HOLD]))


def test_supersuit_black_death_v3_fails_at_the_first_episode_end() -> None:
    env = ss.black_death_v3(recon_v0.parallel_env(scenario=TINY, max_cycles=MAX_CYCLES))
    vec = markov_vec_env(env)
    vec.reset()
    for _ in range(MAX_CYCLES):  # the loss itself passes, the episode end is never seen
        vec.step(np.array([WEST, HOLD]))
    with pytest.raises(RuntimeError, match=r"step\(\) called on a finished episode"):
        vec.step(np.array([WEST, HOLD]))


def test_ppo_seed_argument_fails_on_a_supersuit_vec_env() -> None:
    vec = recipe.shared_vec_env(scenario=str(TINY), copies=1, max_cycles=MAX_CYCLES)
    with pytest.raises(AttributeError, match="'ConcatVecEnv' object has no attribute 'seed'"):
        PPO("MlpPolicy", vec, n_steps=32, batch_size=64, seed=0)
