"""``recon perf`` provider: decision steps per second of recon_v0 and where the time goes.

Figures (paper scenario, uniformly random actions, one process, numba on one thread):

* ``env_team_steps_per_s``: decision steps per second of the PettingZoo parallel env
  (one team step = every UAV acts once), resets included;
* ``env_vector_team_steps_per_s``: team steps per second summed over the 64 copies of
  :class:`toolkit.envs.vector.ReconVectorEnv`;
* ``env_share_<part>`` / ``env_vector_share_<part>``: the fraction of that wall time spent in
  ``physics`` (the flight-control + rigid-body kernel ``control_and_step``), ``sensors``
  (the simulation's sensor periods ``_sense``: camera, coverage, detection, collisions,
  bounds, threats; and the range sensors ``_read_ranges``), ``reward``
  (``compute_rewards``), ``observation`` (observation and, for the vector env, state
  building) and ``other`` (everything else: action mapping, snapshots, agent dicts, resets).

The shares come from a separate run in which those functions are wrapped in timers (a few
hundred nanoseconds per call, restored afterwards); the rates come from unwrapped runs.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any

import numba
import numpy as np

from toolkit.perf import Figure
from toolkit.resources import shipped_path

PAPER = shipped_path("scenarios/paper.yaml")
"""The scenario every figure runs on."""
VECTOR_COPIES = 64
"""Copies of the vector env."""
REPEATS = 3
"""Timed repeats per rate; the best one is reported."""
REPEAT_SECONDS = 0.7
"""Target wall time of one timed repeat, s."""
PARTS = ("physics", "sensors", "reward", "observation")
"""Timed parts of a step (the rest is reported as ``other``)."""


def _single_runner(scenario: Any) -> tuple[Any, Callable[[int], int]]:
    """A paper env and a function running ``n`` random team steps (returns team steps)."""
    from toolkit.envs import recon_v0

    env = recon_v0.parallel_env(scenario=scenario)
    rng = np.random.default_rng(0)
    env.reset(seed=0)

    def run(n: int) -> int:
        for _ in range(n):
            if not env.agents:
                env.reset()
            env.step({a: int(a_) for a, a_ in zip(env.agents, rng.integers(0, 9, 8),
                                                  strict=False)})
        return n

    return env, run


def _vector_runner(scenario: Any) -> tuple[Any, Callable[[int], int]]:
    """A 64-copy vector env and a function running ``n`` batched steps (returns team steps)."""
    from toolkit.envs.vector import ReconVectorEnv

    vec = ReconVectorEnv(scenario, VECTOR_COPIES, seed=0)
    rng = np.random.default_rng(0)
    vec.reset()
    shape = (vec.num_envs, vec.n_agents)

    def run(n: int) -> int:
        for _ in range(n):
            vec.step(rng.integers(0, 9, size=shape))
        return n * vec.num_envs

    return vec, run


def _best_rate(run: Callable[[int], int]) -> float:
    """Team steps per second: warm up, calibrate, best of :data:`REPEATS` repeats."""
    run(20)
    t0 = time.perf_counter()
    calls = 0
    while time.perf_counter() - t0 < 0.1:
        run(5)
        calls += 5
    n = max(5, int(REPEAT_SECONDS * calls / (time.perf_counter() - t0)))
    best = 0.0
    for _ in range(REPEATS):
        t0 = time.perf_counter()
        steps = run(n)
        best = max(best, steps / (time.perf_counter() - t0))
    return best


@contextmanager
def _timed(owner: Any, name: str, bucket: str, totals: dict[str, float]) -> Iterator[None]:
    """Wrap ``owner.name`` so its wall time accumulates in ``totals[bucket]``; restore after."""
    original = getattr(owner, name)
    own = name in vars(owner)  # False for a method looked up through the class

    def wrapper(*args: Any, **kwargs: Any) -> Any:
        t0 = time.perf_counter()
        try:
            return original(*args, **kwargs)
        finally:
            totals[bucket] += time.perf_counter() - t0

    setattr(owner, name, wrapper)
    try:
        yield
    finally:
        if own:
            setattr(owner, name, original)
        else:  # the wrapper shadowed a class method on the instance: drop the shadow
            delattr(owner, name)


def _shares(env: Any, run: Callable[[int], int], module: Any, steps: int) -> dict[str, float]:
    """Fractions of wall time per part over ``steps`` calls of ``run``."""
    import toolkit.sim.simulation as simulation

    totals = dict.fromkeys(PARTS, 0.0)
    sim, builder = env.sim, env.builder
    with (
        _timed(simulation, "control_and_step", "physics", totals),
        _timed(sim, "_sense", "sensors", totals),
        _timed(sim, "_read_ranges", "sensors", totals),
        _timed(module, "compute_rewards", "reward", totals),
        _timed(builder, "observe", "observation", totals),
        _timed(builder, "state", "observation", totals),
    ):
        t0 = time.perf_counter()
        run(steps)
        wall = time.perf_counter() - t0
    shares = {k: v / wall for k, v in totals.items()}
    shares["other"] = max(0.0, 1.0 - sum(shares.values()))
    return shares


def measure() -> list[Figure]:
    """Measure recon_v0 (single and 64-copy vector env) on the paper scenario."""
    import toolkit.envs.recon_v0 as recon_v0_module
    import toolkit.envs.vector as vector_module
    from toolkit.scenario import load_scenario

    numba.set_num_threads(1)
    scenario = load_scenario(PAPER)
    common = (
        f"scenarios/paper.yaml (3 UAVs, 0.1 s decision step = 20 physics steps), uniformly "
        f"random actions, one process, numba on one thread, resets included; best of "
        f"{REPEATS} repeats of ~{REPEAT_SECONDS} s after a warm-up"
    )
    figures: list[Figure] = []
    for label, make, module, share_steps in (
        ("env", _single_runner, recon_v0_module, 1500),
        ("env_vector", _vector_runner, vector_module, 100),
    ):
        env, run = make(scenario)
        rate = _best_rate(run)
        kind = ("ReconParallelEnv.step with agent dicts (PettingZoo parallel API)"
                if label == "env" else
                f"ReconVectorEnv.step on {VECTOR_COPIES} copies (one BatchSimulation), "
                "team steps summed over copies")
        figures.append(Figure(f"{label}_team_steps_per_s", rate, "team-steps/s",
                              f"{kind}; {common}"))
        shares = _shares(env, run, module, share_steps)
        for part, share in shares.items():
            figures.append(Figure(
                f"{label}_share_{part}", share, "fraction",
                f"share of {label} step wall time in {part} over {share_steps} calls, "
                "measured by wrapping the part's functions in timers (see toolkit/perf/env.py)",
            ))
    return figures
