"""The per-UAV reward of recon_v0 (paper Eqs. 26-32) as a pure function of simulation state.

``r_i = e1·r_safe + e2·r_priority + e3·r_speed + e4·r_guide + e5·r_finish`` with every
number taken from ``scenario.reward`` (:class:`toolkit.scenario.RewardConfig`). The terms,
for a UAV ``i`` that was alive at the start of the decision step (a UAV lost earlier gets
0 for every term; a UAV lost during the step gets the terms of the state it was lost in):

``r_safe = r_collision + r_out + r_proximity + r_separation``
    * ``r_collision = collision_penalty`` (once, not per cause) when any of: the horizontal
      distance from the UAV's centre to an obstacle whose height range spans the UAV's
      altitude is ≤ ``obstacle_distance``; the 3-D distance to a teammate alive at the start
      of the step is ≤ ``teammate_distance_factor · uavs.safety_distance``; the 3-D distance
      to a target's true position is ≤ ``target_distance``; or the simulation reports that
      the UAV crashed during the step. The target condition is 3-D on purpose: the camera
      must pass within a fraction of a metre *horizontally* of a target to detect it, so a
      horizontal test would punish every detection.
    * ``r_out = out_of_bounds_penalty`` when the UAV is outside the arena box (or the
      simulation flagged it out of bounds during the step).
    * ``loss_penalty`` is added once, on the step the UAV is lost: to ``r_collision`` for
      a crash, to ``r_out`` for leaving the arena (0 by default; the paper's episodes end
      at a collision, so a loss there also forfeits everything still to come).
    * ``r_proximity = target_proximity_penalty`` when the UAV is horizontally inside some
      target's threat radius (counter-reconnaissance), once however many zones it is in.
    * ``r_separation = Φ_i(end) − Φ_i(start)`` with ``Φ_i = −separation_gain · Σ_k max(0,
      1 − d_ik / separation_distance)`` over the teammates ``k`` alive at the start of the
      step (not in the paper; ``separation_gain`` 0 turns it off). It is a potential
      difference: approaching a teammate inside the range costs, leaving pays it back, so
      it warns several steps before contact without changing which policies are optimal.
      A teammate lost during the step is measured where it was lost, and the pair is gone
      from the next step on, so a crash never repays the potential.

``r_speed`` (Eq. 29)
    ``backward_penalty`` when both ``v_x < −backward_speed_threshold`` and
    ``v_y < −backward_speed_threshold`` (flying back towards the start corner), otherwise
    ``speed_gain · |v_xy|``. The threshold keeps hovering jitter from being punished.

``r_guide`` (Eqs. 27-28)
    ``max(0, M − Σ_j d_ij / (guide_distance_scale · M))`` with ``d_ij`` the horizontal
    distance from UAV i to target j's *reported* centre (all M reports, detected or not).
    Scale: the term is positive only while ``Σ_j d_ij < guide_distance_scale · M²`` (40 m for
    the paper's M = 2 and scale 10), so in a 40 m arena it pays only near the reports; its
    maximum, reached on top of all reports at once, is M per step.

``r_priority`` (the paper names it, does not define it; it separates high from low value)
    Progress towards the UAV's own value group's work: let ``j`` be the undetected target
    of the UAV's task group (Eq. 23 flag, see :func:`task_flags`; all targets when the
    group has none) whose report is horizontally nearest to the UAV at the start of the
    step. ``r_priority = priority_gain · (value_j / max value) · (d_before − d_after) /
    (cruise_speed · decision_dt)``: +priority_gain·share for a full decision period flown
    straight at a top-value report, negative for flying away, 0 when the group's targets
    are all detected (``priority_split: flat`` drops the ``value_j / max value`` factor;
    ``priority_when_done: others`` then takes the nearest undetected target of any group).
    It is a potential-difference term, so it shapes without changing
    which policies are optimal for the other terms. ``priority_distance: geodesic``
    measures ``d`` along the shortest path that keeps ``priority_clearance`` (default
    ``obstacle_distance``) from every obstacle (:mod:`toolkit.envs.geodesic`) instead of
    the straight line, so flying around an obstacle is progress rather than a loss.

``r_finish`` (the paper gives no value)
    On the decision step a target is first detected by the team, ``finish_reward ·
    value_j / Σ value`` (``finish_split: value_share``, the team collects ``finish_reward``
    in total when every target is detected) or ``finish_reward`` (``finish_split: flat``,
    every target pays the same) is paid once, split equally between the UAVs that saw it
    for the first time during that step.

This module imports only numpy, numba and the simulation's kernels (no gymnasium or
pettingzoo) so the evaluation harness can score every method with it.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING

import numpy as np
from numba import njit

from toolkit.envs.geodesic import GeodesicField, straight_distances
from toolkit.sim.world import horizontal_obstacle_distance

if TYPE_CHECKING:
    from toolkit.knowledge import Briefing
    from toolkit.scenario import RewardConfig, Scenario
    from toolkit.sim.simulation import BatchSimulation, Simulation

TERMS: tuple[str, ...] = (
    "safe", "collision", "out", "proximity", "separation", "priority", "speed", "guide",
    "finish",
)
"""Names of the unweighted terms returned by :func:`compute_rewards` (plus ``"total"``)."""


def task_flags(scenario: Scenario | Briefing) -> np.ndarray:
    """The Eq. 23 task flag of every UAV (N,) bool: True = high-value group.

    A fixed allocation computed before take-off: from the scenario's target positions, or,
    given a :class:`~toolkit.knowledge.Briefing` (what a method knows), from its reports.
    The high-value group has ``n_high`` UAVs: the sum of ``required_uavs`` over the high-
    value targets, capped so that at least one UAV is left for the low-value group when
    there are low-value targets, and at least one UAV joins the high-value group when there
    are high-value targets. Which UAVs, ``env.task_allocation`` says: ``order`` takes the
    first ``n_high`` in scenario order; ``nearest`` takes the group split with the least
    total horizontal distance from each UAV's start to the nearest target of its group
    (first in ``itertools.combinations`` order on a tie). A least-total-distance matching
    never has two crossing start-to-target lines (uncrossing two shortens them by the
    triangle inequality), so the groups do not fly through each other on the way out.
    """
    if hasattr(scenario, "reports"):
        targets = np.asarray(scenario.reports, dtype=np.float64)[:, :2]
    else:
        targets = np.array([t.position[:2] for t in scenario.targets], dtype=np.float64)
    starts = np.array([s.position for s in scenario.uavs.starts], dtype=np.float64)[:, :2]
    high = np.array([t.value_class == "high" for t in scenario.targets], dtype=bool)
    required = np.array([t.required_uavs for t in scenario.targets], dtype=np.int64)
    return _allocate(starts, targets, high, required, scenario.env.task_allocation)


def _allocate(starts: np.ndarray, targets: np.ndarray, high: np.ndarray, required: np.ndarray,
              allocation: str) -> np.ndarray:
    """The Eq. 23 flags (N,) of UAVs at ``starts`` (N,2) for targets at ``targets`` (M,2)."""
    n = len(starts)
    req_high = int(required[high].sum())
    any_high = bool(high.any())
    any_low = bool((~high).any())
    n_high = min(req_high, n - (1 if any_low else 0))
    if any_high:
        n_high = max(n_high, 1)
    n_high = max(0, min(n, n_high))
    flags = np.zeros(n, dtype=np.bool_)
    if allocation == "order" or n_high in (0, n):
        flags[:n_high] = True
        return flags
    dist = np.linalg.norm(starts[:, None, :] - targets[None, :, :], axis=2)
    to_high = dist[:, high].min(axis=1) if high.any() else np.zeros(n)
    to_low = dist[:, ~high].min(axis=1) if (~high).any() else np.zeros(n)
    best = min(itertools.combinations(range(n), n_high),
               key=lambda group: to_low.sum() + sum(to_high[i] - to_low[i] for i in group))
    flags[list(best)] = True
    return flags


def task_groups(task: np.ndarray, high: np.ndarray) -> np.ndarray:
    """The targets (…, N, M) of each UAV's task group, from its Eq. 23 flags ``task``
    (…, N) and the targets' value classes ``high`` (M,); a group without targets of its
    class works on all targets."""
    group = np.asarray(task, dtype=np.bool_)[..., None] == np.asarray(high, dtype=np.bool_)
    group[~group.any(axis=-1)] = True
    return group


@dataclass(frozen=True)
class RewardContext:
    """Per-scenario constants of the reward, computed once (see :meth:`from_scenario`)."""

    cfg: RewardConfig
    task: np.ndarray  #: (N,) or per copy (B, N) bool, Eq. 23 flag (True = high-value group)
    group: np.ndarray  #: (N, M) or per copy (B, N, M) bool, targets of each UAV's task group
    finish_share: np.ndarray  #: (M,) multiplier of finish_reward per target (finish_split)
    priority_share: np.ndarray  #: (M,) multiplier of priority_gain per target (priority_split)
    teammate_distance: float  #: m, teammate_distance_factor · safety_distance
    step_distance: float  #: m, cruise_speed · decision_dt
    bounds: np.ndarray  #: (3, 2) arena bounds
    threat_radius: np.ndarray  #: (M,) m
    geodesic: GeodesicField | None = None  #: r_priority's path lengths (priority_distance)
    constants: np.ndarray = field(default_factory=lambda: np.zeros(0))  #: packed numbers
    high: np.ndarray = field(default_factory=lambda: np.zeros(0, np.bool_))  #: (M,) high value

    def __post_init__(self) -> None:
        object.__setattr__(self, "constants", _constants(self))

    @classmethod
    def from_scenario(
        cls, scenario: Scenario, cfg: RewardConfig | None = None, task: np.ndarray | None = None
    ) -> RewardContext:
        """Build it; ``cfg`` defaults to ``scenario.reward``, ``task`` to :func:`task_flags`."""
        cfg = scenario.reward if cfg is None else cfg
        task = task_flags(scenario) if task is None else np.asarray(task, dtype=np.bool_)
        high = np.array([t.value_class == "high" for t in scenario.targets], dtype=np.bool_)
        value = np.array([t.value for t in scenario.targets], dtype=np.float64)
        return cls(
            cfg=cfg,
            task=task,
            group=task_groups(task, high),
            high=high,
            finish_share=value / value.sum() if cfg.finish_split == "value_share"
            else np.ones_like(value),
            priority_share=value / value.max() if cfg.priority_split == "value"
            else np.ones_like(value),
            teammate_distance=cfg.teammate_distance_factor * scenario.uavs.safety_distance,
            step_distance=scenario.uavs.cruise_speed * scenario.timing.decision_dt,
            bounds=scenario.bounds,
            threat_radius=np.array([t.threat_radius for t in scenario.targets]),
            geodesic=GeodesicField(scenario, cfg.obstacle_distance
                                   if cfg.priority_clearance is None else cfg.priority_clearance)
            if cfg.priority_distance == "geodesic" else None,
        )

    def with_task(self, task: np.ndarray) -> RewardContext:
        """The same context with Eq. 23 flags ``task``: (N,) shared or (B, N) per copy."""
        task = np.array(task, dtype=np.bool_)
        return replace(self, task=task, group=task_groups(task, self.high))

    def copy_groups(self, B: int) -> np.ndarray:
        """The task groups (B, N, M) of ``B`` copies (shared ones repeated)."""
        n, m = self.group.shape[-2:]
        if self.group.ndim == 3 and self.group.shape[0] != B:
            raise ValueError(f"the context holds groups of {self.group.shape[0]} copies, not {B}")
        return np.ascontiguousarray(np.broadcast_to(self.group, (B, n, m)))

    def report_distances(self, pos: np.ndarray, reports: np.ndarray) -> np.ndarray:
        """r_priority's distances (B, N, M) from positions (B, N, 3) to reports (B, M, 3)."""
        if self.geodesic is not None:
            return self.geodesic.distances(pos, reports)
        out = np.empty(pos.shape[:2] + reports.shape[1:2])
        straight_distances(pos, reports, out)
        return out


