"""Classical allocation, learned flight: the exact allocation sets the policy's task flags."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from baselines.assignment import brute_force, evaluate
from baselines.hybrid import AssignedPolicy, MilpAllocator
from toolkit.eval.metrics import TIMING_COLUMNS
from toolkit.inform import make_briefing, make_percept
from toolkit.scenario import load_scenario
from toolkit.sim.simulation import Simulation

ROOT = Path(__file__).resolve().parents[2]
PAPER = ROOT / "scenarios" / "paper.yaml"
CHECKPOINT = ROOT / "reports" / "checkpoints" / "vdn_paper_seed0.pt"


def test_flags_follow_the_allocation_and_it_is_solved_again_when_a_uav_is_lost() -> None:
    sim = Simulation(load_scenario(PAPER), seed=0, log=False)
    brief = make_briefing(sim)
    policy = AssignedPolicy(CHECKPOINT)
    policy.reset(brief, 0)
    first = policy.target_of.copy()
    # depot (high, 2 UAVs) and vehicle (low, 1 UAV): every UAV serves one, quorum met
    assert sorted(first.tolist()) == [0, 0, 1]
    np.testing.assert_array_equal(policy._builder.task, brief.target_high[first])
    for _ in range(10):
        sim.step(policy.act(make_percept(sim)))
    assert policy.allocations == 1
    lost = int(np.flatnonzero(first == 1)[0])  # the UAV flying to the vehicle
    sim.place_uav(lost, [-5.0, 20.0, 5.0])  # outside the arena: lost at the next check
    sim.step(policy.act(make_percept(sim)))
    assert not sim.alive[lost]
    policy.act(make_percept(sim))
    assert policy.allocations == 2
    # two UAVs left, the high-value quorum is hard: both serve the depot
    assert policy.target_of[lost] == -1
    assert np.all(policy.target_of[sim.alive] == 0)
    assert policy._builder.task[sim.alive].all()


def test_the_allocation_is_the_brute_force_optimum_of_its_matrices() -> None:
    sim = Simulation(load_scenario(PAPER), seed=2, log=False)
    brief = make_briefing(sim)
    allocator = MilpAllocator()
    target_of = allocator.allocate(brief, brief.initial, 2)
    problem, local = allocator.last
    vstar, best, _ = brute_force(problem, brief.assignment.objective,
                                 brief.assignment.cost_weight)
    feasible, covered, score, _, _ = evaluate(problem, local, brief.assignment.cost_weight)
    assert feasible and covered == vstar
    assert abs(score - best) <= 1e-6 * max(1.0, abs(best))
    np.testing.assert_array_equal(target_of, local)  # all targets open: same indices


@pytest.mark.parametrize("name", ["assign-vdn", "assign-vdn-shield"])
def test_the_allocation_hybrids_are_deterministic_for_a_seed(name: str) -> None:
    from toolkit.eval.harness import run_episode

    rows = [run_episode(PAPER, f"{name}={CHECKPOINT}", 3).row for _ in range(2)]
    a, b = ({k: v for k, v in r.items() if k not in TIMING_COLUMNS} for r in rows)
    assert a == b and a["method"] == name
    assert (a["interventions"] > 0) == name.endswith("-shield")
