"""Family files: located errors for every kind of mistake, and disjoint splits."""

from __future__ import annotations

from pathlib import Path

import pytest

from toolkit.errors import ScenarioError
from toolkit.families import load_family
from toolkit.families.model import PARAMETERS

GOOD = """\
name: f
base: paper
parameters:
  obstacle_count: {integers: [0, 5]}
obstacles: {kind: cylinders}
"""


def _error(tmp_path: Path, text: str) -> ScenarioError:
    """The error loading ``text`` as a family file raises."""
    path = tmp_path / "family.yaml"
    path.write_text(text)
    with pytest.raises(ScenarioError) as exc:
        load_family(path)
    assert exc.value.file == str(path)
    return exc.value


@pytest.mark.parametrize(
    ("text", "field", "words"),
    [
        (GOOD.replace("parameters:", "paramters:"), "paramters", "did you mean 'parameters'"),
        (GOOD.replace("obstacle_count", "obstacle_cout"), "parameters.obstacle_cout",
         "did you mean 'obstacle_count'"),
        (GOOD.replace("{integers: [0, 5]}", "{gauss: [0, 5]}"), "parameters.obstacle_count",
         "unknown distribution 'gauss'"),
        (GOOD.replace("{integers: [0, 5]}", "{uniform: [5, 0]}"), "parameters.obstacle_count",
         "lo <= hi"),
        (GOOD.replace("{integers: [0, 5]}", "{uniform: [0, 5]}"), "parameters.obstacle_count",
         "whole number"),
        (GOOD.replace("{integers: [0, 5]}", "{integers: [0, 5000]}"),
         "parameters.obstacle_count", "must lie in [0, 2000]"),
        (GOOD + "splits: {train: [0, 100], test: [50, 150]}\n", "splits.test",
         "overlaps split 'train'"),
        (GOOD + "splits: {train: [10, 10]}\n", "splits.train", "must exceed start"),
        (GOOD + "sweep: {tree_count: [1, 2]}\n", "sweep.tree_count", "unknown parameter"),
        (GOOD + "sweep: {report_sigma: [1, 1]}\n", "sweep.report_sigma", "values repeat"),
        (GOOD.replace("base: paper", "base: nowhere"), "base", "no scenario file found"),
        (GOOD.replace("kind: cylinders", "kind: trees"), "obstacles.kind", "expected one of"),
        (GOOD.replace("  obstacle_count: {integers: [0, 5]}\n", "  report_sigma: 1.0\n"),
         "obstacles.kind", "needs parameter obstacle_count or obstacle_fill"),
        (GOOD.replace("parameters:\n", "parameters:\n  team_size: 4\n"), "team.start_area",
         "required when team_size"),
        ("name: f\nbase: paper\nname: g\n", "line 3, column 1", "duplicate key 'name'"),
        ("- a list\n", "<top level>", "expected a mapping"),
    ],
)
def test_a_bad_family_file_names_the_field(tmp_path: Path, text: str, field: str,
                                           words: str) -> None:
    err = _error(tmp_path, text)
    assert err.field == field
    assert words in err.reason


def test_a_broken_base_is_reported_in_its_own_file(tmp_path: Path) -> None:
    (tmp_path / "base.yaml").write_text("name: b\narena: {x: [0, 1]}\n")
    with pytest.raises(ScenarioError) as exc:
        load_family_text(tmp_path, GOOD.replace("base: paper", "base: base.yaml"))
    assert exc.value.file.endswith("base.yaml")


def load_family_text(folder: Path, text: str) -> object:
    """Write ``text`` as a family file in ``folder`` and load it."""
    path = folder / "family.yaml"
    path.write_text(text)
    return load_family(path)


def test_shipped_families_have_disjoint_splits_and_comments() -> None:
    for name in ("clutter", "urban", "report_uncertainty", "team_size", "moving_targets",
                 "wind"):
        fam = load_family(name)
        spans = [fam.model.split_range(s) for s in fam.model.splits]
        for i, a in enumerate(spans):
            for b in spans[i + 1:]:
                assert not set(a[:1000]) & set(b) and (a.stop <= b.start or b.stop <= a.start)
        assert {"train", "test"} <= set(fam.model.splits)
        text = Path(fam.source).read_text()
        assert text.startswith("# ") and "It asks" in text  # what it varies and why


def test_every_parameter_is_a_field_of_the_schema() -> None:
    from toolkit.families.model import Parameters

    assert set(PARAMETERS) == set(Parameters.model_fields)


def test_the_validity_defaults_are_the_planners() -> None:
    from baselines.paths import PlannerConfig
    from toolkit.families.model import Validity

    assert Validity().margin == PlannerConfig().margin
    assert Validity().wall_margin == PlannerConfig().wall_margin
