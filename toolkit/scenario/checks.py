"""Cross-field checks of a scenario: timing ratios, ids, and the geometry of the world.

Each check raises :class:`toolkit.scenario.types.ScenarioCheckError` naming the field path and
the reason; the loader turns it into a ScenarioError that also names the file.

Choices made here (the schema leaves them open):

- Obstacles must not reach below the ground, and their horizontal footprint (a yawed box's
  corners, a cylinder's disc) must lie inside the arena; they may rise above the ceiling.
- A target lies inside an obstacle when its point is inside or on the solid. Targets on a
  roof (above the top) are allowed. Reported positions only need to lie inside the arena;
  they are estimates and may fall on an obstacle.
- Waypoint routes (start position → points, and back when looping) must stay inside the
  arena and clear of obstacles, sampled every ``ROUTE_SAMPLE_STEP`` metres. Constant-velocity
  targets are only checked at their start: their path depends on the episode length.
- ``uavs.airframe`` must name a preset of :mod:`toolkit.scenario.airframes` (the same
  presets as :mod:`toolkit.sim.quadrotor`).
- A start pose must keep the airframe's collision radius plus the worst-case start jitter clear of
  every obstacle and inside the arena walls, and the cruise altitude must leave that radius
  below the ceiling; with ``env.actions: continuous`` so must every commanded altitude
  (cruise ± ``env.altitude_span``), and keep it above the ground.
- Starts closer than ``uavs.safety_distance`` (plus twice the worst-case jitter) are rejected.
- Ids are unique across targets and obstacles together, so one id names one object.
- Scheduled failures and motor-efficiency losses must name a UAV of the team (0-based) and
  start within the episode (a later one would never happen).
- ``required_uavs`` above the team size is allowed: the assignment reports the shortfall.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from toolkit.scenario.airframes import airframe_radius
from toolkit.scenario.types import ScenarioCheckError

if TYPE_CHECKING:
    from toolkit.scenario.models import (
        ArenaConfig,
        BoxObstacle,
        CylinderObstacle,
        Scenario,
        TargetConfig,
        TimingConfig,
    )

__all__ = [
    "MAX_GRID_CELLS",
    "MAX_UAVS",
    "ROUTE_SAMPLE_STEP",
    "airframe_radius",
    "check_scenario",
    "obstacle_signed_distance",
]

MAX_UAVS = 63
"""Most UAVs in one scenario: the coverage grid keeps one bit per UAV in an int64 cell."""

MAX_GRID_CELLS = 1 << 24
"""Most coverage-grid cells (4096 × 4096): each cell costs 16 bytes per episode copy."""

ROUTE_SAMPLE_STEP = 0.1
"""Spacing of the points at which a waypoint route is checked against obstacles, m."""

_RATIO_TOL = 1e-6
"""Relative tolerance of a period ratio being a whole number."""

_EDGE_TOL = 1e-9
"""Tolerance on touching the arena walls or the ground, m."""


def _fmt(x: float) -> str:
    """A number as it would be written in a scenario file."""
    return f"{x:.6g}"


# ------------------------------------------------------------------------------ geometry
def _box_distance(p: np.ndarray, box: BoxObstacle) -> float:
    """Signed distance from a point to a yawed box, m (negative inside)."""
    yaw = math.radians(box.yaw_deg)
    c, s = math.cos(yaw), math.sin(yaw)
    d = p - np.asarray(box.center)
    local = np.array([c * d[0] + s * d[1], -s * d[0] + c * d[1], d[2]])
    q = np.abs(local) - np.asarray(box.size) / 2
    return float(np.linalg.norm(np.maximum(q, 0.0)) + min(q.max(), 0.0))


def _cylinder_distance(p: np.ndarray, cyl: CylinderObstacle) -> float:
    """Signed distance from a point to a vertical cylinder on the ground, m (negative inside)."""
    radial = math.hypot(p[0] - cyl.center[0], p[1] - cyl.center[1]) - cyl.radius
    vertical = abs(p[2] - cyl.height / 2) - cyl.height / 2
    q = np.array([radial, vertical])
    return float(np.linalg.norm(np.maximum(q, 0.0)) + min(q.max(), 0.0))


def obstacle_signed_distance(point: np.ndarray, obstacle: BoxObstacle | CylinderObstacle) -> float:
    """Signed distance from a point (3,) to an obstacle's surface, m (negative inside)."""
    p = np.asarray(point, dtype=np.float64)
    if obstacle.type == "box":
        return _box_distance(p, obstacle)
    return _cylinder_distance(p, obstacle)


