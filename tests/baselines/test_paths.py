"""OMPL paths: clearance checked analytically, near the visibility-graph optimum, seeded."""

from __future__ import annotations

import math

import numpy as np
import pytest

from baselines.paths import PlannerConfig, PlanningSpace, plan_path
from baselines.reference import ReferenceConfig, build_reference
from baselines.visgraph import shortest_path_2d, world_polygons
from toolkit.errors import PlanningError
from toolkit.sim.world import World, obstacle_distance

RADIUS = 0.3
ALT = 5.0
BOUNDS = np.array([[0.0, 40.0], [0.0, 40.0], [0.0, 10.0]])
BOXES = np.array(
    [[15.0, 15.0, 5.0, 4.0, 4.0, 5.0, 0.3, 0.0], [28.0, 24.0, 5.0, 3.0, 1.5, 5.0, -0.5, 0.0]]
)
CYLS = np.array([[22.0, 8.0, 2.0, 0.0, 12.0], [10.0, 28.0, 2.5, 0.0, 12.0]])
THREATS = np.array([[20.0, 30.0, 3.0]])
START = np.array([2.0, 2.0, ALT])
GOAL = np.array([35.0, 33.0, ALT])


@pytest.fixture(scope="module")
def world() -> World:
    return World.from_arrays(BOUNDS, BOXES, CYLS)


def dense(points: np.ndarray, step: float = 0.02) -> np.ndarray:
    out = [points[:1]]
    for a, b in zip(points[:-1], points[1:], strict=True):
        n = max(1, int(math.ceil(np.linalg.norm(b - a) / step)))
        out.append(a + np.linspace(0, 1, n + 1)[1:, None] * (b - a))
    return np.vstack(out)


def assert_clear(points: np.ndarray, cfg: PlannerConfig) -> None:
    """Clearance from the *original* obstacles and threat discs, by analytic distance."""
    d = obstacle_distance(np.ascontiguousarray(points), BOXES, CYLS)
    assert d.min() >= RADIUS + cfg.margin - 1e-6
    for cx, cy, r in THREATS:
        assert np.hypot(points[:, 0] - cx, points[:, 1] - cy).min() >= r + cfg.threat_margin - 1e-6
    assert np.all(points[:, :2] >= BOUNDS[:2, 0] + cfg.wall_margin - 1e-9)
    assert np.all(points[:, :2] <= BOUNDS[:2, 1] - cfg.wall_margin + 1e-9)


@pytest.mark.parametrize("planner", ["bitstar", "informed_rrtstar", "rrtstar", "rrtconnect"])
def test_paths_keep_clearance(world: World, planner: str) -> None:
    cfg = PlannerConfig(planner=planner)
    space = PlanningSpace.build(world, RADIUS, ALT, cfg, THREATS)
    goals = [GOAL, np.array([20.0, 38.0, ALT]), np.array([38.0, 5.0, ALT])]
    for seed, goal in enumerate(goals, start=1):
        path = plan_path(space, START, goal, cfg, seed)
        assert np.allclose(path.points[0], START) and np.allclose(path.points[-1], goal)
        assert_clear(dense(path.points), cfg)
        ref = build_reference(path.points, 5.0, ReferenceConfig(), valid=space.point_valid)
        assert_clear(ref.pos, cfg)


def test_near_visibility_graph_optimum(world: World) -> None:
    cfg = PlannerConfig()
    space = PlanningSpace.build(world, RADIUS, ALT, cfg, THREATS)
    polys = world_polygons(
        space.world.boxes,
        space.world.cylinders,
        space.bounds[2, 0],
        space.bounds[2, 1],
        space.keepouts,
    )
    optimum, _ = shortest_path_2d(START, GOAL, polys)
    for seed in range(1, 9):
        ratio = plan_path(space, START, GOAL, cfg, seed).length / optimum
        # the polygon optimum may exceed the disc optimum slightly (circumscribed 32-gons)
        assert 0.99 <= ratio <= 1.05


def test_visibility_graph_square_analytic() -> None:
    square = [np.array([[1.0, -1.0], [1.0, 1.0], [-1.0, 1.0], [-1.0, -1.0]])]
    length, verts = shortest_path_2d(np.array([-3.0, 0.0]), np.array([3.0, 0.0]), square)
    assert length == pytest.approx(2 * math.sqrt(5.0) + 2.0, rel=1e-6)
    assert len(verts) == 4
    free, _ = shortest_path_2d(np.array([-3.0, 2.0]), np.array([3.0, 2.0]), square)
    assert free == pytest.approx(6.0)


