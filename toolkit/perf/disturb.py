"""Perf provider: the cost of the disturbances, as the real-time factor on the paper scenario
with every part on over the same factor without them, measured in one run.

The ratio is taken on the CPU time of the simulating thread: on a shared machine another
process's load stretches wall time by whatever it happens to be while each episode runs, and
pairing calm and disturbed episodes does not cancel that: beside a two-process training run
on two cores, two runs gave wall-time ratios of 1.02 and 0.75 where their CPU-time ratios
were 0.80 and 0.82. The wall-time ratio is reported beside it.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from toolkit.perf import Figure

PAIRS = 7
"""Calm/disturbed episode pairs measured."""

ALL_ON: dict[str, Any] = {
    "wind": {"mean": [4.0, 2.0, 0.0], "turbulence": {"enabled": True}},
    "ground_effect": {"enabled": True},
    "downwash": {"enabled": True},
    "motors": {"noise_std": 0.05,
               "efficiency": [{"uav": 0, "motor": 1, "factor": 0.9, "from_s": 5.0}]},
    # a failure rate too low to strike: the checks run every sensor period, but every
    # episode keeps its three UAVs, so both sides fly as long (a scheduled failure must fall
    # inside the episode, where it would end a UAV's flight)
    "faults": {"scheduled": [], "rate_per_s": 1e-9},
    "sensing": {"position_std": 0.2, "velocity_std": 0.1, "attitude_std_deg": 1.0,
                "range_dropout": 0.05, "detection_probability": 0.9,
                "false_detection_rate": 0.01},
}
"""The paper scenario's ``disturbances`` section with every part on."""


def measure() -> list[Figure]:
    """Return ``sim_realtime_factor_disturbed`` and its ratio to the calm factor."""
    from toolkit.perf.sim import PAPER, _fly
    from toolkit.scenario import load_scenario, scenario_from_dict
    from toolkit.scenario.loading import read_yaml

    calm = load_scenario(PAPER)
    data = read_yaml(PAPER)
    data["disturbances"] = ALL_ON
    windy = scenario_from_dict(data, PAPER)
    _fly(1, calm)  # compile and warm caches
    _fly(1, windy)
    cpu: dict[str, list[float]] = {"calm": [], "windy": []}
    wall: dict[str, list[float]] = {"calm": [], "windy": []}
    for _ in range(PAIRS):  # interleaved pairs, so a burst of machine load hits both alike
        for name, scenario in (("calm", calm), ("windy", windy)):
            sim_s, wall_s, cpu_s = _fly(1, scenario)
            cpu[name].append(sim_s / cpu_s)
            wall[name].append(sim_s / wall_s)
    ratio = float(np.median(np.array(cpu["windy"]) / np.array(cpu["calm"])))
    wall_ratio = float(np.median(np.array(wall["windy"]) / np.array(wall["calm"])))
    calm_factor, windy_factor = float(np.median(cpu["calm"])), float(np.median(cpu["windy"]))
    how = (f"median of {PAIRS} paper-scenario episodes, scripted sweep, each paired with a "
           "calm one flown just before it; simulated s / CPU s of the simulating thread; "
           "every disturbance on (toolkit.perf.disturb.ALL_ON: Dryden wind, ground effect, "
           "downwash, motor noise and a loss, fault checks, sensing errors)")
    return [
        Figure("sim_realtime_factor_disturbed", windy_factor, "x real time", how),
        Figure("disturbed_over_calm_realtime", ratio, "ratio",
               "median over the pairs of the disturbed episode's real-time factor over the calm "
               f"one's, on CPU time, in the same run (median calm factor here: "
               f"{calm_factor:.1f} x real time per CPU second)"),
        Figure("disturbed_over_calm_realtime_wall", wall_ratio, "ratio",
               "the same ratio on wall time, which other load on the machine moves"),
    ]
