"""One per-copy collector, for training and for greedy evaluation, on B episode copies.

Every copy plays one episode at a time; a step acts for all copies at once and records
the step of each copy that is in an episode (its observations, state, alive flags, the
available actions where the env masks some, its action and whatever the learner's ``act``
returned for the update). An episode is *done* on the step the env terminates or
truncates it, or after ``max_steps`` steps. What happens then is the restart policy
(``vector_reset``):

* ``lockstep``: the copy waits until every copy of its round is done; the round's episodes
  are then *committed* together and the next round starts all copies with one ``reset``.
* ``auto``: the episode is committed at once and the copy starts the next episode (if
  more are wanted) with ``reset_copies``.

A call plays the episodes numbered ``first … first + count − 1`` (lock-step: whole rounds)
and ends when every copy has drained, so that a checkpoint never needs the simulation's
mid-episode state and a resumed run repeats the uninterrupted one. Episode ``e`` always
has the environment seed that lock-step training gives it (copy ``e % B`` of the round
starting at ``e − e % B``), so both policies play the same episodes, in another order. On
an environment whose episodes all last the same number of steps the two policies train
bit for bit alike.

Training (:func:`train_episodes`): before every act the learner gets the run's counters;
after every step the run counts the environment steps of the copies that were in an
episode and the learner's due ``update`` runs, its losses going to every episode not yet
committed. A committed episode enters the learner (``observe``, then ``update`` with
``stored``), writes its curve row and advances the episode counter, in (step, copy index)
order. A call may also stop starting episodes once the run has done ``stop_steps``
environment steps (a step-counted evaluation or checkpoint is due), draining the copies
in flight. The episodes the learner gets follow the run's ``time_limit``: an episode cut
by its step limit keeps its last step non-terminal (``bootstrap``), or has it terminal
(``terminal``), or terminal with reward 0 (``terminal_zero``, EPyMARL's); the curve rows
count the real rewards.

Evaluation (:func:`evaluate`) plays the ``eval_episodes`` episodes of the run's evaluation
seeds with the learner's deterministic policy; it touches neither the learner, the curve
nor the training RNG.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np
import torch

from toolkit.learn.adapters import BatchEnv, StepResult
from toolkit.learn.protocol import Acted, ActingPolicy, Episodes, Learner
from toolkit.learn.schedule import episode_seed, eval_env_seed, eval_seed, train_env_seed
from toolkit.learn.spec import EnvSpec

#: The restart policies of ``LearnerConfig.vector_reset``.
RESTARTS = ("auto", "lockstep")


class Run(Protocol):
    """What the collector uses of :class:`toolkit.learn.train.Trainer`."""

    env: BatchEnv
    spec: EnvSpec
    learner: Learner
    seed: int
    restart: str
    episodes: int
    env_steps: int
    time_limit: str

    def team_reward(self, rewards: np.ndarray) -> np.ndarray:
        """Team reward (B,) from per-agent rewards (B, N)."""
        ...


@dataclass(frozen=True)
class Plan:
    """Which episodes a call plays and with which environment seeds."""

    first: int
    """Number of the first episode."""
    count: int
    """Episodes to play (lock-step rounds it up to whole rounds)."""
    round_seed: Callable[[int], int]
    """Seed of ``reset`` for the round (or auto-reset wave) whose first episode is ``e``."""
    env_seed: Callable[[int], int]
    """Seed of episode ``e`` alone (``reset_copies``)."""


class _Copies:
    """Per-copy buffers of the episodes in flight: their steps (training) and statistics."""

    def __init__(self, b: int, spec: EnvSpec, keep_steps: bool) -> None:
        n, t_max = spec.n_agents, spec.max_steps
        self.spec = spec
        self.keep_steps = keep_steps
        self.t = np.zeros(b, np.int64)
        self.ret = np.zeros(b)
        self.last = np.zeros(b)  # the team reward of each copy's latest step
        self.won = np.full(b, math.nan)
        self.alive_count = np.full(b, float(n))
        self.alive_start = np.full(b, float(n))  # a family's padded agents are never alive
        self.coverage = np.full(b, math.nan)
        self.detected = np.full(b, math.nan)
        self.terms = {name: np.zeros(b) for name in spec.reward_terms}
        self.cut = np.zeros(b, np.bool_)  # the episode ended by its step limit
        self.losses: list[list[float]] = [[] for _ in range(b)]
        self.extras: dict[str, np.ndarray] = {}
        if keep_steps:
            self.obs = np.zeros((b, t_max + 1, n, spec.obs_dim), np.float32)
            self.state = np.zeros((b, t_max + 1, spec.state_dim), np.float32)
            self.alive = np.zeros((b, t_max + 1, n), np.bool_)
            self.act = (np.zeros((b, t_max, n, spec.action_dim), np.float32)
                        if spec.continuous else np.zeros((b, t_max, n), np.int64))
            self.rew = np.zeros((b, t_max), np.float32)
            self.term = np.zeros((b, t_max), np.bool_)
            self.avail = (np.zeros((b, t_max + 1, n, spec.n_actions), np.bool_)
                          if spec.masked else None)

    def _stepped(self) -> list[np.ndarray]:
        arrays = [self.obs, self.state, self.alive, self.act, self.rew, self.term,
                  *self.extras.values()]
        return arrays + ([self.avail] if self.avail is not None else [])

    def begin(self, rows: np.ndarray, obs: np.ndarray, state: np.ndarray, alive: np.ndarray,
              avail: np.ndarray | None) -> None:
        """Start fresh episodes in copies ``rows`` from their first observations."""
        self.t[rows] = 0
        self.ret[rows] = 0.0
        self.last[rows] = 0.0
        self.won[rows] = math.nan
        self.alive_start[rows] = alive[rows].sum(axis=1)
        self.alive_count[rows] = self.alive_start[rows]
        self.coverage[rows] = math.nan
        self.detected[rows] = math.nan
        self.cut[rows] = False
        for arr in self.terms.values():
            arr[rows] = 0.0
        for c in rows.tolist():
            self.losses[c] = []
        if not self.keep_steps:
            return
        for arr in self._stepped():
            arr[rows] = 0
        self.obs[rows, 0], self.state[rows, 0], self.alive[rows, 0] = (
            obs[rows], state[rows], alive[rows])
        if self.avail is not None and avail is not None:
            self.avail[rows, 0] = avail[rows]

    def record(self, a: np.ndarray, acted: Acted, team: np.ndarray, res: StepResult,
               avail: np.ndarray | None) -> None:
        """Store the step of the copies ``a`` (bool) that are in an episode."""
        if self.keep_steps and self.avail is None and not self.terms and a.all():
            t0 = int(self.t[0])
            if (self.t == t0).all():
                self._record_all(t0, acted, team, res)
                return
        rows = np.flatnonzero(a)
        t = self.t[rows]
        self.ret[rows] += team[rows]
        self.last[rows] = team[rows]
        if res.success is not None:
            self.won[rows] = res.success[rows]
        self.alive_count[rows] = res.alive[rows].sum(axis=1)
        if res.coverage is not None:
            self.coverage[rows] = res.coverage[rows]
        if res.targets_detected is not None:
            self.detected[rows] = res.targets_detected[rows]
        for name, arr in self.terms.items():
            arr[rows] += res.terms[name][rows]
        if self.keep_steps:
            self.act[rows, t], self.rew[rows, t], self.term[rows, t] = (
                acted.actions[rows], team[rows], res.terminated[rows])
            self.obs[rows, t + 1], self.state[rows, t + 1], self.alive[rows, t + 1] = (
                res.obs[rows], res.state[rows], res.alive[rows])
            if self.avail is not None and avail is not None:
                self.avail[rows, t + 1] = avail[rows]
            for name, value in acted.extras.items():
                value = np.asarray(value)
                if name not in self.extras:
                    self.extras[name] = np.zeros(
                        (len(self.t), self.spec.max_steps, *value.shape[1:]), value.dtype)
                self.extras[name][rows, t] = value[rows]
        self.t[rows] += 1

    def _record_all(self, t0: int, acted: Acted, team: np.ndarray, res: StepResult) -> None:
        """:meth:`record` when every copy is in an episode at step ``t0`` (an unmasked env
        without reward terms): the same writes as whole slices."""
        self.ret += team
        self.last[:] = team
        if res.success is not None:
            self.won[:] = res.success
        self.alive_count[:] = res.alive.sum(axis=1)
        if res.coverage is not None:
            self.coverage[:] = res.coverage
        if res.targets_detected is not None:
            self.detected[:] = res.targets_detected
        self.act[:, t0], self.rew[:, t0], self.term[:, t0] = (
            acted.actions, team, res.terminated)
        self.obs[:, t0 + 1], self.state[:, t0 + 1], self.alive[:, t0 + 1] = (
            res.obs, res.state, res.alive)
        for name, value in acted.extras.items():
            value = np.asarray(value)
            if name not in self.extras:
                self.extras[name] = np.zeros(
                    (len(self.t), self.spec.max_steps, *value.shape[1:]), value.dtype)
            self.extras[name][:, t0] = value
        self.t += 1

    def episodes(self, rows: np.ndarray, time_limit: str = "bootstrap") -> Episodes:
        """The recorded episodes of copies ``rows``, in that order, an episode cut by its
        step limit told to the learner as ``time_limit`` says (module doc)."""
        reward, term = self.rew[rows], self.term[rows]
        cut = np.flatnonzero(self.cut[rows])
        if time_limit != "bootstrap" and len(cut):
            last = self.t[rows][cut] - 1
            term = term.copy()
            term[cut, last] = True
            if time_limit == "terminal_zero":
                reward = reward.copy()
                reward[cut, last] = 0.0
        return Episodes(
            obs=self.obs[rows], state=self.state[rows], alive=self.alive[rows],
            actions=self.act[rows], reward=reward, terminated=term,
            length=self.t[rows].copy(),
            avail=self.avail[rows] if self.avail is not None else None,
            extras={name: arr[rows] for name, arr in self.extras.items()},
        )


class _Actor(Protocol):
    """What ``play`` acts with: a :class:`Learner` (its exploring ``act``) or a policy
    through :class:`_PolicyActor`."""

    def initial_hidden(self, batch: int) -> Any: ...

    def act(self, obs: np.ndarray, last_action: np.ndarray, hidden: Any,
            avail: np.ndarray | None) -> Acted: ...


class _Sink(Protocol):
    keep_steps: bool

    def before_act(self) -> None: ...

    def stepped(self, active: np.ndarray, in_flight: np.ndarray, copies: _Copies) -> None: ...

    def commit(self, rows: np.ndarray, episode: np.ndarray, copies: _Copies) -> None: ...

    def more(self) -> bool: ...


def no_action(spec: EnvSpec, b: int) -> np.ndarray:
    """The "previous action" of a first step: −1 (discrete, (B, N)) or zeros (continuous,
    (B, N, K))."""
    if spec.continuous:
        return np.zeros((b, spec.n_agents, spec.action_dim), np.float32)
    return np.full((b, spec.n_agents), -1, np.int64)


def _zero_rows(hidden: Any, rows: np.ndarray) -> Any:
    """``hidden`` with the recurrent state of copies ``rows`` cleared (a new tensor)."""
    if not isinstance(hidden, torch.Tensor):
        return hidden
    hidden = hidden.clone()
    hidden[torch.from_numpy(rows)] = 0.0
    return hidden


def play(env: BatchEnv, spec: EnvSpec, restart: str, plan: Plan, actor: _Actor,
         team_reward: Callable[[np.ndarray], np.ndarray], sink: _Sink) -> None:
    """The collection loop (module doc): play ``plan``'s episodes with ``actor`` under the
    ``restart`` policy, telling ``sink`` of every step and every committed episode."""
    if restart not in RESTARTS:
        raise ValueError(f"unknown restart policy {restart!r}")
    b = env.num_envs
    lock = restart == "lockstep"
    end = plan.first + (b * math.ceil(plan.count / b) if lock else plan.count)
    copies = _Copies(b, spec, sink.keep_steps)
    episode = np.full(b, -1, np.int64)
    active = np.zeros(b, np.bool_)
    waiting = np.zeros(b, np.bool_)
    nxt = plan.first

    def mask() -> np.ndarray | None:
        return env.action_mask() if spec.masked else None  # type: ignore[attr-defined]

    def start(rows: np.ndarray, obs: np.ndarray, state: np.ndarray, alive: np.ndarray,
              avail: np.ndarray | None) -> None:
        nonlocal nxt
        copies.begin(rows, obs, state, alive, avail)
        episode[rows] = np.arange(nxt, nxt + len(rows))
        nxt += len(rows)
        active[rows] = True

    first = min(b, end - nxt)
    if lock:
        obs, state, alive = env.reset(plan.round_seed(nxt))
    else:
        env.reset(plan.round_seed(nxt))
        obs, state, alive = env.reset_copies(np.arange(b) < first,
                                             [plan.env_seed(nxt + k) for k in range(first)])
    obs = np.array(obs)
    avail = mask()
    start(np.arange(first), obs, state, alive, avail)
    last_action = no_action(spec, b)
    hidden = actor.initial_hidden(b)
    while active.any():
        sink.before_act()
        acted = actor.act(obs, last_action, hidden, avail)
        res = env.step(acted.actions)
        avail = mask()
        copies.record(active, acted, team_reward(res.rewards), res, avail)
        done = active & (res.terminated | res.truncated | (copies.t >= spec.max_steps))
        ended = bool(done.any())
        if ended:  # cut by the limit: done without terminating
            copies.cut |= done & ~res.terminated
        sink.stepped(active, active | waiting, copies)
        obs, last_action, hidden = res.obs, acted.actions, acted.hidden
        if not ended and not waiting.any():
            continue
        active &= ~done
        waiting |= done
        if not lock or not active.any():
            sink.commit(np.flatnonzero(waiting), episode, copies)
            waiting[:] = False
        if lock:
            if active.any() or nxt >= end or not sink.more():
                continue
            obs, state, alive = env.reset(plan.round_seed(nxt))
            obs = np.array(obs)
            avail = mask()
            start(np.arange(b), obs, state, alive, avail)
            last_action = no_action(spec, b)
            hidden = actor.initial_hidden(b)
            continue
        go = np.flatnonzero(done)[: max(0, end - nxt) if sink.more() else 0]
        if not len(go):
            continue
        new_obs, new_state, new_alive = env.reset_copies(
            np.isin(np.arange(b), go), [plan.env_seed(nxt + k) for k in range(len(go))])
        obs = np.array(obs)  # a copy: the env's own array stays as it gave it
        obs[go] = new_obs[go]
        avail = mask()
        start(go, new_obs, new_state, new_alive, avail)
        last_action = last_action.copy()
        last_action[go] = no_action(spec, len(go))
        hidden = _zero_rows(hidden, go)


class _PolicyActor:
    """A deterministic policy's ``act``, returning :class:`Acted` as a learner's does."""

    def __init__(self, policy: ActingPolicy) -> None:
        self.policy = policy

    def initial_hidden(self, batch: int) -> Any:
        return self.policy.initial_hidden(batch)

    def act(self, obs: np.ndarray, last_action: np.ndarray, hidden: Any,
            avail: np.ndarray | None) -> Acted:
        actions, hidden = self.policy.act(obs, last_action, hidden, avail)
        return Acted(np.asarray(actions), hidden)


class _TrainSink:
    """Counts steps, runs the learner's updates and turns committed episodes into
    experience and curve rows."""

    keep_steps = True

    def __init__(self, run: Run, stop_steps: int | None = None) -> None:
        self.run = run
        self.stop_steps = stop_steps
        self.rows: list[dict[str, float]] = []

    def more(self) -> bool:
        return self.stop_steps is None or self.run.env_steps < self.stop_steps

    def before_act(self) -> None:
        self.run.learner.set_progress(self.run.env_steps, self.run.episodes)

    def stepped(self, active: np.ndarray, in_flight: np.ndarray, copies: _Copies) -> None:
        run = self.run
        run.env_steps += int(active.sum())
        losses = run.learner.update(run.env_steps, stored=False)
        if losses:
            for c in np.flatnonzero(in_flight).tolist():
                copies.losses[c].extend(losses)

    def commit(self, rows: np.ndarray, episode: np.ndarray, copies: _Copies) -> None:
        run = self.run
        run.learner.observe(copies.episodes(rows, run.time_limit))
        losses = run.learner.update(run.env_steps, stored=True)
        values = run.learner.curve_values(run.env_steps, run.episodes)
        for c in rows.tolist():
            copies.losses[c].extend(losses)
            run.episodes += 1
            row = {"episode": run.episodes,
                   "team_return": float(copies.rew[c, : copies.t[c]].sum()),
                   "coverage": copies.coverage[c], "targets_detected": copies.detected[c],
                   "epsilon": values.get("epsilon", math.nan), "lr": values.get("lr", math.nan),
                   "loss": float(np.mean(copies.losses[c])) if copies.losses[c] else math.nan}
            row.update({name: float(arr[c]) for name, arr in copies.terms.items()})
            self.rows.append(row)


class _EvalSink:
    """Keeps each evaluation episode's outcome by its number."""

    keep_steps = False

    def __init__(self, count: int, n_agents: int) -> None:
        self.n = n_agents
        self.out = {key: [math.nan] * count
                    for key in ("return", "return_but_last", "steps", "detected", "coverage",
                                "success", "lost")}

    def before_act(self) -> None:
        pass

    def more(self) -> bool:
        return True

    def stepped(self, active: np.ndarray, in_flight: np.ndarray, copies: _Copies) -> None:
        pass

    def commit(self, rows: np.ndarray, episode: np.ndarray, copies: _Copies) -> None:
        out = self.out
        for c in rows.tolist():
            e = int(episode[c])
            if e >= len(out["return"]):
                continue  # a lock-step round's copies beyond the episodes asked for
            won = copies.won[c]
            out["return"][e], out["success"][e] = copies.ret[c], won
            # EPyMARL's accounting: the return without the episode's last step
            out["return_but_last"][e] = copies.ret[c] - copies.last[c]
            out["steps"][e] = float(copies.t[c])
            out["detected"][e], out["coverage"][e] = copies.detected[c], copies.coverage[c]
            # only an env that defines success keeps lost agents apart from finished ones
            # (a PettingZoo env drops both), so only there is a fall in alive a loss count
            out["lost"][e] = (math.nan if math.isnan(won)
                              else copies.alive_start[c] - copies.alive_count[c])


