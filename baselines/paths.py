"""OMPL 3-D path planning for one UAV among the world's obstacles and threat zones.

Planning happens in a ``RealVectorStateSpace(3)`` bounded by the arena (minus a wall
margin) horizontally and by an altitude band around the cruise altitude vertically.

Validity (both checked with python-fcl on the world inflated by the UAV's collision radius
plus `PlannerConfig.margin`):

* a state is valid when the inflated obstacles do not contain it and it lies outside every
  keep-out disc;
* a motion is valid when the segment does not touch an inflated obstacle (fcl capsule of
  negligible radius, so the whole segment is checked, not samples of it) and keeps clear of
  every keep-out disc (analytic segment-to-centre distance).

Threat zones are **keep-out cylinders**: the pipeline passes the threat discs of every
target other than the one being flown to (the destination's own zone must be entered to
see it). A zone that contains the start or goal is dropped for that query.

A query first tries the straight segment. Otherwise the selected planner (RRT*,
informed RRT*, BIT* or RRT-Connect) runs with an optimisation objective of path length
until it has spent `PlannerConfig.check_budget` validity checks: a work budget instead of a
time budget, so that `ompl.util.RNG.setSeed(seed)` fixes the path on any machine whatever its
load. A wall-clock cap per attempt (`PlannerConfig.time_limit_s`) is an opt-in real-time
mode, off by default: when it ends an attempt before its budget is spent, the path depends on
the machine's load, and the attempt is counted in `PlannedPath.clock_stops` and in the
caller's `PlanningTally` (the episode's ``clock_stops`` column). OMPL's `PathSimplifier`
then shortens the path (vertex reduction and partial shortcutting) and a greedy visibility
pass jumps from each kept vertex to the furthest one it sees. A start or goal in collision raises
`PlanningError` at once; no exact path after ``1 + retries`` attempts raises it too, so a
query always ends. `baselines.reference` turns the polyline into a time-parameterised
reference.

OMPL objects are created and freed inside `plan_path`, so nanobind never finds live
instances at interpreter exit (it would print "leaked" warnings), and OMPL's own log is
switched off when this module is imported.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Annotated, Literal

import fcl
import numpy as np
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou
from pydantic import Field

from toolkit.config import Settings
from toolkit.errors import PlanningError
from toolkit.sim.world import World

ou.setLogLevel(ou.LOG_NONE)
ou.noOutputHandler()

PlannerName = Literal["rrtstar", "informed_rrtstar", "bitstar", "rrtconnect"]

_PLANNERS = {
    "rrtstar": og.RRTstar,
    "informed_rrtstar": og.InformedRRTstar,
    "bitstar": og.BITstar,
    "rrtconnect": og.RRTConnect,
}

#: Radius (m) of the fcl capsule that stands for a segment (fcl needs a positive radius).
_SEGMENT_RADIUS = 1e-4


class PlannerConfig(Settings):
    """Settings of one OMPL query; every field has a default."""

    planner: PlannerName = "bitstar"
    """OMPL planner: rrtstar, informed_rrtstar, bitstar or rrtconnect."""
    check_budget: Annotated[int, Field(ge=1)] = 1000
    """Validity checks (states plus motions) the planner may spend; counting work instead
    of wall time makes a seed fix the path whatever the machine's load."""
    time_limit_s: Annotated[float, Field(gt=0.0)] | None = None
    """Real-time mode: a wall-clock cap per attempt, s; null (the default): none, the check
    budget alone ends a query. When the cap ends an attempt first, the path depends on the
    machine's load; each such attempt is counted (`PlanningTally`)."""
    margin: float = 0.3
    """Clearance added to the UAV's collision radius when inflating obstacles, m."""
    wall_margin: float = 0.5
    """Horizontal distance kept from the arena walls, m."""
    altitude_band: float = 0.5
    """Half-height of the allowed altitude band around the cruise altitude, m."""
    threat_margin: float = 0.3
    """Clearance added to every keep-out threat radius, m."""
    retries: Annotated[int, Field(ge=0)] = 2
    """Extra attempts (with the next seeds) when the first one finds no exact path."""


@dataclass(frozen=True)
class PlannedPath:
    """A collision-free polyline and how it was found."""

    points: np.ndarray
    """Waypoints (K, 3), m, from start to goal."""
    length: float
    """Polyline length, m."""
    planner: str
    """Planner that found it."""
    solve_s: float
    """Wall time of planning plus simplification, s."""
    clock_stops: int = 0
    """Attempts the real-time cap ended before their check budget (0 unless it is on)."""


