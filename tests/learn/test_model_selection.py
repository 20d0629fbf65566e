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


def _tiny_adapter(tmp_path, lose_on_collision: bool) -> ReconAdapter:
    import yaml

    data = yaml.safe_load(TINY.read_text())
    data.setdefault("env", {})["lose_on_collision"] = lose_on_collision
    path = tmp_path / "tiny.yaml"
    path.write_text(yaml.safe_dump(data))
    return ReconAdapter(path, num_envs=3)


@pytest.mark.parametrize("lose_on_collision", [True, False])
def test_recon_success_is_the_rules_notion(tmp_path, lose_on_collision: bool) -> None:
    """Success needs every target, every UAV and no collision, whether or not a collision
    costs the UAV: the notion the metrics score (``toolkit.rules.success``)."""
    adapter = _tiny_adapter(tmp_path, lose_on_collision)
    adapter.reset(seed=3)
    sim = adapter.env.sim
    n, m = adapter.spec.n_agents, sim.n_targets
    sim.detected[:2] = True  # copies 0 and 1 have found everything, copy 2 nothing
    pole = sim.world.cylinders[0]
    sim.place_uav(1, 0, [pole[0], pole[1], 3.0])  # copy 1's first UAV flies into the pole
    res = adapter.step(np.zeros((3, n), np.int64))
    assert sim.collided[1, 0] and sim.alive[1, 0] != lose_on_collision
    assert res.success.tolist() == [True, False, False]
    assert res.targets_detected.tolist() == [m, m, 0]
    covered = (sim.coverage_bits != 0).mean(axis=(1, 2))
    np.testing.assert_array_equal(res.coverage, covered)
