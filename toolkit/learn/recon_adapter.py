"""recon_v0's vector env as a :class:`toolkit.learn.adapters.BatchEnv` (the training path).

Transitions use the env's ``info["next_obs"/"next_state"/"next_alive"]`` (the observation
each copy reached, before the env's automatic reset). The curve's reward terms are the
env's unweighted ``r_<term>`` values summed over UAVs; success (:func:`toolkit.rules.success`,
the notion the metrics score), targets detected and coverage (covered fraction of the grid)
are the env's ``info`` fields. With an ``allocator`` the copies' task flags come from it
(:mod:`toolkit.envs.allocated`); the spec's ``task`` stays the fixed split the allocated
flags start from. With the scenario's ``env.actions: continuous`` the spec's
``action_dim`` is 4 and the learner's actions, (B, N, 4) in [−1, 1], are the env's
``(vx, vy, altitude, yaw rate)`` commands.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from toolkit.learn.adapters import StepResult
from toolkit.learn.spec import EnvSpec

if TYPE_CHECKING:
    from toolkit.allocation import Allocator


def entity_sets(builder: object) -> tuple[tuple[str, int, int, int], ...]:
    """An observation builder's entity sets for :attr:`EnvSpec.entities` (empty for Eq. 22)."""
    sets = getattr(builder, "entities", None)
    if sets is None:
        return ()
    return tuple((name, *layout) for name, layout in sets.entity_layout.items())


#: Where a UAV slot of recon_v0's state holds its alive flag (after the own part's 12 values).
UAV_ALIVE_COLUMN = 12


def recon_state_sets(n_uavs: int, n_targets: int, uav_width: int = 14, target_width: int = 7
                     ) -> tuple[tuple[str, int, int, int, int], ...]:
    """:attr:`EnvSpec.state_sets` of a recon_v0 state with ``n_uavs`` UAV slots (masked by
    their alive flag) and then ``n_targets`` target slots (real where non-zero: a padded
    slot is all zeros, a real one holds the target's scaled position)."""
    return (("uavs", 0, n_uavs, uav_width, UAV_ALIVE_COLUMN),
            ("targets", n_uavs * uav_width, n_targets, target_width, -1))


def builder_state_sets(builder: object) -> tuple[tuple[str, int, int, int, int], ...]:
    """An observation builder's state layout (``state_layout``) as :attr:`EnvSpec.state_sets`."""
    layout = builder.state_layout
    n, m = builder.n_uavs, builder.n_targets
    uavs, targets = layout["uavs"], layout["targets"]
    return recon_state_sets(n, m, (uavs.stop - uavs.start) // n,
                            (targets.stop - targets.start) // m if m else 7)


class ReconAdapter:
    """``num_envs`` recon_v0 copies of one scenario; a finished copy waits (idle) until the
    trainer resets it (``reset`` or ``reset_copies``)."""

    def __init__(self, scenario: str | Path, num_envs: int,
                 allocator: Allocator | None = None) -> None:
        from toolkit.envs.reward import TERMS
        from toolkit.envs.vector import ReconVectorEnv

        self.env = ReconVectorEnv(scenario, num_envs, seed=0, reset_mode="auto",
                                  allocator=allocator)
        self._hold = np.zeros(self.env.num_envs, np.bool_)
        self.num_envs = self.env.num_envs
        self.terms = tuple(TERMS)
        n = self.env.n_agents
        self.spec = EnvSpec(
            n_agents=n, obs_dim=self.env.obs_dim, state_dim=self.env.state_dim,
            n_actions=self.env.n_actions, max_steps=self.env.max_steps,
            reward_terms=tuple(f"r_{t}" for t in self.terms),
            task=tuple(bool(f) for f in self.env.builder.task),
            entities=entity_sets(self.env.builder),
            state_sets=builder_state_sets(self.env.builder),
            action_dim=self.env.n_actions if self.env.continuous else 0,
        )

    def reset(self, seed: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Reset every copy; copy b runs the episode seeded ``seed + b``."""
        obs, state, info = self.env.reset(seed=int(seed))
        return obs, state, info["alive"]

    def reset_copies(
        self, mask: np.ndarray, seeds: list[int]
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Start the copies in ``mask`` anew with ``seeds``; the others fly on."""
        obs, state, info = self.env.reset_copies(mask, [int(s) for s in seeds])
        return obs, state, info["alive"]

    def step(self, actions: np.ndarray) -> StepResult:
        """One decision period in every copy (finished copies stay idle)."""
        _, _, rewards, terminated, truncated, info = self.env.step(actions, restart=self._hold)
        return StepResult(
            obs=info["next_obs"], state=info["next_state"], alive=info["next_alive"],
            rewards=np.asarray(rewards, np.float32), terminated=terminated,
            truncated=truncated,
            terms={f"r_{t}": info[f"r_{t}"].sum(axis=1) for t in self.terms},
            coverage=np.asarray(info["coverage"], np.float64),
            targets_detected=np.asarray(info["n_detected"], np.float64),
            success=np.asarray(info["success"], bool),
        )
