"""The reachability check against an analytic gap and a brute-force search with fcl.

The grid search claims two things (toolkit/families/reachability.py): a path it finds keeps
more than 0.29 h from the inflated obstacles (sound), and any corridor with more than
1.71 h of clearance is found (complete up to 1.71 h). Both are checked here against a
brute-force search on a 4× finer grid whose nodes are tested one by one with fcl spheres
on the same inflated world, at a clearance below and above those bounds.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import ndimage

from toolkit.families.reachability import reach
from toolkit.scenario import scenario_from_dict
from toolkit.scenario.airframes import airframe_radius
from toolkit.sim.world import World

MARGIN, WALL = 0.3, 0.5
INFLATE = airframe_radius("airsim_generic") + MARGIN


def _scenario(obstacles: list[dict], target: tuple[float, float] = (9.0, 9.0),
              size: float = 10.0) -> object:
    """A small world: one UAV at (1.5, 1.5), one target, long episodes."""
    return scenario_from_dict({
        "name": "small",
        "arena": {"x": [0.0, size], "y": [0.0, size], "z": [0.0, 10.0], "cell_size": 0.5},
        "timing": {"max_steps": 100000},
        "uavs": {"starts": [{"position": [1.5, 1.5, 0.0]}]},
        "targets": [{"id": "t", "value_class": "low", "value": 1.0,
                     "position": [target[0], target[1], 0.0]}],
        "obstacles": obstacles,
    })


def _wall_with_gap(gap: float) -> list[dict]:
    """A wall across the arena at y = 5 (0.4 m thick, 8 m tall) with one gap centred on x = 5."""
    left = 5.0 - gap / 2
    right = 10.0 - (5.0 + gap / 2)
    return [
        {"id": "w1", "type": "box", "center": [left / 2, 5.0, 4.0], "size": [left, 0.4, 8.0]},
        {"id": "w2", "type": "box", "center": [10.0 - right / 2, 5.0, 4.0],
         "size": [right, 0.4, 8.0]},
    ]


@pytest.mark.parametrize("step", [0.2, 0.4])
def test_a_gap_is_passable_exactly_when_the_inflated_walls_leave_room(step: float) -> None:
    # Inflated by INFLATE each side, the gap closes at width 2·INFLATE.
    wide = 2 * INFLATE + 2 * 1.71 * step + 0.05
    narrow = 2 * INFLATE - 0.01
    assert math.isfinite(reach(_scenario(_wall_with_gap(wide)), MARGIN, WALL, step).lengths[0])
    assert not math.isfinite(
        reach(_scenario(_wall_with_gap(narrow)), MARGIN, WALL, step).lengths[0])


def test_the_path_length_around_a_wall_is_the_detour() -> None:
    # No obstacle: the straight line from the start to the target (within the grid's metric).
    open_len = reach(_scenario([]), MARGIN, WALL, 0.2).lengths[0]
    assert open_len == pytest.approx(math.hypot(7.5, 7.5), rel=0.09)
    # A wall from the west wall to x = 7.5 forces a detour around its inflated east end.
    wall = [{"id": "w", "type": "box", "center": [3.75, 5.0, 4.0], "size": [7.5, 0.4, 8.0]}]
    step = 0.2
    detour = reach(_scenario(wall, target=(1.5, 9.0)), MARGIN, WALL, step).lengths[0]

    def around(c: float) -> float:
        """Length via the two corners of the inflated wall's end, kept ``c`` further off."""
        x, y0, y1 = 7.5 + INFLATE + c, 4.8 - INFLATE - c, 5.2 + INFLATE + c
        return math.hypot(x - 1.5, y0 - 1.5) + (y1 - y0) + math.hypot(x - 1.5, 9.0 - y1)

    # no shorter than the true detour; no longer than a detour at the coarse grid's
    # clearance in the 8-neighbour metric (at most 1/cos 22.5° of Euclidean), plus the legs
    assert around(0.0) <= detour <= around(4 * step) / math.cos(math.pi / 8) + 2 * step * 1.5


def test_a_target_too_far_for_the_episode_is_reported() -> None:
    scenario = _scenario([])
    found = reach(scenario, MARGIN, WALL, 0.2)
    data = scenario.model_dump(mode="json")
    # just below the time the trip takes, in decision steps of 0.1 s
    data["timing"]["max_steps"] = int(found.times[0] / 0.1) - 1
    short = scenario_from_dict(data)
    field, reason = reach(short, MARGIN, WALL, 0.2).problem(short)
    assert field == "targets[0]" and "the episode lasts" in reason
    assert reach(scenario, MARGIN, WALL, 0.2).problem(scenario) is None


def _brute(scenario: object, clearance: float, step: float = 0.1) -> bool:
    """Reachability on a fine grid whose nodes are tested one by one with an fcl sphere of
    radius ``clearance`` against the inflated world (8-connected components)."""
    world = World(scenario).inflated(INFLATE)
    xs = np.arange(WALL, 10.0 - WALL + 1e-9, step)
    gx, gy = np.meshgrid(xs, xs, indexing="ij")
    pts = np.stack([gx.ravel(), gy.ravel(), np.full(gx.size, 5.0)], axis=1)
    free = ~world.collides(pts, clearance).reshape(gx.shape)
    labels, _ = ndimage.label(free, structure=np.ones((3, 3)))

    def node(p: tuple[float, ...]) -> tuple[int, int]:
        return int(round((p[0] - WALL) / step)), int(round((p[1] - WALL) / step))

    a, b = node(scenario.uavs.starts[0].position), node(scenario.targets[0].position)
    return bool(free[a] and free[b] and labels[a] == labels[b])


def _random_world(rng: np.random.Generator) -> object | None:
    """Three random boxes or cylinders in a 10 m arena, or None when the draw is invalid."""
    obstacles = []
    for k in range(3):
        x, y = rng.uniform(2.5, 7.5, size=2)
        if rng.uniform() < 0.5:
            obstacles.append({"id": f"c{k}", "type": "cylinder", "center": [x, y],
                              "radius": float(rng.uniform(0.5, 1.8)), "height": 8.0})
        else:
            sx, sy = rng.uniform(0.5, 5.0, size=2)
            obstacles.append({"id": f"b{k}", "type": "box", "center": [x, y, 4.0],
                              "size": [sx, sy, 8.0], "yaw_deg": float(rng.uniform(0, 90))})
    try:
        return _scenario(obstacles)
    except Exception:
        return None


def test_the_grid_search_agrees_with_brute_force_within_its_bounds() -> None:
    step = 0.4
    rng = np.random.default_rng(3)
    checked = found = 0
    while checked < 12:
        scenario = _random_world(rng)
        if scenario is None:
            continue
        checked += 1
        fast = math.isfinite(reach(scenario, MARGIN, WALL, step).lengths[0])
        # sound: a path it finds keeps > 0.29 step, so a fine search at 0.04 m finds one too
        if fast:
            found += 1
            assert _brute(scenario, clearance=0.04)
        # complete: a corridor with more than 1.71 step of clearance is found
        if _brute(scenario, clearance=1.71 * step + 0.1 + 0.075):
            assert fast
    assert 0 < found < checked  # both answers occur among the cases
