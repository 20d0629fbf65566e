"""The stages of the cascaded flight controller, as numba functions inlined into one kernel.

In the style of gym-pybullet-drones' ``DSLPIDControl`` (position control, then attitude
control), one function per stage, each entered with the state of one UAV and returning
scalars, so numba inlines the whole cascade into ``control_and_step_arrays``:

``_position_stage`` / ``_altitude_stage`` -> velocity set-point -> ``_velocity_stage`` ->
thrust vector -> ``_thrust_stage`` (or ``_euler_stage`` for an ``ATTITUDE`` command) ->
desired attitude and collective thrust -> ``_attitude_stage`` -> body-rate set-point ->
``_rate_stage`` -> body torques -> ``_mix`` -> rotor inputs. :func:`motor_commands` enters
the cascade at the command's level. The maths is described in ``toolkit.sim.control``.
"""

from __future__ import annotations

import math

import numba as nb

from toolkit.sim.commands import CommandLevel
from toolkit.sim.gains import (
    G_ATT_KP_RP,
    G_ATT_KP_YAW,
    G_MAX_ACCEL_XY,
    G_MAX_ACCEL_Z,
    G_MAX_RATE_RP,
    G_MAX_RATE_YAW,
    G_MAX_SPEED_XY,
    G_MAX_SPEED_Z,
    G_MIN_THRUST_RATIO,
    G_POS_DECEL_XY,
    G_POS_KP_XY,
    G_POS_KP_Z,
    G_RATE_INT_LIMIT,
    G_RATE_INT_ZONE,
    G_RATE_KD_RP,
    G_RATE_KI_RP,
    G_RATE_KI_YAW,
    G_RATE_KP_RP,
    G_RATE_KP_YAW,
    G_VEL_INT_LIMIT,
    G_VEL_INT_ZONE,
    G_VEL_KI_XY,
    G_VEL_KI_Z,
    G_VEL_KP_XY,
    G_VEL_KP_Z,
)
from toolkit.sim.layout import Layout
from toolkit.sim.quadrotor import (
    P_DRAG,
    P_GRAVITY,
    P_IXX,
    P_IYY,
    P_IZZ,
    P_MASS,
    P_MAX_THRUST,
    P_MIXER,
)

#: Layout of one row of the controller memory ``ctrl_mem`` (P, CTRL_MEM).
MEM_LAYOUT = Layout(
    (
        ("vel_int", 3),  # velocity integrators x, y, z (m/s^2)
        ("rate_int", 3),  # rate integrators p, q, r (rad/s^2)
        ("prev_omega", 3),  # body rates at the previous step (rad/s), for the derivative term
        ("held_yaw", 1),  # heading held while the yaw command is NaN (rad)
        ("yaw_held", 1),  # 1 while held_yaw is valid
        ("started", 1),  # 1 once prev_omega is valid
    )
)
M_VEL_INT = MEM_LAYOUT["vel_int"]
M_RATE_INT = MEM_LAYOUT["rate_int"]
M_PREV_OMEGA = MEM_LAYOUT["prev_omega"]
M_HELD_YAW = MEM_LAYOUT["held_yaw"]
M_YAW_HELD = MEM_LAYOUT["yaw_held"]
M_STARTED = MEM_LAYOUT["started"]
CTRL_MEM = MEM_LAYOUT.size  #: width of ``ctrl_mem`` rows

_ATTITUDE = int(CommandLevel.ATTITUDE)
_VELOCITY = int(CommandLevel.VELOCITY)
_VEL_ALT = int(CommandLevel.VELOCITY_ALTITUDE)
_POSITION = int(CommandLevel.POSITION)


@nb.njit(cache=True, inline="always")
def _clip(x, lo, hi):
    """``x`` limited to [lo, hi]."""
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


# --------------------------------------------------------------------------------- stages
# Each stage takes one UAV's state as scalars (read once by ``motor_commands``, before any
# write to ``mem``, so the compiled loop keeps them in registers) and returns scalars; ``g`` is
# the (len(GAIN_LAYOUT),) gain vector, ``prm`` the (N_PARAMS,) airframe vector, ``mem`` the
# (P, CTRL_MEM) controller memory, of which a stage updates row ``i``.


@nb.njit(cache=True, inline="always")
def _yaw_setpoint(qw, qx, qy, qz, i, yaw_cmd, mem):
    """Yaw set-point (rad): ``yaw_cmd``, or while it is NaN the heading held since it became NaN.

    qw..qz: the UAV's attitude [w, x, y, z]; updates the held-yaw entries of ``mem[i]``.
    """
    if math.isnan(yaw_cmd):
        if mem[i, M_YAW_HELD] == 0.0:
            mem[i, M_HELD_YAW] = math.atan2(
                2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz)
            )
            mem[i, M_YAW_HELD] = 1.0
        return mem[i, M_HELD_YAW]
    mem[i, M_YAW_HELD] = 0.0
    return yaw_cmd


