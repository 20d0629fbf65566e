"""The rules of an episode: when a UAV is lost, when an episode ends, what success is.

This is the one place that decides them; the simulation (losses), recon_v0 and its vector
env, the harness, the metrics and the training adapter all ask it.

Loss
    A UAV that leaves the arena is lost, and so is one that fails (the scenario's
    ``disturbances.faults``). A UAV that collides (with an obstacle, the ground
    after take-off, or a teammate) is lost when ``env.lose_on_collision`` (the default);
    otherwise the collision is counted and it flies on. A lost UAV stops for good.
End
    An episode *terminates* when every target is detected, when no UAV is left, or, with
    ``env.end_on_loss``, as soon as any UAV is lost. It is *truncated* when it has not
    terminated after ``timing.max_steps`` decision steps.
Success
    Every target detected, no UAV lost, and no collision at all. A collision the UAV flew
    on from (``lose_on_collision: false``) still fails the episode: touching an obstacle or
    a teammate is a safety failure whether or not the simulation keeps the UAV flying, so
    the metrics, model selection and the report score every scenario on the same notion.

Every function takes arrays with any leading batch axes: ``detected (…,M)``,
``alive / collided / out_of_bounds (…,N)``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal, Protocol

import numpy as np

LossEvent = Literal["collision", "out_of_bounds", "failure"]
"""What can cost a UAV."""


class _Timing(Protocol):
    max_steps: int


class _Env(Protocol):
    end_on_loss: bool
    lose_on_collision: bool


class _HasRules(Protocol):
    @property
    def timing(self) -> _Timing: ...

    @property
    def env(self) -> _Env: ...


@dataclass(frozen=True)
class EpisodeRules:
    """The loss and end rules of one scenario (see the module docstring)."""

    max_steps: int
    """Decision steps after which an episode is truncated."""
    end_on_loss: bool
    """Whether losing any UAV ends the episode."""
    lose_on_collision: bool
    """Whether a collision costs the UAV."""

    @classmethod
    def of(cls, source: _HasRules) -> EpisodeRules:
        """The rules of a scenario or a briefing (anything with ``timing`` and ``env``)."""
        return cls(int(source.timing.max_steps), bool(source.env.end_on_loss),
                   bool(source.env.lose_on_collision))

    def loses_uav(self, event: LossEvent) -> bool:
        """Whether ``event`` costs the UAV it happened to."""
        return self.lose_on_collision if event == "collision" else True

    def terminated(self, detected: np.ndarray, alive: np.ndarray) -> np.ndarray:
        """(…,) whether the episode ends now: all detected, no UAV left, or (with
        ``end_on_loss``) any UAV lost."""
        alive = np.asarray(alive, dtype=bool)
        end = np.asarray(detected, dtype=bool).all(axis=-1) | ~alive.any(axis=-1)
        if self.end_on_loss:
            end = end | ~alive.all(axis=-1)
        return end

    def truncated(self, terminated: np.ndarray, step_count: int | np.ndarray) -> np.ndarray:
        """(…,) whether an episode that did not terminate has run out of decision steps."""
        return ~np.asarray(terminated, dtype=bool) & (np.asarray(step_count) >= self.max_steps)

    def over(self, detected: np.ndarray, alive: np.ndarray,
             step_count: int | np.ndarray) -> np.ndarray:
        """(…,) whether the episode is over (terminated or truncated)."""
        return self.terminated(detected, alive) | (np.asarray(step_count) >= self.max_steps)


def success(detected: np.ndarray, alive: np.ndarray, collided: np.ndarray,
            out_of_bounds: np.ndarray) -> np.ndarray:
    """(…,) every target detected, every UAV still flying, no collision, none left the arena."""
    return (np.asarray(detected, dtype=bool).all(axis=-1)
            & np.asarray(alive, dtype=bool).all(axis=-1)
            & ~np.asarray(collided, dtype=bool).any(axis=-1)
            & ~np.asarray(out_of_bounds, dtype=bool).any(axis=-1))
