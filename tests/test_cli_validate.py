"""``recon validate``: one line per file, exit 0 when all are valid, 2 (no traceback) otherwise."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _recon(*args: str) -> subprocess.CompletedProcess[str]:
    """Run the CLI as a user would, from the repository root."""
    return subprocess.run(
        [sys.executable, "-m", "toolkit.cli.app", *args],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )


def test_valid_files_exit_zero() -> None:
    result = _recon("validate", "scenarios/paper.yaml", "scenarios/tiny.yaml")
    assert result.returncode == 0, result.stderr
    assert result.stdout.splitlines() == [
        "ok  scenarios/paper.yaml  (3 UAVs, 2 targets, 3 obstacles)",
        "ok  scenarios/tiny.yaml  (2 UAVs, 1 target, 1 obstacle)",
    ]
    assert result.stderr == ""


def test_invalid_file_exits_two_after_checking_all(tmp_path: Path) -> None:
    missing = tmp_path / "missing.yaml"
    bad = "tests/data/bad_scenarios/target_in_obstacle.yaml"
    result = _recon("validate", bad, str(missing), "scenarios/tiny.yaml")
    assert result.returncode == 2
    assert "Traceback" not in result.stderr
    # the valid file after the bad ones is still checked
    assert result.stdout.splitlines() == ["ok  scenarios/tiny.yaml  (2 UAVs, 1 target, 1 obstacle)"]
    assert result.stderr.splitlines() == [
        f"error: {bad}: targets[0].position: lies inside obstacle 'shed'",
        f"error: {missing}: <file>: no such file",
    ]


def test_no_file_is_a_usage_error() -> None:
    result = _recon("validate")
    assert result.returncode == 2
    assert "Traceback" not in result.stderr
    assert "Missing argument" in result.stderr


def test_suite_files_are_checked_with_their_scenarios_and_methods(tmp_path: Path) -> None:
    (tmp_path / "missing_scenario.yaml").write_text(
        "name: s\nscenarios: [no_such_world]\nmethods: [sweep]\nseeds: 1\n")
    (tmp_path / "bad_method.yaml").write_text(
        f"name: s\nscenarios: [{ROOT / 'scenarios' / 'tiny.yaml'}]\n"
        "methods: [sweep, no_such_method]\nseeds: 2\n")
    result = _recon("validate", "scenarios/suites/quick.yaml",
                    str(tmp_path / "missing_scenario.yaml"), str(tmp_path / "bad_method.yaml"))
    assert result.returncode == 2
    assert "Traceback" not in result.stderr
    assert result.stdout.splitlines() == [
        "ok  scenarios/suites/quick.yaml  (suite quick, 3 scenarios, 5 methods (2 trained), "
        "5 seeds)"]
    errors = result.stderr.splitlines()
    assert errors[0] == (f"error: {tmp_path / 'missing_scenario.yaml'}: scenarios.0: no "
                         "scenario file found for 'no_such_world'")
    assert len(errors) == 2 and "no_such_method" in errors[1]


def test_a_family_suite_s_checkpoints_are_checked_too(tmp_path: Path) -> None:
    suite = tmp_path / "family_suite.yaml"
    suite.write_text("name: s\nfamilies: [{family: clutter, draws: 1, split: test}]\n"
                     f"methods: [sweep, {{name: vdn, checkpoint: {tmp_path / 'none.pt'}}}]\n"
                     "seeds: 1\n")
    result = _recon("validate", str(suite))
    assert result.returncode == 2
    assert "Traceback" not in result.stderr
    assert result.stderr.splitlines() == [f"error: {tmp_path / 'none.pt'}: file: no such "
                                          "checkpoint file"]
