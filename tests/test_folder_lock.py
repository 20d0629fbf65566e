"""One writer per output folder: a second process is refused with the holder's PID and
command, and the lock of a killed process is taken over."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from toolkit.errors import ConfigError
from toolkit.folder_lock import LOCK_FILE, folder_lock, holder, is_locked_here

ROOT = Path(__file__).resolve().parents[1]
HOLD = (
    "import sys, time\n"
    "from toolkit.folder_lock import folder_lock\n"
    "with folder_lock(sys.argv[1]):\n"
    "    print('locked', flush=True)\n"
    "    sys.stdin.readline()\n"
)


def _holder_process(folder: Path) -> subprocess.Popen:
    """A second real process that holds the lock of ``folder`` until its stdin closes."""
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    proc = subprocess.Popen([sys.executable, "-c", HOLD, str(folder), "--tag", "holder"],
                            stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, env=env)
    assert proc.stdout is not None and proc.stdout.readline().strip() == "locked"
    return proc


def test_a_second_process_is_refused_naming_the_holder_and_takes_over_once_it_is_killed(
    tmp_path,
):
    folder = tmp_path / "out"
    proc = _holder_process(folder)
    try:
        with pytest.raises(ConfigError) as info, folder_lock(folder):
            pass
        message = str(info.value)
        assert f"PID {proc.pid}" in message and "--tag holder" in message
        assert "\n" not in message
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait()
    assert holder(folder)["pid"] == proc.pid  # the dead holder's note is still there
    with folder_lock(folder):  # ... and its lock is taken over
        assert holder(folder)["pid"] == os.getpid()
        assert is_locked_here(folder)
    assert not is_locked_here(folder)


def test_the_lock_is_reentrant_within_one_process_and_released_after(tmp_path):
    folder = tmp_path / "out"
    with folder_lock(folder), folder_lock(folder / "." ):
        assert (folder / LOCK_FILE).is_file()
    proc = _holder_process(folder)  # released: another process gets it
    proc.communicate("")
    assert proc.returncode == 0


def test_a_file_or_an_unwritable_place_is_one_error_naming_the_flag(tmp_path, monkeypatch):
    file = tmp_path / "plain"
    file.write_text("x")
    with pytest.raises(ConfigError, match="--out: is a file, not a folder"), folder_lock(file):
        pass
    with pytest.raises(ConfigError, match="a part of this path is a file"), \
            folder_lock(file / "sub"):
        pass

    real_open = os.open

    def read_only(path, *args, **kwargs):
        if str(path).endswith(LOCK_FILE):
            raise OSError(30, "Read-only file system", str(path))
        return real_open(path, *args, **kwargs)

    monkeypatch.setattr(os, "open", read_only)
    with pytest.raises(ConfigError, match="DIR: cannot write here: Read-only file system"), \
            folder_lock(tmp_path / "ro", "DIR"):
        pass


def test_train_bench_and_report_are_refused_while_another_process_writes_the_folder(
    tmp_path,
):
    from toolkit.eval.benchmark import run_benchmark
    from toolkit.eval.report import write_report
    from toolkit.eval.suite import suite_from_dict
    from toolkit.learn.run import resume_training, start_training

    folder = tmp_path / "out"
    proc = _holder_process(folder)
    tiny = ROOT / "scenarios" / "tiny.yaml"
    suite = suite_from_dict({"name": "s", "scenarios": [str(tiny)], "methods": ["sweep"],
                             "seeds": 1}, "s.yaml")
    try:
        for write in (
            lambda: start_training("vdn", folder, scenario=tiny, episodes=1, progress=False),
            lambda: resume_training(folder, progress=False),
            lambda: run_benchmark(suite, folder, resume=True),
            lambda: write_report(folder),
        ):
            with pytest.raises(ConfigError, match=f"in use by PID {proc.pid}"):
                write()
    finally:
        proc.communicate("")
    assert sorted(p.name for p in folder.iterdir()) == [LOCK_FILE]  # nothing was written
