"""Fixtures of the evaluation tests."""

from __future__ import annotations

from collections.abc import Callable

import pytest
from handlogs import log_builder

from toolkit.sim.log import EpisodeLog


@pytest.fixture
def make_log() -> Callable[..., EpisodeLog]:
    """Build a 10 m × 10 m, 1 m-cell episode log from straight paths; override any field."""
    return log_builder()