@dataclass
class PlanningTally:
    """What a caller's planner queries have spent: validity checks (the work a decision's
    planning budget counts) and the attempts the real-time cap (`PlannerConfig.time_limit_s`)
    ended before their check budget; ``clock_stops == 0`` means every path was fixed by its
    seed."""

    checks: int = 0
    """Validity checks (states plus motions) OMPL attempts spent so far."""
    clock_stops: int = 0
    """Attempts ended by the wall clock so far."""


@dataclass
class PlanningSpace:
    """The free space of one UAV: inflated world, keep-out discs, bounds and altitude band."""

    world: World
    """World already inflated by collision radius plus margin."""
    bounds: np.ndarray
    """(3, 2) planning bounds (arena minus wall margin, altitude band)."""
    keepouts: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    """(Kd, 3) keep-out discs ``cx, cy, radius`` (radius already includes the margin)."""

    @classmethod
    def build(
        cls,
        world: World,
        collision_radius: float,
        altitude: float,
        cfg: PlannerConfig,
        threat_discs: np.ndarray | None = None,
    ) -> PlanningSpace:
        """Inflate ``world`` and bound the space around ``altitude`` (m)."""
        inflated = world.inflated(collision_radius + cfg.margin)
        b = np.array(world.bounds, dtype=float)
        b[:2, 0] += cfg.wall_margin
        b[:2, 1] -= cfg.wall_margin
        lo = max(altitude - cfg.altitude_band, b[2, 0] + collision_radius)
        hi = min(altitude + cfg.altitude_band, b[2, 1] - collision_radius)
        b[2] = [lo, hi]
        discs = np.zeros((0, 3)) if threat_discs is None else np.array(threat_discs, float)
        discs = discs.reshape(-1, 3)
        discs = discs[discs[:, 2] > 0.0].copy()
        discs[:, 2] += cfg.threat_margin
        return cls(world=inflated, bounds=b, keepouts=discs)

    def without_discs_containing(self, *points: np.ndarray) -> PlanningSpace:
        """The same space minus keep-out discs that contain any of ``points``."""
        keep = np.ones(len(self.keepouts), dtype=bool)
        for p in points:
            d = np.hypot(self.keepouts[:, 0] - p[0], self.keepouts[:, 1] - p[1])
            keep &= d > self.keepouts[:, 2]
        return PlanningSpace(self.world, self.bounds, self.keepouts[keep])

    def __post_init__(self) -> None:
        # plain-float copies: these checks run thousands of times per query
        self._lo = [float(v) for v in self.bounds[:, 0] - 1e-9]
        self._hi = [float(v) for v in self.bounds[:, 1] + 1e-9]
        self._discs = [(float(cx), float(cy), float(r)) for cx, cy, r in self.keepouts]
        self._bounds = obstacle_bounds(self.world)

    def point_valid(self, p: np.ndarray) -> bool:
        """Whether the point lies in bounds, outside inflated obstacles and keep-outs."""
        lo, hi = self._lo, self._hi
        if not (lo[0] <= p[0] <= hi[0] and lo[1] <= p[1] <= hi[1] and lo[2] <= p[2] <= hi[2]):
            return False
        return self.obstacle_free(p)

    def obstacle_free(self, p: np.ndarray) -> bool:
        """Whether the point is outside inflated obstacles and keep-outs (bounds ignored)."""
        for cx, cy, r in self._discs:
            if (p[0] - cx) ** 2 + (p[1] - cy) ** 2 <= r * r:
                return False
        return not _sphere_collides(self.world, self._bounds, p)

    def segment_valid(self, a: np.ndarray, b: np.ndarray) -> bool:
        """Whether the straight segment a → b stays in free space (bounds are convex)."""
        ax, ay = float(a[0]), float(a[1])
        abx, aby = float(b[0]) - ax, float(b[1]) - ay
        denom = abx * abx + aby * aby
        for cx, cy, r in self._discs:
            t = 0.0 if denom < 1e-18 else ((cx - ax) * abx + (cy - ay) * aby) / denom
            t = min(1.0, max(0.0, t))
            if (ax + t * abx - cx) ** 2 + (ay + t * aby - cy) ** 2 <= r * r:
                return False
        return not _capsule_collides(self.world, self._bounds, a, b)

    def polyline_valid(self, points: np.ndarray) -> bool:
        """Whether every vertex and segment of the polyline is valid."""
        pts = np.asarray(points, dtype=float)
        if not all(self.point_valid(p) for p in pts):
            return False
        return all(self.segment_valid(pts[k], pts[k + 1]) for k in range(len(pts) - 1))


