"""The MPC flies the shared simulation along a line and a turn at 5 m/s within 0.3 m RMS."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from baselines.reference import ReferenceConfig, build_reference
from baselines.tracking import MPCTracker
from baselines.tracking_run import fly_reference
from toolkit.scenario import scenario_from_dict
from toolkit.sim.control import CommandLevel, Commands
from toolkit.sim.simulation import Simulation

PAPER = Path(__file__).resolve().parents[2] / "scenarios" / "paper.yaml"


@pytest.fixture(scope="module")
def open_scenario():  # noqa: ANN201
    data = yaml.safe_load(PAPER.read_text())
    data["obstacles"] = []
    return scenario_from_dict(data)


def fly(scenario, points: np.ndarray) -> tuple[np.ndarray, np.ndarray, MPCTracker]:  # noqa: ANN001
    run = fly_reference(scenario, points)
    assert run.all_alive
    return run.errors, run.speeds, run.tracker


def test_straight_line_at_cruise_speed(open_scenario) -> None:  # noqa: ANN001
    pts = np.array([[5.0, 20.0, 5.0], [35.0, 20.0, 5.0]])
    errors, speeds, tracker = fly(open_scenario, pts)
    assert np.sqrt(np.mean(errors**2)) <= 0.3
    assert errors[-1] <= 0.1
    assert speeds.max() == pytest.approx(5.0, abs=0.25)  # it really flew at 5 m/s
    assert tracker.failures[0] == 0


def test_right_angle_turn(open_scenario) -> None:  # noqa: ANN001
    pts = np.array([[5.0, 10.0, 5.0], [22.0, 10.0, 5.0], [22.0, 32.0, 5.0]])
    errors, speeds, tracker = fly(open_scenario, pts)
    assert np.sqrt(np.mean(errors**2)) <= 0.3
    assert errors.max() <= 0.5
    assert speeds.max() == pytest.approx(5.0, abs=0.25)
    assert tracker.failures[0] == 0


def test_failed_solve_falls_back_to_braking(open_scenario) -> None:  # noqa: ANN001
    sim = Simulation(open_scenario, seed=0, log=False)
    tracker = MPCTracker(sim.params, sim.gains, sim.decision_dt)
    n = tracker.cfg.horizon
    bad = np.full((n + 1, 3), np.nan)
    vel = np.array([3.0, 0.0, 0.0])
    u, ok = tracker.solve(0, np.array([5.0, 5.0, 5.0]), vel, np.zeros(2), 0.0, bad, bad, bad)
    assert not ok and tracker.failures[0] == 1
    # braking while flying +x: pitch back (negative), no roll, thrust near the weight
    assert u[1] < -0.05 and abs(u[0]) < 1e-9
    assert u[2] == pytest.approx(sim.params.mass * sim.params.gravity, rel=0.1)


def head_on(scenario, weight: float) -> tuple[float, bool]:  # noqa: ANN001
    """Two UAVs swap places along one line at one altitude; return min distance, collided."""
    from baselines.tracking import MPCConfig

    sim = Simulation(scenario, seed=0, log=False)
    a, b = np.array([8.0, 20.0, 5.0]), np.array([32.0, 20.0, 5.0])
    sim.place_uav(0, a, yaw=0.0)
    sim.place_uav(1, b, yaw=0.0)
    cfg = MPCConfig(separation_weight=weight)
    tracker = MPCTracker(sim.params, sim.gains, sim.decision_dt, cfg, n_uavs=sim.n_uavs)
    refs = [build_reference(np.array([a, b]), 5.0), build_reference(np.array([b, a]), 5.0)]
    n, dt = cfg.horizon, sim.decision_dt
    hold = sim.pos[2].copy()
    closest = np.inf
    for k in range(int(refs[0].duration / dt) + 5):
        preds = [tracker.predicted_positions(i) for i in range(2)]
        preds = [
            p if p is not None else np.repeat(sim.pos[i][None], n + 1, 0)
            for i, p in enumerate(preds)
        ]
        values = np.zeros((3, 4))
        for i in range(2):
            p, v, acc = refs[i].sample(k * dt + dt * np.arange(n + 1))
            u, _ = tracker.solve(
                i, sim.pos[i], sim.vel[i], sim.euler[i, :2], 0.0, p, v, acc, preds[1 - i][None]
            )
            values[i] = [u[0], u[1], 0.0, u[2]]
        values[2] = [*hold, np.nan]
        level = np.array([int(CommandLevel.ATTITUDE)] * 2 + [int(CommandLevel.POSITION)])
        sim.step(Commands(level, values))
        if not sim.alive[:2].all():
            break
        closest = min(closest, float(np.linalg.norm(sim.pos[0] - sim.pos[1])))
    return closest, bool(sim.collided[:2].any())


def test_separation_term_steers_round_a_teammate(open_scenario) -> None:  # noqa: ANN001
    closest, collided = head_on(open_scenario, weight=1000.0)
    assert not collided
    assert closest >= open_scenario.uavs.safety_distance
    # without the term the same references run the UAVs into each other
    closest0, collided0 = head_on(open_scenario, weight=0.0)
    assert collided0 or closest0 < 0.5


def test_a_sharp_corner_after_a_standing_start_takes_the_accelerate_brake_time() -> None:
    """Both ends of the first stretch at rest (a standing start, then a corner no arc may
    round): the stretch takes 2 sqrt(ds / a), the time of accelerating half of it and
    braking the other half, not 2 ds / 0."""
    cfg = ReferenceConfig()
    ds = 0.04
    pts = np.array([[0.0, 0.0, 5.0], [ds, 0.0, 5.0], [ds, 10.0, 5.0]])
    ref = build_reference(pts, 5.0, cfg, valid=lambda p: False, start_speed=0.0)
    stop = int(np.argmin(np.abs(ref.s - ds)))
    assert ref.s[stop] == pytest.approx(ds) and np.linalg.norm(ref.vel[stop]) == 0.0
    assert ref.t[stop] == pytest.approx(2.0 * np.sqrt(ds / cfg.max_accel), rel=1e-9)
    # the 10 m leg from rest to rest: accelerate to 5 m/s at 2 m/s^2 and brake (6.25 m),
    # 3.75 m at cruise; sampled, so within a sample's time
    leg = 2.0 * 5.0 / cfg.max_accel + (10.0 - 2 * 5.0**2 / (2 * cfg.max_accel)) / 5.0
    assert ref.duration - ref.t[stop] == pytest.approx(leg, abs=0.05)


DATA = Path(__file__).resolve().parents[1] / "data"


def _slow_tracker(**cfg: object) -> MPCTracker:
    from baselines.tracking import MPCConfig
    from toolkit.scenario import load_scenario

    sim = Simulation(load_scenario(DATA / "slow_swarm.yaml"), seed=0, log=False)
    return MPCTracker(sim.params, sim.gains, sim.decision_dt, MPCConfig(**cfg), n_uavs=2)


def test_a_cycling_qp_stops_at_its_cap_with_the_answer_of_a_thousand_iterations() -> None:
    # a warm-started solve of tests/data/slow_swarm.yaml whose QP cycles (a rate bound
    # enforced, dropped, enforced ...): it took 200 ms with qrqp's default 1000 iterations
    case = np.load(DATA / "mpc_cycling_qp.npz")
    first = {}
    for cap in (1, 50, 1000):
        tracker = _slow_tracker(qp_iterations=cap)
        res = tracker.solver(x0=case["guess"], p=case["p"], lbx=case["lbx"], ubx=tracker.ubx,
                             lbg=tracker.lbg, ubg=tracker.ubg)
        first[cap] = np.asarray(res["x"]).ravel()[tracker._nx:tracker._nx + 3]
    np.testing.assert_allclose(first[50], first[1000], rtol=1e-9, atol=1e-12)
    assert np.abs(first[1] - first[1000]).max() > 1e-6  # the cap reaches the QP solver


def test_rescues_per_decision_bound_the_rescue_solves() -> None:
    tracker = _slow_tracker(rescues_per_decision=1)
    n = tracker.cfg.horizon
    here = np.array([10.0, 10.0, 5.0])
    ref_pos = np.repeat(here[None], n + 1, axis=0)
    zeros = np.zeros((n + 1, 3))

    # a warm start hovering here with inputs far out of bounds: two SQP iterations do not
    # bring them back, so the warm solve fails and the cold rescue solve succeeds
    failing = np.r_[np.tile(np.r_[here, np.zeros(5)], n + 1), np.full(3 * n, 100.0)]

    def solve(uav: int) -> bool:
        tracker._warm[uav] = failing.copy()
        return tracker.solve(uav, here, np.zeros(3), np.zeros(2), 0.0, ref_pos, zeros,
                             zeros)[1]

    tracker.begin_decision()
    assert solve(0) and tracker.rescues.tolist() == [1, 0]
    assert not solve(1) and tracker.failures.tolist() == [0, 1]  # no rescue left: it brakes
    tracker.begin_decision()
    assert solve(1) and tracker.rescues.tolist() == [1, 1]


def _replay(tracker: MPCTracker, case: np.lib.npyio.NpzFile,
            rescues: int | None = None) -> tuple[np.ndarray, bool]:
    """Solve a recorded MPC case as UAV 0 of ``tracker``: its warm start (none when empty),
    last input and whether its last solve fell back, then the solve's own arguments."""
    tracker._warm[0] = case["warm"].copy() if case["warm"].size else None
    tracker._last_u[0] = case["last_u"].copy()
    tracker._fell_back[0] = bool(case["fell_back"])
    tracker.begin_decision(rescues)
    return tracker.solve(0, case["pos"], case["vel"], case["roll_pitch"], float(case["yaw"]),
                         case["ref_pos"], case["ref_vel"], case["ref_acc"], case["others"])


