"""The information boundary: no attribute path leads from a Briefing or a Percept back to the
simulation, its world or the scenario's ground truth, and their arrays are read-only copies."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
import yaml

from toolkit.inform import make_batch_percept, make_briefing, make_percept
from toolkit.knowledge import Briefing, Percept
from toolkit.scenario import Scenario, TargetConfig, load_scenario, scenario_from_dict
from toolkit.sim.simulation import BatchSimulation, Simulation
from toolkit.sim.targets import TargetSet

ROOT = Path(__file__).resolve().parents[1]
TRUTH_TYPES = (Simulation, BatchSimulation, Scenario, TargetConfig, TargetSet)
"""Objects that hold the live simulation or the ground truth."""


def _children(obj: object) -> list[tuple[str, object]]:
    """Every attribute one step away: dataclass fields, ``__dict__``, ``__slots__``,
    container items and a numpy array's ``base``."""
    out: list[tuple[str, object]] = []
    if isinstance(obj, np.ndarray):
        return [(".base", obj.base)] if obj.base is not None else []
    if isinstance(obj, dict):
        return [(f"[{k!r}]", v) for k, v in obj.items()]
    if isinstance(obj, (list, tuple, set, frozenset)):
        return [(f"[{i}]", v) for i, v in enumerate(obj)]
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        out += [(f".{f.name}", getattr(obj, f.name)) for f in dataclasses.fields(obj)]
    out += [(f".{k}", v) for k, v in getattr(obj, "__dict__", {}).items()]
    for cls in type(obj).__mro__:
        for name in getattr(cls, "__slots__", ()):
            if hasattr(obj, name):
                out.append((f".{name}", getattr(obj, name)))
    return out


def reachable(root: object) -> list[tuple[str, object]]:
    """Every (path, object) reachable from ``root`` through :func:`_children`."""
    seen: set[int] = set()
    stack: list[tuple[str, object]] = [("", root)]
    found = []
    while stack:
        path, obj = stack.pop()
        if id(obj) in seen or isinstance(obj, (str, bytes, int, float, bool, type(None))):
            continue
        seen.add(id(obj))
        found.append((path, obj))
        stack.extend((path + name, child) for name, child in _children(obj))
    return found


def leaks(root: object, sim: Simulation) -> list[str]:
    """Paths from ``root`` to the simulation, its world or ground truth, or to a writable
    array or one that shares memory with the simulation's state."""
    batch = sim.batch
    live = {id(batch.world), id(batch.targets), id(batch)}
    sim_arrays = [v for v in vars(batch).values() if isinstance(v, np.ndarray)]
    sim_arrays += [v for v in batch._views.values()]
    bad = []
    for path, obj in reachable(root):
        if isinstance(obj, TRUTH_TYPES) or id(obj) in live:
            bad.append(f"{path}: {type(obj).__name__}")
        elif isinstance(obj, np.ndarray):
            if obj.flags.writeable:
                bad.append(f"{path}: writable array")
            if any(np.shares_memory(obj, a) for a in sim_arrays):
                bad.append(f"{path}: shares memory with the simulation")
    return bad


@pytest.fixture(scope="module")
def flown() -> Simulation:
    """A moving-targets episode flown a few steps, so detections and coverage exist."""
    from toolkit.scripted import ScriptedSweep

    sim = Simulation(load_scenario(ROOT / "scenarios" / "moving_targets.yaml"), seed=3, log=False)
    sweep = ScriptedSweep()
    sweep.reset(make_briefing(sim), 3)
    for _ in range(30):
        sim.step(sweep.act(make_percept(sim)))
    return sim


def test_briefing_and_percepts_lead_nowhere_near_the_simulation(flown: Simulation) -> None:
    briefing = make_briefing(flown)
    percept = make_percept(flown)
    assert isinstance(briefing, Briefing) and isinstance(percept, Percept)
    assert leaks(briefing, flown) == []
    assert leaks(percept, flown) == []
    assert leaks(make_batch_percept(flown.batch), flown) == []
    # the walk does reach deep: the planning map's obstacle arrays and each target's report
    paths = {p for p, _ in reachable(briefing)}
    assert ".world.boxes" in paths and ".targets[0].report" in paths
    assert briefing.world is not flown.batch.world


