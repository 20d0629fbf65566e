"""The bench/compare/report/show verbs: outputs on good input, exit 2 and one line on bad."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
from cli_driver import run_recon as _recon

from toolkit.eval.results import read_results

ROOT = Path(__file__).resolve().parents[2]
TINY = ROOT / "scenarios" / "tiny.yaml"
QUICK = ROOT / "scenarios" / "suites" / "quick.yaml"


def test_compare_report_and_show_write_their_files(monkeypatch, capsys, tmp_path):
    out = tmp_path / "cmp"
    code, stdout, _ = _recon(monkeypatch, capsys, "compare", "--scenario", str(TINY),
                             "--methods", "sweep", "--seeds", "2", "--out", str(out),
                             "--no-figures")
    assert code == 0, stdout
    rows = read_results(out / "results.csv")
    assert [(r["method"], r["seed"]) for r in rows] == [("sweep", 0), ("sweep", 1)]
    assert (out / "report.md").read_text().startswith("# Benchmark report: compare-tiny")
    assert (out / "logs" / "tiny__sweep__seed0.npz").is_file()

    (out / "report.md").unlink()
    code, _, _ = _recon(monkeypatch, capsys, "report", str(out), "--no-figures")
    assert code == 0 and (out / "report.md").is_file() and (out / "summary.csv").is_file()

    fig = tmp_path / "one.png"
    code, _, _ = _recon(monkeypatch, capsys, "show", "--scenario", str(TINY), "--method",
                        "sweep", "--seed", "1", "--out", str(fig))
    assert code == 0 and fig.stat().st_size > 10_000


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["bench", "--suite", "nope.yaml", "--out", "x"], "nope.yaml: <file>: no such file"),
        (["compare", "--scenario", str(TINY), "--methods", "sweep,warp", "--out", "x"],
         "unknown method 'warp'"),
        (["compare", "--scenario", str(TINY), "--methods", "sweep", "--out", "x",
          "--workers", "0"], "workers: must be >= 1"),
        (["show", "--scenario", str(TINY), "--method", "vdn", "--out", "x.png"],
         "vdn needs a checkpoint"),
        (["report", "no/such/dir"], "no such benchmark directory"),
        (["bench", "--suite", str(QUICK), "--out", "x", "--only", "sweep,warp"],
         "--only: warp: not a method of suite 'quick'"),
        (["bench", "--suite", str(QUICK), "--out", "x", "--only", ","],
         "--only: labels: names no method label"),
        (["compare", "--scenario", str(TINY), "--methods", "vdn=junk.pt", "--out", "x"],
         "junk.pt: file: corrupted, truncated or unsafe checkpoint"),
        (["bench", "--suite", "broken_suite.yaml", "--out", "x"],
         "broken.yaml: line 2, column 1: malformed YAML"),
    ],
)
def test_bad_input_exits_2_with_one_line(monkeypatch, capsys, tmp_path, args, message):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "junk.pt").write_text("not a checkpoint")
    (tmp_path / "broken.yaml").write_text("name: [broken\n:\n")
    (tmp_path / "broken_suite.yaml").write_text(
        "name: b\nscenarios: [broken.yaml]\nmethods: [sweep]\nseeds: 1\n"
    )
    code, _, err = _recon(monkeypatch, capsys, *args)
    assert code == 2
    assert message in err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err
    assert not (tmp_path / "x").exists()  # nothing written before the input was refused


def test_refuses_a_non_empty_out_dir_without_resume(tmp_path):
    (tmp_path / "old.txt").write_text("keep me")
    proc = subprocess.run(
        [sys.executable, "-m", "toolkit.cli.app", "compare", "--scenario", str(TINY),
         "--methods", "sweep", "--seeds", "1", "--out", str(tmp_path)],
        capture_output=True, text=True, cwd=ROOT, timeout=120,
    )
    assert proc.returncode == 2
    assert "not empty" in proc.stderr and "Traceback" not in proc.stderr
    assert (tmp_path / "old.txt").read_text() == "keep me"


def test_compare_labels_a_method_given_twice(monkeypatch, capsys, tmp_path):
    out = tmp_path / "twice"
    code, _, _ = _recon(monkeypatch, capsys, "compare", "--scenario", str(TINY), "--methods",
                        "sweep,sweep", "--seeds", "1", "--out", str(out), "--no-figures")
    assert code == 0
    assert sorted(r["method"] for r in read_results(out / "results.csv")) == ["sweep-1",
                                                                             "sweep-2"]
