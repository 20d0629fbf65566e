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
    """Estimates (N,·) of one copy = truth + stds * noise (N,9): position, velocity, then roll,
    pitch and yaw (ZYX, as ``toolkit.sim.quadrotor.quat_to_euler``) turned back into
    quaternions."""
    for i in range(pos.shape[0]):
        for a in range(3):
            est_pos[i, a] = pos[i, a] + stds[0] * noise[i, a]
            est_vel[i, a] = vel[i, a] + stds[1] * noise[i, 3 + a]
        w, x, y, z = quat[i, 0], quat[i, 1], quat[i, 2], quat[i, 3]
        roll = math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
        pitch = math.asin(min(max(2 * (w * y - z * x), -1.0), 1.0))
        yaw = math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
        roll += stds[2] * noise[i, 6]
        pitch += stds[2] * noise[i, 7]
        yaw += stds[2] * noise[i, 8]
        cr, sr = math.cos(roll / 2), math.sin(roll / 2)
        cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
        cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
        est_quat[i, 0] = cr * cp * cy + sr * sp * sy
        est_quat[i, 1] = sr * cp * cy - cr * sp * sy
        est_quat[i, 2] = cr * sp * cy + sr * cp * sy
        est_quat[i, 3] = cr * cp * sy - sr * sp * cy


@nb.njit(cache=True)
def _decision(copies, index, ranges, max_range, dropout, beam_draws, noisy, pos, vel, quat,
              noise, stds, est_pos, est_vel, est_quat):
    """Range dropouts (a beam drops where its draw ``< dropout``), then the estimates, of the
    copies ``copies`` (c,): row c of the other arrays is copy ``copies[c]``, whose draws are at
    its own index ``index[copies[c]]`` of the blocks ``beam_draws`` and ``noise``
    (DRAW_PERIODS, B, N, ·); that index then moves on by one."""
    for c in range(copies.shape[0]):
        b = copies[c]
        k = index[b]
        if dropout > 0.0:
            for i in range(ranges.shape[1]):
                for r in range(ranges.shape[2]):
                    if beam_draws[k, b, i, r] < dropout:
                        ranges[c, i, r] = max_range
        if noisy:
            _estimate(pos[c], vel[c], quat[c], noise[k, b], stds, est_pos[c], est_vel[c],
                      est_quat[c])
        index[b] = k + 1


@nb.njit(cache=True)
def _camera_reports(copies, index, report_draws, misses, p_detect, report):
    """The camera draws of this sensor period of copies ``copies`` (c,): each copy's index
    ``index[b]`` into the blocks moves on by one, and with ``misses`` copy b's UAV i reports
    target j where ``report_draws[k, b, i, j] < p_detect`` (``report`` (B, N, M))."""
    for c in range(copies.shape[0]):
        b = copies[c]
        k = index[b] + 1
        index[b] = k
        if misses:
            for i in range(report.shape[1]):
                for j in range(report.shape[2]):
                    report[b, i, j] = report_draws[k, b, i, j] < p_detect


@nb.njit(cache=True)
def _team_view(copies, index, times, pos, alive, detected, detect_time, detect_pos, detected_by,
               in_view, seen_pos, p_false, false_draws, false_count, t_detected, t_detect_time,
               t_detect_pos, t_detected_by, t_seen_time, t_seen_pos):
    """Fold the true reports of this sensor period (row b: copy ``copies[b]`` at its clock
    ``times[b]``) into the team's view, then fire the false detections: UAV i fires when
    ``draws[i, 0] < p_false`` and names target ``floor(draws[i, 1] * M)``, with ``draws`` the
    copy's period ``index[copies[b]]`` of the block ``false_draws`` (DRAW_PERIODS, B, N, 2)."""
    nb_, nu, nm = detected_by.shape
    for b in range(nb_):
        t = times[b]
        draws = false_draws[index[copies[b]], copies[b]]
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
            if not alive[b, i] or draws[i, 0] >= p_false:
                continue
            j = min(int(draws[i, 1] * nm), nm - 1)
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


_TEAM_VIEW = ("false_count", "team_detected", "team_detect_time", "team_detect_pos",
              "team_detected_by", "team_seen_time", "team_seen_pos")
