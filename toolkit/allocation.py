"""Which target each UAV serves, decided outside the learned policy: the :class:`Allocator`
protocol and the Eq. 23 task flags it implies.

An allocator reads only what a method knows (the :class:`~toolkit.knowledge.Briefing` and
the latest :class:`~toolkit.knowledge.Percept`) and returns each UAV's target index (−1:
none). :class:`AllocationEvents` says when the allocation must be solved again: a UAV was
lost or a target detected since the last solve. The toolkit defines the interface; an
implementation (e.g. the exact MILP of :mod:`baselines.hybrid`) is passed in from above.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Protocol, runtime_checkable

import numpy as np

if TYPE_CHECKING:
    from toolkit.knowledge import Briefing, Percept


@runtime_checkable
class Allocator(Protocol):
    """Decides which target every UAV serves."""

    def allocate(self, briefing: Briefing, percept: Percept, seed: int) -> np.ndarray:
        """(N,) target index of each UAV (−1: none; lost UAVs get −1)."""
        ...


def allocation_flags(target_of: np.ndarray, high: np.ndarray, previous: np.ndarray) -> np.ndarray:
    """The Eq. 23 task flags (N,) of an allocation: True where a UAV's target is high-value;
    a UAV with no target keeps its ``previous`` flag."""
    target_of = np.asarray(target_of, dtype=np.int64)
    flags = np.array(previous, dtype=np.bool_, copy=True)
    served = target_of >= 0
    flags[served] = np.asarray(high, dtype=np.bool_)[target_of[served]]
    return flags


class AllocationEvents:
    """Watches the percepts for the events that call for a new allocation."""

    def __init__(self, percept: Percept) -> None:
        self._alive = np.array(percept.alive, dtype=np.bool_)
        self._detected = np.array(percept.detected, dtype=np.bool_)

    def changed(self, percept: Percept) -> bool:
        """Whether a UAV was lost or a target detected since the last call (or creation)."""
        alive = np.asarray(percept.alive, dtype=np.bool_)
        detected = np.asarray(percept.detected, dtype=np.bool_)
        event = bool((self._alive & ~alive).any() or (detected & ~self._detected).any())
        self._alive = alive.copy()
        self._detected = detected.copy()
        return event
