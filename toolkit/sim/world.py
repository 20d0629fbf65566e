"""The arena and its obstacles: python-fcl queries for planners and numba kernels for the sim.

Obstacles are solid yawed boxes and vertical finite cylinders standing on the ground (z = 0).
Two views of the same geometry are kept:

* python-fcl collision objects in a broad-phase manager, for exact queries outside the hot loop
  (`World.distance`, `World.collides`, `World.segment_collides`), used by planners;
* packed float64 arrays (`World.boxes` rows ``cx, cy, cz, hx, hy, hz, yaw, 0``, half sizes;
  `World.cylinders` rows ``cx, cy, radius, z_min, z_max``) read by the numba kernels
  `obstacle_distance`, `horizontal_obstacle_distance` and `ray_cast`, which the simulation calls
  every sensor period. The tests check that both views agree.

Signed distance to a set of obstacles is the minimum over obstacles of the signed distance to
each one (negative inside, the depth to that obstacle's surface).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Literal

import fcl
import numpy as np
from numba import njit

from toolkit.sim.targets import draw_reports, target_positions

if TYPE_CHECKING:
    from toolkit.scenario import Scenario

__all__ = [
    "ObstacleSpec",
    "World",
    "draw_reports",
    "horizontal_obstacle_distance",
    "obstacle_distance",
    "ray_cast",
    "target_positions",
]

#: Columns of a packed box row and a packed cylinder row.
BOX_COLS = 8
CYL_COLS = 5


@dataclass(frozen=True)
class ObstacleSpec:
    """One obstacle: its id, its kind and its packed row (see the module docstring)."""

    id: str
    kind: Literal["box", "cylinder"]
    row: tuple[float, ...]


def _rot_z(yaw: float) -> np.ndarray:
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _rotation_z_to(direction: np.ndarray) -> np.ndarray:
    """Rotation matrix taking the +z axis onto the unit vector ``direction``."""
    z = np.array([0.0, 0.0, 1.0])
    c = float(np.dot(z, direction))
    if c > 1.0 - 1e-12:
        return np.eye(3)
    if c < -1.0 + 1e-12:
        return np.diag([1.0, -1.0, -1.0])
    v = np.cross(z, direction)
    vx = np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])
    return np.eye(3) + vx + vx @ vx / (1.0 + c)


class World:
    """Arena bounds and obstacles, with fcl queries and packed arrays for numba kernels.

    Build it from a validated scenario (``World(scenario)``) or from plain arrays
    (`World.from_arrays`). Attributes: ``bounds (3,2)`` (min, max per axis), ``boxes (Kb,8)``,
    ``cylinders (Kc,5)``, ``box_ids``, ``cylinder_ids``, ``obstacles`` (list of
    `ObstacleSpec`, boxes first), ``fcl_objects`` (same order) and ``manager`` (fcl
    broad-phase manager holding them).
    """

    bounds: np.ndarray
    boxes: np.ndarray
    cylinders: np.ndarray
    box_ids: tuple[str, ...]
    cylinder_ids: tuple[str, ...]

    def __init__(self, scenario: Scenario) -> None:
        arena = scenario.arena
        bounds = np.array([arena.x, arena.y, arena.z], dtype=np.float64)
        boxes: list[list[float]] = []
        cyls: list[list[float]] = []
        box_ids: list[str] = []
        cyl_ids: list[str] = []
        for ob in scenario.obstacles:
            if ob.type == "box":
                cx, cy, cz = ob.center
                sx, sy, sz = ob.size
                boxes.append([cx, cy, cz, sx / 2, sy / 2, sz / 2, math.radians(ob.yaw_deg), 0.0])
                box_ids.append(ob.id)
            else:
                cx, cy = ob.center
                cyls.append([cx, cy, ob.radius, 0.0, ob.height])
                cyl_ids.append(ob.id)
        self._setup(bounds, np.array(boxes, dtype=np.float64).reshape(-1, BOX_COLS),
                    np.array(cyls, dtype=np.float64).reshape(-1, CYL_COLS), box_ids, cyl_ids)

    @classmethod
    def from_arrays(
        cls,
        bounds: np.ndarray,
        boxes: np.ndarray | None = None,
        cylinders: np.ndarray | None = None,
        box_ids: list[str] | None = None,
        cylinder_ids: list[str] | None = None,
    ) -> World:
        """Build a world from packed arrays: bounds (3,2), boxes (Kb,8), cylinders (Kc,5)."""
        b = np.zeros((0, BOX_COLS)) if boxes is None else np.asarray(boxes, dtype=np.float64)
        c = np.zeros((0, CYL_COLS)) if cylinders is None else np.asarray(cylinders, np.float64)
        b = b.reshape(-1, BOX_COLS)
        c = c.reshape(-1, CYL_COLS)
        bids = box_ids if box_ids is not None else [f"box{i}" for i in range(len(b))]
        cids = cylinder_ids if cylinder_ids is not None else [f"cyl{i}" for i in range(len(c))]
        world = cls.__new__(cls)
        world._setup(np.asarray(bounds, dtype=np.float64).reshape(3, 2), b, c, bids, cids)
        return world

    def _setup(
        self,
        bounds: np.ndarray,
        boxes: np.ndarray,
        cylinders: np.ndarray,
        box_ids: list[str],
        cylinder_ids: list[str],
    ) -> None:
        self.bounds = np.ascontiguousarray(bounds, dtype=np.float64)
        self.boxes = np.ascontiguousarray(boxes, dtype=np.float64)
        self.cylinders = np.ascontiguousarray(cylinders, dtype=np.float64)
        self.box_ids = tuple(box_ids)
        self.cylinder_ids = tuple(cylinder_ids)
        self.obstacles = [
            ObstacleSpec(i, "box", tuple(map(float, r)))
            for i, r in zip(box_ids, boxes, strict=True)
        ] + [
            ObstacleSpec(i, "cylinder", tuple(map(float, r)))
            for i, r in zip(cylinder_ids, cylinders, strict=True)
        ]
        self.fcl_objects: list[fcl.CollisionObject] = []
        for cx, cy, cz, hx, hy, hz, yaw, _ in self.boxes:
            tf = fcl.Transform(_rot_z(yaw), np.array([cx, cy, cz]))
            self.fcl_objects.append(fcl.CollisionObject(fcl.Box(2 * hx, 2 * hy, 2 * hz), tf))
        for cx, cy, r, z0, z1 in self.cylinders:
            # fcl cylinders are centred on their origin along their local z axis.
            tf = fcl.Transform(np.array([cx, cy, 0.5 * (z0 + z1)]))
            self.fcl_objects.append(fcl.CollisionObject(fcl.Cylinder(r, z1 - z0), tf))
        self.manager = fcl.DynamicAABBTreeCollisionManager()
        if self.fcl_objects:
            self.manager.registerObjects(self.fcl_objects)
        self.manager.setup()
        self._probe = fcl.CollisionObject(fcl.Sphere(0.0), fcl.Transform())
        self._dist_request = fcl.DistanceRequest()
        self._contact_request = fcl.CollisionRequest(
            num_max_contacts=max(1, len(self.fcl_objects)), enable_contact=True
        )

    @property
    def n_obstacles(self) -> int:
        """Number of obstacles (boxes and cylinders)."""
        return len(self.fcl_objects)

    # ---------------------------------------------------------------- fcl queries
    def distance(self, points: np.ndarray) -> np.ndarray:
        """Signed distance (m) from each point (P,3) to the nearest obstacle; +inf if none.

        Outside: fcl's distance from a zero-radius sphere. Inside: minus the largest
        penetration depth fcl reports for that sphere (exact for boxes and cylinders).
        """
        pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        out = np.full(len(pts), np.inf)
        if not self.fcl_objects:
            return out
        for k, p in enumerate(pts):
            self._probe.setTranslation(p)
            data = fcl.DistanceData(self._dist_request)
            self.manager.distance(self._probe, data, fcl.defaultDistanceCallback)
            d = data.result.min_distance
            if d > 0.0:
                out[k] = d
                continue
            cdata = fcl.CollisionData(self._contact_request)
            self.manager.collide(self._probe, cdata, fcl.defaultCollisionCallback)
            depths = [c.penetration_depth for c in cdata.result.contacts]
            out[k] = -max(depths) if depths else 0.0
        return out

    def collides(self, points: np.ndarray, radius: float) -> np.ndarray:
        """Whether a sphere of ``radius`` (m) at each point (P,3) touches an obstacle."""
        pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        out = np.zeros(len(pts), dtype=bool)
        if not self.fcl_objects:
            return out
        probe = fcl.CollisionObject(fcl.Sphere(float(radius)), fcl.Transform())
        request = fcl.CollisionRequest()
        for k, p in enumerate(pts):
            probe.setTranslation(p)
            data = fcl.CollisionData(request)
            self.manager.collide(probe, data, fcl.defaultCollisionCallback)
            out[k] = data.result.is_collision
        return out

    def segment_collides(self, p0: np.ndarray, p1: np.ndarray, radius: float) -> bool:
        """Whether a sphere of ``radius`` swept from ``p0`` to ``p1`` touches an obstacle.

        Decided from the exact signed distance where that suffices (an end within ``radius``
        of an obstacle; or the midpoint farther than half the length plus ``radius`` from
        every obstacle), otherwise by `capsule_collides`. Arena bounds are not checked here;
        use `inside_bounds`.
        """
        if not self.fcl_objects:
            return False
        a = np.asarray(p0, dtype=np.float64)
        b = np.asarray(p1, dtype=np.float64)
        length = float(np.linalg.norm(b - a))
        d = obstacle_distance(np.stack([a, b, 0.5 * (a + b)]), self.boxes, self.cylinders)
        if d[0] < radius or d[1] < radius:
            return True
        if d[2] > 0.5 * length + radius:
            return False
        return self.capsule_collides(a, b, radius)

    def capsule_collides(self, p0: np.ndarray, p1: np.ndarray, radius: float) -> bool:
        """fcl test of the capsule (swept sphere) from ``p0`` to ``p1`` against the obstacles.

        A segment shorter than 1e-9 m is tested as a sphere.
        """
        if not self.fcl_objects:
            return False
        a = np.asarray(p0, dtype=np.float64)
        b = np.asarray(p1, dtype=np.float64)
        seg = b - a
        length = float(np.linalg.norm(seg))
        if length < 1e-9:
            geom: fcl.CollisionGeometry = fcl.Sphere(float(radius))
            tf = fcl.Transform(a)
        else:
            geom = fcl.Capsule(float(radius), length)
            tf = fcl.Transform(_rotation_z_to(seg / length), 0.5 * (a + b))
        data = fcl.CollisionData(fcl.CollisionRequest())
        self.manager.collide(fcl.CollisionObject(geom, tf), data, fcl.defaultCollisionCallback)
        return bool(data.result.is_collision)

    def path_collides(self, points: np.ndarray, radius: float) -> bool:
        """Whether any segment of the polyline ``points`` (P,3) collides (swept sphere)."""
        pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        if len(pts) == 1:
            return bool(self.collides(pts, radius)[0])
        return any(self.segment_collides(pts[k], pts[k + 1], radius) for k in range(len(pts) - 1))

    def inside_bounds(self, points: np.ndarray, margin: float = 0.0) -> np.ndarray:
        """Whether each point (P,3) lies at least ``margin`` inside the arena on every axis."""
        pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        lo = self.bounds[:, 0] + margin
        hi = self.bounds[:, 1] - margin
        return np.all((pts >= lo) & (pts <= hi), axis=1)

    def inflated(self, margin: float) -> World:
        """A world whose obstacles grow by ``margin`` (m); bounds are unchanged.

        Boxes grow by ``margin`` on every half size (sharp corners: a superset of the exact
        Minkowski sum); cylinders grow in radius and at both ends (the bottom clipped at the
        ground).
        """
        boxes = self.boxes.copy()
        boxes[:, 3:6] += margin
        cyls = self.cylinders.copy()
        cyls[:, 2] += margin
        cyls[:, 3] = np.maximum(cyls[:, 3] - margin, min(0.0, float(self.bounds[2, 0])))
        cyls[:, 4] += margin
        return World.from_arrays(self.bounds, boxes, cyls, list(self.box_ids),
                                 list(self.cylinder_ids))

    # ------------------------------------------------------- numba fast path
    def fast_distance(self, points: np.ndarray) -> np.ndarray:
        """`obstacle_distance` on this world's arrays (same result as `distance`)."""
        pts = np.ascontiguousarray(points, dtype=np.float64).reshape(-1, 3)
        return obstacle_distance(pts, self.boxes, self.cylinders)


