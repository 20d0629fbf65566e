"""The nine actions (paper Fig. 7) are flown by the shared flight controller."""

from __future__ import annotations

import math

import numpy as np
import pytest

from toolkit.envs.actions import ACTION_NAMES, DIRECTIONS, HOLD, action_commands
from toolkit.sim.control import CommandLevel

CENTRE = (20.0, 35.0, 5.0)  # open air in the paper scenario, 5 m below the ceiling


def test_compass_table():
    expect = {"E": (1, 0), "N": (0, 1), "W": (-1, 0), "S": (0, -1)}
    for name, d in expect.items():
        np.testing.assert_array_equal(DIRECTIONS[ACTION_NAMES.index(name)], d)
    h = math.sqrt(0.5)
    np.testing.assert_allclose(DIRECTIONS[ACTION_NAMES.index("SW")], (-h, -h))
    np.testing.assert_array_equal(DIRECTIONS[HOLD], (0, 0))


def test_commands_are_velocity_altitude_setpoints():
    cmd = action_commands(np.array([[0, 3, 6]]), 5.0, 4.0)
    assert cmd.level.shape == (1, 3)
    assert np.all(cmd.level == CommandLevel.VELOCITY_ALTITUDE)
    np.testing.assert_allclose(cmd.values[0, 1, :3], (0.0, 5.0, 4.0), atol=1e-12)
    assert np.isnan(cmd.values[..., 3]).all()  # hold heading
    with pytest.raises(ValueError):
        action_commands(np.array([9]), 5.0, 4.0)


def test_hold_keeps_a_hovering_uav_within_0_2_m(hover_env):
    env = hover_env({0: CENTRE})
    start = env.sim.pos[0, 0].copy()
    env.step({a: HOLD for a in env.agents})
    assert np.linalg.norm(env.sim.pos[0, 0] - start) < 0.2
    for _ in range(20):  # and it keeps holding over 2 s
        env.step({a: HOLD for a in env.agents})
    assert np.linalg.norm(env.sim.pos[0, 0] - start) < 0.2


@pytest.mark.parametrize("action", range(1, 9))
def test_direction_actions_reach_cruise_in_their_direction(hover_env, action):
    env = hover_env({0: (20.0, 32.0, 5.0)})  # 7.5 m of free air in every direction
    sc = env.scenario
    dt = sc.timing.decision_dt
    last = env.sim.pos[0, 0].copy()
    for _ in range(15):
        env.step({"uav_0": action, "uav_1": HOLD, "uav_2": HOLD})
        p = env.sim.pos[0, 0].copy()
        # never a jump: at most a little more than cruise speed × decision period per step
        assert np.linalg.norm(p - last) <= 1.2 * sc.uavs.cruise_speed * dt
        last = p
    v = env.sim.vel[0, 0]
    speed = math.hypot(v[0], v[1])
    assert speed == pytest.approx(sc.uavs.cruise_speed, rel=0.1)
    cos = (v[:2] @ DIRECTIONS[action]) / speed
    assert cos > math.cos(math.radians(5.0))
    assert env.sim.pos[0, 0, 2] == pytest.approx(sc.uavs.cruise_altitude, abs=0.5)


def test_take_off_climbs_to_cruise_altitude(paper):
    from toolkit.envs import recon_v0

    env = recon_v0.parallel_env(scenario=paper)
    env.reset(seed=0)
    start = env.sim.pos[0].copy()
    for _ in range(40):
        env.step({a: HOLD for a in env.agents})
    np.testing.assert_allclose(env.sim.pos[0, :, 2], paper.uavs.cruise_altitude, atol=0.3)
    assert np.abs(env.sim.pos[0, :, :2] - start[:, :2]).max() < 0.2
