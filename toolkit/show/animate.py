"""Animations of one or more episodes, drawn from their logs: a top view and a 3-D view each.

Every episode gets a column: on top, the arena from above with UAV trails, camera
footprints, the coverage growing, obstacles, threat zones, target reports with their sigma,
detections when they happen and losses where and when they happen, a clock and each UAV's
speed; below it, the same flight in 3-D. Several logs side by side share one clock, so two
methods (or two seeds) on the same world are seen at the same instant; an episode that ended
stays on its last frame.

Frames are rendered with matplotlib (Agg) by updating the artists of one figure in place,
and written as GIF through Pillow (always available) or MP4 through imageio-ffmpeg (the
``video`` extra). The animation reads only the :class:`~toolkit.sim.log.EpisodeLog`, so a
kept log replays exactly as the flight it records.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Circle, Polygon  # noqa: E402

from toolkit.errors import LocatedError  # noqa: E402
from toolkit.show.layers import box_corners, draw_arena_and_obstacles, frame_axes  # noqa: E402
from toolkit.sim.log import EpisodeLog  # noqa: E402
from toolkit.sim.quadrotor import quat_from_euler  # noqa: E402
from toolkit.sim.sensors import footprint_corners  # noqa: E402

#: Colours of UAVs 1, 2, ... (matplotlib's tab10, the colours of the still figures).
UAV_COLOURS = plt.get_cmap("tab10").colors

#: The file suffixes an animation can be written as.
FORMATS = (".gif", ".mp4")

#: Event kinds that end a UAV's flight, drawn where and when they happen.
LOSS_EVENTS = ("collision", "out_of_bounds", "failure")


class AnimationError(LocatedError):
    """An animation that cannot be written as asked (format, missing extra, empty log)."""


@dataclass(frozen=True)
class AnimationSettings:
    """How an episode becomes frames.

    The defaults play a 40 s episode in 10 s of video (4x real time, 100 frames at 10 fps),
    at 4.2 x 7 inches per episode column and 72 dpi: about 300 x 500 pixels per column, a
    GIF of a few hundred kB.
    """

    fps: int = 10
    """Video frames per second."""
    speedup: float = 4.0
    """Simulated seconds per video second; a frame every ``speedup / fps`` s of flight."""
    dpi: int = 72
    """Pixels per inch of a frame."""
    column_width_in: float = 4.2
    """Width of one episode's column, inches."""
    three_d: bool = True
    """Whether each column has the 3-D view under the top view."""
    max_frames: int = 600
    """Upper bound on the frame count; a longer episode is decimated further to fit."""

    def frame_dt(self, duration: float) -> float:
        """Simulated seconds between frames for an episode of ``duration`` s."""
        dt = self.speedup / self.fps
        if duration / dt + 1 > self.max_frames:
            dt = duration / (self.max_frames - 1)
        return dt


def frame_times(logs: Sequence[EpisodeLog], settings: AnimationSettings) -> np.ndarray:
    """The simulated time of every frame: 0, dt, 2 dt, ... up to the longest episode's end,
    whose last sample is always the final frame."""
    end = max(float(log.t[-1]) for log in logs)
    dt = settings.frame_dt(end)
    before_end = int(math.ceil(end / dt - 1e-9)) if end > 0 else 0
    return np.append(np.arange(before_end) * dt, end)


def sample_index(log: EpisodeLog, t: float) -> int:
    """The last logged sample at or before time ``t`` (the first sample before it starts)."""
    return max(0, int(np.searchsorted(log.t, t, side="right")) - 1)


def _loss_events(log: EpisodeLog) -> list[tuple[float, int, str]]:
    """(time, UAV, kind) of every event that ends a UAV's flight, in time order."""
    out = [(float(e["t"]), int(e["uav"]), str(e["kind"])) for e in log.events
           if e.get("kind") in LOSS_EVENTS and e.get("uav") is not None]
    return sorted(out)


