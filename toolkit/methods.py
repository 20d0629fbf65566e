"""The method registry: a method's name → its class, imported only when the method is needed.

A method spec is ``NAME`` or ``NAME=ARG``; ``ARG`` (a string, e.g. a checkpoint path) is the
class's only constructor argument, and a plain ``NAME`` calls the class with no argument.
``NAME`` is looked up in this order:

1. a built-in method: one of :data:`BUILTINS`, or one composed from a learner of the learner
   registry (:mod:`toolkit.learn.protocol`; its name or a plug-in's ``module:Class``): the
   learner ``L`` flown as trained (``L``), inside the safety filter (``L-shield``), with the
   exact assignment setting its task flags (``assign-L``) or both (``assign-L-shield``),
   each with its train hook (:func:`builtin`);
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
from pathlib import Path
from typing import TYPE_CHECKING, Any

from toolkit.errors import CheckpointError, ConfigError, ReconError
from toolkit.plugins import entry_point_targets, import_class, missing_methods, resolve_target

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


_LEARNED = "toolkit.learn.policy:LearnedPolicy"
_LEARNED_TRAIN = "toolkit.learn.run:train_method"
_SHIELDED = "toolkit.learn.shielded:ShieldedPolicy"
_SHIELD_TRAIN = "toolkit.learn.shielded:train_shielded"
_ASSIGNED = "baselines.hybrid:AssignedPolicy"
_SHIELDED_ASSIGNED = "baselines.hybrid:ShieldedAssignedPolicy"
_ASSIGN_TRAIN = "baselines.hybrid:train_assigned"

#: Suffix of a learner flown inside the safety filter (``vdn-shield``).
SHIELD_SUFFIX = "-shield"
#: Prefix of a learner whose task flags the exact assignment sets (``assign-vdn``).
ASSIGN_PREFIX = "assign-"

#: The methods that ship with recon and are no learner: name → where its class lives.
BUILTINS: dict[str, Builtin] = {
    "sweep": Builtin("toolkit.scripted:ScriptedSweep"),
    "classical": Builtin("baselines.pipeline:ClassicalPipeline"),
}


def learned_parts(name: str) -> tuple[str, bool, bool] | None:
    """``(learner, assign, shield)`` of a method composed from a learner (``assign-qmix-shield``
    → ``("qmix", True, True)``), or None when ``name`` names no learner."""
    from toolkit.learn.protocol import is_learner

    shield = name.endswith(SHIELD_SUFFIX)
    base = name.removesuffix(SHIELD_SUFFIX) if shield else name
    assign = base.startswith(ASSIGN_PREFIX)
    learner = base.removeprefix(ASSIGN_PREFIX) if assign else base
    return (learner, assign, shield) if learner and is_learner(learner) else None


def builtin(name: str) -> Builtin | None:
    """The built-in entry of ``name``: one of :data:`BUILTINS`, or the composition of a
    learner with the hybrids (the module doc); None for any other name."""
    if name in BUILTINS:
        return BUILTINS[name]
    parts = learned_parts(name)
    if parts is None:
        return None
    learner, assign, shield = parts
    if assign and shield:
        # trained with the allocation in the loop, flown through the filter too
        return Builtin(_SHIELDED_ASSIGNED, True, _ASSIGN_TRAIN, f"{ASSIGN_PREFIX}{learner}")
    if assign:  # its own run: trained with the allocation in the loop
        return Builtin(_ASSIGNED, True, _ASSIGN_TRAIN)
    if shield:  # the filter has nothing to learn: the bare learner's run
        return Builtin(_SHIELDED, True, _SHIELD_TRAIN, learner)
    return Builtin(_LEARNED, True, _LEARNED_TRAIN)


def builtin_names() -> list[str]:
    """Every built-in name: :data:`BUILTINS` and each registered learner's compositions."""
    from toolkit.learn.protocol import LEARNERS

    learned = [f"{a}{name}{s}" for name in LEARNERS for a in ("", ASSIGN_PREFIX)
               for s in ("", SHIELD_SUFFIX)]
    return sorted(set(BUILTINS) | set(learned))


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
    family: str | None = None
    """A family file to train over instead of ``scenario_path`` (``train.family``): one run
    whose policy flies every scenario of the entry."""


