"""Start or resume a training run from user-level choices (CLI, benchmark suites).

A run folder is self-describing: ``config.json`` names the environment (a recon scenario
file with its SHA-256, or a PettingZoo ``module:factory``), the learner options and the
seed, so ``resume`` needs nothing but the folder.
"""

from __future__ import annotations

import hashlib
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

from toolkit.errors import ConfigError
from toolkit.learn.adapters import BatchEnv, PettingZooAdapter, load_factory
from toolkit.learn.config import METHODS, LearnerConfig, preset
from toolkit.learn.train import (
    BEST_POLICY_FILE,
    CHECKPOINT_FILE,
    CONFIG_FILE,
    Trainer,
    TrainResult,
    read_run_config,
)

if TYPE_CHECKING:
    from toolkit.methods import TrainRequest


def file_sha256(path: Path) -> str:
    """Hex SHA-256 of a file's bytes."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def env_info(scenario: str | Path | None, env_factory: str | None) -> dict[str, Any]:
    """The ``env`` section of config.json for a scenario file or a PettingZoo factory."""
    if env_factory:
        return {"kind": "pettingzoo", "factory": env_factory}
    if scenario is None:
        raise ConfigError("recon train", "--scenario", "give a scenario file or --env")
    path = Path(scenario)
    if not path.is_file():
        raise ConfigError(str(path), "file", "no such scenario file")
    return {"kind": "recon", "scenario": str(path), "scenario_sha256": file_sha256(path)}


def make_env(info: Mapping[str, Any], cfg: LearnerConfig, check_hash: bool = False) -> BatchEnv:
    """Build the BatchEnv that ``info`` (a config.json ``env`` section) describes."""
    kind = info.get("kind")
    if kind == "pettingzoo":
        factory = load_factory(str(info["factory"]))
        return PettingZooAdapter(factory(), cfg.max_steps, source=str(info["factory"]))
    if kind == "recon":
        path = Path(str(info["scenario"]))
        if check_hash and path.is_file() and file_sha256(path) != info.get("scenario_sha256"):
            raise ConfigError(str(path), "scenario_sha256",
                              "scenario file changed since the run started; resume refused")
        from toolkit.learn.recon_adapter import ReconAdapter

        return ReconAdapter(path, cfg.num_envs)
    raise ConfigError(CONFIG_FILE, "env.kind", f"unknown environment kind {kind!r}")


def resolve_config(
    method: str,
    preset_name: str = "paper",
    overrides: Iterable[str] = (),
    options: Mapping[str, Any] | None = None,
) -> LearnerConfig:
    """Preset, then ``options`` (a mapping), then ``key=value`` overrides; method last."""
    if method not in METHODS:
        raise ConfigError("--method", "method", f"unknown method {method!r} ({', '.join(METHODS)})")
    cfg = preset(preset_name, method)
    if options:
        cfg = cfg.replace("options", **dict(options))
    cfg = cfg.with_overrides(list(overrides))
    if cfg.method != method:
        raise ConfigError("--set", "method", "use --method to choose the method")
    return cfg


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
) -> TrainResult:
    """Train a fresh run into ``out_dir`` (an existing checkpoint there is refused)."""
    out_dir = Path(out_dir)
    if (out_dir / CHECKPOINT_FILE).exists():
        raise ConfigError(str(out_dir), "--out", "holds a run already; use --resume to continue")
    if episodes < 1:
        raise ConfigError("--episodes", "episodes", "must be >= 1")
    cfg = resolve_config(method, preset_name, overrides, options)
    info = env_info(scenario, env_factory)
    env = make_env(info, cfg)
    trainer = Trainer(cfg, env, out_dir, seed, run_info={"env": info, "preset": preset_name})
    return trainer.run(episodes, progress=progress, stop_after=stop_after)


def resume_training(
    out_dir: Path, episodes: int | None = None, progress: bool = True,
    stop_after: int | None = None,
) -> TrainResult:
    """Continue the run in ``out_dir`` from its checkpoint, to ``episodes`` (default: the
    run's own total)."""
    out_dir = Path(out_dir)
    data = read_run_config(out_dir)
    source = str(out_dir / CONFIG_FILE)
    try:
        cfg = LearnerConfig.from_saved(data["learner"], source)
        info, seed = data["env"], int(data["seed"])
        total = int(episodes if episodes is not None else data["episodes"])
    except KeyError as exc:
        raise ConfigError(source, str(exc.args[0]), "missing from config.json") from None
    env = make_env(info, cfg, check_hash=True)
    trainer = Trainer(cfg, env, out_dir, seed,
                      run_info={"env": info, "preset": data.get("preset", "paper")})
    return trainer.run(total, resume=True, progress=progress, stop_after=stop_after)


def train_for_bench(
    algorithm: str,
    scenario: str | Path,
    out_dir: Path,
    episodes: int,
    seed: int,
    options: Mapping[str, Any] | None = None,
) -> Path:
    """Train for a benchmark suite; ``options`` may name a ``preset``. Returns the policy
    the suite evaluates: ``policy_best.pt`` (best greedy evaluation) when the run made
    one, else the final checkpoint (resumes an unfinished run in ``out_dir``)."""
    opts = dict(options or {})
    preset_name = str(opts.pop("preset", "paper"))
    out_dir = Path(out_dir)
    if (out_dir / CHECKPOINT_FILE).exists():
        resume_training(out_dir, episodes, progress=False)
    else:
        start_training(algorithm, out_dir, scenario=scenario, episodes=episodes, seed=seed,
                       preset_name=preset_name, options=opts, progress=False)
    best = out_dir / BEST_POLICY_FILE
    return best if best.exists() else out_dir / CHECKPOINT_FILE


def train_method(request: TrainRequest) -> Path:
    """The registry's train hook of the learned methods: :func:`train_for_bench` with the
    method's registry name (vdn, qmix, idqn) as the algorithm."""
    return train_for_bench(
        request.method,
        request.scenario_path,
        request.out_dir,
        request.episodes,
        request.seed,
        request.options,
    )
