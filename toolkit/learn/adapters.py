"""Environments as the trainer sees them: B episode copies, arrays in, arrays out.

:class:`BatchEnv` is the one interface the training loop drives; an env whose ``spec`` says
``masked`` also has ``action_mask()`` (B, N, A) bool. Two adapters exist:
:class:`PettingZooAdapter` wraps any PettingZoo ``ParallelEnv`` or AEC env with Discrete
or Box actions (one copy at a time; ``state()`` if the env has one, else the concatenated
observations; spaces read by :mod:`toolkit.learn.pz_spaces`), and
:class:`toolkit.learn.recon_adapter.ReconAdapter` wraps the recon vector env.
"""

from __future__ import annotations

import importlib
import sys
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from toolkit.errors import ConfigError
from toolkit.learn.spec import EnvSpec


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


def parse_env_args(items: list[str] | tuple[str, ...], source: str = "--env-arg") -> dict[str, Any]:
    """``NAME=VALUE`` strings as factory keyword arguments, values read as YAML scalars
    (``5`` → 5, ``false`` → False, ``0.5`` → 0.5, ``abc`` → "abc")."""
    import yaml

    out: dict[str, Any] = {}
    for item in items:
        key, sep, raw = item.partition("=")
        key = key.strip()
        if not sep or not key.isidentifier():
            raise ConfigError(source, item, "expected NAME=VALUE with NAME a Python identifier")
        try:
            value = yaml.safe_load(raw) if raw.strip() else ""
        except yaml.YAMLError:
            value = raw.strip()
        if isinstance(value, dict | list):
            raise ConfigError(source, key, f"expected a scalar value, got {raw!r}")
        out[key] = value
    return out


