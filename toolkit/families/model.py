"""The typed schema of a family file: a base scenario, distributions, layout rules, splits.

A family file (``scenarios/families/*.yaml``)::

    name: clutter                     # text, required
    description: "..."                # text [""]
    base: forest                      # a scenario name, a path (relative to this file) or
                                      # an inline mapping of scenario sections
    seed: 0                           # mixed into every draw's random stream [0]
    splits: {train: [0, 1000], test: [1000, 1100]}   # disjoint index ranges [start, end)
    parameters:                       # what varies; each a number, {uniform: [lo, hi]},
      obstacle_count: {integers: [20, 40]}            # {integers: [lo, hi]} (inclusive)
      obstacle_radius: {uniform: [0.4, 1.0]}          # or {choice: [a, b, ...]}
    obstacles: {kind: cylinders, min_gap: 2.0}        # layout rules (not drawn)
    team: {start_area: {x: [1.5, 7.5], y: [1.5, 7.5]}}
    targets: {classes: {...}, min_start_distance: 10.0}
    validity: {margin: 0.3, wall_margin: 0.5, grid_step: 0.2, max_tries: 200}
    env: {observation: entities}      # fields that replace the base's env section ones
    sweep: {obstacle_count: [0, 10, 20, 30], report_sigma: [0.5, 2, 5, 10]}

Parameters left out keep the base scenario's value. Every model is frozen and rejects
unknown keys, so a misspelt key is an error that names the field.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import Field, StrictStr, field_validator, model_validator

from toolkit.scenario.types import (
    Ident,
    Interval,
    NonNegative,
    NonNegativeInt,
    Positive,
    PositiveInt,
    Real,
    ScenarioCheckError,
    ScenarioModel,
    ordered,
)

__all__ = [
    "PARAMETERS",
    "Distribution",
    "Family",
    "ObstacleLayout",
    "TargetClass",
    "TargetLayout",
    "TeamLayout",
    "Validity",
]


class Distribution(ScenarioModel):
    """One drawn quantity: a fixed value, a uniform range, whole numbers, or a choice."""

    kind: Literal["fixed", "uniform", "integers", "choice"]
    """How the value is drawn."""
    values: tuple[float, ...]
    """The fixed value, ``[lo, hi]`` of a range, or the values to choose from."""

    @property
    def low(self) -> float:
        """The smallest value the distribution can give."""
        return min(self.values)

    @property
    def high(self) -> float:
        """The largest value the distribution can give."""
        return max(self.values)


def _number(value: Any) -> bool:
    """Whether ``value`` is a plain int or float (not a bool)."""
    return isinstance(value, (int, float)) and not isinstance(value, bool)


_DIST_FORMS = "a number, {uniform: [lo, hi]}, {integers: [lo, hi]} or {choice: [a, b, ...]}"


def parse_distribution(value: Any) -> dict[str, Any]:
    """Turn a written distribution into ``{kind, values}``; ValueError names what is wrong."""
    if isinstance(value, dict) and set(value) == {"kind", "values"}:
        return value
    if _number(value):
        return {"kind": "fixed", "values": (float(value),)}
    if not isinstance(value, dict) or len(value) != 1:
        raise ValueError(f"expected {_DIST_FORMS}, got {value!r}")
    (kind, arg), = value.items()
    if kind not in ("uniform", "integers", "choice"):
        raise ValueError(f"unknown distribution {kind!r}; expected {_DIST_FORMS}")
    if not isinstance(arg, list) or not arg or not all(_number(v) for v in arg):
        raise ValueError(f"{kind}: expected a list of numbers, got {arg!r}")
    if kind in ("uniform", "integers"):
        if len(arg) != 2 or not arg[0] <= arg[1]:
            raise ValueError(f"{kind}: expected [lo, hi] with lo <= hi, got {arg!r}")
        if kind == "integers" and not all(float(v).is_integer() for v in arg):
            raise ValueError(f"integers: bounds must be whole numbers, got {arg!r}")
    return {"kind": kind, "values": tuple(float(v) for v in arg)}


#: Every parameter a family may vary: (lowest, highest, whole number?, one-line meaning).
#: ``per obstacle`` ones are drawn anew for each obstacle; the others once per draw.
PARAMETERS: dict[str, tuple[float, float, bool, str]] = {
    "arena_size": (5.0, 1000.0, False, "side of the square arena, m"),
    "episode_steps": (1, 100000, True, "decision steps per episode (timing.max_steps)"),
    "team_size": (1, 63, True, "UAVs in the team"),
    "target_count": (1, 200, True, "targets (overrides targets_per_uav)"),
    "targets_per_uav": (0.01, 20.0, False, "targets per UAV, rounded (at least 1)"),
    "high_share": (0.0, 1.0, False, "share of high-value targets"),
    "report_sigma": (0.0, 100.0, False, "report uncertainty of every target, m"),
    "threat_scale": (0.0, 10.0, False, "factor on each class's threat radius"),
    "moving_share": (0.0, 1.0, False, "share of targets that move"),
    "target_speed": (0.0, 20.0, False, "speed of a moving target, m/s"),
    "obstacle_count": (0, 2000, True, "obstacles (cylinders, boxes, mixed)"),
    "obstacle_fill": (0.0, 0.6, False, "share of the arena's ground under obstacles"),
    "obstacle_radius": (0.05, 50.0, False, "cylinder radius, m (per obstacle)"),
    "obstacle_height": (0.1, 500.0, False, "obstacle height, m (per obstacle)"),
    "box_side": (0.1, 100.0, False, "box side length, m (per obstacle, each side)"),
    "block_size": (1.0, 200.0, False, "street grid: building block side, m"),
    "street_width": (1.0, 100.0, False, "street grid: street width, m"),
    "wind_speed": (0.0, 30.0, False, "mean horizontal wind, m/s"),
    "wind_direction_deg": (-360.0, 360.0, False, "direction the wind blows to, deg"),
    "turbulence_w20": (0.0, 30.0, False, "Dryden turbulence W20, m/s (0: off)"),
    "detection_probability": (0.0, 1.0, False, "camera detection probability per period"),
    "failure_rate": (0.0, 1.0, False, "random UAV failures per UAV per flight second"),
}

PER_OBSTACLE = frozenset({"obstacle_radius", "obstacle_height", "box_side"})
"""Parameters drawn for each obstacle rather than once per draw."""


def _check_range(name: str, dist: Distribution, where: str) -> None:
    """A parameter's distribution stays inside the parameter's own limits."""
    lo, hi, whole, meaning = PARAMETERS[name]
    if dist.low < lo or dist.high > hi:
        raise ScenarioCheckError(
            where, f"{name} ({meaning}) must lie in [{lo:g}, {hi:g}], got "
            f"[{dist.low:g}, {dist.high:g}]")
    if whole and not all(float(v).is_integer() for v in dist.values):
        raise ScenarioCheckError(where, f"{name} is a whole number, got {list(dist.values)}")
    if whole and dist.kind == "uniform":
        raise ScenarioCheckError(where, f"{name} is a whole number: use {{integers: [lo, hi]}}")


class Parameters(ScenarioModel):
    """The drawn quantities; a left-out parameter keeps the base scenario's value."""

    arena_size: Distribution | None = None
    """Side of the square arena, m (rounded to the base's coverage cell)."""
    episode_steps: Distribution | None = None
    """Decision steps per episode (``timing.max_steps``)."""
    team_size: Distribution | None = None
    """UAVs in the team."""
    target_count: Distribution | None = None
    """Targets; overrides ``targets_per_uav``."""
    targets_per_uav: Distribution | None = None
    """Targets per UAV (the count is rounded, at least 1)."""
    high_share: Distribution | None = None
    """Share of high-value targets (at least one target of each class when both exist)."""
    report_sigma: Distribution | None = None
    """Report uncertainty of every target, m."""
    threat_scale: Distribution | None = None
    """Factor on every class's threat radius."""
    moving_share: Distribution | None = None
    """Share of targets that patrol a route."""
    target_speed: Distribution | None = None
    """Patrol speed of a moving target, m/s."""
    obstacle_count: Distribution | None = None
    """Obstacles placed (not for ``street_grid``)."""
    obstacle_fill: Distribution | None = None
    """Share of the arena's ground under obstacles (instead of a count)."""
    obstacle_radius: Distribution | None = None
    """Cylinder radius, m, per obstacle."""
    obstacle_height: Distribution | None = None
    """Obstacle height, m, per obstacle."""
    box_side: Distribution | None = None
    """Box side length, m, per obstacle and side."""
    block_size: Distribution | None = None
    """Street grid: side of a building block, m."""
    street_width: Distribution | None = None
    """Street grid: width of a street, m."""
    wind_speed: Distribution | None = None
    """Mean horizontal wind, m/s."""
    wind_direction_deg: Distribution | None = None
    """Direction the mean wind blows to, degrees from +x."""
    turbulence_w20: Distribution | None = None
    """Dryden turbulence intensity W20, m/s; 0 leaves turbulence off."""
    detection_probability: Distribution | None = None
    """Probability that the camera reports a target in view at one sensor period."""
    failure_rate: Distribution | None = None
    """Random UAV failures per UAV per flight second."""

    @field_validator("*", mode="before")
    @classmethod
    def _parse(cls, value: Any) -> Any:
        """Read the written forms of a distribution."""
        return None if value is None else parse_distribution(value)

    @model_validator(mode="after")
    def _limits(self) -> Parameters:
        """Each parameter's range lies inside its limits."""
        for name in PARAMETERS:
            dist = getattr(self, name)
            if dist is not None:
                _check_range(name, dist, f"parameters.{name}")
        if self.obstacle_count is not None and self.obstacle_fill is not None:
            raise ScenarioCheckError("parameters.obstacle_fill",
                                     "give obstacle_count or obstacle_fill, not both")
        return self

    def given(self) -> dict[str, Distribution]:
        """The parameters the file sets, by name."""
        return {n: getattr(self, n) for n in PARAMETERS if getattr(self, n) is not None}


