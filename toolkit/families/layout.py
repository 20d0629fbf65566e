"""Turning drawn parameters into a scenario mapping: starts, targets, obstacles, disturbances.

Every function here takes the draw's generator and returns plain data (lists and dicts of
floats rounded to the millimetre), so :func:`toolkit.scenario.scenario_from_dict` then runs
every check a hand-written scenario file gets. A placement that cannot be made raises
:class:`DrawRejectedError`, naming the family field whose constraint failed; the draw loop counts it
and tries again.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from toolkit.families.model import Area, Distribution, Family

__all__ = ["DrawRejectedError", "draw_value", "mm", "obstacles", "starts", "targets"]


class DrawRejectedError(Exception):
    """A draw that broke one constraint: the family field and the reason."""

    def __init__(self, field: str, reason: str) -> None:
        self.field = field
        self.reason = reason
        super().__init__(f"{field}: {reason}")


def mm(x: float) -> float:
    """A length rounded to the millimetre (as every drawn coordinate is)."""
    return round(float(x), 3) + 0.0


def height_and_centre(value: float) -> tuple[float, float]:
    """A height and its half, both whole millimetres, so a box's bottom is exactly z = 0."""
    half = mm(value / 2)
    return 2.0 * half, half


def draw_value(dist: Distribution, rng: np.random.Generator) -> float:
    """One value of a distribution."""
    v = dist.values
    if dist.kind == "fixed":
        return v[0]
    if dist.kind == "uniform":
        return float(rng.uniform(v[0], v[1])) if v[1] > v[0] else v[0]
    if dist.kind == "integers":
        return float(rng.integers(int(v[0]), int(v[1]) + 1))
    return float(v[int(rng.integers(len(v)))])


