"""Disturbances against known answers: drag balance in wind, hover tilt, ground effect,
downwash, failures, seeding, and the Dryden spectrum's variance and correlation."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from tests.scenario_cases import reject, set_
from toolkit.inform import make_percept
from toolkit.scenario import scenario_from_dict
from toolkit.sim.control import CommandLevel, Commands
from toolkit.sim.disturb import Disturbances
from toolkit.sim.dryden import DrydenFilter, dryden_advance, scales
from toolkit.sim.exogenous import (
    D_FORCE,
    D_GROUND_MIN_HEIGHT,
    D_GROUND_RADIUS,
    D_WIND,
    calm_rows,
)
from toolkit.sim.quadrotor import QuadState, airsim_generic, quat_from_euler, step_dynamics
from toolkit.sim.simulation import BatchSimulation, Simulation

PAPER = Path(__file__).resolve().parents[2] / "scenarios" / "paper.yaml"
DT = 0.005


def _paper(disturbances: dict, **changes: object) -> object:
    """The paper scenario with a ``disturbances`` section (and other top-level sections)."""
    data = yaml.safe_load(PAPER.read_text())
    data["disturbances"] = disturbances
    data.update(changes)
    return scenario_from_dict(data, "test")


def _fly_motors(state: QuadState, u: float, seconds: float, air: np.ndarray,
                held: np.ndarray) -> QuadState:
    """Hold every rotor at input ``u`` for ``seconds``."""
    params = airsim_generic()
    n = state.n
    zeros = np.zeros(n)
    step_dynamics(state, np.full((n, 4), u), params.as_array(), DT, int(round(seconds / DT)),
                  np.ones(n, dtype=np.bool_), zeros.copy(), zeros.copy(), zeros.copy(), air, held)
    return state


# ------------------------------------------------------------------------------ wind
@pytest.mark.parametrize("pitch_deg", [0.0, 4.0, -6.0])
def test_fixed_attitude_drifts_to_the_drag_balance_velocity(pitch_deg: float) -> None:
    """Equal rotors keep the attitude; with linear drag c the velocity settles where
    c (v - w) = T R e3 + m g: v_x = w_x + T sin(theta) / c, v_z = w_z for T cos(theta) = m g."""
    p = airsim_generic()
    theta = math.radians(pitch_deg)
    wind = np.array([3.0, -2.0, 0.5])
    air, held = calm_rows(1)
    air[:, :, D_WIND:D_WIND + 3] = wind
    state = QuadState.hover(np.array([[0.0, 0.0, 500.0]]), 0.0, p)
    state.quat[:] = quat_from_euler(np.array([[0.0, theta, 0.0]]))
    u = p.hover_input / math.cos(theta)
    state.motor[:] = u
    tau = p.mass / p.linear_drag
    _fly_motors(state, u, tau, air, held)
    thrust = 4.0 * u * p.max_thrust
    terminal = wind + np.array([thrust * math.sin(theta) / p.linear_drag, 0.0, 0.0])
    # one time constant in: the first-order approach 1 - 1/e (Euler's error is O(dt/tau))
    np.testing.assert_allclose(state.vel[0], terminal * (1.0 - math.exp(-1.0)), rtol=2e-3,
                               atol=1e-9)
    _fly_motors(state, u, 20.0 * tau, air, held)
    np.testing.assert_allclose(state.vel[0], terminal, rtol=1e-6, atol=1e-6)
    np.testing.assert_allclose(state.quat[0], quat_from_euler(np.array([0.0, theta, 0.0])),
                               atol=1e-12)


@pytest.mark.parametrize("wind_x", [2.0, 6.0])
def test_hover_in_steady_wind_tilts_to_the_analytic_angle(wind_x: float) -> None:
    """Holding a position in wind w, thrust balances weight and drag: tan(tilt) = c w / (m g),
    leaning into the wind."""
    sc = _paper({"wind": {"mean": [wind_x, 0.0, 0.0]}})
    sim = Simulation(sc, seed=0, log=False)
    p = sim.params
    for i in range(sim.n_uavs):
        sim.place_uav(i, (10.0 + 4.0 * i, 20.0, 5.0))
    values = np.array([[10.0 + 4.0 * i, 20.0, 5.0, 0.0] for i in range(sim.n_uavs)])
    cmd = Commands(np.full(sim.n_uavs, int(CommandLevel.POSITION)), values)
    for _ in range(300):  # 30 s
        sim.step(cmd)
    q = sim.quat
    bx = 2.0 * (q[:, 1] * q[:, 3] + q[:, 0] * q[:, 2])
    bz = 1.0 - 2.0 * (q[:, 1] ** 2 + q[:, 2] ** 2)
    tilt = np.degrees(np.arccos(bz))
    expected = math.degrees(math.atan(p.linear_drag * wind_x / (p.mass * p.gravity)))
    np.testing.assert_allclose(tilt, expected, atol=0.05)
    assert np.all(bx < 0.0)  # the thrust leans upwind (wind blows towards +x)
    np.testing.assert_allclose(sim.vel, 0.0, atol=5e-3)  # steady: air drag balanced


# ------------------------------------------------------------------------ ground effect
@pytest.mark.parametrize("z_over_r", [0.3, 0.5, 0.75, 1.0, 2.0, 4.0])
def test_ground_effect_thrust_ratio_matches_cheeseman_bennett(z_over_r: float) -> None:
    """One step from rest, level: m a_z = ratio * T_oge - m g with
    ratio = 1 / (1 - (R / 4z)^2) at the rotor height z (held at 0.5 R below it)."""
    p = airsim_generic()
    radius = 0.5 * p.propeller_diameter
    z_rotor = z_over_r * radius
    u = 0.6
    air, held = calm_rows(1)
    held[:, D_GROUND_RADIUS] = radius
    held[:, D_GROUND_MIN_HEIGHT] = 0.5 * radius
    state = QuadState.hover(np.array([[0.0, 0.0, z_rotor - p.rotor_z]]), 0.0, p)
    state.motor[:] = u
    _fly_motors(state, u, DT, air, held)
    ratio = 1.0 / (1.0 - (radius / (4.0 * max(z_rotor, 0.5 * radius))) ** 2)
    thrust = p.mass * (state.vel[0, 2] / DT + p.gravity)
    assert thrust / (4.0 * u * p.max_thrust) == pytest.approx(ratio, rel=1e-9)
    assert state.vel[0, :2] == pytest.approx([0.0, 0.0], abs=1e-12)


# ----------------------------------------------------------------------------- downwash
def _gpd_downwash(dz: float, r: float, radius: float) -> float:
    """gym-pybullet-drones ``BaseAviary._downwash`` with its cf2x constants."""
    if dz <= 0.0 or r >= 10.0:
        return 0.0
    alpha = 2267.18 * (radius / (4.0 * dz)) ** 2
    beta = 0.16 * dz - 0.11
    return -alpha * math.exp(-0.5 * (r / beta) ** 2)


@pytest.mark.parametrize("offset", [(0.0, 2.0), (0.3, 2.0), (0.5, 3.5), (1.0, 5.0), (0.2, -2.0)])
def test_downwash_force_matches_its_model(offset: tuple[float, float]) -> None:
    """The lower of two UAVs gets the model's force (the upper one none), and it moves the
    lower UAV by F/m in one step."""
    r, dz = offset
    sc = _paper({"downwash": {"enabled": True}})
    sim = Simulation(sc, seed=0, log=False)
    sim.place_uav(0, (10.0, 10.0, 4.0))
    sim.place_uav(1, (10.0 + r, 10.0, 4.0 + dz))
    sim.place_uav(2, (30.0, 30.0, 4.0))
    dist = sim.disturbances
    _, held = dist.period(0.0, sim.batch.pos, sim.batch.alive)
    radius = 0.5 * sim.params.propeller_diameter
    lower, upper = (0, 1) if dz > 0 else (1, 0)
    expected = _gpd_downwash(abs(dz), r, radius)
    assert expected < 0.0
    assert held[lower, D_FORCE + 2] == pytest.approx(expected, rel=1e-12)
    assert held[upper, D_FORCE + 2] == 0.0
    assert held[2, D_FORCE + 2] == 0.0
    p = sim.params
    state = QuadState.hover(np.array([[0.0, 0.0, 50.0]]), 0.0, p)
    air, _ = calm_rows(1)
    _fly_motors(state, p.hover_input, DT, air, held[lower:lower + 1])
    assert state.vel[0, 2] == pytest.approx(expected / p.mass * DT, rel=1e-9)


# ---------------------------------------------------------------------------- actuation
def test_efficiency_losses_and_motor_noise_scale_the_rotor_thrust() -> None:
    """A loss of factor f from its start time multiplies the rotor's thrust gain; the noise
    gains have mean f and standard deviation f * noise_std; one level step from rest with
    every rotor at 0.8 climbs at 0.8 T / m - g."""
    sc = _paper({"motors": {"noise_std": 0.05, "efficiency": [
        {"uav": 1, "factor": 0.8}, {"uav": 2, "motor": 3, "factor": 0.5, "from_s": 1.0}]}})
    dist = Disturbances(sc, airsim_generic(), DT, 10)
    dist.reset([3])
    pos, alive = np.zeros((1, 3, 3)), np.ones((1, 3), dtype=np.bool_)
    early = np.concatenate([dist.period(0.05 * k, pos, alive)[0][:, :, 3:].copy()
                            for k in range(20)], axis=1)
    late = np.concatenate([dist.period(1.0 + 0.05 * k, pos, alive)[0][:, :, 3:].copy()
                           for k in range(200)], axis=1)
    expected = np.array([[1.0] * 4, [0.8] * 4, [1.0, 1.0, 1.0, 0.5]])
    n = late.shape[1]
    np.testing.assert_allclose(late.mean(axis=1), expected, atol=5 * 0.05 / math.sqrt(n))
    np.testing.assert_allclose(late.std(axis=1), 0.05 * expected, rtol=0.1)
    assert early[2, :, 3].mean() == pytest.approx(1.0, abs=0.01)  # the loss starts at 1 s
    p = airsim_generic()
    air, held = calm_rows(1)
    air[:, :, 3:] = 0.8
    state = QuadState.hover(np.array([[0.0, 0.0, 50.0]]), 0.0, p)
    state.motor[:] = 0.6
    _fly_motors(state, 0.6, DT, air, held)
    assert state.vel[0, 2] == pytest.approx(DT * (0.8 * 4 * 0.6 * p.max_thrust / p.mass
                                                  - p.gravity), rel=1e-9)


# ------------------------------------------------------------------------------ faults
def test_a_scheduled_failure_removes_its_uav_at_the_right_step() -> None:
    sc = _paper({"faults": {"scheduled": [{"uav": 1, "at_s": 1.23}]}})
    sim = Simulation(sc, seed=0, log=False)
    hold = Commands(np.full(3, int(CommandLevel.VELOCITY_ALTITUDE)),
                    np.tile([0.0, 0.0, 3.0, np.nan], (3, 1)))
    frozen = None
    for step in range(30):
        sim.step(hold)
        if step < 12:  # t = 1.2 s after step 12
            assert sim.alive.all()
        elif frozen is None:
            frozen = sim.pos[1].copy()
    assert not sim.alive[1] and sim.alive[[0, 2]].all()
    assert sim.lost_time[1] == pytest.approx(1.25)  # first sensor period at or after 1.23 s
    assert sim.failed[1] and not sim.collided.any()
    assert sim.events == [{"t": pytest.approx(1.25), "kind": "failure", "uav": 1, "detail": ""}]
    np.testing.assert_array_equal(sim.pos[1], frozen)


def test_random_failures_are_a_poisson_process() -> None:
    """Failure by time T with rate lam has probability 1 - exp(-lam T) per UAV; the count over
    many seeds lies in its binomial 99.9 % interval."""
    from scipy.stats import binomtest

    rate, horizon = 0.02, 30.0
    sc = _paper({"faults": {"rate_per_s": rate}})
    dist = Disturbances(sc, airsim_generic(), DT, 10)
    seeds = list(range(2000))
    dist.reset(seeds)
    failed = int((dist.fail_time <= horizon).sum())
    n = dist.fail_time.size
    ci = binomtest(failed, n, 1.0 - math.exp(-rate * horizon)).proportion_ci(0.999)
    assert ci.low <= 1.0 - math.exp(-rate * horizon) <= ci.high
    assert failed / n == pytest.approx(1.0 - math.exp(-rate * horizon), abs=0.02)


# ----------------------------------------------------------------------------- seeding
def _gusts(seed: int, **extra: object) -> np.ndarray:
    sc = _paper({"wind": {"mean": [4.0, 1.0, 0.0], "turbulence": {"enabled": True}}, **extra})
    dist = Disturbances(sc, airsim_generic(), DT, 10)
    dist.reset([seed])
    pos, alive = np.zeros((1, 3, 3)), np.ones((1, 3), dtype=np.bool_)
    return np.concatenate([dist.period(0.05 * k, pos, alive)[0][:, :, :3].copy()
                           for k in range(40)], axis=1)


def test_the_same_seed_gives_the_same_gusts_and_another_seed_others() -> None:
    a, b, c = _gusts(5), _gusts(5), _gusts(6)
    np.testing.assert_array_equal(a, b)
    assert np.abs(a - c).max() > 0.1
    # switching motor noise on draws from its own stream: the gusts stay the same
    np.testing.assert_array_equal(a, _gusts(5, motors={"noise_std": 0.1}))


def test_disturbances_leave_the_other_draws_alone() -> None:
    """Start jitter and reports come from the simulation's stream, unchanged by the section."""
    calm = Simulation(_paper({}), seed=9, log=False)
    windy = Simulation(_paper({"wind": {"mean": [3.0, 0.0, 0.0], "turbulence":
                                        {"enabled": True}}, "motors": {"noise_std": 0.1}}),
                       seed=9, log=False)
    np.testing.assert_array_equal(calm.pos, windy.pos)
    np.testing.assert_array_equal(calm.reports, windy.reports)


