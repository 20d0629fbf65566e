"""The pieces of PPO as pure functions: GAE(λ), the clipped surrogate, the clipped value
loss and value normalisation (Schulman et al. 2017; Yu et al. 2022 for the multi-agent
choices: a shared team reward, per-agent values, losses masked for lost agents).

Shapes: K episodes padded to T steps, N agents. ``reward`` (K, T) is the team reward,
``value`` (K, T + 1, N) the value of every observation including the one after the last
step (the bootstrap of a truncated episode), ``terminated`` (K, T) and ``mask`` (K, T)
(real, unpadded steps).
"""

from __future__ import annotations

import torch

from toolkit.learn.normalise import RunningMeanStd


def gae(reward: torch.Tensor, value: torch.Tensor, terminated: torch.Tensor,
        mask: torch.Tensor, gamma: float, lam: float) -> tuple[torch.Tensor, torch.Tensor]:
    """Advantages and value targets (K, T, N) by GAE(λ).

    δ_t = r_t + γ·(1 − d_t)·V(s_{t+1}) − V(s_t), A_t = δ_t + γλ·(1 − d_t)·A_{t+1}; a
    terminated step bootstraps nothing, a truncated episode's last step bootstraps the value
    of the observation after it, and padded steps get zero advantage. Targets: A_t + V(s_t).
    """
    t_len = reward.shape[1]
    live = mask.to(value.dtype).unsqueeze(-1)
    cont = (1.0 - terminated.to(value.dtype)).unsqueeze(-1)
    r = reward.to(value.dtype).unsqueeze(-1)
    adv = torch.zeros_like(value[:, :t_len])
    running = torch.zeros_like(value[:, 0])
    for t in reversed(range(t_len)):
        delta = r[:, t] + gamma * cont[:, t] * value[:, t + 1] - value[:, t]
        # padded steps hold zero, so an episode's last step accumulates nothing after it
        running = (delta + gamma * lam * cont[:, t] * running) * live[:, t]
        adv[:, t] = running
    return adv, (adv + value[:, :t_len]) * live


def nstep_returns(reward: torch.Tensor, value: torch.Tensor, terminated: torch.Tensor,
                  mask: torch.Tensor, gamma: float, n: int) -> torch.Tensor:
    """n-step returns (K, T, N), EPyMARL's ``ppo_learner`` critic targets.

    G_t = Σ_{j<m} γ^j r_{t+j} + γ^m·(1 − d_{t+m−1})·V(s_{t+m}), m = min(n, L − t) for an
    episode of L real steps: the n-step return bootstrapped from the value n steps on, or,
    nearer the end than n steps, the rewards to the end and the value of the observation
    after the last step unless that step terminated. Padded steps get 0.
    """
    k, t_len = reward.shape
    dtype = value.dtype
    live = mask.to(dtype)
    cont = 1.0 - terminated.to(dtype)
    # n steps of zero padding: a shift past the end reads a non-real step
    pad = (0, n)
    r = torch.nn.functional.pad(reward.to(dtype) * live, pad)
    real = torch.nn.functional.pad(live, pad)
    go = torch.nn.functional.pad(cont, pad)
    v = torch.cat([value, value.new_zeros(k, n, value.shape[2])], dim=1)
    out = torch.zeros_like(value[:, :t_len])
    reach = live.clone()  # step t + j is real and no step before it (from t) terminated
    for j in range(n):
        at = slice(j, j + t_len)
        out += (gamma ** j) * (reach * r[:, at]).unsqueeze(-1)
        ends = torch.ones_like(reach) if j == n - 1 else 1.0 - real[:, j + 1: j + 1 + t_len]
        boot = reach * go[:, at] * ends
        out += (gamma ** (j + 1)) * boot.unsqueeze(-1) * v[:, j + 1: j + 1 + t_len]
        if j < n - 1:
            reach = reach * go[:, at] * real[:, j + 1: j + 1 + t_len]
    return out * live.unsqueeze(-1)


def masked_mean(x: torch.Tensor, weight: torch.Tensor) -> torch.Tensor:
    """Σ w·x / Σ w (0 when every weight is 0)."""
    return (x * weight).sum() / weight.sum().clamp(min=1e-12)


def clipped_surrogate(logp: torch.Tensor, logp_old: torch.Tensor, adv: torch.Tensor,
                      clip: float, weight: torch.Tensor) -> torch.Tensor:
    """PPO's policy loss −E[min(ρ·A, clip(ρ, 1 − ε, 1 + ε)·A)], ρ = exp(logp − logp_old),
    averaged with ``weight``."""
    ratio = torch.exp(logp - logp_old)
    surrogate = torch.minimum(ratio * adv, ratio.clamp(1.0 - clip, 1.0 + clip) * adv)
    return -masked_mean(surrogate, weight)


def clipped_value_loss(v: torch.Tensor, v_old: torch.Tensor, target: torch.Tensor,
                       clip: float, weight: torch.Tensor) -> torch.Tensor:
    """Squared error of the value, pessimistic over the clipped and the unclipped value
    (v_old + clip(v − v_old, −ε, ε)); ``clip`` 0: the plain squared error."""
    err = (v - target).pow(2)
    if clip > 0:
        clipped = v_old + (v - v_old).clamp(-clip, clip)
        err = torch.maximum(err, (clipped - target).pow(2))
    return masked_mean(err, weight)


class ValueNormaliser:
    """Value targets standardised by the running mean and variance of every target seen
    (the MAPPO paper's value normalisation): the critic predicts standardised values."""

    def __init__(self) -> None:
        self.stats = RunningMeanStd()

    def update(self, targets: torch.Tensor) -> None:
        """Fold a batch of (real, unpadded) targets into the moments."""
        self.stats.update(targets)

    def normalise(self, x: torch.Tensor) -> torch.Tensor:
        """(x − mean) / std."""
        return self.stats.standardise(x)

    def denormalise(self, x: torch.Tensor) -> torch.Tensor:
        """x · std + mean (the inverse of :meth:`normalise`)."""
        std = self.stats.var.sqrt().clamp(min=1e-8)
        return (x.to(torch.float64) * std + self.stats.mean).to(x.dtype)

    def state_dict(self) -> dict[str, torch.Tensor]:
        """The moments."""
        return self.stats.state_dict()

    def load_state_dict(self, data: dict[str, torch.Tensor]) -> None:
        """Restore from :meth:`state_dict`."""
        self.stats.load_state_dict(data)