@nb.njit(cache=True, inline="always")
def _altitude_stage(pz, z, g):
    """Altitude set-point ``z`` (m) at altitude ``pz`` (m) -> vertical speed set-point (m/s)."""
    return g[G_POS_KP_Z] * (z - pz)


@nb.njit(cache=True, inline="always")
def _position_stage(px, py, pz, x, y, z, g):
    """Position set-point (x, y, z) m at position (px, py, pz) -> velocity set-point (m/s).

    Horizontally a P law on the distance, capped by the speed from which braking at
    ``pos_decel_xy`` stops at the goal; vertically the altitude stage.
    """
    ddx = x - px
    ddy = y - py
    dist = math.sqrt(ddx * ddx + ddy * ddy)
    vmag = min(g[G_POS_KP_XY] * dist, math.sqrt(2.0 * g[G_POS_DECEL_XY] * dist))
    vdx = 0.0
    vdy = 0.0
    if dist > 0.0:
        vdx = vmag * ddx / dist
        vdy = vmag * ddy / dist
    return vdx, vdy, _altitude_stage(pz, z, g)


@nb.njit(cache=True, inline="always")
def _velocity_stage(vx, vy, vz, i, vdx, vdy, vdz, mem, m, grav, prm, g, dt, tan_tilt):
    """Velocity set-point (m/s, world) -> thrust vector (fx, fy, fz) N in the world frame.

    (vx, vy, vz): the UAV's velocity (m/s); m: mass (kg); grav: g (m/s^2). The set-point is limited
    to ``max_speed_xy`` / ``max_speed_z``; a PI law with gravity and drag feed-forward gives the
    acceleration demand, limited to ``max_accel_*`` and to the tilt limit (``tan_tilt =
    tan(max_tilt)``); each integrator runs only while its axis error is inside ``vel_int_zone`` and
    its demand inside the limits (anti-windup), and is kept in ``mem[i, M_VEL_INT:+3]``. The
    vertical thrust is at least ``min_thrust_ratio`` of the weight.
    """
    sp = math.sqrt(vdx * vdx + vdy * vdy)
    if sp > g[G_MAX_SPEED_XY]:
        vdx *= g[G_MAX_SPEED_XY] / sp
        vdy *= g[G_MAX_SPEED_XY] / sp
    vdz = _clip(vdz, -g[G_MAX_SPEED_Z], g[G_MAX_SPEED_Z])
    # velocity PI with gravity and drag feed-forward
    ex = vdx - vx
    ey = vdy - vy
    ez = vdz - vz
    kdrag = prm[P_DRAG] / m
    ax = g[G_VEL_KP_XY] * ex + mem[i, M_VEL_INT] + kdrag * vx
    ay = g[G_VEL_KP_XY] * ey + mem[i, M_VEL_INT + 1] + kdrag * vy
    az = g[G_VEL_KP_Z] * ez + mem[i, M_VEL_INT + 2] + kdrag * vz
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
    return fx, fy, fz


@nb.njit(cache=True, inline="always")
def _thrust_stage(qw, qx, qy, qz, fx, fy, fz, yaw_d):
    """Thrust vector (N, world) and heading (rad) -> desired attitude and collective thrust.

    qw..qz: the UAV's attitude. Returns ``(dw, dx, dy, dz, thrust)``: the attitude [w, x, y, z] with
    body z along the thrust vector and body x in the vertical plane of the heading ``yaw_d`` (``b1 =
    y_c x b3`` with ``y_c = (-sin, cos, 0)``, so the ZYX yaw is exactly ``yaw_d``), and the thrust
    vector projected on the current body z axis (N).
    """
    fn = math.sqrt(fx * fx + fy * fy + fz * fz)
    b3x = fx / fn
    b3y = fy / fn
    b3z = fz / fn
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
    zx = 2.0 * (qx * qz + qw * qy)
    zy = 2.0 * (qy * qz - qw * qx)
    zz = 1.0 - 2.0 * (qx * qx + qy * qy)
    return dw, dx, dy, dz, fx * zx + fy * zy + fz * zz


@nb.njit(cache=True, inline="always")
def _euler_stage(roll, pitch, yaw):
    """ZYX Euler angles (rad) of an ``ATTITUDE`` command -> desired attitude (w, x, y, z)."""
    hr = 0.5 * roll
    hp = 0.5 * pitch
    hy = 0.5 * yaw
    cr = math.cos(hr)
    sr = math.sin(hr)
    cp = math.cos(hp)
    spt = math.sin(hp)
    cyw = math.cos(hy)
    syw = math.sin(hy)
    return (
        cr * cp * cyw + sr * spt * syw,
        sr * cp * cyw - cr * spt * syw,
        cr * spt * cyw + sr * cp * syw,
        cr * cp * syw - sr * spt * cyw,
    )


