"""A draw: family + index → a concrete, valid :class:`~toolkit.scenario.Scenario`.

Each index has its own random stream, ``SeedSequence([family.seed, crc32(name), index])``,
so a draw is the same on every machine and in every process, whatever was drawn before.
One draw is built as a scenario *mapping* (coordinates rounded to the millimetre) and
handed to :func:`toolkit.scenario.scenario_from_dict`, so every check of a hand-written file
applies; then :func:`toolkit.families.reachability.reach` asks whether every target can be reached
with the planner's clearance within the episode. A draw that fails either is rejected and the
same stream goes on to the next try (rejection sampling); after ``validity.max_tries`` the
family is declared unsatisfiable, naming the constraint that rejected most tries.

A sweep cell fixes the swept parameters at the cell's values; the rest is drawn as usual, so
the cells of one index share their random stream.
"""

from __future__ import annotations

import copy
import math
import zlib
from collections import Counter
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import yaml

import toolkit.families.layout as layout
from toolkit.errors import ScenarioError
from toolkit.families.layout import DrawRejectedError, draw_value, mm
from toolkit.families.loading import LoadedFamily
from toolkit.families.model import PER_OBSTACLE, Distribution
from toolkit.families.reachability import reach
from toolkit.scenario import Scenario, scenario_from_dict

__all__ = ["Draw", "DrawStats", "draw", "draw_many", "draw_name", "draw_rng", "largest_team"]


def draw_rng(family: LoadedFamily, index: int) -> np.random.Generator:
    """The random stream of one draw index (independent of every other index)."""
    key = zlib.crc32(family.model.name.encode("utf-8"))
    return np.random.default_rng(np.random.SeedSequence([family.model.seed, key, int(index)]))


def draw_name(family: str, index: int, cell: int | None = None) -> str:
    """The scenario name of a draw: ``clutter-00042``, or ``clutter-c03-00042`` in a sweep."""
    return f"{family}-{index:05d}" if cell is None else f"{family}-c{cell:02d}-{index:05d}"


@dataclass(frozen=True)
class Draw:
    """One valid draw of a family."""

    family: str
    """Family name."""
    index: int
    """Draw index."""
    cell: int | None
    """Sweep cell (None outside a sweep)."""
    parameters: dict[str, float]
    """The drawn values of the per-draw parameters, and the counts they led to."""
    data: dict[str, Any]
    """The scenario mapping (what ``recon generate`` writes)."""
    scenario: Scenario
    """The validated scenario."""
    tries: int
    """Tries it took (1: the first was valid)."""
    rejections: Counter = field(default_factory=Counter)
    """DrawRejectedError tries by the constraint that rejected them."""

    def yaml_text(self, source: str = "") -> str:
        """The scenario file, with a header naming its family, index and parameters."""
        where = f" ({source})" if source else ""
        cell = f", sweep cell {self.cell}" if self.cell is not None else ""
        params = ", ".join(f"{k} = {v:g}" for k, v in self.parameters.items())
        head = (f"# Draw {self.index} of family {self.family}{where}{cell}.\n"
                f"# Drawn parameters: {params}.\n"
                "# The same draw on every machine: recon generate FAMILY --draws N.\n")
        return head + yaml.safe_dump(self.data, sort_keys=False, default_flow_style=None,
                                     width=100)


@dataclass
class DrawStats:
    """Tries and rejections over many draws."""

    draws: int = 0
    """Valid draws made."""
    tries: int = 0
    """Tries spent on them."""
    rejections: Counter = field(default_factory=Counter)
    """DrawRejectedError tries by constraint."""

    def add(self, d: Draw) -> None:
        """Count one draw."""
        self.draws += 1
        self.tries += d.tries
        self.rejections.update(d.rejections)

    @property
    def rejection_rate(self) -> float:
        """Share of tries that were rejected."""
        return 1.0 - self.draws / self.tries if self.tries else 0.0

    def line(self) -> str:
        """One line: rate, counts and the commonest reasons."""
        top = ", ".join(f"{k} ({n})" for k, n in self.rejections.most_common(3))
        rate = f"rejection rate {100 * self.rejection_rate:.1f} % "
        rate += f"({self.tries - self.draws} of {self.tries} tries)"
        return rate + (f"; most often: {top}" if top else "")


