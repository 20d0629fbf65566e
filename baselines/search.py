"""How the classical pipeline searches for a target it has reached: a `SearchStrategy`.

A strategy is asked three things by the pipeline (`baselines.pipeline`): ``start(i)`` (UAV i
begins searching for its target ``tasks[i].target``: set its reference), ``update()``
(take in the latest percept) and ``replan_due(i)`` (whether UAV i's search leg should be
replaced now; the pipeline then calls ``replan(i)``). Two implementations:

* `ExpandingSquare`: the pipeline's fixed pattern around the target's point estimate, flown
  again wider when it ends without the target detected (``widen_factor``, up to
  ``max_widen`` times), then the UAV sweeps. The team's UAVs fly it turned by k·360°/n.
* `BeliefSearch`: each UAV's next leg is chosen on the targets' beliefs
  (`baselines.belief`) to maximise the expected detected value per second of flight: a
  receding-horizon greedy over straight lane segments, as in the coordinated search of
  Bourgault, Furukawa and Durrant-Whyte (2003, "Coordinated decentralized search for a lost
  target in a Bayesian world", IROS). Lanes lie on a lattice one lane spacing apart (lanes
  along x and along y); a candidate leg is a run of free cells on one lane, scored by
  ``g · Σ p(c)`` over its cells divided by the time to fly there (straight distance at
  cruise speed) and along it. The team does not search the same mass: a UAV plans on the
  belief with its teammates' current legs already searched. A leg is replaced when it is
  nearly flown, or when the belief under it has fallen past ``replan_drop`` of what was
  planned (a teammate or a moving target took it); a sighting or a loss re-plans through
  the pipeline's assignment. Transits are OMPL routes and the MPC flies every leg, as today.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Annotated

import numpy as np
from pydantic import Field

from baselines.belief import BeliefConfig, TeamBelief
from baselines.coverage import expanding_square, lane_spacing, search_radius
from baselines.lanes import best_leg, free_cells
from baselines.moving_search import best_moving_legs, seen_by_legs, thinned
from baselines.paths import PlanningSpace, connect_waypoints, plan_path
from baselines.reference import moving_frame, truncated
from toolkit.config import Settings
from toolkit.errors import PlanningError
from toolkit.sim.sensors import footprint_width

if TYPE_CHECKING:
    from baselines.pipeline import ClassicalPipeline


class BeliefSearchConfig(Settings):
    """Settings of the belief-driven team search."""

    belief: BeliefConfig = BeliefConfig()
    """Belief settings."""
    belief_sigma: Annotated[float, Field(ge=0.0)] = 3.0
    """Report sigma (m) from which ``search_strategy: auto`` searches on the belief (a
    declared speed bound always does)."""
    stride: Annotated[int, Field(ge=1)] = 8
    """Belief cells between candidate leg ends along a lane."""
    lane_overlap: Annotated[float, Field(ge=0.0, lt=1.0)] = 0.1
    """Fraction of a UAV's footprint width shared by neighbouring lanes: the belief records
    what each pass saw, so a lane needs only the margin for the tracking error."""
    min_leg: Annotated[float, Field(gt=0.0)] = 2.0
    """Shortest leg, m."""
    max_leg: Annotated[float, Field(gt=0.0)] = 20.0
    """Longest leg, m (a receding horizon: longer stretches are flown as several legs)."""
    turn_time: Annotated[float, Field(ge=0.0)] = 1.0
    """Time a leg costs on top of its length (turning onto it), s."""
    lookahead: Annotated[float, Field(ge=0.0)] = 1.5
    """For a moving target, legs are chosen on its belief this long after the UAV could
    reach the belief's centre (a leg takes seconds to fly), s."""
    climb_slope: Annotated[float, Field(ge=0.0)] = 0.5
    """Slope (rise over run) at which a UAV below (or above) its search altitude climbs
    towards its next leg, where that segment is free; where the leg is too near for it, or
    the climb is blocked, it climbs in place first."""
    lead_time: Annotated[float, Field(ge=0.0)] = 0.6
    """Time before a leg's end at which the next one is chosen, s."""
    replan_drop: Annotated[float, Field(gt=0.0, lt=1.0)] = 0.5
    """A leg is replaced when the mass still under it falls below this fraction of what
    was planned for the part not yet flown."""
    moving_horizon: Annotated[float, Field(gt=0.0)] = 2.0
    """A leg for a target with a speed bound (`baselines.moving_search`) is replaced after
    this long (a receding horizon), s."""
    headings: Annotated[int, Field(ge=4)] = 24
    """Directions of the candidate legs for a target with a speed bound."""
    moving_max_leg: Annotated[float, Field(gt=0.0)] = 40.0
    """Longest candidate leg for a target with a speed bound, m; the lengths tried run
    geometrically from twice ``min_leg`` to it in ``moving_leg_steps`` steps."""
    moving_leg_steps: Annotated[int, Field(ge=1)] = 5
    """Number of candidate leg lengths for a target with a speed bound."""
    scored_particles: Annotated[int, Field(ge=10)] = 500
    """Particles (a systematic resample of the belief's) over which the legs for a target
    with a speed bound are scored."""


