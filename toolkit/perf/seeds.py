"""``recon perf`` provider: the wall time of five training seeds trained together against
one seed alone (:mod:`toolkit.learn.group`).

Both train VDN with the ``paper`` preset on scenarios/paper.yaml for :data:`EPISODES`
episodes per seed (learning from the first rounds on, with the preset's checkpoints), in
this process, torch on one thread, after an untimed warm-up run: seed 0 alone, the group
of :data:`SEEDS`, and seed 0 alone again, each timed in wall-clock and CPU seconds (the
solo figure is the mean of its two runs). The threads of a group may use more than one
core; that is part of what it buys, and the CPU ratio says how much work it saves.
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

from toolkit.perf import Figure
from toolkit.resources import shipped_path

PAPER = shipped_path("scenarios/paper.yaml")
SEEDS = (0, 1, 2, 3, 4)
"""The seeds of the group; the solo run trains the first."""
EPISODES = 24
"""Episodes per seed (three rounds of eight copies)."""


def _timed_run(out: Path, seeds: tuple[int, ...], episodes: int) -> tuple[float, float]:
    """Wall and CPU seconds of training ``seeds`` together into ``out``."""
    from toolkit.learn.group import group_dirs, train_seeds

    wall, cpu = time.perf_counter(), time.process_time()
    train_seeds("vdn", group_dirs(out, seeds), scenario=PAPER, episodes=episodes)
    return time.perf_counter() - wall, time.process_time() - cpu


def measure() -> list[Figure]:
    """Warm up, then time one seed alone, :data:`SEEDS` together, and one seed again."""
    import torch

    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        with tempfile.TemporaryDirectory() as tmp:
            _timed_run(Path(tmp) / "warm", SEEDS[:1], 8)  # imports, kernels, caches
            first = _timed_run(Path(tmp) / "solo_a", SEEDS[:1], EPISODES)
            group = _timed_run(Path(tmp) / "group", SEEDS, EPISODES)
            second = _timed_run(Path(tmp) / "solo_b", SEEDS[:1], EPISODES)
    finally:
        torch.set_num_threads(threads)
    solo = [(a + b) / 2 for a, b in zip(first, second, strict=True)]
    how = (f"VDN, 'paper' preset, scenarios/paper.yaml, {EPISODES} episodes per seed, "
           f"after an untimed warm-up run; seeds {SEEDS[0]}-{SEEDS[-1]} trained together "
           f"(one simulation of {len(SEEDS)} × 8 copies, a thread per seed) took "
           f"{group[0]:.1f} s of wall time ({group[1]:.1f} CPU s), seed {SEEDS[0]} alone "
           f"{first[0]:.1f} s before and {second[0]:.1f} s after ({solo[1]:.1f} CPU s on "
           "average); on a loaded machine the threads of a group get more of the CPU than "
           "one thread, so the CPU ratio is the steadier figure")
    return [Figure("seeds_together_wall_ratio", group[0] / solo[0], "x", how),
            Figure("seeds_together_cpu_ratio", group[1] / solo[1], "x", how),
            Figure("seeds_together_wall_s", group[0], "s", how),
            Figure("seed_alone_wall_s", solo[0], "s", how)]
