"""Several copies of one PettingZoo task stepped together: a BatchEnv with B = K.

Each copy is a :class:`~toolkit.learn.adapters.PettingZooAdapter` over its own env built
from the same factory and keyword arguments. The copies step one after the other in this
process; what they buy is batched acting (one network call for K observations, as
EPyMARL's parallel runner does with its ``batch_size_run`` envs) and per-copy episode
bookkeeping in the collector, not parallel simulation.

A copy whose episode has ended is not stepped again until it is reset: PettingZoo envs
have no agents left then. Its rows in a step's result are zeros with ``alive`` False,
which the collector ignores (it reads only the copies in flight).
"""

from __future__ import annotations

import numpy as np

from toolkit.errors import ConfigError
from toolkit.learn.adapters import PettingZooAdapter, StepResult


class PettingZooCopies:
    """``copies`` PettingZoo adapters as one BatchEnv (module doc). Copy ``b`` of
    ``reset(seed)`` plays the episode its env gives with seed ``seed + b``, and
    ``reset_copies`` resets copy ``b`` with the seed given for it, so that copy b with seed
    s replays what ``reset(s - b)`` gives it."""

    recon_metrics = False
    """No coverage, targets or success (as :class:`PettingZooAdapter`)."""

    def __init__(self, copies: list[PettingZooAdapter], source: str = "--env") -> None:
        if not copies:
            raise ValueError("PettingZooCopies needs at least one copy")
        first = copies[0]
        for k, other in enumerate(copies[1:], start=1):
            if other.spec != first.spec:
                raise ConfigError(source, "factory",
                                  f"copy {k} of the env has another shape than copy 0 "
                                  f"({other.spec} against {first.spec}); the factory must "
                                  "build the same task every time")
            other.warn_zero_sum = False  # the task's warning is given once, by copy 0
        self.copies = copies
        self.num_envs = len(copies)
        self.spec = first.spec
        self.max_steps, self.limit_source = first.max_steps, first.limit_source
        self._ended = np.zeros(self.num_envs, np.bool_)
        n, d = self.spec.n_agents, self.spec.obs_dim
        self._obs = np.zeros((self.num_envs, n, d), np.float32)
        self._state = np.zeros((self.num_envs, self.spec.state_dim), np.float32)
        self._alive = np.zeros((self.num_envs, n), np.bool_)

    def _keep(self, b: int, obs: np.ndarray, state: np.ndarray, alive: np.ndarray) -> None:
        self._obs[b], self._state[b], self._alive[b] = obs[0], state[0], alive[0]

    def _latest(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        return self._obs.copy(), self._state.copy(), self._alive.copy()

    def reset(self, seed: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Reset copy ``b`` with ``seed + b``."""
        for b, env in enumerate(self.copies):
            self._keep(b, *env.reset(int(seed) + b))
        self._ended[:] = False
        return self._latest()

    def reset_copies(
        self, mask: np.ndarray, seeds: list[int]
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Reset each copy of ``mask`` with its seed (in copy order); the others keep
        their latest observation."""
        rows = np.flatnonzero(np.asarray(mask, np.bool_))
        if not len(rows):
            raise ValueError("reset_copies: the mask selects no copy")
        if len(seeds) < len(rows):
            raise ValueError(f"reset_copies: {len(rows)} copies but {len(seeds)} seeds")
        for b, seed in zip(rows.tolist(), seeds, strict=False):
            self._keep(b, *self.copies[b].reset(int(seed)))
            self._ended[b] = False
        return self._latest()

    def action_mask(self) -> np.ndarray:
        """Availability (B, N, A) bool of every copy's next actions."""
        return np.concatenate([env.action_mask() for env in self.copies])

    def step(self, actions: np.ndarray) -> StepResult:
        """Step every copy still in its episode with its row of ``actions``."""
        b_all, n = self.num_envs, self.spec.n_agents
        rewards = np.zeros((b_all, n), np.float32)
        terminated = np.zeros(b_all, np.bool_)
        truncated = np.zeros(b_all, np.bool_)
        for b, env in enumerate(self.copies):
            if self._ended[b]:
                self._alive[b] = False
                self._obs[b] = 0.0
                continue
            res = env.step(actions[b:b + 1])
            self._keep(b, res.obs, res.state, res.alive)
            rewards[b] = res.rewards[0]
            terminated[b], truncated[b] = res.terminated[0], res.truncated[0]
            self._ended[b] = terminated[b] or truncated[b]
        obs, state, alive = self._latest()
        return StepResult(obs=obs, state=state, alive=alive, rewards=rewards,
                          terminated=terminated, truncated=truncated)
