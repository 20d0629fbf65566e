"""The committed scenario reference is exactly what the models render."""

from pathlib import Path

from toolkit.scenario.reference import render

DOC = Path(__file__).resolve().parents[1] / "docs" / "scenario-reference.md"


def test_committed_reference_matches_the_models() -> None:
    assert DOC.read_text() == render(), (
        "docs/scenario-reference.md is stale: run "
        "`python -m toolkit.scenario.reference > docs/scenario-reference.md`"
    )


def test_reference_lists_every_field_of_every_section() -> None:
    text = render()
    for field in ("cell_size", "physics_dt", "view_angle_deg", "threat_radius", "required_uavs",
                  "yaw_deg", "collision_penalty", "coverage_window", "cost_weight"):
        assert f"`{field}`" in text


def test_motion_levels_list_every_shipped_scenario_with_moving_targets() -> None:
    from toolkit.scenario import load_scenario
    from toolkit.scenario.reference import MOTION_LEVELS

    found: dict[str, set[str]] = {level: set() for level in MOTION_LEVELS}
    for path in sorted((DOC.parents[1] / "scenarios").rglob("*.yaml")):
        if {"suites", "families"} & set(path.parts):  # not scenario files
            continue
        scenario = load_scenario(path)
        moving = [t for t in scenario.targets if t.motion.type != "static"]
        for t in moving:
            level = ("route known" if t.report.motion_known
                     else "bound" if t.report.max_speed is not None else "none")
            found[level].add(scenario.name)
    assert found == {level: set(names) for level, (_, names) in MOTION_LEVELS.items()}
