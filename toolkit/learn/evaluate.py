"""Greedy episodes of a trained policy on any PettingZoo task (``recon evaluate``).

The checkpoint (``policy.pt``, ``policy_best.pt`` or ``checkpoint.pt``) brings its learner
config and network; the env is built from its factory as ``recon train --env`` builds it,
and must have the shapes the policy was trained on. Episodes are played by the training
runs' own evaluator (:func:`toolkit.learn.collector.evaluate`) on the evaluation seeds of
``seed``, so a seed fixes the result. Each episode's return is counted two ways: over all
its steps (recon's curves and eval.csv), and without its last step (EPyMARL's figures).

``sampled``: an on-policy policy (MAPPO, IPPO, discrete actions) draws its actions from the
actor's distribution instead of taking the most probable one, as EPyMARL's ``soft_policies``
selector tests; the draws come from a Generator of ``seed`` alone, so a seed still fixes
the result.
"""

from __future__ import annotations

import csv
import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from toolkit.atomic import atomic_file
from toolkit.errors import CheckpointError, ConfigError
from toolkit.learn.adapters import BatchEnv
from toolkit.learn.collector import evaluate
from toolkit.learn.protocol import Learner
from toolkit.learn.spec import EnvSpec

#: Columns of the CSV that ``recon evaluate`` writes, one row per episode.
COLUMNS = ("episode", "return", "return_without_last_step", "steps", "success")


@dataclass
class _EvaluationRun:
    """What the evaluator reads of a training run, for a policy without one."""

    env: BatchEnv
    spec: EnvSpec
    seed: int
    restart: str
    team: str
    learner: Learner | None = None
    episodes: int = 0
    env_steps: int = 0

    def team_reward(self, rewards: np.ndarray) -> np.ndarray:
        """Team reward (B,) from per-agent rewards (B, N), as the policy was trained."""
        return rewards.sum(axis=1) if self.team == "sum" else rewards.mean(axis=1)


@dataclass(frozen=True)
class Evaluation:
    """Per-episode outcomes of ``recon evaluate`` and their means."""

    rows: list[dict[str, float]]

    def mean(self, column: str) -> float:
        """Mean of a column over the episodes (NaN when every value is NaN)."""
        values = [r[column] for r in self.rows if not math.isnan(r[column])]
        return float(np.mean(values)) if values else math.nan


def _same_shapes(trained: EnvSpec, env: EnvSpec, checkpoint: Path, factory: str) -> None:
    """Refuse an env whose agents, observations or actions differ from the policy's."""
    for name in ("n_agents", "obs_dim", "n_actions"):
        want, got = getattr(trained, name), getattr(env, name)
        if want != got:
            raise CheckpointError(str(checkpoint), "spec", f"trained with {name} {want}; "
                                  f"{factory} has {got}")


#: Salt of the sampling Generator's seed (apart from every training and evaluation seed).
SAMPLING_SALT = 0x5A3D


def sampling_policy(policy: Any, checkpoint: Path, seed: int) -> Any:
    """``policy`` (a loaded checkpoint's) drawing its actions with a Generator of ``seed``;
    CheckpointError where it has no distribution to draw from."""
    from toolkit.learn.onpolicy.ppo import ActorPolicy

    if not isinstance(policy, ActorPolicy) or policy.continuous:
        raise CheckpointError(str(checkpoint), "agent", "--sampled needs an on-policy "
                              "learner's discrete actor (mappo, ippo); this policy takes "
                              "the best action only")
    return ActorPolicy(policy.actor, rng=np.random.default_rng([SAMPLING_SALT, int(seed)]))


def evaluate_checkpoint(checkpoint: str | Path, factory: str,
                        env_args: Mapping[str, Any] | None = None, episodes: int = 100,
                        seed: int = 0, sampled: bool = False) -> Evaluation:
    """Play ``episodes`` episodes of the checkpoint's policy on ``factory``'s env: greedy,
    or with ``sampled`` actions drawn from an on-policy actor's distribution."""
    from toolkit.learn.policy import LearnedPolicy
    from toolkit.learn.run import make_env

    if episodes < 1:
        raise ConfigError("--episodes", "episodes", "must be >= 1")
    checkpoint = Path(checkpoint)
    policy = LearnedPolicy(checkpoint)
    acting = sampling_policy(policy.policy, checkpoint, seed) if sampled else policy.policy
    cfg = policy.cfg.replace(num_envs=1, allocator=None)
    info = {"kind": "pettingzoo", "factory": factory, "args": dict(env_args or {})}
    env = make_env(info, cfg, explicit_max_steps=True, source=factory)
    _same_shapes(policy.spec, env.spec, checkpoint, factory)
    run = _EvaluationRun(env=env, spec=env.spec, seed=int(seed), restart=cfg.vector_reset,
                         team=cfg.team_reward)
    per = evaluate(run, episodes, policy=acting)
    rows = [{"episode": float(e), "return": per["return"][e],
             "return_without_last_step": per["return_but_last"][e],
             "steps": per["steps"][e], "success": per["success"][e]}
            for e in range(episodes)]
    return Evaluation(rows)


def write_csv(evaluation: Evaluation, path: str | Path) -> Path:
    """Write the per-episode rows to ``path`` atomically (a temporary file moved there)."""
    path = Path(path)
    with atomic_file(path, "w", newline="") as fh:
        writer = csv.writer(fh, lineterminator="\n")
        writer.writerow(COLUMNS)
        for row in evaluation.rows:
            writer.writerow(["" if math.isnan(row[c]) else
                             (int(row[c]) if c in ("episode", "steps") else repr(float(row[c])))
                             for c in COLUMNS])
    return path
