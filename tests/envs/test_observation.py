"""The observation (paper Eq. 22) and global state: each part holds what it claims."""

from __future__ import annotations

import numpy as np
import pytest

from toolkit.envs.actions import HOLD
from toolkit.inform import make_batch_percept

DEPOT_REPORT = np.array([27.5, 28.5, 0.0])


def _obs(env):
    return env.builder.observe(make_batch_percept(env.sim), env._reports)[0]


def test_layout_covers_the_vector(paper):
    from toolkit.envs.observation import ObservationBuilder

    b = ObservationBuilder(paper)
    sizes = {k: s.stop - s.start for k, s in b.layout.items()}
    assert sizes == {"own_pos": 3, "own_vel": 3, "own_att": 3, "own_rate": 3,
                     "teammates": 14, "task": 1, "ranges": 8, "targets": 8, "coverage": 81}
    assert b.obs_dim == sum(sizes.values()) == 124
    assert b.state_dim == 3 * 14 + 2 * 7 + 2


def test_own_and_teammate_parts(hover_env):
    env = hover_env({0: (30.0, 10.0, 5.0), 1: (10.0, 30.0, 7.5)})
    o = _obs(env)
    L = env.builder.layout
    np.testing.assert_allclose(o[0, L["own_pos"]], (0.5, -0.5, 0.0), atol=1e-6)
    np.testing.assert_allclose(o[0, L["own_vel"]], 0.0, atol=1e-6)
    team = o[0, L["teammates"]].reshape(2, 7)
    np.testing.assert_allclose(team[0, :3], (-0.5, 0.5, 0.25), atol=1e-6)  # uav_1 − uav_0
    assert team[0, 6] == 1.0 and team[1, 6] == 1.0
    assert o[:, L["task"]].ravel().tolist() == [1.0, 1.0, 0.0]


def test_near_scaled_teammate_positions(hover_env, make_variant):
    sc = make_variant("paper.yaml", {"env": {"teammate_near_scale": 2.0}})
    env = hover_env({0: (10.0, 20.0, 5.0), 1: (10.6, 20.8, 5.0), 2: (30.0, 20.0, 5.0)},
                    scenario=sc)
    o = _obs(env)
    team = o[0, env.builder.layout["teammates"]].reshape(2, 7)
    near = np.array([0.6, 0.8, 0.0])  # 1 m away: Δ / (1 + 2)
    np.testing.assert_allclose(team[0, :3], near / 3.0, atol=1e-6)
    far = np.array([20.0, 0.0, 0.0])  # 20 m away: 20 / 22, close to unit length
    np.testing.assert_allclose(team[1, :3], far / 22.0, atol=1e-6)


def test_lost_teammate_is_zeroed(hover_env):
    env = hover_env({1: (20.0, 40.4, 5.0)})
    env.step({a: HOLD for a in env.agents})
    o = _obs(env)
    team0 = o[0, env.builder.layout["teammates"]].reshape(2, 7)
    np.testing.assert_array_equal(team0[0], 0.0)  # uav_1 lost
    assert team0[1, 6] == 1.0  # uav_2 still flies
    np.testing.assert_array_equal(o[1], 0.0)


def test_velocity_and_attitude_scaling(hover_env):
    env = hover_env({0: (20.0, 32.0, 5.0)})
    for _ in range(15):
        env.step({"uav_0": 1, "uav_1": HOLD, "uav_2": HOLD})  # east at cruise
    o = _obs(env)
    L = env.builder.layout
    np.testing.assert_allclose(o[0, L["own_vel"]], env.sim.vel[0, 0] / 5.0, rtol=1e-5)
    assert o[0, L["own_vel"]][0] == pytest.approx(1.0, abs=0.1)
    np.testing.assert_allclose(o[0, L["own_att"]], env.sim.euler[0, 0] / np.pi, atol=1e-6)
    np.testing.assert_allclose(o[0, L["own_rate"]], env.sim.omega[0, 0] / np.pi, atol=1e-6)


def test_target_vectors_and_detected_flags(hover_env):
    env = hover_env({0: (27.0, 28.0, 5.0)})
    o = _obs(env)
    tg = o[1, env.builder.layout["targets"]].reshape(2, 4)
    expect = (DEPOT_REPORT - env.sim.pos[0, 1]) / 40.0
    expect[2] = (0.0 - env.sim.pos[0, 1, 2]) / 10.0
    np.testing.assert_allclose(tg[0, :3], expect, atol=1e-6)
    assert tg[0, 3] == 0.0
    env.step({a: HOLD for a in env.agents})
    tg = _obs(env)[1, env.builder.layout["targets"]].reshape(2, 4)
    assert tg[0, 3] == 1.0 and tg[1, 3] == 0.0  # the depot, seen by uav_0, for everyone


