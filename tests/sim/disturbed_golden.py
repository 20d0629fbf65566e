"""A recorded disturbed batch flight, for the check that the noise is drawn and used as before.

``record()`` flies three copies of the paper scenario with every disturbance on (Dryden wind,
ground effect, downwash, motor noise and losses, scheduled and random failures, every sensing
error), restarts some copies in the middle of their noise blocks so that the copies draw at
different periods, and returns the truth and the team's view every few decision steps.
``tests/data/disturbed_golden.npz`` holds what it returned when each period's noise was
gathered in Python before the kernels ran; ``python tests/sim/disturbed_golden.py`` rewrites
it (only for an intended change of a disturbance model or of the order of the draws).
"""

from __future__ import annotations

import copy
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
GOLDEN = ROOT / "tests" / "data" / "disturbed_golden.npz"
#: Decision steps flown, the spacing of the recorded ones, and the restarts (step, copies, seeds).
STEPS = 130
EVERY = 5
RESTARTS = ((40, [1], [7]), (70, [0, 2], [8, 9]))
FLOATS = ("pos", "vel", "energy", "ranges", "est_pos", "est_vel", "est_quat", "detect_time",
          "seen_time")
FLAGS = ("alive", "detected", "team_detected", "failed")


def scenario():
    """The paper scenario with every disturbance on and failures that strike in the flight."""
    from toolkit.perf.disturb import ALL_ON
    from toolkit.scenario import scenario_from_dict
    from toolkit.scenario.loading import read_yaml

    path = ROOT / "scenarios" / "paper.yaml"
    data = read_yaml(path)
    section = copy.deepcopy(ALL_ON)
    section["faults"] = {"scheduled": [{"uav": 2, "at_s": 7.0}], "rate_per_s": 0.02}
    section["sensing"]["false_detection_rate"] = 0.1
    section["sensing"]["detection_probability"] = 0.3  # misses decide each detection's time
    section["motors"]["efficiency"].append({"uav": 1, "factor": 0.95, "from_s": 3.0})
    data["disturbances"] = section
    return scenario_from_dict(data, path)


def record() -> dict[str, np.ndarray]:
    """Fly the batch (seeds 0, 1, 2) to the targets and around them; return field -> (S, ...)
    and ``events`` (the copies' event lists as text)."""
    from toolkit.sim.control import CommandLevel, Commands
    from toolkit.sim.simulation import BatchSimulation

    sim = BatchSimulation(scenario(), [0, 1, 2])
    n = sim.n_uavs
    starts = np.array([u.position[:2] for u in sim.scenario.uavs.starts])
    rows: dict[str, list[np.ndarray]] = {f: [] for f in (*FLOATS, *FLAGS)}
    restarts = {step: (copies, seeds) for step, copies, seeds in RESTARTS}
    for step in range(STEPS):
        # each copy climbs to 9 m over its start, then UAV 0 circles 0.3 m around the first
        # target (down at 6 m within 3 m of it), UAV 1 around the last at 9 m, and UAV 2,
        # leaving 2 s later, over UAV 0 at 9.5 m (in its wake)
        goal = sim.target_pos[:, [0, -1, 0], :2] + 0.3 * np.stack(
            [np.sin(step / 3 + np.arange(n)), np.cos(step / 3 + np.arange(n))], axis=-1)
        near = np.linalg.norm(sim.pos[:, 0, :2] - goal[:, 0], axis=-1) < 3.0
        climbing = sim.step_counts[:, None] < np.array([8, 8, 16])
        values = np.zeros((3, n, 4))
        values[..., :2] = np.where(climbing[..., None], starts, goal)
        values[..., 2] = np.where(climbing, 9.0, [9.0, 9.0, 9.5])
        values[near, 0, 2] = 6.0
        values[..., 3] = np.nan
        level = CommandLevel.POSITION
        sim.step(Commands(np.full((3, n), int(level)), values))
        if step in restarts:
            sim.reset_copies(*restarts[step])
        if step % EVERY == EVERY - 1:
            seen = sim.sensed
            view = {"pos": sim.pos, "vel": sim.vel, "energy": sim.energy, "ranges": sim.ranges,
                    "est_pos": seen.pos, "est_vel": seen.vel, "est_quat": seen.quat,
                    "detect_time": sim.detect_time, "seen_time": seen.seen_time,
                    "alive": sim.alive, "detected": sim.detected,
                    "team_detected": seen.detected, "failed": sim.failed}
            for f, value in view.items():
                rows[f].append(np.array(value))
    out = {f: np.stack(v) for f, v in rows.items()}
    out["events"] = np.array(repr(sim.events))
    return out


if __name__ == "__main__":
    GOLDEN.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(GOLDEN, **record())
    print(f"wrote {GOLDEN}")
