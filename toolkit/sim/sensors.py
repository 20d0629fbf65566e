"""Sensors: the downward camera (footprint, coverage, detection) and the ring of range beams.

Camera model (paper Eq. 9, Eq. 13): a pinhole looking along the body −z axis with a square
field of view σ whose sides are aligned with the body x and y axes. A point is seen when, in
the camera (body) frame, it lies below the camera and both |x/z| and |y/z| are at most
tan(σ/2). A level UAV at height z above the ground therefore sees a square of width
``2·z·tan(σ/2)`` centred under it and turned with its yaw. With ``mount: body`` the footprint
also shifts and skews with roll and pitch (strap-down); with ``mount: gimbal`` only the yaw is
kept and the camera stays nadir. Coverage is recorded for ground cells (z = 0) whose centre is
seen; targets are points and are seen at their own position.

Range beams are a ring in the body's horizontal plane (`range_beam_dirs`); `beams_to_world`
turns them into world directions by the full attitude or by the yaw only, for
`toolkit.sim.world.ray_cast`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numba import njit

if TYPE_CHECKING:
    from toolkit.scenario import ArenaConfig


def footprint_width(altitude: float | np.ndarray, view_angle: float) -> float | np.ndarray:
    """Width (m) of the square seen from ``altitude`` (m) with view angle σ (rad): 2·z·tan(σ/2)."""
    return 2.0 * altitude * math.tan(0.5 * view_angle)


@dataclass(frozen=True, eq=False)
class GridSpec:
    """A coverage grid on the ground: ``shape`` (gx, gy) square cells of edge ``cell`` (m).

    Cell (ix, iy) spans ``origin + [ix, ix+1)·cell`` × ``[iy, iy+1)·cell``; its centre is
    ``origin + (i + 0.5)·cell``.
    """

    origin: np.ndarray  #: (2,) lower-left corner of the grid, m
    cell: float  #: cell edge, m
    shape: tuple[int, int]  #: number of cells (gx, gy)

    @classmethod
    def from_bounds(cls, bounds: np.ndarray, cell: float) -> GridSpec:
        """Grid tiling the x-y extent of ``bounds`` (3,2) or (2,2) with cells of edge ``cell``."""
        b = np.asarray(bounds, dtype=np.float64)
        ext = b[:2, 1] - b[:2, 0]
        # The tolerance absorbs rounding when cell divides the extent exactly.
        gx, gy = (int(math.ceil(e / cell - 1e-9)) for e in ext)
        return cls(np.ascontiguousarray(b[:2, 0]), float(cell), (gx, gy))

    @classmethod
    def from_arena(cls, arena: ArenaConfig) -> GridSpec:
        """Grid of a scenario's arena (``arena.cell_size`` cells over its x and y extent)."""
        return cls.from_bounds(np.array([arena.x, arena.y]), float(arena.cell_size))

    @property
    def x_centres(self) -> np.ndarray:
        """Cell-centre x coordinates (gx,), m."""
        return self.origin[0] + (np.arange(self.shape[0]) + 0.5) * self.cell

    @property
    def y_centres(self) -> np.ndarray:
        """Cell-centre y coordinates (gy,), m."""
        return self.origin[1] + (np.arange(self.shape[1]) + 0.5) * self.cell

    def centres(self) -> np.ndarray:
        """Cell centres (gx, gy, 2), m."""
        xs, ys = np.meshgrid(self.x_centres, self.y_centres, indexing="ij")
        return np.stack([xs, ys], axis=-1)

    def cell_index(self, points: np.ndarray, clip: bool = False) -> np.ndarray:
        """Cell indices (P,2) of the xy of ``points`` (P,2|3); -1 outside unless ``clip``."""
        p = np.asarray(points, dtype=np.float64).reshape(-1, np.shape(points)[-1])
        idx = np.floor((p[:, :2] - self.origin) / self.cell).astype(np.int64)
        hi = np.array(self.shape) - 1
        if clip:
            return np.clip(idx, 0, hi)
        bad = np.any((idx < 0) | (idx > hi), axis=1)
        idx[bad] = -1
        return idx