def test_a_calm_section_flies_bit_for_bit_like_none() -> None:
    plain = Simulation(_paper({}), seed=2, log=False)
    off = Simulation(_paper({"wind": {"turbulence": {"w20": 5.0}}, "downwash": {"k1": 1.0}}),
                     seed=2, log=False)
    cmd = Commands(np.full(3, int(CommandLevel.POSITION)), np.tile([20.0, 20.0, 5.0, 0.0], (3, 1)))
    for _ in range(20):
        plain.step(cmd)
        off.step(cmd)
    np.testing.assert_array_equal(plain.pos, off.pos)


# ------------------------------------------------------------------------------ Dryden
def test_dryden_scales_follow_mil_f_8785c() -> None:
    """At h = 100 ft: L_w = 100 ft, L_u = 100 / (0.177 + 0.0823)^1.2 ft; sigma_w = 0.1 W20."""
    length, sigma = scales(100 * 0.3048, 10.0)
    base = 0.177 + 0.000823 * 100
    np.testing.assert_allclose(length, np.array([100 / base**1.2, 100 / base**1.2, 100]) * 0.3048)
    np.testing.assert_allclose(sigma, [1.0 / base**0.4, 1.0 / base**0.4, 1.0])


def test_dryden_gusts_have_the_spectrum_variance_and_correlation() -> None:
    """Sampled gusts match R_u(t) = s^2 exp(-Vt/L) and R_v(t) = s^2 (1 - Vt/2L) exp(-Vt/L)
    at lags 0, L/(2V) and L/V (sampling step chosen as L_w/(8V) to keep the test short; the
    discretisation is exact at any step)."""
    altitude, w20, v = 5.0, 6.0, 5.0
    length, sigma = scales(altitude, w20)
    dt = length[2] / v / 8.0
    f = DrydenFilter.design(altitude, w20, v, dt)
    rng = np.random.default_rng(0)
    n_proc, n_steps = 400, 6000
    state = rng.standard_normal((n_proc, 5)) @ f.start.T
    gusts = np.empty((n_proc, n_steps, 3))
    dryden_advance(state, f.phi, f.gain, f.out, rng.standard_normal((n_proc, n_steps, 5)), gusts)
    for axis in range(3):
        x = gusts[:, :, axis]
        tau = length[axis] / v
        var = x.var()
        assert var == pytest.approx(sigma[axis] ** 2, rel=0.05), axis
        for frac in (0.5, 1.0):
            lag = int(round(frac * tau / dt))
            t = lag * dt / tau
            rho = float((x[:, :-lag] * x[:, lag:]).mean() / var)
            expected = math.exp(-t) if axis == 0 else (1.0 - t / 2.0) * math.exp(-t)
            assert rho == pytest.approx(expected, abs=0.03), (axis, frac)


