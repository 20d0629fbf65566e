"""Report figures (matplotlib, Agg backend): trajectories, rates, coverage, curves, metrics.

Episode figures read the kept logs ``DIR/logs/SCENARIO__METHOD__seedS.npz``; metric charts
read the summary table; learning curves read ``DIR/train/METHOD/SCENARIO/curve.csv``.
Files go to ``DIR/figures/``; paths are returned relative to ``DIR`` for the markdown.
"""

from __future__ import annotations

import math
from collections import defaultdict
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from matplotlib.patches import Circle, Patch  # noqa: E402

from toolkit.eval.columns import ALL, METRICS, method_order  # noqa: E402
from toolkit.eval.metrics import DIRECTIONS, popcount  # noqa: E402
from toolkit.methods import learned_parts  # noqa: E402
from toolkit.show.animate import AnimationSettings, write_animation  # noqa: E402
from toolkit.show.layers import (  # noqa: E402
    box_corners,
    draw_arena_and_obstacles,
    draw_obstacles,
    frame_axes,
)
from toolkit.sim.log import EpisodeLog  # noqa: E402

#: Pixels per inch of saved figures.
DPI = 110

_COLOURS = plt.get_cmap("tab10").colors


def draw_top_view(ax: Any, log: EpisodeLog, title: str = "") -> None:
    """Top view (paper Fig. 11): arena, obstacles, threat zones, targets, reports, paths."""
    draw_arena_and_obstacles(ax, log)
    final_targets = log.target_pos[-1]
    for j in range(log.n_targets):
        tx, ty = final_targets[j, 0], final_targets[j, 1]
        if log.threat_radius[j] > 0:
            ax.add_patch(
                Circle((tx, ty), log.threat_radius[j], fc=(1, 0, 0, 0.08), ec="red", ls="--")
            )
        high = bool(log.target_high[j])
        found = bool(np.isfinite(log.detect_time[j]))
        ax.plot(
            tx, ty, marker="*" if high else "^", ms=14 if high else 10,
            mfc="red" if high else "orange", mec="black" if found else "none", ls="none",
        )
        ax.plot(*log.reports[j, :2], marker="x", color="purple", ms=7, ls="none")
        if log.target_pos.shape[0] > 1 and np.ptp(log.target_pos[:, j, :2], axis=0).max() > 0:
            ax.plot(log.target_pos[:, j, 0], log.target_pos[:, j, 1], color="red", lw=0.8, ls=":")
    for i in range(log.n_uavs):
        colour = _COLOURS[i % len(_COLOURS)]
        path = log.pos[:, i, :2]
        ax.plot(path[:, 0], path[:, 1], color=colour, lw=1.2, label=f"UAV{i + 1}")
        ax.plot(*path[0], marker="o", color=colour, ms=5)
        ax.plot(*path[-1], marker="X" if not log.alive[-1, i] else "s", color=colour, ms=6)
    frame_axes(ax, log)
    ax.set_title(title, fontsize=9)


def draw_3d(ax: Any, log: EpisodeLog, title: str = "") -> None:
    """3-D trajectories with obstacle outlines and targets."""
    for row in np.asarray(log.boxes).reshape(-1, 8):
        corners = box_corners(row)
        z_lo, z_hi = row[2] - row[5], row[2] + row[5]
        ring = np.vstack([corners, corners[:1]])
        for z in (z_lo, z_hi):
            ax.plot(ring[:, 0], ring[:, 1], z, color="0.4", lw=0.7)
        for cx, cy in corners:
            ax.plot([cx, cx], [cy, cy], [z_lo, z_hi], color="0.4", lw=0.7)
    theta = np.linspace(0, 2 * np.pi, 40)
    for row in np.asarray(log.cylinders).reshape(-1, 5):
        xs, ys = row[0] + row[2] * np.cos(theta), row[1] + row[2] * np.sin(theta)
        for z in (row[3], row[4]):
            ax.plot(xs, ys, np.full_like(xs, z), color="0.4", lw=0.7)
        for k in range(0, len(theta) - 1, 10):
            ax.plot([xs[k]] * 2, [ys[k]] * 2, [row[3], row[4]], color="0.4", lw=0.7)
    tp = log.target_pos[-1]
    ax.scatter(tp[:, 0], tp[:, 1], tp[:, 2], c=["red" if h else "orange" for h in log.target_high],
               marker="*", s=60)
    for i in range(log.n_uavs):
        p = log.pos[:, i]
        ax.plot(p[:, 0], p[:, 1], p[:, 2], color=_COLOURS[i % len(_COLOURS)], lw=1.0)
    ax.set_xlim(*log.bounds[0])
    ax.set_ylim(*log.bounds[1])
    ax.set_zlim(*log.bounds[2])
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")
    ax.set_title(title, fontsize=9)