# ---------------------------------------------------------------------- kernels
@njit(cache=True, inline="always")
def _box_local(px: float, py: float, pz: float, box: np.ndarray) -> tuple[float, float, float]:
    dx = px - box[0]
    dy = py - box[1]
    c = math.cos(box[6])
    s = math.sin(box[6])
    return c * dx + s * dy, -s * dx + c * dy, pz - box[2]


@njit(cache=True)
def _box_sd(px: float, py: float, pz: float, box: np.ndarray) -> float:
    lx, ly, lz = _box_local(px, py, pz, box)
    qx = abs(lx) - box[3]
    qy = abs(ly) - box[4]
    qz = abs(lz) - box[5]
    ox = max(qx, 0.0)
    oy = max(qy, 0.0)
    oz = max(qz, 0.0)
    return math.sqrt(ox * ox + oy * oy + oz * oz) + min(max(qx, max(qy, qz)), 0.0)


@njit(cache=True)
def _cyl_sd(px: float, py: float, pz: float, cyl: np.ndarray) -> float:
    dr = math.hypot(px - cyl[0], py - cyl[1]) - cyl[2]
    half = 0.5 * (cyl[4] - cyl[3])
    dz = abs(pz - 0.5 * (cyl[3] + cyl[4])) - half
    o_r = max(dr, 0.0)
    o_z = max(dz, 0.0)
    return math.sqrt(o_r * o_r + o_z * o_z) + min(max(dr, dz), 0.0)


