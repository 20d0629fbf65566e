"""Small PettingZoo envs of the kinds a user brings: AEC, action-masked, heterogeneous.

Each is a one-step cooperative game with a known best joint action, and each raises if it
is handed an action outside its space or a masked one, so a training run that finishes
proves the learner never sent one. Imported by name (tests/learn is on sys.path), so
``recon train --env foreign_envs:masked_game`` reaches them too.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from gymnasium import spaces
from pettingzoo import AECEnv, ParallelEnv

#: Masked game: per-agent payoffs u(a_0) + v(a_1); action 0 of agent 0 and action 2 of
#: agent 1 are never available, so the best available joint action is (2, 0), paying 5,
#: whereas the best joint action ignoring the masks, (0, 2), would pay 22.
MASK_U = np.array([10.0, 1.0, 3.0])
MASK_V = np.array([2.0, 0.0, 12.0])
MASKS = {"agent_0": np.array([0, 1, 1], np.int8), "agent_1": np.array([1, 1, 0], np.int8)}
MASKED_BEST = (2, 0)

#: Heterogeneous game: agent 0 has 2 actions and a 1-D observation, agent 1 has 3 actions
#: and a 3-D observation; payoff u(a_0) + v(a_1) with its optimum at (1, 2).
HET_U = np.array([0.0, 2.0])
HET_V = np.array([1.0, -1.0, 3.0])
HET_BEST = (1, 2)


class _OneStep(ParallelEnv):
    """One-step game: observe, act once, the team shares the payoff, the episode ends."""

    metadata = {"name": "one_step_v0", "render_modes": [], "is_parallelizable": True}

    def __init__(self, obs_spaces: dict[str, spaces.Space],
                 act_spaces: dict[str, spaces.Discrete], payoff: Any) -> None:
        self.possible_agents = list(obs_spaces)
        self.agents: list[str] = []
        self._obs_spaces, self._act_spaces, self._payoff = obs_spaces, act_spaces, payoff
        self.taken: list[tuple[int, ...]] = []
        """Every joint action stepped (for the tests)."""

    def observation_space(self, agent: str) -> spaces.Space:
        """The agent's own observation space."""
        return self._obs_spaces[agent]

    def action_space(self, agent: str) -> spaces.Discrete:
        """The agent's own action space."""
        return self._act_spaces[agent]

    def _observe(self, agent: str) -> Any:
        space = self._obs_spaces[agent]
        if isinstance(space, spaces.Dict):
            size = space["observation"].shape
            return {"observation": np.ones(size, np.float32), "action_mask": MASKS[agent]}
        return np.ones(space.shape, np.float32)

    def reset(self, seed: int | None = None, options: dict | None = None) -> tuple[dict, dict]:
        """Start the one-step episode."""
        self.agents = list(self.possible_agents)
        return {a: self._observe(a) for a in self.agents}, {a: {} for a in self.agents}

    def step(self, actions: dict[str, int]) -> tuple[dict, dict, dict, dict, dict]:
        """Check the actions, pay the team, end the episode."""
        for agent, act in actions.items():
            if not self._act_spaces[agent].contains(act):
                raise ValueError(f"{agent} got action {act} outside its space")
            space = self._obs_spaces[agent]
            if isinstance(space, spaces.Dict) and not MASKS[agent][act]:
                raise ValueError(f"{agent} got masked action {act}")
        joint = tuple(float(np.asarray(actions[a]).reshape(-1)[0])
                      if isinstance(self._act_spaces[a], spaces.Box) else int(actions[a])
                      for a in self.possible_agents)
        self.taken.append(joint)
        share = float(self._payoff(joint)) / len(self.agents)
        agents, self.agents = self.agents, []
        return ({a: self._observe(a) for a in agents}, {a: share for a in agents},
                {a: True for a in agents}, {a: False for a in agents}, {a: {} for a in agents})


def masked_game() -> _OneStep:
    """Both agents: Dict(observation Box(2), action_mask), Discrete(3); see MASKS."""
    obs = {a: spaces.Dict({"observation": spaces.Box(0.0, 1.0, (2,), np.float32),
                           "action_mask": spaces.MultiBinary(3)}) for a in MASKS}
    acts = {a: spaces.Discrete(3) for a in MASKS}
    return _OneStep(obs, acts, lambda j: MASK_U[j[0]] + MASK_V[j[1]])