def test_same_seed_same_path(world: World) -> None:
    cfg = PlannerConfig(planner="informed_rrtstar")
    space = PlanningSpace.build(world, RADIUS, ALT, cfg, THREATS)
    a = plan_path(space, START, GOAL, cfg, 5).points
    b = plan_path(space, START, GOAL, cfg, 6).points
    c = plan_path(space, START, GOAL, cfg, 5).points
    np.testing.assert_array_equal(a, c)
    assert a.shape != b.shape or not np.array_equal(a, b)


def test_goal_in_obstacle_raises(world: World) -> None:
    cfg = PlannerConfig()
    space = PlanningSpace.build(world, RADIUS, ALT, cfg)
    with pytest.raises(PlanningError, match="goal"):
        plan_path(space, START, np.array([15.0, 15.0, ALT]), cfg)


def test_enclosed_goal_fails_with_error() -> None:
    # four walls around (30, 30): free goal, no way in
    walls = np.array(
        [
            [30.0, 34.0, 5.0, 5.0, 0.5, 5.0, 0.0, 0.0],
            [30.0, 26.0, 5.0, 5.0, 0.5, 5.0, 0.0, 0.0],
            [26.0, 30.0, 5.0, 0.5, 5.0, 5.0, 0.0, 0.0],
            [34.0, 30.0, 5.0, 0.5, 5.0, 5.0, 0.0, 0.0],
        ]
    )
    cfg = PlannerConfig(check_budget=300, retries=1)
    space = PlanningSpace.build(World.from_arrays(BOUNDS, walls), RADIUS, ALT, cfg)
    with pytest.raises(PlanningError, match="no path"):
        plan_path(space, START, np.array([30.0, 30.0, ALT]), cfg)


def test_reference_respects_limits() -> None:
    cfg = ReferenceConfig()
    pts = np.array([[0.0, 0.0, 5.0], [20.0, 0.0, 5.0], [20.0, 20.0, 5.0], [0.0, 20.0, 5.0]])
    ref = build_reference(pts, 5.0, cfg)
    speed = np.linalg.norm(ref.vel, axis=1)
    r = cfg.corner_radius
    assert speed.max() <= 5.0 + 1e-9
    assert speed[0] == 0.0 and speed[-1] == pytest.approx(0.0, abs=1e-9)
    p, _, acc = ref.sample(np.linspace(0.0, ref.duration, 2000))
    assert np.allclose(p[-1], pts[-1])
    # tangential and centripetal limits together bound the acceleration
    assert np.linalg.norm(acc, axis=1).max() <= 1.05 * math.hypot(
        cfg.max_accel, cfg.max_lateral_accel
    )
    # on a corner arc (radius R) the speed obeys v²/R ≤ a_lat
    apex = np.array([20.0 - r * (1 - math.sqrt(0.5)), r * (1 - math.sqrt(0.5)), 5.0])
    near = np.linalg.norm(ref.pos - apex, axis=1).argmin()
    assert speed[near] ** 2 / r <= cfg.max_lateral_accel + 1e-6
    # the rounded path is shorter than the polyline by 2·R·(2 − π/2) per right-angle corner
    assert ref.length == pytest.approx(60.0 - 2 * r * (2 - math.pi / 2), abs=0.05)
    # flight time at least length / cruise speed
    assert ref.duration > ref.length / 5.0


def test_filtered_checks_equal_the_broad_phase(world: World) -> None:
    """The planner's checks send fcl only the obstacles whose padded bounds reach the query;
    their answers equal the broad-phase manager's (`World.collides`,
    `World.capsule_collides`) on random queries, half of them within 0.1 mm of an obstacle's
    bounds, where the yawed boxes' corners leave their bounds partly empty."""
    from baselines.paths import (
        _SEGMENT_RADIUS,
        _capsule_collides,
        _sphere_collides,
        obstacle_bounds,
    )

    inflated = world.inflated(RADIUS)
    bounds = obstacle_bounds(inflated)
    rng = np.random.default_rng(3)
    lo, hi = BOUNDS[:, 0], BOUNDS[:, 1]
    hits = [0, 0]
    for i in range(2000):
        a = lo + rng.random(3) * (hi - lo)
        if i % 2:
            x0, x1, y0, y1, z0, z1 = bounds[rng.integers(len(bounds))]
            a = np.array([rng.choice([x0, x1]) + rng.normal(0.0, 1e-4), rng.uniform(y0, y1),
                          rng.uniform(z0, z1)])
        b = a + rng.normal(0.0, 3.0, 3)
        point = bool(inflated.collides(a[None], _SEGMENT_RADIUS)[0])
        segment = inflated.capsule_collides(a, b, _SEGMENT_RADIUS)
        assert _sphere_collides(inflated, bounds, a) == point
        assert _capsule_collides(inflated, bounds, a, b) == segment
        hits[0] += point
        hits[1] += segment
    assert min(hits) > 50 and max(hits) < 1950  # both answers well represented
