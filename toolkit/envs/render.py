"""Top-down RGB picture of one simulation copy (recon_v0's ``rgb_array`` render mode).

North is up, east is right; one coverage cell is ``scale`` pixels. Colours: scouted cells
light blue, obstacles (at cruise altitude) dark grey, threat zones pink, targets red
(high value) or orange (low value) and green once detected, UAVs blue (black once lost).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from toolkit.sim.world import horizontal_obstacle_distance

if TYPE_CHECKING:
    from toolkit.sim.simulation import BatchSimulation

IMAGE_SIZE = 480
"""Target edge of the picture, pixels (the cell scale is rounded down to fit)."""

_COLOURS = {
    "free": (255, 255, 255),
    "scouted": (190, 215, 240),
    "obstacle": (70, 70, 70),
    "threat": (250, 200, 200),
    "high": (210, 30, 30),
    "low": (240, 140, 20),
    "found": (40, 170, 60),
    "uav": (30, 60, 200),
    "lost": (0, 0, 0),
}


def _disc(img: np.ndarray, cx: float, cy: float, r: float, colour: tuple[int, int, int]) -> None:
    """Paint a filled disc of radius ``r`` pixels centred on pixel coordinates (cx, cy)."""
    h, w = img.shape[:2]
    yy, xx = np.ogrid[:h, :w]
    img[(xx + 0.5 - cx) ** 2 + (yy + 0.5 - cy) ** 2 <= r * r] = colour


def top_down(sim: BatchSimulation, copy: int = 0) -> np.ndarray:
    """Render copy ``copy`` of ``sim`` as a (H, W, 3) uint8 image."""
    sc = sim.scenario
    gx, gy = sc.grid_shape
    cell = sc.arena.cell_size
    ox, oy = sc.arena.grid_origin
    scale = max(1, IMAGE_SIZE // max(gx, gy))
    ix, iy = np.meshgrid(np.arange(gx), np.arange(gy), indexing="ij")
    centres = np.stack([ox + (ix + 0.5) * cell, oy + (iy + 0.5) * cell,
                        np.full(ix.shape, sc.uavs.cruise_altitude)], axis=-1).reshape(-1, 3)
    grid = np.empty((gx, gy, 3), dtype=np.uint8)
    grid[:] = _COLOURS["free"]
    grid[sim.coverage_bits[copy] != 0] = _COLOURS["scouted"]
    for j in range(sim.n_targets):
        d = np.hypot(centres[:, 0] - sim.target_pos[copy, j, 0],
                     centres[:, 1] - sim.target_pos[copy, j, 1]).reshape(gx, gy)
        grid[d < sim.threat_radius[j]] = _COLOURS["threat"]
    blocked = horizontal_obstacle_distance(centres, sim.world.boxes, sim.world.cylinders)
    grid[blocked.reshape(gx, gy) < 0.0] = _COLOURS["obstacle"]
    # (x, y) grid → image rows from north to south, columns west to east
    img = np.repeat(np.repeat(grid.transpose(1, 0, 2)[::-1], scale, axis=0), scale, axis=1)
    img = np.ascontiguousarray(img)
    height = img.shape[0]

    def pixel(p: np.ndarray) -> tuple[float, float]:
        return (p[0] - ox) / cell * scale, height - (p[1] - oy) / cell * scale

    for j in range(sim.n_targets):
        colour = ("found" if sim.detected[copy, j]
                  else "high" if sim.target_high[j] else "low")
        _disc(img, *pixel(sim.target_pos[copy, j]), 0.6 * scale + 2, _COLOURS[colour])
    for i in range(sim.n_uavs):
        colour = "uav" if sim.alive[copy, i] else "lost"
        _disc(img, *pixel(sim.pos[copy, i]), 0.8 * scale + 2, _COLOURS[colour])
    return img
