"""Where the classical pipeline believes each target is, from the briefing and its cameras.

* A target whose motion the briefing declares (``TargetBrief.motion``) is predicted: its
  declared model (constant velocity reflected at the arena bounds, or its route relative to
  its start) is started at the report centre.
* Any other target is believed to be at its report until the cameras see it: the briefing
  gives a position estimate, not a track.
* A target the cameras have seen moving (two sightings at least ``min_track_distance``
  apart) is tracked: from its last sighting at the velocity of its recent sightings
  (those within ``track_window`` seconds of the last one). A target seen only in one place
  keeps its prior estimate, so the threat zone the briefing declared stays where it was
  declared.
"""

from __future__ import annotations

import numpy as np

from toolkit.config import Settings
from toolkit.knowledge import Briefing, Percept
from toolkit.sim.targets import TargetSet


class TrackConfig(Settings):
    """Settings of the sighting tracker."""

    track_window: float = 2.0
    """Sightings older than this before the last one are forgotten, s."""
    min_track_distance: float = 0.3
    """Displacement between sightings from which a target counts as seen moving, m."""


class TargetEstimator:
    """Target position estimates (M,3) at any time, from a briefing and the percepts so far."""

    def __init__(self, briefing: Briefing, cfg: TrackConfig | None = None) -> None:
        self.cfg = cfg if cfg is not None else TrackConfig()
        self.reports = np.array(briefing.reports, dtype=float)
        motions = [t.motion for t in briefing.targets]
        self.known = np.array([m is not None for m in motions], dtype=bool)
        self._predictor: TargetSet | None = None
        if self.known.any():
            self._predictor = TargetSet.from_arrays(
                self.reports, np.array(briefing.bounds),
                velocity=[None if m is None or m.kind != "constant_velocity"
                          else np.array(m.velocity) for m in motions],
                waypoints=[None if m is None or m.kind != "waypoints"
                           else self.reports[j] + np.array(m.route_offsets)[1:]
                           for j, m in enumerate(motions)],
                speed=[0.0 if m is None else m.speed for m in motions],
                loop=[False if m is None else m.loop for m in motions],
            )
        m = len(self.reports)
        self._history: list[list[tuple[float, np.ndarray]]] = [[] for _ in range(m)]
        self.velocity = np.zeros((m, 3))
        """(M,3) tracked velocity, m/s (0 until a target is seen moving)."""
        self.tracked = np.zeros(m, dtype=bool)
        """(M,) targets followed from their sightings."""

    @property
    def predicts_motion(self) -> bool:
        """Whether any estimate changes with time before the cameras see anything."""
        return bool(self.known.any())

    def update(self, percept: Percept) -> None:
        """Take in the percept's sightings."""
        cfg = self.cfg
        for j, hist in enumerate(self._history):
            t = float(percept.seen_time[j])
            if not np.isfinite(t) or (hist and hist[-1][0] == t):
                continue
            hist.append((t, np.array(percept.seen_pos[j], dtype=float)))
            while len(hist) > 2 and t - hist[0][0] > cfg.track_window:
                hist.pop(0)
            t0, p0 = hist[0]
            shift = hist[-1][1] - p0
            if t > t0 and float(np.linalg.norm(shift[:2])) >= cfg.min_track_distance:
                self.tracked[j] = True
                self.velocity[j] = shift / (t - t0)
                self.velocity[j, 2] = 0.0

    def at(self, t: float) -> np.ndarray:
        """Estimated positions (M,3) at time ``t`` (s)."""
        est = self.reports.copy()
        if self._predictor is not None:
            est[self.known] = self._predictor.positions_at(t)[self.known]
        for j in np.flatnonzero(self.tracked):
            t_last, p_last = self._history[j][-1]
            est[j] = p_last + self.velocity[j] * (t - t_last)
        return est
