"""The value-decomposition learner: one shared agent network, a mixer, target networks.

``vdn``: Q_tot = Σ_i Q_i, target y = r_team + γ·Σ_i max_a Q_i'(h_i', a) (paper Eqs. 17-19).
``qmix``: Q_tot = f_s(Q_1 … Q_N) monotonic, the same target through the target mixer.
``idqn``: no mixer; every agent regresses its own Q_i on y_i = r_team + γ·max_a Q_i'.
Dead agents (``alive`` False) contribute nothing to Q_tot and get no IDQN loss.
"""

from __future__ import annotations

import copy

import numpy as np
import torch
from torch import nn

from toolkit.learn.buffer import Batch
from toolkit.learn.config import ENTITY_NETWORKS, LearnerConfig
from toolkit.learn.entity_network import EntityAgentNetwork
from toolkit.learn.mixers import make_mixer
from toolkit.learn.networks import AgentNetwork
from toolkit.learn.normalise import RunningMeanStd
from toolkit.learn.spec import EnvSpec


def build_agent(cfg: LearnerConfig, spec: EnvSpec) -> AgentNetwork | EntityAgentNetwork:
    """The agent network the config describes for this environment."""
    if cfg.network in ENTITY_NETWORKS:
        return EntityAgentNetwork(spec.obs_dim, spec.n_agents, spec.n_actions, cfg.hidden,
                                  spec.entities, agent_id_input=cfg.agent_id_input,
                                  last_action_input=cfg.last_action_input,
                                  pool="attention" if cfg.network == "entities" else "deepsets")
    return AgentNetwork(
        spec.obs_dim, spec.n_agents, spec.n_actions, cfg.hidden, cfg.network,
        cfg.agent_id_input, cfg.last_action_input,
    )


