"""The ``recon`` command line: verbs are registered from one module each."""

from __future__ import annotations

import importlib
import sys

import typer

from toolkit.errors import ReconError

app = typer.Typer(
    name="recon",
    help="Multi-UAV reconnaissance: validate scenarios, draw families, train, benchmark, "
    "report, compare.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)

_VERB_MODULES = (
    "toolkit.cli.validate",
    "toolkit.cli.perf",
    "toolkit.cli.train",
    "toolkit.cli.bench",
    "toolkit.cli.shipped",
    "toolkit.cli.warmup",
    "toolkit.cli.show",
    "toolkit.cli.evaluate",
    "toolkit.cli.generate",
)

for _module_name in _VERB_MODULES:
    try:
        _module = importlib.import_module(_module_name)
    except ModuleNotFoundError as exc:  # a verb whose module is not there yet
        if exc.name != _module_name:
            raise
        continue
    _module.register(app)


def _usage_line(exc: Exception, message: str) -> str:
    """One line for a usage error: the verb, what is wrong, and where help is."""
    ctx = getattr(exc, "ctx", None)
    command = ctx.command_path if ctx is not None else "recon"
    text = " ".join(message.split())
    return f"{command}: {text} (see '{command} --help')"


def os_error_line(exc: OSError) -> str:
    """An OS error as one line naming the file: ``PATH: reason``."""
    reason = exc.strerror or type(exc).__name__
    name = exc.filename if exc.filename is not None else "output"
    return " ".join(f"{name}: {reason}".split())


def main() -> None:
    """Run the CLI; a user error prints one line and exits with code 2."""
    try:
        code = app(standalone_mode=False)  # a verb's typer.Exit(n) comes back as n here
    except ReconError as exc:
        typer.echo(f"error: {exc}", err=True)
        sys.exit(2)
    except OSError as exc:  # a folder or disk that cannot take the output (read-only, full)
        typer.echo(f"error: {os_error_line(exc)}", err=True)
        sys.exit(2)
    except typer.Exit as exc:
        sys.exit(exc.exit_code)
    except typer.Abort:
        typer.echo("aborted", err=True)
        sys.exit(130)
    except typer.TyperException as exc:
        # Usage errors (bad flag, bad value) come through here in non-standalone mode. typer
        # vendors its own click, whose exceptions derive from TyperException: no click import.
        message = getattr(exc, "format_message", None)
        if not callable(message):
            raise
        typer.echo(f"error: {_usage_line(exc, message())}", err=True)
        sys.exit(2)
    if isinstance(code, int) and code != 0:
        sys.exit(code)


if __name__ == "__main__":
    main()
