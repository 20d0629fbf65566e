"""Start or resume a training run from user-level choices (CLI, benchmark suites).

A run folder is self-describing: ``config.json`` names the environment (a recon scenario
file with its SHA-256, or a PettingZoo ``module:factory``), the learner options and the
seed, so ``resume`` needs nothing but the folder.
"""

from __future__ import annotations

import hashlib
from collections.abc import Callable, Iterable, Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

from toolkit.errors import ConfigError
from toolkit.folder_lock import folder_lock
from toolkit.input_digests import check_inputs
from toolkit.learn.adapters import BatchEnv, PettingZooAdapter, build_env
from toolkit.learn.config import LearnerConfig, preset, preset_options
from toolkit.learn.describe import describe_config
from toolkit.learn.protocol import learner_class, learner_target
from toolkit.learn.train import (
    BEST_POLICY_FILE,
    CHECKPOINT_FILE,
    CONFIG_FILE,
    Trainer,
    TrainResult,
    read_run_config,
)
from toolkit.names import seed_problem

if TYPE_CHECKING:
    from toolkit.methods import TrainRequest


def file_sha256(path: Path) -> str:
    """Hex SHA-256 of a file's bytes."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


#: The env kinds that are recon_v0 worlds (a scenario file, a family's draws).
RECON_KINDS = ("recon", "family")


def family_env_info(family: str | Path) -> dict[str, Any]:
    """The ``env`` section of config.json for training over a family (a file or a shipped
    name): its file and SHA-256, the split trained on and the one selection evaluates on."""
    from toolkit.families import (
        SELECTION_SPLIT,
        TRAIN_SPLIT,
        load_family,
        missing_training_split,
        resolve_family,
    )

    path = resolve_family(family)
    if path is None:
        raise ConfigError(str(family), "--family", "no such family file or shipped family")
    split = missing_training_split(load_family(path))
    if split is not None:
        raise ConfigError(str(path), "splits", f"training over a family needs a {split!r} "
                          f"split (model selection evaluates on {SELECTION_SPLIT!r})")
    return {"kind": "family", "family": str(path), "family_sha256": file_sha256(path),
            "split": TRAIN_SPLIT, "selection_split": SELECTION_SPLIT}


def env_info(
    scenario: str | Path | None, env_factory: str | None,
    env_args: Mapping[str, Any] | None = None, family: str | Path | None = None,
) -> dict[str, Any]:
    """The ``env`` section of config.json for a scenario file, a family or a PettingZoo
    factory (with its keyword arguments)."""
    if family is not None:
        if scenario is not None or env_factory:
            raise ConfigError("recon train", "--family",
                              "give one of --scenario, --family or --env")
        return family_env_info(family)
    if env_factory:
        if scenario is not None:
            raise ConfigError("recon train", "--env", "give either --scenario or --env")
        return {"kind": "pettingzoo", "factory": env_factory, "args": dict(env_args or {})}
    if env_args:
        raise ConfigError("--env-arg", next(iter(env_args)), "needs --env (a factory)")
    if scenario is None:
        raise ConfigError("recon train", "--scenario", "give a scenario file or --env")
    path = Path(scenario)
    if not path.is_file():
        raise ConfigError(str(path), "file", "no such scenario file")
    return {"kind": "recon", "scenario": str(path), "scenario_sha256": file_sha256(path)}


def make_env(
    info: Mapping[str, Any], cfg: LearnerConfig, check_hash: bool = False,
    explicit_max_steps: bool = True, source: str = "config",
) -> BatchEnv:
    """Build the BatchEnv that ``info`` (a config.json ``env`` section) describes. A
    PettingZoo env's declared episode limit replaces ``cfg.max_steps`` unless that was
    given explicitly. ``cfg.allocator`` is imported here (errors name ``source``)."""
    kind = info.get("kind")
    if cfg.allocator is not None and kind != "recon":
        raise ConfigError(source, "allocator", "only a recon scenario takes an allocator")
    if kind == "pettingzoo":
        return _pettingzoo_env(info, cfg, explicit_max_steps, source)
    if kind == "family":
        return fits_learner(_family_env(info, cfg, str(info["split"]), check_hash), cfg,
                             str(info["family"]))
    if kind == "recon":
        path = Path(str(info["scenario"]))
        if check_hash and path.is_file() and file_sha256(path) != info.get("scenario_sha256"):
            raise ConfigError(str(path), "scenario_sha256",
                              "scenario file changed since the run started; resume refused")
        from toolkit.allocation import load_allocator
        from toolkit.learn.recon_adapter import ReconAdapter

        allocator = None if cfg.allocator is None else load_allocator(cfg.allocator, source)
        return fits_learner(ReconAdapter(path, cfg.num_envs, allocator), cfg, str(path))
    raise ConfigError(CONFIG_FILE, "env.kind", f"unknown environment kind {kind!r}")


def with_copies(info: Mapping[str, Any], cfg: LearnerConfig,
                sources: Mapping[str, str]) -> dict[str, Any]:
    """A new run's ``env`` section: a PettingZoo task's gains ``copies``, the envs stepped
    together: ``cfg.num_envs`` where a preset or the user set it, else one (recon's
    default of 8 is for its own scenarios). A section without it, written before copies
    existed, builds one copy, as its run was trained with."""
    out = dict(info)
    if out.get("kind") == "pettingzoo":
        out["copies"] = int(cfg.num_envs) if sources.get("num_envs", "default") != "default" \
            else 1
    return out


def _pettingzoo_env(info: Mapping[str, Any], cfg: LearnerConfig, explicit_max_steps: bool,
                    source: str) -> BatchEnv:
    """The PettingZoo task of ``info``: one adapter, or ``info["copies"]`` of them."""
    factory = str(info["factory"])
    use_state = learner_class(cfg.method, source).uses_state(cfg) and cfg.pz_state == "env"
    copies = info.get("copies", 1)
    if isinstance(copies, bool) or not isinstance(copies, int) or copies < 1:
        raise ConfigError(source, "env.copies", f"must be a whole number >= 1, got {copies!r}")
    adapters = [PettingZooAdapter(build_env(factory, info.get("args") or {}),
                                  cfg.max_steps if explicit_max_steps else None,
                                  source=factory, default_max_steps=cfg.max_steps,
                                  use_state=use_state)
                for _ in range(copies)]
    if copies == 1:
        return adapters[0]
    from toolkit.learn.pz_copies import PettingZooCopies

    return PettingZooCopies(adapters, source=factory)


def fits_learner(env: BatchEnv, cfg: LearnerConfig, source: str) -> BatchEnv:
    """``env``, unless its scenario's actions are continuous and the learner picks one of
    finitely many (a ConfigError naming the scenario or family file and ``env.actions``)."""
    if env.spec.continuous and not getattr(learner_class(cfg.method, source),
                                           "continuous_actions", True):
        raise ConfigError(source, "env.actions", f"continuous, but {cfg.method} picks one of "
                          "the 9 discrete manoeuvres; train mappo or ippo, or set "
                          "env.actions: discrete")
    return env


def _family_env(info: Mapping[str, Any], cfg: LearnerConfig, split: str,
                check_hash: bool) -> BatchEnv:
    """The FamilyAdapter of a family run's ``split`` (its file's hash checked on resume)."""
    from toolkit.families import DrawSource, load_family
    from toolkit.learn.family_adapter import FamilyAdapter

    path = Path(str(info["family"]))
    if check_hash and path.is_file() and file_sha256(path) != info.get("family_sha256"):
        raise ConfigError(str(path), "family_sha256",
                          "family file changed since the run started; resume refused")
    return FamilyAdapter(DrawSource(load_family(path), split), cfg.num_envs)


def make_eval_env(info: Mapping[str, Any], cfg: LearnerConfig) -> BatchEnv | None:
    """Where a run's greedy evaluations play when not on its training env: a family run's
    selection split (so that the best policy is chosen on worlds training never met and
    that the test split never gives); None otherwise."""
    if info.get("kind") != "family":
        return None
    return _family_env(info, cfg, str(info["selection_split"]), check_hash=False)


def resolve_config(
    method: str,
    preset_name: str = "paper",
    overrides: Iterable[str] = (),
    options: Mapping[str, Any] | None = None,
) -> LearnerConfig:
    """Preset, then ``options`` (a mapping), then ``key=value`` overrides; method last."""
    learner_target(method, "--method")
    cfg = preset(preset_name, method)
    if options:
        cfg = cfg.replace("options", **dict(options))
    cfg = cfg.with_overrides(list(overrides))
    if cfg.method != method:
        raise ConfigError("--set", "method", "use --method to choose the method")
    return cfg


def config_sources(
    method: str, preset_name: str = "paper", overrides: Iterable[str] = (),
    options: Mapping[str, Any] | None = None,
) -> dict[str, str]:
    """Where each explicitly chosen option came from (``--set``, ``options``, ``preset
    NAME``); options absent from the result keep LearnerConfig's defaults."""
    out = {name: f"preset {preset_name}" for name in preset_options(preset_name, method)}
    out.update({name: "options" for name in (options or {})})
    for item in overrides:
        out[item.partition("=")[0].strip()] = "--set"
    out["method"] = "--method"
    return out


