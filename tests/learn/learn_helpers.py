"""Constants shared by the learner tests (imported by name: tests/learn is on sys.path)."""

from __future__ import annotations

from pathlib import Path

import torch

ROOT = Path(__file__).resolve().parents[2]
TINY = ROOT / "scenarios" / "tiny.yaml"

#: Small-budget options: 2 copies, learning from the second round, checkpoints and greedy
#: evaluations (2 episodes) every round.
TINY_OPTIONS = (
    "num_envs=2", "checkpoint_every=2", "learning_starts=60", "train_every=40",
    "batch_size=64", "updates_per_train=2", "hidden=32", "eval_every=2", "eval_episodes=2",
)


def assert_same_segments(a: Path, b: Path) -> None:
    """Both runs hold the same replay segment files with the same episodes."""
    names = sorted(p.name for p in (a / "replay").iterdir())
    assert names == sorted(p.name for p in (b / "replay").iterdir()) and names
    for name in names:
        sa = torch.load(a / "replay" / name, weights_only=True)
        sb = torch.load(b / "replay" / name, weights_only=True)
        assert sa.keys() == sb.keys()
        for key, value in sa.items():
            if isinstance(value, torch.Tensor):
                assert torch.equal(value, sb[key]), (name, key)
