"""Several training seeds in one process: their episode copies fly in one simulation.

:class:`SharedSteps` holds one recon vector env of K·B copies; :meth:`SharedSteps.view`
gives seed k a :class:`toolkit.learn.adapters.BatchEnv` of its own B copies (copies
k·B … k·B + B − 1). Each seed's trainer runs in a thread of its own on its view, exactly
as it would alone: its own learner, replay, Generator, ε and learning-rate schedules,
greedy evaluations, checkpoints and run folder (so each seed resumes on its own). A view's
``step`` waits until every seed still training has given its actions, then one vector step
flies all K·B copies (the copies of a seed that has finished, or is between two steps of
its own, hold). A reset goes to the seed's own copies at once.

Why a seed trained in a group repeats its solo run bit for bit: a copy's episode depends
only on its seed and its actions (each copy of :class:`toolkit.envs.vector.ReconVectorEnv`
replays the single env's episode bit for bit, whatever the other copies do), a view's
``reset(seed)`` gives its copy j the seed ``seed + j`` as the solo env does, and everything
else a trainer computes is its own. The threads change when the work happens, never what
it computes. What the group saves is the per-step cost of the simulation and the env, which
is paid once for K·B copies instead of K times for B; acting and learning stay per seed.
"""

from __future__ import annotations

import dataclasses
import threading
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from toolkit.errors import ConfigError
from toolkit.learn.adapters import StepResult
from toolkit.learn.learner import EnvSpec

if TYPE_CHECKING:
    from toolkit.allocation import Allocator
    from toolkit.learn.train import TrainResult


def _rows(values: Any, rows: slice) -> Any:
    """``values`` cut to the copies ``rows`` (arrays and dicts of arrays; None stays)."""
    if values is None:
        return None
    if isinstance(values, dict):
        return {key: value[rows] for key, value in values.items()}
    return values[rows]


