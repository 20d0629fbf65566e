"""``recon perf`` provider: start-up time of recon_v0, cold (kernels compiled) and warm.

Each figure runs a fresh Python process that imports recon, builds
``recon_v0.parallel_env()`` on the paper scenario, resets it and flies one step: what a
user's first script does. ``startup_cold_s`` runs it with an empty numba cache folder
(``NUMBA_CACHE_DIR`` set to a new temporary folder), so every kernel is compiled, as on the
first run after an install; ``startup_warm_s`` runs it again on the cache the cold run left,
as every later run does. Wall time, with the process's CPU time in ``how`` (on a loaded
machine the CPU time is the steadier figure).
"""

from __future__ import annotations

import os
import resource
import subprocess
import sys
import tempfile
import time

from toolkit.perf import Figure

SCRIPT = ("from toolkit.envs import recon_v0\n"
          "env = recon_v0.parallel_env()\n"
          "env.reset(seed=0)\n"
          "env.step({})\n")
"""The first script of a user, timed in a fresh process."""


def _run(cache: str) -> tuple[float, float]:
    """Wall and CPU seconds of :data:`SCRIPT` in a fresh process with numba cache ``cache``."""
    env = dict(os.environ, NUMBA_CACHE_DIR=cache)
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    subprocess.run([sys.executable, "-c", SCRIPT], env=env, check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def measure() -> list[Figure]:
    """Time a cold and a warm start of recon_v0 in fresh processes."""
    with tempfile.TemporaryDirectory() as cache:
        cold_wall, cold_cpu = _run(cache)
        warm_wall, warm_cpu = _run(cache)
    how = ("fresh process: import recon, recon_v0.parallel_env() on scenarios/paper.yaml, "
           "reset, one step; ")
    return [
        Figure("startup_cold_s", cold_wall, "s",
               how + f"empty numba cache, every kernel compiled; CPU {cold_cpu:.1f} s"),
        Figure("startup_warm_s", warm_wall, "s",
               how + f"on the cache the cold run wrote; CPU {warm_cpu:.1f} s"),
    ]
