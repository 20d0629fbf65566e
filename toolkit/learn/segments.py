"""Per-copy auto-reset collection (``vector_reset: auto``): a copy that finishes starts the
next episode at once, and the run stays a pure function of its seed.

A *segment* runs from one checkpoint or greedy evaluation due point to the next (or to the
requested episode count): it starts exactly that many episodes, each copy taking the next
one as soon as its own ends, and ends when they have all finished (the copies drain, so a
checkpoint never needs the simulation's mid-episode state and a resumed run repeats the
uninterrupted one). Episodes are numbered in the order they start, ties broken by copy
index, and episode ``e`` always has the environment seed that lock-step training gives it
(:func:`toolkit.learn.schedule.train_env_seed`), so both modes train on the same episodes,
in another order.
An episode *counts* on the step it ends, in (step, copy index) order: its curve row is
written, it enters the replay after that step's learning phase, and the episode counter
(and with it the learning-rate decay) advances. On an environment whose episodes all last
the same number of steps, auto-reset training equals lock-step training bit for bit.

Greedy evaluations play the same ``eval_episodes`` episodes (seeds) as in lock-step, copies
taking the next one as they finish, so a network scores the same in either mode.
"""

from __future__ import annotations

import math
from typing import Protocol

import numpy as np
import torch

from toolkit.learn.adapters import BatchEnv, StepResult
from toolkit.learn.buffer import EpisodeReplay
from toolkit.learn.config import LearnerConfig
from toolkit.learn.learner import EnvSpec, ValueDecompositionLearner
from toolkit.learn.schedule import (
    episode_seed,
    epsilon_at,
    eval_env_seed,
    eval_seed,
    lr_at,
    train_env_seed,
)


class Collector(Protocol):
    """What the collection loops use of :class:`toolkit.learn.train.Trainer`."""

    cfg: LearnerConfig
    spec: EnvSpec
    env: BatchEnv
    learner: ValueDecompositionLearner
    replay: EpisodeReplay
    rng: np.random.Generator
    seed: int
    episodes: int
    env_steps: int

    def _maybe_learn(self) -> list[float]: ...

    def _team_reward(self, rewards: np.ndarray) -> np.ndarray: ...


class _Slots:
    """Per-copy buffers of the episodes in flight (training)."""

    def __init__(self, b: int, spec: EnvSpec) -> None:
        n, t_max = spec.n_agents, spec.max_steps
        self.obs = np.zeros((b, t_max + 1, n, spec.obs_dim), np.float32)
        self.state = np.zeros((b, t_max + 1, spec.state_dim), np.float32)
        self.alive = np.zeros((b, t_max + 1, n), np.bool_)
        self.act = np.zeros((b, t_max, n), np.int64)
        self.rew = np.zeros((b, t_max), np.float32)
        self.term = np.zeros((b, t_max), np.bool_)
        self.t = np.zeros(b, np.int64)
        self.terms = {name: np.zeros(b) for name in spec.reward_terms}
        self.coverage = np.full(b, math.nan)
        self.detected = np.full(b, math.nan)
        self.losses: list[list[float]] = [[] for _ in range(b)]

    def begin(self, rows: np.ndarray, obs: np.ndarray, state: np.ndarray,
              alive: np.ndarray) -> None:
        """Start fresh episodes in copies ``rows`` from their first observations."""
        for arr in (self.obs, self.state, self.alive, self.act, self.rew, self.term):
            arr[rows] = 0
        self.obs[rows, 0], self.state[rows, 0], self.alive[rows, 0] = (
            obs[rows], state[rows], alive[rows])
        self.t[rows] = 0
        for arr in self.terms.values():
            arr[rows] = 0.0
        self.coverage[rows] = math.nan
        self.detected[rows] = math.nan
        for b in rows.tolist():
            self.losses[b] = []

    def record(self, a: np.ndarray, actions: np.ndarray, team: np.ndarray,
               res: StepResult) -> None:
        """Store the step of the active copies ``a`` (bool mask)."""
        rows = np.flatnonzero(a)
        t = self.t[rows]
        self.act[rows, t], self.rew[rows, t], self.term[rows, t] = (
            actions[rows], team[rows], res.terminated[rows])
        self.obs[rows, t + 1], self.state[rows, t + 1], self.alive[rows, t + 1] = (
            res.obs[rows], res.state[rows], res.alive[rows])
        for name, arr in self.terms.items():
            arr[rows] += res.terms[name][rows]
        if res.coverage is not None:
            self.coverage[rows] = res.coverage[rows]
        if res.targets_detected is not None:
            self.detected[rows] = res.targets_detected[rows]
        self.t[rows] += 1


