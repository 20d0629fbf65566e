"""The episode rules: loss, end and success on explicit cases, batched and unbatched."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from toolkit.rules import EpisodeRules, success
from toolkit.scenario import load_scenario

TINY = Path(__file__).resolve().parents[1] / "scenarios" / "tiny.yaml"

T, F = True, False


@pytest.mark.parametrize("end_on_loss", [False, True])
def test_end_rules(end_on_loss: bool) -> None:
    rules = EpisodeRules(max_steps=10, end_on_loss=end_on_loss, lose_on_collision=True)
    detected = np.array([[T, T], [T, F], [F, F], [T, F]])
    alive = np.array([[T, T], [T, T], [F, F], [T, F]])
    ended = rules.terminated(detected, alive)
    # all found ends; nobody left ends; one of two lost ends only with end_on_loss
    assert ended.tolist() == [T, F, T, end_on_loss]
    assert rules.truncated(ended, 10).tolist() == [F, T, F, not end_on_loss]
    assert rules.truncated(ended, 9).tolist() == [F, F, F, F]
    assert rules.over(detected, alive, 10).all()
    # one copy, unbatched
    assert bool(rules.terminated(np.array([T, T]), np.array([T, F])))


def test_loss_rules() -> None:
    keep = EpisodeRules(max_steps=1, end_on_loss=False, lose_on_collision=False)
    lose = EpisodeRules(max_steps=1, end_on_loss=False, lose_on_collision=True)
    assert lose.loses_uav("collision") and not keep.loses_uav("collision")
    assert lose.loses_uav("out_of_bounds") and keep.loses_uav("out_of_bounds")
    assert lose.loses_uav("failure") and keep.loses_uav("failure")  # a failure is no touch


def test_success_needs_every_target_every_uav_and_no_collision() -> None:
    detected = np.array([[T, T]] * 4 + [[T, F]])
    alive = np.array([[T, T], [T, F], [T, T], [T, T], [T, T]])
    collided = np.array([[F, F], [F, F], [T, F], [F, F], [F, F]])
    left = np.array([[F, F], [F, T], [F, F], [F, F], [F, F]])
    assert success(detected, alive, collided, left).tolist() == [T, F, F, T, F]


def test_the_simulation_asks_the_rules() -> None:
    """A collision removes the UAV exactly when the rules say it costs it."""
    from toolkit.sim.control import CommandLevel, Commands
    from toolkit.sim.simulation import Simulation

    tiny = load_scenario(TINY)
    for lose in (True, False):
        sc = tiny.model_copy(update={"env": tiny.env.model_copy(
            update={"lose_on_collision": lose})})
        sim = Simulation(sc, seed=0, log=False)
        assert sim.rules.lose_on_collision is lose
        pole = sim.world.cylinders[0]
        sim.place_uav(0, [pole[0], pole[1], 3.0])
        hold = np.column_stack([np.asarray(sim.pos), np.zeros(2)])
        sim.step(Commands(np.full(2, int(CommandLevel.POSITION)), hold))
        assert sim.collided[0] and bool(sim.alive[0]) is not lose
