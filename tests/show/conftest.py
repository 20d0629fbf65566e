"""Fixtures of the animation tests: the hand-built logs of the evaluation tests."""

from __future__ import annotations

import sys
from collections.abc import Callable
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "eval"))

from handlogs import log_builder  # noqa: E402

from toolkit.sim.log import EpisodeLog  # noqa: E402


@pytest.fixture
def make_log() -> Callable[..., EpisodeLog]:
    """Build a 10 m × 10 m, 1 m-cell episode log from straight paths; override any field."""
    return log_builder()
