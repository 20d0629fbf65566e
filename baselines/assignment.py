"""Exact UAV-to-target allocation (paper Eq. 16) as a mixed-integer linear programme.

The paper writes the allocation as ``O* = argmax min K(L̂, Ê)`` and gives no solver. This
module fixes one exact formulation and solves it with cvxpy + HiGHS.

Data
----
``N`` UAVs, ``M`` targets. ``gain`` Ê (N, M) = E_S + E_U (paper Eq. 14, built in
:mod:`baselines.gains`); ``cost`` L̂ (N, M) (paper Eq. 15; ``inf`` marks a pair with no
feasible path, which is then forbidden); ``value`` v_j > 0; ``required`` k_j ≥ 1 (the
scenario's ``required_uavs``: 2 for a high-value target reproduces the paper); ``high``
marks high-value targets; λ = ``cost_weight`` (scenario ``assignment.cost_weight``).

Variables
---------
``x[i, j] ∈ {0, 1}``: UAV i is sent to target j. ``y[j] ∈ {0, 1}``: target j is *covered*
(receives at least k_j UAVs). ``t``: the worst per-target value coverage (max-min only).

Constraints (every stage)
-------------------------
1. ``Σ_j x[i, j] ≤ 1``: each UAV serves at most one target (an unassigned UAV sweeps).
2. ``x[i, j] = 0`` where ``cost[i, j]`` is not finite.
3. ``Σ_i x[i, j] ≥ k_j · y[j]``: a covered target has its quorum.
4. ``x[i, j] ≤ y[j]``: UAVs are sent to covered targets only (a UAV at a target that
   misses its quorum adds no gain and only cost, so this loses no optimum).
5. ``y[j] = 1`` for every high-value target (hard). If this cannot hold (too few UAVs, or
   too few UAVs with a path to it) :class:`toolkit.errors.PlanningError` is raised naming
   the reason.

Stage 0: which targets to cover (lexicographic first objective)
----------------------------------------------------------------
``V* = max Σ_j v_j y[j]`` under 1-5. When the UAVs suffice (every target can get its
quorum) V* = Σ_j v_j and every low-value target is covered. When they do not, the set of
covered targets maximises the covered *value* (a knapsack over quora), so higher-value
targets are preferred; ties between equal-value sets are broken by the stage-1 objective.
Every later stage adds ``Σ_j v_j y[j] ≥ V* − ε`` (``ε = rel_tol·max(1, V*)``, a solver
tolerance far below any target value), so the covered set keeps the optimal value and
``y`` equals the true coverage indicator (a covered target with ``y = 0`` would lose its
value).

Stage 1, objective ``weighted``
-------------------------------
``max Σ_ij (v_j Ê[i, j] − λ L̂[i, j]) x[i, j]`` (by constraint 4 the gain counts on covered
targets only: the paper's value-weighted gain minus λ times the cost).

Stage 1-2, objective ``maxmin``
-------------------------------
Per-target value coverage ``c_j = v_j Σ_i Ê[i, j] x[i, j]``. Stage 1:
``t* = max t`` with ``t ≤ c_j + B (1 − y[j])`` (``B = 1 + max_j v_j Σ_i |Ê[i, j]|`` bounds
every c_j, so the constraint binds on covered targets only). Stage 2: with ``t ≥ t* − tol`` added
(``tol = rel_tol·max(1, |t*|)``), ``min Σ_ij L̂[i, j] x[i, j]``.

Integrality: for a fixed integral ``y`` the constraints on ``x`` form a bipartite
transportation polytope, whose vertices are integral, and the stage-0 and weighted
objectives are linear in ``x``. So those two stages declare only ``y`` boolean and ``x``
continuous in [0, 1] (a vertex optimum is integral; if the solver returns a fractional
``x`` anyway the weighted stage is re-solved with boolean ``x``). The max-min stages are not
integral in ``x`` and keep it boolean.

Each stage is a cvxpy problem built once per shape (N, M) with Parameters and re-solved,
so repeated calls skip most of the canonicalisation.
"""

from __future__ import annotations

