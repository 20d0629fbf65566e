"""EPyMARL's option names: translated where recon means the same, refused with the reason
where it does not; ``recon evaluate`` plays a trained policy on a PettingZoo task."""

from __future__ import annotations

import json

import pandas as pd
import pytest
from cli_driver import run_recon as _recon

from toolkit.errors import ConfigError
from toolkit.learn.epymarl_names import episodes_for, translate_options
from toolkit.learn.toy import ADDITIVE


def test_renamed_options_keep_their_values():
    out = translate_options(["epsilon_start=1.0", "epsilon_finish=0.05",
                             "epsilon_anneal_time=50000", "grad_norm_clip=10",
                             "buffer_size=5000", "hidden_dim=64", "lr=0.0005"])
    assert out.overrides == ["epsilon_max=1.0", "epsilon_min=0.05",
                             "epsilon_anneal_steps=50000", "grad_clip=10",
                             "replay_episodes=5000", "hidden=64", "lr=0.0005"]
    assert len(out.notes) == 6 and out.t_max is None  # lr is recon's own name


def test_names_that_map_by_value():
    hard = translate_options(["target_update_interval_or_tau=200"])
    assert hard.overrides == ["target_update_every=200"]
    soft = translate_options(["target_update_interval_or_tau=0.01"])
    assert soft.overrides == ["tau=0.01", "target_update_every=0"]
    assert translate_options(["use_rnn=true"]).overrides == ["network=gru"]
    assert translate_options(["use_rnn=False"]).overrides == ["network=mlp"]
    assert translate_options(["common_reward=true"]).overrides == []
    assert translate_options(["t_max=200000"]).t_max == 200000
    # a recon option of the same name keeps recon's meaning
    assert translate_options(["batch_size=32"]).overrides == ["batch_size=32"]


@pytest.mark.parametrize(("item", "message"), [
    ("standardise_returns=true", "no return standardisation"),
    ("common_reward=false", "per-agent rewards"),
    ("target_update_interval_or_tau=-1", "must be a finite number > 0"),
    ("use_rnn=maybe", "expected true or false"),
    ("t_max=2.5", "whole number of env steps"),
    ("hypernet_layers=3", "two layers"),
])
def test_names_without_an_equivalent_are_refused_with_the_reason(item, message):
    with pytest.raises(ConfigError, match=message):
        translate_options([item])


def test_t_max_covers_the_budget_in_whole_episodes_as_epymarl_runs():
    assert episodes_for(200_000, 25) == 8001  # t_env 200,025 > t_max after 8001 episodes
    assert episodes_for(24, 25) == 1
    assert episodes_for(0, 25) == 1


def test_iql_with_epymarl_names_trains_then_evaluates_at_the_optimum(monkeypatch, capsys,
                                                                      tmp_path):
    run = tmp_path / "run"
    code, out, err = _recon(
        monkeypatch, capsys, "train", "--method", "iql", "--env",
        "toolkit.learn.toy:additive_game", "--out", str(run), "--no-progress",
        "--set", "max_steps=1", "--set", "learning_starts=8", "--set", "batch_size=8",
        "--set", "train_every=4", "--set", "t_max=299", "--set", "epsilon_anneal_time=150",
        "--set", "hidden_dim=16")
    assert code == 0, err
    config = json.loads((run / "config.json").read_text())
    assert config["learner"]["method"] == "idqn" and config["episodes"] == 300
    assert config["learner"]["epsilon_anneal_steps"] == 150 and config["learner"]["hidden"] == 16
    csv = tmp_path / "eval.csv"
    code, out, err = _recon(monkeypatch, capsys, "evaluate", "--env",
                            "toolkit.learn.toy:additive_game", "--checkpoint",
                            str(run / "policy.pt"), "--episodes", "4", "--out", str(csv))
    assert code == 0, err
    rows = pd.read_csv(csv)
    optimum = float(ADDITIVE.max())  # u(2) + v(0) = 3 + 2
    assert list(rows["return"]) == [optimum] * 4
    assert list(rows["return_without_last_step"]) == [0.0] * 4  # one-step episodes
    assert f"mean return {optimum:.4f} over all steps" in out


def test_evaluate_refuses_an_env_of_other_shapes(monkeypatch, capsys, tmp_path):
    run = tmp_path / "run"
    code, _, err = _recon(monkeypatch, capsys, "train", "--method", "vdn", "--env",
                          "toolkit.learn.toy:additive_game", "--out", str(run),
                          "--no-progress", "--episodes", "4", "--set", "max_steps=1")
    assert code == 0, err
    code, _, err = _recon(monkeypatch, capsys, "evaluate", "--env",
                          "foreign_envs:hetero_game", "--checkpoint",
                          str(run / "policy.pt"), "--episodes", "2")
    assert code == 2 and len(err.strip().splitlines()) == 1 and "Traceback" not in err
    assert "trained with obs_dim 1; foreign_envs:hetero_game has 3" in err