#: Padding (m) of the obstacle bounds that decide which pairs fcl tests: wider than fcl's
#: own bounding volumes, so that every pair its broad phase would test is tested.
_BOUNDS_PAD = 1e-6


#: Axis-aligned bounds of one obstacle: ``(x0, x1, y0, y1, z0, z1)``, m.
Bounds = tuple[float, float, float, float, float, float]


def obstacle_bounds(world: World) -> list[Bounds]:
    """Axis-aligned bounds ``(x0, x1, y0, y1, z0, z1)`` of each of ``world.fcl_objects``
    (boxes first, yawed boxes by their rotated extents), padded by :data:`_BOUNDS_PAD`."""
    out = []
    for cx, cy, cz, hx, hy, hz, yaw, _ in world.boxes:
        c, s = abs(math.cos(yaw)), abs(math.sin(yaw))
        ex, ey = c * hx + s * hy, s * hx + c * hy
        out.append((cx - ex, cx + ex, cy - ey, cy + ey, cz - hz, cz + hz))
    for cx, cy, r, z0, z1 in world.cylinders:
        out.append((cx - r, cx + r, cy - r, cy + r, z0, z1))
    pad = _BOUNDS_PAD
    return [(float(x0) - pad, float(x1) + pad, float(y0) - pad, float(y1) + pad,
             float(z0) - pad, float(z1) + pad) for x0, x1, y0, y1, z0, z1 in out]


#: The request of every narrow-phase test (a yes/no answer, as the broad phase asks).
_REQUEST = fcl.CollisionRequest()


def _any_collides(world: World, bounds: list[Bounds], query: Bounds,
                  make: Callable[[], fcl.CollisionObject]) -> bool:
    """Whether the fcl object ``make()`` touches an obstacle of ``world``: only obstacles whose
    ``bounds`` (:func:`obstacle_bounds`) overlap the object's own bounds ``query`` go to fcl's
    narrow phase, as a broad-phase manager would send them, without its Python callback per
    query; the object is built for the first of them."""
    lx, hx, ly, hy, lz, hz = query
    obj = None
    for k, (x0, x1, y0, y1, z0, z1) in enumerate(bounds):
        if lx <= x1 and x0 <= hx and ly <= y1 and y0 <= hy and lz <= z1 and z0 <= hz:
            obj = make() if obj is None else obj
            result = fcl.CollisionResult()
            fcl.collide(obj, world.fcl_objects[k], _REQUEST, result)
            if result.is_collision:
                return True
    return False


def _sphere_collides(world: World, bounds: list[Bounds], p: np.ndarray) -> bool:
    """fcl check of a tiny sphere at p against the world's obstacles (:func:`_any_collides`)."""
    x, y, z = float(p[0]), float(p[1]), float(p[2])
    r = _SEGMENT_RADIUS
    return _any_collides(world, bounds, (x - r, x + r, y - r, y + r, z - r, z + r),
                         lambda: fcl.CollisionObject(fcl.Sphere(r),
                                                     fcl.Transform(np.array([x, y, z]))))


def _capsule_collides(world: World, bounds: list[Bounds], a: np.ndarray,
                      b: np.ndarray) -> bool:
    """fcl check of a thin capsule from a to b against the world's obstacles
    (:func:`_any_collides`)."""
    ax, ay, az = float(a[0]), float(a[1]), float(a[2])
    bx, by, bz = float(b[0]), float(b[1]), float(b[2])
    r = _SEGMENT_RADIUS
    query = (min(ax, bx) - r, max(ax, bx) + r, min(ay, by) - r, max(ay, by) + r,
             min(az, bz) - r, max(az, bz) + r)
    return _any_collides(world, bounds, query, lambda: _capsule(ax, ay, az, bx, by, bz))


