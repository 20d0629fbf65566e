"""Disturbances past their physical limits are refused with the file, the field and the
reason; values at the limits load; the field reference states every bound and its reason."""

from __future__ import annotations

from typing import Any

import pytest
from scenario_cases import accept, reject

from toolkit.scenario.reference import render

#: (edit of ``disturbances``, field path, part of the reason) for values past the limits.
PAST: list[tuple[dict[str, Any], str, str]] = [
    ({"wind": {"mean": [1e6, 0.0, 0.0]}}, "disturbances.wind.mean", "horizontal speed 1e+06"),
    ({"wind": {"mean": [1e300, 0.0, 0.0]}}, "disturbances.wind.mean", "at most 30"),
    ({"wind": {"mean": [25.0, 25.0, 0.0]}}, "disturbances.wind.mean", "horizontal speed 35.35"),
    ({"wind": {"mean": [0.0, 0.0, 50.0]}}, "disturbances.wind.mean", "vertical speed 50"),
    ({"wind": {"mean": [0.0, 0.0, -10.5]}}, "disturbances.wind.mean", "vertical speed 10.5"),
    ({"wind": {"turbulence": {"enabled": True, "w20": 1e6}}},
     "disturbances.wind.turbulence.w20", "severe turbulence"),
    ({"wind": {"turbulence": {"enabled": True, "altitude": 1e9}}},
     "disturbances.wind.turbulence.altitude", "1000 ft"),
    ({"wind": {"turbulence": {"enabled": True, "airspeed": 51.0}}},
     "disturbances.wind.turbulence.airspeed", "must be <= 50"),
    ({"motors": {"noise_std": 1e6}}, "disturbances.motors.noise_std", "negative in 2.3 %"),
    ({"ground_effect": {"enabled": True, "min_height_ratio": 11.0}},
     "disturbances.ground_effect.min_height_ratio", "the effect is off"),
    ({"downwash": {"enabled": True, "k1": 2e5}}, "disturbances.downwash.k1", "must be <= 100000"),
    ({"downwash": {"enabled": True, "k2": -11.0}}, "disturbances.downwash.k2", ">= -10"),
    ({"downwash": {"enabled": True, "max_horizontal": 1e4}},
     "disturbances.downwash.max_horizontal", "no rotor wake"),
    ({"faults": {"rate_per_s": 2.0}}, "disturbances.faults.rate_per_s", "first seconds"),
    ({"faults": {"scheduled": [{"uav": 0, "at_s": 1e9}]}},
     "disturbances.faults.scheduled[0].at_s", "after the episode ends"),
    ({"motors": {"efficiency": [{"uav": 1, "factor": 0.5, "from_s": 1e4}]}},
     "disturbances.motors.efficiency[0].from_s", "never happen"),
    ({"sensing": {"position_std": 11.0}}, "disturbances.sensing.position_std", "GNSS"),
    ({"sensing": {"velocity_std": 1e3}}, "disturbances.sensing.velocity_std", "<= 10"),
    ({"sensing": {"attitude_std_deg": 90.0}}, "disturbances.sensing.attitude_std_deg", "tilt"),
    ({"sensing": {"false_detection_rate": 25.0}},
     "disturbances.sensing.false_detection_rate", "20 per second"),
]

#: The same fields at their limits: accepted.
AT_LIMIT: dict[str, Any] = {
    "wind": {"mean": [18.0, -24.0, 10.0],
             "turbulence": {"enabled": True, "w20": 30.0, "altitude": 304.8, "airspeed": 50.0}},
    "motors": {"noise_std": 0.5},
    "ground_effect": {"enabled": True, "min_height_ratio": 10.0},
    "downwash": {"enabled": True, "k1": 1e5, "k2": 10.0, "k3": -10.0, "max_horizontal": 100.0},
    "faults": {"rate_per_s": 1.0},
    "sensing": {"position_std": 10.0, "velocity_std": 10.0, "attitude_std_deg": 45.0,
                "false_detection_rate": 20.0},
}


@pytest.mark.parametrize(("section", "field", "reason"), PAST, ids=[p[1] for p in PAST])
def test_disturbance_past_its_limit_is_refused(section: dict, field: str, reason: str) -> None:
    reject(lambda data: data.update(disturbances=section), field, reason)


def test_disturbances_at_their_limits_load() -> None:
    scenario = accept(lambda data: data.update(disturbances=AT_LIMIT))
    assert scenario.disturbances.wind.mean == (18.0, -24.0, 10.0)
    assert scenario.disturbances.motors.noise_std == 0.5


def test_reference_states_each_bound_with_its_reason() -> None:
    text = render()
    for line in ("| `w20` | number or null | None | ≥ 0.0, ≤ 30.0 |",
                 "| `noise_std` | number | 0.0 | ≥ 0.0, ≤ 0.5 |",
                 "| `altitude` | number or null | None | > 0.0, ≤ 304.8 |"):
        assert line in text
    assert "Upper bound 304.8: the low-altitude form" in text
    assert "horizontal speed 30 m/s" in text and "vertical speed 10 m/s" in text
