"""Typed settings a user can change from a file or with ``--set``: one validated style.

Every such settings class derives from :class:`Settings`, a frozen pydantic model that
forbids unknown keys and non-finite numbers. Whatever goes wrong while building one is raised
as a single :class:`toolkit.errors.ConfigError` naming the source (a file, a flag such as
``--set``), the field path and the reason, so the CLI prints one line and exits with code 2.

- Values from files and mappings (``from_dict``) are checked strictly: a
  quoted ``"5"`` is text, not a number; a whole number may stand for a float.
- Values from the command line (``with_overrides``, ``key=value`` strings) are text and are
  converted by pydantic (``0.9``, ``true``, ``gru``; a ``[...]`` value is read as JSON).
  A dotted key such as ``mpc.horizon=20`` reaches a nested section.
- A rule between fields is an ``after`` model validator that raises :class:`FieldRuleError`, so
  the error names the field the rule concerns.

Code that builds a config directly (``LearnerConfig(hidden=8)``) gets pydantic's own
``ValidationError`` for a bad value: that is a programming error, not a user's.
"""

from __future__ import annotations

import difflib
import json
import math
from collections.abc import Iterable, Mapping
from typing import Annotated, Any, Self

from pydantic import BaseModel, BeforeValidator, ConfigDict, ValidationError

from toolkit.errors import ConfigError

__all__ = ["FieldRuleError", "FloatTriple", "Settings"]


def _listed(value: Any) -> Any:
    """A list read from a file stands for a tuple (strict validation takes tuples only)."""
    return tuple(value) if isinstance(value, list) else value


FloatTriple = Annotated[tuple[float, float, float], BeforeValidator(_listed)]
"""Three finite numbers, written as a list in a file (``[1.0, 2.0, 3.0]``)."""


class FieldRuleError(ValueError):
    """A rule between fields that failed; ``field`` is the one the message is about."""

    def __init__(self, field: str, reason: str) -> None:
        self.field = field
        self.reason = reason
        super().__init__(f"{field}: {reason}")


class Settings(BaseModel):
    """Base of every user-settable config: frozen, no unknown keys, finite numbers."""

    model_config = ConfigDict(
        frozen=True,
        extra="forbid",
        strict=True,
        allow_inf_nan=False,
        validate_default=False,
        use_attribute_docstrings=True,
    )

    # ------------------------------------------------------------------ building
    @classmethod
    def from_dict(cls, data: Mapping[str, Any], source: str = "config") -> Self:
        """Build from a mapping (a parsed file, a stored config); errors name ``source``."""
        if not isinstance(data, Mapping):
            got = describe_value(data)
            raise ConfigError(source, "<top level>", f"expected a mapping, got {got}")
        try:
            return cls.model_validate(dict(data))
        except ValidationError as exc:
            raise _located(exc, source, cls) from None

    def replace(self, source: str = "config", **changes: Any) -> Self:
        """Copy with ``changes`` (field name -> value) applied and validated like a file."""
        return type(self).from_dict({**self.to_dict(), **changes}, source)

    def with_overrides(self, items: Iterable[str], source: str = "--set") -> Self:
        """Copy with ``key=value`` strings applied (``a.b=v`` sets a nested field)."""
        data = self.to_dict()
        for item in items:
            key, sep, raw = item.partition("=")
            key = key.strip()
            if not sep or not key:
                raise ConfigError(source, item, "expected key=value")
            _set_path(data, key.split("."), _cli_value(raw.strip()), source, type(self))
        try:
            return type(self).model_validate(data, strict=False)
        except ValidationError as exc:
            raise _located(exc, source, type(self)) from None

    # ------------------------------------------------------------------ output
    def to_dict(self) -> dict[str, Any]:
        """Plain JSON-able dictionary of every field, in declaration order."""
        return self.model_dump(mode="json")

    @classmethod
    def field_names(cls) -> tuple[str, ...]:
        """The fields in declaration order."""
        return tuple(cls.model_fields)


def _cli_value(raw: str) -> Any:
    """A command-line value: text for pydantic to convert, or a JSON list / mapping."""
    if raw[:1] in "[{":
        try:
            return json.loads(raw)
        except json.JSONDecodeError:
            return raw
    return raw


def _set_path(data: dict[str, Any], path: list[str], value: Any, source: str,
              model: type[BaseModel]) -> None:
    """Put ``value`` at ``path`` inside the nested dict ``data`` (a section must exist)."""
    node: Any = data
    for depth, comp in enumerate(path[:-1]):
        if not isinstance(node, dict) or not isinstance(node.get(comp), dict):
            where = ".".join(path[: depth + 1])
            raise ConfigError(source, where, "is not a section with fields")
        node = node[comp]
    if path[-1] not in node:
        where = ".".join(path)
        raise ConfigError(source, where, _unknown(path[-1], list(node)))
    node[path[-1]] = value


