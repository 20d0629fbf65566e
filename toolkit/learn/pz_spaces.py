"""What a foreign PettingZoo env looks like to the learners: parallel form, spaces, limit.

``as_parallel`` turns an AEC env into a ParallelEnv (PettingZoo's ``aec_to_parallel``).
``AgentLayout`` reads one agent's observation and action spaces: a Box (any shape,
flattened), a Discrete observation (one-hot) or a Dict of ``observation`` and
``action_mask``, and a Discrete or a Box action space (Box: every agent's of the same size,
the learners' [−1, 1] scaled onto its bounds). Agents with different sizes are padded as
EPyMARL pads them: observations with zeros up to the largest size, actions up to the
largest count with the padded actions unavailable. ``declared_limit`` finds the episode
limit an env declares. Anything else, image observations included, is refused with one
ConfigError line.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from gymnasium import spaces

from toolkit.errors import ConfigError

#: Attributes under which PettingZoo / Gymnasium envs declare their episode limit.
LIMIT_ATTRIBUTES = ("max_cycles", "max_episode_steps", "max_steps", "episode_limit")


def as_parallel(env: Any, source: str) -> Any:
    """``env`` as a ParallelEnv: AEC envs are converted, anything else is refused."""
    from pettingzoo import AECEnv, ParallelEnv

    if isinstance(env, ParallelEnv):
        return env
    if isinstance(env, AECEnv) or hasattr(env, "agent_iter"):
        if not env.metadata.get("is_parallelizable", False):
            raise ConfigError(source, "env", "an AEC env whose metadata does not declare "
                              "is_parallelizable cannot be stepped in parallel")
        from pettingzoo.utils.conversions import aec_to_parallel

        return aec_to_parallel(env)
    raise ConfigError(source, "env", f"the factory returned {type(env).__name__}, "
                      "not a PettingZoo ParallelEnv or AECEnv")


def declared_limit(env: Any) -> tuple[int, str] | None:
    """The episode limit ``env`` declares and where (``max_cycles`` attribute, a
    ``spec.max_episode_steps``, …), looking through wrappers; None if it declares none."""
    seen: list[Any] = []
    for obj in (env, getattr(env, "aec_env", None), getattr(env, "env", None),
                getattr(env, "unwrapped", None)):
        if obj is None or any(obj is s for s in seen):
            continue
        seen.append(obj)
        for attr in LIMIT_ATTRIBUTES:
            value = getattr(obj, attr, None)
            if isinstance(value, int | np.integer) and not isinstance(value, bool) and value > 0:
                return int(value), attr
        spec = getattr(obj, "spec", None)
        value = getattr(spec, "max_episode_steps", None)
        if isinstance(value, int) and value > 0:
            return value, "spec.max_episode_steps"
    return None


def is_image(space: spaces.Box) -> bool:
    """Whether a Box observation is an image: height × width × channels (1, 3 or 4), or
    8-bit pixels in two or more dimensions."""
    shape = space.shape
    return (len(shape) == 3 and shape[-1] in (1, 3, 4) and min(shape[:2]) > 4) or (
        space.dtype == np.uint8 and len(shape) >= 2)


@dataclass(frozen=True)
class AgentLayout:
    """How one agent's observation and actions map onto the padded arrays."""

    obs_size: int
    """Flat observation length before padding."""
    n_actions: int
    """Discrete actions of this agent (the rest of the padded range is unavailable)."""
    action_start: int
    """The Discrete space's ``start`` (added to the index before stepping)."""
    obs_kind: str
    """``box`` or ``discrete`` (one-hot)."""
    dict_obs: bool
    """The observation is a Dict of ``observation`` and ``action_mask``."""
    action_low: np.ndarray | None = None
    """A Box action space's lower bounds, flat (None: Discrete)."""
    action_high: np.ndarray | None = None
    """A Box action space's upper bounds, flat."""
    action_shape: tuple[int, ...] = ()
    """A Box action space's shape."""

    @classmethod
    def of(cls, agent: str, obs_space: Any, act_space: Any, source: str) -> AgentLayout:
        """Read ``agent``'s spaces; ConfigError for any the learners cannot use."""
        box = isinstance(act_space, spaces.Box)
        if box and not (np.all(np.isfinite(act_space.low))
                        and np.all(np.isfinite(act_space.high))):
            raise ConfigError(source, f"action_space({agent})",
                              "continuous (Box) actions need finite bounds")
        if not box and not isinstance(act_space, spaces.Discrete):
            raise ConfigError(source, f"action_space({agent})",
                              f"{type(act_space).__name__} actions are not supported "
                              "(Discrete only)")
        dict_obs = isinstance(obs_space, spaces.Dict)
        if dict_obs:
            keys = set(obs_space.spaces)
            if not {"observation", "action_mask"} <= keys:
                raise ConfigError(source, f"observation_space({agent})", "a Dict observation "
                                  "needs the keys 'observation' and 'action_mask', has "
                                  f"{sorted(keys)}")
            obs_space = obs_space["observation"]
        if isinstance(obs_space, spaces.Box) and is_image(obs_space):
            raise ConfigError(source, f"observation_space({agent})",
                              f"not supported: image observations (shape {obs_space.shape}, "
                              f"{obs_space.dtype}); the learners take flat feature vectors: "
                              "use the task's vector-observation variant or wrap it with a "
                              "feature encoder")
        if isinstance(obs_space, spaces.Box):
            kind, size = "box", int(np.prod(obs_space.shape, dtype=np.int64))
        elif isinstance(obs_space, spaces.Discrete):
            kind, size = "discrete", int(obs_space.n)
        else:
            raise ConfigError(source, f"observation_space({agent})",
                              f"{type(obs_space).__name__} observations are not supported "
                              "(Box, Discrete, or a Dict of them with an action_mask)")
        if size < 1:
            raise ConfigError(source, f"observation_space({agent})", "is empty")
        if box:
            low = np.asarray(act_space.low, np.float64).reshape(-1)
            return cls(obs_size=size, n_actions=len(low), action_start=0, obs_kind=kind,
                       dict_obs=dict_obs, action_low=low,
                       action_high=np.asarray(act_space.high, np.float64).reshape(-1),
                       action_shape=tuple(act_space.shape))
        return cls(obs_size=size, n_actions=int(act_space.n), action_start=int(act_space.start),
                   obs_kind=kind, dict_obs=dict_obs)

    @property
    def continuous(self) -> bool:
        """Whether the agent's actions are a Box."""
        return self.action_low is not None

    def env_action(self, action: np.ndarray) -> Any:
        """The env's action for the learner's: a Discrete index shifted by ``start``, or a
        Box vector mapped from [−1, 1] (clipped) onto the bounds."""
        if self.action_low is None or self.action_high is None:
            return int(action) + self.action_start
        unit = (np.clip(np.asarray(action, np.float64).reshape(-1), -1.0, 1.0) + 1.0) / 2.0
        value = self.action_low + unit * (self.action_high - self.action_low)
        return value.astype(np.float32).reshape(self.action_shape)

    def write_obs(self, row: np.ndarray, obs: Any) -> np.ndarray | None:
        """Write the observation into ``row`` (zeros beyond the agent's size); return the
        Dict's action mask, if any."""
        mask = None
        if self.dict_obs:
            mask = np.asarray(obs["action_mask"]).reshape(-1)
            obs = obs["observation"]
        if self.obs_kind == "discrete":
            row[: self.obs_size] = 0.0
            row[int(obs)] = 1.0
        else:
            row[: self.obs_size] = np.asarray(obs, np.float32).reshape(-1)
        return mask


def continuous_size(layouts: list[AgentLayout], source: str) -> int:
    """The continuous action size every agent shares (0: all Discrete); ConfigError for a
    mix of Discrete and Box, or Boxes of different sizes."""
    kinds = {lay.continuous for lay in layouts}
    if kinds == {False}:
        return 0
    sizes = {lay.n_actions for lay in layouts}
    if len(kinds) > 1 or len(sizes) > 1:
        raise ConfigError(source, "action_space", "agents must all have Discrete actions or "
                          "all Box actions of one size")
    return sizes.pop()


def padded_sizes(layouts: list[AgentLayout]) -> tuple[int, int, bool]:
    """Padded observation size, padded action count, and whether any agent has fewer
    actions than the padded count (so that availability must be masked)."""
    obs_dim = max(lay.obs_size for lay in layouts)
    n_actions = max(lay.n_actions for lay in layouts)
    return obs_dim, n_actions, any(lay.n_actions < n_actions for lay in layouts)