def build_env(spec: str, args: dict[str, Any] | None = None) -> Any:
    """Call the factory ``module:factory`` with ``args``; its argument errors become one
    ConfigError line."""
    factory = load_factory(spec)
    try:
        return factory(**dict(args or {}))
    except TypeError as exc:
        if args:
            raise ConfigError("--env-arg", ", ".join(sorted(args)),
                              f"{spec} does not take these arguments ({exc})") from None
        raise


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
    """One PettingZoo ParallelEnv (or AEC env, converted) as a BatchEnv with B = 1.

    Agents are ``possible_agents`` in order. Observations are flattened and zero-padded to
    the largest agent's size, actions to the largest agent's count; availability
    (:meth:`action_mask`) marks the padded actions and any ``action_mask`` the env gives (in
    a Dict observation or in the infos) as unavailable. An agent is alive while it is in the
    episode, and on the step it is truncated (its final observation is bootstrapped from);
    an agent that terminated or left has alive False and a zero observation. Episodes are
    cut at ``max_steps`` (truncation): the env's declared limit when ``max_steps`` is None.
    ``use_state`` False skips the env's ``state()`` (the concatenated observations stand
    in): for learners without a state-conditioned mixer, where MPE's ``state()`` alone
    costs a second observation pass.
    """

    num_envs = 1
    recon_metrics = False
    """No coverage, targets or success: the run's CSVs leave recon's columns out."""

    def __init__(self, env: Any, max_steps: int | None, source: str = "--env",
                 default_max_steps: int = 400, use_state: bool = True) -> None:
        from toolkit.learn.pz_spaces import (
            AgentLayout,
            as_parallel,
            continuous_size,
            declared_limit,
            padded_sizes,
        )

        self.env = env = as_parallel(env, source)
        self.agents = list(env.possible_agents)
        if not self.agents:
            raise ConfigError(source, "possible_agents", "the env declares no agents")
        self.layouts = [AgentLayout.of(a, env.observation_space(a), env.action_space(a), source)
                        for a in self.agents]
        self.obs_dim, n_actions, padded = padded_sizes(self.layouts)
        action_dim = continuous_size(self.layouts, source)
        limit = declared_limit(env)
        if max_steps is not None:
            self.max_steps, self.limit_source = int(max_steps), "config"
        elif limit is not None:
            self.max_steps, self.limit_source = limit[0], f"env.{limit[1]}"
        else:
            self.max_steps, self.limit_source = int(default_max_steps), "default"
        self._has_state = use_state and callable(getattr(env, "state", None))
        self._t = 0
        self.zero_sum: bool | None = None
        """Whether every step so far with a reward had rewards summing to zero over the agents
        (None until one has a reward); warned about once, when the first such episode ends."""
        self._warned_zero_sum = False
        self.warn_zero_sum = True
        """Whether to warn when the task turns out zero-sum (off for all but one of several
        copies of a task)."""
        self._avail = np.zeros((len(self.agents), n_actions), np.bool_)
        self._base_avail = np.arange(n_actions)[None, :] < np.array(
            [lay.n_actions for lay in self.layouts])[:, None]
        obs, infos = env.reset(seed=0)
        # continuous actions have no availability to mask
        self.masked = not action_dim and (
            padded or any(lay.dict_obs for lay in self.layouts) or any(
                isinstance(infos.get(a), dict) and "action_mask" in infos[a]
                for a in self.agents))
        self._dict_obs = any(lay.dict_obs for lay in self.layouts)
        # every agent a Discrete actor with a Box observation of the padded size and no
        # masks: a step then needs no per-agent layout work
        self._plain = not self.masked and not action_dim and all(
            lay.obs_kind == "box" and lay.obs_size == self.obs_dim and not lay.dict_obs
            for lay in self.layouts)
        self._starts = [lay.action_start for lay in self.layouts]
        arr, _ = self._obs(obs, infos, set(obs))
        state_dim = len(self._state(arr))
        self.spec = EnvSpec(
            n_agents=len(self.agents), obs_dim=self.obs_dim, state_dim=state_dim,
            n_actions=n_actions, max_steps=self.max_steps, masked=self.masked,
            action_dim=action_dim,
        )

    def _obs(self, obs: dict[str, Any], infos: dict[str, Any],
             present: set[str]) -> tuple[np.ndarray, np.ndarray]:
        """Padded observations of the agents in ``present`` (zeros elsewhere), alive flags,
        and the availability of the next actions (kept for :meth:`action_mask`)."""
        arr = np.zeros((len(self.agents), self.obs_dim), np.float32)
        alive = np.zeros(len(self.agents), np.bool_)
        avail = self._avail
        avail[:] = False
        # an unmasked env's availability is never read (its Dict observations still are)
        track = self.masked or self._dict_obs
        for i, agent in enumerate(self.agents):
            if agent not in present or agent not in obs:
                continue
            mask = self.layouts[i].write_obs(arr[i], obs[agent])
            alive[i] = True
            if not track:
                continue
            info = infos.get(agent)
            if mask is None and isinstance(info, dict) and "action_mask" in info:
                mask = np.asarray(info["action_mask"]).reshape(-1)
            avail[i] = self._base_avail[i]
            if mask is not None:
                avail[i, : mask.size] &= mask.astype(np.bool_)
        return arr, alive

    def _state(self, arr: np.ndarray) -> np.ndarray:
        if self._has_state:
            try:
                return np.asarray(self.env.state(), np.float32).reshape(-1)
            except NotImplementedError:
                self._has_state = False
        return arr.reshape(-1)

    def _watch_zero_sum(self, rewards: np.ndarray, episode_end: bool) -> None:
        """Track whether the agents' rewards cancel at every step; at the end of the first
        episode that had rewards, warn once (stderr) if they did: a zero-sum task."""
        if self.zero_sum is False:
            return  # settled for good: rewards that did not cancel
        total = float(np.abs(rewards).sum())
        if total > 0 and self.zero_sum is not False:
            self.zero_sum = abs(float(rewards.sum())) <= 1e-6 * total
        if episode_end and self.zero_sum and self.warn_zero_sum and not self._warned_zero_sum:
            self._warned_zero_sum = True
            print("warning: the agents' rewards sum to zero at every step (a zero-sum, "
                  "competitive task): VDN, QMIX and IDQN maximise the team's summed return, "
                  "which is 0 here whatever they do", file=sys.stderr, flush=True)

    def action_mask(self) -> np.ndarray:
        """Availability (1, N, A) bool of the actions at the current observation."""
        return self._avail[None].copy()

    def reset(self, seed: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Reset the env with ``seed``."""
        obs, infos = self.env.reset(seed=int(seed))
        self._t = 0
        arr, alive = self._obs(obs, infos, set(obs))
        return arr[None], self._state(arr)[None], alive[None]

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
        row = actions[0]
        everyone = self._plain and len(live) == len(self.agents)
        if everyone:
            act = {a: int(x) + s for a, x, s in zip(self.agents, row.tolist(), self._starts,
                                                    strict=True)}
        else:
            act = {a: self.layouts[i].env_action(row[i])
                   for i, a in enumerate(self.agents) if a in live}
        obs, rewards, terms, truncs, infos = self.env.step(act)
        self._t += 1
        # the final observation of a truncated agent is bootstrapped from; a terminated one's not
        if everyone and not any(terms.values()) and all(a in obs for a in self.agents):
            arr = np.array([obs[a] for a in self.agents], np.float32).reshape(
                len(self.agents), self.obs_dim)
            alive = np.ones(len(self.agents), np.bool_)
        else:
            present = {a for a in live if not terms.get(a, False)}
            arr, alive = self._obs(obs, infos, present)
        rew = np.array([[float(rewards.get(a, 0.0)) for a in self.agents]], np.float32)
        terminated = bool(live) and all(terms.get(a, False) for a in live)
        truncated = (any(truncs.get(a, False) for a in live) or self._t >= self.max_steps
                     or not self.env.agents) and not terminated
        self._watch_zero_sum(rew[0], terminated or truncated)
        return StepResult(
            obs=arr[None], state=self._state(arr)[None], alive=alive[None], rewards=rew,
            terminated=np.array([terminated]), truncated=np.array([truncated]),
        )
