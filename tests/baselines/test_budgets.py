"""Planner budgets are counted in work: a clock that jumps by seconds per call changes no row
of the classical pipeline; the opt-in real-time cap is counted when it fires; a decision's
planning stops at its check budget."""

from __future__ import annotations

import itertools
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from baselines.paths import PlannerConfig, PlanningSpace, PlanningTally, plan_path
from baselines.pipeline import ClassicalPipeline
from toolkit.errors import PlanningError
from toolkit.eval.harness import run_episode
from toolkit.eval.metrics import TIMING_COLUMNS
from toolkit.eval.report import clock_warning
from toolkit.inform import make_briefing, make_percept
from toolkit.scenario import scenario_from_dict
from toolkit.sim.simulation import Simulation
from toolkit.sim.world import World

SCENARIOS = Path(__file__).resolve().parents[2] / "scenarios"
#: Seconds every reading of the patched clocks moves on: any wall-clock cap fires at once.
JUMP_S = 7.0


def jumping_clock(monkeypatch: pytest.MonkeyPatch) -> None:
    """Make ``time.perf_counter``, ``time.monotonic`` and ``time.time`` advance by
    :data:`JUMP_S` per call, as a process that loses the CPU between any two readings."""
    ticks = itertools.count()
    base = time.time()

    def reading() -> float:
        return base + JUMP_S * next(ticks)

    for name in ("perf_counter", "monotonic", "time"):
        monkeypatch.setattr(time, name, reading)


def short_threat_heavy(steps: int = 25) -> object:
    """threat_heavy (walls and threat zones: OMPL plans most routes) cut to ``steps``."""
    data = yaml.safe_load((SCENARIOS / "threat_heavy.yaml").read_text())
    data["timing"]["max_steps"] = steps
    return scenario_from_dict(data)


def scored(row: dict) -> dict:
    """A results row without its wall-clock columns."""
    return {k: v for k, v in row.items() if k not in TIMING_COLUMNS}


def test_jumping_clock_leaves_the_pipeline_rows_identical(
        monkeypatch: pytest.MonkeyPatch) -> None:
    scenario = short_threat_heavy()
    quiet = run_episode(scenario, "classical", 1)
    jumping_clock(monkeypatch)
    jumped = run_episode(scenario, "classical", 1)
    # the episode is bit for bit the same (NaN cells compare equal through pandas)
    pd.testing.assert_frame_equal(pd.DataFrame([scored(quiet.row)]),
                                  pd.DataFrame([scored(jumped.row)]), check_exact=True)
    np.testing.assert_array_equal(quiet.log.pos, jumped.log.pos)
    assert jumped.row["clock_stops"] == 0


def _walled_space() -> tuple[PlanningSpace, np.ndarray, np.ndarray]:
    """A wall between start and goal: no straight segment, OMPL must search."""
    world = World.from_arrays(np.array([[0.0, 20.0], [0.0, 20.0], [0.0, 6.0]]),
                              np.array([[10.0, 8.0, 3.0, 0.5, 6.0, 3.0, 0.0, 0.0]]),
                              np.zeros((0, 5)))
    space = PlanningSpace.build(world, 0.2, 3.0, PlannerConfig())
    return space, np.array([3.0, 8.0, 3.0]), np.array([17.0, 8.0, 3.0])


def test_jumping_clock_changes_no_path_and_counts_no_stop(
        monkeypatch: pytest.MonkeyPatch) -> None:
    space, start, goal = _walled_space()
    calm = plan_path(space, start, goal, PlannerConfig(), seed=3)
    jumping_clock(monkeypatch)
    tally = PlanningTally()
    jumped = plan_path(space, start, goal, PlannerConfig(), seed=3, tally=tally)
    np.testing.assert_array_equal(calm.points, jumped.points)
    assert calm.planner == "bitstar" and tally.checks > 0
    assert tally.clock_stops == jumped.clock_stops == 0


def test_real_time_cap_is_counted_whenever_it_ends_an_attempt(
        monkeypatch: pytest.MonkeyPatch) -> None:
    space, start, goal = _walled_space()
    jumping_clock(monkeypatch)
    cfg = PlannerConfig(time_limit_s=1.0, retries=2)
    tally = PlanningTally()
    # the cap ends every attempt at its first check: no path, three attempts, three stops
    with pytest.raises(PlanningError):
        plan_path(space, start, goal, cfg, seed=3, tally=tally)
    assert tally.clock_stops == 3


def test_real_time_mode_shows_in_the_row_and_the_report(
        monkeypatch: pytest.MonkeyPatch) -> None:
    scenario = short_threat_heavy(steps=3)
    jumping_clock(monkeypatch)
    pipe = ClassicalPipeline(planner=PlannerConfig(time_limit_s=0.5))
    row = run_episode(scenario, pipe, 1).row
    assert row["clock_stops"] > 0
    df = pd.DataFrame([row, {**row, "seed": 2, "clock_stops": 0}])
    warning = "\n".join(clock_warning(df))
    assert "1 of 2 episodes" in warning and "classical on threat_heavy" in warning
    assert clock_warning(df.assign(clock_stops=0)) == []