def _capsule(ax: float, ay: float, az: float, bx: float, by: float,
             bz: float) -> fcl.CollisionObject:
    """The fcl object of a thin capsule from a to b (a sphere when they coincide)."""
    dx, dy, dz = bx - ax, by - ay, bz - az
    length = math.sqrt(dx * dx + dy * dy + dz * dz)
    centre = np.array([(ax + bx) / 2, (ay + by) / 2, (az + bz) / 2])
    if length < 1e-9:
        geom: fcl.CollisionGeometry = fcl.Sphere(_SEGMENT_RADIUS)
        quat = np.array([1.0, 0.0, 0.0, 0.0])
    else:
        geom = fcl.Capsule(_SEGMENT_RADIUS, length)
        ux, uy, uz = dx / length, dy / length, dz / length
        # quaternion (w, x, y, z) of the shortest rotation taking +z onto u = z × u, 1 + z·u
        w = 1.0 + uz
        if w < 1e-12:
            quat = np.array([0.0, 1.0, 0.0, 0.0])
        else:
            quat = np.array([w, -uy, ux, 0.0])
            quat /= math.sqrt(float(quat @ quat))
    return fcl.CollisionObject(geom, fcl.Transform(quat, centre))


class _Counter:
    """Validity checks done by one OMPL query, and when it should stop."""

    def __init__(self, space: PlanningSpace, budget: int, time_limit_s: float | None) -> None:
        self.space = space
        self.checks = 0
        self.budget = budget
        self.deadline = None if time_limit_s is None else time.perf_counter() + time_limit_s
        self.clock_stopped = False

    def state(self, s: object) -> bool:
        """OMPL state validity callback."""
        self.checks += 1
        return self.space.point_valid(_to_array(s))

    def motion(self, s1: object, s2: object) -> bool:
        """OMPL motion validity callback."""
        self.checks += 1
        return self.space.segment_valid(_to_array(s1), _to_array(s2))

    def done(self) -> bool:
        """Planner termination: check budget spent or (real-time mode) wall-clock cap reached."""
        if self.checks >= self.budget:
            return True
        if self.deadline is not None and time.perf_counter() > self.deadline:
            self.clock_stopped = True
            return True
        return False


class _MotionValidator(ob.MotionValidator):
    """Exact segment check of OMPL motions, delegated to a `_Counter`."""

    counter: _Counter | None = None

    def checkMotion(self, s1: object, s2: object) -> bool:  # noqa: N802 (OMPL's name)
        """Whether the straight motion s1 → s2 is collision-free."""
        assert self.counter is not None
        return self.counter.motion(s1, s2)


def _polyline_length(points: np.ndarray) -> float:
    return float(np.linalg.norm(np.diff(points, axis=0), axis=1).sum())


def _to_array(state: object) -> tuple[float, float, float]:
    return (state[0], state[1], state[2])  # type: ignore[index]


def _solve_once(
    space: PlanningSpace, start: np.ndarray, goal: np.ndarray, cfg: PlannerConfig, seed: int
) -> tuple[np.ndarray | None, int, bool]:
    """One OMPL query: the simplified waypoints (or None), the validity checks it spent and
    whether the real-time cap ended it. Frees every OMPL object."""
    ou.RNG.setSeed(max(1, int(seed)))
    ss_space = ob.RealVectorStateSpace(3)
    bounds = ob.RealVectorBounds(3)
    for k in range(3):
        bounds.setLow(k, float(space.bounds[k, 0]))
        bounds.setHigh(k, float(space.bounds[k, 1]))
    ss_space.setBounds(bounds)
    setup = og.SimpleSetup(ss_space)
    counter = _Counter(space, cfg.check_budget, cfg.time_limit_s)
    setup.setStateValidityChecker(counter.state)
    si = setup.getSpaceInformation()
    motion = _MotionValidator(si)
    motion.counter = counter
    si.setMotionValidator(motion)
    s_state = ss_space.allocState()
    g_state = ss_space.allocState()
    for k in range(3):
        s_state[k] = float(start[k])
        g_state[k] = float(goal[k])
    setup.setStartAndGoalStates(s_state, g_state)
    objective = ob.PathLengthOptimizationObjective(si)
    setup.setOptimizationObjective(objective)
    planner = _PLANNERS[cfg.planner](si)
    setup.setPlanner(planner)
    result = None
    ptc = ob.PlannerTerminationCondition(counter.done)
    try:
        setup.solve(ptc)
        if setup.haveExactSolutionPath():
            path = setup.getSolutionPath()
            simplifier = og.PathSimplifier(si)
            simplifier.reduceVertices(path)
            simplifier.partialShortcutPath(path)
            simplifier.reduceVertices(path)
            result = np.array([_to_array(path.getState(i)) for i in range(path.getStateCount())])
            del path, simplifier
    finally:
        motion.counter = None
        del ptc, planner, objective, s_state, g_state, setup, si, motion, bounds, ss_space
    return result, counter.checks, counter.clock_stopped