class _TopPanel:
    """The top view of one episode: static layer drawn once, moving artists updated."""

    def __init__(self, ax: Any, log: EpisodeLog, title: str) -> None:
        self.ax, self.log = ax, log
        draw_arena_and_obstacles(ax, log)
        frame_axes(ax, log)
        ax.set_title(title, fontsize=8)
        ox, oy = log.grid_origin
        gx, gy = (int(v) for v in log.grid_shape)
        cell = float(log.grid_cell)
        self._coverage = np.zeros((gy, gx, 4))
        self._coverage[..., 1] = 0.6
        self.coverage_image = ax.imshow(
            self._coverage, origin="lower", extent=(ox, ox + gx * cell, oy, oy + gy * cell),
            interpolation="nearest", zorder=0.5,
        )
        self._first_seen = np.asarray(log.first_seen, dtype=np.float64).T  # (gy, gx)
        for j in range(log.n_targets):
            rx, ry = log.reports[j, :2]
            sigma = float(log.report_sigma[j])
            ax.plot(rx, ry, marker="x", color="purple", ms=6, ls="none", zorder=3)
            if sigma > 0:
                ax.add_patch(Circle((rx, ry), sigma, fill=False, ec="purple", ls=":", lw=0.8))
        self.threats = [
            ax.add_patch(Circle((0, 0), r, fc=(1, 0, 0, 0.08), ec="red", ls="--", lw=0.8))
            for r in log.threat_radius
        ]
        for circle, r in zip(self.threats, log.threat_radius, strict=True):
            circle.set_visible(r > 0)
        self.targets = [
            ax.plot([], [], marker="*" if high else "^", ms=12 if high else 9,
                    mfc="red" if high else "orange", mec="none", ls="none", zorder=4)[0]
            for high in log.target_high
        ]
        self.found_rings = [
            ax.plot([], [], marker="o", ms=16, mfc="none", mec="limegreen", mew=2, ls="none",
                    zorder=4)[0]
            for _ in range(log.n_targets)
        ]
        n = log.n_uavs
        colours = [UAV_COLOURS[i % len(UAV_COLOURS)] for i in range(n)]
        self.trails = [ax.plot([], [], color=c, lw=1.1, zorder=5)[0] for c in colours]
        self.uavs = [ax.plot([], [], marker="o", color=c, ms=5, ls="none", zorder=6)[0]
                     for c in colours]
        self.footprints = [
            ax.add_patch(Polygon(np.zeros((4, 2)), closed=True, fc=(*c, 0.15), ec=c, lw=0.6,
                                 zorder=2))
            for c in colours
        ]
        self.losses = _loss_events(log)
        self.loss_marks = [
            ax.plot([], [], marker="X", color="red", mec="black", ms=10, ls="none", zorder=7)[0]
            for _ in self.losses
        ]
        self.loss_labels = [
            ax.text(0, 0, "", fontsize=6, color="red", zorder=7, visible=False)
            for _ in self.losses
        ]
        self.clock = ax.text(0.02, 0.98, "", transform=ax.transAxes, va="top", fontsize=7,
                             family="monospace", bbox={"fc": "white", "alpha": 0.7, "lw": 0})
        self.view_angle = math.radians(float(log.view_angle_deg))
        self.euler = np.asarray(log.euler, dtype=np.float64)
        self.quat = quat_from_euler(self.euler)
        self.speed = np.linalg.norm(np.asarray(log.vel), axis=-1)

    def update(self, t: float) -> None:
        """Move every artist to the episode's state at time ``t``."""
        log = self.log
        k = sample_index(log, t)
        seen = self._first_seen <= log.t[k]
        self._coverage[..., 3] = np.where(seen, 0.35, 0.0)
        self.coverage_image.set_data(self._coverage)
        targets = log.target_pos[k]
        for j in range(log.n_targets):
            x, y = targets[j, 0], targets[j, 1]
            self.targets[j].set_data([x], [y])
            self.threats[j].set_center((x, y))
            found = bool(log.detected[k, j])
            self.found_rings[j].set_data([x] if found else [], [y] if found else [])
        lines = [f"t = {log.t[k]:5.1f} s"]
        for i in range(log.n_uavs):
            path = log.pos[: k + 1, i]
            self.trails[i].set_data(path[:, 0], path[:, 1])
            alive = bool(log.alive[k, i])
            self.uavs[i].set_data([path[-1, 0]], [path[-1, 1]])
            self.uavs[i].set_marker("o" if alive else "x")
            corners = (footprint_corners(path[-1], self.quat[k, i], self.view_angle,
                                         gimbal=bool(log.camera_gimbal))
                       if alive and math.isfinite(self.view_angle) else np.full((4, 2), np.nan))
            visible = bool(np.isfinite(corners).all())
            self.footprints[i].set_visible(visible)
            if visible:
                self.footprints[i].set_xy(corners)
            state = f"{self.speed[k, i]:4.1f} m/s" if alive else "lost"
            lines.append(f"UAV{i + 1} {state}")
        for mark, label, (te, i, kind) in zip(self.loss_marks, self.loss_labels, self.losses,
                                               strict=True):
            happened = te <= log.t[k] + 1e-9
            if happened:
                p = log.pos[sample_index(log, te), i]
                mark.set_data([p[0]], [p[1]])
                label.set_position((p[0] + 0.6, p[1] + 0.6))
                label.set_text(f"UAV{i + 1} {kind.replace('_', ' ')} {te:.1f} s")
            else:
                mark.set_data([], [])
            label.set_visible(happened)
        self.clock.set_text("\n".join(lines))

    def pixel_of(self, fig: Any, x: float, y: float) -> tuple[float, float]:
        """Pixel (column, row from the top) of world point (x, y) in a rendered frame."""
        px, py = self.ax.transData.transform((x, y))
        return float(px), float(fig.canvas.get_width_height()[1] - py)


