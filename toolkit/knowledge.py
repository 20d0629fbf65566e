"""What a team of UAVs knows: the :class:`Briefing` before take-off and a :class:`Percept`
at every decision step.

These are the only inputs a method (:class:`toolkit.controller.Controller`) receives. Both
are frozen dataclasses whose arrays are read-only copies; no attribute path leads from them
back to the running simulation, its world or the scenario's ground truth (true target
positions and motion). :mod:`toolkit.inform` builds them from a simulation; the boundary
test (``tests/test_boundary.py``) walks every attribute path to check it.

Array shapes: ``N`` UAVs, ``M`` targets, ``K`` range beams, ``(gx, gy)`` coverage cells. A
batched percept (the vector env's) has a leading copy axis ``B`` on every array and a
``(B,)`` step and time.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Literal

import numpy as np

if TYPE_CHECKING:
    from toolkit.scenario import (
        ArenaConfig,
        AssignmentConfig,
        EnvConfig,
        RewardConfig,
        TimingConfig,
        UavConfig,
    )
    from toolkit.sim.control import ControllerGains
    from toolkit.sim.quadrotor import QuadrotorParams
    from toolkit.sim.sensors import GridSpec
    from toolkit.sim.world import World


def frozen_copy(values: object, dtype: object = None) -> np.ndarray:
    """A read-only copy of ``values`` as an array (``dtype`` optional)."""
    out = np.array(values, dtype=dtype, copy=True)
    out.setflags(write=False)
    return out


@dataclass(frozen=True)
class MotionIntel:
    """A target's motion model as the team is told it (only where ``report.motion_known``).

    The model is relative to the target's start, which the team knows only as the report:
    a prediction starts at the report centre.
    """

    kind: Literal["constant_velocity", "waypoints"]
    """Motion type."""
    velocity: np.ndarray
    """(3,) constant velocity, m/s (zeros for waypoints); reflected at the arena bounds."""
    route_offsets: np.ndarray
    """(W,3) route points relative to the start (first row zeros; one row for a velocity), m."""
    speed: float
    """Speed along the route, m/s (0 for a velocity)."""
    loop: bool
    """Whether the route returns to its start and repeats."""


@dataclass(frozen=True)
class TargetBrief:
    """What the team knows about one target before take-off."""

    id: str
    """Target id."""
    value_class: Literal["high", "low"]
    """Value class."""
    value: float
    """Numeric value."""
    required_uavs: int
    """UAVs an assignment must send."""
    threat_radius: float
    """Horizontal radius of its counter-reconnaissance zone, m."""
    report: np.ndarray
    """(3,) reported centre of its position at take-off, m."""
    report_sigma: float
    """Report uncertainty (standard deviation per horizontal axis), m."""
    motion: MotionIntel | None
    """Its motion model where the scenario declares it known, else None (position only)."""
    max_speed: float | None = None
    """Declared bound on its speed (``report.max_speed``), m/s; None when none is declared."""


@dataclass(frozen=True)
class Briefing:
    """What the team knows before take-off: map, targets' intelligence, its own airframe.

    Built once per episode by :func:`toolkit.inform.make_briefing`. The target arrays
    (``reports`` …) repeat the :class:`TargetBrief` values in target order.
    """

    scenario_name: str
    """Name of the scenario."""
    n_uavs: int
    """Number of UAVs N."""
    n_targets: int
    """Number of targets M."""
    arena: ArenaConfig
    """Arena extents and coverage cell size."""
    bounds: np.ndarray
    """(3,2) arena bounds (min, max per axis), m."""
    boxes: np.ndarray
    """(Kb,8) obstacle boxes ``cx, cy, cz, hx, hy, hz, yaw, 0`` (half sizes), m / rad."""
    cylinders: np.ndarray
    """(Kc,5) obstacle cylinders ``cx, cy, radius, z_min, z_max``, m."""
    world: World
    """A planning map of the arena and obstacles (fcl queries), built for this briefing from
    the scenario's obstacles: the method's own copy, not the simulation's."""
    grid: GridSpec
    """The coverage grid the percepts' ``coverage_bits`` are laid on."""
    timing: TimingConfig
    """Physics, sensor and decision periods; ``max_steps``."""
    uavs: UavConfig
    """Team: starts, cruise altitude and speed, safety distance, camera, range sensors."""
    params: QuadrotorParams
    """Airframe parameters of every UAV."""
    gains: ControllerGains
    """Gains of the shared flight controller that turns commands into motor inputs."""
    reward: RewardConfig
    """Reward settings (for methods that want the env's reward)."""
    env: EnvConfig
    """recon_v0 settings (observation window, loss rules)."""
    assignment: AssignmentConfig
    """Assignment settings (cost, objective, λ)."""
    targets: tuple[TargetBrief, ...]
    """Per-target intelligence, in scenario order."""
    reports: np.ndarray
    """(M,3) reported centres, m."""
    report_sigma: np.ndarray
    """(M,) report standard deviations, m."""
    target_value: np.ndarray
    """(M,) values."""
    target_high: np.ndarray
    """(M,) True for the high-value class."""
    required_uavs: np.ndarray
    """(M,) UAVs an assignment must send."""
    threat_radius: np.ndarray
    """(M,) threat-zone radii, m."""
    initial: Percept
    """The team's own state at take-off (the first decision step's percept)."""
    detection_probability: float = 1.0
    """Probability that a camera reports a target in its view at one sensor period (the
    scenario's ``disturbances.sensing``: the team knows its own camera)."""
    false_detection_rate: float = 0.0
    """False detections per UAV per flight second its camera is known to make."""

    @property
    def decision_dt(self) -> float:
        """One decision period, s."""
        return float(self.timing.decision_dt)

    @property
    def duration(self) -> float:
        """Longest episode, s (``max_steps`` decision periods)."""
        return float(self.timing.max_steps * self.timing.decision_dt)