import itertools
import os
import sys
from dataclasses import dataclass
from functools import lru_cache
from typing import Literal

import cvxpy as cp
import numpy as np

from toolkit.errors import PlanningError

Objective = Literal["weighted", "maxmin"]

#: Relative tolerance used to fix a stage's optimum when optimising the next stage.
STAGE_REL_TOL = 1e-6


@dataclass(frozen=True)
class AssignmentProblem:
    """One allocation instance: gain and cost matrices and the targets' requirements."""

    gain: np.ndarray
    """Ê (N, M), target gain plus area gain."""
    cost: np.ndarray
    """L̂ (N, M), out-and-back cost; ``inf`` forbids the pair."""
    value: np.ndarray
    """v (M,), target values (> 0)."""
    required: np.ndarray
    """k (M,), UAVs a target needs to count as covered (≥ 1)."""
    high: np.ndarray
    """(M,) bool, high-value targets (their quorum is a hard constraint)."""

    def __post_init__(self) -> None:
        n, m = np.shape(self.gain)
        if np.shape(self.cost) != (n, m):
            raise ValueError("gain and cost must have the same shape")
        for name in ("value", "required", "high"):
            if np.shape(getattr(self, name)) != (m,):
                raise ValueError(f"{name} must have shape ({m},)")
        if np.any(np.asarray(self.value) <= 0):
            raise ValueError("target values must be positive")
        if np.any(np.asarray(self.required) < 1):
            raise ValueError("required UAVs must be at least 1")

    @property
    def shape(self) -> tuple[int, int]:
        """(N, M)."""
        return tuple(np.shape(self.gain))  # type: ignore[return-value]

    @property
    def allowed(self) -> np.ndarray:
        """(N, M) bool: pairs with a finite cost."""
        return np.isfinite(np.asarray(self.cost, dtype=float))


@dataclass(frozen=True)
class AssignmentResult:
    """The optimal allocation and its objective values."""

    x: np.ndarray
    """(N, M) int, 1 where UAV i is sent to target j."""
    target_of: np.ndarray
    """(N,) int, the target index of each UAV or -1 when unassigned."""
    covered: np.ndarray
    """(M,) bool, targets with their quorum."""
    objective: float
    """Stage-1 objective value (weighted score, or t* for max-min)."""
    total_cost: float
    """Σ L̂[i, j] x[i, j]."""
    covered_value: float
    """Σ v_j over covered targets (V*)."""


def _ensure_feasible_high(p: AssignmentProblem) -> None:
    """Raise a PlanningError with a reason when the high-value quora cannot all be met."""
    n, m = p.shape
    need = int(np.sum(np.asarray(p.required)[np.asarray(p.high, bool)]))
    if need > n:
        raise PlanningError(
            f"assignment infeasible: high-value targets need {need} UAVs in total, "
            f"only {n} available"
        )
    for j in np.flatnonzero(p.high):
        reach = int(p.allowed[:, j].sum())
        if reach < p.required[j]:
            raise PlanningError(
                f"assignment infeasible: high-value target {j} needs {int(p.required[j])} "
                f"UAVs but only {reach} have a feasible path to it"
            )


