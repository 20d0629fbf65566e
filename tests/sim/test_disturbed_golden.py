"""Every disturbance draws and uses its noise exactly as recorded.

``tests/data/disturbed_golden.npz`` was written by ``tests/sim/disturbed_golden.py`` when each
sensor period's noise rows were gathered in Python; the kernels that now index each copy's
block themselves must reproduce the truth, the failures and the team's view of a batch whose
copies restart in the middle of their noise blocks. A noise row used one period early or late
moves the gusts, estimates and detections by far more than the 1e-9 allowed for another CPU's
rounding (see tests/sim/test_control_golden.py); flags and events must match exactly.
"""

from __future__ import annotations

import numpy as np
import pytest
from disturbed_golden import FLAGS, FLOATS, GOLDEN, record


@pytest.fixture(scope="module")
def flown() -> dict[str, np.ndarray]:
    return record()


@pytest.mark.parametrize("field", FLOATS)
def test_disturbed_state_matches_the_recording(field: str, flown) -> None:
    np.testing.assert_allclose(flown[field], np.load(GOLDEN)[field], rtol=1e-9, atol=1e-9,
                               equal_nan=True, err_msg=field)


def test_disturbed_flags_and_events_match_the_recording(flown) -> None:
    ref = np.load(GOLDEN)
    for field in FLAGS:
        np.testing.assert_array_equal(flown[field], ref[field], err_msg=field)
    assert str(flown["events"]) == str(ref["events"])


def test_the_recording_covers_every_random_part() -> None:
    ref = np.load(GOLDEN)
    assert "'failure'" in str(ref["events"])  # a failure struck
    assert ref["detected"].any()  # a true detection (the camera's report draws)
    assert (ref["team_detected"] & ~ref["detected"]).any()  # a false one
    assert not np.allclose(ref["est_pos"], ref["pos"])  # noisy estimates
