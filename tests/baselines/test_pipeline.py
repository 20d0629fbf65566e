"""ClassicalPipeline on the paper scenario: both targets found, nobody crashes; re-planning."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from baselines.pipeline import ClassicalPipeline
from toolkit.controller import Controller, Observation
from toolkit.scenario import load_scenario, scenario_from_dict
from toolkit.sim.simulation import Simulation

PAPER = Path(__file__).resolve().parents[2] / "scenarios" / "paper.yaml"


def run(sim: Simulation, pipe: ClassicalPipeline, steps: int) -> None:
    for k in range(steps):
        sim.step(pipe.act(Observation(sim=sim, step=k, time=float(sim.time))))


def test_paper_scenario_detects_both_targets_without_collision() -> None:
    scenario = load_scenario(PAPER)
    sim = Simulation(scenario, seed=0, log=False)
    pipe = ClassicalPipeline()
    assert isinstance(pipe, Controller)
    pipe.reset(sim, seed=0)
    # the paper's allocation: two UAVs to the high-value depot, one to the vehicle
    targets = [t.target for t in pipe.tasks]
    assert sorted(targets) == [0, 0, 1]
    run(sim, pipe, scenario.timing.max_steps)
    assert sim.detected.all()
    assert sim.alive.all() and not sim.collided.any() and not sim.out_of_bounds.any()
    assert pipe.tracker.failures.sum() == 0
    # UAVs stay apart: altitude layers separate the two that share the depot's route
    assert sim.min_separation > scenario.uavs.safety_distance


def test_lost_uav_triggers_reassignment() -> None:
    scenario = load_scenario(PAPER)
    sim = Simulation(scenario, seed=0, log=False)
    pipe = ClassicalPipeline()
    pipe.reset(sim, seed=0)
    lone = next(i for i, t in enumerate(pipe.tasks) if t.target == 1)
    run(sim, pipe, 5)
    # drop the vehicle's UAV into obstacle b1: the simulation removes it
    sim.place_uav(lone, [15.0, 17.0, 4.0])
    sim.step(pipe.act(Observation(sim=sim, step=5, time=float(sim.time))))
    assert not sim.alive[lone]
    run(sim, pipe, 1)
    assert pipe.replans == 1
    # the two survivors must both serve the high-value depot (its quorum is 2)
    survivors = [t.target for i, t in enumerate(pipe.tasks) if i != lone]
    assert survivors == [0, 0]


def test_moving_target_triggers_replanning() -> None:
    data = yaml.safe_load(PAPER.read_text())
    data["targets"][1]["motion"] = {"type": "constant_velocity", "velocity": [0.0, 1.0, 0.0]}
    scenario = scenario_from_dict(data)
    sim = Simulation(scenario, seed=0, log=False)
    pipe = ClassicalPipeline()
    pipe.reset(sim, seed=0)
    lone = next(i for i, t in enumerate(pipe.tasks) if t.target == 1)
    first_goal = pipe.tasks[lone].goal.copy()
    run(sim, pipe, 15)  # 1.5 s at 1 m/s: the estimate has moved past the 1 m threshold
    assert pipe.replans >= 1
    goal = pipe.tasks[lone].goal
    est = pipe.estimates(sim.time)[1]
    assert goal[1] - first_goal[1] == pytest.approx(1.1, abs=0.15)
    assert np.linalg.norm(goal[:2] - est[:2]) <= pipe.cfg.replan_distance
