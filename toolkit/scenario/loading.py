"""Loading a scenario: read the YAML, build the models, run the cross-field checks.

``load_scenario(path)`` reads a file and ``scenario_from_dict(data, source)`` validates an
in-memory mapping. Every failure, in the YAML, in one field, or in a check that spans
several fields, becomes one :class:`toolkit.errors.ScenarioError` naming the file, the field
path and the reason.

The YAML reader rejects duplicate keys (PyYAML silently keeps the last one) and reads
exponent floats such as ``5e-3`` as numbers (YAML 1.1 would read them as text).
"""

from __future__ import annotations

import difflib
import re
import types
import typing
from collections.abc import Iterator
from pathlib import Path
from typing import Any, TypeVar

import yaml
from pydantic import BaseModel, ValidationError

from toolkit.config import describe_value, type_reason
from toolkit.errors import ScenarioError
from toolkit.resources import NOT_SCENARIOS, find_shipped
from toolkit.scenario.checks import check_scenario
from toolkit.scenario.models import MEMORY_SOURCE, Scenario
from toolkit.scenario.types import ScenarioCheckError

__all__ = [
    "field_path", "load_scenario", "located_error", "read_yaml", "resolve_scenario_file",
    "scenario_from_dict", "validate_sections",
]


# ---------------------------------------------------------------------------------- YAML
class _Loader(yaml.SafeLoader):
    """SafeLoader that rejects duplicate keys and reads ``1e-3`` as a float."""

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict:
        """Build a mapping, refusing a key that appears twice."""
        self.flatten_mapping(node)
        seen: dict[Any, int] = {}
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=deep)
            try:
                first = seen.get(key)
            except TypeError:  # unhashable key: the base constructor reports it
                continue
            if first is not None:
                raise yaml.constructor.ConstructorError(
                    None,
                    None,
                    f"duplicate key {key!r} (first at line {first})",
                    key_node.start_mark,
                )
            seen[key] = key_node.start_mark.line + 1
        return super().construct_mapping(node, deep=deep)


_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*)(?:\.[0-9_]*)?[eE][-+]?[0-9]+$"),
    list("-+0123456789"),
)


def read_yaml(path: str | Path) -> Any:
    """Read one YAML document; raise a ScenarioError for an unreadable or malformed file."""
    file = str(path)
    p = Path(path)
    if not p.exists():
        raise ScenarioError(file, "<file>", "no such file")
    if p.is_dir():
        raise ScenarioError(file, "<file>", "is a directory, not a scenario file")
    try:
        text = p.read_text(encoding="utf-8")
    except UnicodeDecodeError:
        raise ScenarioError(file, "<file>", "not UTF-8 text") from None
    except OSError as exc:
        raise ScenarioError(file, "<file>", f"cannot read: {exc.strerror}") from None
    try:
        return yaml.load(text, Loader=_Loader)  # noqa: S506 (a SafeLoader subclass)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        where = f"line {mark.line + 1}, column {mark.column + 1}" if mark else "<file>"
        problem = exc.problem or exc.context or "unreadable"
        raise ScenarioError(file, where, f"malformed YAML: {problem}") from None
    except yaml.YAMLError as exc:
        raise ScenarioError(file, "<file>", f"malformed YAML: {exc}") from None


# --------------------------------------------------------------------------- field paths
def _step(node: Any, comp: str | int) -> tuple[Any, bool]:
    """Follow one loc component into the input; say whether it is a union tag to skip."""
    if isinstance(comp, int):
        if isinstance(node, (list, tuple)) and 0 <= comp < len(node):
            return node[comp], False
        return None, False
    if isinstance(node, dict):
        if comp in node:
            return node[comp], False
        if node.get("type") == comp:
            return node, True
    return None, False


def _walk(loc: tuple[str | int, ...], data: Any) -> Iterator[tuple[str | int, Any]]:
    """Each component of a loc that is not a union tag, with the input it leads to."""
    node = data
    for comp in loc:
        node, is_tag = _step(node, comp)
        if not is_tag:
            yield comp, node


def field_path(loc: tuple[str | int, ...], data: Any) -> str:
    """Render a pydantic loc as ``targets[1].motion.points[0]``, dropping union tags."""
    out = ""
    for comp, _ in _walk(loc, data):
        if isinstance(comp, int):
            out += f"[{comp}]"
        else:
            out += f".{comp}" if out else str(comp)
    return out or "<top level>"


def _strip(tp: Any) -> Any:
    """Remove ``Annotated`` wrappers from a type."""
    while typing.get_origin(tp) is typing.Annotated:
        tp = typing.get_args(tp)[0]
    return tp


def _model_for(tp: Any, node: Any) -> type[BaseModel] | None:
    """The model class a type annotation selects for this input, if any."""
    tp = _strip(tp)
    if isinstance(tp, type) and issubclass(tp, BaseModel):
        return tp
    if typing.get_origin(tp) in (typing.Union, types.UnionType):
        models = [_strip(a) for a in typing.get_args(tp)]
        models = [m for m in models if isinstance(m, type) and issubclass(m, BaseModel)]
        tag = node.get("type") if isinstance(node, dict) else None
        for model in models:
            field = model.model_fields.get("type")
            if field is not None and tag in typing.get_args(field.annotation):
                return model
        return models[0] if len(models) == 1 else None
    return None


def _model_at(root: type[BaseModel], loc: tuple[str | int, ...], data: Any) -> type | None:
    """The model class at a loc (for listing its allowed keys)."""
    model: Any = root
    tp: Any = root
    node = data
    for comp, node in _walk(loc, data):  # the last node is read after the loop
        if isinstance(comp, int):
            args = typing.get_args(_strip(tp))
            tp = args[0] if args else None
        else:
            model = _model_for(tp, node if isinstance(node, dict) else None)
            if model is None or comp not in model.model_fields:
                return None
            tp = model.model_fields[comp].annotation
    return _model_for(tp, node)


