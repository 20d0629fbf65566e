"""The files recon ships: scenarios, suites, family files, checkpoints, the field reference.

Each is named by its path in the repository (``scenarios/paper.yaml``,
``scenarios/suites/quick.yaml``, ``reports/checkpoints/vdn_paper_seed0.pt``,
``docs/scenario-reference.md``). In a checkout that path is the repository's own file; in an
installed wheel the same files lie inside the package as ``toolkit/shipped/<that path>``
(``setup.py`` maps each shipped folder there), found with :mod:`importlib.resources`. So
code asks :func:`shipped_path` and never builds a path from ``__file__``.

Any folder listed in :data:`SHIPPED_FOLDERS` works alike: :func:`shipped_files` lists its
files and :func:`find_shipped` resolves a bare name in it (``paper``, ``quick``), which is how
``recon validate paper``, ``--suite quick`` and a family file's name find their file from any
directory. This module imports nothing of recon, so every layer may use it.
"""

from __future__ import annotations

import importlib.resources
from pathlib import Path

__all__ = [
    "NOT_SCENARIOS",
    "SHIPPED_FOLDERS",
    "data_root",
    "find_shipped",
    "is_checkout",
    "shipped_files",
    "shipped_path",
]

SHIPPED_FOLDERS: dict[str, tuple[str, ...]] = {
    "scenarios": ("*.yaml",),
    "reports/checkpoints": ("*.pt", "*.json"),
    "docs": ("scenario-reference.md",),
}
"""Repository folders whose files the wheel carries, with the file patterns it takes
(``scenarios`` recursively: suites/, robustness/, hybrids/ and families/ come along)."""

NOT_SCENARIOS = ("suites", "families")
"""Sub-folders of ``scenarios/`` whose files are not scenarios (suite and family files)."""

_CHECKOUT = Path(__file__).resolve().parents[1]


def is_checkout() -> bool:
    """Whether recon runs from its repository (then the shipped files are the repository's)."""
    return (_CHECKOUT / "scenarios").is_dir() and (_CHECKOUT / "pyproject.toml").is_file()


def data_root() -> Path:
    """The folder the shipped repository paths are relative to: the checkout, or the installed
    package's ``shipped`` folder."""
    if is_checkout():
        return _CHECKOUT
    root = importlib.resources.files("toolkit").joinpath("shipped")
    return Path(str(root))


def shipped_path(relative: str | Path) -> Path:
    """The file at repository path ``relative`` (``scenarios/paper.yaml``), wherever recon runs
    from; it may not exist (the caller's loader says so, naming the path)."""
    return data_root() / Path(relative)


def shipped_files(folder: str, pattern: str = "*.yaml", recursive: bool = False) -> list[Path]:
    """The shipped files of ``folder`` (a repository path such as ``scenarios/suites``)
    matching ``pattern``, sorted; empty when the folder is not there."""
    base = shipped_path(folder)
    if not base.is_dir():
        return []
    found = base.rglob(pattern) if recursive else base.glob(pattern)
    return sorted(p for p in found if p.is_file())


def find_shipped(entry: str | Path, folder: str = "scenarios", suffix: str = ".yaml",
                 skip: tuple[str, ...] = ()) -> Path | None:
    """The shipped file that ``entry`` names, or None.

    ``entry`` may be a repository path (``scenarios/paper.yaml``), a file name or a bare
    name (``paper``, ``paper.yaml``), looked up in ``folder`` and then, when exactly one
    matches, in its sub-folders (``paper_wind2`` is ``scenarios/robustness/paper_wind2.yaml``)
    other than those named in ``skip``.
    """
    raw = Path(entry)
    if raw.is_absolute() or not raw.parts or ".." in raw.parts:
        return None
    named = raw if raw.suffix else raw.with_name(raw.name + suffix)
    for candidate in (shipped_path(named), shipped_path(folder) / named):
        if len(named.parts) > 1 and candidate.is_file():
            return candidate
    if len(named.parts) != 1:
        return None
    top = shipped_path(folder) / named
    if top.is_file():
        return top
    base = shipped_path(folder)
    below = [p for p in shipped_files(folder, named.name, recursive=True)
             if p != top and p.relative_to(base).parts[0] not in skip]
    return below[0] if len(below) == 1 else None
