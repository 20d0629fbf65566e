"""MAPPO and IPPO behind the Learner protocol (Yu et al. 2022; de Witt et al. 2020).

One actor shared by every agent (parameter sharing: the agent id one-hot is an input, and
optionally the previous action; ``network: gru`` makes it recurrent) gives each agent's
action logits from its own observation history; unavailable actions get probability 0 in
acting and in the update. One critic, shared the same way, gives each agent's value:

* ``mappo``: on the env's global state (``critic: state``), or on the state and the
  agent's own observation (``state_obs``, the agent-specific variant);
* ``ippo``: on the agent's own observation (``critic: obs``).

Training collects ``rollout_episodes`` whole episodes with the current policy (sampled
actions, their log-probabilities kept by the collector), then runs ``ppo_epochs`` passes of
``ppo_minibatches`` minibatches of whole episodes: the clipped surrogate, the clipped value
loss on GAE(λ) targets (standardised by running moments with ``value_norm``), minus an
entropy bonus, one Adam step per minibatch with gradient-norm clipping
(:mod:`toolkit.learn.onpolicy.ppo_math`). ``advantage: nstep`` is EPyMARL's estimator
instead: the critic regresses on ``q_nstep``-step returns bootstrapped from a target critic
(soft-updated by ``tau`` after every update, or copied every ``target_update_every``
updates), and the advantage is that return minus the current critic's value at every
gradient step. ``standardise_rewards`` standardises the team reward by the running moments
of every reward of the updates so far; ``critic_network`` gives the critic another network
kind than the actor's (EPyMARL's critics are feed-forward). The team reward is every
agent's reward; a lost agent's steps count in no loss, and with ``death_mask`` its critic
input is zeros but its id. Sampling draws from the trainer's one Generator, so a run is a
pure function of its seed and a resumed run repeats the uninterrupted one.

Continuous actions (an env whose spec has ``action_dim`` K > 0): the actor gives the mean of
a diagonal Gaussian over the K values, with a learned state-independent log standard
deviation (starting at 0); training samples from it and the env clips to [−1, 1] (the
clipped-Gaussian variant: the log-probability is of the unclipped sample); the
deterministic policy is the clipped mean. The previous action is then no actor input.
"""

from __future__ import annotations

import copy
import math
from typing import Any

import numpy as np
import torch
from torch import nn

from toolkit.errors import ConfigError
from toolkit.learn.config import ENTITY_NETWORKS, VALUE_OPTIONS, LearnerConfig
from toolkit.learn.entity_network import EntityAgentNetwork
from toolkit.learn.networks import AgentNetwork, with_weights
from toolkit.learn.normalise import RunningMeanStd
from toolkit.learn.onpolicy.ppo_math import (
    ValueNormaliser,
    clipped_surrogate,
    clipped_value_loss,
    gae,
    masked_mean,
    nstep_returns,
)
from toolkit.learn.protocol import Acted, Episodes
from toolkit.learn.schedule import lr_at
from toolkit.learn.set_state import SetStateCritic
from toolkit.learn.spec import EnvSpec

#: The fields of :class:`~toolkit.learn.protocol.Episodes` kept between updates.
_FIELDS = ("obs", "state", "alive", "actions", "reward", "terminated", "length", "avail")


def critic_input(cfg: LearnerConfig) -> str:
    """The critic's input (``state``, ``state_obs`` or ``obs``) for ``cfg``."""
    if cfg.critic != "auto":
        return cfg.critic
    return "obs" if cfg.method == "ippo" else "state"


def _entity_network(cfg: LearnerConfig, spec: EnvSpec, n_out: int,
                    last_action_input: bool) -> EntityAgentNetwork:
    """An entity network (``network: entities`` / ``deepsets``) over the observation."""
    return EntityAgentNetwork(spec.obs_dim, spec.n_agents, n_out, cfg.hidden, spec.entities,
                              agent_id_input=cfg.agent_id_input,
                              last_action_input=last_action_input,
                              pool="attention" if cfg.network == "entities" else "deepsets")


