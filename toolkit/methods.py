"""The method registry: a method's name → its class, imported only when the method is needed.

A method spec is ``NAME`` or ``NAME=ARG``; ``ARG`` (a string, e.g. a checkpoint path) is the
class's only constructor argument, and a plain ``NAME`` calls the class with no argument.
``NAME`` is looked up in this order:

1. a built-in method of :data:`BUILTINS`;
2. ``module:Class``, any importable class (``mypkg.mine:MyController``), so a user's method
   needs no edit of this package;
3. an installed plug-in: an entry point of the group :data:`ENTRY_POINT_GROUP`
   (``recon.methods``) whose name is ``NAME`` and whose value is ``module:Class``, declared in
   the plug-in's ``pyproject.toml`` as ``[project.entry-points."recon.methods"]``.

The class implements :class:`toolkit.controller.Controller`. It may also offer a train hook,
``train(request: TrainRequest) -> Path`` (a static or class method): a suite entry with a
``train:`` section then trains it per scenario and benchmarks it with the returned path as
``ARG``. A built-in entry can name its hook in the registry instead (:attr:`Builtin.trainer`).

Specs travel to worker processes (the process pool, Ray) as strings; each worker imports the
class itself, so the module must be importable there (on ``sys.path`` or ``PYTHONPATH``).
Every failure to resolve a name (unknown name, bad module, missing class, a class that is no
Controller) is a :class:`~toolkit.errors.ConfigError` naming where the spec came from.
"""

from __future__ import annotations

import importlib
import inspect
from collections.abc import Callable
from dataclasses import dataclass, field
from importlib import metadata
from pathlib import Path
from typing import TYPE_CHECKING, Any

from toolkit.errors import ConfigError

if TYPE_CHECKING:
    from toolkit.controller import Controller

#: The entry-point group through which installed packages offer methods.
ENTRY_POINT_GROUP = "recon.methods"


@dataclass(frozen=True)
class Builtin:
    """A method that ships with recon."""

    target: str
    """The class, as ``"module:Class"``."""
    needs_arg: bool = False
    """Whether the spec must carry ``=ARG`` (the learned policies need a checkpoint)."""
    trainer: str | None = None
    """The train hook as ``"module:function"``, where the class offers none itself."""
    trains: str | None = None
    """The registry name whose training run the hook performs, where it is another method's
    (the shielded learners train the bare learner, ``assign-vdn-shield`` trains
    ``assign-vdn``): suite entries with the same trained name, scenario and train section
    then share one run."""


_SHIELDED = "toolkit.learn.shielded:ShieldedPolicy"
_SHIELD_TRAIN = "toolkit.learn.shielded:train_shielded"
_ASSIGNED = "baselines.hybrid:AssignedPolicy"
_ASSIGN_TRAIN = "baselines.hybrid:train_assigned"

#: The methods that ship with recon: name → where its class (and train hook) live.
BUILTINS: dict[str, Builtin] = {
    "sweep": Builtin("toolkit.scripted:ScriptedSweep"),
    "classical": Builtin("baselines.pipeline:ClassicalPipeline"),
    "vdn": Builtin("toolkit.learn.policy:LearnedPolicy", True, "toolkit.learn.run:train_method"),
    "qmix": Builtin("toolkit.learn.policy:LearnedPolicy", True, "toolkit.learn.run:train_method"),
    "idqn": Builtin("toolkit.learn.policy:LearnedPolicy", True, "toolkit.learn.run:train_method"),
    "vdn-shield": Builtin(_SHIELDED, True, _SHIELD_TRAIN, "vdn"),
    "qmix-shield": Builtin(_SHIELDED, True, _SHIELD_TRAIN, "qmix"),
    "idqn-shield": Builtin(_SHIELDED, True, _SHIELD_TRAIN, "idqn"),
    # trained with the allocation in the loop: their own runs, not the bare learner's
    "assign-vdn": Builtin(_ASSIGNED, True, _ASSIGN_TRAIN),
    "assign-qmix": Builtin(_ASSIGNED, True, _ASSIGN_TRAIN),
    "assign-idqn": Builtin(_ASSIGNED, True, _ASSIGN_TRAIN),
    "assign-vdn-shield": Builtin(
        "baselines.hybrid:ShieldedAssignedPolicy", True, _ASSIGN_TRAIN, "assign-vdn"
    ),
}


