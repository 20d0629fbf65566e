"""EpisodeLog: what happened in one episode, decimated, plus final summaries; saved as .npz."""

from __future__ import annotations

import json
import os
import tempfile
import zipfile
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any

import numpy as np

from toolkit.errors import LocatedError

#: Per-sample series, each with a leading time axis T.
SERIES = (
    "t",
    "pos",
    "vel",
    "euler",
    "omega",
    "motor",
    "power",
    "energy",
    "alive",
    "target_pos",
    "detected",
)


#: Fields that logs written by earlier versions lack; they load with their defaults.
_ADDED_LATER = ("view_angle_deg", "camera_gimbal")


class LogError(LocatedError):
    """An episode-log file that cannot be read."""


@dataclass
class EpisodeLog:
    """One episode: time series at ``log_dt`` and the final state of every counter.

    Series (T = samples): ``t (T,)`` s; ``pos, vel, euler, omega (T,N,3)`` (m, m/s, rad,
    rad/s, ENU world / FLU body); ``motor (T,N,4)`` rotor inputs in [0, 1];
    ``power (T,N)`` W; ``energy (T,N)`` J so far; ``alive (T,N)``;
    ``target_pos (T,M,3)``; ``detected (T,M)``.
    Finals: ``coverage_bits (gx,gy)`` (bit i set when UAV i saw the cell),
    ``first_seen (gx,gy)`` s (inf = never), ``detect_time (M,)`` s (nan = never),
    ``detected_by (N,M)``, ``path_length (N,)`` m, ``energy_final (N,)`` J,
    ``collided, out_of_bounds (N,)``, ``lost_time (N,)`` s (nan = never lost),
    ``min_separation`` m (closest approach of two alive UAVs), ``threat_exposure (N,)`` s,
    ``min_obstacle_distance (N,)`` m, ``reports (M,3)``, ``steps`` decision steps.
    Static: ``grid_origin (2,)``, ``grid_cell``, ``grid_shape (2,)``, ``bounds (3,2)``,
    ``boxes (Kb,8)``, ``cylinders (Kc,5)``, ``target_value, target_high, threat_radius,
    report_sigma (M,)``, ``target_ids``, ``scenario_name``, ``seed``, ``decision_dt``,
    ``physics_dt``; ``events``: list of dicts ``{t, kind, uav, detail}``; the camera's
    ``view_angle_deg`` (NaN in logs written before it was kept) and ``camera_gimbal``, for
    drawing footprints.
    """

    t: np.ndarray
    pos: np.ndarray
    vel: np.ndarray
    euler: np.ndarray
    omega: np.ndarray
    motor: np.ndarray
    power: np.ndarray
    energy: np.ndarray
    alive: np.ndarray
    target_pos: np.ndarray
    detected: np.ndarray
    coverage_bits: np.ndarray
    first_seen: np.ndarray
    detect_time: np.ndarray
    detected_by: np.ndarray
    path_length: np.ndarray
    energy_final: np.ndarray
    collided: np.ndarray
    out_of_bounds: np.ndarray
    lost_time: np.ndarray
    min_separation: float
    threat_exposure: np.ndarray
    min_obstacle_distance: np.ndarray
    reports: np.ndarray
    steps: int
    grid_origin: np.ndarray
    grid_cell: float
    grid_shape: np.ndarray
    bounds: np.ndarray
    boxes: np.ndarray
    cylinders: np.ndarray
    target_value: np.ndarray
    target_high: np.ndarray
    threat_radius: np.ndarray
    report_sigma: np.ndarray
    target_ids: list[str]
    scenario_name: str
    seed: int
    decision_dt: float
    physics_dt: float
    events: list[dict[str, Any]] = field(default_factory=list)
    view_angle_deg: float = float("nan")
    camera_gimbal: bool = False

    @property
    def n_uavs(self) -> int:
        """Number of UAVs."""
        return int(self.pos.shape[1])

    @property
    def n_targets(self) -> int:
        """Number of targets."""
        return int(self.target_value.shape[0])

    def save(self, path: str | os.PathLike[str]) -> Path:
        """Write the log as a compressed .npz (no pickled objects), atomically."""
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        arrays: dict[str, np.ndarray] = {}
        for f in fields(self):
            value = getattr(self, f.name)
            if f.name == "events":
                arrays[f.name] = np.array(json.dumps(value))
            elif f.name == "target_ids":
                arrays[f.name] = np.array(list(value), dtype=str)
            else:
                arrays[f.name] = np.asarray(value)
        fd, tmp = tempfile.mkstemp(dir=path.parent, suffix=".npz.tmp")
        os.close(fd)
        try:
            with open(tmp, "wb") as fh:
                np.savez_compressed(fh, **arrays)
            os.replace(tmp, path)
        finally:
            if os.path.exists(tmp):
                os.unlink(tmp)
        return path

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> EpisodeLog:
        """Read a log written by :meth:`save`; a bad file raises :class:`LogError`."""
        path = Path(path)
        if not path.is_file():
            raise LogError(str(path), "-", "file not found")
        try:
            with np.load(path, allow_pickle=False) as data:
                raw = {k: data[k] for k in data.files}
        except (OSError, ValueError, zipfile.BadZipFile) as exc:
            raise LogError(str(path), "-", f"not an episode log ({exc})") from None
        kwargs: dict[str, Any] = {}
        for f in fields(cls):
            if f.name not in raw and f.name in _ADDED_LATER:
                continue
            if f.name not in raw:
                raise LogError(str(path), f.name, "missing from the log")
            value = raw[f.name]
            if f.name == "events":
                kwargs[f.name] = json.loads(str(value))
            elif f.name == "target_ids":
                kwargs[f.name] = [str(v) for v in value]
            elif f.name in ("scenario_name",):
                kwargs[f.name] = str(value)
            elif f.name in ("seed", "steps"):
                kwargs[f.name] = int(value)
            elif f.name == "camera_gimbal":
                kwargs[f.name] = bool(value)
            elif f.name in ("min_separation", "grid_cell", "decision_dt", "physics_dt",
                            "view_angle_deg"):
                kwargs[f.name] = float(value)
            else:
                kwargs[f.name] = value
        return cls(**kwargs)
