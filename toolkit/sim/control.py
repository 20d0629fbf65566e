"""Cascaded flight controller (SimpleFlight-like) shared by every method, and its numba kernel.

Cascade, entered at the command's level and run at every physics step:

``POSITION`` --P--> velocity set-point --(``VELOCITY_ALTITUDE``: altitude P for vz)-->
``VELOCITY`` --PI + gravity and drag feed-forward--> desired acceleration (limited) -->
thrust vector with a tilt limit + yaw --> desired attitude and collective thrust -->
``ATTITUDE`` --P on the quaternion error--> body-rate set-point (limited) -->
``RATES`` --PID, times inertia, plus w x I w--> body torques --> motor mixing
(inverse allocation; roll/pitch kept over collective thrust when the rotors saturate, yaw torque
scaled down first) --> ``MOTORS`` (rotor inputs in [0, 1]) --> one dynamics step.

The loop gains are bandwidths in 1/s (the controller multiplies by mass and inertia), so one set
of defaults suits any airframe preset. Attitude errors are tilt first: the shortest rotation of
the thrust axis gets the roll/pitch gain, the heading error only ``att_kp_yaw``. Integrators run
only while their axis error is inside a zone, the velocity ones also only while the acceleration
demand is inside its limits (anti-windup).

With the defaults on ``airsim_generic`` (physics_dt 0.005 s and 0.0025 s alike): a 0 -> 5 m/s
``VELOCITY_ALTITUDE`` step settles within 5 % in about 1.2 s with under 1 % overshoot and 2 cm of
altitude deviation; a take-off to 5 m stays within 1 cm after 4 s; a 10 m position step arrives
without overshoot (see tests/sim/test_control.py for the asserted bounds).
"""

from __future__ import annotations

import hashlib
import math
from dataclasses import astuple, dataclass, fields
from enum import IntEnum

import numba as nb
import numpy as np

from toolkit.sim import quadrotor as _quadrotor
from toolkit.sim.quadrotor import (
    P_DRAG,
    P_GRAVITY,
    P_IXX,
    P_IYY,
    P_IZZ,
    P_MASS,
    P_MAX_THRUST,
    P_MIXER,
    P_MOTOR_TC,
    QuadState,
    _physics_step,
)


class CommandLevel(IntEnum):
    """Where a command enters the cascade; the four values of each level are listed."""

    MOTORS = 0
    """u1..u4 in [0, 1]."""
    RATES = 1
    """Body rates p, q, r (rad/s), collective thrust (N)."""
    ATTITUDE = 2
    """Roll, pitch, yaw (rad, ZYX), collective thrust (N)."""
    VELOCITY = 3
    """World velocity vx, vy, vz (m/s), yaw (rad)."""
    VELOCITY_ALTITUDE = 4
    """World vx, vy (m/s), altitude z (m), yaw (rad)."""
    POSITION = 5
    """World x, y, z (m), yaw (rad)."""


