"""The target belief: Bayes updates against hand-computed posteriors, priors, propagation."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from baselines.belief import (
    BeliefConfig,
    GridBelief,
    ParticleBelief,
    TeamBelief,
    gaussian_prior,
)
from toolkit.sim.sensors import GridSpec

GRID3 = GridSpec(np.zeros(2), 1.0, (3, 3))


def test_no_detection_update_matches_hand_computed_posterior_on_3x3() -> None:
    # uniform prior 1/9; the centre cell searched with probability 0.8 and nothing seen:
    # P(centre | miss) = (1/9)(0.2) / (1 - 0.8/9) = 0.2/8.2, every other cell 1/8.2
    b = GridBelief(np.full((3, 3), 1.0 / 9.0))
    search = np.zeros((3, 3))
    search[1, 1] = 0.8
    hit = b.observe(search)
    assert hit == pytest.approx(0.8 / 9.0, rel=1e-12)
    expected = np.full((3, 3), 1.0 / 8.2)
    expected[1, 1] = 0.2 / 8.2
    np.testing.assert_allclose(b.grid(), expected, rtol=1e-12)


def test_two_looks_compound_and_a_sure_look_empties_its_cells() -> None:
    # prior (0.5, 0.3, 0.2) on the first row; look at cell (0,0) with g = 0.5, then again:
    # after one: (0.25, 0.3, 0.2)/0.75; after two: (0.125, 0.3, 0.2)/0.625
    prior = np.zeros((3, 3))
    prior[0] = [0.5, 0.3, 0.2]
    b = GridBelief(prior)
    search = np.zeros((3, 3))
    search[0, 0] = 0.5
    b.observe(search)
    b.observe(search)
    np.testing.assert_allclose(b.grid()[0], np.array([0.125, 0.3, 0.2]) / 0.625, rtol=1e-12)
    sure = np.zeros((3, 3))
    sure[0, 1] = 1.0
    b.observe(sure)
    assert b.grid()[0, 1] == 0.0
    np.testing.assert_allclose(b.grid()[0], np.array([0.125, 0.0, 0.2]) / 0.325, rtol=1e-12)


def test_sighting_collapses_all_or_its_posterior_weight() -> None:
    b = GridBelief(np.full((3, 3), 1.0 / 9.0))
    b.collapse((2, 0), 0.75)
    assert b.grid()[2, 0] == pytest.approx(0.25 / 9.0 + 0.75)
    assert b.grid().sum() == pytest.approx(1.0)
    b.collapse((0, 2))
    assert b.grid()[0, 2] == 1.0 and b.grid().sum() == 1.0


def test_gaussian_prior_integrates_cells_and_skips_obstacles() -> None:
    free = np.ones((3, 3), dtype=bool)
    p = gaussian_prior(GRID3, free, np.array([1.5, 1.5, 0.0]), 1.0)
    # per axis: Phi(0.5) - Phi(-0.5) for the middle cell, the rest split evenly
    mid = math.erf(0.5 / math.sqrt(2.0))
    side = 0.5 * (1.0 - mid) - 0.5 * (1.0 - math.erf(1.5 / math.sqrt(2.0)))
    axis = np.array([side, mid, side]) / (2 * side + mid)
    np.testing.assert_allclose(p, np.outer(axis, axis), rtol=1e-12)
    free[1, 1] = False
    q = gaussian_prior(GRID3, free, np.array([1.5, 1.5, 0.0]), 1.0)
    assert q[1, 1] == 0.0 and q.sum() == pytest.approx(1.0)
    exact = gaussian_prior(GRID3, np.ones((3, 3), bool), np.array([0.2, 2.7, 0.0]), 0.0)
    assert exact[0, 2] == 1.0


def _particles(free: np.ndarray, grid: GridSpec, speed: float, seed: int = 0) -> ParticleBelief:
    prior = np.zeros(grid.shape)
    prior[grid.shape[0] // 2, grid.shape[1] // 2] = 1.0
    cfg = BeliefConfig(particles=3000, turn_rate=0.5)
    return ParticleBelief(grid, free, prior, speed, cfg, np.random.default_rng(seed))


def test_propagation_conserves_mass_and_respects_the_speed_bound() -> None:
    grid = GridSpec(np.zeros(2), 0.5, (40, 40))
    free = np.ones(grid.shape, dtype=bool)
    free[25:28, 5:35] = False  # a wall the mass must not enter
    b = _particles(free, grid, speed=1.5)
    start = b.pos.copy()
    rng = np.random.default_rng(1)
    look = np.zeros(grid.shape)
    look[18:22, 18:22] = 0.9  # searching the centre pushes mass outwards
    for _ in range(40):  # 4 s
        b.propagate(0.1, rng)
        b.observe(look)
        m = b.grid()
        assert m.sum() == pytest.approx(1.0, abs=1e-12)
        assert m[~free].sum() == 0.0
    # without resampling-free bookkeeping we check the bound on the cloud: every particle
    # lies within max_speed · t of the prior's cell (plus the cell's diagonal)
    reach = 1.5 * 4.0 + math.sqrt(2.0) * grid.cell
    centre = grid.origin + (np.array([20, 20]) + 0.5) * grid.cell
    assert np.linalg.norm(b.pos - centre, axis=1).max() <= reach + 1e-9
    assert np.linalg.norm(start - centre, axis=1).max() <= math.sqrt(0.5) * grid.cell
    # and the mass did spread out to near the bound
    assert np.linalg.norm(b.pos - centre, axis=1).max() > 0.8 * 1.5 * 4.0


def test_team_belief_reads_only_briefing_and_percepts() -> None:
    from toolkit.inform import make_briefing, make_percept
    from toolkit.scenario import load_scenario
    from toolkit.sim.simulation import Simulation

    uncertain = Path(__file__).resolve().parents[2] / "scenarios" / "uncertain_reports.yaml"
    sim = Simulation(load_scenario(uncertain), seed=0, log=False)
    brief = make_briefing(sim)
    team = TeamBelief(brief)
    before = team.maps()
    np.testing.assert_allclose(before.sum(axis=(1, 2)), 1.0)
    # hover one UAV at 5 m, 3 m from target 0's report (sigma 5 m): its footprint loses mass
    report = np.array(brief.reports[0])
    sim.place_uav(0, [report[0] + 3.0, report[1], 5.0])
    percept = make_percept(sim)
    looked = team.looked(percept)
    assert looked.any()
    team.update(percept)
    after = team.maps()
    assert (after[0][looked] < before[0][looked]).all()
    np.testing.assert_allclose(after.sum(axis=(1, 2)), 1.0)


def test_a_sighting_under_declared_false_detections_is_weighed_by_bayes() -> None:
    from toolkit.inform import make_briefing
    from toolkit.scenario import load_scenario
    from toolkit.sim.simulation import Simulation

    noisy = Path(__file__).resolve().parents[2] / "scenarios" / "robustness" / "paper_noisy.yaml"
    brief = make_briefing(Simulation(load_scenario(noisy), seed=0, log=False))
    assert (brief.detection_probability, brief.false_detection_rate) == (0.5, 0.02)
    team = TeamBelief(brief)
    g = 0.5 * team.cfg.footprint_confidence
    # a false report naming a given target in one step: 1 - exp(-rate · N · dt / M)
    f = 1.0 - math.exp(-0.02 * brief.n_uavs * brief.decision_dt / brief.n_targets)
    for p in (0.0, 0.01, 0.3):
        assert team.sighting_weight(p) == pytest.approx(g * p / (g * p + f), rel=1e-12)
    assert team.sighting_weight(0.3) > 0.9 > team.sighting_weight(0.001)


def test_a_look_marks_exactly_the_belief_cells_inside_the_footprint() -> None:
    from toolkit.inform import make_briefing, make_percept
    from toolkit.scenario import load_scenario
    from toolkit.sim.simulation import Simulation

    uncertain = Path(__file__).resolve().parents[2] / "scenarios" / "uncertain_reports.yaml"
    sim = Simulation(load_scenario(uncertain), seed=0, log=False)
    team = TeamBelief(make_briefing(sim), BeliefConfig(subdivision=4))
    assert team.spec.cell == pytest.approx(0.125) and team.spec.shape == (320, 320)
    # level at 9 m, yaw 0: the ground square of half-width 9·tan(4°) = 0.629 m
    x0, y0, h = 10.06, 20.31, 9.0
    sim.place_uav(0, [x0, y0, h])
    half = h * math.tan(math.radians(4.0))
    c = team.spec.centres()
    inside = (np.abs(c[..., 0] - x0) <= half) & (np.abs(c[..., 1] - y0) <= half)
    looked = team.looked(make_percept(sim))
    far = np.hypot(c[..., 0] - x0, c[..., 1] - y0) > 3.0  # the other UAVs, on the ground
    np.testing.assert_array_equal(looked & ~far, inside)
    # x 9.43-10.69 and y 19.68-20.94 hold 11 centres each (0.0625 + 0.125·k): the seen area is
    # the footprint's 1.58 m² to within a cell along its rim
    assert int(inside.sum()) == 121
    assert abs(inside.sum() * 0.125**2 - (2 * half) ** 2) < 4 * 2 * half * 0.125


def test_the_belief_stream_changes_the_particles_draws_and_nothing_else() -> None:
    from toolkit.inform import make_briefing
    from toolkit.scenario import load_scenario
    from toolkit.sim.simulation import Simulation

    bounded = Path(__file__).resolve().parents[2] / "scenarios" / "moving_targets_bounded.yaml"
    brief = make_briefing(Simulation(load_scenario(bounded), seed=3, log=False))
    default = TeamBelief(brief, seed=3)
    same = TeamBelief(brief, BeliefConfig(stream=26), seed=3)
    other = TeamBelief(brief, BeliefConfig(stream=27), seed=3)
    assert all(isinstance(b, ParticleBelief) for b in default.targets)
    for a, b, c in zip(default.targets, same.targets, other.targets, strict=True):
        assert isinstance(a, ParticleBelief) and isinstance(b, ParticleBelief)
        assert isinstance(c, ParticleBelief)
        np.testing.assert_array_equal(a.pos, b.pos)  # the default is stream 26
        np.testing.assert_array_equal(a.vel, b.vel)
        assert not np.array_equal(a.pos, c.pos)  # another stream: other draws ...
    # ... of the same prior: the clouds' means agree to their sampling error (sigma 1 m)
    for a, c in zip(default.targets, other.targets, strict=True):
        assert isinstance(a, ParticleBelief) and isinstance(c, ParticleBelief)
        assert np.linalg.norm(a.pos.mean(axis=0) - c.pos.mean(axis=0)) < 0.15
