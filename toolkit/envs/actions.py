"""The nine planar actions of recon_v0 (paper Fig. 7) and their flight commands.

Action ``0`` holds the UAV in place; actions ``1..8`` fly the compass directions E, NE, N,
NW, W, SW, S, SE (counter-clockwise from east, 45° apart) at the scenario's cruise speed.
Every action is a :data:`~toolkit.sim.control.CommandLevel.VELOCITY_ALTITUDE` set-point
``[vx, vy, cruise_altitude, NaN]`` (NaN yaw: keep the heading) that the shared flight
controller tracks for one decision period; nothing here moves a UAV directly.
"""

from __future__ import annotations

import numpy as np

from toolkit.sim.control import CommandLevel, Commands

N_ACTIONS = 9
"""Size of each UAV's discrete action space."""

HOLD = 0
"""The hold action (zero horizontal velocity at cruise altitude)."""

ACTION_NAMES: tuple[str, ...] = ("hold", "E", "NE", "N", "NW", "W", "SW", "S", "SE")
"""Name of each action index."""


def _directions() -> np.ndarray:
    """Unit horizontal direction (9, 2) of each action; row 0 (hold) is zero."""
    angles = np.radians(45.0 * np.arange(8))
    dirs = np.zeros((N_ACTIONS, 2))
    dirs[1:, 0] = np.cos(angles)
    dirs[1:, 1] = np.sin(angles)
    dirs[np.abs(dirs) < 1e-12] = 0.0  # exact zeros for the axis-aligned actions
    return dirs


DIRECTIONS: np.ndarray = _directions()
"""Unit horizontal direction ``[dx, dy]`` of every action, shape (9, 2)."""
DIRECTIONS.setflags(write=False)


def action_commands(actions: np.ndarray, cruise_speed: float, cruise_altitude: float) -> Commands:
    """Turn integer actions (…, N) into velocity-and-altitude commands (…, N).

    Raises ``ValueError`` for an action outside ``0..8`` (a programming error: the env
    checks user input before it gets here).
    """
    a = np.asarray(actions, dtype=np.int64)
    if a.size and (a.min() < 0 or a.max() >= N_ACTIONS):
        raise ValueError(f"actions must lie in 0..{N_ACTIONS - 1}, got {a.min()}..{a.max()}")
    values = np.empty(a.shape + (4,), dtype=np.float64)
    values[..., :2] = DIRECTIONS[a] * cruise_speed
    values[..., 2] = cruise_altitude
    values[..., 3] = np.nan
    level = np.full(a.shape, int(CommandLevel.VELOCITY_ALTITUDE), dtype=np.int64)
    return Commands(level=level, values=values)
