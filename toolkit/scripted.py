"""ScriptedSweep: a hand-written reference method, a lawnmower sweep per UAV strip.

The arena is cut into one vertical strip per UAV; each UAV flies a boustrophedon inside
its strip at cruise altitude and speed, with lanes one camera footprint apart
(paper Eq. 9), steering round obstacles with a repulsive term from the briefed map's
distance field. Its own range sensors have the last word: it never flies on towards
something a beam ahead reads closer than ``sensor_clearance``, nor out past the arena's
edge. It knows the map (obstacles and bounds) but not the targets, so it scores what a
blind search achieves: a floor that learned and planned methods should beat.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from toolkit.knowledge import Briefing, Percept
from toolkit.sim.control import CommandLevel, Commands
from toolkit.sim.sensors import footprint_width
from toolkit.sim.world import obstacle_distance


@dataclass(frozen=True)
class SweepConfig:
    """Options of the scripted sweep."""

    lane_overlap: float = 0.0
    """Fraction of the footprint width by which neighbouring lanes overlap."""
    lane_spacing_min: float = 2.0
    """Smallest lane spacing, m: a 0.7 m footprint makes impractically many lanes."""
    waypoint_tolerance: float = 1.0
    """Distance at which a waypoint counts as reached, m."""
    clearance: float = 5.0
    """Obstacle distance below which the UAV steers along the obstacle and slows, m."""
    min_speed_fraction: float = 0.2
    """Fraction of cruise speed kept when touching the clearance of an obstacle or teammate."""
    wall_margin: float = 1.5
    """Distance kept from the arena walls, m."""
    approach_gain: float = 1.0
    """Speed set-point per metre of remaining distance near a waypoint, 1/s."""
    teammate_clearance: float = 2.0
    """Predicted closest teammate approach below which UAVs steer apart, m."""
    lookahead: float = 1.5
    """Horizon of the closest-approach prediction between teammates, s."""
    hard_clearance: float = 1.0
    """Obstacle distance below which the UAV only backs away, m."""
    sensor_clearance: float = 1.0
    """Range reading below which the UAV stops closing in on what that beam sees, m."""
    sensor_cone_deg: float = 60.0
    """Half-angle around the flight direction within which beams are heeded, degrees."""
    edge_guard: float = 0.75
    """Distance to the arena's edge within which the UAV stops moving outward, m."""


def lawnmower(x_lo: float, x_hi: float, y_lo: float, y_hi: float, spacing: float) -> np.ndarray:
    """Boustrophedon waypoints (K,2) covering a rectangle with lanes along y."""
    n_lanes = max(1, int(np.floor((x_hi - x_lo) / spacing)) + 1)
    xs = np.linspace(x_lo, x_hi, n_lanes) if n_lanes > 1 else np.array([(x_lo + x_hi) / 2])
    points = []
    for k, x in enumerate(xs):
        ys = (y_lo, y_hi) if k % 2 == 0 else (y_hi, y_lo)
        points.extend([(x, ys[0]), (x, ys[1])])
    return np.array(points, dtype=np.float64)


