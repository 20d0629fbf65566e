"""Per-UAV observations (paper Eq. 22) and the global state of recon_v0.

:class:`ObservationBuilder` turns a (batched) simulation into one flat float32 vector per
UAV, laid out in this order (``layout`` gives each part's slice):

========== =================== ==========================================================
part       size                content and scaling
========== =================== ==========================================================
own_pos    3                   position, ``(p − arena centre) / arena half-extent``
own_vel    3                   velocity / cruise speed
own_att    3                   roll, pitch, yaw / π
own_rate   3                   body rates / ``env.body_rate_scale``
teammates  7·(N−1)             per other UAV in index order: relative position / arena
                               extent (3; with ``env.teammate_near_scale`` s > 0 instead
                               Δ / (|Δ| + s): fine near a teammate, saturating far away),
                               relative velocity / (2·cruise speed) (3), alive flag (1);
                               a lost teammate's seven values are all 0
task       1                   Eq. 23 flag: 1 = high-value group (fixed allocation of
                               :func:`toolkit.envs.reward.task_flags`, or per copy
                               from an allocator: ``observe(..., task=...)``)
ranges     K                   range readings / max range (1 = nothing within reach;
                               obstacles and, with ``sees_uavs``, the other UAVs)
targets    4·M                 per target: (reported centre − position) / arena extent (3)
                               and its Eq. 25 detected flag (1)
coverage   W·W                 Eq. 24 window of the coverage-history grid centred on the
                               UAV's cell, row-major with x along rows: 1 = already
                               scouted by any UAV, 0 = not yet, cells outside the arena
                               read ``env.outside_cell_value``
========== =================== ==========================================================

With ``env.observation: entities`` the teammates and targets parts become padded sets of
rows with a mask, and the nearest obstacles a third set, of one length for any count
(:mod:`toolkit.envs.entities`; the layout is in docs/learning.md).

Every value is clipped to ``±env.obs_clip`` (the observation space's bounds); parts are
scaled to about [−1, 1] in normal flight. The observation of a lost UAV is all zeros
(``observe(percept, reports, rows=...)`` can still give the final one of a UAV lost this
step). Observations are built from a :class:`~toolkit.knowledge.Percept` and the briefed
reports alone, so recon_v0 and a trained policy flown by the harness see the same numbers. The
agent's own previous action (paper Eq. 17's history input) is not part of the
observation: the learners append it.

The global state (for centralised mixers) concatenates, for every UAV, its own part (12),
alive flag and task flag; for every target its true position and reported centre (both
scaled like ``own_pos``) and detected flag; then the covered fraction of the grid and the
elapsed fraction of the episode (``state_layout`` names the slices).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import TYPE_CHECKING

import numpy as np
from numba import njit

from toolkit.envs.entities import ENTITY_PARTS, EntitySets
from toolkit.envs.parts import (  # noqa: F401 (OWN_SIZE: the sizes are exported from here too)
    OWN_PARTS,
    OWN_SIZE,
    STATE_TARGET_SIZE,
    STATE_UAV_SIZE,
    TARGET_SIZE,
    TEAMMATE_SIZE,
    lay_out,
)
from toolkit.envs.reward import task_flags
from toolkit.sim.world import World

if TYPE_CHECKING:
    from toolkit.knowledge import Briefing, Percept
    from toolkit.scenario import Scenario
    from toolkit.sim.simulation import BatchSimulation


@njit(cache=True)
def coverage_window(
    pos: np.ndarray,
    alive: np.ndarray,
    bits: np.ndarray,
    origin_x: float,
    origin_y: float,
    cell: float,
    half: int,
    outside: float,
    out: np.ndarray,
) -> None:
    """Fill ``out`` (B, N, W·W) with each UAV's coverage window (W = 2·half + 1).

    ``pos`` (B, N, 3), ``alive`` (B, N) (the UAVs to fill), ``bits`` (B, gx, gy) coverage
    bit masks. The other UAVs get zeros.
    """
    B, N = alive.shape
    gx, gy = bits.shape[1], bits.shape[2]
    w = 2 * half + 1
    for b in range(B):
        for i in range(N):
            if not alive[b, i]:
                for k in range(w * w):
                    out[b, i, k] = 0.0
                continue
            cx = int(math.floor((pos[b, i, 0] - origin_x) / cell))
            cy = int(math.floor((pos[b, i, 1] - origin_y) / cell))
            k = 0
            for dx in range(-half, half + 1):
                ix = cx + dx
                for dy in range(-half, half + 1):
                    iy = cy + dy
                    if ix < 0 or iy < 0 or ix >= gx or iy >= gy:
                        out[b, i, k] = outside
                    elif bits[b, ix, iy] != 0:
                        out[b, i, k] = 1.0
                    else:
                        out[b, i, k] = 0.0
                    k += 1


@njit(cache=True, inline="always")
def _euler(q: np.ndarray) -> tuple[float, float, float]:
    """ZYX Euler angles of a quaternion [w, x, y, z] (the simulation's convention)."""
    w, x, y, z = q[0], q[1], q[2], q[3]
    roll = math.atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y))
    pitch = math.asin(min(1.0, max(-1.0, 2.0 * (w * y - z * x))))
    yaw = math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))
    return roll, pitch, yaw


