"""The per-UAV reward of recon_v0 (paper Eqs. 26-32) as a pure function of simulation state.

``r_i = e1·r_safe + e2·r_priority + e3·r_speed + e4·r_guide + e5·r_finish`` with every
number taken from ``scenario.reward`` (:class:`toolkit.scenario.RewardConfig`). The terms,
for a UAV ``i`` that was alive at the start of the decision step (a UAV lost earlier gets
0 for every term; a UAV lost during the step gets the terms of the state it was lost in):

``r_safe = r_collision + r_out + r_proximity``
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
    * ``r_proximity = target_proximity_penalty`` when the UAV is horizontally inside some
      target's threat radius (counter-reconnaissance), once however many zones it is in.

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
    are all detected. It is a potential-difference term, so it shapes without changing
    which policies are optimal for the other terms.

``r_finish`` (the paper gives no value)
    On the decision step a target is first detected by the team, ``finish_reward ·
    value_j / Σ value`` is paid once, split equally between the UAVs that saw it for the
    first time during that step. The team collects ``finish_reward`` in total when every
    target is detected.

This module imports only numpy and the simulation's numba kernels (no gymnasium or
pettingzoo) so the evaluation harness can score every method with it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from toolkit.sim.world import horizontal_obstacle_distance

if TYPE_CHECKING:
    from toolkit.scenario import RewardConfig, Scenario
    from toolkit.sim.simulation import BatchSimulation, Simulation

TERMS: tuple[str, ...] = (
    "safe", "collision", "out", "proximity", "priority", "speed", "guide", "finish",
)
"""Names of the unweighted terms returned by :func:`compute_rewards` (plus ``"total"``)."""


def task_flags(scenario: Scenario) -> np.ndarray:
    """The Eq. 23 task flag of every UAV (N,) bool: True = high-value group.

    A fixed allocation computed from the scenario alone: the first ``n_high`` UAVs (in
    scenario order) form the high-value group, where ``n_high`` is the sum of
    ``required_uavs`` over the high-value targets, capped so that at least one UAV is left
    for the low-value group when there are low-value targets, and at least one UAV joins
    the high-value group when there are high-value targets.
    """
    n = scenario.n_uavs
    req_high = sum(t.required_uavs for t in scenario.targets if t.value_class == "high")
    any_high = any(t.value_class == "high" for t in scenario.targets)
    any_low = any(t.value_class == "low" for t in scenario.targets)
    n_high = min(req_high, n - (1 if any_low else 0))
    if any_high:
        n_high = max(n_high, 1)
    flags = np.zeros(n, dtype=np.bool_)
    flags[: max(0, min(n, n_high))] = True
    return flags


@dataclass(frozen=True)
class RewardContext:
    """Per-scenario constants of the reward, computed once (see :meth:`from_scenario`)."""

    cfg: RewardConfig
    task: np.ndarray  #: (N,) bool, Eq. 23 flag (True = high-value group)
    group: np.ndarray  #: (N, M) bool, targets of each UAV's task group
    value_share: np.ndarray  #: (M,) value / total value
    value_rel: np.ndarray  #: (M,) value / max value
    teammate_distance: float  #: m, teammate_distance_factor · safety_distance
    step_distance: float  #: m, cruise_speed · decision_dt
    bounds: np.ndarray  #: (3, 2) arena bounds
    threat_radius: np.ndarray  #: (M,) m

    @classmethod
    def from_scenario(
        cls, scenario: Scenario, cfg: RewardConfig | None = None, task: np.ndarray | None = None
    ) -> RewardContext:
        """Build it; ``cfg`` defaults to ``scenario.reward``, ``task`` to :func:`task_flags`."""
        cfg = scenario.reward if cfg is None else cfg
        task = task_flags(scenario) if task is None else np.asarray(task, dtype=np.bool_)
        high = np.array([t.value_class == "high" for t in scenario.targets], dtype=np.bool_)
        value = np.array([t.value for t in scenario.targets], dtype=np.float64)
        group = task[:, None] == high[None, :]
        empty = ~group.any(axis=1)
        group[empty] = True  # a group without targets of its class works on all targets
        return cls(
            cfg=cfg,
            task=task,
            group=group,
            value_share=value / value.sum(),
            value_rel=value / value.max(),
            teammate_distance=cfg.teammate_distance_factor * scenario.uavs.safety_distance,
            step_distance=scenario.uavs.cruise_speed * scenario.timing.decision_dt,
            bounds=scenario.bounds,
            threat_radius=np.array([t.threat_radius for t in scenario.targets]),
        )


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


def _horizontal_norm(d: np.ndarray) -> np.ndarray:
    """Length of the x-y part of vectors (…, ≥2)."""
    return np.sqrt(d[..., 0] ** 2 + d[..., 1] ** 2)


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
    c = ctx.cfg
    B, N = b.alive.shape
    active = prev.alive
    pos, vel = b.pos, b.vel
    lost_now = active & ~b.alive

    # r_safe ------------------------------------------------------------------------------
    flat = pos.reshape(B * N, 3)
    h_obs = horizontal_obstacle_distance(flat, b.world.boxes, b.world.cylinders).reshape(B, N)
    near = h_obs <= c.obstacle_distance
    if N > 1:
        diff = pos[:, :, None, :] - pos[:, None, :, :]
        sep = np.sqrt(np.einsum("bijk,bijk->bij", diff, diff))
        sep[:, np.arange(N), np.arange(N)] = np.inf
        sep = np.where(active[:, None, :], sep, np.inf)
        near |= (sep <= ctx.teammate_distance).any(axis=2)
    tgt = b.target_pos
    d_tgt = pos[:, :, None, :] - tgt[:, None, :, :]
    near |= (np.einsum("bnmk,bnmk->bnm", d_tgt, d_tgt) <= c.target_distance**2).any(axis=2)
    near |= lost_now & b.collided & ~prev.collided
    collision = np.where(near, c.collision_penalty, 0.0)
    lo, hi = ctx.bounds[:, 0], ctx.bounds[:, 1]
    outside = ((pos < lo) | (pos > hi)).any(axis=2) | (b.out_of_bounds & ~prev.out_of_bounds)
    out = np.where(outside, c.out_of_bounds_penalty, 0.0)
    in_zone = (_horizontal_norm(d_tgt) < ctx.threat_radius[None, None, :]).any(axis=2)
    proximity = np.where(in_zone, c.target_proximity_penalty, 0.0)
    safe = collision + out + proximity

    # r_speed -----------------------------------------------------------------------------
    thr = c.backward_speed_threshold
    backward = (vel[..., 0] < -thr) & (vel[..., 1] < -thr)
    speed = np.where(backward, c.backward_penalty, c.speed_gain * _horizontal_norm(vel))

    # r_guide -----------------------------------------------------------------------------
    M = tgt.shape[1]
    d_rep_now = _horizontal_norm(pos[:, :, None, :2] - b.reports[:, None, :, :2])  # (B,N,M)
    guide = np.maximum(0.0, M - d_rep_now.sum(axis=2) / (c.guide_distance_scale * M))

    # r_priority --------------------------------------------------------------------------
    d_rep_prev = _horizontal_norm(prev.pos[:, :, None, :2] - b.reports[:, None, :, :2])
    todo = ctx.group[None, :, :] & ~prev.detected[:, None, :]  # (B,N,M)
    has_todo = todo.any(axis=2)
    j = np.argmin(np.where(todo, d_rep_prev, np.inf), axis=2)[..., None]  # (B,N,1)
    progress = (np.take_along_axis(d_rep_prev, j, 2) - np.take_along_axis(d_rep_now, j, 2))[
        ..., 0
    ]
    weight = ctx.value_rel[j[..., 0]]
    priority = np.where(has_todo, c.priority_gain * weight * progress / ctx.step_distance, 0.0)

    # r_finish ----------------------------------------------------------------------------
    newly = b.detected & ~prev.detected  # (B,M)
    finders = b.detected_by & ~prev.detected_by & newly[:, None, :]  # (B,N,M)
    n_finders = np.maximum(finders.sum(axis=1), 1)  # (B,M)
    finish = c.finish_reward * (finders * (ctx.value_share / n_finders)[:, None, :]).sum(axis=2)

    w = c.weights
    terms = {
        "safe": safe,
        "collision": collision,
        "out": out,
        "proximity": proximity,
        "priority": priority,
        "speed": speed,
        "guide": guide,
        "finish": finish,
    }
    for k in terms:
        terms[k] = np.where(active, terms[k], 0.0)
    total = (
        w.safe * terms["safe"]
        + w.priority * terms["priority"]
        + w.speed * terms["speed"]
        + w.guide * terms["guide"]
        + w.finish * terms["finish"]
    )
    terms["total"] = total
    if squeeze:
        terms = {k: v[0] for k, v in terms.items()}
        total = total[0]
    return total, terms
