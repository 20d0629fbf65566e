"""Quadrotor rigid-body model (paper Eqs. 3-8): airframe parameters, state and the batched kernel.

Frames: world ENU (z up), body FLU (x forward, y left, z up); quaternions ``[w, x, y, z]`` rotate
body vectors into the world; Euler angles are ZYX ``[roll, pitch, yaw]`` (positive pitch lowers
the nose, positive yaw turns counter-clockwise seen from above).

Model, per UAV and physics step ``dt``:

- motor lag: ``u += (1 - exp(-dt/tau)) * (u_cmd - u)`` (exact for a first-order lag with the
  command held over the step), ``u`` clipped to ``[0, 1]``;
- rotor ``i``: thrust ``F_i = u_i * F_max`` along body +z, reaction torque
  ``-s_i * u_i * tau_max`` about body z (``s_i = +1`` for a rotor spinning counter-clockwise
  seen from above), ``F_max = C_T rho n_max^2 D^4``, ``tau_max = C_P rho n_max^2 D^5 / 2pi``
  with ``n_max`` in rev/s (paper Eqs. 3-4, AirSim's rotor); rotor speed ``n_i = n_max sqrt(u_i)``
  because thrust is proportional to ``n^2``; thrust and torque both use the lagged input (AirSim
  takes the torque from the unfiltered command);
- translation: ``v' = -g e3 + (F/m) R e3 - (c/m) (v - w) + F_ext/m`` (ENU; the air velocity
  ``w`` and the external force ``F_ext`` are zero unless ``disturbances`` say otherwise,
  see :func:`physics_step`), with a linear-in-velocity drag
  ``c`` (AirSim's ``linear_drag_coefficient`` = 0.325 used as N·s/m on the world velocity;
  AirSim itself integrates a quadratic drag over the body-box and rotor faces) and a quadratic
  angular drag that bounds the spin of a tumbling airframe;
- rotation: ``I w' = -w x (I w) + G_a + tau - k_w |w| w`` (drag per axis), gyroscopic
  ``G_a = -w x (J_r sum_i s_i Omega_i e3)`` with ``Omega_i = 2 pi n_i`` the rotor's angular speed;
- attitude: ``q0' = -1/2 q_v . w``, ``q_v' = 1/2 (q0 I + [q_v]x) w`` (paper Eqs. 5-6), then
  renormalised;
- ground: the plane ``z = 0`` is inelastic with full friction: a UAV at or below it moving down
  is put on it with zero velocity and zero body rates (attitude kept), so a landed UAV rests.

Rotor power (for energy): ``P_i = C_P rho n_i^3 D^5 = tau_i * Omega_i``.

Integration is semi-implicit (symplectic) Euler: forces from the state at the start of the step
(with the motors already lagged), velocities and rates first, then position and attitude from the
new ones. It is first order, but the fastest closed-loop mode (the rate loop, about 40 ms) is
eight steps long at dt = 5 ms and the motor lag is integrated exactly, so RK4 would cost four
force evaluations for no visible gain; under constant acceleration the velocity is exact and the
position lags by ``a dt t / 2`` (2.5 cm after 1 s of free fall at 5 ms).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numba as nb
import numpy as np

from toolkit.sim import exogenous, layout
from toolkit.sim.exogenous import (
    D_FORCE,
    D_GROUND_MIN_HEIGHT,
    D_GROUND_RADIUS,
    D_THRUST_GAIN,
    D_WIND,
    calm_rows,
    ground_effect_ratio,
)
from toolkit.sim.jitcache import cache_depends_on
from toolkit.sim.layout import Layout

# ---------------------------------------------------------------------------------------------
#: Layout of ``QuadrotorParams.as_array()``, the float64 vector the numba kernels read.
PARAM_LAYOUT = Layout(
    (
        ("mass", 1),  # mass m (kg)
        ("gravity", 1),  # gravity g (m/s^2)
        ("inertia", 3),  # principal inertia Ixx, Iyy, Izz (kg m^2)
        ("max_thrust", 1),  # F_max per rotor (N)
        ("max_torque", 1),  # tau_max per rotor (N m)
        ("motor_time_constant", 1),  # motor time constant tau (s)
        ("linear_drag", 1),  # linear drag c (N s/m)
        ("rotor_inertia", 1),  # rotor inertia J_r (kg m^2)
        ("max_omega", 1),  # rotor angular speed at u = 1 (rad/s)
        ("max_power", 1),  # mechanical power per rotor at u = 1 (W); P = P_max u^1.5
        ("hover_input", 1),  # hover input u_h = m g / (4 F_max)
        ("collision_radius", 1),  # collision radius (m)
        ("rotor_positions", 12),  # 4 x (x, y, z) row-major (m), body frame
        ("rotor_spin", 4),  # s_i (+1 counter-clockwise seen from above)
        ("mixer", 16),  # 4 x 4 row-major inverse allocation: f_i = sum_k M[i,k] [T, tx, ty, tz][k]
        ("angular_drag", 1),  # quadratic angular drag k_w (N m s^2/rad^2)
    )
)
# Offsets as module-level ints: numba reads them as compile-time constants.
P_MASS = PARAM_LAYOUT["mass"]
P_GRAVITY = PARAM_LAYOUT["gravity"]
P_IXX = PARAM_LAYOUT["inertia"]
P_IYY = P_IXX + 1
P_IZZ = P_IXX + 2
P_MAX_THRUST = PARAM_LAYOUT["max_thrust"]
P_MAX_TORQUE = PARAM_LAYOUT["max_torque"]
P_MOTOR_TC = PARAM_LAYOUT["motor_time_constant"]
P_DRAG = PARAM_LAYOUT["linear_drag"]
P_ROTOR_INERTIA = PARAM_LAYOUT["rotor_inertia"]
P_MAX_OMEGA = PARAM_LAYOUT["max_omega"]
P_MAX_POWER = PARAM_LAYOUT["max_power"]
P_HOVER = PARAM_LAYOUT["hover_input"]
P_COLLISION_RADIUS = PARAM_LAYOUT["collision_radius"]
P_ROTOR_POS = PARAM_LAYOUT["rotor_positions"]
P_ROTOR_SPIN = PARAM_LAYOUT["rotor_spin"]
P_MIXER = PARAM_LAYOUT["mixer"]
P_ANGULAR_DRAG = PARAM_LAYOUT["angular_drag"]
N_PARAMS = PARAM_LAYOUT.size  #: length of the parameter vector


def _airsim_quad_x_positions(arm: float, rotor_z: float) -> np.ndarray:
    """Rotor positions (FLU), AirSim QuadX order: front-right, rear-left, front-left, rear-right."""
    d = arm / math.sqrt(2.0)
    return np.array(
        [[d, -d, rotor_z], [-d, d, rotor_z], [d, d, rotor_z], [-d, -d, rotor_z]], dtype=np.float64
    )


@dataclass(frozen=True)
class QuadrotorParams:
    """Airframe of an X-layout quadrotor; defaults are AirSim's generic quad (AirLib).

    Rotor order and spin follow AirSim's ``initializeRotorQuadX``: 0 front-right (CCW),
    1 rear-left (CCW), 2 front-left (CW), 3 rear-right (CW), spins seen from above.
    """

    name: str = "airsim_generic"
    """Preset name."""
    mass: float = 1.0
    """Total mass m (kg); AirSim ``setupFrameGenericQuad``."""
    gravity: float = 9.80665
    """Gravitational acceleration g (m/s^2)."""
    arm_length: float = 0.2275
    """Distance from the centre of mass to each rotor axis (m), X layout."""
    rotor_z: float = 0.025
    """Rotor height offset from the centre of mass (m); AirSim's 2.5 cm (affects inertia only)."""
    thrust_coefficient: float = 0.109919
    """Rotor thrust coefficient C_T (-), GWS 9x5 propeller (AirSim ``RotorParams``)."""
    power_coefficient: float = 0.040164
    """Rotor power/torque coefficient C_P (-)."""
    air_density: float = 1.225
    """Air density rho (kg/m^3)."""
    max_rpm: float = 6396.667
    """Rotor speed at full input u = 1 (rev/min)."""
    propeller_diameter: float = 0.2286
    """Propeller diameter D (m)."""
    motor_time_constant: float = 0.005
    """First-order motor lag time constant tau (s); AirSim ``control_signal_filter_tc``."""
    body_box: tuple[float, float, float] = (0.18, 0.11, 0.04)
    """Central body box x, y, z edge lengths (m), used for the inertia."""
    motor_mass: float = 0.055
    """Mass of one motor assembly (kg), a point mass at each rotor position for the inertia."""
    linear_drag: float = 0.325
    """Linear drag c (N s/m): drag force -c v on the world velocity (AirSim's coefficient)."""
    rotor_inertia: float = 5.0e-5
    """Rotor + propeller inertia J_r about its axis (kg m^2) for the gyroscopic term: a 10 g
    9-inch propeller as a thin rod (m D^2 / 12 = 4.4e-5) plus the motor bell."""
    angular_drag: float = 1.36e-4
    """Quadratic angular drag k_w (N m s^2/rad^2): torque -k_w |w_j| w_j on each body axis.
    AirSim's face drag with its coefficient 0.325 on the four rotor discs (area pi D^2/4 at
    arm/sqrt(2) from the roll and pitch axes): 4 * 0.5 rho 0.325 A r^3 = 1.36e-4."""
    rotor_spin: tuple[float, float, float, float] = (1.0, 1.0, -1.0, -1.0)
    """Spin of each rotor, +1 counter-clockwise seen from above (AirSim QuadX order)."""

    # --- derived ---------------------------------------------------------------------------
    @property
    def max_rev_per_s(self) -> float:
        """Rotor speed at u = 1 (rev/s)."""
        return self.max_rpm / 60.0

    @property
    def max_thrust(self) -> float:
        """Thrust of one rotor at u = 1 (N): C_T rho n^2 D^4."""
        n = self.max_rev_per_s
        return self.thrust_coefficient * self.air_density * n * n * self.propeller_diameter**4

    @property
    def max_torque(self) -> float:
        """Reaction torque of one rotor at u = 1 (N m): C_P rho n^2 D^5 / (2 pi)."""
        n = self.max_rev_per_s
        d5 = self.propeller_diameter**5
        return self.power_coefficient * self.air_density * n * n * d5 / (2.0 * math.pi)

    @property
    def max_power(self) -> float:
        """Mechanical power of one rotor at u = 1 (W): C_P rho n^3 D^5."""
        n = self.max_rev_per_s
        return self.power_coefficient * self.air_density * n**3 * self.propeller_diameter**5

    @property
    def rotor_positions(self) -> np.ndarray:
        """Rotor positions in the body frame (4, 3) (m)."""
        return _airsim_quad_x_positions(self.arm_length, self.rotor_z)

    @property
    def rotor_spin_array(self) -> np.ndarray:
        """Rotor spins as a (4,) array."""
        return np.asarray(self.rotor_spin, dtype=np.float64)

    @property
    def inertia(self) -> np.ndarray:
        """Principal inertia (3,) (kg m^2): box of the non-motor mass plus motor point masses."""
        bx, by, bz = self.body_box
        box_mass = self.mass - 4.0 * self.motor_mass
        box = np.array([by * by + bz * bz, bx * bx + bz * bz, bx * bx + by * by])
        inertia = box_mass / 12.0 * box
        r = self.rotor_positions
        inertia[0] += self.motor_mass * np.sum(r[:, 1] ** 2 + r[:, 2] ** 2)
        inertia[1] += self.motor_mass * np.sum(r[:, 0] ** 2 + r[:, 2] ** 2)
        inertia[2] += self.motor_mass * np.sum(r[:, 0] ** 2 + r[:, 1] ** 2)
        return inertia

    @property
    def hover_input(self) -> float:
        """Rotor input that holds the UAV in hover: m g / (4 F_max)."""
        return self.mass * self.gravity / (4.0 * self.max_thrust)

    @property
    def collision_radius(self) -> float:
        """Radius of the sphere that encloses the airframe (m): arm length + propeller radius."""
        return self.arm_length + 0.5 * self.propeller_diameter

    @property
    def allocation(self) -> np.ndarray:
        """Allocation matrix A (4, 4): ``[T, tau_x, tau_y, tau_z] = A @ f`` for rotor thrusts f."""
        r = self.rotor_positions
        k = self.max_torque / self.max_thrust
        return np.array(
            [np.ones(4), r[:, 1], -r[:, 0], -k * self.rotor_spin_array], dtype=np.float64
        )

    def as_array(self) -> np.ndarray:
        """Pack the parameters into the float64 vector the kernels read (``PARAM_LAYOUT``)."""
        return PARAM_LAYOUT.pack(
            {
                "mass": self.mass,
                "gravity": self.gravity,
                "inertia": self.inertia,
                "max_thrust": self.max_thrust,
                "max_torque": self.max_torque,
                "motor_time_constant": self.motor_time_constant,
                "linear_drag": self.linear_drag,
                "rotor_inertia": self.rotor_inertia,
                "max_omega": 2.0 * math.pi * self.max_rev_per_s,
                "max_power": self.max_power,
                "hover_input": self.hover_input,
                "collision_radius": self.collision_radius,
                "rotor_positions": self.rotor_positions,
                "rotor_spin": self.rotor_spin_array,
                "mixer": np.linalg.inv(self.allocation),
                "angular_drag": self.angular_drag,
            }
        )


