"""The typed schema of a reconnaissance world: one frozen pydantic model per section.

A scenario holds everything one episode needs: the arena and its coverage grid, the timing,
the UAVs (airframe, start poses, cruise, sensors), the targets (value, motion, threat zone,
reported position), the obstacles, and the reward / env / assignment settings.

These models check each field on its own (types, limits, an interval's order). The checks
that span several fields (geometry, ids, timing ratios) live in
:mod:`toolkit.scenario.checks`, and :mod:`toolkit.scenario.loading` runs both:
``load_scenario(path)`` and ``scenario_from_dict(data, source)`` are the way to build a
checked scenario, and every failure raises one :class:`toolkit.errors.ScenarioError` that
names the file, the field path (``targets[1].position``) and the reason.

All models are frozen, reject unknown keys, and accept only finite numbers. Numbers are
strict: a quoted ``"5"`` is a string, not a number.
"""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import (
    Field,
    PrivateAttr,
    StrictBool,
    StrictStr,
    field_validator,
    model_validator,
)

from toolkit.scenario.disturbances import DisturbanceConfig
from toolkit.scenario.settings import (
    LITERAL_ENV,
    AssignmentConfig,
    EnvConfig,
    RewardConfig,
    RewardWeights,
    fill_profile,
)
from toolkit.scenario.types import (
    Ident,
    Interval,
    NonNegative,
    NonNegativeInt,
    Positive,
    PositiveInt,
    PositiveVec3,
    Real,
    ScenarioCheckError,
    ScenarioModel,
    Vec2,
    Vec3,
    ordered,
)

__all__ = [
    "ArenaConfig",
    "AssignmentConfig",
    "BoxObstacle",
    "CameraConfig",
    "ConstantVelocityMotion",
    "CylinderObstacle",
    "EnvConfig",
    "MEMORY_SOURCE",
    "Motion",
    "Obstacle",
    "ObstacleConfig",
    "RangeSensorConfig",
    "ReportConfig",
    "RewardConfig",
    "RewardWeights",
    "Scenario",
    "StartPose",
    "StaticMotion",
    "TargetConfig",
    "TimingConfig",
    "UavConfig",
    "WaypointMotion",
]

MEMORY_SOURCE = "<memory>"
"""``Scenario.source`` of a scenario that was not read from a file."""


# --------------------------------------------------------------------------- arena, timing
class ArenaConfig(ScenarioModel):
    """The bounded region the UAVs fly in, and the coverage grid laid over its ground."""

    x: Interval
    """East extent ``[min, max]``, m."""
    y: Interval
    """North extent ``[min, max]``, m."""
    z: Interval
    """Vertical extent ``[ground, ceiling]``, m; the ground is z = 0."""
    cell_size: Positive
    """Edge of one square coverage-grid cell, m; must divide the x and y extents."""

    _check_x = field_validator("x")(ordered)
    _check_y = field_validator("y")(ordered)

    @field_validator("z")
    @classmethod
    def _check_z(cls, value: tuple[float, ...]) -> tuple[float, ...]:
        """The arena floor is the ground plane z = 0 and the ceiling lies above it."""
        if value[0] != 0.0:
            raise ValueError(f"the arena floor must be the ground z = 0, got {value[0]}")
        return ordered(value)

    @model_validator(mode="after")
    def _check_cells(self) -> ArenaConfig:
        """The grid tiles the arena exactly, so every cell lies inside it."""
        for axis, (lo, hi) in (("x", self.x), ("y", self.y)):
            cells = (hi - lo) / self.cell_size
            if abs(cells - round(cells)) > 1e-6 * max(1.0, cells):
                raise ScenarioCheckError(
                    "arena.cell_size",
                    f"cell_size {self.cell_size} m does not divide the {axis} extent "
                    f"{hi - lo:g} m into whole cells",
                )
        return self

    @property
    def bounds(self) -> np.ndarray:
        """Arena bounds as a (3, 2) array of ``[min, max]`` rows for x, y, z, m."""
        return np.array([self.x, self.y, self.z], dtype=np.float64)

    @property
    def grid_shape(self) -> tuple[int, int]:
        """Coverage grid size ``(gx, gy)`` in cells."""
        return (
            round((self.x[1] - self.x[0]) / self.cell_size),
            round((self.y[1] - self.y[0]) / self.cell_size),
        )

    @property
    def grid_origin(self) -> tuple[float, float]:
        """Ground corner ``(x_min, y_min)`` of the coverage grid, m."""
        return (self.x[0], self.y[0])


