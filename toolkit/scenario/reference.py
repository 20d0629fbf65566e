"""Render the scenario schema as a markdown field reference (docs/scenario-reference.md).

Run ``python -m toolkit.scenario.reference > docs/scenario-reference.md``; a test checks the
committed page equals this output, so the reference cannot drift from the models.
"""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel

from toolkit.scenario.models import Scenario
from toolkit.scenario.settings import LITERAL_ENV, LITERAL_REWARD, EnvConfig, RewardConfig

_HEADER = """# Scenario file reference

Generated from the models in `toolkit/scenario/models.py` by
`python -m toolkit.scenario.reference`; do not edit by hand. Frame: ENU, metres, z up, ground
at z = 0; angles in degrees where a field name ends in `_deg`, seconds for times.
`scenarios/paper.yaml` is an annotated example. Unknown keys, wrong types, NaN/inf, and
impossible worlds (objects outside the arena, starts or targets inside obstacles, UAVs closer
than their safety distance, duplicate ids) are rejected with the file, the field and the
reason.
"""


def _type_name(prop: dict[str, Any]) -> str:
    """A short readable type for one JSON-schema property."""
    if "$ref" in prop:
        return prop["$ref"].rsplit("/", 1)[-1]
    if "enum" in prop:
        return " \\| ".join(repr(v) for v in prop["enum"])
    if "const" in prop:
        return repr(prop["const"])
    if "anyOf" in prop:
        return " or ".join(_type_name(p) for p in prop["anyOf"])
    if "oneOf" in prop:
        return " or ".join(_type_name(p) for p in prop["oneOf"])
    kind = prop.get("type", "any")
    if kind == "array":
        if "prefixItems" in prop:
            inner = ", ".join(_type_name(p) for p in prop["prefixItems"])
            return f"[{inner}]"
        return f"list of {_type_name(prop.get('items', {}))}"
    if kind == "object" and "additionalProperties" in prop:
        return f"map of {_type_name(prop['additionalProperties'])}"
    return str(kind)


def _bounded(prop: dict[str, Any]) -> dict[str, Any]:
    """The part of a property that states its bounds: itself, or the number member of an
    optional (``number or null``) field."""
    for member in prop.get("anyOf", []):
        if member.get("type") == "number":
            return member
    return prop


def _limits(prop: dict[str, Any]) -> str:
    """Bounds stated by the schema, e.g. ``> 0``."""
    prop = _bounded(prop)
    parts = []
    for key, sign in (("exclusiveMinimum", ">"), ("minimum", "≥"),
                      ("exclusiveMaximum", "<"), ("maximum", "≤")):
        if key in prop:
            parts.append(f"{sign} {prop[key]}")
    if "minItems" in prop:
        parts.append(f"≥ {prop['minItems']} items")
    return ", ".join(parts)


def _meaning(prop: dict[str, Any]) -> str:
    """The field's docstring, and the reason of its physical upper bound where it has one."""
    text = " ".join(prop.get("description", "").split())
    reason = _bounded(prop).get("bound_reason")
    if reason:
        text += f" Upper bound {_bounded(prop)['maximum']:g}: {reason}."
    return text.replace("|", "\\|")


def _default(prop: dict[str, Any], required: bool) -> str:
    """The default shown in the table."""
    if required:
        return "required"
    if "default" not in prop:
        return ""
    value = prop["default"]
    text = repr(value) if not isinstance(value, dict | list) else str(value)
    return text if len(text) <= 40 else text[:37] + "..."


def _profiles() -> list[str]:
    """The table of the two reward profiles: the fields whose defaults they set differently."""
    lines = [
        "## Reward profiles\n",
        "`reward.profile` picks the defaults of every reward field a file does not set, and of "
        "`env.task_allocation`. `learnable` (the default) holds the numbers docs/learning.md "
        "measured to let the learners learn the task (`scenarios/paper.yaml` writes each of "
        "them out with its reason); `literal` keeps paper Eqs. 23 and 26-32 as the paper gives "
        "them, 1 for the weights it leaves open. Fields not listed have one default.\n",
        "| field | `learnable` (default) | `literal` |",
        "|---|---|---|",
    ]
    learnable = {f"reward.{k}": v for k, v in RewardConfig().model_dump().items()}
    learnable |= {f"env.{k}": v for k, v in EnvConfig().model_dump().items()}
    literal = {f"reward.{k}": v for k, v in LITERAL_REWARD.items()}
    literal |= {f"env.{k}": v for k, v in LITERAL_ENV.items()}
    for key, value in literal.items():
        lines.append(f"| `{key}` | {learnable[key]} | {value} |")
    return lines + [""]


MOTION_LEVELS: dict[str, tuple[str, tuple[str, ...]]] = {
    "none": (
        "the default: the report is a position estimate only. The briefing says nothing "
        "about motion, so an honest method believes the target static until its cameras "
        "see it move",
        ("moving_targets",),
    ),
    "bound": (
        "`report.max_speed`: how fast the target can drive, not where (no heading, no "
        "route). A belief may spread within the bound, and only so far",
        ("moving_targets_bounded",),
    ),
    "route known": (
        "`report.motion_known: true`: the target's motion model (velocity, or its route "
        "relative to its start, speed, loop) is briefed and can be predicted",
        (),
    ),
}
"""What a briefing may say about a moving target, and the shipped scenarios with moving
targets at each level (every other shipped scenario's targets are static)."""


def _motion_levels() -> list[str]:
    """The table of the motion-intelligence levels."""
    lines = [
        "## Motion intelligence\n",
        "What the team is told about a moving target, by level (`targets[].report`). "
        "Targets whose `motion` is `static` need none.\n",
        "| level | what the briefing says | shipped scenarios with moving targets |",
        "|---|---|---|",
    ]
    for level, (meaning, names) in MOTION_LEVELS.items():
        shipped = ", ".join(f"`{n}`" for n in names) or "none"
        lines.append(f"| {level} | {meaning} | {shipped} |")
    return lines + [""]


def render(model: type[BaseModel] = Scenario) -> str:
    """Markdown reference of every section and field of ``model`` and its sub-models."""
    schema = model.model_json_schema()
    defs = schema.get("$defs", {})
    sections = [("Scenario (top level)", schema)] + sorted(defs.items())
    lines = [_HEADER, *_profiles(), *_motion_levels()]
    for name, sub in sections:
        lines.append(f"## {name}\n")
        if sub.get("description"):
            lines.append(" ".join(sub["description"].split()) + "\n")
        props = sub.get("properties", {})
        if not props:
            continue
        lines.append("| field | type | default | limits | meaning |")
        lines.append("|---|---|---|---|---|")
        required = set(sub.get("required", []))
        for field, prop in props.items():
            meaning = _meaning(prop)
            lines.append(
                f"| `{field}` | {_type_name(prop)} | {_default(prop, field in required)} | "
                f"{_limits(prop)} | {meaning} |"
            )
        lines.append("")
    return "\n".join(lines).rstrip() + "\n"


if __name__ == "__main__":
    print(render(), end="")
