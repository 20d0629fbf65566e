"""``recon perf`` provider: useful team steps per second of lock-step and per-copy
auto-reset collection on the paper scenario, side by side, and their ratio.

A *useful* team step is one decision step of a copy whose episode is running (lock-step
copies that finished and wait are stepped too, but do nothing useful). Both modes run the
same :class:`toolkit.envs.vector.ReconVectorEnv` with the trainer's ``num_envs`` copies,
and the same policy with the same action draws, each for :data:`STEPS` vector steps; the
fastest of :data:`REPEATS` interleaved runs is reported. Rates are per CPU second of this
process (everything runs on one thread: numba and torch), because on a shared machine
wall time measures the other users' load more than this code. Action inference is
included, as in training collection; learning updates are not.

How much lock-step wastes depends on how unequal the episode lengths are, so two
policies are measured:

* ``policy``: the shipped VDN network ``reports/checkpoints/vdn_paper_seed0.pt`` acting
  ε-greedily with ε = 0.1 (the training floor): it finds both targets in most episodes,
  which then end at different steps: the case of the second half of a training run;
* ``random``: uniformly random actions (ε = 1, the start of a run): episodes end by losses
  or by the step limit, which all copies reach together.

``train``: the same comparison inside :class:`toolkit.learn.train.Trainer` with the
``paper`` preset, learning updates included: the shipped network, ε = 0.1, one checkpoint
interval of episodes after a warm-up round in each mode (auto-reset copies drain at its
end). ``autoreset_train_learning_share`` is the part of that time spent in learning
phases, which neither mode changes.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from toolkit.perf import Figure
from toolkit.resources import shipped_path

if TYPE_CHECKING:
    from toolkit.envs.vector import ReconVectorEnv

PAPER = shipped_path("scenarios/paper.yaml")
"""The scenario every figure runs on."""
POLICY = shipped_path("reports/checkpoints/vdn_paper_seed0.pt")
"""The shipped network that plays the ``policy`` case."""
EPSILON = 0.1
"""Exploration of the ``policy`` case."""
STEPS = 1200
"""Vector steps per timed run (3 episode limits of paper.yaml)."""
REPEATS = 3
"""Interleaved timed runs per mode; the fastest is reported."""

Actor = Callable[[np.ndarray, np.ndarray, np.random.Generator], np.ndarray]


def _policy_actor(obs_dim: int) -> Actor | None:
    """ε-greedy actions of the shipped network, or None when it cannot play paper.yaml
    (missing, or made for another observation size)."""
    import torch

    from toolkit.errors import ReconError
    from toolkit.learn.policy import LearnedPolicy

    try:
        policy = LearnedPolicy(POLICY)
    except ReconError:
        return None
    if policy.spec.obs_dim != obs_dim:
        return None
    agent = policy.policy.agent

    def act(obs: np.ndarray, last: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        with torch.no_grad():
            q, _ = agent(torch.from_numpy(obs), torch.from_numpy(last),
                         agent.initial_hidden(obs.shape[0]))
        greedy = q.argmax(dim=-1).numpy()
        explore = rng.random(greedy.shape) < EPSILON
        return np.where(explore, rng.integers(0, 9, size=greedy.shape), greedy)

    return act


def _shipped_weights() -> dict | None:
    """The shipped network's weights, or None when they cannot be read."""
    from toolkit.errors import ReconError
    from toolkit.learn.checkpoint import load_checkpoint

    try:
        return load_checkpoint(POLICY)["agent"]
    except ReconError:
        return None


