"""Classical allocation, learned flight: the exact assignment decides which target each UAV
serves, a trained policy flies.

:class:`MilpAllocator` is the classical pipeline's allocation (`baselines.gains` →
`baselines.assignment`): OMPL routes at cruise altitude from each alive UAV's position (the
percept's) to each undetected target's report (the briefing's), the gain and cost matrices
from them, and the exact MILP over the scenario's objective. :class:`AssignedPolicy` is a
:class:`~toolkit.learn.policy.LearnedPolicy` whose Eq. 23 task flag (the observation's
``task`` input: which value group a UAV serves) comes from that allocation instead of the
env's fixed start-distance split; it solves again when a UAV is lost or a target detected.
The observation is the policy's own (the same size for the same team), so any checkpoint
trained on the scenario flies it; ``assign-<learner>`` trains its own, with the same
allocation in the training env's loop (:func:`train_assigned`), so that the flags it learns
from are the ones it flies with. :class:`ShieldedAssignedPolicy` adds the safety filter of
:mod:`toolkit.shield` on top (``assign-vdn-shield``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from baselines.assignment import AssignmentProblem, solve_assignment
from baselines.coverage import SearchConfig
from baselines.gains import GainInputs, compute_gains
from baselines.paths import PlannerConfig, PlanningSpace
from toolkit.allocation import AllocationEvents, Allocator, allocation_flags, load_allocator
from toolkit.errors import PlanningError
from toolkit.learn.policy import LearnedPolicy
from toolkit.learn.shielded import SUFFIX as SHIELD_SUFFIX
from toolkit.methods import ASSIGN_PREFIX
from toolkit.shield import SafetyFilter, ShieldConfig
from toolkit.sim.sensors import footprint_width

if TYPE_CHECKING:
    from toolkit.knowledge import Briefing, Percept
    from toolkit.methods import TrainRequest
    from toolkit.sim.control import Commands

#: Prefix of an allocation hybrid's registry name (``assign-vdn``).
PREFIX = ASSIGN_PREFIX
#: The value of the learner option ``allocator`` that ``assign-<learner>`` trains with.
TRAIN_ALLOCATOR = "baselines.hybrid:MilpAllocator"


@dataclass
class MilpAllocator:
    """The exact allocation over OMPL-planned gain and cost matrices (module docstring)."""

    planner: PlannerConfig = PlannerConfig()
    """OMPL query settings of the routes the matrices are built from."""
    search: SearchConfig = SearchConfig()
    """Search-pattern settings of the target gain."""
    search_speed: float = 3.5
    """Mean speed of a local search, m/s."""
    last: tuple[AssignmentProblem, np.ndarray] | None = field(default=None, repr=False)
    """The latest solve: its problem (alive UAVs × reachable undetected targets) and the
    map it chose, in the problem's own indices."""

    def allocate(self, briefing: Briefing, percept: Percept, seed: int) -> np.ndarray:
        """(N,) target index of each UAV (−1: none, lost, or no target left)."""
        import math

        n = briefing.n_uavs
        target_of = np.full(n, -1, dtype=np.int64)
        uavs = np.flatnonzero(np.asarray(percept.alive, dtype=bool))
        open_t = np.flatnonzero(~np.asarray(percept.detected, dtype=bool))
        if len(uavs) == 0 or len(open_t) == 0:
            return target_of
        alt = float(briefing.uavs.cruise_altitude)
        radius = float(briefing.params.collision_radius)
        view = math.radians(briefing.uavs.camera.view_angle_deg)
        threat = np.column_stack([briefing.reports[:, :2], briefing.threat_radius])
        spaces: dict[int, PlanningSpace] = {}

        def space(i: int, j: int) -> PlanningSpace:
            target = int(open_t[j])
            if target not in spaces:  # the target's own zone is left open
                spaces[target] = PlanningSpace.build(
                    briefing.world, radius, alt, self.planner, np.delete(threat, target, axis=0)
                )
            return spaces[target]

        inputs = GainInputs(
            starts=np.asarray(percept.pos, dtype=float)[uavs],
            reports=np.asarray(briefing.reports, dtype=float)[open_t],
            sigmas=np.asarray(briefing.report_sigma, dtype=float)[open_t],
            altitudes=np.full(len(uavs), alt),
            cruise_speed=float(briefing.uavs.cruise_speed),
            search_speed=self.search_speed,
            footprints=np.full(len(uavs), footprint_width(alt, view)),
            time_left=max(0.0, briefing.duration - float(percept.time)),
            grid=briefing.grid,
            covered=np.asarray(percept.coverage_bits) != 0,
        )
        gains = compute_gains(inputs, space, briefing.params, self.planner, self.search, seed)
        reach = np.isfinite(gains.length).any(axis=0)
        if not reach.any():
            return target_of
        cols = np.flatnonzero(reach)
        values = np.asarray(briefing.target_value, dtype=float)[open_t[cols]]
        required = np.asarray(briefing.required_uavs)[open_t[cols]]
        high = np.asarray(briefing.target_high, dtype=bool)[open_t[cols]]
        cost = gains.cost(briefing.assignment.cost)[:, cols]
        problem = AssignmentProblem(gains.gain[:, cols], cost, values, required, high)
        objective, weight = briefing.assignment.objective, briefing.assignment.cost_weight
        try:
            result = solve_assignment(problem, objective, weight)
        except PlanningError:  # high-value quora cannot all be met: the most value is covered
            soft = AssignmentProblem(problem.gain, cost, values, required, np.zeros_like(high))
            result = solve_assignment(soft, objective, weight)
        local = np.asarray(result.target_of)
        self.last = (problem, local)
        target_of[uavs] = np.where(local >= 0, open_t[cols][np.maximum(local, 0)], -1)
        return target_of


