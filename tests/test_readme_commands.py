"""Every ``recon`` command the README shows, run as written in a venv of the built wheel.

The venv holds the wheel, installed non-editable, and what it pulls in with
``constraints.txt`` (no test extras, so no ray and no click), which is what a user gets from
``pip install``; the commands run in a folder outside the checkout, laid out by
``recon init``. A module that the code imports but ``pyproject.toml`` does not declare fails
here, and so does a file the wheel lacks or a usage error that ends in a traceback. The
commands are the README's own, read from its verb table; the only edits are smaller counts
(episodes, seeds, and suites cut to their first two scenarios) and a stand-in for the
README's placeholder module ``mypkg.envs:make_env``.

The venv is ``$RECON_BASE_VENV`` (``make test`` builds it, outside the checkout, with the
wheel of this checkout) or ``.venv-base`` in the repository (built here when missing).
"""

from __future__ import annotations

import ast
import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
BASE_VENV = ROOT / os.environ.get("RECON_BASE_VENV", ".venv-base")  # relative: to the repo
VERBS = ("validate", "train", "bench", "compare", "report", "show", "perf", "scenarios", "init",
         "warmup", "evaluate", "generate")
SMALL_EPISODES = "3"


def readme_commands() -> list[str]:
    """The ``recon ...`` code spans of the README's verb table, in order."""
    table = README.read_text().split("## The `recon` command", 1)[1].split("\n## ", 1)[0]
    rows = [line for line in table.splitlines() if line.startswith("| `")]
    return [span for row in rows for span in re.findall(r"`(recon [^`]+)`", row)]


def base_python() -> Path:
    """The base venv's python, built from the base install when missing."""
    python = BASE_VENV / "bin" / "python"
    if not (BASE_VENV / "bin" / "recon").exists():
        subprocess.run([sys.executable, "-m", "venv", str(BASE_VENV)], check=True)
        dist = BASE_VENV / "dist"
        subprocess.run([str(python), "-m", "pip", "wheel", "-q", "--no-deps", "-w", str(dist),
                        str(ROOT)], check=True)
        subprocess.run(
            [str(python), "-m", "pip", "install", "-q", "-c", str(ROOT / "constraints.txt"),
             *map(str, dist.glob("*.whl"))],
            check=True,
        )
    return python


@pytest.fixture(scope="module")
def base_venv() -> Path:
    """The base venv's ``bin`` folder."""
    return base_python().parent