def build_actor(cfg: LearnerConfig, spec: EnvSpec) -> AgentNetwork | EntityAgentNetwork:
    """The shared actor: logits over the actions (discrete) or the Gaussian's mean
    (continuous) from each agent's own inputs."""
    if cfg.network in ENTITY_NETWORKS:
        if spec.continuous:
            return _entity_network(cfg, spec, spec.action_dim, last_action_input=False)
        return _entity_network(cfg, spec, spec.n_actions, cfg.last_action_input)
    if spec.continuous:
        return AgentNetwork(spec.obs_dim, spec.n_agents, spec.action_dim, cfg.hidden,
                            cfg.network, cfg.agent_id_input, last_action_input=False)
    return AgentNetwork(spec.obs_dim, spec.n_agents, spec.n_actions, cfg.hidden, cfg.network,
                        cfg.agent_id_input, cfg.last_action_input)


def _actor_last(last_action: np.ndarray | torch.Tensor, continuous: bool) -> torch.Tensor:
    """The actor's previous-action input: the actions (discrete), or −1 placeholders
    (continuous, where the actor does not read it)."""
    last = torch.as_tensor(np.asarray(last_action))
    if continuous:
        return torch.full(last.shape[:-1], -1, dtype=torch.int64)
    return last.to(torch.int64)


def gaussian_logp(mean: torch.Tensor, log_std: torch.Tensor,
                  actions: torch.Tensor) -> torch.Tensor:
    """Σ_k log N(a_k; μ_k, σ_k²) over the last axis."""
    var = torch.exp(2.0 * log_std)
    per = -0.5 * ((actions - mean).pow(2) / var + 2.0 * log_std + math.log(2.0 * math.pi))
    return per.sum(-1)


def _masked_logits(logits: torch.Tensor, avail: torch.Tensor | None) -> torch.Tensor:
    """Unavailable actions at −inf (an agent with none keeps its logits: it is gone)."""
    if avail is None:
        return logits
    av = avail | ~avail.any(dim=-1, keepdim=True)
    return logits.masked_fill(~av, -torch.inf)


def build_critic(cfg: LearnerConfig, spec: EnvSpec, view: str
                 ) -> AgentNetwork | EntityAgentNetwork | SetStateCritic:
    """The shared critic for the input ``view``. With an entity network it reads the
    observation's sets (``obs``) or the state's (``state``, where the env names its state
    layout; else an MLP on the flat state), so that no weight depends on the team size.
    ``critic_network`` other than ``actor``: that kind of :class:`AgentNetwork` on the flat
    input, whatever the actor is."""
    width = {"state": spec.state_dim, "state_obs": spec.state_dim + spec.obs_dim,
             "obs": spec.obs_dim}[view]
    if cfg.critic_network != "actor":
        return AgentNetwork(width, spec.n_agents, 1, cfg.hidden, cfg.critic_network,
                            agent_id_input=True, last_action_input=False)
    if cfg.network not in ENTITY_NETWORKS:
        return AgentNetwork(width, spec.n_agents, 1, cfg.hidden, cfg.network,
                            agent_id_input=True, last_action_input=False)
    if view == "obs":
        return _entity_network(cfg, spec, 1, last_action_input=False)
    if view == "state_obs":
        raise ConfigError("learner", "critic", f"'state_obs' has no critic for network "
                          f"{cfg.network!r}: use 'state' or 'obs'")
    if spec.state_sets:
        return SetStateCritic(spec.state_sets, spec.state_dim, spec.n_agents, cfg.hidden)
    return AgentNetwork(width, spec.n_agents, 1, cfg.hidden, "mlp", agent_id_input=True,
                        last_action_input=False)


