"""Build the :class:`~toolkit.knowledge.Briefing` and :class:`~toolkit.knowledge.Percept`
a method receives from a running simulation (the one place that reads a simulation for a
method).

The team's own states and its detections come from the simulation's ``sensed`` view: the
truth, or with ``disturbances.sensing`` the noisy estimates and the believed detections
(false ones included; ``toolkit.sim.sensing``). The metrics keep reading the truth.

Everything is copied into read-only arrays; the planning map is a new
:class:`~toolkit.sim.world.World` built from the scenario's obstacles. Ground truth (true
target positions, their motion unless the scenario declares it known) is not copied.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from toolkit.knowledge import Briefing, MotionIntel, Percept, TargetBrief, frozen_copy
from toolkit.sim.quadrotor import quat_to_euler
from toolkit.sim.sensors import GridSpec
from toolkit.sim.world import World

if TYPE_CHECKING:
    from toolkit.scenario import Scenario, TargetConfig
    from toolkit.sim.simulation import BatchSimulation, Simulation


def motion_intel(target: TargetConfig) -> MotionIntel | None:
    """The motion model the team is told for ``target``: None for a static target or where
    ``report.motion_known`` is false; otherwise the model relative to the target's start."""
    motion = target.motion
    if motion.type == "static" or not target.report.motion_known:
        return None
    start = np.asarray(target.position, dtype=np.float64)
    if motion.type == "constant_velocity":
        return MotionIntel("constant_velocity", frozen_copy(motion.velocity, np.float64),
                           frozen_copy(np.zeros((1, 3))), 0.0, False)
    points = np.asarray(motion.points, dtype=np.float64).reshape(-1, 3)
    offsets = np.vstack([np.zeros((1, 3)), points - start])
    return MotionIntel("waypoints", frozen_copy(np.zeros(3)), frozen_copy(offsets),
                       float(motion.speed), bool(motion.loop))


def planning_world(scenario: Scenario) -> World:
    """A fresh planning map of ``scenario``'s arena and obstacles, its arrays read-only."""
    world = World(scenario)
    for name in ("bounds", "boxes", "cylinders"):
        setattr(world, name, frozen_copy(getattr(world, name)))
    return world


def make_briefing(sim: Simulation | BatchSimulation, copy: int = 0) -> Briefing:
    """The briefing of episode copy ``copy`` of ``sim`` (its drawn reports included)."""
    batch = getattr(sim, "batch", sim)
    sc = batch.scenario
    reports = np.asarray(batch.reports[copy], dtype=np.float64)
    briefs = tuple(
        TargetBrief(
            id=t.id, value_class=t.value_class, value=float(t.value),
            required_uavs=int(t.required_uavs), threat_radius=float(t.threat_radius),
            report=frozen_copy(reports[j]), report_sigma=float(t.report.sigma),
            motion=motion_intel(t), max_speed=t.report.max_speed,
        )
        for j, t in enumerate(sc.targets)
    )
    world = planning_world(sc)
    grid = GridSpec.from_arena(sc.arena)
    grid = GridSpec(frozen_copy(grid.origin), grid.cell, grid.shape)
    return Briefing(
        scenario_name=sc.name, n_uavs=sc.n_uavs, n_targets=sc.n_targets, arena=sc.arena,
        bounds=world.bounds, boxes=world.boxes, cylinders=world.cylinders, world=world,
        grid=grid, timing=sc.timing, uavs=sc.uavs, params=batch.params, gains=batch.gains,
        reward=sc.reward, env=sc.env, assignment=sc.assignment, targets=briefs,
        reports=frozen_copy(reports),
        report_sigma=frozen_copy([t.report_sigma for t in briefs], np.float64),
        target_value=frozen_copy([t.value for t in briefs], np.float64),
        target_high=frozen_copy([t.value_class == "high" for t in briefs], np.bool_),
        required_uavs=frozen_copy([t.required_uavs for t in briefs], np.int64),
        threat_radius=frozen_copy([t.threat_radius for t in briefs], np.float64),
        initial=make_percept(batch, copy),
        detection_probability=float(sc.disturbances.sensing.detection_probability),
        false_detection_rate=float(sc.disturbances.sensing.false_detection_rate),
    )


def batch_reports(sim: BatchSimulation) -> np.ndarray:
    """Reported centres (B,M,3) of every copy, read-only: the briefings' ``reports``."""
    return frozen_copy(sim.reports, np.float64)


def make_batch_percept(sim: BatchSimulation) -> Percept:
    """The percepts of every copy of ``sim`` at once (arrays lead with the copy axis B)."""
    sensed = sim.sensed
    quat = frozen_copy(sensed.quat)
    euler = quat_to_euler(quat)
    euler.setflags(write=False)
    return Percept(
        step=frozen_copy(sim.step_counts, np.int64), time=frozen_copy(sim.times, np.float64),
        pos=frozen_copy(sensed.pos), vel=frozen_copy(sensed.vel), quat=quat, euler=euler,
        omega=frozen_copy(sim.omega), alive=frozen_copy(sim.alive),
        ranges=frozen_copy(sim.ranges), coverage_bits=frozen_copy(sim.coverage_bits),
        detected=frozen_copy(sensed.detected), detect_time=frozen_copy(sensed.detect_time),
        detect_pos=frozen_copy(sensed.detect_pos),
        detected_by=frozen_copy(sensed.detected_by),
        in_view=frozen_copy(sim.in_view), seen_time=frozen_copy(sensed.seen_time),
        seen_pos=frozen_copy(sensed.seen_pos),
    )


def make_percept(sim: Simulation | BatchSimulation, copy: int = 0) -> Percept:
    """The percept of episode copy ``copy`` of ``sim`` at its current decision step."""
    batch = getattr(sim, "batch", sim)
    sensed = batch.sensed
    quat = frozen_copy(sensed.quat[copy])
    euler = quat_to_euler(quat)
    euler.setflags(write=False)
    return Percept(
        step=int(batch.step_counts[copy]), time=float(batch.times[copy]),
        pos=frozen_copy(sensed.pos[copy]), vel=frozen_copy(sensed.vel[copy]), quat=quat,
        euler=euler, omega=frozen_copy(batch.omega[copy]), alive=frozen_copy(batch.alive[copy]),
        ranges=frozen_copy(batch.ranges[copy]),
        coverage_bits=frozen_copy(batch.coverage_bits[copy]),
        detected=frozen_copy(sensed.detected[copy]),
        detect_time=frozen_copy(sensed.detect_time[copy]),
        detect_pos=frozen_copy(sensed.detect_pos[copy]),
        detected_by=frozen_copy(sensed.detected_by[copy]),
        in_view=frozen_copy(batch.in_view[copy]), seen_time=frozen_copy(sensed.seen_time[copy]),
        seen_pos=frozen_copy(sensed.seen_pos[copy]),
    )