@dataclass
class Commands:
    """One command per UAV: ``level`` (..., N) int and ``values`` (..., N, 4) float."""

    level: np.ndarray
    """Command level per UAV (a ``CommandLevel`` value)."""
    values: np.ndarray
    """The four values of each command (see ``CommandLevel``)."""

    def __post_init__(self) -> None:
        self.level = np.asarray(self.level, dtype=np.int64)
        self.values = np.asarray(self.values, dtype=np.float64)

    @classmethod
    def full(
        cls, n: int | tuple[int, ...], level: int, values: np.ndarray | tuple[float, ...]
    ) -> Commands:
        """The same command for ``n`` UAVs (``n`` an int or a leading shape such as (B, N))."""
        shape = (n,) if isinstance(n, int) else tuple(n)
        vals = np.broadcast_to(np.asarray(values, dtype=np.float64), (*shape, 4)).copy()
        return cls(np.full(shape, int(level), dtype=np.int64), vals)

    def validate(self, shape: tuple[int, ...] | None = None) -> Commands:
        """Check shapes, levels and values (NaN only as a yaw); raise ``ValueError``."""
        if self.values.shape != (*self.level.shape, 4):
            raise ValueError(
                f"commands: values shape {self.values.shape} does not match level shape "
                f"{self.level.shape} + (4,)"
            )
        if shape is not None and self.level.shape != tuple(shape):
            raise ValueError(f"commands: level shape {self.level.shape}, expected {tuple(shape)}")
        if self.level.size and (self.level.min() < 0 or self.level.max() > CommandLevel.POSITION):
            raise ValueError(f"commands: level outside 0..{int(CommandLevel.POSITION)}")
        bad = ~np.isfinite(self.values)
        att = self.level == CommandLevel.ATTITUDE
        high = self.level >= CommandLevel.VELOCITY
        bad[..., 2] &= ~(att & np.isnan(self.values[..., 2]))
        bad[..., 3] &= ~(high & np.isnan(self.values[..., 3]))
        if bad.any():
            raise ValueError("commands: non-finite value (only a yaw may be NaN, to hold heading)")
        return self


# ---------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class ControllerGains:
    """Limits and loop gains of the cascade (gains are bandwidths, mass/inertia applied inside)."""

    max_tilt: float = 0.61
    """Largest tilt of the thrust axis from vertical (rad), 35 degrees."""
    max_rate_rp: float = 6.0
    """Largest roll/pitch rate set-point (rad/s)."""
    max_rate_yaw: float = 2.0
    """Largest yaw rate set-point (rad/s)."""
    max_speed_xy: float = 8.0
    """Largest horizontal speed set-point (m/s)."""
    max_speed_z: float = 3.0
    """Largest vertical speed set-point (m/s)."""
    max_accel_xy: float = 6.0
    """Largest horizontal acceleration demand (m/s^2)."""
    max_accel_z: float = 5.0
    """Largest vertical acceleration demand, up or down (m/s^2)."""
    pos_kp_xy: float = 1.0
    """Horizontal position gain (1/s): velocity set-point per metre of error."""
    pos_kp_z: float = 1.5
    """Vertical position / altitude gain (1/s)."""
    vel_kp_xy: float = 3.0
    """Horizontal velocity gain (1/s): acceleration per m/s of error."""
    vel_ki_xy: float = 0.3
    """Horizontal velocity integral gain (1/s^2)."""
    vel_kp_z: float = 5.0
    """Vertical velocity gain (1/s)."""
    vel_ki_z: float = 0.5
    """Vertical velocity integral gain (1/s^2)."""
    vel_int_limit: float = 2.0
    """Limit on each velocity integrator (m/s^2)."""
    vel_int_zone: float = 0.3
    """Velocity integrators run only while the axis error is below this (m/s)."""
    pos_decel_xy: float = 3.0
    """Braking the position loop plans for (m/s^2): speed set-point <= sqrt(2 a d)."""
    att_kp_rp: float = 8.0
    """Roll/pitch attitude gain (1/s): rate set-point per radian of error."""
    att_kp_yaw: float = 3.0
    """Yaw attitude gain (1/s)."""
    rate_kp_rp: float = 25.0
    """Roll/pitch rate gain (1/s): angular acceleration per rad/s of error."""
    rate_ki_rp: float = 10.0
    """Roll/pitch rate integral gain (1/s^2)."""
    rate_kd_rp: float = 0.0
    """Roll/pitch rate derivative gain (-), on the measured rate."""
    rate_kp_yaw: float = 10.0
    """Yaw rate gain (1/s)."""
    rate_ki_yaw: float = 0.5
    """Yaw rate integral gain (1/s^2)."""
    rate_int_limit: float = 20.0
    """Limit on each rate integrator (rad/s^2)."""
    rate_int_zone: float = 0.3
    """Rate integrators run only while the axis error is below this (rad/s)."""
    min_thrust_ratio: float = 0.1
    """Smallest vertical thrust in the velocity loop, as a fraction of the weight (-)."""

    def as_array(self) -> np.ndarray:
        """Pack the gains into the float64 vector the kernel reads (field order, ``G_*``)."""
        return np.array(astuple(self), dtype=np.float64)