# ---------------------------------------------------------------------------------- team
def starts(family: Family, n: int, arena: tuple[tuple[float, float], ...]) -> list[dict]:
    """``n`` start poses on a grid in the start area, facing the arena's centre."""
    area = family.team.start_area
    assert area is not None
    s = family.team.spacing
    cols = math.ceil(math.sqrt(n))
    rows = math.ceil(n / cols)
    width, depth = area.x[1] - area.x[0], area.y[1] - area.y[0]
    if (cols - 1) * s > width + 1e-9 or (rows - 1) * s > depth + 1e-9:
        raise DrawRejectedError("team.start_area", f"{n} UAVs at spacing {s:g} m need "
                       f"{(cols - 1) * s:g} × {(rows - 1) * s:g} m, the area is "
                       f"{width:g} × {depth:g} m")
    x0 = area.x[0] + (width - (cols - 1) * s) / 2
    y0 = area.y[0] + (depth - (rows - 1) * s) / 2
    cx, cy = (arena[0][0] + arena[0][1]) / 2, (arena[1][0] + arena[1][1]) / 2
    out = []
    for k in range(n):
        x, y = x0 + s * (k % cols), y0 + s * (k // cols)
        yaw = math.degrees(math.atan2(cy - y, cx - x))
        out.append({"position": [mm(x), mm(y), 0.0], "yaw_deg": round(yaw, 1)})
    return out


# ------------------------------------------------------------------------------- targets
def _target_area(family: Family, arena: tuple[tuple[float, float], ...]) -> Area:
    """The rectangle targets are drawn in."""
    if family.targets.area is not None:
        return family.targets.area
    e = family.targets.edge
    return Area(x=(arena[0][0] + e, arena[0][1] - e), y=(arena[1][0] + e, arena[1][1] - e))


def targets(family: Family, p: dict[str, float], n_uavs: int,
            arena: tuple[tuple[float, float], ...], start_centre: np.ndarray,
            rng: np.random.Generator) -> list[dict]:
    """Drawn targets: positions, classes, threat zones and reports (motion added later)."""
    lay = family.targets
    if "target_count" in p:
        n = int(p["target_count"])
    else:
        n = max(1, round(p.get("targets_per_uav", 2.0 / 3.0) * n_uavs))
    share = p.get("high_share", 0.5)
    n_high = min(n, max(1 if share > 0 else 0, round(share * n)))
    if 0 < share < 1 and n >= 2:
        n_high = min(n_high, n - 1)
    area = _target_area(family, arena)
    placed: list[np.ndarray] = []
    for _ in range(n):
        cand = np.stack([rng.uniform(*area.x, size=64), rng.uniform(*area.y, size=64)], 1)
        ok = np.linalg.norm(cand - start_centre, axis=1) >= lay.min_start_distance
        for q in placed:
            ok &= np.linalg.norm(cand - q, axis=1) >= lay.min_separation
        if not ok.any():
            raise DrawRejectedError(
                "targets.min_separation",
                f"no room for target {len(placed) + 1} of {n} (min_start_distance "
                f"{lay.min_start_distance:g} m, min_separation {lay.min_separation:g} m)")
        placed.append(cand[int(np.argmax(ok))])
    out = []
    for k, q in enumerate(placed):
        cls = "high" if k < n_high else "low"
        spec = lay.classes.get(cls)
        if spec is None:
            raise DrawRejectedError(f"targets.classes.{cls}", f"needed for a {cls}-value target")
        out.append({
            "id": f"{cls}{k:02d}", "value_class": cls, "value": spec.value,
            "required_uavs": spec.required_uavs, "position": [mm(q[0]), mm(q[1]), 0.0],
            "threat_radius": mm(spec.threat_radius * p.get("threat_scale", 1.0)),
            "report": {"position": None, "sigma": mm(p.get("report_sigma", 1.0))},
        })
    return out


def patrol(family: Family, position: list[float], speed: float,
           arena: tuple[tuple[float, float], ...], rng: np.random.Generator) -> dict:
    """A looping waypoint route of ``route_legs`` legs from ``position``, inside the arena."""
    lay = family.targets
    e = lay.edge
    pts, here = [], np.asarray(position[:2], dtype=float)
    for _ in range(lay.route_legs):
        for _try in range(32):
            ang = rng.uniform(0.0, 2.0 * math.pi)
            nxt = here + lay.route_length * np.array([math.cos(ang), math.sin(ang)])
            if (arena[0][0] + e <= nxt[0] <= arena[0][1] - e
                    and arena[1][0] + e <= nxt[1] <= arena[1][1] - e):
                break
        else:
            raise DrawRejectedError("targets.route_length",
                                    "a patrol leg does not fit in the arena")
        pts.append([mm(nxt[0]), mm(nxt[1]), 0.0])
        here = nxt
    return {"type": "waypoints", "points": pts, "speed": mm(speed), "loop": True}


# ----------------------------------------------------------------------------- obstacles
def _segments_distance(q: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance from points q (K,2) to the segment a-b."""
    ab = b - a
    t = np.clip(((q - a) @ ab) / max(float(ab @ ab), 1e-12), 0.0, 1.0)
    return np.linalg.norm(q - (a + t[:, None] * ab), axis=1)


def _keepouts(family: Family, target_list: list[dict], start_area: Area | None,
              start_points: np.ndarray) -> tuple[list[tuple[np.ndarray, np.ndarray, float]],
                                                 tuple[float, float, float, float] | None]:
    """Segments (a, b, distance) obstacles must keep clear of, and the start rectangle."""
    lay = family.obstacles
    segs = []
    for t in target_list:
        nodes = [np.asarray(t["position"][:2])]
        motion = t.get("motion") or {}
        nodes += [np.asarray(p[:2]) for p in motion.get("points", [])]
        if len(nodes) > 1:
            nodes.append(nodes[0])
        segs += [(nodes[k], nodes[min(k + 1, len(nodes) - 1)], lay.clear_target)
                 for k in range(max(1, len(nodes) - 1))]
    if start_area is not None:
        rect = (start_area.x[0], start_area.x[1], start_area.y[0], start_area.y[1])
    else:
        rect = (float(start_points[:, 0].min()), float(start_points[:, 0].max()),
                float(start_points[:, 1].min()), float(start_points[:, 1].max()))
    return segs, rect


def _clear(cand: np.ndarray, reach: np.ndarray, segs: list, rect: tuple[float, ...],
           clear_start: float) -> np.ndarray:
    """Which candidate centres (K,2) with footprint radii ``reach`` keep the clear zones."""
    ok = np.ones(len(cand), dtype=bool)
    for a, b, d in segs:
        ok &= _segments_distance(cand, a, b) - reach >= d
    dx = np.maximum(0.0, np.maximum(rect[0] - cand[:, 0], cand[:, 0] - rect[1]))
    dy = np.maximum(0.0, np.maximum(rect[2] - cand[:, 1], cand[:, 1] - rect[3]))
    ok &= np.hypot(dx, dy) - reach >= clear_start
    return ok


def _scatter(family: Family, p: dict[str, Any], arena: tuple[tuple[float, float], ...],
             segs: list, rect: tuple[float, ...], rng: np.random.Generator) -> list[dict]:
    """Cylinders and boxes at random, keeping gaps, clear zones and the walls."""
    lay, given = family.obstacles, p["_dists"]
    area = (arena[0][1] - arena[0][0]) * (arena[1][1] - arena[1][0])
    count = int(p["obstacle_count"]) if "obstacle_count" in p else None
    fill_goal = p.get("obstacle_fill", 0.0) * area
    out: list[dict] = []
    centres: list[np.ndarray] = []
    radii: list[float] = []
    filled = 0.0
    while (len(out) < count) if count is not None else (filled < fill_goal - 1e-9):
        box = lay.kind == "boxes" or (lay.kind == "mixed" and rng.uniform() < lay.box_share)
        height, half = height_and_centre(draw_value(given["obstacle_height"], rng)
                                         if "obstacle_height" in given else 8.0)
        if box:
            side = given.get("box_side")
            sx = mm(draw_value(side, rng)) if side else 4.0
            sy = mm(draw_value(side, rng)) if side else 4.0
            reach, foot = math.hypot(sx, sy) / 2, sx * sy
        else:
            rad = given.get("obstacle_radius")
            r = mm(draw_value(rad, rng)) if rad else 0.5
            reach, foot = r, math.pi * r * r
        m = reach + lay.wall_gap
        if arena[0][1] - arena[0][0] < 2 * m or arena[1][1] - arena[1][0] < 2 * m:
            raise DrawRejectedError("obstacles.wall_gap", "an obstacle does not fit in the arena")
        k = lay.place_tries
        cand = np.stack([rng.uniform(arena[0][0] + m, arena[0][1] - m, size=k),
                         rng.uniform(arena[1][0] + m, arena[1][1] - m, size=k)], axis=1)
        ok = _clear(cand, np.full(k, reach), segs, rect, lay.clear_start)
        if centres:
            c, r_ = np.asarray(centres), np.asarray(radii)
            gaps = np.linalg.norm(cand[:, None, :] - c[None], axis=2) - r_[None] - reach
            ok &= (gaps >= lay.min_gap).all(axis=1)
        if not ok.any():
            raise DrawRejectedError("obstacles.min_gap", f"no room for obstacle {len(out) + 1} in "
                           f"{k} tries (min_gap {lay.min_gap:g} m, clear_start "
                           f"{lay.clear_start:g} m, clear_target {lay.clear_target:g} m)")
        x, y = cand[int(np.argmax(ok))]
        ident = f"o{len(out) + 1:03d}"
        if box:
            out.append({"id": ident, "type": "box", "center": [mm(x), mm(y), half],
                        "size": [sx, sy, height], "yaw_deg": 0.0})
        else:
            out.append({"id": ident, "type": "cylinder", "center": [mm(x), mm(y)],
                        "radius": r, "height": height})
        centres.append(np.array([x, y]))
        radii.append(reach)
        filled += foot
    return out


def _even_mm(x: float, up: bool = False) -> float:
    """``x`` rounded down (or up) to a whole number of 2 mm."""
    return (math.ceil(x * 500 - 1e-6) if up else math.floor(x * 500 + 1e-6)) / 500


def _street_grid(family: Family, p: dict[str, Any], arena: tuple[tuple[float, float], ...],
                 segs: list, rect: tuple[float, ...], rng: np.random.Generator) -> list[dict]:
    """Square blocks of side ``block_size`` between streets of ``street_width``, a random
    phase; a block that would break a clear zone is left empty (a square)."""
    lay, given = family.obstacles, p["_dists"]
    block, street = p["block_size"], p["street_width"]
    pitch = block + street
    out = []
    lo_x, lo_y = arena[0][0] + lay.wall_gap, arena[1][0] + lay.wall_gap
    hi_x, hi_y = arena[0][1] - lay.wall_gap, arena[1][1] - lay.wall_gap
    phase = rng.uniform(0.0, pitch, size=2)
    xs = np.arange(lo_x + phase[0] - pitch, hi_x, pitch)
    ys = np.arange(lo_y + phase[1] - pitch, hi_y, pitch)
    for x0 in xs:
        for y0 in ys:
            # edges on a 2 mm grid, so that the centre and the size are whole millimetres
            bx0, bx1 = _even_mm(max(x0, lo_x), up=True), _even_mm(min(x0 + block, hi_x))
            by0, by1 = _even_mm(max(y0, lo_y), up=True), _even_mm(min(y0 + block, hi_y))
            if bx1 - bx0 < 1.0 or by1 - by0 < 1.0:
                continue
            cx, cy = (bx0 + bx1) / 2, (by0 + by1) / 2
            reach = math.hypot(bx1 - bx0, by1 - by0) / 2
            if not _clear(np.array([[cx, cy]]), np.array([reach]), segs, rect,
                          lay.clear_start)[0]:
                continue
            height, half = height_and_centre(draw_value(given["obstacle_height"], rng)
                                             if "obstacle_height" in given else 10.0)
            out.append({"id": f"b{len(out) + 1:03d}", "type": "box",
                        "center": [mm(cx), mm(cy), half],
                        "size": [mm(bx1 - bx0), mm(by1 - by0), height], "yaw_deg": 0.0})
    return out


def obstacles(family: Family, p: dict[str, Any], arena: tuple[tuple[float, float], ...],
              target_list: list[dict], start_points: np.ndarray,
              rng: np.random.Generator) -> list[dict]:
    """The draw's obstacles, by the family's layout kind (``base`` is handled by the caller)."""
    kind = family.obstacles.kind
    if kind == "none":
        return []
    segs, rect = _keepouts(family, target_list, family.team.start_area, start_points)
    if kind == "street_grid":
        return _street_grid(family, p, arena, segs, rect, rng)
    return _scatter(family, p, arena, segs, rect, rng)
