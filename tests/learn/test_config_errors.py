"""Learner options from ``--set`` and from files: located one-line errors, exact round trips."""

from __future__ import annotations

import json
import shutil
import sys
from pathlib import Path

import pytest
import torch
from learn_helpers import ROOT, TINY_OPTIONS

from toolkit.errors import ConfigError
from toolkit.learn.config import LEGACY_DEFAULTS, PRESETS, LearnerConfig
from toolkit.learn.policy import LearnedPolicy
from toolkit.learn.run import start_training

SHIPPED = ROOT / "reports" / "checkpoints" / "vdn_paper_seed0.pt"


def recon(monkeypatch, capsys, *args: str) -> tuple[int, str]:
    """Run the CLI entry point in-process; return (exit code, stderr)."""
    from toolkit.cli.app import main

    monkeypatch.setattr(sys, "argv", ["recon", *args])
    monkeypatch.chdir(ROOT)
    with pytest.raises(SystemExit) as exc:
        main()
    return int(exc.value.code), capsys.readouterr().err


@pytest.mark.parametrize(
    "item, expected",
    [
        ("batch_size=many", "--set: batch_size: expected a whole number, got text 'many'"),
        ("tau=1.5", "--set: tau: must be <= 1, got 1.5"),
        ("lr=nan", "--set: lr: value is NaN"),
        ("double_q=maybe", "--set: double_q: expected true or false, got text 'maybe'"),
        ("network=rnn",
         "--set: network: must be one of 'mlp', 'gru', 'entities' or 'deepsets', got text 'rnn'"),
        ("hiden=32", "--set: hiden: unknown option (did you mean 'hidden'?)"),
        ("epsilon_min=1.0", "--set: epsilon_min: must not exceed epsilon_max"),
        ("gamma", "--set: gamma: expected key=value"),
        ("allocator=milp", "--set: allocator: expected module:Class, got 'milp'"),
        ("allocator=no_such_pkg_xyz:A",
         "--set: allocator: cannot import module 'no_such_pkg_xyz' "
         "(No module named 'no_such_pkg_xyz')"),
    ],
)
def test_bad_set_flag_is_one_located_line_with_exit_2(
    item, expected, tmp_path, monkeypatch, capsys
) -> None:
    code, err = recon(monkeypatch, capsys, "train", "--scenario", "scenarios/tiny.yaml",
                      "--out", str(tmp_path / "run"), "--set", "epsilon_max=0.5", "--set", item)
    assert (code, err) == (2, f"error: {expected}\n")
    assert not (tmp_path / "run").exists()


@pytest.fixture(scope="module")
def trained(tmp_path_factory, tiny_scenario) -> Path:
    """A two-episode run folder (config.json, checkpoint) to tamper with."""
    out = tmp_path_factory.mktemp("trained") / "run"
    start_training("vdn", out, scenario=tiny_scenario, episodes=2, overrides=TINY_OPTIONS,
                   progress=False)
    return out


@pytest.mark.parametrize(
    "field, value, reason",
    [
        ("hidden", "32", "expected a whole number, got text '32'"),  # quoted: text in a file
        ("hidden", 0, "must be >= 1, got 0"),
        ("lr", True, "expected a number, got boolean true"),
        ("loss", "l1", "must be one of 'mse' or 'huber', got text 'l1'"),
    ],
)
def test_bad_value_in_a_run_file_names_the_file_and_field(
    field, value, reason, trained, tmp_path, monkeypatch, capsys
) -> None:
    run = tmp_path / "run"
    shutil.copytree(trained, run)
    config = run / "config.json"
    data = json.loads(config.read_text())
    data["learner"][field] = value
    config.write_text(json.dumps(data))
    code, err = recon(monkeypatch, capsys, "train", "--resume", str(run), "--no-progress")
    assert (code, err) == (2, f"error: {config}: {field}: {reason}\n")


def test_good_values_from_the_command_line_round_trip() -> None:
    cfg = LearnerConfig().with_overrides(
        ["gamma=0.9", "double_q=false", "network=gru", "lr=1e-3", "hidden=32", "loss=mse"]
    )
    assert (cfg.gamma, cfg.double_q, cfg.network, cfg.lr, cfg.hidden, cfg.loss) == (
        0.9, False, "gru", 0.001, 32, "mse")
    assert isinstance(cfg.lr, float) and isinstance(cfg.hidden, int)
    again = LearnerConfig.from_dict(json.loads(json.dumps(cfg.to_dict())), "config.json")
    assert again == cfg and again.to_dict() == cfg.to_dict()
    for name, changes in PRESETS.items():
        assert LearnerConfig.from_dict(changes, name).to_dict() == {
            **LearnerConfig().to_dict(), **changes}


def test_json_form_keeps_every_field_in_order_and_a_whole_float_stays_a_float() -> None:
    data = LearnerConfig().to_dict()
    assert list(data) == list(LearnerConfig.model_fields)
    assert data["lr"] == 0.01 and data["replay_size"] == 100_000
    assert isinstance(LearnerConfig.from_dict({"lr": 1}).lr, float)  # an int stands for a float


def test_the_shipped_checkpoint_still_loads_with_its_stored_config() -> None:
    if not SHIPPED.is_file():
        pytest.skip("shipped checkpoint missing")
    stored = json.loads(torch.load(SHIPPED, weights_only=True)["config"])
    policy = LearnedPolicy(str(SHIPPED))
    assert policy.cfg.to_dict() == {**LearnerConfig().to_dict(), **LEGACY_DEFAULTS, **stored}


def test_a_mapping_value_out_of_range_names_the_source() -> None:
    with pytest.raises(ConfigError, match="^suite.yaml: replay_size: must be >= 1, got 0$"):
        LearnerConfig.from_dict({"replay_size": 0}, "suite.yaml")
