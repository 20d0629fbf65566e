"""ClassicalPipeline on the paper scenario: both targets found, nobody crashes; re-planning."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from baselines.pipeline import ClassicalPipeline
from toolkit.controller import Controller
from toolkit.inform import make_briefing, make_percept
from toolkit.scenario import load_scenario, scenario_from_dict
from toolkit.sim.simulation import Simulation

PAPER = Path(__file__).resolve().parents[2] / "scenarios" / "paper.yaml"


def run(sim: Simulation, pipe: ClassicalPipeline, steps: int) -> None:
    for _ in range(steps):
        sim.step(pipe.act(make_percept(sim)))


def test_paper_scenario_detects_both_targets_without_collision() -> None:
    scenario = load_scenario(PAPER)
    sim = Simulation(scenario, seed=0, log=False)
    pipe = ClassicalPipeline()
    assert isinstance(pipe, Controller)
    pipe.reset(make_briefing(sim), seed=0)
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
    pipe.reset(make_briefing(sim), seed=0)
    lone = next(i for i, t in enumerate(pipe.tasks) if t.target == 1)
    run(sim, pipe, 5)
    # drop the vehicle's UAV into obstacle b1: the simulation removes it
    sim.place_uav(lone, [15.0, 17.0, 4.0])
    sim.step(pipe.act(make_percept(sim)))
    assert not sim.alive[lone]
    run(sim, pipe, 1)
    assert pipe.replans == 1
    # the two survivors must both serve the high-value depot (its quorum is 2)
    survivors = [t.target for i, t in enumerate(pipe.tasks) if i != lone]
    assert survivors == [0, 0]


def test_moving_target_is_met_ahead_and_replanned_on_drift() -> None:
    data = yaml.safe_load(PAPER.read_text())
    data["targets"][1]["motion"] = {"type": "constant_velocity", "velocity": [0.0, 1.0, 0.0]}
    data["targets"][1]["report"]["motion_known"] = True
    scenario = scenario_from_dict(data)
    sim = Simulation(scenario, seed=0, log=False)
    pipe = ClassicalPipeline()
    pipe.reset(make_briefing(sim), seed=0)
    lone = next(i for i, t in enumerate(pipe.tasks) if t.target == 1)
    task = pipe.tasks[lone]
    # the route aims where the car will be on arrival, not at its report
    arrival = task.ref.duration
    ahead = pipe.estimates(arrival)[1]
    assert np.linalg.norm(task.goal[:2] - ahead[:2]) <= pipe.cfg.replan_distance
    assert task.goal[1] - sim.reports[1, 1] > 3.0
    run(sim, pipe, 5)
    assert pipe.replans == 0  # the prediction holds: no re-planning
    # a goal that has drifted from the prediction by more than the threshold is re-planned
    task.goal = task.goal + np.array([3.0, 0.0, 0.0])
    run(sim, pipe, 1)
    assert pipe.replans == 1
    arrival = task.t0 + task.ref.duration
    assert np.linalg.norm(task.goal[:2] - pipe.estimates(arrival)[1, :2]) <= 1.0
    # the search around a moving target follows it
    run(sim, pipe, 200)
    assert sim.detected[1]


def test_registry_builds_it_and_rejects_bad_options() -> None:
    from toolkit.errors import ConfigError
    from toolkit.methods import make_method

    assert isinstance(make_method("classical"), ClassicalPipeline)
    assert ClassicalPipeline(search_speed=2.0).cfg.search_speed == 2.0
    for bad in (lambda: make_method("classical=fast"), lambda: ClassicalPipeline(speed=3)):
        try:
            bad()
        except ConfigError as exc:
            assert "classical" in str(exc)
        else:
            raise AssertionError("no ConfigError")


def test_same_seed_same_flight() -> None:
    scenario = load_scenario(PAPER)
    finals = []
    for _ in range(2):
        sim = Simulation(scenario, seed=4, log=False)
        pipe = ClassicalPipeline()
        pipe.reset(make_briefing(sim), seed=4)
        run(sim, pipe, 60)
        finals.append(np.array(sim.pos))
    np.testing.assert_array_equal(finals[0], finals[1])


def _walled_in() -> object:
    """Two low-value targets: one in the open, one inside four walls up to the ceiling."""
    data = yaml.safe_load((PAPER.parent / "tiny.yaml").read_text())
    data["name"] = "walled"
    data["arena"].update(x=[0.0, 30.0], y=[0.0, 30.0])
    data["timing"]["max_steps"] = 150
    report = {"sigma": 0.3}
    data["targets"] = [
        {"id": "free", "value_class": "low", "value": 1.0, "position": [8.0, 20.0, 0.0],
         "threat_radius": 0.0, "report": {"position": [8.0, 20.0, 0.0], **report}},
        {"id": "walled", "value_class": "low", "value": 1.0, "position": [22.0, 10.0, 0.0],
         "threat_radius": 0.0, "report": {"position": [22.0, 10.0, 0.0], **report}},
    ]
    wall = {"type": "box", "yaw_deg": 0.0}
    data["obstacles"] = [  # as high as the arena: no way over
        {"id": "n", "center": [22.0, 13.5, 4.0], "size": [8.0, 1.0, 8.0], **wall},
        {"id": "s", "center": [22.0, 6.5, 4.0], "size": [8.0, 1.0, 8.0], **wall},
        {"id": "w", "center": [18.5, 10.0, 4.0], "size": [1.0, 6.0, 8.0], **wall},
        {"id": "e", "center": [25.5, 10.0, 4.0], "size": [1.0, 6.0, 8.0], **wall},
    ]
    return scenario_from_dict(data, "walled")


def test_walled_in_target_is_reported_unreachable_and_the_other_served() -> None:
    scenario = _walled_in()
    sim = Simulation(scenario, seed=0, log=False)
    pipe = ClassicalPipeline()
    pipe.reset(make_briefing(sim), seed=0)
    assert pipe.unreachable.tolist() == [False, True]
    assert [t.target for t in pipe.tasks] == [0, 0]  # both serve the reachable one
    run(sim, pipe, scenario.timing.max_steps)
    assert sim.detected.tolist() == [True, False]
    assert not sim.collided.any() and sim.alive.all()
    assert pipe.stats()["unreachable"] == 1.0


def test_unknown_motion_is_not_predicted() -> None:
    """Without ``report.motion_known`` a moving target is believed at its report."""
    data = yaml.safe_load(PAPER.read_text())
    data["targets"][1]["motion"] = {"type": "constant_velocity", "velocity": [0.0, 1.0, 0.0]}
    sim = Simulation(scenario_from_dict(data), seed=0, log=False)
    pipe = ClassicalPipeline()
    pipe.reset(make_briefing(sim), seed=0)
    np.testing.assert_array_equal(pipe.estimates(20.0), np.asarray(sim.reports))
    lone = next(i for i, t in enumerate(pipe.tasks) if t.target == 1)
    assert np.linalg.norm(pipe.tasks[lone].goal[:2] - sim.reports[1, :2]) < 1e-9


def test_a_uav_in_a_threat_zone_flies_out_of_it_to_its_next_target() -> None:
    """A UAV that found a target stands inside that target's keep-out zone when it is sent
    on: its transit is timed for the route (cruise speed plus acceleration and corners),
    not stalled by corners that the zone it is leaving makes "invalid" (it waited for
    10^7 s)."""
    scenario = load_scenario(PAPER.parent / "threat_heavy.yaml")
    sim = Simulation(scenario, seed=0, log=False)
    pipe = ClassicalPipeline()
    pipe.reset(make_briefing(sim), seed=0)
    radar = 1
    report = make_briefing(sim).reports[radar]
    # a few centimetres off its layer, as a UAV holding a search point is: the route starts
    # with a short climb and a corner
    sim.place_uav(0, [report[0] + 0.5, report[1] - 0.4, float(pipe.altitudes[0]) + 0.04])
    pipe.act(make_percept(sim))
    pipe._detected[radar] = True  # as if UAV 0 had just reported it
    pipe._next_target(0)
    task = pipe.tasks[0]
    assert task.phase == "transit" and task.target != radar
    length = float(np.linalg.norm(np.diff(task.ref.pos, axis=0), axis=1).sum())
    assert length > 5.0
    bound = length / pipe.speed + 2.0 * pipe.speed / pipe.cfg.transit.max_accel + 5.0
    assert task.ref.duration < bound, (task.ref.duration, bound)


def test_a_one_metre_report_is_searched_high_and_fast() -> None:
    """Reports from ``wide_search_sigma`` (0.5 m) are searched at the top layers, where the
    camera's footprint is widest, at the wide search speed; paper.yaml's 0.2 m reports at
    the cruise layers."""
    scenario = load_scenario(PAPER.parent / "threat_heavy.yaml")  # 1 m report sigmas
    sim = Simulation(scenario, seed=1, log=False)
    pipe = ClassicalPipeline()
    pipe.reset(make_briefing(sim), seed=1)
    cfg, top = pipe.cfg, float(scenario.arena.z[1])
    for _ in range(scenario.timing.max_steps):
        sim.step(pipe.act(make_percept(sim)))
        searching = [i for i, t in enumerate(pipe.tasks) if t.phase == "search"]
        if searching:
            break
    i = searching[0]
    layer = i % max(1, cfg.layers)
    assert pipe.tasks[i].goal[2] == pytest.approx(
        top - cfg.search_ceiling_margin - cfg.layer_step * layer)
    speed = np.linalg.norm(pipe.tasks[i].ref.vel, axis=1).max()
    assert speed > cfg.search_speed + 1.0  # the wide profile (the camera shift adds to it)
    paper = Simulation(load_scenario(PAPER), seed=1, log=False)
    pipe = ClassicalPipeline()
    pipe.reset(make_briefing(paper), seed=1)
    pipe.act(make_percept(paper))
    pipe.search.start(0)  # paper's reports are found in transit: start one by hand
    assert pipe.tasks[0].goal[2] == pytest.approx(float(pipe.altitudes[0]))
    speed = np.linalg.norm(pipe.tasks[0].ref.vel, axis=1).max()
    assert speed < cfg.search_speed + 0.5
