"""Exact shortest 2-D paths among convex polygonal obstacles (visibility graph + Dijkstra).

Used as the optimum that the OMPL planner's paths are compared against. Obstacles are the
horizontal cross-sections, at the planning altitude, of an (already inflated) world:

* a yawed box becomes its rectangle (the inflated world's boxes have sharp corners, so this
  is exactly the region the planner avoids);
* a cylinder or keep-out disc of radius R becomes the regular ``n``-gon *circumscribed*
  about the disc (vertices at R/cos(π/n)). It contains the disc, so its optimum is at most
  about R·(sec(π/n) − 1) longer per wrapped disc than the disc optimum; with the default
  n = 32 that is 0.5 % of R.

The shortest path among polygons runs through polygon vertices, so the graph of mutually
visible vertices (plus start and goal) holds it. A segment is blocked when it crosses the
interior of a convex polygon (Cyrus-Beck clipping gives an interval of positive length).
"""

from __future__ import annotations

import math

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from toolkit.errors import PlanningError

#: Vertices of the polygon that replaces a disc.
DISC_SIDES = 32
#: Polygon vertices are pushed out by this much (m) so that edges along a polygon's own
#: boundary are not seen as entering it.
VERTEX_OFFSET = 1e-6


def box_polygon(cx: float, cy: float, hx: float, hy: float, yaw: float) -> np.ndarray:
    """Corners (4, 2), counter-clockwise, of a rectangle with half sizes and yaw (rad)."""
    c, s = math.cos(yaw), math.sin(yaw)
    local = np.array([[hx, hy], [-hx, hy], [-hx, -hy], [hx, -hy]])
    rot = np.array([[c, -s], [s, c]])
    return local @ rot.T + np.array([cx, cy])


def disc_polygon(cx: float, cy: float, radius: float, sides: int = DISC_SIDES) -> np.ndarray:
    """Vertices (sides, 2), counter-clockwise, of the n-gon circumscribed about a disc."""
    ang = 2.0 * math.pi * (np.arange(sides) + 0.5) / sides
    rv = radius / math.cos(math.pi / sides)
    return np.column_stack([cx + rv * np.cos(ang), cy + rv * np.sin(ang)])


def world_polygons(
    boxes: np.ndarray,
    cylinders: np.ndarray,
    z_low: float,
    z_high: float,
    discs: np.ndarray | None = None,
) -> list[np.ndarray]:
    """Cross-section polygons of obstacles spanning the band ``[z_low, z_high]``.

    ``boxes (Kb,8)`` and ``cylinders (Kc,5)`` are packed world rows (already inflated);
    ``discs (Kd,3)`` rows ``cx, cy, radius`` are extra keep-out zones. Obstacles that do not
    span the whole band are dropped (the comparison then does not apply to them; see
    `band_is_prismatic`).
    """
    polys: list[np.ndarray] = []
    for cx, cy, cz, hx, hy, hz, yaw, _ in np.asarray(boxes).reshape(-1, 8):
        if cz - hz <= z_low and cz + hz >= z_high:
            polys.append(box_polygon(cx, cy, hx, hy, yaw))
    for cx, cy, r, z0, z1 in np.asarray(cylinders).reshape(-1, 5):
        if z0 <= z_low and z1 >= z_high:
            polys.append(disc_polygon(cx, cy, r))
    if discs is not None:
        for cx, cy, r in np.asarray(discs).reshape(-1, 3):
            polys.append(disc_polygon(cx, cy, r))
    return polys


def band_is_prismatic(
    boxes: np.ndarray, cylinders: np.ndarray, z_low: float, z_high: float
) -> bool:
    """Whether every obstacle either spans the band or lies wholly outside it."""
    for row in np.asarray(boxes).reshape(-1, 8):
        lo, hi = row[2] - row[5], row[2] + row[5]
        if not (lo <= z_low and hi >= z_high) and not (hi < z_low or lo > z_high):
            return False
    for z0, z1 in np.asarray(cylinders).reshape(-1, 5)[:, 3:5]:
        if not (z0 <= z_low and z1 >= z_high) and not (z1 < z_low or z0 > z_high):
            return False
    return True


def _outward(poly: np.ndarray, offset: float) -> np.ndarray:
    centre = poly.mean(axis=0)
    d = poly - centre
    return poly + offset * d / np.linalg.norm(d, axis=1, keepdims=True)


def _blocked(a: np.ndarray, b: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """For segment batches a (E,2) → b (E,2): whether each crosses the polygon's interior."""
    d = b - a
    t0 = np.zeros(len(a))
    t1 = np.ones(len(a))
    inside_all = np.ones(len(a), dtype=bool)
    nv = len(poly)
    for k in range(nv):
        p, q = poly[k], poly[(k + 1) % nv]
        edge = q - p
        normal = np.array([edge[1], -edge[0]])  # outward for counter-clockwise polygons
        num = (a - p) @ normal  # > 0: start outside this half-plane
        den = d @ normal
        parallel = np.abs(den) < 1e-15
        inside_all &= ~(parallel & (num >= 0.0))
        with np.errstate(divide="ignore", invalid="ignore"):
            t = -num / den
        entering = ~parallel & (den < 0)
        leaving = ~parallel & (den > 0)
        t0 = np.where(entering, np.maximum(t0, t), t0)
        t1 = np.where(leaving, np.minimum(t1, t), t1)
    return inside_all & (t1 - t0 > 1e-9)


def _point_inside(p: np.ndarray, poly: np.ndarray) -> bool:
    nv = len(poly)
    for k in range(nv):
        e = poly[(k + 1) % nv] - poly[k]
        if (p - poly[k]) @ np.array([e[1], -e[0]]) > 0.0:
            return False
    return True


def shortest_path_2d(
    start: np.ndarray, goal: np.ndarray, polygons: list[np.ndarray]
) -> tuple[float, np.ndarray]:
    """Length and vertices (K, 2) of the shortest path among convex polygons.

    Raises PlanningError when start or goal lies inside a polygon or no path exists.
    """
    s = np.asarray(start, dtype=float)[:2]
    g = np.asarray(goal, dtype=float)[:2]
    for poly in polygons:
        for name, p in (("start", s), ("goal", g)):
            if _point_inside(p, poly):
                raise PlanningError(f"visibility graph: {name} {p.tolist()} inside an obstacle")
    nodes = [s, g] + [_outward(p, VERTEX_OFFSET) for p in polygons]
    pts = np.vstack([np.atleast_2d(n) for n in nodes])
    n = len(pts)
    ii, jj = np.triu_indices(n, k=1)
    a, b = pts[ii], pts[jj]
    free = np.ones(len(ii), dtype=bool)
    for poly in polygons:
        free &= ~_blocked(a, b, poly)
    w = np.linalg.norm(b - a, axis=1)
    ii, jj, w = ii[free], jj[free], w[free]
    graph = csr_matrix((np.r_[w, w], (np.r_[ii, jj], np.r_[jj, ii])), shape=(n, n))
    dist, pred = dijkstra(graph, indices=0, return_predecessors=True)
    if not np.isfinite(dist[1]):
        raise PlanningError("visibility graph: goal not reachable")
    order = [1]
    while order[-1] != 0:
        order.append(int(pred[order[-1]]))
    return float(dist[1]), pts[order[::-1]]
