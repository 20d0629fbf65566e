"""Names that stand for classes: a registry entry, ``module:Class``, or an installed
package's entry point; shared by the method registry (:mod:`toolkit.methods`) and the
learner registry (:mod:`toolkit.learn.protocol`). Every failure is one ConfigError line
naming where the name came from."""

from __future__ import annotations

import importlib
import inspect
from collections.abc import Callable, Mapping
from importlib import metadata
from typing import Any

from toolkit.errors import ConfigError


def entry_point_targets(group: str) -> dict[str, str]:
    """Entry points of ``group``: name → ``"module:Class"`` (the first one of a name wins)."""
    found: dict[str, str] = {}
    for ep in metadata.entry_points(group=group):
        found.setdefault(ep.name, f"{ep.module}:{ep.attr}")
    return found


def resolve_target(name: str, registry: Mapping[str, str], group: str, kind: str,
                   known: Callable[[], list[str]], source: str) -> str:
    """The ``"module:Class"`` that ``name`` stands for: a ``registry`` entry, ``name``
    itself when it has the form ``module:Class``, else an entry point of ``group``;
    ConfigError naming the ``known`` names for an unknown one (``kind``: what it names)."""
    if name in registry:
        return registry[name]
    if ":" in name:
        module, _, attr = name.partition(":")
        if not module.strip() or not attr.strip():
            raise ConfigError(source, "method", f"{name!r} is not of the form module:Class")
        return name
    found = entry_point_targets(group).get(name)
    if found is None:
        raise ConfigError(source, "method", f"unknown {kind} {name!r} (known: "
                          f"{', '.join(known())}; or give module:Class)")
    return found


def import_class(name: str, target: str, source: str) -> type:
    """Import the class at ``target`` (``module:Class``, dotted attributes allowed)."""
    module_name, _, attr = target.partition(":")
    try:
        module = importlib.import_module(module_name.strip())
    except ModuleNotFoundError as exc:
        raise ConfigError(
            source, "method", f"{name!r}: cannot import module {module_name!r} ({exc})"
        ) from None
    except Exception as exc:  # a plug-in module that fails while it is imported
        raise ConfigError(
            source,
            "method",
            f"{name!r}: importing module {module_name!r} failed: {type(exc).__name__}: {exc}",
        ) from None
    obj: Any = module
    for part in attr.strip().split("."):
        try:
            obj = getattr(obj, part)
        except AttributeError:
            raise ConfigError(
                source, "method", f"{name!r}: module {module_name!r} has no {attr!r}"
            ) from None
    if not inspect.isclass(obj):
        raise ConfigError(source, "method", f"{name!r}: {target} is not a class")
    return obj


def missing_methods(cls: type, names: tuple[str, ...]) -> list[str]:
    """Which of ``names`` the class does not offer as callables."""
    return [m for m in names if not callable(getattr(cls, m, None))]
