"""ClassicalPipeline: gains and costs → exact assignment → OMPL paths → NMPC tracking.

What it knows is the :class:`~toolkit.knowledge.Briefing` (map, threat radii, the
targets' values and reports, motion models only where the scenario declares them known)
and each step's :class:`~toolkit.knowledge.Percept` (its own UAVs' states, coverage, what
its cameras have detected and seen). Target estimates come from
:class:`baselines.estimates.TargetEstimator`: a declared motion is predicted from the
report; any other target is believed at its report until the cameras see it moving, and
is then followed from its sightings.

Per episode (`reset`): every UAV gets an altitude layer (cruise altitude minus
``layer_step`` times its index modulo ``layers``), so UAVs that share a route are
separated vertically; the gain and cost matrices (`baselines.gains`) are built from OMPL
routes at those altitudes and the allocation (`baselines.assignment`) is solved exactly.
Each UAV then runs through phases, each a time-parameterised reference flown by the MPC
(`baselines.tracking`, ATTITUDE commands, with a separation term against teammates'
predicted paths):

1. ``transit``: climb and fly the planned route to where its target will be on arrival
   (the estimate at the predicted arrival time; for a static target, its report);
2. ``search``: flown by the configured `baselines.search.SearchStrategy`
   (``search_strategy``). The expanding square: around the estimate (k-th UAV of a target
   turned by k·360°/n), out to ``search_sigmas`` report sigmas, carried along with a
   moving target, shifted so the body-fixed camera (not the UAV) follows the pattern in
   steady flight; reports with sigma ≥ ``wide_search_sigma`` use a faster profile flown at
   the top layers. The belief search (``auto`` picks it for reports of sigma from
   ``belief_search.belief_sigma`` and for targets with a declared speed bound): legs
   chosen on each target's belief (`baselines.belief`) by expected detected value per
   second, each with its own transit, so the pipeline skips phase 1; the assignment's
   detection probabilities then come from the belief too;
3. ``sweep``: a boustrophedon over its strip of the arena.

An expanding square that ends without its target detected is flown again, wider (radius
times ``widen_factor``, up to ``max_widen`` times): the target was not where the report said, so
it is either further out in the report's tail or has moved away. A UAV whose target is
detected (by anyone) joins the search of the nearest undetected target, or sweeps when
none is left. A target no planned route reaches (walled in) is marked unreachable and
left out; the UAVs serve the others. Re-planning: when a target's predicted position at
the transit's arrival time drifts more than `PipelineConfig.replan_distance` from the
route's goal, the route is planned again; when a UAV is lost, the assignment is solved
again for the UAVs not yet sweeping (if the high-value quora cannot be met any more, they
become soft: the most value is covered). One decision's task updates spend at most
`PipelineConfig.decision_checks` validity checks of planning (the UAV that crosses the
budget finishes; the others wait a decision); one that spent more than
`PipelineConfig.rescue_checks` runs no MPC rescue (a UAV that needs one brakes for a
decision). `ClassicalPipeline.stats` reports the counters (MPC solves, rescues, braking
fallbacks, re-plans, deferred updates, widened searches, unreachable targets, real-time
clock stops).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Annotated, Literal

import numpy as np
from pydantic import Field

from baselines.assignment import AssignmentProblem, solve_assignment
from baselines.coverage import SearchConfig, lane_spacing, sweep_lanes, truncate_polyline
from baselines.estimates import TargetEstimator, TrackConfig
from baselines.gains import GainCost, GainInputs, compute_gains
from baselines.paths import (
    PlannerConfig,
    PlanningSpace,
    PlanningTally,
    connect_waypoints,
    plan_path,
)
from baselines.reference import Reference, ReferenceConfig, build_reference, camera_compensated
from baselines.search import BeliefSearch, BeliefSearchConfig, ExpandingSquare, SearchStrategy
from baselines.tracking import MPCConfig, MPCTracker
from toolkit.config import Settings
from toolkit.errors import ConfigError, PlanningError
from toolkit.knowledge import Briefing, Percept
from toolkit.sim.control import CommandLevel, Commands
from toolkit.sim.sensors import footprint_width


class PipelineConfig(Settings):
    """Settings of the classical pipeline (the scenario supplies speeds and altitudes)."""

    planner: PlannerConfig = PlannerConfig()
    """OMPL query settings."""
    transit: ReferenceConfig = ReferenceConfig()
    """Reference shaping for transit and sweep legs."""
    searching: ReferenceConfig = ReferenceConfig(corner_radius=0.5, max_lateral_accel=1.5)
    """Reference shaping for the local search (gentle turns keep the body camera level)."""
    mpc: MPCConfig = MPCConfig()
    """Tracker settings."""
    search: SearchConfig = SearchConfig()
    """Search-pattern settings."""
    search_speed: Annotated[float, Field(gt=0.0)] = 3.5
    """Speed of the local search, m/s."""
    wide_search_sigma: float = 0.5
    """Report sigma (m) from which the search uses the faster ``wide`` profile, flown high
    (``high_search``): it covers more ground per second but sees the pattern's centre less
    reliably. 0.5 m: on the shipped 1 m-sigma scenarios the cruise-layer searches (camera
    footprints 0.36-0.70 m wide) took longer than the episodes had left (classical success
    with 2.0 against 0.5: threat_heavy 0.6 / 1.0, urban 0.5 / 0.9, narrow_gap 0.9 / 1.0,
    open_field 0.9 / 1.0, the others equal; docs/learning.md)."""
    wide_searching: ReferenceConfig = ReferenceConfig(
        corner_radius=0.5, max_lateral_accel=1.5, max_accel=4.0
    )
    """Reference shaping for wide searches (reports from ``wide_search_sigma``, and every
    widened search)."""
    wide_search_speed: Annotated[float, Field(gt=0.0)] = 5.0
    """Speed of a wide search, m/s."""
    camera_compensation: bool = True
    """Shift search references so a body-fixed camera, not the UAV, follows the pattern
    (only with ``camera.mount: body``; a gimbal camera already looks straight down)."""
    layers: Annotated[int, Field(ge=1)] = 3
    """Number of altitude layers UAVs are spread over."""
    layer_step: float = 1.2
    """Vertical distance between layers, m (below the cruise altitude)."""
    min_layer_altitude: float = 1.5
    """Lowest layer altitude, m."""
    replan_distance: float = 1.0
    """Estimate shift that triggers re-planning a transit, m."""
    high_search: bool = True
    """Fly wide and widened searches at the top layers (the arena ceiling minus
    ``search_ceiling_margin``, minus ``layer_step`` per layer), where the camera's
    footprint (paper Eq. 9) is widest, with the ``wide`` profile."""
    search_ceiling_margin: float = 1.0
    """Distance kept below the arena ceiling by a high search, m."""
    widen_factor: float = 2.0
    """Radius factor of a search flown again because its target was not found."""
    max_widen: int = 3
    """Most times one UAV's search of one target is widened before it sweeps."""
    track: TrackConfig = TrackConfig()
    """Sighting-tracker settings."""
    search_strategy: Literal["auto", "square", "belief"] = "auto"
    """How a target is searched (`baselines.search`): ``square``, the expanding square
    around the estimate; ``belief``, the belief-driven team search; ``auto``, the belief
    search where a report's sigma reaches ``belief_search.belief_sigma`` or a target
    declares ``report.max_speed``, else the square."""
    belief_search: BeliefSearchConfig = BeliefSearchConfig()
    """Settings of the belief-driven search and its belief."""
    belief_snapshot_period: Annotated[float, Field(gt=0.0)] = 5.0
    """Period at which the beliefs are kept for `belief_snapshots` (``recon show``), s."""
    decision_checks: Annotated[int, Field(ge=1)] = 2000
    """Planning budget of one decision, in OMPL validity checks: once the task updates of a
    decision have spent it, the remaining UAVs' updates (new routes, searches, sweeps) wait
    for the next decision, so that no decision plans for every UAV at once. Counted in
    work, so a seed still fixes the episode; the UAV that crosses it finishes its update."""
    reassign_checks: Annotated[int, Field(ge=0)] = 2000
    """Planning budget of a re-assignment during the episode (after a UAV is lost), in OMPL
    validity checks: the gain matrices' routes planned once it is spent are estimated on
    their straight segments (`baselines.gains`, "Budget"), and only the routes the
    allocation then picks are planned. The first assignment, before the episode, has none.
    Counted in work, so a seed still fixes the episode; the route that crosses it finishes."""
    rescue_checks: Annotated[int, Field(ge=0)] = 1000
    """A decision whose task updates spent more than this many validity checks runs no MPC
    rescue solve (`MPCConfig.rescues_per_decision`): a UAV that needs one brakes for that
    decision and is rescued at the next. Planning and a rescue each cost up to about 100 ms
    of CPU (1000 checks; 10 SQP iterations with their QPs at the cap), so the two do not
    fall in one decision."""


