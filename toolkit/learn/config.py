"""Typed configuration of the value-decomposition learner (paper Table 1) and its presets.

Every number the paper leaves open lives here with a default and a one-line docstring.
Where a Table 1 entry is ambiguous, the reading chosen is written next to the default.
Unknown options raise :class:`toolkit.errors.ConfigError`.
"""

from __future__ import annotations

import dataclasses
import json
import math
import types
import typing
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field, fields
from typing import Any

from toolkit.errors import ConfigError

METHODS = ("vdn", "qmix", "idqn")
NETWORKS = ("mlp", "gru")
LOSSES = ("mse", "huber")
TEAM_REWARDS = ("sum", "mean")
SELECT_ON = ("success", "return")
VECTOR_RESETS = ("auto", "lockstep")

#: Values that a saved config (config.json, checkpoint) written before the option existed
#: was trained with; :func:`saved_config` fills them in instead of today's defaults.
LEGACY_DEFAULTS: dict[str, Any] = {"vector_reset": "lockstep"}


@dataclass
class LearnerConfig:
    """Hyper-parameters of one training run; defaults are the paper's Table 1 ("paper" preset).

    Counting conventions: an *environment step* is one decision step of one episode copy
    (a vector env with B copies advances B environment steps per call).
    """

    method: str = "vdn"
    """Mixer: ``vdn`` (Q_tot = sum Q_i), ``qmix`` (monotonic mixer on the state), ``idqn``."""

    network: str = "mlp"
    """Agent network: ``mlp`` (observation + previous action) or ``gru`` (recurrent history)."""

    hidden: int = 64
    """Width of the agent network's hidden layers (the paper gives no size)."""

    mixer_embed: int = 32
    """QMIX mixing-network width (hypernetwork output size)."""

    hypernet_hidden: int = 64
    """QMIX hypernetwork hidden width."""

    agent_id_input: bool = True
    """Append a one-hot agent id to each observation (parameter sharing)."""

    last_action_input: bool = True
    """Append the previous action one-hot (zeros at the first step), paper Sec. 3.2."""

    gamma: float = 0.99
    """Discount factor γ (Table 1)."""

    lr: float = 0.01
    """Initial learning rate (Table 1: 0.01)."""

    lr_min: float = 0.0005
    """Learning-rate floor (Table 1: 0.0005); lr stays there once reached."""

    lr_decay: float = 0.998
    """Per-episode multiplicative lr decay; the paper gives none: 0.998 reaches the floor
    at episode ln(0.05)/ln(0.998) ≈ 1496 of 2000, so the last quarter trains at 0.0005."""

    optimizer: str = "adam"
    """``adam`` or ``rmsprop`` (the paper names none)."""

    grad_clip: float = 10.0
    """Gradient-norm clipping (not in the paper; keeps lr = 0.01 stable)."""

    loss: str = "huber"
    """TD loss: ``huber`` (δ = 1: Eq. 19's squared error for small TD errors, linear beyond)
    or ``mse`` (paper Eq. 19 as written). Huber by default because r_finish pays 200 at
    once: squared errors of 10⁴ then dominate every minibatch, and on the paper scenario
    VDN with ``mse`` detected both targets in 4/10 greedy episodes against 10/10 (seed 0)."""

    double_q: bool = True
    """Double-Q targets (online argmax, target evaluation); the paper uses plain max
    (``false``), which over-estimates with a noisy 200-scale reward."""

    tau: float = 0.01
    """Soft target update θ' ← τθ + (1−τ)θ' after every gradient step (Table 1)."""

    epsilon_max: float = 1.0
    """Initial exploration rate ε (Table 1)."""

    epsilon_min: float = 0.1
    """Exploration floor (Table 1)."""

    epsilon_decay: float = 0.00001
    """Linear ε decrement per environment step (Table 1: 0.00001): ε hits 0.1 after 90,000
    steps = 225 episodes of 400 steps, i.e. the first 11 % of a 2000 × 400 step run."""

    replay_size: int = 100_000
    """Replay capacity in transitions (Table 1), held as ceil(size / max_steps) episodes."""

    batch_size: int = 3200
    """Minibatch in transitions (Table 1 "sample size 3200"); a GRU samples
    max(1, batch_size // max_steps) whole episodes (8 episodes of 400 steps)."""

    learning_starts: int = 3200
    """Table 1 "pre-training steps 3200": environment steps collected before any update."""

    train_every: int = 1000
    """Table 1 "training frequency K = 1000": one learning phase every K environment steps."""

    updates_per_train: int = 12
    """Gradient steps per learning phase. Table 1 "training step size 10,000" read as the
    total number of gradient steps: 2000 × 400 / K = 800 phases, 10,000 / 800 ≈ 12 each."""

    team_reward: str = "sum"
    """Team reward from the per-UAV rewards: ``sum`` (the paper's summed reward) or ``mean``."""

    max_steps: int = 400
    """Episode step limit for environments that give none (recon takes the scenario's)."""

    num_envs: int = 8
    """Episode copies stepped together by the vector env (recon only; speed, not maths)."""

    vector_reset: str = "lockstep"
    """When a finished episode copy starts its next episode: ``lockstep`` (all copies start
    together, so a copy that finished waits for the slowest; every committed result was
    trained so) or ``auto`` (per-copy auto-reset: at once, until a checkpoint or greedy
    evaluation is due, when the running episodes finish first). Both are exactly
    reproducible; they train on the same episode seeds in another order, so their results
    differ. ``lockstep`` stays the default: with the ``paper`` preset learning phases take
    about 80 % of a run's time, so ``auto`` collects 1.3-1.5x faster but trains no faster
    (``recon perf --only autoreset``; docs/learning.md). A saved config without the option
    loads as ``lockstep``."""

    checkpoint_every: int = 50
    """Episodes between checkpoints (rounded up to a multiple of num_envs)."""

    eval_every: int = 100
    """Episodes between greedy evaluations (rounded up to a multiple of num_envs; 0: none).
    Not in the paper: each evaluation plays ``eval_episodes`` episodes with ε = 0 on seeds
    fixed for the run and apart from the training seeds, learns nothing from them, writes a
    row of ``eval.csv`` and keeps the best network as ``policy_best.pt`` (the usual model
    selection of MARL benchmarks; ``select_on`` says what "best" means)."""

    eval_episodes: int = 32
    """Greedy episodes per evaluation (32: a success rate to about ±9 points, one s.d.)."""

    select_on: str = "success"
    """What makes an evaluation the best so far: ``success`` (the most successful episodes,
    mean return breaking ties, as SMAC benchmarks select on win rate; an env without a
    success notion falls back to the return) or ``return`` (the mean return alone)."""

    torch_threads: int = 1
    """torch intra-op threads during training (1: this machine has 2 shared cores)."""

    smoothing: float = 0.95
    """Exponential smoothing factor of the plotted learning curve (Fig. 10)."""

    extra: dict[str, Any] = field(default_factory=dict, repr=False)
    """Reserved (must stay empty): keeps the JSON form forward-compatible."""

    def __post_init__(self) -> None:
        self.validate("config")

    def validate(self, source: str) -> None:
        """Raise ConfigError naming ``source`` and the field for an impossible value."""
        choices = {
            "method": METHODS,
            "network": NETWORKS,
            "loss": LOSSES,
            "team_reward": TEAM_REWARDS,
            "optimizer": ("adam", "rmsprop"),
            "select_on": SELECT_ON,
            "vector_reset": VECTOR_RESETS,
        }
        for name, allowed in choices.items():
            if getattr(self, name) not in allowed:
                raise ConfigError(source, name, f"must be one of {', '.join(allowed)}")
        positive_int = (
            "hidden", "mixer_embed", "hypernet_hidden", "replay_size", "batch_size",
            "train_every", "max_steps", "num_envs", "checkpoint_every", "torch_threads",
            "eval_episodes",
        )
        for name in positive_int:
            if getattr(self, name) < 1:
                raise ConfigError(source, name, "must be a positive integer")
        for name in ("learning_starts", "updates_per_train", "eval_every"):
            if getattr(self, name) < 0:
                raise ConfigError(source, name, "must be >= 0")
        unit = ("gamma", "tau", "epsilon_max", "epsilon_min", "smoothing")
        for name in unit:
            value = getattr(self, name)
            if not (math.isfinite(value) and 0.0 <= value <= 1.0):
                raise ConfigError(source, name, "must lie in [0, 1]")
        for name in ("lr", "lr_min", "lr_decay", "grad_clip"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0.0):
                raise ConfigError(source, name, "must be a positive finite number")
        if self.lr_decay > 1.0:
            raise ConfigError(source, "lr_decay", "must be <= 1 (a decay)")
        if not (math.isfinite(self.epsilon_decay) and self.epsilon_decay >= 0.0):
            raise ConfigError(source, "epsilon_decay", "must be >= 0")
        if self.epsilon_min > self.epsilon_max:
            raise ConfigError(source, "epsilon_min", "must not exceed epsilon_max")
        if self.extra:
            raise ConfigError(source, "extra", f"unknown options {sorted(self.extra)}")

    # ----------------------------------------------------------------- conversions
    def to_dict(self) -> dict[str, Any]:
        """Plain JSON-able dictionary of every option (``extra`` omitted)."""
        out = dataclasses.asdict(self)
        out.pop("extra")
        return out

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], source: str = "config") -> LearnerConfig:
        """Build from a mapping; unknown keys or wrong types raise ConfigError."""
        known = {f.name: f for f in fields(cls) if f.name != "extra"}
        unknown = sorted(set(data) - set(known))
        if unknown:
            raise ConfigError(source, unknown[0], f"unknown option (known: {', '.join(known)})")
        kwargs = {name: _coerce(source, name, known[name], value) for name, value in data.items()}
        try:
            cfg = cls(**kwargs)
        except ConfigError as exc:
            raise ConfigError(source, exc.field, exc.reason) from None
        return cfg

    @classmethod
    def from_saved(cls, data: Mapping[str, Any], source: str = "config") -> LearnerConfig:
        """Build from a saved config (config.json, checkpoint): options it lacks take
        :data:`LEGACY_DEFAULTS` (what runs made before they existed did), then the defaults."""
        return cls.from_dict({**LEGACY_DEFAULTS, **data}, source)

    def replace(self, source: str = "config", **changes: Any) -> LearnerConfig:
        """Copy with ``changes`` applied (validated like ``from_dict``)."""
        data = self.to_dict()
        data.update(changes)
        return LearnerConfig.from_dict(data, source)

    def with_overrides(self, items: Iterable[str], source: str = "--set") -> LearnerConfig:
        """Apply ``key=value`` strings (values parsed as JSON when possible)."""
        changes: dict[str, Any] = {}
        for item in items:
            key, sep, raw = item.partition("=")
            key = key.strip()
            if not sep or not key:
                raise ConfigError(source, item, "expected key=value")
            try:
                changes[key] = json.loads(raw)
            except json.JSONDecodeError:
                changes[key] = raw.strip()
        return self.replace(source, **changes)

    @property
    def capacity_episodes(self) -> int:
        """Replay capacity in episodes of ``max_steps`` steps."""
        return max(1, math.ceil(self.replay_size / self.max_steps))

    @property
    def batch_episodes(self) -> int:
        """Episodes per minibatch for the recurrent network."""
        return max(1, self.batch_size // self.max_steps)


def _coerce(source: str, name: str, f: dataclasses.Field, value: Any) -> Any:
    """Check ``value`` against the field's annotated type (ints may stand for floats)."""
    hints = typing.get_type_hints(LearnerConfig)
    kind = hints[name]
    if isinstance(kind, types.GenericAlias):
        kind = typing.get_origin(kind)
    if kind is bool:
        if isinstance(value, bool):
            return value
    elif kind is int:
        if isinstance(value, int) and not isinstance(value, bool):
            return value
        if isinstance(value, float) and value.is_integer():
            return int(value)
    elif kind is float:
        if isinstance(value, int | float) and not isinstance(value, bool):
            return float(value)
    elif kind is str:
        if isinstance(value, str):
            return value
    raise ConfigError(source, name, f"expected {getattr(kind, '__name__', kind)}, got {value!r}")


#: Named presets: option changes on top of the Table 1 defaults.
PRESETS: dict[str, dict[str, Any]] = {
    "paper": {},  # Table 1, with the Huber loss and double-Q of the defaults
    # Quick runs (smoke checks, quick benchmark suites): the paper's schedule for ε, lr, τ
    # and replay, with under half the sampling work per environment step (4 updates of 1024
    # transitions every 250 steps = 16.4 sampled transitions per step, against Table 1's
    # 12 × 3200 / 1000 = 38.4). The paper-scenario results use "paper", which fits 2000
    # episodes in well under 30 minutes on one core.
    "fast": {"batch_size": 1024, "train_every": 250, "updates_per_train": 4},
    # The paper's update exactly as written: squared TD error (Eq. 19) and plain max targets.
    "literal": {"loss": "mse", "double_q": False},
}


def preset(name: str, method: str = "vdn") -> LearnerConfig:
    """Config for the named preset and method; unknown names raise ConfigError."""
    if name not in PRESETS:
        raise ConfigError("--preset", name, f"unknown preset (known: {', '.join(PRESETS)})")
    return LearnerConfig.from_dict({**PRESETS[name], "method": method}, f"preset {name}")
