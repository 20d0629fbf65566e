"""Typed errors for everything a user can get wrong; the CLI prints them without a traceback."""

from __future__ import annotations


class ReconError(Exception):
    """Base of every error caused by user input (files, flags, checkpoints)."""


class LocatedError(ReconError):
    """An error that names the file, the field path inside it, and the reason."""

    def __init__(self, file: str, field: str, reason: str) -> None:
        self.file = str(file)
        self.field = field
        self.reason = reason
        super().__init__(f"{self.file}: {field}: {reason}")

    def __reduce__(self) -> tuple[type, tuple[str, str, str]]:
        """Pickle by the three parts, so the error crosses process boundaries intact."""
        return (type(self), (self.file, self.field, self.reason))


class ScenarioError(LocatedError):
    """A scenario file that cannot be loaded or describes an impossible world."""


class ConfigError(LocatedError):
    """A bad option in a typed configuration (learner, suite, CLI flag)."""


class CheckpointError(LocatedError):
    """A checkpoint that is missing, corrupted, or belongs to another model."""


class SuiteError(LocatedError):
    """A benchmark suite file that cannot be run."""


class PlanningError(ReconError):
    """A planning problem with no solution (no feasible path, infeasible assignment)."""
