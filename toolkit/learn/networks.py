"""The shared agent Q-network: own observation (+ agent id, + previous action) → Q_i(·).

One set of weights serves every agent (parameter sharing); the agent-id one-hot lets the
agents still behave differently. ``mlp`` sees the current observation and the previous
action (the paper's h_i = (o_i, a_{t-1})); ``gru`` carries a recurrent summary of the
whole history.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

import numpy as np
import torch
from torch import nn

Network = TypeVar("Network", bound=nn.Module)


def with_weights(network: Network, state: Mapping[str, Any]) -> Network:
    """``network`` holding the saved weights ``state``, switched to evaluation mode (the
    form a policy loaded from a checkpoint acts with)."""
    network.load_state_dict(state)
    network.eval()
    return network


def agent_extras(obs: torch.Tensor, last_action: torch.Tensor, n_agents: int, n_actions: int,
                 agent_id: bool, previous_action: bool) -> list[torch.Tensor]:
    """What a shared agent network reads besides its observation (..., N, D), as asked: the
    agent-id one-hot (..., N, N) and the previous action's one-hot (..., N, A), all zeros
    where ``last_action`` (..., N) is -1 (none yet)."""
    extras = []
    if agent_id:
        eye = torch.eye(n_agents, dtype=obs.dtype, device=obs.device)
        extras.append(eye.expand(*obs.shape[:-2], n_agents, n_agents))
    if previous_action:
        onehot = nn.functional.one_hot(last_action.clamp(min=0), n_actions).to(obs.dtype)
        extras.append(onehot * (last_action >= 0).unsqueeze(-1).to(obs.dtype))
    return extras


class AgentNetwork(nn.Module):
    """Q-values for every agent from its own inputs; weights shared between agents."""

    def __init__(
        self,
        obs_dim: int,
        n_agents: int,
        n_actions: int,
        hidden: int,
        kind: str = "mlp",
        agent_id_input: bool = True,
        last_action_input: bool = True,
    ) -> None:
        super().__init__()
        self.obs_dim = obs_dim
        self.n_agents = n_agents
        self.n_actions = n_actions
        self.hidden = hidden
        self.kind = kind
        self.agent_id_input = agent_id_input
        self.last_action_input = last_action_input
        in_dim = obs_dim + (n_agents if agent_id_input else 0)
        in_dim += n_actions if last_action_input else 0
        self.encoder = nn.Sequential(nn.Linear(in_dim, hidden), nn.ReLU())
        if kind == "gru":
            self.core: nn.Module = nn.GRUCell(hidden, hidden)
        elif kind == "mlp":
            self.core = nn.Sequential(nn.Linear(hidden, hidden), nn.ReLU())
        else:
            raise ValueError(f"unknown network kind {kind!r}")
        self.head = nn.Linear(hidden, n_actions)

    @property
    def recurrent(self) -> bool:
        """Whether the network carries a hidden state between steps."""
        return self.kind == "gru"

    def inputs(self, obs: torch.Tensor, last_action: torch.Tensor) -> torch.Tensor:
        """Concatenate observation, agent-id one-hot and previous-action one-hot.

        ``obs`` is (..., N, D); ``last_action`` (..., N) int64 with -1 for "none yet".
        """
        extras = agent_extras(obs, last_action, self.n_agents, self.n_actions,
                              self.agent_id_input, self.last_action_input)
        return torch.cat([obs, *extras], dim=-1)

    def encode(self, obs: torch.Tensor, last_action: torch.Tensor) -> torch.Tensor:
        """The first layer and its ReLU on :meth:`inputs`, computed blockwise: the
        observation block as one matrix product over every row, and the bias, agent-id and
        previous-action blocks together as one row lookup in an (N, A + 1, H) table (index 0
        of the action axis: no action yet).

        The same maths as ``self.encoder(self.inputs(obs, last_action))`` with the same
        weights, without building the one-hot columns or copying the observation into a
        wider tensor: equal to float32 rounding (the sums are taken in another order).
        Without gradients (acting, targets) the table is kept until the weights change."""
        layer = self.encoder[0]
        d, n, h = self.obs_dim, self.n_agents, self.hidden
        lead = obs.shape[:-1]
        x = obs.reshape(-1, d) @ layer.weight[:, :d].t()
        if self.last_action_input:
            index = (last_action + 1) + (self.n_actions + 1) * torch.arange(n, device=obs.device)
        else:
            index = torch.arange(n, device=obs.device).expand(lead)
        rows = nn.functional.embedding(index.reshape(-1), self._input_table())
        return torch.relu(x + rows).view(*lead, h)

    def _input_table(self) -> torch.Tensor:
        """(N · (A + 1), H): bias + agent-id column + previous-action column of the first
        layer for every (agent, previous action or none) pair (see :meth:`encode`)."""
        layer = self.encoder[0]
        w, bias = layer.weight, layer.bias
        key = (id(w), w._version, bias._version, w.data_ptr())
        cached = getattr(self, "_table_cache", None)
        if not torch.is_grad_enabled() and cached is not None and cached[0] == key:
            return cached[1]
        d, n, a, h = self.obs_dim, self.n_agents, self.n_actions, self.hidden
        table = bias.expand(n, 1, h)
        col = d
        if self.agent_id_input:
            table = table + w[:, col:col + n].t().unsqueeze(1)  # (N, 1, H)
            col += n
        if self.last_action_input:
            actions = nn.functional.pad(w[:, col:col + a].t(), (0, 0, 1, 0))  # (A + 1, H)
            table = table + actions.unsqueeze(0)  # (N, A + 1, H)
        table = table.reshape(-1, h)
        if not torch.is_grad_enabled():
            self._table_cache = (key, table)
        return table

    def __getstate__(self) -> dict:
        """Copies (deepcopy, pickling) drop the numpy views and the cached input table,
        which belong to these weights."""
        state = super().__getstate__() if hasattr(super(), "__getstate__") else self.__dict__
        state = dict(state)
        state.pop("_numpy_views", None)
        state.pop("_table_cache", None)
        return state

    def numpy_q(self, obs: np.ndarray, last_action: np.ndarray) -> np.ndarray:
        """The MLP's Q-values (B, N, A) computed in numpy on views of the weights (so they
        follow every in-place update): the same maths as :meth:`forward`, without torch's
        per-call overhead, for acting one small batch at a time. Results agree with
        :meth:`forward` to float32 rounding, not bit for bit."""
        if self.recurrent:
            raise ValueError("numpy_q serves the MLP only")
        views = getattr(self, "_numpy_views", None)
        if views is None:
            views = [p.detach().numpy() for p in (
                self.encoder[0].weight, self.encoder[0].bias, self.core[0].weight,
                self.core[0].bias, self.head.weight, self.head.bias)]
            self._numpy_views = views
        w1, b1, w2, b2, w3, b3 = views
        d = self.obs_dim
        # first layer as a sum of blocks: observation, agent id, previous action
        x = obs @ w1[:, :d].T + b1
        col = d
        if self.agent_id_input:
            x = x + w1[:, col:col + self.n_agents].T[None]
            col += self.n_agents
        if self.last_action_input:
            idx = np.maximum(last_action, 0)
            block = w1[:, col:col + self.n_actions].T[idx]  # (B, N, H)
            x = x + block * (last_action >= 0)[..., None]
        x = np.maximum(x, 0.0, out=x)
        x = np.maximum(x @ w2.T + b2, 0.0)
        return x @ w3.T + b3

    def initial_hidden(self, batch: int) -> torch.Tensor:
        """Zero hidden state (batch, N, hidden); an empty tensor for the MLP."""
        width = self.hidden if self.recurrent else 0
        return torch.zeros(batch, self.n_agents, width)

    def forward(
        self, obs: torch.Tensor, last_action: torch.Tensor, hidden: torch.Tensor | None = None
    ) -> tuple[torch.Tensor, torch.Tensor | None]:
        """One step: Q (..., N, A) and the next hidden state (GRU) or None (MLP).

        For the GRU, ``obs`` is (B, N, D) and ``hidden`` (B, N, H).
        """
        x = self.encode(obs, last_action)
        if self.recurrent:
            b, n, h = x.shape
            h_prev = hidden.reshape(b * n, h) if hidden is not None else None
            h_next = self.core(x.reshape(b * n, h), h_prev).reshape(b, n, h)
            return self.head(h_next), h_next
        return self.head(self.core(x)), None

    def sequence(self, obs: torch.Tensor, last_action: torch.Tensor) -> torch.Tensor:
        """Q over whole episodes: ``obs`` (B, T, N, D), ``last_action`` (B, T, N) → (B, T, N, A).

        The GRU starts from zeros at t = 0; padded steps after an episode's end are
        computed but must be masked by the caller.
        """
        if not self.recurrent:
            return self.forward(obs, last_action)[0]
        b, t_len = obs.shape[:2]
        n, h = self.n_agents, self.hidden
        x = self.encode(obs, last_action)
        # the GRU cell unrolled by torch's own loop (time-major), with the cell's weights:
        # the maths of calling the cell T times, without a Python iteration per step; equal
        # to float32 rounding, not bit for bit (the input projection is one product over
        # all steps, and its gradient one sum)
        seq = x.permute(1, 0, 2, 3).reshape(t_len, b * n, h)
        core = self.core
        out, _ = torch.gru(seq, x.new_zeros(1, b * n, h),
                           [core.weight_ih, core.weight_hh, core.bias_ih, core.bias_hh],
                           True, 1, 0.0, self.training, False, False)
        return self.head(out.view(t_len, b, n, h).permute(1, 0, 2, 3).contiguous())
