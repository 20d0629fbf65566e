"""``recon generate FAMILY --draws N --out DIR``: write a family's draws as scenario files."""

from __future__ import annotations

import os
from pathlib import Path

import typer

__all__ = ["generate", "register", "write_draws"]


def write_draws(draws: list, out: Path, source: str) -> list[Path]:
    """Write each draw to ``out/NAME.yaml`` (atomically: a temporary file, then a rename)."""
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for d in draws:
        path = out / f"{d.scenario.name}.yaml"
        tmp = path.with_suffix(".yaml.tmp")
        tmp.write_text(d.yaml_text(source), encoding="utf-8")
        os.replace(tmp, path)
        paths.append(path)
    return paths


def generate(
    family: str = typer.Argument(..., metavar="FAMILY",
                                 help="Family file, or the name of a shipped family."),
    draws: int = typer.Option(10, "--draws", "-n", help="Draws to write."),
    out: Path = typer.Option(..., "--out", help="Folder for the scenario files."),
    split: str = typer.Option("train", "--split", help="Split whose first indices are drawn."),
    start: int = typer.Option(0, "--start", help="Offset into the split."),
    cell: int | None = typer.Option(None, "--cell", help="Sweep cell (default: no sweep)."),
) -> None:
    """Draw N scenarios of a family (each file commented with its family and index) and
    report the rejection rate."""
    from toolkit.errors import ConfigError
    from toolkit.families import DrawStats, draw_many, load_family

    fam = load_family(family)
    if draws < 1:
        raise ConfigError("--draws", str(draws), "must be >= 1")
    if split not in fam.model.splits:
        raise ConfigError("--split", split,
                          f"not a split of family {fam.name!r} ({', '.join(fam.model.splits)})")
    indices = fam.model.split_range(split)
    if start < 0 or start + draws > len(indices):
        raise ConfigError("--start", str(start),
                          f"split {split!r} holds {len(indices)} draws; "
                          f"{start}+{draws} do not fit")
    stats = DrawStats()
    made = draw_many(fam, indices[start:start + draws], cell, stats)  # all, before writing
    paths = write_draws(made, out, fam.source)
    typer.echo(f"wrote {len(paths)} draws of {fam.name} (split {split}, indices "
               f"{indices[start]}..{indices[start + draws - 1]}) to {out}; {stats.line()}")


def register(app: typer.Typer) -> None:
    """Add the ``generate`` verb to the CLI."""
    app.command("generate")(generate)
