"""The ``disturbances:`` section of a scenario: wind, rotor aerodynamics, actuation, faults and
sensing. Every part is off by default, so a file without the section flies calm and perfect.

All randomness of a part comes from its own stream of the episode seed (see
``toolkit.sim.disturb``), so one seed fixes every gust, every motor-noise sample, every failure
and every missed or false detection, and switching one part on leaves every other draw as it
was.
"""

from __future__ import annotations

import math
from typing import Annotated

from pydantic import Field, StrictBool, field_validator

from toolkit.scenario.types import (
    NonNegative,
    NonNegativeInt,
    Positive,
    Real,
    ScenarioModel,
    Vec3,
    at_most,
)

__all__ = [
    "DisturbanceConfig",
    "DownwashConfig",
    "FailureAt",
    "FaultConfig",
    "GroundEffectConfig",
    "MotorConfig",
    "MotorEfficiency",
    "SensingConfig",
    "TurbulenceConfig",
    "WindConfig",
]

Probability = Annotated[float, Field(strict=True, allow_inf_nan=False, ge=0.0, le=1.0)]
"""A finite float in [0, 1]."""
Factor = Annotated[float, Field(strict=True, allow_inf_nan=False, gt=0.0, le=1.0)]
"""A finite float in (0, 1]."""

MAX_HORIZONTAL_WIND = 30.0
"""Largest mean horizontal wind, m/s: a storm (Beaufort 11); small multirotors are rated for
12-15 m/s, so beyond 30 m/s no multirotor of this class flies and the value is a typo."""
MAX_VERTICAL_WIND = 10.0
"""Largest mean vertical wind, m/s: stronger up- or downdrafts are thunderstorm cells and
microbursts, not weather a low-altitude reconnaissance flight is planned in."""


class TurbulenceConfig(ScenarioModel):
    """Dryden turbulence, MIL-F-8785C low-altitude form (h < 1000 ft), per UAV.

    Scale lengths ``L_w = h``, ``L_u = L_v = h / (0.177 + 0.000823 h)^1.2`` (h in ft, here in
    metres with 0.0027 per m); intensities ``sigma_w = 0.1 W20``,
    ``sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4``. ``u`` lies along the mean
    wind's horizontal direction (x when there is none), ``v`` across it, ``w`` vertical.
    """

    enabled: StrictBool = False
    """Whether gusts are added to the mean wind."""
    w20: Annotated[NonNegative, *at_most(
        MAX_HORIZONTAL_WIND, "MIL-F-8785C's severe turbulence is W20 = 45 kt = 23 m/s, and "
        "30 m/s is the storm limit of the mean wind")] | None = None
    """Wind speed 20 ft (6.1 m) above ground, m/s; null: the mean wind's horizontal speed."""
    altitude: Annotated[Positive, *at_most(
        304.8, "the low-altitude form this model implements holds below 1000 ft = 304.8 m")
    ] | None = None
    """Reference altitude h of the scale lengths and intensities, m; null:
    ``uavs.cruise_altitude`` (held at 3.05 m = 10 ft at least, the form's lower limit)."""
    airspeed: Annotated[Positive, *at_most(
        50.0, "no multirotor of this class flies faster than 50 m/s")] | None = None
    """Reference airspeed V of the shaping filters, m/s; null: ``uavs.cruise_speed``."""


