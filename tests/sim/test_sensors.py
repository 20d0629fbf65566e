"""Camera footprint, coverage, detection and range beams against analytic geometry."""

from __future__ import annotations

import math

import numpy as np
import pytest

from toolkit.sim.sensors import (
    GridSpec,
    beams_to_world,
    camera_sees,
    footprint_corners,
    footprint_width,
    range_beam_dirs,
    update_camera,
)

SIGMA = math.radians(8.0)
TAN_HALF = math.tan(SIGMA / 2)
HALF_5M = 5.0 * TAN_HALF  # half footprint width at 5 m


def quat(roll: float = 0.0, pitch: float = 0.0, yaw: float = 0.0) -> np.ndarray:
    """Quaternion [w,x,y,z] of ZYX Euler angles (body → world)."""
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return np.array([
        cr * cp * cy + sr * sp * sy,
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
    ])


def sees(pos: list[float], q: np.ndarray, pts: list[list[float]], gimbal: bool = False
         ) -> np.ndarray:
    return camera_sees(np.array(pos, dtype=float), q, np.array(pts, dtype=float), TAN_HALF,
                       gimbal)


class Camera:
    """Buffers for one `update_camera` call over B copies, N UAVs, M targets."""

    def __init__(self, grid: GridSpec, b: int, n: int, m: int) -> None:
        self.grid = grid
        self.bits = np.zeros((b, *grid.shape), dtype=np.int64)
        self.first = np.full((b, *grid.shape), np.inf)
        self.in_view = np.zeros((b, n, m), dtype=bool)
        self.detected = np.zeros((b, m), dtype=bool)
        self.detect_time = np.full((b, m), np.nan)
        self.detected_by = np.zeros((b, n, m), dtype=bool)

    def __call__(self, pos: np.ndarray, q: np.ndarray, alive: np.ndarray, t: float,
                 targets: np.ndarray, gimbal: bool = False) -> None:
        update_camera(pos, q, alive, gimbal, TAN_HALF, self.grid.origin, self.grid.cell,
                      self.bits, self.first, np.full(len(pos), float(t)), targets,
                      self.in_view, self.detected, self.detect_time, self.detected_by,
                      np.ones_like(self.in_view))


def test_footprint_width_paper_value() -> None:
    assert 2 * 5 * math.tan(math.radians(4)) == pytest.approx(0.6993, abs=1e-4)
    assert footprint_width(5.0, SIGMA) == pytest.approx(0.6993, abs=1e-4)
    c = footprint_corners(np.array([3.0, 4.0, 5.0]), quat(), SIGMA)
    np.testing.assert_allclose(c.max(axis=0) - c.min(axis=0), footprint_width(5.0, SIGMA))
    np.testing.assert_allclose(c.mean(axis=0), [3.0, 4.0])


def test_target_under_a_level_uav_is_detected_and_one_beside_is_not() -> None:
    grid = GridSpec.from_bounds(np.array([[0.0, 40.0], [0.0, 40.0]]), 0.5)
    cam = Camera(grid, 1, 2, 3)
    pos = np.array([[[10.0, 10.0, 5.0], [30.0, 30.0, 5.0]]])
    q = np.broadcast_to(quat(), (1, 2, 4)).copy()
    targets = np.array([[[10.0, 10.0, 0.0], [10.5, 10.0, 0.0], [10.0, 9.5, 0.0]]])
    cam(pos, q, np.ones((1, 2), bool), 1.25, targets)
    np.testing.assert_array_equal(cam.detected, [[True, False, False]])
    np.testing.assert_array_equal(cam.detected_by[0], [[True, False, False], [False] * 3])
    np.testing.assert_array_equal(cam.in_view, cam.detected_by)
    assert cam.detect_time[0, 0] == 1.25 and np.isnan(cam.detect_time[0, 1:]).all()
    # Later sightings keep the first detection time; in_view follows the current frame.
    cam(pos, q, np.ones((1, 2), bool), 2.0, targets)
    assert cam.detect_time[0, 0] == 1.25
    pos[0, 0, 0] = 20.0
    cam(pos, q, np.ones((1, 2), bool), 3.0, targets)
    assert not cam.in_view.any() and cam.detected[0, 0] and cam.detected_by[0, 0, 0]


