"""Scenario schema and loader: every rejection names the file, the field path and the reason."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import pydantic
import pytest
import yaml
from scenario_cases import accept, drop, reject, set_, small

from toolkit.errors import ScenarioError
from toolkit.scenario import Scenario, ScenarioCheckError, load_scenario, scenario_from_dict
from toolkit.scenario.airframes import AIRFRAME_RADII
from toolkit.scenario.checks import airframe_radius, check_scenario, obstacle_signed_distance
from toolkit.sim.quadrotor import AIRFRAMES, for_preset

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = sorted((ROOT / "scenarios").glob("*.yaml"))
BAD = sorted((ROOT / "tests" / "data" / "bad_scenarios").glob("*.yaml"))


# ------------------------------------------------------------------------- shipped files
@pytest.mark.parametrize("path", SCENARIOS, ids=[p.stem for p in SCENARIOS])
def test_shipped_scenarios_validate(path: Path) -> None:
    scenario = load_scenario(path)
    assert scenario.source == str(path)
    assert scenario.name == path.stem
    assert scenario.n_uavs >= 1 and scenario.n_targets >= 1


def test_suite_has_the_promised_scenarios() -> None:
    names = {p.stem for p in SCENARIOS}
    assert {
        "paper",
        "tiny",
        "open_field",
        "forest",
        "urban",
        "swarm10",
        "moving_targets",
        "threat_heavy",
        "uncertain_reports",
        "narrow_gap",
    } <= names
    assert load_scenario(ROOT / "scenarios" / "swarm10.yaml").n_uavs == 10
    assert load_scenario(ROOT / "scenarios" / "open_field.yaml").n_obstacles == 0
    tiny = load_scenario(ROOT / "scenarios" / "tiny.yaml")
    assert tiny.n_uavs <= 2 and tiny.timing.max_steps <= 60
    uncertain = load_scenario(ROOT / "scenarios" / "uncertain_reports.yaml")
    assert all(t.report.position is None and t.report.sigma >= 5 for t in uncertain.targets)
    moving = {
        t.motion.type for t in load_scenario(ROOT / "scenarios" / "moving_targets.yaml").targets
    }
    assert {"constant_velocity", "waypoints"} <= moving
    urban = load_scenario(ROOT / "scenarios" / "urban.yaml")
    assert any(o.type == "box" and o.yaw_deg != 0 for o in urban.obstacles)


def test_paper_scenario_matches_the_paper() -> None:
    s = load_scenario(ROOT / "scenarios" / "paper.yaml")
    assert (s.n_uavs, s.n_targets, s.n_obstacles) == (3, 2, 3)
    assert s.timing.max_steps == 400
    assert (s.uavs.cruise_speed, s.uavs.cruise_altitude) == (5.0, 5.0)
    assert s.uavs.camera.view_angle_deg == 8.0
    assert s.uavs.range_sensors.count == 8
    assert (s.timing.physics_dt, s.timing.sensor_dt, s.timing.decision_dt, s.timing.log_dt) == (
        0.005,
        0.05,
        0.1,
        0.05,
    )
    assert sorted((t.value_class, t.required_uavs) for t in s.targets) == [("high", 2), ("low", 1)]
    high = next(t for t in s.targets if t.value_class == "high")
    low = next(t for t in s.targets if t.value_class == "low")
    assert high.value > low.value
    # Paper Table 2: footprint width 0.70 m at 5 m with an 8° camera.
    assert s.footprint_width == pytest.approx(0.699, abs=1e-3)
    start = s.start_positions[:, :2].mean(axis=0)
    assert np.all(start < 6.0)  # one start area near the low-x low-y corner
    for t in s.targets:
        d = float(np.linalg.norm(np.asarray(t.position[:2]) - start))
        assert 25.0 <= d <= 35.0  # reachable in well under the 40 s episode at 5 m/s
        assert t.threat_radius < d / 4  # threat zones cover only the end of the approach
        # an obstacle stands on the straight line from the start area to each target
        line = [
            np.r_[start + a * (np.asarray(t.position[:2]) - start), 5.0]
            for a in np.linspace(0.0, 1.0, 200)
        ]
        assert any(obstacle_signed_distance(p, o) <= 0 for p in line for o in s.obstacles)
        # reports drawn per seed, close enough that a pass over one can see the target
        assert t.report.position is None and t.report.sigma < s.footprint_width / 2


def test_paper_file_explains_its_choices() -> None:
    text = (ROOT / "scenarios" / "paper.yaml").read_text()
    comments = [line for line in text.splitlines() if "#" in line]
    assert len(comments) >= 30


# ----------------------------------------------------------------------------- properties
def test_convenience_properties() -> None:
    s = load_scenario(ROOT / "scenarios" / "paper.yaml")
    np.testing.assert_array_equal(s.bounds, [[0, 40], [0, 40], [0, 10]])
    assert s.bounds.shape == (3, 2)
    assert s.grid_shape == (80, 80)
    assert s.substeps_per_sensor == 10 and s.sensors_per_decision == 2
    assert s.timing.substeps_per_decision == 20 and s.timing.substeps_per_log == 10
    assert s.timing.episode_duration == pytest.approx(40.0)
    assert s.start_yaws == pytest.approx([math.pi / 4] * 3)
    assert scenario_from_dict(small()).source == "<memory>"


def test_models_are_frozen() -> None:
    s = accept(lambda d: None)
    with pytest.raises(pydantic.ValidationError):
        s.uavs.cruise_speed = 9.0  # type: ignore[misc]


def test_defaults_follow_the_schema() -> None:
    s = accept(lambda d: None)
    assert s.description == "" and s.uavs.start_jitter == 0.0
    assert s.targets[0].threat_radius == 0.0 and s.targets[0].motion.type == "static"
    assert s.targets[0].required_uavs == 1
    assert accept(set_("targets.0.value_class", "high")).targets[0].required_uavs == 2
    assert s.obstacles[0].yaw_deg == 0.0
    assert s.env.coverage_window == 9 and s.assignment.cost == "length"


def test_the_checks_run_on_a_model_built_without_the_loader() -> None:
    data = small()
    data["targets"][0]["position"] = [10.0, 10.0, 0.0]
    scenario = Scenario.model_validate(data)  # the fields alone are valid
    with pytest.raises(ScenarioCheckError, match="lies inside obstacle 'b1'") as info:
        check_scenario(scenario)
    assert info.value.field == "targets[0].position"
    with pytest.raises(ScenarioError, match="lies inside obstacle 'b1'"):
        scenario_from_dict(data)


@pytest.mark.parametrize("name", sorted(AIRFRAMES))
def test_the_schema_airframe_table_matches_the_physics_presets(name: str) -> None:
    assert sorted(AIRFRAME_RADII) == sorted(AIRFRAMES)
    assert AIRFRAME_RADII[name] == for_preset(name).collision_radius


# ------------------------------------------------------------------------- file problems
def test_missing_file(tmp_path: Path) -> None:
    path = tmp_path / "nope.yaml"
    with pytest.raises(ScenarioError) as info:
        load_scenario(path)
    assert (info.value.file, info.value.field) == (str(path), "<file>")
    assert "no such file" in info.value.reason


def test_malformed_yaml_names_the_line(tmp_path: Path) -> None:
    path = tmp_path / "x.yaml"
    path.write_text("name: x\narena:\n  x: [0, 1\n  y: [0, 1]\n")
    with pytest.raises(ScenarioError) as info:
        load_scenario(path)
    assert info.value.file == str(path)
    assert info.value.field.startswith("line 4,")
    assert info.value.reason.startswith("malformed YAML")


def test_duplicate_yaml_key_is_rejected(tmp_path: Path) -> None:
    path = tmp_path / "x.yaml"
    path.write_text("name: a\nname: b\n")
    with pytest.raises(ScenarioError) as info:
        load_scenario(path)
    assert info.value.field == "line 2, column 1"
    assert "duplicate key 'name' (first at line 1)" in info.value.reason


@pytest.mark.parametrize(
    ("text", "got"), [("- a\n- b\n", "list"), ("", "an empty document"), ("just text\n", "str")]
)
def test_top_level_must_be_a_mapping(tmp_path: Path, text: str, got: str) -> None:
    path = tmp_path / "x.yaml"
    path.write_text(text)
    with pytest.raises(ScenarioError) as info:
        load_scenario(path)
    assert info.value.field == "<top level>"
    assert info.value.reason == f"expected a mapping of sections, got {got}"


def test_exponent_floats_and_yaml_nan_are_numbers(tmp_path: Path) -> None:
    data = small()
    text = yaml.safe_dump(data).replace("name: small", "name: small\ntiming: {physics_dt: 5e-3}")
    path = tmp_path / "ok.yaml"
    path.write_text(text)
    assert load_scenario(path).timing.physics_dt == 0.005
    path.write_text(text.replace("cell_size: 0.5", "cell_size: .nan"))
    with pytest.raises(ScenarioError, match=r"ok\.yaml: arena\.cell_size: value is NaN$"):
        load_scenario(path)


@pytest.mark.parametrize("path", BAD, ids=[p.stem for p in BAD])
def test_bad_scenario_files(path: Path) -> None:
    expected = path.read_text().splitlines()[0].removeprefix("# expect: ")
    with pytest.raises(ScenarioError) as info:
        load_scenario(path)
    assert str(info.value).startswith(f"{path}: {expected}")


# ------------------------------------------------------------------- keys, types, missing
def test_unknown_keys_are_named() -> None:
    reject(set_("colour", "red"), "colour", "unknown key 'colour' (allowed: name, description")
    reject(set_("arena.cellsize", 1.0), "arena.cellsize", "did you mean 'cell_size'?")
    reject(set_("obstacles.0.yaw", 3.0), "obstacles[0].yaw", "did you mean 'yaw_deg'?")
    reject(
        set_("targets.0.motion", {"type": "static", "speed": 1.0}),
        "targets[0].motion.speed",
        "unknown key 'speed'",
    )


def test_wrong_types() -> None:
    reject(set_("arena.cell_size", "big"), "arena.cell_size", "expected a number, got text 'big'")
    reject(set_("arena.cell_size", "0.5"), "arena.cell_size", "expected a number")
    reject(set_("arena.cell_size", True), "arena.cell_size", "got boolean true")
    reject(set_("targets.0.id", 7), "targets[0].id", "expected text, got int 7")
    reject(set_("uavs.starts.0.position", "here"), "uavs.starts[0].position", "expected a list")
    reject(set_("uavs", [1, 2]), "uavs", "expected a mapping")
    reject(set_("timing", {"max_steps": 10.5}), "timing.max_steps", "expected a whole number")
    reject(set_("env", {"end_on_loss": "yes"}), "env.end_on_loss", "expected true or false")
    reject(
        set_("targets.0.value_class", "medium"),
        "targets[0].value_class",
        "expected one of 'high' or 'low'",
    )
    reject(
        set_("uavs.starts.0.position", [1.0, 2.0]),
        "uavs.starts[0].position",
        "expected 3 values, got 2",
    )


def test_missing_fields() -> None:
    reject(drop("name"), "name", "required field is missing")
    reject(drop("arena.cell_size"), "arena.cell_size", "required field is missing")
    reject(drop("targets.0.value"), "targets[0].value", "required field is missing")
    reject(set_("uavs.starts", []), "uavs.starts", "needs at least 1 entry, got 0")
    reject(drop("obstacles.0.type"), "obstacles[0].type", "required field is missing")
    reject(set_("obstacles.0.type", "sphere"), "obstacles[0].type", "unknown type 'sphere'")


# ------------------------------------------------------------------------ numbers, sizes
def test_zero_and_negative_sizes() -> None:
    reject(set_("arena.cell_size", 0.0), "arena.cell_size", "must be > 0, got 0.0")
    reject(set_("obstacles.0.size", [4.0, -1.0, 4.0]), "obstacles[0].size[1]", "must be > 0")
    reject(
        set_(
            "obstacles.0",
            {"id": "c", "type": "cylinder", "center": [5.0, 15.0], "radius": 0.0, "height": 3.0},
        ),
        "obstacles[0].radius",
        "> 0",
    )
    reject(set_("targets.0.value", -2.0), "targets[0].value", "must be > 0, got -2.0")
    reject(set_("uavs.cruise_speed", 0), "uavs.cruise_speed", "must be > 0")
    reject(set_("targets.0.threat_radius", -1.0), "targets[0].threat_radius", "must be >= 0")
    reject(set_("arena.x", [20.0, 0.0]), "arena.x", "min must be < max")


def test_nan_and_inf() -> None:
    reject(
        set_("uavs.starts.0.position", [1.0, 1.0, math.nan]),
        "uavs.starts[0].position[2]",
        "value is NaN",
    )
    reject(
        set_("obstacles.0.center", [math.inf, 1.0, 1.0]),
        "obstacles[0].center[0]",
        "value is infinite",
    )
    reject(
        set_("reward", {"weights": {"guide": -math.inf}}),
        "reward.weights.guide",
        "value is infinite",
    )


def test_one_message_even_with_several_problems() -> None:
    def edit(d: dict[str, Any]) -> None:
        d["arena"]["cell_size"] = -1.0
        d["uavs"]["cruise_speed"] = "fast"

    err = reject(edit, "arena.cell_size", "must be > 0")
    assert err.reason.endswith("(and 1 more problem)")
    assert "\n" not in str(err)


# ------------------------------------------------------------------------------- timing
def test_timing_periods_must_be_whole_multiples() -> None:
    reject(
        set_("timing", {"sensor_dt": 0.012}),
        "timing.sensor_dt",
        "not a whole multiple of physics_dt 0.005 s",
    )
    reject(
        set_("timing", {"decision_dt": 0.125}),
        "timing.decision_dt",
        "not a whole multiple of sensor_dt 0.05 s",
    )
    reject(set_("timing", {"log_dt": 0.0125}), "timing.log_dt", "physics_dt")
    reject(set_("timing", {"physics_dt": 0.0}), "timing.physics_dt", "must be > 0")
    reject(set_("timing", {"sensor_dt": 0.002}), "timing.sensor_dt", "ratio 0.4")
    # 0.3 / 0.1 is 2.9999999999999996 in floating point: still a whole multiple
    ok = accept(
        set_("timing", {"physics_dt": 0.01, "sensor_dt": 0.1, "decision_dt": 0.3, "log_dt": 0.1})
    )
    assert ok.sensors_per_decision == 3 and ok.substeps_per_sensor == 10


def test_coarse_physics_is_allowed() -> None:
    assert accept(set_("timing", {"physics_dt": 0.01})).timing.physics_dt == 0.01


def test_cruise_altitude_below_the_ceiling() -> None:
    radius = airframe_radius("airsim_generic")
    reject(set_("uavs.cruise_altitude", 9.0), "uavs.cruise_altitude", "below the arena ceiling 8 m")
    reject(set_("uavs.cruise_altitude", 8.0 - radius / 2), "uavs.cruise_altitude", "ceiling")
    assert accept(set_("uavs.cruise_altitude", 7.5)).uavs.cruise_altitude == 7.5


def test_coverage_window_must_be_odd() -> None:
    reject(set_("env", {"coverage_window": 8}), "env.coverage_window", "must be odd")
    assert accept(set_("env", {"coverage_window": 7})).env.coverage_window == 7


def test_required_uavs_above_team_size_is_allowed() -> None:
    assert accept(set_("targets.0.required_uavs", 5)).targets[0].required_uavs == 5


def test_grid_must_tile_the_arena() -> None:
    reject(set_("arena.cell_size", 0.3), "arena.cell_size", "does not divide the x extent 20 m")


def test_unknown_airframe() -> None:
    reject(set_("uavs.airframe", "jumbo"), "uavs.airframe", "unknown airframe 'jumbo'")


def test_team_and_grid_fit_the_simulation_arrays() -> None:
    grid = [{"position": [2.0 + 2.0 * (k % 8), 2.0 + 2.0 * (k // 8), 0.0]} for k in range(64)]
    reject(set_("uavs.starts", grid), "uavs.starts", "64 UAVs, at most 63")

    def team63(d: dict[str, Any]) -> None:
        d["uavs"]["starts"] = grid[:63]
        d["obstacles"] = []

    assert accept(team63).n_uavs == 63
    huge = {"x": [0.0, 4096.0], "y": [0.0, 4096.0], "z": [0.0, 8.0], "cell_size": 0.5}
    reject(set_("arena", huge), "arena.cell_size", "8192 × 8192 coverage cells, at most 16777216")
    assert accept(set_("arena.x", [0.0, 2000.0])).grid_shape == (4000, 40)


def test_non_text_keys() -> None:
    reject(lambda d: d.__setitem__(1, "x"), "<top level>", "key 1 is not text")
    reject(lambda d: d["arena"].__setitem__(None, 2), "arena", "is not text")


def test_every_field_is_described() -> None:
    import toolkit.scenario as sc

    models = [getattr(sc, name) for name in sc.__all__]
    models = [m for m in models if isinstance(m, type) and issubclass(m, pydantic.BaseModel)]
    assert len(models) == 18
    for model in models:
        for name, field in model.model_fields.items():
            assert field.description, f"{model.__name__}.{name}"
