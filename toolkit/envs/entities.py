"""The count-free observation (``env.observation: entities``): sets of entities with masks.

Eq. 22 lays teammates and targets out one after the other, so its length and meaning
change with the team and target counts. This form keeps the UAV's own parts, task flag,
range beams and coverage window as they are and turns teammates, targets and the nearest
obstacles into fixed-size sets: one row of features per entity, padded with zero rows up to
the maxima of the scenario's env section, the last feature of each row a mask (1 = a real
entity, 0 = padding). The layout is in :data:`ENTITY_PARTS` and docs/learning.md.
"""

from __future__ import annotations

import numpy as np

from toolkit.envs.parts import OWN_PARTS, TARGET_SIZE, TEAMMATE_SIZE, lay_out

ENTITY_PARTS: tuple[tuple[str, int, str], ...] = (
    ("teammates", TEAMMATE_SIZE, "max_teammates"),
    ("targets", TARGET_SIZE + 1, "max_targets"),
    ("obstacles", 4, "max_obstacles"),
)
"""(set name, features per row with the mask last, env field giving the number of rows)."""
KEPT_PARTS = (*(name for name, _ in OWN_PARTS), "task", "ranges", "coverage")
"""The Eq. 22 parts this form keeps as they are, in order."""


def nearest_obstacle_points(pos: np.ndarray, boxes: np.ndarray,
                            cylinders: np.ndarray) -> np.ndarray:
    """The point of every obstacle nearest to every position: (..., Kb + Kc, 3), boxes first.

    ``pos`` (..., 3); ``boxes`` (Kb, 8) rows ``cx, cy, cz, hx, hy, hz, yaw, 0``; ``cylinders``
    (Kc, 5) rows ``cx, cy, radius, z_min, z_max``. A position inside an obstacle is its own
    nearest point.
    """
    p = pos[..., None, :]
    parts = []
    if len(boxes):
        c, h, yaw = boxes[:, 0:3], boxes[:, 3:6], boxes[:, 6]
        cos, sin = np.cos(yaw), np.sin(yaw)
        d = p - c
        lx = cos * d[..., 0] + sin * d[..., 1]
        ly = -sin * d[..., 0] + cos * d[..., 1]
        lx = np.clip(lx, -h[:, 0], h[:, 0])
        ly = np.clip(ly, -h[:, 1], h[:, 1])
        lz = np.clip(d[..., 2], -h[:, 2], h[:, 2])
        parts.append(np.stack([c[:, 0] + cos * lx - sin * ly, c[:, 1] + sin * lx + cos * ly,
                               c[:, 2] + lz], axis=-1))
    if len(cylinders):
        c, r = cylinders[:, 0:2], cylinders[:, 2]
        d = p[..., :2] - c
        dist = np.linalg.norm(d, axis=-1)
        shrink = np.minimum(1.0, r / np.maximum(dist, 1e-12))
        xy = c + d * shrink[..., None]
        z = np.clip(p[..., 2], cylinders[:, 3], cylinders[:, 4])
        parts.append(np.concatenate([xy, z[..., None]], axis=-1))
    if not parts:
        return np.zeros((*pos.shape[:-1], 0, 3))
    return np.concatenate(parts, axis=-2)


class EntitySets:
    """Rewrites Eq. 22 observations into the entity form (layout: module docstring).

    ``flat_layout`` is the Eq. 22 layout of the same scenario; ``boxes`` and ``cylinders``
    the briefed obstacles; ``maxima`` the rows of each set (``max_teammates`` …).
    """

    def __init__(self, flat_layout: dict[str, slice], boxes: np.ndarray, cylinders: np.ndarray,
                 extent: np.ndarray, maxima: dict[str, int], clip: float) -> None:
        self.flat = flat_layout
        self.boxes = np.asarray(boxes, dtype=np.float64)
        self.cylinders = np.asarray(cylinders, dtype=np.float64)
        self.extent = np.asarray(extent, dtype=np.float64)
        self.maxima = dict(maxima)
        self.clip = float(clip)
        kept = [(name, flat_layout[name].stop - flat_layout[name].start) for name in KEPT_PARTS]
        self.layout, self.obs_dim = lay_out(
            kept + [(name, width * self.maxima[name]) for name, width, _ in ENTITY_PARTS])
        self.entity_layout: dict[str, tuple[int, int, int]] = {
            name: (self.layout[name].start, self.maxima[name], width)
            for name, width, _ in ENTITY_PARTS
        }
        """Per set: (start in the observation, rows, features per row with the mask last)."""

    def arrange(self, flat: np.ndarray, pos: np.ndarray, rows: np.ndarray) -> np.ndarray:
        """Entity observations (B, N, obs_dim) from Eq. 22 ones ``flat`` (B, N, D22), the
        positions ``pos`` (B, N, 3) and the observed UAVs ``rows`` (B, N); the others get
        zeros."""
        B, N = rows.shape
        out = np.zeros((B, N, self.obs_dim), dtype=np.float32)
        for name in KEPT_PARTS:
            out[..., self.layout[name]] = flat[..., self.flat[name]]
        # teammates: Eq. 22's 7 values whose alive flag is the mask (a lost one is all zeros)
        mates = flat[..., self.flat["teammates"]].reshape(B, N, N - 1, TEAMMATE_SIZE)
        self._fill(out, "teammates", mates)
        targets = flat[..., self.flat["targets"]].reshape(B, N, -1, TARGET_SIZE)
        self._fill(out, "targets", self._with_mask(targets))
        self._fill(out, "obstacles", self._obstacles(pos))
        out *= rows[..., None]
        return out

    @staticmethod
    def _with_mask(rows: np.ndarray) -> np.ndarray:
        """``rows`` with a column of ones appended (every row a real entity)."""
        return np.concatenate([rows, np.ones((*rows.shape[:-1], 1), rows.dtype)], axis=-1)

    def _obstacles(self, pos: np.ndarray) -> np.ndarray:
        """(B, N, K, 4): per obstacle, nearest first, (nearest point − position) / arena
        extent and the mask; at most ``max_obstacles`` of them."""
        near = nearest_obstacle_points(pos, self.boxes, self.cylinders) - pos[..., None, :]
        keep = min(self.maxima["obstacles"], near.shape[-2])
        if keep == 0:
            return np.zeros((*pos.shape[:-1], 0, 4), dtype=np.float32)
        dist = np.linalg.norm(near, axis=-1)
        order = np.argsort(dist, axis=-1, kind="stable")[..., :keep]
        near = np.take_along_axis(near, order[..., None], axis=-2) / self.extent
        near = np.clip(near, -self.clip, self.clip)
        return self._with_mask(near.astype(np.float32))

    def _fill(self, out: np.ndarray, name: str, rows: np.ndarray) -> None:
        """Write the entity rows (B, N, k, width) into set ``name``'s first k slots."""
        start, limit, width = self.entity_layout[name]
        k = rows.shape[2]
        if k > limit:
            raise ValueError(f"{k} {name} exceed env.max_{name} = {limit}")
        out[..., start:start + k * width] = rows.reshape(*rows.shape[:2], k * width)

