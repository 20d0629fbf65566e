"""Seeds trained together (one simulation for all their copies) repeat their solo runs."""

from __future__ import annotations

from pathlib import Path

import pytest
import torch
from learn_helpers import ROOT, TINY, TINY_OPTIONS

from toolkit.errors import ConfigError
from toolkit.learn.checkpoint import load_checkpoint
from toolkit.learn.group import group_dirs, parse_seeds, resume_group, train_seeds
from toolkit.learn.run import start_training

OPTIONS = TINY_OPTIONS


def run_files(run: Path) -> dict[str, object]:
    """What a run wrote: its curve and evaluations (text) and its final network."""
    return {"curve": (run / "curve.csv").read_text(), "eval": (run / "eval.csv").read_text(),
            "agent": load_checkpoint(run / "policy.pt")["agent"]}


def assert_same_run(got: dict[str, object], want: dict[str, object]) -> None:
    assert got["curve"] == want["curve"]
    assert got["eval"] == want["eval"]
    for name, tensor in want["agent"].items():
        assert torch.equal(got["agent"][name], tensor), name


@pytest.mark.parametrize("mode", ["lockstep", "auto"])
def test_a_seed_trained_in_a_group_repeats_its_solo_run_bit_for_bit(tmp_path, mode) -> None:
    options = (*OPTIONS, f"vector_reset={mode}")
    dirs = group_dirs(tmp_path / "group", [0, 3])
    results = train_seeds("vdn", dirs, scenario=TINY, episodes=4, overrides=options)
    assert sorted(results) == [0, 3] and all(r.episodes == 4 for r in results.values())
    start_training("vdn", tmp_path / "solo", scenario=TINY, episodes=4, seed=3,
                   overrides=options, progress=False)
    assert_same_run(run_files(dirs[3]), run_files(tmp_path / "solo"))
    # the two seeds of the group are different runs (their own seeds, not copies)
    assert run_files(dirs[0])["curve"] != run_files(dirs[3])["curve"]


def test_a_group_resumes_each_seed_from_its_own_checkpoint(tmp_path) -> None:
    dirs = group_dirs(tmp_path / "group", [1, 2])
    train_seeds("vdn", dirs, scenario=TINY, episodes=2, overrides=OPTIONS)
    resume_group(tmp_path / "group", episodes=4)
    start_training("vdn", tmp_path / "solo", scenario=TINY, episodes=4, seed=2,
                   overrides=OPTIONS, progress=False)
    assert_same_run(run_files(dirs[2]), run_files(tmp_path / "solo"))


def test_seed_lists_parse_and_bad_ones_name_the_flag() -> None:
    assert parse_seeds("0-4") == [0, 1, 2, 3, 4]
    assert parse_seeds("0,2, 7-8") == [0, 2, 7, 8]
    for bad in ("a", "3-1", "1,1", "-2"):
        with pytest.raises(ConfigError, match="--seeds"):
            parse_seeds(bad)


@pytest.mark.parametrize(("args", "expected"), [
    (("--seeds", "0-x", "--scenario", "scenarios/tiny.yaml"), "--seeds: 0-x: expected seeds"),
    (("--seeds", "0-1", "--env", "toolkit.learn.toy:additive_game"),
     "--seeds: several seeds train together on a --scenario only"),
    (("--seeds", "0-1", "--seed", "3", "--scenario", "scenarios/tiny.yaml"),
     "--seed: give either --seed or --seeds"),
])
def test_cli_seed_errors_are_one_line_and_exit_2(tmp_path, monkeypatch, capsys, args,
                                                 expected) -> None:
    import sys

    from toolkit.cli.app import main

    monkeypatch.setattr(sys, "argv", ["recon", "train", "--out", str(tmp_path / "g"), *args])
    monkeypatch.chdir(ROOT)
    with pytest.raises(SystemExit) as exc:
        main()
    err = capsys.readouterr().err
    assert int(exc.value.code) == 2 and expected in err and "Traceback" not in err
    assert not (tmp_path / "g").exists()  # nothing written
