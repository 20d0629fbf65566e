"""Gymnasium ids of recon's single-agent views: ``gymnasium.make("recon/Team-v0")``.

``recon/Team-v0`` is :class:`toolkit.envs.gym_wrappers.TeamGymEnv` and
``recon/SingleUAV-v0`` :class:`~toolkit.envs.gym_wrappers.SingleUAVGymEnv`; keyword
arguments of ``gymnasium.make`` go to their constructors (``scenario="tiny"``, ``uav=1``).
Importing :mod:`toolkit.envs` registers them (Gymnasium 1.x loads no plugins by itself), and
``gymnasium.make("toolkit.envs:recon/Team-v0")`` imports it first. The episode limit is the
scenario's own (the envs truncate), so no ``TimeLimit`` wrapper is added.
"""

from __future__ import annotations

import gymnasium

__all__ = ["ENV_IDS", "register_envs"]

ENV_IDS = {
    "recon/Team-v0": "toolkit.envs.gym_wrappers:TeamGymEnv",
    "recon/SingleUAV-v0": "toolkit.envs.gym_wrappers:SingleUAVGymEnv",
}
"""Gymnasium id -> entry point."""


def register_envs() -> None:
    """Register :data:`ENV_IDS` with Gymnasium (again: no effect)."""
    for env_id, entry_point in ENV_IDS.items():
        if env_id not in gymnasium.registry:
            gymnasium.register(id=env_id, entry_point=entry_point, disable_env_checker=False)