def airsim_generic() -> QuadrotorParams:
    """AirSim's generic quad (``setupFrameGenericQuad`` with the default ``RotorParams``)."""
    return QuadrotorParams()


def airsim_flamewheel() -> QuadrotorParams:
    """AirSim's DJI Flamewheel F450 frame (``setupFrameFlamewheel``), drag x4 as AirSim does."""
    return QuadrotorParams(
        name="airsim_flamewheel",
        mass=1.635,
        arm_length=0.225,
        rotor_z=0.15,
        thrust_coefficient=0.11,
        power_coefficient=0.047,
        max_rpm=9500.0,
        body_box=(0.16, 0.10, 0.14),
        motor_mass=0.052,
        linear_drag=0.325 * 4.0,
    )


#: Airframe presets by name (the scenario's ``uavs.airframe``).
AIRFRAMES = {"airsim_generic": airsim_generic, "airsim_flamewheel": airsim_flamewheel}


def for_preset(name: str) -> QuadrotorParams:
    """Return the airframe preset ``name``; ``ValueError`` lists the known presets."""
    try:
        return AIRFRAMES[name]()
    except KeyError:
        known = ", ".join(sorted(AIRFRAMES))
        raise ValueError(f"unknown airframe {name!r}; known presets: {known}") from None


# ---------------------------------------------------------------------------------------------
@dataclass
class QuadState:
    """State of P quadrotors (flat ``P = B*N``), float64 C-contiguous arrays, world ENU."""

    pos: np.ndarray = field(repr=False)
    """Positions (P, 3) (m)."""
    vel: np.ndarray = field(repr=False)
    """World velocities (P, 3) (m/s)."""
    quat: np.ndarray = field(repr=False)
    """Attitudes (P, 4), unit quaternions [w, x, y, z] body -> world."""
    omega: np.ndarray = field(repr=False)
    """Body rates (P, 3) (rad/s), FLU."""
    motor: np.ndarray = field(repr=False)
    """Filtered rotor inputs (P, 4) in [0, 1]."""

    @property
    def n(self) -> int:
        """Number of UAVs P."""
        return self.pos.shape[0]

    @classmethod
    def zeros(cls, n: int) -> QuadState:
        """P UAVs at the origin, level, at rest, motors off."""
        quat = np.zeros((n, 4))
        quat[:, 0] = 1.0
        return cls(np.zeros((n, 3)), np.zeros((n, 3)), quat, np.zeros((n, 3)), np.zeros((n, 4)))

    @classmethod
    def hover(
        cls, positions: np.ndarray, yaw: np.ndarray | float, params: QuadrotorParams
    ) -> QuadState:
        """UAVs at ``positions`` (P, 3), level with heading ``yaw`` (rad), motors at hover input."""
        pos = np.ascontiguousarray(positions, dtype=np.float64).reshape(-1, 3).copy()
        n = pos.shape[0]
        yaw_arr = np.broadcast_to(np.asarray(yaw, dtype=np.float64), (n,))
        state = cls.zeros(n)
        state.pos[:] = pos
        state.quat[:] = quat_from_euler(np.stack([np.zeros(n), np.zeros(n), yaw_arr], axis=1))
        state.motor[:] = params.hover_input
        return state

    def copy(self) -> QuadState:
        """Deep copy."""
        return QuadState(
            self.pos.copy(), self.vel.copy(), self.quat.copy(), self.omega.copy(), self.motor.copy()
        )