class AssignedPolicy(LearnedPolicy):
    """A trained policy whose task flags come from an allocator (module doc): ``allocator``,
    else the one the checkpoint trained with (its ``allocator`` option), else
    :class:`MilpAllocator`."""

    def __init__(self, checkpoint: str | Path, allocator: Allocator | None = None) -> None:
        super().__init__(checkpoint)
        self.name = f"{PREFIX}{self.cfg.method}"
        if allocator is None and self.cfg.allocator is not None:
            allocator = load_allocator(self.cfg.allocator, str(self.path))
        self.allocator = allocator or MilpAllocator()
        self.allocations = 0
        self.target_of = np.zeros(0, dtype=np.int64)

    def reset(self, briefing: Briefing, seed: int) -> None:
        """Reset the policy and solve the first allocation from the take-off state."""
        super().reset(briefing, seed)
        self._seed = int(seed)
        self._events = AllocationEvents(briefing.initial)
        self.allocations = 0
        self._allocate(briefing.initial)

    def _allocate(self, percept: Percept) -> None:
        """Solve the allocation and set the observation's task flags from it."""
        assert self._builder is not None and self._briefing is not None
        self.target_of = self.allocator.allocate(self._briefing, percept, self._seed)
        self._builder.task = allocation_flags(self.target_of, self._briefing.target_high,
                                              self._builder.task)
        self.allocations += 1

    def act(self, percept: Percept) -> Commands:
        """Solve again after a loss or a detection; then the policy's commands."""
        if self._builder is None:
            raise RuntimeError("reset() must be called before act()")
        if self._events.changed(percept) and not np.asarray(percept.detected).all():
            self._allocate(percept)
        return super().act(percept)

    def stats(self) -> dict[str, float]:
        """Counters of the episode so far: ``allocations`` solved (the first included)."""
        return {"allocations": float(self.allocations)}


def train_assigned(request: TrainRequest) -> Path:
    """Train hook of ``assign-<learner>`` (and ``-shield``): trains the learner with
    :class:`MilpAllocator` setting the training env's task flags (the learner option
    ``allocator``, unless the suite's train options name another) and returns its
    checkpoint."""
    from dataclasses import replace

    from toolkit.learn.run import train_method

    base = request.method.removeprefix(PREFIX).removesuffix(SHIELD_SUFFIX)
    options = {"allocator": TRAIN_ALLOCATOR, **request.options}
    return train_method(replace(request, method=base, options=options))


class ShieldedAssignedPolicy(AssignedPolicy):
    """Both hybrids at once: the exact allocation sets the task flags, the trained policy
    flies, and the safety filter (:mod:`toolkit.shield`) checks every command."""

    def __init__(self, checkpoint: str | Path, allocator: Allocator | None = None,
                 shield: ShieldConfig | None = None) -> None:
        super().__init__(checkpoint, allocator)
        self.name = f"{PREFIX}{self.cfg.method}{SHIELD_SUFFIX}"
        self.shield = SafetyFilter(shield)

    def reset(self, briefing: Briefing, seed: int) -> None:
        """Reset the policy, solve the first allocation and reset the filter."""
        super().reset(briefing, seed)
        self.shield.reset(briefing)

    def act(self, percept: Percept) -> Commands:
        """The allocated policy's commands, made safe by the filter."""
        return self.shield.filter(super().act(percept), percept)

    def stats(self) -> dict[str, float]:
        """Allocations solved and the filter's ``interventions`` and ``brakes``."""
        return {**super().stats(), **self.shield.stats()}