@njit(cache=True, inline="always")
def _own_part(
    b: int, i: int, pos: np.ndarray, vel: np.ndarray, quat: np.ndarray, omega: np.ndarray,
    centre: np.ndarray, half_extent: np.ndarray, speed: float, rate: float, row: np.ndarray,
) -> None:
    """Write UAV (b, i)'s 12 scaled own values into ``row[0:12]``."""
    for k in range(3):
        row[k] = (pos[b, i, k] - centre[k]) / half_extent[k]
        row[3 + k] = vel[b, i, k] / speed
        row[9 + k] = omega[b, i, k] / rate
    roll, pitch, yaw = _euler(quat[b, i])
    row[6] = roll / math.pi
    row[7] = pitch / math.pi
    row[8] = yaw / math.pi


@njit(cache=True)
def _observe_kernel(
    pos: np.ndarray, vel: np.ndarray, quat: np.ndarray, omega: np.ndarray,
    alive: np.ndarray, rows: np.ndarray, ranges: np.ndarray, reports: np.ndarray,
    detected: np.ndarray, task: np.ndarray, centre: np.ndarray, half_extent: np.ndarray,
    extent: np.ndarray, speed: float, rate: float, max_range: float, clip: float,
    near: float, offsets: np.ndarray, out: np.ndarray,
) -> None:
    """Every part except the coverage window, clipped, for the UAVs with ``rows`` True.

    ``task`` (B, N) are the copies' Eq. 23 flags; ``alive`` decides which teammates are
    shown; ``offsets`` = start of teammates, task, ranges, targets (see ``layout``). Rows
    left out are not written.
    """
    B, N = alive.shape
    M, K = reports.shape[1], ranges.shape[2]
    row = np.empty(out.shape[2])
    t0, tk, tr, tt = offsets[0], offsets[1], offsets[2], offsets[3]
    for b in range(B):
        for i in range(N):
            if not rows[b, i]:
                continue
            _own_part(b, i, pos, vel, quat, omega, centre, half_extent, speed, rate, row)
            o = t0
            for k in range(N):
                if k == i:
                    continue
                if alive[b, k]:
                    scale = 0.0  # 0: per-axis arena extent; else |Δ| + near (one scale)
                    if near > 0.0:
                        for a in range(3):
                            scale += (pos[b, k, a] - pos[b, i, a]) ** 2
                        scale = math.sqrt(scale) + near
                    for a in range(3):
                        rel = pos[b, k, a] - pos[b, i, a]
                        row[o + a] = rel / scale if near > 0.0 else rel / extent[a]
                        row[o + 3 + a] = (vel[b, k, a] - vel[b, i, a]) / (2.0 * speed)
                    row[o + 6] = 1.0
                else:
                    for a in range(7):
                        row[o + a] = 0.0
                o += 7
            row[tk] = 1.0 if task[b, i] else 0.0
            for k in range(K):
                row[tr + k] = ranges[b, i, k] / max_range
            for j in range(M):
                for a in range(3):
                    row[tt + 4 * j + a] = (reports[b, j, a] - pos[b, i, a]) / extent[a]
                row[tt + 4 * j + 3] = 1.0 if detected[b, j] else 0.0
            for k in range(tt + 4 * M):
                out[b, i, k] = min(clip, max(-clip, row[k]))


