"""Sensing errors: the Percept carries the noisy estimate and the believed detections, the
truth stays with the simulation, and the empirical rates lie in their binomial intervals."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml
from scipy.stats import binomtest

from toolkit.inform import make_batch_percept, make_percept
from toolkit.scenario import scenario_from_dict
from toolkit.sim.control import CommandLevel, Commands
from toolkit.sim.simulation import BatchSimulation, Simulation

PAPER = Path(__file__).resolve().parents[2] / "scenarios" / "paper.yaml"


def _paper(sensing: dict) -> object:
    data = yaml.safe_load(PAPER.read_text())
    data["disturbances"] = {"sensing": sensing}
    data["uavs"]["start_jitter"] = 0.0
    return scenario_from_dict(data, "test")


def _in_binomial_interval(k: int, n: int, p: float) -> bool:
    ci = binomtest(k, n, p).proportion_ci(0.999)
    return ci.low <= p <= ci.high


def _over_target(sim: BatchSimulation) -> Commands:
    """UAV 0 of every copy holds 5 m above target 0; the others hold far from every target."""
    target = sim.target_pos[0, 0]
    values = np.array([[target[0], target[1], 5.0, 0.0], [3.0, 3.0, 3.0, 0.0],
                       [6.0, 3.0, 3.0, 0.0]])
    B = sim.n_copies
    return Commands(np.full((B, 3), int(CommandLevel.POSITION)), np.tile(values, (B, 1, 1)))


def _in_view_counts(sensing: dict, copies: int = 10, steps: int = 60) -> tuple[int, int]:
    """(reported sightings, sightings the exact camera makes) of UAV 0 over target 0."""
    counts = []
    for cfg in (sensing, {}):
        sim = BatchSimulation(_paper(cfg), list(range(copies)))
        for k in range(copies):
            sim.place_uav(k, 0, (*sim.target_pos[k, 0, :2], 5.0))
        cmd = _over_target(sim)
        seen = 0
        for _ in range(steps):
            sim.step(cmd)
            seen += int(sim.in_view[:, 0, 0].sum())
        counts.append(seen)
    return counts[0], counts[1]


def test_the_camera_reports_a_target_in_view_with_its_probability() -> None:
    """Sightings are counted at decision ends; the exact camera's count gives the trials (the
    flight is the same: sensing errors do not touch the physics)."""
    p = 0.6
    reported, trials = _in_view_counts({"detection_probability": p})
    assert trials > 400
    assert _in_binomial_interval(reported, trials, p)
    assert not _in_binomial_interval(reported, trials, 0.7)


def test_false_detections_come_at_their_rate_and_the_metrics_ignore_them() -> None:
    rate = 0.3
    sc = _paper({"false_detection_rate": rate})
    copies, steps = 20, 100
    sim = BatchSimulation(sc, list(range(copies)))
    hold = Commands.full((copies, 3), CommandLevel.VELOCITY_ALTITUDE, (0.0, 0.0, 3.0, 0.0))
    for _ in range(steps):
        sim.step(hold)
    periods = steps * sim._sensors_per_decision
    trials = periods * copies * 3
    q = -math.expm1(-rate * sim.sensor_dt)
    fired = int(sim.sensing.false_count.sum())
    assert _in_binomial_interval(fired, trials, q)
    # nothing was in view: the truth has no detection, the team believes some
    assert not sim.detected.any()
    believed = make_batch_percept(sim)
    assert believed.detected.any()
    b, j = np.argwhere(believed.detected)[0]
    assert believed.detect_pos[b, j, 2] == 0.0  # the ground under a UAV, not the target
    assert np.linalg.norm(believed.detect_pos[b, j, :2] - sim.target_pos[b, j, :2]) > 5.0


def test_the_percept_carries_the_noisy_estimate_and_the_truth_flies_on() -> None:
    sensing = {"position_std": 0.3, "velocity_std": 0.2, "attitude_std_deg": 2.0}
    noisy = Simulation(_paper(sensing), seed=4, log=False)
    exact = Simulation(_paper({}), seed=4, log=False)
    cmd = Commands.full(3, CommandLevel.VELOCITY_ALTITUDE, (2.0, 1.0, 4.0, 0.0))
    errs: dict[str, list[np.ndarray]] = {"pos": [], "vel": [], "euler": []}
    for _ in range(150):
        noisy.step(cmd)
        exact.step(cmd)
        seen, true = make_percept(noisy), make_percept(exact)
        for key in errs:
            errs[key].append(getattr(seen, key) - getattr(true, key))
    np.testing.assert_array_equal(noisy.pos, exact.pos)  # the physics is untouched
    # 150 steps x 3 UAVs x 3 axes = 1350 samples: the sample std is within 10 % (5 sigma)
    assert np.std(errs["pos"]) == pytest.approx(0.3, rel=0.1)
    assert np.std(errs["vel"]) == pytest.approx(0.2, rel=0.1)
    euler = np.array(errs["euler"])
    euler[..., 2] = (euler[..., 2] + np.pi) % (2 * np.pi) - np.pi
    assert np.degrees(np.std(euler)) == pytest.approx(2.0, rel=0.1)


def test_range_beams_drop_out_at_their_rate() -> None:
    dropout = 0.2
    sc = _paper({"range_dropout": dropout})
    exact = BatchSimulation(_paper({}), list(range(8)))
    sim = BatchSimulation(sc, list(range(8)))
    hold = Commands.full((8, 3), CommandLevel.VELOCITY_ALTITUDE, (0.0, 0.0, 3.0, 0.0))
    hits = dropped = 0
    for _ in range(40):
        sim.step(hold)
        exact.step(hold)
        near = exact.ranges < sim.max_range  # a beam that meets something
        hits += int(near.sum())
        dropped += int((sim.ranges[near] == sim.max_range).sum())
    assert hits > 500
    assert _in_binomial_interval(dropped, hits, dropout)
