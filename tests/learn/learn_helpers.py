"""Constants shared by the learner tests (imported by name: tests/learn is on sys.path)."""

from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
TINY = ROOT / "scenarios" / "tiny.yaml"

#: Small-budget options: 2 copies, learning from the second round, checkpoints and greedy
#: evaluations (2 episodes) every round.
TINY_OPTIONS = (
    "num_envs=2", "checkpoint_every=2", "learning_starts=60", "train_every=40",
    "batch_size=64", "updates_per_train=2", "hidden=32", "eval_every=2", "eval_episodes=2",
)
