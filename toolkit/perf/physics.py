"""``recon perf`` provider: UAV-physics-steps per second of the quadrotor and controller kernels."""

from __future__ import annotations

import time
from collections.abc import Callable

import numba
import numpy as np

from toolkit.perf import Figure
from toolkit.sim.control import CTRL_MEM, CommandLevel, ControllerGains, control_and_step
from toolkit.sim.quadrotor import QuadState, airsim_generic, step_dynamics

#: Physics step used for every figure (s), the paper scenario's physics_dt.
PHYSICS_DT = 0.005
#: Timed repeats per figure; the best one is reported.
REPEATS = 5
#: Target wall time of one repeat (s).
REPEAT_SECONDS = 0.2


def _best_rate(call: Callable[[], None], steps_per_call: int) -> float:
    """UAV-steps per second of ``call``: warm-up, calibrate, best of ``REPEATS`` timed loops."""
    call()  # compile (or load the cache) before timing
    t0 = time.perf_counter()
    calls = 0
    while time.perf_counter() - t0 < 0.02:
        call()
        calls += 1
    per_call = (time.perf_counter() - t0) / calls
    n = max(1, int(REPEAT_SECONDS / per_call))
    best = float("inf")
    for _ in range(REPEATS):
        t0 = time.perf_counter()
        for _ in range(n):
            call()
        best = min(best, time.perf_counter() - t0)
    return steps_per_call * n / best


def _fleet(n: int) -> QuadState:
    params = airsim_generic()
    positions = np.column_stack([np.arange(n) * 2.0, np.zeros(n), np.full(n, 5.0)])
    return QuadState.hover(positions, 0.0, params)


def _physics_rate(n: int) -> float:
    params = airsim_generic()
    pa = params.as_array()
    state = _fleet(n)
    cmd = np.full((n, 4), params.hover_input)
    alive = np.ones(n, bool)
    power, energy, path = np.zeros(n), np.zeros(n), np.zeros(n)

    def call() -> None:
        step_dynamics(state, cmd, pa, PHYSICS_DT, 1, alive, power, energy, path)

    return _best_rate(call, n)


def _control_rate(n: int, n_steps: int) -> float:
    params = airsim_generic()
    pa = params.as_array()
    ga = ControllerGains().as_array()
    state = _fleet(n)
    level = np.full(n, int(CommandLevel.VELOCITY_ALTITUDE))
    cmd = np.tile([3.0, 4.0, 5.0, 0.0], (n, 1))  # 5 m/s cruise at 5 m
    mem = np.zeros((n, CTRL_MEM))
    alive = np.ones(n, bool)
    power, energy, path = np.zeros(n), np.zeros(n), np.zeros(n)

    def call() -> None:
        control_and_step(
            state, level, cmd, mem, pa, ga, PHYSICS_DT, n_steps, alive, power, energy, path
        )

    return _best_rate(call, n * n_steps)


def measure() -> list[Figure]:
    """Measure the physics and controller kernels on one thread."""
    numba.set_num_threads(1)
    common = (
        f"airsim_generic quad, physics_dt {PHYSICS_DT} s, one thread (numba kernels are serial), "
        f"after a warm-up call; best of {REPEATS} repeats of ~{REPEAT_SECONDS} s each; "
        "UAV-steps = UAVs x physics steps / wall time, including the Python call overhead"
    )
    figures = []
    for n in (3, 30, 300):
        figures.append(
            Figure(
                f"physics_drone_steps_per_s_{n}",
                _physics_rate(n),
                "UAV-steps/s",
                f"step_dynamics on {n} hovering UAVs together, one physics step per call; {common}",
            )
        )
    figures.append(
        Figure(
            "control_drone_steps_per_s_30",
            _control_rate(30, 1),
            "UAV-steps/s",
            "control_and_step (VELOCITY_ALTITUDE cascade + dynamics) on 30 UAVs cruising at "
            f"5 m/s, one physics step per call; {common}",
        )
    )
    figures.append(
        Figure(
            "control_drone_steps_per_s_192x20",
            _control_rate(192, 20),
            "UAV-steps/s",
            "control_and_step on 192 UAVs (64 env copies x 3) cruising at 5 m/s, 20 physics "
            f"steps per call (one 0.1 s decision step); {common}",
        )
    )
    return figures
