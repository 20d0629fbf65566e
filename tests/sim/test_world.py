"""World: fcl queries against analytic geometry, and the numba kernels against fcl."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from toolkit.sim.world import World, horizontal_obstacle_distance, obstacle_distance, ray_cast

BOUNDS = np.array([[0.0, 40.0], [0.0, 40.0], [0.0, 10.0]])
YAW = math.radians(30.0)
BOXES = np.array([
    [10.0, 10.0, 2.0, 2.0, 1.0, 2.0, YAW, 0.0],
    [25.0, 30.0, 4.0, 3.0, 1.5, 4.0, -1.1, 0.0],
    [30.0, 8.0, 6.0, 1.0, 1.0, 1.0, 0.0, 0.0],  # a floating box: bottom at z = 5
])
CYLS = np.array([
    [20.0, 20.0, 1.5, 0.0, 6.0],
    [8.0, 30.0, 2.5, 0.0, 9.0],
])


@pytest.fixture(scope="module")
def world() -> World:
    return World.from_arrays(BOUNDS, BOXES, CYLS)


def _box_axes(yaw: float) -> tuple[np.ndarray, np.ndarray]:
    return np.array([math.cos(yaw), math.sin(yaw), 0.0]), np.array([-math.sin(yaw),
                                                                    math.cos(yaw), 0.0])


def _near_obstacles(rng: np.random.Generator, n: int) -> np.ndarray:
    """Random points around every obstacle, inside and outside."""
    centres = np.vstack([BOXES[:, :3], np.c_[CYLS[:, :2], 0.5 * (CYLS[:, 3] + CYLS[:, 4])]])
    pick = centres[rng.integers(0, len(centres), n)]
    return pick + rng.uniform(-5.0, 5.0, (n, 3))


def test_analytic_distances_box_with_yaw_and_cylinder(world: World) -> None:
    ex, ey = _box_axes(YAW)
    c = BOXES[0, :3]
    pts = np.array([
        c + (2.0 + 1.5) * ex,  # 1.5 m off the local +x face
        c - (1.0 + 0.7) * ey,  # 0.7 m off the local -y face
        c + 3.0 * ex + 2.0 * ey + np.array([0, 0, 0.5]),  # off the (+x,+y) edge: (1, 1)
        c + 0.2 * ex,  # inside, nearest face is local y at 1.0 m
        [20.0 + 1.5 + 2.0, 20.0, 3.0],  # 2 m off the cylinder side
        [20.0, 20.5, 6.0 + 0.8],  # 0.8 m above the cylinder cap
        [20.0 + 4.5, 20.0, 10.0],  # off the cap rim: (3, 4) → 5
        [20.0, 20.0, 5.5],  # inside, 0.5 m under the cap
    ])
    want = np.array([1.5, 0.7, math.sqrt(2.0), -1.0, 2.0, 0.8, 5.0, -0.5])
    np.testing.assert_allclose(world.distance(pts), want, atol=1e-9)
    np.testing.assert_allclose(obstacle_distance(pts, BOXES, CYLS), want, atol=1e-12)


def test_numba_distance_equals_fcl_on_random_points(world: World) -> None:
    rng = np.random.default_rng(7)
    pts = np.vstack([_near_obstacles(rng, 3000), rng.uniform([0, 0, 0], [40, 40, 10], (1000, 3))])
    fcl_d = world.distance(pts)
    fast = obstacle_distance(pts, BOXES, CYLS)
    assert (fcl_d < 0).sum() > 200 and (fcl_d > 0).sum() > 2000  # both regimes sampled
    np.testing.assert_allclose(fast, fcl_d, atol=1e-6, rtol=0)


def test_distance_without_obstacles_is_infinite() -> None:
    empty = World.from_arrays(BOUNDS)
    pts = np.array([[1.0, 2.0, 3.0]])
    assert np.isinf(empty.distance(pts)).all()
    assert np.isinf(obstacle_distance(pts, empty.boxes, empty.cylinders)).all()
    assert not empty.segment_collides(pts[0], pts[0] + 5.0, 1.0)


def test_collides_matches_distance_below_radius(world: World) -> None:
    rng = np.random.default_rng(3)
    pts = _near_obstacles(rng, 2000)
    radius = 0.6
    d = obstacle_distance(pts, BOXES, CYLS)
    clear = np.abs(d - radius) > 1e-6
    got = world.collides(pts, radius)
    np.testing.assert_array_equal(got[clear], (d < radius)[clear])
    assert got.sum() > 100 and (~got).sum() > 100


def test_segment_collides_agrees_with_dense_sampling(world: World) -> None:
    rng = np.random.default_rng(11)
    radius = 0.5
    n_hit = n_clear = 0
    for p0 in _near_obstacles(rng, 400):
        p1 = p0 + rng.uniform(-6.0, 6.0, 3)
        samples = 2000
        s = np.linspace(0.0, 1.0, samples)[:, None]
        d = obstacle_distance(p0 + s * (p1 - p0), BOXES, CYLS).min()
        spacing = np.linalg.norm(p1 - p0) / (samples - 1)
        got = world.segment_collides(p0, p1, radius)
        fcl_only = world.capsule_collides(p0, p1, radius)
        if d < radius - 1e-4:
            assert got and fcl_only, (p0, p1, d)
            n_hit += 1
        elif d - spacing / 2 > radius + 1e-4:  # distance is 1-Lipschitz along the segment
            assert not got and not fcl_only, (p0, p1, d)
            n_clear += 1
    assert n_hit > 30 and n_clear > 30


def test_segment_grazing_a_face(world: World) -> None:
    ex, ey = _box_axes(YAW)
    c = BOXES[0, :3]
    # A segment parallel to the local +y face at 0.45 m misses with r = 0.4, hits with r = 0.5.
    p0 = c + (2.0 + 0.45) * ex - 3.0 * ey
    p1 = c + (2.0 + 0.45) * ex + 3.0 * ey
    assert not world.segment_collides(p0, p1, 0.4)
    assert world.segment_collides(p0, p1, 0.5)
    assert not world.capsule_collides(p0, p1, 0.4)
    assert world.capsule_collides(p0, p1, 0.5)
    mid = 0.5 * (p0 + p1)
    assert world.segment_collides(mid, mid, 0.5)  # zero length: a sphere
    assert not world.segment_collides(mid, mid, 0.4)
    assert world.capsule_collides(mid, mid, 0.5) and not world.capsule_collides(mid, mid, 0.4)


def test_inside_bounds_and_inflated(world: World) -> None:
    pts = np.array([[1.0, 1.0, 1.0], [0.2, 5.0, 5.0], [5.0, 5.0, 10.5]])
    np.testing.assert_array_equal(world.inside_bounds(pts), [True, True, False])
    np.testing.assert_array_equal(world.inside_bounds(pts, margin=0.5), [True, False, False])
    big = world.inflated(0.3)
    ex, _ = _box_axes(YAW)
    face_pts = np.array([BOXES[0, :3] + 3.5 * ex, [20.0 + 1.5 + 2.0, 20.0, 3.0]])
    np.testing.assert_allclose(big.distance(face_pts), world.distance(face_pts) - 0.3,
                               atol=1e-9)
    np.testing.assert_allclose(big.cylinders[:, 3], 0.0)  # still standing on the ground
    np.testing.assert_allclose(big.cylinders[:, 4], CYLS[:, 4] + 0.3)


def test_horizontal_distance_ignores_obstacles_above_and_below() -> None:
    rng = np.random.default_rng(5)
    # At heights inside every obstacle's extent, the horizontal distance equals the 3-D one.
    boxes = BOXES[:2]
    pts = _near_obstacles(rng, 2000)
    pts[:, 2] = rng.uniform(0.2, 3.8, len(pts))
    d3 = obstacle_distance(pts, boxes, CYLS)
    dh = horizontal_obstacle_distance(pts, boxes, CYLS)
    out = d3 > 0
    np.testing.assert_allclose(dh[out], d3[out], atol=1e-12)
    fcl_world = World.from_arrays(BOUNDS, boxes, CYLS)
    np.testing.assert_allclose(dh[out][:300], fcl_world.distance(pts[out][:300]), atol=1e-6)
    assert (dh[~out] < 0).all()
    # Above everything: +inf. Under the floating box (bottom z = 5) it is ignored.
    assert np.isinf(horizontal_obstacle_distance(np.array([[10.0, 10.0, 9.5]]), BOXES, CYLS))[0]
    under = np.array([[30.0, 8.0, 2.0]])
    only_float = BOXES[2:3]
    assert np.isinf(horizontal_obstacle_distance(under, only_float, CYLS[:0]))[0]
    at = np.array([[33.0, 8.0, 6.0]])
    np.testing.assert_allclose(horizontal_obstacle_distance(at, only_float, CYLS[:0]), [2.0])


def test_ray_cast_analytic_box_with_yaw_and_cylinder() -> None:
    ex, ey = _box_axes(YAW)
    c = BOXES[0, :3]
    o = np.array([c - 8.0 * ex, c + 6.0 * ey, [20.0 - 5.0, 20.5, 3.0], [20.0, 20.3, 9.0],
                  [20.0, 20.0, 3.0], [35.0, 35.0, 3.0]])
    d = np.array([ex, -ey, [1.0, 0, 0], [0, 0, -2.0], [1.0, 0, 0], [1.0, 0, 0]])
    r = ray_cast(o, d[:, None, :], 10.0, BOXES[:1], CYLS[:1])[:, 0]
    want = [8.0 - 2.0, 6.0 - 1.0, 5.0 - math.sqrt(1.5**2 - 0.5**2), 9.0 - 6.0, 0.0, 10.0]
    np.testing.assert_allclose(r, want, atol=1e-12)
    # A hit beyond max_range reads max_range.
    far = ray_cast(o[:1], d[:1, None, :], 5.0, BOXES[:1], CYLS[:1])
    np.testing.assert_allclose(far, [[5.0]])


def test_ray_cast_slanted_ray_hits_the_face_plane() -> None:
    ex, ey = _box_axes(YAW)
    c = BOXES[0, :3]
    o = c - 6.0 * ex + 0.3 * ey + np.array([0, 0, 0.5])
    d = ex + 0.1 * ey + np.array([0, 0, 0.05])
    d = d / np.linalg.norm(d)
    t = 4.0 / float(d @ ex)  # reaches the local -x face (4 m ahead along ex)
    r = ray_cast(o[None], d[None, None], 20.0, BOXES[:1], CYLS[:0])[0, 0]
    assert r == pytest.approx(t, abs=1e-12)


def test_ray_cast_hit_points_lie_on_surfaces() -> None:
    rng = np.random.default_rng(9)
    o = rng.uniform([0, 0, 0.2], [40, 40, 9.8], (300, 3))
    o = o[obstacle_distance(o, BOXES, CYLS) > 0]
    d = rng.normal(size=(len(o), 16, 3))
    d /= np.linalg.norm(d, axis=2, keepdims=True)
    r = ray_cast(o, d, 15.0, BOXES, CYLS)
    hit = r < 15.0
    assert hit.sum() > 100 and (~hit).sum() > 100
    ends = (o[:, None, :] + r[..., None] * d)[hit]
    np.testing.assert_allclose(obstacle_distance(ends, BOXES, CYLS), 0.0, atol=1e-9)
    # Nothing is hit before the reported range.
    frac = np.linspace(0.0, 0.999, 50)
    before = o[:, None, None, :] + (r[..., None, None] * frac[:, None]) * d[:, :, None, :]
    assert obstacle_distance(before.reshape(-1, 3), BOXES, CYLS).min() > -1e-12


def test_world_from_scenario_file_matches_the_yaml() -> None:
    from toolkit.scenario import load_scenario

    path = Path(__file__).resolve().parents[2] / "scenarios" / "paper.yaml"
    raw = yaml.safe_load(path.read_text())
    w = World(load_scenario(path))
    np.testing.assert_allclose(w.bounds, [raw["arena"]["x"], raw["arena"]["y"],
                                          raw["arena"]["z"]])
    boxes = [o for o in raw["obstacles"] if o["type"] == "box"]
    cyls = [o for o in raw["obstacles"] if o["type"] == "cylinder"]
    assert w.box_ids == tuple(o["id"] for o in boxes)
    for row, o in zip(w.boxes, boxes, strict=True):
        np.testing.assert_allclose(row[:3], o["center"])
        np.testing.assert_allclose(row[3:6], np.array(o["size"]) / 2)
        assert row[6] == pytest.approx(math.radians(o.get("yaw_deg", 0.0)))
    for row, o in zip(w.cylinders, cyls, strict=True):
        np.testing.assert_allclose(row, [*o["center"], o["radius"], 0.0, o["height"]])
    pts = np.random.default_rng(0).uniform(w.bounds[:, 0], w.bounds[:, 1], (500, 3))
    np.testing.assert_allclose(w.fast_distance(pts), w.distance(pts), atol=1e-6)