@njit(cache=True)
def obstacle_distance(points: np.ndarray, boxes: np.ndarray, cyls: np.ndarray) -> np.ndarray:
    """Exact signed Euclidean distance (P,) from points (P,3) to the nearest obstacle.

    Negative inside an obstacle (minus the depth to its surface); +inf with no obstacles.
    """
    n = points.shape[0]
    out = np.empty(n)
    for p in range(n):
        px, py, pz = points[p, 0], points[p, 1], points[p, 2]
        best = np.inf
        for k in range(boxes.shape[0]):
            best = min(best, _box_sd(px, py, pz, boxes[k]))
        for k in range(cyls.shape[0]):
            best = min(best, _cyl_sd(px, py, pz, cyls[k]))
        out[p] = best
    return out


@njit(cache=True)
def horizontal_obstacle_distance(
    points: np.ndarray, boxes: np.ndarray, cyls: np.ndarray
) -> np.ndarray:
    """Signed distance (P,) in the xy-plane to obstacles whose vertical extent holds each z.

    Obstacles above or below a point are ignored; +inf where none spans the point's height.
    Negative inside an obstacle's footprint.
    """
    n = points.shape[0]
    out = np.empty(n)
    for p in range(n):
        px, py, pz = points[p, 0], points[p, 1], points[p, 2]
        best = np.inf
        for k in range(boxes.shape[0]):
            box = boxes[k]
            lx, ly, lz = _box_local(px, py, pz, box)
            if abs(lz) > box[5]:
                continue
            qx = abs(lx) - box[3]
            qy = abs(ly) - box[4]
            ox = max(qx, 0.0)
            oy = max(qy, 0.0)
            best = min(best, math.sqrt(ox * ox + oy * oy) + min(max(qx, qy), 0.0))
        for k in range(cyls.shape[0]):
            cyl = cyls[k]
            if pz < cyl[3] or pz > cyl[4]:
                continue
            best = min(best, math.hypot(px - cyl[0], py - cyl[1]) - cyl[2])
        out[p] = best
    return out


