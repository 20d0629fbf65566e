"""Legs for a target with a speed bound: what a leg sees of moving particles, the best leg."""

from __future__ import annotations

import numpy as np
import pytest

from baselines.moving_search import best_moving_legs, seen_by_legs, thinned


def test_a_leg_sees_the_particles_whose_tracks_come_within_reach() -> None:
    # the leg (0,0) → (10,0) at 5 m/s (2 s), reach 0.6 m
    pos = np.array([[5.0, 0.5], [5.0, 0.7], [12.0, 0.0], [12.5, 0.0], [13.0, 0.0], [1.0, 0.0]])
    vel = np.array([[0.0, 0.0], [0.0, 0.0], [-1.0, 0.0], [-1.0, 0.0], [-1.0, 0.0], [6.0, 0.0]])
    seen = seen_by_legs(pos, vel, np.zeros((1, 2)), np.array([[10.0, 0.0]]), 5.0, 0.6)[0]
    # static 0.5 m off the track: seen; 0.7 m: not; driving head-on at 1 m/s, the gap
    # closes at 6 m/s: 12 → 0 and 12.5 → 0.5 m at the leg's end (seen), 13 → 1 m (not);
    # 1 m ahead and pulling away at 1 m/s: never nearer than 1 m
    np.testing.assert_array_equal(seen, [True, False, True, True, False, False])


@pytest.mark.parametrize(("north_speed", "expected"), [(0.0, (4.0, 0.0)), (5.0, (0.0, 8.0))])
def test_the_best_leg_counts_where_the_particles_will_be(
    north_speed: float, expected: tuple[float, float]
) -> None:
    # weight 0.3 static 4 m east, 0.7 at 12 m north (static, or driving south at 5 m/s);
    # headings E, N, W, S; lengths 4 and 8 m at 5 m/s; 1 s per leg and 1 s to speed up;
    # reach 0.5 m. Static: east 4 m scores 0.3/(0.8 + 2) = 0.107, and no northern leg
    # reaches 12 m; driving at the UAV: the gap closes at 10 m/s, so the 8 m north leg
    # (1.6 s) meets it after 1.2 s: 0.7/(1.6 + 2) = 0.194 beats the east leg
    pos = np.array([[4.0, 0.0], [0.0, 12.0]])
    vel = np.array([[0.0, 0.0], [0.0, -north_speed]])
    legs = best_moving_legs(pos, vel, np.array([0.3, 0.7]), np.zeros(2), np.zeros(2), 5.0,
                            5.0, 0.5, 1.0, 4, (4.0, 8.0), 1.0)
    score, end = legs[0]
    np.testing.assert_allclose(end, expected, atol=1e-9)
    # from hover, reaching 5 m/s at 5 m/s² adds 1 s to every leg
    assert score == pytest.approx(0.3 / 2.8 if north_speed == 0.0 else 0.7 / 3.6, rel=1e-12)


def test_a_reversal_costs_the_time_to_turn_the_velocity_round() -> None:
    # one static particle 4 m east and one 4 m west, equal weights, the UAV flying east at
    # 5 m/s: east costs 0.8 + 1 s, west 0.8 + 1 + 10/5 s
    pos = np.array([[4.0, 0.0], [-4.0, 0.0]])
    legs = best_moving_legs(pos, np.zeros((2, 2)), np.array([0.5, 0.5]), np.zeros(2),
                            np.array([5.0, 0.0]), 5.0, 5.0, 0.5, 1.0, 2, (4.0,), 1.0)
    (s_east, e_east), (s_west, e_west) = legs
    np.testing.assert_allclose([e_east, e_west], [[4.0, 0.0], [-4.0, 0.0]], atol=1e-9)
    assert (s_east, s_west) == pytest.approx((0.5 / 1.8, 0.5 / 3.8), rel=1e-12)


def test_thinning_keeps_the_mass_where_it_was() -> None:
    # weights 0.5, 0.25, 0.25 thinned to 2 at offsets 0.25 and 0.75 of the cumulative
    # weight (0.5, 0.75, 1): the first two particles, 0.5 each; to 4, nothing to thin
    pos = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]])
    vel = np.zeros((3, 2))
    p, _, w = thinned(pos, vel, np.array([0.5, 0.25, 0.25]), 2)
    np.testing.assert_allclose(p[:, 0], [0.0, 1.0])
    np.testing.assert_allclose(w, [0.5, 0.5])
    # 8 particles, the first holding 0.65, thinned to 4 at 0.125, 0.375, 0.625, 0.875 of
    # the cumulative weight (0.65, 0.70, ..., 1): three copies of it and the sixth particle
    w8 = np.array([0.65] + [0.05] * 7)
    p, _, w = thinned(np.arange(16.0).reshape(8, 2), np.zeros((8, 2)), w8, 4)
    np.testing.assert_allclose(p[:, 0], [0.0, 0.0, 0.0, 10.0])
    np.testing.assert_allclose(w, 0.25)