@dataclass(frozen=True)
class RewardSnapshot:
    """What the reward needs from the start of a decision step (batched, B leading)."""

    pos: np.ndarray  #: (B, N, 3) UAV positions, m
    alive: np.ndarray  #: (B, N) bool
    collided: np.ndarray  #: (B, N) bool
    out_of_bounds: np.ndarray  #: (B, N) bool
    detected: np.ndarray  #: (B, M) bool
    detected_by: np.ndarray  #: (B, N, M) bool


def _batch(sim: Simulation | BatchSimulation) -> tuple[BatchSimulation, bool]:
    """The batched simulation behind ``sim`` and whether outputs drop the copy axis."""
    inner = getattr(sim, "batch", None)
    return (inner, True) if inner is not None else (sim, False)  # type: ignore[return-value]


def snapshot(sim: Simulation | BatchSimulation) -> RewardSnapshot:
    """Copy the state the next :func:`compute_rewards` call compares against."""
    b, _ = _batch(sim)
    return RewardSnapshot(
        pos=b.pos.copy(),
        alive=b.alive.copy(),
        collided=b.collided.copy(),
        out_of_bounds=b.out_of_bounds.copy(),
        detected=b.detected.copy(),
        detected_by=b.detected_by.copy(),
    )


# Order of the constants packed for the kernel (RewardContext.constants).
_C_NAMES = (
    "collision_penalty", "out_of_bounds_penalty", "target_proximity_penalty",
    "obstacle_distance", "teammate_distance", "target_distance", "speed_gain",
    "backward_penalty", "backward_speed_threshold", "guide_distance_scale", "finish_reward",
    "priority_gain", "step_distance", "w_safe", "w_priority", "w_speed", "w_guide", "w_finish",
    "loss_penalty", "priority_others", "separation_gain", "separation_distance",
)


