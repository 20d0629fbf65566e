"""Recorded flights of the paper scenario at every command level, for the bit-for-bit check.

``record()`` flies the paper scenario once per command level (and once with the three UAVs on
three different levels) under fixed commands and returns the UAV states every few decision
steps. ``tests/data/control_golden.npz`` holds what it returned when the flight controller was
one function; ``python tests/sim/control_golden.py`` rewrites it (only for an intended change
of the controller or the dynamics).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
GOLDEN = ROOT / "tests" / "data" / "control_golden.npz"
#: Decision steps flown per case, and the spacing of the recorded ones.
STEPS = 40
EVERY = 4

NAN = float("nan")
#: Case name -> per-UAV (level, four values) for the first half, then for the second half.
CASES: dict[str, tuple[list[tuple[int, list[float]]], list[tuple[int, list[float]]]]] = {
    "motors": ([(0, [0.62, 0.62, 0.62, 0.62])] * 3, [(0, [0.6, 0.59, 0.58, 0.6])] * 3),
    "rates": ([(1, [0.0, 0.0, 0.3, 11.0])] * 3, [(1, [0.15, -0.1, 0.5, 9.9])] * 3),
    "attitude": ([(2, [0.0, 0.0, 0.8, 10.6])] * 3, [(2, [0.1, -0.08, NAN, 9.9])] * 3),
    "velocity": ([(3, [0.0, 0.0, 2.0, 0.8])] * 3, [(3, [3.0, 2.0, 0.3, NAN])] * 3),
    "velocity_altitude": ([(4, [0.0, 0.0, 5.0, 0.0])] * 3, [(4, [6.0, 4.0, 4.0, 1.5])] * 3),
    "position": (
        [(5, [10.0, 12.0, 5.0, NAN]), (5, [14.0, 8.0, 5.0, NAN]), (5, [6.0, 14.0, 4.0, 1.0])],
        [(5, [9.0, 5.0, 3.0, -2.0]), (5, [16.0, 12.0, 5.0, 1.0]), (5, [4.0, 18.0, 3.0, NAN])],
    ),
    "mixed": (
        [(5, [8.0, 8.0, 4.0, 0.3]), (4, [2.0, 1.0, 6.0, NAN]), (2, [0.05, 0.1, 0.0, 12.0])],
        [(1, [0.2, 0.0, -0.4, 9.0]), (3, [-1.0, 2.0, -0.5, 2.5]), (5, [3.0, 5.0, 2.0, NAN])],
    ),
}
FIELDS = ("pos", "vel", "quat", "omega", "motor", "energy", "path_length", "alive")


def _commands(spec: list[tuple[int, list[float]]]):
    from toolkit.sim.control import Commands

    return Commands(np.array([lev for lev, _ in spec]), np.array([v for _, v in spec]))


def record() -> dict[str, np.ndarray]:
    """Fly every case on the paper scenario (seed 0); return ``case/field`` -> (S, N, ...)."""
    from toolkit.scenario import load_scenario
    from toolkit.sim.simulation import Simulation

    scenario = load_scenario(ROOT / "scenarios" / "paper.yaml")
    out: dict[str, np.ndarray] = {}
    for case, (first, second) in CASES.items():
        sim = Simulation(scenario, seed=0, log=False)
        rows: dict[str, list[np.ndarray]] = {f: [] for f in FIELDS}
        for step in range(STEPS):
            sim.step(_commands(first if step < STEPS // 2 else second))
            if step % EVERY == EVERY - 1:
                for f in FIELDS:
                    rows[f].append(np.array(getattr(sim, f), dtype=np.float64))
        for f in FIELDS:
            out[f"{case}/{f}"] = np.stack(rows[f])
    return out


if __name__ == "__main__":
    GOLDEN.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(GOLDEN, **record())
    print(f"wrote {GOLDEN}")
