"""The flight controller and the dynamics fly every command level exactly as recorded.

``tests/data/control_golden.npz`` was written by ``tests/sim/control_golden.py`` when the
cascade was one 193-line function; the staged kernel must reproduce every position, velocity,
attitude, body rate, motor input, energy and path length bit for bit.
"""

from __future__ import annotations

import numpy as np
import pytest
from control_golden import CASES, FIELDS, GOLDEN, record


@pytest.fixture(scope="module")
def flown() -> dict[str, np.ndarray]:
    return record()


@pytest.mark.parametrize("case", sorted(CASES))
def test_flight_matches_the_recording_bit_for_bit(case: str, flown) -> None:
    ref = np.load(GOLDEN)
    for field in FIELDS:
        key = f"{case}/{field}"
        assert np.array_equal(flown[key], ref[key], equal_nan=True), key


def test_recording_flies_every_level_and_stays_in_the_air() -> None:
    ref = np.load(GOLDEN)
    levels = {lev for first, second in CASES.values() for lev, _ in first + second}
    assert levels == set(range(6))
    for case in CASES:
        assert ref[f"{case}/alive"].all(), case  # no case ends early: every step is checked
        assert np.ptp(ref[f"{case}/pos"], axis=0).max() > 0.5, case  # and the UAVs move