class TimingConfig(ScenarioModel):
    """Periods of the simulation loop and the episode length.

    Each period must be a whole multiple of the one it is built from (tolerance 1e-6 of the
    ratio). A physics_dt above 0.005 s (below 200 Hz) is allowed: it trades accuracy for speed.
    """

    physics_dt: Positive = 0.005
    """Physics and flight-control period, s."""
    sensor_dt: Positive = 0.05
    """Camera, coverage, detection, collision and bounds period, s; a multiple of physics_dt."""
    decision_dt: Positive = 0.1
    """One controller / env step, s; a multiple of sensor_dt."""
    log_dt: Positive = 0.05
    """Episode-log decimation period, s; a multiple of physics_dt."""
    max_steps: PositiveInt = 400
    """Decision steps per episode."""

    @property
    def substeps_per_sensor(self) -> int:
        """Physics steps per sensor period."""
        return round(self.sensor_dt / self.physics_dt)

    @property
    def sensors_per_decision(self) -> int:
        """Sensor periods per decision period."""
        return round(self.decision_dt / self.sensor_dt)

    @property
    def substeps_per_decision(self) -> int:
        """Physics steps per decision period."""
        return self.substeps_per_sensor * self.sensors_per_decision

    @property
    def substeps_per_log(self) -> int:
        """Physics steps per log sample."""
        return round(self.log_dt / self.physics_dt)

    @property
    def episode_duration(self) -> float:
        """Length of a full episode, s (max_steps × decision_dt)."""
        return self.max_steps * self.decision_dt


# --------------------------------------------------------------------------------- UAVs
class StartPose(ScenarioModel):
    """Where one UAV starts: position and heading."""

    position: Vec3
    """Start position ``[x, y, z]``, m; z = 0 stands on the ground."""
    yaw_deg: Real = 0.0
    """Initial heading, degrees; 0 faces +x (east), counter-clockwise positive."""


class CameraConfig(ScenarioModel):
    """The downward image sensor (paper Eq. 9)."""

    view_angle_deg: Annotated[float, Field(strict=True, allow_inf_nan=False, gt=0.0, lt=180.0)]
    """Full square field of view σ, degrees; footprint width is 2·z·tan(σ/2)."""
    mount: Literal["body", "gimbal"] = "body"
    """``body``: strap-down, tilts with the attitude; ``gimbal``: stays nadir, turns with yaw."""


class RangeSensorConfig(ScenarioModel):
    """A horizontal ring of range beams (distance sensors) measuring obstacles and UAVs."""

    count: NonNegativeInt = 8
    """Number of beams, evenly spaced in the body's horizontal plane; 0 disables them."""
    max_range: Positive = 10.0
    """Reach of every beam, m; a beam that hits nothing reads max_range."""
    noise_std: NonNegative = 0.0
    """Standard deviation of additive Gaussian range noise, m."""
    sees_uavs: StrictBool = True
    """Beams also meet the other UAVs (their enclosing spheres), not only obstacles."""


class UavConfig(ScenarioModel):
    """The UAV team: airframe, start poses (their count is the team size), cruise, sensors."""

    airframe: Ident = "airsim_generic"
    """Airframe preset name in ``toolkit.sim.quadrotor``."""
    starts: Annotated[list[StartPose], Field(min_length=1)]
    """One start pose per UAV; the number of entries is the number of UAVs."""
    start_jitter: NonNegative = 0.0
    """Half-width of a uniform horizontal jitter added per axis to each start per seed, m."""
    cruise_altitude: Positive = 5.0
    """Altitude the UAVs fly at after take-off, m."""
    cruise_speed: Positive = 5.0
    """Horizontal cruise speed, m/s."""
    safety_distance: Positive = 1.0
    """d_safe: UAV-UAV separation below which flight counts as unsafe, m."""
    camera: CameraConfig = CameraConfig(view_angle_deg=8.0)
    """Downward camera."""
    range_sensors: RangeSensorConfig = RangeSensorConfig()
    """Ring of range beams."""


# ------------------------------------------------------------------------------- targets
class StaticMotion(ScenarioModel):
    """A target that does not move."""

    type: Literal["static"]
    """Motion kind tag."""


