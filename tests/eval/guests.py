"""Methods that misbehave, for the harness's guest handling (imported by ``module:Class``
in local and Ray workers; tests/eval is put on their ``PYTHONPATH``)."""

from __future__ import annotations

import os
import signal
import sys

import numpy as np

from toolkit.scripted import ScriptedSweep
from toolkit.sim.commands import Commands

#: The decision step (0-based) at which a misbehaving method does its thing.
AT = 2

#: What each mode does instead of the sweep's command.
MODES = ("raise", "sys_exit", "os_exit", "nan", "inf", "level", "none", "array", "shape")


class Misbehave(ScriptedSweep):
    """The sweep, which at decision :data:`AT` does what its argument (one of :data:`MODES`)
    says, on every seed."""

    def __init__(self, mode: str) -> None:
        super().__init__()
        if mode not in MODES:
            raise ValueError(f"unknown mode {mode!r}")
        self.mode = mode
        self.step = 0

    def reset(self, briefing, seed):  # noqa: D102
        super().reset(briefing, seed)
        self.step = 0

    def act(self, percept):  # noqa: D102
        good = super().act(percept)
        self.step += 1
        if self.step - 1 != AT:
            return good
        n = good.level.shape[0]
        if self.mode == "raise":
            raise RuntimeError("the planner lost its way")
        if self.mode == "sys_exit":
            sys.exit(3)
        if self.mode == "os_exit":
            os._exit(7)
        if self.mode in ("nan", "inf"):
            values = good.values.copy()
            values[0, 0] = np.nan if self.mode == "nan" else np.inf
            return Commands(good.level, values)
        if self.mode == "level":
            return Commands(np.full(n, 17), good.values)
        if self.mode == "none":
            return None
        if self.mode == "array":
            return good.values
        return Commands(good.level[:1], good.values[:1])  # "shape": one UAV's command only


class KilledOnSeed(ScriptedSweep):
    """The sweep, whose process kills itself (SIGKILL) at its first decision on one seed."""

    def __init__(self, seed: str) -> None:
        super().__init__()
        self.bad = int(seed)
        self.seed = -1

    def reset(self, briefing, seed):  # noqa: D102
        super().reset(briefing, seed)
        self.seed = seed

    def act(self, percept):  # noqa: D102
        if self.seed == self.bad:
            os.kill(os.getpid(), signal.SIGKILL)
        return super().act(percept)


class RaisesAtReset(ScriptedSweep):
    """The sweep, whose reset raises."""

    def reset(self, briefing, seed):  # noqa: D102
        raise KeyError("briefing")


#: The reason each mode's row carries (a fragment of it).
REASONS = {
    "raise": "act raised RuntimeError: the planner lost its way",
    "sys_exit": "act called sys.exit(3)",
    "os_exit": "act called os._exit(7)",
    "nan": "act returned unusable commands: commands: non-finite value",
    "inf": "act returned unusable commands: commands: non-finite value",
    "level": "act returned unusable commands: commands: level outside 0..5",
    "none": "act returned NoneType, not Commands",
    "array": "act returned ndarray, not Commands",
    "shape": "act returned unusable commands: commands: level shape (1,), expected (2,)",
}
