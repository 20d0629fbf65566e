"""The training loop: B episode copies, replay, learning phases, checkpoints.

Counters: environment steps (decision steps of one episode copy) and finished episodes;
the learner's schedules (ε, lr, when it learns) are pure functions of them, and all other
randomness comes from one numpy Generator saved in every checkpoint, so a resumed run
repeats the uninterrupted one exactly.

How the copies' episodes follow each other is the ``vector_reset`` option, the restart
policy of the one collector (:mod:`toolkit.learn.collector`):

* ``lockstep``: rounds of B episodes that start together; a copy that finished waits for
  the round's slowest one. Finished episodes enter the replay when their round ends, so a
  learning phase samples only from earlier rounds.
* ``auto``: a copy that finished starts the next episode at once; the episodes of the
  run count, enter the replay and write their curve rows in the order they end.

Every ``eval_every`` episodes (or ``eval_every_steps`` environment steps, EPyMARL's
cadence) the learner's deterministic policy plays ``eval_episodes`` episodes on evaluation
seeds fixed for the run; they touch neither the replay, the curve nor the training RNG, so
they change nothing in training. Checkpoints follow ``checkpoint_every`` episodes or
``checkpoint_every_steps`` steps the same way.

The learner is any of the registry's (:mod:`toolkit.learn.protocol`), built from
``cfg.method``.

Files in the run folder: ``config.json`` (resolved config, environment and its hash),
``curve.csv`` (one row per episode, appended as rounds or segments end), ``curve.png``,
``eval.csv`` (one row per greedy evaluation), ``checkpoint.pt`` (everything needed to
resume), ``policy.pt`` (the final greedy policy), ``policy_best.pt`` (the network of the
best greedy evaluation; not with ``keep_best`` false) and ``throughput.json`` (env steps
per CPU and per wall second of the last training call). On an env without recon's
metrics (a PettingZoo task) the curve and eval.csv leave recon's columns out and eval.csv
has EPyMARL's return without the last step beside the return.
"""

from __future__ import annotations

import json
import math
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import torch

from toolkit.errors import CheckpointError, ConfigError
from toolkit.learn.adapters import BatchEnv
from toolkit.learn.checkpoint import KIND_POLICY, KIND_TRAINING, load_checkpoint, save_atomic
from toolkit.learn.collector import evaluate, train_episodes
from toolkit.learn.config import LearnerConfig
from toolkit.learn.curve import CurveWriter, curve_columns, plot_curve
from toolkit.learn.loggers import open_sink
from toolkit.learn.protocol import make_learner
from toolkit.learn.replay_store import ReplayStore
from toolkit.learn.spec import EnvSpec

CONFIG_FILE = "config.json"
CURVE_CSV = "curve.csv"
CURVE_PNG = "curve.png"
CHECKPOINT_FILE = "checkpoint.pt"
POLICY_FILE = "policy.pt"
BEST_POLICY_FILE = "policy_best.pt"
EVAL_CSV = "eval.csv"
THROUGHPUT_FILE = "throughput.json"
#: eval.csv of recon_v0: the env steps trained so far (the sample-efficiency curves' axis)
#: and recon's metrics. A run from before ``env_steps`` keeps its header when resumed.
EVAL_COLUMNS = ("episode", "env_steps", "eval_return", "eval_success", "eval_agents_lost",
                "eval_targets_detected", "eval_coverage", "best")
#: eval.csv of an env without recon's metrics: the env steps trained so far, the return
#: also as EPyMARL counts it (without each episode's last step) and the mean length.
FOREIGN_EVAL_COLUMNS = ("episode", "env_steps", "eval_return", "eval_return_but_last",
                        "eval_steps", "best")


@dataclass
class TrainResult:
    """What a training call leaves behind."""

    out_dir: Path
    episodes: int
    env_steps: int
    updates: int
    returns: list[float] = field(default_factory=list)
    best_eval: float = -math.inf
    """Mean return of the best greedy evaluation (−inf when none ran)."""
    best_success: float = math.nan
    """Success rate of the best greedy evaluation (NaN when none ran or the env has none)."""
    throughput: dict[str, float] = field(default_factory=dict)
    """Env steps, CPU and wall seconds of this call's training loop and their ratios
    (``throughput.json``; empty for a call that trained nothing)."""
    last_eval: dict[str, float] = field(default_factory=dict)
    """The last greedy evaluation's row (empty when none ran)."""


