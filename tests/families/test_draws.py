"""Draws: the same in every process, valid, rounded to the millimetre, honest about rejections."""

from __future__ import annotations

import hashlib
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from toolkit.errors import ScenarioError
from toolkit.families import DrawStats, draw, family_from_dict, load_family, reach
from toolkit.scenario import load_scenario, scenario_from_dict

ROOT = Path(__file__).resolve().parents[2]
SHIPPED = ("clutter", "urban", "report_uncertainty", "team_size", "moving_targets", "wind")


def _digest(family: str, index: int, cell: int | None = None) -> str:
    """A hash of one draw's scenario file."""
    return hashlib.sha256(draw(load_family(family), index, cell).yaml_text().encode()).hexdigest()


def test_draws_are_identical_in_another_process() -> None:
    here = [_digest("clutter", 7), _digest("urban", 3), _digest("team_size", 2, cell=5)]
    code = (
        "from toolkit.families import draw, load_family; import hashlib\n"
        "for f, i, c in (('clutter', 7, None), ('urban', 3, None), ('team_size', 2, 5)):\n"
        "    t = draw(load_family(f), i, c).yaml_text().encode()\n"
        "    print(hashlib.sha256(t).hexdigest())\n"
    )
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True,
                         text=True, timeout=120, check=True)
    assert out.stdout.split() == here


def test_a_draw_does_not_depend_on_what_was_drawn_before() -> None:
    fam = load_family("clutter")
    alone = draw(fam, 12).data
    for i in range(3):
        draw(fam, i)
    assert draw(fam, 12).data == alone
    assert draw(fam, 13).data != alone


@pytest.mark.parametrize("family", SHIPPED)
def test_shipped_draws_are_valid_and_rounded_to_the_millimetre(family: str,
                                                               tmp_path: Path) -> None:
    fam = load_family(family)
    for index in (0, 1):
        d = draw(fam, index)
        path = tmp_path / f"{d.scenario.name}.yaml"
        path.write_text(d.yaml_text())
        again = load_scenario(path)  # the written file is a valid scenario, the same one
        assert again.model_dump() == d.scenario.model_dump()
        assert reach(again).problem(again) is None
        coords = [o.get("center", []) for o in d.data.get("obstacles", [])]
        coords += [t["position"] for t in d.data["targets"]]
        coords += [s["position"] for s in d.data["uavs"]["starts"]]
        values = np.array([v for c in coords for v in c], dtype=float)
        assert np.allclose(values * 1000, np.round(values * 1000), atol=1e-6)


def test_a_sweep_cell_fixes_its_parameters() -> None:
    fam = load_family("clutter")
    cells = fam.model.cells
    assert len(cells) == 16
    d = draw(fam, 4, cell=6)
    assert d.parameters["obstacle_count"] == cells[6]["obstacle_count"]
    assert d.parameters["report_sigma"] == cells[6]["report_sigma"]
    assert len(d.scenario.obstacles) == cells[6]["obstacle_count"]
    assert {t.report.sigma for t in d.scenario.targets} == {cells[6]["report_sigma"]}


def test_team_size_and_targets_in_proportion() -> None:
    fam = load_family("team_size")
    for cell, values in enumerate(fam.model.cells):
        d = draw(fam, 0, cell)
        n = int(values["team_size"])
        assert d.scenario.n_uavs == n
        assert d.scenario.n_targets == max(1, round(0.6667 * n))
        moving = [t for t in d.scenario.targets if t.motion.type == "waypoints"]
        assert len(moving) == (d.scenario.n_targets if values["target_speed"] > 0 else 0)


def _tight(**changes: object) -> dict:
    """A small drawn family in the paper's world."""
    data = {
        "name": "tight", "base": "paper",
        "parameters": {"obstacle_count": 12, "obstacle_radius": 1.0, "target_count": 2},
        "obstacles": {"kind": "cylinders", "min_gap": 2.0},
        "team": {"start_area": {"x": [2.0, 6.0], "y": [2.0, 6.0]}},
        "targets": {"placement": "drawn", "min_start_distance": 15.0},
        "validity": {"max_tries": 50},
    }
    for key, value in changes.items():
        section, _, name = key.partition("__")
        if name:
            data[section] = {**data[section], name: value}
        else:
            data[section] = value
    return data


def test_rejections_are_counted_and_a_valid_draw_comes_out() -> None:
    # 40 trees with no clear zone around the targets: some draws put one within the
    # planner's inflation of a target, which it could then not fly to.
    fam = family_from_dict(_tight(parameters={"obstacle_count": 40,
                                              "obstacle_radius": {"uniform": [0.8, 1.5]},
                                              "target_count": 2},
                                  obstacles__min_gap=0.6, obstacles__clear_target=0.0),
                           "tight.yaml", ROOT)
    stats = DrawStats()
    for i in range(12):
        d = draw(fam, i)
        stats.add(d)
        assert reach(d.scenario).problem(d.scenario) is None
    assert stats.tries >= stats.draws == 12
    assert 0.0 < stats.rejection_rate < 1.0
    assert set(stats.rejections) <= {"validity: targets[0]", "validity: targets[1]",
                                     "scenario check targets[0].position",
                                     "scenario check targets[1].position"}
    assert "rejection rate" in stats.line()


def test_an_unsatisfiable_family_names_the_constraint() -> None:
    crowded = family_from_dict(_tight(parameters={"obstacle_count": 400, "target_count": 2},
                                      validity={"max_tries": 5}), "crowded.yaml", ROOT)
    with pytest.raises(ScenarioError) as exc:
        draw(crowded, 0)
    assert exc.value.file == "crowded.yaml"
    assert exc.value.field == "obstacles.min_gap"
    assert "unsatisfiable" in exc.value.reason and "no room for obstacle" in exc.value.reason
    big_team = family_from_dict(_tight(parameters={"team_size": 20, "obstacle_count": 0,
                                                   "target_count": 2}), "team.yaml", ROOT)
    with pytest.raises(ScenarioError) as exc:
        draw(big_team, 0)
    assert exc.value.field == "team.start_area"
    assert "20 UAVs at spacing 2 m" in exc.value.reason


def test_every_draw_passes_the_scenario_checks() -> None:
    # what rejection sampling relies on: a draw is a mapping that scenario_from_dict accepts
    d = draw(load_family("moving_targets"), 3)
    again = scenario_from_dict(yaml.safe_load(d.yaml_text()))
    assert again.name == "moving_targets-00003"