class SearchStrategy:
    """What the pipeline asks of a search (see the module docstring)."""

    transit_first = True
    """Whether the pipeline flies a transit to the target's estimate before ``start``."""

    def __init__(self, host: ClassicalPipeline) -> None:
        self.host = host

    def start(self, i: int) -> None:
        """Begin UAV i's search for its target: set its reference."""
        raise NotImplementedError

    def update(self) -> None:
        """Take in the host's latest percept."""

    def replan_due(self, i: int) -> bool:
        """Whether UAV i's search leg should be replaced now."""
        task = self.host.tasks[i]
        return task.ref is not None and self.host.now - task.t0 >= task.ref.duration

    def replan(self, i: int) -> None:
        """Replace UAV i's search leg."""
        self.start(i)

    def detected(self, reported: np.ndarray) -> np.ndarray:
        """(M,) targets the search counts as found, given the percept's detections."""
        return reported

    def preferred(self, i: int, open_targets: np.ndarray) -> np.ndarray:
        """The open targets UAV i should choose its next one among (all of them)."""
        return open_targets

    def maps(self) -> np.ndarray | None:
        """(M, gx, gy) the targets' beliefs, where the strategy keeps them."""
        return None

    def centres(self) -> np.ndarray | None:
        """(M, 2) the centres of mass of the targets' beliefs, where the strategy keeps them."""
        return None


def search_altitude(host: ClassicalPipeline, i: int, wide: bool) -> float:
    """UAV i's search altitude: its layer, or high under the ceiling for a wide search."""
    cfg, b = host.cfg, host.brief
    alt = float(host.altitudes[i])
    if wide and cfg.high_search:
        layer = i % max(1, cfg.layers)
        top = float(b.bounds[2, 1]) - cfg.search_ceiling_margin - cfg.layer_step * layer
        alt = max(alt, top)
    return alt


class ExpandingSquare(SearchStrategy):
    """The expanding square around the target's estimate, widened when it fails."""

    def start(self, i: int) -> None:
        """Fly the expanding square around the target's estimate (wider with every
        ``widen``; high and fast where the search is wide)."""
        h = self.host
        b, cfg = h.brief, h.cfg
        task = h.tasks[i]
        j = task.target
        wide = float(b.report_sigma[j]) >= cfg.wide_search_sigma or task.widen > 0
        alt = search_altitude(h, i, wide)
        footprint = footprint_width(alt, h.view)
        centre = np.array([*h.estimates(h.now)[j, :2], alt])
        spacing = lane_spacing(footprint, cfg.search)
        radius = search_radius(float(b.report_sigma[j]), cfg.search)
        radius *= cfg.widen_factor ** task.widen
        turn = 2.0 * math.pi * task.rank / max(1, task.team)
        pattern = expanding_square(centre, spacing, radius, turn)
        space = h._space(alt, j)
        pts = connect_waypoints(space, pattern, cfg.planner, h.seed + 31 * i, h.planning)
        speed = cfg.wide_search_speed if wide else cfg.search_speed
        shape = cfg.wide_searching if wide else cfg.searching
        h._set(i, "search", j, pts, speed, shape, space)
        if h._moving() and task.ref is not None:
            # fly the pattern in the target's frame, so it stays centred on the estimate
            t0 = h.now
            ts = np.arange(0.0, task.ref.duration + 0.2, 0.1)
            est0 = h.estimates(t0)[j]
            disp = np.array([h.estimates(t0 + t)[j] - est0 for t in ts])
            disp[:, 2] = 0.0
            task.ref = truncated(moving_frame(task.ref, ts, disp), space.obstacle_free)

    def replan(self, i: int) -> None:
        """Widen the square (up to ``max_widen`` times), then sweep."""
        h = self.host
        task = h.tasks[i]
        if task.widen < h.cfg.max_widen:
            task.widen += 1
            h.widened += 1
            self.start(i)
        else:
            h._start_sweep(i)


