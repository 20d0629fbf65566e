"""Obstacle-aware horizontal distances to report points (the ``geodesic`` r_priority).

A straight-line distance to a reported centre pulls a UAV straight at any obstacle in the
way, so a progress reward built on it pays for cutting corners. :class:`GeodesicField`
measures instead the length of the shortest horizontal path at cruise altitude that keeps
``clearance`` from every obstacle spanning that altitude:

* nodes on a regular grid over the arena (spacing ``arena.cell_size``, coarsened so that
  no axis has more than :data:`MAX_NODES_PER_AXIS` nodes);
* a node is *blocked* when its horizontal distance to an obstacle is at most
  ``clearance``; edges join each node to its 16 neighbours (king and knight moves, so the
  grid metric is within 3 % of Euclidean in every direction) with their Euclidean
  length, multiplied by ``blocked_cost`` when either end is blocked, so every point keeps
  a finite distance (a UAV already inside the margin is pulled out, not lost to infinity);
* the distances to one report come from one Dijkstra search (``scipy.sparse.csgraph``)
  from a virtual source joined to the nodes within :attr:`GeodesicField.near` of the
  report by their straight-line distance;
* at a position ``p`` between nodes the distance is the smallest ``|p − n| + D(n)`` over
  the four corners ``n`` of ``p``'s grid cell, or ``|p − report|`` itself within ``near``
  of the report, so it is exact near the report and continuous inside each cell.

Reports are fixed for an episode, so the maps of the last :data:`CACHE_SIZE` report points
are kept and one search runs per new report.
"""

from __future__ import annotations

import math
from collections import OrderedDict
from typing import TYPE_CHECKING

import numpy as np
from numba import njit
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from toolkit.sim.world import World, horizontal_obstacle_distance

if TYPE_CHECKING:
    from toolkit.scenario import Scenario

MAX_NODES_PER_AXIS = 201
"""Upper bound on grid nodes along x or y (large arenas get a coarser grid)."""
CACHE_SIZE = 512
"""Report points whose distance maps are kept."""
_OFFSETS = ((1, 0), (0, 1), (1, 1), (1, -1), (2, 1), (1, 2), (2, -1), (1, -2))