def test_dead_uav_sees_nothing() -> None:
    grid = GridSpec.from_bounds(np.array([[0.0, 10.0], [0.0, 10.0]]), 0.5)
    cam = Camera(grid, 1, 1, 1)
    cam(np.array([[[5.0, 5.0, 5.0]]]), quat()[None, None], np.zeros((1, 1), bool), 0.0,
        np.array([[[5.0, 5.0, 0.0]]]))
    assert not cam.bits.any() and not cam.detected.any() and np.isinf(cam.first).all()


def test_footprint_turns_with_yaw() -> None:
    h = HALF_5M
    corner = [[0.9 * h, 0.9 * h, 0.0]]  # in the square's corner region at yaw 0
    on_axis = [[1.2 * h, 0.0, 0.0]]  # outside the square at yaw 0, inside the diamond at 45°
    p = [0.0, 0.0, 5.0]
    assert sees(p, quat(yaw=0.0), corner)[0] and not sees(p, quat(yaw=0.0), on_axis)[0]
    y45 = quat(yaw=math.pi / 4)
    assert not sees(p, y45, corner)[0] and sees(p, y45, on_axis)[0]
    # A gimbal keeps the yaw too.
    assert not sees(p, y45, corner, gimbal=True)[0] and sees(p, y45, on_axis, gimbal=True)[0]
    c = footprint_corners(np.array(p), y45, SIGMA)
    np.testing.assert_allclose(np.hypot(c[:, 0], c[:, 1]), h * math.sqrt(2))
    np.testing.assert_allclose(np.abs(c[0]), [0.0, h * math.sqrt(2)], atol=1e-12)


@pytest.mark.parametrize("pitch_deg", [10.0, -6.0])
def test_footprint_shifts_with_pitch(pitch_deg: float) -> None:
    theta = math.radians(pitch_deg)
    z = 5.0
    q = quat(pitch=theta)
    p = [0.0, 0.0, z]
    # FLU: positive pitch lowers the nose, so the camera axis (body −z) swings backwards.
    centre = -z * math.tan(theta)
    back = -z * math.tan(theta + SIGMA / 2)
    front = -z * math.tan(theta - SIGMA / 2)
    eps = 1e-3
    xs = [centre, back + eps, back - eps, front - eps, front + eps]
    got = sees(p, q, [[x, 0.0, 0.0] for x in xs])
    np.testing.assert_array_equal(got, [True, True, False, True, False])
    c = footprint_corners(np.array(p), q, SIGMA)
    np.testing.assert_allclose(sorted(set(np.round(c[:, 0], 12))), [back, front])
    # Under the UAV: seen by the gimbal camera, not by the tilted body camera (|θ| > σ/2).
    assert not sees(p, q, [[0.0, 0.0, 0.0]])[0]
    assert sees(p, q, [[0.0, 0.0, 0.0]], gimbal=True)[0]


def test_footprint_shifts_with_roll_and_with_pitch_after_yaw() -> None:
    z, phi, theta = 4.0, math.radians(7.0), math.radians(12.0)
    p = [1.0, 2.0, z]
    # Positive roll lowers the right side: the camera swings to the left (+y).
    left = [1.0, 2.0 + z * math.tan(phi), 0.0]
    assert sees(p, quat(roll=phi), [left])[0] and not sees(p, quat(roll=phi), [[1, 2, 0]])[0]
    # Facing +y (yaw 90°), nose down: the camera swings to −y.
    q = quat(pitch=theta, yaw=math.pi / 2)
    edge = z * math.tan(theta - SIGMA / 2)
    pts = [[1.0, 2.0 - z * math.tan(theta), 0.0], [1.0, 2.0 - edge + 1e-3, 0.0],
           [1.0, 2.0 - edge - 1e-3, 0.0]]
    np.testing.assert_array_equal(sees(p, q, pts), [True, False, True])