class Area(ScenarioModel):
    """A rectangle on the ground."""

    x: Interval
    """East extent ``[min, max]``, m."""
    y: Interval
    """North extent ``[min, max]``, m."""

    _check_x = field_validator("x")(ordered)
    _check_y = field_validator("y")(ordered)


class ObstacleLayout(ScenarioModel):
    """How obstacles are placed (fixed rules; their sizes and number are parameters)."""

    kind: Literal["none", "cylinders", "boxes", "mixed", "street_grid", "base"] = "base"
    """``base`` keeps the base scenario's obstacles; ``none`` removes them; ``cylinders``,
    ``boxes`` and ``mixed`` scatter them; ``street_grid`` builds blocks along streets."""
    box_share: Annotated[float, Field(strict=True, ge=0.0, le=1.0)] = 0.5
    """Share of boxes in a ``mixed`` layout."""
    min_gap: NonNegative = 2.0
    """Least free distance between two obstacles' footprints, m."""
    clear_start: NonNegative = 5.0
    """Least distance from the team's start area to any obstacle, m."""
    clear_target: NonNegative = 2.0
    """Least horizontal distance from a target (and its route) to any obstacle, m."""
    wall_gap: NonNegative = 0.0
    """Least distance from an obstacle's footprint to the arena walls, m."""
    place_tries: PositiveInt = 64
    """Candidate positions tried for one obstacle before the draw is rejected."""