@njit(cache=True)
def _state_kernel(
    pos: np.ndarray, vel: np.ndarray, quat: np.ndarray, omega: np.ndarray,
    alive: np.ndarray, task: np.ndarray, target_pos: np.ndarray, reports: np.ndarray,
    detected: np.ndarray, bits: np.ndarray, centre: np.ndarray, half_extent: np.ndarray,
    speed: float, rate: float, clip: float, elapsed: np.ndarray, out: np.ndarray,
) -> None:
    """Fill the global states ``out`` (B, state_dim) (layout in the module docstring);
    ``task`` (B, N) are the copies' Eq. 23 flags, ``elapsed`` (B,) each copy's fraction of
    the step limit flown."""
    B, N = alive.shape
    M = reports.shape[1]
    gx, gy = bits.shape[1], bits.shape[2]
    row = np.empty(14)
    for b in range(B):
        o = 0
        for i in range(N):
            if alive[b, i]:
                _own_part(b, i, pos, vel, quat, omega, centre, half_extent, speed, rate, row)
            else:
                row[:12] = 0.0
            row[12] = 1.0 if alive[b, i] else 0.0
            row[13] = 1.0 if task[b, i] else 0.0
            for k in range(14):
                out[b, o + k] = min(clip, max(-clip, row[k]))
            o += 14
        for j in range(M):
            for a in range(3):
                out[b, o + a] = min(clip, max(-clip, (target_pos[b, j, a] - centre[a])
                                              / half_extent[a]))
                out[b, o + 3 + a] = min(clip, max(-clip, (reports[b, j, a] - centre[a])
                                                  / half_extent[a]))
            out[b, o + 6] = 1.0 if detected[b, j] else 0.0
            o += 7
        covered = 0
        for x in range(gx):
            for y in range(gy):
                if bits[b, x, y] != 0:
                    covered += 1
        out[b, o] = covered / (gx * gy)
        out[b, o + 1] = min(clip, elapsed[b])