def _constants(ctx: RewardContext) -> np.ndarray:
    """Pack the context's numbers in :data:`_C_NAMES` order for :func:`_reward_kernel`."""
    c, w = ctx.cfg, ctx.cfg.weights
    extra = {"teammate_distance": ctx.teammate_distance, "step_distance": ctx.step_distance,
             "w_safe": w.safe, "w_priority": w.priority, "w_speed": w.speed,
             "w_guide": w.guide, "w_finish": w.finish,
             "priority_others": 1.0 if c.priority_when_done == "others" else 0.0}
    return np.array([extra[k] if k in extra else getattr(c, k) for k in _C_NAMES],
                    dtype=np.float64)


@njit(cache=True)
def _reward_kernel(
    prev_pos: np.ndarray, pos: np.ndarray, vel: np.ndarray,
    prev_alive: np.ndarray, alive: np.ndarray, prev_collided: np.ndarray,
    collided: np.ndarray, prev_oob: np.ndarray, oob: np.ndarray, h_obs: np.ndarray,
    target_pos: np.ndarray, reports: np.ndarray, prev_detected: np.ndarray,
    detected: np.ndarray, prev_detby: np.ndarray, detby: np.ndarray, group: np.ndarray,
    finish_share: np.ndarray, priority_share: np.ndarray, threat_radius: np.ndarray,
    bounds: np.ndarray, dist_prev: np.ndarray, dist_now: np.ndarray, c: np.ndarray,
    out: np.ndarray,
) -> None:
    """Fill ``out`` (10, B, N) with the terms in :data:`TERMS` order, then the total.

    ``group`` (B, N, M): the targets of each UAV's task group. ``dist_prev`` / ``dist_now``
    (B, N, M): r_priority's distances to the reports at the start and the end of the step."""
    B, N = alive.shape
    M = target_pos.shape[1]
    out[:] = 0.0
    finders = np.zeros(M)
    for b in range(B):
        for j in range(M):
            finders[j] = 0.0
            if detected[b, j] and not prev_detected[b, j]:
                for i in range(N):
                    if detby[b, i, j] and not prev_detby[b, i, j]:
                        finders[j] += 1.0
        for i in range(N):
            if not prev_alive[b, i]:
                continue
            px, py, pz = pos[b, i, 0], pos[b, i, 1], pos[b, i, 2]
            # r_safe: collision (obstacle, teammate, target, crash), out of bounds, threat
            near = h_obs[b, i] <= c[3]
            separation = 0.0
            for k in range(N):
                if k != i and prev_alive[b, k]:
                    dx = pos[b, k, 0] - px
                    dy = pos[b, k, 1] - py
                    dz = pos[b, k, 2] - pz
                    d_now = math.sqrt(dx * dx + dy * dy + dz * dz)
                    if d_now <= c[4]:
                        near = True
                    if c[20] > 0.0:
                        d_prev = math.sqrt((prev_pos[b, k, 0] - prev_pos[b, i, 0]) ** 2
                                           + (prev_pos[b, k, 1] - prev_pos[b, i, 1]) ** 2
                                           + (prev_pos[b, k, 2] - prev_pos[b, i, 2]) ** 2)
                        separation += c[20] * (max(0.0, 1.0 - d_prev / c[21])
                                               - max(0.0, 1.0 - d_now / c[21]))
            in_zone = False
            for j in range(M):
                dx = target_pos[b, j, 0] - px
                dy = target_pos[b, j, 1] - py
                dz = target_pos[b, j, 2] - pz
                if dx * dx + dy * dy + dz * dz <= c[5] * c[5]:
                    near = True
                if math.sqrt(dx * dx + dy * dy) < threat_radius[j]:
                    in_zone = True
            if collided[b, i] and not prev_collided[b, i] and not alive[b, i]:
                near = True
            outside = (oob[b, i] and not prev_oob[b, i]) or (
                px < bounds[0, 0] or px > bounds[0, 1] or py < bounds[1, 0]
                or py > bounds[1, 1] or pz < bounds[2, 0] or pz > bounds[2, 1])
            collision = c[0] if near else 0.0
            out_pen = c[1] if outside else 0.0
            if not alive[b, i]:  # lost during this step: the crash or the exit pays the loss
                if collided[b, i]:
                    collision += c[18]
                else:
                    out_pen += c[18]
            proximity = c[2] if in_zone else 0.0
            safe = collision + out_pen + proximity + separation
            # r_speed
            vx, vy = vel[b, i, 0], vel[b, i, 1]
            if vx < -c[8] and vy < -c[8]:
                speed = c[7]
            else:
                speed = c[6] * math.sqrt(vx * vx + vy * vy)
            # r_guide and r_priority (horizontal distances to the reports)
            total_d = 0.0
            best_j = -1
            best_prev = np.inf
            for j in range(M):
                rx, ry = reports[b, j, 0], reports[b, j, 1]
                total_d += math.sqrt((px - rx) ** 2 + (py - ry) ** 2)
                if group[b, i, j] and not prev_detected[b, j] and dist_prev[b, i, j] < best_prev:
                    best_prev = dist_prev[b, i, j]
                    best_j = j
            if best_j < 0 and c[19] > 0.0:  # the group's work is done: help with the rest
                for j in range(M):
                    if not prev_detected[b, j] and dist_prev[b, i, j] < best_prev:
                        best_prev = dist_prev[b, i, j]
                        best_j = j
            guide = max(0.0, M - total_d / (c[9] * M))
            priority = 0.0
            if best_j >= 0:
                priority = (c[11] * priority_share[best_j]
                            * (best_prev - dist_now[b, i, best_j]) / c[12])
            # r_finish: first detections, split between this step's finders
            finish = 0.0
            for j in range(M):
                if finders[j] > 0.0 and detby[b, i, j] and not prev_detby[b, i, j]:
                    finish += c[10] * finish_share[j] / finders[j]
            out[0, b, i] = safe
            out[1, b, i] = collision
            out[2, b, i] = out_pen
            out[3, b, i] = proximity
            out[4, b, i] = separation
            out[5, b, i] = priority
            out[6, b, i] = speed
            out[7, b, i] = guide
            out[8, b, i] = finish
            out[9, b, i] = (c[13] * safe + c[14] * priority + c[15] * speed + c[16] * guide
                            + c[17] * finish)


