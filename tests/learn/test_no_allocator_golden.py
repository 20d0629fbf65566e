"""Without an allocator the envs and training give what they gave before the envs took one.

``tests/data/no_allocator_golden.npz`` was written by ``tests/learn/no_allocator_golden.py``
on the code before the allocator option; every observation, state, reward, curve value
and trained weight must come out bit for bit the same.
"""

from __future__ import annotations

import numpy as np
import pytest
from no_allocator_golden import GOLDEN, record


@pytest.fixture(scope="module")
def recorded() -> dict[str, np.ndarray]:
    return record()


def test_env_and_training_outputs_match_the_recording_bit_for_bit(recorded) -> None:
    ref = np.load(GOLDEN)
    assert sorted(recorded) == sorted(ref.files)
    for key in ref.files:
        assert np.array_equal(recorded[key], ref[key], equal_nan=True), key


def test_the_recording_exercises_resets_losses_and_priority(recorded) -> None:
    ref = np.load(GOLDEN)
    assert ref["tiny_auto/done"][:, 2].sum() >= 3  # auto-resets happened
    assert np.isfinite(ref["train_vdn_lockstep/curve_loss"]).any()  # learning ran
    assert np.abs(ref["paper_lockstep/r_priority"]).sum() > 0
