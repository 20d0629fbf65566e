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
