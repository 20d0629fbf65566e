"""The Learner protocol every learner implements, and the registry that names them.

A learner is what the trainer trains and the harness flies:

* ``act`` picks the training actions of B episode copies (exploring as the learner does:
  ε-greedy, sampling) and returns with them whatever its update needs (log-probabilities,
  values) as :attr:`Acted.extras`, which the collector keeps per step with the episode;
* ``observe`` receives finished episodes (:class:`Episodes`), ``update`` runs the learning
  that is due (after every collection step and after every ``observe``), returning losses;
* ``state_dict`` / ``load_state_dict`` hold everything it needs to continue exactly;
* ``policy`` is what is flown: an :class:`ActingPolicy` that acts deterministically from
  the same inputs, with ``load_policy`` rebuilding one from its saved ``state_dict``.

The registry maps a learner's name (``vdn``) to its class as ``"module:Class"``, imported
only when needed. A plug-in learner needs no edit here: ``module:Class`` names any
importable class that implements the protocol, and an installed package can offer one
under a name through the entry-point group :data:`ENTRY_POINT_GROUP`. Every method a
learner gives (bare, ``-shield``, ``assign-``) composes from that one name
(:mod:`toolkit.methods`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np

from toolkit.errors import ConfigError
from toolkit.learn.spec import EnvSpec
from toolkit.plugins import entry_point_targets, import_class, missing_methods, resolve_target

if TYPE_CHECKING:
    from toolkit.learn.buffer import EpisodeReplay
    from toolkit.learn.config import LearnerConfig

#: The entry-point group through which installed packages offer learners.
ENTRY_POINT_GROUP = "recon.learners"

#: The learners that ship with recon: name → ``"module:Class"``.
LEARNERS: dict[str, str] = {
    "vdn": "toolkit.learn.value:ValueLearner",
    "qmix": "toolkit.learn.value:ValueLearner",
    "idqn": "toolkit.learn.value:ValueLearner",
    "mappo": "toolkit.learn.onpolicy.ppo:PPOLearner",
    "ippo": "toolkit.learn.onpolicy.ppo:PPOLearner",
}

#: What a class must offer to count as a learner (checked when a plug-in is imported).
REQUIRED = ("act", "observe", "update", "state_dict", "load_state_dict", "policy",
            "load_policy", "initial_hidden")


@dataclass
class Acted:
    """What :meth:`Learner.act` returns: ``actions`` (B, N) int, the next recurrent state
    (opaque to the caller), and per-step values the update needs, name → (B, N, …) array."""

    actions: np.ndarray
    hidden: Any
    extras: dict[str, np.ndarray] = field(default_factory=dict)


@dataclass
class Episodes:
    """K finished episodes, step-aligned with time axis ``max_steps``: ``obs``/``state``/
    ``alive``/``avail`` (K, T + 1, …) include the observation after the last step; the
    rest (K, T, …); steps past ``length`` are zeros. ``avail`` is None on an unmasked env;
    ``extras`` are the :attr:`Acted.extras` of every step."""

    obs: np.ndarray
    state: np.ndarray
    alive: np.ndarray
    actions: np.ndarray
    reward: np.ndarray
    terminated: np.ndarray
    length: np.ndarray
    avail: np.ndarray | None = None
    extras: dict[str, np.ndarray] = field(default_factory=dict)


class ActingPolicy(Protocol):
    """Deterministic decentralised acting: each agent from its own observation history."""

    def initial_hidden(self, batch: int) -> Any:
        """The recurrent state of ``batch`` fresh episode copies."""
        ...

    def act(self, obs: np.ndarray, last_action: np.ndarray, hidden: Any,
            avail: np.ndarray | None = None) -> tuple[np.ndarray, Any]:
        """Actions (B, N) from observations (B, N, D), the previous actions (B, N; -1 at the
        first step) and the available actions (B, N, A) bool when masked; the next state."""
        ...

    def state_dict(self) -> dict[str, Any]:
        """The weights :meth:`Learner.load_policy` rebuilds this policy from."""
        ...


class Learner(Protocol):
    """What the trainer, the collector and the harness use of a learner. A learner class
    may also name the config options it never reads (``ignores``, a set of field names),
    which ``recon train`` then marks unused."""

    spec: EnvSpec
    updates: int
    """Gradient steps taken so far."""
    replay: EpisodeReplay | None
    """An off-policy learner's episode store, which the trainer's checkpoints save in
    segments; None for a learner whose ``state_dict`` holds everything it keeps."""

    def __init__(self, cfg: LearnerConfig, spec: EnvSpec, rng: np.random.Generator,
                 torch_seed: int) -> None: ...

    @classmethod
    def uses_state(cls, cfg: LearnerConfig) -> bool:
        """Whether the learner reads the environment's global state (a foreign env without
        one then gives the concatenated observations)."""
        ...

    @classmethod
    def load_policy(cls, cfg: LearnerConfig, spec: EnvSpec,
                    state: dict[str, Any]) -> ActingPolicy:
        """The policy a :meth:`policy` ``state_dict`` describes, for flying it."""
        ...

    def initial_hidden(self, batch: int) -> Any:
        """The recurrent state of ``batch`` fresh episode copies."""
        ...

    def set_progress(self, env_steps: int, episodes: int) -> None:
        """The run's counters before the next ``act`` (schedules are functions of them)."""
        ...

    def act(self, obs: np.ndarray, last_action: np.ndarray, hidden: Any,
            avail: np.ndarray | None = None) -> Acted:
        """Training actions (exploring) of B copies, as :meth:`ActingPolicy.act` takes them."""
        ...

    def observe(self, episodes: Episodes) -> None:
        """Take finished episodes as experience."""
        ...

    def update(self, env_steps: int, stored: bool) -> list[float]:
        """Run the learning that is due after a collection step (``stored`` False) or after
        :meth:`observe` (True); the losses of the gradient steps taken."""
        ...

    def curve_values(self, env_steps: int, episodes: int) -> dict[str, float]:
        """The schedule's values for a curve row: ``epsilon`` and ``lr`` (NaN where none)."""
        ...

    def policy(self) -> ActingPolicy:
        """The deterministic policy of the current networks (shares their weights)."""
        ...

    def state_dict(self) -> dict[str, Any]:
        """Everything needed to continue exactly (networks, optimiser, counters)."""
        ...

    def load_state_dict(self, data: dict[str, Any]) -> None:
        """Restore from :meth:`state_dict`."""
        ...