def start_training(
    method: str,
    out_dir: Path,
    *,
    scenario: str | Path | None = None,
    env_factory: str | None = None,
    episodes: int = 2000,
    seed: int = 0,
    preset_name: str = "paper",
    overrides: Iterable[str] = (),
    options: Mapping[str, Any] | None = None,
    progress: bool = True,
    stop_after: int | None = None,
    env_args: Mapping[str, Any] | None = None,
    echo: Callable[[str], None] | None = None,
    t_max: int | None = None,
    family: str | Path | None = None,
) -> TrainResult:
    """Train a fresh run into ``out_dir`` (an existing checkpoint there is refused);
    ``echo`` receives the resolved config, one line at a time. ``t_max`` (EPyMARL's
    budget in env steps) replaces ``episodes`` by the whole episodes of the env's limit
    that cover it. ``family`` (instead of ``scenario``) trains over a family's ``train``
    draws, a new world at every reset, and selects on its ``validation`` draws."""
    out_dir = Path(out_dir)
    if (out_dir / CHECKPOINT_FILE).exists():
        raise ConfigError(str(out_dir), "--out", "holds a run already; use --resume to continue")
    if episodes < 1:
        raise ConfigError("--episodes", "episodes", "must be >= 1")
    if seed_problem(seed):
        raise ConfigError("--seed", "seed", str(seed_problem(seed)))
    cfg = resolve_config(method, preset_name, overrides, options)
    sources = config_sources(method, preset_name, overrides, options)
    info = with_copies(env_info(scenario, env_factory, env_args, family), cfg, sources)
    env = make_env(info, cfg, explicit_max_steps="max_steps" in sources,
                   source=sources.get("allocator", "config"))
    if env.spec.max_steps != cfg.max_steps or getattr(env, "limit_source", "").startswith("env"):
        sources["max_steps"] = getattr(env, "limit_source", "env")
    if t_max is not None:
        from toolkit.learn.epymarl_names import episodes_for

        episodes = episodes_for(t_max, env.spec.max_steps)
        if echo is not None:
            echo(f"t_max={t_max} env steps -> {episodes} episodes of up to "
                 f"{env.spec.max_steps} steps (EPyMARL runs whole episodes until t_env > "
                 "t_max; episodes that end sooner leave the run shorter in env steps)")
    with folder_lock(out_dir, "--out"):
        if (out_dir / CHECKPOINT_FILE).exists():  # written while this one was set up
            raise ConfigError(str(out_dir), "--out",
                              "holds a run already; use --resume to continue")
        check_inputs(out_dir, _env_files(info), resume=False)
        trainer = Trainer(cfg, env, out_dir, seed,
                          run_info={"env": info, "preset": preset_name, "sources": sources},
                          eval_env=make_eval_env(info, cfg))
        foreign = info["kind"] not in RECON_KINDS
        if echo is not None:
            for line in describe_config(trainer.cfg, sources, foreign, preset_name):
                echo(line)
        return trainer.run(episodes, progress=progress, stop_after=stop_after)


