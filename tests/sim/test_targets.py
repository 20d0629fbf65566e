"""Target motion against analytic positions, and seeded report draws."""

from __future__ import annotations

import numpy as np
import pytest

from toolkit.sim.targets import TargetSet, target_positions

BOUNDS = np.array([[0.0, 40.0], [0.0, 30.0], [0.0, 10.0]])


def _set() -> TargetSet:
    return TargetSet.from_arrays(
        [[5.0, 5.0, 0.0], [38.0, 20.0, 0.0], [10.0, 10.0, 0.0], [2.0, 2.0, 0.0]],
        BOUNDS,
        velocity=[None, [1.0, 2.0, 0.0], None, None],
        waypoints=[None, None, [[14.0, 10.0, 0.0], [14.0, 13.0, 0.0]],
                   [[2.0, 2.0, 0.0], [6.0, 2.0, 0.0], [6.0, 5.0, 0.0]]],
        speed=[0.0, 0.0, 1.0, 2.0],
        loop=[False, False, True, False],
    )


def test_static_target_stays() -> None:
    ts = _set()
    for t in (0.0, 3.3, 1e4):
        pos, vel = ts.state_at(t)
        np.testing.assert_array_equal(pos[0], [5.0, 5.0, 0.0])
        np.testing.assert_array_equal(vel[0], 0.0)


@pytest.mark.parametrize(
    ("t", "want_pos", "want_vel"),
    [
        (1.0, [39.0, 22.0, 0.0], [1.0, 2.0, 0.0]),
        (6.0, [36.0, 28.0, 0.0], [-1.0, -2.0, 0.0]),  # x bounced at t=2, y at t=5
        (22.0, [20.0, 4.0, 0.0], [-1.0, 2.0, 0.0]),  # y bounced again off y = 0 at t=20
        (81.0, [39.0, 2.0, 0.0], [1.0, 2.0, 0.0]),  # x period 2·40/1 = 80 s, y 2·30/2 = 30 s
        (240.0, [38.0, 20.0, 0.0], [1.0, 2.0, 0.0]),  # both periods: back to the start
    ],
)
def test_constant_velocity_reflects_at_the_walls(t: float, want_pos: list[float],
                                                 want_vel: list[float]) -> None:
    pos, vel = _set().state_at(t)
    np.testing.assert_allclose(pos[1], want_pos, atol=1e-12)
    np.testing.assert_allclose(vel[1], want_vel)


@pytest.mark.parametrize(
    ("t", "want_pos", "want_vel"),
    [
        (0.0, [10.0, 10.0, 0.0], [1.0, 0.0, 0.0]),
        (2.0, [12.0, 10.0, 0.0], [1.0, 0.0, 0.0]),
        (5.0, [14.0, 11.0, 0.0], [0.0, 1.0, 0.0]),
        (9.5, [12.0, 11.5, 0.0], [-0.8, -0.6, 0.0]),  # closing leg back to the start (5 m)
        (14.0, [12.0, 10.0, 0.0], [1.0, 0.0, 0.0]),  # one lap is 4 + 3 + 5 = 12 m
        (12.0 * 50 + 5.0, [14.0, 11.0, 0.0], [0.0, 1.0, 0.0]),
    ],
)
def test_waypoint_route_loops_back_to_its_start(t: float, want_pos: list[float],
                                                want_vel: list[float]) -> None:
    pos, vel = _set().state_at(t)
    np.testing.assert_allclose(pos[2], want_pos, atol=1e-9)
    np.testing.assert_allclose(vel[2], want_vel, atol=1e-12)