def test_dryden_u_filter_is_the_exact_first_order_step() -> None:
    f = DrydenFilter.design(5.0, 4.0, 5.0, DT)
    a = math.exp(-DT * 5.0 / f.length[0])
    assert f.phi[0, 0] == pytest.approx(a, rel=1e-12)
    assert f.gain[0, 0] * f.out[0, 0] == pytest.approx(f.sigma[0] * math.sqrt(1 - a * a),
                                                       rel=1e-9)


# ------------------------------------------------------------------------------ schema
def test_disturbance_fields_are_validated_with_their_location() -> None:
    reject(set_("disturbances", {"faults": {"scheduled": [{"uav": 9, "at_s": 1.0}]}}),
           "disturbances.faults.scheduled[0].uav", "UAV 9 does not exist")
    reject(set_("disturbances", {"motors": {"efficiency": [{"uav": 0, "factor": 1.5}]}}),
           "disturbances.motors.efficiency[0].factor", "1")
    reject(set_("disturbances", {"sensing": {"detection_probability": -0.1}}),
           "disturbances.sensing.detection_probability", "0")
    reject(set_("disturbances", {"wind": {"speed": 3.0}}), "disturbances.wind.speed",
           "unknown key")


def test_a_restarted_copy_replays_its_disturbed_episode() -> None:
    """With wind and turbulence, motor noise and a loss, failures and sensing errors on, a
    copy restarted by ``reset_copies`` in the middle of its noise blocks replays the episode
    of a fresh simulation with its seed (truth, failures, percepts), and the copy beside it
    flies on as a simulation that was never interrupted."""
    sc = _paper({
        "wind": {"mean": [3.0, 1.0, 0.0], "turbulence": {"enabled": True}},
        "motors": {"noise_std": 0.05, "efficiency": [{"uav": 2, "factor": 0.8, "from_s": 0.3}]},
        "faults": {"scheduled": [{"uav": 1, "at_s": 0.73}], "rate_per_s": 0.2},
        "sensing": {"position_std": 0.3, "velocity_std": 0.1, "attitude_std_deg": 1.0,
                    "range_dropout": 0.2, "detection_probability": 0.7,
                    "false_detection_rate": 0.5},
    })
    batch, alone, other = BatchSimulation(sc, [1, 2]), Simulation(sc, 9), Simulation(sc, 2)
    over = np.zeros((3, 4))
    over[:, 2] = 5.0

    def fly(steps: int, *sims: object) -> None:
        for _ in range(steps):
            for sim in sims:
                target = sim.target_pos[..., 0, :2].reshape(-1, 2)
                values = np.tile(over, (len(target), 1, 1))
                values[:, 0, :2] = target  # UAV 0 over target 0, the others hold at 5 m
                values[:, 1:, :2] = sim.pos[..., 1:, :2].reshape(len(target), 2, 2)
                level = np.full((len(target), 3), int(CommandLevel.POSITION))
                sim.step(Commands(level.reshape(sim.alive.shape), values.reshape(
                    (*sim.alive.shape, 4))))

    fly(5, batch, other)  # 10 sensor periods: half a noise block
    batch.reset_copies([0], [9])
    for copy, sim in ((0, batch), (None, alone)):
        where = (*sim.target_pos[..., 0, :2].reshape(-1, 2)[0], 5.0)
        if copy is None:
            sim.place_uav(0, where)
        else:
            sim.place_uav(copy, 0, where)
    # on past the end of every noise block (20 sensor periods, 20 decision steps), so the
    # copies draw their next blocks at different periods
    fly(24, batch, alone, other)
    for copy, single in ((0, alone), (1, other)):
        ref = single.batch
        for name in ("pos", "vel", "quat", "ranges", "detected", "detect_time", "failed",
                     "lost_time", "coverage_bits"):
            np.testing.assert_array_equal(getattr(batch, name)[copy], getattr(ref, name)[0])
        assert batch.events[copy] == ref.events[0]
        mine, theirs = make_percept(batch, copy), make_percept(single)
        for name in ("time", "pos", "vel", "quat", "ranges", "detected", "detect_time",
                     "detect_pos", "detected_by", "seen_time", "seen_pos"):
            np.testing.assert_array_equal(getattr(mine, name), getattr(theirs, name))
    # the comparison covered every part: a failure, true and false detections, noise
    assert batch.failed[0, 1] and any(e["kind"] == "failure" for e in batch.events[0])
    assert batch.detected[0, 0]
    assert batch.sensing.false_count[0].sum() > 0
    assert not np.array_equal(make_percept(batch, 0).pos, batch.pos[0])
