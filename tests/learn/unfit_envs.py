"""Tiny PettingZoo tasks: images, zero-sum and cooperative rewards."""

from __future__ import annotations

from typing import Any

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv


class TwoAgentTask(ParallelEnv):
    """Two agents, three actions, ``limit`` steps; rewards by ``payoff(a0, a1)``."""

    metadata = {"name": "two_agent_task"}

    def __init__(self, obs_space: spaces.Space, payoff: Any, limit: int = 4) -> None:
        self.possible_agents = ["p0", "p1"]
        self.agents: list[str] = []
        self._obs_space, self._payoff, self.max_cycles = obs_space, payoff, limit
        self._t = 0

    def observation_space(self, agent: str) -> spaces.Space:
        return self._obs_space

    def action_space(self, agent: str) -> spaces.Space:
        return spaces.Discrete(3)

    def _obs(self) -> dict[str, np.ndarray]:
        return {a: np.zeros(self._obs_space.shape, self._obs_space.dtype) for a in self.agents}

    def reset(self, seed: int | None = None, options: dict | None = None):
        self.agents, self._t = list(self.possible_agents), 0
        return self._obs(), {a: {} for a in self.agents}

    def step(self, actions: dict[str, int]):
        self._t += 1
        r0, r1 = self._payoff(int(actions.get("p0", 0)), int(actions.get("p1", 0)))
        obs, rew = self._obs(), {"p0": float(r0), "p1": float(r1)}
        done = self._t >= self.max_cycles
        flags = {a: False for a in self.agents}
        truncs = {a: done for a in self.agents}
        infos = {a: {} for a in self.agents}
        if done:
            self.agents = []
        return obs, rew, flags, truncs, infos


def rock_paper_scissors(a: int, b: int) -> tuple[float, float]:
    """+1 to the winner, -1 to the loser, 0 on a draw."""
    win = (a - b) % 3
    return (0.0, 0.0) if win == 0 else ((1.0, -1.0) if win == 1 else (-1.0, 1.0))


def image_task() -> TwoAgentTask:
    """Observations are 64 × 48 RGB images."""
    return TwoAgentTask(spaces.Box(0, 255, (64, 48, 3), np.uint8), lambda a, b: (1.0, 1.0))


def zero_sum_task() -> TwoAgentTask:
    """Rock-paper-scissors: the two rewards cancel at every step."""
    return TwoAgentTask(spaces.Box(-1.0, 1.0, (2,), np.float32), rock_paper_scissors)


def cooperative_task() -> TwoAgentTask:
    """Both agents are paid when they pick the same action."""
    return TwoAgentTask(spaces.Box(-1.0, 1.0, (2,), np.float32),
                        lambda a, b: (float(a == b), float(a == b)))
