"""MPE2 ``simple_spread_v3`` as the MPE figures step it, and its cost alone.

The task of :mod:`toolkit.perf.mpe` and :mod:`toolkit.perf.epymarl_side` (3 agents, 25
steps, Discrete actions), and :func:`env_alone`: the env stepped with random actions and
nothing else, the part of every learner's step that no learner can make cheaper.
"""

from __future__ import annotations

import time

import numpy as np

FACTORY = "mpe2.simple_spread_v3:parallel_env"
ENV_ARGS = {"N": 3, "max_cycles": 25, "continuous_actions": False}


def env_alone(steps: int = 5000, seed: int = 0) -> dict[str, float]:
    """simple_spread stepped alone with uniformly random actions, no learner and no
    adapter: the environment's own CPU cost per step, which every learner stepping it pays
    (EPyMARL's and recon's alike). Its rate over a learner's bounds how many times faster
    than that learner any other can be on this task."""
    from toolkit.learn.adapters import build_env

    env = build_env(FACTORY, ENV_ARGS)
    rng = np.random.default_rng(seed)
    env.reset(seed=seed)
    done = 0
    cpu = time.process_time()
    while done < steps:
        env.step({a: int(rng.integers(env.action_space(a).n)) for a in env.agents})
        done += 1
        if not env.agents:
            env.reset()
    cpu = time.process_time() - cpu
    return {"env_steps": done, "cpu_s": cpu, "env_steps_per_cpu_s": done / cpu}
