"""Commands every method sends: one per UAV, at a declared level of the flight-control cascade."""

from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum

import numpy as np


class CommandLevel(IntEnum):
    """Where a command enters the cascade; the four values of each level are listed."""

    MOTORS = 0
    """u1..u4 in [0, 1]."""
    RATES = 1
    """Body rates p, q, r (rad/s), collective thrust (N)."""
    ATTITUDE = 2
    """Roll, pitch, yaw (rad, ZYX), collective thrust (N)."""
    VELOCITY = 3
    """World velocity vx, vy, vz (m/s), yaw (rad)."""
    VELOCITY_ALTITUDE = 4
    """World vx, vy (m/s), altitude z (m), yaw (rad)."""
    POSITION = 5
    """World x, y, z (m), yaw (rad)."""


@dataclass
class Commands:
    """One command per UAV: ``level`` (..., N) int and ``values`` (..., N, 4) float."""

    level: np.ndarray
    """Command level per UAV (a ``CommandLevel`` value)."""
    values: np.ndarray
    """The four values of each command (see ``CommandLevel``)."""

    def __post_init__(self) -> None:
        self.level = np.asarray(self.level, dtype=np.int64)
        self.values = np.asarray(self.values, dtype=np.float64)

    @classmethod
    def full(
        cls, n: int | tuple[int, ...], level: int, values: np.ndarray | tuple[float, ...]
    ) -> Commands:
        """The same command for ``n`` UAVs (``n`` an int or a leading shape such as (B, N))."""
        shape = (n,) if isinstance(n, int) else tuple(n)
        vals = np.broadcast_to(np.asarray(values, dtype=np.float64), (*shape, 4)).copy()
        return cls(np.full(shape, int(level), dtype=np.int64), vals)

    def validate(self, shape: tuple[int, ...] | None = None) -> Commands:
        """Check shapes, levels and values (NaN only as a yaw); raise ``ValueError``."""
        if self.values.shape != (*self.level.shape, 4):
            raise ValueError(
                f"commands: values shape {self.values.shape} does not match level shape "
                f"{self.level.shape} + (4,)"
            )
        if shape is not None and self.level.shape != tuple(shape):
            raise ValueError(f"commands: level shape {self.level.shape}, expected {tuple(shape)}")
        if self.level.size and (self.level.min() < 0 or self.level.max() > CommandLevel.POSITION):
            raise ValueError(f"commands: level outside 0..{int(CommandLevel.POSITION)}")
        bad = ~np.isfinite(self.values)
        att = self.level == CommandLevel.ATTITUDE
        high = self.level >= CommandLevel.VELOCITY
        bad[..., 2] &= ~(att & np.isnan(self.values[..., 2]))
        bad[..., 3] &= ~(high & np.isnan(self.values[..., 3]))
        if bad.any():
            raise ValueError("commands: non-finite value (only a yaw may be NaN, to hold heading)")
        return self


__all__ = ["CommandLevel", "Commands"]
