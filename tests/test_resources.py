"""Shipped files resolve from any directory, in a checkout and in the wheel's layout.

The wheel carries ``scenarios/``, ``reports/checkpoints/`` and the field reference as
``toolkit/shipped/<repository path>`` (setup.py); :mod:`toolkit.resources` finds them there
when recon is not run from its checkout. ``make test-wheel`` builds and installs the real
wheel; here the same layout is laid out by setup.py's own mapping, so the resolver, the
mapping and the verbs are checked in a second.
"""

from __future__ import annotations

import fnmatch
import importlib.util
import shutil
from pathlib import Path

import pytest
from cli_driver import run_recon as _recon

from toolkit import resources
from toolkit.errors import ScenarioError
from toolkit.eval.suite import load_suite
from toolkit.learn.checkpoint import load_checkpoint
from toolkit.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]


def _setup_module():
    spec = importlib.util.spec_from_file_location("recon_setup", ROOT / "setup.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)  # setup() itself runs only as __main__
    return module


@pytest.fixture
def installed(tmp_path, monkeypatch) -> Path:
    """recon as the wheel lays it out: the shipped files under ``toolkit/shipped``, copied by
    setup.py's mapping, no checkout in sight, run from an empty folder."""
    package = tmp_path / "site" / "toolkit"
    for name, (folder, patterns) in _setup_module().shipped_packages().items():
        target = package.parent / Path(*name.split("."))
        for pattern in patterns:
            for file in (ROOT / folder).glob(pattern):
                target.mkdir(parents=True, exist_ok=True)
                shutil.copyfile(file, target / file.name)
    monkeypatch.setattr(resources, "is_checkout", lambda: False)
    real_files = resources.importlib.resources.files

    def files(name: object) -> object:
        # recon's own packages from the wheel layout; any other (llvmlite loading its
        # library the first time numba is imported) from where it is installed
        if str(name).split(".")[0] == "toolkit":
            return package.parent / str(name)
        return real_files(name)

    monkeypatch.setattr(resources.importlib.resources, "files", files)
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)
    return package


def test_the_wheel_mapping_carries_every_shipped_file() -> None:
    mapping = _setup_module().shipped_packages()
    carried = {(ROOT / folder, pattern) for folder, patterns in mapping.values()
               for pattern in patterns}
    for top, patterns in resources.SHIPPED_FOLDERS.items():
        files = [p for pattern in patterns for p in (ROOT / top).rglob(pattern)]
        assert files, top
        for file in files:
            assert any(file.parent == folder and fnmatch.fnmatch(file.name, pattern)
                       for folder, pattern in carried), file
    assert (ROOT / "scenarios" / "suites", "*.yaml") in carried


def test_bare_names_and_repository_paths_resolve_to_the_shipped_files() -> None:
    scen = resources.shipped_path("scenarios")
    assert resources.find_shipped("paper") == scen / "paper.yaml"
    assert resources.find_shipped("paper.yaml") == scen / "paper.yaml"
    wind2 = scen / "robustness" / "paper_wind2.yaml"
    assert resources.find_shipped("paper_wind2") == wind2
    assert resources.find_shipped("robustness/paper_wind2") == wind2
    assert resources.find_shipped("scenarios/tiny.yaml") == scen / "tiny.yaml"
    assert resources.find_shipped("quick", "scenarios/suites") == scen / "suites" / "quick.yaml"
    for missing in ("nope", "/abs/paper.yaml", "../scenarios/paper.yaml", "suites/nope"):
        assert resources.find_shipped(missing) is None, missing
    with pytest.raises(ScenarioError, match="no such file"):
        load_scenario("quick")  # a suite's name is no scenario's


def test_in_the_wheel_layout_scenarios_suites_and_checkpoints_load_from_anywhere(
        installed) -> None:
    assert resources.data_root() == installed / "shipped"
    assert load_scenario("paper").name == "paper"
    assert load_scenario("scenarios/robustness/paper_wind2.yaml").name == "paper_wind2"
    suite = load_suite("quick")
    assert all(Path(p).is_file() for p in suite.scenarios)
    checkpoint = next(m.checkpoint for m in suite.methods if m.checkpoint)
    assert Path(checkpoint).is_file()  # reports/checkpoints/… found in the package
    assert load_checkpoint(Path("reports/checkpoints/vdn_paper_seed0.pt"))["kind"] == "policy"
    assert (resources.shipped_path("docs/scenario-reference.md")).is_file()
    with pytest.raises(ScenarioError, match="no such file"):
        load_scenario("scenarios/not_shipped.yaml")
    from toolkit.envs import recon_v0

    env = recon_v0.parallel_env(scenario="scenarios/tiny.yaml")  # as the examples name it
    obs, _ = env.reset(seed=0)
    assert env.scenario.name == "tiny" and len(obs) == 2


def test_recon_scenarios_lists_every_shipped_scenario_and_suite(monkeypatch, capsys) -> None:
    code, out, _ = _recon(monkeypatch, capsys, "scenarios")
    assert code == 0
    for path in (ROOT / "scenarios").rglob("*.yaml"):
        assert path.relative_to(ROOT).as_posix() in out, path
    assert "paper                      3 UAVs, 2 targets, 3 obstacles" in out
    assert "quick" in out.split("suites (")[1]


def test_recon_validate_takes_a_shipped_name(installed, monkeypatch, capsys) -> None:
    code, out, _ = _recon(monkeypatch, capsys, "validate", "paper", "paper_wind4")
    assert code == 0
    assert out.startswith("ok  paper  (3 UAVs, 2 targets, 3 obstacles, shipped: ")
    assert str(installed / "shipped" / "scenarios" / "robustness" / "paper_wind4.yaml") in out


def test_recon_init_copies_the_shipped_files_and_never_overwrites(installed, tmp_path,
                                                                   monkeypatch, capsys) -> None:
    code, out, _ = _recon(monkeypatch, capsys, "init", str(tmp_path / "mine"))
    assert code == 0, out
    mine = tmp_path / "mine"
    for path in (ROOT / "scenarios").rglob("*.yaml"):
        rel = path.relative_to(ROOT)
        assert (mine / rel).read_bytes() == path.read_bytes(), rel
    assert (mine / "reports" / "checkpoints" / "vdn_paper_seed0.pt").is_file()
    assert (mine / "docs" / "scenario-reference.md").is_file()
    (mine / "scenarios" / "paper.yaml").write_text("# mine\n")
    code, _, err = _recon(monkeypatch, capsys, "init", str(mine))
    assert code == 2
    assert err.count("\n") == 1 and err.startswith("error: ") and "already exists" in err
    assert (mine / "scenarios" / "paper.yaml").read_text() == "# mine\n"
