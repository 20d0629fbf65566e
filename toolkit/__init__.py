"""recon: multi-UAV cooperative reconnaissance toolkit (shared world, learners, harness)."""

__version__ = "0.1.0"
