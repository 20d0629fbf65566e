"""Checkpoint safety (corrupted, truncated, foreign, unsafe files) and config validation."""

from __future__ import annotations

import json
import pickle
import sys
from pathlib import Path

import pytest
import torch
from learn_helpers import ROOT, TINY_OPTIONS

from toolkit.errors import CheckpointError, ConfigError
from toolkit.learn.checkpoint import load_checkpoint, save_atomic
from toolkit.learn.config import PRESETS, LearnerConfig, preset
from toolkit.learn.policy import LearnedPolicy
from toolkit.learn.run import start_training
from toolkit.learn.train import CHECKPOINT_FILE, POLICY_FILE


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory, tiny_scenario) -> Path:
    out = tmp_path_factory.mktemp("run")
    start_training("vdn", out, scenario=tiny_scenario, episodes=2, overrides=TINY_OPTIONS,
                   progress=False)
    return out


class Evil:
    """An object whose unpickling would run code."""

    def __reduce__(self):
        return (print, ("unpickled!",))


def test_truncated_checkpoint_names_file_and_reason(tmp_path, run_dir) -> None:
    bad = tmp_path / "truncated.pt"
    data = (run_dir / CHECKPOINT_FILE).read_bytes()
    bad.write_bytes(data[: len(data) // 2])
    with pytest.raises(CheckpointError, match="corrupted, truncated") as err:
        load_checkpoint(bad)
    assert str(bad) in str(err.value)


def test_corrupted_bytes_give_checkpoint_error(tmp_path, run_dir) -> None:
    bad = tmp_path / "flipped.pt"
    data = bytearray((run_dir / POLICY_FILE).read_bytes())
    for i in range(200, len(data), 97):
        data[i] ^= 0xFF
    bad.write_bytes(bytes(data))
    with pytest.raises(CheckpointError) as err:
        LearnedPolicy(bad)
    assert str(bad) in str(err.value)


def test_garbage_and_missing_files(tmp_path) -> None:
    junk = tmp_path / "junk.pt"
    junk.write_text("not a checkpoint at all")
    with pytest.raises(CheckpointError, match="junk.pt"):
        load_checkpoint(junk)
    with pytest.raises(CheckpointError, match="no such checkpoint"):
        load_checkpoint(tmp_path / "missing.pt")


def test_foreign_checkpoint_is_refused(tmp_path) -> None:
    foreign = tmp_path / "foreign.pt"
    torch.save({"state_dict": {"w": torch.zeros(3)}}, foreign)
    with pytest.raises(CheckpointError, match="not a recon learner checkpoint"):
        LearnedPolicy(foreign)


def test_pickled_objects_are_never_unpickled(tmp_path, capsys) -> None:
    evil = tmp_path / "evil.pt"
    torch.save({"format": "recon-learner", "payload": Evil()}, evil)
    with pytest.raises(CheckpointError, match="unsafe"):
        load_checkpoint(evil)
    raw = tmp_path / "raw.pkl"
    raw.write_bytes(pickle.dumps(Evil()))
    with pytest.raises(CheckpointError):
        load_checkpoint(raw)
    assert "unpickled!" not in capsys.readouterr().out


def test_policy_of_another_network_shape_is_refused(tmp_path, run_dir) -> None:
    data = load_checkpoint(run_dir / POLICY_FILE)
    cfg = json.loads(data["config"])
    cfg["hidden"] = 48
    bad = tmp_path / "mismatch.pt"
    save_atomic({k: v for k, v in data.items() if k not in ("format", "version")}
                | {"config": json.dumps(cfg)}, bad)
    with pytest.raises(CheckpointError, match="cannot rebuild the network"):
        LearnedPolicy(bad)


def test_atomic_save_leaves_no_temporary_file(tmp_path) -> None:
    target = tmp_path / "c.pt"
    save_atomic({"kind": "policy", "x": torch.ones(2)}, target)
    save_atomic({"kind": "policy", "x": torch.zeros(2)}, target)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["c.pt"]
    assert torch.equal(torch.load(target, weights_only=True)["x"], torch.zeros(2))


def test_config_rejects_unknown_and_badly_typed_options() -> None:
    with pytest.raises(ConfigError, match="unknown option"):
        LearnerConfig.from_dict({"learning_rate": 0.1})
    with pytest.raises(ConfigError, match="batch_size"):
        LearnerConfig().with_overrides(["batch_size=many"])
    with pytest.raises(ConfigError, match="tau"):
        LearnerConfig().with_overrides(["tau=1.5"])
    with pytest.raises(ConfigError, match="method"):
        LearnerConfig.from_dict({"method": "maddpg"})
    with pytest.raises(ConfigError, match="key=value"):
        LearnerConfig().with_overrides(["gamma"])
    with pytest.raises(ConfigError, match="unknown preset"):
        preset("turbo")


def test_overrides_parse_types_and_round_trip() -> None:
    cfg = LearnerConfig().with_overrides(["gamma=0.9", "double_q=true", "network=gru",
                                          "lr=1"])
    assert cfg.gamma == 0.9 and cfg.double_q is True and cfg.network == "gru"
    assert isinstance(cfg.lr, float)
    assert LearnerConfig.from_dict(cfg.to_dict()) == cfg
    assert all(LearnerConfig.from_dict(p) for p in PRESETS.values())


def test_table1_defaults() -> None:
    cfg = LearnerConfig()
    assert (cfg.replay_size, cfg.batch_size, cfg.learning_starts, cfg.train_every) == (
        100_000, 3200, 3200, 1000)
    assert (cfg.gamma, cfg.tau, cfg.epsilon_max, cfg.epsilon_min) == (0.99, 0.01, 1.0, 0.1)
    assert (cfg.epsilon_decay, cfg.lr, cfg.lr_min) == (0.00001, 0.01, 0.0005)


def recon(monkeypatch, capsys, *args: str) -> tuple[int, str]:
    """Run the CLI entry point in-process; return (exit code, stderr)."""
    from toolkit.cli.app import main

    monkeypatch.setattr(sys, "argv", ["recon", *args])
    monkeypatch.chdir(ROOT)
    with pytest.raises(SystemExit) as exc:
        main()
    return int(exc.value.code), capsys.readouterr().err


def test_cli_errors_are_one_line_exit_2(tmp_path, run_dir, monkeypatch, capsys) -> None:
    code, err = recon(monkeypatch, capsys, "train", "--scenario", "scenarios/tiny.yaml",
                      "--out", str(tmp_path / "x"), "--set", "no_such_option=1")
    assert code == 2 and err.count("\n") == 1 and "no_such_option" in err
    bad = tmp_path / "bad"
    bad.mkdir()
    (bad / "config.json").write_text((run_dir / "config.json").read_text())
    (bad / CHECKPOINT_FILE).write_bytes(b"\x00" * 100)
    code, err = recon(monkeypatch, capsys, "train", "--resume", str(bad), "--no-progress")
    assert code == 2 and err.count("\n") == 1 and str(bad / CHECKPOINT_FILE) in err
