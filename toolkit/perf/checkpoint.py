"""``recon perf`` provider: what checkpoints cost during training on the paper scenario.

VDN with the default ("paper") options saves a checkpoint every ``checkpoint_every`` = 50
episodes (56: whole rounds of 8). Two layouts are measured in the same run, with the
replay full (250 episodes of 400 steps, as from episode 250 on):

* ``full``: the layout before replay segments, the whole replay in every checkpoint;
* ``incremental``: networks, optimiser, counters and RNG in the checkpoint, plus one
  segment with the 56 episodes added since the previous checkpoint.

The episodes saved are full-length (400 steps): the worst case, since a segment's time
axis is cut after its longest episode.

For each: MB written per 1000 training episodes, and the share of training wall time spent
saving (save time over the time of the 7 rounds between two checkpoints plus the save),
with the round time measured on the same machine in the same run.
"""

from __future__ import annotations

import math
import tempfile
import time
from pathlib import Path

import numpy as np

from toolkit.perf import Figure
from toolkit.resources import shipped_path

PAPER = shipped_path("scenarios/paper.yaml")
TIMED_ROUNDS = 2
"""Training rounds timed to price the rounds between two checkpoints."""
SAVES = 3
"""Checkpoints timed per layout (the median is reported)."""


def _fake_episodes(trainer, count: int) -> None:
    """Add ``count`` zero episodes of full length (the cost of saving ignores content)."""
    spec = trainer.spec
    t = spec.max_steps
    z = np.zeros
    trainer.replay.add(
        z((count, t + 1, spec.n_agents, spec.obs_dim), np.float32),
        z((count, t + 1, spec.state_dim), np.float32), z((count, t + 1, spec.n_agents), bool),
        z((count, t, spec.n_agents), np.int64), z((count, t), np.float32), z((count, t), bool),
        np.full(count, t))


def measure() -> list[Figure]:
    """Time checkpoints of both layouts against training rounds on the paper scenario."""
    import torch

    from toolkit.learn.config import preset
    from toolkit.learn.recon_adapter import ReconAdapter
    from toolkit.learn.train import Trainer

    cfg = preset("paper", "vdn")
    env = ReconAdapter(PAPER, cfg.num_envs)
    threads = torch.get_num_threads()
    torch.set_num_threads(cfg.torch_threads)
    figures: list[Figure] = []
    try:
        with tempfile.TemporaryDirectory() as tmp:
            trainer = Trainer(cfg, env, Path(tmp), seed=0)
            trainer.collect(trainer.episodes + env.num_envs)  # warm-up: past learning_starts
            start = time.perf_counter()
            for _ in range(TIMED_ROUNDS):
                trainer.collect(trainer.episodes + env.num_envs)
            round_s = (time.perf_counter() - start) / TIMED_ROUNDS
            per_ckpt = trainer.checkpoint_every
            rounds = per_ckpt // env.num_envs
            _fake_episodes(trainer, trainer.replay.capacity)  # a full replay
            trainer.save_checkpoint()  # the segments catch up once
            results = {}
            for layout in ("incremental", "full"):  # full writes no segments: it goes last
                trainer.full_replay_checkpoints = layout == "full"
                times, sizes = [], []
                for _ in range(SAVES):
                    _fake_episodes(trainer, per_ckpt)
                    before = trainer.checkpoint_bytes
                    t0 = time.perf_counter()
                    trainer.save_checkpoint()
                    times.append(time.perf_counter() - t0)
                    sizes.append(trainer.checkpoint_bytes - before)
                results[layout] = (float(np.median(times)), float(np.median(sizes)))
    finally:
        torch.set_num_threads(threads)
    saves_per_1000 = 1000 / per_ckpt
    for layout, (save_s, size) in results.items():
        share = save_s / (rounds * round_s + save_s)
        how = (f"VDN 'paper' preset on scenarios/paper.yaml, a checkpoint every {per_ckpt} "
               f"episodes ({rounds} rounds of {env.num_envs}, {rounds * round_s:.1f} s of "
               f"training measured here), replay full ({trainer.replay.capacity} episodes); "
               f"{'whole replay in every checkpoint' if layout == 'full' else 'networks + the new episodes only'}; "  # noqa: E501
               f"{size / 1e6:.2f} MB and {save_s * 1e3:.0f} ms per checkpoint "
               f"(median of {SAVES})")
        figures.append(Figure(f"checkpoint_{layout}_mb_per_1000_episodes",
                              size / 1e6 * saves_per_1000, "MB", how))
        figures.append(Figure(f"checkpoint_{layout}_time_share", share, "fraction", how))
    full_mb = results["full"][1] * saves_per_1000
    inc_mb = results["incremental"][1] * saves_per_1000
    figures.append(Figure("checkpoint_bytes_ratio_full_over_incremental",
                          full_mb / inc_mb if inc_mb else math.inf, "×",
                          "the two MB figures above, same run"))
    return figures