_GAIN_NAMES = [f.name for f in fields(ControllerGains)]
G_MAX_TILT = _GAIN_NAMES.index("max_tilt")
G_MAX_RATE_RP = _GAIN_NAMES.index("max_rate_rp")
G_MAX_RATE_YAW = _GAIN_NAMES.index("max_rate_yaw")
G_MAX_SPEED_XY = _GAIN_NAMES.index("max_speed_xy")
G_MAX_SPEED_Z = _GAIN_NAMES.index("max_speed_z")
G_MAX_ACCEL_XY = _GAIN_NAMES.index("max_accel_xy")
G_MAX_ACCEL_Z = _GAIN_NAMES.index("max_accel_z")
G_POS_KP_XY = _GAIN_NAMES.index("pos_kp_xy")
G_POS_KP_Z = _GAIN_NAMES.index("pos_kp_z")
G_VEL_KP_XY = _GAIN_NAMES.index("vel_kp_xy")
G_VEL_KI_XY = _GAIN_NAMES.index("vel_ki_xy")
G_VEL_KP_Z = _GAIN_NAMES.index("vel_kp_z")
G_VEL_KI_Z = _GAIN_NAMES.index("vel_ki_z")
G_VEL_INT_LIMIT = _GAIN_NAMES.index("vel_int_limit")
G_VEL_INT_ZONE = _GAIN_NAMES.index("vel_int_zone")
G_POS_DECEL_XY = _GAIN_NAMES.index("pos_decel_xy")
G_ATT_KP_RP = _GAIN_NAMES.index("att_kp_rp")
G_ATT_KP_YAW = _GAIN_NAMES.index("att_kp_yaw")
G_RATE_KP_RP = _GAIN_NAMES.index("rate_kp_rp")
G_RATE_KI_RP = _GAIN_NAMES.index("rate_ki_rp")
G_RATE_KD_RP = _GAIN_NAMES.index("rate_kd_rp")
G_RATE_KP_YAW = _GAIN_NAMES.index("rate_kp_yaw")
G_RATE_KI_YAW = _GAIN_NAMES.index("rate_ki_yaw")
G_RATE_INT_LIMIT = _GAIN_NAMES.index("rate_int_limit")
G_RATE_INT_ZONE = _GAIN_NAMES.index("rate_int_zone")
G_MIN_THRUST_RATIO = _GAIN_NAMES.index("min_thrust_ratio")

# Layout of one row of ``ctrl_mem``.
M_VEL_INT = 0  #: velocity integrators x, y, z (m/s^2)
M_RATE_INT = 3  #: rate integrators p, q, r (rad/s^2)
M_PREV_OMEGA = 6  #: body rates at the previous step (rad/s), for the derivative term
M_HELD_YAW = 9  #: heading held while the yaw command is NaN (rad)
M_YAW_HELD = 10  #: 1 while M_HELD_YAW is valid
M_STARTED = 11  #: 1 once M_PREV_OMEGA is valid
CTRL_MEM = 12  #: width of ``ctrl_mem`` rows

_MOTORS = int(CommandLevel.MOTORS)
_RATES = int(CommandLevel.RATES)
_ATTITUDE = int(CommandLevel.ATTITUDE)
_VELOCITY = int(CommandLevel.VELOCITY)
_VEL_ALT = int(CommandLevel.VELOCITY_ALTITUDE)
_POSITION = int(CommandLevel.POSITION)


@nb.njit(cache=True, inline="always")
def _clip(x, lo, hi):
    return min(max(x, lo), hi)