def _footprint(obstacle: BoxObstacle | CylinderObstacle) -> tuple[float, float, float, float]:
    """Horizontal bounding rectangle ``(x_min, x_max, y_min, y_max)`` of an obstacle, m."""
    if obstacle.type == "cylinder":
        (x, y), r = obstacle.center, obstacle.radius
        return (x - r, x + r, y - r, y + r)
    yaw = math.radians(obstacle.yaw_deg)
    c, s = math.cos(yaw), math.sin(yaw)
    hx, hy = obstacle.size[0] / 2, obstacle.size[1] / 2
    ex = abs(c) * hx + abs(s) * hy
    ey = abs(s) * hx + abs(c) * hy
    x, y = obstacle.center[0], obstacle.center[1]
    return (x - ex, x + ex, y - ey, y + ey)


def _outside(p: tuple[float, ...], arena: ArenaConfig, margin: float = 0.0) -> str | None:
    """Why a point lies outside the arena (shrunk by a margin), or None if inside."""
    for axis, value, (lo, hi) in zip("xyz", p, (arena.x, arena.y, arena.z), strict=True):
        m = margin if axis != "z" else 0.0
        if value < lo + m - _EDGE_TOL or value > hi - m + _EDGE_TOL:
            within = f" with a {_fmt(m)} m margin" if m > 0 else ""
            return (
                f"lies outside the arena{within} ({axis} = {_fmt(value)} m, arena "
                f"{axis} {_fmt(lo)}..{_fmt(hi)} m)"
            )
    return None


def _inside_obstacle(p: np.ndarray, scenario: Scenario, clearance: float) -> str | None:
    """Id of the first obstacle within ``clearance`` of a point (inside when 0), or None."""
    for obstacle in scenario.obstacles:
        if obstacle_signed_distance(p, obstacle) <= clearance:
            return obstacle.id
    return None


# -------------------------------------------------------------------------------- checks
def _check_timing(timing: TimingConfig) -> None:
    """Each period is a whole multiple (>= 1) of the period it is built from."""
    pairs = (("sensor_dt", "physics_dt"), ("decision_dt", "sensor_dt"), ("log_dt", "physics_dt"))
    for name, base in pairs:
        value, unit = getattr(timing, name), getattr(timing, base)
        ratio = value / unit
        if round(ratio) < 1 or abs(ratio - round(ratio)) > _RATIO_TOL * max(1.0, ratio):
            raise ScenarioCheckError(
                f"timing.{name}",
                f"{_fmt(value)} s is not a whole multiple of {base} {_fmt(unit)} s "
                f"(ratio {ratio:.4g})",
            )


def _check_ids(scenario: Scenario) -> None:
    """Target and obstacle ids are unique, across both lists."""
    seen: dict[str, str] = {}
    items = [(f"targets[{i}]", t.id) for i, t in enumerate(scenario.targets)]
    items += [(f"obstacles[{i}]", o.id) for i, o in enumerate(scenario.obstacles)]
    for where, ident in items:
        if ident in seen:
            raise ScenarioCheckError(f"{where}.id", f"duplicate id {ident!r} (also {seen[ident]})")
        seen[ident] = where


def _check_obstacles(scenario: Scenario) -> None:
    """Obstacles stand on or above the ground and their footprint lies inside the arena."""
    arena = scenario.arena
    for i, obstacle in enumerate(scenario.obstacles):
        bottom = obstacle.z_range[0]
        if bottom < -_EDGE_TOL:
            raise ScenarioCheckError(
                f"obstacles[{i}].center",
                f"obstacle {obstacle.id!r} reaches below the ground (bottom z = {_fmt(bottom)} m)",
            )
        x0, x1, y0, y1 = _footprint(obstacle)
        for axis, lo, hi, (alo, ahi) in (("x", x0, x1, arena.x), ("y", y0, y1, arena.y)):
            if lo < alo - _EDGE_TOL or hi > ahi + _EDGE_TOL:
                raise ScenarioCheckError(
                    f"obstacles[{i}]",
                    f"obstacle {obstacle.id!r} extends outside the arena ({axis} "
                    f"{_fmt(lo)}..{_fmt(hi)} m, arena {axis} {_fmt(alo)}..{_fmt(ahi)} m)",
                )


