"""Can the team reach every target? A grid search in the planner's own free space.

The classical pipeline plans in the world inflated by the airframe's collision radius plus
its clearance margin (``World.inflated``; OMPL asks python-fcl whether a point or segment
touches it), inside the arena less a wall margin, at cruise altitude, and its goal is the
point above the target. This check builds that same inflated :class:`~toolkit.sim.world.World`
and measures, with the exact signed-distance kernel that the tests hold equal to fcl's
answers, the free space on a horizontal grid of step ``h`` at cruise altitude:

* a node is free when its signed distance to the inflated obstacles exceeds ``h``; nodes
  join their eight neighbours with edges of Euclidean length. Every point of such an edge
  lies within ``h/√2`` of a free node, so it keeps more than ``0.29 h`` from the inflated
  obstacles: a path found here is one the planner's validity checker accepts (**sound**);
* conversely any corridor whose clearance beyond the inflation exceeds ``1.71 h`` passes
  only through free nodes, so it is found (**complete up to 1.71 h**);
* a start (after take-off) or a target is reached through the grid node nearest to it,
  which must be free (it lies within ``h/√2`` of the point, so the last leg is clear too).

Path lengths come from one multi-source Dijkstra search (``scipy.sparse.csgraph``) from the
start nodes, plus ``h·√2`` for the legs to and from the grid; a target is reachable in time
when that length at cruise speed, plus the climb to cruise altitude, fits the episode. A
grid of ``2h`` is searched first, and the grid of ``h`` only where it leaves a question open.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

from toolkit.scenario.airframes import airframe_radius
from toolkit.sim.world import World, obstacle_distance

if TYPE_CHECKING:
    from toolkit.scenario import Scenario

__all__ = ["Reach", "free_grid", "reach"]

_NEIGHBOURS = ((1, 0), (0, 1), (1, 1), (1, -1))


@dataclass(frozen=True)
class Reach:
    """What the grid search found for one scenario."""

    lengths: np.ndarray
    """(T,) shortest path length from the nearest start to each target, m (inf: none)."""
    times: np.ndarray
    """(T,) that length at cruise speed plus the climb to cruise altitude, s."""
    horizon_s: float
    """The episode's duration, s."""
    blocked_start: int | None
    """Index of a start whose node is not free (then no target is reachable), else None."""

    def problem(self, scenario: Scenario) -> tuple[str, str] | None:
        """(field, reason) of the first target that is unreachable or too far, else None."""
        if self.blocked_start is not None:
            return (f"uavs.starts[{self.blocked_start}]",
                    "no clearance at cruise altitude in the planner's inflated world")
        for k, target in enumerate(scenario.targets):
            if not math.isfinite(self.lengths[k]):
                return (f"targets[{k}]", f"target {target.id!r} is not reachable from the "
                        "start area with the planner's clearance")
            if self.times[k] > self.horizon_s:
                return (f"targets[{k}]", f"target {target.id!r} needs {self.times[k]:.1f} s "
                        f"at cruise speed, the episode lasts {self.horizon_s:.1f} s")
        return None


