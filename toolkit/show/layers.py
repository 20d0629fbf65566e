"""The static layer of a top view: arena, obstacles and threat zones, shared by figures and
animations."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from matplotlib.patches import Circle, Polygon, Rectangle

from toolkit.sim.log import EpisodeLog

#: Fill and edge colours of obstacles.
OBSTACLE_FILL, OBSTACLE_EDGE = "0.55", "0.3"


def box_corners(row: np.ndarray) -> np.ndarray:
    """The four ground corners (4,2) of a box row ``cx, cy, cz, hx, hy, hz, yaw, _``."""
    cx, cy, _, hx, hy, _, yaw = row[:7]
    c, s = math.cos(yaw), math.sin(yaw)
    local = np.array([[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy]])
    return local @ np.array([[c, s], [-s, c]]) + np.array([cx, cy])


def draw_obstacles(ax: Any, log: EpisodeLog, **style: Any) -> None:
    """Boxes and cylinders seen from above on a 2-D axis, every outline drawn in ``style``
    (matplotlib patch keywords: filled in grey on a top view, outlined on a map)."""
    for row in np.asarray(log.boxes).reshape(-1, 8):
        ax.add_patch(Polygon(box_corners(row), closed=True, **style))
    for row in np.asarray(log.cylinders).reshape(-1, 5):
        ax.add_patch(Circle((row[0], row[1]), row[2], **style))


def draw_arena_and_obstacles(ax: Any, log: EpisodeLog) -> None:
    """Arena outline, boxes and cylinders (seen from above) on a 2-D axis."""
    (x0, x1), (y0, y1) = log.bounds[0], log.bounds[1]
    ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False, ec="black", lw=1))
    draw_obstacles(ax, log, fc=OBSTACLE_FILL, ec=OBSTACLE_EDGE)


def frame_axes(ax: Any, log: EpisodeLog) -> None:
    """Limits (1 m margin), equal aspect and axis labels of a top view."""
    (x0, x1), (y0, y1) = log.bounds[0], log.bounds[1]
    ax.set_xlim(x0 - 1, x1 + 1)
    ax.set_ylim(y0 - 1, y1 + 1)
    ax.set_aspect("equal")
    ax.set_xlabel("x east (m)")
    ax.set_ylabel("y north (m)")