class Trainer:
    """Trains one learner on one BatchEnv into ``out_dir``."""

    def __init__(
        self,
        cfg: LearnerConfig,
        env: BatchEnv,
        out_dir: Path,
        seed: int,
        run_info: dict[str, Any] | None = None,
        eval_env: BatchEnv | None = None,
    ) -> None:
        self.cfg = cfg
        self.env = env
        self.eval_env = eval_env
        """Where greedy evaluations play (None: ``env``; a family run: its validation
        worlds, so that model selection never sees a test world)."""
        if eval_env is not None and eval_env.spec.to_dict() != env.spec.to_dict():
            raise ConfigError("eval_env", "spec", "the evaluation env's shapes differ from "
                              "the training env's")
        self.spec: EnvSpec = env.spec
        if cfg.max_steps != self.spec.max_steps:
            self.cfg = cfg = cfg.replace(max_steps=self.spec.max_steps)
        self.out_dir = Path(out_dir)
        self.seed = int(seed)
        self.run_info = dict(run_info or {})
        seeds = np.random.SeedSequence(self.seed).spawn(2)
        self.rng = np.random.default_rng(seeds[0])
        torch_seed = int(seeds[1].generate_state(1)[0])
        self.learner = make_learner(cfg, self.spec, self.rng, torch_seed)
        self.replay = self.learner.replay
        self.episodes = 0
        self.env_steps = 0
        self.recon_metrics = bool(getattr(env, "recon_metrics", True))
        """Whether the env reports recon's metrics (coverage, targets, success)."""
        self.columns = curve_columns(self.spec.reward_terms, self.recon_metrics)
        columns = EVAL_COLUMNS if self.recon_metrics else FOREIGN_EVAL_COLUMNS
        self.eval_columns = columns if cfg.keep_best else tuple(c for c in columns
                                                                if c != "best")
        self.time_limit = cfg.time_limit
        self.throughput: dict[str, float] = {}
        self.restart = cfg.vector_reset
        b = env.num_envs  # an auto-reset segment thus never leaves a copy without work
        self.checkpoint_every = b * math.ceil(cfg.checkpoint_every / b)
        self.eval_every = b * math.ceil(cfg.eval_every / b)
        # EPyMARL's rule (t_env − last ≥ interval, last starting below −interval): the
        # first is due after the first episode
        self.last_eval_steps = -cfg.eval_every_steps - 1
        self.last_checkpoint_steps = -cfg.checkpoint_every_steps - 1
        self.evals = 0
        """Greedy evaluations run so far (rows of eval.csv)."""
        self.eval_env_steps = 0
        """Environment steps the evaluations of this call played."""
        self.last_eval: dict[str, float] = {}
        self.best_eval = -math.inf
        self.best_success = math.nan
        self.replay_store = ReplayStore(self.out_dir)
        self.full_replay_checkpoints = False
        """Write the whole replay into every checkpoint instead of segments (the layout
        before segments; kept to measure the difference, ``recon perf --only checkpoint``)."""
        self.checkpoint_bytes = 0
        """Bytes written by :meth:`save_checkpoint` so far."""

    # ----------------------------------------------------------------- collection
    def collect(self, target: int, stop_steps: int | None = None) -> list[dict[str, float]]:
        """Play training episodes up to ``target`` (lock-step: whole rounds), learning on
        schedule, starting none once ``stop_steps`` env steps are done; their curve rows."""
        return train_episodes(self, target, stop_steps)

    def team_reward(self, rewards: np.ndarray) -> np.ndarray:
        """Team reward (B,) from per-agent rewards (B, N), as ``team_reward`` says."""
        return rewards.sum(axis=1) if self.cfg.team_reward == "sum" else rewards.mean(axis=1)

    def evaluate(self) -> dict[str, float]:
        """Mean team return, success rate, agents lost, targets detected and coverage of
        ``eval_episodes`` greedy episodes on the run's evaluation seeds (nothing is learned
        or stored; success and agents lost are NaN when the env defines no success)."""
        m = self.cfg.eval_episodes
        per = evaluate(self, m, env=self.eval_env)
        self.eval_env_steps += int(np.sum(per["steps"]))
        return {"episode": self.episodes, "env_steps": self.env_steps,
                "eval_return": float(np.mean(per["return"])),
                "eval_return_but_last": float(np.mean(per["return_but_last"])),
                "eval_steps": float(np.mean(per["steps"])),
                "eval_success": float(np.mean(per["success"])),
                "eval_agents_lost": float(np.mean(per["lost"])),
                "eval_targets_detected": float(np.mean(per["detected"])),
                "eval_coverage": float(np.mean(per["coverage"]))}

    def _beats_best(self, row: dict[str, float]) -> bool:
        """Whether evaluation ``row`` is better than the best so far under ``select_on``."""
        ret, won = row["eval_return"], row["eval_success"]
        if self.cfg.select_on == "success" and math.isfinite(won):
            best = self.best_success if math.isfinite(self.best_success) else -math.inf
            if won != best:
                return won > best
        return ret > self.best_eval

    def _eval_due(self) -> bool:
        """Whether a greedy evaluation is due now (after a collection call)."""
        every = self.cfg.eval_every_steps
        if every > 0:
            return self.env_steps - self.last_eval_steps >= every
        return self.eval_every > 0 and self.episodes % self.eval_every == 0

    def _checkpoint_due(self) -> bool:
        """Whether a periodic checkpoint is due now."""
        every = self.cfg.checkpoint_every_steps
        if every > 0:
            return self.env_steps - self.last_checkpoint_steps >= every
        return self.episodes % self.checkpoint_every == 0

    def _maybe_evaluate(self, writer: CurveWriter) -> None:
        """Run a due greedy evaluation; keep the network as the best policy if it wins
        (``keep_best``)."""
        if not self._eval_due():
            return
        self.last_eval_steps = self.env_steps
        row = self.evaluate()
        row["best"] = int(self._beats_best(row))
        if row["best"]:
            self.best_eval, self.best_success = row["eval_return"], row["eval_success"]
            if self.cfg.keep_best:
                self.save_policy(BEST_POLICY_FILE, eval_return=row["eval_return"],
                                 eval_success=row["eval_success"])
        self.evals += 1
        self.last_eval = row
        writer.append([row])

    # ----------------------------------------------------------------- persistence
    def _payload_common(self) -> dict[str, Any]:
        return {
            "config": json.dumps(self.cfg.to_dict(), sort_keys=True),
            "spec": json.dumps(self.spec.to_dict(), sort_keys=True),
            "agent": self.learner.policy().state_dict(),
        }

    def save_checkpoint(self) -> Path:
        """Write the resumable checkpoint atomically: networks, optimiser, counters, RNG,
        and the replay's new episodes as a segment (:mod:`toolkit.learn.replay_store`)."""
        path = self.out_dir / CHECKPOINT_FILE
        self.last_checkpoint_steps = self.env_steps
        replay: dict[str, Any] = {}
        if self.replay is not None and self.full_replay_checkpoints:
            replay = {"replay": self.replay.state_dict()}
        elif self.replay is not None:
            self.checkpoint_bytes += self.replay_store.save_new(self.replay)
            replay = {"replay_added": self.replay.added}
        save_atomic({
            "kind": KIND_TRAINING, **self._payload_common(),
            "learner": self.learner.state_dict(), **replay,
            "progress": {"episodes": self.episodes, "env_steps": self.env_steps,
                         "seed": self.seed,
                         "best_eval": self.best_eval, "best_success": self.best_success,
                         "evals": self.evals, "last_eval_steps": self.last_eval_steps,
                         "last_checkpoint_steps": self.last_checkpoint_steps},
            "rng": json.dumps(self.rng.bit_generator.state),
        }, path)
        self.checkpoint_bytes += path.stat().st_size
        if self.replay is not None and not self.full_replay_checkpoints:
            self.replay_store.prune(self.replay)
        return path

    def save_policy(
        self, name: str = POLICY_FILE, eval_return: float | None = None,
        eval_success: float | None = None,
    ) -> Path:
        """Write a small greedy-policy file (agent network, config, spec) named ``name``,
        with the greedy evaluation that chose it when given."""
        path = self.out_dir / name
        payload = {"kind": KIND_POLICY, **self._payload_common(),
                   "env": json.dumps(self.run_info.get("env", {}), sort_keys=True),
                   "episodes": self.episodes}
        if eval_return is not None:
            payload["eval_return"] = float(eval_return)
        if eval_success is not None:
            payload["eval_success"] = float(eval_success)
        save_atomic(payload, path)
        return path

    def load_checkpoint(self, path: Path) -> None:
        """Restore learner, replay, counters and RNG from a training checkpoint."""
        data = load_checkpoint(path, kinds=(KIND_TRAINING,))
        if not self.spec.same_env(json.loads(data["spec"])):
            raise CheckpointError(str(path), "spec", "checkpoint was made on another environment")
        saved = LearnerConfig.from_saved(json.loads(data["config"]), str(path))
        if saved.to_dict() != self.cfg.to_dict():
            raise CheckpointError(str(path), "config", "checkpoint was made with another config")
        try:
            progress = data["progress"]
            state = dict(data["learner"])
            if "next_train" in progress:  # a checkpoint from before the learner kept it
                state.setdefault("next_train", progress["next_train"])
            self.learner.load_state_dict(state)
            if "replay" in data and self.replay is not None:
                self.replay.load_state_dict(data["replay"])
            elif self.replay is not None:
                self.replay_store.load(self.replay, int(data["replay_added"]), path)
            self.episodes = int(progress["episodes"])
            self.env_steps = int(progress["env_steps"])
            self.best_eval = float(progress.get("best_eval", -math.inf))
            self.best_success = float(progress.get("best_success", math.nan))
            self.evals = int(progress.get(
                "evals", self.episodes // self.eval_every if self.eval_every else 0))
            self.last_eval_steps = int(progress.get("last_eval_steps", self.last_eval_steps))
            self.last_checkpoint_steps = int(progress.get("last_checkpoint_steps",
                                                          self.env_steps))
            self.rng.bit_generator.state = json.loads(data["rng"])
        except (KeyError, ValueError, RuntimeError, TypeError) as exc:
            raise CheckpointError(str(path), "contents", f"does not fit this run: {exc}") from None

    # ----------------------------------------------------------------- driver
    def run(
        self,
        episodes: int,
        resume: bool = False,
        stop_after: int | None = None,
        progress: bool = True,
    ) -> TrainResult:
        """Train until ``episodes`` episodes are done (lock-step: rounded up to a multiple
        of num_envs).

        ``resume`` continues from ``out_dir/checkpoint.pt``; ``stop_after`` ends early after
        that many episodes without a final checkpoint (it simulates a killed run).
        """
        self.out_dir.mkdir(parents=True, exist_ok=True)
        if resume:
            self.load_checkpoint(self.out_dir / CHECKPOINT_FILE)
        else:
            self.write_config(episodes)
        sink = open_sink(self.cfg.logger, self.out_dir, f"{self.cfg.method}-seed{self.seed}",
                         self.cfg.model_dump(), self.episodes if resume else None)
        if resume:
            writer = CurveWriter(self.out_dir / CURVE_CSV, self.columns, keep_rows=self.episodes,
                                 sink=sink)
            evals = CurveWriter(self.out_dir / EVAL_CSV, self.eval_columns,
                                keep_rows=self.evals, sink=sink, group="eval")
        else:
            writer = CurveWriter(self.out_dir / CURVE_CSV, self.columns, sink=sink)
            evals = CurveWriter(self.out_dir / EVAL_CSV, self.eval_columns, sink=sink,
                                group="eval")
        returns: list[float] = []
        threads = torch.get_num_threads()
        torch.set_num_threads(self.cfg.torch_threads)
        bar = _progress_bar(episodes, self.episodes, progress)
        clock = _Clock(self)
        try:
            while self.episodes < episodes:
                rows = self.collect(self._segment_end(episodes), self._step_stop())
                writer.append(rows)
                returns.extend(r["team_return"] for r in rows)
                _update_bar(bar, rows)
                self._maybe_evaluate(evals)
                if stop_after is not None and self.episodes >= stop_after:
                    return self._result(returns)
                if self._checkpoint_due() or self.episodes >= episodes:
                    self.save_checkpoint()
            self.throughput = clock.figures(self)
        finally:
            torch.set_num_threads(threads)
            if bar is not None:
                bar.close()
            if sink is not None:
                sink.close()
        (self.out_dir / THROUGHPUT_FILE).write_text(json.dumps(self.throughput, indent=2))
        self.save_policy()
        if self.cfg.keep_best and not (self.out_dir / BEST_POLICY_FILE).exists():
            # No greedy evaluation fell inside the run (it was shorter than eval_every): the
            # final network is the best one known, so the README's policy_best.pt exists.
            self.save_policy(BEST_POLICY_FILE)
        plot_curve(self.out_dir / CURVE_CSV, self.out_dir / CURVE_PNG, self.cfg.smoothing,
                   title=f"{self.cfg.method} · seed {self.seed}")
        return self._result(returns)

    def _segment_end(self, episodes: int) -> int:
        """The next episode count at which a checkpoint or evaluation is due (or
        ``episodes``): where a collection call ends."""
        due = [episodes]
        every_ckpt = self.checkpoint_every if self.cfg.checkpoint_every_steps <= 0 else 0
        every_eval = self.eval_every if self.cfg.eval_every_steps <= 0 else 0
        for every in (every_ckpt, every_eval):
            if every > 0:
                due.append(every * (self.episodes // every + 1))
        return min(due)

    def _step_stop(self) -> int | None:
        """The env-step count at which a step-counted evaluation or checkpoint is due: no
        episode starts once it is reached (None: none is counted in steps)."""
        due = [last + every for last, every in (
            (self.last_eval_steps, self.cfg.eval_every_steps),
            (self.last_checkpoint_steps, self.cfg.checkpoint_every_steps)) if every > 0]
        return min(due) if due else None

    def _result(self, returns: list[float]) -> TrainResult:
        return TrainResult(self.out_dir, self.episodes, self.env_steps,
                           self.learner.updates, returns, self.best_eval, self.best_success,
                           dict(self.throughput), dict(self.last_eval))

    def write_config(self, episodes: int) -> None:
        """Write ``config.json``: learner options, seed, episodes, environment, spec."""
        data = {"learner": self.cfg.to_dict(), "seed": self.seed, "episodes": episodes,
                "spec": self.spec.to_dict(), "torch": torch.__version__, **self.run_info}
        (self.out_dir / CONFIG_FILE).write_text(json.dumps(data, indent=2, sort_keys=True))


class _Clock:
    """CPU and wall time of a training call, from its start."""

    def __init__(self, trainer: Trainer) -> None:
        self.steps, self.eval_steps = trainer.env_steps, trainer.eval_env_steps
        self.cpu, self.wall = time.process_time(), time.perf_counter()

    def figures(self, trainer: Trainer) -> dict[str, float]:
        """Training env steps since the start per CPU second (the whole process: acting,
        env, replay, learning, evaluations, checkpoints) and per wall second."""
        cpu = max(time.process_time() - self.cpu, 1e-9)
        wall = max(time.perf_counter() - self.wall, 1e-9)
        steps = trainer.env_steps - self.steps
        return {"env_steps": steps, "eval_env_steps": trainer.eval_env_steps - self.eval_steps,
                "cpu_s": cpu, "wall_s": wall, "env_steps_per_cpu_s": steps / cpu,
                "env_steps_per_wall_s": steps / wall}


def read_run_config(out_dir: Path) -> dict[str, Any]:
    """Read ``config.json`` of a run folder (ConfigError if missing or broken)."""
    path = Path(out_dir) / CONFIG_FILE
    try:
        return json.loads(path.read_text())
    except FileNotFoundError:
        raise ConfigError(str(path), "file", "no config.json: not a training run folder") from None
    except json.JSONDecodeError as exc:
        raise ConfigError(str(path), "file", f"not valid JSON ({exc})") from None


class _ProgressBar:
    """A rich progress bar over training episodes, with the last return, ε and loss."""

    def __init__(self, total: int, initial: int) -> None:
        from rich.progress import (
            BarColumn,
            MofNCompleteColumn,
            Progress,
            TextColumn,
            TimeElapsedColumn,
            TimeRemainingColumn,
        )

        self._progress = Progress(
            TextColumn("training"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
            TimeRemainingColumn(), TextColumn("{task.fields[stats]}"), transient=False,
        )
        self._task = self._progress.add_task("train", total=total, completed=initial, stats="")
        self._progress.start()

    def update(self, rows: list[dict[str, float]]) -> None:
        """Advance by the episodes in ``rows`` and show their mean return."""
        last = rows[-1]
        stats = (f"ret {np.mean([r['team_return'] for r in rows]):.1f} "
                 f"eps {last['epsilon']:.3f} loss {last['loss']:.3g}")
        self._progress.update(self._task, advance=len(rows), stats=stats)

    def close(self) -> None:
        """Stop drawing the bar."""
        self._progress.stop()


def _progress_bar(total: int, initial: int, enabled: bool) -> _ProgressBar | None:
    return _ProgressBar(total, initial) if enabled else None


def _update_bar(bar: _ProgressBar | None, rows: list[dict[str, float]]) -> None:
    if bar is not None:
        bar.update(rows)
