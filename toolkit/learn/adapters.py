"""Environments as the trainer sees them: B episode copies, arrays in, arrays out.

:class:`BatchEnv` is the one interface the training loop drives. Two adapters exist:
:class:`PettingZooAdapter` wraps any PettingZoo ``ParallelEnv`` with Discrete actions (one
copy at a time; ``state()`` if the env has one, else the concatenated observations), and
:class:`toolkit.learn.recon_adapter.ReconAdapter` wraps the recon vector env.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from toolkit.errors import ConfigError
from toolkit.learn.learner import EnvSpec


@dataclass
class StepResult:
    """One vector step. ``rewards`` (B, N) per agent; ``terms`` name → (B,) summed over agents;
    ``coverage`` / ``targets_detected`` (B,) or None when the env has no such notion;
    ``success`` (B,) bool: the copy's state meets the task (recon: every target detected and
    no UAV lost), None when the env defines no success."""

    obs: np.ndarray
    state: np.ndarray
    alive: np.ndarray
    rewards: np.ndarray
    terminated: np.ndarray
    truncated: np.ndarray
    terms: dict[str, np.ndarray] = field(default_factory=dict)
    coverage: np.ndarray | None = None
    targets_detected: np.ndarray | None = None
    success: np.ndarray | None = None


class BatchEnv(Protocol):
    """B synchronous episode copies with N agents each."""

    spec: EnvSpec
    num_envs: int

    def reset(self, seed: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Start one episode per copy, all derived from ``seed``: obs (B,N,D), state (B,S),
        alive (B,N)."""
        ...

    def step(self, actions: np.ndarray) -> StepResult:
        """Apply actions (B, N) int; copies already done may be stepped and are ignored
        (a copy never starts its next episode by itself)."""
        ...

    def reset_copies(
        self, mask: np.ndarray, seeds: list[int]
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Start a new episode in each copy of ``mask`` (B,) with ``seeds`` (one per copy in
        the mask, in copy order), the others untouched; obs, state, alive of every copy (rows
        outside the mask are unspecified). Copy b with seed s replays the episode that
        ``reset(s - b)`` gives it."""
        ...


def load_factory(spec: str) -> Any:
    """Import ``module:factory`` and return the callable; ConfigError if it is not there."""
    module_name, sep, attr = spec.partition(":")
    if not sep or not module_name or not attr:
        raise ConfigError("--env", "env", f"expected module:factory, got {spec!r}")
    try:
        module = importlib.import_module(module_name)
    except ImportError as exc:
        raise ConfigError("--env", "env", f"cannot import {module_name!r}: {exc}") from None
    factory = getattr(module, attr, None)
    if not callable(factory):
        raise ConfigError("--env", "env", f"{module_name!r} has no callable {attr!r}")
    return factory


class PettingZooAdapter:
    """One PettingZoo ParallelEnv as a BatchEnv with B = 1.

    Agents are ``possible_agents`` in order; an agent that left the episode has alive False
    and zero observation. Episodes are cut at ``max_steps`` (truncation).
    """

    num_envs = 1

    def __init__(self, env: Any, max_steps: int, source: str = "--env") -> None:
        self.env = env
        self.agents = list(env.possible_agents)
        self.max_steps = max_steps
        spaces = [env.observation_space(a) for a in self.agents]
        acts = [env.action_space(a) for a in self.agents]
        if any(not hasattr(s, "n") for s in acts) or len({int(s.n) for s in acts}) != 1:
            raise ConfigError(source, "action_space", "every agent needs the same Discrete space")
        shapes = {tuple(s.shape) for s in spaces}
        if len(shapes) != 1 or len(next(iter(shapes))) != 1:
            raise ConfigError(source, "observation_space", "every agent needs the same 1-D Box")
        self.obs_dim = int(next(iter(shapes))[0])
        self._has_state = callable(getattr(env, "state", None))
        self._t = 0
        obs, _ = env.reset(seed=0)
        state_dim = len(self._state(obs))
        self.spec = EnvSpec(
            n_agents=len(self.agents), obs_dim=self.obs_dim, state_dim=state_dim,
            n_actions=int(acts[0].n), max_steps=max_steps,
        )

    def _obs(self, obs: dict[str, Any]) -> tuple[np.ndarray, np.ndarray]:
        arr = np.zeros((len(self.agents), self.obs_dim), np.float32)
        alive = np.zeros(len(self.agents), np.bool_)
        for i, agent in enumerate(self.agents):
            if agent in obs and agent in self.env.agents:
                arr[i] = np.asarray(obs[agent], np.float32).reshape(-1)
                alive[i] = True
        return arr, alive

    def _state(self, obs: dict[str, Any]) -> np.ndarray:
        if self._has_state:
            try:
                return np.asarray(self.env.state(), np.float32).reshape(-1)
            except NotImplementedError:
                self._has_state = False
        return self._obs(obs)[0].reshape(-1)

    def reset(self, seed: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Reset the env with ``seed``."""
        obs, _ = self.env.reset(seed=int(seed))
        self._t = 0
        arr, alive = self._obs(obs)
        return arr[None], self._state(obs)[None], alive[None]

    def reset_copies(
        self, mask: np.ndarray, seeds: list[int]
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Reset the one copy with ``seeds[0]`` when ``mask[0]``."""
        if not bool(np.asarray(mask)[0]):
            raise ValueError("reset_copies: the mask selects no copy")
        return self.reset(int(seeds[0]))

    def step(self, actions: np.ndarray) -> StepResult:
        """Step the live agents with ``actions[0]``."""
        live = list(self.env.agents)
        act = {a: int(actions[0, i]) for i, a in enumerate(self.agents) if a in live}
        obs, rewards, terms, truncs, _ = self.env.step(act)
        self._t += 1
        arr, alive = self._obs(obs)
        rew = np.array([[float(rewards.get(a, 0.0)) for a in self.agents]], np.float32)
        terminated = bool(live) and all(terms.get(a, False) for a in live)
        truncated = (any(truncs.get(a, False) for a in live) or self._t >= self.max_steps
                     or not self.env.agents) and not terminated
        return StepResult(
            obs=arr[None], state=self._state(obs)[None], alive=alive[None], rewards=rew,
            terminated=np.array([terminated]), truncated=np.array([truncated]),
        )