@dataclass(frozen=True)
class Percept:
    """One decision step as the team senses it.

    Own states are the team's estimates: exact, or noisy where the scenario's
    ``disturbances.sensing`` says so (the flight controller flies on the true state).
    Detections are the cameras' (paper Eq. 13): a detection says which target, where and
    when; with sensing errors the camera misses some and reports false ones (a false one
    names a target and a wrong position), so these are what the team believes.
    """

    step: int | np.ndarray
    """Decision steps flown so far (``(B,)`` when batched)."""
    time: float | np.ndarray
    """Episode time, s (``(B,)`` when batched)."""
    pos: np.ndarray
    """(N,3) estimated positions, m, ENU."""
    vel: np.ndarray
    """(N,3) estimated velocities, m/s."""
    quat: np.ndarray
    """(N,4) estimated attitudes, quaternion [w, x, y, z] body → world."""
    euler: np.ndarray
    """(N,3) the same attitudes as ZYX Euler angles [roll, pitch, yaw], rad."""
    omega: np.ndarray
    """(N,3) body rates, rad/s."""
    alive: np.ndarray
    """(N,) whether each UAV still flies."""
    ranges: np.ndarray
    """(N,K) range readings, m (``max_range`` when nothing is within reach)."""
    coverage_bits: np.ndarray
    """(gx,gy) cells seen so far: bit i set = seen by UAV i."""
    detected: np.ndarray
    """(M,) whether each target has been detected."""
    detect_time: np.ndarray
    """(M,) time of its first detection, s (NaN before)."""
    detect_pos: np.ndarray
    """(M,3) where it was at its first detection, m (NaN before)."""
    detected_by: np.ndarray
    """(N,M) which UAV has seen which target."""
    in_view: np.ndarray
    """(N,M) which UAV sees which target at the last sensor period."""
    seen_time: np.ndarray
    """(M,) time of its last sighting by any camera, s (NaN before)."""
    seen_pos: np.ndarray
    """(M,3) where it was at its last sighting, m (NaN before)."""