def _parameters(family: LoadedFamily, rng: np.random.Generator,
                fixed: dict[str, float]) -> dict[str, Any]:
    """The per-draw parameter values (sweep values fixed), and the distributions by name."""
    dists: dict[str, Distribution] = dict(family.model.parameters.given())
    for name, value in fixed.items():
        dists[name] = Distribution(kind="fixed", values=(float(value),))
    p: dict[str, Any] = {n: draw_value(d, rng) for n, d in dists.items() if n not in PER_OBSTACLE}
    p["_dists"] = dists
    return p


def _disturbances(data: dict[str, Any], p: dict[str, Any]) -> None:
    """Write the drawn wind, turbulence, detection and failure values into ``data``."""
    if not {"wind_speed", "turbulence_w20", "detection_probability", "failure_rate"} & set(p):
        return
    dist = data.setdefault("disturbances", {})
    wind = dist.setdefault("wind", {})
    if "wind_speed" in p:
        ang = math.radians(p.get("wind_direction_deg", 0.0))
        wind["mean"] = [mm(p["wind_speed"] * math.cos(ang)),
                        mm(p["wind_speed"] * math.sin(ang)), 0.0]
    if p.get("turbulence_w20", 0.0) > 0.0:
        wind["turbulence"] = {"enabled": True, "w20": mm(p["turbulence_w20"])}
    if "detection_probability" in p:
        dist.setdefault("sensing", {})["detection_probability"] = p["detection_probability"]
    if "failure_rate" in p:
        dist.setdefault("faults", {})["rate_per_s"] = p["failure_rate"]


def _arena(data: dict[str, Any], p: dict[str, Any]) -> tuple[tuple[float, float], ...]:
    """Resize the arena to ``arena_size`` (a whole number of coverage cells)."""
    arena = data["arena"]
    if "arena_size" in p:
        cell = float(arena["cell_size"])
        side = max(1, round(p["arena_size"] / cell)) * cell
        arena["x"] = [0.0, mm(side)]
        arena["y"] = [0.0, mm(side)]
    return tuple(tuple(float(v) for v in arena[a]) for a in ("x", "y"))  # type: ignore[return-value]


def _targets(family: LoadedFamily, data: dict[str, Any], p: dict[str, Any], n_uavs: int,
             arena: tuple[tuple[float, float], ...], centre: np.ndarray,
             rng: np.random.Generator) -> list[dict]:
    """Drawn or base targets, with the drawn sigma, threat scale and patrols applied."""
    lay = family.model.targets
    if lay.placement == "drawn":
        out = layout.targets(family.model, p, n_uavs, arena, centre, rng)
    else:
        out = copy.deepcopy(data["targets"])
        for t in out:
            if "report_sigma" in p:
                t.setdefault("report", {})["sigma"] = mm(p["report_sigma"])
            if "threat_scale" in p:
                t["threat_radius"] = mm(float(t.get("threat_radius", 0.0)) * p["threat_scale"])
    share = p.get("moving_share", 0.0)
    speed = p.get("target_speed", 0.0)
    if share > 0.0 and speed > 0.0:
        n_moving = round(share * len(out))
        for k in sorted(rng.permutation(len(out))[:n_moving].tolist()):
            out[k]["motion"] = layout.patrol(family.model, out[k]["position"], speed, arena, rng)
            out[k].setdefault("report", {})["motion_known"] = lay.motion_known
    return out


def _build(family: LoadedFamily, index: int, cell: int | None, p: dict[str, Any],
           rng: np.random.Generator) -> dict[str, Any]:
    """The scenario mapping of one try."""
    model = family.model
    replaced = {"targets"} | ({"obstacles"} if model.obstacles.kind != "base" else set())
    data = copy.deepcopy({k: v for k, v in family.base.items() if k not in replaced})
    data["targets"] = family.base["targets"]  # copied by _targets before any change
    data["name"] = draw_name(model.name, index, cell)
    data["description"] = f"Draw {index} of family {model.name}."
    arena = _arena(data, p)
    if "episode_steps" in p:
        data.setdefault("timing", {})["max_steps"] = int(p["episode_steps"])
    uavs = data["uavs"]
    if model.team.start_area is not None:
        n = int(p.get("team_size", len(uavs["starts"])))
        uavs["starts"] = layout.starts(model, n, arena)
    starts = np.array([s["position"][:2] for s in uavs["starts"]], dtype=float)
    centre = starts.mean(axis=0)
    data["targets"] = _targets(family, data, p, len(uavs["starts"]), arena, centre, rng)
    if model.obstacles.kind != "base":
        data["obstacles"] = layout.obstacles(model, p, arena, data["targets"], starts, rng)
    _disturbances(data, p)
    return data


