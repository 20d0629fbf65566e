"""``recon perf``: run the speed benchmarks and print a table or one JSON object."""

from __future__ import annotations

import json
import os
import platform
from typing import Annotated

import typer

from toolkit.errors import ConfigError


def _pin_one_core() -> None:
    """Keep every library on one thread so figures are per core."""
    for var in ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS", "NUMBA_NUM_THREADS"):
        os.environ.setdefault(var, "1")


def run_perf(only: list[str] | None = None) -> dict[str, object]:
    """Run the selected providers (all by default); return ``{figures, skipped, machine}``."""
    _pin_one_core()
    from toolkit.perf import PROVIDERS, load_provider

    names = list(PROVIDERS) if not only else only
    unknown = [n for n in names if n not in PROVIDERS]
    if unknown:
        choices = sorted(PROVIDERS)
        raise ConfigError("--only", unknown[0], f"unknown provider; choose from {choices}")
    figures: list[dict[str, object]] = []
    skipped: dict[str, str] = {}
    for name in names:
        try:
            provider = load_provider(PROVIDERS[name])
        except (ModuleNotFoundError, AttributeError) as exc:
            skipped[name] = f"not available ({exc})"
            continue
        figures.extend(f.as_dict() for f in provider())
    machine = {"python": platform.python_version(), "machine": platform.machine(),
               "processor": platform.processor(), "cpus": os.cpu_count()}
    return {"figures": figures, "skipped": skipped, "machine": machine}


def register(app: typer.Typer) -> None:
    """Add the ``perf`` verb to the CLI."""

    @app.command("perf")
    def perf(
        as_json: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
        only: Annotated[
            list[str] | None,
            typer.Option("--only", help="Run only this provider (repeatable)."),
        ] = None,
    ) -> None:
        """Measure simulation, env, training, planning and benchmark speed (one core)."""
        result = run_perf(only)
        if as_json:
            typer.echo(json.dumps(result, indent=2))
            return
        from rich.console import Console
        from rich.table import Table

        table = Table(title="recon perf (one core)")
        for col in ("figure", "value", "unit"):
            table.add_column(col)
        for fig in result["figures"]:
            value = float(fig["value"])
            shown = f"{value:,.0f}" if abs(value) >= 1000 else f"{value:.3g}"
            table.add_row(str(fig["name"]), shown, str(fig["unit"]))
        console = Console()
        console.print(table)
        console.print("How each figure was measured:")
        for fig in result["figures"]:
            console.print(f"  [bold]{fig['name']}[/]: {fig['how']}", highlight=False)
        for name, why in result["skipped"].items():
            console.print(f"[yellow]skipped[/] {name}: {why}")
