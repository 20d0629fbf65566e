"""Typed configuration of the value-decomposition learner (paper Table 1) and its presets.

Every number the paper leaves open lives here with a default and a one-line docstring.
Where a Table 1 entry is ambiguous, the reading chosen is written next to the default.
The config is a :class:`toolkit.config.Settings` model: unknown options and impossible values
raise :class:`toolkit.errors.ConfigError` naming the source, the field and the reason. To add
an option, add a typed field with a default and a docstring; ``from_dict``, ``--set``,
``config.json`` and the checkpoints pick it up.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Annotated, Any, Literal

from pydantic import Field, model_validator

from toolkit.config import FieldRuleError, Settings
from toolkit.errors import ConfigError
from toolkit.learn.protocol import learner_target

NETWORKS = ("mlp", "gru", "entities", "deepsets")
#: The networks that read the observation's entity sets (any team or target count).
ENTITY_NETWORKS = ("entities", "deepsets")
LOSSES = ("mse", "huber")
TEAM_REWARDS = ("sum", "mean")
SELECT_ON = ("success", "return")
OPTIMIZERS = ("adam", "rmsprop")
VECTOR_RESETS = ("auto", "lockstep")
CRITICS = ("auto", "state", "state_obs", "obs")
CRITIC_NETWORKS = ("actor", "mlp", "gru")
ADVANTAGES = ("gae", "nstep")
GRAD_CLIP_SCOPES = ("joint", "per_network")
TIME_LIMITS = ("bootstrap", "terminal", "terminal_zero")
MIXER_STATES = ("flat", "sets")

#: Values that a saved config (config.json, checkpoint) written before the option existed
#: was trained with; :meth:`LearnerConfig.from_saved` fills them in instead of the defaults.
LEGACY_DEFAULTS: dict[str, Any] = {"vector_reset": "lockstep", "allocator": None,
                                   "time_limit": "bootstrap", "keep_best": True,
                                   "eval_every_steps": 0, "checkpoint_every_steps": 0}

PositiveInt = Annotated[int, Field(ge=1)]
NonNegativeInt = Annotated[int, Field(ge=0)]
PositiveFloat = Annotated[float, Field(gt=0.0)]
Unit = Annotated[float, Field(ge=0.0, le=1.0)]


class LearnerConfig(Settings):
    """Hyper-parameters of one training run; defaults are the paper's Table 1 ("paper" preset).

    Counting conventions: an *environment step* is one decision step of one episode copy
    (a vector env with B copies advances B environment steps per call).
    """

    method: str = "vdn"
    """The learner, a name of the learner registry (:mod:`toolkit.learn.protocol`) or a
    plug-in's ``module:Class``: ``vdn`` (Q_tot = sum Q_i), ``qmix`` (monotonic mixer on the
    state), ``idqn`` (independent Q-learners)."""

    network: Literal[NETWORKS] = "mlp"
    """Agent network: ``mlp`` (observation + previous action), ``gru`` (recurrent history)
    ``entities`` (entity attention over the observation's sets, REFIL / UPDeT) or
    ``deepsets`` (the same with Deep Sets pooling, about a tenth of the cost per entity);
    both need ``env.observation: entities``, see :mod:`toolkit.learn.entity_network`."""

    hidden: PositiveInt = 64
    """Width of the agent network's hidden layers (the paper gives no size)."""

    mixer_embed: PositiveInt = 32
    """QMIX mixing-network width (hypernetwork output size)."""

    hypernet_hidden: PositiveInt = 64
    """QMIX hypernetwork hidden width."""

    mixer_state: Literal[MIXER_STATES] = "flat"
    """How QMIX's hypernetworks read the global state: ``flat`` (one vector, sized to the
    team) or ``sets`` (its UAV and target slots embedded and pooled, any team or target
    count; needs an env that names its state layout, :mod:`toolkit.learn.set_state`)."""

    agent_id_input: bool = True
    """Append a one-hot agent id to each observation (parameter sharing)."""

    last_action_input: bool = True
    """Append the previous action one-hot (zeros at the first step), paper Sec. 3.2."""

    gamma: Unit = 0.99
    """Discount factor γ (Table 1)."""

    lr: PositiveFloat = 0.01
    """Initial learning rate (Table 1: 0.01)."""

    lr_min: PositiveFloat = 0.0005
    """Learning-rate floor (Table 1: 0.0005); lr stays there once reached."""

    lr_decay: Annotated[float, Field(gt=0.0, le=1.0)] = 0.998
    """Per-episode multiplicative lr decay; the paper gives none: 0.998 reaches the floor
    at episode ln(0.05)/ln(0.998) ≈ 1496 of 2000, so the last quarter trains at 0.0005."""

    optimizer: Literal[OPTIMIZERS] = "adam"
    """``adam`` or ``rmsprop`` (the paper names none)."""

    grad_clip: PositiveFloat = 10.0
    """Gradient-norm clipping (not in the paper; keeps lr = 0.01 stable)."""

    loss: Literal[LOSSES] = "huber"
    """TD loss: ``huber`` (δ = 1: Eq. 19's squared error for small TD errors, linear beyond)
    or ``mse`` (paper Eq. 19 as written). Huber by default because r_finish pays 200 at
    once: squared errors of 10⁴ then dominate every minibatch, and on the paper scenario
    VDN with ``mse`` detected both targets in 4/10 greedy episodes against 10/10 (seed 0)."""

    double_q: bool = True
    """Double-Q targets (online argmax, target evaluation); the paper uses plain max
    (``false``), which over-estimates with a noisy 200-scale reward."""

    tau: Unit = 0.01
    """Soft target update θ' ← τθ + (1−τ)θ' after every gradient step (Table 1); for the
    on-policy learners' target critic (``advantage: nstep``), after every update."""

    epsilon_max: Unit = 1.0
    """Initial exploration rate ε (Table 1)."""

    epsilon_min: Unit = 0.1
    """Exploration floor (Table 1)."""

    epsilon_decay: Annotated[float, Field(ge=0.0)] = 0.00001
    """Linear ε decrement per environment step (Table 1: 0.00001): ε hits 0.1 after 90,000
    steps = 225 episodes of 400 steps, i.e. the first 11 % of a 2000 × 400 step run."""

    replay_size: PositiveInt = 100_000
    """Replay capacity in transitions (Table 1), held as ceil(size / max_steps) episodes."""

    batch_size: PositiveInt = 3200
    """Minibatch in transitions (Table 1 "sample size 3200"); a GRU samples
    max(1, batch_size // max_steps) whole episodes (8 episodes of 400 steps)."""

    learning_starts: NonNegativeInt = 3200
    """Table 1 "pre-training steps 3200": environment steps collected before any update."""

    train_every: PositiveInt = 1000
    """Table 1 "training frequency K = 1000": one learning phase every K environment steps."""

    updates_per_train: NonNegativeInt = 12
    """Gradient steps per learning phase. Table 1 "training step size 10,000" read as the
    total number of gradient steps: 2000 × 400 / K = 800 phases, 10,000 / 800 ≈ 12 each."""

    team_reward: Literal[TEAM_REWARDS] = "sum"
    """Team reward from the per-UAV rewards: ``sum`` (the paper's summed reward) or ``mean``."""

    max_steps: PositiveInt = 400
    """Episode step limit for environments that give none (recon takes the scenario's)."""

    num_envs: PositiveInt = 8
    """Episode copies stepped together by the vector env, whose agents act in one batch: a
    recon scenario's copies, or as many envs of a PettingZoo task built from its factory
    (``--env``; a PettingZoo run written before this option kept one copy and resumes
    with one). Speed, not maths: the episodes and their seeds are the same, though the
    random draws of exploring or sampled actions fall in another order."""

    pz_state: Literal["env", "observations"] = "env"
    """What a learner that reads the global state (QMIX's mixer, MAPPO's critic) gets on a
    PettingZoo task: the env's ``state()`` (``env``), or the agents' observations
    concatenated (``observations``: EPyMARL's choice, its gymma wrapper's ``get_state``,
    and on MPE the same numbers without a second observation pass). recon scenarios give
    their own state either way."""

    vector_reset: Literal[VECTOR_RESETS] = "lockstep"
    """When a finished episode copy starts its next episode: ``lockstep`` (all copies start
    together, so a copy that finished waits for the slowest; every committed result was
    trained so) or ``auto`` (per-copy auto-reset: at once, until a checkpoint or greedy
    evaluation is due, when the running episodes finish first). Both are exactly
    reproducible; they train on the same episode seeds in another order, so their results
    differ. ``lockstep`` stays the default: with the ``paper`` preset learning phases take
    about 80 % of a run's time, so ``auto`` collects 1.3-1.5x faster but trains no faster
    (``recon perf --only autoreset``; docs/learning.md). A saved config without the option
    loads as ``lockstep``."""

    checkpoint_every: PositiveInt = 50
    """Episodes between checkpoints (rounded up to a multiple of num_envs)."""

    eval_every: NonNegativeInt = 200
    """Episodes between greedy evaluations (rounded up to a multiple of num_envs; 0: none).
    Not in the paper: each evaluation plays ``eval_episodes`` episodes with ε = 0 on seeds
    fixed for the run and apart from the training seeds, learns nothing from them, writes a
    row of ``eval.csv`` and keeps the best network as ``policy_best.pt`` (the usual model
    selection of MARL benchmarks; ``select_on`` says what "best" means). 200 (10
    evaluations in 2000 episodes, 320 greedy episodes) rather than the earlier 100 (19
    evaluations, 608 episodes): ε reaches its floor near episode 225, so the first
    evaluations only ever scored exploring networks, and picking the best of fewer noisy
    scores of ±9 points overstates the chosen network less; each evaluation keeps its 32
    episodes. Saved configs keep the value they were trained with."""

    eval_every_steps: NonNegativeInt = 0
    """Environment steps between greedy evaluations (EPyMARL's ``test_interval``); 0: every
    ``eval_every`` episodes. When set, ``eval_every`` is unused and an evaluation runs after
    the first episode that ends at least this many steps after the last one, the first
    after the run's first episode (as EPyMARL's loop tests at t_env = 25)."""

    checkpoint_every_steps: NonNegativeInt = 0
    """Environment steps between checkpoints (EPyMARL's ``save_model_interval``), on the
    rule of ``eval_every_steps``; 0: every ``checkpoint_every`` episodes. The run's last
    episode always writes one."""

    keep_best: bool = True
    """Keep the network of the best greedy evaluation as ``policy_best.pt`` (model
    selection, ``select_on``). False: EPyMARL's choice, no selection: only the final
    ``policy.pt`` is written, and suites fly the final network."""

    eval_episodes: PositiveInt = 32
    """Greedy episodes per evaluation (32: a success rate to about ±9 points, one s.d.)."""

    select_on: Literal[SELECT_ON] = "success"
    """What makes an evaluation the best so far: ``success`` (the most successful episodes,
    mean return breaking ties, as SMAC benchmarks select on win rate; an env without a
    success notion falls back to the return) or ``return`` (the mean return alone)."""

    episode_batch: NonNegativeInt = 0
    """Whole episodes per minibatch, drawn without replacement, for either network (EPyMARL's
    ``batch_size``); 0: the MLP samples ``batch_size`` single transitions and the GRU
    ``batch_size // max_steps`` episodes."""

    replay_episodes: NonNegativeInt = 0
    """Replay capacity in episodes (EPyMARL's ``buffer_size``); 0: ``replay_size`` transitions
    held as ceil(replay_size / max_steps) episodes."""

    standardise_rewards: bool = False
    """Standardise the team reward of each minibatch (on-policy: of each update's batch) by
    a running mean and variance of every reward sampled so far (EPyMARL's
    ``standardise_rewards``)."""

    target_update_every: NonNegativeInt = 0
    """Hard target update (θ' ← θ) every K gradient steps (on-policy, ``advantage: nstep``:
    every K updates) (EPyMARL's ``target_update_interval_or_tau`` > 1); 0: the soft update
    with ``tau``."""

    epsilon_anneal_steps: NonNegativeInt = 0
    """Anneal ε linearly from ``epsilon_max`` to ``epsilon_min`` over this many environment
    steps (EPyMARL's ``epsilon_anneal_time``); 0: the ``epsilon_decay`` slope."""

    learn_after_store: bool = False
    """Learn once per round after its finished episodes enter the replay (EPyMARL's episode
    runner: one update per episode), and only once the replay holds a whole minibatch of
    episodes; ``train_every`` is then unused. False: on the ``train_every`` schedule,
    during the round."""

    numpy_acting: bool = False
    """Compute the MLP's acting Q-values in numpy (float32, on views of the weights) rather
    than torch: several times cheaper for one env copy at a time, equal to float32
    rounding (so a near-tie may break the other way: runs are reproducible, but not bit for
    bit equal to runs with ``false``)."""

    allocator: str | None = None
    """Train with an allocation in the loop (recon only): ``module:Class`` of a
    :class:`toolkit.allocation.Allocator`, imported when the env is built, that sets every
    episode copy's Eq. 23 task flags as a policy flown with it gets them
    (:mod:`toolkit.envs.allocated`); ``assign-<learner>`` trains with
    ``baselines.hybrid:MilpAllocator``. None: the scenario's fixed split
    (``env.task_allocation``)."""

    rollout_episodes: PositiveInt = 10
    """On-policy learners (``mappo``, ``ippo``): finished episodes per update, collected
    with the current policy (EPyMARL's ``batch_size`` of the parallel runner)."""

    ppo_epochs: PositiveInt = 4
    """On-policy: passes over each batch of episodes (EPyMARL's ``epochs``)."""

    ppo_minibatches: PositiveInt = 1
    """On-policy: minibatches of whole episodes per pass."""

    ppo_clip: Unit = 0.2
    """On-policy: clip range ε of the probability ratio (EPyMARL's ``eps_clip``)."""

    gae_lambda: Unit = 0.95
    """On-policy: λ of the GAE(λ) advantages (1: Monte-Carlo returns minus the value)."""

    entropy_coef: Annotated[float, Field(ge=0.0)] = 0.01
    """On-policy: weight of the policy-entropy bonus."""

    value_coef: Annotated[float, Field(ge=0.0)] = 0.5
    """On-policy: weight of the value loss in the joint loss."""

    value_clip: Annotated[float, Field(ge=0.0)] = 0.2
    """On-policy: the value moves at most this far from the rollout's value per update, in
    the critic's (normalised) units, the loss taking the worse of clipped and unclipped;
    0: unclipped."""

    value_norm: bool = True
    """On-policy: the critic predicts value targets standardised by their running mean and
    variance (the MAPPO paper's value normalisation)."""

    advantage_norm: bool = True
    """On-policy: standardise each batch's advantages (over the steps of alive agents)."""

    critic: Literal[CRITICS] = "auto"
    """On-policy critic input: ``state`` (the env's global state, MAPPO's centralised
    value), ``state_obs`` (the state and the agent's own observation: EPyMARL's and the
    MAPPO paper's agent-specific variant), ``obs`` (the agent's observation alone, IPPO);
    ``auto``: ``state`` for ``mappo``, ``obs`` for ``ippo``. An agent id one-hot is always
    appended."""

    critic_network: Literal[CRITIC_NETWORKS] = "actor"
    """On-policy critic network: ``actor`` (the actor's ``network``), ``mlp`` (two hidden
    ReLU layers of ``hidden`` units on the step's input alone: EPyMARL's critics, which are
    feed-forward whatever ``use_rnn`` says) or ``gru``."""

    advantage: Literal[ADVANTAGES] = "gae"
    """On-policy advantage estimator: ``gae`` (GAE(``gae_lambda``) on the values of the
    rollout, computed once per update) or ``nstep`` (EPyMARL's ``ppo_learner``: the
    ``q_nstep``-step return, bootstrapped from the target critic (``tau`` /
    ``target_update_every``), minus the current critic's value, recomputed at every
    gradient step; the critic regresses on the same n-step returns)."""

    q_nstep: PositiveInt = 5
    """On-policy, ``advantage: nstep``: rewards summed before the bootstrap (EPyMARL's
    ``q_nstep``)."""

    grad_clip_scope: Literal[GRAD_CLIP_SCOPES] = "joint"
    """On-policy: clip the gradient norm at ``grad_clip`` over actor and critic together
    (``joint``) or over each network alone (``per_network``: EPyMARL's separate actor and
    critic optimisers, which with Adam's per-weight steps and disjoint weights is the same
    update)."""

    time_limit: Literal[TIME_LIMITS] = "bootstrap"
    """What the learner is told about an episode cut by its step limit (the env's
    truncation or ``max_steps``): ``bootstrap`` (recon's: a truncation, not an end; the
    target of the last step bootstraps from the value of the next observation, which is
    right for a limit the agents cannot see), ``terminal`` (the last step is learned as
    terminal, its reward kept) or ``terminal_zero`` (EPyMARL's on PettingZoo tasks: terminal
    and reward 0, since its wrapper drops the rewards of the step on which the env's agents
    leave; EPyMARL also does so when all agents terminate, which recon does not copy). The
    curve, eval.csv and every printed return count the real rewards either way."""

    death_mask: bool = True
    """On-policy: a lost agent's critic input is zeros but its id (the MAPPO paper's death
    masking); its steps after the loss count in no loss either way."""

    torch_threads: PositiveInt = 1
    """torch intra-op threads during training (1: this machine has 2 shared cores)."""

    smoothing: Unit = 0.95
    """Exponential smoothing factor of the plotted learning curve (Fig. 10)."""

    logger: Literal["csv", "tensorboard", "wandb"] = "csv"
    """Where the curve and evaluation rows also go (:mod:`toolkit.learn.loggers`): ``csv``
    (curve.csv and eval.csv alone), ``tensorboard`` (RUN/tensorboard/) or ``wandb``."""

    @model_validator(mode="after")
    def _rules(self) -> LearnerConfig:
        try:
            learner_target(self.method)
        except ConfigError as exc:
            raise FieldRuleError("method", exc.reason) from None
        if self.epsilon_min > self.epsilon_max:
            raise FieldRuleError("epsilon_min", "must not exceed epsilon_max")
        if self.allocator is not None:
            module, sep, attr = self.allocator.partition(":")
            if not sep or not module.strip() or not attr.strip():
                raise FieldRuleError("allocator",
                                     f"expected module:Class, got {self.allocator!r}")
        return self

    @classmethod
    def from_saved(cls, data: Mapping[str, Any], source: str = "config") -> LearnerConfig:
        """Build from a saved config (config.json, checkpoint): options it lacks take
        :data:`LEGACY_DEFAULTS` (what runs made before they existed did), then the defaults."""
        return cls.from_dict({**LEGACY_DEFAULTS, **data}, source)

    @property
    def capacity_episodes(self) -> int:
        """Replay capacity in episodes (``replay_episodes``, else of ``max_steps`` steps)."""
        if self.replay_episodes > 0:
            return self.replay_episodes
        return max(1, math.ceil(self.replay_size / self.max_steps))

    @property
    def batch_episodes(self) -> int:
        """Episodes per minibatch when whole episodes are sampled."""
        if self.episode_batch > 0:
            return self.episode_batch
        return max(1, self.batch_size // self.max_steps)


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
    # EPyMARL's value-based algorithms (uoe-agents/epymarl src/config/default.yaml and
    # algs/vdn.yaml, qmix.yaml; iql.yaml in METHOD_PRESETS): docs/learning.md maps each
    # option to EPyMARL's name. Nothing in it is tuned for recon_v0.
    "epymarl": {
        "network": "mlp", "hidden": 64, "agent_id_input": True, "last_action_input": False,
        "mixer_embed": 32, "hypernet_hidden": 64, "mixer_state": "flat", "gamma": 0.99,
        "lr": 0.0005, "lr_min": 0.0005, "lr_decay": 1.0, "optimizer": "adam",
        "grad_clip": 10.0, "loss": "mse", "double_q": True, "target_update_every": 200,
        "epsilon_max": 1.0, "epsilon_min": 0.05, "epsilon_anneal_steps": 50_000,
        "replay_episodes": 5000, "episode_batch": 32, "learning_starts": 0,
        "updates_per_train": 1, "learn_after_store": True, "standardise_rewards": True,
        "team_reward": "sum", "num_envs": 1, "numpy_acting": True, "pz_state": "observations",
        # EPyMARL's cadence (gymma.yaml: test_interval 50000, test_nepisode 100; default.yaml
        # save_model_interval 50000) and its PettingZoo time-limit handling; no model
        # selection (EPyMARL reports its last test and keeps the final network)
        "eval_every_steps": 50_000, "eval_episodes": 100, "checkpoint_every_steps": 50_000,
        "keep_best": False, "select_on": "return", "time_limit": "terminal_zero",
    },
}

#: Values of the ``epymarl`` preset that are recon's own choice, not EPyMARL's (flagged
#: at start-up as the defaults are): ``numpy_acting`` (the same Q-values to float32
#: rounding, computed faster).
NOT_FROM_EPYMARL = frozenset({"numpy_acting"})

#: EPyMARL's mappo.yaml and ippo.yaml at cbc38c0 with its ppo_learner.py (they differ only in
#: the critic's input; docs/learning.md maps each name): a recurrent actor (GRU 128) and a
#: feed-forward critic, 10 parallel episodes per update (started together, as its parallel
#: runner does), 4 epochs on the whole batch,
#: ε_clip 0.2, entropy 0.001, rewards standardised, 5-step advantages on a soft-updated
#: (τ 0.01) target critic, separate actor and critic optimisers, no advantage or value
#: normalisation, no value clipping.
_EPYMARL_PPO: dict[str, Any] = {
    "network": "gru", "hidden": 128, "critic_network": "mlp", "lr": 0.0003,
    "lr_min": 0.0003, "lr_decay": 1.0, "num_envs": 10, "rollout_episodes": 10,
    "vector_reset": "lockstep", "ppo_epochs": 4, "ppo_minibatches": 1, "ppo_clip": 0.2,
    "entropy_coef": 0.001, "pz_state": "observations",
    "value_coef": 1.0, "value_norm": False, "advantage_norm": False, "value_clip": 0.0,
    "standardise_rewards": True, "advantage": "nstep", "q_nstep": 5, "tau": 0.01,
    "target_update_every": 0, "grad_clip_scope": "per_network",
}

#: Per-method changes on top of a preset (EPyMARL's iql.yaml differs from vdn/qmix).
METHOD_PRESETS: dict[str, dict[str, dict[str, Any]]] = {
    # MAPPO and IPPO on recon_v0 (docs/learning.md, "MAPPO on the paper scenario"): 10
    # epochs of 4 minibatches, 40 Adam steps per update instead of 4 (the MAPPO paper's
    # ranges: 5-15 epochs, 1-4 minibatches). With 4 steps per 16 episodes the policy stayed
    # near uniform (entropy 1.97 of ln 9 = 2.20 after 320 episodes) and its greedy policy
    # lost all 3 UAVs; chosen on short training runs' greedy evaluations (eval.csv).
    "paper": {
        "mappo": {"ppo_epochs": 10, "ppo_minibatches": 4},
        "ippo": {"ppo_epochs": 10, "ppo_minibatches": 4},
    },
    "epymarl": {
        "idqn": {"network": "gru", "hidden": 128, "lr": 0.0003, "lr_min": 0.0003,
                 "epsilon_anneal_steps": 200_000},
        "mappo": {**_EPYMARL_PPO, "critic": "state"},
        "ippo": {**_EPYMARL_PPO, "critic": "obs"},
    },
}


#: Options only the on-policy learners (MAPPO, IPPO) read.
ON_POLICY_OPTIONS = frozenset({
    "rollout_episodes", "ppo_epochs", "ppo_minibatches", "ppo_clip", "gae_lambda",
    "entropy_coef", "value_coef", "value_clip", "value_norm", "advantage_norm", "critic",
    "death_mask", "critic_network", "advantage", "q_nstep", "grad_clip_scope",
})
#: Options only the value learners (VDN, QMIX, IDQN) read.
VALUE_OPTIONS = frozenset({
    "mixer_embed", "hypernet_hidden", "mixer_state", "optimizer", "loss", "double_q",
    "epsilon_max", "epsilon_min", "epsilon_decay", "epsilon_anneal_steps", "replay_size",
    "batch_size", "learning_starts", "train_every", "updates_per_train", "episode_batch",
    "replay_episodes", "learn_after_store", "numpy_acting",
})

#: Per-learner options under every preset (the Table 1 learning rate suits the value
#: learners only; 5e-4 is the MAPPO paper's MPE and SMAC rate).
LEARNER_DEFAULTS: dict[str, dict[str, Any]] = {
    "mappo": {"lr": 0.0005, "lr_min": 0.0005, "lr_decay": 1.0},
    "ippo": {"lr": 0.0005, "lr_min": 0.0005, "lr_decay": 1.0},
}


#: Presets whose values are not tuned for recon_v0 (the rest are; see describe.py).
GENERIC_PRESETS = ("epymarl",)


def preset(name: str, method: str = "vdn") -> LearnerConfig:
    """Config for the named preset and method; unknown names raise ConfigError."""
    if name not in PRESETS:
        raise ConfigError("--preset", name, f"unknown preset (known: {', '.join(PRESETS)})")
    return LearnerConfig.from_dict(
        {**preset_options(name, method), "method": method}, f"preset {name}")


def preset_options(name: str, method: str) -> dict[str, Any]:
    """The options preset ``name`` sets for ``method`` (unknown names: ConfigError)."""
    if name not in PRESETS:
        raise ConfigError("--preset", name, f"unknown preset (known: {', '.join(PRESETS)})")
    return {**LEARNER_DEFAULTS.get(method, {}), **PRESETS[name],
            **METHOD_PRESETS.get(name, {}).get(method, {})}
