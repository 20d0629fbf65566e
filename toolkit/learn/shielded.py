"""A trained policy flying inside the safety filter (:mod:`toolkit.shield`).

``ShieldedPolicy(checkpoint)`` is :class:`~toolkit.learn.policy.LearnedPolicy` (any learner
of the learner registry) whose per-UAV manoeuvres (paper Fig. 7, velocity-and-altitude commands)
pass through the barrier QP before they reach the flight controller. Its ``stats()`` gives
the filter's ``interventions`` and ``brakes``, which the harness writes to results.csv.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from toolkit.learn.policy import LearnedPolicy
from toolkit.methods import SHIELD_SUFFIX
from toolkit.shield import SafetyFilter, ShieldConfig

if TYPE_CHECKING:
    from toolkit.knowledge import Briefing, Percept
    from toolkit.methods import TrainRequest
    from toolkit.sim.control import Commands

#: Suffix of a shielded learner's registry name (``vdn-shield``).
SUFFIX = SHIELD_SUFFIX


class ShieldedPolicy(LearnedPolicy):
    """Greedy decentralised execution of a trained agent network, filtered for safety."""

    def __init__(self, checkpoint: str | Path, shield: ShieldConfig | None = None) -> None:
        super().__init__(checkpoint)
        self.name = f"{self.cfg.method}{SUFFIX}"
        self.shield = SafetyFilter(shield)

    def reset(self, briefing: Briefing, seed: int) -> None:
        """Reset the policy and the filter for a new episode."""
        super().reset(briefing, seed)
        self.shield.reset(briefing)

    def act(self, percept: Percept) -> Commands:
        """The policy's commands, made safe by the filter."""
        return self.shield.filter(super().act(percept), percept)

    def stats(self) -> dict[str, float]:
        """Counters of the episode so far: the filter's ``interventions`` and ``brakes``."""
        return self.shield.stats()


def train_shielded(request: TrainRequest) -> Path:
    """Train hook of ``<learner>-shield``: trains the bare learner (the filter has nothing
    to learn) and returns its checkpoint."""
    from dataclasses import replace

    from toolkit.learn.run import train_method

    base = request.method.removesuffix(SUFFIX)
    return train_method(replace(request, method=base))
