"""Scenario sections that configure the learning and planning layers: reward, env, assignment."""

from __future__ import annotations

from typing import Literal

from pydantic import StrictBool, field_validator, model_validator

from toolkit.scenario.types import (
    NonNegative,
    NonNegativeInt,
    Positive,
    PositiveInt,
    Real,
    ScenarioModel,
)

__all__ = [
    "LITERAL_ENV",
    "LITERAL_REWARD",
    "AssignmentConfig",
    "EnvConfig",
    "RewardConfig",
    "RewardProfile",
    "RewardWeights",
]

RewardProfile = Literal["learnable", "literal"]
"""``learnable``: the defaults measured to let the learners learn (docs/learning.md);
``literal``: paper Eqs. 23 and 26-32 with the numbers the paper gives (or 1 where it gives none)."""

#: The reward fields whose ``literal`` value differs from the ``learnable`` default.
LITERAL_REWARD: dict[str, object] = {
    "weights": {"safe": 1.0, "priority": 1.0, "speed": 1.0, "guide": 1.0, "finish": 1.0},
    "teammate_distance_factor": 0.1,
    "finish_reward": 10.0,
    "finish_split": "value_share",
    "priority_gain": 1.0,
    "priority_split": "value",
    "priority_when_done": "stop",
    "separation_gain": 0.0,
    "priority_distance": "straight",
}

#: The env fields whose ``literal`` value differs from the ``learnable`` default.
LITERAL_ENV: dict[str, object] = {"task_allocation": "order"}


def fill_profile(data: object, literal: dict[str, object]) -> object:
    """``data`` with every key of ``literal`` that it does not set filled in (a mapping only).

    A partial ``weights`` mapping keeps the keys it sets and takes the rest from ``literal``.
    """
    if not isinstance(data, dict):
        return data
    filled = dict(data)
    for key, value in literal.items():
        if key not in filled:
            filled[key] = value
        elif isinstance(value, dict) and isinstance(filled[key], dict):
            filled[key] = {**value, **filled[key]}
    return filled



class RewardWeights(ScenarioModel):
    """Weights e1..e5 of the reward terms (paper Eq. 26; the paper gives none: ``literal`` = 1)."""

    safe: Real = 1.0
    """e1, weight of r_safe."""
    priority: Real = 1.0
    """e2, weight of r_priority."""
    speed: Real = 0.1
    """e3, weight of r_speed (0.1: at 1, cruising paid as much as detecting)."""
    guide: Real = 0.02
    """e4, weight of r_guide (0.02: at 1, hovering between two reports paid more than
    detecting, which ends the episode)."""
    finish: Real = 1.0
    """e5, weight of r_finish."""


class RewardConfig(ScenarioModel):
    """Numbers of the reward (paper Eqs. 26-32) that the paper leaves open or states.

    The defaults are the ``learnable`` profile; ``profile: literal`` fills every field the file
    does not set with :data:`LITERAL_REWARD` instead (the paper's own numbers).
    """

    profile: RewardProfile = "learnable"
    """Which defaults fill the fields this section does not set (and ``env.task_allocation``'s):
    ``learnable`` (measured in docs/learning.md) or ``literal`` (paper Eqs. 23, 26-32)."""
    weights: RewardWeights = RewardWeights()
    """Term weights e1..e5."""
    collision_penalty: Real = -5.0
    """r_collision when too close to an obstacle, a teammate or a target (per step)."""
    out_of_bounds_penalty: Real = -10.0
    """r_out when outside the arena (per step)."""
    target_proximity_penalty: Real = -1.0
    """Penalty for coming within a target's threat radius (counter-reconnaissance), per step."""
    obstacle_distance: Positive = 1.0
    """d_obstacle: horizontal distance to an obstacle that counts as a collision, m."""
    teammate_distance_factor: Positive = 1.0
    """A teammate closer than factor × safety_distance counts as a collision (Eq. 31 says 0.1,
    which with a 1 m d_safe fires only after two airframes touch)."""
    target_distance: Positive = 1.0
    """3-D distance to a target's true position that counts as a collision, m (3-D: the
    camera must pass right over a target to detect it)."""
    speed_gain: Real = 0.03
    """r_speed = speed_gain × |v_xy| (m/s) when not flying back towards −x −y."""
    backward_penalty: Real = -0.1
    """r_speed when v_x < 0 and v_y < 0."""
    guide_distance_scale: Positive = 10.0
    """The 10 in r_guide = max(0, M − Σ_j |P_i − P̂_j| / (10·M))."""
    finish_reward: Real = 200.0
    """r_finish paid once per target first detected (scaled as ``finish_split`` says)."""
    finish_split: Literal["value_share", "flat"] = "flat"
    """r_finish per target: finish_reward × value / Σ value, or finish_reward for every target."""
    priority_gain: Real = 5.0
    """Scale of r_priority (approach to the UAV's value group's targets)."""
    priority_split: Literal["value", "flat"] = "flat"
    """r_priority per target: priority_gain × value / max value, or priority_gain (flat)."""
    priority_when_done: Literal["stop", "others"] = "others"
    """Once the UAV's value group has detected its targets: r_priority stops (0), or pulls
    towards the nearest target still undetected by the team (``others``)."""
    loss_penalty: Real = 0.0
    """Paid once when a UAV is lost (crash or leaving the arena), on top of Eqs. 31-32."""
    separation_gain: NonNegative = 20.0
    """Not in the paper (0: off, as ``literal`` has it). Potential-based teammate separation
    in r_safe: with Φ_i = −gain · Σ_k max(0, 1 − d_ik / separation_distance) over the
    teammates alive at the step's start (3-D distances), r_separation = Φ_i(end) − Φ_i(start):
    closing in on a teammate costs as it happens, moving apart pays it back."""
    separation_distance: Positive = 3.0
    """Range of the separation potential, m (3 m: about the distance two UAVs closing at
    cruise speed need to turn away)."""
    priority_distance: Literal["straight", "geodesic"] = "geodesic"
    """r_priority's distance to a report: the horizontal straight line, or the shortest
    horizontal path at cruise altitude keeping ``priority_clearance`` from obstacles."""
    priority_clearance: Positive | None = 2.0
    """Horizontal clearance from obstacles of the ``geodesic`` path, m (null:
    ``obstacle_distance``). 2 m, more than ``obstacle_distance``, leaves the pulled route some
    room for the airframe's overshoot before r_collision's margin begins."""
    backward_speed_threshold: NonNegative = 0.1
    """r_speed's backward test: both v_x and v_y below −threshold, m/s (ignores hover jitter)."""

    @model_validator(mode="before")
    @classmethod
    def _profile_defaults(cls, data: object) -> object:
        """With ``profile: literal``, the fields not set take the paper's own numbers."""
        if isinstance(data, dict) and data.get("profile") == "literal":
            return fill_profile(data, LITERAL_REWARD)
        return data


