"""Run the ``recon`` CLI in-process as a user would, and read what it printed."""

from __future__ import annotations

import sys

import pytest

from toolkit.cli.app import main


def run_recon(monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str],
              *args: str) -> tuple[int, str, str]:
    """``recon ARGS``: its exit code, standard output and standard error."""
    monkeypatch.setattr(sys, "argv", ["recon", *args])
    with pytest.raises(SystemExit) as info:
        main()
        raise SystemExit(0)
    out = capsys.readouterr()
    return int(info.value.code or 0), out.out, out.err