@dataclass
class _Task:
    """What one UAV is doing: phase, target, reference and when it started."""

    phase: str = "idle"
    target: int = -1
    ref: Reference | None = None
    t0: float = 0.0
    goal: np.ndarray = field(default_factory=lambda: np.zeros(3))
    rank: int = 0
    team: int = 1
    widen: int = 0


class ClassicalPipeline:
    """A Controller: plans with OMPL and cvxpy, flies with CasADi MPC at ATTITUDE level."""

    name = "classical"

    def __init__(self, config: PipelineConfig | None = None, **overrides: object) -> None:
        """Build with the default settings, a `PipelineConfig`, and/or field overrides.

        Raises ConfigError for an argument that is not a config or an unknown field.
        """
        if config is not None and not isinstance(config, PipelineConfig):
            raise ConfigError(
                "<method>", "classical", f"takes no argument (got {config!r}); use 'classical'"
            )
        base = config if config is not None else PipelineConfig()
        self.cfg = base.replace("classical", **overrides)
        self.brief: Briefing | None = None
        self.gains: GainCost | None = None
        self._snapshots: list[tuple[float, np.ndarray]] = []

    # ------------------------------------------------------------------ what it knows
    @property
    def _b(self) -> Briefing:
        assert self.brief is not None, "reset() must be called first"
        return self.brief

    @property
    def now(self) -> float:
        """Time of the latest percept, s."""
        return float(self.percept.time)

    # ------------------------------------------------------------------ episode set-up
    def reset(self, briefing: Briefing, seed: int) -> None:
        """Compute gains/costs, solve the assignment, plan the routes for a new episode."""
        self.brief = briefing
        self.percept: Percept = briefing.initial
        self.seed = int(seed)
        cfg = self.cfg
        n, m = briefing.n_uavs, briefing.n_targets
        self.speed = float(briefing.uavs.cruise_speed)
        self.view = math.radians(briefing.uavs.camera.view_angle_deg)
        cruise = float(briefing.uavs.cruise_altitude)
        layer = np.arange(n) % max(1, cfg.layers)
        self.altitudes = np.maximum(cruise - cfg.layer_step * layer, cfg.min_layer_altitude)
        self.footprints = np.array([footprint_width(a, self.view) for a in self.altitudes])
        self.yaws = np.array(briefing.initial.euler[:, 2], dtype=float)
        self.radius = float(briefing.params.collision_radius)
        self.duration = briefing.duration
        self.targets = TargetEstimator(briefing, cfg.track)
        self._spaces: dict[tuple[int, int, int], PlanningSpace] = {}
        self.tracker = MPCTracker(briefing.params, briefing.gains, briefing.decision_dt,
                                  cfg.mpc, n_uavs=n)
        self.tasks = [_Task() for _ in range(n)]
        self.replans = 0
        self.planning = PlanningTally()
        self.deferred = 0
        self.assign_failures = 0
        self.estimated_routes = 0
        self.widened = 0
        self._alive = np.array(briefing.initial.alive, dtype=bool)
        self._detected = np.zeros(m, dtype=bool)
        self.unreachable = np.zeros(m, dtype=bool)
        """(M,) targets no planned route reaches; left out of every assignment."""
        self.search: SearchStrategy = self._strategy()
        self._snapshots: list[tuple[float, np.ndarray]] = []
        self._assign(np.flatnonzero(self._alive))

    def _strategy(self) -> SearchStrategy:
        """The search strategy the config asks for (``auto``: by the briefing's reports)."""
        kind = self.cfg.search_strategy
        if kind == "auto":
            b = self._b
            wide = float(np.max(b.report_sigma, initial=0.0)) >= self.cfg.belief_search.belief_sigma
            bounded = any(t.max_speed for t in b.targets)
            kind = "belief" if wide or bounded else "square"
        return BeliefSearch(self) if kind == "belief" else ExpandingSquare(self)

    def _moving(self) -> bool:
        """Whether estimates change with time (declared motion or a target seen moving)."""
        return self.targets.predicts_motion or bool(self.targets.tracked.any())

    def _space(self, alt: float, target: int) -> PlanningSpace:
        """Planning space at altitude ``alt`` towards ``target`` (-1: no destination).

        Cached; with moving estimates the cache is per second, so keep-outs follow them.
        """
        b = self._b
        key = (round(alt * 1000), target, int(self.now) if self._moving() else 0)
        if key not in self._spaces:
            est = self.estimates(self.now)
            discs = np.column_stack([est[:, :2], np.asarray(b.threat_radius, float)])
            if target >= 0:
                discs = np.delete(discs, target, axis=0)
            self._spaces[key] = PlanningSpace.build(
                b.world, self.radius, alt, self.cfg.planner, discs
            )
        return self._spaces[key]

    def estimates(self, t: float) -> np.ndarray:
        """Estimated target positions (M, 3) at time ``t`` (`TargetEstimator`)."""
        return self.targets.at(t)

    def _aims(self) -> np.ndarray:
        """(M, 3) where to head for each target: its estimate, or, where the search keeps a
        belief, the belief's centre of mass (a report clipped onto the arena's edge lies
        outside every route; the mass it stands for lies inside)."""
        est = np.array(self.estimates(self.now), dtype=float)
        centres = self.search.centres()
        if centres is not None:
            est[:, :2] = centres
        return est

    def _open_targets(self) -> np.ndarray:
        """Targets still to find: neither detected nor unreachable."""
        return np.flatnonzero(~self._detected & ~self.unreachable)

    def _assign(self, uavs: np.ndarray, check_budget: int | None = None) -> None:
        """Solve the allocation for ``uavs`` over the open targets and start their tasks
        (``check_budget``: the gain routes' planning budget, `compute_gains`)."""
        b = self._b
        pc = self.percept
        if len(uavs) == 0:
            return
        open_targets = self._open_targets()
        if len(open_targets) == 0:
            for i in uavs:
                self._start_sweep(int(i))
            return
        est = self._aims()[open_targets]
        inputs = GainInputs(
            starts=np.array(pc.pos)[uavs],
            reports=est,
            sigmas=np.asarray(b.report_sigma, float)[open_targets],
            altitudes=self.altitudes[uavs],
            cruise_speed=self.speed,
            search_speed=self.cfg.search_speed,
            footprints=self.footprints[uavs],
            time_left=max(0.0, self.duration - self.now),
            grid=b.grid,
            covered=np.asarray(pc.coverage_bits) != 0,
            detection=self._detection_probability(open_targets),
        )
        self.gains = compute_gains(
            inputs,
            lambda i, j: self._space(float(self.altitudes[uavs[i]]), int(open_targets[j])),
            b.params,
            self.cfg.planner,
            self.cfg.search,
            self.seed,
            self.planning,
            check_budget,
        )
        if self.gains.estimated is not None:
            self.estimated_routes += int(self.gains.estimated.sum())
        walled = ~np.isfinite(self.gains.length).any(axis=0)
        if walled.any():  # no UAV has a route: leave these targets out and assign again
            self.unreachable[open_targets[walled]] = True
            self._assign(uavs, check_budget)
            return
        values = np.asarray(b.target_value, float)[open_targets]
        required = np.asarray(b.required_uavs)[open_targets]
        high = np.asarray(b.target_high, bool)[open_targets]
        problem = AssignmentProblem(
            self.gains.gain, self.gains.cost(b.assignment.cost), values, required, high
        )
        objective, weight = b.assignment.objective, b.assignment.cost_weight
        try:
            result = solve_assignment(problem, objective, weight)
        except PlanningError:
            self.assign_failures += 1
            soft = AssignmentProblem(
                problem.gain, problem.cost, values, required, np.zeros(len(values), bool)
            )
            result = solve_assignment(soft, objective, weight)
        for k, i in enumerate(uavs):
            j_local = int(result.target_of[k])
            if j_local < 0:
                self._start_sweep(int(i))
                continue
            team = np.flatnonzero(result.target_of == j_local)
            rank = int(np.flatnonzero(team == k)[0])
            j = int(open_targets[j_local])
            planned = self.gains.paths.get((k, j_local))
            goal = self._intercept(int(i), j)
            if planned is None:  # an estimated pair: plan its route now
                route = self._route(int(i), j, goal)
                if route is None:  # none after all: the next target this UAV can reach
                    self._next_target(int(i))
                    continue
            else:
                route = planned.points
                if np.linalg.norm(goal[:2] - route[-1, :2]) > self.cfg.replan_distance:
                    route = self._route(int(i), j, goal)  # a moving target: meet it ahead
                    if route is None:
                        route = planned.points
            self._start_transit(int(i), j, route, rank, len(team))

    def _detection_probability(
        self, targets: np.ndarray
    ) -> Callable[[int, float], float] | None:
        """P(detect target j | searching ``area`` m² of it) from the belief, where the
        search keeps one (None: the gains' disc formula)."""
        search = self.search
        if not isinstance(search, BeliefSearch):
            return None
        return lambda j, area: search.detection_probability(int(targets[j]), area)

    # ------------------------------------------------------------------ phases
    def _set(
        self,
        i: int,
        phase: str,
        target: int,
        points: np.ndarray,
        speed: float,
        shape: ReferenceConfig,
        space: PlanningSpace,
    ) -> None:
        b, pc = self._b, self.percept
        pos = np.array(pc.pos[i], dtype=float)
        pts = np.vstack([pos[None], points])
        # start at the speed the UAV already has along the new reference's first leg
        legs = np.diff(pts, axis=0)
        lengths = np.linalg.norm(legs, axis=1)
        first = legs[int(np.argmax(lengths > 1e-6))] / max(float(lengths.max()), 1e-9)
        first = first / max(float(np.linalg.norm(first)), 1e-9)
        v0 = max(0.0, float(np.asarray(pc.vel[i]) @ first))
        # as plan_path does: a keep-out disc the UAV is in (it searched there) or that holds
        # the goal does not bound the corners, else every arc near the start is "invalid"
        free = space.without_discs_containing(pos, pts[-1])
        ref = build_reference(pts, speed, shape, valid=free.obstacle_free, start_speed=v0)
        body_camera = b.uavs.camera.mount == "body"
        if phase == "search" and self.cfg.camera_compensation and body_camera:
            prm = b.params
            ref = camera_compensated(ref, prm.mass, prm.linear_drag, prm.gravity)
        task = self.tasks[i]
        task.phase, task.target, task.ref, task.t0 = phase, target, ref, self.now
        task.goal = np.asarray(points[-1], dtype=float)

    def _start_transit(self, i: int, target: int, route: np.ndarray, rank: int, team: int) -> None:
        task = self.tasks[i]
        task.rank, task.team, task.widen = rank, team, 0
        if not self.search.transit_first:  # the search's legs carry their own transits
            task.target, task.phase = target, "search"
            self.search.start(i)
            return
        space = self._space(float(self.altitudes[i]), target)
        self._set(i, "transit", target, route, self.speed, self.cfg.transit, space)

    def _intercept(self, i: int, target: int) -> np.ndarray:
        """Where to meet ``target``: its estimate when UAV i could get there (3,), at its altitude.

        Two fixed-point steps on the arrival time (straight distance plus climb at cruise
        speed, plus the time to accelerate); for a target believed static, its estimate.
        """
        pos = np.asarray(self.percept.pos[i], dtype=float)
        alt = float(self.altitudes[i])
        t_now = self.now
        goal = self.estimates(t_now)[target]
        for _ in range(2):
            dist = float(np.linalg.norm(goal[:2] - pos[:2])) + abs(alt - pos[2])
            arrive = t_now + dist / self.speed + self.speed / self.cfg.transit.max_accel
            goal = self.estimates(arrive)[target]
        return np.array([goal[0], goal[1], alt])

    def _route(self, i: int, target: int, goal: np.ndarray) -> np.ndarray | None:
        """Planned polyline from UAV i (at its altitude) to ``goal``; None if none is found."""
        alt = float(self.altitudes[i])
        start = np.array([*np.asarray(self.percept.pos[i])[:2], alt])
        try:
            path = plan_path(self._space(alt, target), start, goal, self.cfg.planner, self.seed + i,
                             self.planning)
            return path.points
        except PlanningError:
            return None

    def _start_sweep(self, i: int) -> None:
        b = self._b
        alt = float(self.altitudes[i])
        space = self._space(alt, -1)
        spacing = lane_spacing(float(self.footprints[i]), self.cfg.search)
        lanes = sweep_lanes(space, spacing, b.n_uavs, i, self.cfg.search)
        budget = self.speed * max(0.0, self.duration - self.now) + 10.0
        lanes = truncate_polyline(lanes, budget)
        here = np.array([*np.asarray(self.percept.pos[i])[:2], alt])
        if len(lanes) == 0:
            lanes = here[None]
        first = self._route(i, -1, lanes[0])
        if first is None:  # its strip cannot be reached from here: hold the position
            first = here[None]
        pts = connect_waypoints(
            space, np.vstack([first, lanes]), self.cfg.planner, self.seed + 31 * i,
            self.planning,
        )
        self._set(i, "sweep", -1, pts, self.speed, self.cfg.transit, space)

    # ------------------------------------------------------------------ decisions
    def _update_tasks(self) -> None:
        pc = self.percept
        budget_end = self.planning.checks + self.cfg.decision_checks
        self.targets.update(pc)
        alive = np.array(pc.alive, dtype=bool)
        lost = self._alive & ~alive
        self._alive = alive
        self.search.update()
        self._detected |= self.search.detected(np.asarray(pc.detected, dtype=bool))
        if lost.any():
            self.replans += 1
            redo = [i for i in np.flatnonzero(alive) if self.tasks[i].phase != "sweep"]
            self._assign(np.array(redo, dtype=int), self.cfg.reassign_checks)
        for i in np.flatnonzero(alive):
            if self.planning.checks >= budget_end:  # the rest wait for the next decision
                self.deferred += 1
                break
            task = self.tasks[i]
            if task.target >= 0 and (self._detected[task.target]
                                     or self.unreachable[task.target]):
                self._next_target(i)
                continue
            if task.ref is None:
                continue
            done = self.now - task.t0 >= task.ref.duration
            if task.phase == "transit":
                arrival = task.t0 + task.ref.duration
                est = self.estimates(max(arrival, self.now))[task.target]
                if np.linalg.norm(est[:2] - task.goal[:2]) > self.cfg.replan_distance:
                    goal = self._intercept(int(i), task.target)
                    self.replans += 1
                    route = self._route(i, task.target, goal)
                    if route is None:
                        self.unreachable[task.target] = True
                        self._next_target(i)
                        continue
                    space = self._space(float(self.altitudes[i]), task.target)
                    self._set(i, "transit", task.target, route, self.speed, self.cfg.transit, space)
                elif done:
                    self.search.start(i)
            elif task.phase == "search" and self.search.replan_due(i):
                self.search.replan(i)

    def _next_target(self, i: int) -> None:
        """Send UAV i to the nearest open target it can reach (of those its search strategy
        prefers), or to its sweep."""
        while True:
            open_targets = self._open_targets()
            if len(open_targets) == 0:
                if self.tasks[i].phase != "sweep":
                    self._start_sweep(i)
                return
            choices = self.search.preferred(i, open_targets)
            est = self._aims()[choices]
            gap = np.linalg.norm(est[:, :2] - self.percept.pos[i, :2], axis=1)
            j = int(choices[np.argmin(gap)])
            if not self.search.transit_first:
                # the search plans its own transits to free legs (a report clipped onto the
                # arena's edge has no route to it, but the ground around it does)
                route = np.zeros((0, 3))
                break
            goal = self._intercept(i, j)
            route = self._route(i, j, goal)
            if route is not None:
                break
            self.unreachable[j] = True
        task = self.tasks[i]
        task.rank = int(sum(t.target == j for t in self.tasks))
        task.team = task.rank + 1
        self._start_transit(i, j, route, task.rank, task.team)

    def belief_snapshots(self) -> list[tuple[float, np.ndarray]]:
        """(time, (M, gx, gy) maps) every ``belief_snapshot_period`` s where the search keeps
        a belief (empty for the expanding square)."""
        return list(self._snapshots)

    def _keep_snapshot(self) -> None:
        last = self._snapshots[-1][0] if self._snapshots else -np.inf
        if self.now - last >= self.cfg.belief_snapshot_period - 1e-9:
            maps = self.search.maps()
            if maps is not None:
                self._snapshots.append((self.now, maps.astype(np.float32)))

    def stats(self) -> dict[str, float]:
        """Counters of the episode so far: MPC solves, rescues, fallbacks, re-plans, …"""
        tr = self.tracker
        return {
            "mpc_solves": float(tr.solves.sum()),
            "mpc_rescues": float(tr.rescues.sum()),
            "rescues": float(tr.rescues.sum()),
            "mpc_fallbacks": float(tr.failures.sum()),
            "fallbacks": float(tr.failures.sum()),
            "clock_stops": float(self.planning.clock_stops),
            "replans": float(self.replans),
            "planning_deferred": float(self.deferred),
            "assignment_relaxed": float(self.assign_failures),
            "routes_estimated": float(self.estimated_routes),
            "searches_widened": float(self.widened),
            "unreachable": float(self.unreachable.sum()),
        }

    def _predictions(self) -> dict[int, np.ndarray]:
        """Each flying UAV's predicted positions over the horizon (last MPC solution)."""
        pc = self.percept
        n = self.tracker.cfg.horizon
        out = {}
        for i in np.flatnonzero(pc.alive):
            pred = self.tracker.predicted_positions(int(i))
            out[int(i)] = pred if pred is not None else np.repeat(pc.pos[i][None], n + 1, axis=0)
        return out

    def _neighbours(self, i: int, predictions: dict[int, np.ndarray]) -> np.ndarray:
        """Predictions of the nearest flying teammates of UAV i, nearest first."""
        pos = self.percept.pos
        ids = [j for j in predictions if j != i]
        if not ids:
            return np.zeros((0, self.tracker.cfg.horizon + 1, 3))
        d = np.linalg.norm(np.asarray(pos)[ids] - pos[i], axis=1)
        near = [ids[k] for k in np.argsort(d)[: self.tracker.cfg.neighbours]]
        return np.stack([predictions[j] for j in near])

    def act(self, percept: Percept) -> Commands:
        """One ATTITUDE command (roll, pitch, yaw, thrust) per UAV from the MPC."""
        self.percept = percept
        checks = self.planning.checks
        self._update_tasks()
        heavy = self.planning.checks - checks > self.cfg.rescue_checks
        self.tracker.begin_decision(0 if heavy else None)
        self._keep_snapshot()
        n = self._b.n_uavs
        values = np.zeros((n, 4))
        level = np.full(n, int(CommandLevel.ATTITUDE), dtype=np.int64)
        hover = self.tracker.hover_input()
        horizon = self.tracker.cfg.horizon
        times = self._b.decision_dt * np.arange(horizon + 1)
        predictions = self._predictions()
        for i in range(n):
            task = self.tasks[i]
            if not percept.alive[i] or task.ref is None:
                values[i] = [0.0, 0.0, self.yaws[i], hover[2]]
                continue
            p, v, a = task.ref.sample(self.now - task.t0 + times)
            others = self._neighbours(i, predictions)
            u, _ = self.tracker.solve(
                i,
                percept.pos[i],
                percept.vel[i],
                percept.euler[i, :2],
                float(self.yaws[i]),
                p,
                v,
                a,
                others,
            )
            values[i] = [u[0], u[1], self.yaws[i], u[2]]
        return Commands(level, values)