@njit(cache=True)
def _slab(o: float, d: float, lo: float, hi: float, t0: float, t1: float) -> tuple[float, float]:
    """Clip the ray-parameter interval [t0, t1] to lo <= o + t·d <= hi (empty: t0 > t1)."""
    if abs(d) < 1e-15:
        if o < lo or o > hi:
            return 1.0, 0.0
        return t0, t1
    a = (lo - o) / d
    b = (hi - o) / d
    if a > b:
        a, b = b, a
    return max(t0, a), min(t1, b)


@njit(cache=True)
def ray_cast(
    origins: np.ndarray, dirs: np.ndarray, max_range: float, boxes: np.ndarray, cyls: np.ndarray
) -> np.ndarray:
    """Range (P,K) along each ray dirs[p,k] from origins[p] to the first obstacle surface.

    Directions need not be unit length. ``max_range`` where nothing is hit within range;
    0 when the origin is inside an obstacle. Yawed boxes by the slab method in the box frame;
    finite cylinders analytically (side and caps).
    """
    n = origins.shape[0]
    nk = dirs.shape[1]
    out = np.empty((n, nk))
    for p in range(n):
        ox, oy, oz = origins[p, 0], origins[p, 1], origins[p, 2]
        for k in range(nk):
            dx, dy, dz = dirs[p, k, 0], dirs[p, k, 1], dirs[p, k, 2]
            norm = math.sqrt(dx * dx + dy * dy + dz * dz)
            best = max_range
            if norm == 0.0:
                out[p, k] = best
                continue
            dx /= norm
            dy /= norm
            dz /= norm
            for j in range(boxes.shape[0]):
                box = boxes[j]
                lx, ly, lz = _box_local(ox, oy, oz, box)
                c = math.cos(box[6])
                s = math.sin(box[6])
                ldx = c * dx + s * dy
                ldy = -s * dx + c * dy
                t0, t1 = _slab(lx, ldx, -box[3], box[3], 0.0, best)
                t0, t1 = _slab(ly, ldy, -box[4], box[4], t0, t1)
                t0, t1 = _slab(lz, dz, -box[5], box[5], t0, t1)
                if t0 <= t1:
                    best = t0
            for j in range(cyls.shape[0]):
                cyl = cyls[j]
                t0, t1 = _slab(oz, dz, cyl[3], cyl[4], 0.0, best)
                if t0 > t1:
                    continue
                rx = ox - cyl[0]
                ry = oy - cyl[1]
                a = dx * dx + dy * dy
                cc = rx * rx + ry * ry - cyl[2] * cyl[2]
                if a < 1e-15:
                    if cc > 0.0:
                        continue
                else:
                    b = rx * dx + ry * dy
                    disc = b * b - a * cc
                    if disc < 0.0:
                        continue
                    sq = math.sqrt(disc)
                    t0 = max(t0, (-b - sq) / a)
                    t1 = min(t1, (-b + sq) / a)
                if t0 <= t1:
                    best = t0
            out[p, k] = best
    return out
