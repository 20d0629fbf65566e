"""What a run folder was made from: the digests of its input files and of the code.

A bench or training folder keeps ``inputs.json``: the SHA-256 of each input file (scenario
files, checkpoints a suite names), and the code version (the package version and a digest
of the ``toolkit`` and ``baselines`` sources). :func:`check_inputs` compares a resumed
folder with what is there now: a changed input is refused with one line naming the file;
with ``allow_changed`` the run goes on and ``inputs.json`` records the change
(:func:`changed_inputs`), which the report states.
"""

from __future__ import annotations

import functools
import hashlib
import json
import os
import time
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from toolkit.errors import ConfigError

#: The record inside a run folder.
INPUTS_FILE = "inputs.json"
#: Where the sources of the code version lie.
ROOT = Path(__file__).resolve().parents[1]
#: Source packages whose files make the code digest.
SOURCE_PACKAGES = ("toolkit", "baselines")
#: The name of the code in the record.
CODE = "code"


def file_digest(path: str | os.PathLike[str]) -> str:
    """Hex SHA-256 of a file's bytes."""
    digest = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


@functools.cache
def code_version() -> str:
    """``VERSION+SOURCE_DIGEST``: the package version and the first 12 hex digits of the
    SHA-256 over the sources' relative paths and bytes."""
    from importlib import metadata

    try:
        version = metadata.version("recon-uav")
    except metadata.PackageNotFoundError:
        version = "unknown"
    digest = hashlib.sha256()
    for package in SOURCE_PACKAGES:
        for path in sorted((ROOT / package).rglob("*.py")):
            digest.update(str(path.relative_to(ROOT)).encode() + b"\0")
            digest.update(path.read_bytes())
    return f"{version}+{digest.hexdigest()[:12]}"


def current(files: Mapping[str, str | os.PathLike[str]]) -> dict[str, dict[str, str]]:
    """The record of ``files`` (what → path) as they are now, and of the code."""
    out = {CODE: {"path": "toolkit, baselines", "sha256": code_version()}}
    for what, path in files.items():
        out[what] = {"path": str(path), "sha256": file_digest(path)}
    return out


def _read(folder: Path) -> dict[str, Any]:
    try:
        data = json.loads((folder / INPUTS_FILE).read_text())
    except (OSError, ValueError):
        return {}
    return data if isinstance(data, dict) else {}


def check_inputs(
    folder: str | os.PathLike[str],
    files: Mapping[str, str | os.PathLike[str]],
    *,
    resume: bool,
    allow_changed: bool = False,
    flag: str = "--resume",
) -> list[dict[str, str]]:
    """Compare a resumed folder's record with ``files`` and the code now, then write the
    new record; return the changes accepted. A change without ``allow_changed`` raises
    ConfigError naming the changed file (nothing is written then). A fresh run (not
    ``resume``) only writes the record."""
    folder = Path(folder)
    before = _read(folder) if resume else {}
    now = current(files)
    changes = []
    for what, entry in before.get("inputs", {}).items():
        new = now.get(what)
        if new is None or new["sha256"] == entry.get("sha256"):
            continue
        changes.append({"what": what, "path": new["path"], "before": entry.get("sha256", ""),
                        "after": new["sha256"], "at": time.strftime("%Y-%m-%dT%H:%M:%S%z")})
    if changes and not allow_changed:
        first = changes[0]
        where = first["path"] if first["what"] != CODE else "the code (toolkit, baselines)"
        more = f" (and {len(changes) - 1} more)" if len(changes) > 1 else ""
        raise ConfigError(where, flag, f"{first['what']} changed since this folder's run began"
                          f"{more}; pass --allow-changed to continue with it anyway")
    record = {"inputs": {**before.get("inputs", {}), **now},
              "changed": [*before.get("changed", []), *changes]}
    tmp = folder / (INPUTS_FILE + ".tmp")
    tmp.write_text(json.dumps(record, indent=2, sort_keys=True) + "\n")
    tmp.replace(folder / INPUTS_FILE)
    return changes


def changed_inputs(folder: str | os.PathLike[str]) -> list[dict[str, str]]:
    """The changes a resumed run accepted with ``--allow-changed`` (oldest first)."""
    return list(_read(Path(folder)).get("changed", []))