@nb.njit(cache=True, inline="always")
def _quat_from_matrix(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    """Rotation matrix -> unit quaternion (w, x, y, z), numerically safe branch choice."""
    tr = r00 + r11 + r22
    if tr > 0.0:
        s = 2.0 * math.sqrt(tr + 1.0)
        return 0.25 * s, (r21 - r12) / s, (r02 - r20) / s, (r10 - r01) / s
    if r00 > r11 and r00 > r22:
        s = 2.0 * math.sqrt(1.0 + r00 - r11 - r22)
        return (r21 - r12) / s, 0.25 * s, (r01 + r10) / s, (r02 + r20) / s
    if r11 > r22:
        s = 2.0 * math.sqrt(1.0 + r11 - r00 - r22)
        return (r02 - r20) / s, (r01 + r10) / s, 0.25 * s, (r12 + r21) / s
    s = 2.0 * math.sqrt(1.0 + r22 - r00 - r11)
    return (r10 - r01) / s, (r02 + r20) / s, (r12 + r21) / s, 0.25 * s


@nb.njit(cache=True, inline="always")
def _qmul(aw, ax, ay, az, bw, bx, by, bz):
    """Hamilton product a * b of quaternions given as components."""
    return (
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    )


@nb.njit(cache=True, inline="always")
def _tilt_first(qw, qx, qy, qz, dw, dx, dy, dz, g):
    """Desired attitude with the yaw part scaled by att_kp_yaw / att_kp_rp (tilt first).

    The reduced attitude turns the current thrust axis onto the desired one by the shortest
    rotation; the remaining rotation about the thrust axis (yaw) is then added with the weight,
    so a large heading change never disturbs roll and pitch.
    """
    zx = 2.0 * (qx * qz + qw * qy)
    zy = 2.0 * (qy * qz - qw * qx)
    zz = 1.0 - 2.0 * (qx * qx + qy * qy)
    tx = 2.0 * (dx * dz + dw * dy)
    ty = 2.0 * (dy * dz - dw * dx)
    tz = 1.0 - 2.0 * (dx * dx + dy * dy)
    c = zx * tx + zy * ty + zz * tz
    ax = zy * tz - zz * ty
    ay = zz * tx - zx * tz
    az = zx * ty - zy * tx
    if c > -0.999999:
        rw = 1.0 + c
    else:  # opposite axes: half turn about any axis normal to z
        rw = 0.0
        ax = -zy
        ay = zx
        az = 0.0
        if ax * ax + ay * ay < 1e-12:
            ax = 1.0
    n = math.sqrt(rw * rw + ax * ax + ay * ay + az * az)
    rw /= n
    ax /= n
    ay /= n
    az /= n
    # reduced desired attitude: the current one with its thrust axis turned onto the desired
    sw, sx, sy, sz = _qmul(rw, ax, ay, az, qw, qx, qy, qz)
    # remaining rotation about the body z axis
    mw, mx, my, mz = _qmul(sw, -sx, -sy, -sz, dw, dx, dy, dz)
    if mw < 0.0:
        mw = -mw
        mz = -mz
    w = min(max(g[G_ATT_KP_YAW] / g[G_ATT_KP_RP], 0.0), 1.0)
    half = w * math.atan2(mz, mw)
    yw = math.cos(half)
    yz = math.sin(half)
    return _qmul(sw, sx, sy, sz, yw, 0.0, 0.0, yz)


@nb.njit(cache=True, inline="always")
def _motor_commands(pos, vel, quat, omega, i, lev, k0, k1, k2, k3, mem, prm, g, dt, tan_tilt):
    """Run the cascade for UAV ``i`` from level ``lev`` with values k0..k3; return u0..u3.

    ``tan_tilt`` is ``tan(max_tilt)``, computed once per kernel call.
    """
    m = prm[P_MASS]
    grav = prm[P_GRAVITY]
    fmax = prm[P_MAX_THRUST]
    qw = quat[i, 0]
    qx = quat[i, 1]
    qy = quat[i, 2]
    qz = quat[i, 3]
    p = omega[i, 0]
    q = omega[i, 1]
    r = omega[i, 2]

    yaw_d = 0.0
    if lev >= _ATTITUDE:
        yaw_cmd = k2 if lev == _ATTITUDE else k3
        if math.isnan(yaw_cmd):
            if mem[i, M_YAW_HELD] == 0.0:
                mem[i, M_HELD_YAW] = math.atan2(
                    2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz)
                )
                mem[i, M_YAW_HELD] = 1.0
            yaw_d = mem[i, M_HELD_YAW]
        else:
            mem[i, M_YAW_HELD] = 0.0
            yaw_d = yaw_cmd

    wd0 = 0.0
    wd1 = 0.0
    wd2 = 0.0
    thrust = 0.0
    dw = 1.0
    dx = 0.0
    dy = 0.0
    dz = 0.0
    if lev >= _VELOCITY:
        # velocity set-point
        if lev == _POSITION:
            ddx = k0 - pos[i, 0]
            ddy = k1 - pos[i, 1]
            dist = math.sqrt(ddx * ddx + ddy * ddy)
            # P on the distance, capped by the speed from which braking at pos_decel_xy stops
            vmag = min(g[G_POS_KP_XY] * dist, math.sqrt(2.0 * g[G_POS_DECEL_XY] * dist))
            vdx = 0.0
            vdy = 0.0
            if dist > 0.0:
                vdx = vmag * ddx / dist
                vdy = vmag * ddy / dist
            vdz = g[G_POS_KP_Z] * (k2 - pos[i, 2])
        elif lev == _VEL_ALT:
            vdx = k0
            vdy = k1
            vdz = g[G_POS_KP_Z] * (k2 - pos[i, 2])
        else:
            vdx = k0
            vdy = k1
            vdz = k2
        sp = math.sqrt(vdx * vdx + vdy * vdy)
        if sp > g[G_MAX_SPEED_XY]:
            vdx *= g[G_MAX_SPEED_XY] / sp
            vdy *= g[G_MAX_SPEED_XY] / sp
        vdz = _clip(vdz, -g[G_MAX_SPEED_Z], g[G_MAX_SPEED_Z])
        # velocity PI with gravity and drag feed-forward
        ex = vdx - vel[i, 0]
        ey = vdy - vel[i, 1]
        ez = vdz - vel[i, 2]
        kdrag = prm[P_DRAG] / m
        ax = g[G_VEL_KP_XY] * ex + mem[i, M_VEL_INT] + kdrag * vel[i, 0]
        ay = g[G_VEL_KP_XY] * ey + mem[i, M_VEL_INT + 1] + kdrag * vel[i, 1]
        az = g[G_VEL_KP_Z] * ez + mem[i, M_VEL_INT + 2] + kdrag * vel[i, 2]
        # integrate an axis only while its demand is inside the limits (anti-windup)
        lim = g[G_VEL_INT_LIMIT]
        zone = g[G_VEL_INT_ZONE]
        if abs(az) > g[G_MAX_ACCEL_Z]:
            az = _clip(az, -g[G_MAX_ACCEL_Z], g[G_MAX_ACCEL_Z])
        elif abs(ez) < zone:
            kiz = g[G_VEL_KI_Z] * dt
            mem[i, M_VEL_INT + 2] = _clip(mem[i, M_VEL_INT + 2] + kiz * ez, -lim, lim)
        am = math.sqrt(ax * ax + ay * ay)
        amax = min(g[G_MAX_ACCEL_XY], max(az + grav, 0.0) * tan_tilt)
        if am > amax:
            s = amax / am
            ax *= s
            ay *= s
        else:
            kix = g[G_VEL_KI_XY] * dt
            if abs(ex) < zone:
                mem[i, M_VEL_INT] = _clip(mem[i, M_VEL_INT] + kix * ex, -lim, lim)
            if abs(ey) < zone:
                mem[i, M_VEL_INT + 1] = _clip(mem[i, M_VEL_INT + 1] + kix * ey, -lim, lim)
        # thrust vector, vertical part first, then the tilt limit
        fx = m * ax
        fy = m * ay
        fz = max(m * (az + grav), g[G_MIN_THRUST_RATIO] * m * grav)
        fh = math.sqrt(fx * fx + fy * fy)
        fh_max = fz * tan_tilt
        if fh > fh_max:
            fx *= fh_max / fh
            fy *= fh_max / fh
        fn = math.sqrt(fx * fx + fy * fy + fz * fz)
        b3x = fx / fn
        b3y = fy / fn
        b3z = fz / fn
        # desired attitude: body z along the thrust; body x in the vertical plane of the heading
        # yaw_d (b1 = y_c x b3 with y_c = (-sin, cos, 0)), so the ZYX yaw is exactly yaw_d
        cx = math.cos(yaw_d)
        cy = math.sin(yaw_d)
        b1x = cx * b3z
        b1y = cy * b3z
        b1z = -cy * b3y - cx * b3x
        nb1 = math.sqrt(b1x * b1x + b1y * b1y + b1z * b1z)
        b1x /= nb1
        b1y /= nb1
        b1z /= nb1
        b2x = b3y * b1z - b3z * b1y
        b2y = b3z * b1x - b3x * b1z
        b2z = b3x * b1y - b3y * b1x
        dw, dx, dy, dz = _quat_from_matrix(b1x, b2x, b3x, b1y, b2y, b3y, b1z, b2z, b3z)
        # collective thrust: the thrust vector projected on the current body z axis
        zx = 2.0 * (qx * qz + qw * qy)
        zy = 2.0 * (qy * qz - qw * qx)
        zz = 1.0 - 2.0 * (qx * qx + qy * qy)
        thrust = fx * zx + fy * zy + fz * zz
    elif lev == _ATTITUDE:
        hr = 0.5 * k0
        hp = 0.5 * k1
        hy = 0.5 * yaw_d
        cr = math.cos(hr)
        sr = math.sin(hr)
        cp = math.cos(hp)
        spt = math.sin(hp)
        cyw = math.cos(hy)
        syw = math.sin(hy)
        dw = cr * cp * cyw + sr * spt * syw
        dx = sr * cp * cyw - cr * spt * syw
        dy = cr * spt * cyw + sr * cp * syw
        dz = cr * cp * syw - sr * spt * cyw
        thrust = k3
    else:
        wd0 = k0
        wd1 = k1
        wd2 = k2
        thrust = k3

    if lev >= _ATTITUDE:
        dw, dx, dy, dz = _tilt_first(qw, qx, qy, qz, dw, dx, dy, dz, g)
        # error quaternion q_e = conj(q) * q_d (body frame), shortest way round
        ew, ex_, ey_, ez_ = _qmul(qw, -qx, -qy, -qz, dw, dx, dy, dz)
        k = 2.0 * g[G_ATT_KP_RP] if ew >= 0.0 else -2.0 * g[G_ATT_KP_RP]
        rrp = g[G_MAX_RATE_RP]
        wd0 = _clip(k * ex_, -rrp, rrp)
        wd1 = _clip(k * ey_, -rrp, rrp)
        wd2 = _clip(k * ez_, -g[G_MAX_RATE_YAW], g[G_MAX_RATE_YAW])

    # body-rate PID -> angular acceleration -> torque
    if mem[i, M_STARTED] == 0.0:
        mem[i, M_PREV_OMEGA] = p
        mem[i, M_PREV_OMEGA + 1] = q
        mem[i, M_PREV_OMEGA + 2] = r
        mem[i, M_STARTED] = 1.0
    e0 = wd0 - p
    e1 = wd1 - q
    e2 = wd2 - r
    lim = g[G_RATE_INT_LIMIT]
    zone = g[G_RATE_INT_ZONE]
    if abs(e0) < zone:
        mem[i, M_RATE_INT] = _clip(mem[i, M_RATE_INT] + g[G_RATE_KI_RP] * e0 * dt, -lim, lim)
    if abs(e1) < zone:
        mem[i, M_RATE_INT + 1] = _clip(
            mem[i, M_RATE_INT + 1] + g[G_RATE_KI_RP] * e1 * dt, -lim, lim
        )
    if abs(e2) < zone:
        mem[i, M_RATE_INT + 2] = _clip(
            mem[i, M_RATE_INT + 2] + g[G_RATE_KI_YAW] * e2 * dt, -lim, lim
        )
    kd = g[G_RATE_KD_RP] / dt
    a0 = g[G_RATE_KP_RP] * e0 + mem[i, M_RATE_INT] - kd * (p - mem[i, M_PREV_OMEGA])
    a1 = g[G_RATE_KP_RP] * e1 + mem[i, M_RATE_INT + 1] - kd * (q - mem[i, M_PREV_OMEGA + 1])
    a2 = g[G_RATE_KP_YAW] * e2 + mem[i, M_RATE_INT + 2]
    mem[i, M_PREV_OMEGA] = p
    mem[i, M_PREV_OMEGA + 1] = q
    mem[i, M_PREV_OMEGA + 2] = r
    ixx = prm[P_IXX]
    iyy = prm[P_IYY]
    izz = prm[P_IZZ]
    tx = ixx * a0 + (izz - iyy) * q * r
    ty = iyy * a1 + (ixx - izz) * r * p
    tz = izz * a2 + (iyy - ixx) * p * q
    thrust = _clip(thrust, 0.0, 4.0 * fmax)
    return _mix(thrust, tx, ty, tz, prm)


