"""Where each target may be: a probability map per target on the coverage grid, each cell
cut into ``subdivision``² belief cells.

Built from the :class:`~toolkit.knowledge.Briefing` and updated from the
:class:`~toolkit.knowledge.Percept` alone (no ground truth), as in classical search theory
(Koopman; Stone, *Theory of Optimal Search*):

* **Prior**: the report's Gaussian (its sigma per horizontal axis) integrated over each
  cell, clipped to the arena (the grid is the arena) and zero on cells whose centre lies
  inside an obstacle; a sigma of 0 puts all mass on the report's cell.
* **Bayes update** at every decision step: a belief cell whose centre a camera sees (the
  simulation's camera kernel on the estimated poses, so a tilted body camera's footprint is
  where it really is) is searched with probability
  ``g = detection_probability · footprint_confidence``; if the target was not
  reported there, ``p(c) ← p(c)·(1 − g·seen(c)) / Σ`` (the posterior given no detection).
* **Sighting**: the map collapses onto the sighting's cell. Where the scenario declares
  false detections, a sighting is true with the posterior probability
  ``w = g·p(c) / (g·p(c) + f)`` (``f``: chance of a false report naming this target in one
  step), and only that weight collapses; the rest stays spread.
* **Motion** (only where the briefing declares ``report.max_speed``): the map is carried by
  particles, each driving a constant velocity of at most the bound (half of them at the
  bound, ``cruise_fraction``) and redrawing it at ``turn_rate`` per second (stops, turns);
  a particle that would leave the arena or enter an obstacle stays and redraws. Every
  particle moves at most ``max_speed·dt`` per step, so the mass never outruns the bound,
  and weights are renormalised, so it is conserved. With no bound declared the target is
  believed static, and the map only changes by looks.
"""

from __future__ import annotations

import math
from typing import Annotated

import numpy as np
from pydantic import Field
from scipy.special import ndtr

from toolkit.config import Settings
from toolkit.knowledge import Briefing, Percept
from toolkit.sim.sensors import GridSpec, update_camera


class BeliefConfig(Settings):
    """Settings of the target belief."""

    footprint_confidence: Annotated[float, Field(gt=0.0, le=1.0)] = 0.9
    """Probability that a target in a cell whose centre a camera sees is in view (the cell
    is larger than a point, and its edge may lie outside the footprint)."""
    particles: Annotated[int, Field(ge=100)] = 2000
    """Particles of a target with a declared speed bound."""
    turn_rate: Annotated[float, Field(ge=0.0)] = 0.1
    """Times per second a particle redraws its velocity (turns, stops, starts), 1/s."""
    cruise_fraction: Annotated[float, Field(ge=0.0, le=1.0)] = 0.5
    """Share of drawn velocities at the bound itself (a vehicle on the move drives at its
    speed); the others' speeds are uniform between 0 and the bound."""
    resample_fraction: Annotated[float, Field(gt=0.0, le=1.0)] = 0.5
    """Effective sample size, as a fraction of the particles, below which they are
    resampled."""
    confirm_probability: Annotated[float, Field(gt=0.0, le=1.0)] = 0.9
    """Where false detections are declared: posterior probability of a sighting from which
    its target counts as found (below it, the search goes on)."""
    stream: Annotated[int, Field(ge=0)] = 26
    """Index of the belief's random stream (drawn from ``[episode seed, stream]``): the
    particles' draws, turns and resampling. Changing it changes nothing but those draws, so
    it measures how much a result owes to them."""
    subdivision: Annotated[int, Field(ge=1, le=8)] = 2
    """Belief cells per coverage-grid cell edge: a look marks the belief cells whose centre
    the camera sees, so a cell much larger than a footprint's edge error would count ground
    outside the footprint as searched, or leave ground inside it unsearched."""


def belief_grid(grid: GridSpec, subdivision: int) -> GridSpec:
    """The grid ``grid`` with every cell cut into ``subdivision``² equal cells."""
    k = int(subdivision)
    return GridSpec(np.asarray(grid.origin, float), float(grid.cell) / k,
                    (grid.shape[0] * k, grid.shape[1] * k))