class _Panel3D:
    """The 3-D view of one episode: obstacle outlines once, trails and UAVs updated."""

    def __init__(self, ax: Any, log: EpisodeLog) -> None:
        self.log = log
        for row in np.asarray(log.boxes).reshape(-1, 8):
            ring = np.vstack([box_corners(row), box_corners(row)[:1]])
            for z in (row[2] - row[5], row[2] + row[5]):
                ax.plot(ring[:, 0], ring[:, 1], z, color="0.5", lw=0.5)
        theta = np.linspace(0, 2 * np.pi, 24)
        for row in np.asarray(log.cylinders).reshape(-1, 5):
            xs, ys = row[0] + row[2] * np.cos(theta), row[1] + row[2] * np.sin(theta)
            for z in (row[3], row[4]):
                ax.plot(xs, ys, np.full_like(xs, z), color="0.5", lw=0.5)
        colours = [UAV_COLOURS[i % len(UAV_COLOURS)] for i in range(log.n_uavs)]
        self.trails = [ax.plot([], [], [], color=c, lw=1.0)[0] for c in colours]
        self.uavs = [ax.plot([], [], [], marker="o", color=c, ms=4, ls="none")[0]
                     for c in colours]
        self.targets = ax.plot([], [], [], marker="*", color="red", ms=8, ls="none")[0]
        ax.set_xlim(*log.bounds[0])
        ax.set_ylim(*log.bounds[1])
        ax.set_zlim(*log.bounds[2])
        ax.tick_params(labelsize=6)

    def update(self, t: float) -> None:
        """Move trails, UAVs and targets to time ``t``."""
        log = self.log
        k = sample_index(log, t)
        for i in range(log.n_uavs):
            p = log.pos[: k + 1, i]
            self.trails[i].set_data_3d(p[:, 0], p[:, 1], p[:, 2])
            self.uavs[i].set_data_3d([p[-1, 0]], [p[-1, 1]], [p[-1, 2]])
        tp = log.target_pos[k]
        self.targets.set_data_3d(tp[:, 0], tp[:, 1], tp[:, 2])