def plugins() -> dict[str, str]:
    """Installed plug-in learners: entry-point name → ``"module:Class"`` (first one wins)."""
    return entry_point_targets(ENTRY_POINT_GROUP)


def learner_names() -> list[str]:
    """Every learner name that resolves without ``module:Class``."""
    return sorted(set(LEARNERS) | set(plugins()))


def learner_target(name: str, source: str = "<learner>") -> str:
    """The ``"module:Class"`` that learner ``name`` stands for; ConfigError if unknown."""
    return resolve_target(name, LEARNERS, ENTRY_POINT_GROUP, "learner", learner_names, source)


def learner_class(name: str, source: str = "<learner>") -> type:
    """Import the class of learner ``name`` and check that it implements the protocol."""
    target = learner_target(name, source)
    obj = import_class(name, target, source)
    missing = missing_methods(obj, REQUIRED)
    if missing:
        raise ConfigError(source, "method",
                          f"{name!r}: {target} is not a Learner (no {', '.join(missing)})")
    return obj


def is_learner(name: str) -> bool:
    """Whether ``name`` resolves to a learner (a registered one, or ``module:Class`` of a
    class implementing the protocol)."""
    if name in LEARNERS:
        return True
    try:
        learner_class(name)
    except ConfigError:
        return False
    return True


def make_learner(cfg: LearnerConfig, spec: EnvSpec, rng: np.random.Generator,
                 torch_seed: int) -> Learner:
    """The learner ``cfg.method`` names, built for ``spec``: its random draws come from
    ``rng`` and its network initialisation from ``torch_seed``."""
    return learner_class(cfg.method, "method")(cfg, spec, rng, torch_seed)
