"""The method registry: name → ``"module:Class"``, imported only when a method is made.

To add a method, write a class that implements :class:`toolkit.controller.Controller`
(``name``, ``reset(sim, seed)``, ``act(obs) -> Commands``) and add one line to
:data:`METHODS`. A spec ``name=ARG`` passes ``ARG`` (a string, e.g. a checkpoint path) as the
class's only constructor argument; a plain ``name`` calls the class with no argument.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

from toolkit.errors import ConfigError

if TYPE_CHECKING:
    from toolkit.controller import Controller

#: Every method the harness can run: name → ``"module:Class"``.
METHODS: dict[str, str] = {
    "sweep": "toolkit.scripted:ScriptedSweep",
    "classical": "baselines.pipeline:ClassicalPipeline",
    "vdn": "toolkit.learn.policy:LearnedPolicy",
    "qmix": "toolkit.learn.policy:LearnedPolicy",
    "idqn": "toolkit.learn.policy:LearnedPolicy",
}

#: Methods that need an argument (a checkpoint path) to be built.
NEEDS_ARG: frozenset[str] = frozenset({"vdn", "qmix", "idqn"})

#: Methods that can be trained by a suite entry's ``train`` section.
TRAINABLE: frozenset[str] = NEEDS_ARG


def parse_spec(spec: str, source: str = "<method>") -> tuple[str, str | None]:
    """Split ``name`` or ``name=ARG`` and check the name (raises :class:`ConfigError`)."""
    name, sep, arg = spec.strip().partition("=")
    name = name.strip()
    if name not in METHODS:
        known = ", ".join(sorted(METHODS))
        raise ConfigError(source, "method", f"unknown method {name!r} (known: {known})")
    arg = arg.strip() if sep else None
    if name in NEEDS_ARG and not arg:
        raise ConfigError(source, "method", f"{name} needs a checkpoint: {name}=PATH")
    return name, arg or None


def method_class(name: str) -> type:
    """Import and return the class registered under ``name``."""
    module_name, _, class_name = METHODS[name].partition(":")
    module = importlib.import_module(module_name)
    return getattr(module, class_name)


def make_method(spec: str, source: str = "<method>") -> Controller:
    """Build the controller for ``spec`` (``name`` or ``name=ARG``)."""
    name, arg = parse_spec(spec, source)
    cls = method_class(name)
    return cls(arg) if arg is not None else cls()
