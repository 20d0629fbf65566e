"""Mixers turning per-agent Q_i into Q_tot: VDN (sum), QMIX (monotonic), none for IDQN."""

from __future__ import annotations

import torch
from torch import nn

from toolkit.learn.set_state import SetStateEncoder, StateSets, check_state_sets


class VDNMixer(nn.Module):
    """Q_tot = Σ_i Q_i (paper Eq. 17); ignores the state."""

    def forward(self, q: torch.Tensor, state: torch.Tensor) -> torch.Tensor:
        """``q`` (..., N) → (...)."""
        return q.sum(dim=-1)


class QMixer(nn.Module):
    """QMIX: a one-hidden-layer mixing network whose weights come from hypernetworks on the
    global state; absolute values keep ∂Q_tot/∂Q_i ≥ 0 (monotonic in every Q_i)."""

    def __init__(self, n_agents: int, state_dim: int, embed: int, hyper_hidden: int) -> None:
        super().__init__()
        self.n_agents = n_agents
        self.embed = embed
        self.hyper_w1 = nn.Sequential(
            nn.Linear(state_dim, hyper_hidden), nn.ReLU(), nn.Linear(hyper_hidden, embed * n_agents)
        )
        self.hyper_b1 = nn.Linear(state_dim, embed)
        self.hyper_w2 = nn.Sequential(
            nn.Linear(state_dim, hyper_hidden), nn.ReLU(), nn.Linear(hyper_hidden, embed)
        )
        self.hyper_b2 = nn.Sequential(nn.Linear(state_dim, embed), nn.ReLU(), nn.Linear(embed, 1))

    def forward(self, q: torch.Tensor, state: torch.Tensor) -> torch.Tensor:
        """``q`` (..., N), ``state`` (..., S) → Q_tot (...)."""
        lead = q.shape[:-1]
        q = q.reshape(-1, 1, self.n_agents)
        s = state.reshape(-1, state.shape[-1])
        w1 = self.hyper_w1(s).abs().view(-1, self.n_agents, self.embed)
        b1 = self.hyper_b1(s).view(-1, 1, self.embed)
        hidden = nn.functional.elu(torch.bmm(q, w1) + b1)
        w2 = self.hyper_w2(s).abs().view(-1, self.embed, 1)
        b2 = self.hyper_b2(s).view(-1, 1, 1)
        return (torch.bmm(hidden, w2) + b2).reshape(lead)


class SetQMixer(nn.Module):
    """QMIX whose hypernetworks read the state as sets (``mixer_state: sets``).

    The state goes through :class:`~toolkit.learn.set_state.SetStateEncoder`; agent i's
    first-layer weights come from its own slot's embedding and the context, the biases and
    the second layer from the context alone, so no weight depends on the team or target
    count. An agent whose slot is not real (padded, or lost) gets weight 0. Monotonic in
    every Q_i as :class:`QMixer`; the hypernetworks follow REFIL's entity-reading mixer
    (Iqbal et al., 2021) with Deep Sets pooling in place of its attention."""

    def __init__(self, n_agents: int, state_sets: StateSets, state_dim: int, embed: int,
                 hyper_hidden: int) -> None:
        super().__init__()
        check_state_sets(state_sets, n_agents, "mixer_state")
        self.n_agents, self.embed = n_agents, embed
        self.encoder = SetStateEncoder(state_sets, state_dim, hyper_hidden)
        ctx = self.encoder.context_dim
        self.hyper_w1 = nn.Sequential(nn.Linear(hyper_hidden + ctx, hyper_hidden), nn.ReLU(),
                                      nn.Linear(hyper_hidden, embed))
        self.hyper_b1 = nn.Linear(ctx, embed)
        self.hyper_w2 = nn.Sequential(nn.Linear(ctx, hyper_hidden), nn.ReLU(),
                                      nn.Linear(hyper_hidden, embed))
        self.hyper_b2 = nn.Sequential(nn.Linear(ctx, embed), nn.ReLU(), nn.Linear(embed, 1))

    def forward(self, q: torch.Tensor, state: torch.Tensor) -> torch.Tensor:
        """``q`` (..., N), ``state`` (..., S) → Q_tot (...)."""
        lead = q.shape[:-1]
        q = q.reshape(-1, 1, self.n_agents)
        rows, real, ctx = self.encoder(state.reshape(-1, state.shape[-1]))
        per_agent = torch.cat([rows, ctx.unsqueeze(1).expand(-1, self.n_agents, -1)], dim=-1)
        w1 = self.hyper_w1(per_agent).abs() * real.unsqueeze(-1).to(q.dtype)
        b1 = self.hyper_b1(ctx).view(-1, 1, self.embed)
        hidden = nn.functional.elu(torch.bmm(q, w1) + b1)
        w2 = self.hyper_w2(ctx).abs().view(-1, self.embed, 1)
        b2 = self.hyper_b2(ctx).view(-1, 1, 1)
        return (torch.bmm(hidden, w2) + b2).reshape(lead)


def make_mixer(
    method: str, n_agents: int, state_dim: int, embed: int, hyper_hidden: int,
    state: str = "flat", state_sets: StateSets = (),
) -> nn.Module | None:
    """The mixer for ``method`` (``vdn``, ``qmix``) or None for ``idqn``; QMIX reads the
    state as one vector (``state: flat``) or as the sets ``state_sets`` (``sets``)."""
    if method == "vdn":
        return VDNMixer()
    if method == "qmix":
        if state == "sets":
            return SetQMixer(n_agents, state_sets, state_dim, embed, hyper_hidden)
        return QMixer(n_agents, state_dim, embed, hyper_hidden)
    if method == "idqn":
        return None
    raise ValueError(f"unknown method {method!r}")
