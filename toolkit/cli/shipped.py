"""``recon scenarios`` and ``recon init DIR``: what ships with recon, and a copy to edit.

Both read the shipped files through :mod:`toolkit.resources`, so they work the same from a
checkout and from an installed wheel, in any directory.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import typer

from toolkit.errors import ConfigError

__all__ = ["init", "list_scenarios", "register"]

#: What ``recon init`` copies: repository paths, folders copied whole.
INIT_PATHS = ("scenarios", "reports/checkpoints", "docs/scenario-reference.md")


def _counts(path: Path) -> str:
    """``3 UAVs, 2 targets, 3 obstacles`` of a shipped scenario file."""
    from toolkit.cli.validate import count_of
    from toolkit.scenario import load_scenario

    sc = load_scenario(path)
    return ", ".join(count_of(n, word) for n, word in (
        (sc.n_uavs, "UAV"), (sc.n_targets, "target"), (sc.n_obstacles, "obstacle")))


def list_scenarios() -> None:
    """List the shipped scenarios, suites and scenario families, each with the name that
    ``--scenario``, ``--suite`` and ``recon validate`` accept from any directory."""
    from toolkit.resources import NOT_SCENARIOS, shipped_files, shipped_path

    base = shipped_path("scenarios")
    scenarios = [p for p in shipped_files("scenarios", recursive=True)
                 if p.relative_to(base).parts[0] not in NOT_SCENARIOS]
    typer.echo(f"shipped with recon (in {base}; `recon init DIR` copies them out to edit):")
    typer.echo("scenarios (--scenario NAME, recon validate NAME):")
    for path in scenarios:
        rel = path.relative_to(base)
        typer.echo(f"  {rel.with_suffix('').as_posix():<26} {_counts(path):<34} scenarios/{rel}")
    for folder, how in (("suites", "recon bench --suite NAME"),
                        ("families", "scenario families")):
        files = shipped_files(f"scenarios/{folder}", recursive=True)
        if files:
            typer.echo(f"{folder} ({how}):")
            for path in files:
                rel = path.relative_to(base)
                typer.echo(f"  {path.stem:<26} scenarios/{rel.as_posix()}")


def _init_files() -> list[tuple[Path, Path]]:
    """(shipped file, path relative to DIR) of every file ``recon init`` writes."""
    from toolkit.resources import data_root

    root = data_root()
    out = []
    for rel in INIT_PATHS:
        source = root / rel
        files = sorted(p for p in source.rglob("*") if p.is_file()) if source.is_dir() else [source]
        out += [(f, f.relative_to(root)) for f in files
                if f.suffix in {".yaml", ".pt", ".json", ".md"}]
    return out


def init(
    directory: Path = typer.Argument(..., metavar="DIR", help="Folder to copy the files into."),
) -> None:
    """Copy the shipped scenarios, suites, families, checkpoints and the scenario field
    reference into DIR, laid out as in the repository, for editing; writes no file that
    exists already."""
    files = _init_files()
    clashes = [rel for _, rel in files if (directory / rel).exists()]
    if clashes:
        raise ConfigError(str(directory / clashes[0]), "<file>",
                          f"already exists ({len(clashes)} of the {len(files)} files "
                          "recon init writes do); choose a new DIR or move them away")
    for source, rel in files:
        target = directory / rel
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(source, target)
    typer.echo(f"wrote {len(files)} files to {directory}: "
               + ", ".join(f"{p}/" if not p.endswith(".md") else p for p in INIT_PATHS))
    typer.echo(f"next: cd {directory} && recon validate scenarios/*.yaml")


def register(app: typer.Typer) -> None:
    """Add the ``scenarios`` and ``init`` verbs to the CLI."""
    app.command("scenarios")(list_scenarios)
    app.command("init")(init)
