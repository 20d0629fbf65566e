"""Perf provider: the cost of the disturbances, as the real-time factor on the paper scenario
with every part on over the same factor without them, measured in one run."""

from __future__ import annotations

from typing import Any

from toolkit.perf import Figure

ALL_ON: dict[str, Any] = {
    "wind": {"mean": [4.0, 2.0, 0.0], "turbulence": {"enabled": True}},
    "ground_effect": {"enabled": True},
    "downwash": {"enabled": True},
    "motors": {"noise_std": 0.05,
               "efficiency": [{"uav": 0, "motor": 1, "factor": 0.9, "from_s": 5.0}]},
    # a failure after the episode's end and a rate too low to strike: the checks run every
    # sensor period, but every episode keeps its three UAVs, so both sides fly as long
    "faults": {"scheduled": [{"uav": 2, "at_s": 1000.0}], "rate_per_s": 1e-9},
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
    calm_sim = calm_wall = windy_sim = windy_wall = 0.0
    for _ in range(3):  # interleaved, so drifts of the machine's load hit both alike
        s, w = _fly(1, calm)
        calm_sim, calm_wall = calm_sim + s, calm_wall + w
        s, w = _fly(1, windy)
        windy_sim, windy_wall = windy_sim + s, windy_wall + w
    calm_factor = calm_sim / calm_wall
    windy_factor = windy_sim / windy_wall
    how = ("3 paper-scenario episodes each, scripted sweep, interleaved with the calm ones; "
           "every disturbance on (toolkit.perf.disturb.ALL_ON: Dryden wind, ground effect, "
           "downwash, motor noise and a loss, fault checks, sensing errors)")
    return [
        Figure("sim_realtime_factor_disturbed", windy_factor, "x real time", how),
        Figure("disturbed_over_calm_realtime", windy_factor / calm_factor, "ratio",
               "sim_realtime_factor with every disturbance on over the calm paper scenario's, "
               "in the same run (the calm factor here: "
               f"{calm_factor:.1f} x real time)"),
    ]