class EnvConfig(ScenarioModel):
    """Settings of the multi-agent environment built on the simulation."""

    coverage_window: PositiveInt = 9
    """Edge of the local coverage-history window in the observation, cells; odd."""
    lose_on_collision: StrictBool = True
    """Whether a UAV that collides is removed (alive = False)."""
    end_on_loss: StrictBool = False
    """Whether losing any UAV ends the episode."""
    body_rate_scale: Positive = 3.141592653589793
    """Body rate that maps to 1 in the observation, rad/s."""
    outside_cell_value: Real = -1.0
    """Value of coverage-window cells that lie outside the arena (scouted = 1, not = 0)."""
    obs_clip: Positive = 5.0
    """Every observation and state value is clipped to ±obs_clip (the spaces' bounds)."""
    task_allocation: Literal["order", "nearest"] = "nearest"
    """Which UAVs form the high-value group (Eq. 23 task flag, see
    :func:`toolkit.envs.reward.task_flags`): the first ones in ``uavs.starts`` order, or the
    split with the least total start-to-target distance (no crossing routes)."""
    teammate_near_scale: NonNegative = 0.0
    """0: teammates' relative positions Δ divided by the arena extent; s > 0 (m): Δ / (|Δ| + s),
    fine near a teammate (slope 1/s) and saturating towards unit length far away."""
    observation: Literal["eq22", "entities"] = "eq22"
    """``eq22``: the paper's flat vector, whose length depends on the team and target
    counts; ``entities``: teammates, targets and the nearest obstacles as padded sets of
    per-entity rows with a mask, of one length for every world up to the maxima below (the
    layouts: docs/learning.md)."""
    max_teammates: NonNegativeInt = 9
    """``entities``: rows of the teammate set (at least the team size − 1)."""
    max_targets: NonNegativeInt = 10
    """``entities``: rows of the target set (at least the number of targets)."""
    max_obstacles: NonNegativeInt = 4
    """``entities``: rows of the obstacle set: the nearest ones, fewer where there are fewer."""
    actions: Literal["discrete", "continuous"] = "discrete"
    """``discrete``: each UAV picks one of the paper's 9 manoeuvres (Fig. 7);
    ``continuous``: each UAV sends a ``Box(-1, 1, (4,))`` command ``(vx, vy, altitude, yaw
    rate)`` mapped to the same velocity-and-altitude set-points (the scaling:
    :mod:`toolkit.envs.actions`, docs/learning.md)."""
    altitude_span: NonNegative = 2.0
    """``continuous``: the altitude value a ∈ [−1, 1] commands cruise_altitude + a ·
    altitude_span, m."""
    max_yaw_rate: Positive = 1.0
    """``continuous``: the yaw-rate value r ∈ [−1, 1] turns the heading at r · max_yaw_rate,
    rad/s (the flight controller's own limit, 2 rad/s, caps it)."""

    @field_validator("coverage_window")
    @classmethod
    def _odd(cls, value: int) -> int:
        """The window is centred on the UAV's cell, so its edge is odd."""
        if value % 2 == 0:
            raise ValueError(f"must be odd (the window is centred on the UAV), got {value}")
        return value


class AssignmentConfig(ScenarioModel):
    """Settings of the target assignment (paper Eq. 16)."""

    cost: Literal["length", "energy"] = "length"
    """Cost of sending a UAV to a target: path length (m) or energy (J)."""
    objective: Literal["weighted", "maxmin"] = "weighted"
    """``weighted``: maximise Σ gain − λ·cost; ``maxmin``: maximise the worst UAV's net gain."""
    cost_weight: NonNegative = 0.01
    """λ in gain − λ·cost."""
