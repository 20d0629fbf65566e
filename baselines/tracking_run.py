"""Fly one UAV of the shared simulation along a reference with the MPC (tests and perf)."""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from baselines.reference import build_reference
from baselines.tracking import MPCTracker
from toolkit.scenario import Scenario
from toolkit.sim.control import CommandLevel, Commands
from toolkit.sim.simulation import Simulation


@dataclass(frozen=True)
class TrackingRun:
    """What one tracked flight measured, per decision step."""

    errors: np.ndarray
    """Distance from UAV 0 to the reference after each step, m."""
    speeds: np.ndarray
    """Horizontal speed of UAV 0 after each step, m/s."""
    solve_s: np.ndarray
    """Wall time of each MPC solve, s."""
    tracker: MPCTracker
    """The tracker, with its failure and rescue counters."""
    all_alive: bool
    """Whether every UAV was still flying at the end."""

    @property
    def rms(self) -> float:
        """RMS position error against the reference, m."""
        return float(np.sqrt(np.mean(np.square(self.errors))))


def fly_reference(scenario: Scenario, points: np.ndarray) -> TrackingRun:
    """Track the cruise-speed reference through ``points`` with UAV 0; the others hover.

    UAV 0 starts hovering at the first point; the MPC's ATTITUDE commands enter the shared
    simulation every decision period until the reference ends (plus 5 periods).
    """
    sim = Simulation(scenario, seed=0, log=False)
    sim.place_uav(0, points[0], yaw=0.0)
    tracker = MPCTracker(sim.params, sim.gains, sim.decision_dt, n_uavs=sim.n_uavs)
    ref = build_reference(points, scenario.uavs.cruise_speed)
    hold = sim.pos.copy()
    n, dt = tracker.cfg.horizon, sim.decision_dt
    errors, speeds, solve_s = [], [], []
    for k in range(int(ref.duration / dt) + 5):
        p, v, a = ref.sample(k * dt + dt * np.arange(n + 1))
        t0 = time.perf_counter()
        u, _ = tracker.solve(0, sim.pos[0], sim.vel[0], sim.euler[0, :2], 0.0, p, v, a)
        solve_s.append(time.perf_counter() - t0)
        values = np.zeros((sim.n_uavs, 4))
        values[0] = [u[0], u[1], 0.0, u[2]]
        values[1:, :3] = hold[1:]
        values[1:, 3] = np.nan
        level = np.full(sim.n_uavs, int(CommandLevel.POSITION))
        level[0] = int(CommandLevel.ATTITUDE)
        sim.step(Commands(level, values))
        errors.append(float(np.linalg.norm(sim.pos[0] - ref.sample((k + 1) * dt)[0])))
        speeds.append(float(np.linalg.norm(sim.vel[0, :2])))
    return TrackingRun(np.array(errors), np.array(speeds), np.array(solve_s), tracker,
                       bool(sim.alive.all()))
