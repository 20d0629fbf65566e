"""A trained policy as a :class:`toolkit.controller.Controller` (decentralised, greedy).

``LearnedPolicy(checkpoint=path)`` loads a ``policy.pt`` or a training ``checkpoint.pt``
(with the task flags the env gave it in training).
At every decision step each UAV's own observation is built from the percept and the
briefed reports with recon_v0's observation builder (paper Eq. 22: own state, teammates'
shared state, task flag, ranges, reports, local coverage window), the very numbers the env
gave in training; the learner's deterministic policy (:meth:`Learner.load_policy`, found
through the learner registry by the checkpoint's ``method``) picks the action from it (and,
as in training, from the UAV's previous action and its own recurrent state), and the action
maps to a velocity-and-altitude command with recon_v0's action table. No UAV sees another
UAV's values, and nothing centralised (a mixer, a critic) runs at execution.

A policy trained with continuous actions (``env.actions: continuous``, a spec with
``action_dim`` 4) sends its ``(vx, vy, altitude, yaw rate)`` values through
:func:`toolkit.envs.actions.continuous_commands`, scaled by the flown scenario's cruise
speed and altitude, ``env.altitude_span`` and ``env.max_yaw_rate``, and turning from each
UAV's estimated heading, exactly as the env maps them; the policy's action form, not the
flown scenario's ``env.actions``, decides which mapping applies.
"""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import torch

from toolkit.errors import CheckpointError
from toolkit.learn.checkpoint import load_checkpoint
from toolkit.learn.config import ENTITY_NETWORKS, LearnerConfig
from toolkit.learn.protocol import ActingPolicy, learner_class
from toolkit.learn.recon_adapter import entity_sets
from toolkit.learn.spec import EnvSpec

if TYPE_CHECKING:
    from toolkit.knowledge import Briefing, Percept
    from toolkit.sim.control import Commands


def shape_difference(builder: object, spec: EnvSpec) -> str:
    """Which shape of the scenario differs from the one a checkpoint was trained on (team
    size, or the single observation part whose size explains the difference), as a clause."""
    from toolkit.envs.observation import TARGET_SIZE

    if builder.n_uavs != spec.n_agents:
        return f": the team size differs ({spec.n_agents} UAVs in training)"
    diff = spec.obs_dim - builder.obs_dim
    found = []
    if builder.n_beams + diff >= 0:
        found.append(f"{builder.n_beams + diff} range beams (here {builder.n_beams})")
    if diff % TARGET_SIZE == 0 and builder.n_targets + diff // TARGET_SIZE >= 1:
        found.append(f"{builder.n_targets + diff // TARGET_SIZE} targets "
                     f"(here {builder.n_targets})")
    side = round((builder.window ** 2 + diff) ** 0.5) if builder.window ** 2 + diff > 0 else 0
    if side >= 1 and side * side == builder.window ** 2 + diff:
        found.append(f"a {side}×{side} coverage window (here {builder.window}×{builder.window})")
    if not found:
        return ""
    return ": it fits a scenario with " + ", or with ".join(found)


def _own_size(obs_dim: int, sets: tuple[tuple[str, int, int, int], ...]) -> int:
    """How many of an entity observation's values are the UAV's own (not in any set)."""
    return obs_dim - sum(rows * width for _, _, rows, width in sets)


def _fitting_rows(spec: EnvSpec, briefing: Briefing) -> dict[str, int]:
    """The entity rows a count-free policy reads a scenario with: its trained rows, raised
    to the scenario's teammates and targets where those are more (obstacles are the nearest
    ones, so their rows stay)."""
    rows = {name: n for name, _, n, _ in spec.entities}
    need = {"teammates": briefing.n_uavs - 1, "targets": briefing.n_targets}
    return {name: max(n, need.get(name, 0)) for name, n in rows.items()}