@nb.njit(cache=True, inline="always")
def _attitude_stage(qw, qx, qy, qz, dw, dx, dy, dz, g):
    """Desired attitude (w, x, y, z) -> body-rate set-point (p, q, r) rad/s.

    qw..qz: the UAV's attitude. Tilt first (``_tilt_first``), then P on the error quaternion
    ``conj(q) * q_d`` taken the shortest way round, limited to ``max_rate_rp`` / ``max_rate_yaw``.
    """
    dw, dx, dy, dz = _tilt_first(qw, qx, qy, qz, dw, dx, dy, dz, g)
    ew, ex_, ey_, ez_ = _qmul(qw, -qx, -qy, -qz, dw, dx, dy, dz)
    k = 2.0 * g[G_ATT_KP_RP] if ew >= 0.0 else -2.0 * g[G_ATT_KP_RP]
    rrp = g[G_MAX_RATE_RP]
    return (
        _clip(k * ex_, -rrp, rrp),
        _clip(k * ey_, -rrp, rrp),
        _clip(k * ez_, -g[G_MAX_RATE_YAW], g[G_MAX_RATE_YAW]),
    )


@nb.njit(cache=True, inline="always")
def _rate_stage(p, q, r, i, wd0, wd1, wd2, mem, prm, g, dt):
    """Body-rate set-point (rad/s) -> body torques (tx, ty, tz) N m.

    (p, q, r): the UAV's body rates (rad/s). PID per axis (derivative on the measured roll/pitch
    rate) gives the angular acceleration, times the inertia plus ``w x I w``. Integrators (``mem[i,
    M_RATE_INT:+3]``) run only while the axis error is inside ``rate_int_zone``; ``mem[i,
    M_PREV_OMEGA:+3]`` keeps the rates of the previous step.
    """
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
    return tx, ty, tz


# ------------------------------------------------------------------------------- the cascade
@nb.njit(cache=True, inline="always")
def motor_commands(pos, vel, quat, omega, i, lev, k0, k1, k2, k3, mem, prm, g, dt, tan_tilt):
    """Run the cascade for UAV ``i`` from level ``lev`` with values k0..k3; return u0..u3.

    pos, vel, omega: (P, 3); quat: (P, 4); mem: (P, CTRL_MEM) controller memory (updated);
    prm: (N_PARAMS,) airframe vector; g: (len(GAIN_LAYOUT),) gain vector; dt: the step (s);
    ``tan_tilt`` is ``tan(max_tilt)``, computed once per kernel call. A ``MOTORS`` command
    needs no cascade: the caller passes its values straight to the dynamics.
    """
    # read the state once, before the stages write to mem: the compiler cannot tell the arrays
    # apart and would load them again after every write (measured: 25 % slower)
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
        yaw_d = _yaw_setpoint(qw, qx, qy, qz, i, k2 if lev == _ATTITUDE else k3, mem)
    if lev >= _VELOCITY:
        if lev == _POSITION:
            vdx, vdy, vdz = _position_stage(pos[i, 0], pos[i, 1], pos[i, 2], k0, k1, k2, g)
        elif lev == _VEL_ALT:
            vdx, vdy, vdz = k0, k1, _altitude_stage(pos[i, 2], k2, g)
        else:
            vdx, vdy, vdz = k0, k1, k2
        fx, fy, fz = _velocity_stage(
            vel[i, 0], vel[i, 1], vel[i, 2], i, vdx, vdy, vdz, mem, m, grav, prm, g, dt, tan_tilt
        )
        dw, dx, dy, dz, thrust = _thrust_stage(qw, qx, qy, qz, fx, fy, fz, yaw_d)
    elif lev == _ATTITUDE:
        dw, dx, dy, dz = _euler_stage(k0, k1, yaw_d)
        thrust = k3
    else:
        dw, dx, dy, dz, thrust = 1.0, 0.0, 0.0, 0.0, k3
    if lev >= _ATTITUDE:
        # one attitude stage for both entries, so it is compiled once
        wd0, wd1, wd2 = _attitude_stage(qw, qx, qy, qz, dw, dx, dy, dz, g)
    else:
        wd0, wd1, wd2 = k0, k1, k2
    tx, ty, tz = _rate_stage(p, q, r, i, wd0, wd1, wd2, mem, prm, g, dt)
    thrust = _clip(thrust, 0.0, 4.0 * fmax)
    return _mix(thrust, tx, ty, tz, prm)


@nb.njit(cache=True, inline="always")
def _mix(thrust, tx, ty, tz, prm):
    """Collective thrust (N) and body torques (N m) -> rotor inputs u0..u3 in [0, 1].

    Inverse allocation (``prm``'s mixer, (4, 4) row-major) with saturation: the roll/pitch
    differential is kept over the collective thrust, and the yaw torque is scaled down first.
    """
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
    """Largest share (<= k) of yaw input ``y`` that keeps ``u + share * y`` in [0, 1]."""
    if y > 0.0:
        k = min(k, max(0.0, (1.0 - u) / y))
    elif y < 0.0:
        k = min(k, max(0.0, -u / y))
    return k


__all__ = ["CTRL_MEM", "MEM_LAYOUT", "motor_commands"]
