"""Shared scenarios and helpers of the recon_v0 tests."""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

import pytest
import yaml

from toolkit.scenario import Scenario, scenario_from_dict

ROOT = Path(__file__).resolve().parents[2]
PAPER = ROOT / "scenarios" / "paper.yaml"
TINY = ROOT / "scenarios" / "tiny.yaml"


PAPER_FIXED: dict[str, Any] = {
    "uavs": {"start_jitter": 0.0},
    "targets": [
        {"id": "depot", "value_class": "high", "value": 10.0, "required_uavs": 2,
         "position": [27.0, 28.0, 0.0], "motion": {"type": "static"}, "threat_radius": 3.0,
         "report": {"position": [27.5, 28.5, 0.0], "sigma": 1.0}},
        {"id": "vehicle", "value_class": "low", "value": 1.0, "required_uavs": 1,
         "position": [30.0, 12.0, 0.0], "motion": {"type": "static"}, "threat_radius": 2.0,
         "report": {"position": [29.5, 12.6, 0.0], "sigma": 1.0}},
    ],
    "reward": {
        "weights": {"safe": 1.0, "priority": 1.0, "speed": 1.0, "guide": 1.0, "finish": 1.0},
        "collision_penalty": -5.0, "out_of_bounds_penalty": -10.0,
        "target_proximity_penalty": -1.0, "obstacle_distance": 1.0,
        "teammate_distance_factor": 0.1, "target_distance": 1.0, "speed_gain": 0.03,
        "backward_penalty": -0.1, "guide_distance_scale": 10.0, "finish_reward": 10.0,
        "finish_split": "value_share", "priority_gain": 1.0, "priority_split": "value",
        "priority_when_done": "stop", "priority_distance": "straight", "loss_penalty": 0.0,
        "separation_gain": 0.0,
    },
    "env": {"task_allocation": "order"},
}
"""What the env tests fix in paper.yaml's world, whatever numbers the file chooses: fixed
reports, no start jitter, threat radii 3 m / 2 m, the groups in start order and every
reward number at the paper's equation value (weights 1), so each test checks the reward's
mechanics with known inputs."""


def variant(path: Path, changes: dict[str, Any]) -> Scenario:
    """A scenario read from ``path`` with nested ``changes`` merged into its mapping
    (``paper.yaml`` gets :data:`PAPER_FIXED` first)."""
    data = yaml.safe_load(path.read_text())

    def merge(dst: dict[str, Any], src: dict[str, Any]) -> None:
        for k, v in src.items():
            if isinstance(v, dict) and isinstance(dst.get(k), dict):
                merge(dst[k], v)
            else:
                dst[k] = copy.deepcopy(v)

    if path.name == PAPER.name:
        merge(data, PAPER_FIXED)
    merge(data, changes)
    return scenario_from_dict(data, f"{path.name} (test variant)")


@pytest.fixture(scope="session")
def make_variant():
    """``make_variant(name, changes)``: a scenario file of ``scenarios/`` with changes merged."""
    return lambda name, changes: variant(ROOT / "scenarios" / name, changes)


@pytest.fixture(scope="session")
def paper() -> Scenario:
    """paper.yaml's world with the test numbers of :data:`PAPER_FIXED`."""
    return variant(PAPER, {})


TINY_FIXED: dict[str, Any] = {"start_jitter": 0.0,
                              "report": {"position": [11.3, 8.8, 0.0], "sigma": 0.5}}
"""What the env tests fix in tiny.yaml's world: no start jitter and a fixed report, so each
episode is the same whatever the seed."""


@pytest.fixture(scope="session")
def tiny() -> Scenario:
    """tiny.yaml's world with the fixed starts and report of :data:`TINY_FIXED`."""
    data = yaml.safe_load(TINY.read_text())
    data["uavs"]["start_jitter"] = TINY_FIXED["start_jitter"]
    data["targets"][0]["report"] = TINY_FIXED["report"]
    return scenario_from_dict(data, "tiny.yaml (fixed variant)")


@pytest.fixture(scope="session")
def tiny_random() -> Scenario:
    """tiny.yaml with per-seed start jitter and a drawn report: episodes differ by seed."""
    data = yaml.safe_load(TINY.read_text())
    data["uavs"]["start_jitter"] = 0.3
    data["targets"][0]["report"] = {"position": None, "sigma": 0.5}
    return scenario_from_dict(data, "tiny.yaml (random variant)")


PARK = ((5.0, 35.0, 5.0), (10.0, 35.0, 5.0), (15.0, 35.0, 5.0))
"""Hover spots of the paper scenario far from obstacles, targets, threat zones and walls."""


def place(env: Any, positions: dict[int, tuple[float, float, float]]) -> None:
    """Put UAVs of a recon_v0 env at positions, hovering (the sim's ``place_uav`` helper)."""
    for i, p in positions.items():
        env.sim.place_uav(0, i, p)


@pytest.fixture()
def hover_env(paper: Scenario) -> Any:
    """Factory: a reset paper env with every UAV hovering at PARK, then ``moves`` applied."""
    from toolkit.envs import recon_v0

    def make(moves: dict[int, tuple[float, float, float]] | None = None, scenario=None):
        env = recon_v0.parallel_env(scenario=scenario or paper)
        env.reset(seed=0)
        n = env.scenario.n_uavs
        place(env, {i: PARK[i % len(PARK)] for i in range(n)})
        place(env, moves or {})
        return env

    return make
