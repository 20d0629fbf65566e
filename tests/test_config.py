"""The settings base: strict files, converted command-line text, located errors, nesting."""

from __future__ import annotations

import math

import pytest

from baselines.pipeline import ClassicalPipeline, PipelineConfig
from baselines.tracking import MPCConfig
from toolkit.errors import ConfigError
from toolkit.sim.control import ControllerGains


def test_nested_sections_take_dotted_keys_and_lists_for_triples() -> None:
    cfg = PipelineConfig().with_overrides(
        ["mpc.horizon=20", "mpc.q_pos=[1, 2, 3.5]", "planner.planner=rrtconnect", "layers=2"]
    )
    assert (cfg.mpc.horizon, cfg.mpc.q_pos, cfg.planner.planner, cfg.layers) == (
        20, (1.0, 2.0, 3.5), "rrtconnect", 2)
    assert cfg.mpc.substeps == MPCConfig().substeps  # untouched fields keep their defaults
    from_file = PipelineConfig.from_dict({"mpc": {"q_vel": [1, 1, 2]}}, "pipeline.yaml")
    assert from_file.mpc.q_vel == (1.0, 1.0, 2.0)
    assert PipelineConfig.from_dict(cfg.to_dict()) == cfg


@pytest.mark.parametrize(
    "items, message",
    [
        (["mpc.horizon=zero"], "--set: mpc.horizon: expected a whole number, got text 'zero'"),
        (["mpc.q_pos=[1, 2]"], "--set: mpc.q_pos: too few values (no entry [2])"),
        (["mpc.nope=1"], "--set: mpc.nope: unknown option (known: horizon,"),
        (["layers.x=1"], "--set: layers: is not a section with fields"),
        (["mpc.horizon=0"], "--set: mpc.horizon: must be >= 1, got 0"),
    ],
)
def test_bad_nested_overrides_are_located(items, message) -> None:
    with pytest.raises(ConfigError) as exc:
        PipelineConfig().with_overrides(items)
    assert str(exc.value).startswith(message)


@pytest.mark.parametrize(
    "data, message",
    [
        ({"max_tilt": "0.5"}, "gains.yaml: max_tilt: expected a number, got text '0.5'"),
        ({"max_tilt": 2.0}, f"gains.yaml: max_tilt: must be < {math.pi / 2:g}, got 2.0"),
        ({"vel_kp_xy": math.inf}, "gains.yaml: vel_kp_xy: value is infinite"),
        ({"vel_kpxy": 1.0}, "gains.yaml: vel_kpxy: unknown option (did you mean 'vel_kp_xy'?)"),
        ([1.0], "gains.yaml: <top level>: expected a mapping, got a list of 1"),
    ],
)
def test_file_values_are_checked_strictly(data, message) -> None:
    with pytest.raises(ConfigError) as exc:
        ControllerGains.from_dict(data, "gains.yaml")
    assert str(exc.value) == message


def test_good_gains_round_trip_and_pack_the_same_vector() -> None:
    gains = ControllerGains.from_dict({"pos_kp_xy": 2, "max_tilt": 0.5}, "gains.yaml")
    assert gains.pos_kp_xy == 2.0 and isinstance(gains.pos_kp_xy, float)
    again = ControllerGains().with_overrides(["pos_kp_xy=2", "max_tilt=0.5"])
    assert again == gains
    assert (again.as_array() == gains.as_array()).all()


def test_pipeline_options_are_validated_with_a_suggestion() -> None:
    assert ClassicalPipeline(layers=2).cfg.layers == 2
    with pytest.raises(ConfigError, match="^classical: layerz: unknown option .*'layers'"):
        ClassicalPipeline(layerz=2)
    with pytest.raises(ConfigError, match="^classical: search_speed: must be > 0"):
        ClassicalPipeline(search_speed=-1.0)
