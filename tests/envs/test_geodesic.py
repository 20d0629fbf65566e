"""The obstacle-aware distance behind ``priority_distance: geodesic`` against exact geometry."""

from __future__ import annotations

import math

import numpy as np
import pytest

from toolkit.envs.geodesic import GeodesicField
from toolkit.envs.reward import RewardContext, compute_rewards, snapshot

CLEAR = 1.0


def _field(make_variant, obstacles):
    sc = make_variant("paper.yaml", {"obstacles": obstacles})
    return sc, GeodesicField(sc, CLEAR)


def _dist(field, p, r):
    pos = np.array([[[p[0], p[1], 5.0]]])
    rep = np.array([[[r[0], r[1], 0.0]]])
    return float(field.distances(pos, rep)[0, 0, 0])


def test_open_arena_distance_is_the_straight_line(make_variant):
    _, field = _field(make_variant, [])
    rng = np.random.default_rng(0)
    for _ in range(50):
        p, r = rng.uniform(0.0, 40.0, 2), rng.uniform(0.0, 40.0, 2)
        straight = math.dist(p, r)
        d = _dist(field, p, r)
        assert straight - 1e-9 <= d <= 1.04 * straight + 1e-9  # 16-neighbour grid: ≤ 2.8 %
        if straight <= field.near:
            assert d == pytest.approx(straight, abs=1e-9)


def test_path_around_a_cylinder_matches_the_tangent_path(make_variant):
    # A and B at distance a from the centre on opposite sides of a cylinder: the shortest
    # path keeping CLEAR from it runs tangent to the circle of radius R = r + CLEAR.
    centre, r, a = (20.0, 20.0), 2.0, 8.0
    _, field = _field(make_variant, [
        {"id": "c", "type": "cylinder", "center": list(centre), "radius": r, "height": 8.0}])
    big = r + CLEAR
    tangent = 2.0 * math.sqrt(a * a - big * big) + big * (math.pi - 2.0 * math.acos(big / a))
    d = _dist(field, (centre[0] - a, centre[1]), (centre[0] + a, centre[1]))
    assert d == pytest.approx(tangent, rel=0.03)
    assert d > 2.0 * a + 0.5  # clearly longer than the blocked straight line


@pytest.mark.parametrize("clearance", [None, 2.0])
def test_priority_clearance_widens_the_path(make_variant, clearance):
    # the reward's own field: priority_clearance (null: obstacle_distance, 1 m) sets the
    # radius R = r + clearance of the tangent path
    centre, r, a = (20.0, 20.0), 2.0, 8.0
    sc = make_variant("paper.yaml", {
        "obstacles": [{"id": "c", "type": "cylinder", "center": list(centre), "radius": r,
                       "height": 8.0}],
        "reward": {"priority_distance": "geodesic", "priority_clearance": clearance}})
    field = RewardContext.from_scenario(sc).geodesic
    big = r + (1.0 if clearance is None else clearance)
    assert field.clearance == big - r
    tangent = 2.0 * math.sqrt(a * a - big * big) + big * (math.pi - 2.0 * math.acos(big / a))
    d = _dist(field, (centre[0] - a, centre[1]), (centre[0] + a, centre[1]))
    assert d == pytest.approx(tangent, rel=0.03)


def test_low_obstacles_do_not_block(make_variant):
    _, field = _field(make_variant, [
        {"id": "c", "type": "cylinder", "center": [20.0, 20.0], "radius": 2.0, "height": 3.0}])
    assert _dist(field, (12.0, 20.0), (28.0, 20.0)) == pytest.approx(16.0, rel=0.01)


def test_inside_the_margin_the_distance_stays_finite_and_pulls_out(make_variant):
    _, field = _field(make_variant, [
        {"id": "c", "type": "cylinder", "center": [20.0, 20.0], "radius": 2.0, "height": 8.0}])
    inside = _dist(field, (22.5, 20.0), (30.0, 20.0))   # 0.5 m from the surface
    outside = _dist(field, (23.5, 20.0), (30.0, 20.0))  # 1.5 m from the surface
    assert math.isfinite(inside) and inside > outside + 1.0


def test_geodesic_priority_pays_for_flying_around_an_obstacle(hover_env, make_variant):
    # The low-value UAV just west of the cylinder c1 (19, 9) steps north, around it, towards
    # a vehicle reported due east of the cylinder: progress along the detour, a loss on the
    # straight line through the obstacle.
    targets = make_variant("paper.yaml", {}).model_dump()["targets"]
    targets[1].update(position=[30.0, 9.0, 0.0], report={"position": [30.0, 9.0, 0.0],
                                                         "sigma": 1.0})
    start, step = (16.2, 9.0), (16.2, 9.5)
    got = {}
    for mode in ("straight", "geodesic"):
        sc = make_variant("paper.yaml", {"targets": targets, "reward": {
            "priority_split": "flat", "priority_gain": 1.0, "priority_distance": mode}})
        env = hover_env({2: (*start, 5.0)}, scenario=sc)
        prev = snapshot(env.sim)
        env.sim.place_uav(0, 2, (*step, 5.0))
        _, terms = compute_rewards(env.sim, prev, ctx=env.reward_ctx)
        got[mode] = terms["priority"][0, 2]
    assert got["straight"] < 0.0 < got["geodesic"]