def _env_files(info: Mapping[str, Any]) -> dict[str, str]:
    """The input files of a training run: its scenario file (a recon env) or family file."""
    if info.get("kind") == "recon":
        return {"scenario": str(info["scenario"])}
    if info.get("kind") == "family":
        return {"family": str(info["family"])}
    return {}


def resume_training(
    out_dir: Path, episodes: int | None = None, progress: bool = True,
    stop_after: int | None = None, allow_changed: bool = False,
    echo: Callable[[str], None] | None = None,
) -> TrainResult:
    """Continue the run in ``out_dir`` from its checkpoint, to ``episodes`` (default: the
    run's own total). A changed scenario file or code is refused unless ``allow_changed``
    (:mod:`toolkit.input_digests`); ``echo`` receives the resolved config the run goes on
    with."""
    out_dir = Path(out_dir)
    if not out_dir.is_dir():
        raise ConfigError(str(out_dir), "--resume", "no such run folder")
    with folder_lock(out_dir, "--resume"):
        return _resume_locked(out_dir, episodes, progress, stop_after, allow_changed, echo)


def _resume_locked(
    out_dir: Path, episodes: int | None, progress: bool, stop_after: int | None,
    allow_changed: bool, echo: Callable[[str], None] | None,
) -> TrainResult:
    """:func:`resume_training` in the locked run folder."""
    data = read_run_config(out_dir)
    source = str(out_dir / CONFIG_FILE)
    try:
        cfg = LearnerConfig.from_saved(data["learner"], source)
        info, seed = data["env"], int(data["seed"])
        total = int(episodes if episodes is not None else data["episodes"])
    except KeyError as exc:
        raise ConfigError(source, str(exc.args[0]), "missing from config.json") from None
    files = _env_files(info)
    if files and all(Path(f).is_file() for f in files.values()):
        check_inputs(out_dir, files, resume=True, allow_changed=allow_changed)
    env = make_env(info, cfg, check_hash=not allow_changed, source=source)
    preset_name = data.get("preset", "paper")
    trainer = Trainer(cfg, env, out_dir, seed,
                      run_info={"env": info, "preset": preset_name,
                                "sources": data.get("sources", {})},
                      eval_env=make_eval_env(info, cfg))
    if echo is not None:
        echo(f"resuming {out_dir} ({source}) to {total} episodes")
        for line in describe_config(trainer.cfg, data.get("sources", {}),
                                    info.get("kind") not in RECON_KINDS, preset_name):
            echo(line)
    return trainer.run(total, resume=True, progress=progress, stop_after=stop_after)


