"""The scripted sweep: quiet on an empty map, never into a wall across its lane or off the map."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import yaml

from toolkit.inform import make_briefing, make_percept
from toolkit.scenario import scenario_from_dict
from toolkit.scripted import ScriptedSweep
from toolkit.sim.simulation import Simulation

ROOT = Path(__file__).resolve().parents[1]


def _world(obstacles: list[dict], steps: int) -> object:
    """A 40 m square arena, one UAV in the south-west corner, one far target."""
    data = yaml.safe_load((ROOT / "scenarios" / "tiny.yaml").read_text())
    data["name"] = "lane"
    data["arena"].update(x=[0.0, 40.0], y=[0.0, 40.0])
    data["timing"]["max_steps"] = steps
    data["uavs"]["starts"] = [{"position": [3.0, 3.0, 0.0], "yaw_deg": 90.0}]
    data["targets"] = [{"id": "t", "value_class": "low", "value": 1.0,
                        "position": [35.0, 35.0, 0.0], "threat_radius": 0.0,
                        "report": {"position": [35.0, 35.0, 0.0], "sigma": 0.3}}]
    data["obstacles"] = obstacles
    return scenario_from_dict(data, "lane")


def _fly(scenario: object, steps: int) -> Simulation:
    sim = Simulation(scenario, seed=0, log=False)
    sweep = ScriptedSweep()
    sweep.reset(make_briefing(sim), 0)
    for _ in range(steps):
        sim.step(sweep.act(make_percept(sim)))
    return sim


def test_no_warning_on_a_map_without_obstacles() -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        sim = _fly(_world([], 40), 40)
    assert sim.alive.all() and float(np.linalg.norm(sim.vel[0])) > 1.0


def test_a_wall_across_its_lane_is_neither_hit_nor_flown_round_off_the_map() -> None:
    """The wall blocks the first lanes from x = 2 to 22 (up to the ceiling). Sliding along
    it towards the west used to carry the UAV out of the arena within 7 s."""
    wall = {"id": "wall", "type": "box", "center": [12.0, 20.0, 4.0], "size": [20.0, 1.0, 8.0],
            "yaw_deg": 0.0}
    sim = _fly(_world([wall], 200), 200)
    assert not sim.collided.any() and not sim.out_of_bounds.any() and sim.alive.all()
    b = sim.bounds
    assert b[0, 0] < sim.pos[0, 0] < b[0, 1] and b[1, 0] < sim.pos[0, 1] < b[1, 1]