def _recorded(p: dict[str, Any], scenario: Scenario) -> dict[str, float]:
    """The parameters a results row records: drawn values, then the counts they gave."""
    out = {k: (round(v, 6) if isinstance(v, float) else v)
           for k, v in p.items() if not k.startswith("_")}
    out.update(n_uavs=float(scenario.n_uavs), n_targets=float(scenario.n_targets),
               n_obstacles=float(scenario.n_obstacles))
    return out


def largest_team(family: LoadedFamily) -> int:
    """The most UAVs a draw of ``family`` can have (its team-size range and sweep, else the
    base's team)."""
    model = family.model
    sizes = [float(v) for v in model.sweep.get("team_size", [])]
    if model.parameters.team_size is not None:
        sizes.append(model.parameters.team_size.high)
    if not sizes:
        sizes.append(len(family.base["uavs"]["starts"]))
    return int(max(sizes))


#: Parameters that change how many UAVs or targets a draw has.
COUNT_PARAMETERS = ("team_size", "target_count", "targets_per_uav")


def varied_count(family: LoadedFamily) -> str | None:
    """The first parameter of :data:`COUNT_PARAMETERS` that can differ between draws of
    ``family`` (drawn from a range or a choice, or swept), None when every draw has the
    same team and the same number of targets."""
    model = family.model
    given = model.parameters.given()
    for name in COUNT_PARAMETERS:
        values = {float(v) for v in model.sweep.get(name, [])}
        if name in given:
            values |= {float(v) for v in given[name].values}
        if len(values) > 1:
            return name
    return None


def draw(family: LoadedFamily, index: int, cell: int | None = None) -> Draw:
    """The valid draw ``index`` of ``family`` (in sweep ``cell`` when given); raises a
    ScenarioError naming the constraint when ``validity.max_tries`` tries all fail."""
    model = family.model
    if index < 0:
        raise ScenarioError(family.source, "<draw>", f"draw index must be >= 0, got {index}")
    fixed: dict[str, float] = {}
    if cell is not None:
        cells = model.cells
        if not model.sweep or not 0 <= cell < len(cells):
            raise ScenarioError(family.source, "sweep",
                                f"no sweep cell {cell} (the family has {len(cells)})")
        fixed = cells[cell]
    rng = draw_rng(family, index)
    val = model.validity
    rejections: Counter = Counter()
    reasons: dict[str, str] = {}
    for attempt in range(1, val.max_tries + 1):
        p = _parameters(family, rng, fixed)
        try:
            data = _build(family, index, cell, p, rng)
            scenario = scenario_from_dict(data, f"{family.source} draw {index}")
            found = reach(scenario, val.margin, val.wall_margin, val.grid_step).problem(scenario)
            if found is not None:
                raise DrawRejectedError(f"validity: {found[0]}", found[1])
        except (DrawRejectedError, ScenarioError) as exc:
            rejected = isinstance(exc, DrawRejectedError)
            where = exc.field if rejected else f"scenario check {exc.field}"
            rejections[where] += 1
            reasons.setdefault(where, exc.reason)
            continue
        return Draw(model.name, index, cell, _recorded(p, scenario), data, scenario, attempt,
                    rejections)
    worst, n = rejections.most_common(1)[0]
    raise ScenarioError(family.source, worst.removeprefix("scenario check "),
                        f"unsatisfiable: no valid draw for index {index} in {val.max_tries} "
                        f"tries; {n} failed here: {reasons[worst]}")


def draw_many(family: LoadedFamily, indices: range | list[int], cell: int | None = None,
              stats: DrawStats | None = None) -> list[Draw]:
    """The draws of several indices, counted into ``stats`` when given."""
    out = []
    for i in indices:
        d = draw(family, int(i), cell)
        if stats is not None:
            stats.add(d)
        out.append(d)
    return out
