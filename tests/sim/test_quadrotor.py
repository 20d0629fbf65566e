"""Physics checks of the quadrotor model against hand-derived results."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from toolkit.sim.quadrotor import (
    QuadrotorParams,
    QuadState,
    airsim_generic,
    for_preset,
    quat_from_euler,
    quat_to_euler,
    rotor_power,
    step_dynamics,
)

DT = 0.005


def _buffers(n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    return np.ones(n, bool), np.zeros(n), np.zeros(n), np.zeros(n)


def _run(state: QuadState, cmd: np.ndarray, params: QuadrotorParams, t: float) -> tuple:
    alive, power, energy, path = _buffers(state.n)
    cmd = np.broadcast_to(np.asarray(cmd, float), (state.n, 4)).copy()
    step_dynamics(state, cmd, params.as_array(), DT, int(round(t / DT)), alive, power, energy, path)
    return power, energy, path


def _airborne(params: QuadrotorParams, z: float = 500.0, n: int = 1) -> QuadState:
    return QuadState.hover(np.tile([0.0, 0.0, z], (n, 1)), 0.0, params)


def test_airsim_generic_constants() -> None:
    p = airsim_generic()
    # AirSim RotorParams: max_thrust 4.179446268 N, max_torque 0.055562 N m
    assert p.max_thrust == pytest.approx(4.179446268, rel=1e-6)
    assert p.max_torque == pytest.approx(0.055562, rel=1e-4)
    # box inertia of (1 - 4 * 0.055) kg over 0.18 x 0.11 x 0.04 m + motors at 0.2275 m (X) and
    # 2.5 cm height, computed by hand: d = 0.2275 / sqrt(2)
    d2 = 0.2275**2 / 2
    box = 0.78 / 12 * np.array([0.11**2 + 0.04**2, 0.18**2 + 0.04**2, 0.18**2 + 0.11**2])
    motors = 4 * 0.055 * np.array([d2 + 0.025**2, d2 + 0.025**2, 2 * d2])
    np.testing.assert_allclose(p.inertia, box + motors, rtol=1e-12)
    assert p.collision_radius == pytest.approx(0.2275 + 0.1143)
    # rotor 0 front-right, 1 rear-left, 2 front-left, 3 rear-right (FLU)
    signs = np.sign(p.rotor_positions[:, :2])
    np.testing.assert_array_equal(signs, [[1, -1], [-1, 1], [1, 1], [-1, -1]])
    assert p.rotor_positions[0, 0] == pytest.approx(0.2275 / math.sqrt(2))


def test_unknown_preset_lists_known_ones() -> None:
    assert for_preset("airsim_generic") == airsim_generic()
    with pytest.raises(ValueError, match="airsim_generic"):
        for_preset("no_such_frame")


def test_hover_thrust_equals_weight_and_holds_position() -> None:
    p = airsim_generic()
    total = 4 * p.hover_input * p.max_thrust
    assert abs(total - p.mass * p.gravity) / (p.mass * p.gravity) < 0.005
    s = _airborne(p, 5.0)
    _run(s, p.hover_input, p, 3.0)
    np.testing.assert_allclose(s.pos[0], [0.0, 0.0, 5.0], atol=1e-9)
    np.testing.assert_allclose(s.vel[0], 0.0, atol=1e-9)
    np.testing.assert_allclose(s.motor[0], p.hover_input, rtol=1e-12)


@pytest.mark.parametrize("factor", [1.005, 0.995])
def test_half_percent_thrust_change_climbs_or_sinks_as_predicted(factor: float) -> None:
    p = airsim_generic()
    s = _airborne(p)
    t = 2.0
    _run(s, p.hover_input * factor, p, t)
    # v' = (factor - 1) g - (c/m) v  ->  v(t) = a tau (1 - exp(-t/tau)), tau = m / c
    a = (factor - 1.0) * p.gravity
    tau = p.mass / p.linear_drag
    expected = a * tau * (1.0 - math.exp(-t / tau))
    assert s.vel[0, 2] == pytest.approx(expected, rel=0.01)
    assert np.sign(s.pos[0, 2] - 500.0) == np.sign(factor - 1.0)


def test_free_fall_accelerates_at_g() -> None:
    p = dataclasses.replace(airsim_generic(), linear_drag=0.0)
    s = _airborne(p)
    s.motor[:] = 0.0
    t = 2.0
    _run(s, 0.0, p, t)
    assert s.vel[0, 2] == pytest.approx(-p.gravity * t, rel=1e-9)
    # semi-implicit Euler: z = z0 - g dt^2 n (n + 1) / 2
    n = round(t / DT)
    assert s.pos[0, 2] == pytest.approx(500.0 - p.gravity * DT**2 * n * (n + 1) / 2, rel=1e-12)
    assert s.pos[0, 2] == pytest.approx(500.0 - 0.5 * p.gravity * t * t, abs=0.06)
    np.testing.assert_allclose(s.vel[0, :2], 0.0, atol=1e-12)


def test_drag_gives_terminal_velocity() -> None:
    p = airsim_generic()
    s = _airborne(p, 5000.0)
    s.motor[:] = 0.0
    t = 30.0  # ten time constants m / c
    _run(s, 0.0, p, t)
    v_terminal = p.mass * p.gravity / p.linear_drag
    assert -s.vel[0, 2] == pytest.approx(v_terminal, rel=0.001)
    # half-way the exponential approach: v(tau) = v_t (1 - 1/e)
    s = _airborne(p, 5000.0)
    s.motor[:] = 0.0
    _run(s, 0.0, p, p.mass / p.linear_drag)
    assert -s.vel[0, 2] == pytest.approx(v_terminal * (1 - math.exp(-1)), rel=0.005)


# rotor i: expected signs of (p, q, r) after raising its input, from the layout and spins:
# tau_x = y_i dF, tau_y = -x_i dF, tau_z = -s_i dtau (s = +1 counter-clockwise seen from above)
ROTOR_STEP_SIGNS = {
    0: (-1, -1, -1),  # front-right, CCW: right side up, nose up, yaws clockwise
    1: (1, 1, -1),  # rear-left, CCW
    2: (1, -1, 1),  # front-left, CW
    3: (-1, 1, 1),  # rear-right, CW
}


@pytest.mark.parametrize("rotor", [0, 1, 2, 3])
def test_one_rotor_step_rolls_pitches_and_yaws_the_right_way(rotor: int) -> None:
    p = dataclasses.replace(airsim_generic(), rotor_inertia=0.0)
    s = _airborne(p)
    du = 0.05
    cmd = np.full(4, p.hover_input)
    cmd[rotor] += du
    s.motor[0] = cmd  # no lag: the step acts at once
    _run(s, cmd, p, DT)
    df = du * p.max_thrust
    x, y, _ = p.rotor_positions[rotor]
    inertia = p.inertia
    expected = np.array(
        [
            y * df / inertia[0],
            -x * df / inertia[1],
            -p.rotor_spin[rotor] * du * p.max_torque / inertia[2],
        ]
    )
    np.testing.assert_allclose(s.omega[0] / DT, expected, rtol=1e-9)
    np.testing.assert_array_equal(np.sign(s.omega[0]), ROTOR_STEP_SIGNS[rotor])
    # the tilt then pushes the UAV sideways: roll < 0 (right side up) accelerates it to +y (left)
    _run(s, cmd, p, 0.3)
    euler = quat_to_euler(s.quat)[0]
    assert np.sign(euler[0]) == ROTOR_STEP_SIGNS[rotor][0]
    assert np.sign(s.vel[0, 1]) == -np.sign(euler[0])


def test_gyroscopic_moment_couples_roll_into_pitch() -> None:
    p = airsim_generic()
    s = _airborne(p)
    cmd = np.array([0.7, 0.7, 0.5, 0.5])  # CCW pair faster: net rotor momentum up (+z)
    s.motor[0] = cmd
    s.omega[0] = [1.0, 0.0, 0.0]
    _run(s, cmd, p, DT)
    omega_max = 2 * math.pi * p.max_rpm / 60
    h = p.rotor_inertia * omega_max * (2 * math.sqrt(0.7) - 2 * math.sqrt(0.5))
    # I_yy q' = (I_zz - I_xx) r p + p h + tau_y with r = 0 and tau_y = 0 (diagonal pairs)
    assert s.omega[0, 1] == pytest.approx(1.0 * h / p.inertia[1] * DT, rel=1e-9)


def test_angular_drag_bounds_the_roll_rate() -> None:
    p = airsim_generic()
    s = _airborne(p, 1e5)
    cmd = np.array([0.4, 0.8, 0.8, 0.4])  # left pair high: pure roll torque, no pitch/yaw/gyro
    s.motor[0] = cmd
    _run(s, cmd, p, 8.0)
    torque = p.rotor_positions[:, 1] @ (cmd * p.max_thrust)
    assert s.omega[0, 0] == pytest.approx(math.sqrt(torque / p.angular_drag), rel=1e-3)
    np.testing.assert_allclose(s.omega[0, 1:], 0.0, atol=1e-9)


def test_quaternion_stays_unit_and_integrates_rates() -> None:
    p = airsim_generic()
    s = _airborne(p, 1e5)
    s.omega[0] = [2.0, -1.5, 3.0]
    _run(s, [0.9, 0.2, 0.6, 0.4], p, 30.0)
    assert abs(np.linalg.norm(s.quat[0]) - 1.0) < 1e-12
    assert np.linalg.norm(s.omega[0]) > 1.0  # it really tumbled
    # constant rate about a principal axis: yaw grows at r
    p0 = dataclasses.replace(p, linear_drag=0.0, angular_drag=0.0)
    s = _airborne(p0, 1e4)
    s.motor[:] = 0.0
    s.omega[0] = [0.0, 0.0, 0.5]
    _run(s, 0.0, p0, 2.0)
    assert quat_to_euler(s.quat)[0, 2] == pytest.approx(1.0, rel=1e-6)


def test_energy_is_the_sum_of_rotor_power_times_dt() -> None:
    p = airsim_generic()
    s = _airborne(p)
    rng = np.random.default_rng(3)
    alive, power, energy, path = _buffers(1)
    pa = p.as_array()
    total = 0.0
    for _ in range(200):
        cmd = rng.uniform(0.3, 0.9, (1, 4))
        step_dynamics(s, cmd, pa, DT, 1, alive, power, energy, path)
        step_power = rotor_power(s.motor, p).sum()
        total += step_power * DT
        assert power[0] == pytest.approx(step_power, rel=1e-12)
    assert energy[0] == pytest.approx(total, rel=1e-12)


def test_hover_energy_matches_analytic_power() -> None:
    p = airsim_generic()
    s = _airborne(p, 5.0)
    t = 10.0
    power, energy, path = _run(s, p.hover_input, p, t)
    n = p.max_rpm / 60 * math.sqrt(p.hover_input)  # rev/s at hover (thrust ~ n^2)
    p_rotor = p.power_coefficient * p.air_density * n**3 * p.propeller_diameter**5
    # cross-check with torque x angular speed
    torque = p.power_coefficient * p.air_density * n**2 * p.propeller_diameter**5 / (2 * math.pi)
    assert p_rotor == pytest.approx(torque * 2 * math.pi * n)
    assert power[0] == pytest.approx(4 * p_rotor, rel=1e-12)
    assert energy[0] == pytest.approx(4 * p_rotor * t, rel=1e-9)
    assert path[0] == pytest.approx(0.0, abs=1e-9)


def test_path_length_of_a_fall() -> None:
    p = dataclasses.replace(airsim_generic(), linear_drag=0.0)
    s = _airborne(p)
    s.motor[:] = 0.0
    _, _, path = _run(s, 0.0, p, 1.0)
    assert path[0] == pytest.approx(500.0 - s.pos[0, 2], rel=1e-12)


def test_ground_contact_no_penetration_and_rest() -> None:
    p = airsim_generic()
    s = _airborne(p, 1.0)
    s.motor[:] = 0.0
    alive, power, energy, path = _buffers(1)
    pa = p.as_array()
    for _ in range(400):
        step_dynamics(s, np.zeros((1, 4)), pa, DT, 1, alive, power, energy, path)
        assert s.pos[0, 2] >= 0.0
    assert s.pos[0, 2] == 0.0
    np.testing.assert_array_equal(s.vel[0], 0.0)
    # resting on the ground with less than hover thrust: stays
    _run(s, 0.9 * p.hover_input, p, 1.0)
    assert s.pos[0, 2] == 0.0
    # more than hover thrust: takes off
    _run(s, 1.2 * p.hover_input, p, 1.0)
    assert s.pos[0, 2] > 0.1


def test_dead_uav_is_not_moved() -> None:
    p = airsim_generic()
    s = _airborne(p, 10.0, n=2)
    alive, power, energy, path = _buffers(2)
    alive[1] = False
    step_dynamics(s, np.zeros((2, 4)), p.as_array(), DT, 100, alive, power, energy, path)
    assert s.pos[0, 2] < 10.0
    np.testing.assert_array_equal(s.pos[1], [0.0, 0.0, 10.0])
    assert energy[1] == 0.0 and path[1] == 0.0


def test_batched_stepping_equals_stepping_each_alone() -> None:
    p = airsim_generic()
    n = 6
    rng = np.random.default_rng(7)
    s = QuadState.hover(rng.uniform([0, 0, 2], [20, 20, 8], (n, 3)), rng.uniform(-3, 3, n), p)
    s.vel[:] = rng.normal(0, 2, (n, 3))
    s.omega[:] = rng.normal(0, 1, (n, 3))
    s.quat[:] = quat_from_euler(rng.uniform(-0.4, 0.4, (n, 3)))
    cmd = rng.uniform(0, 1, (n, 4))
    pa = p.as_array()
    batch = s.copy()
    alive, power, energy, path = _buffers(n)
    step_dynamics(batch, cmd, pa, DT, 50, alive, power, energy, path)
    for i in range(n):
        one = QuadState(*(a[i : i + 1].copy() for a in (s.pos, s.vel, s.quat, s.omega, s.motor)))
        a1, p1, e1, l1 = _buffers(1)
        step_dynamics(one, cmd[i : i + 1].copy(), pa, DT, 50, a1, p1, e1, l1)
        for name in ("pos", "vel", "quat", "omega", "motor"):
            np.testing.assert_array_equal(getattr(one, name)[0], getattr(batch, name)[i])
        assert (p1[0], e1[0], l1[0]) == (power[i], energy[i], path[i])


def test_motor_lag_is_first_order_with_the_airsim_time_constant() -> None:
    p = airsim_generic()
    s = _airborne(p)
    s.motor[:] = 0.0
    _run(s, 1.0, p, p.motor_time_constant)  # one step of dt = tau
    np.testing.assert_allclose(s.motor[0], 1.0 - math.exp(-1.0), rtol=1e-12)


def test_euler_quaternion_round_trip() -> None:
    rng = np.random.default_rng(0)
    e = rng.uniform([-3, -1.5, -3], [3, 1.5, 3], (50, 3))
    np.testing.assert_allclose(quat_to_euler(quat_from_euler(e)), e, atol=1e-12)
