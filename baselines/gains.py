"""Gain and cost matrices for the allocation (paper Eqs. 10-15).

For UAV i and target j (the target's *reported* position, the only one a planner knows):

* **Route**: take-off climb from the UAV's start to its flight altitude, then the OMPL path
  (`baselines.paths`) to the report; threat zones of the *other* targets are keep-outs.
  The way back retraces the way out, so ``L_back = L_out`` (Eqs. 10-11) and
  ``L̂[i, j] = 2·L_out`` (Eq. 12). ``inf`` when no path exists (the pair is then forbidden).
* **Energy cost** (``assignment.cost: energy``): hover power of the four rotors at the
  hover input (``toolkit.sim.quadrotor.rotor_power``) times the flight time
  ``L̂ / cruise_speed``, J.
* **Target gain** E_U[i, j] (Eq. 13 made probabilistic): the probability that UAV i's
  local search finds target j. The search (`baselines.coverage.expanding_square`) covers
  a disc of radius ``R_ij = min(search radius, R_time)`` around the report, where R_time is
  the radius whose area a footprint-wide strip can sweep in the episode time left after
  arriving (``π R² = spacing · search_speed · t_left``); with a Gaussian report error
  E_U = 1 − exp(−R²/(2σ²)) (1 for an exact report, 0 when the UAV cannot arrive in time).
  Where the pipeline keeps a belief (`baselines.belief`), ``GainInputs.detection`` gives
  E_U instead: the probability that searching the area ``πR_time²`` (the strip the time
  left sweeps) of the target's densest cells finds it, so allocation and search agree.
* **Area gain** E_S[i, j] (Eq. 14): the fraction of the arena's coverage cells that the
  route's footprint strip (width = footprint, along the out leg; the back leg retraces it)
  would newly see, i.e. cells not already in the coverage so far. It is small next to E_U
  for the paper's tiny footprint, as the paper intends: a tie-breaker towards routes over
  unexplored ground.

Ê = E_S + E_U (Eq. 14) enters `baselines.assignment` weighted by the target values.

**Budget.** With ``check_budget`` (a re-assignment during the episode: the pipeline's
``PipelineConfig.reassign_checks``), once the routes planned so far have spent that many OMPL
validity checks, every further pair whose straight segment is blocked is *estimated*: its
length is the straight distance (a lower bound on any route), its gains those of the straight
strip, and it has no route (``GainCost.estimated``); the pipeline plans the route of an
estimated pair only if the allocation picks it. Counted in work, so a seed still fixes the
episode; pairs with a free straight segment spend no checks and are never estimated.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from baselines.coverage import SearchConfig, detection_probability, lane_spacing, search_radius
from baselines.paths import (
    PlannedPath,
    PlannerConfig,
    PlanningSpace,
    PlanningTally,
    plan_path,
    straight_path,
)
from toolkit.errors import PlanningError
from toolkit.sim.quadrotor import QuadrotorParams, rotor_power
from toolkit.sim.sensors import GridSpec


@dataclass(frozen=True)
class GainInputs:
    """What the gain/cost computation reads from the scenario and the simulation."""

    starts: np.ndarray
    """(N, 3) UAV positions now, m."""
    reports: np.ndarray
    """(M, 3) reported target positions, m."""
    sigmas: np.ndarray
    """(M,) report standard deviations, m."""
    altitudes: np.ndarray
    """(N,) flight altitude of each UAV (its layer), m."""
    cruise_speed: float
    """m/s."""
    search_speed: float
    """Mean speed while searching, m/s."""
    footprints: np.ndarray
    """(N,) camera footprint width of each UAV at its altitude, m."""
    time_left: float
    """Episode time left, s."""
    grid: GridSpec
    """Coverage grid."""
    covered: np.ndarray
    """(gx, gy) bool, cells already seen."""
    detection: Callable[[int, float], float] | None = None
    """``detection(j, area)``: probability that searching ``area`` m² finds target j, from a
    belief; None for the disc formula around the report."""


@dataclass
class GainCost:
    """The matrices and the routes they came from."""

    gain: np.ndarray
    """Ê (N, M) = E_S + E_U."""
    e_u: np.ndarray
    """Target gain (N, M)."""
    e_s: np.ndarray
    """Area gain (N, M)."""
    length: np.ndarray
    """Out-and-back length L̂ (N, M), m (inf: no path)."""
    energy: np.ndarray
    """Out-and-back hover energy (N, M), J."""
    paths: dict[tuple[int, int], PlannedPath] = field(default_factory=dict)
    """OMPL route (cruise-altitude part) of each feasible pair that was planned."""
    estimated: np.ndarray | None = None
    """(N, M) bool: pairs past the check budget, priced on the straight segment and without
    a route in ``paths`` (None: no budget was given)."""

    def cost(self, kind: str) -> np.ndarray:
        """The cost matrix the scenario asks for: ``length`` or ``energy``."""
        return self.length if kind == "length" else self.energy


def hover_power(params: QuadrotorParams) -> float:
    """Mechanical power of the four rotors at the hover input, W."""
    motor = np.full((1, 4), params.hover_input)
    return float(np.sum(rotor_power(motor, params)))


def strip_cells(points: np.ndarray, width: float, grid: GridSpec) -> np.ndarray:
    """(gx, gy) bool: cells whose centre lies within width/2 of the polyline (horizontally)."""
    xs, ys = grid.x_centres, grid.y_centres
    mask = np.zeros(grid.shape, dtype=bool)
    half = width / 2.0
    for a, b in zip(points[:-1, :2], points[1:, :2], strict=True):
        lo = np.minimum(a, b) - half
        hi = np.maximum(a, b) + half
        ix = np.flatnonzero((xs >= lo[0]) & (xs <= hi[0]))
        iy = np.flatnonzero((ys >= lo[1]) & (ys <= hi[1]))
        if len(ix) == 0 or len(iy) == 0:
            continue
        cx, cy = np.meshgrid(xs[ix], ys[iy], indexing="ij")
        ab = b - a
        denom = float(ab @ ab)
        t = np.zeros_like(cx) if denom < 1e-12 else ((cx - a[0]) * ab[0] + (cy - a[1]) * ab[1])
        t = np.clip(t / max(denom, 1e-12), 0.0, 1.0)
        d = np.hypot(cx - (a[0] + t * ab[0]), cy - (a[1] + t * ab[1]))
        sub = mask[np.ix_(ix, iy)]
        mask[np.ix_(ix, iy)] = sub | (d <= half)
    return mask


def compute_gains(
    inputs: GainInputs,
    space_for: Callable[[int, int], PlanningSpace],
    params: QuadrotorParams,
    planner: PlannerConfig,
    search: SearchConfig,
    seed: int,
    tally: PlanningTally | None = None,
    check_budget: int | None = None,
) -> GainCost:
    """Plan every UAV-target route and build Ê, E_U, E_S and the two cost matrices.

    ``space_for(i, j)`` is the planning space of UAV i flying to target j (at UAV i's
    altitude, with target j's own threat zone left out); what the planner spends is added
    to ``tally``. With ``check_budget``, the pairs left once the planning has spent that
    many validity checks are estimated on their straight segment (module docstring).
    """
    n, m = len(inputs.starts), len(inputs.reports)
    e_u = np.zeros((n, m))
    e_s = np.zeros((n, m))
    length = np.full((n, m), np.inf)
    paths: dict[tuple[int, int], PlannedPath] = {}
    estimated = np.zeros((n, m), dtype=bool)
    spent = tally if tally is not None else PlanningTally()
    budget_end = None if check_budget is None else spent.checks + check_budget
    n_cells = inputs.grid.shape[0] * inputs.grid.shape[1]
    for i in range(n):
        alt = float(inputs.altitudes[i])
        start = np.array([*inputs.starts[i, :2], alt])
        climb = abs(alt - float(inputs.starts[i, 2]))
        spacing = lane_spacing(float(inputs.footprints[i]), search)
        for j in range(m):
            goal = np.array([*inputs.reports[j, :2], alt])
            try:
                if budget_end is not None and spent.checks >= budget_end:
                    path = straight_path(space_for(i, j), start, goal)
                    estimated[i, j] = path is None
                else:
                    path = plan_path(space_for(i, j), start, goal, planner,
                                     seed + 97 * i + 13 * j, spent)
            except PlanningError:
                continue
            if path is None:  # estimated: the straight segment, blocked, as a lower bound
                points = np.array([start, goal])
                out = climb + float(np.linalg.norm(goal - start))
            else:
                paths[(i, j)] = path
                points = path.points
                out = climb + path.length
            length[i, j] = 2.0 * out
            t_left = inputs.time_left - out / inputs.cruise_speed
            if t_left <= 0.0:
                continue
            swept = spacing * inputs.search_speed * t_left
            if inputs.detection is not None:
                e_u[i, j] = inputs.detection(j, swept)
            else:
                r_time = math.sqrt(swept / math.pi)
                radius = min(search_radius(float(inputs.sigmas[j]), search), r_time)
                e_u[i, j] = detection_probability(radius, float(inputs.sigmas[j]))
            new = strip_cells(points, float(inputs.footprints[i]), inputs.grid)
            new &= ~inputs.covered
            e_s[i, j] = float(new.sum()) / n_cells
    energy = hover_power(params) * length / inputs.cruise_speed
    return GainCost(e_u + e_s, e_u, e_s, length, energy, paths,
                    None if check_budget is None else estimated)
