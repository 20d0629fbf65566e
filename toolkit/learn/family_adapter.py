"""recon_v0 over a family: every copy flies a new world of the family's split at each reset.

:class:`FamilyAdapter` is a :class:`toolkit.learn.adapters.BatchEnv` of ``num_envs``
copies. Each reset of a copy takes the next world of a
:class:`~toolkit.families.source.DrawSource` (so the worlds depend on the source's seed and
the order of resets alone, never on ``test``) and builds a one-copy recon_v0 for it. Every
observation must have one length: a family whose team or target count varies needs
``env.observation: entities``, with agents padded to the family's largest team (at most
``env.max_teammates + 1``; a padded agent is never alive and sees zeros). A family whose
counts are fixed (its worlds differ in layout, reports, motion or weather) may keep Eq. 22's
observation; its policy then has a specialist's shapes and flies any of its draws.
The global state is padded the same way (UAV slot i = UAV i, target slot j = target j,
zeros past the world's counts), so its length is the family's too.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from toolkit.envs.parts import STATE_TARGET_SIZE, STATE_UAV_SIZE
from toolkit.errors import ConfigError
from toolkit.families.draw import largest_team, varied_count
from toolkit.families.source import DrawSource
from toolkit.learn.adapters import StepResult
from toolkit.learn.recon_adapter import entity_sets, recon_state_sets
from toolkit.learn.spec import EnvSpec

if TYPE_CHECKING:
    from toolkit.envs.vector import ReconVectorEnv
    from toolkit.scenario import Scenario



class FamilyAdapter:
    """``num_envs`` recon_v0 copies, each on its own world drawn anew at every reset."""

    def __init__(self, source: DrawSource, num_envs: int) -> None:
        from toolkit.envs.vector import ReconVectorEnv

        self._env_class = ReconVectorEnv
        self.source = source
        self.num_envs = int(num_envs)
        first = self._build(source.scenario(0))
        env = first.scenario.env
        if env.observation == "entities":
            self.max_uavs = min(env.max_teammates + 1, largest_team(source.family))
            self.max_targets = env.max_targets
        else:  # Eq. 22 of a family with fixed counts: the shapes of any one of its worlds
            varied = varied_count(source.family)
            if varied is not None:
                raise ConfigError(source.family.source, "env.observation",
                                  f"training over a family whose {varied} varies needs "
                                  "'entities' (one observation length for every world)")
            self.max_uavs, self.max_targets = first.n_agents, first.scenario.n_targets
        self.spec = EnvSpec(
            n_agents=self.max_uavs, obs_dim=first.obs_dim,
            state_dim=self.max_uavs * STATE_UAV_SIZE + self.max_targets * STATE_TARGET_SIZE + 2,
            n_actions=first.n_actions, max_steps=first.max_steps,
            entities=entity_sets(first.builder),
            state_sets=recon_state_sets(self.max_uavs, self.max_targets, STATE_UAV_SIZE,
                                        STATE_TARGET_SIZE),
            action_dim=first.n_actions if first.continuous else 0,
        )
        self.copies = [first] * self.num_envs
        self.worlds = [0] * self.num_envs
        """Each copy's stream position (the seed of the episode it flies)."""
        self._last: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = [()] * self.num_envs

    def _build(self, scenario: Scenario) -> ReconVectorEnv:
        """A one-copy recon_v0 of ``scenario`` whose copies restart only when told."""
        return self._env_class(scenario, 1, seed=0, reset_mode="auto")

    def _pad(self, env: ReconVectorEnv, obs: np.ndarray, state: np.ndarray,
             alive: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """One copy's observation, state and alive flags padded to the family's sizes."""
        n, m = env.n_agents, env.scenario.n_targets
        p_obs = np.zeros((self.max_uavs, self.spec.obs_dim), np.float32)
        p_obs[:n] = obs[0]
        p_state = np.zeros(self.spec.state_dim, np.float32)
        p_state[:n * STATE_UAV_SIZE] = state[0, :n * STATE_UAV_SIZE]
        t0 = self.max_uavs * STATE_UAV_SIZE
        targets = state[0, n * STATE_UAV_SIZE:n * STATE_UAV_SIZE + m * STATE_TARGET_SIZE]
        p_state[t0:t0 + m * STATE_TARGET_SIZE] = targets
        p_state[-2:] = state[0, -2:]
        p_alive = np.zeros(self.max_uavs, bool)
        p_alive[:n] = alive[0]
        return p_obs, p_state, p_alive

    def _start(self, b: int, seed: int) -> None:
        """Copy ``b`` takes the world at stream position ``seed`` and starts it with ``seed``."""
        env = self._build(self.source.scenario(int(seed)))
        if env.obs_dim != self.spec.obs_dim or env.max_steps != self.spec.max_steps:
            raise ConfigError(self.source.family.source, "env",
                              "every world of a family must share the observation length "
                              "and timing.max_steps")
        self.worlds[b] = int(seed)
        obs, state, info = env.reset(seed=int(seed))
        self.copies[b] = env
        self._last[b] = self._pad(env, obs, state, info["alive"])

    def _stack(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Every copy's last padded observation, state and alive flags, stacked."""
        return tuple(np.stack([last[k] for last in self._last]) for k in range(3))

    def reset(self, seed: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Every copy takes a new world; copy b's episode (and world) is seeded ``seed + b``."""
        for b in range(self.num_envs):
            self._start(b, seed + b)
        return self._stack()

    def reset_copies(self, mask: np.ndarray, seeds: list[int]
                     ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The copies in ``mask`` take the worlds of ``seeds`` and start them with those
        seeds; the others fly on."""
        for b, seed in zip(np.flatnonzero(np.asarray(mask, bool)), seeds, strict=True):
            self._start(int(b), int(seed))
        return self._stack()

    def step(self, actions: np.ndarray) -> StepResult:
        """One decision period in every copy; a padded agent's action is ignored."""
        B, N = self.num_envs, self.max_uavs
        rewards = np.zeros((B, N), np.float32)
        terminated, truncated = np.zeros(B, bool), np.zeros(B, bool)
        success, coverage, detected = np.zeros(B, bool), np.zeros(B), np.zeros(B)
        for b, env in enumerate(self.copies):
            n = env.n_agents
            _, _, r, term, trunc, info = env.step(np.asarray(actions)[b:b + 1, :n],
                                                  restart=np.zeros(1, bool))
            self._last[b] = self._pad(env, info["next_obs"], info["next_state"],
                                      info["next_alive"])
            rewards[b, :n] = r[0]
            terminated[b], truncated[b] = term[0], trunc[0]
            success[b] = info["success"][0]
            coverage[b], detected[b] = info["coverage"][0], info["n_detected"][0]
        obs, state, alive = self._stack()
        return StepResult(obs=obs, state=state, alive=alive, rewards=rewards,
                          terminated=terminated, truncated=truncated, coverage=coverage,
                          targets_detected=detected, success=success)
