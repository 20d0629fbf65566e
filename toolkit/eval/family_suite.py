"""Suites over scenario families: ``families: [{family: F, draws: N, split: test}]``.

A family entry stands for the draws ``split[start : start + draws]`` of family ``F`` (in
every cell of the family's sweep when it has one and ``sweep`` is not false). A benchmark
makes every draw before it touches its folder (a family no draw satisfies stops it there),
writes them to ``DIR/draws/FAMILY/NAME.yaml`` and runs them as ordinary scenarios. Each row
of ``results.csv`` then also holds the draw's ``family``, ``draw`` index, sweep ``cell`` and
drawn parameters (``p_NAME``); rows of plain scenarios leave those cells empty.

A method flying a checkpoint runs only on the draws whose shapes fit it: the others are
left out of its ``scenarios`` (written to ``suite.resolved.yaml``) with the one-line reason
the checkpoint gives, so that a team-size map still shows the pipeline in every cell.

The splits are index ranges fixed by the family file, so a learner trained on ``train`` is
never scored on a world it saw when the suite names ``test``.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from pydantic import BaseModel, ConfigDict, Field

from toolkit.errors import SuiteError

if TYPE_CHECKING:
    from toolkit.eval.suite import MethodEntry, Suite
    from toolkit.families import Draw, LoadedFamily
    from toolkit.scenario import Scenario

__all__ = ["DRAW_COLUMNS", "FamilyDraws", "FamilySpec", "check_family_entries",
           "expand_families", "relative_path"]

#: The columns every family suite's rows add before the drawn parameters.
DRAW_COLUMNS: tuple[str, ...] = ("family", "draw", "cell")


class FamilySpec(BaseModel):
    """One family entry of a suite."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    family: str = Field(min_length=1, description="Family file (from the suite's folder) "
                        "or shipped family name.")
    draws: int = Field(gt=0, description="Draws (per sweep cell, with a sweep).")
    split: str = Field(default="test", min_length=1, description="Split the draws come from.")
    start: int = Field(default=0, ge=0, description="Offset of the first draw in the split.")
    sweep: bool = Field(default=True, description="Draw every cell of the family's sweep.")


def check_family_entries(specs: tuple[FamilySpec, ...], file: str, suite_dir: Path
                         ) -> tuple[FamilySpec, ...]:
    """Resolve each entry's family file and check its split and size (SuiteError); a broken
    family file raises its own located ScenarioError."""
    from toolkit.families import load_family, resolve_family

    out = []
    for i, spec in enumerate(specs):
        path = resolve_family(spec.family, suite_dir)
        if path is None:
            raise SuiteError(file, f"families.{i}.family",
                             f"no family file or shipped family {spec.family!r}")
        fam = load_family(path)
        if spec.split not in fam.model.splits:
            raise SuiteError(file, f"families.{i}.split", f"family {fam.name!r} has no split "
                             f"{spec.split!r} (it has {', '.join(fam.model.splits)})")
        size = len(fam.model.split_range(spec.split))
        if spec.start + spec.draws > size:
            raise SuiteError(file, f"families.{i}.draws", f"split {spec.split!r} holds {size} "
                             f"draws; {spec.start}+{spec.draws} do not fit")
        out.append(spec.model_copy(update={"family": relative_path(path)}))
    return tuple(out)


def relative_path(path: Path) -> str:
    """``path`` relative to the current directory when it lies below it, else absolute (how
    suites write the files they name)."""
    try:
        return str(path.resolve().relative_to(Path.cwd().resolve()))
    except ValueError:
        return str(path.resolve())


@dataclass
class FamilyDraws:
    """A suite with its family entries made concrete."""

    suite: Suite
    """The suite with the draws' paths among its scenarios."""
    draws: dict[str, Draw] = field(default_factory=dict)
    """Each draw, by its path."""
    families: dict[str, LoadedFamily] = field(default_factory=dict)
    """The family of each draw, by its path."""
    skipped: dict[str, list[str]] = field(default_factory=dict)
    """Per method label, the reasons it was left out of some draws."""

    @property
    def names(self) -> dict[str, str]:
        """Scenario name of each draw, by path."""
        return {path: d.scenario.name for path, d in self.draws.items()}

    @property
    def columns(self) -> tuple[str, ...]:
        """The extra results columns: family, draw, cell, then ``p_NAME`` in order."""
        if not self.draws:
            return ()
        params: dict[str, None] = {}
        for d in self.draws.values():
            params.update(dict.fromkeys(d.parameters))
        return DRAW_COLUMNS + tuple(f"p_{k}" for k in params)

    def complete(self, row: dict[str, Any]) -> dict[str, Any]:
        """``row`` with the draw columns of its scenario (empty for a plain scenario)."""
        if not hasattr(self, "_by_name"):
            self._by_name = {d.scenario.name: d for d in self.draws.values()}
            self._blank = dict.fromkeys(self.columns)
        extra: dict[str, Any] = dict(self._blank)
        d = self._by_name.get(row["scenario"])
        if d is not None:
            extra.update(family=d.family, draw=d.index, cell=d.cell,
                         **{f"p_{k}": v for k, v in d.parameters.items()})
        return {**extra, **row}

    def write(self) -> None:
        """Write every draw's scenario file (atomically, each commented with its origin)."""
        for path, d in self.draws.items():
            target = Path(path)
            target.parent.mkdir(parents=True, exist_ok=True)
            tmp = target.with_suffix(".yaml.tmp")
            tmp.write_text(d.yaml_text(self.families[path].source), encoding="utf-8")
            os.replace(tmp, target)


