"""Perf provider: full-simulation real-time factor on the paper scenario."""

from __future__ import annotations

import time

import numpy as np

from toolkit.perf import Figure
from toolkit.resources import shipped_path

PAPER = shipped_path("scenarios/paper.yaml")


def _fly(episodes: int, scenario: object = None) -> tuple[float, float, float]:
    """Fly ``episodes`` paper episodes (or of ``scenario``) with the scripted sweep; return
    (sim s, wall s, CPU s of this thread) spent stepping and deciding."""
    from toolkit.inform import make_briefing, make_percept
    from toolkit.scenario import load_scenario
    from toolkit.scripted import ScriptedSweep
    from toolkit.sim.simulation import Simulation

    scenario = load_scenario(PAPER) if scenario is None else scenario
    sim_time = wall = cpu = 0.0
    for seed in range(episodes):
        sim = Simulation(scenario, seed=seed, log=False)
        ctrl = ScriptedSweep()
        ctrl.reset(make_briefing(sim), seed)
        commands = ctrl.act(make_percept(sim))
        start, start_cpu = time.perf_counter(), time.thread_time()
        for step in range(scenario.timing.max_steps):
            sim.step(commands)
            if step % 5 == 0:
                commands = ctrl.act(make_percept(sim))
        wall += time.perf_counter() - start
        cpu += time.thread_time() - start_cpu
        sim_time += sim.time
    return sim_time, wall, cpu


def _physics_only(episodes: int) -> tuple[float, float]:
    """Time the same episodes with the physics/control kernel alone (no sensors)."""
    from toolkit.scenario import load_scenario
    from toolkit.sim.control import CommandLevel, Commands
    from toolkit.sim.simulation import Simulation

    scenario = load_scenario(PAPER)
    sim = Simulation(scenario, seed=0, log=False)
    batch = sim.batch
    n = sim.n_uavs
    values = np.zeros((n, 4))
    values[:, 0] = scenario.uavs.cruise_speed
    values[:, 2] = scenario.uavs.cruise_altitude
    cmd = Commands(np.full(n, int(CommandLevel.VELOCITY_ALTITUDE)), values)
    batch._level[:] = cmd.level
    batch._cmd[:] = cmd.values
    from toolkit.sim.control import control_and_step

    steps = scenario.timing.max_steps * batch._sensors_per_decision * episodes
    start = time.perf_counter()
    for _ in range(steps):
        control_and_step(batch._quad, batch._level, batch._cmd, batch._ctrl_mem,
                         batch._params_arr, batch._gains_arr, batch.physics_dt,
                         batch._steps_per_sensor, batch._alive_flat, batch._power_flat,
                         batch._energy_flat, batch._path_flat)
    wall = time.perf_counter() - start
    return steps * batch._steps_per_sensor * batch.physics_dt, wall


def measure() -> list[Figure]:
    """Return ``sim_realtime_factor`` and the physics share of a simulated episode."""
    _fly(1)  # compile and warm caches
    sim_s, wall_s, _ = _fly(3)
    phys_sim_s, phys_wall = _physics_only(3)
    factor = sim_s / wall_s
    share = (phys_wall / phys_sim_s) / (wall_s / sim_s)
    from toolkit.scenario import load_scenario

    t = load_scenario(PAPER).timing
    how = (f"3 paper-scenario episodes x {t.max_steps} decision steps, scripted sweep, "
           f"physics+control at {1 / t.physics_dt:.0f} Hz, camera/coverage/collision at "
           f"{1 / t.sensor_dt:.0f} Hz, range sensors at {1 / t.decision_dt:.0f} Hz; "
           "simulated seconds / wall seconds of Simulation.step, after one warm-up episode")
    return [
        Figure("sim_realtime_factor", factor, "x real time", how),
        Figure("sim_physics_share", share, "fraction",
               "wall time of the physics+control kernel alone over the same simulated time, "
               "divided by the full simulation's wall time"),
    ]
