"""Per-copy auto-reset training (``vector_reset=auto``): exact, resumable, and the same
episodes as lock-step; runs saved before the option load as lock-step."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import torch
from learn_helpers import ROOT, TINY_OPTIONS, assert_same_segments

from toolkit.learn.checkpoint import load_checkpoint, save_atomic
from toolkit.learn.config import LearnerConfig
from toolkit.learn.policy import LearnedPolicy
from toolkit.learn.recon_adapter import ReconAdapter
from toolkit.learn.run import resume_training, start_training
from toolkit.learn.schedule import episode_seed, train_env_seed
from toolkit.learn.toy import CueGameBatch
from toolkit.learn.train import CHECKPOINT_FILE, CONFIG_FILE, CURVE_CSV, EVAL_CSV, Trainer

#: 3 copies, checkpoints and greedy evaluations every 6 episodes: each segment starts 6
#: episodes on 3 copies, so copies restart while the others fly on.
AUTO_OPTIONS = tuple(o for o in TINY_OPTIONS if not o.startswith(("num_envs", "checkpoint",
                                                                  "eval_every"))) + (
    "num_envs=3", "checkpoint_every=6", "eval_every=6", "vector_reset=auto")


def run(out: Path, scenario: Path, *, seed: int = 0, episodes: int = 14,
        stop_after: int | None = None, extra: tuple = ()) -> None:
    start_training("vdn", out, scenario=scenario, episodes=episodes, seed=seed,
                   overrides=AUTO_OPTIONS + extra, progress=False, stop_after=stop_after)


def test_train_env_seed_is_the_lock_step_copy_seed() -> None:
    assert train_env_seed(5, 0, 4) == episode_seed(5, 0)
    assert train_env_seed(5, 6, 4) == episode_seed(5, 4) + 2
    assert train_env_seed(5, 7, 1) == episode_seed(5, 7)


def test_same_seed_same_run_and_copies_restart_alone(tmp_path, tiny_scenario,
                                                     monkeypatch) -> None:
    masks: list[list[bool]] = []
    original = ReconAdapter.reset_copies

    def spy(self, mask, seeds):
        masks.append(np.asarray(mask).tolist())
        return original(self, mask, seeds)

    monkeypatch.setattr(ReconAdapter, "reset_copies", spy)
    for name, seed in (("a", 3), ("b", 3), ("c", 4)):
        run(tmp_path / name, tiny_scenario, seed=seed)
    a, b, c = ((tmp_path / n / CURVE_CSV).read_bytes() for n in "abc")
    assert a == b and a != c
    assert (tmp_path / "a" / EVAL_CSV).read_bytes() == (tmp_path / "b" / EVAL_CSV).read_bytes()
    wa = load_checkpoint(tmp_path / "a" / CHECKPOINT_FILE)
    wb = load_checkpoint(tmp_path / "b" / CHECKPOINT_FILE)
    assert wa["progress"] == wb["progress"] and wa["rng"] == wb["rng"]
    assert all(torch.equal(v, wb["learner"]["agent"][k])
               for k, v in wa["learner"]["agent"].items())
    # the run stops at the requested count exactly (lock-step would round 14 up to 15)
    curve = pd.read_csv(tmp_path / "a" / CURVE_CSV)
    assert list(curve["episode"]) == list(range(1, 15)) and wa["progress"]["episodes"] == 14
    assert json.loads((tmp_path / "a" / CONFIG_FILE).read_text())["learner"][
        "vector_reset"] == "auto"
    # some copies restarted alone while the others flew on
    assert any(0 < sum(m) < len(m) for m in masks)


@pytest.mark.parametrize("network", ["mlp", "gru"])
def test_resume_after_interruption_equals_uninterrupted(tmp_path, tiny_scenario,
                                                        network: str) -> None:
    extra = (f"network={network}",)
    full, cut = tmp_path / "full", tmp_path / "cut"
    run(full, tiny_scenario, extra=extra)
    # killed after the segment ending at 12: the last checkpoint is at 6
    run(cut, tiny_scenario, extra=extra, stop_after=7)
    assert len(pd.read_csv(cut / CURVE_CSV)) == 12
    assert load_checkpoint(cut / CHECKPOINT_FILE)["progress"]["episodes"] == 6
    resume_training(cut, progress=False)
    assert (cut / CURVE_CSV).read_bytes() == (full / CURVE_CSV).read_bytes()
    assert (cut / EVAL_CSV).read_bytes() == (full / EVAL_CSV).read_bytes()
    wf, wc = (load_checkpoint(d / CHECKPOINT_FILE) for d in (full, cut))
    assert wf["progress"] == wc["progress"] and wf["rng"] == wc["rng"]
    for key, value in wf["learner"]["agent"].items():
        assert torch.equal(value, wc["learner"]["agent"][key])
    assert_same_segments(full, cut)


def test_greedy_evaluation_scores_a_network_the_same_in_both_modes(tiny_scenario,
                                                                   tmp_path) -> None:
    """Same episodes (seeds), same network: the same evaluation row, although auto-reset
    plays 5 episodes on 2 copies out of step and lock-step plays 3 rounds."""
    rows = []
    for mode in ("auto", "lockstep"):
        cfg = LearnerConfig(num_envs=2, hidden=16, eval_episodes=5, vector_reset=mode)
        trainer = Trainer(cfg, ReconAdapter(tiny_scenario, 2), tmp_path / mode, seed=7)
        rows.append(trainer.evaluate())
    assert rows[0] == rows[1]
    assert np.isfinite(rows[0]["eval_return"])


def _cue_run(tmp_path: Path, mode: str) -> Trainer:
    cfg = LearnerConfig(
        method="vdn", network="gru", last_action_input=False, max_steps=2, replay_size=512,
        batch_size=64, train_every=32, updates_per_train=2, learning_starts=64, hidden=8,
        epsilon_decay=1 / 2000, checkpoint_every=48, eval_every=32, eval_episodes=8,
        vector_reset=mode,
    )
    trainer = Trainer(cfg, CueGameBatch(16), tmp_path / mode, seed=1)
    trainer.run(episodes=16 * 12, progress=False)
    return trainer


def test_fixed_length_episodes_train_the_same_in_both_modes(tmp_path) -> None:
    """When every episode lasts the same number of steps no copy ever waits, so auto-reset
    must reproduce lock-step training bit for bit (recurrent network included)."""
    auto, lock = _cue_run(tmp_path, "auto"), _cue_run(tmp_path, "lockstep")
    for name in (CURVE_CSV, EVAL_CSV):
        assert (tmp_path / "auto" / name).read_bytes() == (
            tmp_path / "lockstep" / name).read_bytes()
    assert auto.learner.updates == lock.learner.updates > 0
    for key, value in auto.learner.agent.state_dict().items():
        assert torch.equal(value, lock.learner.agent.state_dict()[key])


def _strip_option(run_dir: Path) -> None:
    """Make ``run_dir`` look like a run saved before ``vector_reset`` existed."""
    config = json.loads((run_dir / CONFIG_FILE).read_text())
    del config["learner"]["vector_reset"]
    (run_dir / CONFIG_FILE).write_text(json.dumps(config, indent=2, sort_keys=True))
    data = torch.load(run_dir / CHECKPOINT_FILE, weights_only=True)
    saved = json.loads(data["config"])
    del saved["vector_reset"]
    data["config"] = json.dumps(saved, sort_keys=True)
    save_atomic({k: v for k, v in data.items() if k not in ("format", "version")},
                run_dir / CHECKPOINT_FILE)


def test_runs_saved_before_the_option_resume_as_lockstep(tmp_path, tiny_scenario) -> None:
    lock = ("vector_reset=lockstep",)
    full, old = tmp_path / "full", tmp_path / "old"
    start_training("vdn", full, scenario=tiny_scenario, episodes=8, overrides=TINY_OPTIONS
                   + lock, progress=False)
    start_training("vdn", old, scenario=tiny_scenario, episodes=8, overrides=TINY_OPTIONS
                   + lock, progress=False, stop_after=6)
    _strip_option(old)
    resume_training(old, progress=False)
    assert (old / CURVE_CSV).read_bytes() == (full / CURVE_CSV).read_bytes()
    saved = json.loads(load_checkpoint(old / CHECKPOINT_FILE)["config"])
    assert saved["vector_reset"] == "lockstep"


def test_shipped_policy_loads_as_lockstep() -> None:
    path = ROOT / "reports" / "checkpoints" / "vdn_paper_seed0.pt"
    if not path.is_file():
        pytest.skip("shipped checkpoint missing")
    assert "vector_reset" not in json.loads(load_checkpoint(path)["config"])
    assert LearnedPolicy(path).cfg.vector_reset == "lockstep"
    assert LearnerConfig().vector_reset == "lockstep"


def test_learns_the_known_optimum_when_episodes_end_at_different_steps(tmp_path) -> None:
    """StopGame: episodes last 1-4 steps while exploring, so auto-reset copies run out of
    step; the learned greedy policy must stop at once (return 1, the known optimum)."""
    from toolkit.learn.toy import StopGameBatch

    env = StopGameBatch(16)
    starts: list[int] = []
    original = env.reset_copies

    def spy(mask, seeds):
        starts.append(int(np.sum(mask)))
        return original(mask, seeds)

    env.reset_copies = spy  # type: ignore[method-assign]
    cfg = LearnerConfig(
        method="vdn", max_steps=4, replay_size=4096, batch_size=256, train_every=64,
        updates_per_train=2, learning_starts=256, epsilon_decay=1 / 3000, epsilon_min=0.05,
        hidden=16, gamma=0.9, lr_decay=0.999, lr_min=0.001, checkpoint_every=10**6,
        eval_every=0, eval_episodes=20, vector_reset="auto",
    )
    trainer = Trainer(cfg, env, tmp_path, seed=0)
    result = trainer.run(episodes=1000, progress=False)
    assert result.episodes == 1000
    assert any(0 < k < 16 for k in starts)  # copies restarted alone
    curve = pd.read_csv(tmp_path / CURVE_CSV)
    assert (curve["team_return"] == 0.0).sum() > 20  # early episodes ran out unpaid
    row = trainer.evaluate()
    assert row["eval_return"] == pytest.approx(1.0)
    # still exploring at the end (ε ≈ 0.34), yet nearly every episode is paid
    assert np.mean(result.returns[-200:]) >= 0.9


def test_eval_csv_carries_the_env_steps_and_an_old_header_resumes_in_its_own_columns(
        tmp_path, tiny_scenario) -> None:
    """Each greedy evaluation row records the training env steps done (the axis of the
    report's sample-efficiency curves), one more episode's worth at each; a run begun
    before the column existed goes on writing its own header's columns."""
    full, old = tmp_path / "full", tmp_path / "old"
    start_training("vdn", full, scenario=tiny_scenario, episodes=8, overrides=TINY_OPTIONS,
                   progress=False)
    evals = pd.read_csv(full / EVAL_CSV)
    assert list(evals["episode"]) == [2, 4, 6, 8]
    assert (evals["env_steps"].diff().dropna() > 0).all() and evals["env_steps"].iloc[0] > 0
    # the last evaluation came after the last episode: it saw every training step
    done = json.loads((full / "throughput.json").read_text())["env_steps"]
    assert evals["env_steps"].iloc[-1] == done
    start_training("vdn", old, scenario=tiny_scenario, episodes=8, overrides=TINY_OPTIONS,
                   progress=False, stop_after=4)
    text = (old / EVAL_CSV).read_text().splitlines()
    header = text[0].split(",")
    cut = header.index("env_steps")
    legacy = [",".join(c for i, c in enumerate(line.split(",")) if i != cut) for line in text]
    (old / EVAL_CSV).write_text("\n".join(legacy) + "\n")
    resume_training(old, progress=False)
    resumed = pd.read_csv(old / EVAL_CSV)
    assert "env_steps" not in resumed.columns
    pd.testing.assert_frame_equal(resumed, evals.drop(columns="env_steps"))