class SharedSteps:
    """One recon vector env of ``seeds · copies`` copies, stepped for every seed at once."""

    def __init__(self, scenario: str | Path, copies: int, seeds: int,
                 allocator: Allocator | None = None) -> None:
        from toolkit.learn.recon_adapter import ReconAdapter

        self.env = ReconAdapter(scenario, copies * seeds, allocator)
        self.env.reset(0)
        self.copies = copies
        self.spec: EnvSpec = self.env.spec
        self._actions = (
            np.zeros((copies * seeds, self.spec.n_agents, self.spec.action_dim), np.float32)
            if self.spec.continuous else np.zeros((copies * seeds, self.spec.n_agents), np.int64))
        self._cond = threading.Condition()
        self._members = set(range(seeds))
        self._waiting: set[int] = set()
        self._generation = 0
        self._result: StepResult | None = None
        self.vector_steps = 0
        """Vector steps flown so far (each one for every seed's copies)."""

    def rows(self, k: int) -> slice:
        """The copies of seed index ``k``."""
        return slice(k * self.copies, (k + 1) * self.copies)

    def view(self, k: int) -> SeedView:
        """The BatchEnv of seed index ``k``."""
        return SeedView(self, k)

    def step(self, k: int, actions: np.ndarray) -> StepResult:
        """Seed ``k``'s actions for its copies; returns its part of the next vector step,
        flown once every seed still training has given its actions."""
        with self._cond:
            self._actions[self.rows(k)] = actions
            self._waiting.add(k)
            generation = self._generation
            self._fly_when_ready()
            while self._generation == generation:
                self._cond.wait()
            result = self._result
        assert result is not None
        rows = self.rows(k)
        return dataclasses.replace(result, **{
            f.name: _rows(getattr(result, f.name), rows) for f in dataclasses.fields(result)})

    def leave(self, k: int) -> None:
        """Seed ``k`` trains no more: the others no longer wait for it."""
        with self._cond:
            self._members.discard(k)
            self._waiting.discard(k)
            self._actions[self.rows(k)] = 0
            self._fly_when_ready()

    def _fly_when_ready(self) -> None:
        """One vector step once every member has given its actions (lock held)."""
        if self._waiting and self._waiting >= self._members:
            self._result = self.env.step(self._actions.copy())
            self.vector_steps += 1
            self._waiting.clear()
            self._generation += 1
            self._cond.notify_all()

    def reset_copies(self, k: int, mask: np.ndarray,
                     seeds: Sequence[int]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Start episodes in seed ``k``'s copies of ``mask`` (B,) with ``seeds``; its
        copies' obs, state and alive."""
        full = np.zeros(len(self._actions), np.bool_)
        rows = self.rows(k)
        full[rows] = np.asarray(mask, np.bool_)
        with self._cond:
            obs, state, alive = self.env.reset_copies(full, [int(s) for s in seeds])
        return obs[rows], state[rows], alive[rows]


class SeedView:
    """Seed k's B copies of a :class:`SharedSteps` as a BatchEnv."""

    def __init__(self, shared: SharedSteps, k: int) -> None:
        self.shared = shared
        self.k = k
        self.spec = shared.spec
        self.num_envs = shared.copies

    def reset(self, seed: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Every copy of this seed anew; copy j runs the episode seeded ``seed + j`` (as
        :meth:`toolkit.learn.recon_adapter.ReconAdapter.reset`)."""
        seeds = [int(seed) + j for j in range(self.num_envs)]
        return self.shared.reset_copies(self.k, np.ones(self.num_envs, np.bool_), seeds)

    def reset_copies(self, mask: np.ndarray,
                     seeds: list[int]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Start the copies in ``mask`` anew with ``seeds``; the others fly on."""
        return self.shared.reset_copies(self.k, mask, seeds)

    def step(self, actions: np.ndarray) -> StepResult:
        """One decision period of this seed's copies (with every other seed's)."""
        return self.shared.step(self.k, np.asarray(actions, np.int64))


def run_together(shared: SharedSteps, jobs: Sequence[Callable[[SeedView], Any]]) -> list[Any]:
    """Run ``jobs[k](view k)`` for every seed index in a thread of its own; return their
    results in order (the first error is raised once every thread has ended)."""
    results: list[Any] = [None] * len(jobs)
    errors: list[BaseException | None] = [None] * len(jobs)

    def work(k: int) -> None:
        try:
            results[k] = jobs[k](shared.view(k))
        except BaseException as exc:  # handed to the caller below
            errors[k] = exc
        finally:
            shared.leave(k)

    threads = [threading.Thread(target=work, args=(k,), name=f"seed-{k}")
               for k in range(len(jobs))]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    for error in errors:
        if error is not None:
            raise error
    return results


SEED_DIR = "seed{seed}"
"""Folder of each seed's run inside the folder of a group (``recon train --seeds``)."""


def parse_seeds(text: str, source: str = "--seeds") -> list[int]:
    """``"0-4"``, ``"0,2,7"`` or ``"0-2,9"`` as a list of distinct seeds, in order
    (ConfigError naming ``source`` otherwise)."""
    seeds: list[int] = []
    for part in text.split(","):
        first, dash, last = part.strip().partition("-")
        try:
            lo, hi = int(first), int(last) if dash else int(first)
        except ValueError:
            raise ConfigError(source, text, f"expected seeds such as 0-4 or 0,2,7, got {part!r}"
                              ) from None
        if lo < 0 or hi < lo:
            raise ConfigError(source, text, f"{part.strip()!r} is not a range of seeds >= 0")
        seeds.extend(range(lo, hi + 1))
    if len(set(seeds)) != len(seeds):
        raise ConfigError(source, text, "a seed is named twice")
    return seeds


def train_seeds(
    method: str,
    out_dirs: Mapping[int, Path],
    *,
    scenario: str | Path,
    episodes: int,
    preset_name: str = "paper",
    overrides: Sequence[str] = (),
    options: Mapping[str, Any] | None = None,
) -> dict[int, TrainResult]:
    """Train one run per seed of ``out_dirs`` (seed → run folder) on a recon scenario, all
    in one process with their copies in one simulation (the module docstring); a folder
    that holds a checkpoint resumes to ``episodes``. Every run is the one
    :func:`toolkit.learn.run.start_training` (or ``resume_training``) gives that seed
    alone, bit for bit. Returns each seed's TrainResult."""
    from toolkit.learn.run import config_sources, env_info, fits_learner, resolve_config
    from toolkit.learn.train import CHECKPOINT_FILE, Trainer

    if episodes < 1:
        raise ConfigError("--episodes", "episodes", "must be >= 1")
    cfg = resolve_config(method, preset_name, overrides, options)
    sources = config_sources(method, preset_name, overrides, options)
    info = env_info(scenario, None)
    allocator = None
    if cfg.allocator is not None:
        from toolkit.allocation import load_allocator

        allocator = load_allocator(cfg.allocator, sources.get("allocator", "config"))
    seeds = list(out_dirs)
    shared = SharedSteps(Path(str(info["scenario"])), cfg.num_envs, len(seeds), allocator)
    fits_learner(shared.env, cfg, str(info["scenario"]))
    run_info = {"env": info, "preset": preset_name, "sources": sources}
    # every trainer is built here, in one thread: building seeds torch's global generator
    trainers = [Trainer(cfg, shared.view(k), Path(out_dirs[s]), s, run_info=run_info)
                for k, s in enumerate(seeds)]
    resumed = [(Path(out_dirs[s]) / CHECKPOINT_FILE).exists() for s in seeds]
    jobs = [(lambda _view, t=t, r=r: t.run(episodes, resume=r, progress=False))
            for t, r in zip(trainers, resumed, strict=True)]
    return dict(zip(seeds, run_together(shared, jobs), strict=True))


def group_dirs(out: Path, seeds: Sequence[int]) -> dict[int, Path]:
    """Seed → run folder inside a group folder ``out``."""
    return {s: Path(out) / SEED_DIR.format(seed=s) for s in seeds}


def resume_group(out: Path, episodes: int | None = None) -> dict[int, TrainResult]:
    """Continue every seed of the group folder ``out`` together, from its checkpoints
    (to ``episodes``, default the runs' own total); ConfigError if the seeds' runs were not
    started as one group (method, scenario and options differ)."""
    from toolkit.learn.train import read_run_config

    dirs = sorted(p for p in Path(out).glob(SEED_DIR.format(seed="*")) if p.is_dir())
    if not dirs:
        raise ConfigError(str(out), "--resume", "no seed folders (seed0, seed1, ...) here")
    configs = [read_run_config(d) for d in dirs]
    first = configs[0]
    keys = ("learner", "env", "episodes", "preset")
    for d, c in zip(dirs, configs, strict=True):
        if {k: c.get(k) for k in keys} != {k: first.get(k) for k in keys}:
            raise ConfigError(str(d), "config.json", f"not trained with {dirs[0].name}'s options")
    from toolkit.learn.run import file_sha256

    scenario = Path(str(first["env"].get("scenario", "")))
    if first["env"].get("kind") != "recon":
        raise ConfigError(str(dirs[0]), "env", "only runs on a recon scenario train as a group")
    if not scenario.is_file() or file_sha256(scenario) != first["env"].get("scenario_sha256"):
        raise ConfigError(str(scenario), "scenario_sha256",
                          "scenario file missing or changed since the runs started; resume "
                          "refused")
    learner = dict(first["learner"])
    method = str(learner.pop("method"))
    total = int(episodes if episodes is not None else first["episodes"])
    return train_seeds(method, {int(c["seed"]): d for c, d in zip(configs, dirs, strict=True)},
                       scenario=scenario, episodes=total,
                       preset_name=str(first.get("preset", "paper")), options=learner)


def train_seeds_for_bench(
    algorithm: str,
    scenario: str | Path,
    out_dirs: Mapping[int, Path],
    episodes: int,
    options: Mapping[str, Any] | None = None,
) -> dict[int, Path]:
    """:func:`toolkit.learn.run.train_for_bench` for several seeds at once (seed → run
    folder): ``options`` may name a ``preset``; unfinished runs resume; returns each seed's
    ``policy_best.pt`` (or its final checkpoint when no evaluation ran)."""
    from toolkit.learn.train import BEST_POLICY_FILE, CHECKPOINT_FILE

    opts = dict(options or {})
    preset_name = str(opts.pop("preset", "paper"))
    train_seeds(algorithm, out_dirs, scenario=scenario, episodes=episodes,
                preset_name=preset_name, options=opts)
    out: dict[int, Path] = {}
    for seed, folder in out_dirs.items():
        best = Path(folder) / BEST_POLICY_FILE
        out[seed] = best if best.exists() else Path(folder) / CHECKPOINT_FILE
    return out