class TeamLayout(ScenarioModel):
    """Where the team starts."""

    start_area: Area | None = None
    """Rectangle the starts are laid out in (a grid at ``spacing``); null: the base's starts
    (then ``team_size`` must not be a parameter)."""
    spacing: Positive = 2.0
    """Distance between neighbouring starts, m."""


class TargetClass(ScenarioModel):
    """What a target of one value class is worth and needs."""

    value: Positive
    """Target value."""
    required_uavs: PositiveInt = 1
    """UAVs the assignment sends."""
    threat_radius: NonNegative = 0.0
    """Threat-zone radius before ``threat_scale``, m."""


def _default_classes() -> dict[str, TargetClass]:
    """The paper's two classes: high (10) and low (1), one UAV each."""
    return {"high": TargetClass(value=10.0, threat_radius=3.0),
            "low": TargetClass(value=1.0, threat_radius=2.0)}


class TargetLayout(ScenarioModel):
    """Where targets are placed and how they move (counts and speeds are parameters)."""

    placement: Literal["base", "drawn"] = "base"
    """``base`` keeps the base's targets (parameters still set sigma, threat and motion);
    ``drawn`` places ``target_count`` targets in ``area``."""
    area: Area | None = None
    """Rectangle targets are drawn in; null: the arena less ``edge`` on every side."""
    edge: NonNegative = 2.0
    """Distance kept from the walls when ``area`` is null, m."""
    min_start_distance: NonNegative = 10.0
    """Least distance from a drawn target to the centre of the start area, m."""
    min_separation: NonNegative = 3.0
    """Least distance between two drawn targets, m."""
    classes: dict[Literal["high", "low"], TargetClass] = Field(default_factory=_default_classes)
    """Value, quorum and threat radius of each value class."""
    route_length: Positive = 6.0
    """Length of each leg of a moving target's patrol route, m."""
    route_legs: Annotated[int, Field(strict=True, ge=1, le=6)] = 2
    """Waypoints of a patrol route (it loops back to its start)."""
    motion_known: bool = False
    """Whether the team is told a moving target's route."""