class ActorPolicy:
    """The actor's most probable available action per agent (deterministic), or, with a
    Generator, a sampled one."""

    def __init__(self, actor: AgentNetwork, rng: np.random.Generator | None = None,
                 continuous: bool = False) -> None:
        self.actor = actor
        self.rng = rng
        self.continuous = continuous

    def initial_hidden(self, batch: int) -> torch.Tensor:
        """Zero recurrent state for ``batch`` episode copies."""
        return self.actor.initial_hidden(batch)

    @torch.no_grad()
    def distribution(self, obs: np.ndarray, last_action: np.ndarray, hidden: torch.Tensor,
                     avail: np.ndarray | None) -> tuple[torch.Tensor, torch.Tensor]:
        """Masked log-probabilities (B, N, A), or the Gaussian's mean (B, N, K) when
        continuous, and the next hidden state."""
        logits, h_next = self.actor(torch.from_numpy(np.asarray(obs, np.float32)),
                                    _actor_last(last_action, self.continuous), hidden)
        if self.continuous:
            return logits, (h_next if h_next is not None else hidden)
        av = torch.from_numpy(np.asarray(avail, np.bool_)) if avail is not None else None
        logp = torch.log_softmax(_masked_logits(logits, av), dim=-1)
        return logp, (h_next if h_next is not None else hidden)

    def act(self, obs: np.ndarray, last_action: np.ndarray, hidden: torch.Tensor,
            avail: np.ndarray | None = None) -> tuple[np.ndarray, torch.Tensor]:
        """Actions (B, N) and the next hidden state."""
        logp, hidden = self.distribution(obs, last_action, hidden, avail)
        if self.continuous:
            return logp.clamp(-1.0, 1.0).numpy(), hidden
        if self.rng is None:
            return logp.argmax(dim=-1).numpy(), hidden
        return sample(logp, self.rng), hidden

    def state_dict(self) -> dict[str, Any]:
        """The actor's weights (a ``policy.pt``'s ``agent``)."""
        return self.actor.state_dict()


def _standardised(adv: torch.Tensor, weight: torch.Tensor) -> torch.Tensor:
    """Advantages standardised over the weighted (real, alive) steps."""
    mean = masked_mean(adv, weight)
    std = masked_mean((adv - mean).pow(2), weight).sqrt()
    return (adv - mean) / (std + 1e-8)


def sample(logp: torch.Tensor, rng: np.random.Generator) -> np.ndarray:
    """One action per (copy, agent) drawn from ``exp(logp)`` by inverting the CDF with one
    uniform draw each; an action of probability 0 is never drawn."""
    probs = logp.exp().to(torch.float64).numpy()
    cdf = np.cumsum(probs, axis=-1)
    u = rng.random(probs.shape[:-1]) * cdf[..., -1]
    pick = (cdf <= u[..., None]).sum(axis=-1)
    # rounding can leave u at the top of the CDF: take the last action that has mass
    last = probs.shape[-1] - 1 - np.argmax(probs[..., ::-1] > 0, axis=-1)
    return np.minimum(pick, last).astype(np.int64)


def _pending_field(name: str, value: np.ndarray) -> np.ndarray:
    """A waiting episode's field as saved; ``length`` is one number (checkpoints written
    before it was saved 0-d hold it with shape (1,))."""
    arr = np.asarray(value)
    return arr.reshape(()) if name == "length" else arr