@nb.njit(cache=True, inline="always")
def _mix(thrust, tx, ty, tz, prm):
    """Inverse allocation with saturation: roll/pitch over collective thrust, yaw scaled first."""
    inv_f = 1.0 / prm[P_MAX_THRUST]
    mx = P_MIXER
    t0 = prm[mx + 0] * thrust * inv_f
    t1 = prm[mx + 4] * thrust * inv_f
    t2 = prm[mx + 8] * thrust * inv_f
    t3 = prm[mx + 12] * thrust * inv_f
    r0 = (prm[mx + 1] * tx + prm[mx + 2] * ty) * inv_f
    r1 = (prm[mx + 5] * tx + prm[mx + 6] * ty) * inv_f
    r2 = (prm[mx + 9] * tx + prm[mx + 10] * ty) * inv_f
    r3 = (prm[mx + 13] * tx + prm[mx + 14] * ty) * inv_f
    y0 = prm[mx + 3] * tz * inv_f
    y1 = prm[mx + 7] * tz * inv_f
    y2 = prm[mx + 11] * tz * inv_f
    y3 = prm[mx + 15] * tz * inv_f
    # roll/pitch differential must fit in [0, 1]
    spread = max(max(r0, r1), max(r2, r3)) - min(min(r0, r1), min(r2, r3))
    if spread > 1.0:
        s = 1.0 / spread
        r0 *= s
        r1 *= s
        r2 *= s
        r3 *= s
    u0 = t0 + r0
    u1 = t1 + r1
    u2 = t2 + r2
    u3 = t3 + r3
    hi = max(max(u0, u1), max(u2, u3))
    lo = min(min(u0, u1), min(u2, u3))
    shift = 0.0
    if hi > 1.0:
        shift = 1.0 - hi
    elif lo < 0.0:
        shift = -lo
    u0 += shift
    u1 += shift
    u2 += shift
    u3 += shift
    # largest share k of the yaw torque that keeps every rotor in [0, 1]
    k = 1.0
    k = _yaw_room(u0, y0, k)
    k = _yaw_room(u1, y1, k)
    k = _yaw_room(u2, y2, k)
    k = _yaw_room(u3, y3, k)
    return (
        _clip(u0 + k * y0, 0.0, 1.0),
        _clip(u1 + k * y1, 0.0, 1.0),
        _clip(u2 + k * y2, 0.0, 1.0),
        _clip(u3 + k * y3, 0.0, 1.0),
    )


