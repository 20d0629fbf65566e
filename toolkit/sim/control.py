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

The stages are numba functions in ``toolkit.sim.cascade`` (gains: ``toolkit.sim.gains``), all
inlined into the one kernel here, which then takes one rigid-body step
(``toolkit.sim.quadrotor.physics_step``).

With the defaults on ``airsim_generic`` (physics_dt 0.005 s and 0.0025 s alike): a 0 -> 5 m/s
``VELOCITY_ALTITUDE`` step settles within 5 % in about 1.2 s with under 1 % overshoot and 2 cm of
altitude deviation; a take-off to 5 m stays within 1 cm after 4 s; a 10 m position step arrives
without overshoot (see tests/sim/test_control.py for the asserted bounds).
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

import toolkit.sim.gains as gain_settings
from toolkit.sim import cascade, exogenous, layout, quadrotor
from toolkit.sim.cascade import CTRL_MEM, motor_commands
from toolkit.sim.commands import CommandLevel, Commands
from toolkit.sim.exogenous import calm_rows
from toolkit.sim.gains import G_MAX_TILT, ControllerGains
from toolkit.sim.jitcache import cache_depends_on
from toolkit.sim.quadrotor import P_MOTOR_TC, QuadState, physics_step

_MOTORS = int(CommandLevel.MOTORS)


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
    air,
    held,
):
    """Array form of :func:`control_and_step` (numba kernel): the cascade, then the dynamics."""
    alpha = 1.0 - math.exp(-dt / prm[P_MOTOR_TC])
    tan_tilt = math.tan(gains[G_MAX_TILT])
    last = air.shape[1] - 1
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
        for k in range(n_steps):
            if lev == _MOTORS:
                c0, c1, c2, c3 = k0, k1, k2, k3
            else:
                c0, c1, c2, c3 = motor_commands(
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
            pw, dl = physics_step(pos, vel, quat, omega, motor, i, c0, c1, c2, c3, prm, dt, alpha,
                                  air[i, min(k, last)], held[i])
            e += pw * dt
            d += dl
        energy[i] += e
        path_length[i] += d
        power_out[i] = pw


# The kernel inlines the stages and the rigid-body step and reads offsets from these modules.
cache_depends_on(
    control_and_step_arrays,
    cascade.__file__,
    exogenous.__file__,
    gain_settings.__file__,
    layout.__file__,
    quadrotor.__file__,
)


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
    air: np.ndarray | None = None,
    held: np.ndarray | None = None,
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
        power_out, energy, path_length, air, held: as in ``step_dynamics`` (None: calm).
    """
    if air is None or held is None:
        air, held = calm_rows(state.n)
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
        air,
        held,
    )


__all__ = [
    "CTRL_MEM",
    "CommandLevel",
    "Commands",
    "ControllerGains",
    "control_and_step",
    "control_and_step_arrays",
]
