"""Scenario files: the typed schema of a reconnaissance world, its checks and its loader.

The package is plain data and imports no physics. Its modules, from the bottom up:

- :mod:`~toolkit.scenario.types`: strict finite number types, the frozen base model and
  :class:`ScenarioCheckError`;
- :mod:`~toolkit.scenario.settings`: the reward, env and assignment sections;
- :mod:`~toolkit.scenario.models`: the sections of the world and :class:`Scenario`;
- :mod:`~toolkit.scenario.airframes`: the airframe presets a scenario may name, and their radii;
- :mod:`~toolkit.scenario.checks`: the cross-field checks (geometry, ids, timing ratios);
- :mod:`~toolkit.scenario.loading`: :func:`load_scenario` and :func:`scenario_from_dict`,
  which read, validate and check, and turn any failure into one located ScenarioError;
- :mod:`~toolkit.scenario.reference`: the generated field reference (docs/scenario-reference.md).
"""

from toolkit.scenario.loading import load_scenario, scenario_from_dict
from toolkit.scenario.models import (
    MEMORY_SOURCE,
    ArenaConfig,
    BoxObstacle,
    CameraConfig,
    ConstantVelocityMotion,
    CylinderObstacle,
    Motion,
    Obstacle,
    ObstacleConfig,
    RangeSensorConfig,
    ReportConfig,
    Scenario,
    StartPose,
    StaticMotion,
    TargetConfig,
    TimingConfig,
    UavConfig,
    WaypointMotion,
)
from toolkit.scenario.settings import AssignmentConfig, EnvConfig, RewardConfig, RewardWeights
from toolkit.scenario.types import ScenarioCheckError

__all__ = [
    "MEMORY_SOURCE",
    "ArenaConfig",
    "AssignmentConfig",
    "BoxObstacle",
    "CameraConfig",
    "ConstantVelocityMotion",
    "CylinderObstacle",
    "EnvConfig",
    "Motion",
    "Obstacle",
    "ObstacleConfig",
    "RangeSensorConfig",
    "ReportConfig",
    "RewardConfig",
    "RewardWeights",
    "Scenario",
    "ScenarioCheckError",
    "StartPose",
    "StaticMotion",
    "TargetConfig",
    "TimingConfig",
    "UavConfig",
    "WaypointMotion",
    "load_scenario",
    "scenario_from_dict",
]
