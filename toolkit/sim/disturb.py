"""The scenario's ``disturbances`` acting on B episode copies: wind, rotor aerodynamics,
actuation and failures (the sensing errors are in ``toolkit.sim.sensing``).

It fills the two disturbance rows of every UAV that ``toolkit.sim.quadrotor.physics_step``
reads: per physics step the air velocity (mean wind plus Dryden gusts, ``toolkit.sim.dryden``)
and the rotor thrust gains (efficiency losses times ``1 + noise_std n``, n standard normal),
and held over a sensor period the downwash force (``toolkit.sim.downwash``) and the
ground-effect radius. It also says when each UAV fails.

Random streams: each part draws from its own generator of the episode seed
(:func:`stream`), never from the simulation's, so one seed fixes every gust, motor sample and
failure, and switching a part on changes no other draw. Noise is drawn in blocks of sensor
periods per copy, in the order of the sensor periods and physics steps it feeds.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numba as nb
import numpy as np

from toolkit.scenario import Scenario
from toolkit.sim import downwash, dryden
from toolkit.sim.downwash import downwash_forces
from toolkit.sim.dryden import N_GUST_STATES, DrydenFilter, dryden_advance
from toolkit.sim.exogenous import (
    D_FORCE,
    D_GROUND_MIN_HEIGHT,
    D_GROUND_RADIUS,
    HELD_DIST_LAYOUT,
    STEP_DIST_LAYOUT,
)
from toolkit.sim.jitcache import cache_depends_on
from toolkit.sim.quadrotor import QuadrotorParams

__all__ = ["STREAMS", "Disturbances", "fill_air", "stream"]

STREAMS = {"wind": 1, "motors": 2, "faults": 3, "sensing": 4}
"""The spawn key of each part's random stream under the episode seed."""
DRAW_PERIODS = 20
"""Sensor periods whose noise is drawn at once (fewer generator calls; the numbers a copy
gets do not depend on it being a multiple of anything)."""


def stream(seed: int, part: str) -> np.random.Generator:
    """The generator of one disturbance part (a key of :data:`STREAMS`) for an episode seed."""
    return np.random.default_rng(np.random.SeedSequence(int(seed), spawn_key=(STREAMS[part],)))


@nb.njit(cache=True)
def fill_air(air, gusts, axes, eff, motor_noise):
    """Write the per-step rows ``air`` (P, S, 7): wind = mean + gusts turned from the wind axes
    (u along heading ``(cos_h, sin_h)``, v across it, w up) and thrust gains
    ``eff * max(0, 1 + motor_std * noise)``. ``axes`` = (mean x, y, z, cos_h, sin_h,
    motor_std); gusts (P, S, 3), eff (P, 4), motor_noise (P, S, 4)."""
    mean = axes[:3]
    cos_h = axes[3]
    sin_h = axes[4]
    motor_std = axes[5]
    for i in range(air.shape[0]):
        for k in range(air.shape[1]):
            gu = gusts[i, k, 0]
            gv = gusts[i, k, 1]
            air[i, k, 0] = mean[0] + cos_h * gu - sin_h * gv
            air[i, k, 1] = mean[1] + sin_h * gu + cos_h * gv
            air[i, k, 2] = mean[2] + gusts[i, k, 2]
            for m in range(4):
                air[i, k, 3 + m] = eff[i, m] * max(0.0, 1.0 + motor_std * motor_noise[i, k, m])


@nb.njit(cache=True)
def _period_rows(n_uavs, period, turbulent, phi, gain, out, gust_state, wind_noise, gusts, fill,
                 air, axes, eff, motor_noise, wake_on, pos, alive, wake, force):
    """One sensor period's rows in one call: gusts, then ``air``, then the downwash force.

    Copy b reads its noise at its own index ``period[b]`` of the blocks ``wind_noise`` and
    ``motor_noise`` (DRAW_PERIODS, P, S, ·), which then moves on by one.
    """
    for b in range(period.shape[0]):
        k = period[b]
        rows = slice(b * n_uavs, (b + 1) * n_uavs)
        if turbulent:
            dryden_advance(gust_state[rows], phi, gain, out, wind_noise[k, rows], gusts[rows])
        if fill:
            fill_air(air[rows], gusts[rows], axes, eff[rows], motor_noise[k, rows])
        period[b] = k + 1
    if wake_on:
        downwash_forces(pos, alive, wake[0], wake[1], wake[2], wake[3], wake[4], force)


# The kernel compiles in the gust filter and the wake model of these modules.
cache_depends_on(_period_rows, dryden.__file__, downwash.__file__)


