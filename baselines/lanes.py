"""Candidate search legs on a belief: straight lane segments on a lattice of lanes.

Used by the belief search (`baselines.search.BeliefSearch`): lanes one lane spacing apart,
along x and along y, a leg a run of free cells on one lane, scored by the expected detected
value per second (the receding-horizon greedy of Bourgault, Furukawa and Durrant-Whyte,
2003, "Coordinated decentralized search for a lost target in a Bayesian world", IROS).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from baselines.paths import PlanningSpace

if TYPE_CHECKING:
    from baselines.search import BeliefSearchConfig


def free_cells(space: PlanningSpace, grid_centres: np.ndarray, alt: float) -> np.ndarray:
    """(gx, gy) bool: cell centres at ``alt`` inside the space's bounds, outside its
    inflated obstacles and keep-out discs."""
    shape = grid_centres.shape[:2]
    c = grid_centres.reshape(-1, 2)
    lo, hi = space.bounds[:2, 0], space.bounds[:2, 1]
    ok = np.all((c >= lo) & (c <= hi), axis=1)
    for cx, cy, r in space.keepouts:
        ok &= np.hypot(c[:, 0] - cx, c[:, 1] - cy) > r
    pts = np.column_stack([c, np.full(len(c), alt)])
    ok &= space.world.fast_distance(pts) > 0.0
    return ok.reshape(shape)


def lane_legs(
    mass: np.ndarray, free: np.ndarray, lane_of: np.ndarray, stride: int, min_cells: int,
    max_cells: int,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Candidate legs along axis 1 of ``mass`` (gx, gy) on lanes ``lane_of`` (gx,) →
    lane index of each row of axis 0.

    A lane's cell (lane, y) is free when every grid cell of it is; a leg runs over free lane
    cells from ``a`` to ``b`` (inclusive), its ends every ``stride`` cells and at the last
    one, ``min_cells`` to ``max_cells`` long. Returns (lane, a, b, mass) per leg.
    """
    n_lanes, n = int(lane_of.max()) + 1, mass.shape[1]
    lane_mass = np.zeros((n_lanes, n))
    np.add.at(lane_mass, lane_of, mass)
    blocked = np.zeros((n_lanes, n))
    np.add.at(blocked, lane_of, ~free)
    cum = np.concatenate([np.zeros((n_lanes, 1)), np.cumsum(lane_mass, axis=1)], axis=1)
    bcum = np.concatenate([np.zeros((n_lanes, 1)), np.cumsum(blocked, axis=1)], axis=1)
    ends = np.unique(np.append(np.arange(0, n, stride), n - 1))
    ia, ib = np.triu_indices(len(ends))
    a, b = ends[ia], ends[ib]
    size = b - a + 1
    keep = (size >= min_cells) & (size <= max_cells)
    a, b = a[keep], b[keep]
    value = cum[:, b + 1] - cum[:, a]
    ok = (bcum[:, b + 1] - bcum[:, a]) == 0
    lanes, k = np.nonzero(ok)
    return lanes, a[k], b[k], value[lanes, k]


def best_leg(
    mass: np.ndarray, free: np.ndarray, centres: np.ndarray, cell: float, spacing: float,
    start: np.ndarray, transit_speed: float, search_speed: float, gain: float,
    cfg: BeliefSearchConfig,
) -> list[tuple[float, np.ndarray, np.ndarray]]:
    """Candidate legs best first: (score, leg start (2,), leg end (2,)).

    ``mass`` (gx, gy) is the value-weighted belief to search, ``free`` (gx, gy) where a leg
    may fly, ``centres`` (gx, gy, 2) the cell centres, ``start`` (2,) the UAV. The score is
    ``gain · mass on the leg / (distance to its nearer end / transit_speed + its length /
    search_speed + turn_time)``, the expected detected value per second.
    """
    per_lane = max(1, int(math.floor(spacing / cell + 1e-9)))
    min_cells = max(1, int(math.ceil(cfg.min_leg / cell)))
    max_cells = max(min_cells, int(math.floor(cfg.max_leg / cell)))
    found: list[tuple[float, np.ndarray, np.ndarray]] = []
    for axis in (0, 1):  # lanes along y (lattice in x), then along x
        m = mass if axis == 0 else mass.T
        f = free if axis == 0 else free.T
        c = centres if axis == 0 else centres.transpose(1, 0, 2)
        lane_of = np.arange(m.shape[0]) // per_lane
        lanes, a, b, value = lane_legs(m, f, lane_of, cfg.stride, min_cells, max_cells)
        if len(value) == 0:
            continue
        # lane line: the mean of its rows' centres; ends: the centres of rows a and b
        lane_pos = np.array([c[lane_of == k, 0, axis].mean() for k in range(lane_of.max() + 1)])
        along = c[0, :, 1 - axis]
        p_a = np.zeros((len(a), 2))
        p_b = np.zeros((len(b), 2))
        p_a[:, axis], p_a[:, 1 - axis] = lane_pos[lanes], along[a]
        p_b[:, axis], p_b[:, 1 - axis] = lane_pos[lanes], along[b]
        d_a = np.linalg.norm(p_a - start, axis=1)
        d_b = np.linalg.norm(p_b - start, axis=1)
        length = (b - a) * cell
        time = np.minimum(d_a, d_b) / transit_speed + length / search_speed + cfg.turn_time
        score = gain * value / time
        flip = d_b < d_a
        first = np.where(flip[:, None], p_b, p_a)
        last = np.where(flip[:, None], p_a, p_b)
        top = np.argsort(-score)[:8]
        found += [(float(score[k]), first[k], last[k]) for k in top]
    found.sort(key=lambda x: -x[0])
    return found
