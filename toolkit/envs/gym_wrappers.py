"""Gymnasium views of recon_v0 for single-agent trainers (SB3, CleanRL, …).

:class:`TeamGymEnv` is the centralised team: one agent controls every UAV.

Observation
    The UAVs' recon_v0 observations concatenated in agent order, ``Box`` of N × D float32;
    a lost UAV's part is zeros.
Action
    ``MultiDiscrete([9] * N)``: one recon_v0 action per UAV (a lost UAV's is ignored); with
    ``env.actions: continuous``, ``Box(-1, 1, (N × 4,))``: the UAVs' ``(vx, vy, altitude,
    yaw rate)`` commands concatenated in agent order.
Reward
    The team reward: the sum of the per-UAV rewards of the step.
Episode end
    ``terminated`` when recon_v0 ends the episode (every target detected, every UAV lost,
    or a loss with ``end_on_loss``); ``truncated`` at the step limit.

:class:`SingleUAVGymEnv` flies one UAV (``uav``); its teammates are scripted.

Observation / Action
    That UAV's own recon_v0 observation ``Box(D)`` and ``Discrete(9)`` action
    (``Box(-1, 1, (4,))`` with ``env.actions: continuous``; a teammate's missing action
    is then the hold, zeros).
Teammates
    ``"hold"`` (they hover where they start) or a callable ``(observations, env) ->
    actions`` given the recon_v0 observation dict and the parallel env, returning actions of
    the teammates (any missing one holds).
Reward
    The UAV's own reward (``reward="own"``) or the team reward (``"team"``).
Episode end
    When the UAV is lost (``terminated``) or the team's episode ends (terminated or
    truncated as recon_v0 says).

Both take the ``scenario``, ``seed``, ``render_mode``, ``max_cycles`` and ``allocator``
arguments of :func:`toolkit.envs.recon_v0.parallel_env` (an allocator sets the task inputs
and r_priority's groups, as in recon_v0) and seed as recon_v0 does: ``reset(seed=s)`` runs
episode ``s``; a later ``reset()`` draws the next seed. A lost UAV leaves recon_v0's agents
(its part of the team observation is zeros), so recon_v0's ``keep_lost`` is not offered.
``metadata["render_fps"]`` is the scenario's decision rate. Both are registered with
Gymnasium (:mod:`toolkit.envs.registration`) as ``recon/Team-v0`` and ``recon/SingleUAV-v0``.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from toolkit.allocation import Allocator
from toolkit.envs.actions import CONTINUOUS_DIM, HOLD, N_ACTIONS
from toolkit.envs.recon_v0 import PAPER_SCENARIO, ReconParallelEnv
from toolkit.errors import ConfigError
from toolkit.scenario import Scenario

Teammates = Callable[[dict[str, np.ndarray], ReconParallelEnv], dict[str, int]]


class _ReconGym(gym.Env):
    """Shared parts: the wrapped parallel env, rendering, closing."""

    metadata = {"render_modes": ReconParallelEnv.metadata["render_modes"],
                "render_fps": ReconParallelEnv.metadata["render_fps"]}

    def __init__(self, scenario: str | Path | Scenario, seed: int | None,
                 render_mode: str | None, max_cycles: int | None,
                 allocator: Allocator | None) -> None:
        self.par = ReconParallelEnv(scenario=scenario, seed=seed, render_mode=render_mode,
                                    max_cycles=max_cycles, allocator=allocator)
        self.render_mode = render_mode
        self.metadata = {**type(self).metadata, "render_fps": self.par.metadata["render_fps"]}
        self.agents = list(self.par.possible_agents)
        self._obs_space = self.par.observation_space(self.agents[0])
        self.continuous = self.par.continuous
        self._hold: Any = np.zeros(CONTINUOUS_DIM) if self.continuous else HOLD

    def _one(self, action: Any) -> Any:
        """One UAV's action as recon_v0 takes it (an int, or 4 floats when continuous)."""
        return np.asarray(action, np.float64).reshape(CONTINUOUS_DIM) if self.continuous \
            else int(action)

    def render(self) -> np.ndarray | None:
        """recon_v0's rendering (``rgb_array`` image, or None in ``human`` mode)."""
        return self.par.render()

    def close(self) -> None:
        """Close recon_v0."""
        self.par.close()


