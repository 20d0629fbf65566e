"""Training runs on recon_v0: files written, resume equals uninterrupted, determinism."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import torch
from learn_helpers import TINY_OPTIONS, assert_same_segments

from toolkit.errors import ConfigError
from toolkit.input_digests import changed_inputs
from toolkit.learn.checkpoint import load_checkpoint
from toolkit.learn.run import resume_training, start_training
from toolkit.learn.train import (
    BEST_POLICY_FILE,
    CHECKPOINT_FILE,
    CURVE_CSV,
    EVAL_CSV,
    POLICY_FILE,
)
from toolkit.scenario import load_scenario


def tiny_run(out: Path, scenario: Path, *, seed: int = 0, episodes: int = 8,
             method: str = "vdn", stop_after: int | None = None, extra: tuple = ()) -> None:
    start_training(method, out, scenario=scenario, episodes=episodes, seed=seed,
                   overrides=TINY_OPTIONS + extra, progress=False, stop_after=stop_after)


@pytest.mark.parametrize("method", ["vdn", "qmix", "idqn"])
def test_smoke_run_writes_config_curve_checkpoint_policy(tmp_path, tiny_scenario, method) -> None:
    out = tmp_path / method
    tiny_run(out, tiny_scenario, method=method, episodes=4)
    config = json.loads((out / "config.json").read_text())
    assert config["learner"]["method"] == method
    assert config["env"]["scenario"] == str(tiny_scenario)
    assert len(config["env"]["scenario_sha256"]) == 64
    curve = pd.read_csv(out / CURVE_CSV)
    assert list(curve["episode"]) == [1, 2, 3, 4]
    for col in ("team_return", "r_guide", "r_finish", "coverage", "targets_detected",
                "epsilon", "lr", "loss"):
        assert col in curve.columns
    # Team return is the weighted sum of the terms (r_safe already sums collision, out and
    # proximity).
    weights = load_scenario(tiny_scenario).reward.weights
    parts = sum(getattr(weights, t) * curve[f"r_{t}"]
                for t in ("safe", "priority", "speed", "guide", "finish"))
    np.testing.assert_allclose(curve["team_return"], parts, rtol=1e-4, atol=1e-3)
    assert curve["coverage"].between(0.0, 1.0).all()
    assert curve["loss"].notna().iloc[-1]  # learning happened in the second round
    assert (out / "curve.png").stat().st_size > 0
    ckpt = load_checkpoint(out / CHECKPOINT_FILE)
    assert ckpt["kind"] == "training" and ckpt["progress"]["episodes"] == 4
    assert load_checkpoint(out / POLICY_FILE)["kind"] == "policy"
    # greedy evaluations after rounds 1 and 2; the best one's network is kept
    evals = pd.read_csv(out / EVAL_CSV)
    assert list(evals["episode"]) == [2, 4]
    assert evals["eval_success"].between(0.0, 1.0).all()
    assert evals["eval_agents_lost"].between(0.0, 2.0).all()  # tiny.yaml flies 2 UAVs
    best = load_checkpoint(out / BEST_POLICY_FILE)
    assert best["kind"] == "policy"
    # the most successful evaluation, the highest return among those
    top = evals[evals["eval_success"] == evals["eval_success"].max()]
    assert best["eval_success"] == pytest.approx(top["eval_success"].iloc[0])
    assert best["eval_return"] == pytest.approx(top["eval_return"].max())
    assert evals["best"].iloc[0] == 1


def test_greedy_evaluation_changes_nothing_in_training(tmp_path, tiny_scenario) -> None:
    tiny_run(tmp_path / "with", tiny_scenario, episodes=6)
    tiny_run(tmp_path / "without", tiny_scenario, episodes=6, extra=("eval_every=0",))
    assert (tmp_path / "with" / CURVE_CSV).read_bytes() == (
        tmp_path / "without" / CURVE_CSV).read_bytes()
    assert len(pd.read_csv(tmp_path / "with" / EVAL_CSV)) == 3
    assert len(pd.read_csv(tmp_path / "without" / EVAL_CSV)) == 0
    # With no evaluation, policy_best.pt is the final network.
    best = load_checkpoint(tmp_path / "without" / BEST_POLICY_FILE)["agent"]
    final = load_checkpoint(tmp_path / "without" / POLICY_FILE)["agent"]
    assert all(torch.equal(best[k], final[k]) for k in final)


def test_checkpoint_loads_with_weights_only(tmp_path, tiny_scenario) -> None:
    tiny_run(tmp_path, tiny_scenario, episodes=2)
    data = torch.load(tmp_path / CHECKPOINT_FILE, weights_only=True)
    assert data["format"] == "recon-learner" and data["replay_added"] == 2
    (segment,) = (tmp_path / "replay").iterdir()
    episodes = torch.load(segment, weights_only=True)
    assert isinstance(episodes["obs"], torch.Tensor) and episodes["obs"].shape[0] == 2


@pytest.mark.parametrize("mode", ["auto", "lockstep"])
def test_same_seed_same_curve_other_seed_other_curve(tmp_path, tiny_scenario, mode) -> None:
    for name, seed in (("a", 3), ("b", 3), ("c", 4)):
        tiny_run(tmp_path / name, tiny_scenario, seed=seed, episodes=6,
                 extra=(f"vector_reset={mode}",))
    a, b, c = ((tmp_path / n / CURVE_CSV).read_bytes() for n in "abc")
    assert a == b
    assert a != c
    wa = load_checkpoint(tmp_path / "a" / POLICY_FILE)["agent"]
    wb = load_checkpoint(tmp_path / "b" / POLICY_FILE)["agent"]
    assert all(torch.equal(wa[k], wb[k]) for k in wa)


@pytest.mark.parametrize("network", ["mlp", "gru"])
def test_resume_after_interruption_equals_uninterrupted(tmp_path, tiny_scenario, network) -> None:
    extra = (f"network={network}", "vector_reset=lockstep")  # auto: test_autoreset.py
    full, cut = tmp_path / "full", tmp_path / "cut"
    tiny_run(full, tiny_scenario, episodes=8, extra=extra)
    # Killed after 6 episodes: the last checkpoint is at 4, rows 5-6 are beyond it.
    tiny_run(cut, tiny_scenario, episodes=8, extra=extra, stop_after=6)
    assert len(pd.read_csv(cut / CURVE_CSV)) == 6
    assert load_checkpoint(cut / CHECKPOINT_FILE)["progress"]["episodes"] == 4
    resume_training(cut, progress=False)
    assert (cut / CURVE_CSV).read_bytes() == (full / CURVE_CSV).read_bytes()
    assert (cut / EVAL_CSV).read_bytes() == (full / EVAL_CSV).read_bytes()
    wf = load_checkpoint(full / CHECKPOINT_FILE)
    wc = load_checkpoint(cut / CHECKPOINT_FILE)
    assert wf["progress"] == wc["progress"] and wf["rng"] == wc["rng"]
    for key, value in wf["learner"]["agent"].items():
        assert torch.equal(value, wc["learner"]["agent"][key])
    assert_same_segments(full, cut)


def test_replay_is_written_once_per_episode_and_old_segments_go(tmp_path, tiny_scenario) -> None:
    """Each checkpoint writes only the episodes since the last one; segments whose
    episodes all left the replay are deleted; a stale segment beyond the checkpoint (a run
    killed after writing it) is ignored on resume."""
    out = tmp_path / "run"
    # replay of 3 episodes of 60 steps; checkpoints every 2 episodes
    tiny_run(out, tiny_scenario, episodes=8, extra=("replay_size=180",), stop_after=6)
    names = sorted(p.name for p in (out / "replay").iterdir())
    # at episode 4 the replay holds episodes 1..3: both segments are still needed
    assert names == ["ep000000000-000000002.pt", "ep000000002-000000004.pt"]
    stale = out / "replay" / "ep000000004-000000006.pt"
    stale.write_bytes((out / "replay" / names[1]).read_bytes())  # wrong episodes
    resume_training(out, progress=False)
    full = tmp_path / "full"
    tiny_run(full, tiny_scenario, episodes=8, extra=("replay_size=180",))
    assert (out / CURVE_CSV).read_bytes() == (full / CURVE_CSV).read_bytes()
    assert_same_segments(full, out)
    # episodes 5..7 remain: the segments holding only 0..3 are gone
    assert sorted(p.name for p in (out / "replay").iterdir()) == [
        "ep000000004-000000006.pt", "ep000000006-000000008.pt"]


def test_fresh_run_refuses_existing_run_folder(tmp_path, tiny_scenario) -> None:
    tiny_run(tmp_path, tiny_scenario, episodes=2)
    with pytest.raises(ConfigError, match="--resume"):
        tiny_run(tmp_path, tiny_scenario, episodes=2)


def test_resume_refuses_changed_scenario(tmp_path, tiny_scenario) -> None:
    scenario = tmp_path / "tiny.yaml"
    scenario.write_text(tiny_scenario.read_text())
    tiny_run(tmp_path / "run", scenario, episodes=4, stop_after=3)  # checkpoint at 2
    scenario.write_text(tiny_scenario.read_text() + "\n# edited\n")
    with pytest.raises(ConfigError, match="scenario changed since this folder.s run began"):
        resume_training(tmp_path / "run", progress=False)
    # --allow-changed goes on, and the run folder records what changed
    result = resume_training(tmp_path / "run", progress=False, allow_changed=True)
    assert result.episodes == 4
    changed = changed_inputs(tmp_path / "run")
    assert [c["what"] for c in changed] == ["scenario"]



def test_train_for_bench_trains_once_and_reuses(tmp_path, tiny_scenario) -> None:
    from toolkit.learn.run import train_for_bench

    options = dict(item.split("=") for item in TINY_OPTIONS)
    options = {k: int(v) for k, v in options.items()} | {"preset": "fast"}
    out = tmp_path / "bench"
    path = train_for_bench("idqn", str(tiny_scenario), out, episodes=2, seed=1, options=options)
    assert path == out / BEST_POLICY_FILE  # the best greedy evaluation's network
    config = json.loads((out / "config.json").read_text())
    assert config["preset"] == "fast" and config["learner"]["method"] == "idqn"
    assert config["learner"]["batch_size"] == 64  # the option wins over the preset
    before = (out / CURVE_CSV).read_text()
    assert train_for_bench("idqn", str(tiny_scenario), out, 2, 1, options) == path
    assert (out / CURVE_CSV).read_text() == before


def test_a_suite_trains_a_learned_method_through_its_registry_hook(tmp_path, tiny_scenario):
    from toolkit.eval.benchmark import run_benchmark
    from toolkit.eval.results import read_results
    from toolkit.eval.suite import suite_from_dict

    options = {k: int(v) for k, v in (item.split("=") for item in TINY_OPTIONS)}
    entry = {"name": "idqn", "train": {"episodes": 2, "seed": 1, "options": options}}
    suite = suite_from_dict(
        {"name": "t", "scenarios": [str(tiny_scenario)], "methods": [entry], "seeds": 1,
         "keep_logs": 0},
        "t.yaml",
    )
    run = run_benchmark(suite, tmp_path / "run", workers=1)
    run_dir = tmp_path / "run" / "train" / "idqn" / "tiny"
    config = json.loads((run_dir / "config.json").read_text())
    assert config["learner"]["method"] == "idqn" and config["seed"] == 1
    assert (run_dir / BEST_POLICY_FILE).is_file()
    assert [(r["method"], r["seed"]) for r in read_results(tmp_path / "run" / "results.csv")] == [
        ("idqn", 0)
    ]
    assert run.ran == 1