def test_the_walk_catches_the_old_design(flown: Simulation) -> None:
    """An observation holding the simulation (as ``Observation(sim, step, time)`` did), one
    hiding it deeper, or a view of its arrays would all be caught."""

    @dataclass(frozen=True)
    class Observation:
        sim: Simulation
        step: int
        time: float

    class Holder:
        __slots__ = ("inner",)

        def __init__(self, inner: object) -> None:
            self.inner = inner

    assert leaks(Observation(flown, 0, 0.0), flown)
    assert any("world" in p or "World" in p
               for p in leaks({"map": [Holder(flown.batch.world)]}, flown))
    view = flown.pos[:1]
    view.setflags(write=False)  # read-only, but a window onto the live state
    assert "[0]: shares memory with the simulation" in leaks((view,), flown)
    assert leaks(Holder(flown.batch.targets), flown)[0] == ".inner: TargetSet"
    assert leaks((np.zeros(3),), flown) == ["[0]: writable array"]


def test_percept_is_a_copy_and_read_only() -> None:
    flown = Simulation(load_scenario(ROOT / "scenarios" / "tiny.yaml"), seed=0, log=False)
    flown.step(_hover(flown))
    percept = make_percept(flown)
    before = percept.pos.copy()
    bits = percept.coverage_bits.copy()
    with pytest.raises(ValueError):
        percept.pos[0, 0] = 1.0
    with pytest.raises(dataclasses.FrozenInstanceError):
        percept.time = 0.0  # type: ignore[misc]
    flown.place_uav(0, [20.0, 20.0, 6.0])
    flown.coverage_bits[:] = 0
    np.testing.assert_array_equal(percept.pos, before)
    np.testing.assert_array_equal(percept.coverage_bits, bits)
    assert make_percept(flown).pos[0].tolist() == [20.0, 20.0, 6.0]


def _moving_scenario(motion_known: bool) -> Scenario:
    data = yaml.safe_load((ROOT / "scenarios" / "moving_targets.yaml").read_text())
    for t in data["targets"]:
        t["report"]["motion_known"] = motion_known
    return scenario_from_dict(data, "moving")


def test_motion_is_briefed_only_where_the_scenario_declares_it_known() -> None:
    hidden = make_briefing(Simulation(_moving_scenario(False), seed=0, log=False))
    assert all(t.motion is None for t in hidden.targets)
    sim = Simulation(_moving_scenario(True), seed=0, log=False)
    told = make_briefing(sim)
    car = told.targets[1]
    assert car.motion is not None and car.motion.kind == "constant_velocity"
    np.testing.assert_array_equal(car.motion.velocity, [0.4, 0.3, 0.0])
    convoy = told.targets[0].motion
    assert convoy is not None and convoy.loop and convoy.speed == 1.0
    # the route is told relative to the start, never as the true positions
    np.testing.assert_allclose(convoy.route_offsets, [[0, 0, 0], [10, 0, 0], [10, 8, 0],
                                                      [0, 8, 0]])
    assert leaks(told, sim) == []


def test_detections_say_which_where_and_when() -> None:
    """A target in view is seen where the simulation has it, at the sensor tick it was."""
    sim = Simulation(load_scenario(ROOT / "scenarios" / "tiny.yaml"), seed=0, log=False)
    target = sim.target_pos.copy()
    sim.place_uav(0, [*target[0, :2], 5.0])
    sim.step(_hover(sim))
    p = make_percept(sim)
    assert p.detected[0] and p.in_view[0, 0]
    np.testing.assert_array_equal(p.detect_pos[0], target[0])
    np.testing.assert_array_equal(p.seen_pos[0], target[0])
    assert p.detect_time[0] == pytest.approx(sim.batch.sensor_dt)  # the first sensor tick
    assert p.seen_time[0] == pytest.approx(float(sim.time))


def _hover(sim: Simulation):
    from toolkit.sim.control import CommandLevel, Commands

    pos = np.array(sim.pos)
    values = np.column_stack([pos, np.zeros(len(pos))])
    return Commands(np.full(len(pos), int(CommandLevel.POSITION)), values)
