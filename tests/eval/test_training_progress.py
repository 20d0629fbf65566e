"""The bench's training lines: read from the run folders as they grow, and silenced by
--no-progress."""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import pytest

from toolkit.cli.app import main
from toolkit.eval.training_progress import TrainingWatcher, describe

ROOT = Path(__file__).resolve().parents[2]
TINY = ROOT / "scenarios" / "tiny.yaml"


def _run_folder(root: Path, label: str, scenario: str, total: int) -> Path:
    run = root / "train" / label / scenario
    run.mkdir(parents=True)
    (run / "config.json").write_text(json.dumps({"episodes": total}))
    (run / "curve.csv").write_text("episode,team_return\n")
    (run / "eval.csv").write_text("episode,eval_return,eval_success\n")
    return run


def _add_rows(path: Path, rows: list[str]) -> None:
    with open(path, "a") as fh:
        fh.write("".join(r + "\n" for r in rows))


def test_the_watcher_follows_episodes_evaluations_and_the_end(tmp_path):
    now = [100.0]
    watcher = TrainingWatcher(tmp_path, clock=lambda: now[0])
    assert watcher.poll() == []
    run = _run_folder(tmp_path, "vdn", "paper", total=100)
    _add_rows(run / "curve.csv", [f"{k},1.0" for k in range(1, 11)])
    first, = watcher.poll()
    assert (first.label, first.scenario, first.done, first.total) == ("vdn", "paper", 10, 100)
    assert math.isnan(first.last_success) and math.isnan(first.eta_s)  # no rate seen yet
    now[0] += 30.0
    _add_rows(run / "curve.csv", [f"{k},1.0" for k in range(11, 31)])
    _add_rows(run / "eval.csv", ["20,5.0,0.25", "30,6.0,0.5"])
    second, = watcher.poll()
    assert second.done == 30 and second.last_success == 0.5
    assert second.eta_s == pytest.approx(70 * 30.0 / 20)  # 20 episodes in 30 s, 70 left
    assert describe(second) == (
        "train vdn on paper: 30/100 episodes, eval success 50%, ETA 1:45")
    (run / "trained.json").write_text("{}")
    third, = watcher.poll()
    assert third.finished and describe(third).endswith(", done")


def test_seed_folders_and_broken_configs(tmp_path):
    _run_folder(tmp_path, "qmix", "forest/seed3", total=8)
    broken = tmp_path / "train" / "idqn" / "paper"
    broken.mkdir(parents=True)
    (broken / "config.json").write_text("{not json")
    runs = TrainingWatcher(tmp_path).poll()
    assert [(r.label, r.scenario) for r in runs] == [("qmix", "forest/seed3")]


def test_no_progress_prints_plain_lines_only(monkeypatch, capsys, tmp_path):
    monkeypatch.setattr(sys, "argv", ["recon", "compare", "--scenario", str(TINY), "--methods",
                                      "sweep", "--seeds", "1", "--out", str(tmp_path / "c"),
                                      "--no-figures", "--no-progress"])
    with pytest.raises(SystemExit) as info:
        main()
        raise SystemExit(0)
    out = capsys.readouterr()
    assert int(info.value.code or 0) == 0, out.err
    assert "episodes run" in out.out
    assert "━" not in out.out + out.err  # no bar drawn


def test_each_poll_reads_only_the_rows_appended_since_the_last(tmp_path):
    """Rows already read are not read again: blanking the first hundred in place (no
    size change, far before the end) leaves the count where it was, as a reader that starts
    over each time would not."""
    run = _run_folder(tmp_path, "vdn", "paper", total=5000)
    _add_rows(run / "curve.csv", [f"{k},1.0" for k in range(1, 2001)])
    watcher = TrainingWatcher(tmp_path)
    assert watcher.poll()[0].done == 2000
    text = (run / "curve.csv").read_text()
    head = len("episode,team_return\n")
    early = len("".join(f"{k},1.0\n" for k in range(1, 101)))
    (run / "curve.csv").write_text(text[:head] + " " * early + text[head + early:])
    _add_rows(run / "curve.csv", ["2001,1.0", "2002,1.0"])
    _add_rows(run / "eval.csv", ["2002,4.0,0.75"])
    polled, = watcher.poll()
    assert polled.done == 2002 and polled.last_success == 0.75
    assert TrainingWatcher(tmp_path).poll()[0].done == 1902  # a fresh reader reads it all


def test_a_rewritten_or_truncated_file_is_read_again_from_the_start(tmp_path):
    run = _run_folder(tmp_path, "vdn", "paper", total=100)
    _add_rows(run / "curve.csv", [f"{k},1.0" for k in range(1, 41)])
    _add_rows(run / "eval.csv", ["20,5.0,0.25", "40,6.0,0.5"])
    watcher = TrainingWatcher(tmp_path)
    assert watcher.poll()[0].done == 40
    # a resumed run keeps the rows of its checkpoint and writes the file anew ...
    (run / "curve.csv").write_text("episode,team_return\n"
                                   + "".join(f"{k},2.0\n" for k in range(1, 31)))
    (run / "eval.csv").write_text("episode,eval_return,eval_success\n20,5.0,0.25\n")
    polled, = watcher.poll()
    assert (polled.done, polled.last_success) == (30, 0.25)
    # ... and a rewrite longer than what was read before is told from an append too
    (run / "curve.csv").write_text("episode,team_return\n"
                                   + "".join(f"{k},3.0\n" for k in range(1, 51)))
    assert watcher.poll()[0].done == 50
    (run / "curve.csv").unlink()
    assert watcher.poll()[0].done == 0


def test_a_row_still_being_written_counts_once_it_is_whole(tmp_path):
    run = _run_folder(tmp_path, "vdn", "paper", total=100)
    watcher = TrainingWatcher(tmp_path)
    with open(run / "eval.csv", "a") as fh:
        fh.write("10,5.0,0.2")  # no line end yet
    assert math.isnan(watcher.poll()[0].last_success)
    with open(run / "eval.csv", "a") as fh:
        fh.write("5\n")
    assert watcher.poll()[0].last_success == 0.25
