"""Reading a family file: YAML, the typed model, and its base scenario, with located errors.

``load_family(path_or_name)`` accepts a path or the name of a shipped family
(``scenarios/families/NAME.yaml``). The base scenario is read and fully checked too, so a
broken base is reported in its own file; draws then start from its raw mapping.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from toolkit.errors import ScenarioError
from toolkit.families.model import Family
from toolkit.resources import shipped_path
from toolkit.scenario import load_scenario, scenario_from_dict
from toolkit.scenario.loading import read_yaml, validate_sections

__all__ = ["FAMILY_DIR", "SCENARIO_DIR", "LoadedFamily", "family_from_dict", "is_family_file",
           "load_family", "resolve_family"]

#: The shipped scenarios, which a family's bare ``base`` name refers to.
SCENARIO_DIR = shipped_path("scenarios")
#: The shipped families, which a bare family name refers to.
FAMILY_DIR = SCENARIO_DIR / "families"


@dataclass(frozen=True)
class LoadedFamily:
    """A validated family, the file it came from and its base scenario's mapping."""

    model: Family
    """The validated family."""
    source: str
    """The family file (or ``<memory>``)."""
    base: dict[str, Any]
    """The base scenario's sections, as written."""

    @property
    def name(self) -> str:
        """The family name."""
        return self.model.name


def _with_env(model: Family, base: dict[str, Any], source: str) -> dict[str, Any]:
    """The base mapping with the family's ``env`` fields in its env section, checked as a
    scenario (an error names the family file and the field)."""
    if not model.env:
        return base
    merged = {**base, "env": {**(base.get("env") or {}), **model.env}}
    try:
        scenario_from_dict(merged, source)
    except ScenarioError as exc:
        raise ScenarioError(source, exc.field, exc.reason) from None
    return merged


def _base(model: Family, folder: Path, source: str) -> dict[str, Any]:
    """The base scenario's mapping (with the family's env fields), checked as a scenario."""
    return _with_env(model, _base_mapping(model, folder, source), source)


def _base_mapping(model: Family, folder: Path, source: str) -> dict[str, Any]:
    """The base scenario's mapping as written, checked as a scenario."""
    if isinstance(model.base, dict):
        scenario_from_dict(model.base, f"{source} (base)")
        return dict(model.base)
    raw = Path(model.base)
    if raw.suffix in (".yaml", ".yml"):
        candidates = [raw] if raw.is_absolute() else [folder / raw, SCENARIO_DIR / raw]
    else:  # a bare name: a shipped scenario, else one beside the family file
        candidates = [SCENARIO_DIR / f"{model.base}.yaml", folder / f"{model.base}.yaml"]
    for path in candidates:
        if path.is_file() and path.resolve() != Path(source).resolve():
            load_scenario(path)
            return read_yaml(path)
    raise ScenarioError(source, "base", f"no scenario file found for {model.base!r}")


def family_from_dict(data: Any, source: str = "<memory>", folder: Path | None = None
                     ) -> LoadedFamily:
    """Validate a family mapping (base paths resolve from ``folder``); one located
    ScenarioError on any problem."""
    model = validate_sections(Family, data, source)
    return LoadedFamily(model, source, _base(model, folder or Path.cwd(), source))


def resolve_family(entry: str | Path, folder: Path | None = None) -> Path | None:
    """The file of a family entry: a path (from here or ``folder``) or a shipped name."""
    raw = Path(entry)
    candidates = [raw] + ([folder / raw] if folder is not None else [])
    if raw.suffix not in (".yaml", ".yml"):
        candidates.append(FAMILY_DIR / f"{entry}.yaml")
    return next((p for p in candidates if p.is_file()), None)


def load_family(entry: str | Path, folder: Path | None = None) -> LoadedFamily:
    """Read and validate a family file or shipped family name."""
    path = resolve_family(entry, folder)
    if path is None:
        raise ScenarioError(str(entry), "<file>", "no such family file or shipped family")
    return family_from_dict(read_yaml(path), str(path), path.parent)


def is_family_file(path: str | Path) -> bool:
    """Whether a YAML file is a family file (it has a top-level ``base`` key)."""
    try:
        data = read_yaml(path)
    except ScenarioError:
        return False
    return isinstance(data, dict) and "base" in data
