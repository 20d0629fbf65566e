"""Mixers turning per-agent Q_i into Q_tot: VDN (sum), QMIX (monotonic), none for IDQN."""

from __future__ import annotations

import torch
from torch import nn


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


def make_mixer(
    method: str, n_agents: int, state_dim: int, embed: int, hyper_hidden: int
) -> nn.Module | None:
    """The mixer for ``method`` (``vdn``, ``qmix``) or None for ``idqn``."""
    if method == "vdn":
        return VDNMixer()
    if method == "qmix":
        return QMixer(n_agents, state_dim, embed, hyper_hidden)
    if method == "idqn":
        return None
    raise ValueError(f"unknown method {method!r}")