def draw_rates(axes: Any, log: EpisodeLog, title: str = "") -> None:
    """Speed, angular rate and roll/pitch over time per UAV (paper Fig. 12), on 3 axes."""
    speed = np.linalg.norm(log.vel, axis=-1)
    rate = np.linalg.norm(log.omega, axis=-1)
    for i in range(log.n_uavs):
        c = _COLOURS[i % len(_COLOURS)]
        axes[0].plot(log.t, speed[:, i], color=c, lw=0.9, label=f"UAV{i + 1}")
        axes[1].plot(log.t, rate[:, i], color=c, lw=0.9)
        axes[2].plot(log.t, np.degrees(log.euler[:, i, 0]), color=c, lw=0.8)
        axes[2].plot(log.t, np.degrees(log.euler[:, i, 1]), color=c, lw=0.8, ls="--")
    axes[0].set_ylabel("speed (m/s)")
    axes[1].set_ylabel("|ω| (rad/s)")
    axes[2].set_ylabel("roll — / pitch -- (°)")
    axes[2].set_xlabel("t (s)")
    axes[0].set_title(title, fontsize=9)
    if log.n_uavs <= 6:
        axes[0].legend(fontsize=7, loc="upper right")


def draw_coverage(ax: Any, log: EpisodeLog, title: str = "", colorbar: bool = True) -> Any:
    """Coverage map: how many distinct UAVs saw each cell (0 = never), obstacles outlined."""
    counts = popcount(log.coverage_bits)
    ox, oy = log.grid_origin
    gx, gy = log.grid_shape
    cell = log.grid_cell
    vmax = max(2, log.n_uavs)
    im = ax.imshow(
        counts.T, origin="lower", extent=(ox, ox + gx * cell, oy, oy + gy * cell),
        cmap="viridis", vmin=0, vmax=vmax, interpolation="nearest",
    )
    draw_obstacles(ax, log, fill=False, ec="white", lw=0.8)
    ax.set_aspect("equal")
    ax.set_title(title, fontsize=9)
    if colorbar:
        plt.colorbar(im, ax=ax, fraction=0.046, label="UAVs that saw the cell")
    return im


