"""The one protocol every method implements, and the observation it receives."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol, runtime_checkable

if TYPE_CHECKING:
    from toolkit.sim.control import Commands
    from toolkit.sim.simulation import Simulation


@dataclass(frozen=True)
class Observation:
    """What a controller sees at a decision step: a read-only view of the simulation.

    A method reads only what it may know: learned policies build each UAV's own
    observation vector from it; the classical pipeline reads the map and the reports.
    """

    sim: Simulation
    step: int
    time: float


@runtime_checkable
class Controller(Protocol):
    """A method that flies every UAV of one simulation, one decision period at a time."""

    name: str

    def reset(self, sim: Simulation, seed: int) -> None:
        """Prepare for a new episode on ``sim`` (already reset) with ``seed``."""
        ...

    def act(self, obs: Observation) -> Commands:
        """Return one command per UAV for the next decision period."""
        ...


# A controller may also offer ``stats() -> dict[str, float]``: counters of the episode so far.
# The harness records its ``"fallbacks"`` entry (decisions on which the method fell back to a
# safe command because its own computation failed) in the ``fallbacks`` metric.
