"""Every reward term fires where it must (paper Eqs. 26-32), in hand-built situations.

UAVs are put in place with the simulation's documented test helper ``place_uav`` (level,
hovering motors) through the ``hover_env`` fixture. Terms are checked through real env
steps and, for pure geometry, as a function of a placed state
(``compute_rewards(sim, snapshot(sim))``).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from toolkit.envs.actions import HOLD
from toolkit.envs.reward import compute_rewards, snapshot, task_flags
from toolkit.scenario import RewardConfig
from toolkit.sim.simulation import Simulation

HOLD_ALL = {"uav_0": HOLD, "uav_1": HOLD, "uav_2": HOLD}
DEPOT, DEPOT_REPORT = (27.0, 28.0), (27.5, 28.5)
VEHICLE_REPORT = (29.5, 12.6)
C1, C1_R = (19.0, 9.0), 1.5


def terms_now(env):
    """Unweighted terms (N,) of the placed state against itself (no motion)."""
    _, terms = compute_rewards(env.sim, snapshot(env.sim), ctx=env.reward_ctx)
    return {k: v[0] for k, v in terms.items()}


def test_parked_uavs_get_no_safety_penalty(hover_env):
    env = hover_env()
    _, _, _, _, info = env.step(HOLD_ALL)
    for a in env.possible_agents:
        assert info[a]["r_safe"] == 0.0
        assert info[a]["r_finish"] == 0.0


@pytest.mark.parametrize("gap, fires", [(0.8, True), (1.3, False)])
def test_collision_near_obstacle(hover_env, gap, fires):
    env = hover_env({0: (C1[0] + C1_R + gap, C1[1], 5.0)})
    _, _, term, _, info = env.step(HOLD_ALL)
    assert not term["uav_0"], "the UAV did not touch the cylinder"
    assert info["uav_0"]["r_collision"] == (-5.0 if fires else 0.0)
    assert info["uav_1"]["r_collision"] == 0.0


def test_out_of_bounds_penalty_and_removal(hover_env):
    env = hover_env({0: (-0.3, 20.0, 5.0)})
    _, rew, term, trunc, info = env.step(HOLD_ALL)
    assert info["uav_0"]["r_out"] == -10.0
    assert info["uav_0"]["r_safe"] == -10.0
    assert term["uav_0"] and not trunc["uav_0"]
    assert env.agents == ["uav_1", "uav_2"]
    assert not term["uav_1"]
    # a lost UAV earns nothing afterwards
    prev = snapshot(env.sim)
    env.step({"uav_1": HOLD, "uav_2": HOLD})
    _, terms = compute_rewards(env.sim, prev, ctx=env.reward_ctx)
    assert all(terms[k][0, 0] == 0.0 for k in terms)


def test_backward_flight_is_penalised(hover_env):
    env = hover_env({0: (20.0, 35.0, 5.0)})
    sw = 6
    for _ in range(3):
        _, _, _, _, info = env.step({"uav_0": sw, "uav_1": HOLD, "uav_2": HOLD})
    v = env.sim.vel[0, 0]
    assert v[0] < -0.1 and v[1] < -0.1
    assert info["uav_0"]["r_speed"] == -0.1


@pytest.mark.parametrize("action", [2, 7, 1])  # NE, S, E: never both components negative
def test_forward_speed_reward(hover_env, action):
    env = hover_env({0: (20.0, 20.0, 5.0)})
    for _ in range(5):
        _, _, _, _, info = env.step({"uav_0": action, "uav_1": HOLD, "uav_2": HOLD})
    v = env.sim.vel[0, 0]
    assert math.hypot(v[0], v[1]) > 2.0
    assert info["uav_0"]["r_speed"] == pytest.approx(0.03 * math.hypot(v[0], v[1]))


def test_detection_over_a_target(hover_env):
    env = hover_env({0: (*DEPOT, 5.0)})
    _, _, term, _, info = env.step(HOLD_ALL)
    assert env.sim.detected[0, 0] and not env.sim.detected[0, 1]
    share = 10.0 / 11.0  # depot value 10 of total 11
    assert info["uav_0"]["r_finish"] == pytest.approx(10.0 * share)
    assert info["uav_1"]["r_finish"] == 0.0
    assert info["uav_0"]["r_proximity"] == -1.0  # inside the depot's 3 m threat zone
    assert info["uav_0"]["r_collision"] == 0.0  # 5 m above it: no target collision
    assert not term["uav_0"]  # the vehicle is still undetected
    _, _, _, _, info = env.step(HOLD_ALL)
    assert info["uav_0"]["r_finish"] == 0.0  # paid once, on the first detection


def test_first_detection_is_split_between_finders(hover_env):
    # stacked 1 m apart vertically: both cameras see the depot, no crash
    env = hover_env({0: (*DEPOT, 5.0), 1: (*DEPOT, 6.0)})
    _, _, _, _, info = env.step(HOLD_ALL)
    assert env.sim.alive[0].all()
    assert info["uav_0"]["r_finish"] == pytest.approx(5.0 * 10.0 / 11.0)
    assert info["uav_1"]["r_finish"] == pytest.approx(5.0 * 10.0 / 11.0)


def test_all_targets_found_terminates(hover_env):
    env = hover_env({0: (*DEPOT, 5.0), 2: (30.0, 12.0, 5.0)})
    _, _, term, trunc, info = env.step(HOLD_ALL)
    assert all(term.values()) and not any(trunc.values())
    assert env.agents == []
    total = sum(info[a]["r_finish"] for a in env.possible_agents)
    assert total == pytest.approx(10.0)  # finish_reward, shared by value


def test_target_collision_is_three_dimensional(hover_env):
    env = hover_env({0: (*DEPOT, 0.8)})
    assert terms_now(env)["collision"][0] == -5.0
    env = hover_env({0: (DEPOT[0] + 0.2, DEPOT[1], 5.0)})
    t = terms_now(env)
    assert t["collision"][0] == 0.0
    assert t["proximity"][0] == -1.0


def test_teammate_collision_distance(hover_env):
    env = hover_env({0: (10.0, 35.0, 5.0), 1: (10.05, 35.0, 5.0)})  # 0.1·d_safe = 0.1 m
    t = terms_now(env)
    assert t["collision"][0] == -5.0 and t["collision"][1] == -5.0
    assert t["collision"][2] == 0.0
    env = hover_env({0: (10.0, 35.0, 5.0), 1: (10.15, 35.0, 5.0)})
    assert terms_now(env)["collision"][0] == 0.0


def test_guide_follows_eq_28(hover_env):
    env = hover_env({0: (*DEPOT_REPORT, 5.0)})
    d = math.dist(DEPOT_REPORT, VEHICLE_REPORT)
    assert terms_now(env)["guide"][0] == pytest.approx(2.0 - d / 20.0)
    assert terms_now(env)["guide"][1] == 0.0  # far from both reports: c < 0 → 0


def test_priority_rewards_progress_towards_own_group(hover_env):
    env = hover_env({0: (20.0, 20.0, 5.0), 2: (20.0, 5.0, 5.0)})
    prev = snapshot(env.sim)

    def towards(p, goal, step):
        d = np.subtract(goal, p[:2])
        return (*(p[:2] + step * d / np.linalg.norm(d)), p[2])

    env.sim.place_uav(0, 0, towards(np.array([20.0, 20.0, 5.0]), DEPOT_REPORT, 0.5))
    env.sim.place_uav(0, 2, towards(np.array([20.0, 5.0, 5.0]), VEHICLE_REPORT, -0.25))
    _, terms = compute_rewards(env.sim, prev, ctx=env.reward_ctx)
    step = 5.0 * 0.1  # cruise speed × decision period
    assert terms["priority"][0, 0] == pytest.approx(0.5 / step)  # high group, value share 1
    assert terms["priority"][0, 2] == pytest.approx(-0.1 * 0.25 / step)  # low group, 1/10
    assert terms["priority"][0, 1] == 0.0  # did not move


def test_priority_moves_on_after_detection(hover_env):
    env = hover_env({0: (*DEPOT, 5.0)})
    env.step(HOLD_ALL)  # depot detected; the high group has no target left
    prev = snapshot(env.sim)
    env.sim.place_uav(0, 0, (DEPOT[0] - 0.5, DEPOT[1], 5.0))
    _, terms = compute_rewards(env.sim, prev, ctx=env.reward_ctx)
    assert terms["priority"][0, 0] == 0.0


def _hold_commands(env):
    from toolkit.envs.actions import action_commands

    sc = env.scenario
    return action_commands(np.zeros((1, sc.n_uavs), dtype=int), sc.uavs.cruise_speed,
                           sc.uavs.cruise_altitude)


def test_weights_combine_terms(hover_env, paper):
    from toolkit.scenario import RewardWeights

    w = RewardWeights(safe=2.0, priority=0.0, speed=3.0, guide=0.5, finish=0.0)
    cfg = paper.reward.model_copy(update={"weights": w})
    env = hover_env({0: (C1[0] + C1_R + 0.8, C1[1], 5.0), 1: (*DEPOT, 5.0)})
    prev = snapshot(env.sim)
    env.sim.step(_hold_commands(env))
    total, t = compute_rewards(env.sim, prev, cfg)
    np.testing.assert_allclose(total, 2.0 * t["safe"] + 3.0 * t["speed"] + 0.5 * t["guide"])
    assert t["finish"][0, 1] > 0.0 and t["safe"][0, 0] == -5.0


def test_task_flags_fixed_allocation(paper, tiny, make_variant):
    assert task_flags(paper).tolist() == [True, True, False]  # depot needs 2 UAVs
    assert task_flags(tiny).tolist() == [False, False]  # only a low-value target
    one = {"uavs": {"starts": [{"position": [3.0, 3.0, 0.0]}]}}
    assert task_flags(make_variant("paper.yaml", one)).tolist() == [True]


def test_nearest_task_allocation_has_the_least_total_distance(paper, make_variant):
    # starts [3,3], [5,3], [3,5]; depot (high, 2 UAVs) [27,28], vehicle (low) [30,12]
    nearest = make_variant("paper.yaml", {"env": {"task_allocation": "nearest"}})
    flags = task_flags(nearest)
    starts = nearest.start_positions[:, :2]
    depot, vehicle = np.array([27.0, 28.0]), np.array([30.0, 12.0])

    def total(low: int) -> float:
        return sum(np.linalg.norm(starts[i] - (vehicle if i == low else depot))
                   for i in range(3))

    brute = min(range(3), key=total)  # which single UAV goes to the vehicle
    assert brute == 1 and flags.tolist() == [True, False, True]
    # the chosen routes do not cross, the start-order ones do
    assert not _segments_cross(starts[0], depot, starts[1], vehicle)
    assert _segments_cross(starts[2], vehicle, starts[0], depot)
    # moving the vehicle's nearest start far away hands the vehicle to another UAV
    moved = make_variant("paper.yaml", {"env": {"task_allocation": "nearest"}, "uavs": {
        "starts": [{"position": [3.0, 3.0, 0.0]}, {"position": [3.0, 37.0, 0.0]},
                   {"position": [3.0, 5.0, 0.0]}]}})
    assert task_flags(moved).tolist() == [False, True, True]


def _segments_cross(a, b, c, d) -> bool:
    """Whether the open segments ab and cd intersect (2-D orientation test)."""
    def side(p, q, r):
        return np.sign((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]))
    return side(a, b, c) != side(a, b, d) and side(c, d, a) != side(c, d, b)


def test_single_simulation_drops_the_copy_axis(paper):
    sim = Simulation(paper, seed=0, log=False)
    prev = snapshot(sim)
    sim.step(_hold_commands(type("E", (), {"scenario": paper})()))
    total, terms = compute_rewards(sim, prev)
    assert total.shape == (3,) and terms["guide"].shape == (3,)
    assert np.all(terms["safe"] == 0.0)


def test_flat_finish_pays_every_target_the_same(hover_env, paper):
    reward = paper.reward.model_copy(update={"finish_split": "flat", "finish_reward": 200.0})
    flat = paper.model_copy(update={"reward": reward})
    env = hover_env({0: (*DEPOT, 5.0), 2: (30.0, 12.0, 5.0)}, scenario=flat)
    _, _, term, _, info = env.step(HOLD_ALL)
    assert all(term.values())
    # the low-value vehicle (1/11 of the value) pays as much as the depot
    assert info["uav_0"]["r_finish"] == pytest.approx(200.0)
    assert info["uav_2"]["r_finish"] == pytest.approx(200.0)
    assert info["uav_1"]["r_finish"] == 0.0


def test_flat_priority_pulls_every_group_alike(hover_env, paper):
    reward = paper.reward.model_copy(update={"priority_split": "flat", "priority_gain": 3.0})
    env = hover_env({2: (20.0, 5.0, 5.0)}, scenario=paper.model_copy(update={"reward": reward}))
    prev = snapshot(env.sim)
    d = np.subtract(VEHICLE_REPORT, (20.0, 5.0))
    x, y = np.array([20.0, 5.0]) + 0.25 * d / np.linalg.norm(d)
    env.sim.place_uav(0, 2, (x, y, 5.0))
    _, terms = compute_rewards(env.sim, prev, ctx=env.reward_ctx)
    # the low-value group's pull is no longer scaled by its 1/10 value share
    assert terms["priority"][0, 2] == pytest.approx(3.0 * 0.25 / (5.0 * 0.1))


@pytest.mark.parametrize("where, term, base", [
    ((-0.3, 20.0, 5.0), "r_out", -10.0),                    # leaves the arena
    ((C1[0] + C1_R - 0.1, C1[1], 5.0), "r_collision", -5.0),  # inside the cylinder c1
])
def test_loss_penalty_is_paid_once_on_the_step_a_uav_is_lost(hover_env, make_variant, where,
                                                              term, base):
    sc = make_variant("paper.yaml", {"reward": {"loss_penalty": -100.0}})
    env = hover_env({0: where}, scenario=sc)
    _, _, done, _, info = env.step(HOLD_ALL)
    assert done["uav_0"]
    assert info["uav_0"][term] == pytest.approx(base - 100.0)
    assert info["uav_1"]["r_safe"] == 0.0
    prev = snapshot(env.sim)
    env.step({"uav_1": HOLD, "uav_2": HOLD})
    _, terms = compute_rewards(env.sim, prev, ctx=env.reward_ctx)
    assert terms["safe"][0, 0] == 0.0  # not again


@pytest.mark.parametrize("when_done, pulled", [("stop", False), ("others", True)])
def test_priority_after_the_group_is_done(hover_env, make_variant, when_done, pulled):
    sc = make_variant("paper.yaml", {"reward": {
        "priority_split": "flat", "priority_gain": 1.0, "priority_when_done": when_done}})
    env = hover_env({0: (*DEPOT, 5.0), 1: (20.0, 5.0, 5.0)}, scenario=sc)
    _, _, done, _, _ = env.step(HOLD_ALL)  # uav_0 sees the depot: the high group is done
    assert env.sim.detected[0].tolist() == [True, False] and not any(done.values())
    prev = snapshot(env.sim)
    d = np.subtract(VEHICLE_REPORT, (20.0, 5.0))
    x, y = np.array([20.0, 5.0]) + 0.25 * d / np.linalg.norm(d)
    env.sim.place_uav(0, 1, (x, y, 5.0))  # uav_1 (high group) steps towards the vehicle
    _, terms = compute_rewards(env.sim, prev, ctx=env.reward_ctx)
    expected = 0.25 / (5.0 * 0.1) if pulled else 0.0
    assert terms["priority"][0, 1] == pytest.approx(expected)


def test_separation_is_a_potential_difference(hover_env, make_variant):
    sc = make_variant("paper.yaml", {"reward": {"separation_gain": 6.0,
                                                "separation_distance": 3.0}})
    env = hover_env({0: (10.0, 20.0, 5.0), 1: (12.5, 20.0, 5.0), 2: (30.0, 35.0, 5.0)},
                    scenario=sc)

    def move_uav_1(x):
        prev = snapshot(env.sim)
        env.sim.place_uav(0, 1, (x, 20.0, 5.0))
        return compute_rewards(env.sim, prev, ctx=env.reward_ctx)[1]

    closer = move_uav_1(11.5)  # 2.5 m → 1.5 m: Φ from −6·(1/6) to −6·(1/2)
    assert closer["separation"][0, :2] == pytest.approx([-2.0, -2.0])
    assert closer["separation"][0, 2] == 0.0  # uav_2 is far from both
    assert closer["safe"][0, 0] == pytest.approx(closer["collision"][0, 0] - 2.0)
    back = move_uav_1(12.5)  # the same way back pays the cost back
    assert back["separation"][0, :2] == pytest.approx([2.0, 2.0])
    assert move_uav_1(16.0)["separation"][0, 0] == pytest.approx(1.0)  # 2.5 m → 6 m: Φ −1 → 0
    assert move_uav_1(17.0)["separation"][0, 0] == 0.0  # 6 m → 7 m: outside the range


def test_separation_is_off_in_the_literal_profile(hover_env):
    assert RewardConfig(profile="literal").separation_gain == 0.0
    env = hover_env({0: (10.0, 20.0, 5.0), 1: (12.5, 20.0, 5.0)})  # PAPER_FIXED: gain 0
    prev = snapshot(env.sim)
    env.sim.place_uav(0, 1, (11.5, 20.0, 5.0))
    _, terms = compute_rewards(env.sim, prev, ctx=env.reward_ctx)
    assert terms["separation"][0].tolist() == [0.0, 0.0, 0.0]
