"""Per-sensor-period safety bookkeeping for B copies × N UAVs, as numba kernels.

Contacts (obstacle or teammate), arena exits, threat-zone exposure and closest approaches
are counted here; what a contact does to a UAV (lost or not) is decided by the caller.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

#: Codes written into ``new_event`` (B,N).
NO_EVENT = 0
HIT_OBSTACLE = 1
HIT_TEAMMATE = 2
LEFT_ARENA = 3


@njit(cache=True)
def safety_check(
    pos: np.ndarray,
    alive: np.ndarray,
    obstacle_dist: np.ndarray,
    radius: float,
    bounds: np.ndarray,
    target_pos: np.ndarray,
    threat_radius: np.ndarray,
    dt: float,
    min_obstacle_distance: np.ndarray,
    min_separation: np.ndarray,
    threat_exposure: np.ndarray,
    in_contact: np.ndarray,
    new_event: np.ndarray,
) -> bool:
    """Update counters in place and flag new events; return whether any event is new.

    Shapes: pos (B,N,3), alive / in_contact / new_event (B,N), obstacle_dist (B,N) signed
    distance of each UAV centre to the nearest obstacle, bounds (3,2), target_pos (B,M,3),
    threat_radius (M,), min_obstacle_distance / threat_exposure (B,N), min_separation (B,).
    A contact is an obstacle closer than ``radius`` or an alive teammate closer than
    ``2·radius`` (enclosing spheres); only the step on which a contact starts is an event.
    Leaving the arena box is an event every period it lasts (the caller removes the UAV).
    Threat exposure grows by ``dt`` for each alive UAV inside any target's horizontal threat
    radius.
    """
    nb, nu = pos.shape[0], pos.shape[1]
    nm = target_pos.shape[1]
    any_new = False
    touch = 2.0 * radius
    for b in range(nb):
        for i in range(nu):
            new_event[b, i] = NO_EVENT
        for i in range(nu):
            if not alive[b, i]:
                continue
            px, py, pz = pos[b, i, 0], pos[b, i, 1], pos[b, i, 2]
            d_obs = obstacle_dist[b, i]
            if d_obs < min_obstacle_distance[b, i]:
                min_obstacle_distance[b, i] = d_obs
            hit_obstacle = d_obs < radius
            hit_teammate = False
            for j in range(nu):
                if j == i or not alive[b, j]:
                    continue
                dx = px - pos[b, j, 0]
                dy = py - pos[b, j, 1]
                dz = pz - pos[b, j, 2]
                sep = math.sqrt(dx * dx + dy * dy + dz * dz)
                if j > i and sep < min_separation[b]:
                    min_separation[b] = sep
                if sep < touch:
                    hit_teammate = True
            contact = hit_obstacle or hit_teammate
            if contact and not in_contact[b, i]:
                new_event[b, i] = HIT_OBSTACLE if hit_obstacle else HIT_TEAMMATE
                any_new = True
            in_contact[b, i] = contact
            outside = (
                px < bounds[0, 0] or px > bounds[0, 1] or py < bounds[1, 0]
                or py > bounds[1, 1] or pz < bounds[2, 0] or pz > bounds[2, 1]
            )
            if outside and new_event[b, i] == NO_EVENT:
                new_event[b, i] = LEFT_ARENA
                any_new = True
            for m in range(nm):
                tx = px - target_pos[b, m, 0]
                ty = py - target_pos[b, m, 1]
                if tx * tx + ty * ty < threat_radius[m] * threat_radius[m]:
                    threat_exposure[b, i] += dt
                    break
    return any_new


@njit(cache=True)
def yaw_ring_dirs(quat: np.ndarray, beams: np.ndarray) -> np.ndarray:
    """World directions (P,K,3) of a level ring of body beams (K,3) turned by each yaw.

    The yaw comes straight from the quaternion ``[w, x, y, z]`` (ZYX convention).
    """
    n, k = quat.shape[0], beams.shape[0]
    out = np.empty((n, k, 3))
    for p in range(n):
        w, x, y, z = quat[p, 0], quat[p, 1], quat[p, 2], quat[p, 3]
        yaw = math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))
        c, s = math.cos(yaw), math.sin(yaw)
        for q in range(k):
            bx, by = beams[q, 0], beams[q, 1]
            out[p, q, 0] = c * bx - s * by
            out[p, q, 1] = s * bx + c * by
            out[p, q, 2] = beams[q, 2]
    return out