class PPOLearner:
    """MAPPO (``method: mappo``) and IPPO (``method: ippo``): the module doc."""

    replay = None
    ignores = VALUE_OPTIONS
    """Options of the config this learner never reads."""
    continuous_actions = True
    """It learns Box actions too (the Gaussian head)."""

    def __init__(self, cfg: LearnerConfig, spec: EnvSpec, rng: np.random.Generator,
                 torch_seed: int) -> None:
        self.cfg, self.spec, self.rng = cfg, spec, rng
        self.view = critic_input(cfg)
        with torch.random.fork_rng(devices=[]):
            torch.manual_seed(torch_seed)
            self.actor = build_actor(cfg, spec)
            self.critic = build_critic(cfg, spec, self.view)
        self.log_std = nn.Parameter(torch.zeros(max(spec.action_dim, 1)))
        """Log standard deviation of the continuous actions (unused when discrete)."""
        self.actor_params = list(self.actor.parameters())
        if spec.continuous:
            self.actor_params.append(self.log_std)
        self.critic_params = list(self.critic.parameters())
        self.params = self.actor_params + self.critic_params
        self.optimizer = torch.optim.Adam(self.params, lr=cfg.lr)
        self.value_norm = ValueNormaliser() if cfg.value_norm else None
        self.reward_stats = RunningMeanStd() if cfg.standardise_rewards else None
        self.target_critic = None
        """The n-step returns' bootstrap network (``advantage: nstep``)."""
        if cfg.advantage == "nstep":
            self.target_critic = copy.deepcopy(self.critic).requires_grad_(False)
        self.pending: list[dict[str, np.ndarray]] = []
        """Finished episodes waiting for the next update."""
        self.updates = 0
        self._lr_episodes = -1

    @classmethod
    def uses_state(cls, cfg: LearnerConfig) -> bool:
        """Whether the critic reads the global state (MAPPO's, not IPPO's)."""
        return critic_input(cfg) != "obs"

    @classmethod
    def load_policy(cls, cfg: LearnerConfig, spec: EnvSpec,
                    state: dict[str, Any]) -> ActorPolicy:
        """The deterministic policy of saved actor weights."""
        return ActorPolicy(with_weights(build_actor(cfg, spec), state),
                           continuous=spec.continuous)

    # ----------------------------------------------------------------- acting
    def initial_hidden(self, batch: int) -> torch.Tensor:
        """Zero recurrent state for ``batch`` episode copies."""
        return self.actor.initial_hidden(batch)

    def set_progress(self, env_steps: int, episodes: int) -> None:
        """The learning rate of the finished episodes (``lr_decay``, floored)."""
        if episodes != self._lr_episodes:
            self._lr_episodes = episodes
            for group in self.optimizer.param_groups:
                group["lr"] = lr_at(self.cfg, episodes)

    def act(self, obs: np.ndarray, last_action: np.ndarray, hidden: torch.Tensor,
            avail: np.ndarray | None = None) -> Acted:
        """Sampled actions and their log-probabilities (``extras["logp"]``)."""
        out, hidden = self.policy().distribution(obs, last_action, hidden, avail)
        if self.spec.continuous:
            noise = torch.from_numpy(self.rng.standard_normal(out.shape).astype(np.float32))
            with torch.no_grad():
                actions_t = out + torch.exp(self.log_std) * noise
                logp_c = gaussian_logp(out, self.log_std, actions_t)
            return Acted(actions_t.numpy(), hidden, {"logp": logp_c.numpy()})
        logp = out
        actions = sample(logp, self.rng)
        chosen = logp.gather(-1, torch.from_numpy(actions).unsqueeze(-1)).squeeze(-1)
        return Acted(actions, hidden, {"logp": chosen.numpy().astype(np.float32)})

    def policy(self) -> ActorPolicy:
        """The deterministic policy of the current actor."""
        return ActorPolicy(self.actor, continuous=self.spec.continuous)

    # ----------------------------------------------------------------- learning
    def observe(self, episodes: Episodes) -> None:
        """Keep finished episodes (with their log-probabilities) for the next update."""
        for k in range(len(episodes.length)):
            item = {name: getattr(episodes, name)[k] for name in _FIELDS
                    if getattr(episodes, name) is not None}
            item["logp"] = episodes.extras["logp"][k]
            self.pending.append(item)

    def update(self, env_steps: int, stored: bool) -> list[float]:
        """A PPO update once ``rollout_episodes`` episodes are waiting; its losses."""
        if not stored or len(self.pending) < self.cfg.rollout_episodes:
            return []
        batch = self._batch(self.pending)
        self.pending = []
        return self._train(batch)

    def _batch(self, items: list[dict[str, np.ndarray]]) -> dict[str, torch.Tensor]:
        """Episodes as padded tensors cut after the longest, with the previous actions."""
        width = int(max(int(item["length"]) for item in items))
        out: dict[str, torch.Tensor] = {}
        for name in items[0]:
            arr = np.stack([item[name] for item in items])
            if arr.ndim > 1:
                arr = arr[:, : width + 1] if name in ("obs", "state", "alive", "avail") \
                    else arr[:, :width]
            out[name] = torch.from_numpy(np.ascontiguousarray(arr))
        prev = torch.full((len(items), width + 1, self.spec.n_agents), -1, dtype=torch.int64)
        if not self.spec.continuous:  # the continuous actor reads no previous action
            prev[:, 1:] = out["actions"]
        out["last_action"] = prev
        out["mask"] = torch.arange(width)[None, :] < out["length"][:, None]
        return out

    def _critic_inputs(self, b: dict[str, torch.Tensor]) -> torch.Tensor:
        """(K, T + 1, N, width): what the critic sees at every step."""
        n = self.spec.n_agents
        state = b["state"].unsqueeze(2).expand(-1, -1, n, -1)
        x = {"state": state, "obs": b["obs"],
             "state_obs": torch.cat([state, b["obs"]], dim=-1)}[self.view]
        if self.cfg.death_mask:
            x = x * b["alive"].unsqueeze(-1).to(x.dtype)
        return x

    def _values(self, b: dict[str, torch.Tensor], critic: nn.Module | None = None
                ) -> torch.Tensor:
        """The (normalised) values (K, T + 1, N) of ``critic`` (default: the critic)."""
        critic = self.critic if critic is None else critic
        if isinstance(critic, SetStateCritic):
            v = critic(b["state"])
            if self.cfg.death_mask:  # a lost agent's value is that of an all-zero state
                gone = critic(torch.zeros_like(b["state"][:1, :1]))
                v = torch.where(b["alive"], v, gone)
            return v
        x = self._critic_inputs(b)
        no_action = torch.full(x.shape[:-1], -1, dtype=torch.int64)
        return critic.sequence(x, no_action).squeeze(-1)

    def _raw(self, v: torch.Tensor) -> torch.Tensor:
        """Values in return units (undoing ``value_norm``)."""
        return self.value_norm.denormalise(v) if self.value_norm is not None else v

    def _rewards(self, b: dict[str, torch.Tensor]) -> torch.Tensor:
        """The batch's team rewards, standardised by the running moments of every real
        step's reward so far, this batch's included, with ``standardise_rewards``."""
        if self.reward_stats is None:
            return b["reward"]
        self.reward_stats.update(b["reward"][b["mask"]])
        return self.reward_stats.standardise(b["reward"]) * b["mask"].to(b["reward"].dtype)

    def _train(self, b: dict[str, torch.Tensor]) -> list[float]:
        """Epochs × minibatches of PPO steps on one batch of episodes."""
        cfg = self.cfg
        t_len = b["actions"].shape[1]
        reward = self._rewards(b)
        with torch.no_grad():
            v_old = self._values(b)
            weight = b["mask"].unsqueeze(-1).to(v_old.dtype) * b["alive"][:, :t_len].to(v_old.dtype)
            if self.target_critic is not None:
                adv = None  # n-step: the current critic's value at every gradient step
                target_raw = nstep_returns(reward, self._raw(self._values(b, self.target_critic)),
                                           b["terminated"], b["mask"], cfg.gamma, cfg.q_nstep)
            else:
                adv, target_raw = gae(reward, self._raw(v_old), b["terminated"], b["mask"],
                                      cfg.gamma, cfg.gae_lambda)
                if cfg.advantage_norm:
                    adv = _standardised(adv, weight)
            target = target_raw
            if self.value_norm is not None:
                self.value_norm.update(target_raw[weight > 0])
                target = self.value_norm.normalise(target_raw)
        count = len(b["length"])
        size = max(1, math.ceil(count / cfg.ppo_minibatches))
        losses = []
        for _ in range(cfg.ppo_epochs):
            order = self.rng.permutation(count)
            for start in range(0, count, size):
                idx = torch.from_numpy(order[start: start + size])
                mb = {k: v[idx] for k, v in b.items()}
                losses.append(self._step(mb, None if adv is None else adv[idx], target[idx],
                                         target_raw[idx], v_old[idx], weight[idx]))
        self.updates += 1
        self._update_target()
        return losses

    def _update_target(self) -> None:
        """After an update: the target critic moves τ towards the critic, or becomes it
        every ``target_update_every`` updates."""
        if self.target_critic is None:
            return
        with torch.no_grad():
            if self.cfg.target_update_every > 0:
                if self.updates % self.cfg.target_update_every == 0:
                    self.target_critic.load_state_dict(self.critic.state_dict())
                return
            tau = self.cfg.tau
            for target, param in zip(self.target_critic.parameters(),
                                     self.critic.parameters(), strict=True):
                target.mul_(1.0 - tau).add_(param, alpha=tau)

    def _step(self, mb: dict[str, torch.Tensor], adv: torch.Tensor | None,
              target: torch.Tensor, target_raw: torch.Tensor, v_old: torch.Tensor,
              weight: torch.Tensor) -> float:
        """One gradient step on a minibatch of episodes; the joint loss. ``adv`` None: the
        n-step advantage, ``target_raw`` minus the current value."""
        cfg = self.cfg
        t_len = mb["actions"].shape[1]
        logits = self.actor.sequence(mb["obs"][:, :t_len], mb["last_action"][:, :t_len])
        if self.spec.continuous:
            logp = gaussian_logp(logits, self.log_std, mb["actions"])
            entropy = (self.log_std + 0.5 * math.log(2.0 * math.pi * math.e)).sum().expand(
                logp.shape)
        else:
            avail = mb["avail"][:, :t_len] if "avail" in mb else None
            logp_all = torch.log_softmax(_masked_logits(logits, avail), dim=-1)
            logp = logp_all.gather(-1, mb["actions"].unsqueeze(-1)).squeeze(-1)
            probs = logp_all.exp()
            entropy = -(probs * logp_all.masked_fill(probs == 0, 0.0)).sum(-1)
        v = self._values(mb)[:, :t_len]
        if adv is None:
            adv = (target_raw - self._raw(v.detach())) * weight
            if cfg.advantage_norm:
                adv = _standardised(adv, weight)
        policy_loss = clipped_surrogate(logp, mb["logp"], adv, cfg.ppo_clip, weight)
        value_loss = clipped_value_loss(v, v_old[:, :t_len], target, cfg.value_clip, weight)
        loss = policy_loss + cfg.value_coef * value_loss - cfg.entropy_coef * masked_mean(
            entropy, weight)
        self.optimizer.zero_grad(set_to_none=True)
        loss.backward()
        self.clip_gradients()
        self.optimizer.step()
        return float(loss.detach())

    def clip_gradients(self) -> None:
        """Clip the gradient norm at ``grad_clip``: over every weight (``joint``), or over
        the actor's and the critic's apart (``per_network``)."""
        if self.cfg.grad_clip_scope == "per_network":
            nn.utils.clip_grad_norm_(self.actor_params, self.cfg.grad_clip)
            nn.utils.clip_grad_norm_(self.critic_params, self.cfg.grad_clip)
        else:
            nn.utils.clip_grad_norm_(self.params, self.cfg.grad_clip)

    def curve_values(self, env_steps: int, episodes: int) -> dict[str, float]:
        """No ε; the learning rate in force."""
        return {"epsilon": math.nan, "lr": lr_at(self.cfg, episodes)}

    # ----------------------------------------------------------------- persistence
    def state_dict(self) -> dict[str, Any]:
        """Networks (the target critic too), optimiser, value and reward moments,
        counters and the waiting episodes."""
        out: dict[str, Any] = {
            "actor": self.actor.state_dict(), "critic": self.critic.state_dict(),
            "log_std": self.log_std.detach().clone(),
            "optimizer": self.optimizer.state_dict(), "updates": self.updates,
            # np.array, not np.ascontiguousarray: that turns an episode's 0-d length into
            # shape (1,), which no longer converts to an int when the update reads it
            "pending": [{k: torch.from_numpy(np.array(v)) for k, v in item.items()}
                        for item in self.pending],
        }
        if self.value_norm is not None:
            out["value_norm"] = self.value_norm.state_dict()
        if self.reward_stats is not None:
            out["reward_stats"] = self.reward_stats.state_dict()
        if self.target_critic is not None:
            out["target_critic"] = self.target_critic.state_dict()
        return out

    def load_state_dict(self, data: dict[str, Any]) -> None:
        """Restore from :meth:`state_dict`."""
        self.actor.load_state_dict(data["actor"])
        self.critic.load_state_dict(data["critic"])
        with torch.no_grad():
            self.log_std.copy_(data["log_std"])
        self.optimizer.load_state_dict(data["optimizer"])
        self.updates = int(data["updates"])
        self.pending = [{k: _pending_field(k, v.numpy()) for k, v in item.items()}
                        for item in data["pending"]]
        if self.value_norm is not None:
            self.value_norm.load_state_dict(data["value_norm"])
        if self.reward_stats is not None:
            self.reward_stats.load_state_dict(data["reward_stats"])
        if self.target_critic is not None:
            self.target_critic.load_state_dict(data["target_critic"])