def test_range_readings_see_the_cylinder(hover_env):
    env = hover_env({0: (19.0 + 1.5 + 3.0, 9.0, 5.0)})  # 3 m east of cylinder c1, facing east
    env.step({a: HOLD for a in env.agents})
    r = _obs(env)[0, env.builder.layout["ranges"]]
    beams = env.sim.beam_dirs
    west = int(np.argmin(beams[:, 0]))  # body −x beam points west at yaw 0
    assert r[west] == pytest.approx(3.0 / 10.0, abs=0.02)
    assert r.max() == 1.0  # other beams reach nothing within 10 m


def test_coverage_window_centre_edges_and_teammates(hover_env):
    env = hover_env({0: (0.25, 0.25, 5.0), 1: (20.25, 20.25, 5.0)})
    env.step({a: HOLD for a in env.agents})
    W = env.scenario.env.coverage_window
    win = _obs(env)[0, env.builder.layout["coverage"]].reshape(W, W)
    h = W // 2
    assert (win[:h, :] == -1.0).all() and (win[:, :h] == -1.0).all()  # outside the arena
    assert win[h, h] == 1.0  # the cell under the UAV is scouted
    inside = (env.sim.coverage_bits[0, : h + 1, : h + 1] != 0).astype(np.float32)
    np.testing.assert_array_equal(win[h:, h:], inside)
    # uav_2 flies over the cells uav_1 scouted: it sees them as scouted
    env.sim.place_uav(0, 2, (20.25, 20.25, 7.0))
    win2 = _obs(env)[2, env.builder.layout["coverage"]].reshape(W, W)
    assert win2[h, h] == 1.0


def test_state_holds_coverage_fraction_and_time(hover_env):
    env = hover_env()
    for _ in range(3):
        env.step({a: HOLD for a in env.agents})
    s = env.state()
    bits = env.sim.coverage_bits[0]
    assert s[-2] == pytest.approx((bits != 0).mean())
    assert s[-1] == pytest.approx(3 / 400)
    assert s[-2] > 0.0


def test_lost_agent_gets_its_final_observation(hover_env):
    env = hover_env({1: (20.0, 40.4, 5.0)})
    obs, _, term, _, _ = env.step({a: HOLD for a in env.agents})
    assert term["uav_1"]
    own = obs["uav_1"][env.builder.layout["own_pos"]]
    centre, half = np.array([20.0, 20.0, 5.0]), np.array([20.0, 20.0, 5.0])
    np.testing.assert_allclose(own, (env.sim.pos[0, 1] - centre) / half, atol=1e-6)
    assert own[1] > 1.0  # beyond the north wall


def test_state_layout_names_the_slices(hover_env):
    env = hover_env({0: (27.0, 28.0, 5.0)})
    env.step({a: HOLD for a in env.agents})
    s, lay = env.state(), env.builder.state_layout
    tg = s[lay["targets"]].reshape(2, 7)
    assert tg[:, 6].tolist() == [1.0, 0.0]
    np.testing.assert_allclose(tg[0, :3], ((27.0 - 20) / 20, (28.0 - 20) / 20, -1.0), atol=1e-6)
    uavs = s[lay["uavs"]].reshape(3, 14)
    assert uavs[:, 12].tolist() == [1.0, 1.0, 1.0] and uavs[:, 13].tolist() == [1.0, 1.0, 0.0]
    assert s[lay["elapsed_fraction"]][0] == pytest.approx(1 / 400)


@pytest.mark.parametrize("sees_uavs", [True, False])
def test_range_beams_see_teammates(hover_env, make_variant, sees_uavs):
    # uav_1 hovers 3 m straight ahead (+x) of uav_0, which faces +x: beam 0 meets its
    # enclosing sphere 3 m − radius away when the sensors see UAVs; the opposite beam not.
    sc = make_variant("paper.yaml", {"uavs": {"range_sensors": {"sees_uavs": sees_uavs}}})
    env = hover_env({0: (8.0, 35.0, 5.0), 1: (11.0, 35.0, 5.0), 2: (5.0, 30.0, 5.0)},
                    scenario=sc)
    env.step({a: HOLD for a in env.agents})
    sim = env.sim
    gap = float(np.linalg.norm(sim.pos[0, 1] - sim.pos[0, 0]))
    ranges = sim.ranges[0, 0]
    if sees_uavs:
        assert ranges[0] == pytest.approx(gap - sim.radius, abs=0.05)
        assert sim.ranges[0, 1, 4] == pytest.approx(gap - sim.radius, abs=0.05)
    else:
        assert ranges[0] == sim.max_range
    assert ranges[4] == sim.max_range
