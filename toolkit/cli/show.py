"""``recon show``: draw or animate episodes, flown now or replayed from kept logs."""

from __future__ import annotations

from pathlib import Path

import typer

from toolkit.errors import ConfigError
from toolkit.names import seed_problem

__all__ = ["register", "show"]


def _split(text: str | None) -> list[str]:
    """The non-empty comma-separated items of a flag's value."""
    return [part.strip() for part in (text or "").split(",") if part.strip()]


def _seeds(text: str, flag: str) -> list[int]:
    """Integers of a comma-separated ``--seeds`` value."""
    try:
        return [int(part) for part in _split(text)]
    except ValueError:
        raise ConfigError(flag, "-",
                          f"{text!r} is not a comma-separated list of integers") from None


def _episodes(scenario: object | None, method: str | None, methods: str | None, seed: int,
              seeds: str | None, logs: list[Path],
              beliefs: dict[int, list]) -> list[tuple[object, str]]:
    """(EpisodeLog, title) of every episode asked for, flown or loaded; ``beliefs`` gets,
    per flown episode, the belief snapshots its method kept (none for most methods)."""
    from toolkit.sim.log import EpisodeLog

    if logs:
        if scenario or method or methods or seeds:
            raise ConfigError("--log", "-", "replays kept logs: give no --scenario, --method, "
                              "--methods or --seeds with it")
        out = []
        for path in logs:
            log = EpisodeLog.load(path)
            out.append((log, f"{path.stem} (replay)"))
        return out
    if scenario is None:
        raise ConfigError("--scenario", "-", "required unless --family or --log is given")
    if method and methods:
        raise ConfigError("--methods", "-", "give --method or --methods, not both")
    specs = _split(methods) if methods else ([method] if method else [])
    if not specs:
        raise ConfigError("--method", "-", "required unless --methods or --log is given")
    seed_list = _seeds(seeds, "--seeds") if seeds else [seed]
    if not seed_list:
        raise ConfigError("--seeds", "-", "no seed given")
    for s in seed_list:
        if seed_problem(s):
            raise ConfigError("--seeds" if seeds else "--seed", "-", str(seed_problem(s)))
    if len(specs) > 1 and len(seed_list) > 1:
        raise ConfigError("--seeds", "-", "side by side is several methods on one seed, or one "
                          "method on several seeds")
    from toolkit.eval.harness import run_episode
    from toolkit.methods import make_method, parse_spec

    names = [parse_spec(spec, "--methods" if methods else "--method")[0] for spec in specs]
    out = []
    for spec, name in zip(specs, names, strict=True):
        for s in seed_list:
            controller = make_method(spec)
            result = run_episode(scenario, controller, s, label=name)
            snapshots = getattr(controller, "belief_snapshots", None)
            beliefs[len(out)] = snapshots() if callable(snapshots) else []
            row = result.row
            title = (f"{row['scenario']} · {row['method']} · seed {s}: coverage "
                     f"{row['coverage']:.3f}, {row['targets_detected']}/{row['targets_total']} "
                     f"targets, {row['collisions']} collisions")
            out.append((result.log, title))
    return out


def show(
    scenario: Path | None = typer.Option(None, "--scenario", help="Scenario file."),
    family: str | None = typer.Option(
        None, "--family", help="Fly a draw of this family (file or shipped name) instead."),
    draw_index: int = typer.Option(0, "--draw", help="Draw index of --family."),
    cell: int | None = typer.Option(None, "--cell", help="Sweep cell of --family."),
    method: str | None = typer.Option(
        None, "--method", help="Method spec: sweep, classical, vdn=CKPT."),
    methods: str | None = typer.Option(
        None, "--methods", help="Several method specs, comma-separated, flown on the same "
        "world and seed and shown side by side."),
    seed: int = typer.Option(0, "--seed", help="Episode seed."),
    seeds: str | None = typer.Option(
        None, "--seeds", help="Several seeds, comma-separated (one method, side by side)."),
    log: list[Path] = typer.Option(
        [], "--log", help="Replay a kept episode log (.npz) instead of flying; repeat for "
        "several side by side."),
    out: Path | None = typer.Option(
        None, "--out", help="Still figure of one episode (.png): top view, 3-D, coverage, "
        "speed and rates."),
    animate: Path | None = typer.Option(
        None, "--animate", help="Animation of every episode side by side (.gif, or .mp4 "
        "with the video extra)."),
) -> None:
    """Fly episodes (or replay kept logs) and draw them as a still figure or an animation.

    A method that keeps a belief over the targets (the classical pipeline's belief search)
    also gets OUT's stem + ``_belief.png``: each target's belief over time, a strip of maps.
    """
    from toolkit.show.animate import FORMATS, AnimationError

    if out is None and animate is None:
        raise ConfigError("--out", "-", "give --out FIGURE.png, --animate FILE.gif|.mp4, or both")
    if animate is not None and animate.suffix not in FORMATS:
        raise AnimationError(str(animate), "--animate",
                             f"unknown animation format {animate.suffix!r}; use .gif or .mp4")
    if out is not None and out.suffix.lower() not in (".png", ".pdf", ".svg"):
        raise ConfigError("--out", "-", f"unknown figure format {out.suffix!r}; use .png, "
                          ".pdf or .svg")
    world: object = scenario
    if family is not None:
        if scenario is not None:
            raise ConfigError("--family", "-", "give --scenario or --family, not both")
        from toolkit.families import draw, load_family

        world = draw(load_family(family), draw_index, cell).scenario
    beliefs: dict[int, list] = {}
    episodes = _episodes(world, method, methods, seed, seeds, log, beliefs)
    if out is not None:
        if len(episodes) > 1:
            raise ConfigError("--out", "-", "a still figure draws one episode; use --animate "
                              "for several side by side")
        from toolkit.eval.figures import show_belief, show_episode

        typer.echo(f"figure: {show_episode(episodes[0][0], out, episodes[0][1])}")
        if beliefs.get(0):
            strip = out.with_name(out.stem + "_belief.png")
            typer.echo(f"belief: {show_belief(episodes[0][0], beliefs[0], strip)}")
    if animate is not None:
        from toolkit.show.animate import write_animation

        path, frames = write_animation([e for e, _ in episodes], animate,
                                       [t for _, t in episodes])
        typer.echo(f"animation: {path} ({frames} frames)")


def register(app: typer.Typer) -> None:
    """Add the ``show`` verb to the CLI."""
    app.command("show")(show)
