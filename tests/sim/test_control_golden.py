"""The flight controller and the dynamics fly every command level exactly as recorded.

``tests/data/control_golden.npz`` was written by ``tests/sim/control_golden.py`` when the
cascade was one 193-line function; the staged kernel must reproduce every position, velocity,
attitude, body rate, motor input, energy and path length. On the machine that wrote it the
match is bit for bit; another CPU (its vector width and math library) rounds the same
operations differently in the last bits, by up to 3e-13 relative over these flights, so the
test allows 1e-9 (relative and absolute: a nanometre of position). A change to what the
cascade computes moves these numbers by far more.
"""

from __future__ import annotations

import numpy as np
import pytest
from control_golden import CASES, FIELDS, GOLDEN, record


@pytest.fixture(scope="module")
def flown() -> dict[str, np.ndarray]:
    return record()


@pytest.mark.parametrize("case", sorted(CASES))
def test_flight_matches_the_recording(case: str, flown) -> None:
    ref = np.load(GOLDEN)
    for field in FIELDS:
        key = f"{case}/{field}"
        np.testing.assert_allclose(flown[key], ref[key], rtol=1e-9, atol=1e-9,
                                   equal_nan=True, err_msg=key)


def test_recording_flies_every_level_and_stays_in_the_air() -> None:
    ref = np.load(GOLDEN)
    levels = {lev for first, second in CASES.values() for lev, _ in first + second}
    assert levels == set(range(6))
    for case in CASES:
        assert ref[f"{case}/alive"].all(), case  # no case ends early: every step is checked
        assert np.ptp(ref[f"{case}/pos"], axis=0).max() > 0.5, case  # and the UAVs move