class Validity(ScenarioModel):
    """How a draw is checked: the planner's clearance, the grid and the tries allowed."""

    margin: NonNegative = 0.3
    """Clearance added to the airframe radius (the planner's ``PlannerConfig.margin``), m."""
    wall_margin: NonNegative = 0.5
    """Distance kept from the walls (the planner's ``PlannerConfig.wall_margin``), m."""
    grid_step: Positive = 0.2
    """Spacing of the reachability grid, m: a corridor up to 1.71 steps wider than the
    inflated obstacles' gap may be missed, never one that is too narrow accepted."""
    max_tries: PositiveInt = 200
    """Draws tried for one index before the family is declared unsatisfiable."""


class Family(ScenarioModel):
    """A validated family file (see the module docstring)."""

    name: Ident
    """Family name; draws are named ``NAME-INDEX``."""
    description: StrictStr = ""
    """Free text."""
    base: StrictStr | dict[str, Any]
    """Base scenario: a shipped name, a path relative to the family file, or sections."""
    seed: NonNegativeInt = 0
    """Mixed into every draw's random stream (another seed, other worlds)."""
    splits: dict[Ident, tuple[NonNegativeInt, NonNegativeInt]] = Field(
        default_factory=lambda: {"train": (0, 100000), "validation": (100000, 110000),
                                 "test": (110000, 120000)})
    """Named, disjoint draw-index ranges ``[start, end)``."""
    parameters: Parameters = Parameters()
    """The drawn quantities."""
    obstacles: ObstacleLayout = ObstacleLayout()
    """Obstacle placement rules."""
    team: TeamLayout = TeamLayout()
    """Start layout."""
    targets: TargetLayout = TargetLayout()
    """Target placement and motion."""
    validity: Validity = Validity()
    """Validity checks and tries."""
    env: dict[StrictStr, Any] = {}
    """Fields of the scenario's ``env`` section that replace the base's in every draw (for
    example ``observation: entities``, so that a learner reads every world at one length);
    checked with the base as a scenario."""
    sweep: dict[StrictStr, Annotated[list[Real], Field(min_length=1)]] = {}
    """One or two parameters over a grid of values (the regime map's axes)."""

    @model_validator(mode="after")
    def _check(self) -> Family:
        """Splits disjoint, sweeps over known parameters, layouts that have what they need."""
        spans = sorted((lo, hi, name) for name, (lo, hi) in self.splits.items())
        for lo, hi, name in spans:
            if hi <= lo:
                raise ScenarioCheckError(f"splits.{name}", f"end {hi} must exceed start {lo}")
        for (lo0, hi0, a), (lo1, _, b) in zip(spans, spans[1:], strict=False):
            if lo1 < hi0:
                raise ScenarioCheckError(
                    f"splits.{b}", f"[{lo1}, ...) overlaps split {a!r} [{lo0}, {hi0})")
        if len(self.sweep) > 2:
            raise ScenarioCheckError("sweep",
                                     f"sweeps one or two parameters, got {len(self.sweep)}")
        for name, values in self.sweep.items():
            if name not in PARAMETERS:
                raise ScenarioCheckError(f"sweep.{name}", f"unknown parameter {name!r}")
            _check_range(name, Distribution(kind="choice", values=tuple(values)),
                         f"sweep.{name}")
            if len(set(values)) != len(values):
                raise ScenarioCheckError(f"sweep.{name}", "values repeat")
        kind = self.obstacles.kind
        varied = set(self.parameters.given()) | set(self.sweep)
        if kind == "street_grid" and not {"block_size", "street_width"} <= varied:
            raise ScenarioCheckError("obstacles.kind",
                                     "street_grid needs parameters block_size and street_width")
        if kind in ("cylinders", "boxes", "mixed") and not (
                {"obstacle_count", "obstacle_fill"} & varied):
            raise ScenarioCheckError("obstacles.kind",
                                     f"{kind} needs parameter obstacle_count or obstacle_fill")
        if "team_size" in varied and self.team.start_area is None:
            raise ScenarioCheckError("team.start_area",
                                     "required when team_size is a parameter")
        if self.targets.placement == "base" and (
                {"target_count", "targets_per_uav", "high_share"} & varied):
            raise ScenarioCheckError("targets.placement",
                                     "must be 'drawn' when target counts are parameters")
        return self

    def split_range(self, split: str) -> range:
        """The draw indices of a split."""
        lo, hi = self.splits[split]
        return range(lo, hi)

    @property
    def cells(self) -> list[dict[str, float]]:
        """The sweep's grid cells, each the swept parameters' values (one empty cell if none)."""
        cells: list[dict[str, float]] = [{}]
        for name, values in self.sweep.items():
            cells = [{**c, name: float(v)} for c in cells for v in values]
        return cells