# ---------------------------------------------------------------------------------- errors
def _located(exc: ValidationError, source: str, model: type[BaseModel]) -> ConfigError:
    """The first pydantic error as one ConfigError (source, field path, reason)."""
    err = exc.errors()[0]
    loc = tuple(err["loc"])
    path = ".".join(str(c) if not isinstance(c, int) else f"[{c}]" for c in loc)
    path = path.replace(".[", "[") or "<top level>"
    return ConfigError(source, *_reason(err, path, model, loc))


def _model_at(model: type[BaseModel], loc: tuple[Any, ...]) -> type[BaseModel] | None:
    """The model class found by following ``loc`` from ``model`` (None past a non-model)."""
    current: Any = model
    for comp in loc:
        fields = getattr(current, "model_fields", None)
        if fields is None or comp not in fields:
            return None
        current = fields[comp].annotation
    return current if isinstance(current, type) and issubclass(current, BaseModel) else None


def _unknown(key: str, allowed: list[str]) -> str:
    close = difflib.get_close_matches(key, allowed, n=1)
    if close:
        return f"unknown option (did you mean {close[0]!r}?)"
    return f"unknown option (known: {', '.join(allowed)})"


def describe_value(value: Any) -> str:
    """Short description of an input value for an error message (shared by every loader)."""
    if value is None:
        return "null"
    if isinstance(value, bool):
        return f"boolean {str(value).lower()}"
    if isinstance(value, str):
        return f"text {value[:40]!r}"
    if isinstance(value, Mapping):
        return "a mapping"
    if isinstance(value, (list, tuple)):
        return f"a list of {len(value)}"
    return f"{type(value).__name__} {value!r}"


#: The expected kind of input, by pydantic error type, for "expected X, got Y" reasons.
_EXPECTED: dict[str, str] = {
    **dict.fromkeys(("float_type", "float_parsing"), "a number"),
    **dict.fromkeys(("int_type", "int_parsing", "int_from_float"), "a whole number"),
    **dict.fromkeys(("bool_type", "bool_parsing"), "true or false"),
    "string_type": "text",
    **dict.fromkeys(("list_type", "tuple_type"), "a list"),
    **dict.fromkeys(("model_type", "model_attributes_type", "dict_type"), "a mapping"),
}


def type_reason(kind: str, value: Any) -> str | None:
    """The reason for a pydantic error of a wrong or non-finite input (shared by every
    loader), or None for other error types."""
    if kind == "finite_number":
        return "value is NaN" if math.isnan(float(value)) else "value is infinite"
    if kind in _EXPECTED:
        return f"expected {_EXPECTED[kind]}, got {describe_value(value)}"
    return None


_BOUNDS = {
    "greater_than": ">",
    "greater_than_equal": ">=",
    "less_than": "<",
    "less_than_equal": "<=",
}


def _reason(err: Any, path: str, model: type[BaseModel], loc: tuple[Any, ...]) -> tuple[str, str]:
    """(field path, reason) for one pydantic error dict."""
    kind, ctx, value = err["type"], err.get("ctx") or {}, err.get("input")
    if kind == "value_error":
        cause = ctx.get("error")
        if isinstance(cause, FieldRuleError):
            return cause.field, cause.reason
        return path, str(cause) if cause is not None else err["msg"]
    if kind == "missing":
        if loc and isinstance(loc[-1], int):
            parent = path[: path.rfind("[")]
            return parent, f"too few values (no entry [{loc[-1]}])"
        return path, "required field is missing"
    if kind == "extra_forbidden":
        parent = _model_at(model, loc[:-1])
        return path, _unknown(str(loc[-1]), list(parent.model_fields) if parent else [])
    wrong = type_reason(kind, value)
    if wrong is not None:
        return path, wrong
    if kind in ("too_short", "too_long"):
        n = len(value) if isinstance(value, (list, tuple)) else ctx.get("actual_length")
        want = ctx.get("min_length") if kind == "too_short" else ctx.get("max_length")
        return path, f"expected {want} values, got {n}"
    if kind in _BOUNDS:
        limit = next(iter(ctx.values()))
        shown = value if isinstance(value, str) else repr(value)
        return path, f"must be {_BOUNDS[kind]} {limit:g}, got {shown}"
    if kind == "literal_error":
        return path, f"must be one of {ctx.get('expected')}, got {describe_value(value)}"
    return path, err["msg"]
