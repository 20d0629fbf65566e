"""The nine planar actions of recon_v0 (paper Fig. 7) and their flight commands.

Action ``0`` holds the UAV in place; actions ``1..8`` fly the compass directions E, NE, N,
NW, W, SW, S, SE (counter-clockwise from east, 45° apart) at the scenario's cruise speed.
Every action is a :data:`~toolkit.sim.control.CommandLevel.VELOCITY_ALTITUDE` set-point
``[vx, vy, cruise_altitude, NaN]`` (NaN yaw: keep the heading) that the shared flight
controller tracks for one decision period; nothing here moves a UAV directly.

With ``env.actions: continuous`` each UAV sends ``u = (vx, vy, a, r)`` instead, every value
clipped to [−1, 1], mapped to the same kind of set-point by :func:`continuous_commands`
(:class:`ContinuousScale` holds the numbers):

* horizontal velocity ``cruise_speed · (vx, vy)``, the vector shortened to unit length
  first when it is longer, so that no command is faster than the table's cruise speed;
* altitude ``cruise_altitude + a · env.altitude_span``;
* heading: ``r = 0`` holds it (NaN, as the table does); otherwise the set-point leads the
  UAV's estimated heading ψ by ``r · env.max_yaw_rate · T / (1 − exp(−k T))`` (T the
  decision period, k the controller's yaw gain ``att_kp_yaw``), the lead after which the
  first-order yaw loop turns through ``r · max_yaw_rate · T`` in one period: the value is
  a yaw rate.

So ``(0, 0, 0, 0)`` is the hold action and ``(1, 0, 0, 0)`` action E, set-point for
set-point.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from gymnasium import spaces

from toolkit.sim.control import CommandLevel, Commands

N_ACTIONS = 9
"""Size of each UAV's discrete action space."""

CONTINUOUS_DIM = 4
"""Size of each UAV's continuous action ``(vx, vy, altitude, yaw rate)``."""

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


def action_space(scenario: object) -> spaces.Space:
    """One UAV's action space in a scenario: ``Discrete(9)``, or ``Box(-1, 1, (4,))`` with
    ``env.actions: continuous``."""
    if scenario.env.actions == "continuous":
        return spaces.Box(-1.0, 1.0, shape=(CONTINUOUS_DIM,), dtype=np.float32)
    return spaces.Discrete(N_ACTIONS)


@dataclass(frozen=True)
class ContinuousScale:
    """The numbers that turn a continuous action into a set-point (module docstring)."""

    cruise_speed: float
    """Speed of a unit horizontal command, m/s."""
    cruise_altitude: float
    """Altitude of ``a = 0``, m."""
    altitude_span: float
    """Altitude change of ``a = ±1``, m."""
    yaw_lead: float
    """Heading lead of ``r = 1``, rad."""

    @classmethod
    def of(cls, uavs: object, env: object, decision_dt: float,
           att_kp_yaw: float) -> ContinuousScale:
        """The scale of a scenario's (or a briefing's) ``uavs`` and ``env`` sections, its
        decision period and the flight controller's yaw gain."""
        rate_time = float(decision_dt)
        k_t = float(att_kp_yaw) * rate_time
        if k_t > 0.0:  # the lead a first-order loop of gain k covers r·ω·T of in T
            rate_time /= -math.expm1(-k_t)
        return cls(float(uavs.cruise_speed), float(uavs.cruise_altitude),
                   float(env.altitude_span), float(env.max_yaw_rate) * rate_time)


def continuous_commands(actions: np.ndarray, heading: np.ndarray,
                        scale: ContinuousScale) -> Commands:
    """Turn continuous actions (…, N, 4) into velocity-and-altitude commands (…, N), given
    each UAV's estimated heading (…, N), rad. Values outside [−1, 1] are clipped; a NaN
    raises ``ValueError``."""
    u = np.asarray(actions, dtype=np.float64)
    if u.shape[-1:] != (CONTINUOUS_DIM,):
        raise ValueError(f"continuous actions need {CONTINUOUS_DIM} values per UAV, "
                         f"got shape {u.shape}")
    if np.isnan(u).any():
        raise ValueError("continuous actions must not be NaN")
    u = np.clip(u, -1.0, 1.0)
    v = u[..., :2]
    norm = np.sqrt(v[..., 0] ** 2 + v[..., 1] ** 2)
    shrink = np.where(norm > 1.0, 1.0 / np.maximum(norm, 1.0), 1.0)
    values = np.empty(u.shape, dtype=np.float64)
    values[..., :2] = v * (shrink[..., None] * scale.cruise_speed)
    values[..., 2] = scale.cruise_altitude + u[..., 2] * scale.altitude_span
    r = u[..., 3]
    values[..., 3] = np.where(r == 0.0, np.nan,
                              np.asarray(heading, np.float64) + r * scale.yaw_lead)
    level = np.full(u.shape[:-1], int(CommandLevel.VELOCITY_ALTITUDE), dtype=np.int64)
    return Commands(level=level, values=values)