@pytest.fixture(scope="module")
def workdir(base_venv: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A folder laid out like the repository for the commands' relative paths, written by
    the wheel's ``recon init``, with every suite cut to one seed, its first two scenarios and
    small training budgets."""
    work = tmp_path_factory.mktemp("readme")
    made = run(base_venv, ["recon", "init", "."], work)
    assert made.returncode == 0, made.stderr[-2000:]
    assert (work / "reports" / "checkpoints" / "vdn_paper_seed0.pt").is_file()
    for suite in (work / "scenarios" / "suites").glob("*.yaml"):
        data = yaml.safe_load(suite.read_text())
        data["seeds"] = 1
        if "scenarios" in data:  # a suite over families alone has none
            data["scenarios"] = data["scenarios"][:2]
        for method in data["methods"]:
            if isinstance(method, dict) and "train" in method:
                method["train"]["episodes"] = int(SMALL_EPISODES)
        suite.write_text(yaml.safe_dump(data, sort_keys=False))
    return work


def as_run(command: str) -> list[str]:
    """The README command with small counts and a real module for the placeholder factory."""
    command = re.sub(r"--episodes \d+", f"--episodes {SMALL_EPISODES}", command)
    command = re.sub(r"--seeds \d+", "--seeds 1", command)
    command = command.replace("mypkg.envs:make_env", "toolkit.learn.toy:matrix_game")
    command = command.replace("--suite ...", "--suite scenarios/suites/quick.yaml")
    command = command.replace("--out ...", "--out runs/ray")
    command = re.sub(r" \[--address ADDR\]", "", command)
    if command == "recon perf":
        # the whole benchmark projects training runs and times 10-UAV decisions: tens of
        # minutes; two providers show that the verb runs in the base install
        command = "recon perf --only physics --only disturbances"
    return shlex.split(command)


def run(bin_dir: Path, argv: list[str], cwd: Path) -> subprocess.CompletedProcess[str]:
    """Run ``recon`` of the base venv (shell globs expanded as a shell would)."""
    args: list[str] = []
    for arg in argv[1:]:
        matches = sorted(str(p.relative_to(cwd)) for p in cwd.glob(arg)) if "*" in arg else []
        args += matches or [arg]
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    return subprocess.run([str(bin_dir / "recon"), *args], cwd=cwd, env=env, text=True,
                          capture_output=True, timeout=1800)


def test_the_readme_table_covers_every_verb() -> None:
    shown = {shlex.split(c)[1] for c in readme_commands()}
    assert shown == set(VERBS)


def test_every_readme_command_runs_in_the_base_install(base_venv: Path, workdir: Path) -> None:
    for command in readme_commands():
        argv = as_run(command)
        result = run(base_venv, argv, workdir)
        assert "Traceback" not in result.stderr, (command, result.stderr[-2000:])
        if "--backend" in argv and "ray" in argv:
            # ray is an extra: the base install must say how to get it, not crash.
            assert result.returncode == 2, (command, result.stderr[-2000:])
            assert "recon-uav[ray]" in result.stderr
            continue
        assert result.returncode == 0, (command, result.stdout[-2000:], result.stderr[-2000:])
    runs = workdir / "runs"
    for name in ("config.json", "policy.pt", "policy_best.pt", "eval.csv"):
        assert (runs / "vdn" / name).is_file(), name
    for bench in ("quick", "full", "cmp"):
        assert (runs / bench / "report.md").is_file(), bench
    assert (workdir / "paper.png").stat().st_size > 10_000


@pytest.mark.parametrize("verb", VERBS)
def test_a_usage_error_is_one_line_and_exit_2(base_venv: Path, tmp_path: Path,
                                              verb: str) -> None:
    result = run(base_venv, ["recon", verb, "--no-such-flag"], tmp_path)
    assert result.returncode == 2, result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), result.stderr
    assert "--no-such-flag" in lines[0] and f"recon {verb}" in lines[0]


def _imported_roots(path: Path) -> set[str]:
    """Top-level names of every module ``path`` imports, function-local imports included."""
    roots: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            roots |= {alias.name.split(".")[0] for alias in node.names}
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            roots.add(node.module.split(".")[0])
    return roots


def test_every_imported_package_is_declared(base_venv: Path) -> None:
    """Each third-party module the code imports is in the base install or behind an extra."""
    # the [ray] extra: used only with --backend ray, which says so; the [pettingzoo] extra:
    # mpe2, used only by the MPE measurement (toolkit/perf/mpe.py), which skips without it;
    # the [video] extra: imageio and imageio_ffmpeg, only for MP4 animations, which say how to
    # get them (GIFs need neither); wandb, only for --logger wandb, which says the same
    optional = {"ray", "mpe2", "imageio", "imageio_ffmpeg", "wandb"}
    first_party = {"toolkit", "baselines"}
    roots: set[str] = set()
    for package in first_party:
        for path in (ROOT / package).rglob("*.py"):
            roots |= _imported_roots(path)
    third_party = sorted(roots - first_party - set(sys.stdlib_module_names) - optional)
    probe = "import importlib, sys\nfor m in sys.argv[1:]: importlib.import_module(m)"
    result = subprocess.run([str(base_venv / "python"), "-c", probe, *third_party],
                            text=True, capture_output=True)
    assert result.returncode == 0, result.stderr[-2000:]
