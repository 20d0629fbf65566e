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

import numpy as np

from toolkit.scenario import Scenario
from toolkit.sim.disturb import stream
from toolkit.sim.quadrotor import quat_from_euler, quat_to_euler

__all__ = ["Sensed", "Sensing"]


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

    # ------------------------------------------------------------------ camera
    def draw_reports(self) -> np.ndarray:
        """(B,N,M) which UAV would report which target in view at this sensor period."""
        if self.misses:
            p = self.config.detection_probability
            for b, rng in enumerate(self.rngs):
                self.report[b] = rng.random(self.report.shape[1:]) < p
        return self.report

    def after_camera(self, sim: object, t: float) -> None:
        """Fold this sensor period's true reports into the team's view, then add the false
        detections (``sim`` is the BatchSimulation, read after its camera update)."""
        if not self.false_on:
            return
        new = sim.detected & ~self.team_detected
        self.team_detected |= new
        self.team_detect_time[new] = sim.detect_time[new]
        self.team_detect_pos[new] = sim.detect_pos[new]
        self.team_detected_by |= sim.detected_by
        seen = sim.in_view.any(axis=1)
        self.team_seen_time[seen] = t
        self.team_seen_pos[seen] = sim.seen_pos[seen]
        M = self.team_detected.shape[1]
        for b, rng in enumerate(self.rngs):
            fire = (rng.random(sim.alive.shape[1]) < self._false_p) & sim.alive[b]
            for i in np.nonzero(fire)[0]:
                j = int(rng.integers(M))
                where = np.array([sim.pos[b, i, 0], sim.pos[b, i, 1], 0.0])
                self.false_count[b, i] += 1
                self.team_seen_time[b, j] = t
                self.team_seen_pos[b, j] = where
                self.team_detected_by[b, i, j] = True
                if not self.team_detected[b, j]:
                    self.team_detected[b, j] = True
                    self.team_detect_time[b, j] = t
                    self.team_detect_pos[b, j] = where

    # ------------------------------------------------------------------ ranges, estimates
    def drop_ranges(self, ranges: np.ndarray, max_range: float) -> None:
        """Set dropped-out beams of ``ranges`` (B,N,K) to ``max_range``, in place."""
        if self.dropout <= 0.0:
            return
        for b, rng in enumerate(self.rngs):
            ranges[b][rng.random(ranges.shape[1:]) < self.dropout] = max_range

    def estimate(self, pos: np.ndarray, vel: np.ndarray, quat: np.ndarray) -> None:
        """Draw this decision step's state estimates from the true states (B,N,·)."""
        if not self.noisy_state:
            return
        cfg = self.config
        for b, rng in enumerate(self.rngs):
            n = pos.shape[1]
            self.est_pos[b] = pos[b] + cfg.position_std * rng.standard_normal((n, 3))
            self.est_vel[b] = vel[b] + cfg.velocity_std * rng.standard_normal((n, 3))
            euler = quat_to_euler(quat[b]) + self._att_std * rng.standard_normal((n, 3))
            self.est_quat[b] = quat_from_euler(euler)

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
