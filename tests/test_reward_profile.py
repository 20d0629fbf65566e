"""The reward profiles: ``learnable`` defaults (measured on paper.yaml) and ``literal``."""

from __future__ import annotations

from pathlib import Path

import pytest
from scenario_cases import small

from toolkit.errors import ScenarioError
from toolkit.scenario import load_scenario, scenario_from_dict
from toolkit.scenario.settings import LITERAL_ENV, LITERAL_REWARD, EnvConfig, RewardConfig

PAPER = Path(__file__).resolve().parents[1] / "scenarios" / "paper.yaml"


def test_learnable_defaults_are_the_numbers_measured_on_the_paper_scenario() -> None:
    # paper.yaml writes out every number docs/learning.md measured; the defaults are those.
    paper = load_scenario(PAPER)
    assert paper.reward == RewardConfig()
    assert paper.env == EnvConfig()
    bare = scenario_from_dict(small())
    assert bare.reward.profile == "learnable"
    assert bare.reward.finish_reward == 200.0 and bare.reward.priority_distance == "geodesic"
    assert bare.env.task_allocation == "nearest"


def test_literal_profile_takes_the_paper_numbers_for_every_field_not_set() -> None:
    data = small()
    data["reward"] = {"profile": "literal", "finish_reward": 50.0, "weights": {"speed": 0.5}}
    scen = scenario_from_dict(data)
    reward = scen.reward.model_dump()
    for key, value in LITERAL_REWARD.items():
        if key == "weights":
            assert reward["weights"] == {**value, "speed": 0.5}  # partial weights merge
        elif key != "finish_reward":
            assert reward[key] == value, key
    assert reward["finish_reward"] == 50.0  # a number the file sets wins
    assert scen.env.task_allocation == LITERAL_ENV["task_allocation"] == "order"
    # Fields outside the literal table keep their one default.
    assert reward["collision_penalty"] == RewardConfig().collision_penalty


def test_literal_profile_leaves_an_explicit_env_choice_alone() -> None:
    data = small()
    data["reward"] = {"profile": "literal"}
    data["env"] = {"task_allocation": "nearest"}
    assert scenario_from_dict(data).env.task_allocation == "nearest"


def test_every_literal_entry_differs_from_its_learnable_default() -> None:
    learnable = RewardConfig().model_dump()
    for key, value in LITERAL_REWARD.items():
        assert learnable[key] != value, key
    assert EnvConfig().task_allocation != LITERAL_ENV["task_allocation"]


def test_an_unknown_profile_is_a_located_error() -> None:
    data = small()
    data["reward"] = {"profile": "paperish"}
    with pytest.raises(ScenarioError) as info:
        scenario_from_dict(data, "case.yaml")
    assert info.value.field == "reward.profile"
    assert "learnable" in info.value.reason and "literal" in info.value.reason
