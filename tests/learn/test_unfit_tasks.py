"""Foreign tasks that do not fit: one clear line before anything is allocated or trained.

Image observations are refused by their shape; a replay larger than the available memory is
refused before its arrays exist, naming the observation size, the replay size and the bytes;
a zero-sum task trains with a warning that a team return is 0 whatever the agents do.
"""

from __future__ import annotations

import numpy as np
import pytest
from cli_driver import run_recon as _recon
from unfit_envs import cooperative_task, image_task, zero_sum_task

from toolkit.errors import ConfigError
from toolkit.learn.adapters import PettingZooAdapter
from toolkit.learn.buffer import EpisodeReplay, check_replay_fits, replay_bytes


def test_image_observations_are_refused_by_shape() -> None:
    with pytest.raises(ConfigError, match=r"not supported: image observations \(shape "
                                          r"\(64, 48, 3\), uint8\)"):
        PettingZooAdapter(image_task(), None)


def test_the_replay_estimate_is_what_the_arrays_take() -> None:
    args = (7, 11, 3, 5, 13)
    replay = EpisodeReplay(*args, np.random.default_rng(0), n_actions=4)
    held = sum(getattr(replay, name).nbytes for name in replay._arrays)
    assert replay_bytes(*args, n_actions=4) == held
    assert check_replay_fits(*args, n_actions=4, available=held) == held


def test_a_replay_larger_than_memory_is_refused_with_the_sizes_and_a_fix() -> None:
    # pistonball's 457 × 120 × 3 images, 20 pistons, 125 cycles, 100 000 transitions
    with pytest.raises(ConfigError) as info:
        check_replay_fits(800, 125, 20, 457 * 120 * 3, 20 * 457 * 120 * 3, available=2**34)
    text = str(info.value)
    assert text.startswith("replay: replay_episodes: the replay needs 2.41 TiB")
    assert "observation 164520" in text and "800 episodes of 125 steps" in text
    assert "16 GiB of memory available" in text
    assert "replay_episodes to at most 2 " in text  # 2 episodes of 3.3 GB in half of 16 GiB


def test_train_on_a_task_that_does_not_fit_is_one_line_and_exit_2(monkeypatch, capsys,
                                                                   tmp_path) -> None:
    huge_replay = ("--set", f"replay_episodes={10**15}")
    for factory, options in (("unfit_envs:image_task", ()),
                             ("unfit_envs:cooperative_task", huge_replay)):
        code, _, err = _recon(monkeypatch, capsys, "train", "--method", "vdn", "--env", factory,
                              "--episodes", "2", "--out", str(tmp_path / factory[-10:]),
                              *options)
        lines = err.strip().splitlines()
        assert code == 2 and len(lines) == 1 and lines[0].startswith("error: "), err
        assert "image observations" in err or "the replay needs" in err


def _play(env: PettingZooAdapter, episodes: int) -> None:
    rng = np.random.default_rng(0)
    for ep in range(episodes):
        env.reset(ep)
        while True:
            result = env.step(rng.integers(0, 3, size=(1, 2)))
            if result.terminated[0] or result.truncated[0]:
                break


def test_a_zero_sum_task_is_warned_about_once(capsys) -> None:
    game = PettingZooAdapter(zero_sum_task(), None)
    _play(game, 3)
    err = capsys.readouterr().err
    assert game.zero_sum is True
    assert err.count("warning: the agents' rewards sum to zero at every step") == 1
    team = PettingZooAdapter(cooperative_task(), None)
    _play(team, 3)
    assert team.zero_sum is False and capsys.readouterr().err == ""