class _Stages:
    """The cvxpy problems for one shape (N, M), built once, re-solved with new parameters."""

    def __init__(self, n: int, m: int) -> None:
        self.n, self.m = n, m
        self.x = cp.Variable((n, m), boolean=True)
        self.xr = cp.Variable((n, m), nonneg=True)
        self.y = cp.Variable(m, boolean=True)
        self.t = cp.Variable()
        self.allowed = cp.Parameter((n, m), nonneg=True)
        self.required = cp.Parameter(m, nonneg=True)
        self.high = cp.Parameter(m, nonneg=True)
        self.value = cp.Parameter(m, nonneg=True)
        self.vstar = cp.Parameter()
        self.weighted_gain = cp.Parameter((n, m))
        self.cost = cp.Parameter((n, m), nonneg=True)
        self.penalty = cp.Parameter((n, m), nonneg=True)
        self.bigm = cp.Parameter(m, nonneg=True)
        self.tstar = cp.Parameter()
        y, t = self.y, self.t
        keep_value = [self.value @ y >= self.vstar]
        self.stage0 = cp.Problem(cp.Maximize(self.value @ y), self._base(self.xr))
        self.weighted = self._weighted(self.xr)
        self._weighted_int: cp.Problem | None = None
        x = self.x
        coverage = cp.sum(cp.multiply(self.weighted_gain, x), axis=0)
        cons = self._base(x) + keep_value + [t <= coverage + cp.multiply(self.bigm, 1 - y)]
        self.maxmin1 = cp.Problem(cp.Maximize(t), cons)
        self.maxmin2 = cp.Problem(
            cp.Minimize(cp.sum(cp.multiply(self.cost, x))), cons + [t >= self.tstar]
        )

    def _base(self, x: cp.Variable) -> list[cp.Constraint]:
        """Constraints 1-5 of the module docstring on ``x``."""
        y = self.y
        return [
            cp.sum(x, axis=1) <= 1,
            x <= self.allowed,
            x <= cp.reshape(y, (1, self.m), order="C"),
            cp.sum(x, axis=0) >= cp.multiply(self.required, y),
            y >= self.high,
        ]

    def _weighted(self, x: cp.Variable) -> cp.Problem:
        score = cp.sum(cp.multiply(self.weighted_gain - self.penalty, x))
        return cp.Problem(cp.Maximize(score), self._base(x) + [self.value @ self.y >= self.vstar])

    def weighted_int(self) -> cp.Problem:
        """The weighted stage with boolean x (used when the relaxed x comes out fractional)."""
        if self._weighted_int is None:
            self._weighted_int = self._weighted(self.x)
        return self._weighted_int


@lru_cache(maxsize=1)
def _silence_highs_banner() -> None:
    """Create the process's first HiGHS instance with stdout closed: it prints a banner once."""
    import highspy

    sys.stdout.flush()
    saved = os.dup(1)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 1)
        highspy.Highs()
    finally:
        os.dup2(saved, 1)
        os.close(devnull)
        os.close(saved)


@lru_cache(maxsize=16)
def _stages(n: int, m: int) -> _Stages:
    _silence_highs_banner()
    return _Stages(n, m)


def _solve(problem: cp.Problem, what: str) -> float:
    # HiGHS's primal heuristics only find incumbents early; the branch and bound stays exact
    problem.solve(
        solver=cp.HIGHS, output_flag=False, log_to_console=False, mip_heuristic_effort=0.0
    )
    if problem.status not in (cp.OPTIMAL, cp.OPTIMAL_INACCURATE):
        raise PlanningError(f"assignment {what}: solver status {problem.status}")
    return float(problem.value)


def solve_assignment(
    problem: AssignmentProblem, objective: Objective = "weighted", cost_weight: float = 0.01
) -> AssignmentResult:
    """Solve the allocation exactly (see the module docstring for the formulation).

    Raises :class:`toolkit.errors.PlanningError` when the high-value quora cannot be met.
    """
    if objective not in ("weighted", "maxmin"):
        raise ValueError(f"unknown objective {objective!r}")
    _ensure_feasible_high(problem)
    n, m = problem.shape
    s = _stages(n, m)
    gain = np.asarray(problem.gain, dtype=float)
    value = np.asarray(problem.value, dtype=float)
    allowed = problem.allowed
    cost = np.where(allowed, np.asarray(problem.cost, dtype=float), 0.0)
    s.allowed.value = allowed.astype(float)
    s.required.value = np.asarray(problem.required, dtype=float)
    s.high.value = np.asarray(problem.high, dtype=float)
    s.value.value = value
    s.weighted_gain.value = gain * value[None, :]
    s.cost.value = cost
    s.penalty.value = float(cost_weight) * cost
    s.bigm.value = np.full(m, float(np.max(value * np.abs(gain).sum(axis=0))) + 1.0)
    s.tstar.value = 0.0
    s.vstar.value = 0.0
    vstar = _solve(s.stage0, "coverage stage")
    if vstar <= 0.0:  # no target can get its quorum: every UAV sweeps
        none = np.zeros((n, m), dtype=int)
        return AssignmentResult(none, np.full(n, -1), np.zeros(m, bool), 0.0, 0.0, 0.0)
    s.vstar.value = vstar - STAGE_REL_TOL * max(1.0, vstar)
    if objective == "weighted":
        obj = _solve(s.weighted, "weighted stage")
        xv = np.asarray(s.xr.value)
        if np.max(np.abs(xv - np.rint(xv))) > 1e-6:
            obj = _solve(s.weighted_int(), "weighted stage")
            xv = np.asarray(s.x.value)
    else:
        obj = _solve(s.maxmin1, "max-min stage")
        s.tstar.value = obj - STAGE_REL_TOL * max(1.0, abs(obj))
        _solve(s.maxmin2, "max-min cost stage")
        xv = np.asarray(s.x.value)
    x = np.rint(xv).astype(int) * allowed
    counts = x.sum(axis=0)
    covered = counts >= np.asarray(problem.required)
    target_of = np.where(x.sum(axis=1) > 0, x.argmax(axis=1), -1)
    return AssignmentResult(
        x=x,
        target_of=target_of,
        covered=covered,
        objective=obj,
        total_cost=float((cost * x).sum()),
        covered_value=float(value[covered].sum()),
    )