def _random_actor(obs: np.ndarray, last: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Uniformly random actions."""
    return rng.integers(0, 9, size=obs.shape[:2])


def _run(mode: str, act: Actor, num_envs: int, steps: int = STEPS) -> dict[str, float]:
    """Time ``steps`` vector steps in ``mode``: useful steps, wall time, episodes ended
    and those that found every target."""
    from toolkit.envs.vector import ReconVectorEnv

    env = ReconVectorEnv(PAPER, num_envs, seed=0, reset_mode=mode)
    rng = np.random.default_rng(0)
    obs, _, _ = env.reset()
    last = np.full((num_envs, env.n_agents), -1, np.int64)
    useful = ended = found = 0
    start, cpu = time.perf_counter(), time.process_time()
    for _ in range(steps):
        actions = act(obs, last, rng)
        obs, _, _, term, trunc, info = env.step(actions)
        useful += int(info["was_active"].sum())
        ended += int((term | trunc).sum())
        found += int((term & _all_found(env, info)).sum())
        last = np.where(info["reset"][:, None], -1, actions)
    wall, cpu = time.perf_counter() - start, time.process_time() - cpu
    return {"useful": useful, "wall": wall, "cpu": cpu, "episodes": ended, "found": found,
            "stepped": steps * num_envs}


def _all_found(env: ReconVectorEnv, info: dict[str, np.ndarray]) -> np.ndarray:
    """Whether each copy had detected every target at the end of this step (the detected
    flags of the global state, laid out as :mod:`toolkit.envs.observation` says)."""
    from toolkit.envs.observation import OWN_SIZE

    n, m = env.n_agents, env.scenario.n_targets
    start = n * (OWN_SIZE + 2) + 6
    return (info["next_state"][:, start:start + 7 * m:7] > 0.5).all(axis=1)


def _measure_case(name: str, act: Actor, num_envs: int) -> list[Figure]:
    """Figures of one policy: both modes' useful rates, the ratio and the idle share."""
    best: dict[str, dict[str, float]] = {}
    for _ in range(REPEATS):
        for mode in ("lockstep", "auto"):
            run = _run(mode, act, num_envs)
            if mode not in best or run["cpu"] < best[mode]["cpu"]:
                best[mode] = run
    lock, auto = best["lockstep"], best["auto"]
    rate = {m: r["useful"] / r["cpu"] for m, r in best.items()}
    how = (f"ReconVectorEnv, {num_envs} copies of scenarios/paper.yaml, {STEPS} vector steps, "
           f"{name} actions, per CPU second, fastest of {REPEATS}")
    return [
        Figure(f"autoreset_{name}_lockstep_useful_team_steps_per_s", rate["lockstep"],
               "team steps/s", f"{how}, reset_mode lockstep; {lock['episodes']} episodes, "
               f"{lock['found']} found every target; wall {lock['wall']:.1f} s"),
        Figure(f"autoreset_{name}_auto_useful_team_steps_per_s", rate["auto"],
               "team steps/s", f"{how}, reset_mode auto; {auto['episodes']} episodes, "
               f"{auto['found']} found every target; wall {auto['wall']:.1f} s"),
        Figure(f"autoreset_{name}_speedup", rate["auto"] / rate["lockstep"], "x",
               "auto / lockstep useful team steps per second (target >= 1.5 with a policy "
               "that succeeds)"),
        Figure(f"autoreset_{name}_lockstep_idle_share", 1.0 - lock["useful"] / lock["stepped"],
               "fraction", "share of lock-step copy steps spent waiting for the round's "
               "slowest copy (the most auto-reset can win back: 1 / (1 - share) x)"),
    ]


def _train_run(mode: str, weights: dict | None) -> dict[str, float]:
    """One checkpoint interval of ``paper``-preset VDN training in ``mode``: useful steps,
    CPU seconds, CPU seconds in learning phases, vector steps."""
    import tempfile

    from toolkit.learn.config import preset
    from toolkit.learn.recon_adapter import ReconAdapter
    from toolkit.learn.train import Trainer

    cfg = preset("paper", "vdn").replace(vector_reset=mode, epsilon_max=EPSILON,
                                         epsilon_min=EPSILON, learning_starts=0)
    env = ReconAdapter(PAPER, cfg.num_envs)
    with tempfile.TemporaryDirectory() as tmp:
        trainer = Trainer(cfg, env, Path(tmp), seed=0)
        if weights is not None:
            trainer.learner.core.agent.load_state_dict(weights)
            trainer.learner.core.target_agent.load_state_dict(weights)
        trainer.collect(trainer.episodes + env.num_envs)  # warm-up: replay filled, compiled
        learn = [0.0]
        steps = [0]
        update, step = trainer.learner.update, env.step

        def timed_learn(env_steps: int, stored: bool) -> list[float]:
            cpu = time.process_time()
            out = update(env_steps, stored)
            learn[0] += time.process_time() - cpu
            return out

        def counted_step(actions: np.ndarray) -> object:
            steps[0] += 1
            return step(actions)

        trainer.learner.update = timed_learn  # type: ignore[method-assign]
        env.step = counted_step  # type: ignore[method-assign]
        first, target = trainer.env_steps, trainer.episodes + trainer.checkpoint_every
        cpu = time.process_time()
        trainer.collect(target)
        cpu = time.process_time() - cpu
    return {"useful": trainer.env_steps - first, "cpu": cpu, "learn": learn[0],
            "vector_steps": steps[0], "episodes": trainer.checkpoint_every,
            "num_envs": cfg.num_envs}


def _measure_train(weights: dict | None) -> list[Figure]:
    """Figures of the training comparison."""
    runs = {mode: _train_run(mode, weights) for mode in ("lockstep", "auto")}
    rate = {m: r["useful"] / r["cpu"] for m, r in runs.items()}
    how = (f"VDN 'paper' preset training, {runs['auto']['num_envs']} copies of paper.yaml, "
           f"the shipped network at ε = {EPSILON}, {runs['auto']['episodes']} episodes "
           "after a warm-up round, learning included, per CPU second")
    figures = [
        Figure(f"autoreset_train_{m}_useful_team_steps_per_s", rate[m], "team steps/s",
               f"{how}, vector_reset {m}; copies active in "
               f"{r['useful'] / (r['vector_steps'] * r['num_envs']):.0%} of copy steps")
        for m, r in runs.items()
    ]
    figures += [
        Figure("autoreset_train_speedup", rate["auto"] / rate["lockstep"], "x",
               "auto / lockstep useful team steps per CPU second of training"),
        Figure("autoreset_train_learning_share", runs["auto"]["learn"] / runs["auto"]["cpu"],
               "fraction", "share of the auto-reset training time spent in learning phases "
               "(the same work per useful step in either mode)"),
    ]
    return figures


def measure() -> list[Figure]:
    """Useful team steps per second of both reset modes, for a succeeding policy (the
    shipped VDN network, ε = 0.1) and for random actions."""
    import torch

    from toolkit.envs.observation import ObservationBuilder
    from toolkit.learn.config import LearnerConfig
    from toolkit.scenario import load_scenario

    num_envs = LearnerConfig().num_envs
    obs_dim = ObservationBuilder(load_scenario(PAPER)).obs_dim
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        _run("auto", _random_actor, num_envs, 100)  # warm the numba cache
        figures: list[Figure] = []
        policy = _policy_actor(obs_dim)
        if policy is not None:
            figures += _measure_case("policy", policy, num_envs)
        figures += _measure_case("random", _random_actor, num_envs)
        figures += _measure_train(_shipped_weights())
    finally:
        torch.set_num_threads(threads)
    return figures
