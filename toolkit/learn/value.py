"""VDN, QMIX and IDQN behind the Learner protocol (:mod:`toolkit.learn.protocol`).

:class:`ValueLearner` puts ε-greedy acting, the episode replay and the learning schedule of
paper Table 1 around :class:`toolkit.learn.learner.ValueDecompositionLearner` (the
networks and the TD update):

* ε = max(ε_min, ε_max − ε_decay·steps) and the per-episode lr decay are functions of the
  run's counters (:mod:`toolkit.learn.schedule`);
* one learning phase of ``updates_per_train`` gradient steps every ``train_every``
  environment steps once ``learning_starts`` steps exist, or, with ``learn_after_store``,
  one phase each time finished episodes enter the replay once it holds a minibatch;
* the replay's random draws and the exploration draws come from the one Generator the
  trainer gives it and saves in every checkpoint.

:class:`GreedyValuePolicy` is what is flown: the greedy action of the shared agent network
(over the available actions where the env masks some).
"""

from __future__ import annotations

from typing import Any

import numpy as np
import torch

from toolkit.errors import ConfigError
from toolkit.learn.buffer import EpisodeReplay
from toolkit.learn.config import ON_POLICY_OPTIONS, LearnerConfig
from toolkit.learn.learner import ValueDecompositionLearner, build_agent
from toolkit.learn.networks import AgentNetwork, with_weights
from toolkit.learn.protocol import Acted, Episodes
from toolkit.learn.schedule import epsilon_at, lr_at
from toolkit.learn.spec import EnvSpec


class GreedyValuePolicy:
    """The greedy action of an agent network: argmax_a Q_i(h_i, a) per agent, over the
    available actions when a mask is given (an agent with none picks 0)."""

    def __init__(self, agent: AgentNetwork, numpy_acting: bool = False) -> None:
        self.agent = agent
        self.numpy_acting = numpy_acting and not agent.recurrent
        """Q-values in numpy (``LearnerConfig.numpy_acting``), as the learner acts."""

    def initial_hidden(self, batch: int) -> torch.Tensor:
        """Zero recurrent state for ``batch`` episode copies."""
        return self.agent.initial_hidden(batch)

    @torch.no_grad()
    def q_values(self, obs: np.ndarray, last_action: np.ndarray,
                 hidden: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor | None]:
        """Q-values (B, N, A) and the next hidden state (None for an MLP)."""
        if self.numpy_acting:
            return torch.from_numpy(self.agent.numpy_q(
                np.asarray(obs, np.float32), np.asarray(last_action, np.int64))), None
        return self.agent(torch.from_numpy(np.asarray(obs, np.float32)),
                          torch.from_numpy(np.asarray(last_action, np.int64)), hidden)

    def act(self, obs: np.ndarray, last_action: np.ndarray, hidden: torch.Tensor,
            avail: np.ndarray | None = None) -> tuple[np.ndarray, torch.Tensor]:
        """Greedy actions (B, N) and the next hidden state."""
        if self.numpy_acting and avail is None:  # argmax keeps the first maximum, as torch's
            return self.agent.numpy_q(np.asarray(obs, np.float32),
                                      np.asarray(last_action, np.int64)).argmax(axis=-1), hidden
        q, h_next = self.q_values(obs, last_action, hidden)
        if avail is not None:
            q = q.masked_fill(~torch.from_numpy(np.asarray(avail, np.bool_)), -torch.inf)
        return q.argmax(dim=-1).numpy(), (h_next if h_next is not None else hidden)

    def state_dict(self) -> dict[str, Any]:
        """The agent network's weights (a ``policy.pt``'s ``agent``)."""
        return self.agent.state_dict()


