"""What a run was made with: Python, platform and package versions (``versions.json``)."""

from __future__ import annotations

import functools
import platform
from importlib import metadata

#: Software whose versions are recorded (distribution names; ``recon-uav`` is this package).
VERSIONED = (
    "recon-uav", "numpy", "numba", "torch", "ompl", "casadi", "cvxpy", "python-fcl", "ray",
)


def versions() -> dict[str, str]:
    """Python, platform and package versions (``"absent"`` where not installed)."""
    return dict(_versions())


@functools.cache
def _versions() -> dict[str, str]:
    out = {"python": platform.python_version(), "platform": platform.platform()}
    for dist in VERSIONED:
        try:
            out[dist] = metadata.version(dist)
        except metadata.PackageNotFoundError:
            out[dist] = "absent"
    return out
