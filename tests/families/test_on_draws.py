"""Methods on draws: a checkpoint names the shape that differs; a draw source for the vector
env stays inside its split and agrees across callers."""

from __future__ import annotations

from pathlib import Path

import pytest

from toolkit.errors import CheckpointError, ConfigError
from toolkit.families import DrawSource, draw, load_family

ROOT = Path(__file__).resolve().parents[2]
CHECKPOINT = ROOT / "reports" / "checkpoints" / "vdn_paper_seed0.pt"


def _reset(scenario: object) -> None:
    """Reset the shipped paper VDN policy on ``scenario``."""
    from toolkit.inform import make_briefing
    from toolkit.learn.policy import LearnedPolicy
    from toolkit.sim.simulation import Simulation

    LearnedPolicy(CHECKPOINT).reset(make_briefing(Simulation(scenario, 0, log=False)), 0)


def test_a_checkpoint_says_which_shape_of_a_draw_differs() -> None:
    clutter = draw(load_family("clutter"), 0)
    _reset(clutter.scenario)  # the paper's shapes: it fits
    beams = clutter.scenario.model_copy(update={"uavs": clutter.scenario.uavs.model_copy(
        update={"range_sensors": clutter.scenario.uavs.range_sensors.model_copy(
            update={"count": 16})})})
    with pytest.raises(CheckpointError) as exc:
        _reset(beams)
    assert "it fits a scenario with 8 range beams (here 16)" in exc.value.reason
    team = draw(load_family("team_size"), 0, cell=8)  # 5 UAVs
    with pytest.raises(CheckpointError) as exc:
        _reset(team.scenario)
    assert "the team size differs (3 UAVs in training)" in exc.value.reason
    assert "\n" not in str(exc.value)


def test_a_draw_source_stays_in_its_split_and_agrees_across_callers() -> None:
    fam = load_family("clutter")
    train = DrawSource(fam, "train", seed=4)
    test = fam.model.split_range("test")
    picks = [train.index(k) for k in range(200)]
    assert all(i in fam.model.split_range("train") for i in picks)
    assert not set(picks) & set(test)
    assert len(set(picks)) > 190  # spread over the split
    again = DrawSource(fam, "train", seed=4)
    assert again.scenario(7).model_dump() == train.scenario(7).model_dump()
    assert DrawSource(fam, "train", seed=5).index(7) != train.index(7)
    with pytest.raises(ConfigError):
        DrawSource(fam, "holdout")
