"""EpisodeLog: what happened in one episode, decimated, plus final summaries; saved as .npz."""

from __future__ import annotations

import json
import os
import zipfile
import zlib
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any

import numpy as np

from toolkit.atomic import atomic_file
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
        arrays: dict[str, np.ndarray] = {}
        for f in fields(self):
            value = getattr(self, f.name)
            if f.name == "events":
                arrays[f.name] = np.array(json.dumps(value))
            elif f.name == "target_ids":
                arrays[f.name] = np.array(list(value), dtype=str)
            else:
                arrays[f.name] = np.asarray(value)
        with atomic_file(path, "wb") as fh:
            np.savez_compressed(fh, **arrays)
        return path

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> EpisodeLog:
        """Read a log written by :meth:`save`; a bad file raises :class:`LogError`."""
        path = Path(path)
        raw = _read_arrays(path)
        kwargs: dict[str, Any] = {}
        for f in fields(cls):
            if f.name not in raw and f.name in _ADDED_LATER:
                continue
            if f.name not in raw:
                raise LogError(str(path), f.name, f"{NOT_A_LOG} (it has no {f.name!r} array)")
            try:
                kwargs[f.name] = _field_value(f.name, raw[f.name])
            except (ValueError, TypeError):
                raise LogError(str(path), f.name,
                               f"{NOT_A_LOG} (its {f.name!r} array has the wrong form)") from None
        return cls(**kwargs)


#: The reason every file that is not an episode log is refused with.
NOT_A_LOG = "not an episode log written by recon"

#: The first bytes of a zip archive (an .npz is one): a local file header or, when empty,
#: an end-of-archive record.
_ZIP_MAGIC = (b"PK\x03\x04", b"PK\x05\x06")


def _read_arrays(path: Path) -> dict[str, np.ndarray]:
    """Every array of the .npz at ``path``; a file that is missing, unreadable or not an
    archive of plain arrays raises :class:`LogError` (never numpy's pickle advice)."""
    if not path.is_file():
        raise LogError(str(path), "-", "file not found")
    try:
        with open(path, "rb") as fh:
            head = fh.read(4)
    except OSError as exc:
        raise LogError(str(path), "-", f"cannot be read ({exc.strerror})") from None
    if head not in _ZIP_MAGIC:
        raise LogError(str(path), "-", f"{NOT_A_LOG} (not an .npz archive)")
    try:
        with np.load(path, allow_pickle=False) as data:
            return {k: data[k] for k in data.files}
    except ValueError:
        raise LogError(str(path), "-",
                       f"{NOT_A_LOG} (its arrays hold Python objects or are malformed)") from None
    except (OSError, EOFError, KeyError, zipfile.BadZipFile, zlib.error):
        raise LogError(str(path), "-", f"{NOT_A_LOG} (a damaged .npz archive)") from None


def _field_value(name: str, value: np.ndarray) -> Any:
    """The :class:`EpisodeLog` field ``name`` from its saved array."""
    if name == "events":
        return json.loads(str(value))
    if name == "target_ids":
        return [str(v) for v in value]
    if name == "scenario_name":
        return str(value)
    if name in ("seed", "steps"):
        return int(value)
    if name == "camera_gimbal":
        return bool(value)
    if name in ("min_separation", "grid_cell", "decision_dt", "physics_dt", "view_angle_deg"):
        return float(value)
    return value
