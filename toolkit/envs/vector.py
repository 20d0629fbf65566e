"""ReconVectorEnv: B copies of recon_v0 stepped at once on one BatchSimulation (training).

Same observation, action, reward and episode-end rules as
:class:`toolkit.envs.recon_v0.ReconParallelEnv`, on arrays instead of agent dicts, so the
learners can collect B·N transitions per call with no Python loop over copies or agents.

Shapes: ``B = num_envs``, ``N`` UAVs, ``D = obs_dim``, ``S = state_dim``, ``A = 9``.

``reset(seed=None) -> (obs (B,N,D) float32, state (B,S) float32, info)``
    ``info``: ``avail_actions (B,N,A) bool``, ``alive (B,N) bool``, ``active (B,) bool``
    (all True after a reset).

``ReconVectorEnv(scenario, num_envs, seed=0, reset_mode="lockstep", allocator=None)``

``step(actions (B,N) int, restart=None) -> (obs, state, rewards (B,N) float64,
terminated (B,) bool, truncated (B,) bool, info)``; with ``env.actions: continuous`` the
actions are (B,N,4) floats ``(vx, vy, altitude, yaw rate)`` in [−1, 1]
(:func:`toolkit.envs.actions.continuous_commands`), ``n_actions`` is 4, and the
``avail_actions`` arrays are absent (every action is available).
    ``info`` holds (all arrays):

    * ``avail_actions``, ``alive``, ``active``: masks for the *returned* ``obs``;
    * ``next_obs (B,N,D)``, ``next_state (B,S)``, ``next_alive (B,N)``,
      ``next_avail_actions (B,N,A)``: the observation each copy reached by this step,
      before any reset: use these, not ``obs``, as the transition's next observation
      (they equal ``obs`` except on a step that reset the copies);
    * ``was_active (B,)``: which copies this step belongs to (a transition of a copy with
      ``was_active`` False must be ignored);
    * ``agent_done (B,N)``: the UAV was lost on this step (its own termination);
    * ``r_<term> (B,N)`` for each term of :data:`toolkit.envs.reward.TERMS` (unweighted),
      ``team_reward (B,)``;
    * ``episode_return (B,)``, ``episode_length (B,)``: team return and length of each
      copy's episode so far (final values on the step where it ends);
    * ``reset (B,)``: the copies reset at the end of this step (lock-step: all or none);
    * ``success (B,)``, ``n_detected (B,)``, ``coverage (B,)``: the episode's success so far
      (:func:`toolkit.rules.success`), targets detected and the covered fraction of the
      grid, as of this step, before any reset (meaningful for the copies with
      ``was_active``).

Two reset modes (``reset_mode``) decide when a finished copy starts its next episode. In
both, a copy's episode ends on the step where ``terminated`` or ``truncated`` is True for it
(on that step only), truncation comes after ``timing.max_steps`` steps of *that copy's*
episode, and an *idle* copy (one that waits) has its UAVs sent the hold action, rewards 0,
``obs`` frozen at its final observation and ``active`` False.

``"lockstep"`` (the original behaviour)
    Every copy starts together and a finished copy idles until every copy has ended. On the
    step the last copy ends, all copies are reset at once and that step returns the new
    episodes' first ``obs``, ``state`` and masks (``info["next_obs"]`` keeps the final
    ones). Truncation is simultaneous for all copies still running, so only terminations
    (all targets detected, or a loss with ``env.end_on_loss``) leave copies idle.
``"auto"`` (per-copy auto-reset)
    The simulation keeps a clock per copy (:class:`toolkit.sim.simulation.BatchSimulation`),
    so a copy that ends is reset on the same step with its next seed: that step returns its
    new episode's first ``obs``, ``state`` and masks and ``info["reset"]`` is True for it
    alone (``next_obs`` and the other ``next_*`` arrays keep the final ones). ``step(actions,
    restart=mask)`` restarts only the copies in ``mask``; the others idle until
    :meth:`ReconVectorEnv.reset_copies` or :meth:`ReconVectorEnv.reset`. The trainer's
    ``vector_reset: auto`` uses this mode with ``restart`` all False and ``reset_copies``
    with its own seeds (it decides which episode each copy starts next). With a policy
    that succeeds, auto-reset steps about 1.5x more useful copy steps per second than
    lock-step (``recon perf --only autoreset``; docs/learning.md has the figures).

``reset_copies(mask, seeds=None)`` (either mode) restarts the copies in ``mask`` at once,
with their next stream seeds or the given ones, and returns ``(obs, state, info)`` for all
copies (the others unchanged).

Lost UAVs inside a running copy: observation all zeros, ``alive`` False, reward 0, and
only the hold action available (``avail_actions[..., 0]``); the action sent for them is
ignored. On the step a UAV is lost, ``next_obs`` holds its final observation (as the
single env returns it) while ``obs`` already shows zeros.

Task flags: without an ``allocator`` every copy flies the fixed Eq. 23 split of
:func:`toolkit.envs.reward.task_flags`. With one (a :class:`toolkit.allocation.Allocator`),
each copy's flags come from it, exactly as a policy flown by the harness with that
allocator gets them (:mod:`toolkit.envs.allocated`): solved at each copy's episode start
and again after a step in which that copy lost a UAV or detected a target; the
observations' ``task`` input, the state's task flags and r_priority's groups are then per
copy. ``env.allocation.flags`` (B, N) are the current flags and ``env.allocation.calls``
(B,) the allocations solved in each copy's episode.

Seeding: copy ``b`` uses the seed stream of a single env seeded ``seed + b``: its first
episode has seed ``seed + b`` and each later one draws
:func:`toolkit.envs.recon_v0.next_seed` from ``np.random.default_rng(seed + b)``, so copy
``b`` replays exactly the episodes of ``recon_v0.parallel_env`` reset with ``seed + b``
and then reset without a seed (for the same actions), in either mode; only when the next
episode starts differs. A seed given to ``reset_copies`` is used as is and draws nothing
from the stream.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from gymnasium import spaces

from toolkit.allocation import Allocator
from toolkit.envs.actions import (
    CONTINUOUS_DIM,
    HOLD,
    N_ACTIONS,
    ContinuousScale,
    action_commands,
    action_space,
    continuous_commands,
)
from toolkit.envs.allocated import CopyTasks
from toolkit.envs.observation import ObservationBuilder
from toolkit.envs.recon_v0 import agent_names, as_scenario, next_seed
from toolkit.envs.reward import TERMS, RewardContext, compute_rewards, snapshot
from toolkit.errors import ConfigError
from toolkit.inform import batch_reports, make_batch_percept
from toolkit.knowledge import frozen_copy
from toolkit.rules import EpisodeRules
from toolkit.rules import success as rules_success
from toolkit.scenario import Scenario
from toolkit.sim.commands import Commands
from toolkit.sim.simulation import BatchSimulation

Info = dict[str, np.ndarray]
"""The info dict of :class:`ReconVectorEnv`: name → array."""

RESET_MODES = ("lockstep", "auto")
"""When a finished copy starts its next episode (see the module docstring)."""


class ReconVectorEnv:
    """``num_envs`` copies of recon_v0 on one simulation (see the module docstring)."""

    def __init__(self, scenario: str | Path | Scenario, num_envs: int, seed: int = 0,
                 reset_mode: str = "lockstep", allocator: Allocator | None = None) -> None:
        if int(num_envs) < 1:
            raise ConfigError("ReconVectorEnv", "num_envs", f"must be >= 1, got {num_envs}")
        if reset_mode not in RESET_MODES:
            raise ConfigError("ReconVectorEnv", "reset_mode",
                              f"must be one of {', '.join(RESET_MODES)}, got {reset_mode!r}")
        self.reset_mode = reset_mode
        self.scenario = as_scenario(scenario)
        sc = self.scenario
        self.num_envs = int(num_envs)
        self.n_agents = sc.n_uavs
        self.continuous = sc.env.actions == "continuous"
        """Whether actions are ``(vx, vy, altitude, yaw rate)`` vectors (``env.actions``)."""
        self.n_actions = CONTINUOUS_DIM if self.continuous else N_ACTIONS
        self.agents = agent_names(sc.n_uavs)
        self.builder = ObservationBuilder(sc)
        self.rules = EpisodeRules.of(sc)
        self.reward_ctx = RewardContext.from_scenario(sc, task=self.builder.task)
        self._fixed_ctx = self.reward_ctx
        self.allocation = None if allocator is None else CopyTasks(
            allocator, self.builder.task, int(num_envs), sc.n_targets)
        self.obs_dim = self.builder.obs_dim
        self.state_dim = self.builder.state_dim
        clip = np.float32(sc.env.obs_clip)
        self.observation_space = spaces.Box(-clip, clip, shape=(self.obs_dim,),
                                            dtype=np.float32)
        self.state_space = spaces.Box(-clip, clip, shape=(self.state_dim,), dtype=np.float32)
        self.action_space = action_space(sc)
        self.max_steps = sc.timing.max_steps
        self._seed = int(seed)
        self._streams = [np.random.default_rng(self._seed + b) for b in range(self.num_envs)]
        self._first = True
        self.sim = BatchSimulation(sc, [self._seed + b for b in range(self.num_envs)])
        B, N = self.num_envs, self.n_agents
        self.scale = ContinuousScale.of(sc.uavs, sc.env, sc.timing.decision_dt,
                                        self.sim.gains.att_kp_yaw)
        self._heading = np.zeros((B, N))
        """Each UAV's estimated heading at the last observation (continuous yaw rates)."""
        self.active = np.ones(B, dtype=np.bool_)
        self._frozen_obs = np.zeros((B, N, self.obs_dim), dtype=np.float32)
        self._frozen_state = np.zeros((B, self.state_dim), dtype=np.float32)
        self._frozen_alive = np.zeros((B, N), dtype=np.bool_)
        self._return = np.zeros(B)
        self._length = np.zeros(B, dtype=np.int64)
        self._last: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None
        self.episode_seeds = [self._seed + b for b in range(B)]

    # ------------------------------------------------------------------ helpers
    @staticmethod
    def avail_from_alive(alive: np.ndarray) -> np.ndarray:
        """Available actions (…, N, 9): all for a live UAV, only hold for a lost one."""
        avail = np.repeat(alive[..., None], N_ACTIONS, axis=-1)
        avail[..., HOLD] = True
        return avail

    def _masks(self, alive: np.ndarray) -> Info:
        """``avail_actions`` of the discrete actions (absent when continuous: every action
        is available, a lost UAV's ignored)."""
        return {} if self.continuous else {"avail_actions": self.avail_from_alive(alive)}

    def _commands(self, acts: np.ndarray, fly: np.ndarray) -> Commands:
        """The set-points of ``acts`` for the UAVs in ``fly`` (B, N); the others hold."""
        sc = self.scenario
        if not self.continuous:
            acts = np.where(fly, np.asarray(acts, dtype=np.int64), HOLD)
            return action_commands(acts, sc.uavs.cruise_speed, sc.uavs.cruise_altitude)
        acts = np.where(fly[..., None], acts, 0.0)
        return continuous_commands(acts, self._heading, self.scale)

    def _task(self) -> np.ndarray | None:
        """The copies' task flags (B, N) when an allocator sets them, else None (fixed)."""
        return None if self.allocation is None else self.allocation.flags

    def _allocate(self, rows: list[int], seeds: list[int]) -> None:
        """Solve the first allocation of the copies ``rows`` that just started."""
        if self.allocation is not None:
            self.allocation.begin(self.sim, rows, seeds)
            self.reward_ctx = self._fixed_ctx.with_task(self.allocation.flags)

    def _begin(self, seeds: list[int]) -> tuple[np.ndarray, np.ndarray, Info]:
        """Reset every copy with ``seeds`` and return the first observations."""
        self.episode_seeds = list(seeds)
        self.sim.reset(seeds)
        self._allocate(list(range(self.num_envs)), self.episode_seeds)
        self.active[:] = True
        self._return[:] = 0.0
        self._length[:] = 0
        self._reports = batch_reports(self.sim)
        task = self._task()
        percept = make_batch_percept(self.sim)
        self._heading = percept.euler[..., 2].copy()
        obs = self.builder.observe(percept, self._reports, task=task)
        state = self.builder.state(self.sim, task=task)
        alive = self.sim.alive.copy()
        self._last = (obs, state, alive)
        info = {**self._masks(alive), "alive": alive, "active": self.active.copy()}
        return obs, state, info

    def _restart(self, mask: np.ndarray, seeds: list[int] | None,
                 obs: np.ndarray, state: np.ndarray, alive: np.ndarray) -> None:
        """Start the next episode of the copies in ``mask`` (stream seeds unless given);
        write their first observations into ``obs``, ``state`` and ``alive``."""
        rows = np.flatnonzero(mask)
        if seeds is None:
            seeds = [next_seed(self._streams[b]) for b in rows.tolist()]
        self.sim.reset_copies(rows, seeds)
        for b, seed in zip(rows.tolist(), seeds, strict=True):
            self.episode_seeds[b] = int(seed)
        self._allocate(rows.tolist(), [int(s) for s in seeds])
        self.active[rows] = True
        self._return[rows] = 0.0
        self._length[rows] = 0
        reports = np.array(self._reports)
        reports[rows] = self.sim.reports[rows]
        self._reports = frozen_copy(reports)
        task = self._task()
        percept = make_batch_percept(self.sim)
        self._heading[rows] = percept.euler[rows, :, 2]
        obs[rows] = self.builder.observe(percept, self._reports, task=task)[rows]
        state[rows] = self.builder.state(self.sim, task=task)[rows]
        alive[rows] = self.sim.alive[rows]

    def _next_seeds(self) -> list[int]:
        """Each copy's next episode seed from its stream."""
        return [next_seed(rng) for rng in self._streams]

    # ------------------------------------------------------------------ API
    def reset(self, seed: int | None = None) -> tuple[np.ndarray, np.ndarray, Info]:
        """Reset every copy (reseeding the streams with ``seed`` when given)."""
        if seed is not None:
            self._seed = int(seed)
            self._streams = [np.random.default_rng(self._seed + b)
                             for b in range(self.num_envs)]
            self._first = True
        if self._first:
            seeds = [self._seed + b for b in range(self.num_envs)]
            self._first = False
        else:
            seeds = self._next_seeds()
        return self._begin(seeds)

    def reset_copies(self, mask: np.ndarray, seeds: list[int] | None = None) -> tuple[
        np.ndarray, np.ndarray, Info
    ]:
        """Start the next episode of the copies in ``mask`` (B,) now, with their stream
        seeds or ``seeds`` (one per copy in the mask, in copy order); return ``obs``,
        ``state`` and ``info`` (masks) of every copy, the others as the last call left them."""
        mask = np.asarray(mask, dtype=np.bool_).reshape(-1)
        if mask.shape != (self.num_envs,):
            raise ValueError(f"mask must have shape {(self.num_envs,)}, got {mask.shape}")
        if seeds is not None and len(seeds) != int(mask.sum()):
            raise ValueError(f"{int(mask.sum())} copies to reset but {len(seeds)} seeds")
        if self._last is None:
            raise RuntimeError("reset() must come before reset_copies()")
        obs, state, alive = (a.copy() for a in self._last)
        if mask.any():
            self._restart(mask, None if seeds is None else list(seeds), obs, state, alive)
        self._last = (obs, state, alive)
        info = {**self._masks(alive), "alive": alive.copy(), "active": self.active.copy()}
        return obs.copy(), state.copy(), info

    def step(self, actions: np.ndarray, restart: np.ndarray | None = None) -> tuple[
        np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, Info
    ]:
        """Fly one decision period in every copy (see the module docstring); in ``auto``
        mode ``restart`` (B,) bool limits which finished copies start their next episode."""
        B, N = self.num_envs, self.n_agents
        acts = np.asarray(actions, dtype=np.float64 if self.continuous else np.int64)
        shape = (B, N, CONTINUOUS_DIM) if self.continuous else (B, N)
        if acts.shape != shape:
            raise ValueError(f"actions must have shape {shape}, got {acts.shape}")
        was_active = self.active.copy()
        prev = snapshot(self.sim)
        self.sim.step(self._commands(acts, was_active[:, None] & prev.alive))
        rewards, terms = compute_rewards(self.sim, prev, ctx=self.reward_ctx)
        rewards = np.where(was_active[:, None], rewards, 0.0)
        percept = make_batch_percept(self.sim)
        self._heading = percept.euler[..., 2].copy()
        if self.allocation is not None and self.allocation.update(self.sim, percept, was_active):
            self.reward_ctx = self._fixed_ctx.with_task(self.allocation.flags)
        task = self._task()
        obs = self.builder.observe(percept, self._reports, rows=prev.alive,
                                   task=task)  # final obs
        state = self.builder.state(self.sim, task=task)
        alive = percept.alive.copy()
        lost = prev.alive & ~alive
        end = self.rules.terminated(percept.detected, alive)
        terminated = was_active & end
        truncated = was_active & self.rules.truncated(end, self.sim.step_counts)
        won = rules_success(percept.detected, alive, self.sim.collided, self.sim.out_of_bounds)
        finished = terminated | truncated
        # idle copies keep their final observation
        idle = ~was_active
        obs[idle] = self._frozen_obs[idle]
        state[idle] = self._frozen_state[idle]
        alive[idle] = self._frozen_alive[idle]
        self._frozen_obs[finished] = obs[finished]
        self._frozen_state[finished] = state[finished]
        self._frozen_alive[finished] = alive[finished]
        team = rewards.sum(axis=1)
        self._return += team
        self._length += was_active
        self.active &= ~finished
        masks = self._masks(alive)
        info: Info = {f"r_{k}": np.where(was_active[:, None], terms[k], 0.0) for k in TERMS}
        info.update(
            team_reward=team,
            next_obs=obs,
            next_state=state,
            next_alive=alive,
            was_active=was_active,
            agent_done=lost & was_active[:, None],
            episode_return=self._return.copy(),
            episode_length=self._length.copy(),
            reset=np.zeros(B, dtype=np.bool_),
            success=won,
            n_detected=percept.detected.sum(axis=1),
            coverage=(percept.coverage_bits != 0).mean(axis=(1, 2)),
        )
        if masks:
            info["next_avail_actions"] = masks["avail_actions"]
        if self.reset_mode == "lockstep" and not self.active.any():
            obs, state, first = self._begin(self._next_seeds())
            alive = first["alive"]
            masks = self._masks(alive)
            info["reset"][:] = True
        else:
            obs, state = obs * alive[..., None], state.copy()
            go = finished if restart is None else finished & np.asarray(restart, np.bool_)
            if self.reset_mode == "auto" and go.any():
                alive = alive.copy()
                self._restart(go, None, obs, state, alive)
                masks = self._masks(alive)
                info["reset"] = go.copy()
            self._last = (obs.copy(), state.copy(), alive.copy())
        info.update(masks, alive=alive, active=self.active.copy())
        return obs, state, rewards, terminated, truncated, info
