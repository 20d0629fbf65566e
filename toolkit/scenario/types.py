"""Building blocks of the scenario models: strict finite number types, the frozen base, and
the error a cross-field check raises."""

from __future__ import annotations

from typing import Annotated, Any

from pydantic import AfterValidator, BaseModel, ConfigDict, Field, StrictStr

__all__ = [
    "Ident",
    "Interval",
    "NonNegative",
    "NonNegativeInt",
    "Positive",
    "PositiveInt",
    "PositiveVec3",
    "Real",
    "ScenarioCheckError",
    "ScenarioModel",
    "Vec2",
    "Vec3",
    "at_most",
    "ordered",
]

Real = Annotated[float, Field(strict=True, allow_inf_nan=False)]
"""A finite float (NaN and inf rejected); ints are accepted, text and booleans are not."""
Positive = Annotated[float, Field(strict=True, allow_inf_nan=False, gt=0.0)]
"""A finite float > 0."""
NonNegative = Annotated[float, Field(strict=True, allow_inf_nan=False, ge=0.0)]
"""A finite float >= 0."""
Vec2 = Annotated[tuple[Real, ...], Field(min_length=2, max_length=2)]
"""Two finite floats."""
Vec3 = Annotated[tuple[Real, ...], Field(min_length=3, max_length=3)]
"""Three finite floats."""
PositiveVec3 = Annotated[tuple[Positive, ...], Field(min_length=3, max_length=3)]
"""Three finite floats > 0."""
Interval = Annotated[tuple[Real, ...], Field(min_length=2, max_length=2)]
"""``[min, max]`` as two finite floats."""
PositiveInt = Annotated[int, Field(strict=True, ge=1)]
"""A whole number >= 1."""
NonNegativeInt = Annotated[int, Field(strict=True, ge=0)]
"""A whole number >= 0."""
Ident = Annotated[StrictStr, Field(min_length=1)]
"""A non-empty text id."""


class ScenarioCheckError(ValueError):
    """A cross-field check that failed, with the field path it concerns."""

    def __init__(self, field: str, reason: str) -> None:
        self.field = field
        self.reason = reason
        super().__init__(f"{field}: {reason}")


class ScenarioModel(BaseModel):
    """Base of every scenario model: frozen, unknown keys rejected, field docstrings kept."""

    model_config = ConfigDict(
        frozen=True, extra="forbid", use_attribute_docstrings=True, validate_default=True
    )


def ordered(value: tuple[float, ...]) -> tuple[float, ...]:
    """Check that an interval is written ``[min, max]`` with min < max."""
    if not value[0] < value[1]:
        raise ValueError(f"min must be < max, got [{value[0]}, {value[1]}]")
    return value


def at_most(limit: float, reason: str) -> tuple[Any, Any]:
    """Annotated metadata of a physical upper bound: the schema shows ``maximum: limit`` and
    ``bound_reason: reason`` (the field reference prints both) and a larger value is refused
    with ``reason``, e.g.
    ``Annotated[NonNegative, *at_most(30.0, "beyond it no multirotor of this class flies")]``."""

    def check(value: float) -> float:
        if value > limit:
            raise ValueError(f"must be <= {limit:g} ({reason}), got {value!r}")
        return value

    schema = {"maximum": limit, "bound_reason": reason}
    return Field(json_schema_extra=schema), AfterValidator(check)