def _write(fig: Any, path: Path) -> Path:
    """Save a figure at ``path`` (its folder made where missing), close it, return ``path``."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=DPI, bbox_inches="tight")
    plt.close(fig)
    return path


def _save(fig: Any, run: Path, name: str) -> str:
    """Save a figure under ``run/figures`` and return its path relative to ``run``."""
    rel = f"figures/{name}"
    _write(fig, run / rel)
    return rel


def _grid(n: int, width: float = 4.2, height: float = 4.0, **kw: Any) -> tuple[Any, np.ndarray]:
    """A row of ``n`` panels (wrapped at 4 per row)."""
    cols = min(n, 4)
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(width * cols, height * rows), squeeze=False, **kw)
    for ax in axes.flat[n:]:
        ax.set_visible(False)
    return fig, axes.flat[:n]


#: The episode figures of a scenario: file suffix -> title in the report.
EPISODE_FIGURES: dict[str, str] = {
    "top": "Trajectories, top view",
    "3d": "Trajectories, 3-D",
    "rates": "Speed, angular rate and attitude",
    "coverage": "Coverage maps",
}

#: The title of a scenario's learning curves.
LEARNING_CURVES = "Learning curves"


def episode_figures(run: Path, scenario: str, logs: dict[str, EpisodeLog]) -> dict[str, list[str]]:
    """Top view, 3-D, rates and coverage figures of one scenario, one panel per method."""
    out: dict[str, list[str]] = {}
    methods = list(logs)
    titles = {m: f"{m} (seed {logs[m].seed})" for m in methods}
    fig, axes = _grid(len(methods))
    for ax, m in zip(axes, methods, strict=True):
        draw_top_view(ax, logs[m], titles[m])
    axes[0].legend(fontsize=7, loc="lower right")
    out[EPISODE_FIGURES["top"]] = [_save(fig, run, f"{scenario}_top.png")]

    fig, axes = _grid(len(methods), subplot_kw={"projection": "3d"})
    for ax, m in zip(axes, methods, strict=True):
        draw_3d(ax, logs[m], titles[m])
    out[EPISODE_FIGURES["3d"]] = [_save(fig, run, f"{scenario}_3d.png")]

    fig, axes = plt.subplots(3, len(methods), figsize=(4.5 * len(methods), 7), squeeze=False,
                             sharex="col")
    for k, m in enumerate(methods):
        draw_rates(axes[:, k], logs[m], titles[m])
    out[EPISODE_FIGURES["rates"]] = [_save(fig, run, f"{scenario}_rates.png")]

    fig, axes = _grid(len(methods))
    for ax, m in zip(axes, methods, strict=True):
        im = draw_coverage(ax, logs[m], titles[m], colorbar=False)
    fig.colorbar(im, ax=list(axes), fraction=0.02, label="UAVs that saw the cell")
    out[EPISODE_FIGURES["coverage"]] = [_save(fig, run, f"{scenario}_coverage.png")]
    return out


def learning_curve_figure(run: Path, label: str, scenario: str, curve: Path) -> str | None:
    """Team return per training episode (paper Fig. 10) with a moving average."""
    data = pd.read_csv(curve)
    if data.empty or "episode" not in data or "team_return" not in data:
        return None
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot(data["episode"], data["team_return"], color="0.7", lw=0.8, label="episode")
    window = max(1, len(data) // 10)
    smooth = data["team_return"].rolling(window, min_periods=1).mean()
    ax.plot(data["episode"], smooth, color="C0", lw=1.6, label=f"mean of {window}")
    ax.set_xlabel("training episode")
    ax.set_ylabel("team return")
    ax.set_title(f"{label} on {scenario}", fontsize=9)
    ax.legend(fontsize=8)
    return _save(fig, run, f"learning_{label}_{scenario}.png")


def metric_figure(run: Path, summary: pd.DataFrame, metric: str) -> str:
    """Grouped bars, one group per scenario, one bar per method, with the 95 % intervals.

    A method with no value in a scenario gets no bar but an "n/a" mark; a bar averaged over
    only some episodes is labelled ``k/n``.
    """
    part = summary[(summary["metric"] == metric) & (summary["scenario"] != "ALL")]
    scenarios = list(dict.fromkeys(part["scenario"]))
    methods = list(dict.fromkeys(part["method"]))
    width = 0.8 / max(1, len(methods))
    fig, ax = plt.subplots(figsize=(max(5.0, 1.2 * len(scenarios) + 2), 3.4))
    x = np.arange(len(scenarios))
    for k, m in enumerate(methods):
        rows = part[part["method"] == m].set_index("scenario").reindex(scenarios)
        mean = rows["mean"].to_numpy(dtype=float)
        lo, hi = rows["ci_low"].to_numpy(float), rows["ci_high"].to_numpy(float)
        pos = x + (k - (len(methods) - 1) / 2) * width
        ok = np.isfinite(mean)
        err = np.clip(np.vstack([mean - lo, hi - mean]), 0.0, None)[:, ok]
        ax.bar(pos[ok], mean[ok], width, yerr=err, capsize=2, color=_COLOURS[k % len(_COLOURS)])
        for j in np.flatnonzero(~ok):
            ax.text(pos[j], 0, "n/a", rotation=90, ha="center", va="bottom", fontsize=6)
        for j in np.flatnonzero(ok & (rows["k"].to_numpy() < rows["n"].to_numpy())):
            ax.text(pos[j], hi[j], f"{rows['k'].iloc[j]}/{rows['n'].iloc[j]}", ha="center",
                    va="bottom", fontsize=6)
    ax.set_xticks(x, scenarios, rotation=20, ha="right", fontsize=8)
    better = {"higher": " (higher is better)", "lower": " (lower is better)"}.get(
        DIRECTIONS[metric], ""
    )
    ax.set_title(metric + better, fontsize=9)
    handles = [Patch(color=_COLOURS[k % len(_COLOURS)], label=m) for k, m in enumerate(methods)]
    ax.legend(handles=handles, fontsize=7, loc="center left", bbox_to_anchor=(1.0, 0.5))
    return _save(fig, run, f"metric_{metric}.png")


def kept_logs(run: Path) -> dict[str, dict[str, EpisodeLog]]:
    """The kept logs of a run, ``[scenario][method]``, lowest seed of each pair."""
    found: dict[str, dict[str, tuple[int, Path]]] = defaultdict(dict)
    for path in sorted((run / "logs").glob("*__*__seed*.npz")):
        scenario, method, seed = path.stem.split("__")
        s = int(seed.removeprefix("seed"))
        if method not in found[scenario] or s < found[scenario][method][0]:
            found[scenario][method] = (s, path)
    return {
        sc: {m: EpisodeLog.load(p) for m, (_, p) in by.items()} for sc, by in found.items()
    }


def keep_undrawable(run: Path, scenarios: list[str], out: dict[str, dict[str, list[str]]]) -> None:
    """Add to ``out`` the episode figures and learning curves already in ``run/figures``
    whose sources are not in ``run`` (a committed report keeps ``figures/`` but not
    ``logs/`` or ``train/``), so that rewriting a report does not drop them."""
    folder = run / "figures"
    if not folder.is_dir():
        return
    for scenario in sorted(scenarios):
        have = out.setdefault(scenario, {})
        for suffix, title in EPISODE_FIGURES.items():
            if title not in have and (folder / f"{scenario}_{suffix}.png").is_file():
                have[title] = [f"figures/{scenario}_{suffix}.png"]
        if REPLAY not in have and (folder / f"{scenario}_replay.gif").is_file():
            have[REPLAY] = [f"figures/{scenario}_replay.gif"]
    drawn = {p for by in out.values() for paths in by.values() for p in paths}
    by_length = sorted(scenarios, key=len, reverse=True)  # "a_b" before "b"
    for path in sorted(folder.glob("learning_*.png")):
        rel = f"figures/{path.name}"
        owner = next((s for s in by_length if path.stem.endswith(f"_{s}")), None)
        if owner is not None and rel not in drawn:
            out[owner].setdefault(LEARNING_CURVES, []).append(rel)


#: The title of a scenario's replay animation in the report.
REPLAY = "Replay: the classical pipeline and the most successful learner, same seed"

#: Small, short animations for reports: top view only, 8x real time, 50 dpi.
REPLAY_SETTINGS = AnimationSettings(fps=10, speedup=8.0, dpi=50, column_width_in=4.0,
                                    three_d=False, max_frames=80)


def _is_learner(label: str) -> bool:
    """Whether a method label names a learned policy (``vdn``, ``vdn-shield``, ``vdn-2000``)."""
    return learned_parts(label) is not None or learned_parts(label.rsplit("-", 1)[0]) is not None


def replay_methods(df: pd.DataFrame, scenario: str, logs: dict[str, EpisodeLog]) -> list[str]:
    """The methods a scenario's replay shows: ``classical`` and the learner with the highest
    mean success (then value detected) whose kept log has the same seed; those present."""
    rows = df[df["scenario"] == scenario]
    learners = [m for m in logs if _is_learner(m)]
    chosen = ["classical"] if "classical" in logs else []
    if learners:
        score = rows[rows["method"].isin(learners)].groupby("method")[
            ["success", "value_detected"]].mean()
        ranked = sorted(learners, key=lambda m: tuple(-score.loc[m]) if m in score.index
                        else (1.0, 1.0))
        seed = logs[chosen[0]].seed if chosen else None
        best = next((m for m in ranked if seed is None or logs[m].seed == seed), None)
        if best is not None:
            chosen.append(best)
    return chosen


def replay_animation(run: Path, scenario: str, df: pd.DataFrame,
                     logs: dict[str, EpisodeLog]) -> str | None:
    """``figures/SCENARIO_replay.gif``: the kept episodes of :func:`replay_methods` side by
    side on one clock; None when the scenario kept neither."""
    methods = replay_methods(df, scenario, logs)
    if not methods:
        return None
    (run / "figures").mkdir(parents=True, exist_ok=True)
    rel = f"figures/{scenario}_replay.gif"
    write_animation([logs[m] for m in methods], run / rel,
                    [f"{m} (seed {logs[m].seed})" for m in methods], REPLAY_SETTINGS)
    return rel


def draw_all(run: Path, df: pd.DataFrame, summary: pd.DataFrame) -> dict[str, dict[str, list[str]]]:
    """Every figure of a report; returns ``[scenario or ALL][title] -> paths``."""
    out: dict[str, dict[str, list[str]]] = defaultdict(dict)
    order = method_order(df)
    for scenario, by_method in kept_logs(run).items():
        logs = {m: by_method[m] for m in order if m in by_method}
        out[scenario].update(episode_figures(run, scenario, logs))
        replay = replay_animation(run, scenario, df, logs)
        if replay:
            out[scenario][REPLAY] = [replay]
    curves = sorted((run / "train").glob("*/*/curve.csv")) if (run / "train").is_dir() else []
    for curve in curves:
        label, scenario = curve.parent.parent.name, curve.parent.name
        rel = learning_curve_figure(run, label, scenario, curve)
        if rel:
            out[scenario].setdefault(LEARNING_CURVES, []).append(rel)
    keep_undrawable(run, [str(s) for s in df["scenario"].unique()], out)
    measured = set(summary.loc[summary["k"] > 0, "metric"])  # not a column all empty
    charts = [metric_figure(run, summary, m) for m in METRICS
              if DIRECTIONS[m] != "none" and m in measured]
    out[ALL]["Metric comparison (mean and 95 % interval per scenario)"] = charts
    return dict(out)


def show_episode(log: EpisodeLog, out: str | Path, title: str = "") -> Path:
    """One episode on one page: top view, 3-D, coverage and speed/rates."""
    fig = plt.figure(figsize=(13, 9))
    draw_top_view(fig.add_subplot(2, 3, 1), log, "top view")
    draw_3d(fig.add_subplot(2, 3, 2, projection="3d"), log, "3-D")
    draw_coverage(fig.add_subplot(2, 3, 3), log, "coverage")
    rate_axes = [fig.add_subplot(2, 3, k) for k in (4, 5, 6)]
    draw_rates(rate_axes, log)
    for ax in rate_axes:
        ax.set_xlabel("t (s)")
    fig.suptitle(title or f"{log.scenario_name}, seed {log.seed}")
    return _write(fig, Path(out))


def show_belief(log: EpisodeLog, snapshots: list[tuple[float, np.ndarray]], out: str | Path,
                title: str = "") -> Path:
    """A strip of maps per target: a method's belief (M, gx, gy) at each snapshot time,
    with the UAVs' last 5 s of flight, the report (x) and the target (★, from the log)."""
    if len(snapshots) > 8:  # at most 8 columns, evenly spread over the episode
        snapshots = [snapshots[k] for k in np.linspace(0, len(snapshots) - 1, 8).astype(int)]
    m = log.n_targets
    cols = len(snapshots)
    fig, axes = plt.subplots(m, cols, figsize=(2.6 * cols, 2.6 * m), squeeze=False)
    ox, oy = log.grid_origin
    gx, gy = log.grid_shape
    extent = (ox, ox + gx * log.grid_cell, oy, oy + gy * log.grid_cell)
    for c, (t, maps) in enumerate(snapshots):
        k = int(np.searchsorted(log.t, t, side="right")) - 1
        recent = (log.t >= t - 5.0) & (log.t <= t)
        for j in range(m):
            ax = axes[j, c]
            ax.imshow(np.sqrt(maps[j]).T, origin="lower", extent=extent, cmap="magma",
                      interpolation="nearest")
            draw_obstacles(ax, log, fill=False, ec="cyan", lw=0.6)
            for i in range(log.n_uavs):
                path = log.pos[recent, i, :2]
                ax.plot(path[:, 0], path[:, 1], color=_COLOURS[i % len(_COLOURS)], lw=0.9)
            ax.plot(*log.reports[j, :2], marker="x", color="white", ms=5, ls="none")
            ax.plot(*log.target_pos[max(k, 0), j, :2], marker="*", color="lime", ms=7,
                    ls="none")
            ax.set_xticks([])
            ax.set_yticks([])
            if j == 0:
                ax.set_title(f"t = {t:.0f} s", fontsize=9)
            if c == 0:
                ax.set_ylabel(f"target {j + 1}", fontsize=9)
    fig.suptitle(title or f"{log.scenario_name}, seed {log.seed}: belief (√p) per target")
    return _write(fig, Path(out))
