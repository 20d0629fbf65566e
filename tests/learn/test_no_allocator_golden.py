"""Without an allocator the envs and training give what they gave before the envs took one.

``tests/data/no_allocator_golden.npz`` was written by ``tests/learn/no_allocator_golden.py``
on the code before the allocator option (commit d87861d); every observation, state, reward,
curve value and trained weight must come out the same. On the machine that wrote it the
match is bit for bit; another CPU rounds the physics' last bits differently (2e-13 relative
in the rewards, a flipped last bit in some float32 observations), so floats are compared to
1e-9 relative and the observation and state sketches to 1e-6 of their scale; a change of
what the env computes moves them by orders of magnitude more. Flags match exactly.
"""

from __future__ import annotations

import numpy as np
import pytest
from no_allocator_golden import GOLDEN, record


@pytest.fixture(scope="module")
def recorded() -> dict[str, np.ndarray]:
    return record()


def test_env_and_training_outputs_match_the_recording(recorded) -> None:
    ref = np.load(GOLDEN)
    assert sorted(recorded) == sorted(ref.files)
    for key in ref.files:
        got, want = recorded[key], ref[key]
        if want.dtype == np.bool_:
            np.testing.assert_array_equal(got, want, err_msg=key)
        elif key.endswith("#sketch"):
            scale = float(np.abs(want).max())
            np.testing.assert_allclose(got, want, rtol=0.0, atol=1e-6 * scale, err_msg=key)
        else:
            np.testing.assert_allclose(got, want, rtol=1e-9, atol=1e-9, equal_nan=True,
                                       err_msg=key)


def test_the_recording_exercises_resets_losses_and_priority(recorded) -> None:
    ref = np.load(GOLDEN)
    assert ref["tiny_auto/done"][:, 2].sum() >= 3  # auto-resets happened
    assert np.isfinite(ref["train_vdn_lockstep/curve_loss"]).any()  # learning ran
    assert np.abs(ref["paper_lockstep/r_priority"]).sum() > 0