class LearnedPolicy:
    """Decentralised execution of a trained learner's deterministic policy."""

    def __init__(self, checkpoint: str | Path) -> None:
        self.path = Path(checkpoint)
        data = load_checkpoint(self.path)
        try:
            self.cfg = LearnerConfig.from_saved(json.loads(data["config"]), str(self.path))
            self.spec = EnvSpec.from_dict(json.loads(data["spec"]))
            cls = learner_class(self.cfg.method, str(self.path))
            self.policy: ActingPolicy = cls.load_policy(self.cfg, self.spec, data["agent"])
            self._weights, self._class = data["agent"], cls
        except (ValueError, KeyError, RuntimeError, TypeError) as exc:
            raise CheckpointError(
                str(self.path), "agent", f"cannot rebuild the network: {exc}"
            ) from None
        self.name = self.cfg.method
        self.count_free = (self.cfg.network in ENTITY_NETWORKS and not self.cfg.agent_id_input
                           and bool(self.spec.entities))
        """Whether the policy flies any team size and any world: an entity network over the
        entity observation without agent ids. It reads every scenario in that form, with
        the set rows it was trained with or more where the scenario has more teammates or
        targets (the weights do not depend on the rows, and padded rows change nothing);
        the range beams and coverage window must match."""
        self._fitted_spec = self.spec
        self._builder = None
        self._briefing: Briefing | None = None
        self._hidden = self.policy.initial_hidden(1)
        self._last = self._no_action(self.spec.n_agents)
        self._scale = None

    def _no_action(self, n: int) -> np.ndarray:
        """The "previous action" of a first step, as the collector gives it in training."""
        if self.spec.continuous:
            return np.zeros((1, n, self.spec.action_dim), np.float32)
        return np.full((1, n), -1, np.int64)

    def reset(self, briefing: Briefing, seed: int) -> None:
        """Build the observation builder from the briefing; clear the history.

        The task flags are the ones the policy trained with (stored in its checkpoint);
        a checkpoint without them computes them from the briefing's reports.
        """
        from toolkit.envs.observation import ObservationBuilder

        task = np.array(self.spec.task, dtype=np.bool_) if self.spec.task else None
        if task is not None and len(task) != briefing.n_uavs:
            task = None  # the team-size check below refuses it
        # A count-free policy reads any scenario in its own entity form, whatever the
        # scenario's env.observation says: the rows it was trained with, or as many as the
        # scenario's teammates and targets need.
        rows = _fitting_rows(self.spec, briefing) if self.count_free else None
        builder = ObservationBuilder(briefing, task=task, entity_rows=rows)
        any_team = self.count_free and self._fit_network(builder)
        if not any_team and (builder.obs_dim != self.spec.obs_dim
                             or briefing.n_uavs != self.spec.n_agents):
            raise CheckpointError(
                str(self.path), "spec",
                f"trained for {self.spec.n_agents} UAVs with {self.spec.obs_dim} observation "
                f"values; scenario {briefing.scenario_name!r} has {briefing.n_uavs} UAVs "
                f"with {builder.obs_dim}{self._difference(builder)}",
            )
        self._builder = builder
        self._briefing = briefing
        self._hidden = self.policy.initial_hidden(1)
        self._last = self._no_action(briefing.n_uavs)
        if self.spec.continuous:
            from toolkit.envs.actions import ContinuousScale

            self._scale = ContinuousScale.of(briefing.uavs, briefing.env,
                                             briefing.timing.decision_dt,
                                             briefing.gains.att_kp_yaw)

    def _difference(self, builder: object) -> str:
        """Which shape keeps the checkpoint from reading ``builder``'s observation: for a
        count-free policy (any team) its own parts (range beams, coverage window), else
        :func:`shape_difference`."""
        if not self.count_free:
            return shape_difference(builder, self.spec)
        trained = _own_size(self.spec.obs_dim, self.spec.entities)
        here = _own_size(builder.obs_dim, entity_sets(builder))
        beams = builder.n_beams + trained - here  # if the coverage window is the same
        if trained == here:
            return ""
        if beams >= 1:
            return (f": it reads {beams} range beams (here {builder.n_beams}), or another "
                    f"coverage window than the {builder.window}×{builder.window} here")
        return f": its own parts hold {trained} values, here {here}"

    def _fit_network(self, builder: object) -> bool:
        """Whether the count-free policy reads ``builder``'s observation: the same own parts
        and entity widths as in training (rows may be more). The network is rebuilt for
        those rows with the trained weights when they differ from the last ones."""
        sets = entity_sets(builder)
        trained = self.spec.entities
        if [(n, w) for n, _, _, w in sets] != [(n, w) for n, _, _, w in trained]:
            return False
        if _own_size(builder.obs_dim, sets) != _own_size(self.spec.obs_dim, trained):
            return False
        if sets != self._fitted_spec.entities:
            self._fitted_spec = dataclasses.replace(self.spec, obs_dim=builder.obs_dim,
                                                    entities=sets)
            self.policy = self._class.load_policy(self.cfg, self._fitted_spec, self._weights)
        return True

    @torch.no_grad()
    def greedy_actions(self, obs: np.ndarray, alive: np.ndarray) -> np.ndarray:
        """The policy's actions (N,) from per-UAV observations (N, D), or (N, 4) when
        continuous; lost UAVs hold."""
        from toolkit.envs.actions import HOLD

        chosen, self._hidden = self.policy.act(obs[None].astype(np.float32), self._last,
                                               self._hidden)
        if self.spec.continuous:
            actions = np.where(np.asarray(alive)[:, None], np.asarray(chosen)[0], 0.0)
            actions = actions.astype(np.float32)
        else:
            actions = np.where(alive, np.asarray(chosen)[0], HOLD).astype(np.int64)
        self._last = actions[None].copy()
        return actions

    def act(self, percept: Percept) -> Commands:
        """One velocity-and-altitude command per UAV for the next decision period."""
        from toolkit.envs.actions import action_commands, continuous_commands

        if self._builder is None or self._briefing is None:
            raise RuntimeError("reset() must be called before act()")
        own = self._builder.observe(percept, self._briefing.reports)
        actions = self.greedy_actions(own, np.asarray(percept.alive))
        if self._scale is not None:
            return continuous_commands(actions, np.asarray(percept.euler)[:, 2], self._scale)
        uavs = self._briefing.uavs
        return action_commands(actions, uavs.cruise_speed, uavs.cruise_altitude)