def free_grid(scenario: Scenario, margin: float, wall_margin: float, step: float
              ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Grid node coordinates ``xs (nx,)``, ``ys (ny,)`` and the free mask ``(nx, ny)``."""
    lo = scenario.bounds[:2, 0] + wall_margin
    hi = scenario.bounds[:2, 1] - wall_margin
    nx = max(1, int(math.floor((hi[0] - lo[0]) / step + 1e-9)) + 1)
    ny = max(1, int(math.floor((hi[1] - lo[1]) / step + 1e-9)) + 1)
    xs = lo[0] + step * np.arange(nx)
    ys = lo[1] + step * np.arange(ny)
    world = World(scenario).inflated(airframe_radius(scenario.uavs.airframe) + margin)
    free = np.ones((nx, ny), dtype=bool)
    z = scenario.uavs.cruise_altitude
    # Only nodes near an obstacle's footprint can be within ``step`` of it: each obstacle is
    # measured on its own window of the grid.
    for box in world.boxes:
        c, s = abs(math.cos(box[6])), abs(math.sin(box[6]))
        ex, ey = c * box[3] + s * box[4], s * box[3] + c * box[4]
        _block(free, xs, ys, z, (box[0] - ex, box[0] + ex, box[1] - ey, box[1] + ey), step,
               box.reshape(1, -1), _NO_CYLINDERS)
    for cyl in world.cylinders:
        r = cyl[2]
        _block(free, xs, ys, z, (cyl[0] - r, cyl[0] + r, cyl[1] - r, cyl[1] + r), step,
               _NO_BOXES, cyl.reshape(1, -1))
    return xs, ys, free


_NO_BOXES = np.zeros((0, 8))
_NO_CYLINDERS = np.zeros((0, 5))


def _block(free: np.ndarray, xs: np.ndarray, ys: np.ndarray, z: float,
           extent: tuple[float, float, float, float], step: float, boxes: np.ndarray,
           cylinders: np.ndarray) -> None:
    """Mark the nodes within ``step`` of one obstacle (footprint ``extent``) as not free."""
    x0, x1, y0, y1 = extent
    i0 = max(0, int(math.floor((x0 - step - xs[0]) / step)))
    i1 = min(len(xs), int(math.ceil((x1 + step - xs[0]) / step)) + 1)
    j0 = max(0, int(math.floor((y0 - step - ys[0]) / step)))
    j1 = min(len(ys), int(math.ceil((y1 + step - ys[0]) / step)) + 1)
    if i0 >= i1 or j0 >= j1:
        return
    gx, gy = np.meshgrid(xs[i0:i1], ys[j0:j1], indexing="ij")
    pts = np.stack([gx.ravel(), gy.ravel(), np.full(gx.size, z)], axis=1)
    near = obstacle_distance(pts, boxes, cylinders) <= step
    free[i0:i1, j0:j1] &= ~near.reshape(gx.shape)


def _graph(free: np.ndarray, step: float) -> coo_matrix:
    """The 8-neighbour graph of the free nodes, edges weighted by length."""
    nx, ny = free.shape
    index = np.arange(nx * ny).reshape(nx, ny)
    rows, cols, weights = [], [], []
    for dx, dy in _NEIGHBOURS:
        x0, x1 = 0, nx - dx
        y0, y1 = max(0, -dy), ny - max(0, dy)
        a = free[x0:x1, y0:y1] & free[x0 + dx:x1 + dx, y0 + dy:y1 + dy]
        rows.append(index[x0:x1, y0:y1][a])
        cols.append(index[x0 + dx:x1 + dx, y0 + dy:y1 + dy][a])
        weights.append(np.full(int(a.sum()), step * math.hypot(dx, dy)))
    r, c, w = (np.concatenate(v) for v in (rows, cols, weights))
    return coo_matrix((w, (r, c)), shape=(nx * ny, nx * ny))


def _nearest(xs: np.ndarray, ys: np.ndarray, p: tuple[float, ...], step: float
             ) -> tuple[int, int] | None:
    """Grid indices of the node nearest to p's ground point; None when p is off the grid."""
    i = int(round((p[0] - xs[0]) / step))
    j = int(round((p[1] - ys[0]) / step))
    if not (0 <= i < len(xs) and 0 <= j < len(ys)):
        return None
    if math.hypot(xs[i] - p[0], ys[j] - p[1]) > step / math.sqrt(2.0) + 1e-9:
        return None
    return i, j


def _search(scenario: Scenario, margin: float, wall_margin: float, step: float
            ) -> tuple[np.ndarray, int | None]:
    """Path lengths (T,) on the grid of one step (inf: not reached), and a blocked start."""
    xs, ys, free = free_grid(scenario, margin, wall_margin, step)
    ny = len(ys)
    n = len(scenario.targets)
    sources = []
    for i, start in enumerate(scenario.uavs.starts):
        node = _nearest(xs, ys, start.position, step)
        if node is None or not free[node]:
            return np.full(n, np.inf), i
        sources.append(node[0] * ny + node[1])
    goals = []
    for target in scenario.targets:
        node = _nearest(xs, ys, target.position, step)
        goals.append(-1 if node is None or not free[node] else node[0] * ny + node[1])
    lengths = np.full(n, np.inf)
    if any(g >= 0 for g in goals):
        dist = dijkstra(_graph(free, step), directed=False, indices=sources, min_only=True)
        for k, g in enumerate(goals):
            if g >= 0:
                # the legs from the start to its node and from the target's node: <= step/√2
                lengths[k] = dist[g] + step * math.sqrt(2.0)
    return lengths, None


def reach(scenario: Scenario, margin: float = 0.3, wall_margin: float = 0.5,
          step: float = 0.2) -> Reach:
    """Shortest clear paths from the team's starts to each target (see the module doc).

    A grid of twice the step is searched first (a quarter of the nodes; its paths are just
    as sound); the grid of ``step`` is searched only when that one leaves a target
    unreached or too far.
    """
    uavs = scenario.uavs
    horizon = scenario.timing.max_steps * scenario.timing.decision_dt

    def times(lengths: np.ndarray) -> np.ndarray:
        return (lengths + uavs.cruise_altitude) / uavs.cruise_speed

    lengths, blocked = _search(scenario, margin, wall_margin, 2.0 * step)
    if blocked is None and bool(np.all(times(lengths) <= horizon)):
        return Reach(lengths, times(lengths), horizon, blocked_start=None)
    fine, blocked = _search(scenario, margin, wall_margin, step)
    lengths = np.minimum(lengths, fine)
    return Reach(lengths, times(lengths), horizon, blocked_start=blocked)