def run_segment(tr: Collector, target: int) -> list[dict[str, float]]:
    """Start episodes ``tr.episodes … target − 1`` on the copies as they come free, learning
    on schedule; return the curve rows of the episodes in the order they ended."""
    cfg, spec, env = tr.cfg, tr.spec, tr.env
    b, n = env.num_envs, spec.n_agents
    start = tr.episodes
    first = min(b, target - start)
    env.reset(episode_seed(tr.seed, start))
    wave = np.arange(b) < first
    obs, state, alive = env.reset_copies(
        wave, [train_env_seed(tr.seed, start + k, b) for k in range(first)])
    obs = np.array(obs)
    slots = _Slots(b, spec)
    slots.begin(np.flatnonzero(wave), obs, state, alive)
    next_episode = start + first
    active = wave.copy()
    last_action = np.full((b, n), -1, np.int64)
    hidden = tr.learner.initial_hidden(b)
    lr_episodes = -1
    rows: list[dict[str, float]] = []
    while active.any():
        if lr_episodes != tr.episodes:
            lr_episodes = tr.episodes
            tr.learner.set_lr(lr_at(cfg, lr_episodes))
        eps = epsilon_at(cfg, tr.env_steps)
        actions, hidden = tr.learner.act(obs, last_action, hidden, eps, tr.rng)
        res = env.step(actions)
        slots.record(active, actions, tr._team_reward(res.rewards), res)
        done = (res.terminated | res.truncated) & active
        tr.env_steps += int(active.sum())
        losses = tr._maybe_learn()
        if losses:
            for c in np.flatnonzero(active).tolist():
                slots.losses[c].extend(losses)
        active = active & ~done
        obs, last_action = np.array(res.obs), actions
        if not done.any():
            continue
        ended = np.flatnonzero(done)
        tr.replay.add(slots.obs[ended], slots.state[ended], slots.alive[ended],
                      slots.act[ended], slots.rew[ended], slots.term[ended], slots.t[ended])
        lr, epsilon = lr_at(cfg, tr.episodes), epsilon_at(cfg, tr.env_steps)
        for c in ended.tolist():
            tr.episodes += 1
            row = {"episode": tr.episodes,
                   "team_return": float(slots.rew[c, : slots.t[c]].sum()),
                   "coverage": slots.coverage[c], "targets_detected": slots.detected[c],
                   "epsilon": epsilon, "lr": lr,
                   "loss": float(np.mean(slots.losses[c])) if slots.losses[c] else math.nan}
            row.update({name: float(arr[c]) for name, arr in slots.terms.items()})
            rows.append(row)
        go = ended[: max(0, target - next_episode)]
        if len(go):
            mask = np.zeros(b, np.bool_)
            mask[go] = True
            seeds = [train_env_seed(tr.seed, next_episode + k, b) for k in range(len(go))]
            next_episode += len(go)
            new_obs, new_state, new_alive = env.reset_copies(mask, seeds)
            obs[go] = new_obs[go]
            slots.begin(go, new_obs, new_state, new_alive)
            last_action[go] = -1
            hidden = hidden.clone()
            hidden[torch.from_numpy(go)] = 0.0
            active[go] = True
    return rows


def evaluate_auto(tr: Collector) -> dict[str, list[float]]:
    """Play greedy evaluation episodes ``0 … eval_episodes − 1`` (lock-step's seeds), each
    copy taking the next as it finishes; per-episode lists in episode order."""
    cfg, spec, env = tr.cfg, tr.spec, tr.env
    b, n, m = env.num_envs, spec.n_agents, cfg.eval_episodes
    unused = np.random.default_rng(0)  # ε = 0: act() draws but never uses these numbers
    out = {key: [math.nan] * m for key in ("return", "detected", "coverage", "success",
                                           "lost")}
    first = min(b, m)
    env.reset(eval_seed(tr.seed, 0))
    wave = np.arange(b) < first
    obs, _, _ = env.reset_copies(wave, [eval_env_seed(tr.seed, k, b)
                                        for k in range(first)])
    obs = np.array(obs)
    episode = np.where(wave, np.arange(b), -1)
    next_episode = first
    ret, det, cov = np.zeros(b), np.full(b, math.nan), np.full(b, math.nan)
    won, alive = np.full(b, math.nan), np.full(b, float(n))
    t = np.zeros(b, np.int64)
    active = wave.copy()
    last_action = np.full((b, n), -1, np.int64)
    hidden = tr.learner.initial_hidden(b)
    while active.any():
        actions, hidden = tr.learner.act(obs, last_action, hidden, 0.0, unused)
        res = env.step(actions)
        team = tr._team_reward(res.rewards)
        ret[active] += team[active]
        if res.targets_detected is not None:
            det[active] = res.targets_detected[active]
        if res.coverage is not None:
            cov[active] = res.coverage[active]
        if res.success is not None:
            won[active] = res.success[active]
        alive[active] = res.alive[active].sum(axis=1)
        t[active] += 1
        # lock-step evaluation stops an episode at max_steps even if the env does not
        done = active & (res.terminated | res.truncated | (t >= spec.max_steps))
        active = active & ~done
        obs, last_action = np.array(res.obs), actions
        for c in np.flatnonzero(done).tolist():
            e = int(episode[c])
            out["return"][e], out["detected"][e], out["coverage"][e] = ret[c], det[c], cov[c]
            out["success"][e] = won[c]
            # only an env that defines success keeps lost agents apart from finished ones
            out["lost"][e] = math.nan if math.isnan(won[c]) else n - alive[c]
        go = np.flatnonzero(done)[: max(0, m - next_episode)]
        if len(go):
            mask = np.zeros(b, np.bool_)
            mask[go] = True
            seeds = [eval_env_seed(tr.seed, next_episode + k, b)
                     for k in range(len(go))]
            episode[go] = np.arange(next_episode, next_episode + len(go))
            next_episode += len(go)
            new_obs, _, _ = env.reset_copies(mask, seeds)
            obs[go] = new_obs[go]
            ret[go], det[go], cov[go], won[go], alive[go], t[go] = 0.0, math.nan, math.nan, \
                math.nan, float(n), 0
            last_action[go] = -1
            hidden = hidden.clone()
            hidden[torch.from_numpy(go)] = 0.0
            active[go] = True
    return out
