"""``recon perf --only decisions``: how long the classical pipeline's slowest decisions take
at 10 UAVs, over whole episodes.

Layouts (:data:`LAYOUTS`): ``swarm10``, the shipped 10-UAV scenario, seeds 0-2;
``slow_swarm``, ``tests/data/slow_swarm.yaml`` (10 UAVs over a 100 m arena with 8 poorly
reported targets and a 150 s episode), seed 0, the case whose decisions once took seconds;
``team_size_110002`` and ``team_size_110005``, two generated layouts: the draws of the
``team_size`` family (``scenarios/families/team_size.yaml``) at those test-split indices,
both with 10 UAVs and 7 targets, seed 0.

Figures, per layout:

* ``decisions_<layout>_cpu_ms_p99`` and ``…_max`` [target: max ≤ 200 ms]: CPU time
  (``time.process_time``) of one ``ClassicalPipeline.act`` for all 10 UAVs (task updates,
  re-planning, one MPC solve each), over every decision of the episodes; CPU time, so that a
  loaded machine does not inflate it; the pipeline's compiled kernels are loaded before the
  timing starts;
* ``decisions_<layout>_rescues`` and ``…_fallbacks``: MPC rescue solves and braking
  fallbacks summed over those episodes.

The module runs unchanged against an older checkout of the pipeline (it uses only
``ClassicalPipeline``, the harness and the family draws), which is how docs/determinism.md
measures the before column beside the after one.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from baselines.pipeline import ClassicalPipeline
from toolkit.eval.harness import run_episode
from toolkit.families import draw, load_family
from toolkit.inform import make_briefing, make_percept
from toolkit.knowledge import Briefing, Percept
from toolkit.perf import Figure
from toolkit.scenario import Scenario, load_scenario
from toolkit.sim.control import Commands
from toolkit.sim.simulation import Simulation

ROOT = Path(__file__).resolve().parents[1]
TEAM_SIZE = ROOT / "scenarios" / "families" / "team_size.yaml"
#: Layouts timed: (figure name, scenario file or (family file, draw index), seeds).
LAYOUTS: tuple[tuple[str, Path | tuple[Path, int], tuple[int, ...]], ...] = (
    ("swarm10", ROOT / "scenarios" / "swarm10.yaml", (0, 1, 2)),
    ("slow_swarm", ROOT / "tests" / "data" / "slow_swarm.yaml", (0,)),
    ("team_size_110002", (TEAM_SIZE, 110002), (0,)),
    ("team_size_110005", (TEAM_SIZE, 110005), (0,)),
)

class TimedPipeline:
    """The classical pipeline, with the CPU time of each ``act`` call kept (ms)."""

    name = "classical"

    def __init__(self) -> None:
        self.pipe = ClassicalPipeline()
        self.cpu_ms: list[float] = []

    def reset(self, briefing: Briefing, seed: int) -> None:
        """Reset the pipeline for a new episode (the CPU times are kept across episodes)."""
        self.pipe.reset(briefing, seed)

    def act(self, percept: Percept) -> Commands:
        """The pipeline's commands, timed."""
        start = time.process_time()
        commands = self.pipe.act(percept)
        self.cpu_ms.append(1000.0 * (time.process_time() - start))
        return commands

    def stats(self) -> dict[str, float]:
        """The pipeline's counters."""
        return self.pipe.stats()


def layout_scenario(source: Path | tuple[Path, int]) -> tuple[Scenario, str]:
    """The scenario of a :data:`LAYOUTS` entry and how to name it (a path or a draw)."""
    if isinstance(source, tuple):
        family, index = source
        return draw(load_family(family), index).scenario, (
            f"{family.relative_to(ROOT)} draw {index}")
    return load_scenario(source), str(source.relative_to(ROOT))


def _warm_up(scenario: Scenario) -> None:
    """One decision of the pipeline on ``scenario``, untimed: it loads (or, on a fresh
    install, compiles) the kernels the first decision would otherwise pay for."""
    sim = Simulation(scenario, seed=0, log=False)
    pipe = ClassicalPipeline()
    pipe.reset(make_briefing(sim), 0)
    pipe.act(make_percept(sim))


def _layout_figures(label: str, source: Path | tuple[Path, int],
                    seeds: tuple[int, ...]) -> list[Figure]:
    scenario, rel = layout_scenario(source)
    _warm_up(scenario)
    timed = TimedPipeline()
    rescues = fallbacks = 0
    for seed in seeds:
        row = run_episode(scenario, timed, seed).row
        rescues += int(row["rescues"])
        fallbacks += int(row["fallbacks"])
    cpu = np.array(timed.cpu_ms)
    how = (f"ClassicalPipeline.act on {rel} ({scenario.n_uavs} UAVs), seeds "
           f"{', '.join(map(str, seeds))}, whole episodes ({len(cpu)} decisions, "
           f"{int((cpu > 200.0).sum())} over 200 ms); CPU time of the process, one core; the "
           f"decision period is {1000.0 * scenario.timing.decision_dt:.0f} ms")
    count_how = f"summed over the episodes of {rel}, seeds {', '.join(map(str, seeds))}"
    return [
        Figure(f"decisions_{label}_cpu_ms_p99", float(np.percentile(cpu, 99)), "ms", how),
        Figure(f"decisions_{label}_cpu_ms_max", float(cpu.max()), "ms", how),
        Figure(f"decisions_{label}_rescues", float(rescues), "solves",
               "MPC rescue solves " + count_how),
        Figure(f"decisions_{label}_fallbacks", float(fallbacks), "decisions",
               "MPC braking fallbacks " + count_how),
    ]


def measure() -> list[Figure]:
    """Every layout's decision figures (a few minutes on one core)."""
    return [f for label, source, seeds in LAYOUTS for f in _layout_figures(label, source, seeds)]