class ScriptedSweep:
    """Lawnmower sweep of one strip per UAV, with reactive obstacle avoidance."""

    name = "sweep"

    def __init__(self, config: SweepConfig | None = None) -> None:
        self.config = config if config is not None else SweepConfig()

    def reset(self, briefing: Briefing, seed: int) -> None:
        """Cut the arena into strips and build each UAV's waypoint list."""
        cfg = self.config
        uavs = briefing.uavs
        self._briefing = briefing
        self._altitude = float(uavs.cruise_altitude)
        self._speed = float(uavs.cruise_speed)
        width = footprint_width(self._altitude, np.radians(uavs.camera.view_angle_deg))
        spacing = max(cfg.lane_spacing_min, width * (1.0 - cfg.lane_overlap))
        (x0, x1), (y0, y1) = briefing.bounds[0], briefing.bounds[1]
        m = cfg.wall_margin
        n = briefing.n_uavs
        edges = np.linspace(x0 + m, x1 - m, n + 1)
        self._routes = []
        for i in range(n):
            route = lawnmower(edges[i], edges[i + 1], y0 + m, y1 - m, spacing)
            pts = np.column_stack([route, np.full(len(route), self._altitude)])
            free = obstacle_distance(pts, briefing.boxes, briefing.cylinders) > cfg.clearance
            self._routes.append(route[free] if free.any() else route)
        self._next = np.zeros(n, dtype=np.int64)

    def _repulsion(self, p: np.ndarray) -> tuple[np.ndarray, float]:
        """Unit gradient of the obstacle distance field at ``p`` (xy) and the distance."""
        h = 0.05
        brief = self._briefing
        probes = np.array([p, p + (h, 0, 0), p + (0, h, 0)])
        d = obstacle_distance(probes, brief.boxes, brief.cylinders)
        if not np.isfinite(d).all():  # no obstacle anywhere: nothing to steer round
            return np.zeros(2), float("inf")
        grad = np.array([d[1] - d[0], d[2] - d[0]]) / h
        norm = float(np.linalg.norm(grad))
        return (grad / norm if norm > 0 else np.zeros(2)), float(d[0])

    def _keep_apart(
        self, percept: Percept, i: int, direction: np.ndarray
    ) -> tuple[np.ndarray, float]:
        """Bend ``direction`` away from close teammates; return it and a speed factor.

        Both turn away from the predicted closest approach; the higher-indexed one also
        slows more, so two UAVs never stall head-on.
        """
        cfg = self.config
        push = np.zeros(2)
        give_way = 1.0
        pos, vel = percept.pos, percept.vel
        for j in range(len(pos)):
            if j == i or not percept.alive[j]:
                continue
            d = pos[i, :2] - pos[j, :2]
            v = vel[i, :2] - vel[j, :2]
            vv = float(v @ v)
            tc = 0.0 if vv < 1e-9 else min(max(-float(d @ v) / vv, 0.0), cfg.lookahead)
            closest = d + v * tc
            dist = float(np.linalg.norm(closest))
            if dist < cfg.teammate_clearance:
                closeness = 1.0 - dist / cfg.teammate_clearance
                away = closest if dist > 1e-6 else d
                push += 2.0 * closeness * away / max(float(np.linalg.norm(away)), 1e-6)
                yield_factor = 1.0 - closeness if i > j else 1.0 - 0.5 * closeness
                give_way = min(give_way, max(cfg.min_speed_fraction, yield_factor))
        out = direction + push
        return out / max(float(np.linalg.norm(out)), 1e-9), give_way

    def _guard(self, percept: Percept, i: int, direction: np.ndarray) -> tuple[np.ndarray, float]:
        """Take out of ``direction`` what closes in on a near beam ahead or leaves the arena;
        return it (unit, or zero) and a speed factor."""
        cfg = self.config
        ranges = np.asarray(percept.ranges[i], dtype=float)
        out = direction.copy()
        slow = 1.0
        k = len(ranges)
        if k:
            angle = float(percept.euler[i, 2]) + 2.0 * np.pi * np.arange(k) / k
            beams = np.column_stack([np.cos(angle), np.sin(angle)])
            ahead = beams @ direction >= np.cos(np.radians(cfg.sensor_cone_deg))
            for q in np.flatnonzero(ahead & (ranges < cfg.sensor_clearance)):
                closing = float(out @ beams[q])
                if closing > 0.0:
                    out -= closing * beams[q]
                out -= (1.0 - ranges[q] / cfg.sensor_clearance) * beams[q]
                slow = min(slow, max(cfg.min_speed_fraction, ranges[q] / cfg.sensor_clearance))
        p = percept.pos[i]
        b = self._briefing.bounds
        for axis in range(2):
            if p[axis] < b[axis, 0] + cfg.edge_guard and out[axis] < 0.0:
                out[axis] = 0.0
            if p[axis] > b[axis, 1] - cfg.edge_guard and out[axis] > 0.0:
                out[axis] = 0.0
        norm = float(np.linalg.norm(out))
        return (out / norm if norm > 1e-9 else np.zeros(2)), slow

    def act(self, percept: Percept) -> Commands:
        """Velocity set-points toward each UAV's next waypoint, bent away from obstacles."""
        cfg = self.config
        n = len(percept.pos)
        values = np.zeros((n, 4))
        values[:, 2] = self._altitude
        values[:, 3] = np.nan
        for i in range(n):
            route = self._routes[i]
            p = percept.pos[i]
            while self._next[i] < len(route) and (
                np.linalg.norm(route[self._next[i]] - p[:2]) < cfg.waypoint_tolerance
            ):
                self._next[i] += 1
            if self._next[i] >= len(route) or not percept.alive[i]:
                continue
            to_goal = route[self._next[i]] - p[:2]
            direction = to_goal / max(float(np.linalg.norm(to_goal)), 1e-9)
            away, dist = self._repulsion(p)
            slow = 1.0
            if dist < cfg.clearance:
                weight = 1.0 - max(dist, 0.0) / cfg.clearance
                tangent = np.array([-away[1], away[0]])
                if tangent @ direction < 0:
                    tangent = -tangent
                if dist < cfg.hard_clearance:
                    direction = away
                elif away @ direction < 0:  # heading into it: follow its surface instead
                    direction = (1.0 - weight) * direction + weight * tangent + weight**2 * away
                direction /= max(float(np.linalg.norm(direction)), 1e-9)
                span = cfg.clearance - cfg.hard_clearance
                slow = max(cfg.min_speed_fraction, (dist - cfg.hard_clearance) / span)
            direction, give_way = self._keep_apart(percept, i, direction)
            direction, seen = self._guard(percept, i, direction)
            speed = min(self._speed, cfg.approach_gain * float(np.linalg.norm(to_goal)))
            speed *= min(slow, give_way, seen)
            values[i, :2] = direction * speed
        return Commands(np.full(n, int(CommandLevel.VELOCITY_ALTITUDE)), values)
