"""Rotor wash between UAVs: the downwash model of gym-pybullet-drones.

``BaseAviary._downwash`` (J. Panerati et al., "Learning to Fly — a Gym Environment with
PyBullet Physics for Reinforcement Learning of Multi-agent Quadcopter Control", IROS 2021;
github.com/utiasDSL/gym-pybullet-drones) pushes a UAV down when another flies above it::

    F_z = -k1 (R / (4 dz))^2 exp(-(r / (k2 dz + k3))^2 / 2)

with ``dz > 0`` the upper UAV's height over the lower one, ``r`` their horizontal distance
(ignored beyond ``r_max``), ``R`` the propeller radius and the Crazyflie constants
k1 = 2267.18 N, k2 = 0.16, k3 = -0.11 m (``cf2x.urdf``). The wake has no width where
``k2 dz + k3 <= 0``; there it acts only on a UAV exactly below (r = 0), which this kernel,
like a zero-width Gaussian, leaves out. The force is held over a sensor period.
"""

from __future__ import annotations

import math

import numba as nb

__all__ = ["downwash_force", "downwash_forces"]


@nb.njit(cache=True)
def downwash_force(dz, r, radius, k1, k2, k3, r_max):
    """Downward force (N, <= 0) on a UAV ``dz`` (m) below another, ``r`` (m) to its side."""
    if dz <= 0.0 or r >= r_max:
        return 0.0
    width = k2 * dz + k3
    if width <= 0.0:
        return 0.0
    k = radius / (4.0 * dz)
    s = r / width
    return -k1 * k * k * math.exp(-0.5 * s * s)


@nb.njit(cache=True)
def downwash_forces(pos, alive, radius, k1, k2, k3, r_max, force):
    """Write the vertical downwash force on every UAV into ``force[..., 2]``, in place.

    Shapes: pos (B, N, 3), alive (B, N), force (B, N, >= 3) (x and y left untouched). Every
    alive UAV above another alive one of the same copy adds its wake; a lost UAV gets none.
    """
    for b in range(pos.shape[0]):
        for i in range(pos.shape[1]):
            fz = 0.0
            if alive[b, i]:
                for j in range(pos.shape[1]):
                    if j == i or not alive[b, j]:
                        continue
                    dx = pos[b, j, 0] - pos[b, i, 0]
                    dy = pos[b, j, 1] - pos[b, i, 1]
                    fz += downwash_force(pos[b, j, 2] - pos[b, i, 2], math.sqrt(dx * dx + dy * dy),
                                         radius, k1, k2, k3, r_max)
            force[b, i, 2] = fz
