"""Search patterns: boustrophedon (lawnmower) area sweeps and an expanding-square local search.

Lane spacing is the camera footprint width at cruise altitude (paper Eq. 9,
``2·z·tan(σ/2)``) times ``1 − overlap``.

* `sweep_lanes`: the arena (minus the wall margin) is cut into one vertical strip per UAV;
  each strip is swept by lanes along y, spaced in x, alternating direction. Lanes are cut
  where they cross inflated obstacles or keep-out zones (free intervals found by sampling
  the planning space), so every waypoint is free; the pipeline connects consecutive
  waypoints straight where that is free and through the planner otherwise.
* `expanding_square`: the standard search-and-rescue pattern around a reported position,
  centre first: legs of 1, 1, 2, 2, 3, 3, … spacings turning 90° each time, out to a
  radius of ``search_sigmas·σ`` (at least one spacing). Its legs are straight, which matters
  with a body-mounted camera: on straight legs the footprint only shifts along the track
  (forward tilt against drag), it does not swing sideways as on a spiral's continuous turn.
  The k-th UAV of a team searching the same report flies the pattern turned by k·360°/n, so
  the team sweeps different sides first. Parallel legs are one spacing apart; the worst
  point (between a ring's corner and the next ring) lies 1/(1+√2)·√2 ≈ 0.586 spacings from
  a leg, so an overlap of at least 0.15 leaves no gap between footprints (the default 0.2
  does not).
"""

from __future__ import annotations

import math
from typing import Annotated

import numpy as np
from pydantic import Field

from baselines.paths import PlanningSpace
from toolkit.config import Settings


class SearchConfig(Settings):
    """Spacing and extent of search patterns."""

    overlap: Annotated[float, Field(ge=0.0, lt=1.0)] = 0.2
    """Fraction of the footprint width shared by neighbouring lanes (0 = edge to edge)."""
    search_sigmas: float = 2.5
    """Radius of the local search around a report, in report standard deviations."""
    min_search_radius: float = 1.0
    """Smallest local-search radius, m (used when the report is exact)."""
    sample_ds: Annotated[float, Field(gt=0.0)] = 0.25
    """Spacing of the samples used to cut lanes at obstacles, m."""


def lane_spacing(footprint: float, cfg: SearchConfig) -> float:
    """Distance between neighbouring lanes, m."""
    return footprint * (1.0 - cfg.overlap)


def search_radius(sigma: float, cfg: SearchConfig) -> float:
    """Radius of the local search for a report with standard deviation ``sigma``, m."""
    return max(cfg.min_search_radius, cfg.search_sigmas * float(sigma))


def detection_probability(radius: float, sigma: float) -> float:
    """P(target within ``radius`` of its report) for an isotropic 2-D Gaussian error.

    The radial error of N(0, σ²I₂) is Rayleigh: P(r ≤ R) = 1 − exp(−R²/(2σ²)); 1 when σ = 0.
    """
    if sigma <= 0.0:
        return 1.0
    return 1.0 - math.exp(-(radius**2) / (2.0 * sigma**2))


def expanding_square(
    centre: np.ndarray, spacing: float, radius: float, rotation: float = 0.0
) -> np.ndarray:
    """Waypoints (K, 3) of an expanding square around ``centre`` (3,), out to ``radius``."""
    c, s = math.cos(rotation), math.sin(rotation)
    dirs = [np.array([c, s]), np.array([-s, c]), np.array([-c, -s]), np.array([s, -c])]
    pts = [np.asarray(centre, dtype=float)[:2]]
    # after 4·c legs (lengths 1, 1, 2, 2, …, 2c spacings) the legs tile the square of
    # half-width c·spacing with lanes one spacing apart; one more leg closes its last side
    rings = int(math.ceil(radius / spacing + 0.5))
    for k in range(4 * rings + 1):
        pts.append(pts[-1] + dirs[k % 4] * (k // 2 + 1) * spacing)
    out = np.zeros((len(pts), 3))
    out[:, :2] = pts
    out[:, 2] = centre[2]
    return out


def _free_intervals(space: PlanningSpace, a: np.ndarray, b: np.ndarray, ds: float) -> list:
    """Free sub-segments [(p, q), ...] of the segment a → b, found by sampling every ds."""
    length = float(np.linalg.norm(b - a))
    n = max(2, int(math.ceil(length / ds)) + 1)
    ts = np.linspace(0.0, 1.0, n)
    pts = a + ts[:, None] * (b - a)
    ok = np.array([space.point_valid(p) for p in pts])
    out = []
    i = 0
    while i < n:
        if not ok[i]:
            i += 1
            continue
        j = i
        while j + 1 < n and ok[j + 1]:
            j += 1
        if j > i:
            out.append((pts[i], pts[j]))
        i = j + 1
    return out


def sweep_lanes(
    space: PlanningSpace, spacing: float, n_strips: int, strip: int, cfg: SearchConfig
) -> np.ndarray:
    """Boustrophedon waypoints (K, 3) of strip ``strip`` of ``n_strips`` (lanes along y).

    The altitude is the middle of the planning band. Lanes start at the strip's west edge.
    """
    b = space.bounds
    z = 0.5 * (b[2, 0] + b[2, 1])
    width = (b[0, 1] - b[0, 0]) / n_strips
    x0 = b[0, 0] + strip * width
    xs = np.arange(x0 + spacing / 2, x0 + width, spacing)
    pts: list[np.ndarray] = []
    for k, x in enumerate(xs):
        lo = np.array([x, b[1, 0], z])
        hi = np.array([x, b[1, 1], z])
        a, c = (lo, hi) if k % 2 == 0 else (hi, lo)
        for p, q in _free_intervals(space, a, c, cfg.sample_ds):
            pts.extend([p, q])
    return np.array(pts).reshape(-1, 3)


def truncate_polyline(points: np.ndarray, length: float) -> np.ndarray:
    """The leading part of a polyline (K, 3) that stops soon after ``length`` metres."""
    if len(points) < 2:
        return points
    seg = np.linalg.norm(np.diff(points, axis=0), axis=1)
    keep = int(np.searchsorted(np.cumsum(seg), length)) + 2
    return points[: min(len(points), keep)]