class ObservationBuilder:
    """Builds every UAV's observation from percepts, and the global state from a batched
    simulation.

    ``scenario`` may be the scenario (the env) or a :class:`~toolkit.knowledge.Briefing`
    (a method); ``task`` defaults to :func:`toolkit.envs.reward.task_flags` of it.
    """

    def __init__(self, scenario: Scenario | Briefing, task: np.ndarray | None = None,
                 entity_rows: Mapping[str, int] | None = None) -> None:
        env = scenario.env
        uav = scenario.uavs
        self.n_uavs = scenario.n_uavs
        self.n_targets = scenario.n_targets
        self.n_beams = uav.range_sensors.count
        self.window = env.coverage_window
        self.task = task_flags(scenario) if task is None else np.asarray(task, dtype=np.bool_)
        bounds = scenario.bounds
        self.centre = bounds.mean(axis=1)
        self.half_extent = 0.5 * (bounds[:, 1] - bounds[:, 0])
        self.extent = bounds[:, 1] - bounds[:, 0]
        self.cruise_speed = uav.cruise_speed
        self.rate_scale = env.body_rate_scale
        self.max_range = uav.range_sensors.max_range
        self.outside = env.outside_cell_value
        self.clip = env.obs_clip
        self.teammate_near = env.teammate_near_scale
        self.max_steps = scenario.timing.max_steps
        self.origin = scenario.arena.grid_origin
        self.cell = scenario.arena.cell_size
        N, M = self.n_uavs, self.n_targets
        self.layout, self.obs_dim = lay_out([
            *OWN_PARTS, ("teammates", TEAMMATE_SIZE * (N - 1)), ("task", 1),
            ("ranges", self.n_beams), ("targets", TARGET_SIZE * M),
            ("coverage", self.window * self.window),
        ])
        U, T = STATE_UAV_SIZE, STATE_TARGET_SIZE
        self.state_dim = N * U + M * T + 2
        # index of each UAV's teammates, in index order: (N, N-1)
        self.state_layout: dict[str, slice] = {
            "uavs": slice(0, N * U),
            "targets": slice(N * U, N * U + T * M),
            "coverage_fraction": slice(self.state_dim - 2, self.state_dim - 1),
            "elapsed_fraction": slice(self.state_dim - 1, self.state_dim),
        }
        """Slices of the state: ``uavs`` (N × [own 12, alive, task]), ``targets`` (M ×
        [true position 3, report 3, detected]), ``coverage_fraction``, ``elapsed_fraction``."""
        L = self.layout
        self._offsets = np.array([L["teammates"].start, L["task"].start, L["ranges"].start,
                                  L["targets"].start], dtype=np.int64)
        self._flat_dim = self.obs_dim
        self.form = "entities" if entity_rows is not None else env.observation
        self.entities: EntitySets | None = None
        """The entity form's rewriter (``env.observation: entities``, or ``entity_rows``
        given: the rows of each set a count-free policy was trained with), else None."""
        if self.form == "entities":
            world = scenario if hasattr(scenario, "boxes") else World(scenario)
            maxima = ({name: getattr(env, field) for name, _, field in ENTITY_PARTS}
                      if entity_rows is None else dict(entity_rows))
            self.entities = EntitySets(self.layout, world.boxes, world.cylinders, self.extent,
                                       maxima, self.clip)
            self.layout, self.obs_dim = self.entities.layout, self.entities.obs_dim

    # ------------------------------------------------------------------ building
    def copy_task(self, task: np.ndarray | None, B: int) -> np.ndarray:
        """The Eq. 23 flags (B, N) of ``B`` copies: ``task`` given per copy (B, N), shared
        (N,), or None for :attr:`task`."""
        flags = np.asarray(self.task if task is None else task, dtype=np.bool_)
        if flags.shape not in ((self.n_uavs,), (B, self.n_uavs)):
            raise ValueError(f"task must have shape {(self.n_uavs,)} or {(B, self.n_uavs)}, "
                             f"got {flags.shape}")
        return np.ascontiguousarray(np.broadcast_to(flags, (B, self.n_uavs)))

    def observe(self, percept: Percept, reports: np.ndarray,
                rows: np.ndarray | None = None, task: np.ndarray | None = None) -> np.ndarray:
        """Observations (B, N, obs_dim) float32 of every UAV (``(N, obs_dim)`` for an
        unbatched percept).

        ``reports`` (B, M, 3) or (M, 3) are the briefed report centres. ``rows`` (B, N) or
        (N,) bool picks the UAVs to observe (default: the alive ones); the others get zeros.
        A UAV lost this step can be included to get its final observation (teammates are
        always shown by their current alive flag). ``task`` replaces :attr:`task` with
        flags per copy (B, N) (an allocator's) or shared (N,).
        """
        single = percept.pos.ndim == 2
        lead = (lambda a: np.asarray(a)[None]) if single else np.asarray
        alive = lead(percept.alive)
        rows = alive if rows is None else lead(rows)
        pos = lead(percept.pos)
        B, N = alive.shape
        obs = np.zeros((B, N, self._flat_dim), dtype=np.float32)
        _observe_kernel(pos, lead(percept.vel), lead(percept.quat), lead(percept.omega), alive,
                        rows, lead(percept.ranges), lead(reports), lead(percept.detected),
                        self.copy_task(task, B), self.centre, self.half_extent, self.extent,
                        self.cruise_speed, self.rate_scale, self.max_range, self.clip,
                        self.teammate_near, self._offsets, obs)
        win = obs[:, :, self._flat_dim - self.window * self.window:]
        coverage_window(pos, rows, lead(percept.coverage_bits), self.origin[0], self.origin[1],
                        self.cell, self.window // 2, self.outside, win)
        np.clip(win, -self.clip, self.clip, out=win)
        if self.entities is not None:
            obs = self.entities.arrange(obs, pos, rows)
        return obs[0] if single else obs

    def state(self, sim: BatchSimulation, task: np.ndarray | None = None) -> np.ndarray:
        """Global states (B, state_dim) float32; ``task`` as for :meth:`observe`."""
        B = sim.alive.shape[0]
        out = np.empty((B, self.state_dim), dtype=np.float32)
        _state_kernel(sim.pos, sim.vel, sim.quat, sim.omega, sim.alive,
                      self.copy_task(task, B), sim.target_pos, sim.reports, sim.detected,
                      sim.coverage_bits, self.centre, self.half_extent, self.cruise_speed,
                      self.rate_scale, self.clip, sim.step_counts / self.max_steps, out)
        return out