class ValueLearner:
    """VDN / QMIX / IDQN (``cfg.method``): ε-greedy acting, an episode replay, learning
    phases on the Table 1 schedule."""

    ignores = ON_POLICY_OPTIONS
    """Options of the config this learner never reads."""
    continuous_actions = False
    """It picks one of finitely many actions: an env with continuous ones is refused."""

    def __init__(self, cfg: LearnerConfig, spec: EnvSpec, rng: np.random.Generator,
                 torch_seed: int) -> None:
        if spec.continuous:
            raise ConfigError("method", "method", f"{cfg.method} picks one of finitely many "
                              "actions; this env's actions are continuous (try mappo or ippo)")
        self.cfg = cfg
        self.spec = spec
        self.rng = rng
        self.core = ValueDecompositionLearner(cfg, spec, torch_seed)
        """The networks and the TD update."""
        # VDN and IDQN never read the global state: their replay keeps none
        self.replay: EpisodeReplay | None = EpisodeReplay(
            cfg.capacity_episodes, spec.max_steps, spec.n_agents, spec.obs_dim,
            spec.state_dim if self.uses_state(cfg) else 0, rng,
            n_actions=spec.n_actions if spec.masked else None,
        )
        self.next_train = cfg.train_every
        """Environment-step count at which the next learning phase is due."""
        self._epsilon = cfg.epsilon_max
        self._lr_episodes = -1

    @classmethod
    def uses_state(cls, cfg: LearnerConfig) -> bool:
        """QMIX's mixer reads the global state; VDN and IDQN do not."""
        return cfg.method == "qmix"

    @classmethod
    def load_policy(cls, cfg: LearnerConfig, spec: EnvSpec,
                    state: dict[str, Any]) -> GreedyValuePolicy:
        """The greedy policy of saved agent weights (torch acting, one step at a time)."""
        return GreedyValuePolicy(with_weights(build_agent(cfg, spec), state))

    @property
    def updates(self) -> int:
        """Gradient steps taken so far."""
        return self.core.updates

    @property
    def agent(self) -> AgentNetwork:
        """The online agent network."""
        return self.core.agent

    def initial_hidden(self, batch: int) -> torch.Tensor:
        """Zero recurrent state for ``batch`` episode copies."""
        return self.core.initial_hidden(batch)

    def set_progress(self, env_steps: int, episodes: int) -> None:
        """ε from the environment steps; the learning rate from the finished episodes."""
        self._epsilon = epsilon_at(self.cfg, env_steps)
        if episodes != self._lr_episodes:
            self._lr_episodes = episodes
            self.core.set_lr(lr_at(self.cfg, episodes))

    def act(self, obs: np.ndarray, last_action: np.ndarray, hidden: torch.Tensor,
            avail: np.ndarray | None = None) -> Acted:
        """ε-greedy actions at the ε of the last :meth:`set_progress`."""
        actions, hidden = self.core.act(obs, last_action, hidden, self._epsilon, self.rng,
                                        avail)
        return Acted(actions, hidden)

    def observe(self, episodes: Episodes) -> None:
        """Store finished episodes in the replay."""
        assert self.replay is not None
        self.replay.add(episodes.obs, episodes.state, episodes.alive, episodes.actions,
                        episodes.reward, episodes.terminated, episodes.length, episodes.avail)

    def update(self, env_steps: int, stored: bool) -> list[float]:
        """The learning phases due: on the ``train_every`` schedule after a step, or (with
        ``learn_after_store``) one after the replay took episodes."""
        cfg, replay = self.cfg, self.replay
        assert replay is not None
        if cfg.learn_after_store:
            if not stored or replay.size < cfg.batch_episodes or env_steps < cfg.learning_starts:
                return []
            return self._learning_phase()
        losses: list[float] = []
        if stored:
            return losses
        while env_steps >= self.next_train:
            self.next_train += cfg.train_every
            if replay.size == 0 or env_steps < cfg.learning_starts:
                continue
            losses.extend(self._learning_phase())
        return losses

    def _learning_phase(self) -> list[float]:
        """``updates_per_train`` gradient steps on fresh minibatches."""
        cfg, replay = self.cfg, self.replay
        assert replay is not None
        whole = self.core.agent.recurrent or cfg.episode_batch > 0
        losses = []
        for _ in range(cfg.updates_per_train):
            if whole:
                batch = replay.sample_episodes(cfg.batch_episodes)
            else:
                batch = replay.sample_transitions(cfg.batch_size)
            losses.append(self.core.update(batch))
        return losses

    def curve_values(self, env_steps: int, episodes: int) -> dict[str, float]:
        """ε now and the learning rate in force."""
        return {"epsilon": epsilon_at(self.cfg, env_steps), "lr": lr_at(self.cfg, episodes)}

    def policy(self) -> GreedyValuePolicy:
        """The greedy policy of the online network, acting as training acts."""
        return GreedyValuePolicy(self.core.agent, self.cfg.numpy_acting)

    def state_dict(self) -> dict[str, Any]:
        """Networks, optimiser and counters (the replay is saved by the trainer)."""
        return {**self.core.state_dict(), "next_train": self.next_train}

    def load_state_dict(self, data: dict[str, Any]) -> None:
        """Restore from :meth:`state_dict`."""
        self.core.load_state_dict(data)
        self.next_train = int(data["next_train"])
