"""MPE2 ``simple_spread_v3`` with ``--preset epymarl``: throughput and greedy test return.

The reference measurement of docs/learning.md ("Bringing your own PettingZoo task"): VDN
with EPyMARL's settings on 3 agents, 25 steps per episode, Discrete actions, one torch
thread. As a script it trains for ``--steps`` environment steps, then plays
``--test-episodes`` greedy episodes and prints JSON::

    python -m toolkit.perf.mpe --steps 200000 --seed 0 --out runs/mpe_vdn_s0

* ``env_steps_per_cpu_s``: training environment steps over the process CPU time of the
  training loop (acting, environment, replay, learning and checkpoints; no startup, no
  test episodes). ``env_steps_per_wall_s`` beside it (on a shared machine wall time
  depends on the load).
* ``test_return``: mean greedy team return (sum over agents) of the test episodes, every
  step counted; ``test_return_but_last``: the same without each episode's last step, the
  count of the EPyMARL reference figures in docs/learning.md.

As a ``recon perf`` provider (``recon perf --only mpe``) it times a short run (4,000
steps after 1,000 of warm-up) and reports the throughput only; it reports nothing when
``mpe2`` is not installed (``pip install -e .[pettingzoo]``). With ``RECON_EPYMARL=DIR``
(an EPyMARL checkout) it instead runs EPyMARL and recon's user command side by side
(:mod:`toolkit.perf.epymarl_side`: ``RECON_EPYMARL_STEPS`` env steps each, default 20,000,
on the seeds of ``RECON_EPYMARL_SEEDS``, default ``0,1,2``, alternating) and reports both
sides' env steps per CPU second and recon's ratio.
"""

from __future__ import annotations

import argparse
import json
import math
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

from toolkit.perf import Figure
from toolkit.perf.mpe_env import ENV_ARGS, FACTORY, env_alone


def build(method: str, seed: int, out_dir: Path, extra: tuple[str, ...] = ()) -> Any:
    """A Trainer of ``method`` with the epymarl preset on simple_spread."""
    from toolkit.learn.run import (
        config_sources,
        env_info,
        make_env,
        resolve_config,
        with_copies,
    )
    from toolkit.learn.train import Trainer

    overrides = ("eval_every=0", *extra)
    cfg = resolve_config(method, "epymarl", overrides)
    info = with_copies(env_info(None, FACTORY, ENV_ARGS), cfg,
                       config_sources(method, "epymarl", overrides))
    env = make_env(info, cfg, explicit_max_steps=False)
    return Trainer(cfg, env, out_dir, seed, run_info={"env": info, "preset": "epymarl"})


def train_steps(trainer: Any, steps: int) -> dict[str, float]:
    """Train until ``steps`` environment steps; CPU and wall seconds of the loop."""
    import torch

    torch.set_num_threads(trainer.cfg.torch_threads)
    trainer.out_dir.mkdir(parents=True, exist_ok=True)
    start_steps = trainer.env_steps
    cpu, wall = time.process_time(), time.perf_counter()
    while trainer.env_steps < steps:
        trainer.collect(trainer.episodes + trainer.env.num_envs)
        if trainer.episodes % trainer.checkpoint_every == 0:
            trainer.save_checkpoint()
    cpu, wall = time.process_time() - cpu, time.perf_counter() - wall
    done = trainer.env_steps - start_steps
    return {"env_steps": done, "cpu_s": cpu, "wall_s": wall,
            "env_steps_per_cpu_s": done / cpu, "env_steps_per_wall_s": done / wall}


def greedy_returns(trainer: Any, episodes: int) -> dict[str, float]:
    """Mean greedy team return of ``episodes`` test episodes, with and without the last
    step's reward."""
    from toolkit.learn.schedule import eval_seed

    env, policy = trainer.env, trainer.learner.policy()
    n = trainer.spec.n_agents
    full, but_last = [], []
    for k in range(episodes):
        obs, _, _ = env.reset(eval_seed(trainer.seed, k))
        last = np.full((1, n), -1, np.int64)
        hidden = policy.initial_hidden(1)
        rewards = []
        for _ in range(trainer.spec.max_steps):
            avail = env.action_mask() if trainer.spec.masked else None
            acts, hidden = policy.act(obs, last, hidden, avail)
            res = env.step(acts)
            rewards.append(float(res.rewards.sum()))
            obs, last = res.obs, acts
            if res.terminated[0] or res.truncated[0]:
                break
        full.append(sum(rewards))
        but_last.append(sum(rewards[:-1]))
    return {"test_return": float(np.mean(full)), "test_return_but_last": float(np.mean(but_last)),
            "test_episodes": episodes}