def test_open_waypoint_route_stops_at_the_last_point() -> None:
    ts = _set()
    # The first point equals the start and is dropped: legs of 4 m and 3 m at 2 m/s.
    assert ts.route_len[3] == 3
    pos, vel = ts.state_at(1.0)
    np.testing.assert_allclose(pos[3], [4.0, 2.0, 0.0])
    np.testing.assert_allclose(vel[3], [2.0, 0.0, 0.0])
    pos, vel = ts.state_at(3.0)
    np.testing.assert_allclose(pos[3], [6.0, 4.0, 0.0])
    for t in (3.5, 100.0):
        pos, vel = ts.state_at(t)
        np.testing.assert_allclose(pos[3], [6.0, 5.0, 0.0])
        np.testing.assert_array_equal(vel[3], 0.0)


def test_velocity_is_the_derivative_of_position() -> None:
    ts = _set()
    h = 1e-6
    for t in np.arange(0.3137, 40.0, 1.1):  # off the kinks (all at multiples of 0.5 s)
        fd = (ts.positions_at(t + h) - ts.positions_at(t - h)) / (2 * h)
        np.testing.assert_allclose(fd, ts.velocities_at(t), atol=1e-4)
    np.testing.assert_array_equal(target_positions(ts, 2.5), ts.positions_at(2.5))


def _report_set() -> TargetSet:
    return TargetSet.from_arrays(
        [[20.0, 15.0, 0.0], [0.5, 29.5, 0.0], [10.0, 10.0, 0.0]],
        BOUNDS,
        report_sigma=np.array([2.0, 5.0, 3.0]),
        report_pos=[None, None, [11.0, 9.0, 0.0]],
    )


def test_reports_are_reproducible_for_a_seed() -> None:
    ts = _report_set()
    a = ts.draw_reports(np.random.default_rng(42))
    b = ts.draw_reports(np.random.default_rng(42))
    c = ts.draw_reports(np.random.default_rng(43))
    np.testing.assert_array_equal(a, b)
    assert not np.allclose(a[:2], c[:2])
    np.testing.assert_array_equal(a[2], [11.0, 9.0, 0.0])  # a given report is used as is
    batch = ts.draw_reports_batch([np.random.default_rng(s) for s in (42, 43)])
    np.testing.assert_array_equal(batch, np.stack([a, c]))


def test_report_noise_has_the_stated_spread_and_stays_in_the_arena() -> None:
    ts = _report_set()
    rng = np.random.default_rng(0)
    draws = np.stack([ts.draw_reports(rng) for _ in range(4000)])
    err = draws[:, 0, :2] - [20.0, 15.0]
    # Mean within 4 standard errors of 0, spread within 5 % of sigma = 2.
    assert np.all(np.abs(err.mean(axis=0)) < 4 * 2.0 / np.sqrt(4000))
    np.testing.assert_allclose(err.std(axis=0), 2.0, rtol=0.05)
    assert np.all(draws[:, :, 2] == 0.0)
    corner = draws[:, 1]
    assert corner[:, 0].min() == 0.0 and corner[:, 1].max() == 30.0  # clipped, not dropped
    assert np.all((corner[:, 0] >= 0.0) & (corner[:, 1] <= 30.0))


def test_target_set_from_scenario_file() -> None:
    from pathlib import Path

    import yaml

    from toolkit.scenario import load_scenario

    path = Path(__file__).resolve().parents[2] / "scenarios" / "paper.yaml"
    raw = yaml.safe_load(path.read_text())["targets"]
    ts = TargetSet.from_scenario(load_scenario(path))
    assert ts.ids == tuple(t["id"] for t in raw)
    np.testing.assert_allclose(ts.initial, [t["position"] for t in raw])
    np.testing.assert_array_equal(ts.high, [t["value_class"] == "high" for t in raw])
    np.testing.assert_allclose(ts.value, [t["value"] for t in raw])


def test_positions_at_each_copys_own_time() -> None:
    ts = _set()
    times = np.array([0.0, 3.3, 0.05 * 17, 250.0])
    batch = ts.positions_at_times(times)
    assert batch.shape == (4, 4, 3)
    for b, t in enumerate(times):
        np.testing.assert_array_equal(batch[b], ts.positions_at(t))