# ----------------------------------------------------------------------------- reasons
def _reason(err: Any, root: type[BaseModel], data: Any) -> tuple[str, str]:
    """(field path, reason) for one pydantic error dict."""
    kind, loc, ctx, value = err["type"], tuple(err["loc"]), err.get("ctx") or {}, err["input"]
    path = field_path(loc, data)
    if kind == "value_error":
        cause = ctx.get("error")
        if isinstance(cause, ScenarioCheckError):
            return cause.field, cause.reason
        return path, str(cause) if cause is not None else err["msg"]
    if kind == "invalid_key":
        return field_path(loc[:-1], data), f"key {loc[-1]!r} is not text"
    if kind == "missing":
        return path, "required field is missing"
    if kind == "extra_forbidden":
        key = str(loc[-1])
        model = _model_at(root, loc[:-1], data)
        allowed = list(model.model_fields) if model else []
        close = difflib.get_close_matches(key, allowed, n=1)
        if close:
            return path, f"unknown key {key!r} (did you mean {close[0]!r}?)"
        hint = f" (allowed: {', '.join(allowed)})" if allowed else ""
        return path, f"unknown key {key!r}{hint}"
    wrong = type_reason(kind, value)
    if wrong is not None:
        return path, wrong
    if kind == "string_too_short":
        return path, "must not be empty"
    if kind in ("too_short", "too_long"):
        lo, hi = ctx.get("min_length"), ctx.get("max_length")
        n = ctx.get("actual_length")
        if n is None and isinstance(value, (list, tuple)):
            n = len(value)
        if ctx.get("field_type") == "Tuple":
            return path, f"expected {lo if kind == 'too_short' else hi} values, got {n}"
        if kind == "too_short":
            return path, f"needs at least {lo} entr{'y' if lo == 1 else 'ies'}, got {n}"
        return path, f"allows at most {hi} entries, got {n}"
    bounds = {
        "greater_than": ">",
        "greater_than_equal": ">=",
        "less_than": "<",
        "less_than_equal": "<=",
    }
    if kind in bounds:
        limit = next(iter(ctx.values()))
        return path, f"must be {bounds[kind]} {limit:g}, got {value!r}"
    if kind == "literal_error":
        return path, f"expected one of {ctx.get('expected')}, got {describe_value(value)}"
    if kind == "union_tag_invalid":
        return (
            f"{path}.type",
            f"unknown type {ctx.get('tag')!r} (expected one of {ctx.get('expected_tags')})",
        )
    if kind == "union_tag_not_found":
        return f"{path}.type", "required field is missing"
    return path, err["msg"]


def located_error(exc: ValidationError, data: Any, source: str,
                  root: type[BaseModel] = Scenario) -> ScenarioError:
    """Turn a pydantic ValidationError of model ``root`` into one ScenarioError naming file,
    field and reason."""
    errors = exc.errors()
    # A vector with a bad element also fails its length check (pydantic counts only the
    # valid elements); the element's error is the one that explains it.
    child_locs = {tuple(e["loc"][:-1]) for e in errors if e["loc"]}
    errors = [
        e
        for e in errors
        if not (e["type"] in ("too_short", "too_long") and tuple(e["loc"]) in child_locs)
    ] or errors
    # A misspelt key also shows up as a missing field; the unknown key explains both.
    errors.sort(key=lambda e: e["type"] not in ("extra_forbidden", "invalid_key"))
    path, reason = _reason(errors[0], root, data)
    if len(errors) > 1:
        more = len(errors) - 1
        reason += f" (and {more} more problem{'s' if more > 1 else ''})"
    return ScenarioError(source, path, reason)


# ------------------------------------------------------------------------------- loading
Model = TypeVar("Model", bound=BaseModel)


def validate_sections(model: type[Model], data: Any, source: str) -> Model:
    """Validate a document of sections (a scenario's, a family's) as ``model``; anything but
    a mapping, or any field pydantic refuses, raises one located ScenarioError."""
    if not isinstance(data, dict):
        got = "an empty document" if data is None else type(data).__name__
        raise ScenarioError(source, "<top level>", f"expected a mapping of sections, got {got}")
    try:
        return model.model_validate(data)
    except ValidationError as exc:
        raise located_error(exc, data, source, root=model) from None


def scenario_from_dict(data: Any, source: str | Path = MEMORY_SOURCE) -> Scenario:
    """Validate a mapping as a scenario; raise one located ScenarioError on any problem."""
    source = str(source)
    scenario = validate_sections(Scenario, data, source)
    try:
        check_scenario(scenario)
    except ScenarioCheckError as exc:
        raise ScenarioError(source, exc.field, exc.reason) from None
    scenario._source = source
    return scenario


def resolve_scenario_file(path: str | Path) -> Path:
    """``path`` where it exists; else the shipped scenario it names (``paper``,
    ``scenarios/robustness/paper_wind2.yaml``: :func:`toolkit.resources.find_shipped`), so a
    shipped name works from any directory; else ``path`` unchanged (the loader says so)."""
    given = Path(path)
    if given.exists():
        return given
    return find_shipped(given, "scenarios", skip=NOT_SCENARIOS) or given


def load_scenario(path: str | Path) -> Scenario:
    """Read and validate a YAML scenario file (a shipped scenario's name or repository path
    also works from any directory); raise one located ScenarioError on any problem."""
    file = resolve_scenario_file(path)
    return scenario_from_dict(read_yaml(file), str(path) if file == Path(path) else str(file))