class ConstantVelocityMotion(ScenarioModel):
    """A target moving at a constant ground velocity, reflecting off the arena walls."""

    type: Literal["constant_velocity"]
    """Motion kind tag."""
    velocity: Vec3
    """Velocity ``[vx, vy, 0]``, m/s; targets move on the ground, so vz must be 0."""

    @field_validator("velocity")
    @classmethod
    def _on_ground(cls, value: tuple[float, ...]) -> tuple[float, ...]:
        """Targets move on the ground."""
        if value[2] != 0.0:
            raise ValueError(f"targets move on the ground: vz must be 0, got {value[2]}")
        return value


class WaypointMotion(ScenarioModel):
    """A target driving a piecewise-linear route.

    The route starts at the target's ``position`` and visits ``points`` in order; with
    ``loop`` it then drives back to ``position`` and repeats, otherwise it stops at the
    last point.
    """

    type: Literal["waypoints"]
    """Motion kind tag."""
    points: Annotated[list[Vec3], Field(min_length=1)]
    """Route points ``[[x, y, z], ...]``, m, visited after the start position."""
    speed: Positive = 1.0
    """Driving speed along the route, m/s."""
    loop: StrictBool = True
    """Whether the route repeats (back to the start position) or stops at its end."""


Motion = Annotated[
    StaticMotion | ConstantVelocityMotion | WaypointMotion, Field(discriminator="type")
]
"""A target's motion, selected by its ``type`` key."""


class ReportConfig(ScenarioModel):
    """The ground report of a target's position, known before take-off."""

    position: Vec3 | None = None
    """Reported centre ``[x, y, z]``, m; null draws it per seed from N(true, sigma²)."""
    sigma: NonNegative = 0.0
    """Report uncertainty (standard deviation per horizontal axis), m."""
    motion_known: bool = False
    """Whether the team is told the target's motion model (its type, velocity or route
    relative to its start, speed, loop) before take-off. False: the report is a position
    estimate only, and a moving target must be found and followed from detections."""
    max_speed: NonNegative | None = None
    """Motion bound the team is told: the target never drives faster than this, m/s (no
    heading or route). Null (the default): nothing is said about motion, and a method that
    wants to stay honest believes the target static. Must be at least the target's speed."""


class TargetConfig(ScenarioModel):
    """One point target: value, motion, threat zone and reported position."""

    id: Ident
    """Unique name of the target."""
    value_class: Literal["high", "low"]
    """``high`` (command post, depot) or ``low`` (single vehicle)."""
    value: Positive
    """Numeric value used by rewards, gains and metrics (> 0)."""
    required_uavs: PositiveInt
    """UAVs the assignment must send; defaults to 2 for high and 1 for low value. More than
    the team size is allowed: the assignment reports the shortfall."""
    position: Vec3
    """True initial position ``[x, y, z]``, m."""
    motion: Motion = StaticMotion(type="static")
    """How the target moves."""
    threat_radius: NonNegative = 0.0
    """Horizontal radius of the target's counter-reconnaissance zone, m; 0 for none."""
    report: ReportConfig = ReportConfig()
    """Reported position; the default (null, sigma 0) reports the true position."""

    @model_validator(mode="before")
    @classmethod
    def _default_required(cls, data: Any) -> Any:
        """Fill required_uavs from the value class when it is not given."""
        if isinstance(data, dict) and "required_uavs" not in data:
            cls_name = data.get("value_class")
            if cls_name in ("high", "low"):
                data = {**data, "required_uavs": 2 if cls_name == "high" else 1}
        return data


# ----------------------------------------------------------------------------- obstacles
class BoxObstacle(ScenarioModel):
    """A box, optionally turned about the vertical axis."""

    id: Ident
    """Unique name of the obstacle."""
    type: Literal["box"]
    """Obstacle kind tag."""
    center: Vec3
    """Centre ``[x, y, z]``, m; a box standing on the ground has z = height / 2."""
    size: PositiveVec3
    """Full edge lengths ``[sx, sy, sz]`` before the yaw rotation, m."""
    yaw_deg: Real = 0.0
    """Rotation about the vertical axis, degrees, counter-clockwise seen from above."""

    @property
    def z_range(self) -> tuple[float, float]:
        """Bottom and top of the box, m."""
        return (self.center[2] - self.size[2] / 2, self.center[2] + self.size[2] / 2)


class CylinderObstacle(ScenarioModel):
    """A vertical cylinder standing on the ground."""

    id: Ident
    """Unique name of the obstacle."""
    type: Literal["cylinder"]
    """Obstacle kind tag."""
    center: Vec2
    """Axis position ``[x, y]`` on the ground, m."""
    radius: Positive
    """Radius, m."""
    height: Positive
    """Height above the ground, m."""

    @property
    def z_range(self) -> tuple[float, float]:
        """Bottom and top of the cylinder, m."""
        return (0.0, self.height)


