"""``recon validate FILE...``: check scenario files and say what each one holds."""

from __future__ import annotations

from pathlib import Path

import typer

__all__ = ["register", "validate"]


def validate(
    files: list[Path] = typer.Argument(
        ..., metavar="FILE...", help="Scenario YAML files to check."
    ),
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
        typer.echo(
            f"ok  {path}  ({scenario.n_uavs} UAVs, {scenario.n_targets} targets, "
            f"{scenario.n_obstacles} obstacles)"
        )
    if failed:
        raise typer.Exit(2)


def register(app: typer.Typer) -> None:
    """Add the ``validate`` verb to the CLI."""
    app.command("validate")(validate)