def quat_from_euler(euler: np.ndarray) -> np.ndarray:
    """ZYX Euler angles (..., 3) [roll, pitch, yaw] (rad) -> quaternions (..., 4) [w, x, y, z]."""
    e = np.asarray(euler, dtype=np.float64)
    cr, sr = np.cos(e[..., 0] / 2), np.sin(e[..., 0] / 2)
    cp, sp = np.cos(e[..., 1] / 2), np.sin(e[..., 1] / 2)
    cy, sy = np.cos(e[..., 2] / 2), np.sin(e[..., 2] / 2)
    return np.stack(
        [
            cr * cp * cy + sr * sp * sy,
            sr * cp * cy - cr * sp * sy,
            cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy,
        ],
        axis=-1,
    )


def quat_to_euler(quat: np.ndarray) -> np.ndarray:
    """Quaternions (..., 4) [w, x, y, z] -> ZYX Euler angles (..., 3) [roll, pitch, yaw] (rad)."""
    q = np.asarray(quat, dtype=np.float64)
    w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    roll = np.arctan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch = np.arcsin(np.clip(2 * (w * y - z * x), -1.0, 1.0))
    yaw = np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return np.stack([roll, pitch, yaw], axis=-1)


def rotor_power(motor: np.ndarray, params: QuadrotorParams) -> np.ndarray:
    """Mechanical power per rotor (W), ``C_P rho n^3 D^5`` with ``n = n_max sqrt(u)``."""
    u = np.clip(np.asarray(motor, dtype=np.float64), 0.0, 1.0)
    return params.max_power * u * np.sqrt(u)