class Disturbances:
    """Wind, ground effect, downwash, motor noise and efficiency, failures for B copies."""

    def __init__(self, scenario: Scenario, params: QuadrotorParams, physics_dt: float,
                 steps_per_sensor: int) -> None:
        cfg = scenario.disturbances
        self.config = cfg
        self.n_uavs = scenario.n_uavs
        self.steps = int(steps_per_sensor)
        self.active = cfg.physics_on
        """Whether anything acts on the rigid bodies (else the kernels get calm rows)."""
        wind = cfg.wind
        self.mean = np.asarray(wind.mean, dtype=np.float64)
        heading = math.atan2(self.mean[1], self.mean[0]) if np.any(self.mean[:2]) else 0.0
        self.cos_h, self.sin_h = math.cos(heading), math.sin(heading)
        self.turbulent = wind.turbulence.enabled
        self.filter: DrydenFilter | None = None
        if self.turbulent:
            t = wind.turbulence
            w20 = t.w20 if t.w20 is not None else float(np.hypot(*self.mean[:2]))
            altitude = t.altitude if t.altitude is not None else scenario.uavs.cruise_altitude
            airspeed = t.airspeed if t.airspeed is not None else scenario.uavs.cruise_speed
            self.filter = DrydenFilter.cached(altitude, w20, airspeed, physics_dt)
        self.faults_on = cfg.faults_on
        """Whether any UAV can fail."""
        self.motor_std = float(cfg.motors.noise_std)
        self._per_step = self.turbulent or self.motor_std > 0.0
        self._wind_axes = np.array([*self.mean, self.cos_h, self.sin_h, self.motor_std])
        f = self.filter
        self._filter_arrays = ((f.phi, f.gain, f.out) if f is not None else
                               (np.zeros((1, 1)), np.zeros((1, 1)), np.zeros((1, 1))))
        dw = cfg.downwash
        self._wake_on = dw.enabled
        self._wake = np.array([0.5 * params.propeller_diameter, dw.k1, dw.k2, dw.k3,
                               dw.max_horizontal])
        self.prop_radius = 0.5 * params.propeller_diameter
        self._efficiency = sorted(cfg.motors.efficiency, key=lambda e: e.from_s)
        self._scheduled = cfg.faults.scheduled
        self._rate = float(cfg.faults.rate_per_s)

    # ------------------------------------------------------------------ reset
    def reset(self, seeds: Sequence[int]) -> None:
        """Start every copy anew: streams, gust filters from their stationary law, failure
        times."""
        B, N = len(seeds), self.n_uavs
        P = B * N
        self.n_copies = B
        self._wind_rngs: list[np.random.Generator] = [stream(s, "wind") for s in seeds]
        self._motor_rngs: list[np.random.Generator] = [stream(s, "motors") for s in seeds]
        s_len = self.steps if self._per_step else 1
        self.air = np.zeros((P, s_len, STEP_DIST_LAYOUT.size))
        self.held = np.zeros((P, HELD_DIST_LAYOUT.size))
        if self.config.ground_effect.enabled:
            self.held[:, D_GROUND_RADIUS] = self.prop_radius
            self.held[:, D_GROUND_MIN_HEIGHT] = (
                self.config.ground_effect.min_height_ratio * self.prop_radius)
        self._held_view = self.held.reshape(B, N, -1)[:, :, D_FORCE:]
        self._gusts = np.zeros((P, s_len, 3))
        self._motor_noise = np.zeros((DRAW_PERIODS, P, s_len, 4))
        self._wind_noise = np.zeros((DRAW_PERIODS, P, s_len, N_GUST_STATES))
        self._gust_state = np.zeros((P, N_GUST_STATES))
        self.eff = np.ones((P, 4))
        self._eff_next = np.zeros(B, dtype=np.int64)
        self._eff_due = np.full(B, -math.inf)
        self._period = np.full(B, DRAW_PERIODS, dtype=np.int64)
        self.fail_time = np.full((B, N), np.inf)
        self._fail_due = np.full(B, np.inf)
        self.restart(np.arange(B), seeds)

    def restart(self, copies: np.ndarray, seeds: Sequence[int]) -> None:
        """Start copies ``copies`` anew with ``seeds`` (one each); the others fly on, each
        copy's streams, gust filters, efficiency schedule and failure times its own."""
        N = self.n_uavs
        for b, s in zip(np.asarray(copies).tolist(), seeds, strict=True):
            rows = slice(b * N, (b + 1) * N)
            self._wind_rngs[b] = stream(s, "wind")
            self._motor_rngs[b] = stream(s, "motors")
            self._gusts[rows] = 0.0
            self._gust_state[rows] = 0.0
            if self.filter is not None:
                z = self._wind_rngs[b].standard_normal((N, N_GUST_STATES))
                self._gust_state[rows] = z @ self.filter.start.T
            self.eff[rows] = 1.0
            self._eff_next[b] = 0
            self._eff_due[b] = -math.inf
            self._period[b] = DRAW_PERIODS  # draw at the copy's first period
            self._draw_in = 0
            self.fail_time[b] = np.inf
            for f in self._scheduled:
                self.fail_time[b, f.uav] = min(self.fail_time[b, f.uav], f.at_s)
            if self._rate > 0.0:
                drawn = stream(s, "faults").exponential(1.0 / self._rate, size=N)
                self.fail_time[b] = np.minimum(self.fail_time[b], drawn)
            self._fail_due[b] = float(self.fail_time[b].min())
            if self.active:
                self._update_efficiency(b, 0.0)
        self._eff_soonest = float(self._eff_due.min())
        self._fail_soonest = float(self._fail_due.min())
        if self.active:
            # the gusts of a copy with turbulence and the motor noise are rewritten at every
            # period; without them these rows are the copies' whole wind and gains
            fill_air(self.air, self._gusts, self._wind_axes, self.eff, self._motor_noise[0])

    # ------------------------------------------------------------------ stepping
    def _draw(self, copies: np.ndarray) -> None:
        """Draw the noise of the next :data:`DRAW_PERIODS` sensor periods of copies
        ``copies`` (each copy's stream yields the same numbers whatever the batch)."""
        N, S, K = self.n_uavs, self._gusts.shape[1], DRAW_PERIODS
        for b in copies.tolist():
            rows = slice(b * N, (b + 1) * N)
            if self.filter is not None:
                noise = self._wind_rngs[b].standard_normal((K, N, S, N_GUST_STATES))
                self._wind_noise[:, rows] = noise
            if self.motor_std > 0.0:
                self._motor_noise[:, rows] = self._motor_rngs[b].standard_normal((K, N, S, 4))

    def _update_efficiency(self, b: int, t: float) -> None:
        """Apply the efficiency losses of copy ``b`` that start by its time ``t``."""
        eff = self._efficiency
        n = int(self._eff_next[b])
        while n < len(eff) and eff[n].from_s <= t:
            e = eff[n]
            motors = slice(None) if e.motor is None else e.motor
            self.eff[b * self.n_uavs + e.uav, motors] *= e.factor
            n += 1
        self._eff_next[b] = n
        self._eff_due[b] = eff[n].from_s if n < len(eff) else math.inf

    def period(self, times: np.ndarray | float, pos: np.ndarray,
               alive: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The rows ``(air, held)`` for the sensor period starting at each copy's clock
        ``times`` (B,) s (one float: every copy's), given the positions (B, N, 3) and alive
        flags (B, N) at its start."""
        if not isinstance(times, np.ndarray):
            times = np.full(self.n_copies, float(times))
        # this runs every sensor period: the cheap scalar tests keep numpy calls off the
        # common path (no draw due, no efficiency change)
        if self._draw_in <= 0:
            due = np.flatnonzero(self._period >= DRAW_PERIODS)
            self._draw(due)
            self._period[due] = 0
            # every copy moves on one period per call: the fullest block runs out first
            self._draw_in = DRAW_PERIODS - int(self._period.max())
        self._draw_in -= 1
        changed = False
        if self._eff_soonest < math.inf and self._eff_soonest <= np.maximum.reduce(times):
            for b in np.flatnonzero(times >= self._eff_due).tolist():
                self._update_efficiency(b, float(times[b]))
                changed = True
            self._eff_soonest = float(self._eff_due.min())
        f = self._filter_arrays
        _period_rows(self.n_uavs, self._period, self.filter is not None, f[0], f[1], f[2],
                     self._gust_state, self._wind_noise, self._gusts,
                     self._per_step or changed, self.air, self._wind_axes, self.eff,
                     self._motor_noise, self._wake_on, pos, alive, self._wake, self._held_view)
        return self.air, self.held

    @property
    def next_failure(self) -> float:
        """The earliest failure time (s) still to come in any copy (inf where none)."""
        return self._fail_soonest

    def failing(self, times: np.ndarray, alive: np.ndarray,
                rows: np.ndarray | None = None) -> np.ndarray | None:
        """(B, N) the alive UAVs (of copies ``rows``, else all) whose failure time has come
        by their copy's clock ``times`` (B,) s; None where none has."""
        t = times + 1e-9
        check = t >= self._fail_due
        if rows is not None:
            mask = np.zeros_like(check)
            mask[rows] = True
            check &= mask
        if not check.any():
            return None
        due = (self.fail_time <= t[:, None]) & check[:, None]
        for b in np.flatnonzero(check).tolist():
            later = self.fail_time[b][self.fail_time[b] > t[b]]
            self._fail_due[b] = float(later.min()) if later.size else math.inf
        self._fail_soonest = float(self._fail_due.min())
        return alive & due
