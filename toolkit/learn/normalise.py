"""Running mean and variance of a stream (Chan et al.'s parallel update), for rewards."""

from __future__ import annotations

import torch


class RunningMeanStd:
    """Mean and variance of every value seen so far, updated batch by batch.

    Starts as EPyMARL's ``RunningMeanStd`` does: mean 0, variance 1, a prior count of 1e-4,
    so the first batch all but replaces the prior.
    """

    def __init__(self, epsilon: float = 1e-4) -> None:
        self.mean = torch.zeros((), dtype=torch.float64)
        self.var = torch.ones((), dtype=torch.float64)
        self.count = torch.tensor(epsilon, dtype=torch.float64)

    def update(self, values: torch.Tensor) -> None:
        """Fold the values of a batch (any shape) into the running moments."""
        x = values.detach().to(torch.float64).reshape(-1)
        if x.numel() == 0:
            return
        b_mean, b_var, b_count = x.mean(), x.var(unbiased=False), float(x.numel())
        delta = b_mean - self.mean
        total = self.count + b_count
        m2 = self.var * self.count + b_var * b_count + delta.pow(2) * self.count * b_count / total
        self.mean = self.mean + delta * b_count / total
        self.var = m2 / total
        self.count = total

    def standardise(self, values: torch.Tensor) -> torch.Tensor:
        """(values − mean) / std, in the values' dtype (std floored at 1e-8)."""
        std = self.var.sqrt().clamp(min=1e-8)
        return ((values.to(torch.float64) - self.mean) / std).to(values.dtype)

    def state_dict(self) -> dict[str, torch.Tensor]:
        """The three moments as tensors."""
        return {"mean": self.mean.clone(), "var": self.var.clone(), "count": self.count.clone()}

    def load_state_dict(self, data: dict[str, torch.Tensor]) -> None:
        """Restore from :meth:`state_dict`."""
        self.mean = data["mean"].to(torch.float64).clone()
        self.var = data["var"].to(torch.float64).clone()
        self.count = data["count"].to(torch.float64).clone()