class WindConfig(ScenarioModel):
    """Air velocity; it acts through the airframe's linear drag on the velocity relative to it."""

    mean: Vec3 = (0.0, 0.0, 0.0)
    """Mean wind velocity ``[x, y, z]`` in the world frame (the direction it blows to), m/s.
    Upper bounds: horizontal speed 30 m/s (a storm, Beaufort 11; small multirotors are rated
    for 12-15 m/s, so beyond it no multirotor of this class flies), vertical speed 10 m/s
    (stronger drafts are thunderstorm cells and microbursts)."""
    turbulence: TurbulenceConfig = TurbulenceConfig()
    """Dryden gusts on top of the mean."""

    @field_validator("mean")
    @classmethod
    def _physical(cls, mean: tuple[float, ...]) -> tuple[float, ...]:
        """Refuse a mean wind no multirotor of this class flies in (the docstring's bounds)."""
        horizontal = float(math.hypot(mean[0], mean[1]))
        if horizontal > MAX_HORIZONTAL_WIND:
            raise ValueError(
                f"horizontal speed {horizontal:g} m/s, at most {MAX_HORIZONTAL_WIND:g} (a storm: "
                "beyond it no multirotor of this class flies)")
        if abs(mean[2]) > MAX_VERTICAL_WIND:
            raise ValueError(
                f"vertical speed {abs(mean[2]):g} m/s, at most {MAX_VERTICAL_WIND:g} (stronger "
                "drafts are thunderstorm cells and microbursts)")
        return mean


class GroundEffectConfig(ScenarioModel):
    """Cheeseman–Bennett (1955) ground effect on each rotor: ``T/T_oge = 1/(1 - (R/4z)^2)``."""

    enabled: StrictBool = False
    """Whether rotor thrust rises near the ground."""
    min_height_ratio: Annotated[float, Field(strict=True, allow_inf_nan=False, gt=0.25),
                                *at_most(10.0, "above z/R = 10 the gain is below 0.07 %: "
                                         "the effect is off")] = 0.5
    """Rotor height over propeller radius ``z/R`` below which the ratio is held (the formula
    has a pole at z/R = 1/4 and is fitted for z/R > 1/2): at 0.5 the ratio is 4/3."""


class DownwashConfig(ScenarioModel):
    """Rotor wash of a UAV on those below it, the model of gym-pybullet-drones
    (``BaseAviary._downwash``): ``F_z = -k1 (R/(4 dz))^2 exp(-(r/(k2 dz + k3))^2 / 2)``.

    ``dz`` is the height of the upper UAV over the lower one, ``r`` their horizontal distance,
    ``R`` the propeller radius. The defaults are that model's constants for the Crazyflie 2.x
    (``cf2x.urdf``); the formula is used as published with this airframe's propeller radius.
    """

    enabled: StrictBool = False
    """Whether a UAV inside another's wake is pushed down."""
    k1: Annotated[Positive, *at_most(
        1.0e5, "44 times the published constant; a larger one pushes a UAV of this class to "
        "the ground from any height")] = 2267.18
    """Force coefficient, N."""
    k2: Annotated[Real, Field(ge=-10.0), *at_most(
        10.0, "a wake spreading more than 10 m per metre of fall is a sheet, not a wake")] = 0.16
    """Wake spread per metre of height difference (-)."""
    k3: Annotated[Real, Field(ge=-10.0), *at_most(
        10.0, "an offset beyond 10 m is wider than the arenas' height")] = -0.11
    """Wake width offset, m (the wake has no width above ``dz = -k3/k2``)."""
    max_horizontal: Annotated[Positive, *at_most(
        100.0, "no rotor wake reaches 100 m")] = 10.0
    """Horizontal distance beyond which the wake is ignored, m."""


class MotorEfficiency(ScenarioModel):
    """A loss of rotor efficiency: the rotor gives ``factor`` of its thrust and torque."""

    uav: NonNegativeInt
    """Index of the UAV in ``uavs.starts``."""
    motor: Annotated[int, Field(strict=True, ge=0, le=3)] | None = None
    """Rotor index 0-3 (AirSim QuadX order); null: all four."""
    factor: Factor
    """Thrust kept, in (0, 1]."""
    from_s: NonNegative = 0.0
    """Time from which the loss holds, s."""


class MotorConfig(ScenarioModel):
    """Actuation: thrust noise and losses of efficiency."""

    noise_std: Annotated[NonNegative, *at_most(
        0.5, "at 0.5 a rotor's thrust factor is negative in 2.3 % of the draws: the "
        "multiplicative model says nothing beyond")] = 0.0
    """Standard deviation of the multiplicative Gaussian on each rotor's thrust, drawn anew at
    every physics step (0.05: 5 % of the thrust)."""
    efficiency: list[MotorEfficiency] = []
    """Rotors that lose efficiency."""