ObstacleConfig = Annotated[BoxObstacle | CylinderObstacle, Field(discriminator="type")]
"""An obstacle, selected by its ``type`` key."""
Obstacle = ObstacleConfig
"""Alias of :data:`ObstacleConfig`."""


# ------------------------------------------------------------------------------ scenario
class Scenario(ScenarioModel):
    """A complete reconnaissance scenario.

    Cross-field checks (objects inside the arena and clear of obstacles, start separations,
    unique ids, timing ratios, cruise altitude below the ceiling) run after the fields are
    valid when the scenario is loaded; see :mod:`toolkit.scenario.checks`.
    """

    name: Ident
    """Short name of the scenario."""
    description: StrictStr = ""
    """Free text."""
    arena: ArenaConfig
    """Bounds and coverage grid."""
    timing: TimingConfig = TimingConfig()
    """Periods and episode length."""
    uavs: UavConfig
    """The UAV team."""
    targets: Annotated[list[TargetConfig], Field(min_length=1)]
    """The targets (at least one)."""
    obstacles: list[ObstacleConfig] = []
    """The obstacles."""
    reward: RewardConfig = RewardConfig()
    """Reward numbers."""
    env: EnvConfig = EnvConfig()
    """Environment settings."""
    assignment: AssignmentConfig = AssignmentConfig()
    """Assignment settings."""
    disturbances: DisturbanceConfig = DisturbanceConfig()
    """Wind, rotor aerodynamics, actuation, faults and sensing errors (all off by default)."""

    _source: str = PrivateAttr(default=MEMORY_SOURCE)

    @model_validator(mode="before")
    @classmethod
    def _literal_env(cls, data: Any) -> Any:
        """``reward.profile: literal`` also gives the env section the paper's Eq. 23 groups."""
        if not isinstance(data, dict):
            return data
        reward = data.get("reward")
        if isinstance(reward, dict) and reward.get("profile") == "literal":
            return {**data, "env": fill_profile(data.get("env") or {}, LITERAL_ENV)}
        return data

    @model_validator(mode="after")
    def _entity_maxima(self) -> Scenario:
        """The entity observation's sets hold every teammate and target."""
        if self.env.observation == "entities":
            for field, count, what in (("max_teammates", self.n_uavs - 1, "teammates"),
                                       ("max_targets", self.n_targets, "targets")):
                if getattr(self.env, field) < count:
                    raise ScenarioCheckError(
                        f"env.{field}", f"{getattr(self.env, field)} rows cannot hold the "
                        f"{count} {what} of this scenario (observation: entities)")
        return self

    @property
    def source(self) -> str:
        """The file this scenario was read from, or ``"<memory>"``."""
        return self._source

    @property
    def n_uavs(self) -> int:
        """Number of UAVs."""
        return len(self.uavs.starts)

    @property
    def n_targets(self) -> int:
        """Number of targets."""
        return len(self.targets)

    @property
    def n_obstacles(self) -> int:
        """Number of obstacles."""
        return len(self.obstacles)

    @property
    def bounds(self) -> np.ndarray:
        """Arena bounds as a (3, 2) array, m."""
        return self.arena.bounds

    @property
    def grid_shape(self) -> tuple[int, int]:
        """Coverage grid size ``(gx, gy)`` in cells."""
        return self.arena.grid_shape

    @property
    def substeps_per_sensor(self) -> int:
        """Physics steps per sensor period."""
        return self.timing.substeps_per_sensor

    @property
    def sensors_per_decision(self) -> int:
        """Sensor periods per decision period."""
        return self.timing.sensors_per_decision

    @property
    def start_positions(self) -> np.ndarray:
        """Nominal start positions (N, 3), m (before jitter)."""
        return np.array([s.position for s in self.uavs.starts], dtype=np.float64)

    @property
    def start_yaws(self) -> np.ndarray:
        """Nominal start headings (N,), rad."""
        return np.radians([s.yaw_deg for s in self.uavs.starts]).astype(np.float64)

    @property
    def footprint_width(self) -> float:
        """Camera footprint width at cruise altitude, m (paper Eq. 9)."""
        half = math.radians(self.uavs.camera.view_angle_deg) / 2
        return 2.0 * self.uavs.cruise_altitude * math.tan(half)
