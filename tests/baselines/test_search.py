"""Search strategies: the belief search's leg choice against analytic optima, legs stay free."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from baselines.lanes import best_leg
from baselines.pipeline import ClassicalPipeline
from baselines.search import BeliefSearch, BeliefSearchConfig, ExpandingSquare
from toolkit.inform import make_briefing
from toolkit.scenario import load_scenario
from toolkit.sim.sensors import GridSpec
from toolkit.sim.simulation import Simulation

SCENARIOS = Path(__file__).resolve().parents[2] / "scenarios"


@pytest.mark.parametrize(
    ("start", "expected"),
    [
        # on the light cell: 0.3/(0/0.5 + 1) = 0.30 beats 0.7/(1/0.5 + 1) = 0.23
        (np.array([0.5, 0.5]), 0),
        # midway: 0.3/(0.5/0.5 + 1) = 0.15 loses to 0.7/(0.5/0.5 + 1) = 0.35
        (np.array([0.5, 1.0]), 1),
    ],
)
def test_two_cell_toy_picks_the_most_value_per_second(start: np.ndarray, expected: int) -> None:
    # two 1 m cells (x 0-1; y 0-1 and 1-2), single-cell legs, transit 0.5 m/s, 1 s per leg
    grid = GridSpec(np.zeros(2), 1.0, (1, 2))
    mass = np.array([[0.3, 0.7]])
    free = np.ones((1, 2), dtype=bool)
    cfg = BeliefSearchConfig(min_leg=1.0, max_leg=1.0, stride=1, turn_time=1.0)
    legs = best_leg(mass, free, grid.centres(), 1.0, 1.0, start, 0.5, 5.0, 1.0, cfg)
    score, first, last = legs[0]
    cell = grid.centres()[0, expected]
    np.testing.assert_allclose(first, cell)
    np.testing.assert_allclose(last, cell)
    dist = np.linalg.norm(cell - start)
    assert score == pytest.approx(mass[0, expected] / (dist / 0.5 + 1.0))
    other = 1 - expected
    rival = mass[0, other] / (np.linalg.norm(grid.centres()[0, other] - start) / 0.5 + 1.0)
    assert score > rival


def test_a_leg_over_more_mass_wins_when_it_pays_for_its_length() -> None:
    # a 1 x 5 lane: all mass in the far end's two cells; the best leg covers exactly those
    grid = GridSpec(np.zeros(2), 1.0, (1, 5))
    mass = np.array([[0.0, 0.0, 0.0, 0.5, 0.5]])
    cfg = BeliefSearchConfig(min_leg=1.0, max_leg=5.0, stride=1, turn_time=1.0)
    legs = best_leg(mass, np.ones((1, 5), bool), grid.centres(), 1.0, 1.0,
                    np.array([0.5, 6.0]), 5.0, 5.0, 1.0, cfg)
    _, first, last = legs[0]
    np.testing.assert_allclose(first, [0.5, 4.5])  # enters at the near end
    np.testing.assert_allclose(last, [0.5, 3.5])


def _pipeline(name: str, strategy: str = "belief", seed: int = 0
              ) -> tuple[ClassicalPipeline, Simulation]:
    sim = Simulation(load_scenario(SCENARIOS / name), seed=seed, log=False)
    pipe = ClassicalPipeline(search_strategy=strategy)
    pipe.reset(make_briefing(sim), seed)
    return pipe, sim


def test_no_search_leg_enters_an_obstacle_or_leaves_the_arena() -> None:
    pipe, _ = _pipeline("urban.yaml")
    search = pipe.search
    assert isinstance(search, BeliefSearch)
    b = pipe.brief
    world = b.world
    rng = np.random.default_rng(3)
    radius = float(b.params.collision_radius)
    for trial in range(6):
        # mass everywhere, most of it on and around the buildings and at the walls
        maps = rng.random((b.n_targets, *search.belief.spec.shape)) ** 8
        maps /= maps.sum(axis=(1, 2), keepdims=True)
        search._maps = maps
        i = trial % b.n_uavs
        search.start(i)
        _assert_leg_clear(pipe.tasks[i], world, radius)


def test_auto_strategy_follows_the_briefing() -> None:
    assert isinstance(_pipeline("paper.yaml", "auto")[0].search, ExpandingSquare)
    assert isinstance(_pipeline("moving_targets.yaml", "auto")[0].search, ExpandingSquare)
    assert isinstance(_pipeline("uncertain_reports.yaml", "auto")[0].search, BeliefSearch)
    assert isinstance(_pipeline("moving_targets_bounded.yaml", "auto")[0].search, BeliefSearch)


def test_teammates_do_not_plan_on_the_same_mass() -> None:
    pipe, _ = _pipeline("uncertain_reports.yaml")
    search = pipe.search
    assert isinstance(search, BeliefSearch)
    team = [i for i, t in enumerate(pipe.tasks) if t.target == pipe.tasks[0].target]
    assert len(team) == 2  # the depot's quorum
    a, b = (search.claims[i] for i in team)
    assert a is not None and b is not None
    assert not (a & b).any()


def test_belief_snapshots_are_kept_and_drawn(tmp_path: Path) -> None:
    from toolkit.eval.figures import show_belief
    from toolkit.inform import make_percept

    scenario = load_scenario(SCENARIOS / "uncertain_reports.yaml")
    sim = Simulation(scenario, seed=0, log=True)
    pipe = ClassicalPipeline(search_strategy="belief", belief_snapshot_period=1.0)
    pipe.reset(make_briefing(sim), 0)
    for _ in range(25):
        sim.step(pipe.act(make_percept(sim)))
    kept = pipe.belief_snapshots()
    assert [round(t, 6) for t, _ in kept] == [0.0, 1.0, 2.0]
    for _, maps in kept:
        assert maps.shape == (scenario.n_targets, *pipe.search.belief.spec.shape)
        np.testing.assert_allclose(maps.sum(axis=(1, 2)), 1.0, rtol=1e-5)
    out = show_belief(sim.log, kept, tmp_path / "strip.png")
    assert out.stat().st_size > 10_000
    assert ClassicalPipeline(search_strategy="square").belief_snapshots() == []


def test_a_freed_uav_prefers_a_moving_target_nobody_searches() -> None:
    pipe, _ = _pipeline("moving_targets_bounded.yaml")
    search = pipe.search
    assert isinstance(search, BeliefSearch)
    # the quorum sends two UAVs to the convoy (0) and one to the car (1): the patrol (2)
    # is nobody's, so the car's UAV, once the car is found, goes there, not to the convoy
    assert sorted(t.target for t in pipe.tasks) == [0, 0, 1]
    car_uav = next(i for i, t in enumerate(pipe.tasks) if t.target == 1)
    np.testing.assert_array_equal(search.preferred(car_uav, np.array([0, 2])), [2])
    # static targets keep every open target as a choice
    static, _ = _pipeline("uncertain_reports.yaml")
    np.testing.assert_array_equal(static.search.preferred(0, np.array([1, 2])), [1, 2])


def test_a_report_clipped_into_the_corner_is_searched_around_its_mass() -> None:
    # seed 9 draws the bike's report (sigma 8 m) beyond the arena's corner: clipped to (0, 40)
    pipe, _ = _pipeline("uncertain_reports.yaml", seed=9)
    brief = pipe.brief
    bike = 2
    np.testing.assert_allclose(np.asarray(brief.reports[bike])[:2], [0.0, 40.0])
    assert not pipe.unreachable.any()
    # the prior's centre of mass: a normal truncated at its mean has its mean σ·√(2/π) inside
    inset = 8.0 * math.sqrt(2.0 / math.pi)
    np.testing.assert_allclose(pipe.search.centres()[bike], [inset, 40.0 - inset], atol=0.02)


def test_the_uavs_climb_towards_their_first_legs() -> None:
    pipe, _ = _pipeline("uncertain_reports.yaml")
    slope = pipe.cfg.belief_search.climb_slope
    for task in pipe.tasks:
        p, _, _ = task.ref.sample(np.linspace(0.0, task.ref.duration, 600))
        alt = p[:, 2].max()
        climbing = p[:, 2] < alt - 0.3
        run = np.linalg.norm(p[:, :2] - p[0, :2], axis=1)
        # on the way up the UAV already flies towards its leg: at the slope, from where it
        # leaves the take-off point (corners are rounded by up to 0.3 m)
        assert run[climbing][-1] > 1.0
        moving = climbing & (run > 0.3)
        lift = p[moving, 2][0] - p[0, 2]
        assert (p[moving, 2] - p[0, 2] <= lift + slope * run[moving] + 0.3).all()


def test_a_leg_that_turns_back_first_brakes_along_the_uav_s_velocity() -> None:
    from toolkit.inform import make_percept

    pipe, sim = _pipeline("moving_targets_bounded.yaml")
    search = pipe.search
    assert isinstance(search, BeliefSearch)
    # UAV 0 at 9 m flying east at 4 m/s; a leg due west: stop 4²/(2·4) = 2 m east first
    sim.place_uav(0, [20.0, 20.0, 9.0], velocity=[4.0, 0.0, 0.0])
    pipe.percept = make_percept(sim)
    space = pipe._space(9.0, 0)
    me = np.array([20.0, 20.0, 9.0])
    back = search._braked(0, space, me, np.array([[10.0, 20.0, 9.0]]), 4.0)
    np.testing.assert_allclose(back, [[22.0, 20.0, 9.0], [10.0, 20.0, 9.0]], atol=1e-9)
    # a leg ahead (or to the side) is flown as it is
    ahead = np.array([[20.0, 30.0, 9.0]])
    np.testing.assert_array_equal(search._braked(0, space, me, ahead, 4.0), ahead)


def test_no_moving_target_leg_enters_an_obstacle_or_leaves_the_arena() -> None:
    pipe, _ = _pipeline("moving_targets_bounded.yaml")
    search = pipe.search
    assert isinstance(search, BeliefSearch) and search.belief.moving.all()
    b = pipe.brief
    world = b.world
    radius = float(b.params.collision_radius)
    rng = np.random.default_rng(5)
    lo, hi = np.asarray(b.bounds)[:2, 0], np.asarray(b.bounds)[:2, 1]
    flown = 0
    for trial in range(6):
        i = trial % b.n_uavs
        cloud = search.belief.targets[pipe.tasks[i].target]
        # particles on the box and the cylinder and out at the walls, driving at random
        centres = np.array([[31.0, 30.0], [14.0, 14.0], [0.5, 20.0], [39.5, 39.5]])
        pick = centres[rng.integers(0, len(centres), len(cloud.w))]
        cloud.pos = np.clip(pick + rng.normal(0.0, 1.5, (len(cloud.w), 2)), lo, hi)
        cloud.vel = rng.normal(0.0, 1.0, (len(cloud.w), 2))
        search.start(i)
        _assert_leg_clear(pipe.tasks[i], world, radius)
        flown += search.heading_legs[i] is not None
    assert flown >= 4  # the legs on the particles in motion, not the sweep, were checked


def _assert_leg_clear(task, world, radius: float) -> None:
    """The task's search reference stays inside the arena and clear of every obstacle."""
    ref = task.ref
    assert ref is not None and task.phase in ("search", "sweep")
    pts, _, _ = ref.sample(np.linspace(0.0, ref.duration, 400))
    assert world.inside_bounds(pts).all()
    assert (world.distance(pts) > radius).all()