def _shortcut(space: PlanningSpace, points: np.ndarray) -> np.ndarray:
    """Greedy visibility shortcut: from each kept vertex jump to the furthest visible one."""
    out = [points[0]]
    i = 0
    n = len(points)
    while i < n - 1:
        j = n - 1
        while j > i + 1 and not space.segment_valid(points[i], points[j]):
            j -= 1
        out.append(points[j])
        i = j
    return np.array(out)


def plan_path(
    space: PlanningSpace,
    start: np.ndarray,
    goal: np.ndarray,
    cfg: PlannerConfig = PlannerConfig(),
    seed: int = 1,
    tally: PlanningTally | None = None,
) -> PlannedPath:
    """Plan a collision-free polyline from ``start`` to ``goal`` (both (3,), m).

    The same seed gives the same path. Raises PlanningError when the start or goal is not
    valid or no exact path is found within ``1 + cfg.retries`` attempts of the check budget.
    The checks spent and the attempts the real-time cap ended are added to ``tally`` (also
    when no attempt succeeds).
    """
    t0 = time.perf_counter()
    start = np.asarray(start, dtype=float)
    goal = np.asarray(goal, dtype=float)
    local = space.without_discs_containing(start, goal)
    straight = _straight(local, start, goal, t0)
    if straight is not None:
        return straight
    clock_stops = 0
    for attempt in range(1 + max(0, cfg.retries)):
        pts, checks, clocked = _solve_once(local, start, goal, cfg, seed + attempt)
        clock_stops += int(clocked)
        if tally is not None:
            tally.checks += checks
            tally.clock_stops += int(clocked)
        if pts is not None:
            pts = _shortcut(local, pts)
            return PlannedPath(pts, _polyline_length(pts), cfg.planner,
                               time.perf_counter() - t0, clock_stops)
    raise PlanningError(
        f"path planning: no path from {np.round(start, 2).tolist()} to "
        f"{np.round(goal, 2).tolist()} in {1 + cfg.retries} attempts of {cfg.check_budget} "
        f"checks ({cfg.planner})"
    )


def straight_path(space: PlanningSpace, start: np.ndarray, goal: np.ndarray
                  ) -> PlannedPath | None:
    """The straight segment from ``start`` to ``goal`` when it is free (as :func:`plan_path`
    would return it), else None; no OMPL query, so no validity checks of the budget are
    spent. Raises PlanningError when the start or goal is not valid."""
    start = np.asarray(start, dtype=float)
    goal = np.asarray(goal, dtype=float)
    return _straight(space.without_discs_containing(start, goal), start, goal,
                     time.perf_counter())


def _straight(local: PlanningSpace, start: np.ndarray, goal: np.ndarray, t0: float
              ) -> PlannedPath | None:
    """:func:`straight_path` in the space with the discs around the ends already left out."""
    for name, p in (("start", start), ("goal", goal)):
        if not local.point_valid(p):
            raise PlanningError(
                f"path planning: {name} {np.round(p, 3).tolist()} is in collision or outside "
                f"the planning bounds {np.round(local.bounds, 3).tolist()}"
            )
    if local.segment_valid(start, goal):
        pts = np.array([start, goal])
        return PlannedPath(pts, _polyline_length(pts), "straight", time.perf_counter() - t0)
    return None


def connect_waypoints(
    space: PlanningSpace, points: np.ndarray, cfg: PlannerConfig, seed: int,
    tally: PlanningTally | None = None,
) -> np.ndarray:
    """Drop invalid waypoints and join the rest, straight where free, else through OMPL.

    A waypoint that cannot be reached is skipped; the result (K, 3) is collision-free.
    What the queries spend is added to ``tally`` (:func:`plan_path`).
    """
    keep = [p for p in np.asarray(points, dtype=float) if space.point_valid(p)]
    if not keep:
        return np.asarray(points, dtype=float)[:1]
    out = [keep[0]]
    for p in keep[1:]:
        if space.segment_valid(out[-1], p):
            out.append(p)
            continue
        try:
            path = plan_path(space, out[-1], p, cfg, seed, tally)
        except PlanningError:
            continue
        out.extend(path.points[1:])
    return np.array(out)
