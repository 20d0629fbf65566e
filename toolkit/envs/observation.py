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
                               extent (3), relative velocity / (2·cruise speed) (3), alive
                               flag (1); a lost teammate's seven values are all 0
task       1                   Eq. 23 flag: 1 = high-value group (fixed allocation of
                               :func:`toolkit.envs.reward.task_flags`)
ranges     K                   range readings / max range (1 = nothing within reach)
targets    4·M                 per target: (reported centre − position) / arena extent (3)
                               and its Eq. 25 detected flag (1)
coverage   W·W                 Eq. 24 window of the coverage-history grid centred on the
                               UAV's cell, row-major with x along rows: 1 = already
                               scouted by any UAV, 0 = not yet, cells outside the arena
                               read ``env.outside_cell_value``
========== =================== ==========================================================

Every value is clipped to ``±env.obs_clip`` (the observation space's bounds); parts are
scaled to about [−1, 1] in normal flight. The observation of a lost UAV is all zeros.

The global state (for centralised mixers) concatenates, for every UAV, its own part (12),
alive flag and task flag; for every target its true position and reported centre (both
scaled like ``own_pos``) and detected flag; then the covered fraction of the grid and the
elapsed fraction of the episode.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
from numba import njit

from toolkit.envs.reward import task_flags

if TYPE_CHECKING:
    from toolkit.scenario import Scenario
    from toolkit.sim.simulation import BatchSimulation

OWN_SIZE = 12
"""Length of a UAV's own part (position, velocity, attitude, body rates)."""
TEAMMATE_SIZE = 7
"""Length of one teammate's part (relative position, relative velocity, alive)."""
TARGET_SIZE = 4
"""Length of one target's part (vector to its report, detected flag)."""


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

    ``pos`` (B, N, 3), ``alive`` (B, N), ``bits`` (B, gx, gy) coverage bit masks. Lost
    UAVs get zeros.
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


class ObservationBuilder:
    """Builds every UAV's observation and the global state from a batched simulation."""

    def __init__(self, scenario: Scenario, task: np.ndarray | None = None) -> None:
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
        self.max_steps = scenario.timing.max_steps
        self.origin = scenario.arena.grid_origin
        self.cell = scenario.arena.cell_size
        N, M = self.n_uavs, self.n_targets
        sizes = [
            ("own_pos", 3), ("own_vel", 3), ("own_att", 3), ("own_rate", 3),
            ("teammates", TEAMMATE_SIZE * (N - 1)), ("task", 1), ("ranges", self.n_beams),
            ("targets", TARGET_SIZE * M), ("coverage", self.window * self.window),
        ]
        self.layout: dict[str, slice] = {}
        start = 0
        for name, size in sizes:
            self.layout[name] = slice(start, start + size)
            start += size
        self.obs_dim = start
        self.state_dim = N * (OWN_SIZE + 2) + M * 7 + 2
        # index of each UAV's teammates, in index order: (N, N-1)
        self.mates = np.array([[j for j in range(N) if j != i] for i in range(N)],
                              dtype=np.int64).reshape(N, max(N - 1, 0))

    # ------------------------------------------------------------------ parts
    def _own(self, sim: BatchSimulation) -> np.ndarray:
        """Own part (B, N, 12), scaled."""
        own = np.empty(sim.alive.shape + (OWN_SIZE,))
        own[..., 0:3] = (sim.pos - self.centre) / self.half_extent
        own[..., 3:6] = sim.vel / self.cruise_speed
        own[..., 6:9] = sim.euler / np.pi
        own[..., 9:12] = sim.omega / self.rate_scale
        return own

    def observe(self, sim: BatchSimulation) -> np.ndarray:
        """Observations (B, N, obs_dim) float32 of every UAV (zeros for lost UAVs)."""
        alive = sim.alive
        B, N = alive.shape
        L = self.layout
        obs = np.empty((B, N, self.obs_dim))
        obs[..., :OWN_SIZE] = self._own(sim)
        pos, vel = sim.pos, sim.vel
        if N > 1:
            mp = pos[:, self.mates]  # (B, N, N-1, 3)
            mv = vel[:, self.mates]
            ma = alive[:, self.mates]
            team = np.empty((B, N, N - 1, TEAMMATE_SIZE))
            team[..., 0:3] = (mp - pos[:, :, None, :]) / self.extent
            team[..., 3:6] = (mv - vel[:, :, None, :]) / (2.0 * self.cruise_speed)
            team[..., 6] = 1.0
            team *= ma[..., None]
            obs[..., L["teammates"]] = team.reshape(B, N, -1)
        obs[..., L["task"]] = self.task[None, :, None]
        obs[..., L["ranges"]] = sim.ranges / self.max_range
        tg = np.empty((B, N, self.n_targets, TARGET_SIZE))
        tg[..., 0:3] = (sim.reports[:, None, :, :] - pos[:, :, None, :]) / self.extent
        tg[..., 3] = sim.detected[:, None, :]
        obs[..., L["targets"]] = tg.reshape(B, N, -1)
        win = np.empty((B, N, self.window * self.window))
        coverage_window(pos, alive, sim.coverage_bits, self.origin[0], self.origin[1],
                        self.cell, self.window // 2, self.outside, win)
        obs[..., L["coverage"]] = win
        np.clip(obs, -self.clip, self.clip, out=obs)
        obs *= alive[..., None]
        return obs.astype(np.float32)

    def state(self, sim: BatchSimulation) -> np.ndarray:
        """Global states (B, state_dim) float32."""
        alive = sim.alive
        B, N = alive.shape
        per_uav = np.empty((B, N, OWN_SIZE + 2))
        per_uav[..., :OWN_SIZE] = self._own(sim) * alive[..., None]
        per_uav[..., OWN_SIZE] = alive
        per_uav[..., OWN_SIZE + 1] = self.task[None, :]
        per_tgt = np.empty((B, self.n_targets, 7))
        per_tgt[..., 0:3] = (sim.target_pos - self.centre) / self.half_extent
        per_tgt[..., 3:6] = (sim.reports - self.centre) / self.half_extent
        per_tgt[..., 6] = sim.detected
        covered = (sim.coverage_bits != 0).mean(axis=(1, 2))
        elapsed = np.full(B, sim.step_count / self.max_steps)
        out = np.concatenate(
            [per_uav.reshape(B, -1), per_tgt.reshape(B, -1), covered[:, None],
             elapsed[:, None]], axis=1)
        np.clip(out, -self.clip, self.clip, out=out)
        return out.astype(np.float32)
