"""recon_v0: the paper's multi-UAV reconnaissance decision problem as a PettingZoo env.

``parallel_env(scenario=..., seed=None, render_mode=None, max_cycles=None, keep_lost=False,
allocator=None)`` returns a :class:`ReconParallelEnv`; ``env(...)`` its AEC form
(:class:`ReconAECEnv` plus the standard out-of-bounds and order-enforcing wrappers);
``raw_env(...)`` the unwrapped AEC.
The env adds no physics: each step maps actions to flight commands, runs one decision
period of the shared :class:`~toolkit.sim.simulation.Simulation`, and builds the agents'
observations from its :class:`~toolkit.knowledge.Percept` (:mod:`toolkit.inform`), as the
harness does for a method.

Agents
    ``uav_0 … uav_{N-1}`` in the scenario's order.

Observation
    A flat float32 ``Box`` per agent (paper Eq. 22); layout and scaling in
    :mod:`toolkit.envs.observation` (the previous action is left to the learner). The
    ``task`` input is the fixed Eq. 23 split, or, given an ``allocator``
    (:class:`toolkit.allocation.Allocator`), the flags it sets as for a policy flown with it
    (:mod:`toolkit.envs.allocated`; they shape r_priority too). An agent
    lost on a step receives its final observation on that step. ``state()`` returns the
    global state (``state_space``) for centralised mixers.

Action
    ``Discrete(9)`` per agent (paper Fig. 7): 0 hold, 1..8 = E, NE, N, NW, W, SW, S, SE at
    cruise speed and cruise altitude (:mod:`toolkit.envs.actions`). With the scenario's
    ``env.actions: continuous``, ``Box(-1, 1, (4,))`` per agent instead: ``(vx, vy,
    altitude, yaw rate)`` mapped to the same velocity-and-altitude set-points
    (:func:`toolkit.envs.actions.continuous_commands`; zeros are the hold). A live agent
    missing from the action dict holds.

Reward
    Per agent, paper Eqs. 26-32 (:mod:`toolkit.envs.reward`); ``infos[agent]`` holds every
    unweighted term as ``r_<term>`` plus ``reward`` (the weighted sum) and
    ``team_reward`` (sum over all UAVs alive at the start of the step).

Episode end (decided by :mod:`toolkit.rules`, as for the harness)
    * A UAV is *lost* when the simulation marks it no longer alive: it crashed (into an
      obstacle or a teammate, unless ``env.lose_on_collision`` is false) or left the
      arena. The lost agent gets ``terminated = True`` on that step and leaves
      ``agents``; the others fly on.
    * With ``keep_lost=True`` a lost agent stays in ``agents`` ("black death", for trainers
      that need a fixed set of agents, such as SuperSuit's vector envs): on the step it is
      lost it gets its final observation and reward with ``terminated`` and ``truncated``
      False (unless the episode ends); afterwards a zero observation, reward 0, infos with
      every term zero, ``alive`` False and the team's ``team_reward``; its actions are
      ignored, and it ends with the others, terminated or truncated as they are.
    * The episode *terminates* for every remaining agent when every target has been
      detected, when no UAV is left, or, with ``env.end_on_loss``, on the step any UAV
      is lost.
    * Otherwise it is *truncated* for every remaining agent after ``timing.max_steps``
      decision steps (``max_cycles``, when given, replaces the scenario's value).

Infos
    ``alive`` (bool): whether the UAV still flies after the step. ``reset`` gives every
    agent the keys a step gives (every term zero, ``alive`` True).

Rendering
    ``rgb_array`` returns the top-down image; ``human`` draws it in a matplotlib window and
    returns None.

Rendering rate
    ``metadata["render_fps"]`` is the decision rate, 1 / ``timing.decision_dt``.

Copies
    A deep copy or a pickle of a mid-episode env continues that episode: it is rebuilt from
    the constructor arguments (collision objects cannot be pickled), reset with the
    episode's seed and stepped through the actions taken since, which reproduces the
    simulation, every random stream, the allocator's state and the seed stream bit for bit
    on the same machine (one seed fixes an episode); copying costs the steps flown so far.
    A copy of an env never reset is a fresh env.

AEC form
    ``env()`` / ``raw_env()`` default to ``keep_lost=True``: trainers of AEC envs assume a
    fixed agent set (TorchRL's ``PettingZooWrapper(parallel=False)`` observes and reads the
    reward of every possible agent at every turn, while PettingZoo's AEC contract drops a
    finished agent from those dicts), and black death is the form they can step. The
    parallel env keeps ``keep_lost=False``: an agent leaves ``agents`` when lost, as
    PettingZoo's parallel API has it, and no learner mistakes its zeros for flight
    (SuperSuit's vector envs, which need a fixed set, ask for ``keep_lost=True``). A finished
    agent's turn takes ``None`` or any action (it is ignored), so trainers that pass every
    agent an action step through the episode's end; PettingZoo's own ``parallel_to_aec``
    accepts only ``None``.

Seeding
    ``reset(seed=s)`` runs the episode with seed ``s`` and reseeds the env's seed stream
    with ``s``; a later ``reset()`` without a seed draws the next episode seed from that
    stream (:func:`next_seed`). The constructor's ``seed`` seeds the stream for a first
    ``reset()`` without one.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv
from pettingzoo.utils import wrappers
from pettingzoo.utils.conversions import parallel_to_aec_wrapper

from toolkit.allocation import Allocator
from toolkit.envs.actions import (
    CONTINUOUS_DIM,
    HOLD,
    ContinuousScale,
    action_commands,
    action_space,
    continuous_commands,
)
from toolkit.envs.allocated import CopyTasks
from toolkit.envs.observation import ObservationBuilder
from toolkit.envs.reward import TERMS, RewardContext, compute_rewards, snapshot
from toolkit.errors import ConfigError
from toolkit.inform import batch_reports, make_batch_percept
from toolkit.resources import shipped_path
from toolkit.rules import EpisodeRules
from toolkit.scenario import Scenario, load_scenario
from toolkit.sim.simulation import BatchSimulation

PAPER_SCENARIO = shipped_path("scenarios/paper.yaml")
"""The default scenario: the paper's experiment."""
SEED_BOUND = 2**31 - 1
"""Episode seeds drawn from a seed stream lie in ``[0, SEED_BOUND)``."""


