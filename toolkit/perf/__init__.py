"""``recon perf``: measured speed figures; each provider returns a list of Figure rows."""

from __future__ import annotations

import importlib
from collections.abc import Callable
from dataclasses import asdict, dataclass


@dataclass(frozen=True)
class Figure:
    """One measured figure: its name, value, unit and how it was measured."""

    name: str
    value: float
    unit: str
    how: str

    def as_dict(self) -> dict[str, object]:
        """Return the figure as a plain dictionary (for JSON output)."""
        return asdict(self)


#: Provider functions, ``"module:function"``; each returns ``list[Figure]``.
PROVIDERS: dict[str, str] = {
    "physics": "toolkit.perf.physics:measure",
    "sim": "toolkit.perf.sim:measure",
    "disturbances": "toolkit.perf.disturb:measure",
    "env": "toolkit.perf.env:measure",
    "train": "toolkit.perf.train:measure",
    "train_cost": "toolkit.perf.train_cost:measure",
    "seeds": "toolkit.perf.seeds:measure",
    "checkpoint": "toolkit.perf.checkpoint:measure",
    "mpe": "toolkit.perf.mpe:measure",
    "autoreset": "toolkit.perf.autoreset:measure",
    "baselines": "baselines.perf:measure",
    "decisions": "baselines.decision_perf:measure",
    "bench": "toolkit.perf.bench:measure",
    "bench_ray": "toolkit.perf.bench_ray:measure",
    "shield": "toolkit.perf.shield:measure",
    "train_alloc": "baselines.alloc_perf:measure",
    "startup": "toolkit.perf.startup:measure",
    "families": "toolkit.perf.families:measure",
    "render": "toolkit.perf.render:measure",
    "learning_floor": "toolkit.perf.learning_floor:measure",
}


def load_provider(spec: str) -> Callable[[], list[Figure]]:
    """Import a provider named ``module:function``."""
    module_name, _, func_name = spec.partition(":")
    module = importlib.import_module(module_name)
    return getattr(module, func_name)
