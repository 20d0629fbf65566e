"""``recon perf`` provider: what training with the MILP allocation in the loop costs
(``assign-<learner>``'s training run) against training on the fixed split.

Each case trains VDN with the ``paper`` preset on ``scenarios/paper.yaml``, seed 0, for
:data:`EPISODES` episodes (lock-step rounds of ``num_envs`` copies, learning phases
included) twice, on the fixed split and with the allocation, one after the other in this
process; rates are per CPU second of this process (``time.process_time``), which a loaded
machine inflates far less than wall time. The allocated run's allocator is
:class:`baselines.hybrid.MilpAllocator` behind a proxy that counts its calls and the CPU
time spent in them. Two cases:

* ``start``: a fresh network (ε = 1, the start of a run): random flight loses the UAVs
  within a few dozen steps, so episodes are short and each loss is a re-allocation;
* ``late``: the shipped network ``reports/checkpoints/vdn_paper_seed0.pt`` at ε = 0.1 (the
  training floor) learning from the first step: episodes of a trained policy, which finds
  targets (skipped when the file is missing).

Figures per case ``C``: ``train_C_fixed_episodes_per_cpu_s`` and
``train_C_alloc_episodes_per_cpu_s``; ``train_C_alloc_slowdown`` (fixed rate / allocated
rate); ``train_C_alloc_calls_per_episode`` (the first allocation and each re-allocation
after a loss or a detection); ``train_C_steps_per_episode``; ``train_C_alloc_ms_per_call``
(CPU) and ``train_C_alloc_cpu_share`` (the part of the allocated run's CPU time spent
allocating).
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from baselines.hybrid import MilpAllocator
from toolkit.perf import Figure
from toolkit.perf.autoreset import PAPER, POLICY

if TYPE_CHECKING:
    from toolkit.knowledge import Briefing, Percept

#: ε of the ``late`` case.
LATE_EPSILON = 0.1
#: Training episodes per run (4 lock-step rounds of the preset's 8 copies).
EPISODES = 32


class TimedAllocator:
    """A :class:`MilpAllocator` that counts its calls and their CPU time."""

    def __init__(self) -> None:
        self.inner = MilpAllocator()
        self.calls = 0
        self.cpu_s = 0.0

    def allocate(self, briefing: Briefing, percept: Percept, seed: int) -> np.ndarray:
        """The MILP allocation, timed."""
        start = time.process_time()
        try:
            return self.inner.allocate(briefing, percept, seed)
        finally:
            self.cpu_s += time.process_time() - start
            self.calls += 1


def _train(allocator: TimedAllocator | None, weights: dict | None) -> tuple[float, int, int]:
    """CPU seconds, episodes and environment steps of one :data:`EPISODES`-episode training
    run (from ``weights`` at ε = :data:`LATE_EPSILON` when given)."""
    import torch

    from toolkit.learn.config import preset
    from toolkit.learn.recon_adapter import ReconAdapter
    from toolkit.learn.train import Trainer

    cfg = preset("paper", "vdn")
    if weights is not None:
        cfg = cfg.replace(epsilon_max=LATE_EPSILON, epsilon_min=LATE_EPSILON, learning_starts=0)
    env = ReconAdapter(PAPER, cfg.num_envs, allocator)
    threads = torch.get_num_threads()
    torch.set_num_threads(cfg.torch_threads)
    try:
        with tempfile.TemporaryDirectory() as tmp:
            trainer = Trainer(cfg, env, Path(tmp), seed=0)
            if weights is not None:
                trainer.learner.core.agent.load_state_dict(weights)
                trainer.learner.core.target_agent.load_state_dict(weights)
            start = time.process_time()
            while trainer.episodes < EPISODES:
                trainer.collect(trainer.episodes + env.num_envs)
            cpu = time.process_time() - start
    finally:
        torch.set_num_threads(threads)
    return cpu, trainer.episodes, trainer.env_steps


def _case(name: str, weights: dict | None, how: str) -> list[Figure]:
    """Train with and without the MILP allocator; return the rates and the cost split."""
    fixed_cpu, fixed_eps, fixed_steps = _train(None, weights)
    timed = TimedAllocator()
    alloc_cpu, alloc_eps, alloc_steps = _train(timed, weights)
    fixed_rate, alloc_rate = fixed_eps / fixed_cpu, alloc_eps / alloc_cpu
    how = (f"VDN, {how}, 'paper' preset, 8 copies, scenarios/paper.yaml, seed 0, "
           f"{EPISODES} episodes per run, CPU time of this process")
    key = f"train_{name}"
    return [
        Figure(f"{key}_fixed_episodes_per_cpu_s", fixed_rate, "episodes/CPU s",
               f"{how}: the fixed split ({fixed_cpu:.1f} CPU s)"),
        Figure(f"{key}_alloc_episodes_per_cpu_s", alloc_rate, "episodes/CPU s",
               f"{how}: MilpAllocator in the loop ({alloc_cpu:.1f} CPU s)"),
        Figure(f"{key}_alloc_slowdown", fixed_rate / alloc_rate, "x",
               "fixed-split rate / allocated rate, both runs in one process"),
        Figure(f"{key}_steps_per_episode", alloc_steps / alloc_eps, "steps",
               f"mean episode length of the allocated run (fixed split: "
               f"{fixed_steps / fixed_eps:.0f})"),
        Figure(f"{key}_alloc_calls_per_episode", timed.calls / alloc_eps, "calls",
               "allocations solved per training episode (first one and re-allocations)"),
        Figure(f"{key}_alloc_ms_per_call", 1000.0 * timed.cpu_s / max(1, timed.calls), "ms",
               "CPU time of one MilpAllocator.allocate call in the allocated run"),
        Figure(f"{key}_alloc_cpu_share", timed.cpu_s / alloc_cpu, "fraction",
               "part of the allocated run's CPU time spent in MilpAllocator.allocate"),
    ]


def measure() -> list[Figure]:
    """Both cases (module docstring)."""
    figures = _case("start", None, "fresh network (ε from 1)")
    if POLICY.is_file():
        from toolkit.learn.checkpoint import load_checkpoint

        weights = load_checkpoint(POLICY)["agent"]
        figures += _case("late", weights, f"shipped network at ε = {LATE_EPSILON}")
    return figures
