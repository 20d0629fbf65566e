"""Training dashboards: TensorBoard event files hold every scalar of curve.csv and eval.csv,
read back with TensorBoard's own reader, and a resumed run logs each episode once."""

from __future__ import annotations

from pathlib import Path

import pytest
from learn_helpers import TINY_OPTIONS, logged_run, logged_scalars

from toolkit.errors import ConfigError
from toolkit.learn.loggers import open_sink
from toolkit.learn.run import resume_training, start_training
from toolkit.learn.train import CURVE_CSV

event_accumulator = pytest.importorskip(
    "tensorboard.backend.event_processing.event_accumulator")


def _events(run: Path) -> dict[str, list[tuple[int, float]]]:
    acc = event_accumulator.EventAccumulator(str(run / "tensorboard"),
                                             size_guidance={event_accumulator.SCALARS: 0})
    acc.Reload()
    return {tag: [(e.step, e.value) for e in acc.Scalars(tag)] for tag in acc.Tags()["scalars"]}


def _assert_same(got, expected) -> None:
    assert set(got) == set(expected)
    for tag, points in expected.items():
        assert [s for s, _ in got[tag]] == [s for s, _ in points], tag
        # TensorBoard stores scalars as float32: compare at float32's resolution.
        for (_, a), (_, b) in zip(got[tag], points, strict=True):
            assert a == pytest.approx(b, rel=2e-7, abs=1e-30), tag


def test_tensorboard_holds_every_logged_scalar(tmp_path, tiny_scenario):
    run = tmp_path / "run"
    expected = logged_run(run, tiny_scenario, "tensorboard")
    _assert_same(_events(run), expected)


def test_a_resumed_run_logs_each_episode_once(tmp_path, tiny_scenario):
    run = tmp_path / "run"
    options = (*TINY_OPTIONS, "logger=tensorboard", "checkpoint_every=2")
    start_training("vdn", run, scenario=tiny_scenario, episodes=6, seed=0, progress=False,
                   overrides=options, stop_after=3)
    resume_training(run, progress=False)
    got = _events(run)
    assert [s for s, _ in got["curve/team_return"]] == list(range(1, 7))
    returns = logged_scalars(run / CURVE_CSV, "curve")["curve/team_return"]
    _assert_same({"curve/team_return": got["curve/team_return"]},
                 {"curve/team_return": returns})


def test_an_unknown_logger_is_refused(tmp_path):
    with pytest.raises(ConfigError, match="unknown logger 'nope'"):
        open_sink("nope", tmp_path, "x", {})
    assert open_sink("csv", tmp_path, "x", {}) is None