class ValueDecompositionLearner:
    """Networks, optimiser and the TD update of VDN / QMIX / IDQN."""

    def __init__(self, cfg: LearnerConfig, spec: EnvSpec, seed: int) -> None:
        self.cfg = cfg
        self.spec = spec
        with torch.random.fork_rng(devices=[]):
            torch.manual_seed(seed)
            self.agent = build_agent(cfg, spec)
            self.mixer = make_mixer(
                cfg.method, spec.n_agents, spec.state_dim, cfg.mixer_embed, cfg.hypernet_hidden,
                cfg.mixer_state, spec.state_sets,
            )
        self.target_agent = copy.deepcopy(self.agent)
        self.target_mixer = copy.deepcopy(self.mixer)
        for p in self._target_params():
            p.requires_grad_(False)
        params = self._online_params()
        self._clipped = params  # the same tensors for the whole run: listed once
        if cfg.optimizer == "adam":
            self.optimizer: torch.optim.Optimizer = torch.optim.Adam(params, lr=cfg.lr)
        else:
            self.optimizer = torch.optim.RMSprop(params, lr=cfg.lr, alpha=0.99, eps=1e-5)
        self.updates = 0
        self.reward_stats = RunningMeanStd() if cfg.standardise_rewards else None

    def _online_params(self) -> list[nn.Parameter]:
        mix = list(self.mixer.parameters()) if self.mixer is not None else []
        return list(self.agent.parameters()) + mix

    def _target_params(self) -> list[nn.Parameter]:
        mix = list(self.target_mixer.parameters()) if self.target_mixer is not None else []
        return list(self.target_agent.parameters()) + mix

    # ----------------------------------------------------------------- acting
    def initial_hidden(self, batch: int) -> torch.Tensor:
        """Zero recurrent state for ``batch`` episode copies."""
        return self.agent.initial_hidden(batch)

    def act(
        self,
        obs: np.ndarray,
        last_action: np.ndarray,
        hidden: torch.Tensor,
        epsilon: float,
        rng: np.random.Generator,
        avail: np.ndarray | None = None,
    ) -> tuple[np.ndarray, torch.Tensor]:
        """ε-greedy actions (B, N) from observations (B, N, D); returns the next hidden state.

        ``avail`` (B, N, A) bool, when given, restricts both the greedy and the random
        choice to the available actions (an agent with none picks 0). The random draws do
        not depend on the Q-values, so the Generator advances the same way whatever the
        network says.
        """
        if avail is None and self.cfg.numpy_acting and not self.agent.recurrent:
            # numpy from end to end (argmax keeps the first maximum, as torch's does)
            greedy = self.agent.numpy_q(np.asarray(obs, np.float32),
                                        np.asarray(last_action, np.int64)).argmax(axis=-1)
            explore = rng.random(greedy.shape) < epsilon
            random_actions = rng.integers(0, self.spec.n_actions, size=greedy.shape)
            return np.where(explore, random_actions, greedy).astype(np.int64), hidden
        return self._act_torch(obs, last_action, hidden, epsilon, rng, avail)

    @torch.inference_mode()
    def _act_torch(
        self, obs: np.ndarray, last_action: np.ndarray, hidden: torch.Tensor, epsilon: float,
        rng: np.random.Generator, avail: np.ndarray | None,
    ) -> tuple[np.ndarray, torch.Tensor]:
        """:meth:`act` through torch (a GRU, masks, or ``numpy_acting`` off)."""
        if self.cfg.numpy_acting and not self.agent.recurrent:
            q, h_next = torch.from_numpy(self.agent.numpy_q(
                np.asarray(obs, np.float32), np.asarray(last_action, np.int64))), None
        else:
            q, h_next = self.agent(
                torch.from_numpy(np.asarray(obs, np.float32)),
                torch.from_numpy(np.asarray(last_action, np.int64)),
                hidden,
            )
        if avail is None:
            greedy = q.argmax(dim=-1).numpy()
            explore = rng.random(greedy.shape) < epsilon
            random_actions = rng.integers(0, self.spec.n_actions, size=greedy.shape)
        else:
            av = torch.from_numpy(np.asarray(avail, np.bool_))
            greedy = q.masked_fill(~av, -torch.inf).argmax(dim=-1).numpy()
            explore = rng.random(greedy.shape) < epsilon
            # the k-th available action, k uniform over the available count
            counts = avail.sum(axis=-1)
            k = np.floor(rng.random(greedy.shape) * counts).astype(np.int64)
            random_actions = (np.cumsum(avail, axis=-1) > k[..., None]).argmax(axis=-1)
            random_actions[counts == 0] = 0
        actions = np.where(explore, random_actions, greedy).astype(np.int64)
        return actions, (h_next if h_next is not None else hidden)

    # ----------------------------------------------------------------- learning
    def set_lr(self, lr: float) -> None:
        """Set the optimiser's learning rate."""
        for group in self.optimizer.param_groups:
            group["lr"] = lr

    def _q_values(self, batch: Batch) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """Q (B, T, N, A) of the online network at the taken steps (with gradients), and of
        the online and the target network at the next steps (without).

        Each network runs only where its values are used: for single transitions (T = 1)
        the online network's gradient pass covers step t alone and the next step runs in
        inference mode; over whole MLP episodes one online pass covers steps 0 … T (each
        next step is the following taken step); a GRU runs both networks over the whole
        sequence, its hidden state needing every step."""
        t_len = batch.actions.shape[1]
        obs, last = batch.obs, batch.last_action
        if self.agent.recurrent:
            q_all = self.agent.sequence(obs, last)
            with torch.inference_mode():
                q_target = self.target_agent.sequence(obs, last)[:, 1:]
            return q_all[:, :t_len], q_all[:, 1:].detach(), q_target
        if t_len == 1:
            q_taken = self.agent.sequence(obs[:, :1], last[:, :1])
            with torch.inference_mode():
                q_online = self.agent.sequence(obs[:, 1:], last[:, 1:])
                q_target = self.target_agent.sequence(obs[:, 1:], last[:, 1:])
            return q_taken, q_online, q_target
        q_all = self.agent.sequence(obs, last)
        with torch.inference_mode():
            q_target = self.target_agent.sequence(obs[:, 1:], last[:, 1:])
        return q_all[:, :t_len], q_all[:, 1:].detach(), q_target

    def td_loss(self, batch: Batch) -> torch.Tensor:
        """Masked mean TD loss over a (B, T) batch (T = 1 for single transitions)."""
        cfg = self.cfg
        t_len = batch.actions.shape[1]
        alive = batch.alive.to(torch.float32)
        q_taken, q_next_online, q_next_target = self._q_values(batch)
        chosen = q_taken.gather(-1, batch.actions.unsqueeze(-1)).squeeze(-1)
        with torch.inference_mode():
            if batch.avail is not None:  # max over the available next actions only
                av = batch.avail[:, 1:]
                av = av | ~av.any(dim=-1, keepdim=True)  # none available: agent gone, masked
                q_next_target = q_next_target.masked_fill(~av, -torch.inf)
                q_next_online = q_next_online.masked_fill(~av, -torch.inf)
            if cfg.double_q:
                best = q_next_online.argmax(dim=-1, keepdim=True)
                next_v = q_next_target.gather(-1, best).squeeze(-1)
            else:
                next_v = q_next_target.max(dim=-1).values
            next_v = next_v * alive[:, 1:]
        next_v = next_v.clone()  # an ordinary tensor again, for the mixer and the loss
        chosen = chosen * alive[:, :t_len]
        not_done = 1.0 - batch.terminated.to(torch.float32)
        mask = batch.mask.to(torch.float32)
        reward = batch.reward
        if self.reward_stats is not None:
            self.reward_stats.update(reward[batch.mask])
            reward = self.reward_stats.standardise(reward) * mask
        if self.mixer is not None:
            q_tot = self.mixer(chosen, batch.state[:, :t_len])
            with torch.inference_mode():
                next_tot = self.target_mixer(next_v, batch.state[:, 1:])
            target = reward + cfg.gamma * not_done * next_tot.clone()
            err = q_tot - target
            weight = mask
        else:
            target = reward.unsqueeze(-1) + cfg.gamma * not_done.unsqueeze(-1) * next_v
            err = chosen - target
            weight = mask.unsqueeze(-1) * alive[:, :t_len]
        if cfg.loss == "huber":
            per = nn.functional.huber_loss(err, torch.zeros_like(err), reduction="none")
        else:
            per = err.pow(2)
        return (per * weight).sum() / weight.sum().clamp(min=1.0)

    def update(self, batch: Batch) -> float:
        """One gradient step on ``batch`` then the target update (soft after every step, or
        hard every ``target_update_every`` steps); returns the loss."""
        loss = self.td_loss(batch)
        self.optimizer.zero_grad(set_to_none=True)
        loss.backward()
        nn.utils.clip_grad_norm_(self._clipped, self.cfg.grad_clip)
        self.optimizer.step()
        self.updates += 1
        every = self.cfg.target_update_every
        if every <= 0:
            self.soft_update()
        elif self.updates % every == 0:
            self.hard_update()
        return float(loss.detach())

    @torch.no_grad()
    def hard_update(self) -> None:
        """θ' ← θ."""
        for p_t, p in zip(self._target_params(), self._online_params(), strict=True):
            p_t.copy_(p)

    @torch.no_grad()
    def soft_update(self) -> None:
        """θ' ← τ·θ + (1 − τ)·θ' (paper Eq. 21)."""
        tau = self.cfg.tau
        for p_t, p in zip(self._target_params(), self._online_params(), strict=True):
            p_t.mul_(1.0 - tau).add_(p, alpha=tau)

    # ----------------------------------------------------------------- persistence
    def state_dict(self) -> dict[str, object]:
        """Every tensor the learner needs to continue (plain nested dicts)."""
        out: dict[str, object] = {
            "agent": self.agent.state_dict(),
            "target_agent": self.target_agent.state_dict(),
            "optimizer": self.optimizer.state_dict(),
            "updates": self.updates,
        }
        if self.mixer is not None:
            out["mixer"] = self.mixer.state_dict()
            out["target_mixer"] = self.target_mixer.state_dict()
        if self.reward_stats is not None:
            out["reward_stats"] = self.reward_stats.state_dict()
        return out

    def load_state_dict(self, data: dict[str, object]) -> None:
        """Restore from :meth:`state_dict` (raises on missing keys or shape mismatch)."""
        self.agent.load_state_dict(data["agent"])
        self.target_agent.load_state_dict(data["target_agent"])
        if self.mixer is not None:
            self.mixer.load_state_dict(data["mixer"])
            self.target_mixer.load_state_dict(data["target_mixer"])
        self.optimizer.load_state_dict(data["optimizer"])
        self.updates = int(data["updates"])
        if self.reward_stats is not None:
            self.reward_stats.load_state_dict(data["reward_stats"])
