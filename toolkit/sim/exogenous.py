"""The inputs of the rigid-body step from outside the airframe: the disturbance rows that
``toolkit.sim.quadrotor.physics_step`` reads (filled by ``toolkit.sim.disturb``) and the
ground-effect ratio it applies per rotor."""

from __future__ import annotations

import numba as nb
import numpy as np

from toolkit.sim.layout import Layout

__all__ = [
    "D_FORCE",
    "D_GROUND_MIN_HEIGHT",
    "D_GROUND_RADIUS",
    "D_THRUST_GAIN",
    "D_WIND",
    "HELD_DIST_LAYOUT",
    "STEP_DIST_LAYOUT",
    "calm_rows",
    "ground_effect_ratio",
]

#: One UAV's disturbance row for one physics step (``air`` of ``quadrotor.physics_step``).
STEP_DIST_LAYOUT = Layout((("wind", 3), ("thrust_gain", 4)))
#: One UAV's row held over a kernel call (``held`` of ``quadrotor.physics_step``).
HELD_DIST_LAYOUT = Layout(
    (("force", 3), ("ground_effect_radius", 1), ("ground_effect_min_height", 1))
)
D_WIND = STEP_DIST_LAYOUT["wind"]
D_THRUST_GAIN = STEP_DIST_LAYOUT["thrust_gain"]
D_FORCE = HELD_DIST_LAYOUT["force"]
D_GROUND_RADIUS = HELD_DIST_LAYOUT["ground_effect_radius"]
D_GROUND_MIN_HEIGHT = HELD_DIST_LAYOUT["ground_effect_min_height"]


def calm_rows(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Disturbance rows that change nothing for ``n`` UAVs: ``air`` (n, 1, 7), ``held`` (n, 5)."""
    air = np.zeros((n, 1, STEP_DIST_LAYOUT.size))
    air[:, :, D_THRUST_GAIN:D_THRUST_GAIN + 4] = 1.0
    return air, np.zeros((n, HELD_DIST_LAYOUT.size))


@nb.njit(cache=True, inline="always")
def ground_effect_ratio(z, radius, z_min):
    """Cheeseman–Bennett in-ground-effect thrust ratio ``1 / (1 - (R / 4z)^2)`` of a rotor of
    radius ``R`` (m) at height ``z`` (m) over the ground, with ``z`` held at ``z_min`` (m) below
    it (the formula has a pole at z = R/4)."""
    k = radius / (4.0 * max(z, z_min))
    return 1.0 / (1.0 - k * k)