def obstacle_free_cells(briefing: Briefing, grid: GridSpec | None = None) -> np.ndarray:
    """(gx, gy) bool: cells of ``grid`` (default: the coverage grid) whose centre (on the
    ground) lies outside every obstacle."""
    grid = grid if grid is not None else briefing.grid
    c = grid.centres().reshape(-1, 2)
    pts = np.column_stack([c, np.full(len(c), 0.05)])
    return (briefing.world.fast_distance(pts) > 0.0).reshape(grid.shape)


def gaussian_prior(
    grid: GridSpec, free: np.ndarray, centre: np.ndarray, sigma: float
) -> np.ndarray:
    """(gx, gy) prior: N(centre, sigma²) per axis integrated over each cell, zero where not
    ``free``, normalised (the report's cell alone for sigma 0)."""
    gx, gy = grid.shape
    if sigma <= 0.0:
        p = np.zeros(grid.shape)
        ix, iy = grid.cell_index(np.asarray(centre)[None, :2], clip=True)[0]
        p[ix, iy] = 1.0
    else:
        ex = grid.origin[0] + grid.cell * np.arange(gx + 1)
        ey = grid.origin[1] + grid.cell * np.arange(gy + 1)
        px = np.diff(ndtr((ex - centre[0]) / sigma))
        py = np.diff(ndtr((ey - centre[1]) / sigma))
        p = np.outer(px, py)
    masked = np.where(free, p, 0.0)
    total = float(masked.sum())
    if total <= 0.0:  # all of the report's mass is inside an obstacle: keep the free cells
        masked = np.where(free, 1.0, 0.0)
        total = float(masked.sum())
    return masked / total


class GridBelief:
    """A static target's belief: one probability per cell (exact Bayes on the grid)."""

    def __init__(self, prior: np.ndarray) -> None:
        self.p = np.array(prior, dtype=float)

    def grid(self, ahead: float = 0.0) -> np.ndarray:
        """(gx, gy) probabilities, summing to 1 (the same at any time ``ahead``)."""
        return self.p

    def observe(self, search: np.ndarray) -> float:
        """Bayes update for no detection, given per-cell search probabilities (gx, gy).

        Returns the prior probability that this look would have detected the target.
        """
        hit = float((self.p * search).sum())
        if hit >= 1.0 - 1e-12:
            return hit
        post = self.p * (1.0 - search)
        self.p = post / post.sum()
        return hit

    def collapse(self, cell: tuple[int, int], weight: float = 1.0) -> None:
        """Move ``weight`` of the mass onto ``cell`` (a sighting there)."""
        self.p *= 1.0 - weight
        self.p[cell] += weight

    def propagate(self, dt: float, rng: np.random.Generator) -> None:
        """A static target does not move."""