def hetero_game() -> _OneStep:
    """Agent 0: Box(1), Discrete(2); agent 1: Box(3), Discrete(3)."""
    obs = {"agent_0": spaces.Box(0.0, 1.0, (1,), np.float32),
           "agent_1": spaces.Box(0.0, 1.0, (3,), np.float32)}
    acts = {"agent_0": spaces.Discrete(2), "agent_1": spaces.Discrete(3)}
    return _OneStep(obs, acts, lambda j: HET_U[j[0]] + HET_V[j[1]])


def continuous_game() -> _OneStep:
    """Box actions with a Discrete game's payoff: refused by the value learners."""
    env = hetero_game()
    env._act_spaces = {a: spaces.Box(-1.0, 1.0, (2,), np.float32) for a in env.possible_agents}
    return env


#: Reach game: Box(0, 2) actions; the team earns −Σ_i (a_i − REACH_GOAL_i)².
REACH_GOAL = np.array([1.5, 0.5])


def reach_game() -> _OneStep:
    """Both agents: Box(1) observation, Box(0, 2, (1,)) action; the optimum is REACH_GOAL."""
    obs = {a: spaces.Box(0.0, 1.0, (1,), np.float32) for a in ("agent_0", "agent_1")}
    act = {a: spaces.Box(0.0, 2.0, (1,), np.float32) for a in obs}
    return _OneStep(obs, act, lambda joint: -float(
        ((np.array(joint) - REACH_GOAL) ** 2).sum()))


class CountdownAEC(AECEnv):
    """A turn-based AEC game of ``max_cycles`` cycles: each agent picks one of 3 actions per
    cycle and the cycle pays u(a_0) + v(a_1) (the additive game of toolkit.learn.toy) once
    both have acted. Truncated after ``max_cycles`` cycles."""

    metadata = {"name": "countdown_aec_v0", "render_modes": [], "is_parallelizable": True}

    U = np.array([1.0, 0.0, 3.0])
    V = np.array([2.0, -1.0, 0.5])

    def __init__(self, max_cycles: int = 3, n_agents: int = 2) -> None:
        super().__init__()
        self.render_mode = None
        self.max_cycles = max_cycles
        self.possible_agents = [f"agent_{i}" for i in range(n_agents)]
        self._obs_space = spaces.Box(0.0, 1.0, (2,), np.float32)
        self._act_space = spaces.Discrete(3)

    def observation_space(self, agent: str) -> spaces.Space:
        """Time left and a constant."""
        return self._obs_space

    def action_space(self, agent: str) -> spaces.Discrete:
        """Three actions."""
        return self._act_space

    def observe(self, agent: str) -> np.ndarray:
        """Fraction of cycles left, and 1."""
        return np.array([1.0 - self._cycle / self.max_cycles, 1.0], np.float32)

    def reset(self, seed: int | None = None, options: dict | None = None) -> None:
        """Start the first cycle with agent 0."""
        self.agents = list(self.possible_agents)
        self.rewards = {a: 0.0 for a in self.agents}
        self._cumulative_rewards = {a: 0.0 for a in self.agents}
        self.terminations = {a: False for a in self.agents}
        self.truncations = {a: False for a in self.agents}
        self.infos = {a: {} for a in self.agents}
        self._cycle = 0
        self._pending: dict[str, int] = {}
        self._index = 0
        self.agent_selection = self.agents[0]

    def step(self, action: int | None) -> None:
        """Record the selected agent's action; the last agent of a cycle triggers the payoff."""
        agent = self.agent_selection
        if self.terminations[agent] or self.truncations[agent]:
            self._was_dead_step(action)
            return
        if not self._act_space.contains(action):
            raise ValueError(f"{agent} got action {action}")
        self._cumulative_rewards[agent] = 0.0
        self._pending[agent] = int(action)
        self._index = (self._index + 1) % len(self.agents)
        if self._index == 0:
            a0, a1 = self._pending["agent_0"], self._pending["agent_1"]
            share = float(self.U[a0] + self.V[a1]) / len(self.agents)
            self.rewards = {a: share for a in self.agents}
            self._cycle += 1
            if self._cycle >= self.max_cycles:
                self.truncations = {a: True for a in self.agents}
        else:
            self._clear_rewards()
        self.agent_selection = self.agents[self._index]
        self._accumulate_rewards()


def countdown_aec(max_cycles: int = 3, n_agents: int = 2) -> CountdownAEC:
    """The AEC game, as an ``env()`` factory would return it."""
    return CountdownAEC(max_cycles=max_cycles, n_agents=n_agents)
