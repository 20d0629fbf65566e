"""Simulation: determinism, batching, losses, detection, exposure and the episode log."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from toolkit.inform import make_briefing, make_percept
from toolkit.scenario import load_scenario, scenario_from_dict
from toolkit.scripted import ScriptedSweep
from toolkit.sim.control import CommandLevel, Commands
from toolkit.sim.log import SERIES, EpisodeLog, LogError
from toolkit.sim.simulation import BatchSimulation, Simulation

ROOT = Path(__file__).resolve().parents[2]
PAPER = ROOT / "scenarios" / "paper.yaml"


def _hold(sim: Simulation, altitude: float = 5.0) -> Commands:
    """Hold each UAV's horizontal position at ``altitude``."""
    values = np.zeros((sim.n_uavs, 4))
    values[:, :2] = sim.pos[:, :2]
    values[:, 2] = altitude
    values[:, 3] = np.nan
    return Commands(np.full(sim.n_uavs, int(CommandLevel.POSITION)), values)


def _scenario(**changes: object) -> object:
    """The paper scenario with top-level sections replaced (dict merge one level deep)."""
    import yaml

    data = yaml.safe_load(PAPER.read_text())
    for key, value in changes.items():
        if isinstance(value, dict) and isinstance(data.get(key), dict):
            data[key] = {**data[key], **value}
        else:
            data[key] = value
    return scenario_from_dict(data, "test")


def _fly_sweep(scenario: object, seed: int, steps: int) -> Simulation:
    sim = Simulation(scenario, seed)
    ctrl = ScriptedSweep()
    ctrl.reset(make_briefing(sim), seed)
    for _ in range(steps):
        sim.step(ctrl.act(make_percept(sim)))
    return sim


def test_same_seed_gives_identical_log() -> None:
    scenario = _scenario(uavs={"start_jitter": 0.3})
    a = _fly_sweep(scenario, 7, 60).log
    b = _fly_sweep(scenario, 7, 60).log
    for name in SERIES + ("coverage_bits", "first_seen", "energy_final", "path_length"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)
    c = _fly_sweep(scenario, 8, 60).log
    assert not np.array_equal(a.pos, c.pos), "another seed must jitter the starts differently"


def test_batch_copy_equals_single_simulation() -> None:
    scenario = _scenario(uavs={"start_jitter": 0.3})
    batch = BatchSimulation(scenario, [3, 4])
    singles = [Simulation(scenario, 3, log=False), Simulation(scenario, 4, log=False)]
    values = np.zeros((3, 4))
    values[:, 0] = 4.0
    values[:, 2] = 5.0
    cmd = Commands(np.full(3, int(CommandLevel.VELOCITY_ALTITUDE)), values)
    for _ in range(30):
        batch.step(cmd)
        for s in singles:
            s.step(cmd)
    for b, s in enumerate(singles):
        np.testing.assert_array_equal(batch.pos[b], s.pos)
        np.testing.assert_array_equal(batch.coverage_bits[b], s.coverage_bits)
        np.testing.assert_array_equal(batch.energy[b], s.energy)


def test_takeoff_and_hold_reaches_cruise_altitude() -> None:
    sim = Simulation(load_scenario(PAPER), 0)
    start = sim.pos.copy()
    for _ in range(60):  # 6 s
        sim.step(_hold(sim))
    assert np.all(np.abs(sim.pos[:, 2] - 5.0) < 0.1)
    assert np.all(np.linalg.norm(sim.pos[:, :2] - start[:, :2], axis=1) < 0.2)
    assert sim.alive.all() and not sim.events


def test_uav_flying_into_obstacle_is_lost_and_stays_put() -> None:
    sim = Simulation(load_scenario(PAPER), 0)
    box = sim.world.boxes[0]
    sim.place_uav(0, (box[0] - box[3] - 2.0, box[1], 5.0))
    values = np.zeros((3, 4))
    values[:, 2] = 5.0
    values[0, 0] = 5.0  # straight at the box along +x
    cmd = Commands(np.full(3, int(CommandLevel.VELOCITY_ALTITUDE)), values)
    for _ in range(30):
        sim.step(cmd)
    assert not sim.alive[0] and sim.collided[0]
    assert sim.events[0]["kind"] == "collision" and sim.events[0]["uav"] == 0
    frozen = sim.pos[0].copy()
    sim.step(cmd)
    np.testing.assert_array_equal(sim.pos[0], frozen)
    assert sim.alive[1:].all()