#: A train hook: trains one method on one scenario, returns the path the method is built from.
TrainHook = Callable[[TrainRequest], Path]


def plugins() -> dict[str, str]:
    """Installed plug-in methods: entry-point name → ``"module:Class"`` (first one wins)."""
    return entry_point_targets(ENTRY_POINT_GROUP)


def known_names() -> list[str]:
    """Every method name that resolves without ``module:Class``: built-ins and plug-ins."""
    return sorted(set(builtin_names()) | set(plugins()))


def target_of(name: str, source: str = "<method>") -> str:
    """The ``"module:Class"`` that ``name`` stands for; ConfigError for an unknown name."""
    entry = builtin(name)
    if entry is not None:
        return entry.target
    return resolve_target(name, {}, ENTRY_POINT_GROUP, "method", known_names, source)


def _import_class(name: str, target: str, source: str) -> type:
    """Import the class at ``target`` and check that it is a Controller class."""
    obj = import_class(name, target, source)
    missing = missing_methods(obj, ("reset", "act"))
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
    entry = builtin(name)
    if entry is not None:
        if entry.needs_arg and not arg:
            raise ConfigError(source, "method", f"{name} needs a checkpoint: {name}=PATH")
        if not entry.needs_arg and arg:
            raise ConfigError(source, "method", f"{name} takes no argument (got {name}={arg})")
    else:
        method_class(name, source)
    return name, arg or None


def trained_name(name: str) -> str:
    """The method whose training run a suite entry of ``name`` needs: the bare learner for
    a shielded learner, ``assign-vdn`` for ``assign-vdn-shield``, else ``name`` itself."""
    entry = builtin(name)
    return entry.trains if entry is not None and entry.trains else name


def check_train_options(name: str, options: dict[str, Any]) -> None:
    """Check the ``train.options`` of a method composed from a learner (bare, shielded or
    assigned) before anything runs; ConfigError names the option at fault."""
    parts = learned_parts(name)
    if parts is None:
        return
    from toolkit.learn.run import check_train_options as check_learner

    check_learner(parts[0], options)


def train_hook(name: str, source: str = "<method>") -> TrainHook | None:
    """The train hook of method ``name``, or None when it cannot be trained by a suite."""
    entry = builtin(name)
    if entry is not None and entry.trainer is not None:
        module_name, _, func = entry.trainer.partition(":")
        return getattr(importlib.import_module(module_name), func)
    hook = getattr(method_class(name, source), "train", None)
    return hook if callable(hook) else None


def make_method(spec: str, source: str = "<method>") -> Controller:
    """Build the controller for ``spec`` (``NAME`` or ``NAME=ARG``)."""
    name, arg = parse_spec(spec, source)
    cls = method_class(name, source)
    args = (arg,) if arg is not None else ()
    if builtin(name) is None:
        try:
            inspect.signature(cls).bind(*args)
        except TypeError:
            given = f"the argument {arg!r}" if args else "no argument"
            raise ConfigError(source, "method", f"{name!r} cannot be built with {given}") from None
        except ValueError:  # no signature to read (a C extension class): just try it
            pass
    try:
        controller = cls(*args)
    except (ReconError, KeyboardInterrupt):
        raise
    except Exception as exc:  # a method whose constructor fails is reported, not traced
        text = " ".join(f"{type(exc).__name__}: {exc}".split())[:200]
        raise ConfigError(source, "method", f"building {name!r} failed: {text}") from None
    _check_kind(name, arg, controller)
    return controller


def _check_kind(name: str, arg: str | None, controller: Controller) -> None:
    """A learned built-in's checkpoint holds the learner its name says (``qmix=`` given a
    VDN checkpoint is refused, naming both)."""
    entry = builtin(name)
    built = getattr(controller, "name", name)
    if entry is None or not entry.needs_arg or built == name:
        return
    cfg = getattr(controller, "cfg", None)
    learner = getattr(cfg, "method", None)
    held = f"a {learner} learner (method {built})" if learner else f"method {built}"
    raise CheckpointError(str(arg), "checkpoint", f"holds {held}, not one for {name}; "
                          f"give a {name} checkpoint or use {built}={arg}")
