"""The harness on the real simulation: a straight flight scored, the env's return reproduced."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from toolkit.controller import Briefing, Percept
from toolkit.envs.actions import action_commands
from toolkit.eval.harness import run_episode
from toolkit.scenario import scenario_from_dict
from toolkit.sim.control import CommandLevel, Commands
from toolkit.sim.sensors import footprint_width

ROOT = Path(__file__).resolve().parents[2]
SPEED = 2.0
ALT = 5.0


def _strip_world():
    data = yaml.safe_load((ROOT / "scenarios" / "tiny.yaml").read_text())
    data["name"] = "strip"
    data["arena"].update(x=[0.0, 10.0], y=[0.0, 12.0])
    data["timing"]["max_steps"] = 80
    data["uavs"]["starts"] = [{"position": [5.0, 2.0, ALT], "yaw_deg": 90.0}]  # hovering
    data["uavs"]["start_jitter"] = 0.0
    data["uavs"]["camera"]["mount"] = "gimbal"  # nadir footprint: no tilt while accelerating
    data["targets"] = [{"id": "t", "value_class": "low", "value": 1.0, "required_uavs": 1,
                        "position": [5.0, 8.0, 0.0], "threat_radius": 0.0,
                        "report": {"position": [5.0, 8.0, 0.0], "sigma": 0.1}}]
    data["obstacles"] = []
    return scenario_from_dict(data, "strip")


class StraightNorth:
    """Starts hovering at cruise altitude over (5, 2) and flies north at SPEED."""

    name = "north"

    def reset(self, briefing: Briefing, seed: int) -> None:
        assert briefing.initial.pos[0].tolist() == [5.0, 2.0, ALT]

    def act(self, percept: Percept) -> Commands:
        return Commands.full(1, CommandLevel.VELOCITY_ALTITUDE, (0.0, SPEED, ALT, np.nan))


def test_straight_flight_over_a_known_strip():
    scenario = _strip_world()
    res = run_episode(scenario, StraightNorth(), 0)
    row, log = res.row, res.log
    half = footprint_width(ALT, math.radians(8.0)) / 2  # 0.35 m (paper Eq. 9)
    cell = scenario.arena.cell_size
    # the x-band of cell centres inside ±half of x = 5 (held by the controller to ~cm)
    centres_x = (np.arange(log.grid_shape[0]) + 0.5) * cell
    columns = int(np.sum(np.abs(centres_x - 5.0) <= half))
    assert columns == 2
    # the y-band swept: from the start to where the UAV was at the end
    y_end = log.pos[-1, 0, 1]
    centres_y = (np.arange(log.grid_shape[1]) + 0.5) * cell
    rows = int(np.sum((centres_y >= 2.0 - half) & (centres_y <= y_end + half)))
    assert row["coverage"] * log.grid_shape.prod() == pytest.approx(columns * rows, abs=2)
    assert row["redundant_coverage"] == 0.0
    # the episode ends on the step the only target is seen: when the footprint's leading
    # edge reaches y = 8 (within one sensor period of the log's trajectory)
    t_det = row["time_to_first_detection_s"]
    assert row["time_to_all_detected_s"] == t_det
    reach = log.t[np.argmax(log.pos[:, 0, 1] >= 8.0 - half)]
    assert t_det == pytest.approx(reach, abs=scenario.timing.sensor_dt + 1e-9)
    assert row["steps"] == math.ceil(t_det / scenario.timing.decision_dt - 1e-9)
    assert row["success"] == 1 and row["value_detected"] == 1.0
    # path length: the distance flown along the trajectory the log recorded
    flown = np.linalg.norm(np.diff(log.pos[:, 0], axis=0), axis=1).sum()
    assert row["path_length_m"] == pytest.approx(flown, rel=0.05)
    # energy: the integral of the logged rotor power
    energy = np.trapezoid(log.power[:, 0], log.t) + log.energy[0, 0]
    assert row["energy_J"] == pytest.approx(energy, rel=0.05)
    assert math.isnan(row["min_separation_m"])


class FixedActions:
    """The env's action → command map with a fixed action sequence per UAV."""

    name = "fixed"

    def __init__(self, actions: np.ndarray) -> None:
        self.actions = actions

    def reset(self, briefing: Briefing, seed: int) -> None:
        self.uavs = briefing.uavs

    def act(self, percept: Percept) -> Commands:
        a = self.actions[min(int(percept.step), len(self.actions) - 1)]
        return action_commands(a, self.uavs.cruise_speed, self.uavs.cruise_altitude)


def test_team_return_and_episode_end_are_the_envs():
    from toolkit.envs.recon_v0 import ReconParallelEnv

    path = ROOT / "scenarios" / "tiny.yaml"
    rng = np.random.default_rng(5)
    actions = rng.integers(1, 4, size=(60, 2))  # E, NE, N: away from the start corner
    env = ReconParallelEnv(path)
    env.reset(seed=7)
    total, steps = 0.0, 0
    while env.agents:
        a = actions[min(steps, len(actions) - 1)]
        _, _, _, _, infos = env.step({ag: int(a[i]) for i, ag in enumerate(env.possible_agents)
                                      if ag in env.agents})
        total += next(iter(infos.values()))["team_reward"]
        steps += 1
    row = run_episode(path, FixedActions(actions), 7).row
    assert row["steps"] == steps
    assert row["team_return"] == pytest.approx(total, rel=1e-9, abs=1e-9)


def _tiny(**env):
    data = yaml.safe_load((ROOT / "scenarios" / "tiny.yaml").read_text())
    data.setdefault("env", {}).update(env)
    return scenario_from_dict(data, "tiny")


def test_episode_ends_by_the_env_rules_on_losses():
    west, hold = 5, 0
    # both UAVs fly out of the arena to the west: the episode ends when the last is lost
    both = run_episode(_tiny(), FixedActions(np.full((60, 2), west)), 0)
    assert both.row["out_of_bounds"] == 2 and both.row["success"] == 0
    assert both.row["steps"] < 60
    assert not both.log.alive[-1].any()
    # one leaves, one hovers: without end_on_loss the other flies on to max_steps ...
    one = np.tile([west, hold], (60, 1))
    on = run_episode(_tiny(end_on_loss=False), FixedActions(one), 0).row
    assert on["steps"] == 60 and on["out_of_bounds"] == 1
    # ... with it, the episode stops on the step the first UAV is lost
    stop = run_episode(_tiny(end_on_loss=True), FixedActions(one), 0)
    lost_at = stop.log.lost_time[0]
    assert stop.row["steps"] == math.ceil(lost_at / 0.1 - 1e-9) < 60
