"""``recon validate FILE...``: check scenario files and say what each one holds."""

from __future__ import annotations

from pathlib import Path

import typer

__all__ = ["register", "validate"]


def _count(n: int, word: str) -> str:
    """``3 UAVs``, ``1 target``."""
    return f"{n} {word}{'' if n == 1 else 's'}"


def validate(
    files: list[Path] = typer.Argument(..., metavar="FILE", help="Scenario YAML files to check."),
) -> None:
    """Check scenario files; print one line per file, exit 2 if any is invalid."""
    from toolkit.errors import ScenarioError
    from toolkit.scenario import load_scenario

    failed = 0
    for path in files:
        try:
            scenario = load_scenario(path)
        except ScenarioError as exc:
            typer.echo(f"error: {exc}", err=True)
            failed += 1
            continue
        counts = ", ".join(
            _count(n, word)
            for n, word in (
                (scenario.n_uavs, "UAV"),
                (scenario.n_targets, "target"),
                (scenario.n_obstacles, "obstacle"),
            )
        )
        typer.echo(f"ok  {path}  ({counts})")
    if failed:
        raise typer.Exit(2)


def register(app: typer.Typer) -> None:
    """Add the ``validate`` verb to the CLI."""
    app.command("validate")(validate)
