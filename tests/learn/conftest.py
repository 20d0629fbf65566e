"""Shared fixtures for the learner tests."""

from __future__ import annotations

from pathlib import Path

import pytest
from learn_helpers import TINY


@pytest.fixture(scope="session")
def tiny_scenario() -> Path:
    """The fast-test scenario file."""
    if not TINY.is_file():
        pytest.skip("scenarios/tiny.yaml missing")
    return TINY