def measure() -> list[Figure]:
    """Steady-state VDN throughput on simple_spread (nothing without mpe2), or the
    side-by-side with EPyMARL when ``RECON_EPYMARL`` names a checkout."""
    try:
        import mpe2  # noqa: F401
    except ImportError:
        return []
    import os

    if os.environ.get("RECON_EPYMARL"):
        return _side_by_side(Path(os.environ["RECON_EPYMARL"]))
    with tempfile.TemporaryDirectory() as tmp:
        trainer = build("vdn", 0, Path(tmp))
        train_steps(trainer, 1000)  # warm-up: the replay holds a minibatch of episodes
        stats = train_steps(trainer, 5000)
    how = ("VDN, --preset epymarl (MLP 64, 32-episode minibatch, one update per episode), "
           "mpe2 simple_spread_v3 N=3 max_cycles=25 discrete, 1 torch thread; "
           f"{stats['env_steps']:.0f} env steps after 1000 of warm-up, per CPU second of "
           "the process (acting, env, replay, learning, checkpoints)")
    alone = env_alone()
    return [Figure("mpe_spread_vdn_env_steps_per_cpu_s", stats["env_steps_per_cpu_s"],
                   "env steps/s", how),
            Figure("mpe_spread_env_alone_steps_per_cpu_s", alone["env_steps_per_cpu_s"],
                   "env steps/s", _ALONE_HOW),
            Figure("mpe_spread_vdn_env_share", alone["cpu_s"] / alone["env_steps"]
                   * stats["env_steps_per_cpu_s"], "fraction",
                   "share of the VDN run's CPU time per env step that the env alone costs")]


_ALONE_HOW = ("mpe2 simple_spread_v3 (N=3, 25 steps, discrete) stepped alone with random "
              "actions, 5000 steps: the env's own CPU cost, paid by every learner")


def _side_by_side(root: Path) -> list[Figure]:
    """The figures of :func:`toolkit.perf.epymarl_side.side_by_side`."""
    import os

    from toolkit.perf.epymarl_side import epymarl_python, side_by_side, summary

    t_max = int(os.environ.get("RECON_EPYMARL_STEPS", "20000"))
    seeds = [int(s) for s in os.environ.get("RECON_EPYMARL_SEEDS", "0,1,2").split(",")]
    runs = side_by_side(root, epymarl_python(root), t_max, seeds)
    total = summary(runs)
    alone = env_alone()
    how = (f"VDN on mpe2 simple_spread_v3 (N=3, 25 steps), t_max={t_max} env steps each, "
           f"seeds {seeds}, EPyMARL ({root}: vdn.yaml, gymma.yaml) and recon train --preset "
           "epymarl alternating; training env steps per CPU second of the whole process "
           "(startup and the 100-episode tests included). Per seed (recon/EPyMARL): "
           + ", ".join(f"{r.steps_per_cpu_s:.0f}" for r in runs))
    return [Figure("mpe_spread_vdn_recon_env_steps_per_cpu_s", total["recon_steps_per_cpu_s"],
                   "env steps/s", how),
            Figure("mpe_spread_vdn_epymarl_env_steps_per_cpu_s",
                   total["epymarl_steps_per_cpu_s"], "env steps/s", how),
            Figure("mpe_spread_vdn_ratio_to_epymarl", total["ratio"], "x", how),
            Figure("mpe_spread_env_alone_steps_per_cpu_s", alone["env_steps_per_cpu_s"],
                   "env steps/s", _ALONE_HOW),
            Figure("mpe_spread_ratio_bound", alone["env_steps_per_cpu_s"]
                   / total["epymarl_steps_per_cpu_s"], "x",
                   "the env alone over EPyMARL's rate: the ratio a learner that cost nothing "
                   "would reach, in the same sitting")]


def main(argv: list[str] | None = None) -> None:
    """Train, test and print the figures as JSON."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--method", default="vdn", choices=("vdn", "qmix", "idqn"))
    parser.add_argument("--steps", type=int, default=200_000)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--test-episodes", type=int, default=100)
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args(argv)
    trainer = build(args.method, args.seed, args.out)
    args.out.mkdir(parents=True, exist_ok=True)
    trainer.write_config(math.ceil(args.steps / trainer.spec.max_steps))
    stats = train_steps(trainer, args.steps)
    trainer.save_checkpoint()
    trainer.save_policy()
    result = {"method": args.method, "seed": args.seed, **stats,
              **greedy_returns(trainer, args.test_episodes)}
    (args.out / "mpe_result.json").write_text(json.dumps(result, indent=2))
    print(json.dumps(result, indent=2))


if __name__ == "__main__":
    main()
