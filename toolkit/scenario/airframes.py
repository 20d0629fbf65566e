"""The airframes a scenario may name, with the one number the schema's checks need.

The schema is plain data and imports no physics: ``uavs.airframe`` is checked against this
table, and the start-pose and ceiling checks keep :data:`AIRFRAME_RADII` clear. Each radius
is that of the sphere enclosing the airframe (arm length plus propeller radius) and must
equal ``toolkit.sim.quadrotor.for_preset(name).collision_radius``; a test holds the two
tables together.
"""

from __future__ import annotations

from toolkit.scenario.types import ScenarioCheckError

__all__ = ["AIRFRAME_RADII", "airframe_radius"]

AIRFRAME_RADII: dict[str, float] = {
    "airsim_generic": 0.3418,  # arm 0.2275 m + propeller radius 0.1143 m
    "airsim_flamewheel": 0.3393,  # arm 0.225 m + propeller radius 0.1143 m
}
"""Collision radius of each airframe preset, m."""


def airframe_radius(name: str) -> float:
    """Collision radius of an airframe preset, m; ScenarioCheckError for an unknown name."""
    try:
        return AIRFRAME_RADII[name]
    except KeyError:
        known = ", ".join(sorted(AIRFRAME_RADII))
        raise ScenarioCheckError(
            "uavs.airframe", f"unknown airframe {name!r}; known presets: {known}"
        ) from None