class TeamGymEnv(_ReconGym):
    """The whole team as one Gymnasium agent (see the module docstring)."""

    def __init__(self, scenario: str | Path | Scenario = PAPER_SCENARIO, seed: int | None = None,
                 render_mode: str | None = None, max_cycles: int | None = None,
                 allocator: Allocator | None = None) -> None:
        super().__init__(scenario, seed, render_mode, max_cycles, allocator)
        n, d = len(self.agents), self._obs_space.shape[0]
        low = np.tile(self._obs_space.low, n)
        high = np.tile(self._obs_space.high, n)
        self.observation_space = spaces.Box(low, high, shape=(n * d,), dtype=np.float32)
        self.action_space = (spaces.Box(-1.0, 1.0, shape=(n * CONTINUOUS_DIM,), dtype=np.float32)
                             if self.continuous else spaces.MultiDiscrete([N_ACTIONS] * n))

    def _joint(self, obs: dict[str, np.ndarray]) -> np.ndarray:
        d = self._obs_space.shape[0]
        out = np.zeros(len(self.agents) * d, np.float32)
        for i, agent in enumerate(self.agents):
            if agent in obs and agent in self.par.agents:
                out[i * d:(i + 1) * d] = obs[agent]
        return out

    def reset(self, *, seed: int | None = None,
              options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict[str, Any]]:
        """Start an episode; info has ``alive`` (N,) bool."""
        super().reset(seed=seed)
        obs, _ = self.par.reset(seed=seed, options=options)
        return self._joint(obs), {"alive": np.ones(len(self.agents), bool)}

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        """One decision period for the whole team."""
        act = np.asarray(action).reshape((len(self.agents), -1) if self.continuous else -1)
        live = list(self.par.agents)
        obs, rewards, terms, truncs, infos = self.par.step(
            {a: self._one(act[i]) for i, a in enumerate(self.agents) if a in live})
        reward = float(sum(rewards.values()))
        done = not self.par.agents
        truncated = done and any(truncs.values())
        terminated = done and not truncated
        alive = np.array([a in self.par.agents or (a in truncs and truncs[a])
                          for a in self.agents])
        return self._joint(obs), reward, terminated, truncated, {"alive": alive}


class SingleUAVGymEnv(_ReconGym):
    """One UAV as a Gymnasium agent, the others scripted (see the module docstring)."""

    def __init__(self, scenario: str | Path | Scenario = PAPER_SCENARIO, uav: int = 0,
                 teammates: str | Teammates = "hold", reward: str = "own",
                 seed: int | None = None, render_mode: str | None = None,
                 max_cycles: int | None = None, allocator: Allocator | None = None) -> None:
        super().__init__(scenario, seed, render_mode, max_cycles, allocator)
        if not 0 <= uav < len(self.agents):
            raise ConfigError("SingleUAVGymEnv", "uav", f"must lie in 0..{len(self.agents) - 1}")
        if reward not in ("own", "team"):
            raise ConfigError("SingleUAVGymEnv", "reward", "must be own or team")
        if teammates != "hold" and not callable(teammates):
            raise ConfigError("SingleUAVGymEnv", "teammates", "must be 'hold' or a callable")
        self.agent = self.agents[uav]
        self.teammates = teammates
        self.reward_kind = reward
        self.observation_space = self._obs_space
        self.action_space = self.par.action_space(self.agent)
        self._last_obs: dict[str, np.ndarray] = {}

    def reset(self, *, seed: int | None = None,
              options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict[str, Any]]:
        """Start an episode."""
        super().reset(seed=seed)
        self._last_obs, infos = self.par.reset(seed=seed, options=options)
        return self._last_obs[self.agent], dict(infos[self.agent])

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        """The UAV acts, the teammates act by their script, one decision period passes."""
        actions: dict[str, Any] = {}
        if callable(self.teammates):
            actions.update({a: self._one(v)
                            for a, v in self.teammates(self._last_obs, self.par).items()
                            if a != self.agent})
        actions = {a: actions.get(a, self._hold) for a in self.par.agents}
        actions[self.agent] = self._one(action)
        obs, rewards, terms, truncs, infos = self.par.step(actions)
        self._last_obs = obs
        reward = float(rewards[self.agent] if self.reward_kind == "own"
                       else sum(rewards.values()))
        terminated, truncated = bool(terms[self.agent]), bool(truncs[self.agent])
        return obs[self.agent], reward, terminated, truncated, dict(infos[self.agent])