def test_a_failing_rescue_stops_at_its_iteration_cap_and_the_uav_brakes() -> None:
    # tests/data/slow_swarm.yaml, seed 0: the first solve of a UAV after a fallback, cold
    # started; with 20 SQP iterations it failed after running all 20 (about 200 ms of CPU)
    case = np.load(DATA / "mpc_failing_rescue.npz")
    assert not case["warm"].size and bool(case["fell_back"])
    former = _slow_tracker(rescue_iterations=20)
    u_former, ok_former = _replay(former, case)
    assert not ok_former and former.rescue.stats()["iter_count"] == 20
    tracker = _slow_tracker()
    u, ok = _replay(tracker, case)
    cap = tracker.cfg.rescue_iterations
    assert cap == 10 and tracker.rescue.stats()["iter_count"] == cap
    # it fails all the same, so the UAV brakes: a finite command within the tilt and thrust
    # limits, the braking law's, the same as before
    assert not ok and tracker.failures[0] == 1 and tracker.rescues[0] == 0
    assert np.all(np.isfinite(u))
    assert np.all(np.abs(u[:2]) <= tracker.tilt) and tracker.t_min <= u[2] <= tracker.t_max
    z_ref = float(case["ref_pos"][0, 2])
    brake = tracker.brake(case["vel"], float(case["pos"][2]), z_ref, float(case["yaw"]))
    np.testing.assert_array_equal(u, brake)
    np.testing.assert_array_equal(u, u_former)


