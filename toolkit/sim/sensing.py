"""Sensing errors (``disturbances.sensing``): what the team is told differs from the truth.

- State estimates: at every decision step each UAV's position, velocity and attitude
  estimate is the truth plus Gaussian noise (independent per axis and step; attitude noise
  on roll, pitch and yaw). The shared flight controller flies on the true state (an
  autopilot's own estimator); the methods see only the estimate.
- Range beams: each beam reading drops out (reads ``max_range``) with ``range_dropout``; the
  reading noise stays ``uavs.range_sensors.noise_std``.
- Camera: a target in view is reported with ``detection_probability`` per sensor period and
  UAV; only a reported sighting detects it (the metrics' detections are these true reports).
  False detections come at ``false_detection_rate`` per alive UAV per flight second: each
  names a target drawn uniformly and reports the point on the ground under the UAV. The team
  then believes that target detected there (if it did not already) and last seen there; the
  metrics never count it.

Every draw comes from the episode seed's ``sensing`` stream (``toolkit.sim.disturb.stream``).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numba as nb
import numpy as np

from toolkit.scenario import Scenario
from toolkit.sim.disturb import DRAW_PERIODS, stream

__all__ = ["Sensed", "Sensing"]


@nb.njit(cache=True)
def _estimate(pos, vel, quat, noise, stds, est_pos, est_vel, est_quat):
    """Estimates (B,N,·) = truth + stds * noise (B,N,9): position, velocity, then roll, pitch
    and yaw (ZYX, as ``toolkit.sim.quadrotor.quat_to_euler``) turned back into quaternions."""
    for b in range(pos.shape[0]):
        for i in range(pos.shape[1]):
            for a in range(3):
                est_pos[b, i, a] = pos[b, i, a] + stds[0] * noise[b, i, a]
                est_vel[b, i, a] = vel[b, i, a] + stds[1] * noise[b, i, 3 + a]
            w, x, y, z = quat[b, i, 0], quat[b, i, 1], quat[b, i, 2], quat[b, i, 3]
            roll = math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
            pitch = math.asin(min(max(2 * (w * y - z * x), -1.0), 1.0))
            yaw = math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
            roll += stds[2] * noise[b, i, 6]
            pitch += stds[2] * noise[b, i, 7]
            yaw += stds[2] * noise[b, i, 8]
            cr, sr = math.cos(roll / 2), math.sin(roll / 2)
            cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
            cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
            est_quat[b, i, 0] = cr * cp * cy + sr * sp * sy
            est_quat[b, i, 1] = sr * cp * cy - cr * sp * sy
            est_quat[b, i, 2] = cr * sp * cy + sr * cp * sy
            est_quat[b, i, 3] = cr * cp * sy - sr * sp * cy


@nb.njit(cache=True)
def _decision(ranges, max_range, dropout, beam_draws, noisy, pos, vel, quat, noise, stds,
              est_pos, est_vel, est_quat):
    """Range dropouts (a beam drops where ``beam_draws < dropout``), then the estimates."""
    if dropout > 0.0:
        for b in range(ranges.shape[0]):
            for i in range(ranges.shape[1]):
                for k in range(ranges.shape[2]):
                    if beam_draws[b, i, k] < dropout:
                        ranges[b, i, k] = max_range
    if noisy:
        _estimate(pos, vel, quat, noise, stds, est_pos, est_vel, est_quat)


@nb.njit(cache=True)
def _team_view(times, pos, alive, detected, detect_time, detect_pos, detected_by, in_view, seen_pos,
               p_false, draws, false_count, t_detected, t_detect_time, t_detect_pos,
               t_detected_by, t_seen_time, t_seen_pos):
    """Fold the true reports of this sensor period (copy b at its clock ``times[b]``) into the
    team's view, then fire the false detections: UAV i fires when
    ``draws[b, i, 0] < p_false`` and names target ``floor(draws[b, i, 1] * M)``."""
    nb_, nu, nm = detected_by.shape
    for b in range(nb_):
        t = times[b]
        for j in range(nm):
            if detected[b, j] and not t_detected[b, j]:
                t_detected[b, j] = True
                t_detect_time[b, j] = detect_time[b, j]
                for a in range(3):
                    t_detect_pos[b, j, a] = detect_pos[b, j, a]
            seen = False
            for i in range(nu):
                if detected_by[b, i, j]:
                    t_detected_by[b, i, j] = True
                if in_view[b, i, j]:
                    seen = True
            if seen:
                t_seen_time[b, j] = t
                for a in range(3):
                    t_seen_pos[b, j, a] = seen_pos[b, j, a]
        for i in range(nu):
            if not alive[b, i] or draws[b, i, 0] >= p_false:
                continue
            j = min(int(draws[b, i, 1] * nm), nm - 1)
            false_count[b, i] += 1
            t_seen_time[b, j] = t
            t_detected_by[b, i, j] = True
            where = (pos[b, i, 0], pos[b, i, 1], 0.0)
            for a in range(3):
                t_seen_pos[b, j, a] = where[a]
            if not t_detected[b, j]:
                t_detected[b, j] = True
                t_detect_time[b, j] = t
                for a in range(3):
                    t_detect_pos[b, j, a] = where[a]


@dataclass(frozen=True)
class Sensed:
    """What the team senses of every copy (arrays lead with B); the truth where exact."""

    pos: np.ndarray
    """(B,N,3) position estimates, m."""
    vel: np.ndarray
    """(B,N,3) velocity estimates, m/s."""
    quat: np.ndarray
    """(B,N,4) attitude estimates [w, x, y, z]."""
    detected: np.ndarray
    """(B,M) targets the team believes detected."""
    detect_time: np.ndarray
    """(B,M) time of the believed first detection, s (NaN before)."""
    detect_pos: np.ndarray
    """(B,M,3) where the team believes each target was at that detection, m."""
    detected_by: np.ndarray
    """(B,N,M) which UAV reported which target."""
    seen_time: np.ndarray
    """(B,M) time of the last reported sighting, s."""
    seen_pos: np.ndarray
    """(B,M,3) where the last sighting put it, m."""


class Sensing:
    """Sensing errors of B episode copies of one scenario."""

    def __init__(self, scenario: Scenario, sensor_dt: float) -> None:
        cfg = scenario.disturbances.sensing
        self.config = cfg
        self.noisy_state = scenario.disturbances.estimate_noise_on
        """Whether the state estimates carry noise."""
        self.misses = cfg.detection_probability < 1.0
        """Whether the camera misses targets in view."""
        self.false_on = cfg.false_detection_rate > 0.0
        """Whether the camera reports false detections."""
        self.dropout = float(cfg.range_dropout)
        self._false_p = -math.expm1(-cfg.false_detection_rate * sensor_dt)
        self._att_std = math.radians(cfg.attitude_std_deg)

    def reset(self, seeds: Sequence[int], n_uavs: int, n_targets: int) -> None:
        """Start every copy anew (one ``sensing`` stream per copy)."""
        B, N, M = len(seeds), n_uavs, n_targets
        self.n_copies = B
        self.rngs: list[np.random.Generator] = [stream(s, "sensing") for s in seeds]
        self.report = np.ones((B, N, M), dtype=np.bool_)
        self.false_count = np.zeros((B, N), dtype=np.int64)
        self.est_pos = np.zeros((B, N, 3))
        self.est_vel = np.zeros((B, N, 3))
        self.est_quat = np.zeros((B, N, 4))
        self.team_detected = np.zeros((B, M), dtype=np.bool_)
        self.team_detect_time = np.full((B, M), np.nan)
        self.team_detect_pos = np.full((B, M, 3), np.nan)
        self.team_detected_by = np.zeros((B, N, M), dtype=np.bool_)
        self.team_seen_time = np.full((B, M), np.nan)
        self.team_seen_pos = np.full((B, M, 3), np.nan)
        self._stds = np.array([self.config.position_std, self.config.velocity_std,
                               self._att_std])
        self._state_noise = np.zeros((DRAW_PERIODS, B, N, 9))
        self._beam_draws = np.zeros((DRAW_PERIODS, B, N, 0))
        self._d = np.full(B, DRAW_PERIODS, dtype=np.int64)  # draw at the first decision step
        self._report_draws = np.zeros((DRAW_PERIODS, B, N, M))
        self._false_draws = np.zeros((DRAW_PERIODS, B, N, 2))
        self._k = np.full(B, DRAW_PERIODS, dtype=np.int64)  # draw at the first sensor period
        self._period = np.zeros(B, dtype=np.int64)

    def restart(self, copies: np.ndarray, seeds: Sequence[int]) -> None:
        """Start copies ``copies`` anew with ``seeds`` (one each); the others fly on."""
        for b, s in zip(np.asarray(copies).tolist(), seeds, strict=True):
            self.rngs[b] = stream(s, "sensing")
            self._d[b] = DRAW_PERIODS
            self._k[b] = DRAW_PERIODS
        for arr, value in ((self.report, True), (self.false_count, 0), (self.est_pos, 0.0),
                           (self.est_vel, 0.0), (self.est_quat, 0.0),
                           (self.team_detected, False), (self.team_detect_time, np.nan),
                           (self.team_detect_pos, np.nan), (self.team_detected_by, False),
                           (self.team_seen_time, np.nan), (self.team_seen_pos, np.nan)):
            arr[copies] = value

    @staticmethod
    def _at(block: np.ndarray, j: np.ndarray, copies: np.ndarray | None) -> np.ndarray:
        """Each copy's slice of ``block`` (DRAW_PERIODS, B, ...) at its own index ``j`` (of
        copies ``copies``, else all): a view where every copy is at the same index."""
        if copies is None and (j == j[0]).all():
            return block[int(j[0])]
        return block[j, np.arange(block.shape[1]) if copies is None else copies]

    def _camera_draws(self, copies: np.ndarray | None) -> np.ndarray:
        """The index of this sensor period's camera draws of each copy (of ``copies``, else
        all), drawing a copy's next block (:data:`~toolkit.sim.disturb.DRAW_PERIODS` periods
        at once) when its last one is used up."""
        sel = np.arange(self.n_copies) if copies is None else copies
        for b in sel[self._k[sel] >= DRAW_PERIODS].tolist():
            rng = self.rngs[b]
            if self.misses:
                self._report_draws[:, b] = rng.random(self._report_draws[:, b].shape)
            if self.false_on:
                self._false_draws[:, b] = rng.random(self._false_draws[:, b].shape)
            self._k[b] = 0
        j = self._k[sel].copy()
        self._k[sel] += 1
        return j

    # ------------------------------------------------------------------ camera
    def draw_reports(self, copies: np.ndarray | None = None) -> np.ndarray:
        """(B,N,M) which UAV would report which target in view at this sensor period (of
        copies ``copies`` (b,), else of all)."""
        if self.misses or self.false_on:
            j = self._camera_draws(copies)
            if copies is None:
                self._period[:] = j
            else:
                self._period[copies] = j
        if self.misses:
            draws = self._at(self._report_draws, self._period if copies is None
                             else self._period[copies], copies)
            p = self.config.detection_probability
            if copies is None:
                np.less(draws, p, out=self.report)
            else:
                self.report[copies] = draws < p
        return self.report if copies is None else self.report[copies]

    def after_camera(self, times: np.ndarray, pos: np.ndarray, alive: np.ndarray,
                     camera: dict[str, np.ndarray], copies: np.ndarray | None = None) -> None:
        """Fold this sensor period's true reports into the team's view, then add the false
        detections, for every copy or copies ``copies``: ``times`` (b,), ``pos`` (b,N,3),
        ``alive`` (b,N) and ``camera`` (the ``detected``, ``detect_time``, ``detect_pos``,
        ``detected_by``, ``in_view`` and ``seen_pos`` after the camera update) of those
        copies."""
        if not self.false_on:
            return
        draws = self._at(self._false_draws, self._period if copies is None
                         else self._period[copies], copies)
        names = ("false_count", "team_detected", "team_detect_time", "team_detect_pos",
                 "team_detected_by", "team_seen_time", "team_seen_pos")
        sel: slice | np.ndarray = slice(None) if copies is None else copies
        team = [getattr(self, name)[sel] for name in names]
        _team_view(times, pos, alive, camera["detected"], camera["detect_time"],
                   camera["detect_pos"], camera["detected_by"], camera["in_view"],
                   camera["seen_pos"], self._false_p, draws, *team)
        if copies is not None:
            for name, arr in zip(names, team, strict=True):
                getattr(self, name)[copies] = arr

    # ------------------------------------------------------------------ ranges, estimates
    def read(self, ranges: np.ndarray, max_range: float, pos: np.ndarray, vel: np.ndarray,
             quat: np.ndarray, copies: np.ndarray | None = None) -> None:
        """End of a decision step of every copy (or of copies ``copies``; the arrays are
        theirs): drop range beams of ``ranges`` (b,N,K) out (to ``max_range``, in place) and
        draw the state estimates from the true states (b,N,·). The draws come in blocks of
        :data:`~toolkit.sim.disturb.DRAW_PERIODS` steps per copy."""
        if self.dropout <= 0.0 and not self.noisy_state:
            return
        if self._beam_draws.shape[-1] != ranges.shape[-1]:
            self._beam_draws = np.zeros((*self._beam_draws.shape[:3], ranges.shape[-1]))
        sel = np.arange(self.n_copies) if copies is None else copies
        for b in sel[self._d[sel] >= DRAW_PERIODS].tolist():
            rng = self.rngs[b]
            if self.dropout > 0.0:
                self._beam_draws[:, b] = rng.random(self._beam_draws[:, b].shape)
            if self.noisy_state:
                self._state_noise[:, b] = rng.standard_normal(self._state_noise[:, b].shape)
            self._d[b] = 0
        d = self._d[sel].copy()
        self._d[sel] += 1
        part: slice | np.ndarray = slice(None) if copies is None else copies
        est = [self.est_pos[part], self.est_vel[part], self.est_quat[part]]
        _decision(ranges, max_range, self.dropout, self._at(self._beam_draws, d, copies),
                  self.noisy_state, pos, vel, quat, self._at(self._state_noise, d, copies),
                  self._stds, *est)
        if copies is not None:
            self.est_pos[copies], self.est_vel[copies], self.est_quat[copies] = est

    def sensed(self, sim: object) -> Sensed:
        """The team's view of every copy of ``sim`` (a BatchSimulation)."""
        noisy, false = self.noisy_state, self.false_on
        return Sensed(
            pos=self.est_pos if noisy else sim.pos,
            vel=self.est_vel if noisy else sim.vel,
            quat=self.est_quat if noisy else sim.quat,
            detected=self.team_detected if false else sim.detected,
            detect_time=self.team_detect_time if false else sim.detect_time,
            detect_pos=self.team_detect_pos if false else sim.detect_pos,
            detected_by=self.team_detected_by if false else sim.detected_by,
            seen_time=self.team_seen_time if false else sim.seen_time,
            seen_pos=self.team_seen_pos if false else sim.seen_pos,
        )
