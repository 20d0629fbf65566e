"""A safety filter between any method and the flight controller: a control-barrier-function
QP per UAV on a velocity-level model (Ames et al. 2019, "Control barrier functions: theory
and applications").

Model and barriers. Each UAV is treated as a point that follows its horizontal velocity
command ``v`` (the flight controller tracks it; its altitude is held). A barrier
``h(p) ≥ 0`` marks the safe set; the filter keeps ``ḣ = ∇h·v ≥ −α·h``, so ``h`` can decay at
most exponentially and never crosses zero in the model. The barriers, all horizontal:

* an obstacle (every box or cylinder spanning the UAV's altitude): ``h = d − (r + m_o)``,
  ``d`` its signed distance, ``r`` the airframe's collision radius, ``m_o`` a margin (hard);
* the arena's walls: ``h = x − x_min − m_b`` and the like (hard; leaving the arena loses
  the UAV);
* a teammate: ``h = |p_i − p_j| − (d_safe + m_t)``; every UAV of the team runs the same filter,
  so each takes half: ``n_ij·v_i ≥ −α·h/2`` (reciprocal, from own commands only) (hard);
* the threat zone of a detected target (around where it was last seen):
  ``h = |p − c| − (R + m_z)``, soft: a slack ``s ≥ 0`` priced ``slack_weight`` per m/s in
  the objective (an exact penalty: kept exactly where the hard constraints allow it, given
  up first where they do not). A target not yet detected keeps its zone open: the camera
  must fly over it to find it.

QP per UAV: ``min |v − v_nom|² + w·Σs`` subject to the rows above and ``|v_x|, |v_y| ≤
v_max``, solved with OSQP (one solver per filter, its sparsity fixed, updated per solve). A
command that already satisfies every row is returned unchanged without a solve (it is the
QP's minimiser). When the QP is infeasible (the hard rows contradict each other) or OSQP
fails, the UAV brakes (zero horizontal velocity). ``stats()`` counts ``interventions``
(UAV-decisions whose command changed by more than ``tolerance``) and ``brakes``.

Commands at the ``VELOCITY`` and ``VELOCITY_ALTITUDE`` levels are filtered (their vertical
part is passed through); other levels pass unchanged.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import osqp
import scipy.sparse as sp
from numba import njit

from toolkit.sim.control import CommandLevel, Commands

if TYPE_CHECKING:
    from toolkit.knowledge import Briefing, Percept

#: OSQP statuses accepted as an answer (solved, solved inaccurate).
_SOLVED = (1, 2)


@dataclass(frozen=True)
class ShieldConfig:
    """Settings of the safety filter."""

    alpha: float = 1.0
    """Class-K gain α of every barrier, 1/s: how fast ``h`` may shrink towards zero."""
    obstacle_margin: float = 0.4
    """Kept between airframe and obstacle beyond the collision radius, m."""
    teammate_margin: float = 0.1
    """Kept beyond ``uavs.safety_distance`` between two UAVs, m."""
    bounds_margin: float = 1.0
    """Kept from the arena's side walls, m."""
    threat_margin: float = 0.2
    """Kept beyond a detected target's threat radius, m."""
    slack_weight: float = 1000.0
    """Price of one m/s of threat-zone slack in the QP objective."""
    tolerance: float = 1e-3
    """Change of a command (m/s) that counts as an intervention."""
    max_obstacles: int = 8
    """Nearest obstacles constrained per UAV."""
    max_teammates: int = 9
    """Nearest teammates constrained per UAV."""
    max_threats: int = 4
    """Nearest detected targets' zones constrained per UAV."""


