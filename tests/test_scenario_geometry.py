"""Scenario geometry checks: arena bounds, obstacles (yawed boxes, cylinders), starts, ids."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scenario_cases import accept, reject, set_

from toolkit.scenario.checks import airframe_radius, obstacle_signed_distance

CYL = {"id": "c1", "type": "cylinder", "center": [10.0, 10.0], "radius": 2.0, "height": 5.0}


def _box(yaw: float, center: tuple[float, float] = (10.0, 10.0)) -> dict:
    """A 4 m × 1 m × 4 m box standing on the ground, turned by ``yaw`` degrees."""
    return {
        "id": "b1",
        "type": "box",
        "center": [*center, 2.0],
        "size": [4.0, 1.0, 4.0],
        "yaw_deg": yaw,
    }


# -------------------------------------------------------------------------- distances
def test_signed_distance_to_a_yawed_box_is_exact() -> None:
    s = accept(set_("obstacles", [_box(90.0)]))
    box = s.obstacles[0]  # turned 90°: spans x 9.5..10.5, y 8..12
    assert obstacle_signed_distance(np.array([12.5, 10.0, 1.0]), box) == pytest.approx(2.0)
    assert obstacle_signed_distance(np.array([10.0, 14.0, 1.0]), box) == pytest.approx(2.0)
    assert obstacle_signed_distance(np.array([10.0, 10.0, 1.0]), box) == pytest.approx(-0.5)
    assert obstacle_signed_distance(np.array([10.0, 10.0, 7.0]), box) == pytest.approx(3.0)
    corner = np.array([10.5 + 3.0, 12.0 + 4.0, 2.0])
    assert obstacle_signed_distance(corner, box) == pytest.approx(5.0)


def test_signed_distance_to_a_cylinder_is_exact() -> None:
    s = accept(set_("obstacles", [CYL]))
    cyl = s.obstacles[0]
    assert obstacle_signed_distance(np.array([13.0, 14.0, 1.0]), cyl) == pytest.approx(3.0)
    assert obstacle_signed_distance(np.array([10.5, 10.0, 1.0]), cyl) == pytest.approx(-1.0)
    assert obstacle_signed_distance(np.array([10.0, 10.0, 9.0]), cyl) == pytest.approx(4.0)
    above_rim = np.array([10.0 + 2.0 + 3.0, 10.0, 5.0 + 4.0])
    assert obstacle_signed_distance(above_rim, cyl) == pytest.approx(5.0)


# ------------------------------------------------------------------------------ targets
def test_target_inside_a_yawed_box() -> None:
    # On the long axis of a box turned 30°, outside the same box unturned.
    p = [10.0 + 1.8 * math.cos(math.radians(30)), 10.0 + 1.8 * math.sin(math.radians(30)), 0.0]

    def edit(d: dict, yaw: float) -> None:
        d["obstacles"] = [_box(yaw)]
        d["targets"][0]["position"] = p

    reject(lambda d: edit(d, 30.0), "targets[0].position", "lies inside obstacle 'b1'")
    assert accept(lambda d: edit(d, 0.0)).targets[0].position == tuple(p)


def test_target_inside_a_cylinder() -> None:
    def edit(d: dict, x: float) -> None:
        d["obstacles"] = [CYL]
        d["targets"][0]["position"] = [x, 10.0, 0.0]

    reject(lambda d: edit(d, 11.9), "targets[0].position", "lies inside obstacle 'c1'")
    accept(lambda d: edit(d, 12.1))


def test_target_on_a_roof_is_allowed() -> None:
    def edit(d: dict) -> None:
        d["obstacles"] = [CYL]
        d["targets"][0]["position"] = [10.0, 10.0, 5.5]

    accept(edit)


def test_objects_outside_the_arena() -> None:
    reject(
        set_("targets.0.position", [25.0, 5.0, 0.0]),
        "targets[0].position",
        "lies outside the arena (x = 25 m, arena x 0..20 m)",
    )
    reject(set_("targets.0.position", [5.0, 5.0, 9.0]), "targets[0].position", "z = 9 m")
    reject(
        set_("targets.0.report", {"position": [5.0, -1.0, 0.0], "sigma": 1.0}),
        "targets[0].report.position",
        "y = -1 m",
    )
    reject(
        set_("uavs.starts.1.position", [8.0, 21.0, 0.0]),
        "uavs.starts[1].position",
        "lies outside the arena",
    )
    reject(
        set_(
            "targets.0.motion", {"type": "waypoints", "points": [[5.0, 5.0, 0.0], [30.0, 5.0, 0.0]]}
        ),
        "targets[0].motion.points[1]",
        "x = 30 m",
    )


def test_yawed_box_footprint_must_fit_the_arena() -> None:
    # Unturned, the 4 m box at x = 18 spans x 16..20 and fits; turned 45° it spans ±1.77 m in x
    # but, placed at x = 18.5, it still fits, while at x = 19.0 its corner crosses x = 20.
    accept(set_("obstacles", [_box(0.0, (18.0, 10.0))]))
    accept(set_("obstacles", [_box(45.0, (18.2, 10.0))]))
    reject(
        set_("obstacles", [_box(45.0, (18.5, 10.0))]),
        "obstacles[0]",
        "extends outside the arena (x 16.7322..20.2678 m",
    )


def test_cylinder_footprint_must_fit_the_arena() -> None:
    reject(
        set_("obstacles", [{**CYL, "center": [10.0, 19.0]}]),
        "obstacles[0]",
        "obstacle 'c1' extends outside the arena (y 17..21 m",
    )


def test_box_below_the_ground() -> None:
    reject(
        set_("obstacles.0.center", [10.0, 10.0, 1.0]),
        "obstacles[0].center",
        "reaches below the ground (bottom z = -1 m)",
    )


def test_waypoint_route_through_an_obstacle() -> None:
    motion = {"type": "waypoints", "points": [[15.0, 5.0, 0.0], [5.0, 15.0, 0.0]], "loop": False}

    def edit(d: dict, loop: bool) -> None:
        d["targets"][0]["position"] = [5.0, 5.0, 0.0]
        d["targets"][0]["motion"] = {**motion, "loop": loop}
        d["obstacles"] = [{**CYL, "radius": 1.0}]

    # (15,5) → (5,15) passes (10,10), the cylinder's axis; the first leg (y = 5) is clear.
    reject(
        lambda d: edit(d, False),
        "targets[0].motion.points[1]",
        "the route to this point passes through obstacle 'c1'",
    )

    def looping(d: dict) -> None:
        d["targets"][0]["position"] = [15.0, 15.0, 0.0]
        d["targets"][0]["motion"] = {
            "type": "waypoints",
            "points": [[15.0, 5.0, 0.0], [5.0, 5.0, 0.0]],
        }
        d["obstacles"] = [{**CYL, "radius": 1.0}]

    # the legs run along x = 15 and y = 5; only the loop's way back (5,5) → (15,15) hits c1
    reject(looping, "targets[0].motion.loop", "the route back to the start passes through")
    accept(set_("targets.0.motion", {"type": "constant_velocity", "velocity": [0.5, 0.0, 0.0]}))
    reject(
        set_("targets.0.motion", {"type": "constant_velocity", "velocity": [0.5, 0.0, 1.0]}),
        "targets[0].motion.velocity",
        "vz must be 0",
    )


# ------------------------------------------------------------------------------- starts
def test_start_inside_an_inflated_obstacle() -> None:
    radius = airframe_radius("airsim_generic")
    assert 0.3 <= radius <= 0.4  # arm 0.2275 m + rotor radius 0.1143 m

    def start_at(y: float) -> dict:
        # the box (yaw 0) spans y 9.5..10.5; a start at y is (9.5 - y) m from its south face
        return set_("uavs.starts.1.position", [10.0, y, 0.0])

    reject(
        start_at(9.5 - 0.9 * radius),
        "uavs.starts[1].position",
        "lies inside obstacle 'b1' inflated by the 0.3418 m collision radius",
    )
    accept(start_at(9.5 - 1.1 * radius))


def test_start_jitter_inflates_the_clearance() -> None:
    def edit(jitter: float) -> object:
        def inner(d: dict) -> None:
            d["uavs"]["starts"][1]["position"] = [10.0, 8.9, 0.0]  # 0.6 m from the box
            d["uavs"]["starts"][0]["position"] = [2.0, 2.0, 0.0]
            d["uavs"]["start_jitter"] = jitter

        return inner

    accept(edit(0.0))
    reject(edit(0.2), "uavs.starts[1].position", "worst-case start jitter")


def test_start_near_the_wall_or_ceiling() -> None:
    reject(
        set_("uavs.starts.0.position", [0.1, 5.0, 0.0]),
        "uavs.starts[0].position",
        "lies outside the arena with a 0.3418 m margin",
    )
    reject(
        set_("uavs.starts.0.position", [5.0, 5.0, 7.9]),
        "uavs.starts[0].position",
        "airframe radius of the arena ceiling",
    )


def test_starts_closer_than_the_safety_distance() -> None:
    def edit(gap: float, safety: float = 1.0, jitter: float = 0.0) -> object:
        def inner(d: dict) -> None:
            d["uavs"]["starts"][1]["position"] = [2.0 + gap, 2.0, 0.0]
            d["uavs"]["safety_distance"] = safety
            d["uavs"]["start_jitter"] = jitter

        return inner

    reject(
        edit(0.9),
        "uavs.starts[1].position",
        "0.9 m from uavs.starts[0], closer than safety_distance 1 m",
    )
    accept(edit(1.1))
    reject(edit(1.9, safety=2.0), "uavs.starts[1].position", "safety_distance 2 m")
    reject(edit(1.5, jitter=0.2), "uavs.starts[1].position", "twice the")


# ---------------------------------------------------------------------------------- ids
def test_duplicate_ids() -> None:
    target = {"id": "car", "value_class": "low", "value": 1.0, "position": [5.0, 15.0, 0.0]}
    reject(
        lambda d: d["targets"].append(target),
        "targets[1].id",
        "duplicate id 'car' (also targets[0])",
    )
    reject(
        lambda d: d["obstacles"].append({**CYL, "id": "b1", "center": [16.0, 4.0]}),
        "obstacles[1].id",
        "duplicate id 'b1' (also obstacles[0])",
    )
    reject(set_("obstacles.0.id", "car"), "obstacles[0].id", "duplicate id 'car' (also targets[0])")
