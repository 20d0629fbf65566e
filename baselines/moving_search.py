"""Search legs for a target with a declared speed bound, chosen on its particles in motion.

A moving target's belief (`baselines.belief.ParticleBelief`) is a cloud of particles, each
driving a constant velocity. A straight leg flown from the UAV's position at speed ``s``
detects particle k when the particle's track, seen from the UAV, passes within the
footprint's reach: with the UAV at ``p0 + u·τ`` and the particle at ``x_k + v_k·τ``, the
relative position ``d(τ) = x_k − p0 + (v_k − u)·τ`` comes closest at
``τ* = clip(−d(0)·(v_k − u) / |v_k − u|², 0, T)``, and the particle counts as seen when
``|d(τ*)| ≤ r`` (``r`` the half-width of the footprint). The leg of most expected detected
value per second (``g · Σ w_k · seen_k / (T + turn time + |u − v_uav| / a)``) is flown, and
replaced after
``moving_horizon`` seconds: the receding-horizon myopic search of Bourgault, Furukawa and
Durrant-Whyte (IROS 2003), with the target's motion inside the look-ahead rather than
frozen at the time of arrival. Teammates' current legs count as already flown: the
particles they will see are down-weighted by ``1 − g`` first.
"""

from __future__ import annotations

import math

import numpy as np


def seen_by_legs(pos: np.ndarray, vel: np.ndarray, starts: np.ndarray, ends: np.ndarray,
                 speed: float, reach: float) -> np.ndarray:
    """(C, K) bool: whether straight legs ``starts`` → ``ends`` (C, 2), flown from now at
    ``speed``, pass within ``reach`` of particles at ``pos`` (K, 2) driving ``vel`` (K, 2)."""
    gap = ends - starts
    length = np.linalg.norm(gap, axis=1)
    duration = (length / speed)[:, None]
    scale = np.where(length > 0.0, speed / np.maximum(length, 1e-12), 0.0)
    ux, uy = (gap[:, 0] * scale)[:, None], (gap[:, 1] * scale)[:, None]
    dx = pos[None, :, 0] - starts[:, 0, None]  # (C, K): relative position at the start
    dy = pos[None, :, 1] - starts[:, 1, None]
    vx = vel[None, :, 0] - ux  # relative velocity
    vy = vel[None, :, 1] - uy
    tau = -(dx * vx + dy * vy) / np.maximum(vx * vx + vy * vy, 1e-12)
    tau = np.clip(tau, 0.0, duration)
    cx, cy = dx + vx * tau, dy + vy * tau
    return cx * cx + cy * cy <= reach * reach

def thinned(pos: np.ndarray, vel: np.ndarray, weight: np.ndarray, count: int
            ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """At most ``count`` particles standing for ``pos``/``vel``/``weight`` (K, ·): a
    systematic resample at a fixed offset (no random draw), equal weights summing to the
    original total."""
    k = len(weight)
    total = float(weight.sum())
    if k <= count or total <= 0.0:
        return pos, vel, weight
    edges = np.cumsum(weight) / total
    edges[-1] = 1.0
    pick = np.searchsorted(edges, (0.5 + np.arange(count)) / count)
    return pos[pick], vel[pick], np.full(count, total / count)


def heading_legs(start: np.ndarray, headings: int, lengths: tuple[float, ...]
                 ) -> tuple[np.ndarray, np.ndarray]:
    """Candidate legs from ``start`` (2,): every one of ``headings`` directions and
    ``lengths`` (m). Returns (starts, ends), each (C, 2)."""
    angle = 2.0 * math.pi * np.arange(headings) / headings
    unit = np.column_stack([np.cos(angle), np.sin(angle)])
    ends = np.concatenate([start + unit * length for length in lengths])
    return np.repeat(start[None], len(ends), axis=0), ends


def best_moving_legs(pos: np.ndarray, vel: np.ndarray, weight: np.ndarray, start: np.ndarray,
                     velocity: np.ndarray, speed: float, accel: float, reach: float,
                     gain: float, headings: int, lengths: tuple[float, ...], turn_time: float
                     ) -> list[tuple[float, np.ndarray]]:
    """Candidate leg ends best first, as (score, end (2,)): the expected detected value per
    second of each straight leg from ``start`` over particles ``pos``/``vel`` with weights
    ``weight`` (K,) (``gain`` = the target's value times the chance a look detects it).

    A leg's time is its length at ``speed``, plus ``turn_time``, plus the time to change the
    UAV's ``velocity`` (2,) to the leg's at ``accel`` (a reversal costs ``2·speed/accel``),
    so the receding horizon does not trade a steady leg for a zigzag."""
    starts, ends = heading_legs(np.asarray(start, float), headings, lengths)
    seen = seen_by_legs(pos, vel, starts, ends, speed, reach)
    gap = ends - starts
    length = np.linalg.norm(gap, axis=1)
    u = gap / np.maximum(length, 1e-12)[:, None] * speed
    change = np.linalg.norm(u - np.asarray(velocity, float)[None, :2], axis=1) / accel
    score = gain * (seen @ weight) / (length / speed + turn_time + change)
    order = np.argsort(-score, kind="stable")
    return [(float(score[k]), ends[k]) for k in order]
