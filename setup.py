"""Packaging beyond pyproject.toml: the shipped data folders mapped into the package.

The repository keeps its scenarios, suites, family files, checkpoints and field reference at
the top level (``scenarios/``, ``reports/checkpoints/``, ``docs/``); the wheel carries each as
``toolkit/shipped/<the same path>``, where :mod:`toolkit.resources` finds them. Which folders
and files ship is :data:`toolkit.resources.SHIPPED_FOLDERS`, read here from its file (the
package itself is not imported at build time). pyproject.toml cannot map folders to package
names beside an automatic package search, hence this file.
"""

import importlib.util
from pathlib import Path

from setuptools import find_packages, setup

HERE = Path(__file__).resolve().parent


def shipped_folders() -> dict[str, tuple[str, ...]]:
    """:data:`toolkit.resources.SHIPPED_FOLDERS`, read without importing the package."""
    spec = importlib.util.spec_from_file_location("_recon_resources",
                                                  HERE / "toolkit" / "resources.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.SHIPPED_FOLDERS


def shipped_packages() -> dict[str, tuple[str, list[str]]]:
    """``toolkit.shipped.<folder path>`` -> (repository folder, file patterns), one per folder
    holding a shipped file, sub-folders included (a new scenario folder ships with no edit)."""
    out = {}
    for top, patterns in shipped_folders().items():
        base = HERE / top
        for folder in [base, *sorted(p for p in base.rglob("*") if p.is_dir())]:
            if any(f.is_file() for pattern in patterns for f in folder.glob(pattern)):
                rel = folder.relative_to(HERE)
                out["toolkit.shipped." + ".".join(rel.parts)] = (rel.as_posix(), list(patterns))
    return out


if __name__ == "__main__":
    PACKAGES = shipped_packages()
    setup(
        packages=[*find_packages(include=["toolkit", "toolkit.*", "baselines", "baselines.*"]),
                  *PACKAGES],
        package_dir={name: folder for name, (folder, _) in PACKAGES.items()},
        package_data={name: patterns for name, (_, patterns) in PACKAGES.items()},
    )