class BeliefSearch(SearchStrategy):
    """Belief-driven team search: each UAV flies the leg of most expected value per second."""

    transit_first = False

    def __init__(self, host: ClassicalPipeline) -> None:
        super().__init__(host)
        self.cfg: BeliefSearchConfig = host.cfg.belief_search
        b = host.brief
        self.belief = TeamBelief(b, self.cfg.belief, host.seed)
        self.centres_grid = self.belief.spec.centres()
        n = b.n_uavs
        self.claims: list[np.ndarray | None] = [None] * n
        """Each UAV's current leg cells (gx, gy) bool, or None."""
        self.planned = np.zeros(n)
        """Belief mass under each UAV's leg when it was chosen."""
        self._free: dict[int, np.ndarray] = {}
        self._maps: np.ndarray | None = None
        self.legs = 0
        self.heading_legs: list[tuple[np.ndarray, float] | None] = [None] * n
        """Each UAV's current leg for a moving target: its end (2,) and when it was chosen."""

    def update(self) -> None:
        """Propagate the belief and take in the percept's looks and sightings."""
        self.belief.update(self.host.percept)
        self._maps = None

    def maps(self) -> np.ndarray:
        """(M, gx, gy) the targets' beliefs now."""
        if self._maps is None:
            self._maps = self.belief.maps()
        return self._maps

    def centres(self) -> np.ndarray:
        """(M, 2) the centres of mass of the targets' beliefs now."""
        maps = self.maps()
        return np.einsum("mxy,xyk->mk", maps, self.centres_grid) / maps.sum(axis=(1, 2))[:, None]

    def detected(self, reported: np.ndarray) -> np.ndarray:
        """Reported detections, confirmed by the belief where false ones are declared."""
        if self.host.brief.false_detection_rate <= 0.0:
            return reported
        return reported & (self.belief.confidence >= self.cfg.belief.confirm_probability)

    def preferred(self, i: int, open_targets: np.ndarray) -> np.ndarray:
        """Moving targets no teammate searches, where there are any: a moving target's
        belief spreads for as long as nobody looks (the area grows with the time squared),
        a static one's waits; otherwise every open target."""
        tasks, alive = self.host.tasks, self.host.percept.alive
        served = {t.target for k, t in enumerate(tasks)
                  if k != i and alive[k] and t.phase in ("transit", "search")}
        alone = [j for j in open_targets if self.belief.moving[j] and int(j) not in served]
        return np.array(alone, dtype=int) if alone else open_targets

    def detection_probability(self, j: int, area: float) -> float:
        """Probability that searching ``area`` m² of target j's densest cells finds it."""
        p = np.sort(self.maps()[j].ravel())[::-1]
        cells = int(area / self.belief.spec.cell ** 2)
        return self.belief.g * float(p[: max(0, cells)].sum())

    def _free_at(self, space: PlanningSpace, alt: float) -> np.ndarray:
        key = id(space)
        if key not in self._free:
            self._free[key] = free_cells(space, self.centres_grid, alt)
        return self._free[key]

    def _planning_mass(self, i: int, j: int) -> np.ndarray:
        """Target j's belief with the teammates' current legs already searched; a moving
        one's as it will be when UAV i gets there (``lookahead``)."""
        mass = self.maps()[j].copy()
        if self.belief.moving[j]:
            centre = (mass[..., None] * self.centres_grid).sum(axis=(0, 1))
            gap = float(np.linalg.norm(centre - np.asarray(self.host.percept.pos[i, :2])))
            ahead = gap / self.host.speed + self.cfg.lookahead
            mass = self.belief.predicted(j, ahead)
        for k, claim in enumerate(self.claims):
            if k != i and claim is not None and self.host.percept.alive[k]:
                mass[claim] *= 1.0 - self.belief.g
        return mass

    def start(self, i: int) -> None:
        """Choose and fly UAV i's next leg (transit by OMPL where a straight one collides)."""
        h = self.host
        b, hc = h.brief, h.cfg
        task = h.tasks[i]
        j = task.target
        alt = search_altitude(h, i, True)
        space = h._space(alt, j)
        self.heading_legs[i] = None
        if self.belief.moving[j]:
            self._start_moving(i, j, alt, space)
            return
        free = self._free_at(space, alt)
        spacing = footprint_width(alt, h.view) * (1.0 - self.cfg.lane_overlap)
        pos = np.asarray(h.percept.pos[i], float)
        mass = self._planning_mass(i, j)
        legs = best_leg(mass, free, self.centres_grid, self.belief.spec.cell, spacing, pos[:2],
                        h.speed, hc.wide_search_speed, float(b.target_value[j]) * self.belief.g,
                        self.cfg)
        here = np.array([*pos[:2], alt])
        climb = abs(pos[2] - alt) > 0.3
        # where a straight climb onto the leg is not flown, climb (or descend) in place first
        in_place = not climb or space.segment_valid(pos, here)
        for _, a, z in legs:
            p_a, p_z = np.array([*a, alt]), np.array([*z, alt])
            if not space.segment_valid(p_a, p_z):
                continue
            route = self._climb_onto(i, space, pos, p_a) if climb else None
            if route is not None:
                pass
            elif in_place:
                route = self._transit(i, space, here, p_a)
                if route is None:
                    continue
                if climb:
                    route = np.vstack([here[None], route])
            else:
                continue
            h._set(i, "search", j, np.vstack([route, p_z[None]]), hc.wide_search_speed,
                   hc.wide_searching, space)
            self.claims[i] = self._leg_cells(a, z, spacing)
            self.planned[i] = float(mass[self.claims[i]].sum())
            self.legs += 1
            return
        self.claims[i] = None
        h._start_sweep(i)

    def _start_moving(self, i: int, j: int, alt: float, space: PlanningSpace) -> None:
        """Fly UAV i along the heading of most expected value per second over target j's
        particles in motion (`baselines.moving_search`), its teammates' legs counted."""
        h = self.host
        pc, g = h.percept, self.belief.g
        cloud = self.belief.targets[j]
        pos, vel = cloud.pos, cloud.vel
        weight = np.array(cloud.w, dtype=float)
        speed = h.cfg.wide_search_speed
        for k, leg in enumerate(self.heading_legs):
            if k != i and leg is not None and pc.alive[k]:
                here_k = np.asarray(pc.pos[k, :2], float)
                seen = seen_by_legs(pos, vel, here_k[None], leg[0][None], speed,
                                    self._reach(k))[0]
                weight[seen] *= 1.0 - g
        pos, vel, weight = thinned(pos, vel, weight, self.cfg.scored_particles)
        me = np.asarray(pc.pos[i], float)
        accel = h.cfg.wide_searching.max_accel
        legs = best_moving_legs(pos, vel, weight, me[:2], np.asarray(pc.vel[i], float)[:2],
                                speed, accel, self._reach(i),
                                float(h.brief.target_value[j]) * g, self.cfg.headings,
                                self._moving_lengths(), self.cfg.turn_time)
        level = np.array([*me[:2], alt])
        climb = abs(me[2] - alt) > 0.3
        space = space.without_discs_containing(me)  # a threat zone it searched in: fly out
        for _, end in legs:
            goal = np.array([*end, alt])
            if not space.point_valid(goal):
                continue
            if climb:
                route = self._climb_onto(i, space, me, goal)
                if route is None and space.segment_valid(me, level) \
                        and space.segment_valid(level, goal):
                    route = np.vstack([level[None], goal[None]])
            else:
                route = goal[None] if space.segment_valid(me, goal) else None
            if route is None:
                continue
            route = self._braked(i, space, me, route, accel)
            h._set(i, "search", j, route, speed, h.cfg.wide_searching, space)
            self.claims[i] = None
            self.heading_legs[i] = (np.asarray(end, float), h.now)
            self.legs += 1
            return
        self.claims[i] = None
        h._start_sweep(i)

    def _braked(self, i: int, space: PlanningSpace, me: np.ndarray, route: np.ndarray,
                accel: float) -> np.ndarray:
        """``route`` with a stop ahead first where it turns back on the UAV's velocity: the
        reference then brakes along the way the UAV flies (at ``accel``) before turning,
        instead of starting from rest while the UAV still moves the other way."""
        v = np.asarray(self.host.percept.vel[i], float)
        ahead = route[0] - me
        speed = float(np.linalg.norm(v[:2]))
        if speed < 0.5 or float(v[:2] @ ahead[:2]) >= 0.0:
            return route
        stop = me + np.array([*(v[:2] * (0.5 * speed / accel)), 0.0])
        stop[2] = route[0][2]
        if not (space.segment_valid(me, stop) and space.segment_valid(stop, route[0])):
            return route
        return np.vstack([stop[None], route])

    def _moving_lengths(self) -> tuple[float, ...]:
        """Candidate leg lengths for a target with a speed bound, m."""
        c = self.cfg
        short = min(2.0 * c.min_leg, c.moving_max_leg)
        return tuple(float(x) for x in np.geomspace(short, c.moving_max_leg, c.moving_leg_steps))

    def _reach(self, i: int) -> float:
        """Half the footprint width of UAV i at its search altitude, less the lane overlap."""
        alt = search_altitude(self.host, i, True)
        return 0.5 * footprint_width(alt, self.host.view) * (1.0 - self.cfg.lane_overlap)

    def _climb_onto(self, i: int, space: PlanningSpace, pos: np.ndarray,
                    goal: np.ndarray) -> np.ndarray | None:
        """Polyline (K, 3) from ``pos`` to ``goal`` (at the search altitude) that climbs (or
        descends) at ``climb_slope`` towards it, in place first only for what the slope
        cannot make up over the distance, then flies level (straight where free, else
        OMPL); None where that climb is blocked."""
        rise = float(goal[2]) - float(pos[2])
        gap = goal[:2] - pos[:2]
        run = float(np.linalg.norm(gap))
        slope = self.cfg.climb_slope
        if run <= 0.0 or slope <= 0.0:
            return None
        along = min(run, abs(rise) / slope)
        top = np.array([*(pos[:2] + gap * (along / run)), goal[2]])
        pts = [top]
        lift = abs(rise) - slope * along
        if lift > 1e-6:  # too near for the slope: rise the rest in place first
            pts.insert(0, np.array([*pos[:2], pos[2] + math.copysign(lift, rise)]))
        legs = [pos, *pts]
        if not all(space.segment_valid(a, b) for a, b in zip(legs[:-1], legs[1:], strict=True)):
            return None
        if np.linalg.norm(goal - top) > 1e-6:
            rest = self._transit(i, space, top, goal)
            if rest is None:
                return None
            pts += list(rest)
        return np.array(pts)

    def _transit(self, i: int, space: PlanningSpace, here: np.ndarray,
                 goal: np.ndarray) -> np.ndarray | None:
        """Polyline (K, 3) from ``here`` to ``goal``: straight where free, else OMPL."""
        if space.point_valid(here) and space.segment_valid(here, goal):
            return goal[None]
        try:
            path = plan_path(space, here, goal, self.host.cfg.planner, self.host.seed + i,
                             self.host.planning)
        except PlanningError:
            return None
        return path.points[1:]

    def _leg_cells(self, a: np.ndarray, z: np.ndarray, spacing: float) -> np.ndarray:
        """(gx, gy) bool: cells within half a lane spacing of the leg a → z."""
        c = self.centres_grid
        ab = z - a
        denom = max(float(ab @ ab), 1e-12)
        t = np.clip(((c[..., 0] - a[0]) * ab[0] + (c[..., 1] - a[1]) * ab[1]) / denom, 0.0, 1.0)
        d = np.hypot(c[..., 0] - a[0] - t * ab[0], c[..., 1] - a[1] - t * ab[1])
        return d <= 0.5 * spacing + 1e-9

    def replan_due(self, i: int) -> bool:
        """Nearly flown, or (a static target) the mass under the rest of the leg fell past
        ``replan_drop``."""
        h = self.host
        task = h.tasks[i]
        if task.ref is None:
            return False
        left = task.ref.duration - (h.now - task.t0)
        if left <= self.cfg.lead_time:
            return True
        claim = self.claims[i]
        if self.belief.moving[task.target]:
            return h.now - task.t0 >= self.cfg.moving_horizon
        if claim is None or self.planned[i] <= 0.0:
            return False
        expected = self.planned[i] * left / max(task.ref.duration, 1e-9)
        now = float(self.maps()[task.target][claim].sum())
        return now < self.cfg.replan_drop * expected