@njit(cache=True)
def obstacle_barriers(
    px: float, py: float, pz: float, boxes: np.ndarray, cyls: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Horizontal signed distances (K,) and their unit gradients (K,2) from a point to every
    obstacle whose vertical extent holds ``pz`` (+inf distance for the others)."""
    k_total = boxes.shape[0] + cyls.shape[0]
    dist = np.full(k_total, np.inf)
    grad = np.zeros((k_total, 2))
    for k in range(boxes.shape[0]):
        box = boxes[k]
        if abs(pz - box[2]) > box[5]:
            continue
        dx, dy = px - box[0], py - box[1]
        c, s = math.cos(box[6]), math.sin(box[6])
        lx, ly = c * dx + s * dy, -s * dx + c * dy
        qx, qy = abs(lx) - box[3], abs(ly) - box[4]
        sx, sy = (1.0 if lx >= 0.0 else -1.0), (1.0 if ly >= 0.0 else -1.0)
        if qx > 0.0 or qy > 0.0:
            ox, oy = max(qx, 0.0), max(qy, 0.0)
            norm = math.sqrt(ox * ox + oy * oy)
            gx, gy = sx * ox / norm, sy * oy / norm
            dist[k] = norm
        elif qx > qy:
            gx, gy = sx, 0.0
            dist[k] = qx
        else:
            gx, gy = 0.0, sy
            dist[k] = qy
        grad[k, 0] = c * gx - s * gy
        grad[k, 1] = s * gx + c * gy
    for k in range(cyls.shape[0]):
        cyl = cyls[k]
        if pz < cyl[3] or pz > cyl[4]:
            continue
        dx, dy = px - cyl[0], py - cyl[1]
        r = math.hypot(dx, dy)
        o = boxes.shape[0] + k
        dist[o] = r - cyl[2]
        if r > 1e-9:
            grad[o, 0], grad[o, 1] = dx / r, dy / r
        else:
            grad[o, 0] = 1.0
    return dist, grad


class BarrierQP:
    """One OSQP problem of fixed sparsity: ``min |v − v_nom|² + w·Σs`` over ``v ∈ R²`` and
    ``s ∈ R^T``, with ``H`` hard rows ``a·v ≥ b``, ``T`` soft rows ``a·v + s_t ≥ b``,
    ``s ≥ 0`` and ``|v_x|, |v_y| ≤ v_max``. Unused rows are left free."""

    def __init__(self, n_hard: int, n_soft: int, slack_weight: float) -> None:
        self.n_hard, self.n_soft = n_hard, n_soft
        self.weight = float(slack_weight)
        nv = 2 + n_soft
        rows = 2 + n_soft + n_hard + n_soft
        mask = np.zeros((rows, nv), dtype=bool)
        mask[0, 0] = mask[1, 1] = True
        for t in range(n_soft):
            mask[2 + t, 2 + t] = True
        hard = slice(2 + n_soft, 2 + n_soft + n_hard)
        soft = slice(2 + n_soft + n_hard, rows)
        mask[hard, :2] = True
        mask[soft, :2] = True
        for t in range(n_soft):
            mask[2 + n_soft + n_hard + t, 2 + t] = True
        self._mask_f = mask.ravel(order="F")
        self._hard, self._soft = hard, soft
        self._A = np.zeros((rows, nv))
        self._A[0, 0] = self._A[1, 1] = 1.0
        for t in range(n_soft):
            self._A[2 + t, 2 + t] = 1.0
            self._A[2 + n_soft + n_hard + t, 2 + t] = 1.0
        pattern = sp.csc_matrix(mask.astype(float))
        p = sp.csc_matrix((np.full(2, 2.0), (np.arange(2), np.arange(2))), shape=(nv, nv))
        self._q = np.zeros(nv)
        self._q[2:] = self.weight
        self._l = np.full(rows, -np.inf)
        self._u = np.full(rows, np.inf)
        self._l[2:2 + n_soft] = 0.0
        self._solver = osqp.OSQP()
        self._solver.setup(p, self._q, pattern, self._l, self._u, verbose=False,
                           eps_abs=1e-5, eps_rel=1e-5, polishing=True, max_iter=1000)

    def solve(self, v_nom: np.ndarray, hard_a: np.ndarray, hard_b: np.ndarray,
              soft_a: np.ndarray, soft_b: np.ndarray, v_max: float) -> np.ndarray | None:
        """The filtered velocity (2,), or None when the hard rows are infeasible."""
        A, lo, up = self._A, self._l, self._u
        nh, ns = len(hard_b), len(soft_b)
        A[self._hard, :2] = 0.0
        A[self._soft, :2] = 0.0
        lo[self._hard] = -np.inf
        lo[self._soft] = -np.inf
        h0, s0 = self._hard.start, self._soft.start
        A[h0:h0 + nh, :2] = hard_a
        lo[h0:h0 + nh] = hard_b
        A[s0:s0 + ns, :2] = soft_a
        lo[s0:s0 + ns] = soft_b
        lo[:2], up[:2] = -v_max, v_max
        self._q[:2] = -2.0 * np.asarray(v_nom, dtype=np.float64)
        self._solver.update(q=self._q, l=lo, u=up, Ax=A.ravel(order="F")[self._mask_f])
        result = self._solver.solve(raise_error=False)
        if result.info.status_val not in _SOLVED or not np.all(np.isfinite(result.x[:2])):
            return None
        return np.array(result.x[:2], dtype=np.float64)


def _as_rows(rows: list[np.ndarray]) -> np.ndarray:
    """Constraint gradients as an (R, 2) array (R may be 0)."""
    return np.array(rows, dtype=np.float64).reshape(-1, 2)


def _satisfied(v: np.ndarray, a: np.ndarray, b: np.ndarray) -> bool:
    """Whether ``a·v ≥ b`` holds for every row (with a little round-off room)."""
    return bool(np.all(a @ v >= b - 1e-9)) if len(b) else True


class SafetyFilter:
    """The barrier filter of one team (see the module docstring); ``reset`` per episode."""

    def __init__(self, cfg: ShieldConfig | None = None) -> None:
        self.cfg = cfg or ShieldConfig()
        self.interventions = 0
        self.brakes = 0
        self._brief: Briefing | None = None

    def reset(self, briefing: Briefing) -> None:
        """Read the map, the airframe and the team's limits; clear the counters."""
        cfg = self.cfg
        self._brief = briefing
        self._boxes = np.ascontiguousarray(briefing.boxes, dtype=np.float64)
        self._cyls = np.ascontiguousarray(briefing.cylinders, dtype=np.float64)
        self._bounds = np.asarray(briefing.bounds, dtype=np.float64)
        self._r_obs = float(briefing.params.collision_radius) + cfg.obstacle_margin
        self._d_team = float(briefing.uavs.safety_distance) + cfg.teammate_margin
        self._r_threat = np.asarray(briefing.threat_radius, dtype=np.float64) + cfg.threat_margin
        self.v_max = float(briefing.uavs.cruise_speed)
        n_team = min(cfg.max_teammates, briefing.n_uavs - 1)
        self._qp = BarrierQP(cfg.max_obstacles + n_team + 4, cfg.max_threats, cfg.slack_weight)
        self._n_team = n_team
        self.interventions = 0
        self.brakes = 0

    def stats(self) -> dict[str, float]:
        """Counters of the episode so far: ``interventions`` and ``brakes``."""
        return {"interventions": float(self.interventions), "brakes": float(self.brakes)}

    # ------------------------------------------------------------------ constraint rows
    def rows(self, i: int, percept: Percept) -> tuple[np.ndarray, np.ndarray, np.ndarray,
                                                      np.ndarray]:
        """UAV ``i``'s hard rows ``(a, b)`` and soft rows ``(a, b)``: ``a·v ≥ b``."""
        cfg, alpha = self.cfg, self.cfg.alpha
        pos = np.asarray(percept.pos, dtype=np.float64)
        p = pos[i]
        reach = (math.sqrt(2.0) * self.v_max) / alpha  # beyond: no |v| ≤ v_max violates it
        hard_a: list[np.ndarray] = []
        hard_b: list[float] = []
        dist, grad = obstacle_barriers(p[0], p[1], p[2], self._boxes, self._cyls)
        h = dist - self._r_obs
        for k in np.argsort(h, kind="stable")[: cfg.max_obstacles]:
            if h[k] < reach:
                hard_a.append(grad[k])
                hard_b.append(-alpha * h[k])
        lo, hi = self._bounds[:2, 0] + cfg.bounds_margin, self._bounds[:2, 1] - cfg.bounds_margin
        for axis in range(2):
            e = np.zeros(2)
            e[axis] = 1.0
            if p[axis] - lo[axis] < reach:
                hard_a.append(e)
                hard_b.append(-alpha * (p[axis] - lo[axis]))
            if hi[axis] - p[axis] < reach:
                hard_a.append(-e)
                hard_b.append(-alpha * (hi[axis] - p[axis]))
        alive = np.asarray(percept.alive, dtype=bool)
        others = np.flatnonzero(alive & (np.arange(len(alive)) != i))
        if len(others):
            delta = p[None, :2] - pos[others, :2]
            sep = np.linalg.norm(delta, axis=1)
            for k in np.argsort(sep, kind="stable")[: self._n_team]:
                h_ij = sep[k] - self._d_team
                if h_ij < 2.0 * reach:
                    n = delta[k] / sep[k] if sep[k] > 1e-9 else np.array([1.0, 0.0])
                    hard_a.append(n)
                    hard_b.append(-0.5 * alpha * h_ij)
        soft_a: list[np.ndarray] = []
        soft_b: list[float] = []
        centres = self._threat_centres(percept)
        if len(centres):
            idx, c = centres
            delta = p[None, :2] - c
            sep = np.linalg.norm(delta, axis=1)
            h_z = sep - self._r_threat[idx]
            for k in np.argsort(h_z, kind="stable")[: cfg.max_threats]:
                if h_z[k] < reach:
                    n = delta[k] / sep[k] if sep[k] > 1e-9 else np.array([1.0, 0.0])
                    soft_a.append(n)
                    soft_b.append(-alpha * h_z[k])
        return (_as_rows(hard_a), np.array(hard_b, dtype=np.float64),
                _as_rows(soft_a), np.array(soft_b, dtype=np.float64))

    @staticmethod
    def _threat_centres(percept: Percept) -> tuple[np.ndarray, np.ndarray] | tuple[()]:
        """Detected targets (index, (T,2) last seen position); ``()`` when none is."""
        detected = np.flatnonzero(np.asarray(percept.detected, dtype=bool))
        if len(detected) == 0:
            return ()
        seen = np.asarray(percept.seen_pos, dtype=np.float64)[detected, :2]
        first = np.asarray(percept.detect_pos, dtype=np.float64)[detected, :2]
        centre = np.where(np.isfinite(seen), seen, first)
        keep = np.all(np.isfinite(centre), axis=1)
        return detected[keep], centre[keep]

    # ------------------------------------------------------------------ filtering
    def velocity(self, i: int, v_nom: np.ndarray, percept: Percept) -> tuple[np.ndarray, bool]:
        """UAV ``i``'s filtered horizontal velocity (2,) and whether it had to brake."""
        hard_a, hard_b, soft_a, soft_b = self.rows(i, percept)
        v_nom = np.asarray(v_nom, dtype=np.float64)
        inside_box = bool(np.all(np.abs(v_nom) <= self.v_max + 1e-9))
        if inside_box and _satisfied(v_nom, hard_a, hard_b) and _satisfied(v_nom, soft_a, soft_b):
            return v_nom.copy(), False
        v = self._qp.solve(v_nom, hard_a, hard_b, soft_a, soft_b, self.v_max)
        if v is None:
            return np.zeros(2), True
        return v, False

    def filter(self, commands: Commands, percept: Percept) -> Commands:
        """``commands`` with every alive UAV's velocity command made safe (module doc)."""
        if self._brief is None:
            raise RuntimeError("reset() must be called before filter()")
        level = np.asarray(commands.level)
        values = np.array(commands.values, dtype=np.float64, copy=True)
        alive = np.asarray(percept.alive, dtype=bool)
        velocity_levels = (int(CommandLevel.VELOCITY), int(CommandLevel.VELOCITY_ALTITUDE))
        for i in np.flatnonzero(alive):
            if int(level[i]) not in velocity_levels:
                continue
            v_nom = values[i, :2].copy()
            v, braked = self.velocity(int(i), v_nom, percept)
            if braked:
                self.brakes += 1
            if braked or np.max(np.abs(v - v_nom)) > self.cfg.tolerance:
                self.interventions += 1
            values[i, :2] = v
        return Commands(level=level.copy(), values=values)
