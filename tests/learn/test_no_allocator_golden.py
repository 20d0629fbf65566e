"""Without an allocator the envs and training give what they gave before the envs took one.

``tests/data/no_allocator_golden.npz`` was written by ``tests/learn/no_allocator_golden.py``
on the code before the allocator option (commit d87861d); every observation, state, reward,
curve value and trained weight must come out the same, to the precision its dtype and its
path through float32 arithmetic allow on any CPU (another instruction set or math library
rounds the same operations differently in the last bits). Each recorded key falls in one
class of :func:`comparison`:

* flags and counts (``done``, ``curve_episode``, ``curve_targets_detected``): exact.
* float64 end to end (rewards and their terms, the curve's returns and reward terms, the
  ε and learning-rate schedules): 1e-9 relative, and 1e-9 of the field's largest magnitude
  absolute (a term that is zero up to 1e-16 has no relative precision). Measured across
  CPUs: up to 3e-12 relative (this machine with AVX2 against
  ``ATEN_CPU_CAPABILITY=default NUMBA_CPU_NAME=generic``); a change of what the env computes
  moves them by orders of magnitude more.
* float32 observations and states, kept as float64 sketches: 1e-6 of the sketch's scale,
  about ten float32 spacings (2**-23 = 1.2e-7 relative) of a flipped last bit.
* the float32 loss (``curve_loss``, each value a float32 minibatch mean of a network whose
  float32 weights carry the rounding of every earlier update): 1e-5 relative, about 80
  float32 spacings; measured drift across CPUs 2.4e-8 relative.
* float32 weights after the recorded Adam updates (``agent_*``): the relative norm of the
  difference of each tensor, at most 1e-3. Adam divides by the root of the squared
  gradients, so a gradient that is zero up to rounding takes a step of up to the learning
  rate in either direction: single entries can move by far more than their float32 spacing
  (measured 7e-4 of the tensor's scale for QMIX's encoder across CPUs), while the norm of the
  whole tensor moves little (measured 2.6e-5). A change of the TD target such as γ 0.99 to
  0.9899 moves QMIX's tensors by 1e-3 to 0.1 and VDN's by 1e-5: the weights check catches a
  learner change of that size for QMIX, and the env fields above catch any env change.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest
from no_allocator_golden import GOLDEN, record

EXACT_FIELDS = ("done", "curve_episode", "curve_targets_detected")
FLOAT64_RTOL = 1e-9
SKETCH_SCALE_TOL = 1e-6
FLOAT32_LOSS_RTOL = 1e-5
WEIGHT_NORM_TOL = 1e-3


def _exact(got: np.ndarray, want: np.ndarray, key: str) -> None:
    np.testing.assert_array_equal(got, want, err_msg=key)


def _float64(got: np.ndarray, want: np.ndarray, key: str) -> None:
    scale = float(np.nanmax(np.abs(want))) if np.isfinite(want).any() else 0.0
    np.testing.assert_allclose(got, want, rtol=FLOAT64_RTOL, atol=FLOAT64_RTOL * scale,
                               equal_nan=True, err_msg=key)


def _sketch(got: np.ndarray, want: np.ndarray, key: str) -> None:
    scale = float(np.abs(want).max())
    np.testing.assert_allclose(got, want, rtol=0.0, atol=SKETCH_SCALE_TOL * scale, err_msg=key)


def _float32_loss(got: np.ndarray, want: np.ndarray, key: str) -> None:
    np.testing.assert_allclose(got, want, rtol=FLOAT32_LOSS_RTOL, atol=0.0, equal_nan=True,
                               err_msg=key)


def _weights(got: np.ndarray, want: np.ndarray, key: str) -> None:
    assert got.shape == want.shape and got.dtype == want.dtype, key
    diff = np.linalg.norm(got.astype(np.float64) - want) / np.linalg.norm(want)
    assert diff <= WEIGHT_NORM_TOL, f"{key}: relative norm of the difference {diff:.3g}"


def comparison(key: str, want: np.ndarray) -> Callable[[np.ndarray, np.ndarray, str], None]:
    """How a recorded key is compared (the module docstring gives each class's reason)."""
    field = key.rpartition("/")[2]
    if want.dtype == np.bool_ or np.issubdtype(want.dtype, np.integer) or field in EXACT_FIELDS:
        return _exact
    if field.endswith("#sketch"):
        return _sketch
    if field == "curve_loss":
        return _float32_loss
    if field.startswith("agent_"):
        assert want.dtype == np.float32, key
        return _weights
    assert want.dtype == np.float64, key
    return _float64


@pytest.fixture(scope="module")
def recorded() -> dict[str, np.ndarray]:
    return record()


def test_env_and_training_outputs_match_the_recording(recorded) -> None:
    ref = np.load(GOLDEN)
    assert sorted(recorded) == sorted(ref.files)
    for key in ref.files:
        comparison(key, ref[key])(recorded[key], ref[key], key)


def test_each_class_tells_a_real_change_from_rounding() -> None:
    """A flipped float32 last bit passes where the class allows it; a change fails."""
    ref = np.load(GOLDEN)
    loss = ref["train_vdn_lockstep/curve_loss"]
    _float32_loss(np.nextafter(loss.astype(np.float32), np.float32(np.inf)).astype(np.float64),
                  loss, "loss")
    with pytest.raises(AssertionError):
        _float32_loss(loss * (1 + 1e-4), loss, "loss")
    w = ref["train_qmix_lockstep/agent_encoder.0.weight"]
    drifted = w.copy()
    drifted.flat[::50] += 1e-4  # single entries moved by a rounding-level Adam step
    _weights(drifted, w, "w")
    with pytest.raises(AssertionError):
        _weights(w * np.float32(1.01), w, "w")
    rewards = ref["tiny_auto/rewards"]
    with pytest.raises(AssertionError):
        _float64(rewards + 1e-6, rewards, "rewards")
    with pytest.raises(AssertionError):
        _exact(ref["tiny_auto/done"][::-1], ref["tiny_auto/done"], "done")


def test_the_recording_exercises_resets_losses_and_priority(recorded) -> None:
    ref = np.load(GOLDEN)
    assert ref["tiny_auto/done"][:, 2].sum() >= 3  # auto-resets happened
    assert np.isfinite(ref["train_vdn_lockstep/curve_loss"]).any()  # learning ran
    assert np.abs(ref["paper_lockstep/r_priority"]).sum() > 0
