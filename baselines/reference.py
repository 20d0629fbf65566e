"""Time-parameterised reference along a polyline: rounded corners and a speed profile.

Geometry: every interior corner of the polyline is replaced by a circular arc tangent to
both legs, of radius at most `ReferenceConfig.corner_radius` and with tangent length at
most half of each adjacent leg. Arcs cut the corner on its inside, so each arc is checked
(densely sampled) against a validity function and its radius halved until it is free; a
corner that never becomes free keeps radius 0 (the UAV slows to a stop there and turns).

Timing: the speed is the cruise speed, limited on arcs by ``sqrt(a_lat · R)`` and by the
tangential acceleration limit (a forward pass from the start speed, a backward pass to the
end speed). ``sample(t)`` returns position, velocity and acceleration at any time; after
the end it holds the last point at rest.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Annotated

import numpy as np
from pydantic import Field

from toolkit.config import Settings


class ReferenceConfig(Settings):
    """Shape and timing of a reference; speeds come from the scenario."""

    corner_radius: Annotated[float, Field(ge=0.0)] = 2.0
    """Largest arc radius used to round a corner, m."""
    max_accel: Annotated[float, Field(gt=0.0)] = 2.0
    """Tangential acceleration limit along the path, m/s²."""
    max_lateral_accel: Annotated[float, Field(gt=0.0)] = 3.0
    """Centripetal acceleration limit on arcs, m/s²."""
    sample_ds: Annotated[float, Field(gt=0.0)] = 0.05
    """Arc-length spacing of the dense samples, m."""
    shrink_steps: Annotated[int, Field(ge=0)] = 6
    """Times a colliding corner's radius is halved before it is left sharp."""


