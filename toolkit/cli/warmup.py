"""``recon warmup``: compile the numba kernels ahead, so the first real run starts at once.

The first run after an install compiles the flight, sensing, observation and reward kernels
for this machine (about a minute) and caches them on disk (:mod:`toolkit.sim.jitcache` says
where, and what makes an entry stale). Warm-up flies a few steps of the vector env and of
recon_v0 on shipped scenarios that switch every disturbance on (wind, turbulence, rotor
aerodynamics, noisy sensing, a failure), which calls every kernel the harness and the
learners call.
"""

from __future__ import annotations

import time

import numpy as np
import typer

__all__ = ["WARMUP_SCENARIOS", "register", "warmup"]

#: Shipped scenarios whose first steps call every kernel.
WARMUP_SCENARIOS = ("robustness/paper_wind2", "robustness/paper_noisy",
                    "robustness/paper_failure")
#: Decision steps flown on each.
WARMUP_STEPS = 3


def warmup() -> None:
    """Compile (or load from the disk cache) every numba kernel; print how long it took."""
    start = time.perf_counter()
    from toolkit.envs import recon_v0
    from toolkit.envs.vector import ReconVectorEnv
    from toolkit.sim.control import control_and_step_arrays
    from toolkit.sim.jitcache import cache_folder, compiled_for_this_machine

    cold = not compiled_for_this_machine(control_and_step_arrays)
    for name in WARMUP_SCENARIOS:
        vec = ReconVectorEnv(name, 2, seed=0)
        vec.reset()
        for _ in range(WARMUP_STEPS):
            vec.step(np.zeros((2, vec.n_agents), dtype=np.int64))
        env = recon_v0.parallel_env(scenario=name, seed=0)
        env.reset(seed=0)
        for _ in range(WARMUP_STEPS):
            env.step({a: 1 for a in env.agents})
    took = time.perf_counter() - start
    state = "compiled" if cold else "already compiled; loaded"
    typer.echo(f"kernels {state} in {took:.1f} s (cache: {cache_folder(control_and_step_arrays)})")


def register(app: typer.Typer) -> None:
    """Add the ``warmup`` verb to the CLI."""
    app.command("warmup")(warmup)
