"""Closed-loop checks of the cascaded flight controller on the quadrotor model."""

from __future__ import annotations

import numpy as np
import pytest

from toolkit.sim.control import (
    CTRL_MEM,
    CommandLevel,
    Commands,
    ControllerGains,
    control_and_step,
)
from toolkit.sim.quadrotor import (
    AIRFRAMES,
    QuadState,
    airsim_generic,
    for_preset,
    quat_to_euler,
    step_dynamics,
)

#: Settling time (5 % band) stated for the 0 -> 5 m/s horizontal velocity step (s).
VELOCITY_STEP_SETTLE_S = 2.0

PARAMS = airsim_generic()
PA = PARAMS.as_array()
GA = ControllerGains().as_array()


class Flight:
    """One or more UAVs flown through ``control_and_step``, recording the first one."""

    def __init__(self, state: QuadState, dt: float = 0.005, params_arr: np.ndarray = PA) -> None:
        self.state = state
        self.dt = dt
        self.pa = params_arr
        n = state.n
        self.mem = np.zeros((n, CTRL_MEM))
        self.alive = np.ones(n, bool)
        self.power = np.zeros(n)
        self.energy = np.zeros(n)
        self.path = np.zeros(n)

    def fly(self, level: CommandLevel, values: list[float], t: float) -> np.ndarray:
        """Fly ``t`` seconds; return rows (time-step, [pos 3, vel 3, euler 3]) of UAV 0."""
        c = Commands.full(self.state.n, level, values).validate()
        rows = []
        for _ in range(int(round(t / self.dt))):
            control_and_step(
                self.state, c.level, c.values, self.mem, self.pa, GA, self.dt, 1,
                self.alive, self.power, self.energy, self.path,
            )  # fmt: skip
            s = self.state
            rows.append(np.concatenate([s.pos[0], s.vel[0], quat_to_euler(s.quat[0])]))
        return np.array(rows)


def _hover_at(z: float = 5.0, yaw: float = 0.0, n: int = 1) -> QuadState:
    return QuadState.hover(np.tile([0.0, 0.0, z], (n, 1)), yaw, PARAMS)


def test_take_off_and_hover_at_5m_within_10cm() -> None:
    s = QuadState.zeros(1)  # on the ground, motors off
    f = Flight(s)
    rec = f.fly(CommandLevel.POSITION, [0.0, 0.0, 5.0, 0.0], 14.0)
    after = rec[int(4.0 / f.dt) :]
    assert np.abs(after[:, 2] - 5.0).max() < 0.1
    assert np.abs(rec[:, :2]).max() < 1e-6
    assert rec[:, 2].max() < 5.1  # no overshoot beyond the band


def test_altitude_hold_during_hover_is_exact_from_hover_state() -> None:
    f = Flight(_hover_at(5.0))
    rec = f.fly(CommandLevel.VELOCITY_ALTITUDE, [0.0, 0.0, 5.0, 0.0], 5.0)
    assert np.abs(rec[:, 2] - 5.0).max() < 1e-6
    np.testing.assert_allclose(f.state.motor[0], PARAMS.hover_input, rtol=1e-6)


@pytest.mark.parametrize("dt", [0.005, 0.0025])
def test_velocity_step_settles_with_small_overshoot(dt: float) -> None:
    f = Flight(_hover_at(5.0), dt)
    rec = f.fly(CommandLevel.VELOCITY_ALTITUDE, [5.0, 0.0, 5.0, 0.0], 6.0)
    vx = rec[:, 3]
    outside = np.flatnonzero(np.abs(vx - 5.0) > 0.05 * 5.0)
    settle = (outside[-1] + 1) * dt
    assert settle <= VELOCITY_STEP_SETTLE_S
    assert vx.max() <= 5.0 * 1.10
    assert np.abs(rec[:, 2] - 5.0).max() < 0.1  # altitude held while accelerating
    assert np.abs(rec[:, 4]).max() < 1e-6  # no cross-track motion
    assert abs(vx[-1] - 5.0) < 0.05
    # level flight at 5 m/s against linear drag needs tilt atan(c v / m g)
    pitch = rec[-1, 7]
    assert pitch == pytest.approx(np.arctan(PARAMS.linear_drag * 5.0 / 9.80665), abs=0.01)


