"""Mistakes that used to end in a traceback: each is one line naming what the user typed,
exit code 2, and nothing already written is lost; every verb with a read-only and with a
full --out says so in one line."""

from __future__ import annotations

import builtins
import errno
import io
import os
import sys
from pathlib import Path

import pytest
import yaml

from toolkit.cli.app import main
from toolkit.eval.results import read_results

ROOT = Path(__file__).resolve().parents[2]
TINY = ROOT / "scenarios" / "tiny.yaml"
VDN_CKPT = ROOT / "reports" / "checkpoints" / "vdn_paper_seed0.pt"


def _recon(monkeypatch, capsys, *args: str) -> tuple[int, list[str]]:
    monkeypatch.setattr(sys, "argv", ["recon", *args])
    with pytest.raises(SystemExit) as info:
        main()
        raise SystemExit(0)
    err = capsys.readouterr().err
    assert "Traceback" not in err
    return int(info.value.code or 0), [line for line in err.splitlines() if line.strip()]


def _one_error(monkeypatch, capsys, *args: str) -> str:
    code, lines = _recon(monkeypatch, capsys, *args)
    errors = [line for line in lines if line.startswith("error:")]
    assert code == 2 and len(errors) == 1, (code, lines)
    return errors[0]


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["compare", "--scenario", str(TINY), "--methods", "sweep=foo", "--out", "{tmp}/o"],
         "error: --methods: sweep=foo: sweep takes no argument (got sweep=foo)"),
        (["train", "--scenario", str(TINY), "--seed", "-1", "--out", "{tmp}/t"],
         "error: --seed: seed: must be in 0..4294967295"),
        (["show", "--scenario", str(TINY), "--method", "sweep", "--seed", "-1", "--out",
          "{tmp}/a.png"], "error: --seed: -: must be in 0..4294967295"),
        (["show", "--scenario", str(TINY), "--method", "sweep", "--out", "{tmp}/x.xyz"],
         "--out: -: unknown figure format '.xyz'"),
        (["compare", "--scenario", str(TINY), "--methods", "sweep", "--out", "{tmp}/file"],
         "file: --out: is a file, not a folder"),
        (["compare", "--scenario", str(TINY), "--methods", "sweep", "--out",
          "{tmp}/file/sub"], "file/sub: --out: a part of this path is a file, not a folder"),
        (["train", "--scenario", str(TINY), "--episodes", "1", "--out", "{tmp}/file"],
         "file: --out: is a file, not a folder"),
        (["compare", "--scenario", "{tmp}/nosuch.yaml", "--methods", "sweep", "--out",
          "{tmp}/o"], "error: --scenario: scenarios: no scenario file found"),
        (["compare", "--scenario", str(TINY), "--methods", "sweep", "--seeds", "0", "--out",
          "{tmp}/o"], "error: --seeds: seeds: must be a positive integer"),
        (["compare", "--scenario", str(TINY), "--methods", "vdn={tmp}", "--out", "{tmp}/o"],
         ": file: is a folder, not a checkpoint file"),
        (["compare", "--scenario", str(ROOT / "scenarios" / "paper.yaml"), "--methods",
          f"qmix={VDN_CKPT}", "--out", "{tmp}/o"],
         "checkpoint: holds a vdn learner (method vdn), not one for qmix; give a qmix "
         "checkpoint or use vdn="),
    ],
)
def test_a_mistake_is_one_line_naming_the_flag(monkeypatch, capsys, tmp_path, args, message):
    (tmp_path / "file").write_text("not a folder")
    line = _one_error(monkeypatch, capsys, *(a.replace("{tmp}", str(tmp_path)) for a in args))
    assert message in line, line


def _write_rows(path: Path, last_cell: str) -> None:
    """A results.csv of one finished compare whose last row's last cell is ``last_cell``."""
    lines = path.read_text().splitlines()
    head = lines[-1].rsplit(",", 1)[0]
    path.write_text("\n".join([*lines[:-1], f"{head},{last_cell}"]) + "\n")


@pytest.fixture(scope="module")
def finished(tmp_path_factory) -> Path:
    """A compare folder of one sweep episode on the tiny world."""
    from toolkit.eval.benchmark import run_benchmark
    from toolkit.eval.suite import suite_from_dict

    out = tmp_path_factory.mktemp("done") / "out"
    suite = suite_from_dict({"name": "d", "scenarios": [str(TINY)], "methods": ["sweep"],
                             "seeds": 1}, "d.yaml")
    run_benchmark(suite, out)
    return out