@nb.njit(cache=True, inline="always")
def _yaw_room(u, y, k):
    if y > 0.0:
        k = min(k, max(0.0, (1.0 - u) / y))
    elif y < 0.0:
        k = min(k, max(0.0, -u / y))
    return k


@nb.njit(cache=True)
def control_and_step_arrays(
    pos,
    vel,
    quat,
    omega,
    motor,
    level,
    cmd,
    ctrl_mem,
    prm,
    gains,
    dt,
    n_steps,
    alive,
    power_out,
    energy,
    path_length,
):
    """Array form of :func:`control_and_step` (numba kernel)."""
    alpha = 1.0 - math.exp(-dt / prm[P_MOTOR_TC])
    tan_tilt = math.tan(gains[G_MAX_TILT])
    for i in range(pos.shape[0]):
        if not alive[i]:
            continue
        lev = level[i]
        k0 = cmd[i, 0]
        k1 = cmd[i, 1]
        k2 = cmd[i, 2]
        k3 = cmd[i, 3]
        e = 0.0
        d = 0.0
        pw = 0.0
        for _ in range(n_steps):
            if lev == _MOTORS:
                c0, c1, c2, c3 = k0, k1, k2, k3
            else:
                c0, c1, c2, c3 = _motor_commands(
                    pos,
                    vel,
                    quat,
                    omega,
                    i,
                    lev,
                    k0,
                    k1,
                    k2,
                    k3,
                    ctrl_mem,
                    prm,
                    gains,
                    dt,
                    tan_tilt,
                )
            pw, dl = _physics_step(pos, vel, quat, omega, motor, i, c0, c1, c2, c3, prm, dt, alpha)
            e += pw * dt
            d += dl
        energy[i] += e
        path_length[i] += d
        power_out[i] = pw