def test_position_step_reaches_target_without_oscillation() -> None:
    f = Flight(_hover_at(5.0))
    target = np.array([10.0, 5.0, 7.0])
    rec = f.fly(CommandLevel.POSITION, [*target, 1.0], 12.0)
    assert np.linalg.norm(rec[-1, :3] - target) < 0.02
    # approach from one side: never past the target by more than 3 cm on any axis
    assert (rec[:, :3] - target).max() < 0.03
    assert rec[-1, 8] == pytest.approx(1.0, abs=0.01)
    assert np.linalg.norm(rec[-1, 3:6]) < 0.02


def test_velocity_level_tracks_3d_velocity_and_nan_yaw_holds_heading() -> None:
    f = Flight(_hover_at(20.0, yaw=0.7))
    rec = f.fly(CommandLevel.VELOCITY, [3.0, -2.0, 1.0, np.nan], 5.0)
    np.testing.assert_allclose(rec[-1, 3:6], [3.0, -2.0, 1.0], atol=0.05)
    assert np.abs(rec[:, 8] - 0.7).max() < 0.02


def test_attitude_level_reaches_commanded_angles() -> None:
    f = Flight(_hover_at(50.0))
    roll, pitch, yaw = 0.2, -0.1, 0.3
    thrust = PARAMS.mass * PARAMS.gravity / (np.cos(roll) * np.cos(pitch))
    rec = f.fly(CommandLevel.ATTITUDE, [roll, pitch, yaw, thrust], 2.0)
    np.testing.assert_allclose(rec[-1, 6:9], [roll, pitch, yaw], atol=0.005)
    # thrust balances weight at this tilt: the vertical speed stays small
    assert abs(rec[-1, 5]) < 0.05


def test_rates_level_tracks_body_rates() -> None:
    f = Flight(_hover_at(50.0))
    weight = PARAMS.mass * PARAMS.gravity
    f.fly(CommandLevel.RATES, [0.5, -0.3, 0.2, weight], 0.4)
    np.testing.assert_allclose(f.state.omega[0], [0.5, -0.3, 0.2], atol=0.02)


def test_motor_level_bypasses_the_controller() -> None:
    a = _hover_at(10.0, n=2)
    b = a.copy()
    cmd = np.array([[0.7, 0.5, 0.6, 0.55], [0.2, 0.3, 0.4, 0.5]])
    level = np.full(2, int(CommandLevel.MOTORS))
    mem = np.zeros((2, CTRL_MEM))
    bufs_a = [np.ones(2, bool), np.zeros(2), np.zeros(2), np.zeros(2)]
    bufs_b = [np.ones(2, bool), np.zeros(2), np.zeros(2), np.zeros(2)]
    control_and_step(a, level, cmd, mem, PA, GA, 0.005, 40, *bufs_a)
    step_dynamics(b, cmd, PA, 0.005, 40, *bufs_b)
    for name in ("pos", "vel", "quat", "omega", "motor"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))
    np.testing.assert_array_equal(bufs_a[3], bufs_b[3])


def test_large_yaw_step_does_not_disturb_attitude_or_altitude() -> None:
    f = Flight(_hover_at(5.0))
    rec = f.fly(CommandLevel.POSITION, [0.0, 0.0, 5.0, 3.1], 5.0)
    assert rec[-1, 8] == pytest.approx(3.1, abs=0.02)
    assert np.abs(rec[:, 2] - 5.0).max() < 0.02
    assert np.abs(rec[:, 6:8]).max() < 0.02