class ParticleBelief:
    """A target with a declared speed bound: weighted particles driving at most that speed."""

    def __init__(
        self,
        grid: GridSpec,
        free: np.ndarray,
        prior: np.ndarray,
        max_speed: float,
        cfg: BeliefConfig,
        rng: np.random.Generator,
    ) -> None:
        self.spec, self.free, self.max_speed, self.cfg = grid, free, float(max_speed), cfg
        n = cfg.particles
        flat = rng.choice(prior.size, size=n, p=prior.ravel())
        ix, iy = np.unravel_index(flat, prior.shape)
        offset = rng.random((n, 2))
        self.pos = grid.origin + (np.column_stack([ix, iy]) + offset) * grid.cell
        self.vel = self._draw_velocities(n, rng)
        self.w = np.full(n, 1.0 / n)

    def _draw_velocities(self, n: int, rng: np.random.Generator) -> np.ndarray:
        """Velocities (n, 2): a uniform heading; the speed is the bound for a
        ``cruise_fraction`` share, else uniform in [0, max_speed]."""
        heading = rng.uniform(0.0, 2.0 * math.pi, n)
        speed = rng.uniform(0.0, self.max_speed, n)
        speed[rng.random(n) < self.cfg.cruise_fraction] = self.max_speed
        return np.column_stack([speed * np.cos(heading), speed * np.sin(heading)])

    def _cells(self, pos: np.ndarray) -> np.ndarray:
        """Cell indices (P, 2) of positions, -1 rows outside the grid."""
        return self.spec.cell_index(pos)

    def grid(self, ahead: float = 0.0) -> np.ndarray:
        """(gx, gy) probabilities (the particles' weights per cell), summing to 1; with
        ``ahead`` > 0 s, where the particles will be if they keep their velocities."""
        pos = self.pos
        if ahead > 0.0:
            new = self.pos + self.vel * ahead
            idx = self._cells(new)
            ok = idx[:, 0] >= 0
            ok[ok] = self.free[idx[ok, 0], idx[ok, 1]]
            pos = np.where(ok[:, None], new, self.pos)
        idx = self._cells(pos)
        flat = idx[:, 0] * self.spec.shape[1] + idx[:, 1]
        size = self.spec.shape[0] * self.spec.shape[1]
        return np.bincount(flat, weights=self.w, minlength=size).reshape(self.spec.shape)

    def observe(self, search: np.ndarray) -> float:
        """Bayes update for no detection (per-cell search probabilities (gx, gy)).

        Returns the prior probability that this look would have detected the target.
        """
        idx = self._cells(self.pos)
        g = search[idx[:, 0], idx[:, 1]]
        hit = float(self.w @ g)
        if hit >= 1.0 - 1e-12:
            return hit
        post = self.w * (1.0 - g)
        self.w = post / post.sum()
        return hit

    def collapse(self, cell: tuple[int, int], weight: float = 1.0,
                 rng: np.random.Generator | None = None) -> None:
        """Move ``weight`` of the mass onto ``cell``: that share of the particles is put
        there (spread over the cell, with fresh velocities)."""
        rng = rng if rng is not None else np.random.default_rng(0)
        n = len(self.w)
        k = n if weight >= 1.0 else int(round(weight * n))
        if k == 0:
            return
        self._resample(rng)
        moved = rng.choice(n, size=k, replace=False) if k < n else np.arange(n)
        spread = np.asarray(cell) + rng.random((k, 2))
        self.pos[moved] = self.spec.origin + spread * self.spec.cell
        self.vel[moved] = self._draw_velocities(k, rng)

    def _resample(self, rng: np.random.Generator) -> None:
        """Systematic resampling to equal weights."""
        n = len(self.w)
        edges = np.cumsum(self.w)
        edges[-1] = 1.0
        pick = np.searchsorted(edges, (rng.random() + np.arange(n)) / n)
        self.pos, self.vel = self.pos[pick].copy(), self.vel[pick].copy()
        self.w = np.full(n, 1.0 / n)

    def propagate(self, dt: float, rng: np.random.Generator) -> None:
        """Drive every particle ``dt`` seconds; blocked ones stay and redraw."""
        n = len(self.w)
        turn = rng.random(n) < 1.0 - math.exp(-self.cfg.turn_rate * dt)
        if turn.any():
            self.vel[turn] = self._draw_velocities(int(turn.sum()), rng)
        new = self.pos + self.vel * dt
        idx = self._cells(new)
        inside = idx[:, 0] >= 0
        ok = inside.copy()
        ok[inside] = self.free[idx[inside, 0], idx[inside, 1]]
        self.pos[ok] = new[ok]
        if (~ok).any():
            self.vel[~ok] = self._draw_velocities(int((~ok).sum()), rng)
        ess = 1.0 / float(self.w @ self.w)
        if ess < self.cfg.resample_fraction * n:
            self._resample(rng)


