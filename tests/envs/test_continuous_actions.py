"""recon_v0's continuous actions: the command → set-point map, the flight it gives, and the
discrete default untouched."""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

from toolkit.envs.actions import (
    ACTION_NAMES,
    HOLD,
    ContinuousScale,
    action_commands,
    continuous_commands,
)
from toolkit.envs.vector import ReconVectorEnv
from toolkit.errors import ScenarioError
from toolkit.sim.commands import CommandLevel
from toolkit.sim.gains import ControllerGains

SCALE = ContinuousScale(cruise_speed=5.0, cruise_altitude=5.0, altitude_span=2.0, yaw_lead=0.4)


def continuous(scenario, **env):
    """``scenario`` with ``env.actions: continuous`` and the given env settings."""
    settings = scenario.env.model_copy(update={"actions": "continuous", **env})
    return scenario.model_copy(update={"env": settings})


@pytest.mark.parametrize("a", [-1.0, -0.25, 0.0, 0.6, 1.0])
def test_full_east_command_is_cruise_speed_along_x_at_the_mapped_altitude(a):
    cmd = continuous_commands(np.array([[1.0, 0.0, a, 0.0]]), np.zeros(1), SCALE)
    assert cmd.level.tolist() == [int(CommandLevel.VELOCITY_ALTITUDE)]
    assert cmd.values[0, :3].tolist() == [5.0, 0.0, 5.0 + 2.0 * a]
    assert math.isnan(cmd.values[0, 3])  # a zero yaw rate holds the heading


def test_speed_is_capped_at_cruise_values_are_clipped_and_yaw_leads_the_heading():
    u = np.array([[1.0, 1.0, 3.0, 0.5], [0.3, -0.4, -7.0, -2.0]])
    cmd = continuous_commands(u, np.array([0.2, -3.0]), SCALE)
    h = 5.0 / math.sqrt(2.0)
    np.testing.assert_allclose(cmd.values[0], [h, h, 7.0, 0.2 + 0.5 * 0.4], rtol=1e-12)
    np.testing.assert_allclose(cmd.values[1], [1.5, -2.0, 3.0, -3.0 - 0.4], rtol=1e-12)
    with pytest.raises(ValueError, match="NaN"):
        continuous_commands(np.array([[np.nan, 0, 0, 0]]), np.zeros(1), SCALE)


def test_yaw_lead_is_what_a_first_order_loop_covers_the_rate_of_in_one_period(paper):
    sc = continuous(paper, max_yaw_rate=1.5)
    k, t = ControllerGains().att_kp_yaw, sc.timing.decision_dt
    scale = ContinuousScale.of(sc.uavs, sc.env, t, k)
    # the error e0 decays as exp(-k t): the heading moves e0 (1 - exp(-k T)) = rate · T
    assert scale.yaw_lead * (1.0 - math.exp(-k * t)) == pytest.approx(1.5 * t, rel=1e-12)


def test_the_table_actions_are_continuous_commands():
    # hold and the axis-aligned manoeuvres, set-point for set-point (NaN heading included)
    table = {"hold": (0, 0), "E": (1, 0), "N": (0, 1), "W": (-1, 0), "S": (0, -1)}
    for name, (vx, vy) in table.items():
        ours = continuous_commands(np.array([[vx, vy, 0.0, 0.0]]), np.zeros(1), SCALE)
        theirs = action_commands(np.array([ACTION_NAMES.index(name)]), 5.0, 5.0)
        np.testing.assert_array_equal(ours.values, theirs.values)
        np.testing.assert_array_equal(ours.level, theirs.level)


def test_continuous_env_flying_table_commands_replays_the_discrete_env_bit_for_bit(tiny):
    names = ["E", "E", "N", "hold", "W", "S", "E", "N"] * 3
    codes = {"hold": (0, 0), "E": (1, 0), "N": (0, 1), "W": (-1, 0), "S": (0, -1)}
    discrete = ReconVectorEnv(tiny, 2, seed=4)
    cont = ReconVectorEnv(continuous(tiny), 2, seed=4)
    assert cont.n_actions == 4 and cont.action_space.shape == (4,)
    d_obs, _, d_info = discrete.reset()
    c_obs, _, c_info = cont.reset()
    assert "avail_actions" not in c_info and "avail_actions" in d_info
    np.testing.assert_array_equal(d_obs, c_obs)
    for name in names:
        a = ACTION_NAMES.index(name)
        u = np.zeros((2, 2, 4))
        u[..., :2] = codes[name]
        d = discrete.step(np.full((2, 2), a))
        c = cont.step(u)
        for x, y in zip(d[:5], c[:5], strict=True):
            np.testing.assert_array_equal(x, y)
    np.testing.assert_array_equal(discrete.sim.pos, cont.sim.pos)


