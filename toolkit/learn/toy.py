"""Small cooperative PettingZoo games with known answers, to check the learners.

``MatrixGame``: one state, one step; every agent picks an action, the team receives
``payoff[a_1, …, a_N]`` (split equally between the agents, so the summed team reward is
the payoff). Factories ``matrix_game`` and ``additive_game`` serve ``recon train --env``.
``FlagGameBatch``: teams of varying size whose agents read their teammates as a padded set.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from toolkit.learn.adapters import StepResult
from toolkit.learn.spec import EnvSpec

#: A non-additive 3 × 3 cooperative payoff (the optimum (0, 0) is hard for additive fits).
NON_ADDITIVE = np.array([[8.0, -12.0, -12.0], [-12.0, 0.0, 0.0], [-12.0, 0.0, 7.0]])
#: An additive payoff u(a_1) + v(a_2) with a unique optimum (2, 0).
ADDITIVE = np.array([1.0, 0.0, 3.0])[:, None] + np.array([2.0, -1.0, 0.5])[None, :]


class MatrixGame(ParallelEnv):
    """One-shot cooperative matrix game as a PettingZoo ParallelEnv."""

    metadata = {"name": "matrix_game_v0", "render_modes": []}

    def __init__(self, payoff: np.ndarray) -> None:
        self.payoff = np.asarray(payoff, np.float64)
        n = self.payoff.ndim
        self.possible_agents = [f"agent_{i}" for i in range(n)]
        self.agents: list[str] = []
        self._obs_space = spaces.Box(0.0, 1.0, shape=(1,), dtype=np.float32)
        self._act_spaces = {a: spaces.Discrete(self.payoff.shape[i])
                            for i, a in enumerate(self.possible_agents)}

    def observation_space(self, agent: str) -> spaces.Space:
        """Constant one-element observation."""
        return self._obs_space

    def action_space(self, agent: str) -> spaces.Space:
        """Discrete actions: the agent's axis of the payoff matrix."""
        return self._act_spaces[agent]

    def state(self) -> np.ndarray:
        """The single global state."""
        return np.ones(1, np.float32)

    def reset(
        self, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[dict[str, np.ndarray], dict[str, dict]]:
        """Start the one-step episode."""
        self.agents = list(self.possible_agents)
        obs = {a: np.ones(1, np.float32) for a in self.agents}
        return obs, {a: {} for a in self.agents}

    def step(self, actions: dict[str, int]) -> tuple[dict, dict, dict, dict, dict]:
        """Pay the team and end the episode."""
        idx = tuple(int(actions[a]) for a in self.possible_agents)
        share = float(self.payoff[idx]) / len(self.possible_agents)
        agents = self.agents
        obs = {a: np.ones(1, np.float32) for a in agents}
        rewards = {a: share for a in agents}
        terms = {a: True for a in agents}
        truncs = {a: False for a in agents}
        infos: dict[str, dict] = {a: {} for a in agents}
        self.agents = []
        return obs, rewards, terms, truncs, infos


class MatrixGameBatch:
    """``num_envs`` copies of a matrix game as a :class:`toolkit.learn.adapters.BatchEnv`."""

    def __init__(self, payoff: np.ndarray, num_envs: int) -> None:
        self.payoff = np.asarray(payoff, np.float64)
        self.num_envs = num_envs
        n = self.payoff.ndim
        if len(set(self.payoff.shape)) != 1:
            raise ValueError("every agent needs the same number of actions")
        self.spec = EnvSpec(n_agents=n, obs_dim=1, state_dim=1,
                            n_actions=self.payoff.shape[0], max_steps=1)

    def reset(self, seed: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Constant observation and state; every agent alive."""
        b, n = self.num_envs, self.spec.n_agents
        return np.ones((b, n, 1), np.float32), np.ones((b, 1), np.float32), np.ones((b, n), bool)

    def reset_copies(
        self, mask: np.ndarray, seeds: list[int]
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Nothing to draw: the same constant observation."""
        return self.reset(0)

    def step(self, actions: np.ndarray) -> StepResult:
        """Pay ``payoff[a]`` split equally between the agents; every episode ends."""
        b, n = self.num_envs, self.spec.n_agents
        pay = self.payoff[tuple(actions[:, i] for i in range(n))]
        rewards = np.repeat((pay / n)[:, None], n, axis=1).astype(np.float32)
        return StepResult(
            obs=np.ones((b, n, 1), np.float32), state=np.ones((b, 1), np.float32),
            alive=np.zeros((b, n), bool), rewards=rewards,
            terminated=np.ones(b, bool), truncated=np.zeros(b, bool),
        )


class CueGameBatch:
    """A two-step memory game, ``num_envs`` copies, 2 agents, 2 actions.

    Step 0 shows every agent a random cue bit c (observation ``[c, 1]``) and pays nothing;
    step 1 shows ``[0, 0]`` and pays each agent 0.5 when its action equals c. Without memory
    (no recurrent state, no previous-action input) the best expected team return is 0.5;
    with memory it is 1. Copy b's cue is drawn from ``np.random.default_rng(seed + b)``.
    """

    def __init__(self, num_envs: int) -> None:
        self.num_envs = num_envs
        self.spec = EnvSpec(n_agents=2, obs_dim=2, state_dim=2, n_actions=2, max_steps=2)
        self._cue = np.zeros(num_envs, np.int64)
        self._t = np.zeros(num_envs, np.int64)

    def _obs(self) -> tuple[np.ndarray, np.ndarray]:
        obs = np.zeros((self.num_envs, 2, 2), np.float32)
        first = self._t == 0
        obs[first, :, 0] = self._cue[first, None]
        obs[first, :, 1] = 1.0
        return obs, obs[:, 0].copy()

    def reset(self, seed: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Draw every copy's cue from ``seed`` (copy b: ``seed + b``)."""
        return self.reset_copies(np.ones(self.num_envs, np.bool_),
                                 [int(seed) + b for b in range(self.num_envs)])

    def reset_copies(
        self, mask: np.ndarray, seeds: list[int]
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Draw a new cue for each copy in ``mask`` from its seed; restart its episode."""
        rows = np.flatnonzero(mask)
        for b, seed in zip(rows.tolist(), seeds, strict=True):
            self._cue[b] = np.random.default_rng(int(seed)).integers(0, 2)
        self._t[rows] = 0
        obs, state = self._obs()
        return obs, state, np.ones((self.num_envs, 2), bool)

    def step(self, actions: np.ndarray) -> StepResult:
        """Advance one step; the second one pays and ends the copy's episode."""
        b = self.num_envs
        pays = self._t == 1
        rewards = 0.5 * (actions == self._cue[:, None]).astype(np.float32) * pays[:, None]
        self._t += 1
        obs, state = self._obs()
        done = self._t == 2
        return StepResult(obs=obs, state=state, alive=np.ones((b, 2), bool),
                          rewards=rewards.astype(np.float32),
                          terminated=done, truncated=np.zeros(b, bool))


class StopGameBatch:
    """A game whose episodes end at different steps, ``num_envs`` copies, 2 agents, 2 actions.

    Every step shows the constant observation ``[1]``. When both agents pick action 1 the
    team is paid 1 (0.5 each) and the episode terminates; any other joint action pays 0 and
    the episode goes on, until it is truncated after ``max_steps`` steps. The optimal
    greedy policy plays (1, 1) at once: one step, team return 1 (with discount γ every
    other joint action is worth γ, so the optimum is unique).
    """

    def __init__(self, num_envs: int, max_steps: int = 4) -> None:
        self.num_envs = num_envs
        self.spec = EnvSpec(n_agents=2, obs_dim=1, state_dim=1, n_actions=2,
                            max_steps=max_steps)
        self._t = np.zeros(num_envs, np.int64)

    def _first(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        b = self.num_envs
        return np.ones((b, 2, 1), np.float32), np.ones((b, 1), np.float32), np.ones((b, 2), bool)

    def reset(self, seed: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Start every copy (nothing is drawn)."""
        self._t[:] = 0
        return self._first()

    def reset_copies(
        self, mask: np.ndarray, seeds: list[int]
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Start the copies in ``mask`` anew."""
        self._t[np.asarray(mask, bool)] = 0
        return self._first()

    def step(self, actions: np.ndarray) -> StepResult:
        """Pay and stop a copy whose agents both chose 1; truncate at ``max_steps``."""
        stop = (actions == 1).all(axis=1)
        self._t += 1
        obs, state, alive = self._first()
        rewards = np.repeat(0.5 * stop[:, None], 2, axis=1).astype(np.float32)
        return StepResult(obs=obs, state=state, alive=alive, rewards=rewards, terminated=stop,
                          truncated=~stop & (self._t >= self.spec.max_steps))


class FlagGameBatch:
    """One step, a team of 2 to ``max_agents`` drawn per episode, padded: ``num_envs`` copies.

    Every present agent carries a flag with probability 0.3 and sees its teammates as an
    entity set (``EnvSpec.entities``): ``max_agents − 1`` rows of (flag, mask), the real
    teammates first, padded rows all zeros; its own values are (present, own flag). Each
    present agent is paid 1/n when its action says whether any teammate carries a flag, so
    the optimum team return is 1 for every team size n, a constant answer earns about 0.6
    and a random one 0.5. Absent agents are not alive and are paid nothing. The state is one
    slot of (present, flag) per agent (``EnvSpec.state_sets``, masked by ``present``). Copy b's draw
    comes from ``np.random.default_rng(seed)`` of its reset seed (copy b of ``reset(seed)``:
    ``seed + b``).
    """

    def __init__(self, num_envs: int, max_agents: int = 4) -> None:
        self.num_envs = num_envs
        self.max_agents = max_agents
        rows = max_agents - 1
        self.spec = EnvSpec(n_agents=max_agents, obs_dim=2 + 2 * rows,
                            state_dim=2 * max_agents, n_actions=2, max_steps=1,
                            entities=(("teammates", 2, rows, 2),),
                            state_sets=(("agents", 0, max_agents, 2, 0),))
        self._size = np.zeros(num_envs, np.int64)
        self._flags = np.zeros((num_envs, max_agents), bool)

    def _draw(self, copies: np.ndarray, seeds: list[int]) -> None:
        for b, seed in zip(np.flatnonzero(copies), seeds, strict=True):
            rng = np.random.default_rng(int(seed))
            self._size[b] = rng.integers(2, self.max_agents + 1)
            self._flags[b] = (rng.random(self.max_agents) < 0.3) & (
                np.arange(self.max_agents) < self._size[b])

    def _observe(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        b, n = self.num_envs, self.max_agents
        present = np.arange(n)[None] < self._size[:, None]
        obs = np.zeros((b, n, self.spec.obs_dim), np.float32)
        obs[..., 0] = present
        obs[..., 1] = self._flags
        for i in range(n):
            others = [k for k in range(n) if k != i]
            obs[:, i, 2::2] = self._flags[:, others]
            obs[:, i, 3::2] = present[:, others]
        obs *= present[..., None]
        return obs, obs[..., :2].reshape(b, 2 * n), present

    def answer(self) -> np.ndarray:
        """The right action of every agent (B, N): 1 where a teammate carries a flag."""
        count = self._flags.sum(axis=1, keepdims=True)
        return (count - self._flags > 0).astype(np.int64)

    def reset(self, seed: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Draw every copy's team and flags (copy b from seed + b)."""
        self._draw(np.ones(self.num_envs, bool), [seed + b for b in range(self.num_envs)])
        return self._observe()

    def reset_copies(
        self, mask: np.ndarray, seeds: list[int]
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Draw the copies in ``mask`` anew from ``seeds``."""
        self._draw(np.asarray(mask, bool), seeds)
        return self._observe()

    def step(self, actions: np.ndarray) -> StepResult:
        """Pay each present agent 1/n for the right answer; every episode ends."""
        obs, state, present = self._observe()
        right = (np.asarray(actions) == self.answer()) & present
        rewards = (right / self._size[:, None]).astype(np.float32)
        b = self.num_envs
        return StepResult(obs=obs, state=state, alive=np.zeros_like(present), rewards=rewards,
                          terminated=np.ones(b, bool), truncated=np.zeros(b, bool))


def matrix_game() -> MatrixGame:
    """The non-additive 3 × 3 game :data:`NON_ADDITIVE`."""
    return MatrixGame(NON_ADDITIVE)


def additive_game() -> MatrixGame:
    """The additive 3 × 3 game :data:`ADDITIVE`."""
    return MatrixGame(ADDITIVE)


def additive_fit(payoff: np.ndarray) -> np.ndarray:
    """Least-squares fit of ``payoff`` (2-D) by u(a_1) + v(a_2) under uniform weights."""
    p = np.asarray(payoff, np.float64)
    return p.mean(axis=1, keepdims=True) + p.mean(axis=0, keepdims=True) - p.mean()
