"""The safety filter: a barrier QP per UAV between a method and the flight controller."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest

from toolkit.eval.metrics import TIMING_COLUMNS
from toolkit.inform import make_briefing, make_percept
from toolkit.scenario import scenario_from_dict
from toolkit.shield import BarrierQP, SafetyFilter
from toolkit.sim.control import CommandLevel, Commands
from toolkit.sim.simulation import Simulation

ROOT = Path(__file__).resolve().parents[1]
CHECKPOINT = ROOT / "reports" / "checkpoints" / "vdn_paper_seed0.pt"


def world(starts: list[list[float]], obstacles: list[dict[str, Any]]) -> dict[str, Any]:
    """A 40 m world with UAVs at ``starts`` and one target in a far corner."""
    return {
        "name": "shield_case",
        "arena": {"x": [0.0, 40.0], "y": [0.0, 40.0], "z": [0.0, 10.0], "cell_size": 0.5},
        "timing": {"max_steps": 80},
        "uavs": {"starts": [{"position": p} for p in starts], "cruise_speed": 5.0,
                 "cruise_altitude": 5.0, "safety_distance": 1.0,
                 "camera": {"view_angle_deg": 8.0}},
        "targets": [{"id": "car", "value_class": "low", "value": 1.0,
                     "position": [38.0, 38.0, 0.0]}],
        "obstacles": obstacles,
    }


def fly(data: dict[str, Any], velocities: np.ndarray, shield: bool,
        steps: int = 60) -> tuple[Simulation, SafetyFilter]:
    """Fly constant velocity commands at cruise altitude from a hover at 5 m, optionally
    through the filter, in closed loop with the shared flight controller."""
    sim = Simulation(scenario_from_dict(data, "shield_case.yaml"), seed=0, log=False)
    for i, p in enumerate(data["uavs"]["starts"]):
        sim.place_uav(i, [p["position"][0], p["position"][1], 5.0])
    filt = SafetyFilter()
    filt.reset(make_briefing(sim))
    n = len(velocities)
    values = np.column_stack([velocities, np.full(n, 5.0), np.full(n, np.nan)])
    for _ in range(steps):
        cmd = Commands(np.full(n, int(CommandLevel.VELOCITY_ALTITUDE)), values)
        if shield:
            cmd = filt.filter(cmd, make_percept(sim))
        sim.step(cmd)
    return sim, filt


def test_a_safe_command_passes_unchanged() -> None:
    data = world([[10.0, 10.0, 0.0], [10.0, 20.0, 0.0]], [])
    sim = Simulation(scenario_from_dict(data, "shield_case.yaml"), seed=0, log=False)
    for i, p in enumerate(data["uavs"]["starts"]):
        sim.place_uav(i, [p["position"][0], p["position"][1], 5.0])
    filt = SafetyFilter()
    filt.reset(make_briefing(sim))
    values = np.array([[5.0, 0.0, 5.0, np.nan], [3.0, 4.0, 5.0, np.nan]])
    cmd = Commands(np.full(2, int(CommandLevel.VELOCITY_ALTITUDE)), values)
    out = filt.filter(cmd, make_percept(sim))
    np.testing.assert_array_equal(out.values, values)
    assert filt.stats() == {"interventions": 0.0, "brakes": 0.0}


def test_it_stops_a_head_on_approach_of_two_teammates() -> None:
    data = world([[10.0, 20.0, 0.0], [30.0, 20.0, 0.0]], [])
    towards = np.array([[5.0, 0.0], [-5.0, 0.0]])
    bare, _ = fly(data, towards, shield=False)
    assert bare.collided.any()  # without the filter they meet
    sim, filt = fly(data, towards, shield=True)
    assert not sim.collided.any() and sim.alive.all()
    assert sim.min_separation >= data["uavs"]["safety_distance"]
    assert filt.interventions > 0 and filt.brakes == 0


def test_it_stops_a_straight_flight_into_a_wall() -> None:
    wall = {"id": "wall", "type": "box", "center": [25.0, 20.0, 4.0], "size": [2.0, 30.0, 8.0]}
    data = world([[10.0, 20.0, 0.0]], [wall])
    east = np.array([[5.0, 0.0]])
    bare, _ = fly(data, east, shield=False)
    assert bare.collided.any()
    sim, filt = fly(data, east, shield=True)
    assert not sim.collided.any() and sim.alive.all()
    radius = make_briefing(sim).params.collision_radius
    assert sim.min_obstacle_distance.min() > radius
    assert sim.pos[0, 0] < 24.0 and filt.interventions > 0


@pytest.mark.parametrize("soft", [False, True])
def test_qp_answer_is_the_projection_onto_one_half_space(soft: bool) -> None:
    rng = np.random.default_rng(3)
    qp = BarrierQP(n_hard=6, n_soft=2, slack_weight=1e4)
    none = np.zeros((0, 2)), np.zeros(0)
    for _ in range(20):
        a = rng.normal(size=2)
        v_nom = rng.uniform(-2.0, 2.0, size=2)
        b = float(a @ v_nom) + rng.uniform(0.1, 1.0)  # violated by v_nom
        row = a[None], np.array([b])
        v = qp.solve(v_nom, *(none + row if soft else row + none), v_max=100.0)
        expected = v_nom + (b - a @ v_nom) / (a @ a) * a
        np.testing.assert_allclose(v, expected, atol=1e-5)


def test_contradicting_hard_rows_brake() -> None:
    qp = BarrierQP(n_hard=4, n_soft=1, slack_weight=1e3)
    a = np.array([[1.0, 0.0], [-1.0, 0.0]])
    assert qp.solve(np.zeros(2), a, np.array([1.0, 1.0]), np.zeros((0, 2)), np.zeros(0),
                    v_max=5.0) is None


def test_a_threat_zone_gives_way_to_a_wall() -> None:
    """Between a wall and a detected target's zone only the wall is kept."""
    qp = BarrierQP(n_hard=2, n_soft=1, slack_weight=1e3)
    wall = np.array([[1.0, 0.0]]), np.array([1.0])  # v_x >= 1
    zone = np.array([[-1.0, 0.0]]), np.array([0.0])  # v_x <= 0
    v = qp.solve(np.zeros(2), *wall, *zone, v_max=5.0)
    np.testing.assert_allclose(v, [1.0, 0.0], atol=1e-5)
    free = qp.solve(np.array([0.5, 0.0]), np.zeros((0, 2)), np.zeros(0), *zone, v_max=5.0)
    np.testing.assert_allclose(free, [0.0, 0.0], atol=1e-5)  # kept where feasible


def test_shielded_vdn_is_deterministic_for_a_seed_and_counts_its_interventions() -> None:
    from toolkit.eval.harness import run_episode

    spec = f"vdn-shield={CHECKPOINT}"
    rows = [run_episode(ROOT / "scenarios" / "paper.yaml", spec, 4).row for _ in range(2)]
    a, b = ({k: v for k, v in r.items() if k not in TIMING_COLUMNS} for r in rows)
    assert a == b
    assert a["method"] == "vdn-shield" and a["interventions"] > 0