def _route(start: tuple[float, ...], points: list, loop: bool) -> list[tuple[int, np.ndarray]]:
    """Sampled points of a waypoint route, each with the index of the point it leads to."""
    nodes = [np.asarray(start, dtype=np.float64)] + [
        np.asarray(p, dtype=np.float64) for p in points
    ]
    legs = [(k, nodes[k], nodes[k + 1]) for k in range(len(points))]
    if loop:
        legs.append((len(points), nodes[-1], nodes[0]))
    samples = []
    for k, a, b in legs:
        n = max(1, math.ceil(float(np.linalg.norm(b - a)) / ROUTE_SAMPLE_STEP))
        samples += [(k, a + (b - a) * (j / n)) for j in range(n + 1)]
    return samples


def _check_targets(scenario: Scenario) -> None:
    """Targets, their routes and their reports lie inside the arena; targets avoid obstacles."""
    arena = scenario.arena
    for i, target in enumerate(scenario.targets):
        where = f"targets[{i}]"
        why = _outside(target.position, arena)
        if why:
            raise ScenarioCheckError(f"{where}.position", why)
        hit = _inside_obstacle(np.asarray(target.position), scenario, 0.0)
        if hit:
            raise ScenarioCheckError(f"{where}.position", f"lies inside obstacle {hit!r}")
        if target.report.position is not None:
            why = _outside(target.report.position, arena)
            if why:
                raise ScenarioCheckError(f"{where}.report.position", why)
        motion = target.motion
        _check_speed_bound(target, where)
        if motion.type != "waypoints":
            continue
        for k, point in enumerate(motion.points):
            why = _outside(point, arena)
            if why:
                raise ScenarioCheckError(f"{where}.motion.points[{k}]", why)
        for k, sample in _route(target.position, motion.points, motion.loop):
            hit = _inside_obstacle(sample, scenario, 0.0)
            if hit:
                field = (
                    f"{where}.motion.points[{k}]"
                    if k < len(motion.points)
                    else f"{where}.motion.loop"
                )
                raise ScenarioCheckError(
                    field,
                    f"the route to this point passes through obstacle {hit!r}"
                    if k < len(motion.points)
                    else f"the route back to the start passes through obstacle {hit!r}",
                )


def _check_speed_bound(target: TargetConfig, where: str) -> None:
    """A declared ``report.max_speed`` is honest: at least the speed the target drives."""
    bound = target.report.max_speed
    if bound is None:
        return
    motion = target.motion
    speed = 0.0
    if motion.type == "constant_velocity":
        speed = float(np.hypot(motion.velocity[0], motion.velocity[1]))
    elif motion.type == "waypoints":
        speed = float(motion.speed)
    if bound < speed - 1e-9:
        raise ScenarioCheckError(
            f"{where}.report.max_speed",
            f"{bound} m/s is below the speed the target drives ({speed:.3g} m/s)",
        )


def _check_uavs(scenario: Scenario) -> None:
    """Cruise altitude below the ceiling; starts inside, clear of obstacles, well separated."""
    uavs, arena = scenario.uavs, scenario.arena
    r = airframe_radius(uavs.airframe)
    if uavs.cruise_altitude + r > arena.z[1] + _EDGE_TOL:
        raise ScenarioCheckError(
            "uavs.cruise_altitude",
            f"{_fmt(uavs.cruise_altitude)} m leaves less than the {_fmt(r)} m airframe radius "
            f"below the arena ceiling {_fmt(arena.z[1])} m",
        )
    jitter = uavs.start_jitter * math.sqrt(2.0)  # worst case of a per-axis uniform jitter
    for i, start in enumerate(uavs.starts):
        where = f"uavs.starts[{i}].position"
        why = _outside(start.position, arena, margin=r + uavs.start_jitter)
        if why:
            raise ScenarioCheckError(where, why)
        if start.position[2] > arena.z[1] - r + _EDGE_TOL:
            raise ScenarioCheckError(
                where,
                f"z = {_fmt(start.position[2])} m is within the "
                f"{_fmt(r)} m airframe radius of the arena ceiling",
            )
        hit = _inside_obstacle(np.asarray(start.position), scenario, r + jitter)
        if hit:
            extra = f" plus the {_fmt(jitter)} m worst-case start jitter" if jitter else ""
            raise ScenarioCheckError(
                where,
                f"lies inside obstacle {hit!r} inflated by the {_fmt(r)} m collision radius "
                f"of airframe {uavs.airframe!r}{extra}",
            )
    _check_altitude_band(scenario, r)
    pos = scenario.start_positions
    for j in range(len(pos)):
        for i in range(j):
            d = float(np.linalg.norm(pos[j] - pos[i]))
            if d - 2 * jitter < uavs.safety_distance:
                extra = f" plus twice the {_fmt(jitter)} m start jitter" if jitter else ""
                raise ScenarioCheckError(
                    f"uavs.starts[{j}].position",
                    f"{_fmt(d)} m from uavs.starts[{i}], closer than safety_distance "
                    f"{_fmt(uavs.safety_distance)} m{extra}",
                )


