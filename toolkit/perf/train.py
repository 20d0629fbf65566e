"""``recon perf`` provider: training throughput on the paper scenario.

``train_team_steps_per_s``: environment (team) steps per second of VDN training with the
default ("paper", Table 1) options, learning updates included, torch on one thread: one
warm-up round of ``num_envs`` episodes fills the replay past ``learning_starts``, then
whole rounds are timed, so the figure is the steady-state rate of a long run.
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

from toolkit.perf import Figure
from toolkit.resources import shipped_path

PAPER = shipped_path("scenarios/paper.yaml")
"""The scenario the figure runs on."""
TIMED_ROUNDS = 4
"""Rounds of ``num_envs`` episodes timed after the warm-up round."""


def measure() -> list[Figure]:
    """Time steady-state VDN training rounds on the paper scenario."""
    from toolkit.learn.config import preset
    from toolkit.learn.recon_adapter import ReconAdapter
    from toolkit.learn.train import Trainer

    cfg = preset("paper", "vdn")
    env = ReconAdapter(PAPER, cfg.num_envs)
    with tempfile.TemporaryDirectory() as tmp:
        trainer = Trainer(cfg, env, Path(tmp), seed=0)
        import torch

        threads = torch.get_num_threads()
        torch.set_num_threads(cfg.torch_threads)
        try:
            trainer.collect(trainer.episodes + env.num_envs)
            steps0, updates0 = trainer.env_steps, trainer.learner.updates
            start = time.perf_counter()
            for _ in range(TIMED_ROUNDS):
                trainer.collect(trainer.episodes + env.num_envs)
            wall = time.perf_counter() - start
        finally:
            torch.set_num_threads(threads)
    steps = trainer.env_steps - steps0
    updates = trainer.learner.updates - updates0
    rate = steps / wall
    total = 2000 * env.spec.max_steps
    how = (
        f"VDN, 'paper' preset (MLP {cfg.hidden}, minibatch {cfg.batch_size}, "
        f"{cfg.updates_per_train} updates every {cfg.train_every} env steps), "
        f"{cfg.num_envs} copies of ReconVectorEnv on scenarios/paper.yaml, torch "
        f"{cfg.torch_threads} thread; {steps} env steps with {updates} updates timed after "
        f"a warm-up round; projects 2000 episodes × {env.spec.max_steps} steps to "
        f"{total / rate / 60:.1f} min"
    )
    return [Figure("train_team_steps_per_s", rate, "team steps/s", how)]