def compute_rewards(
    sim: Simulation | BatchSimulation,
    prev: RewardSnapshot,
    cfg: RewardConfig | None = None,
    *,
    ctx: RewardContext | None = None,
) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """Rewards (…, N) of the decision step that led from ``prev`` to the state of ``sim``.

    ``cfg`` overrides ``sim.scenario.reward``; ``ctx`` (from
    :meth:`RewardContext.from_scenario`) saves rebuilding the per-scenario constants on
    every call and wins over ``cfg``. Returns the weighted rewards and a dict of the
    unweighted terms (:data:`TERMS`) plus ``"total"``, each shaped like the rewards; the
    copy axis is dropped for a single :class:`~toolkit.sim.simulation.Simulation`.
    """
    b, squeeze = _batch(sim)
    if ctx is None:
        ctx = RewardContext.from_scenario(b.scenario, cfg)
    B, N = b.alive.shape
    pos = b.pos
    h_obs = horizontal_obstacle_distance(
        pos.reshape(B * N, 3), b.world.boxes, b.world.cylinders).reshape(B, N)
    out = np.empty((len(TERMS) + 1, B, N))
    _reward_kernel(
        prev.pos, pos, b.vel, prev.alive, b.alive, prev.collided, b.collided,
        prev.out_of_bounds, b.out_of_bounds, h_obs, b.target_pos, b.reports, prev.detected,
        b.detected, prev.detected_by, b.detected_by, ctx.copy_groups(B), ctx.finish_share,
        ctx.priority_share, ctx.threat_radius, ctx.bounds,
        ctx.report_distances(prev.pos, b.reports), ctx.report_distances(pos, b.reports),
        ctx.constants, out,
    )
    if squeeze:
        out = out[:, 0]
    terms = {k: out[n] for n, k in enumerate(TERMS)}
    terms["total"] = out[-1]
    return out[-1], terms
