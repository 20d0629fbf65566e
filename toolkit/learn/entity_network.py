"""An agent Q-network that reads its observation as sets of entities (``network: entities``).

It follows the entity attention of REFIL (Iqbal et al., 2021, "Randomized Entity-wise
Factorization for Multi-Agent Reinforcement Learning") and UPDeT (Hu et al., 2021): the
agent's own inputs form one token, every entity row (a teammate, a target, an obstacle)
another through a linear embedding per entity type; one multi-head attention layer lets the
agent's token attend to itself and to the real entities (rows whose mask is 0 are left out
of the attention), and an MLP turns the attended token into Q-values. One set of weights
serves every agent and every team or target count up to the observation's maxima; the
output does not depend on the order of the rows of a set, and padded rows change nothing.

``network: deepsets`` is the same network with the attention replaced by Deep Sets pooling
(Zaheer et al., 2017, "Deep Sets"): each set's embedded real rows are pooled by their masked
mean and their (ReLU-non-negative, so padding-neutral) maximum, and the own token and every
set's pools go to the MLP. It is order- and padding-invariant in the same way and costs about
a tenth of the attention per entity (no key/value projections), which makes training over a
family affordable on a CPU.

The observation's sets are named by ``EnvSpec.entities``: (name, start, rows, width), the
mask being the last of a row's ``width`` values; every other value is the agent's own.
"""

from __future__ import annotations

import numpy as np
import torch
from torch import nn

from toolkit.errors import ConfigError
from toolkit.learn.networks import agent_extras

#: How the entity rows reach the agent's token: ``attention`` (network: entities) or Deep
#: Sets pooling (network: deepsets).
POOLS = ("attention", "deepsets")


def _pools(tokens: list[torch.Tensor], keep: list[torch.Tensor]) -> list[torch.Tensor]:
    """Per set, the masked mean and the masked maximum of its embedded rows (B, rows, H):
    zeros for a set with no real row. The embeddings are ReLU outputs (>= 0), so a padded
    row, set to 0, never changes the maximum."""
    out = []
    for emb, real in zip(tokens, keep, strict=True):
        weight = real.to(emb.dtype).unsqueeze(-1)
        masked = emb * weight
        out.append(masked.sum(1) / weight.sum(1).clamp(min=1.0))
        out.append(masked.amax(1) if emb.shape[1] else masked.sum(1))
    return out


class EntityAgentNetwork(nn.Module):
    """Q-values for every agent from its own token and its entity sets; weights shared."""

    recurrent = False

    def __init__(self, obs_dim: int, n_agents: int, n_actions: int, hidden: int,
                 entities: tuple[tuple[str, int, int, int], ...], heads: int = 4,
                 agent_id_input: bool = False, last_action_input: bool = True,
                 pool: str = "attention") -> None:
        super().__init__()
        if not entities:
            raise ConfigError("learner", "network", "'entities' needs an observation with "
                              "entity sets (set env.observation: entities in the scenario)")
        if pool not in POOLS:
            raise ConfigError("learner", "network", f"unknown entity pooling {pool!r}")
        if pool == "attention" and hidden % heads:
            raise ConfigError("learner", "hidden", f"must be a multiple of the {heads} "
                              f"attention heads of network 'entities', got {hidden}")
        self.obs_dim, self.n_agents, self.n_actions = obs_dim, n_agents, n_actions
        self.hidden = hidden
        self.agent_id_input = agent_id_input
        self.last_action_input = last_action_input
        self.entities = tuple((str(n), int(s), int(r), int(w)) for n, s, r, w in entities)
        own = np.ones(obs_dim, bool)
        for _, start, rows, width in self.entities:
            own[start:start + rows * width] = False
        self.register_buffer("own_index", torch.from_numpy(np.flatnonzero(own)),
                             persistent=False)
        own_dim = int(own.sum()) + (n_agents if agent_id_input else 0)
        own_dim += n_actions if last_action_input else 0
        self.own_embed = nn.Linear(own_dim, hidden)
        self.entity_embed = nn.ModuleList(nn.Linear(w - 1, hidden) for *_, w in self.entities)
        self.pool = pool
        if pool == "attention":
            self.attention = nn.MultiheadAttention(hidden, heads, batch_first=True)
            core_in = 2 * hidden
        else:
            core_in = hidden * (1 + 2 * len(self.entities))
        self.core = nn.Sequential(nn.Linear(core_in, hidden), nn.ReLU())
        self.head = nn.Linear(hidden, n_actions)

    def _own_inputs(self, obs: torch.Tensor, last_action: torch.Tensor) -> torch.Tensor:
        """The agent's own values, agent-id and previous-action one-hots: (..., N, own)."""
        extras = agent_extras(obs, last_action, self.n_agents, self.n_actions,
                              self.agent_id_input, self.last_action_input)
        return torch.cat([obs.index_select(-1, self.own_index), *extras], dim=-1)

    def q(self, obs: torch.Tensor, last_action: torch.Tensor) -> torch.Tensor:
        """Q-values (..., N, A) of observations (..., N, D) and previous actions (..., N)."""
        lead = obs.shape[:-1]
        flat = obs.reshape(-1, self.obs_dim)
        own = torch.relu(self.own_embed(self._own_inputs(obs, last_action))).reshape(-1, 1,
                                                                                    self.hidden)
        tokens, keep = [own], [torch.ones(flat.shape[0], 1, dtype=torch.bool,
                                          device=obs.device)]
        for (_, start, rows, width), embed in zip(self.entities, self.entity_embed,
                                                  strict=True):
            block = flat[:, start:start + rows * width].reshape(-1, rows, width)
            tokens.append(torch.relu(embed(block[..., :-1])))
            keep.append(block[..., -1] > 0.5)
        if self.pool == "deepsets":
            x = self.core(torch.cat([own.squeeze(1), *_pools(tokens[1:], keep[1:])], dim=-1))
            return self.head(x).reshape(*lead, self.n_actions)
        keys = torch.cat(tokens, dim=1)
        attended, _ = self.attention(own, keys, keys, key_padding_mask=~torch.cat(keep, dim=1),
                                     need_weights=False)
        x = self.core(torch.cat([own, attended], dim=-1).squeeze(1))
        return self.head(x).reshape(*lead, self.n_actions)

    def initial_hidden(self, batch: int) -> torch.Tensor:
        """No recurrent state: an empty (batch, N, 0) tensor."""
        return torch.zeros(batch, self.n_agents, 0)

    def forward(self, obs: torch.Tensor, last_action: torch.Tensor,
                hidden: torch.Tensor | None = None) -> tuple[torch.Tensor, None]:
        """One step: Q (..., N, A) and no hidden state."""
        return self.q(obs, last_action), None

    def sequence(self, obs: torch.Tensor, last_action: torch.Tensor) -> torch.Tensor:
        """Q over whole episodes (B, T, N, D) → (B, T, N, A) (no recurrence)."""
        return self.q(obs, last_action)

    @torch.no_grad()
    def numpy_q(self, obs: np.ndarray, last_action: np.ndarray) -> np.ndarray:
        """:meth:`q` for numpy inputs (acting), as a numpy array."""
        return self.q(torch.from_numpy(np.asarray(obs, np.float32)),
                      torch.from_numpy(np.asarray(last_action, np.int64))).numpy()