@dataclass(frozen=True)
class TrainRequest:
    """What a train hook is asked to do: train ``method`` once on one scenario."""

    method: str
    """The method's name as the suite gives it (a built-in, ``module:Class`` or a plug-in)."""
    scenario_path: str
    """The scenario file to train on."""
    out_dir: Path
    """The run folder; a run already there is resumed to ``episodes`` (or reused)."""
    episodes: int
    """Training episodes."""
    seed: int
    """Training seed."""
    options: dict[str, Any] = field(default_factory=dict)
    """The suite entry's ``train.options``, passed through."""


#: A train hook: trains one method on one scenario, returns the path the method is built from.
TrainHook = Callable[[TrainRequest], Path]


def plugins() -> dict[str, str]:
    """Installed plug-in methods: entry-point name → ``"module:Class"`` (first one wins)."""
    found: dict[str, str] = {}
    for ep in metadata.entry_points(group=ENTRY_POINT_GROUP):
        found.setdefault(ep.name, f"{ep.module}:{ep.attr}")
    return found


def known_names() -> list[str]:
    """Every method name that resolves without ``module:Class``: built-ins and plug-ins."""
    return sorted(set(BUILTINS) | set(plugins()))


def target_of(name: str, source: str = "<method>") -> str:
    """The ``"module:Class"`` that ``name`` stands for; ConfigError for an unknown name."""
    if name in BUILTINS:
        return BUILTINS[name].target
    if ":" in name:
        module, _, attr = name.partition(":")
        if not module.strip() or not attr.strip():
            raise ConfigError(source, "method", f"{name!r} is not of the form module:Class")
        return name
    found = plugins().get(name)
    if found is None:
        known = ", ".join(known_names())
        raise ConfigError(
            source,
            "method",
            f"unknown method {name!r} (known: {known}; or give module:Class)",
        )
    return found


def _import_class(name: str, target: str, source: str) -> type:
    """Import the class at ``target`` and check that it is a Controller class."""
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
    missing = [m for m in ("reset", "act") if not callable(getattr(obj, m, None))]
    if missing:
        raise ConfigError(
            source,
            "method",
            f"{name!r}: {target} is not a Controller (no {' or '.join(missing)} method)",
        )
    return obj


def method_class(name: str, source: str = "<method>") -> type:
    """Import and return the class that ``name`` stands for (see the module doc)."""
    return _import_class(name, target_of(name, source), source)


def parse_spec(spec: str, source: str = "<method>") -> tuple[str, str | None]:
    """Split ``NAME`` or ``NAME=ARG`` and check the name (raises :class:`ConfigError`).

    A built-in is checked by its name alone; any other name is imported and checked here,
    so a bad module or class is reported where the spec was given.
    """
    name, sep, arg = spec.strip().partition("=")
    name = name.strip()
    arg = arg.strip() if sep else None
    if name in BUILTINS:
        if BUILTINS[name].needs_arg and not arg:
            raise ConfigError(source, "method", f"{name} needs a checkpoint: {name}=PATH")
    else:
        method_class(name, source)
    return name, arg or None


def trained_name(name: str) -> str:
    """The method whose training run a suite entry of ``name`` needs: the bare learner for
    a shielded learner, ``assign-vdn`` for ``assign-vdn-shield``, else ``name`` itself."""
    builtin = BUILTINS.get(name)
    return builtin.trains if builtin is not None and builtin.trains else name


def train_hook(name: str, source: str = "<method>") -> TrainHook | None:
    """The train hook of method ``name``, or None when it cannot be trained by a suite."""
    builtin = BUILTINS.get(name)
    if builtin is not None and builtin.trainer is not None:
        module_name, _, func = builtin.trainer.partition(":")
        return getattr(importlib.import_module(module_name), func)
    hook = getattr(method_class(name, source), "train", None)
    return hook if callable(hook) else None


def make_method(spec: str, source: str = "<method>") -> Controller:
    """Build the controller for ``spec`` (``NAME`` or ``NAME=ARG``)."""
    name, arg = parse_spec(spec, source)
    cls = method_class(name, source)
    args = (arg,) if arg is not None else ()
    if name not in BUILTINS:
        try:
            inspect.signature(cls).bind(*args)
        except TypeError:
            given = f"the argument {arg!r}" if args else "no argument"
            raise ConfigError(source, "method", f"{name!r} cannot be built with {given}") from None
        except ValueError:  # no signature to read (a C extension class): just try it
            pass
    return cls(*args)