# --------------------------------------------------------------------- camera geometry
@njit(cache=True)
def _camera_rotation(q: np.ndarray, gimbal: bool) -> np.ndarray:
    """Body → world rotation from quaternion [w,x,y,z]; yaw only when ``gimbal``."""
    w, x, y, z = q[0], q[1], q[2], q[3]
    n = w * w + x * x + y * y + z * z
    s = 2.0 / n if n > 0.0 else 0.0
    r = np.empty((3, 3))
    if gimbal:
        yaw = math.atan2(s * (w * z + x * y), 1.0 - s * (y * y + z * z))
        c, sn = math.cos(yaw), math.sin(yaw)
        r[0, 0], r[0, 1], r[0, 2] = c, -sn, 0.0
        r[1, 0], r[1, 1], r[1, 2] = sn, c, 0.0
        r[2, 0], r[2, 1], r[2, 2] = 0.0, 0.0, 1.0
        return r
    r[0, 0] = 1.0 - s * (y * y + z * z)
    r[0, 1] = s * (x * y - w * z)
    r[0, 2] = s * (x * z + w * y)
    r[1, 0] = s * (x * y + w * z)
    r[1, 1] = 1.0 - s * (x * x + z * z)
    r[1, 2] = s * (y * z - w * x)
    r[2, 0] = s * (x * z - w * y)
    r[2, 1] = s * (y * z + w * x)
    r[2, 2] = 1.0 - s * (x * x + y * y)
    return r


@njit(cache=True, inline="always")
def _sees(r: np.ndarray, pos: np.ndarray, px: float, py: float, pz: float,
          tan_half: float) -> bool:
    """Whether world point p is in the camera's square field of view (r: body → world)."""
    dx = px - pos[0]
    dy = py - pos[1]
    dz = pz - pos[2]
    # Body coordinates = Rᵀ·d.
    bx = r[0, 0] * dx + r[1, 0] * dy + r[2, 0] * dz
    by = r[0, 1] * dx + r[1, 1] * dy + r[2, 1] * dz
    depth = -(r[0, 2] * dx + r[1, 2] * dy + r[2, 2] * dz)
    return depth > 0.0 and abs(bx) <= tan_half * depth and abs(by) <= tan_half * depth


@njit(cache=True)
def camera_sees(pos: np.ndarray, quat: np.ndarray, points: np.ndarray, tan_half: float,
                gimbal: bool) -> np.ndarray:
    """Whether each world point (Q,3) is in the footprint of a camera at ``pos``/``quat``."""
    r = _camera_rotation(quat, gimbal)
    out = np.zeros(points.shape[0], dtype=np.bool_)
    for k in range(points.shape[0]):
        out[k] = _sees(r, pos, points[k, 0], points[k, 1], points[k, 2], tan_half)
    return out


@njit(cache=True)
def _ground_box(r: np.ndarray, pos: np.ndarray, tan_half: float,
                ground: float) -> tuple[bool, float, float, float, float]:
    """xy bounding box of the footprint on z = ground; False if it is empty or unbounded."""
    height = pos[2] - ground
    if height <= 0.0:
        return False, 0.0, 0.0, 0.0, 0.0
    x0, x1, y0, y1 = np.inf, -np.inf, np.inf, -np.inf
    for sx in (-1.0, 1.0):
        for sy in (-1.0, 1.0):
            ux, uy = sx * tan_half, sy * tan_half
            wx = r[0, 0] * ux + r[0, 1] * uy - r[0, 2]
            wy = r[1, 0] * ux + r[1, 1] * uy - r[1, 2]
            wz = r[2, 0] * ux + r[2, 1] * uy - r[2, 2]
            if wz >= 0.0:
                return True, -np.inf, np.inf, -np.inf, np.inf
            k = height / -wz
            x0, x1 = min(x0, pos[0] + k * wx), max(x1, pos[0] + k * wx)
            y0, y1 = min(y0, pos[1] + k * wy), max(y1, pos[1] + k * wy)
    return True, x0, x1, y0, y1


