"""A stream of draws from one split, for a vector-env copy that takes a new world at reset.

``DrawSource(family, "train", seed).scenario(k)`` is the ``k``-th world of the stream: its
draw index is picked in the split from ``(seed, k)`` alone, so copies and processes that
share a source agree on every world without talking to each other, and a source over
``train`` never yields an index of ``test``. Each call makes the draw anew (tens of
milliseconds for a 30-obstacle family, ``recon perf --only families``); nothing is cached.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from toolkit.errors import ConfigError
from toolkit.families.draw import Draw, draw
from toolkit.families.loading import LoadedFamily
from toolkit.scenario import Scenario

__all__ = ["SELECTION_SPLIT", "TRAIN_SPLIT", "DrawSource", "missing_training_split"]

#: The split a learner trained over a family trains on, and the one its model selection
#: evaluates on (never ``test``).
TRAIN_SPLIT, SELECTION_SPLIT = "train", "validation"


def missing_training_split(family: LoadedFamily) -> str | None:
    """The split training over ``family`` needs and the family lacks (train, then
    validation), or None."""
    return next((s for s in (TRAIN_SPLIT, SELECTION_SPLIT)
                 if s not in family.model.splits), None)


@dataclass(frozen=True)
class DrawSource:
    """Worlds drawn from one split of a family, by stream position."""

    family: LoadedFamily
    """The family."""
    split: str
    """The split the indices come from."""
    seed: int = 0
    """Seed of the index stream (another seed, another order of worlds)."""

    def __post_init__(self) -> None:
        if self.split not in self.family.model.splits:
            raise ConfigError(self.family.source, "split",
                              f"no split {self.split!r} (the family has "
                              f"{', '.join(self.family.model.splits)})")

    def index(self, k: int) -> int:
        """The draw index at stream position ``k``."""
        span = self.family.model.split_range(self.split)
        pick = np.random.default_rng([self.seed, int(k)]).integers(len(span))
        return span[int(pick)]

    def draw(self, k: int) -> Draw:
        """The draw at stream position ``k``."""
        return draw(self.family, self.index(k))

    def scenario(self, k: int) -> Scenario:
        """The scenario at stream position ``k``."""
        return self.draw(k).scenario