def _stamp_cache_with(dispatcher: object, path: str) -> None:
    """Make a cached kernel's on-disk cache depend on another source file too.

    numba keys its cache on the defining file only, so a change to the inlined dynamics in
    ``quadrotor.py`` would otherwise leave a stale compiled controller in use.
    """
    try:
        cache_file = dispatcher._cache._cache_file  # type: ignore[attr-defined]
        with open(path, "rb") as fh:
            digest = hashlib.sha256(fh.read()).hexdigest()
        cache_file._source_stamp = (cache_file._source_stamp, digest)
    except (AttributeError, OSError):
        pass


_stamp_cache_with(control_and_step_arrays, _quadrotor.__file__)


def control_and_step(
    state: QuadState,
    level: np.ndarray,
    cmd: np.ndarray,
    ctrl_mem: np.ndarray,
    params_arr: np.ndarray,
    gains_arr: np.ndarray,
    dt: float,
    n_steps: int,
    alive: np.ndarray,
    power_out: np.ndarray,
    energy: np.ndarray,
    path_length: np.ndarray,
) -> None:
    """Fly ``n_steps`` physics steps of ``dt`` (s): controller then dynamics at every step.

    Args:
        state: the UAVs (P); updated in place.
        level: (P,) int command level per UAV (``CommandLevel``).
        cmd: (P, 4) command values (see ``CommandLevel``); a NaN yaw holds the heading.
        ctrl_mem: (P, CTRL_MEM) controller memory (integrators); zero it on reset.
        params_arr: ``QuadrotorParams.as_array()``.
        gains_arr: ``ControllerGains.as_array()``.
        dt: physics and control step (s).
        n_steps: number of steps.
        alive: (P,) bool; UAVs with False are neither controlled nor moved.
        power_out, energy, path_length: as in ``step_dynamics``.
    """
    control_and_step_arrays(
        state.pos,
        state.vel,
        state.quat,
        state.omega,
        state.motor,
        level,
        cmd,
        ctrl_mem,
        params_arr,
        gains_arr,
        float(dt),
        int(n_steps),
        alive,
        power_out,
        energy,
        path_length,
    )