# ---------------------------------------------------------------------------------------------
# Kernels. ``physics_step`` advances one UAV by one step; both ``step_dynamics`` and the flight
# controller's ``control_and_step`` call it, so there is one dynamics implementation.


@nb.njit(cache=True, inline="always")
def physics_step(pos, vel, quat, omega, motor, i, c0, c1, c2, c3, prm, dt, alpha, air, held):
    """Advance UAV ``i`` by one physics step in place; return (total rotor power W, |dpos| m).

    A numba function inlined into the kernels that call it (``step_dynamics_arrays``, the
    flight controller's ``control_and_step_arrays``).

    Disturbances (``toolkit.sim.disturb`` fills the rows; calm rows change nothing):
    the drag acts on the velocity relative to the air, ``-c (v - wind)``; rotor ``i`` gives
    ``gain_i`` of its thrust and reaction torque (efficiency and motor noise) and, with a
    ground-effect radius ``R > 0``, its thrust times the Cheeseman–Bennett ratio
    ``1 / (1 - (R / 4 z_i)^2)`` at its own height ``z_i`` (held at ``z_min`` below it;
    I. C. Cheeseman and W. E. Bennett, "The effect of the ground on a helicopter rotor in
    forward flight", ARC R&M 3021, 1955); ``force`` is an external world force (downwash).

    Args:
        pos, vel, omega: (P, 3) positions (m), world velocities (m/s), body rates (rad/s).
        quat: (P, 4) attitudes [w, x, y, z]; motor: (P, 4) lagged rotor inputs in [0, 1].
        i: the UAV's row.
        c0, c1, c2, c3: rotor input commands (clipped to [0, 1]), held over the step.
        prm: (N_PARAMS,) ``QuadrotorParams.as_array()``.
        dt: the step (s).
        alpha: ``1 - exp(-dt / tau)``, the exact motor-lag blend for the step.
        air: (``exogenous.STEP_DIST_LAYOUT``) this step's row: wind (m/s), rotor thrust gains.
        held: (``exogenous.HELD_DIST_LAYOUT``) the row held over the call: external force (N),
            ground-effect propeller radius (m, 0: off) and lowest rotor height (m).
    """
    # motor lag (exact first-order discretisation), inputs in [0, 1]
    c0 = min(max(c0, 0.0), 1.0)
    c1 = min(max(c1, 0.0), 1.0)
    c2 = min(max(c2, 0.0), 1.0)
    c3 = min(max(c3, 0.0), 1.0)
    u0 = motor[i, 0] + alpha * (c0 - motor[i, 0])
    u1 = motor[i, 1] + alpha * (c1 - motor[i, 1])
    u2 = motor[i, 2] + alpha * (c2 - motor[i, 2])
    u3 = motor[i, 3] + alpha * (c3 - motor[i, 3])
    motor[i, 0] = u0
    motor[i, 1] = u1
    motor[i, 2] = u2
    motor[i, 3] = u3

    fmax = prm[P_MAX_THRUST]
    tmax = prm[P_MAX_TORQUE]
    g0 = u0 * air[D_THRUST_GAIN]
    g1 = u1 * air[D_THRUST_GAIN + 1]
    g2 = u2 * air[D_THRUST_GAIN + 2]
    g3 = u3 * air[D_THRUST_GAIN + 3]
    f0 = g0 * fmax
    f1 = g1 * fmax
    f2 = g2 * fmax
    f3 = g3 * fmax
    qw = quat[i, 0]
    qx = quat[i, 1]
    qy = quat[i, 2]
    qz = quat[i, 3]
    rp = P_ROTOR_POS
    ge_r = held[D_GROUND_RADIUS]
    if ge_r > 0.0:
        # third row of R: world height of each rotor above the centre of mass
        zx = 2.0 * (qx * qz - qw * qy)
        zy = 2.0 * (qy * qz + qw * qx)
        zz = 1.0 - 2.0 * (qx * qx + qy * qy)
        zmin = held[D_GROUND_MIN_HEIGHT]
        f0 *= ground_effect_ratio(pos[i, 2] + zx * prm[rp] + zy * prm[rp + 1]
                                  + zz * prm[rp + 2], ge_r, zmin)
        f1 *= ground_effect_ratio(pos[i, 2] + zx * prm[rp + 3] + zy * prm[rp + 4]
                                  + zz * prm[rp + 5], ge_r, zmin)
        f2 *= ground_effect_ratio(pos[i, 2] + zx * prm[rp + 6] + zy * prm[rp + 7]
                                  + zz * prm[rp + 8], ge_r, zmin)
        f3 *= ground_effect_ratio(pos[i, 2] + zx * prm[rp + 9] + zy * prm[rp + 10]
                                  + zz * prm[rp + 11], ge_r, zmin)
    thrust = f0 + f1 + f2 + f3
    tx = prm[rp + 1] * f0 + prm[rp + 4] * f1 + prm[rp + 7] * f2 + prm[rp + 10] * f3
    ty = -(prm[rp + 0] * f0 + prm[rp + 3] * f1 + prm[rp + 6] * f2 + prm[rp + 9] * f3)
    s0 = prm[P_ROTOR_SPIN]
    s1 = prm[P_ROTOR_SPIN + 1]
    s2 = prm[P_ROTOR_SPIN + 2]
    s3 = prm[P_ROTOR_SPIN + 3]
    tz = -tmax * (s0 * g0 + s1 * g1 + s2 * g2 + s3 * g3)
    # rotor speeds: thrust ~ n^2 ~ u
    r0 = math.sqrt(u0)
    r1 = math.sqrt(u1)
    r2 = math.sqrt(u2)
    r3 = math.sqrt(u3)
    h = prm[P_ROTOR_INERTIA] * prm[P_MAX_OMEGA] * (s0 * r0 + s1 * r1 + s2 * r2 + s3 * r3)
    power = prm[P_MAX_POWER] * (u0 * r0 + u1 * r1 + u2 * r2 + u3 * r3)

    # R e3 (body z axis in the world)
    bx = 2.0 * (qx * qz + qw * qy)
    by = 2.0 * (qy * qz - qw * qx)
    bz = 1.0 - 2.0 * (qx * qx + qy * qy)

    m = prm[P_MASS]
    kd = prm[P_DRAG] / m
    vx = vel[i, 0]
    vy = vel[i, 1]
    vz = vel[i, 2]
    ax = thrust / m * bx - kd * (vx - air[D_WIND]) + held[D_FORCE] / m
    ay = thrust / m * by - kd * (vy - air[D_WIND + 1]) + held[D_FORCE + 1] / m
    az = thrust / m * bz - kd * (vz - air[D_WIND + 2]) + held[D_FORCE + 2] / m - prm[P_GRAVITY]

    # rotational dynamics: I w' = -w x (I w) - w x (h e3) + tau
    p = omega[i, 0]
    q = omega[i, 1]
    r = omega[i, 2]
    ixx = prm[P_IXX]
    iyy = prm[P_IYY]
    izz = prm[P_IZZ]
    kw = prm[P_ANGULAR_DRAG]
    dp = ((iyy - izz) * q * r - q * h + tx - kw * abs(p) * p) / ixx
    dq = ((izz - ixx) * r * p + p * h + ty - kw * abs(q) * q) / iyy
    dr = ((ixx - iyy) * p * q + tz - kw * abs(r) * r) / izz

    # semi-implicit Euler: velocities first, then positions/attitude with the new velocities
    vx += ax * dt
    vy += ay * dt
    vz += az * dt
    p += dp * dt
    q += dq * dt
    r += dr * dt
    dx = vx * dt
    dy = vy * dt
    dz = vz * dt
    z_new = pos[i, 2] + dz
    if z_new <= 0.0 and vz <= 0.0:
        # ground contact: inelastic, full friction; the UAV rests on the plane
        dz = -pos[i, 2]
        dx = 0.0
        dy = 0.0
        vx = 0.0
        vy = 0.0
        vz = 0.0
        p = 0.0
        q = 0.0
        r = 0.0
    pos[i, 0] += dx
    pos[i, 1] += dy
    pos[i, 2] += dz
    vel[i, 0] = vx
    vel[i, 1] = vy
    vel[i, 2] = vz
    omega[i, 0] = p
    omega[i, 1] = q
    omega[i, 2] = r

    # quaternion kinematics (paper Eqs. 5-6) and renormalisation
    hw = 0.5 * dt
    nw = qw - hw * (qx * p + qy * q + qz * r)
    nx = qx + hw * (qw * p + qy * r - qz * q)
    ny = qy + hw * (qw * q + qz * p - qx * r)
    nz = qz + hw * (qw * r + qx * q - qy * p)
    inv = 1.0 / math.sqrt(nw * nw + nx * nx + ny * ny + nz * nz)
    quat[i, 0] = nw * inv
    quat[i, 1] = nx * inv
    quat[i, 2] = ny * inv
    quat[i, 3] = nz * inv
    return power, math.sqrt(dx * dx + dy * dy + dz * dz)


