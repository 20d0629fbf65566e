"""The MILP allocation equals exhaustive enumeration; infeasible instances give a reason."""

from __future__ import annotations

import numpy as np
import pytest

from baselines.assignment import (
    AssignmentProblem,
    brute_force,
    evaluate,
    solve_assignment,
)
from toolkit.errors import PlanningError


def random_instance(rng: np.random.Generator) -> AssignmentProblem:
    n = int(rng.integers(2, 6))
    m = int(rng.integers(1, 4))
    high = rng.random(m) < 0.4
    required = np.where(high, 2, np.where(rng.random(m) < 0.2, 2, 1))
    # keep the high quora feasible so the instance has an optimum
    while required[high].sum() > n:
        high[np.flatnonzero(high)[0]] = False
    cost = rng.uniform(10.0, 100.0, (n, m))
    cost[rng.random((n, m)) < 0.1] = np.inf
    for j in np.flatnonzero(high):
        cost[: required[j], j] = np.minimum(cost[: required[j], j], 50.0)
    value = np.where(high, 10.0, rng.integers(1, 6, m).astype(float))
    gain = rng.uniform(0.0, 2.0, (n, m))
    return AssignmentProblem(gain=gain, cost=cost, value=value, required=required, high=high)


@pytest.mark.parametrize("objective", ["weighted", "maxmin"])
def test_equals_brute_force(objective: str) -> None:
    rng = np.random.default_rng(7)
    checked = 0
    for _ in range(60):
        p = random_instance(rng)
        lam = float(rng.choice([0.0, 0.01, 0.05]))
        try:
            vstar, best, best_cost = brute_force(p, objective, lam)
        except PlanningError:
            with pytest.raises(PlanningError):
                solve_assignment(p, objective, lam)
            continue
        res = solve_assignment(p, objective, lam)
        feasible, cv, score, worst, cost = evaluate(p, res.target_of, lam)
        assert feasible
        assert cv == pytest.approx(vstar)
        if objective == "weighted":
            assert score == pytest.approx(best, rel=1e-6, abs=1e-6)
        else:
            assert worst == pytest.approx(best, rel=1e-5, abs=1e-6)
            assert cost == pytest.approx(best_cost, rel=1e-6, abs=1e-6)
        checked += 1
    assert checked >= 50


def test_paper_allocation_two_to_high_one_to_low() -> None:
    # 3 UAVs, one high-value target needing 2, one low-value needing 1 (the paper's test)
    p = AssignmentProblem(
        gain=np.ones((3, 2)),
        cost=np.array([[80.0, 60.0], [70.0, 90.0], [75.0, 85.0]]),
        value=np.array([10.0, 3.0]),
        required=np.array([2, 1]),
        high=np.array([True, False]),
    )
    res = solve_assignment(p, "weighted", 0.01)
    assert list(res.target_of) == [1, 0, 0]
    assert res.covered.all()


def test_too_few_uavs_for_high_value_raises() -> None:
    p = AssignmentProblem(
        gain=np.ones((2, 2)),
        cost=np.ones((2, 2)),
        value=np.array([10.0, 10.0]),
        required=np.array([2, 2]),
        high=np.array([True, True]),
    )
    with pytest.raises(PlanningError, match="need 4 UAVs"):
        solve_assignment(p)


def test_unreachable_high_value_raises() -> None:
    cost = np.array([[1.0, np.inf], [1.0, 5.0], [2.0, np.inf]])
    p = AssignmentProblem(
        gain=np.ones((3, 2)),
        cost=cost,
        value=np.array([1.0, 10.0]),
        required=np.array([1, 2]),
        high=np.array([False, True]),
    )
    with pytest.raises(PlanningError, match="only 1 have a feasible path"):
        solve_assignment(p)


def test_scarce_uavs_cover_the_most_value() -> None:
    # 3 UAVs, a high target (k=2) plus two low targets: only the more valuable low one fits
    p = AssignmentProblem(
        gain=np.ones((3, 3)),
        cost=np.full((3, 3), 10.0),
        value=np.array([10.0, 2.0, 4.0]),
        required=np.array([2, 1, 1]),
        high=np.array([True, False, False]),
    )
    for objective in ("weighted", "maxmin"):
        res = solve_assignment(p, objective, 0.01)
        assert list(res.covered) == [True, False, True]


def test_covered_value_is_exact_for_close_values() -> None:
    # one UAV, two low targets of nearly equal value: the more valuable one must win even
    # though the other is far cheaper and has more gain
    p = AssignmentProblem(
        gain=np.array([[0.1, 1.0]]),
        cost=np.array([[90.0, 1.0]]),
        value=np.array([3.001, 3.0]),
        required=np.array([1, 1]),
        high=np.array([False, False]),
    )
    for objective in ("weighted", "maxmin"):
        res = solve_assignment(p, objective, 0.01)
        assert list(res.target_of) == [0]
        assert brute_force(p, objective, 0.01)[0] == pytest.approx(3.001)
