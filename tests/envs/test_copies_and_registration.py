"""What other trainers and planners rely on: copies that continue an episode, the AEC form
stepping through lost UAVs, and the Gymnasium ids and render rate."""

from __future__ import annotations

import copy
import pickle

import gymnasium
import numpy as np
import pytest

from tests.envs.conftest import TINY
from toolkit.envs import recon_v0
from toolkit.envs.gym_wrappers import SingleUAVGymEnv, TeamGymEnv

NOISY = "robustness/paper_noisy"  # noisy estimates, dropouts, missed and false detections


def _random_actions(env, rng) -> dict[str, int]:
    return {a: int(rng.integers(0, 9)) for a in env.agents}


@pytest.mark.parametrize("how", ["deepcopy", "pickle"])
def test_a_copy_of_a_mid_episode_env_continues_it_as_the_original(how: str) -> None:
    env = recon_v0.parallel_env(scenario=NOISY, max_cycles=40)
    env.reset(seed=4)
    rng = np.random.default_rng(1)
    for _ in range(12):
        env.step(_random_actions(env, rng))
    twin = copy.deepcopy(env) if how == "deepcopy" else pickle.loads(pickle.dumps(env))
    assert twin.agents == env.agents and twin.sim.step_count == env.sim.step_count
    np.testing.assert_array_equal(twin.state(), env.state())
    while env.agents:
        actions = _random_actions(env, rng)
        got, want = twin.step(actions), env.step(actions)
        for mine, theirs in zip(got, want, strict=True):
            assert mine.keys() == theirs.keys()
            for agent in theirs:
                np.testing.assert_array_equal(mine[agent], theirs[agent])
        np.testing.assert_array_equal(twin.sim.coverage_bits, env.sim.coverage_bits)
        np.testing.assert_array_equal(twin.sim.detected, env.sim.detected)  # the team's view
    assert not twin.agents
    # the seed stream was copied too: the next unseeded episodes are the same
    env.reset()
    twin.reset()
    assert twin.episode_seed == env.episode_seed


def test_a_copy_of_an_env_never_reset_is_fresh() -> None:
    twin = copy.deepcopy(recon_v0.parallel_env(scenario=TINY, seed=3))
    assert twin.agents == [] and twin.episode_seed is None
    with pytest.raises(RuntimeError, match="call reset"):
        twin.step({})


def test_an_aec_copy_mid_episode_steps_on_as_the_original() -> None:
    env = recon_v0.env(scenario=TINY, max_cycles=20)
    env.reset(seed=2)
    for _ in range(7):  # three cycles and one turn: a copy in the middle of a cycle
        env.step(1)
    twin = copy.deepcopy(env)
    assert twin.agent_selection == env.agent_selection
    for _ in range(9):
        for e in (env, twin):
            e.step(3)
        np.testing.assert_array_equal(twin.observe(env.agent_selection),
                                      env.observe(env.agent_selection))
        assert twin.rewards == env.rewards


def test_the_aec_form_steps_through_a_lost_uav_given_an_action() -> None:
    env = recon_v0.env(scenario=TINY, max_cycles=30, keep_lost=False)  # the loss ends its turns
    env.reset(seed=3)
    turns, lost_turns = 0, 0
    for agent in env.agent_iter():
        _, _, term, trunc, _ = env.last()
        if agent == "uav_0" and (term or trunc) and env.agents:
            lost_turns += 1
        env.step(5 if agent == "uav_0" else 0)  # never None: uav_0 flies out west
        turns += 1
    assert lost_turns == 1  # its last turn, after the loss, took an action and was dropped
    assert turns > 30  # uav_1 hovered on to the step limit


def test_gymnasium_ids_build_the_views_with_the_decision_rate() -> None:
    team = gymnasium.make("recon/Team-v0", scenario=str(TINY))
    assert isinstance(team.unwrapped, TeamGymEnv)
    obs, _ = team.reset(seed=0)
    assert team.observation_space.contains(obs)
    one = gymnasium.make("recon/SingleUAV-v0", scenario=str(TINY), uav=1)
    assert isinstance(one.unwrapped, SingleUAVGymEnv) and one.unwrapped.agent == "uav_1"
    par = recon_v0.parallel_env(scenario=TINY)
    fps = 1.0 / par.scenario.timing.decision_dt
    assert par.metadata["render_fps"] == pytest.approx(fps)
    assert team.metadata["render_fps"] == pytest.approx(fps) == one.metadata["render_fps"]
    assert recon_v0.ReconParallelEnv.metadata["render_fps"] == 10