def footprint_corners(pos: np.ndarray, quat: np.ndarray, view_angle: float,
                      gimbal: bool = False, ground: float = 0.0) -> np.ndarray:
    """Ground corners (4,2) of the footprint, counter-clockwise for a level UAV.

    Corners follow the body directions (+x,+y), (−x,+y), (−x,−y), (+x,−y); a corner whose ray
    does not reach the ground plane z = ``ground`` is NaN. For drawing.
    """
    r = _camera_rotation(np.asarray(quat, dtype=np.float64), bool(gimbal))
    p = np.asarray(pos, dtype=np.float64)
    t = math.tan(0.5 * view_angle)
    out = np.full((4, 2), np.nan)
    for c, (sx, sy) in enumerate(((1, 1), (-1, 1), (-1, -1), (1, -1))):
        w = r @ np.array([sx * t, sy * t, -1.0])
        if w[2] < 0.0 and p[2] > ground:
            out[c] = p[:2] + (p[2] - ground) / -w[2] * w[:2]
    return out


@njit(cache=True, inline="always")
def _cell_range(lo: float, hi: float, origin: float, cell: float, n: int) -> tuple[int, int]:
    """Indices [i0, i1] of the cells whose centre lies in [lo, hi], clipped to [0, n-1]."""
    i0 = 0 if lo == -np.inf else max(0, int(math.ceil((lo - origin) / cell - 0.5)))
    i1 = n - 1 if hi == np.inf else min(n - 1, int(math.floor((hi - origin) / cell - 0.5)))
    return i0, i1


@njit(cache=True)
def update_camera(pos: np.ndarray, quat: np.ndarray, alive: np.ndarray, mount_gimbal: bool,
                  tan_half: float, grid_origin: np.ndarray, cell: float,
                  coverage_bits: np.ndarray, first_seen: np.ndarray, t: np.ndarray,
                  target_pos: np.ndarray, in_view: np.ndarray, detected: np.ndarray,
                  detect_time: np.ndarray, detected_by: np.ndarray,
                  report: np.ndarray) -> None:
    """Mark coverage and detections for every alive UAV of every copy, in place.

    Shapes: pos (B,N,3), quat (B,N,4), alive (B,N), coverage_bits / first_seen (B,gx,gy),
    target_pos (B,M,3), in_view / detected_by (B,N,M), detected / detect_time (B,M), and
    ``t`` (B,) each copy's own clock (s). For UAV i, every ground cell (z = 0) whose centre
    is seen gets bit ``1 << i`` (N <= 63) and, if not seen before, ``first_seen = t[b]``.
    ``in_view`` is rewritten for this instant; a target seen by UAV i sets
    ``detected_by[b,i,j]``, ``detected[b,j]`` and, the first time,
    ``detect_time[b,j] = t[b]`` (paper Eq. 13). A target in view counts only where
    ``report[b,i,j]`` (B,N,M) is set (the camera's missed detections). Only the cells inside
    the footprint's bounding box are tested.
    """
    nb, nu = pos.shape[0], pos.shape[1]
    gx, gy = coverage_bits.shape[1], coverage_bits.shape[2]
    nm = target_pos.shape[1]
    for b in range(nb):
        for i in range(nu):
            for j in range(nm):
                in_view[b, i, j] = False
            if not alive[b, i]:
                continue
            p = pos[b, i]
            r = _camera_rotation(quat[b, i], mount_gimbal)
            ok, x0, x1, y0, y1 = _ground_box(r, p, tan_half, 0.0)
            if ok:
                ix0, ix1 = _cell_range(x0, x1, grid_origin[0], cell, gx)
                iy0, iy1 = _cell_range(y0, y1, grid_origin[1], cell, gy)
                bit = np.int64(1) << np.int64(i)
                for ix in range(ix0, ix1 + 1):
                    cx = grid_origin[0] + (ix + 0.5) * cell
                    for iy in range(iy0, iy1 + 1):
                        cy = grid_origin[1] + (iy + 0.5) * cell
                        if _sees(r, p, cx, cy, 0.0, tan_half):
                            coverage_bits[b, ix, iy] |= bit
                            if first_seen[b, ix, iy] == np.inf:
                                first_seen[b, ix, iy] = t[b]
            for j in range(nm):
                q = target_pos[b, j]
                if report[b, i, j] and _sees(r, p, q[0], q[1], q[2], tan_half):
                    in_view[b, i, j] = True
                    detected_by[b, i, j] = True
                    if not detected[b, j]:
                        detected[b, j] = True
                        detect_time[b, j] = t[b]


