"""Scenario families: worlds drawn from distributions, valid by construction.

A family file names a base scenario and a distribution for each quantity that varies
(:mod:`~toolkit.families.model`); a draw is ``family + index``, a concrete
:class:`~toolkit.scenario.Scenario` built from its own random stream
(:mod:`~toolkit.families.draw`, with the placements of :mod:`~toolkit.families.layout`) and
accepted only when the scenario checks pass and every target is reachable with the planner's
clearance in time (:mod:`~toolkit.families.reachability`).

The package sits above :mod:`toolkit.sim` (its reachability check uses the simulation's
``World`` geometry, the one the planner inflates), so it lives beside ``toolkit.scenario``
rather than inside it: the scenario schema imports no physics.

A vector-env copy that takes a new world at every reset asks a
:class:`~toolkit.families.source.DrawSource` for the scenario at its next stream position.
"""

from toolkit.families.draw import Draw, DrawStats, draw, draw_many, draw_name, draw_rng
from toolkit.families.loading import (
    FAMILY_DIR,
    LoadedFamily,
    family_from_dict,
    is_family_file,
    load_family,
    resolve_family,
)
from toolkit.families.model import PARAMETERS, Family
from toolkit.families.reachability import Reach, reach
from toolkit.families.source import (
    SELECTION_SPLIT,
    TRAIN_SPLIT,
    DrawSource,
    missing_training_split,
)

__all__ = [
    "FAMILY_DIR",
    "PARAMETERS",
    "SELECTION_SPLIT",
    "TRAIN_SPLIT",
    "Draw",
    "DrawSource",
    "DrawStats",
    "Family",
    "LoadedFamily",
    "Reach",
    "draw",
    "draw_many",
    "draw_name",
    "draw_rng",
    "family_from_dict",
    "is_family_file",
    "load_family",
    "missing_training_split",
    "reach",
    "resolve_family",
]
