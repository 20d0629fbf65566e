"""The global state read as sets of slots (``mixer_state: sets``, MAPPO's set critic).

A state whose layout is known (:attr:`EnvSpec.state_sets`: recon_v0's UAV slots and target
slots, then the covered and elapsed fractions) is encoded without any weight that depends on
the number of slots: every slot of a set goes through one linear embedding per set (ReLU),
and each set is pooled by the masked mean and the masked maximum of its real rows, as the
Deep Sets pooling of :mod:`toolkit.learn.entity_network` (Zaheer et al., 2017). A row is real
where its mask column is set (a UAV's alive flag), or, for a set with mask column −1, where
any of its values is non-zero (a padded target slot is all zeros). The pools and the values
outside every set (the global scalars) form the *context*; the first set's rows (one per
agent, in agent order) keep their embeddings, so a mixer can give each agent its own weight
and a critic each agent its own value. Permuting a set's slots permutes those embeddings
and leaves the context unchanged; padded slots change nothing.
"""

from __future__ import annotations

import numpy as np
import torch
from torch import nn

from toolkit.errors import ConfigError

StateSets = tuple[tuple[str, int, int, int, int], ...]


def check_state_sets(state_sets: StateSets, n_agents: int, option: str) -> None:
    """Refuse, on one line naming ``option``, a state with no set layout or whose first
    set is not one row per agent."""
    if not state_sets:
        raise ConfigError("learner", option, "'sets' needs an environment whose state "
                          "layout is known (EnvSpec.state_sets; recon_v0 gives it)")
    if state_sets[0][2] != n_agents:
        raise ConfigError("learner", option, f"the state's first set has {state_sets[0][2]} "
                          f"rows, not one per agent ({n_agents})")


class SetStateEncoder(nn.Module):
    """Per-agent slot embeddings (..., N, H), their real flags (..., N) and the context."""

    def __init__(self, state_sets: StateSets, state_dim: int, hidden: int) -> None:
        super().__init__()
        self.sets = tuple((str(n), int(s), int(r), int(w), int(m)) for n, s, r, w, m in state_sets)
        self.state_dim, self.hidden = state_dim, hidden
        scalar = np.ones(state_dim, bool)
        for _, start, rows, width, _ in self.sets:
            scalar[start:start + rows * width] = False
        self.register_buffer("scalar_index", torch.from_numpy(np.flatnonzero(scalar)),
                             persistent=False)
        self.embed = nn.ModuleList(nn.Linear(w, hidden) for *_, w, _ in self.sets)
        self.context_dim = 2 * hidden * len(self.sets) + int(scalar.sum())

    def forward(self, state: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """``state`` (B, S) → agent rows (B, N, H), agent real flags (B, N), context (B, C)."""
        pools, first = [], None
        for (_, start, rows, width, mask), embed in zip(self.sets, self.embed, strict=True):
            block = state[:, start:start + rows * width].reshape(-1, rows, width)
            real = block[..., mask] > 0.5 if mask >= 0 else (block != 0).any(-1)
            weight = real.to(state.dtype).unsqueeze(-1)
            emb = torch.relu(embed(block)) * weight  # ReLU ≥ 0: a zeroed row never wins a max
            pools.append(emb.sum(1) / weight.sum(1).clamp(min=1.0))
            pools.append(emb.amax(1) if rows else emb.sum(1))
            if first is None:
                first = (emb, real)
        context = torch.cat([*pools, state.index_select(-1, self.scalar_index)], dim=-1)
        return first[0], first[1], context


class SetStateCritic(nn.Module):
    """Every agent's value from the state read as sets: agent i's slot embedding and the
    context through an MLP (MAPPO's centralised critic with an entity network)."""

    def __init__(self, state_sets: StateSets, state_dim: int, n_agents: int,
                 hidden: int) -> None:
        super().__init__()
        check_state_sets(state_sets, n_agents, "network")
        self.n_agents = n_agents
        self.encoder = SetStateEncoder(state_sets, state_dim, hidden)
        self.head = nn.Sequential(nn.Linear(hidden + self.encoder.context_dim, hidden),
                                  nn.ReLU(), nn.Linear(hidden, 1))

    def forward(self, state: torch.Tensor) -> torch.Tensor:
        """``state`` (..., S) → values (..., N)."""
        lead = state.shape[:-1]
        rows, _, ctx = self.encoder(state.reshape(-1, state.shape[-1]))
        x = torch.cat([rows, ctx.unsqueeze(1).expand(-1, self.n_agents, -1)], dim=-1)
        return self.head(x).reshape(*lead, self.n_agents)
