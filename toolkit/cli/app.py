"""The ``recon`` command line: verbs are registered from one module each."""

from __future__ import annotations

import importlib
import sys

import typer

from toolkit.errors import ReconError

app = typer.Typer(
    name="recon",
    help="Multi-UAV reconnaissance: validate scenarios, train, benchmark, report, compare.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)

_VERB_MODULES = (
    "toolkit.cli.validate",
    "toolkit.cli.perf",
    "toolkit.cli.train",
    "toolkit.cli.bench",
)

for _module_name in _VERB_MODULES:
    try:
        _module = importlib.import_module(_module_name)
    except ModuleNotFoundError as exc:  # a verb whose module is not there yet
        if exc.name != _module_name:
            raise
        continue
    _module.register(app)


def main() -> None:
    """Run the CLI; a user error prints one line and exits with code 2."""
    try:
        code = app(standalone_mode=False)  # a verb's typer.Exit(n) comes back as n here
    except ReconError as exc:
        typer.echo(f"error: {exc}", err=True)
        sys.exit(2)
    except typer.Exit as exc:
        sys.exit(exc.exit_code)
    except typer.Abort:
        typer.echo("aborted", err=True)
        sys.exit(130)
    except Exception as exc:  # click usage errors come through here in non-standalone mode
        import click

        # typer vendors its own click, whose exceptions derive from typer.TyperException
        usage = (click.ClickException, typer.TyperException)
        if isinstance(exc, usage) and hasattr(exc, "show"):
            exc.show()
            sys.exit(2)
        raise
    if isinstance(code, int) and code != 0:
        sys.exit(code)


if __name__ == "__main__":
    main()
