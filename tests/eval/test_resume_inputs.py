"""Resume checks what it resumes: a bench folder records its inputs' digests (scenario files,
checkpoints, code version); a changed one is refused naming the file, and with
--allow-changed the run goes on and the report says so."""

from __future__ import annotations

import shutil
import sys
from pathlib import Path

import pytest
import yaml

from toolkit import input_digests
from toolkit.cli.app import main
from toolkit.errors import ConfigError
from toolkit.eval.benchmark import run_benchmark
from toolkit.eval.results import read_results
from toolkit.eval.suite import load_suite

ROOT = Path(__file__).resolve().parents[2]
TINY = ROOT / "scenarios" / "tiny.yaml"
CKPT = ROOT / "reports" / "checkpoints" / "vdn_paper_seed0.pt"


def _suite(folder: Path, seeds: int = 2) -> Path:
    scenario = folder / "tiny.yaml"
    scenario.write_text(TINY.read_text())
    path = folder / "s.yaml"
    path.write_text(yaml.safe_dump({"name": "s", "scenarios": [str(scenario)],
                                    "methods": ["sweep"], "seeds": seeds}))
    return path


def _episode(task):
    """A stand-in episode whose ``steps`` is the scenario file's length (so an edit shows)."""
    from toolkit.eval.metrics import COLUMNS

    row = {c: 0.0 for c in COLUMNS}
    row.update(scenario=task.scenario, method=task.label, seed=task.seed, status="ok",
               reason="", steps=len(Path(task.scenario_path).read_text()))
    for c in ("targets_detected", "targets_total", "high_detected", "high_total",
              "low_detected", "low_total", "collisions", "out_of_bounds", "success",
              "fallbacks", "interventions", "brakes", "rescues", "clock_stops"):
        row[c] = 0
    return row


def test_a_scenario_edited_before_resume_is_refused_naming_it(tmp_path):
    suite_file = _suite(tmp_path)
    out = tmp_path / "out"
    run_benchmark(load_suite(suite_file), out, fn=_episode, limit=1)
    scenario = tmp_path / "tiny.yaml"
    scenario.write_text(scenario.read_text() + "\n# edited\n")
    rows = read_results(out / "results.csv")
    with pytest.raises(ConfigError) as info:
        run_benchmark(load_suite(suite_file), out, fn=_episode, resume=True)
    assert info.value.file.endswith("tiny.yaml") and info.value.field == "--resume"
    assert "changed since this folder's run began" in info.value.reason
    assert "--allow-changed" in info.value.reason
    assert read_results(out / "results.csv") == rows  # nothing ran, nothing was lost

    notes: list[str] = []
    run = run_benchmark(load_suite(suite_file), out, fn=_episode, resume=True,
                        allow_changed=True, say=notes.append)
    assert run.ran == 1 and any("inputs changed" in n for n in notes)
    steps = sorted(r["steps"] for r in read_results(out / "results.csv"))
    assert steps[0] != steps[1]  # the mixed versions the report must warn about
    changed = input_digests.changed_inputs(out)
    assert len(changed) == 1 and changed[0]["what"].startswith("scenario ")
    assert Path(changed[0]["path"]).resolve() == scenario.resolve()
    # the change is accepted once: a later resume from the same inputs goes on quietly
    run_benchmark(load_suite(suite_file), out, fn=_episode, resume=True)


def test_the_report_marks_a_run_resumed_from_changed_inputs(tmp_path, monkeypatch, capsys):
    suite_file = _suite(tmp_path, seeds=1)
    out = tmp_path / "out"
    run_benchmark(load_suite(suite_file), out, fn=_episode)
    monkeypatch.setattr(input_digests, "code_version", lambda: "9.9+changedcode")
    with pytest.raises(ConfigError, match="code changed since this folder's run began"):
        run_benchmark(load_suite(suite_file), out, fn=_episode, resume=True)
    run_benchmark(load_suite(suite_file), out, fn=_episode, resume=True, allow_changed=True)
    monkeypatch.setattr(sys, "argv", ["recon", "report", str(out), "--no-figures"])
    with pytest.raises(SystemExit) as info:
        main()
        raise SystemExit(0)
    assert info.value.code in (0, None)
    report = (out / "report.md").read_text()
    assert "## Inputs changed during the run" in report
    assert "- code (toolkit, baselines):" in report and "→ 9.9+changedcode," in report


def test_a_changed_checkpoint_is_refused_and_allow_changed_needs_resume(
    tmp_path, monkeypatch, capsys
):
    ckpt = tmp_path / "vdn.pt"
    shutil.copy(CKPT, ckpt)
    suite_file = tmp_path / "s.yaml"
    suite_file.write_text(yaml.safe_dump({"name": "s", "scenarios": ["paper"],
                                          "methods": [f"vdn={ckpt}"], "seeds": 1}))
    out = tmp_path / "out"
    run_benchmark(load_suite(suite_file), out, fn=_episode)
    ckpt.write_bytes(ckpt.read_bytes() + b"\0")
    with pytest.raises(ConfigError, match="checkpoint of vdn changed") as info:
        run_benchmark(load_suite(suite_file), out, fn=_episode, resume=True)
    assert info.value.file == str(ckpt)
    monkeypatch.setattr(sys, "argv", ["recon", "bench", "--suite", str(suite_file), "--out",
                                      str(tmp_path / "new"), "--allow-changed"])
    with pytest.raises(SystemExit) as exit_info:
        main()
    assert exit_info.value.code == 2
    assert "--allow-changed: flag: only goes with --resume" in capsys.readouterr().err
