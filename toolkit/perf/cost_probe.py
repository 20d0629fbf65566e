"""Measure what one training run costs, on any checkout of the toolkit (run as a script).

``python toolkit/perf/cost_probe.py --root CHECKOUT --scenario FILE [--episodes N]``
imports ``toolkit`` from ``CHECKOUT`` (this checkout or an older one, so the same
measurement prices the code before and after a change), trains VDN with the ``paper``
preset on one thread from seed 0, and prints one JSON object:

* ``collect_s_per_step``: CPU seconds per environment step outside learning (stepping the
  copies, acting, storing; checkpoints are left out, about 1 % of a run);
* ``update_s``: CPU seconds per gradient step, replay sampling included;
* ``eval_s_per_vector_step``: CPU seconds per vector step of a greedy evaluation;
* the run's schedule: ``max_steps``, ``num_envs``, ``train_every``, ``updates_per_train``,
  ``eval_every`` (after rounding), ``eval_episodes``.

Only what every version of the trainer has is used (``Trainer(cfg, env, out, seed)``,
``run(episodes, stop_after=…)``, ``evaluate()``, the TD update's ``update(batch)``,
``replay.sample_*``),
and time is the process's CPU time, so a loaded machine changes the figure little.
:mod:`toolkit.perf.train_cost` turns these into the projected time of a whole run.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path
from typing import Any


def _timed(owner: object, name: str, clock: dict[str, float]) -> None:
    """Wrap ``owner.name`` so that its CPU time adds to ``clock[name]`` and its calls to
    ``clock[name + '_calls']``."""
    inner = getattr(owner, name)
    clock.setdefault(name, 0.0)
    clock.setdefault(f"{name}_calls", 0)

    def wrapper(*args: Any, **kwargs: Any) -> Any:
        start = time.process_time()
        try:
            return inner(*args, **kwargs)
        finally:
            clock[name] += time.process_time() - start
            clock[f"{name}_calls"] += 1

    setattr(owner, name, wrapper)


def measure(scenario: Path, episodes: int, min_updates: int) -> dict[str, float]:
    """Train past ``learning_starts``, then time at least ``episodes`` episodes and
    ``min_updates`` gradient steps, then one greedy evaluation; return the costs."""
    import torch

    from toolkit.learn.config import preset
    from toolkit.learn.recon_adapter import ReconAdapter
    from toolkit.learn.train import Trainer

    torch.set_num_threads(1)
    default = preset("paper", "vdn")
    cfg = default.with_overrides(["eval_every=0"])  # the evaluation is timed on its own
    env = ReconAdapter(scenario, cfg.num_envs)
    b = env.num_envs
    with tempfile.TemporaryDirectory() as tmp:
        trainer = Trainer(cfg, env, Path(tmp), seed=0)
        total = 10 ** 6  # a run that never ends by itself; stop_after ends each call
        done = 0
        while trainer.env_steps < cfg.learning_starts or trainer.learner.updates == 0:
            done += b
            trainer.run(total, stop_after=done, progress=False)
        clock: dict[str, float] = {}
        # the object with the TD update: the learner itself before the Learner protocol,
        # its ``core`` after it (where ``learner.update`` runs whole learning phases)
        _timed(getattr(trainer.learner, "core", trainer.learner), "update", clock)
        _timed(trainer.replay, "sample_transitions", clock)
        _timed(trainer.replay, "sample_episodes", clock)
        steps0, episodes0 = trainer.env_steps, trainer.episodes
        start = time.process_time()
        while trainer.episodes - episodes0 < episodes or clock["update_calls"] < min_updates:
            done += b
            trainer.run(total, stop_after=done, progress=False)
        wall = time.process_time() - start
        steps = trainer.env_steps - steps0
        learning = clock["update"] + clock["sample_transitions"] + clock["sample_episodes"]
        eval_clock: dict[str, float] = {}
        _timed(env, "step", eval_clock)
        start = time.process_time()
        trainer.evaluate()
        eval_s = time.process_time() - start
        return {
            "collect_s_per_step": (wall - learning) / steps,
            "update_s": learning / clock["update_calls"],
            "eval_s_per_vector_step": eval_s / eval_clock["step_calls"],
            "timed_env_steps": steps, "timed_updates": clock["update_calls"],
            "timed_episodes": trainer.episodes - episodes0,
            "max_steps": env.spec.max_steps, "num_envs": b, "train_every": cfg.train_every,
            "updates_per_train": cfg.updates_per_train,
            "eval_every": b * -(-default.eval_every // b), "eval_episodes": cfg.eval_episodes,
        }


def main() -> None:
    """Parse the arguments, measure, print the JSON object."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", required=True, help="checkout whose toolkit is measured")
    parser.add_argument("--scenario", required=True, help="scenario file")
    parser.add_argument("--episodes", type=int, default=24, help="episodes timed at least")
    parser.add_argument("--updates", type=int, default=36, help="gradient steps timed at least")
    args = parser.parse_args()
    sys.path[0] = str(Path(args.root).resolve())  # not this file's folder: the checkout's
    print(json.dumps(measure(Path(args.scenario), args.episodes, args.updates)))


if __name__ == "__main__":
    main()
