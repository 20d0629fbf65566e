"""Targets: values, threat zones, motion (static, constant velocity, waypoints) and reports.

Target positions depend only on time, so copies at the same time share one (M,3) array and
:meth:`TargetSet.positions_at_times` evaluates them at each copy's own clock; reports are
drawn per copy from that copy's generator.

Motion models (chosen per target by the scenario's ``motion.type``):

* ``static``: stays at ``position``.
* ``constant_velocity``: ``position + velocity·t``, reflected specularly at the arena bounds
  (on every axis; targets move in x and y).
* ``waypoints``: the route starts at ``position`` and visits ``points`` in order at ``speed``
  (piecewise linear). With ``loop`` it then returns to ``position`` and starts again; without,
  it stops at the last point. A first point equal to ``position`` is dropped.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numba import njit

if TYPE_CHECKING:
    from toolkit.scenario import Scenario

STATIC = 0
CONSTANT_VELOCITY = 1
WAYPOINTS = 2


@dataclass(frozen=True, eq=False)
class TargetSet:
    """All M targets of a scenario as arrays.

    ``route`` is padded to the longest route; rows past ``route_len`` repeat the last point.
    ``route_cum[j, k]`` is the path length from the route start to point k, with the closing
    leg back to the start at index ``route_len[j]`` for looping routes.
    """

    ids: tuple[str, ...]
    initial: np.ndarray  #: (M,3) position at t = 0, m
    value: np.ndarray  #: (M,) numeric value
    high: np.ndarray  #: (M,) bool, True for the high-value class
    required_uavs: np.ndarray  #: (M,) int, UAVs an assignment must send
    threat_radius: np.ndarray  #: (M,) horizontal threat-zone radius, m
    report_sigma: np.ndarray  #: (M,) report standard deviation per horizontal axis, m
    report_given: np.ndarray  #: (M,) bool, a fixed report position is given
    report_pos: np.ndarray  #: (M,3) given report positions (NaN where drawn), m
    kind: np.ndarray  #: (M,) int: STATIC, CONSTANT_VELOCITY or WAYPOINTS
    velocity: np.ndarray  #: (M,3) constant velocity, m/s (zero otherwise)
    route: np.ndarray  #: (M,W,3) waypoint routes (start included), m
    route_len: np.ndarray  #: (M,) number of route points
    route_cum: np.ndarray  #: (M,W+1) cumulative route length, m
    speed: np.ndarray  #: (M,) waypoint speed, m/s
    loop: np.ndarray  #: (M,) bool, waypoint route loops
    bounds: np.ndarray  #: (3,2) arena bounds used for reflection and report clipping

    @property
    def n(self) -> int:
        """Number of targets M."""
        return len(self.ids)

    @classmethod
    def from_arrays(
        cls,
        positions: np.ndarray,
        bounds: np.ndarray,
        *,
        ids: Sequence[str] | None = None,
        value: np.ndarray | None = None,
        high: np.ndarray | None = None,
        required_uavs: np.ndarray | None = None,
        threat_radius: np.ndarray | None = None,
        report_sigma: np.ndarray | None = None,
        report_pos: Sequence[Sequence[float] | None] | None = None,
        velocity: Sequence[Sequence[float] | None] | None = None,
        waypoints: Sequence[Sequence[Sequence[float]] | None] | None = None,
        speed: Sequence[float] | None = None,
        loop: Sequence[bool] | None = None,
    ) -> TargetSet:
        """Build a target set from arrays; per-target ``None`` entries mean "not this kind".

        A target with a ``velocity`` moves at constant velocity, one with ``waypoints``
        follows them at ``speed[j]`` (looping when ``loop[j]``); the others are static.
        Defaults: value 1, low class, 1 UAV, no threat zone, sigma 0, reports drawn.
        """
        pos = np.asarray(positions, dtype=np.float64).reshape(-1, 3)
        m = len(pos)
        vel_in = list(velocity) if velocity is not None else [None] * m
        wp_in = list(waypoints) if waypoints is not None else [None] * m
        rep_in = list(report_pos) if report_pos is not None else [None] * m
        spd = np.asarray(speed if speed is not None else [0.0] * m, dtype=np.float64)
        lp = np.asarray(loop if loop is not None else [False] * m, dtype=bool)

        kind = np.zeros(m, dtype=np.int64)
        vel = np.zeros((m, 3))
        routes: list[np.ndarray] = []
        for j in range(m):
            route = pos[j : j + 1]
            if wp_in[j] is not None:
                kind[j] = WAYPOINTS
                pts = np.asarray(wp_in[j], dtype=np.float64).reshape(-1, 3)
                if len(pts) and np.allclose(pts[0], pos[j]):
                    pts = pts[1:]
                route = np.vstack([pos[j : j + 1], pts])
            elif vel_in[j] is not None:
                kind[j] = CONSTANT_VELOCITY
                vel[j] = np.asarray(vel_in[j], dtype=np.float64)
            routes.append(route)
        width = max([len(r) for r in routes], default=1)
        route_arr = np.zeros((m, width, 3))
        route_len = np.zeros(m, dtype=np.int64)
        route_cum = np.zeros((m, width + 1))
        for j, r in enumerate(routes):
            n = len(r)
            route_arr[j, :n] = r
            route_arr[j, n:] = r[-1]
            route_len[j] = n
            seg = np.linalg.norm(np.diff(np.vstack([r, r[:1]]), axis=0), axis=1)
            route_cum[j, 1 : n + 1] = np.cumsum(seg)
            route_cum[j, n + 1 :] = route_cum[j, n]

        given = np.array([r is not None for r in rep_in], dtype=bool)
        rep = np.full((m, 3), np.nan)
        for j, r in enumerate(rep_in):
            if r is not None:
                rep[j] = np.asarray(r, dtype=np.float64)

        def arr(x: object, default: float, dtype: type) -> np.ndarray:
            return np.asarray(x if x is not None else [default] * m, dtype=dtype).reshape(m)

        return cls(
            ids=tuple(ids) if ids is not None else tuple(f"t{j}" for j in range(m)),
            initial=pos.copy(),
            value=arr(value, 1.0, np.float64),
            high=arr(high, False, bool),
            required_uavs=arr(required_uavs, 1, np.int64),
            threat_radius=arr(threat_radius, 0.0, np.float64),
            report_sigma=arr(report_sigma, 0.0, np.float64),
            report_given=given,
            report_pos=rep,
            kind=kind,
            velocity=vel,
            route=route_arr,
            route_len=route_len,
            route_cum=route_cum,
            speed=spd.reshape(m),
            loop=lp.reshape(m),
            bounds=np.asarray(bounds, dtype=np.float64).reshape(3, 2).copy(),
        )

    @classmethod
    def from_scenario(cls, scenario: Scenario) -> TargetSet:
        """Build the target set of a validated scenario."""
        ts = scenario.targets
        velocity: list[Sequence[float] | None] = []
        waypoints: list[Sequence[Sequence[float]] | None] = []
        speed: list[float] = []
        loop: list[bool] = []
        for t in ts:
            kind = t.motion.type
            velocity.append(list(t.motion.velocity) if kind == "constant_velocity" else None)
            is_wp = kind == "waypoints"
            waypoints.append([list(p) for p in t.motion.points] if is_wp else None)
            speed.append(float(t.motion.speed) if is_wp else 0.0)
            loop.append(bool(t.motion.loop) if is_wp else False)
        arena = scenario.arena
        return cls.from_arrays(
            np.array([t.position for t in ts], dtype=np.float64).reshape(-1, 3),
            np.array([arena.x, arena.y, arena.z], dtype=np.float64),
            ids=[t.id for t in ts],
            value=np.array([t.value for t in ts]),
            high=np.array([t.value_class == "high" for t in ts]),
            required_uavs=np.array([t.required_uavs for t in ts]),
            threat_radius=np.array([t.threat_radius for t in ts]),
            report_sigma=np.array([t.report.sigma for t in ts]),
            report_pos=[None if t.report.position is None else list(t.report.position)
                        for t in ts],
            velocity=velocity,
            waypoints=waypoints,
            speed=speed,
            loop=loop,
        )

    def state_at(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """Positions (M,3) and velocities (M,3) of every target at time ``t`` (s)."""
        pos = np.empty((self.n, 3))
        vel = np.empty((self.n, 3))
        _motion_kernel(self.kind, self.initial, self.velocity, self.route, self.route_len,
                       self.route_cum, self.speed, self.loop, self.bounds, float(t), pos, vel)
        return pos, vel

    def positions_at(self, t: float) -> np.ndarray:
        """Positions (M,3) at time ``t`` (s)."""
        return self.state_at(t)[0]

    def positions_at_times(self, times: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
        """Positions (B,M,3) at each copy's own time ``times`` (B,) (s), written into ``out``
        when given; row b equals ``positions_at(times[b])`` bit for bit."""
        times = np.asarray(times, dtype=np.float64).reshape(-1)
        if out is None:
            out = np.empty((len(times), self.n, 3))
        _motion_batch(self.kind, self.initial, self.velocity, self.route, self.route_len,
                      self.route_cum, self.speed, self.loop, self.bounds, times, out)
        return out

    def velocities_at(self, t: float) -> np.ndarray:
        """Velocities (M,3) at time ``t`` (s); at a waypoint, the velocity of the next leg."""
        return self.state_at(t)[1]

    def draw_reports(self, rng: np.random.Generator) -> np.ndarray:
        """Reported target positions (M,3) for one episode copy.

        A given report position is used as is; otherwise the report is the true initial
        position plus N(0, sigma²) noise on x and y, clipped to the arena. Normal draws are
        taken for every target, so one target's settings do not shift the others' draws.
        """
        noise = rng.standard_normal((self.n, 2))
        rep = self.initial.copy()
        rep[:, :2] += self.report_sigma[:, None] * noise
        rep[:, 0] = np.clip(rep[:, 0], self.bounds[0, 0], self.bounds[0, 1])
        rep[:, 1] = np.clip(rep[:, 1], self.bounds[1, 0], self.bounds[1, 1])
        rep[self.report_given] = self.report_pos[self.report_given]
        return rep

    def draw_reports_batch(self, rngs: Sequence[np.random.Generator]) -> np.ndarray:
        """Reports (B,M,3) for B copies, one generator per copy."""
        return np.stack([self.draw_reports(r) for r in rngs]) if rngs else np.zeros((0, self.n, 3))


def target_positions(targets: TargetSet, t: float) -> np.ndarray:
    """Positions (M,3) of ``targets`` at time ``t`` (s)."""
    return targets.positions_at(t)


def draw_reports(targets: TargetSet, rng: np.random.Generator) -> np.ndarray:
    """Reported positions (M,3) of ``targets`` drawn with ``rng``."""
    return targets.draw_reports(rng)


@njit(cache=True)
def reflect(p0: float, v: float, t: float, lo: float, hi: float) -> tuple[float, float]:
    """Position and velocity of a point moving at ``v`` from ``p0`` between walls lo, hi."""
    width = hi - lo
    if width <= 0.0 or v == 0.0:
        return p0 + v * t, v
    u = (p0 - lo + v * t) % (2.0 * width)
    if u <= width:
        return lo + u, v
    return lo + 2.0 * width - u, -v


@njit(cache=True)
def _route_point(route: np.ndarray, n: int, cum: np.ndarray, s: float, speed: float,
                 pos: np.ndarray, vel: np.ndarray) -> None:
    """Point at arc length ``s`` along a closed route of ``n`` points; writes pos and vel."""
    k = 0
    while k < n - 1 and cum[k + 1] <= s:
        k += 1
    a = route[k]
    b = route[(k + 1) % n]
    seg = cum[k + 1] - cum[k]
    f = (s - cum[k]) / seg if seg > 0.0 else 0.0
    for d in range(3):
        pos[d] = a[d] + f * (b[d] - a[d])
        vel[d] = speed * (b[d] - a[d]) / seg if seg > 0.0 else 0.0


@njit(cache=True)
def _motion_kernel(kind: np.ndarray, initial: np.ndarray, velocity: np.ndarray,
                   route: np.ndarray, route_len: np.ndarray, route_cum: np.ndarray,
                   speed: np.ndarray, loop: np.ndarray, bounds: np.ndarray, t: float,
                   pos: np.ndarray, vel: np.ndarray) -> None:
    for j in range(kind.shape[0]):
        if kind[j] == CONSTANT_VELOCITY:
            for d in range(3):
                pos[j, d], vel[j, d] = reflect(initial[j, d], velocity[j, d], t,
                                               bounds[d, 0], bounds[d, 1])
            continue
        n = route_len[j]
        if kind[j] == STATIC or n < 2 or speed[j] <= 0.0:
            pos[j] = initial[j]
            vel[j] = 0.0
            continue
        s = speed[j] * t
        if loop[j]:
            total = route_cum[j, n]
            s = s % total if total > 0.0 else 0.0
            _route_point(route[j], n, route_cum[j], s, speed[j], pos[j], vel[j])
        elif s >= route_cum[j, n - 1]:
            pos[j] = route[j, n - 1]
            vel[j] = 0.0
        else:
            # An open route never reaches the closing leg (index n-1 → 0).
            _route_point(route[j], n, route_cum[j], s, speed[j], pos[j], vel[j])


@njit(cache=True)
def _motion_batch(kind: np.ndarray, initial: np.ndarray, velocity: np.ndarray,
                  route: np.ndarray, route_len: np.ndarray, route_cum: np.ndarray,
                  speed: np.ndarray, loop: np.ndarray, bounds: np.ndarray, times: np.ndarray,
                  pos: np.ndarray) -> None:
    vel = np.empty((kind.shape[0], 3))
    for b in range(times.shape[0]):
        _motion_kernel(kind, initial, velocity, route, route_len, route_cum, speed, loop,
                       bounds, times[b], pos[b], vel)
