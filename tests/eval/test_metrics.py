"""Each metric on hand-built logs with answers worked out by hand."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from handlogs import straight_line

from toolkit.eval.metrics import COLUMNS, coverage_fractions, episode_metrics, popcount


def _score(log, **kw):
    args = dict(scenario="hand", method="m", seed=3, steps=log.steps, team_return=12.5,
                decision_ms_mean=0.25, setup_ms=3.0)
    args.update(kw)
    return episode_metrics(log, **args)


def test_one_straight_flight_over_a_strip(make_log):
    # one UAV flies x = 2.5 from y = 0 to y = 10 at 1 m/s: it sees exactly column 2 of a
    # 10 × 10 grid of 1 m cells, i.e. 10 of 100 cells; 10 m flown; 100 W for 10 s = 1000 J.
    path = straight_line(2.5, 0.0, 10.0, speed=1.0)
    # target "depot" at (2.5, 3.5) enters the ±0.5 m footprint at y = 3.0 → t = 3.0 s
    log = make_log([path], detect_time=np.array([3.0, np.nan]))
    row = _score(log)
    assert list(row) == list(COLUMNS)
    assert row["coverage"] == pytest.approx(0.10)
    assert row["redundant_coverage"] == 0.0
    assert row["path_length_m"] == pytest.approx(10.0)
    assert row["energy_J"] == pytest.approx(1000.0)
    assert row["sim_time_s"] == pytest.approx(10.0)
    assert row["steps"] == 100
    assert row["targets_detected"] == 1 and row["targets_total"] == 2
    assert (row["high_detected"], row["high_total"]) == (1, 1)
    assert (row["low_detected"], row["low_total"]) == (0, 1)
    assert row["value_detected"] == pytest.approx(10.0 / 11.0)
    assert row["time_to_first_detection_s"] == pytest.approx(3.0)
    assert math.isnan(row["time_to_all_detected_s"])  # the car was never seen
    assert math.isnan(row["min_separation_m"])  # one UAV: no pair
    assert row["success"] == 0  # not every target found
    assert row["team_return"] == 12.5 and row["decision_ms_mean"] == 0.25
    assert row["setup_ms"] == 3.0
    assert (row["scenario"], row["method"], row["seed"]) == ("hand", "m", 3)


def test_overlapping_strips_count_redundancy_between_uavs_only(make_log):
    # UAV0 covers column 2 (10 cells); UAV1 covers column 2 for y in [0, 4.5] (cells 0..4,
    # overlapping UAV0) then nothing else; UAV2 covers column 7 (10 cells).
    # seen = 20 cells, seen by 2 UAVs = 5 → redundant 5/20; a UAV re-flying its own strip
    # (UAV0 back and forth) adds no redundancy.
    there = straight_line(2.5, 0, 10, 1.0)
    back_and_forth = np.vstack([there, there[::-1]])
    log = make_log(
        [back_and_forth, straight_line(2.5, 0.0, 4.5, 1.0), straight_line(7.5, 0.0, 10.0, 1.0)]
    )
    assert popcount(log.coverage_bits).max() == 2
    row = _score(log)
    assert row["coverage"] == pytest.approx(0.20)
    assert row["redundant_coverage"] == pytest.approx(0.25)
    assert row["path_length_m"] == pytest.approx(20.0 + 4.5 + 10.0)
    # UAV0 and UAV1 fly together at first: minimum separation is 0
    assert row["min_separation_m"] == pytest.approx(0.0)


def test_all_found_safely_is_a_success_and_any_loss_is_not(make_log):
    paths = [straight_line(2.5, 0, 10, 1.0), straight_line(8.5, 0, 10, 1.0)]
    found = dict(detect_time=np.array([3.0, 8.0]), threat_exposure=np.array([0.5, 1.25]))
    row = _score(make_log(paths, **found))
    assert row["success"] == 1
    assert row["time_to_all_detected_s"] == pytest.approx(8.0)
    assert row["time_to_first_detection_s"] == pytest.approx(3.0)
    assert row["value_detected"] == pytest.approx(1.0)
    assert row["threat_exposure_s"] == pytest.approx(1.75)
    assert row["min_separation_m"] == pytest.approx(6.0)
    assert row["energy_J"] == pytest.approx(2000.0)

    crashed = _score(make_log(paths, collided=np.array([False, True]), **found))
    assert (crashed["success"], crashed["collisions"]) == (0, 1)
    outside = _score(make_log(paths, out_of_bounds=np.array([True, True]), **found))
    assert (outside["success"], outside["out_of_bounds"]) == (0, 2)
    alive = np.ones((101, 2), dtype=bool)
    alive[50:, 1] = False
    lost = _score(make_log(paths, alive=alive, **found))
    assert lost["success"] == 0 and lost["collisions"] == 0


def test_coverage_of_an_empty_grid_and_popcount_of_high_bits():
    assert coverage_fractions(np.zeros((4, 4), dtype=np.int64)) == (0.0, 0.0)
    bits = np.array([[0, 1 << 9, (1 << 9) | 1, -1]], dtype=np.int64)
    assert popcount(bits).tolist() == [[0, 1, 2, 64]]


def test_fallbacks_come_from_the_controllers_stats() -> None:
    from toolkit.eval.harness import run_episode
    from toolkit.scripted import ScriptedSweep

    class Stumbling(ScriptedSweep):
        """A sweep that reports one fallback per decision it makes."""

        def reset(self, briefing, seed):
            super().reset(briefing, seed)
            self.count = 0

        def act(self, percept):
            self.count += 1
            return super().act(percept)

        def stats(self):
            return {"fallbacks": float(self.count)}

    tiny = Path(__file__).resolve().parents[2] / "scenarios" / "tiny.yaml"
    result = run_episode(tiny, Stumbling(), 0)
    assert result.row["fallbacks"] == result.row["steps"] > 0
    assert run_episode(tiny, "sweep", 0).row["fallbacks"] == 0
