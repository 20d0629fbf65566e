"""The one protocol every method implements, and what it is given.

A method is told a :class:`~toolkit.knowledge.Briefing` before take-off and senses a
:class:`~toolkit.knowledge.Percept` at every decision step; both are read-only copies
built by the harness (:mod:`toolkit.inform`), with no path back to the simulation. So every
method works from the same information, and that follows from the types: ground truth is
for the metrics alone.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Protocol, runtime_checkable

from toolkit.knowledge import Briefing, MotionIntel, Percept, TargetBrief

if TYPE_CHECKING:
    from toolkit.sim.control import Commands

__all__ = ["Briefing", "Controller", "MotionIntel", "Percept", "TargetBrief"]


@runtime_checkable
class Controller(Protocol):
    """A method that flies every UAV of one team, one decision period at a time."""

    name: str

    def reset(self, briefing: Briefing, seed: int) -> None:
        """Prepare for a new episode from what the team knows before take-off; ``seed``
        seeds the method's own randomness."""
        ...

    def act(self, percept: Percept) -> Commands:
        """Return one command per UAV for the next decision period."""
        ...


# A controller may also offer ``stats() -> dict[str, float]``: counters of the episode so far.
# The harness records its ``"fallbacks"`` entry (decisions on which the method fell back to a
# safe command because its own computation failed) in the ``fallbacks`` metric, and a safety
# filter's ``"interventions"`` and ``"brakes"``, an MPC's ``"rescues"`` and a planner's
# real-time ``"clock_stops"`` in the metrics of those names
# (``toolkit.eval.metrics.STAT_COLUMNS``).