class EpisodeAnimator:
    """A figure of one column per episode whose frames are rendered at given times.

    ``frame(t)`` returns the RGB image (H, W, 3) uint8 of every episode at time ``t``;
    ``frames()`` yields them at :func:`frame_times`.
    """

    def __init__(self, logs: Sequence[EpisodeLog], titles: Sequence[str] | None = None,
                 settings: AnimationSettings | None = None) -> None:
        if not logs:
            raise ValueError("an animation needs at least one episode log")
        self.logs = list(logs)
        self.settings = settings or AnimationSettings()
        titles = list(titles) if titles is not None else [
            f"{log.scenario_name} · seed {log.seed}" for log in self.logs]
        rows = 2 if self.settings.three_d else 1
        n = len(self.logs)
        width = self.settings.column_width_in
        self.fig = plt.figure(figsize=(width * n, width * (0.95 + 0.75 * (rows - 1))),
                              dpi=self.settings.dpi)
        grid = self.fig.add_gridspec(rows, n, height_ratios=[1.0, 0.75][:rows])
        self.top: list[_TopPanel] = []
        self.three_d: list[_Panel3D] = []
        for c, (log, title) in enumerate(zip(self.logs, titles, strict=True)):
            self.top.append(_TopPanel(self.fig.add_subplot(grid[0, c]), log, title))
            if rows == 2:
                ax3 = self.fig.add_subplot(grid[1, c], projection="3d")
                self.three_d.append(_Panel3D(ax3, log))
        self.fig.tight_layout()
        self.times = frame_times(self.logs, self.settings)

    def frame(self, t: float) -> np.ndarray:
        """The rendered frame at simulated time ``t``: RGB (H, W, 3) uint8."""
        for panel in (*self.top, *self.three_d):
            panel.update(t)
        self.fig.canvas.draw()
        return np.asarray(self.fig.canvas.buffer_rgba())[..., :3].copy()

    def frames(self) -> Iterator[np.ndarray]:
        """Every frame, at :attr:`times`."""
        for t in self.times:
            yield self.frame(float(t))

    def close(self) -> None:
        """Release the figure."""
        plt.close(self.fig)


def _writer(out: Path, fps: int) -> Any:
    """An open frame writer for ``out`` (GIF through Pillow, MP4 through imageio-ffmpeg)."""
    if out.suffix == ".mp4":
        try:
            import imageio.v2 as imageio
            import imageio_ffmpeg  # noqa: F401
        except ImportError:
            raise AnimationError(
                str(out), "--animate",
                "MP4 needs imageio-ffmpeg: pip install 'recon-uav[video]', or write a .gif",
            ) from None
        return _Mp4Writer(imageio.get_writer(out, fps=fps, codec="libx264", macro_block_size=2,
                                             ffmpeg_log_level="error"))
    return _GifWriter(out, fps)


class _Mp4Writer:
    """Pads frames to even sizes (H.264 needs them) before imageio-ffmpeg writes them."""

    def __init__(self, writer: Any) -> None:
        self.writer = writer

    def append_data(self, frame: np.ndarray) -> None:
        """Add one RGB frame."""
        h, w = frame.shape[:2]
        self.writer.append_data(np.pad(frame, ((0, h % 2), (0, w % 2), (0, 0)), mode="edge"))

    def close(self) -> None:
        """Finish the video file."""
        self.writer.close()


class _GifWriter:
    """Collects frames and writes one looping GIF through Pillow at close."""

    def __init__(self, out: Path, fps: int) -> None:
        self.out, self.fps, self.images = out, fps, []

    def append_data(self, frame: np.ndarray) -> None:
        """Add one RGB frame."""
        from PIL import Image

        self.images.append(Image.fromarray(frame).quantize(colors=128, dither=0))

    def close(self) -> None:
        """Write the GIF (each frame shown 1/fps s, looping)."""
        first, *rest = self.images
        first.save(self.out, save_all=True, append_images=rest, loop=0,
                   duration=round(1000 / self.fps), optimize=True)


def write_animation(logs: Sequence[EpisodeLog], out: str | Path,
                    titles: Sequence[str] | None = None,
                    settings: AnimationSettings | None = None) -> tuple[Path, int]:
    """Render ``logs`` side by side into ``out`` (.gif or .mp4); returns (path, frames).

    The file is written next to its final name and moved there when complete, so a
    failed render leaves no half-written animation.
    """
    out = Path(out)
    if out.suffix not in FORMATS:
        raise AnimationError(str(out), "--animate",
                             f"unknown animation format {out.suffix!r}; use .gif or .mp4")
    settings = settings or AnimationSettings()
    animator = EpisodeAnimator(logs, titles, settings)
    tmp = out.with_name(f".{out.stem}.partial{out.suffix}")
    try:
        writer = _writer(tmp, settings.fps)
        count = 0
        for frame in animator.frames():
            writer.append_data(frame)
            count += 1
        writer.close()
        tmp.replace(out)
    finally:
        animator.close()
        if tmp.exists():
            tmp.unlink()
    return out, count
