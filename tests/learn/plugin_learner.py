"""A plug-in learner that lives outside recon, reached as ``plugin_learner:TabularLearner``
(tests/learn is on sys.path): independent tabular learners for one-step matrix games.

Each agent keeps the mean team return of each of its actions (its Q-table) and acts
ε-greedily on it; it implements the Learner protocol (:mod:`toolkit.learn.protocol`)
without any of recon's networks or replay, so a test that trains, resumes and flies it
shows that the trainer, the collector and the registry need nothing else.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import torch

from toolkit.learn.protocol import Acted, Episodes


class TablePolicy:
    """Greedy action of each agent's Q-table (over the available actions)."""

    def __init__(self, q: torch.Tensor) -> None:
        self.q = q

    def initial_hidden(self, batch: int) -> None:
        return None

    def act(self, obs, last_action, hidden, avail=None):
        q = self.q.numpy()[None].repeat(len(obs), axis=0)
        if avail is not None:
            q = np.where(avail, q, -np.inf)
        return q.argmax(axis=-1), hidden

    def state_dict(self) -> dict[str, Any]:
        return {"q": self.q.clone()}


class TabularLearner:
    """Independent ε-greedy bandit learners on the team return (module doc)."""

    replay = None

    def __init__(self, cfg, spec, rng: np.random.Generator, torch_seed: int) -> None:
        self.cfg, self.spec, self.rng = cfg, spec, rng
        self.q = torch.zeros(spec.n_agents, spec.n_actions, dtype=torch.float64)
        self.count = torch.zeros(spec.n_agents, spec.n_actions, dtype=torch.float64)
        self.pending: list[tuple[np.ndarray, float]] = []
        self.updates = 0
        self._epsilon = cfg.epsilon_max

    @classmethod
    def uses_state(cls, cfg) -> bool:
        return False

    @classmethod
    def load_policy(cls, cfg, spec, state: dict[str, Any]) -> TablePolicy:
        return TablePolicy(state["q"])

    def initial_hidden(self, batch: int) -> None:
        return None

    def set_progress(self, env_steps: int, episodes: int) -> None:
        frac = min(1.0, env_steps / max(1, self.cfg.epsilon_anneal_steps))
        self._epsilon = self.cfg.epsilon_max + frac * (self.cfg.epsilon_min - self.cfg.epsilon_max)

    def act(self, obs, last_action, hidden, avail=None) -> Acted:
        greedy, _ = self.policy().act(obs, last_action, hidden, avail)
        explore = self.rng.random(greedy.shape) < self._epsilon
        random = self.rng.integers(0, self.spec.n_actions, size=greedy.shape)
        return Acted(np.where(explore, random, greedy), hidden)

    def observe(self, episodes: Episodes) -> None:
        for k in range(len(episodes.length)):
            self.pending.append((episodes.actions[k, 0].copy(),
                                 float(episodes.reward[k, : episodes.length[k]].sum())))

    def update(self, env_steps: int, stored: bool) -> list[float]:
        if not stored or not self.pending:
            return []
        errors = []
        for actions, ret in self.pending:
            rows = torch.arange(self.spec.n_agents)
            cols = torch.from_numpy(actions)
            self.count[rows, cols] += 1
            err = ret - self.q[rows, cols]
            self.q[rows, cols] += err / self.count[rows, cols]
            errors.append(float((err**2).mean()))
        self.pending = []
        self.updates += 1
        return [float(np.mean(errors))]

    def curve_values(self, env_steps: int, episodes: int) -> dict[str, float]:
        return {"epsilon": self._epsilon, "lr": math.nan}

    def policy(self) -> TablePolicy:
        return TablePolicy(self.q)

    def state_dict(self) -> dict[str, Any]:
        return {"q": self.q.clone(), "count": self.count.clone(), "updates": self.updates}

    def load_state_dict(self, data: dict[str, Any]) -> None:
        self.q, self.count = data["q"].clone(), data["count"].clone()
        self.updates = int(data["updates"])
