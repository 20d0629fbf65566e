"""What a training run says about itself: the resolved config on --resume too, and the
model-selection fallback on an env without a success measure."""

from __future__ import annotations

from learn_helpers import TINY_OPTIONS

from toolkit.learn.config import LearnerConfig
from toolkit.learn.describe import describe_config
from toolkit.learn.run import resume_training, start_training


def test_resume_prints_the_resolved_config_it_goes_on_with(tmp_path, tiny_scenario) -> None:
    out = tmp_path / "run"
    first: list[str] = []
    start_training("vdn", out, scenario=tiny_scenario, episodes=8, seed=0,
                   overrides=(*TINY_OPTIONS, "gamma=0.97"), progress=False, stop_after=6,
                   echo=first.append)
    again: list[str] = []
    resume_training(out, progress=False, echo=again.append)
    assert again[0].startswith(f"resuming {out}") and again[0].endswith("to 8 episodes")
    assert again[1:] == first  # the same options, with the same sources
    assert any(line.split()[:3] == ["gamma", "=", "0.97"] for line in again)


def test_select_on_success_falls_back_to_the_return_with_a_note_off_recon() -> None:
    cfg = LearnerConfig(select_on="success", eval_every=10)
    note = "note: select_on = 'success', but this env defines no success measure"
    assert any(line.startswith(note) for line in describe_config(cfg, {}, True, "epymarl"))
    assert not any(line.startswith("note:") for line in describe_config(cfg, {}, False, "paper"))
    chosen = LearnerConfig(select_on="return", eval_every=10)
    assert not any(line.startswith("note:")
                   for line in describe_config(chosen, {}, True, "epymarl"))
