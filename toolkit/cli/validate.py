"""``recon validate FILE...``: check scenario, family and suite files and say what each
one holds.

A family file (one with a top-level ``base``) is checked as a family, and its first draw is
made, so that a family no draw can satisfy fails here too. A suite file (one with a
top-level ``methods``) is checked as ``recon bench`` checks it before it writes anything:
the file, every scenario it lists, and every method entry that needs no training built
once (names, arguments, checkpoints)."""

from __future__ import annotations

from pathlib import Path

import typer

__all__ = ["register", "validate"]


def count_of(n: int, word: str) -> str:
    """``3 UAVs``, ``1 target``."""
    return f"{n} {word}{'' if n == 1 else 's'}"


def _counts(scenario: object) -> str:
    """``3 UAVs, 2 targets, 3 obstacles``."""
    return ", ".join(
        count_of(n, word)
        for n, word in (
            (scenario.n_uavs, "UAV"),
            (scenario.n_targets, "target"),
            (scenario.n_obstacles, "obstacle"),
        )
    )


def _family_line(path: Path) -> str:
    """What a family file holds, after checking it and making its first draw."""
    from toolkit.families import draw, load_family

    fam = load_family(path)
    model = fam.model
    first = draw(fam, min(lo for lo, _ in model.splits.values()))
    parts = [f"family {model.name}", count_of(len(model.parameters.given()), "parameter"),
             "splits " + "/".join(model.splits)]
    if model.sweep:
        parts.append(f"sweep of {len(model.cells)} cells")
    return ", ".join(parts) + f"; first draw: {_counts(first.scenario)}"


def is_suite_file(path: Path) -> bool:
    """Whether ``path`` reads as a mapping with a top-level ``methods`` (a suite file)."""
    import yaml

    try:
        data = yaml.safe_load(Path(path).read_text())
    except (OSError, UnicodeDecodeError, yaml.YAMLError):
        return False
    return isinstance(data, dict) and "methods" in data


def _suite_line(path: Path) -> str:
    """What a suite file holds, after checking it, its scenarios and its given methods."""
    from toolkit.eval.benchmark import check_methods
    from toolkit.eval.suite import load_suite
    from toolkit.scenario import load_scenario

    suite = load_suite(path)
    for scenario in suite.scenarios:
        load_scenario(scenario)
    # every given entry, whatever it runs on: a suite over families alone lists no scenario
    check_methods({(m.column, "", None): m.spec() for m in suite.methods if m.train is None})
    trained = sum(m.train is not None for m in suite.methods)
    parts = [f"suite {suite.name}", count_of(len(suite.scenarios), "scenario")]
    if suite.families:
        n = len(suite.families)
        parts.append(f"{n} family entr{'y' if n == 1 else 'ies'}")
    parts += [count_of(len(suite.methods), "method") + (f" ({trained} trained)" if trained
                                                         else ""),
              count_of(len(suite.seeds), "seed")]
    return ", ".join(parts)


def validate(
    files: list[Path] = typer.Argument(
        ..., metavar="FILE",
        help="Scenario, family or suite YAML files, or shipped scenario names "
             "(recon scenarios).",
    ),
) -> None:
    """Check scenario, family and suite files; print one line per file, exit 2 if any is
    invalid."""
    from toolkit.errors import LocatedError
    from toolkit.families import is_family_file
    from toolkit.scenario import load_scenario
    from toolkit.scenario.loading import resolve_scenario_file

    failed = 0
    for path in files:
        try:
            if Path(path).is_file() and is_family_file(path):
                typer.echo(f"ok  {path}  ({_family_line(path)})")
                continue
            if Path(path).is_file() and is_suite_file(path):
                typer.echo(f"ok  {path}  ({_suite_line(path)})")
                continue
            scenario = load_scenario(path)
        except LocatedError as exc:
            typer.echo(f"error: {exc}", err=True)
            failed += 1
            continue
        found = resolve_scenario_file(path)
        shipped = "" if found == path else f", shipped: {found}"
        typer.echo(f"ok  {path}  ({_counts(scenario)}{shipped})")
    if failed:
        raise typer.Exit(2)


def register(app: typer.Typer) -> None:
    """Add the ``validate`` verb to the CLI."""
    app.command("validate")(validate)
