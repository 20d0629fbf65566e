"""``recon validate FILE...``: check scenario files and say what each one holds."""

from __future__ import annotations

from pathlib import Path

import typer

__all__ = ["register", "validate"]


def count_of(n: int, word: str) -> str:
    """``3 UAVs``, ``1 target``."""
    return f"{n} {word}{'' if n == 1 else 's'}"


def validate(
    files: list[Path] = typer.Argument(
        ..., metavar="FILE", help="Scenario YAML files, or shipped names (recon scenarios)."
    ),
) -> None:
    """Check scenario files; print one line per file, exit 2 if any is invalid."""
    from toolkit.errors import ScenarioError
    from toolkit.scenario import load_scenario
    from toolkit.scenario.loading import resolve_scenario_file

    failed = 0
    for path in files:
        try:
            scenario = load_scenario(path)
        except ScenarioError as exc:
            typer.echo(f"error: {exc}", err=True)
            failed += 1
            continue
        counts = ", ".join(
            count_of(n, word)
            for n, word in (
                (scenario.n_uavs, "UAV"),
                (scenario.n_targets, "target"),
                (scenario.n_obstacles, "obstacle"),
            )
        )
        found = resolve_scenario_file(path)
        shipped = "" if found == path else f", shipped: {found}"
        typer.echo(f"ok  {path}  ({counts}{shipped})")
    if failed:
        raise typer.Exit(2)


def register(app: typer.Typer) -> None:
    """Add the ``validate`` verb to the CLI."""
    app.command("validate")(validate)
