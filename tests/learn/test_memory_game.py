"""Known answer for the recurrent path: a cue seen only at step 0 must be recalled at step 1."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from toolkit.learn.config import LearnerConfig
from toolkit.learn.toy import CueGameBatch
from toolkit.learn.train import Trainer


def train(network: str, tmp_path) -> tuple[Trainer, float]:
    cfg = LearnerConfig(
        method="vdn", network=network, last_action_input=False, max_steps=2,
        replay_size=4096, batch_size=256, train_every=256, updates_per_train=2,
        learning_starts=512, epsilon_decay=1 / 30_000, epsilon_min=0.05, hidden=16,
        lr_decay=0.999, lr_min=0.001, gamma=0.9, checkpoint_every=10**6,
    )
    trainer = Trainer(cfg, CueGameBatch(128), tmp_path, seed=0)
    result = trainer.run(episodes=128 * 150, progress=False)
    return trainer, float(np.mean(result.returns[-512:]))


def recalls(trainer: Trainer, cue: int) -> bool:
    obs = torch.tensor([[[[cue, 1.0]] * 2, [[0.0, 0.0]] * 2, [[0.0, 0.0]] * 2]])
    with torch.no_grad():
        q = trainer.learner.agent.sequence(obs, torch.full((1, 3, 2), -1))
    return bool((q[0, 1].argmax(-1) == cue).all())


@pytest.mark.parametrize("network", ["gru", "mlp"])
def test_only_the_recurrent_network_remembers_the_cue(tmp_path, network: str) -> None:
    trainer, late_return = train(network, tmp_path)
    if network == "gru":
        # Optimum 1; ε = 0.05 per agent costs 0.025 in expectation.
        assert recalls(trainer, 0) and recalls(trainer, 1)
        assert late_return >= 0.93
    else:  # without memory the best expected return is 0.5
        assert not (recalls(trainer, 0) and recalls(trainer, 1))
        assert late_return <= 0.6
