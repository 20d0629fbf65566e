"""Shared helpers of the scenario tests: a small valid world and edit/expect functions."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import pytest

from toolkit.errors import ScenarioError
from toolkit.scenario import Scenario, scenario_from_dict

SRC = "case.yaml"


def small() -> dict[str, Any]:
    """A valid 20 m world with 2 UAVs, 1 target and 1 box, as a plain mapping."""
    return {
        "name": "small",
        "arena": {"x": [0.0, 20.0], "y": [0.0, 20.0], "z": [0.0, 8.0], "cell_size": 0.5},
        "uavs": {
            "starts": [{"position": [2.0, 2.0, 0.0]}, {"position": [4.0, 2.0, 0.0]}],
            "camera": {"view_angle_deg": 8.0},
        },
        "targets": [
            {"id": "car", "value_class": "low", "value": 1.0, "position": [15.0, 15.0, 0.0]}
        ],
        "obstacles": [
            {"id": "b1", "type": "box", "center": [10.0, 10.0, 2.0], "size": [4.0, 1.0, 4.0]}
        ],
    }


def reject(edit: Callable[[dict[str, Any]], Any], field: str, reason: str) -> ScenarioError:
    """Apply ``edit`` to a valid scenario and check the one error it raises."""
    data = small()
    edit(data)
    with pytest.raises(ScenarioError) as info:
        scenario_from_dict(data, SRC)
    err = info.value
    assert err.file == SRC
    assert err.field == field, str(err)
    assert reason in err.reason, str(err)
    assert str(err).startswith(f"{SRC}: {field}: ")
    return err


def accept(edit: Callable[[dict[str, Any]], Any]) -> Scenario:
    """Apply ``edit`` to a valid scenario and validate it."""
    data = small()
    edit(data)
    return scenario_from_dict(data, SRC)


def set_(path: str, value: Any) -> Callable[[dict[str, Any]], None]:
    """An edit that sets a dotted path (integers index lists)."""
    keys = [int(k) if k.isdigit() else k for k in path.split(".")]

    def edit(data: dict[str, Any]) -> None:
        node: Any = data
        for key in keys[:-1]:
            node = node[key]
        node[keys[-1]] = value

    return edit


def drop(path: str) -> Callable[[dict[str, Any]], None]:
    """An edit that deletes a dotted path."""
    keys = [int(k) if k.isdigit() else k for k in path.split(".")]

    def edit(data: dict[str, Any]) -> None:
        node: Any = data
        for key in keys[:-1]:
            node = node[key]
        del node[keys[-1]]

    return edit