class Reference:
    """A dense, time-stamped path: ``sample(t)`` gives (pos, vel, acc), each (3,)."""

    def __init__(self, s: np.ndarray, pos: np.ndarray, vel: np.ndarray, t: np.ndarray) -> None:
        self.s = s
        self.pos = pos
        self.vel = vel
        self.t = t
        acc = np.zeros_like(vel)
        if len(t) > 2:
            acc = np.gradient(vel, t, axis=0, edge_order=1)
        self.acc = acc

    @property
    def duration(self) -> float:
        """Time to fly the whole reference, s."""
        return float(self.t[-1])

    @property
    def length(self) -> float:
        """Arc length, m."""
        return float(self.s[-1])

    @property
    def end(self) -> np.ndarray:
        """Final position (3,)."""
        return self.pos[-1].copy()

    def sample(self, t: float | np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Position, velocity, acceleration at time(s) ``t`` (scalar → (3,), array → (T,3))."""
        tt = np.atleast_1d(np.asarray(t, dtype=float))
        idx = np.clip(np.searchsorted(self.t, tt, side="right") - 1, 0, len(self.t) - 2)
        t0, t1 = self.t[idx], self.t[idx + 1]
        w = np.clip((tt - t0) / np.maximum(t1 - t0, 1e-12), 0.0, 1.0)[:, None]
        pos = (1 - w) * self.pos[idx] + w * self.pos[idx + 1]
        vel = (1 - w) * self.vel[idx] + w * self.vel[idx + 1]
        acc = (1 - w) * self.acc[idx] + w * self.acc[idx + 1]
        after = tt >= self.t[-1]
        pos[after] = self.pos[-1]
        vel[after] = 0.0
        acc[after] = 0.0
        before = tt <= 0.0
        pos[before] = self.pos[0]
        if np.ndim(t) == 0:
            return pos[0], vel[0], acc[0]
        return pos, vel, acc

    def closest_time(self, p: np.ndarray, t_guess: float, window: float = 2.0) -> float:
        """Time of the sample nearest to ``p`` within ``t_guess ± window`` s."""
        lo, hi = np.searchsorted(self.t, [t_guess - window, t_guess + window])
        hi = max(hi, lo + 1)
        d = np.linalg.norm(self.pos[lo:hi] - p, axis=1)
        return float(self.t[lo + int(np.argmin(d))])


def _arc(
    p: np.ndarray, u1: np.ndarray, u2: np.ndarray, radius: float, ds: float
) -> tuple[np.ndarray, float]:
    """Samples of the arc of ``radius`` rounding corner p (legs u1 in, u2 out); tangent length."""
    cos_t = float(np.clip(u1 @ u2, -1.0, 1.0))
    theta = math.acos(cos_t)
    if radius <= 0.0 or theta < 1e-6:
        return p[None, :], 0.0
    d = radius * math.tan(theta / 2)
    a = p - d * u1
    bis = u2 - u1
    bis /= np.linalg.norm(bis)
    centre = p + bis * radius / math.cos(theta / 2)
    e1 = (a - centre) / radius
    n = max(2, int(math.ceil(radius * theta / ds)) + 1)
    phi = np.linspace(0.0, theta, n)
    pts = centre + radius * (np.cos(phi)[:, None] * e1 + np.sin(phi)[:, None] * u1)
    return pts, d


def _geometry(
    points: np.ndarray, radii: np.ndarray, ds: float
) -> tuple[np.ndarray, np.ndarray, list[tuple[int, int, int]]]:
    """Dense samples, curvature per sample, and (corner, first, last) sample index per arc."""
    legs = np.diff(points, axis=0)
    lengths = np.linalg.norm(legs, axis=1)
    units = legs / np.maximum(lengths, 1e-12)[:, None]
    out = [points[0][None, :]]
    kappa = [np.zeros(1)]
    arcs: list[tuple[int, int, int]] = []
    cursor = points[0]
    count = 1
    for k in range(1, len(points)):
        if k < len(points) - 1:
            arc, _ = _arc(points[k], units[k - 1], units[k], radii[k], ds)
        else:
            arc = points[k][None, :]
        sharp = len(arc) == 1 and 0 < k < len(points) - 1 and units[k - 1] @ units[k] < 1 - 1e-9
        seg_end = arc[0]
        seg_len = float(np.linalg.norm(seg_end - cursor))
        if seg_len > 1e-9:
            n = max(1, int(math.ceil(seg_len / ds)))
            line = cursor + np.linspace(0.0, 1.0, n + 1)[1:, None] * (seg_end - cursor)
            out.append(line)
            kappa.append(np.zeros(len(line)))
            count += len(line)
        if sharp:  # an unrounded corner: infinite curvature, so the speed profile stops there
            kappa[-1][-1] = np.inf
        if len(arc) > 1:
            out.append(arc[1:])
            kappa.append(np.full(len(arc) - 1, 1.0 / radii[k]))
            arcs.append((k, count - 1, count + len(arc) - 2))
            count += len(arc) - 1
        cursor = arc[-1]
    return np.vstack(out), np.concatenate(kappa), arcs


def _speed_profile(
    s: np.ndarray, kappa: np.ndarray, v_max: float, cfg: ReferenceConfig, v0: float, v1: float
) -> np.ndarray:
    lim = np.full(len(s), v_max)
    curved = kappa > 0
    lim[curved] = np.minimum(v_max, np.sqrt(cfg.max_lateral_accel / kappa[curved]))
    v = lim.copy()
    v[0] = min(v0, lim[0])
    ds = np.diff(s)
    for i in range(len(s) - 1):
        v[i + 1] = min(v[i + 1], math.sqrt(v[i] ** 2 + 2 * cfg.max_accel * ds[i]))
    v[-1] = min(v[-1], v1)
    for i in range(len(s) - 2, -1, -1):
        v[i] = min(v[i], math.sqrt(v[i + 1] ** 2 + 2 * cfg.max_accel * ds[i]))
    return v


def build_reference(
    points: np.ndarray,
    speed: float,
    cfg: ReferenceConfig = ReferenceConfig(),
    valid: Callable[[np.ndarray], bool] | None = None,
    start_speed: float = 0.0,
    end_speed: float = 0.0,
) -> Reference:
    """Round the corners of ``points`` (K, 3) and time the result at ``speed`` (m/s).

    ``valid(p)`` (optional) says whether a point is in free space; corners whose arc leaves
    it are tightened. ``start_speed`` / ``end_speed`` are the speeds at the two ends.
    """
    pts = np.asarray(points, dtype=float)
    keep = np.r_[True, np.linalg.norm(np.diff(pts, axis=0), axis=1) > 1e-9]
    pts = pts[keep]
    if len(pts) == 1:
        pts = np.vstack([pts, pts])
    lengths = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    radii = np.zeros(len(pts))
    for k in range(1, len(pts) - 1):
        u1 = (pts[k] - pts[k - 1]) / max(lengths[k - 1], 1e-12)
        u2 = (pts[k + 1] - pts[k]) / max(lengths[k], 1e-12)
        theta = math.acos(float(np.clip(u1 @ u2, -1.0, 1.0)))
        if theta < 1e-6:
            continue
        d_max = 0.5 * min(lengths[k - 1], lengths[k])
        radii[k] = min(cfg.corner_radius, d_max / math.tan(theta / 2))
    for _ in range(cfg.shrink_steps + 1):
        dense, kappa, arcs = _geometry(pts, radii, cfg.sample_ds)
        if valid is None:
            break
        bad = [k for k, i0, i1 in arcs if not all(valid(p) for p in dense[i0 : i1 + 1])]
        if not bad:
            break
        for k in bad:
            radii[k] *= 0.5
    else:
        for k in bad:
            radii[k] = 0.0
        dense, kappa, arcs = _geometry(pts, radii, cfg.sample_ds)
    step = np.linalg.norm(np.diff(dense, axis=0), axis=1)
    keep = np.r_[True, step > 1e-9]  # repeated samples would stall the time stamps
    dense, kappa = dense[keep], kappa[keep]
    s = np.r_[0.0, np.cumsum(step[step > 1e-9])]
    v = _speed_profile(s, kappa, speed, cfg, start_speed, end_speed)
    ds = np.diff(s)
    pair = v[:-1] + v[1:]
    # constant acceleration between samples: dt = 2 ds / (v_a + v_b); where both ends are
    # at rest (a sharp corner right after a standing start) that formula has no answer, and
    # the stretch takes the accelerate-then-brake time 2 sqrt(ds / a)
    dt = np.where(pair > 1e-6, 2.0 * ds / np.maximum(pair, 1e-6),
                  2.0 * np.sqrt(ds / cfg.max_accel))
    t = np.r_[0.0, np.cumsum(dt)]
    tangent = np.gradient(dense, s, axis=0) if len(s) > 2 else np.diff(dense, axis=0)[[0, 0]]
    tangent /= np.maximum(np.linalg.norm(tangent, axis=1, keepdims=True), 1e-12)
    return Reference(s, dense, tangent * v[:, None], t)


def camera_compensated(ref: Reference, mass: float, drag: float, gravity: float) -> Reference:
    """A reference whose body-fixed downward camera, not the UAV, follows ``ref`` in cruise.

    In steady flight a quadrotor tilts against its linear drag, so its thrust axis (and a
    strap-down camera's optical axis, its opposite) leans by ``(c/m)·v/g`` and from height
    z the camera centre trails the UAV by ``z·(c/m)·v_xy/g``. Each sample is moved forward
    by that offset and the velocities are re-derived from the moved samples. Only the
    drag part is compensated: it is continuous along the path, whereas compensating the
    acceleration part would follow the speed profile's jumps and make the UAV wobble.
    """
    shift = np.zeros_like(ref.pos)
    shift[:, :2] = ref.pos[:, 2:3] * (drag / mass) * ref.vel[:, :2] / gravity
    pos = ref.pos + shift
    vel = np.gradient(pos, ref.t, axis=0) if len(ref.t) > 2 else ref.vel.copy()
    vel[0], vel[-1] = ref.vel[0], ref.vel[-1]
    return Reference(ref.s, pos, vel, ref.t)


def moving_frame(ref: Reference, times: np.ndarray, displacement: np.ndarray) -> Reference:
    """``ref`` carried along by a moving frame whose displacement is sampled at ``times``.

    ``displacement`` (T, 3) is the frame's offset from its position at time 0 (linearly
    interpolated between samples); velocities gain the frame's velocity. Used to fly a
    search pattern around a target that drives on.
    """
    t = np.asarray(times, dtype=float)
    d = np.asarray(displacement, dtype=float)
    shift = np.column_stack([np.interp(ref.t, t, d[:, k]) for k in range(3)])
    rate = np.gradient(d, t, axis=0) if len(t) > 1 else np.zeros_like(d)
    frame_vel = np.column_stack([np.interp(ref.t, t, rate[:, k]) for k in range(3)])
    return Reference(ref.s, ref.pos + shift, ref.vel + frame_vel, ref.t)


def truncated(ref: Reference, valid: Callable[[np.ndarray], bool], stride: int = 5) -> Reference:
    """``ref`` cut before its first sample (checked every ``stride``) that is not valid."""
    for k in range(0, len(ref.t), stride):
        if not valid(ref.pos[k]):
            end = max(2, k - stride)
            return Reference(ref.s[:end], ref.pos[:end], ref.vel[:end], ref.t[:end])
    return ref