class FailureAt(ScenarioModel):
    """A scheduled UAV failure."""

    uav: NonNegativeInt
    """Index of the UAV in ``uavs.starts``."""
    at_s: NonNegative
    """Time of the failure, s (taken at the first sensor period at or after it)."""


class FaultConfig(ScenarioModel):
    """UAV failures; a failed UAV drops out as a lost one does."""

    scheduled: list[FailureAt] = []
    """Failures at fixed times."""
    rate_per_s: Annotated[NonNegative, *at_most(
        1.0, "one failure per UAV and second loses the team in its first seconds; a larger "
        "rate says nothing more")] = 0.0
    """Random failures per UAV per flight second (a Poisson process: exponential times)."""


class SensingConfig(ScenarioModel):
    """What the methods are told is an estimate; the metrics keep scoring the truth."""

    position_std: Annotated[NonNegative, *at_most(
        10.0, "twice an uncorrected GNSS fix's worst error; noisier, no UAV keeps clear of "
        "its teammates")] = 0.0
    """Standard deviation of the position estimate per axis, m."""
    velocity_std: Annotated[NonNegative, *at_most(
        10.0, "twice the shipped cruise speed: the estimate would carry no information")] = 0.0
    """Standard deviation of the velocity estimate per axis, m/s."""
    attitude_std_deg: Annotated[NonNegative, *at_most(
        45.0, "beyond the flight controller's tilt range the estimate says nothing")] = 0.0
    """Standard deviation of the roll, pitch and yaw estimates, deg."""
    range_dropout: Probability = 0.0
    """Probability that a range beam returns nothing (reads its maximum range) at a reading;
    the reading noise is ``uavs.range_sensors.noise_std``."""
    detection_probability: Probability = 1.0
    """Probability that the camera reports a target in its view at one sensor period."""
    false_detection_rate: Annotated[NonNegative, *at_most(
        20.0, "one false report at every 50 ms camera reading is 20 per second")] = 0.0
    """False detections per UAV per flight second; each names an undetected target and reports
    the point under the UAV's camera, a wrong position."""


class DisturbanceConfig(ScenarioModel):
    """Disturbances, faults and sensing errors; every part off by default."""

    wind: WindConfig = WindConfig()
    """Mean wind and turbulence."""
    ground_effect: GroundEffectConfig = GroundEffectConfig()
    """Thrust gain near the ground."""
    downwash: DownwashConfig = DownwashConfig()
    """Rotor wash between UAVs."""
    motors: MotorConfig = MotorConfig()
    """Motor noise and efficiency losses."""
    faults: FaultConfig = FaultConfig()
    """UAV failures."""
    sensing: SensingConfig = SensingConfig()
    """Estimate noise, range dropouts, missed and false detections."""

    @property
    def wind_on(self) -> bool:
        """Whether any air moves."""
        return any(v != 0.0 for v in self.wind.mean) or self.wind.turbulence.enabled

    @property
    def physics_on(self) -> bool:
        """Whether any part acts on the rigid bodies (wind, rotor aerodynamics, actuation)."""
        m = self.motors
        return (self.wind_on or self.ground_effect.enabled or self.downwash.enabled
                or m.noise_std > 0.0 or bool(m.efficiency))

    @property
    def faults_on(self) -> bool:
        """Whether any UAV can fail."""
        return bool(self.faults.scheduled) or self.faults.rate_per_s > 0.0

    @property
    def estimate_noise_on(self) -> bool:
        """Whether the state estimates the methods get differ from the truth."""
        s = self.sensing
        return s.position_std > 0.0 or s.velocity_std > 0.0 or s.attitude_std_deg > 0.0

    @property
    def camera_errors_on(self) -> bool:
        """Whether the camera misses targets or reports false ones."""
        s = self.sensing
        return s.detection_probability < 1.0 or s.false_detection_rate > 0.0