def _check_altitude_band(scenario: Scenario, radius: float) -> None:
    """With continuous actions, every commanded altitude (cruise ± altitude_span) keeps the
    airframe radius above the ground and below the ceiling."""
    env, uavs, arena = scenario.env, scenario.uavs, scenario.arena
    if env.actions != "continuous":
        return
    low = uavs.cruise_altitude - env.altitude_span
    high = uavs.cruise_altitude + env.altitude_span
    if low < radius - _EDGE_TOL:
        raise ScenarioCheckError(
            "env.altitude_span",
            f"{_fmt(env.altitude_span)} m below the {_fmt(uavs.cruise_altitude)} m cruise "
            f"altitude leaves less than the {_fmt(radius)} m airframe radius above the ground",
        )
    if high + radius > arena.z[1] + _EDGE_TOL:
        raise ScenarioCheckError(
            "env.altitude_span",
            f"{_fmt(env.altitude_span)} m above the {_fmt(uavs.cruise_altitude)} m cruise "
            f"altitude leaves less than the {_fmt(radius)} m airframe radius below the arena "
            f"ceiling {_fmt(arena.z[1])} m",
        )


def _check_sizes(scenario: Scenario) -> None:
    """The team and the coverage grid fit the simulation's arrays."""
    if scenario.n_uavs > MAX_UAVS:
        raise ScenarioCheckError(
            "uavs.starts",
            f"{scenario.n_uavs} UAVs, at most {MAX_UAVS} (one coverage bit per UAV)",
        )
    gx, gy = scenario.grid_shape
    if gx * gy > MAX_GRID_CELLS:
        raise ScenarioCheckError(
            "arena.cell_size",
            f"{gx} × {gy} coverage cells, at most {MAX_GRID_CELLS}; use larger cells",
        )


def _check_disturbances(scenario: Scenario) -> None:
    """Failures and efficiency losses name UAVs of the team and start within the episode."""
    d = scenario.disturbances
    named = [(f"disturbances.faults.scheduled[{k}].uav", f.uav)
             for k, f in enumerate(d.faults.scheduled)]
    named += [(f"disturbances.motors.efficiency[{k}].uav", e.uav)
              for k, e in enumerate(d.motors.efficiency)]
    for where, uav in named:
        if uav >= scenario.n_uavs:
            raise ScenarioCheckError(
                where, f"UAV {uav} does not exist: the team has {scenario.n_uavs} (0-based)"
            )
    end = scenario.timing.episode_duration
    timed = [(f"disturbances.faults.scheduled[{k}].at_s", f.at_s)
             for k, f in enumerate(d.faults.scheduled)]
    timed += [(f"disturbances.motors.efficiency[{k}].from_s", e.from_s)
              for k, e in enumerate(d.motors.efficiency)]
    for where, t in timed:
        if t > end:
            raise ScenarioCheckError(
                where, f"{_fmt(t)} s is after the episode ends ({_fmt(end)} s: "
                "timing.max_steps × decision_dt), so it would never happen"
            )


def check_scenario(scenario: Scenario) -> None:
    """Run every cross-field check; raise ScenarioCheckError at the first problem."""
    _check_sizes(scenario)
    _check_timing(scenario.timing)
    _check_ids(scenario)
    _check_obstacles(scenario)
    _check_targets(scenario)
    _check_uavs(scenario)
    _check_disturbances(scenario)
