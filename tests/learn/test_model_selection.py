"""Model selection on greedy evaluations: success first, then return; recon's success flag."""

from __future__ import annotations

import math

import numpy as np
import pytest
from learn_helpers import TINY

from toolkit.errors import ConfigError
from toolkit.learn.config import LearnerConfig
from toolkit.learn.recon_adapter import ReconAdapter
from toolkit.learn.train import Trainer


def selector(select_on: str) -> Trainer:
    """A Trainer with nothing but what ``_beats_best`` reads (no env, no network)."""
    trainer = Trainer.__new__(Trainer)
    trainer.cfg = LearnerConfig(select_on=select_on)
    trainer.best_eval, trainer.best_success = -math.inf, math.nan
    return trainer


def pick(trainer: Trainer, rows: list[tuple[float, float]]) -> list[int]:
    """Feed (success, return) evaluations in order; return the indices that became best."""
    chosen = []
    for k, (won, ret) in enumerate(rows):
        if trainer._beats_best({"eval_success": won, "eval_return": ret}):
            trainer.best_success, trainer.best_eval = won, ret
            chosen.append(k)
    return chosen


EVALS = [(0.25, 900.0), (0.5, 800.0), (0.5, 850.0), (0.4, 1200.0), (0.75, 700.0),
         (0.75, 700.0)]


def test_success_selection_prefers_more_successes_then_higher_return() -> None:
    # 0.5 beats 0.25 despite a lower return; the tie at 0.5 goes to the higher return; a
    # higher return with fewer successes loses; an exact repeat is not an improvement
    assert pick(selector("success"), EVALS) == [0, 1, 2, 4]


def test_return_selection_ignores_success() -> None:
    assert pick(selector("return"), EVALS) == [0, 3]


def test_env_without_success_falls_back_to_return() -> None:
    rows = [(math.nan, 5.0), (math.nan, 4.0), (math.nan, 7.0)]
    assert pick(selector("success"), rows) == [0, 2]


def test_unknown_selection_is_rejected() -> None:
    with pytest.raises(ConfigError, match="select_on"):
        LearnerConfig.from_dict({"select_on": "coverage"})


def test_recon_success_needs_every_target_and_no_uav_lost(monkeypatch) -> None:
    adapter = ReconAdapter(TINY, num_envs=4)
    obs, state, alive = adapter.reset(seed=3)
    n, m = adapter.spec.n_agents, adapter.env.scenario.n_targets
    state = np.repeat(state[:1], 4, axis=0).copy()
    detected = np.array([[1] * m, [1] * m, [1] * (m - 1) + [0], [1] * m], np.float32)
    state[:, adapter._detected_idx] = detected
    next_alive = np.ones((4, n), np.bool_)
    next_alive[1, 0] = False  # copy 1 found everything but lost a UAV
    next_alive[3, :] = True
    info = {"next_state": state, "next_obs": obs, "next_alive": next_alive}
    info.update({f"r_{t}": np.zeros((4, n)) for t in adapter.terms})
    monkeypatch.setattr(adapter.env, "step", lambda actions: (
        obs, state, np.zeros((4, n)), np.zeros(4, bool), np.zeros(4, bool), info))
    res = adapter.step(np.zeros((4, n), np.int64))
    assert res.success.tolist() == [True, False, False, True]
    assert res.targets_detected.tolist() == [m, m, m - 1, m]
