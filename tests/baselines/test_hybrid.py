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


def test_training_env_copies_observe_what_the_policy_flies_with() -> None:
    """Copy 1 of a vector env with the MILP allocator (episode seed 8) sees, step for step,
    the observations (task flags included) AssignedPolicy builds flying seed 8 in the
    harness's simulation, through a loss that makes both solve again and change a flag."""
    from toolkit.envs.actions import HOLD
    from toolkit.envs.vector import ReconVectorEnv

    scenario = load_scenario(PAPER)
    env = ReconVectorEnv(scenario, 2, seed=7, allocator=MilpAllocator())
    obs, _, _ = env.reset()
    sim = Simulation(scenario, seed=8, log=False)
    policy = AssignedPolicy(CHECKPOINT)
    policy.reset(make_briefing(sim), 8)
    np.testing.assert_array_equal(env.allocation.target_of[1], policy.target_of)
    first = policy._builder.task.copy()
    lost = int(np.flatnonzero(policy.target_of == 0)[0])  # a UAV flying to the depot
    for t in range(25):
        percept = make_percept(sim)
        commands = policy.act(percept)
        np.testing.assert_array_equal(obs[1], policy._builder.observe(percept, sim.reports))
        np.testing.assert_array_equal(env.allocation.flags[1], policy._builder.task)
        if t == 10:  # it leaves the arena in both
            sim.place_uav(lost, [-5.0, 20.0, 5.0])
            env.sim.place_uav(1, lost, [-5.0, 20.0, 5.0])
        sim.step(commands)
        obs, *_ = env.step(np.stack([np.full(3, HOLD), policy._last[0]]))
    assert policy.allocations == env.allocation.calls[1] == 2
    assert env.allocation.calls[0] == 1
    # the depot needs two UAVs: the one that flew to the vehicle joins the high-value group
    assert first.tolist() != policy._builder.task.tolist()


@pytest.mark.parametrize("name", ["assign-vdn", "assign-vdn-shield"])
def test_the_train_hook_trains_the_learner_with_the_milp_allocator(monkeypatch, name) -> None:
    import toolkit.learn.run as run
    from baselines.hybrid import TRAIN_ALLOCATOR, train_assigned
    from toolkit.methods import TrainRequest

    seen = []
    monkeypatch.setattr(run, "train_method", lambda request: seen.append(request) or Path("x"))
    train_assigned(TrainRequest(name, "s.yaml", Path("out"), 5, 0, {"preset": "fast"}))
    assert seen[0].method == "vdn"
    assert seen[0].options == {"allocator": TRAIN_ALLOCATOR, "preset": "fast"}
    assert TRAIN_ALLOCATOR == "baselines.hybrid:MilpAllocator"