def train_for_bench(
    algorithm: str,
    scenario: str | Path,
    out_dir: Path,
    episodes: int,
    seed: int,
    options: Mapping[str, Any] | None = None,
    family: str | Path | None = None,
) -> Path:
    """Train for a benchmark suite (on ``scenario``, or over ``family`` when given);
    ``options`` may name a ``preset``. Returns the policy
    the suite evaluates: ``policy_best.pt`` (best greedy evaluation) when the run made
    one, else the final checkpoint (resumes an unfinished run in ``out_dir``)."""
    opts = dict(options or {})
    preset_name = str(opts.pop("preset", "paper"))
    out_dir = Path(out_dir)
    if (out_dir / CHECKPOINT_FILE).exists():  # the bench checked its own inputs already
        resume_training(out_dir, episodes, progress=False, allow_changed=True)
    else:
        start_training(algorithm, out_dir, scenario=None if family else scenario,
                       episodes=episodes, seed=seed, preset_name=preset_name, options=opts,
                       progress=False, family=family)
    best = out_dir / BEST_POLICY_FILE
    return best if best.exists() else out_dir / CHECKPOINT_FILE


def check_train_options(method: str, options: Mapping[str, Any]) -> None:
    """Check a suite's ``train.options`` for learner ``method`` before anything runs: raise
    ConfigError whose field is the option at fault (``preset`` for an unknown preset)."""
    opts = dict(options)
    preset_name = str(opts.pop("preset", "paper"))
    try:
        resolve_config(method, preset_name, (), opts)
    except ConfigError as exc:
        if exc.file == "--preset":
            raise ConfigError("options", "preset", exc.reason) from None
        raise


def train_method(request: TrainRequest) -> Path:
    """The registry's train hook of the learned methods: :func:`train_for_bench` with the
    method's name (a learner of :mod:`toolkit.learn.protocol`) as the algorithm."""
    return train_for_bench(
        request.method,
        request.scenario_path,
        request.out_dir,
        request.episodes,
        request.seed,
        request.options,
        family=request.family,
    )