def test_a_full_climb_and_a_full_yaw_rate_are_flown(paper, hover_env):
    sc = continuous(paper, altitude_span=3.0, max_yaw_rate=1.0)
    env = hover_env(scenario=sc)
    hold = {a: np.zeros(4) for a in env.agents}
    env.step(hold)  # the cached heading is the placed UAV's from here on
    climb = {**hold, "uav_0": np.array([0.0, 0.0, 1.0, 1.0])}
    for _ in range(10):  # 1 s to spin up
        env.step(climb)
    yaw0 = _yaw(env)
    for _ in range(10):  # then 1 s at the commanded rate
        env.step(climb)
    turned = np.unwrap([yaw0, _yaw(env)])[1] - yaw0
    assert turned == pytest.approx(1.0, rel=0.1)  # r = 1: max_yaw_rate (1 rad/s) for 1 s
    for _ in range(30):  # 3 more seconds: settled at cruise + span
        env.step(climb)
    assert env.sim.pos[0, 0, 2] == pytest.approx(5.0 + 3.0, abs=0.1)
    np.testing.assert_allclose(env.sim.vel[0, 0, :2], 0.0, atol=0.1)


def _yaw(env) -> float:
    """uav_0's heading (ZYX yaw) from its attitude quaternion."""
    w, x, y, z = env.sim.quat[0, 0]
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def test_parallel_env_offers_box_actions_and_holds_a_missing_agent(tiny):
    from pettingzoo.test import parallel_api_test

    from toolkit.envs import recon_v0

    env = recon_v0.parallel_env(scenario=continuous(tiny))
    space = env.action_space("uav_0")
    assert space.shape == (4,) and float(space.low.min()) == -1.0
    env.reset(seed=0)
    start = env.sim.pos[0, 1].copy()
    for _ in range(20):
        env.step({"uav_0": np.array([0.0, 1.0, 0.0, 0.0], np.float32)})
    assert env.sim.vel[0, 0, 1] == pytest.approx(5.0, rel=0.1)
    np.testing.assert_allclose(env.sim.pos[0, 1, :2], start[:2], atol=0.2)  # held
    parallel_api_test(recon_v0.parallel_env(scenario=continuous(tiny)), num_cycles=70)
    copied = copy.deepcopy(env)  # a copy replays the float actions flown so far
    np.testing.assert_array_equal(copied.sim.pos, env.sim.pos)


def test_gym_wrappers_take_box_actions(tiny):
    from toolkit.envs.gym_wrappers import SingleUAVGymEnv, TeamGymEnv

    team = TeamGymEnv(scenario=continuous(tiny))
    assert team.action_space.shape == (8,)
    team.reset(seed=0)
    for _ in range(15):
        team.step(np.array([0, 1, 0, 0, 0, 1, 0, 0], np.float32))
    assert team.par.sim.vel[0, :, 1] == pytest.approx([5.0, 5.0], rel=0.15)
    single = SingleUAVGymEnv(scenario=continuous(tiny))
    assert single.action_space.shape == (4,)
    single.reset(seed=0)
    for _ in range(15):
        single.step(np.array([0.0, 1.0, 0.0, 0.0]))
    assert single.par.sim.vel[0, 0, 1] == pytest.approx(5.0, rel=0.15)
    assert abs(single.par.sim.vel[0, 1, 1]) < 0.3  # its teammate holds


def test_an_altitude_band_through_the_ceiling_is_refused(make_variant):
    make_variant("tiny.yaml", {"env": {"altitude_span": 9.0}})  # discrete: never read
    with pytest.raises(ScenarioError, match=r"env\.altitude_span.*ceiling"):
        make_variant("tiny.yaml", {"env": {"actions": "continuous", "altitude_span": 2.8}})
    with pytest.raises(ScenarioError, match=r"env\.altitude_span.*ground"):
        make_variant("tiny.yaml", {"env": {"actions": "continuous", "altitude_span": 4.9}})


def test_hold_is_the_zero_command():
    ours = continuous_commands(np.zeros((1, 4)), np.zeros(1), SCALE)
    np.testing.assert_array_equal(ours.values, action_commands(np.array([HOLD]), 5.0,
                                                               5.0).values)