"""The team-view arrays that :func:`_team_view` updates, in its argument order."""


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
        self._p_detect = float(cfg.detection_probability)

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
        # each copy's index of the current sensor period's camera draws in their block
        self._k = np.full(B, DRAW_PERIODS - 1, dtype=np.int64)  # draw at the first period
        self._all = np.arange(B)
        self._camera_in = self._read_in = 0  # periods / steps before a copy's draws run out
        self._team = [getattr(self, name) for name in _TEAM_VIEW]

    def restart(self, copies: np.ndarray, seeds: Sequence[int]) -> None:
        """Start copies ``copies`` anew with ``seeds`` (one each); the others fly on."""
        for b, s in zip(np.asarray(copies).tolist(), seeds, strict=True):
            self.rngs[b] = stream(s, "sensing")
            self._d[b] = DRAW_PERIODS
            self._k[b] = DRAW_PERIODS - 1
            self._camera_in = self._read_in = 0
        for arr, value in ((self.report, True), (self.false_count, 0), (self.est_pos, 0.0),
                           (self.est_vel, 0.0), (self.est_quat, 0.0),
                           (self.team_detected, False), (self.team_detect_time, np.nan),
                           (self.team_detect_pos, np.nan), (self.team_detected_by, False),
                           (self.team_seen_time, np.nan), (self.team_seen_pos, np.nan)):
            arr[copies] = value

    def _draw_camera(self, copies: np.ndarray) -> None:
        """Draw the next :data:`~toolkit.sim.disturb.DRAW_PERIODS` sensor periods of camera
        draws of the copies among ``copies`` whose last block is used up."""
        for b in copies[self._k[copies] + 1 >= DRAW_PERIODS].tolist():
            rng = self.rngs[b]
            if self.misses:
                self._report_draws[:, b] = rng.random(self._report_draws[:, b].shape)
            if self.false_on:
                self._false_draws[:, b] = rng.random(self._false_draws[:, b].shape)
            self._k[b] = -1

    # ------------------------------------------------------------------ camera
    def draw_reports(self, copies: np.ndarray | None = None) -> np.ndarray:
        """(B,N,M) which UAV would report which target in view at this sensor period (of
        copies ``copies`` (b,), else of all)."""
        if self.misses or self.false_on:
            sel = self._all if copies is None else copies
            # every sensor period passes here: a countdown (every copy moves on one period
            # per call) keeps the array test off the common path
            drew = copies is not None or self._camera_in <= 0
            if drew:
                self._draw_camera(sel)
            _camera_reports(sel, self._k, self._report_draws, self.misses, self._p_detect,
                            self.report)
            self._camera_in = (DRAW_PERIODS - 1 - int(self._k.max()) if drew
                               else self._camera_in - 1)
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
        team = self._team if copies is None else [getattr(self, name)[copies]
                                                  for name in _TEAM_VIEW]
        _team_view(self._all if copies is None else copies, self._k, times, pos, alive,
                   camera["detected"], camera["detect_time"], camera["detect_pos"],
                   camera["detected_by"], camera["in_view"], camera["seen_pos"], self._false_p,
                   self._false_draws, *team)
        if copies is not None:
            for name, arr in zip(_TEAM_VIEW, team, strict=True):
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
        sel = self._all if copies is None else copies
        drew = copies is not None or self._read_in <= 0
        if drew:
            for b in sel[self._d[sel] >= DRAW_PERIODS].tolist():
                rng = self.rngs[b]
                if self.dropout > 0.0:
                    self._beam_draws[:, b] = rng.random(self._beam_draws[:, b].shape)
                if self.noisy_state:
                    self._state_noise[:, b] = rng.standard_normal(self._state_noise[:, b].shape)
                self._d[b] = 0
        part: slice | np.ndarray = slice(None) if copies is None else copies
        est = [self.est_pos[part], self.est_vel[part], self.est_quat[part]]
        _decision(sel, self._d, ranges, max_range, self.dropout, self._beam_draws,
                  self.noisy_state, pos, vel, quat, self._state_noise, self._stds, *est)
        self._read_in = DRAW_PERIODS - int(self._d.max()) if drew else self._read_in - 1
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