def test_a_row_with_a_cell_that_is_no_number_is_one_line_on_resume_and_report(
    monkeypatch, capsys, tmp_path, finished
):
    import shutil

    out = tmp_path / "out"
    shutil.copytree(finished, out)
    header = (out / "results.csv").read_text().splitlines()[0].split(",")
    lines = (out / "results.csv").read_text().splitlines()
    cells = lines[1].split(",")
    cells[header.index("brakes")] = ""
    (out / "results.csv").write_text("\n".join([lines[0], ",".join(cells)]) + "\n")
    line = _one_error(monkeypatch, capsys, "report", str(out), "--no-figures")
    assert line.endswith("results.csv: line 2, column brakes: '' is not an integer"), line
    suite = out / "s.yaml"
    suite.write_text(yaml.safe_dump({"name": "d", "scenarios": [str(TINY)],
                                     "methods": ["sweep"], "seeds": 1}))
    line = _one_error(monkeypatch, capsys, "bench", "--suite", str(suite), "--out", str(out),
                      "--resume", "--no-figures")
    assert "line 2, column brakes: '' is not an integer" in line


def _refuse_writes(monkeypatch, folder: Path, code: int, os_level: bool) -> None:
    """Writes under ``folder`` fail with ``code`` (EROFS: also creating folders and the
    lock file; ENOSPC: the file writes that Python's ``open`` makes)."""
    base = str(folder)
    reason = os.strerror(code)

    def under(path: object) -> bool:
        return isinstance(path, (str, os.PathLike)) and os.path.abspath(path).startswith(base)

    real_open, real_os_open, real_mkdir = builtins.open, os.open, os.mkdir

    def fake_open(file, mode="r", *args, **kwargs):
        if under(file) and any(c in mode for c in "wax+"):
            raise OSError(code, reason, os.fspath(file))
        return real_open(file, mode, *args, **kwargs)

    def fake_os_open(path, flags, *args, **kwargs):
        if under(path) and flags & (os.O_WRONLY | os.O_RDWR | os.O_CREAT):
            raise OSError(code, reason, os.fspath(path))
        return real_os_open(path, flags, *args, **kwargs)

    def fake_mkdir(path, *args, **kwargs):
        if under(path):
            raise OSError(code, reason, os.fspath(path))
        return real_mkdir(path, *args, **kwargs)

    monkeypatch.setattr(builtins, "open", fake_open)
    monkeypatch.setattr(io, "open", fake_open)
    if os_level:
        monkeypatch.setattr(os, "open", fake_os_open)
        monkeypatch.setattr(os, "mkdir", fake_mkdir)


@pytest.mark.parametrize("verb", ["bench", "compare", "train", "report", "show"])
@pytest.mark.parametrize("code", [errno.EROFS, errno.ENOSPC], ids=["read-only", "full"])
def test_every_verb_with_an_out_that_takes_no_writes_says_so_in_one_line(
    monkeypatch, capsys, tmp_path, finished, verb, code
):
    import shutil

    place = tmp_path / "place"
    place.mkdir()
    suite = tmp_path / "s.yaml"
    suite.write_text(yaml.safe_dump({"name": "d", "scenarios": [str(TINY)],
                                     "methods": ["sweep"], "seeds": 1}))
    args = {
        "bench": ["bench", "--suite", str(suite), "--out", str(place / "o"), "--no-figures"],
        "compare": ["compare", "--scenario", str(TINY), "--methods", "sweep", "--seeds", "1",
                    "--out", str(place / "o"), "--no-figures"],
        "train": ["train", "--scenario", str(TINY), "--episodes", "1", "--out",
                  str(place / "o"), "--no-progress"],
        "report": ["report", str(place / "o"), "--no-figures"],
        "show": ["show", "--scenario", str(TINY), "--method", "sweep", "--out",
                 str(place / "o" / "a.png")],
    }[verb]
    if verb == "report":
        shutil.copytree(finished, place / "o")
    before = read_results(place / "o" / "results.csv")
    _refuse_writes(monkeypatch, place, code, os_level=code == errno.EROFS)
    line = _one_error(monkeypatch, capsys, *args)
    assert os.strerror(code) in line and str(place) in line, line
    monkeypatch.undo()
    assert read_results(place / "o" / "results.csv") == before  # nothing written is lost