def _fit(spec: str, scenario: Scenario, label: str) -> str | None:
    """Why the method ``spec`` cannot fly ``scenario`` (its checkpoint's shapes), or None."""
    from toolkit.errors import CheckpointError
    from toolkit.inform import make_briefing
    from toolkit.methods import make_method
    from toolkit.sim.simulation import Simulation

    controller = make_method(spec, f"method {label}")
    try:
        controller.reset(make_briefing(Simulation(scenario, 0, log=False)), 0)
    except CheckpointError as exc:
        return exc.reason
    return None


def _shape_key(s: Scenario) -> tuple[Any, ...]:
    """What a checkpoint's fit can depend on (draws that agree here fit alike)."""
    return (s.n_uavs, s.n_targets, s.uavs.range_sensors.count, s.env.coverage_window)


def _restrict(method: MethodEntry, scenario_paths: list[str], draws: dict[str, Draw],
              skipped: dict[str, list[str]]) -> MethodEntry:
    """The method entry limited to the draws its checkpoint fits."""
    if method.checkpoint is None and method.arg is None:
        return method
    if method.scenarios is not None:  # named plain scenarios only: no draws
        return method
    spec = method.spec()
    verdicts: dict[tuple[Any, ...], str | None] = {}
    keep = []
    for path in scenario_paths:
        d = draws.get(path)
        if d is not None:
            key = _shape_key(d.scenario)
            if key not in verdicts:
                verdicts[key] = _fit(spec, d.scenario, method.column)
            if verdicts[key] is not None:
                skipped.setdefault(method.column, []).append(
                    f"{d.scenario.name}: {verdicts[key]}")
                continue
        keep.append(path)
    if len(keep) == len(scenario_paths):
        return method
    if not keep:
        raise SuiteError(method.column, "checkpoint",
                         f"fits none of the suite's scenarios ({skipped[method.column][0]})")
    return method.model_copy(update={"scenarios": tuple(keep)})


def expand_families(suite: Suite, out_dir: Path,
                    say: Callable[[str], None] | None = None) -> FamilyDraws:
    """Make every draw of the suite's family entries (nothing is written yet; see
    :meth:`FamilyDraws.write`)."""
    from toolkit.families import DrawStats, draw, load_family

    if not suite.families:
        return FamilyDraws(suite)
    found = FamilyDraws(suite)
    root = relative_path(out_dir / "draws")
    per_entry: list[list[str]] = []
    for spec in suite.families:
        fam = load_family(spec.family)
        stats = DrawStats()
        indices = fam.model.split_range(spec.split)[spec.start:spec.start + spec.draws]
        cells: list[int | None] = list(range(len(fam.model.cells))) \
            if spec.sweep and fam.model.sweep else [None]
        per_entry.append([])
        for index in indices:
            for cell in cells:
                d = draw(fam, index, cell)
                stats.add(d)
                path = f"{root}/{fam.name}/{d.scenario.name}.yaml"
                found.draws[path] = d
                found.families[path] = fam
                per_entry[-1].append(path)
        if say:
            say(f"family {fam.name}: {stats.draws} draws ({spec.split} split"
                f"{f', {len(cells)} sweep cells' if cells != [None] else ''}); {stats.line()}")
    # the entries' draws interleaved (and each entry's draw by draw, every cell of a draw
    # before the next), so that a run stopped early has covered every map alike
    longest = max(len(paths) for paths in per_entry)
    drawn = [paths[k] for k in range(longest) for paths in per_entry if k < len(paths)]
    paths = list(suite.scenarios) + list(dict.fromkeys(p for p in drawn
                                                       if p not in suite.scenarios))
    methods = tuple(_restrict(m, paths, found.draws, found.skipped) for m in suite.methods)
    for label, reasons in found.skipped.items():
        if say:
            say(f"{label} left out of {len(reasons)} draws whose shapes its checkpoint does not "
                f"fit (first: {reasons[0]})")
    found.suite = suite.model_copy(update={"scenarios": tuple(paths), "methods": methods})
    return found