class GeodesicField:
    """Shortest obstacle-clear horizontal path lengths to report points in one scenario."""

    def __init__(self, scenario: Scenario, clearance: float, blocked_cost: float = 4.0) -> None:
        bounds = scenario.bounds
        self.x0, self.y0 = float(bounds[0, 0]), float(bounds[1, 0])
        extent = bounds[:2, 1] - bounds[:2, 0]
        cells = np.minimum(
            np.ceil(extent / scenario.arena.cell_size), MAX_NODES_PER_AXIS - 1
        ).astype(int)
        self.nx, self.ny = int(cells[0]) + 1, int(cells[1]) + 1
        self.hx, self.hy = float(extent[0] / cells[0]), float(extent[1] / cells[1])
        self.near = 1.5 * math.hypot(self.hx, self.hy)
        """Within this horizontal distance of a report the straight line is used, m."""
        xs = self.x0 + self.hx * np.arange(self.nx)
        ys = self.y0 + self.hy * np.arange(self.ny)
        gx, gy = np.meshgrid(xs, ys, indexing="ij")
        self.nodes = np.column_stack([gx.ravel(), gy.ravel()])
        world = World(scenario)
        pts = np.column_stack(
            [self.nodes, np.full(len(self.nodes), scenario.uavs.cruise_altitude)]
        )
        self.clearance = float(clearance)
        """Horizontal distance from an obstacle within which a node is blocked, m."""
        self.blocked = horizontal_obstacle_distance(pts, world.boxes, world.cylinders) <= clearance
        self.blocked_cost = float(blocked_cost)
        self._rows, self._cols, self._weights = self._edges()
        n = self.nx * self.ny
        # the grid's graph with an empty row for the virtual source, in CSR form once: each
        # report only fills that last row (building the whole matrix per report cost 3×
        # the search itself)
        base = csr_matrix((self._weights, (self._rows, self._cols)), shape=(n + 1, n + 1))
        base.sort_indices()
        self._base_data, self._base_indices = base.data, base.indices
        self._base_indptr = base.indptr
        self._cache: OrderedDict[bytes, np.ndarray] = OrderedDict()
        self._stacked = np.zeros((0, 0, 0))
        self._stacked_key = b""

    def _edges(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Both directions of every grid edge with its (blocked-scaled) length."""
        idx = np.arange(self.nx * self.ny).reshape(self.nx, self.ny)
        rows, cols, weights = [], [], []
        for dx, dy in _OFFSETS:
            xa, xb = max(0, -dx), self.nx - max(0, dx)
            ya, yb = max(0, -dy), self.ny - max(0, dy)
            a = idx[xa:xb, ya:yb].ravel()
            b = idx[xa + dx:xb + dx, ya + dy:yb + dy].ravel()
            length = math.hypot(dx * self.hx, dy * self.hy)
            w = np.where(self.blocked[a] | self.blocked[b], length * self.blocked_cost, length)
            rows += [a, b]
            cols += [b, a]
            weights += [w, w]
        return np.concatenate(rows), np.concatenate(cols), np.concatenate(weights)

    def distance_map(self, point: np.ndarray) -> np.ndarray:
        """Path lengths (nx·ny,) from every grid node to the horizontal ``point`` (cached)."""
        key = np.asarray(point[:2], dtype=np.float64).tobytes()
        hit = self._cache.get(key)
        if hit is not None:
            self._cache.move_to_end(key)
            return hit
        n = self.nx * self.ny
        d = np.hypot(self.nodes[:, 0] - point[0], self.nodes[:, 1] - point[1])
        seeds = np.nonzero(d <= self.near)[0]
        if seeds.size == 0:  # a report outside the arena: join it to the nearest node
            seeds = np.array([int(np.argmin(d))])
        w = np.where(self.blocked[seeds], d[seeds] * self.blocked_cost, d[seeds])
        indptr = self._base_indptr.copy()
        indptr[n + 1] = indptr[n] + seeds.size
        graph = csr_matrix(
            (np.concatenate([self._base_data, w + 1e-12]),
             np.concatenate([self._base_indices, seeds.astype(self._base_indices.dtype)]),
             indptr),
            shape=(n + 1, n + 1),
        )
        out = dijkstra(graph, directed=True, indices=n)[:n]
        self._cache[key] = out
        if len(self._cache) > CACHE_SIZE:
            self._cache.popitem(last=False)
        return out

    def maps(self, reports: np.ndarray) -> np.ndarray:
        """Distance maps (B, M, nx·ny) of batched reports (B, M, 3)."""
        b, m = reports.shape[:2]
        out = np.empty((b, m, self.nx * self.ny))
        for k in range(b):
            for j in range(m):
                out[k, j] = self.distance_map(reports[k, j])
        return out

    def distances(self, pos: np.ndarray, reports: np.ndarray) -> np.ndarray:
        """Path lengths (B, N, M) from batched positions (B, N, 3) to reports (B, M, 3)."""
        key = reports.tobytes()
        if key != self._stacked_key:  # reports change only at resets: stack their maps once
            self._stacked, self._stacked_key = self.maps(reports), key
        out = np.empty(pos.shape[:2] + reports.shape[1:2])
        _lookup(pos, reports, self._stacked, self.x0, self.y0, self.hx, self.hy,
                self.nx, self.ny, self.near, out)
        return out


@njit(cache=True)
def _lookup(
    pos: np.ndarray, reports: np.ndarray, maps: np.ndarray, x0: float, y0: float,
    hx: float, hy: float, nx: int, ny: int, near: float, out: np.ndarray,
) -> None:
    """Fill ``out`` (B, N, M) with min over the cell corners of |p − n| + D(n)."""
    B, N = pos.shape[0], pos.shape[1]
    M = reports.shape[1]
    for b in range(B):
        for i in range(N):
            px, py = pos[b, i, 0], pos[b, i, 1]
            ix = min(max(int(math.floor((px - x0) / hx)), 0), nx - 2)
            iy = min(max(int(math.floor((py - y0) / hy)), 0), ny - 2)
            for j in range(M):
                direct = math.hypot(px - reports[b, j, 0], py - reports[b, j, 1])
                best = direct if direct <= near else np.inf
                for cx in range(ix, ix + 2):
                    for cy in range(iy, iy + 2):
                        nxp = x0 + cx * hx
                        nyp = y0 + cy * hy
                        d = math.hypot(px - nxp, py - nyp) + maps[b, j, cx * ny + cy]
                        if d < best:
                            best = d
                out[b, i, j] = best


@njit(cache=True)
def straight_distances(pos: np.ndarray, reports: np.ndarray, out: np.ndarray) -> None:
    """Fill ``out`` (B, N, M) with horizontal straight-line distances to the reports."""
    B, N = pos.shape[0], pos.shape[1]
    M = reports.shape[1]
    for b in range(B):
        for i in range(N):
            for j in range(M):
                out[b, i, j] = math.hypot(pos[b, i, 0] - reports[b, j, 0],
                                          pos[b, i, 1] - reports[b, j, 1])
