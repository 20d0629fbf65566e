"""Hand-built episode logs with known answers (straight flights over known cells)."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from toolkit.sim.log import EpisodeLog

CELL = 1.0
GRID = (10, 10)
DT = 0.1
HALF_FOOTPRINT = 0.5


def straight_line(x: float, y0: float, y1: float, speed: float, z: float = 5.0) -> np.ndarray:
    """Samples (T,3) of a straight flight along +y at constant speed, one per DT."""
    n = int(round((y1 - y0) / (speed * DT))) + 1
    ys = np.linspace(y0, y1, n)
    return np.column_stack([np.full(n, x), ys, np.full(n, z)])


def coverage_from_paths(paths: list[np.ndarray]) -> np.ndarray:
    """Bit i of a cell set when cell centre lies within HALF_FOOTPRINT of a sample of UAV i."""
    centres_x = (np.arange(GRID[0]) + 0.5) * CELL
    centres_y = (np.arange(GRID[1]) + 0.5) * CELL
    bits = np.zeros(GRID, dtype=np.int64)
    for i, path in enumerate(paths):
        for x, y, _ in path:
            ix = np.abs(centres_x - x) <= HALF_FOOTPRINT
            iy = np.abs(centres_y - y) <= HALF_FOOTPRINT
            bits[np.ix_(ix, iy)] |= np.int64(1) << i
    return bits


def log_builder() -> Callable[..., EpisodeLog]:
    """Build a 10 m × 10 m, 1 m-cell episode log from straight paths; override any field."""

    def build(paths: list[np.ndarray], **over: object) -> EpisodeLog:
        T = max(len(p) for p in paths)
        pos = np.stack([np.vstack([p, np.repeat(p[-1:], T - len(p), axis=0)]) for p in paths], 1)
        N = pos.shape[1]
        vel = np.gradient(pos, DT, axis=0)
        M = 2
        fields = dict(
            t=np.arange(T) * DT,
            pos=pos,
            vel=vel,
            euler=np.zeros((T, N, 3)),
            omega=np.zeros((T, N, 3)),
            motor=np.full((T, N, 4), 0.5),
            power=np.full((T, N), 100.0),
            energy=np.outer(np.arange(T) * DT, np.full(N, 100.0)),
            alive=np.ones((T, N), dtype=bool),
            target_pos=np.tile(np.array([[2.5, 3.5, 0.0], [8.5, 8.5, 0.0]]), (T, 1, 1)),
            detected=np.zeros((T, M), dtype=bool),
            coverage_bits=coverage_from_paths(paths),
            first_seen=np.full(GRID, np.inf),
            detect_time=np.array([np.nan, np.nan]),
            detected_by=np.zeros((N, M), dtype=bool),
            path_length=np.array([np.linalg.norm(np.diff(p, axis=0), axis=1).sum() for p in paths]),
            energy_final=np.full(N, 100.0 * (T - 1) * DT),
            collided=np.zeros(N, dtype=bool),
            out_of_bounds=np.zeros(N, dtype=bool),
            lost_time=np.full(N, np.nan),
            min_separation=np.inf if N == 1 else float(
                np.min(np.linalg.norm(pos[:, 0] - pos[:, 1], axis=-1))
            ),
            threat_exposure=np.zeros(N),
            min_obstacle_distance=np.full(N, 10.0),
            reports=np.array([[2.5, 3.5, 0.0], [8.5, 8.5, 0.0]]),
            steps=T - 1,
            grid_origin=np.zeros(2),
            grid_cell=CELL,
            grid_shape=np.array(GRID),
            bounds=np.array([[0.0, 10.0], [0.0, 10.0], [0.0, 10.0]]),
            boxes=np.zeros((0, 8)),
            cylinders=np.zeros((0, 5)),
            target_value=np.array([10.0, 1.0]),
            target_high=np.array([True, False]),
            threat_radius=np.array([1.0, 0.0]),
            report_sigma=np.zeros(M),
            target_ids=["depot", "car"],
            scenario_name="hand",
            seed=0,
            decision_dt=DT,
            physics_dt=0.005,
        )
        fields.update(over)
        return EpisodeLog(**fields)

    return build