# --------------------------------------------------------------------------- range beams
def range_beam_dirs(count: int, elevation: float = 0.0) -> np.ndarray:
    """Unit body-frame beam directions (K,3): a ring starting forward (+x), counter-clockwise.

    ``elevation`` (rad) tilts every beam up (positive) or down from the body's x-y plane.
    """
    a = 2.0 * np.pi * np.arange(count) / max(count, 1)
    ce = math.cos(elevation)
    return np.stack([ce * np.cos(a), ce * np.sin(a), np.full(count, math.sin(elevation))],
                    axis=1)


def quat_to_matrix(quat: np.ndarray) -> np.ndarray:
    """Body → world rotation matrices (P,3,3) from quaternions (P,4) [w,x,y,z]."""
    q = np.asarray(quat, dtype=np.float64).reshape(-1, 4)
    q = q / np.linalg.norm(q, axis=1, keepdims=True)
    w, x, y, z = q.T
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
        np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
        np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1),
    ], axis=1)


def beams_to_world(quat: np.ndarray, beams: np.ndarray, yaw_only: bool = True) -> np.ndarray:
    """World directions (P,K,3) of body beams (K,3) for UAV attitudes ``quat`` (P,4).

    ``yaw_only=True`` (a ring kept level, as the simulation reads it) turns the beams by the
    heading only; ``False`` applies the full attitude (a strap-down ring).
    """
    rot = quat_to_matrix(quat)
    if yaw_only:
        yaw = np.arctan2(rot[:, 1, 0], rot[:, 0, 0])
        c, s = np.cos(yaw), np.sin(yaw)
        rot = np.zeros_like(rot)
        rot[:, 0, 0], rot[:, 0, 1], rot[:, 1, 0], rot[:, 1, 1] = c, -s, s, c
        rot[:, 2, 2] = 1.0
    return np.einsum("pij,kj->pki", rot, np.asarray(beams, dtype=np.float64))


@njit(cache=True)
def teammate_ranges(pos: np.ndarray, alive: np.ndarray, dirs: np.ndarray, radius: float,
                    ranges: np.ndarray) -> None:
    """Shorten range readings where a beam meets another alive UAV, in place.

    ``pos`` (B, N, 3), ``alive`` (B, N), ``dirs`` (B·N, K, 3) beam directions in the world
    frame (not necessarily unit), ``ranges`` (B, N, K). Each other UAV of the same copy is
    its enclosing sphere of ``radius``: a beam reads the distance to the sphere's surface
    (0 when the beam starts inside it) if that is shorter than what it read already.
    """
    B, N, K = ranges.shape
    for b in range(B):
        for i in range(N):
            if not alive[b, i]:
                continue
            p = b * N + i
            for j in range(N):
                if j == i or not alive[b, j]:
                    continue
                cx = pos[b, j, 0] - pos[b, i, 0]
                cy = pos[b, j, 1] - pos[b, i, 1]
                cz = pos[b, j, 2] - pos[b, i, 2]
                c2 = cx * cx + cy * cy + cz * cz
                for k in range(K):
                    dx, dy, dz = dirs[p, k, 0], dirs[p, k, 1], dirs[p, k, 2]
                    norm = math.sqrt(dx * dx + dy * dy + dz * dz)
                    if norm == 0.0:
                        continue
                    along = (cx * dx + cy * dy + cz * dz) / norm
                    disc = along * along - c2 + radius * radius
                    if c2 <= radius * radius:
                        hit = 0.0
                    elif along <= 0.0 or disc < 0.0:
                        continue
                    else:
                        hit = along - math.sqrt(disc)
                    if hit < ranges[b, i, k]:
                        ranges[b, i, k] = hit
