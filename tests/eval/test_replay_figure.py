"""The report's replay animation: the pipeline beside the most successful learner on the
same seed, embedded in its scenario's section."""

from __future__ import annotations

import re

import numpy as np
import pandas as pd
from handlogs import log_builder, straight_line
from PIL import Image

from toolkit.eval.figures import replay_methods
from toolkit.eval.report import write_report


def _rows(scenario: str, method: str, successes: list[int]) -> list[dict]:
    return [{"scenario": scenario, "method": method, "seed": k, "success": s,
             "value_detected": float(s)} for k, s in enumerate(successes)]


def _logs(build, seeds: dict[str, int]) -> dict:
    return {m: build([straight_line(2.0, 1.0, 9.0, 1.0)], seed=s) for m, s in seeds.items()}


def test_the_most_successful_learner_on_the_pipelines_seed_is_chosen():
    build = log_builder()
    df = pd.DataFrame(_rows("a", "classical", [1, 1]) + _rows("a", "sweep", [1, 1])
                      + _rows("a", "vdn", [1, 0]) + _rows("a", "qmix", [1, 1])
                      + _rows("a", "vdn-shield", [1, 1]) + _rows("a", "vdn-2000", [0, 0]))
    logs = _logs(build, {"classical": 0, "sweep": 0, "vdn": 0, "qmix": 0, "vdn-2000": 0})
    assert replay_methods(df, "a", logs) == ["classical", "qmix"]
    # a tie on success and value keeps the order of the methods
    logs = _logs(build, {"classical": 0, "vdn-shield": 0, "qmix": 0})
    assert replay_methods(df, "a", logs) == ["classical", "vdn-shield"]
    # the best learner's kept seed differs from the pipeline's: the next one that matches
    logs = _logs(build, {"classical": 0, "qmix": 1, "vdn": 0})
    assert replay_methods(df, "a", logs) == ["classical", "vdn"]
    # no pipeline, no learner: nothing; a learner alone: itself
    assert replay_methods(df, "a", _logs(build, {"sweep": 0})) == []
    assert replay_methods(df, "a", _logs(build, {"vdn": 0})) == ["vdn"]


def test_the_report_embeds_the_replay_gif(tmp_path):
    build = log_builder()
    rows = _rows("hand", "classical", [1]) + _rows("hand", "vdn", [0])
    full = []
    for row in rows:
        full.append({**row, "steps": 80, "sim_time_s": 8.0, "coverage": 0.3,
                     "targets_detected": 1, "targets_total": 2, "energy_J": 800.0,
                     "collisions": 0, "team_return": 1.0})
    pd.DataFrame(full).to_csv(tmp_path / "results.csv", index=False)
    for method in ("classical", "vdn"):
        log = build([straight_line(2.0, 1.0, 9.0, 1.0)], detect_time=np.array([3.0, np.nan]))
        log.save(tmp_path / "logs" / f"hand__{method}__seed0.npz")
    text = write_report(tmp_path, figures=True).read_text()
    assert "figures/hand_replay.gif" in re.findall(r"!\[[^\]]*\]\(([^)]+)\)", text)
    with Image.open(tmp_path / "figures" / "hand_replay.gif") as gif:
        assert gif.n_frames == 11  # 8 s at 8x real time and 10 fps: 0, 0.8, ..., 7.2, 8.0
        width, height = gif.size
    assert width > 1.6 * height  # two columns, top views only