@nb.njit(cache=True)
def step_dynamics_arrays(
    pos, vel, quat, omega, motor, motor_cmd, prm, dt, n_steps, alive, power_out, energy,
    path_length, air, held,
):
    """Array form of :func:`step_dynamics` (numba kernel; all arguments are arrays or scalars)."""
    alpha = 1.0 - math.exp(-dt / prm[P_MOTOR_TC])
    last = air.shape[1] - 1
    for i in range(pos.shape[0]):
        if not alive[i]:
            continue
        c0 = motor_cmd[i, 0]
        c1 = motor_cmd[i, 1]
        c2 = motor_cmd[i, 2]
        c3 = motor_cmd[i, 3]
        e = 0.0
        d = 0.0
        pw = 0.0
        for k in range(n_steps):
            pw, dl = physics_step(pos, vel, quat, omega, motor, i, c0, c1, c2, c3, prm, dt, alpha,
                                  air[i, min(k, last)], held[i])
            e += pw * dt
            d += dl
        energy[i] += e
        path_length[i] += d
        power_out[i] = pw


# the offsets it reads are computed by toolkit.sim.layout
cache_depends_on(step_dynamics_arrays, layout.__file__, exogenous.__file__)


def step_dynamics(
    state: QuadState,
    motor_cmd: np.ndarray,
    params_arr: np.ndarray,
    dt: float,
    n_steps: int,
    alive: np.ndarray,
    power_out: np.ndarray,
    energy: np.ndarray,
    path_length: np.ndarray,
    air: np.ndarray | None = None,
    held: np.ndarray | None = None,
) -> None:
    """Integrate ``n_steps`` physics steps of ``dt`` (s) in place with rotor commands held.

    Args:
        state: the UAVs (P); updated in place.
        motor_cmd: rotor input commands (P, 4) in [0, 1] (clipped).
        params_arr: ``QuadrotorParams.as_array()``.
        dt: physics step (s).
        n_steps: number of steps.
        alive: (P,) bool; UAVs with False are not moved.
        power_out: (P,) written with the total rotor power of the last step (W).
        energy: (P,) incremented by the sum of rotor power x dt (J).
        path_length: (P,) incremented by the distance flown (m).
        air: (P, S, 7) disturbance rows per physics step (step k reads
            row ``min(k, S - 1)``); held: (P, 5) rows held over the call.
            None: calm (:func:`calm_rows`).
    """
    if air is None or held is None:
        air, held = calm_rows(state.n)
    step_dynamics_arrays(
        state.pos,
        state.vel,
        state.quat,
        state.omega,
        state.motor,
        motor_cmd,
        params_arr,
        float(dt),
        int(n_steps),
        alive,
        power_out,
        energy,
        path_length,
        air,
        held,
    )


__all__ = [
    "AIRFRAMES",
    "N_PARAMS",
    "PARAM_LAYOUT",
    "QuadState",
    "QuadrotorParams",
    "airsim_flamewheel",
    "airsim_generic",
    "for_preset",
    "physics_step",
    "quat_from_euler",
    "quat_to_euler",
    "rotor_power",
    "step_dynamics",
    "step_dynamics_arrays",
]