def test_batched_control_equals_each_alone() -> None:
    rng = np.random.default_rng(5)
    n = 5
    s = QuadState.hover(rng.uniform([0, 0, 2], [20, 20, 8], (n, 3)), rng.uniform(-3, 3, n), PARAMS)
    level = np.array([1, 2, 3, 4, 5])
    cmd = np.array(
        [[0.2, 0.1, -0.1, 9.0], [0.1, 0.0, np.nan, 10.0], [1, 2, 0, np.nan], [3, 0, 6, 0.5],
         [5, 5, 5, 1.0]]
    )  # fmt: skip
    Commands(level, cmd).validate()
    batch = s.copy()
    mem = np.zeros((n, CTRL_MEM))
    bufs = [np.ones(n, bool), np.zeros(n), np.zeros(n), np.zeros(n)]
    control_and_step(batch, level, cmd, mem, PA, GA, 0.005, 60, *bufs)
    for i in range(n):
        one = QuadState(*(x[i : i + 1].copy() for x in (s.pos, s.vel, s.quat, s.omega, s.motor)))
        m1 = np.zeros((1, CTRL_MEM))
        b1 = [np.ones(1, bool), np.zeros(1), np.zeros(1), np.zeros(1)]
        control_and_step(one, level[i : i + 1], cmd[i : i + 1], m1, PA, GA, 0.005, 60, *b1)
        np.testing.assert_array_equal(one.pos[0], batch.pos[i])
        np.testing.assert_array_equal(one.quat[0], batch.quat[i])
        np.testing.assert_array_equal(m1[0], mem[i])


def test_commands_full_broadcasts_and_validate_rejects_bad_input() -> None:
    c = Commands.full(3, CommandLevel.POSITION, [1.0, 2.0, 5.0, np.nan]).validate((3,))
    assert c.level.shape == (3,) and c.values.shape == (3, 4)
    np.testing.assert_array_equal(c.values[2, :3], [1.0, 2.0, 5.0])
    assert Commands.full((2, 3), CommandLevel.MOTORS, [0.5] * 4).values.shape == (2, 3, 4)
    Commands.full(1, CommandLevel.ATTITUDE, [0.0, 0.0, np.nan, 9.8]).validate()
    with pytest.raises(ValueError, match="non-finite"):
        Commands.full(1, CommandLevel.RATES, [0.0, 0.0, np.nan, 9.8]).validate()
    with pytest.raises(ValueError, match="non-finite"):
        Commands.full(1, CommandLevel.POSITION, [np.nan, 0.0, 5.0, 0.0]).validate()
    with pytest.raises(ValueError, match="level"):
        Commands(np.array([7]), np.zeros((1, 4))).validate()
    with pytest.raises(ValueError, match="shape"):
        Commands(np.array([1, 1]), np.zeros((3, 4))).validate()
    with pytest.raises(ValueError, match="expected"):
        Commands.full(2, CommandLevel.MOTORS, [0.0] * 4).validate((3,))


def test_saturated_thrust_keeps_roll_and_pitch_control() -> None:
    # full collective demand: the mixer must give up thrust, not attitude
    f = Flight(_hover_at(50.0))
    full = 4.0 * PARAMS.max_thrust
    rec = f.fly(CommandLevel.ATTITUDE, [0.3, -0.2, 0.0, 1.5 * full], 1.5)
    np.testing.assert_allclose(rec[-1, 6:8], [0.3, -0.2], atol=0.01)
    assert f.state.motor[0].max() == pytest.approx(1.0, abs=1e-3)
    np.testing.assert_allclose(rec[int(0.5 / f.dt), 6:8], [0.3, -0.2], atol=0.03)  # promptly
    # near-zero collective: the mixer raises thrust to keep the attitude
    f = Flight(_hover_at(50.0))
    rec = f.fly(CommandLevel.ATTITUDE, [-0.3, 0.2, 0.0, 0.0], 0.5)
    np.testing.assert_allclose(rec[-1, 6:8], [-0.3, 0.2], atol=0.02)


@pytest.mark.parametrize("preset", sorted(AIRFRAMES))
def test_default_gains_fly_every_preset(preset: str) -> None:
    params = for_preset(preset)
    state = QuadState.hover(np.array([[0.0, 0.0, 5.0]]), 0.0, params)
    f = Flight(state, params_arr=params.as_array())
    rec = f.fly(CommandLevel.VELOCITY_ALTITUDE, [0.0, 5.0, 5.0, 0.5], 5.0)
    vy = rec[:, 4]
    outside = np.flatnonzero(np.abs(vy - 5.0) > 0.25)
    assert (outside[-1] + 1) * f.dt <= VELOCITY_STEP_SETTLE_S
    assert vy.max() <= 5.5
    assert np.abs(rec[:, 2] - 5.0).max() < 0.1
    assert rec[-1, 8] == pytest.approx(0.5, abs=0.01)
