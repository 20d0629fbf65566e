"""``--preset epymarl``'s cadence, its time-limit handling and the run's foreign-task output."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest
import torch

from toolkit.learn.adapters import StepResult
from toolkit.learn.config import LearnerConfig, preset
from toolkit.learn.describe import describe_config
from toolkit.learn.spec import EnvSpec
from toolkit.learn.train import FOREIGN_EVAL_COLUMNS, Trainer


class PayEveryStep:
    """One agent, one action, the constant observation ``[1]``: every step pays 1 and no
    episode terminates; each is cut by its ``max_steps`` limit (a truncation)."""

    recon_metrics = False

    def __init__(self, max_steps: int) -> None:
        self.num_envs = 1
        self.spec = EnvSpec(n_agents=1, obs_dim=1, state_dim=1, n_actions=1,
                            max_steps=max_steps)
        self._t = 0

    def _first(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        return np.ones((1, 1, 1), np.float32), np.ones((1, 1), np.float32), np.ones((1, 1), bool)

    def reset(self, seed: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        self._t = 0
        return self._first()

    def reset_copies(self, mask: np.ndarray, seeds: list[int]
                     ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        return self.reset(seeds[0])

    def step(self, actions: np.ndarray) -> StepResult:
        self._t += 1
        obs, state, alive = self._first()
        return StepResult(obs=obs, state=state, alive=alive, rewards=np.ones((1, 1), np.float32),
                          terminated=np.zeros(1, bool),
                          truncated=np.array([self._t >= self.spec.max_steps]))


def _cfg(**extra: object) -> LearnerConfig:
    base = {"method": "vdn", "hidden": 8, "agent_id_input": False, "last_action_input": False,
            "loss": "mse", "double_q": False, "lr": 0.01, "lr_min": 0.01, "lr_decay": 1.0,
            "gamma": 0.5, "target_update_every": 1, "episode_batch": 4, "replay_episodes": 8,
            "learn_after_store": True, "learning_starts": 0, "updates_per_train": 20,
            "eval_every": 0, "vector_reset": "auto", "num_envs": 1}
    return LearnerConfig.from_dict({**base, **extra}, "test")


@pytest.mark.parametrize(("time_limit", "q_star"), [
    # Q = 1 + γQ at both steps: 1 / (1 − γ)
    ("bootstrap", 2.0),
    # the first step 1 + γQ, the last 1 (terminal), one network for both: Q = 2 / (2 − γ)
    ("terminal", 4.0 / 3.0),
    # as terminal with the last reward learned as 0: Q = 1 / (2 − γ)
    ("terminal_zero", 2.0 / 3.0),
])
def test_time_limit_option_sets_the_learned_value(tmp_path, time_limit, q_star) -> None:
    env = PayEveryStep(max_steps=2)
    trainer = Trainer(_cfg(time_limit=time_limit, lr=0.03, lr_min=0.03, updates_per_train=25),
                      env, tmp_path, seed=0)
    result = trainer.run(40, progress=False)
    with torch.no_grad():
        q = float(trainer.learner.agent(torch.ones(1, 1, 1), torch.full((1, 1), -1))[0][0, 0, 0])
    assert q == pytest.approx(q_star, abs=0.03)
    # the curve counts the real rewards whatever the learner is told
    assert set(pd.read_csv(tmp_path / "curve.csv")["team_return"]) == {2.0}
    assert result.env_steps == 80


class _CountingTrainer(Trainer):
    """Records the env-step count of every checkpoint."""

    def save_checkpoint(self):  # type: ignore[override]
        self.saved_at = [*getattr(self, "saved_at", []), self.env_steps]
        return super().save_checkpoint()


def test_step_cadence_follows_epymarl_and_resumes(tmp_path) -> None:
    cfg = _cfg(eval_every_steps=10, checkpoint_every_steps=10, eval_episodes=2,
               keep_best=False, updates_per_train=1)
    trainer = _CountingTrainer(cfg, PayEveryStep(max_steps=3), tmp_path / "a", seed=0)
    trainer.run(12, progress=False)
    # EPyMARL's rule: after the first episode (t = 3), then at the first episode end at
    # least 10 steps after the last (15, 27); 36 steps in all
    evals = pd.read_csv(tmp_path / "a" / "eval.csv")
    assert list(evals.columns) == [c for c in FOREIGN_EVAL_COLUMNS if c != "best"]
    assert evals["env_steps"].tolist() == [3, 15, 27]
    assert evals["episode"].tolist() == [1, 5, 9]
    assert evals["eval_return"].tolist() == [3.0] * 3
    assert evals["eval_return_but_last"].tolist() == [2.0] * 3
    assert trainer.saved_at == [3, 15, 27, 36]
    # no model selection: the final policy alone
    assert (tmp_path / "a" / "policy.pt").exists()
    assert not (tmp_path / "a" / "policy_best.pt").exists()
    # killed after episode 6 (last checkpoint at 15 steps) and resumed: the same cadence
    first = Trainer(cfg, PayEveryStep(max_steps=3), tmp_path / "b", seed=0)
    first.run(12, stop_after=6, progress=False)
    again = _CountingTrainer(cfg, PayEveryStep(max_steps=3), tmp_path / "b", seed=0)
    again.run(12, resume=True, progress=False)
    assert again.saved_at == [27, 36]
    pd.testing.assert_frame_equal(pd.read_csv(tmp_path / "b" / "eval.csv"), evals)


def test_throughput_is_written_and_foreign_curves_have_no_recon_columns(tmp_path) -> None:
    trainer = Trainer(_cfg(), PayEveryStep(max_steps=2), tmp_path, seed=0)
    result = trainer.run(10, progress=False)
    speed = json.loads((tmp_path / "throughput.json").read_text())
    assert speed == result.throughput
    assert speed["env_steps"] == 20 and speed["eval_env_steps"] == 0
    assert speed["env_steps_per_cpu_s"] == pytest.approx(20 / speed["cpu_s"])
    assert speed["env_steps_per_wall_s"] == pytest.approx(20 / speed["wall_s"])
    columns = pd.read_csv(tmp_path / "curve.csv").columns
    assert "coverage" not in columns and "targets_detected" not in columns


def test_preset_flags_every_value_not_taken_from_epymarl() -> None:
    cfg = preset("epymarl", "vdn")
    assert (cfg.eval_every_steps, cfg.eval_episodes, cfg.checkpoint_every_steps) == (
        50_000, 100, 50_000)
    assert not cfg.keep_best and cfg.time_limit == "terminal_zero"
    from toolkit.learn.run import config_sources

    lines = describe_config(cfg, config_sources("vdn", "epymarl"), True, "epymarl")
    marked = {line.split()[0] for line in lines if line.endswith("NOT EPYMARL")}
    # recon's own choices and defaults the preset leaves; none of EPyMARL's values
    assert {"numpy_acting", "torch_threads", "logger", "smoothing"} <= marked
    assert not marked & {"gamma", "lr", "eval_episodes", "time_limit", "hidden", "eval_every",
                         "checkpoint_every", "select_on"}
    assert any(line.startswith("NOT EPYMARL:") for line in lines)
    # a value the user chose is theirs, not flagged
    lines = describe_config(cfg, {**config_sources("vdn", "epymarl"), "torch_threads": "--set"},
                            True, "epymarl")
    assert not any(line.split()[0] == "torch_threads" and line.endswith("NOT EPYMARL")
                   for line in lines)
