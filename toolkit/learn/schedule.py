"""Pure functions of a run's counters: environment seeds, exploration and learning rate."""

from __future__ import annotations

import numpy as np

from toolkit.learn.config import LearnerConfig


def episode_seed(seed: int, episode: int) -> int:
    """Environment seed of the round starting at episode ``episode`` (0-based) of a run
    seeded ``seed``; the env derives each copy's episode from it."""
    return int(np.random.SeedSequence([seed, episode]).generate_state(1)[0] >> 1)


def train_env_seed(seed: int, episode: int, num_envs: int) -> int:
    """Environment seed of training episode ``episode`` (0-based) of a run seeded ``seed``
    with ``num_envs`` copies: lock-step runs it as copy ``episode % num_envs`` of the round
    starting at ``episode - episode % num_envs``, which seeds that copy
    ``episode_seed(seed, round start) + episode % num_envs``."""
    copy = episode % num_envs
    return episode_seed(seed, episode - copy) + copy


def eval_seed(seed: int, round_index: int) -> int:
    """Environment seed of greedy-evaluation round ``round_index`` of a run seeded ``seed``
    (the same rounds at every evaluation, none of them a training round's seed)."""
    return int(np.random.SeedSequence([seed, 2**32 - 1, round_index]).generate_state(1)[0] >> 1)


def eval_env_seed(seed: int, episode: int, num_envs: int) -> int:
    """Environment seed of greedy-evaluation episode ``episode`` (copy ``episode %
    num_envs`` of evaluation round ``episode // num_envs``)."""
    return eval_seed(seed, episode // num_envs) + episode % num_envs


def epsilon_at(cfg: LearnerConfig, env_steps: int) -> float:
    """ε after ``env_steps`` environment steps (linear decay, floored)."""
    return max(cfg.epsilon_min, cfg.epsilon_max - cfg.epsilon_decay * env_steps)


def lr_at(cfg: LearnerConfig, episodes: int) -> float:
    """Learning rate after ``episodes`` finished episodes (per-episode decay, floored)."""
    return max(cfg.lr_min, cfg.lr * cfg.lr_decay**episodes)