def test_a_rescue_is_drawn_from_the_decision_budget_after_a_fallback() -> None:
    case = np.load(DATA / "mpc_failing_rescue.npz")
    tracker = _slow_tracker()
    calls = []
    attempt = tracker._attempt

    def counted(*args: object) -> np.ndarray | None:
        calls.append(args[0])
        return attempt(*args)  # type: ignore[arg-type]

    tracker._attempt = counted  # type: ignore[method-assign]
    # no rescue left in the decision: the UAV that fell back brakes again without a solve
    _, ok = _replay(tracker, case, rescues=0)
    assert not ok and calls == [] and tracker.failures[0] == 1
    # with the decision's budget, it is rescued (cold, from the reference) and pays for it
    _replay(tracker, case)
    left = tracker.cfg.rescues_per_decision - 1
    assert calls == [tracker.rescue] and tracker._rescues_left == left


def test_a_cold_solve_within_the_caps_is_unchanged_bit_for_bit() -> None:
    # slow_swarm, seed 0: a UAV's first solve, cold started, that converged in 7 SQP
    # iterations: the rescue iteration cap (20 before, 10 now) does not reach it
    case = np.load(DATA / "mpc_cold_solve.npz")
    results = {}
    for cap in (10, 20):
        tracker = _slow_tracker(rescue_iterations=cap)
        results[cap] = _replay(tracker, case)
        assert results[cap][1] and tracker.rescue.stats()["iter_count"] == 7
        assert tracker.rescues[0] == 0  # a first solve is no rescue
    np.testing.assert_array_equal(results[10][0], results[20][0])
    np.testing.assert_array_equal(results[10][0], case["u"])