def next_seed(rng: np.random.Generator) -> int:
    """Draw the next episode seed from a seed stream."""
    return int(rng.integers(0, SEED_BOUND))


def as_scenario(scenario: str | Path | Scenario) -> Scenario:
    """Accept a scenario object or a path to a scenario file."""
    if isinstance(scenario, Scenario):
        return scenario
    return load_scenario(scenario)


def agent_names(n: int) -> list[str]:
    """The agent ids ``uav_0 … uav_{n-1}``."""
    return [f"uav_{i}" for i in range(n)]


class ReconParallelEnv(ParallelEnv):
    """The recon_v0 parallel environment (see the module docstring for the full contract)."""

    metadata = {"name": "recon_v0", "render_modes": ["human", "rgb_array"],
                "is_parallelizable": True, "render_fps": 10}
    """``render_fps``: the paper scenario's decision rate; each env sets its scenario's."""

    def __init__(
        self,
        scenario: str | Path | Scenario = PAPER_SCENARIO,
        seed: int | None = None,
        render_mode: str | None = None,
        max_cycles: int | None = None,
        keep_lost: bool = False,
        allocator: Allocator | None = None,
    ) -> None:
        self._init_kwargs = {"scenario": scenario, "seed": seed, "render_mode": render_mode,
                             "max_cycles": max_cycles, "keep_lost": keep_lost,
                             "allocator": allocator}
        if not isinstance(keep_lost, bool):
            raise ConfigError("recon_v0", "keep_lost", f"must be true or false, got {keep_lost!r}")
        self.keep_lost = keep_lost
        self.scenario = with_max_steps(as_scenario(scenario), max_cycles)
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ConfigError("recon_v0", "render_mode",
                              f"unknown mode {render_mode!r}; known: human, rgb_array or None")
        self.render_mode = render_mode
        self._figure: Any = None
        sc = self.scenario
        self.metadata = {**type(self).metadata,
                         "render_fps": round(1.0 / float(sc.timing.decision_dt), 6)}
        self.sim = BatchSimulation(sc, [0 if seed is None else int(seed)])
        self.builder = ObservationBuilder(sc)
        self.rules = EpisodeRules.of(sc)
        self._reports = batch_reports(self.sim)
        self.reward_ctx = RewardContext.from_scenario(sc, task=self.builder.task)
        self._fixed_ctx = self.reward_ctx
        self.allocation = None if allocator is None else CopyTasks(
            allocator, self.builder.task, 1, sc.n_targets)
        """The allocated task flags (``allocation.flags`` (1, N)); None without allocator."""
        self.possible_agents = agent_names(sc.n_uavs)
        self.agents: list[str] = []
        self._index = {a: i for i, a in enumerate(self.possible_agents)}
        clip = np.float32(sc.env.obs_clip)
        obs_space = spaces.Box(-clip, clip, shape=(self.builder.obs_dim,), dtype=np.float32)
        self.observation_spaces = {a: obs_space for a in self.possible_agents}
        self.action_spaces = {a: action_space(sc) for a in self.possible_agents}
        self.continuous = sc.env.actions == "continuous"
        self._scale = ContinuousScale.of(sc.uavs, sc.env, sc.timing.decision_dt,
                                         self.sim.gains.att_kp_yaw)
        self._heading = np.zeros((1, sc.n_uavs))
        self.state_space = spaces.Box(-clip, clip, shape=(self.builder.state_dim,),
                                      dtype=np.float32)
        self._seed_rng = np.random.default_rng(seed)
        self._actions = (np.zeros((sc.n_uavs, CONTINUOUS_DIM)) if self.continuous
                         else np.zeros(sc.n_uavs, dtype=np.int64))
        self.episode_seed: int | None = None
        self._flown: list[np.ndarray] = []
        """The action vectors of every step since the last reset (what a copy replays)."""

    def __reduce__(self) -> tuple[Any, tuple[Any, ...]]:
        """Pickle (and deep-copy) by the constructor arguments, the episode's seed, the actions
        flown since its reset and the seed stream: the copy continues the episode."""
        return (_rebuild, (dict(self._init_kwargs), self.episode_seed,
                           [a.copy() for a in self._flown],
                           self._seed_rng.bit_generator.state))

    @property
    def max_cycles(self) -> int:
        """Decision steps after which an episode is truncated (settable, as PettingZoo's
        ``parallel_api_test`` sets it; takes effect from the next step)."""
        return int(self.scenario.timing.max_steps)

    @max_cycles.setter
    def max_cycles(self, value: int) -> None:
        self.scenario = with_max_steps(self.scenario, value)
        self.builder.max_steps = self.max_cycles  # the observation's time fraction
        self.rules = EpisodeRules.of(self.scenario)
        self._init_kwargs["max_cycles"] = self.max_cycles

    # ------------------------------------------------------------------ spaces
    def observation_space(self, agent: str) -> spaces.Box:
        """The (cached) observation space of ``agent``."""
        return self.observation_spaces[agent]

    def action_space(self, agent: str) -> spaces.Space:
        """The (cached) action space of ``agent``."""
        return self.action_spaces[agent]

    # ------------------------------------------------------------------ episode
    def reset(
        self, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[dict[str, np.ndarray], dict[str, dict[str, Any]]]:
        """Start an episode; returns observations and (zero) infos of every agent."""
        if seed is not None:
            self._seed_rng = np.random.default_rng(seed)
            self.episode_seed = int(seed)
        else:
            self.episode_seed = next_seed(self._seed_rng)
        self.sim.reset([self.episode_seed])
        self._flown = []
        if self.allocation is not None:
            self.allocation.begin(self.sim, [0], [self.episode_seed])
            self.reward_ctx = self._fixed_ctx.with_task(self.allocation.flags)
        self.agents = list(self.possible_agents)
        self._reports = batch_reports(self.sim)
        percept = make_batch_percept(self.sim)
        self._heading = percept.euler[..., 2].copy()
        obs = self.builder.observe(percept, self._reports, task=self._task())[0]
        return ({a: obs[i] for i, a in enumerate(self.agents)},
                {a: blank_info(alive=True) for a in self.agents})

    def step(self, actions: dict[str, int]) -> tuple[
        dict[str, np.ndarray], dict[str, float], dict[str, bool], dict[str, bool],
        dict[str, dict[str, Any]],
    ]:
        """Fly one decision period; returns the PettingZoo parallel step tuple."""
        if not self.agents:
            raise RuntimeError("step() called on a finished episode; call reset() first")
        sc = self.scenario
        acts = self._actions
        acts[:] = HOLD
        for agent, a in actions.items():
            if agent in self._index:
                acts[self._index[agent]] = np.asarray(a, np.float64) if self.continuous \
                    else int(a)
        self._flown.append(acts.copy())
        prev = snapshot(self.sim)
        if self.continuous:
            fly = np.where(prev.alive[0][:, None], acts, 0.0)
            self.sim.step(continuous_commands(fly[None], self._heading, self._scale))
        else:
            self.sim.step(action_commands(acts[None], sc.uavs.cruise_speed,
                                          sc.uavs.cruise_altitude))
        rewards, terms = compute_rewards(self.sim, prev, ctx=self.reward_ctx)
        percept = make_batch_percept(self.sim)
        self._heading = percept.euler[..., 2].copy()
        if self.allocation is not None and self.allocation.update(self.sim, percept, [True]):
            self.reward_ctx = self._fixed_ctx.with_task(self.allocation.flags)
        obs = self.builder.observe(percept, self._reports, rows=prev.alive,
                                   task=self._task())[0]  # final obs
        alive = percept.alive[0]
        lost = prev.alive[0] & ~alive
        end = bool(self.rules.terminated(percept.detected[0], alive))
        trunc = bool(self.rules.truncated(end, self.sim.step_count))
        team = float(rewards[0].sum())
        leave = lost & ~self.keep_lost  # an agent kept after its loss ends with the others
        out_obs, out_rew, out_term, out_trunc, out_info = {}, {}, {}, {}, {}
        for agent in self.agents:
            i = self._index[agent]
            out_obs[agent] = obs[i]  # zeros for an agent kept after an earlier loss
            out_rew[agent] = float(rewards[0, i])
            out_term[agent] = bool(end or leave[i])
            out_trunc[agent] = bool(trunc and not leave[i])
            if prev.alive[0, i]:
                info = {f"r_{k}": float(terms[k][0, i]) for k in TERMS}
                info["reward"] = out_rew[agent]
                info["team_reward"] = team
                info["alive"] = bool(alive[i])
            else:
                info = blank_info(alive=False) | {"team_reward": team}
            out_info[agent] = info
        self.agents = [a for a in self.agents if not (out_term[a] or out_trunc[a])]
        return out_obs, out_rew, out_term, out_trunc, out_info

    def _task(self) -> np.ndarray | None:
        """The allocated task flags (1, N), or None for the fixed split."""
        return None if self.allocation is None else self.allocation.flags

    def state(self) -> np.ndarray:
        """The global state vector (``state_space``)."""
        return self.builder.state(self.sim, task=self._task())[0]

    def render(self) -> np.ndarray | None:
        """Top-down RGB image (``rgb_array`` mode) of coverage, obstacles, targets, UAVs;
        in ``human`` mode the same image drawn in a matplotlib window (returns None)."""
        if self.render_mode is None:
            return None
        from toolkit.envs.render import top_down

        image = top_down(self.sim, 0)
        if self.render_mode == "rgb_array":
            return image
        import matplotlib.pyplot as plt

        if self._figure is None:
            self._figure, ax = plt.subplots(num="recon_v0")
            ax.set_axis_off()
            self._image = ax.imshow(image)
        else:
            self._image.set_data(image)
        self._figure.canvas.draw_idle()
        self._figure.canvas.flush_events()
        return None

    def close(self) -> None:
        """Close the ``human`` window, if one is open."""
        if self._figure is not None:
            import matplotlib.pyplot as plt

            plt.close(self._figure)
            self._figure = None


def blank_info(alive: bool) -> dict[str, Any]:
    """The infos of an agent that did not fly the step: every term zero."""
    return {f"r_{k}": 0.0 for k in TERMS} | {"reward": 0.0, "team_reward": 0.0,
                                            "alive": alive}


def with_max_steps(scenario: Scenario, max_steps: int | None) -> Scenario:
    """``scenario`` with ``timing.max_steps`` replaced (unchanged for None)."""
    if max_steps is None:
        return scenario
    if isinstance(max_steps, bool) or not isinstance(max_steps, int | np.integer) or max_steps < 1:
        raise ConfigError("recon_v0", "max_cycles",
                          f"must be a positive integer, got {max_steps!r}")
    timing = scenario.timing.model_copy(update={"max_steps": int(max_steps)})
    return scenario.model_copy(update={"timing": timing})


def _rebuild(kwargs: dict[str, Any], episode_seed: int | None = None,
             flown: list[np.ndarray] | None = None,
             seed_stream: dict[str, Any] | None = None) -> ReconParallelEnv:
    """The env from constructor arguments, replayed to where the copied one was (the target
    of pickling): reset with ``episode_seed``, stepped through ``flown``."""
    env = ReconParallelEnv(**kwargs)
    if episode_seed is None:
        return env
    env.reset(seed=episode_seed)
    for acts in flown or []:
        env.step({a: acts[i] for i, a in enumerate(env.possible_agents)})
    if seed_stream is not None:
        env._seed_rng.bit_generator.state = seed_stream
    return env


def parallel_env(
    scenario: str | Path | Scenario = PAPER_SCENARIO,
    seed: int | None = None,
    render_mode: str | None = None,
    max_cycles: int | None = None,
    keep_lost: bool = False,
    allocator: Allocator | None = None,
) -> ReconParallelEnv:
    """The recon_v0 parallel environment (``allocator``: see the module docstring)."""
    return ReconParallelEnv(scenario=scenario, seed=seed, render_mode=render_mode,
                            max_cycles=max_cycles, keep_lost=keep_lost, allocator=allocator)


class ReconAECEnv(parallel_to_aec_wrapper):
    """recon_v0's AEC form: PettingZoo's ``parallel_to_aec``, except that a finished agent's
    turn takes any action (ignored, as ``None`` is)."""

    def step(self, action: Any) -> None:
        """Take the current agent's action; a terminated or truncated agent's is dropped."""
        agent = self.agent_selection
        if self.terminations.get(agent, False) or self.truncations.get(agent, False):
            action = None
        super().step(action)


def raw_env(**kwargs: Any) -> Any:
    """The recon_v0 AEC environment without wrappers (:class:`ReconAECEnv`); ``keep_lost``
    defaults to True here (see "AEC form" in the module docstring)."""
    kwargs.setdefault("keep_lost", True)
    return ReconAECEnv(parallel_env(**kwargs))


def env(**kwargs: Any) -> Any:
    """The recon_v0 AEC environment with PettingZoo's standard wrappers."""
    e = raw_env(**kwargs)
    e = wrappers.AssertOutOfBoundsWrapper(e)
    return wrappers.OrderEnforcingWrapper(e)