def test_straight_sweep_covers_exactly_the_analytic_strip() -> None:
    grid = GridSpec.from_bounds(np.array([[0.0, 20.0], [0.0, 20.0], [0.0, 10.0]]), 0.2)
    cam = Camera(grid, 2, 2, 0)
    x0, x1, y, dx, dt = 5.03, 15.03, 10.03, 0.05, 0.01
    xs = x0 + dx * np.arange(round((x1 - x0) / dx) + 1)
    q = np.broadcast_to(quat(), (2, 2, 4)).copy()
    alive = np.array([[False, True], [True, False]])
    for k, x in enumerate(xs):
        pos = np.array([[[1.0, 1.0, 5.0], [x, y, 5.0]], [[x, y, 5.0], [1.0, 1.0, 5.0]]])
        cam(pos, q, alive, k * dt, np.zeros((2, 0, 3)))
    cx, cy = np.meshgrid(grid.x_centres, grid.y_centres, indexing="ij")
    h = HALF_5M
    strip = (np.abs(cy - y) <= h) & (cx >= x0 - h) & (cx <= x1 + h)
    assert strip.sum() == 4 * 54  # y centres 9.7 … 10.3, x centres 4.7 … 15.3
    np.testing.assert_array_equal(cam.bits[0], np.where(strip, 1 << 1, 0))  # UAV 1 in copy 0
    np.testing.assert_array_equal(cam.bits[1], np.where(strip, 1 << 0, 0))  # UAV 0 in copy 1
    # First seen at the first sample within h of the cell centre.
    first_k = np.ceil(np.maximum(cx - h - x0, 0.0) / dx - 1e-9)
    np.testing.assert_allclose(cam.first[0][strip], (first_k * dt)[strip], atol=1e-12)
    assert np.isinf(cam.first[0][~strip]).all()


def test_tilted_sweep_matches_per_cell_camera_test() -> None:
    grid = GridSpec.from_bounds(np.array([[0.0, 10.0], [0.0, 10.0]]), 0.1)
    cam = Camera(grid, 1, 1, 0)
    pos = np.array([[[5.0, 5.0, 6.0]]])
    q = quat(roll=0.3, pitch=-0.2, yaw=1.0)
    cam(pos, q[None, None], np.ones((1, 1), bool), 0.0, np.zeros((1, 0, 3)))
    centres = grid.centres().reshape(-1, 2)
    want = sees(pos[0, 0].tolist(), q, np.c_[centres, np.zeros(len(centres))].tolist())
    np.testing.assert_array_equal(cam.bits[0].reshape(-1) == 1, want)
    assert want.sum() > 20


def test_grid_indexing() -> None:
    grid = GridSpec.from_bounds(np.array([[-2.0, 8.0], [1.0, 6.0]]), 0.5)
    assert grid.shape == (20, 10)
    c = grid.centres()
    idx = grid.cell_index(c.reshape(-1, 2))
    ix, iy = np.meshgrid(np.arange(20), np.arange(10), indexing="ij")
    np.testing.assert_array_equal(idx.reshape(20, 10, 2), np.stack([ix, iy], axis=-1))
    np.testing.assert_array_equal(grid.cell_index(np.array([[-2.1, 3.0, 5.0], [9.0, 1.2, 0.0]])),
                                  [[-1, -1], [-1, -1]])
    np.testing.assert_array_equal(grid.cell_index(np.array([[-2.1, 6.2]]), clip=True), [[0, 9]])


def test_range_beam_ring_and_world_rotation() -> None:
    d = range_beam_dirs(4)
    np.testing.assert_allclose(d, [[1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]], atol=1e-15)
    up = range_beam_dirs(8, elevation=0.1)
    np.testing.assert_allclose(np.linalg.norm(up, axis=1), 1.0)
    np.testing.assert_allclose(up[:, 2], math.sin(0.1))
    q = np.stack([quat(yaw=math.pi / 2), quat(pitch=0.2, yaw=math.pi / 2)])
    level = beams_to_world(q, d, yaw_only=True)
    np.testing.assert_allclose(level[:, 0], [[0, 1, 0], [0, 1, 0]], atol=1e-12)  # forward → +y
    tilted = beams_to_world(q, d, yaw_only=False)
    np.testing.assert_allclose(tilted[1, 0], [0, math.cos(0.2), -math.sin(0.2)], atol=1e-12)
    np.testing.assert_allclose(tilted[1, 1], [-1, 0, 0], atol=1e-12)  # left stays level