def test_leaving_the_arena_is_out_of_bounds() -> None:
    sim = Simulation(load_scenario(PAPER), 0)
    sim.place_uav(0, (1.0, 20.0, 5.0))
    values = np.zeros((3, 4))
    values[:, 2] = 5.0
    values[0, 0] = -5.0
    cmd = Commands(np.full(3, int(CommandLevel.VELOCITY_ALTITUDE)), values)
    for _ in range(20):
        sim.step(cmd)
    assert sim.out_of_bounds[0] and not sim.collided[0] and not sim.alive[0]
    assert sim.lost_time[0] > 0.0


def test_uav_over_target_detects_it_and_accrues_threat_exposure() -> None:
    sim = Simulation(load_scenario(PAPER), 0)
    target = sim.target_pos[0].copy()
    sim.place_uav(0, (target[0], target[1], 5.0))
    cmd = _hold(sim)
    for _ in range(10):  # 1 s
        sim.step(cmd)
    assert sim.detected[0] and sim.detected_by[0, 0]
    assert sim.detect_time[0] == pytest.approx(sim.sensor_dt)
    assert not sim.detected[1]
    # Hovering over the depot for 1 s inside its 3 m zone: 20 sensor periods of 0.05 s.
    assert sim.threat_exposure[0] == pytest.approx(1.0, abs=1e-9)
    assert sim.threat_exposure[1] == 0.0


def test_log_decimation_energy_and_round_trip(tmp_path: Path) -> None:
    scenario = load_scenario(PAPER)
    sim = Simulation(scenario, 0)
    for _ in range(20):  # 2 s at log_dt 0.05 → 40 samples after the initial one
        sim.step(_hold(sim))
    log = sim.log
    assert log.t.shape == (41,)
    np.testing.assert_allclose(np.diff(log.t), scenario.timing.log_dt)
    np.testing.assert_array_equal(log.energy[-1], log.energy_final)
    assert np.all(np.diff(log.energy, axis=0) > 0), "rotors always draw power in flight"
    path = log.save(tmp_path / "ep.npz")
    again = EpisodeLog.load(path)
    np.testing.assert_array_equal(again.pos, log.pos)
    assert again.target_ids == log.target_ids and again.seed == 0


def test_corrupted_log_gives_a_clear_error(tmp_path: Path) -> None:
    bad = tmp_path / "bad.npz"
    bad.write_bytes(b"not a zip at all")
    with pytest.raises(LogError, match="bad.npz: -: not an episode log"):
        EpisodeLog.load(bad)


def test_without_lose_on_collision_a_contact_counts_once_and_the_uav_flies_on() -> None:
    sim = Simulation(_scenario(env={"lose_on_collision": False}), 0)
    box = sim.world.boxes[0]
    sim.place_uav(0, (box[0] - box[3] - 2.0, box[1], 5.0))
    values = np.zeros((3, 4))
    values[:, 2] = 5.0
    values[0, 0] = 2.0  # slowly into the box and on through it
    cmd = Commands(np.full(3, int(CommandLevel.VELOCITY_ALTITUDE)), values)
    for _ in range(30):
        sim.step(cmd)
    assert sim.alive[0] and sim.collided[0]
    assert [e["kind"] for e in sim.events] == ["collision"]
    assert sim.min_obstacle_distance[0] < 0.0, "it passed inside the box"


def test_reset_copies_restarts_one_copy_on_its_own_clock() -> None:
    """A restarted copy replays the episode of a fresh simulation with its seed, while the
    other copy flies on as if nothing happened; the shared clock is refused once they differ."""
    sc = load_scenario(PAPER)
    batch, alone, other = (BatchSimulation(sc, s) for s in ([1, 2], [9], [2]))
    hold = Commands(np.full(sc.n_uavs, int(CommandLevel.VELOCITY)),
                    np.tile([1.0, 0.5, 0.4, np.nan], (sc.n_uavs, 1)))
    for _ in range(5):
        batch.step(hold)
        other.step(hold)
    assert batch.time == pytest.approx(5 * sc.timing.decision_dt)
    batch.reset_copies([0], [9])
    assert batch.times.tolist() == [0.0, other.time] and batch.step_counts.tolist() == [0, 5]
    with pytest.raises(ValueError, match="per copy"):
        _ = batch.time
    for _ in range(7):
        batch.step(hold)
        alone.step(hold)
        other.step(hold)
    for name in ("pos", "vel", "quat", "ranges", "coverage_bits", "first_seen", "reports",
                 "threat_exposure", "min_obstacle_distance"):
        np.testing.assert_array_equal(getattr(batch, name)[0], getattr(alone, name)[0])
        np.testing.assert_array_equal(getattr(batch, name)[1], getattr(other, name)[0])
    assert batch.step_counts.tolist() == [alone.step_count, other.step_count]
    with pytest.raises(ValueError, match="distinct"):
        batch.reset_copies([1, 1], [3, 4])