def _all_transits_due(budget: int) -> tuple[ClassicalPipeline, Simulation]:
    """threat_heavy (3 UAVs) after reset, every UAV's transit made due, with ``budget``."""
    scenario = short_threat_heavy()
    sim = Simulation(scenario, seed=0, log=False)
    pipe = ClassicalPipeline(decision_checks=budget)
    pipe.reset(make_briefing(sim), 0)
    for task in pipe.tasks:
        assert task.phase == "transit"
        task.t0 = -1e3  # arrived long ago: each UAV starts its search at the next decision
    return pipe, sim


def test_a_decision_plans_within_its_check_budget_and_defers_the_rest(
        monkeypatch: pytest.MonkeyPatch) -> None:
    import baselines.search as search

    def costly(*args: object, **kw: object) -> np.ndarray:
        """Connect a search pattern as the pipeline does, and say it cost 500 checks."""
        points = connect(*args, **kw)
        args[-1].checks += 500  # type: ignore[attr-defined]
        return points

    connect = search.connect_waypoints
    monkeypatch.setattr(search, "connect_waypoints", costly)

    def searching(pipe: ClassicalPipeline) -> int:
        return [t.phase for t in pipe.tasks].count("search")

    free, sim = _all_transits_due(10**9)
    free.act(make_percept(sim))
    assert searching(free) == 3 and free.deferred == 0
    # 600 checks: UAV 0 spends 500, UAV 1 crosses the budget and finishes, UAV 2 waits
    tight, sim = _all_transits_due(600)
    tight.act(make_percept(sim))
    assert [t.phase for t in tight.tasks] == ["search", "search", "transit"]
    assert tight.deferred == 1
    tight.act(make_percept(sim))
    assert searching(tight) == 3 and tight.deferred == 1


def _failing_warm_start(pipe: ClassicalPipeline) -> None:
    """Give UAV 0 a warm start hovering at its position with inputs far out of bounds: two
    SQP iterations do not bring them back, so its warm-started solve fails and it needs a
    rescue."""
    tracker = pipe.tracker
    n = tracker.cfg.horizon
    here = np.asarray(pipe.percept.pos[0], dtype=float)
    tracker._warm[0] = np.r_[np.tile(np.r_[here, np.zeros(5)], n + 1), np.full(3 * n, 100.0)]


@pytest.mark.parametrize("cost", [0, 400])
def test_a_decision_that_planned_heavily_runs_no_rescue(
        monkeypatch: pytest.MonkeyPatch, cost: int) -> None:
    import baselines.search as search

    def costly(*args: object, **kw: object) -> np.ndarray:
        """Connect a search pattern as the search does, and say it cost ``cost`` checks."""
        points = connect(*args, **kw)
        args[-1].checks += cost  # type: ignore[attr-defined]
        return points

    connect = search.connect_waypoints
    monkeypatch.setattr(search, "connect_waypoints", costly)
    pipe, sim = _all_transits_due(10**9)
    assert 3 * cost > pipe.cfg.rescue_checks or cost == 0
    pipe.percept = make_percept(sim)
    _failing_warm_start(pipe)
    before = pipe.planning.checks
    pipe.act(pipe.percept)
    tracker = pipe.tracker
    assert pipe.planning.checks - before >= 3 * cost
    if cost:  # three searches planned at 400 checks each: UAV 0 brakes for this decision
        assert (tracker.rescues[0], tracker.failures[0]) == (0, 1)
        # the next decision (no planning) rescues it: its last solve fell back
        pipe.act(make_percept(sim))
        assert (tracker.rescues[0], tracker.failures[0]) == (1, 1)
    else:
        assert (tracker.rescues[0], tracker.failures[0]) == (1, 0)


@pytest.mark.parametrize("budget", [0, 10**9])
def test_a_reassignment_after_a_loss_plans_within_its_check_budget(
        monkeypatch: pytest.MonkeyPatch, budget: int) -> None:
    import dataclasses

    import baselines.pipeline as pipeline

    calls: list[tuple[int | None, object]] = []

    def recorded(*args: object, **kw: object) -> object:
        gains = compute(*args, **kw)
        calls.append((args[-1], gains))
        return gains

    compute = pipeline.compute_gains
    monkeypatch.setattr(pipeline, "compute_gains", recorded)
    scenario = short_threat_heavy()
    sim = Simulation(scenario, seed=0, log=False)
    pipe = ClassicalPipeline(reassign_checks=budget)
    pipe.reset(make_briefing(sim), 0)
    assert [c[0] for c in calls] == [None]  # the first assignment has no budget
    percept = make_percept(sim)
    alive = np.array(percept.alive, dtype=bool)
    alive[0] = False  # UAV 0 is lost: the others are assigned again
    before = pipe.planning.checks
    pipe.act(dataclasses.replace(percept, alive=alive))
    assert [c[0] for c in calls[1:]] == [budget] * (len(calls) - 1) and len(calls) > 1
    estimated = sum(int(g.estimated.sum()) for _, g in calls[1:])
    assert pipe.stats()["routes_estimated"] == estimated
    if budget == 0:  # every blocked pair estimated: only the picked routes were planned
        assert estimated > 0
        assert pipe.planning.checks - before <= 2 * (1 + pipe.cfg.planner.retries) * (
            pipe.cfg.planner.check_budget) + pipe.cfg.decision_checks
    else:
        assert estimated == 0
    world = sim.world
    for i in (1, 2):  # the survivors fly new references, clear of every obstacle
        task = pipe.tasks[i]
        assert task.phase in ("transit", "search", "sweep") and task.ref is not None
        assert not world.path_collides(task.ref.pos, pipe.radius)
