"""The one collector honours action masks on every path: exploring and greedy acting, both
restart policies, an off-policy and an on-policy learner, and the replay.

:class:`MaskedRuns` is a BatchEnv whose episodes last 2-5 steps (so auto-reset restarts
copies while others run) and whose available actions change every step, drawn from the
episode's seed. It pays the action's index, so a learner that ignored the mask would soon
pick the highest action, which is often unavailable; its ``step`` records every masked
action an agent of a running episode was handed.
"""

from __future__ import annotations

import numpy as np
import pytest

from toolkit.learn.adapters import StepResult
from toolkit.learn.config import LearnerConfig
from toolkit.learn.spec import EnvSpec
from toolkit.learn.train import Trainer

N_AGENTS, N_ACTIONS, MAX_STEPS = 2, 4, 5


class MaskedRuns:
    """``num_envs`` copies of a masked multi-step game (module doc)."""

    def __init__(self, num_envs: int) -> None:
        self.num_envs = num_envs
        self.spec = EnvSpec(n_agents=N_AGENTS, obs_dim=N_ACTIONS, state_dim=1,
                            n_actions=N_ACTIONS, max_steps=MAX_STEPS, masked=True)
        b = num_envs
        self.length = np.zeros(b, np.int64)
        self.t = np.zeros(b, np.int64)
        self.masks = np.ones((b, MAX_STEPS + 1, N_AGENTS, N_ACTIONS), bool)
        self.violations = 0
        """Masked actions handed to agents of running episodes."""
        self.checked = 0
        """Agent actions checked."""
        self.given: list[np.ndarray] = []
        """The masks of every episode started, in start order (per copy, its steps)."""

    def _start(self, c: int, seed: int) -> None:
        rng = np.random.default_rng(seed)
        self.length[c] = rng.integers(2, MAX_STEPS + 1)
        self.t[c] = 0
        masks = rng.random((MAX_STEPS + 1, N_AGENTS, N_ACTIONS)) < 0.5
        masks[..., rng.integers(0, N_ACTIONS)] = True  # never none available
        self.masks[c] = masks

    def _obs(self) -> np.ndarray:
        rows = np.arange(self.num_envs)
        return self.masks[rows, np.minimum(self.t, MAX_STEPS)].astype(np.float32)

    def reset(self, seed: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Start every copy: copy b from ``seed + b``."""
        for c in range(self.num_envs):
            self._start(c, seed + c)
        b = self.num_envs
        return self._obs(), np.zeros((b, 1), np.float32), np.ones((b, N_AGENTS), bool)

    def reset_copies(self, mask: np.ndarray, seeds: list[int]):
        """Start the copies of ``mask`` with ``seeds``."""
        for c, seed in zip(np.flatnonzero(mask), seeds, strict=True):
            self._start(int(c), seed)
        b = self.num_envs
        return self._obs(), np.zeros((b, 1), np.float32), np.ones((b, N_AGENTS), bool)

    def action_mask(self) -> np.ndarray:
        """(B, N, A): the actions available at each copy's current step."""
        rows = np.arange(self.num_envs)
        return self.masks[rows, np.minimum(self.t, MAX_STEPS)].copy()

    def step(self, actions: np.ndarray) -> StepResult:
        """Check and pay the actions of the running copies; done copies are ignored."""
        b = self.num_envs
        running = self.t < self.length
        rows = np.flatnonzero(running)
        allowed = self.masks[rows, self.t[rows]]
        took = np.take_along_axis(allowed, actions[rows][..., None], axis=-1)[..., 0]
        self.violations += int((~took).sum())
        self.checked += took.size
        rewards = np.where(running[:, None], actions, 0).astype(np.float32)
        self.t[rows] += 1
        done = self.t >= self.length
        return StepResult(obs=self._obs(), state=np.zeros((b, 1), np.float32),
                          alive=np.ones((b, N_AGENTS), bool), rewards=rewards,
                          terminated=done & running, truncated=np.zeros(b, bool))


def _config(restart: str, method: str = "vdn") -> LearnerConfig:
    return LearnerConfig(
        method=method, vector_reset=restart, rollout_episodes=6, num_envs=3, hidden=16,
        lr=0.01, lr_min=0.01,
        batch_size=32, learning_starts=20, train_every=10, updates_per_train=2,
        epsilon_max=1.0, epsilon_min=0.2, epsilon_anneal_steps=200, eval_every=6,
        eval_episodes=5, checkpoint_every=6, replay_size=400,
    )


@pytest.mark.parametrize("method", ["vdn", "mappo"])
@pytest.mark.parametrize("restart", ["lockstep", "auto"])
def test_a_masked_env_never_takes_a_masked_action(tmp_path, restart, method) -> None:
    env = MaskedRuns(num_envs=3)
    trainer = Trainer(_config(restart, method), env, tmp_path, seed=0)
    trainer.run(episodes=60, progress=False)
    # exploring (ε-greedy or sampled) and deterministic evaluation all stepped the env
    assert env.checked > 400 and trainer.learner.updates > 0
    assert env.violations == 0
    if method != "vdn":
        return
    # the replay holds each stored episode's masks as the env gave them
    replay = trainer.replay
    for slot in range(replay.size):
        length = int(replay.length[slot])
        stored = replay.avail[slot, : length + 1]
        obs_masks = replay.obs[slot, : length + 1] > 0.5  # the observation is the mask
        np.testing.assert_array_equal(stored, obs_masks)


def test_the_mask_matters_the_trained_greedy_policy_wants_masked_actions(tmp_path) -> None:
    """Without the mask the trained network would take unavailable actions: the test above
    can fail."""
    env = MaskedRuns(num_envs=3)
    trainer = Trainer(_config("auto"), env, tmp_path, seed=0)
    trainer.run(episodes=60, progress=False)
    policy = trainer.learner.policy()
    last = np.full((3, N_AGENTS), -1)
    unavailable = 0
    for seed in range(100, 120):
        obs, _, _ = env.reset(seed)
        avail = env.action_mask()
        free, _ = policy.act(obs, last, policy.initial_hidden(3))
        masked, _ = policy.act(obs, last, policy.initial_hidden(3), avail)
        assert np.take_along_axis(avail, masked[..., None], axis=-1).all()
        unavailable += int((~np.take_along_axis(avail, free[..., None], axis=-1)).sum())
    assert unavailable > 0  # some agents' unmasked favourites are unavailable
