"""Per-copy Eq. 23 task flags from an :class:`~toolkit.allocation.Allocator` (the envs'
``allocator`` option): each episode copy's flags are those a policy with that allocator
would fly it with at evaluation (:class:`baselines.hybrid.AssignedPolicy`).

For each copy and episode: the briefing and percepts are the harness's for that copy
(:func:`toolkit.inform.make_briefing`, :func:`toolkit.inform.make_percept`: its drawn
reports, its start jitter, its sensing), the allocator's seed is the episode seed, and the
flags start from the env's fixed split (:func:`toolkit.envs.reward.task_flags`, what a
checkpoint stores and the policy starts from). The first allocation is solved from the
episode's first percept; after every step of a running copy in which a UAV was lost or a
target detected (:class:`~toolkit.allocation.CopyAllocationEvents`), while some target is
still undetected, it is solved again from that step's percept. A UAV the allocation gives
no target keeps its flag (:func:`~toolkit.allocation.allocation_flags`).
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import TYPE_CHECKING

import numpy as np

from toolkit.allocation import Allocator, CopyAllocationEvents, allocation_flags
from toolkit.inform import make_briefing, make_percept

if TYPE_CHECKING:
    from toolkit.knowledge import Briefing, Percept
    from toolkit.sim.simulation import BatchSimulation


class CopyTasks:
    """The allocated task flags of ``num_envs`` episode copies (module docstring)."""

    def __init__(self, allocator: Allocator, default: np.ndarray, num_envs: int,
                 n_targets: int) -> None:
        self.allocator = allocator
        self.default = np.array(default, dtype=np.bool_)
        n = len(self.default)
        self.flags = np.tile(self.default, (num_envs, 1))
        """(B, N) the flags each copy flies with now."""
        self.target_of = np.full((num_envs, n), -1, dtype=np.int64)
        """(B, N) the latest allocation of each copy (−1: no target)."""
        self.calls = np.zeros(num_envs, dtype=np.int64)
        """(B,) allocations solved in each copy's current episode (the first included)."""
        self._briefings: list[Briefing | None] = [None] * num_envs
        self._seeds = [0] * num_envs
        self._events = CopyAllocationEvents(np.zeros((num_envs, n), np.bool_),
                                            np.zeros((num_envs, n_targets), np.bool_))

    def begin(self, sim: BatchSimulation, rows: Iterable[int], seeds: Iterable[int]) -> None:
        """Copies ``rows`` of ``sim`` (just reset) started episodes with ``seeds``: solve
        their first allocations."""
        for b, seed in zip(rows, seeds, strict=True):
            briefing = make_briefing(sim, int(b))
            self._briefings[b] = briefing
            self._seeds[b] = int(seed)
            self.flags[b] = self.default
            self.calls[b] = 0
            self._events.restart(int(b), briefing.initial)
            self._solve(int(b), briefing.initial)

    def update(self, sim: BatchSimulation, percept: Percept, running: np.ndarray) -> bool:
        """After a step: solve again in the ``running`` (B,) copies of ``sim`` that lost a
        UAV or detected a target (``percept``: the batched percept of every copy); return
        whether any copy was solved again."""
        event = self._events.changed(percept.alive, percept.detected)
        due = event & np.asarray(running, dtype=np.bool_) & ~np.asarray(percept.detected).all(1)
        for b in np.flatnonzero(due).tolist():
            self._solve(b, make_percept(sim, b))
        return bool(due.any())

    def _solve(self, b: int, percept: Percept) -> None:
        """Solve copy ``b``'s allocation from ``percept`` and set its flags from it."""
        briefing = self._briefings[b]
        assert briefing is not None
        target_of = self.allocator.allocate(briefing, percept, self._seeds[b])
        self.target_of[b] = target_of
        self.flags[b] = allocation_flags(target_of, briefing.target_high, self.flags[b])
        self.calls[b] += 1
