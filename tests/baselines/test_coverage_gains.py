"""Search patterns cover what they claim; gain and cost matrices follow their definitions."""

from __future__ import annotations

import math

import numpy as np
import pytest

from baselines.coverage import (
    SearchConfig,
    detection_probability,
    expanding_square,
    lane_spacing,
    sweep_lanes,
)
from baselines.gains import GainInputs, compute_gains, hover_power, strip_cells
from baselines.paths import PlannerConfig, PlanningSpace
from toolkit.sim.quadrotor import airsim_generic, rotor_power
from toolkit.sim.sensors import GridSpec
from toolkit.sim.world import World

BOUNDS = np.array([[0.0, 20.0], [0.0, 20.0], [0.0, 10.0]])


def polyline_distance(points: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Horizontal distance from each query (Q,2) to the polyline."""
    best = np.full(len(q), np.inf)
    for a, b in zip(points[:-1, :2], points[1:, :2], strict=True):
        ab = b - a
        t = np.clip(((q - a) @ ab) / max(float(ab @ ab), 1e-12), 0.0, 1.0)
        best = np.minimum(best, np.linalg.norm(q - (a + t[:, None] * ab), axis=1))
    return best


def test_expanding_square_covers_the_disc() -> None:
    centre = np.array([10.0, 10.0, 5.0])
    footprint, radius = 0.7, 2.5
    spacing = lane_spacing(footprint, SearchConfig())
    pts = expanding_square(centre, spacing, radius, rotation=0.7)
    assert np.allclose(pts[0], centre)
    rng = np.random.default_rng(0)
    r = radius * np.sqrt(rng.random(4000))
    a = 2 * np.pi * rng.random(4000)
    q = centre[:2] + np.column_stack([r * np.cos(a), r * np.sin(a)])
    # the worst point (between a ring's corner and the next ring) is 0.586 spacings from a
    # leg, so with the default overlap every point of the disc is inside some footprint
    d = polyline_distance(pts, q)
    assert d.max() <= (math.sqrt(2) - 1) / (2 - math.sqrt(2)) * spacing + 1e-9
    assert d.max() <= footprint / 2
    # legs turn by 90 degrees each time
    legs = np.diff(pts[:, :2], axis=0)
    dots = np.einsum("ij,ij->i", legs[:-1], legs[1:])
    assert np.allclose(dots, 0.0, atol=1e-9)


def test_sweep_lanes_cover_free_space_around_an_obstacle() -> None:
    world = World.from_arrays(BOUNDS, np.array([[10.0, 10.0, 5.0, 2.0, 2.0, 5.0, 0.0, 0.0]]))
    cfg = PlannerConfig()
    space = PlanningSpace.build(world, 0.3, 5.0, cfg)
    search = SearchConfig()
    spacing = lane_spacing(0.7, search)
    strips = [sweep_lanes(space, spacing, 2, k, search) for k in range(2)]
    for lanes in strips:
        assert all(space.point_valid(p) for p in lanes)
        # waypoints come in lane pairs; each lane is straight along y and free
        for p, q in zip(lanes[0::2], lanes[1::2], strict=True):
            assert p[0] == pytest.approx(q[0])
            assert space.segment_valid(p, q)
    # free points (2 spacings from obstacles and walls) are within half a spacing of a lane
    rng = np.random.default_rng(1)
    q = rng.uniform(1.0, 19.0, (3000, 2))
    free = np.array(
        [
            space.point_valid(np.array([x, y, 5.0])) and (abs(x - 10) > 3.3 or abs(y - 10) > 3.3)
            for x, y in q
        ]
    )
    q = q[free]
    lane_pts = np.vstack(strips)
    d = np.full(len(q), np.inf)
    for p, r in zip(lane_pts[0::2], lane_pts[1::2], strict=True):
        d = np.minimum(d, polyline_distance(np.array([p, r]), q))
    assert d.max() <= spacing / 2 + 1e-6


def test_detection_probability_matches_monte_carlo() -> None:
    rng = np.random.default_rng(2)
    sigma, radius = 1.3, 2.0
    err = rng.normal(0.0, sigma, (200_000, 2))
    mc = np.mean(np.linalg.norm(err, axis=1) <= radius)
    assert detection_probability(radius, sigma) == pytest.approx(mc, abs=0.005)
    assert detection_probability(0.1, 0.0) == 1.0


def test_strip_cells_equals_brute_force() -> None:
    grid = GridSpec.from_bounds(BOUNDS, 0.5)
    pts = np.array([[1.0, 1.0, 5.0], [15.0, 6.0, 5.0], [12.0, 18.0, 5.0]])
    width = 1.3
    mask = strip_cells(pts, width, grid)
    centres = grid.centres().reshape(-1, 2)
    brute = (polyline_distance(pts, centres) <= width / 2).reshape(grid.shape)
    np.testing.assert_array_equal(mask, brute)


def test_gain_and_cost_matrices() -> None:
    # one wall between the west start and the east report; a second report is unreachable
    boxes = np.array(
        [
            [10.0, 8.0, 5.0, 0.5, 8.0, 5.0, 0.0, 0.0],
            # a closed box of walls around (17, 17)
            [17.0, 19.0, 5.0, 2.5, 0.3, 5.0, 0.0, 0.0],
            [17.0, 15.0, 5.0, 2.5, 0.3, 5.0, 0.0, 0.0],
            [14.8, 17.0, 5.0, 0.3, 2.3, 5.0, 0.0, 0.0],
            [19.2, 17.0, 5.0, 0.3, 2.3, 5.0, 0.0, 0.0],
        ]
    )
    world = World.from_arrays(BOUNDS, boxes)
    planner = PlannerConfig(check_budget=400, retries=0)
    space = PlanningSpace.build(world, 0.3, 5.0, planner)
    grid = GridSpec.from_bounds(BOUNDS, 0.5)
    params = airsim_generic()
    inputs = GainInputs(
        starts=np.array([[2.0, 4.0, 0.0], [2.0, 6.0, 0.0]]),
        reports=np.array([[18.0, 4.0, 0.0], [17.0, 17.0, 0.0]]),
        sigmas=np.array([1.0, 0.0]),
        altitudes=np.array([5.0, 5.0]),
        cruise_speed=5.0,
        search_speed=2.5,
        footprints=np.array([0.7, 0.7]),
        time_left=40.0,
        grid=grid,
        covered=np.zeros(grid.shape, bool),
    )
    gc = compute_gains(inputs, lambda i, j: space, params, planner, SearchConfig(), seed=3)
    assert np.all(np.isinf(gc.length[:, 1]))  # enclosed report: forbidden pair
    for i in range(2):
        path = gc.paths[(i, 0)]
        # out-and-back = 2 × (climb + planned length); the wall makes it longer than straight
        assert gc.length[i, 0] == pytest.approx(2 * (5.0 + path.length))
        assert path.length > 16.0
    assert gc.energy[0, 0] == pytest.approx(hover_power(params) * gc.length[0, 0] / 5.0)
    assert hover_power(params) == pytest.approx(4 * rotor_power(params.hover_input, params))
    # enough time: the search radius is 2.5 sigma → E_U = 1 − exp(−2.5²/2)
    assert gc.e_u[0, 0] == pytest.approx(1 - math.exp(-(2.5**2) / 2), rel=1e-9)
    # area gain: the route's new footprint cells as a fraction of the grid
    cells = strip_cells(gc.paths[(0, 0)].points, 0.7, grid)
    assert gc.e_s[0, 0] == pytest.approx(cells.sum() / cells.size)
    assert gc.e_s[0, 0] > 0.0
    np.testing.assert_allclose(gc.gain, gc.e_u + gc.e_s)


def _budget_case() -> tuple[GainInputs, PlanningSpace, PlannerConfig]:
    """Two UAVs west of a wall; reports east of it (a route must go round) and north of the
    wall's end (a free straight segment from either start)."""
    world = World.from_arrays(BOUNDS, np.array([[10.0, 8.0, 5.0, 0.5, 8.0, 5.0, 0.0, 0.0]]))
    planner = PlannerConfig(check_budget=400, retries=0)
    space = PlanningSpace.build(world, 0.3, 5.0, planner)
    grid = GridSpec.from_bounds(BOUNDS, 0.5)
    inputs = GainInputs(
        starts=np.array([[2.0, 4.0, 0.0], [2.0, 6.0, 0.0]]),
        reports=np.array([[18.0, 4.0, 0.0], [18.0, 6.0, 0.0], [4.0, 18.0, 0.0]]),
        sigmas=np.array([1.0, 1.0, 1.0]), altitudes=np.array([5.0, 5.0]),
        cruise_speed=5.0, search_speed=2.5, footprints=np.array([0.7, 0.7]),
        time_left=40.0, grid=grid, covered=np.zeros(grid.shape, bool),
    )
    return inputs, space, planner


@pytest.mark.parametrize("budget", [0, 1])
def test_pairs_past_the_check_budget_are_priced_on_their_straight_segment(budget: int) -> None:
    from baselines.paths import PlanningTally

    inputs, space, planner = _budget_case()
    params = airsim_generic()
    full = compute_gains(inputs, lambda i, j: space, params, planner, SearchConfig(), seed=3)
    assert full.estimated is None and len(full.paths) == 6
    tally = PlanningTally()
    cut = compute_gains(inputs, lambda i, j: space, params, planner, SearchConfig(), seed=3,
                        tally=tally, check_budget=budget)
    # budget 0: no OMPL query at all; budget 1: the first pair (0, 0) crosses it and finishes
    planned = {(0, 0)} if budget else set()
    assert (tally.checks > 0) == bool(budget)
    blocked = {(i, j) for i in range(2) for j in range(2)}
    assert {(i, j) for i, j in zip(*np.nonzero(cut.estimated), strict=True)} == blocked - planned
    assert set(cut.paths) == planned | {(0, 2), (1, 2)}  # free straight segments: planned
    for i, j in np.ndindex(2, 3):
        if cut.estimated[i, j]:
            straight = np.linalg.norm(inputs.reports[j, :2] - inputs.starts[i, :2])
            assert cut.length[i, j] == pytest.approx(2 * (5.0 + straight))
            assert cut.length[i, j] < full.length[i, j]  # a lower bound on the route
        else:  # what was planned is what the unbudgeted call planned
            assert cut.length[i, j] == full.length[i, j]
            assert cut.gain[i, j] == full.gain[i, j]
            np.testing.assert_array_equal(cut.paths[(i, j)].points, full.paths[(i, j)].points)