def train_episodes(run: Run, target: int, stop_steps: int | None = None
                   ) -> list[dict[str, float]]:
    """Play training episodes ``run.episodes … target − 1`` (lock-step: whole rounds),
    learning on the learner's schedule, none started once ``stop_steps`` env steps are done;
    the curve rows in the order they were committed."""
    b = run.env.num_envs
    plan = Plan(run.episodes, target - run.episodes,
                round_seed=lambda e: episode_seed(run.seed, e),
                env_seed=lambda e: train_env_seed(run.seed, e, b))
    sink = _TrainSink(run, stop_steps)
    play(run.env, run.spec, run.restart, plan, run.learner, run.team_reward, sink)
    return sink.rows


def evaluate(run: Run, episodes: int, policy: ActingPolicy | None = None,
             env: BatchEnv | None = None) -> dict[str, list[float]]:
    """Play evaluation episodes ``0 … episodes − 1`` of the run's evaluation seeds with
    ``policy`` (default: the learner's) on ``env`` (default: the run's own; a run over a
    family evaluates on its validation worlds); per-episode return (also without its last
    step, as EPyMARL counts), steps, targets detected, coverage, success and agents lost
    (NaN where the env has no such notion), by episode number."""
    env = run.env if env is None else env
    b = env.num_envs
    plan = Plan(0, episodes, round_seed=lambda e: eval_seed(run.seed, e // b),
                env_seed=lambda e: eval_env_seed(run.seed, e, b))
    sink = _EvalSink(episodes, run.spec.n_agents)
    actor = _PolicyActor(policy if policy is not None else run.learner.policy())
    play(env, run.spec, run.restart, plan, actor, run.team_reward, sink)
    return sink.out