class TeamBelief:
    """The beliefs of all targets of a briefing, kept up to date from the percepts."""

    def __init__(self, briefing: Briefing, cfg: BeliefConfig | None = None, seed: int = 0) -> None:
        self.cfg = cfg if cfg is not None else BeliefConfig()
        self.brief = briefing
        self.spec = belief_grid(briefing.grid, self.cfg.subdivision)
        """The belief's grid: the coverage grid, subdivided (``subdivision``)."""
        self.free = obstacle_free_cells(briefing, self.spec)
        self.rng = np.random.default_rng([int(seed), self.cfg.stream])
        self.g = float(briefing.detection_probability) * self.cfg.footprint_confidence
        self.targets: list[GridBelief | ParticleBelief] = []
        for t in briefing.targets:
            prior = gaussian_prior(self.spec, self.free, np.asarray(t.report), t.report_sigma)
            if t.max_speed:
                self.targets.append(
                    ParticleBelief(self.spec, self.free, prior, t.max_speed, self.cfg, self.rng)
                )
            else:
                self.targets.append(GridBelief(prior))
        m = briefing.n_targets
        self.found = np.zeros(m, dtype=bool)
        """(M,) targets believed found (a sighting collapsed their map)."""
        self.confidence = np.zeros(m)
        """(M,) posterior probability that the target is where it was last sighted."""
        self._seen_time = np.full(m, np.nan)
        self._time = float(briefing.initial.time)
        self.change = np.zeros(m)
        """(M,) probability mass searched away since `reset_change` (per target)."""

    @property
    def moving(self) -> np.ndarray:
        """(M,) whether each target's belief moves (a speed bound is declared)."""
        return np.array([isinstance(b, ParticleBelief) for b in self.targets])

    def maps(self) -> np.ndarray:
        """(M, gx, gy) each target's probability map."""
        return np.stack([b.grid() for b in self.targets])

    def predicted(self, j: int, ahead: float) -> np.ndarray:
        """(gx, gy) target j's map ``ahead`` seconds on, its particles keeping their
        velocities (a static target's map itself)."""
        return self.targets[j].grid(ahead)

    def looked(self, percept: Percept) -> np.ndarray:
        """(gx, gy) bool: belief cells whose centre a camera sees at this step (each alive
        UAV's footprint at its estimated pose, by the simulation's camera kernel).

        Only the footprints at the decision steps count: the coverage grid's cells seen in
        between are coarser than the belief's, and counting them whole would empty ground
        that no camera saw."""
        b = self.brief
        n = b.n_uavs
        bits = np.zeros((1, *self.spec.shape), dtype=np.int64)
        first = np.full((1, *self.spec.shape), np.inf)
        none = np.zeros((1, n, 0), dtype=np.bool_)
        update_camera(
            np.asarray(percept.pos, float)[None], np.asarray(percept.quat, float)[None],
            np.asarray(percept.alive, bool)[None], b.uavs.camera.mount == "gimbal",
            math.tan(0.5 * math.radians(b.uavs.camera.view_angle_deg)),
            np.asarray(self.spec.origin, float), float(self.spec.cell), bits, first,
            np.array([float(percept.time)]), np.zeros((1, 0, 3)), none.copy(),
            np.zeros((1, 0), dtype=np.bool_), np.zeros((1, 0)), none.copy(), none.copy(),
        )
        return bits[0] != 0

    def update(self, percept: Percept) -> None:
        """Propagate to the percept's time, then take in its looks and sightings."""
        t = float(percept.time)
        dt = t - self._time
        self._time = t
        if dt > 0.0:
            for b in self.targets:
                b.propagate(dt, self.rng)
        search = self.looked(percept) * self.g
        seen_time = np.asarray(percept.seen_time, float)
        for j, belief in enumerate(self.targets):
            sighted = np.isfinite(seen_time[j]) and seen_time[j] != self._seen_time[j]
            if sighted:
                self._seen_time[j] = seen_time[j]
                self._sighting(j, np.asarray(percept.seen_pos[j], float))
            elif not self.found[j] or self.moving[j]:
                self.change[j] += belief.observe(search)

    def _sighting(self, j: int, pos: np.ndarray) -> None:
        """Collapse target j's map at a sighting (partly where false reports are declared)."""
        belief = self.targets[j]
        cell = tuple(int(v) for v in self.spec.cell_index(pos[None, :2], clip=True)[0])
        weight = self.sighting_weight(float(belief.grid()[cell]))
        self.confidence[j] = max(self.confidence[j], weight) if self.found[j] else weight
        self.found[j] = True
        if isinstance(belief, ParticleBelief):
            belief.collapse(cell, weight, self.rng)
        else:
            belief.collapse(cell, weight)
        self.change[j] += 1.0

    def sighting_weight(self, p_cell: float) -> float:
        """Posterior probability that a sighting in a cell of prior mass ``p_cell`` is true.

        1 where the scenario declares no false detections; otherwise Bayes between a true
        report (``g·p_cell``) and a false one naming this target in one decision step
        (``rate·N·dt / M``, the team's false reports spread over the targets).
        """
        b = self.brief
        rate = float(b.false_detection_rate)
        if rate <= 0.0:
            return 1.0
        false = 1.0 - math.exp(-rate * b.n_uavs * b.decision_dt / max(1, b.n_targets))
        true = self.g * p_cell
        return true / (true + false) if true + false > 0.0 else 0.0

    def reset_change(self, j: int) -> None:
        """Start counting target j's belief change afresh (after a re-plan)."""
        self.change[j] = 0.0
