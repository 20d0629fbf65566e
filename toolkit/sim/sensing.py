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
def _team_view(t, pos, alive, detected, detect_time, detect_pos, detected_by, in_view, seen_pos,
               p_false, draws, false_count, t_detected, t_detect_time, t_detect_pos,
               t_detected_by, t_seen_time, t_seen_pos):
    """Fold the true reports of this sensor period into the team's view, then fire the false
    detections: UAV i fires when ``draws[b, i, 0] < p_false`` and names target
    ``floor(draws[b, i, 1] * M)``."""
    nb_, nu, nm = detected_by.shape
    for b in range(nb_):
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
        self.rngs = [stream(s, "sensing") for s in seeds]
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
        self._d = DRAW_PERIODS  # draw at the first decision step
        self._report_draws = np.zeros((DRAW_PERIODS, B, N, M))
        self._false_draws = np.zeros((DRAW_PERIODS, B, N, 2))
        self._k = DRAW_PERIODS  # draw at the first sensor period

    def _camera_draws(self) -> int:
        """The index of this sensor period's camera draws, drawing the next block (per copy,
        :data:`~toolkit.sim.disturb.DRAW_PERIODS` periods at once) when one is used up."""
        if self._k >= DRAW_PERIODS:
            for b, rng in enumerate(self.rngs):
                if self.misses:
                    self._report_draws[:, b] = rng.random(self._report_draws[:, b].shape)
                if self.false_on:
                    self._false_draws[:, b] = rng.random(self._false_draws[:, b].shape)
            self._k = 0
        self._k += 1
        return self._k - 1

    # ------------------------------------------------------------------ camera
    def draw_reports(self) -> np.ndarray:
        """(B,N,M) which UAV would report which target in view at this sensor period."""
        if self.misses or self.false_on:
            self._period = self._camera_draws()
        if self.misses:
            np.less(self._report_draws[self._period], self.config.detection_probability,
                    out=self.report)
        return self.report

    def after_camera(self, sim: object, t: float) -> None:
        """Fold this sensor period's true reports into the team's view, then add the false
        detections (``sim`` is the BatchSimulation, read after its camera update)."""
        if not self.false_on:
            return
        _team_view(t, sim.pos, sim.alive, sim.detected, sim.detect_time, sim.detect_pos,
                   sim.detected_by, sim.in_view, sim.seen_pos, self._false_p,
                   self._false_draws[self._period], self.false_count, self.team_detected,
                   self.team_detect_time, self.team_detect_pos, self.team_detected_by,
                   self.team_seen_time, self.team_seen_pos)

    # ------------------------------------------------------------------ ranges, estimates
    def read(self, ranges: np.ndarray, max_range: float, pos: np.ndarray, vel: np.ndarray,
             quat: np.ndarray) -> None:
        """End of a decision step: drop range beams of ``ranges`` (B,N,K) out (to
        ``max_range``, in place) and draw the state estimates from the true states (B,N,·).
        The draws come in blocks of :data:`~toolkit.sim.disturb.DRAW_PERIODS` steps per copy."""
        if self.dropout <= 0.0 and not self.noisy_state:
            return
        if self._d >= DRAW_PERIODS:
            if self._beam_draws.shape[-1] != ranges.shape[-1]:
                self._beam_draws = np.zeros((*self._beam_draws.shape[:3], ranges.shape[-1]))
            for b, rng in enumerate(self.rngs):
                if self.dropout > 0.0:
                    self._beam_draws[:, b] = rng.random(self._beam_draws[:, b].shape)
                if self.noisy_state:
                    self._state_noise[:, b] = rng.standard_normal(self._state_noise[:, b].shape)
            self._d = 0
        d = self._d
        self._d += 1
        _decision(ranges, max_range, self.dropout, self._beam_draws[d], self.noisy_state, pos,
                  vel, quat, self._state_noise[d], self._stds, self.est_pos, self.est_vel,
                  self.est_quat)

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
