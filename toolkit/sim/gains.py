"""Limits and loop gains of the cascaded flight controller, and the vector its kernel reads."""

from __future__ import annotations

import math
from typing import Annotated

import numpy as np
from pydantic import Field

from toolkit.config import Settings
from toolkit.sim.layout import Layout

Positive = Annotated[float, Field(gt=0.0)]
NonNegative = Annotated[float, Field(ge=0.0)]


class ControllerGains(Settings):
    """Limits and loop gains of the cascade (gains are bandwidths, mass/inertia applied inside)."""

    max_tilt: Annotated[float, Field(gt=0.0, lt=math.pi / 2)] = 0.61
    """Largest tilt of the thrust axis from vertical (rad), 35 degrees."""
    max_rate_rp: Positive = 6.0
    """Largest roll/pitch rate set-point (rad/s)."""
    max_rate_yaw: Positive = 2.0
    """Largest yaw rate set-point (rad/s)."""
    max_speed_xy: Positive = 8.0
    """Largest horizontal speed set-point (m/s)."""
    max_speed_z: Positive = 3.0
    """Largest vertical speed set-point (m/s)."""
    max_accel_xy: Positive = 6.0
    """Largest horizontal acceleration demand (m/s^2)."""
    max_accel_z: Positive = 5.0
    """Largest vertical acceleration demand, up or down (m/s^2)."""
    pos_kp_xy: NonNegative = 1.0
    """Horizontal position gain (1/s): velocity set-point per metre of error."""
    pos_kp_z: NonNegative = 1.5
    """Vertical position / altitude gain (1/s)."""
    vel_kp_xy: NonNegative = 3.0
    """Horizontal velocity gain (1/s): acceleration per m/s of error."""
    vel_ki_xy: NonNegative = 0.3
    """Horizontal velocity integral gain (1/s^2)."""
    vel_kp_z: NonNegative = 5.0
    """Vertical velocity gain (1/s)."""
    vel_ki_z: NonNegative = 0.5
    """Vertical velocity integral gain (1/s^2)."""
    vel_int_limit: Positive = 2.0
    """Limit on each velocity integrator (m/s^2)."""
    vel_int_zone: Positive = 0.3
    """Velocity integrators run only while the axis error is below this (m/s)."""
    pos_decel_xy: Positive = 3.0
    """Braking the position loop plans for (m/s^2): speed set-point <= sqrt(2 a d)."""
    att_kp_rp: Positive = 8.0
    """Roll/pitch attitude gain (1/s): rate set-point per radian of error."""
    att_kp_yaw: NonNegative = 3.0
    """Yaw attitude gain (1/s)."""
    rate_kp_rp: Positive = 25.0
    """Roll/pitch rate gain (1/s): angular acceleration per rad/s of error."""
    rate_ki_rp: NonNegative = 10.0
    """Roll/pitch rate integral gain (1/s^2)."""
    rate_kd_rp: NonNegative = 0.0
    """Roll/pitch rate derivative gain (-), on the measured rate."""
    rate_kp_yaw: NonNegative = 10.0
    """Yaw rate gain (1/s)."""
    rate_ki_yaw: NonNegative = 0.5
    """Yaw rate integral gain (1/s^2)."""
    rate_int_limit: Positive = 20.0
    """Limit on each rate integrator (rad/s^2)."""
    rate_int_zone: Positive = 0.3
    """Rate integrators run only while the axis error is below this (rad/s)."""
    min_thrust_ratio: Annotated[float, Field(ge=0.0, le=1.0)] = 0.1
    """Smallest vertical thrust in the velocity loop, as a fraction of the weight (-)."""

    def as_array(self) -> np.ndarray:
        """Pack the gains into the float64 vector the kernel reads (``GAIN_LAYOUT``)."""
        return GAIN_LAYOUT.pack(self.to_dict())


#: Layout of ``ControllerGains.as_array()``: one entry per field, in field order.
GAIN_LAYOUT = Layout.scalars(ControllerGains.field_names())
# Offsets as module-level ints: numba reads them as compile-time constants.
G_MAX_TILT = GAIN_LAYOUT["max_tilt"]
G_MAX_RATE_RP = GAIN_LAYOUT["max_rate_rp"]
G_MAX_RATE_YAW = GAIN_LAYOUT["max_rate_yaw"]
G_MAX_SPEED_XY = GAIN_LAYOUT["max_speed_xy"]
G_MAX_SPEED_Z = GAIN_LAYOUT["max_speed_z"]
G_MAX_ACCEL_XY = GAIN_LAYOUT["max_accel_xy"]
G_MAX_ACCEL_Z = GAIN_LAYOUT["max_accel_z"]
G_POS_KP_XY = GAIN_LAYOUT["pos_kp_xy"]
G_POS_KP_Z = GAIN_LAYOUT["pos_kp_z"]
G_VEL_KP_XY = GAIN_LAYOUT["vel_kp_xy"]
G_VEL_KI_XY = GAIN_LAYOUT["vel_ki_xy"]
G_VEL_KP_Z = GAIN_LAYOUT["vel_kp_z"]
G_VEL_KI_Z = GAIN_LAYOUT["vel_ki_z"]
G_VEL_INT_LIMIT = GAIN_LAYOUT["vel_int_limit"]
G_VEL_INT_ZONE = GAIN_LAYOUT["vel_int_zone"]
G_POS_DECEL_XY = GAIN_LAYOUT["pos_decel_xy"]
G_ATT_KP_RP = GAIN_LAYOUT["att_kp_rp"]
G_ATT_KP_YAW = GAIN_LAYOUT["att_kp_yaw"]
G_RATE_KP_RP = GAIN_LAYOUT["rate_kp_rp"]
G_RATE_KI_RP = GAIN_LAYOUT["rate_ki_rp"]
G_RATE_KD_RP = GAIN_LAYOUT["rate_kd_rp"]
G_RATE_KP_YAW = GAIN_LAYOUT["rate_kp_yaw"]
G_RATE_KI_YAW = GAIN_LAYOUT["rate_ki_yaw"]
G_RATE_INT_LIMIT = GAIN_LAYOUT["rate_int_limit"]
G_RATE_INT_ZONE = GAIN_LAYOUT["rate_int_zone"]
G_MIN_THRUST_RATIO = GAIN_LAYOUT["min_thrust_ratio"]

__all__ = ["GAIN_LAYOUT", "ControllerGains"]
