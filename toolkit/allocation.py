"""Which target each UAV serves, decided outside the learned policy: the :class:`Allocator`
protocol and the Eq. 23 task flags it implies.

An allocator reads only what a method knows (the :class:`~toolkit.knowledge.Briefing` and
the latest :class:`~toolkit.knowledge.Percept`) and returns each UAV's target index (−1:
none). :class:`AllocationEvents` says when the allocation must be solved again: a UAV was
lost or a target detected since the last solve (:class:`CopyAllocationEvents`: the same
for B episode copies at once). The toolkit defines the interface; an implementation (e.g.
the exact MILP of :mod:`baselines.hybrid`) is passed in from above, as an object or, in a
config, as ``module:Class`` (:func:`load_allocator`).
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Protocol, runtime_checkable

import numpy as np

from toolkit.errors import ConfigError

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
    """Watches the percepts for the events that call for a new allocation (one episode:
    :class:`CopyAllocationEvents` with one copy)."""

    def __init__(self, percept: Percept) -> None:
        self._copies = CopyAllocationEvents(np.asarray(percept.alive)[None],
                                            np.asarray(percept.detected)[None])

    def changed(self, percept: Percept) -> bool:
        """Whether a UAV was lost or a target detected since the last call (or creation)."""
        event = self._copies.changed(np.asarray(percept.alive)[None],
                                     np.asarray(percept.detected)[None])
        return bool(event[0])


class CopyAllocationEvents:
    """:class:`AllocationEvents` of B episode copies at once, from their alive (B, N) and
    detected (B, M) flags: copy b's answers are those of an ``AllocationEvents`` made from
    its episode's first percept and asked at the same steps."""

    def __init__(self, alive: np.ndarray, detected: np.ndarray) -> None:
        self._alive = np.array(alive, dtype=np.bool_)
        self._detected = np.array(detected, dtype=np.bool_)

    def restart(self, copy: int, percept: Percept) -> None:
        """Copy ``copy`` starts a new episode with first percept ``percept`` (unbatched)."""
        self._alive[copy] = np.asarray(percept.alive, dtype=np.bool_)
        self._detected[copy] = np.asarray(percept.detected, dtype=np.bool_)

    def changed(self, alive: np.ndarray, detected: np.ndarray) -> np.ndarray:
        """(B,) whether each copy lost a UAV or detected a target since the last call."""
        alive = np.asarray(alive, dtype=np.bool_)
        detected = np.asarray(detected, dtype=np.bool_)
        event = (self._alive & ~alive).any(axis=1) | (detected & ~self._detected).any(axis=1)
        self._alive = alive.copy()
        self._detected = detected.copy()
        return event


def load_allocator(spec: str, source: str = "config") -> Allocator:
    """An instance of the allocator class ``module:Class`` (built with no arguments); a
    name that does not import or is no :class:`Allocator` is a ConfigError on field
    ``allocator`` of ``source``."""
    module_name, sep, attr = str(spec).partition(":")
    if not sep or not module_name.strip() or not attr.strip():
        raise ConfigError(source, "allocator", f"expected module:Class, got {spec!r}")
    try:
        module = importlib.import_module(module_name.strip())
    except ImportError as exc:
        raise ConfigError(source, "allocator",
                          f"cannot import module {module_name!r} ({exc})") from None
    cls = getattr(module, attr.strip(), None)
    if cls is None:
        raise ConfigError(source, "allocator", f"module {module_name!r} has no {attr!r}")
    try:
        allocator = cls()
    except TypeError as exc:
        raise ConfigError(source, "allocator", f"{spec} cannot be built with no argument "
                          f"({exc})") from None
    if not isinstance(allocator, Allocator):
        raise ConfigError(source, "allocator", f"{spec} is not an Allocator (no allocate "
                          "method)")
    return allocator