def evaluate(
    problem: AssignmentProblem, target_of: np.ndarray, cost_weight: float
) -> tuple[bool, float, float, float, float]:
    """Score one allocation (UAV → target index or -1) under the module's definitions.

    Returns ``(feasible, covered_value, weighted_score, worst_coverage, total_cost)``; the
    worst coverage is 0 when no target is covered.
    """
    n, m = problem.shape
    value = np.asarray(problem.value, dtype=float)
    gain = np.asarray(problem.gain, dtype=float)
    target_of = np.asarray(target_of)
    x = np.zeros((n, m), dtype=int)
    for i, j in enumerate(target_of):
        if j >= 0:
            if not problem.allowed[i, j]:
                return False, 0.0, -np.inf, -np.inf, np.inf
            x[i, j] = 1
    covered = x.sum(axis=0) >= np.asarray(problem.required)
    if np.any(np.asarray(problem.high, bool) & ~covered):
        return False, 0.0, -np.inf, -np.inf, np.inf
    cost = np.where(problem.allowed, np.asarray(problem.cost, dtype=float), 0.0)
    total_cost = float((cost * x).sum())
    wg = gain * value[None, :]
    score = float((wg * x)[:, covered].sum()) - cost_weight * total_cost
    per_target = (wg * x).sum(axis=0)
    worst = float(per_target[covered].min()) if covered.any() else 0.0
    return True, float(value[covered].sum()), score, worst, total_cost


def brute_force(
    problem: AssignmentProblem, objective: Objective = "weighted", cost_weight: float = 0.01
) -> tuple[float, float, float]:
    """Enumerate every map UAV → target-or-none; return ``(V*, objective*, cost*)``.

    ``cost*`` is the least total cost among maps that reach the stage-1 optimum (for
    ``weighted`` it is that of one optimal map). Raises PlanningError when nothing is
    feasible. Exponential: tests only.
    """
    n, m = problem.shape
    rows = []
    for combo in itertools.product(range(-1, m), repeat=n):
        feasible, cv, score, worst, cost = evaluate(problem, np.array(combo), cost_weight)
        if feasible:
            rows.append((cv, score, worst, cost))
    if not rows:
        raise PlanningError("assignment infeasible: no map meets the high-value quora")
    arr = np.array(rows)
    vstar = arr[:, 0].max()
    arr = arr[arr[:, 0] >= vstar - STAGE_REL_TOL * max(1.0, vstar)]
    if objective == "weighted":
        best = arr[:, 1].max()
        return float(vstar), float(best), float(arr[arr[:, 1].argmax(), 3])
    tstar = arr[:, 2].max()
    tol = STAGE_REL_TOL * max(1.0, abs(tstar))
    keep = arr[arr[:, 2] >= tstar - tol]
    return float(vstar), float(tstar), float(keep[:, 3].min())
