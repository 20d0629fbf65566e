"""A user's own method, from a package outside recon: by ``module:Class`` and by entry point.

The package is written into a temporary folder; it climbs every UAV to an altitude and holds
there. Its ``train`` hook "learns" the altitude (it writes it to a file), so a suite's
``train:`` section reaches it through the registry like any learned method.
"""

from __future__ import annotations

import json
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest
from test_benchmark import fake_episode

from toolkit.cli.app import main
from toolkit.errors import ConfigError, SuiteError
from toolkit.eval.benchmark import run_benchmark
from toolkit.eval.harness import run_episode
from toolkit.eval.metrics import TIMING_COLUMNS
from toolkit.eval.results import read_results, row_key
from toolkit.eval.suite import suite_from_dict
from toolkit.eval.workers import Task
from toolkit.methods import ENTRY_POINT_GROUP, known_names, make_method, plugins, train_hook
from toolkit.sim.log import EpisodeLog

TINY = Path(__file__).resolve().parents[2] / "scenarios" / "tiny.yaml"
MODULE = "recon_hover_plugin"

PLUGIN = textwrap.dedent(
    '''
    """A trivial recon method: climb to an altitude and hold it over the start point."""
    import json
    import math
    from pathlib import Path

    from toolkit.sim.control import CommandLevel, Commands


    class HoverInPlace:
        name = "hover"

        def __init__(self, altitude_file=None):
            self.altitude = 3.0
            if altitude_file is not None:
                self.altitude = json.loads(Path(altitude_file).read_text())["altitude"]

        @staticmethod
        def train(request):
            out = Path(request.out_dir)
            out.mkdir(parents=True, exist_ok=True)
            path = out / "altitude.json"
            calls = out / "calls.txt"
            calls.write_text(calls.read_text() + "x" if calls.exists() else "x")
            path.write_text(json.dumps({"altitude": 2.0 + request.seed}))
            return path

        def reset(self, briefing, seed):
            self.n = briefing.n_uavs

        def act(self, percept):
            hold = (0.0, 0.0, self.altitude, math.nan)
            return Commands.full(self.n, CommandLevel.VELOCITY_ALTITUDE, hold)


    class Gated(HoverInPlace):
        """Trains only once an episode of the same benchmark has run (its ``gate`` file)."""

        @staticmethod
        def train(request):
            import time

            gate = Path(request.out_dir).parents[2] / "gate"
            for _ in range(600):
                if gate.exists():
                    return HoverInPlace.train(request)
                time.sleep(0.1)
            raise RuntimeError("no episode ran beside the training run")


    class Still(HoverInPlace):
        def __init__(self):
            super().__init__()


    class NoAct:
        name = "noact"

        def reset(self, briefing, seed):
            pass
    '''
)


@pytest.fixture
def plugin_dir(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """The plug-in package on this process's ``sys.path`` and on ``PYTHONPATH`` (workers)."""
    root = tmp_path / "site"
    root.mkdir()
    (root / f"{MODULE}.py").write_text(PLUGIN)
    monkeypatch.syspath_prepend(str(root))
    monkeypatch.setenv("PYTHONPATH", f"{Path.cwd()}:{root}")
    yield root
    sys.modules.pop(MODULE, None)


def _scored(path: Path) -> list[dict]:
    return [{k: v for k, v in r.items() if k not in TIMING_COLUMNS} for r in read_results(path)]


def test_module_class_spec_benchmarks_on_the_process_pool(plugin_dir: Path, tmp_path: Path):
    spec = f"{MODULE}:HoverInPlace"
    suite = suite_from_dict(
        {"name": "p", "scenarios": [str(TINY)], "methods": [spec, {"name": spec,
         "label": "hover-trained", "train": {"episodes": 1, "seed": 2}}], "seeds": 2,
         "keep_logs": 1},
        "p.yaml",
    )
    out = tmp_path / "run"
    run = run_benchmark(suite, out, workers=2)
    assert run.ran == 4
    rows = _scored(out / "results.csv")
    assert sorted((r["method"], r["seed"]) for r in rows) == [
        ("hover-trained", 0), ("hover-trained", 1), (spec, 0), (spec, 1)
    ]
    # a worker built the method from its spec string: the same rows as the class in-process
    for row in rows:
        if row["method"] != spec:
            continue
        direct = run_episode(TINY, make_method(spec), row["seed"], label=spec).row
        assert row["train_seed"] is None  # not trained in the suite
        for k, v in row.items():
            if k not in (*TIMING_COLUMNS, "train_seed"):
                assert v == direct[k] or (np.isnan(v) and np.isnan(direct[k])), k
        assert row["collisions"] == 0 and row["targets_detected"] == 0
    # training ran once per scenario through the class's hook; the trained altitude flew
    train_dir = out / "train" / "hover-trained" / "tiny"
    assert (train_dir / "calls.txt").read_text() == "x"
    # a resumed run reuses the finished training run (trained.json) without the hook
    again = run_benchmark(suite, out, workers=2, resume=True)
    assert again.ran == 0 and (train_dir / "calls.txt").read_text() == "x"
    for label, altitude in ((spec, 3.0), ("hover-trained", 4.0)):
        log = EpisodeLog.load(out / "logs" / f"tiny__{label}__seed0.npz")
        final_z = log.pos[-1, :, 2]
        assert np.allclose(final_z, altitude, atol=0.15), (label, final_z)
        assert np.allclose(log.pos[-1, :, :2], log.pos[0, :, :2], atol=0.2)


def gate_episode(task: Task) -> dict:
    """A stand-in episode that opens the ``Gated`` method's gate in its benchmark folder."""
    assert task.log_path is not None
    (Path(task.log_path).parents[1] / "gate").touch()
    return fake_episode(task)


def test_episodes_run_beside_a_training_run(plugin_dir: Path, tmp_path: Path):
    """On the local pool a worker that no training run needs runs the episodes whose method
    is known: the training run here waits for one of them, and would fail after 60 s if the
    episodes waited for it. The trained method's own episodes follow it; the ledger counts
    the overlap."""
    suite = suite_from_dict(
        {"name": "g", "scenarios": [str(TINY)], "methods": ["sweep", {"name":
         f"{MODULE}:Gated", "label": "gated", "train": {"episodes": 1, "seed": 1}}],
         "seeds": 2, "keep_logs": 2},
        "g.yaml",
    )
    out = tmp_path / "run"
    run = run_benchmark(suite, out, workers=2, fn=gate_episode)
    assert run.ran == 4
    assert sorted(row_key(r) for r in read_results(out / "results.csv")) == [
        ("tiny", "gated", 1, 0), ("tiny", "gated", 1, 1), ("tiny", "sweep", None, 0),
        ("tiny", "sweep", None, 1)
    ]  # the trained method's rows carry its training seed
    assert (out / "train" / "gated" / "tiny" / "trained.json").is_file()
    entry = json.loads((out / "timing.json").read_text())[-1]
    assert entry["trained"] == 1 and entry["episodes"] == 4
    assert 0.0 < entry["overlap_s"] <= entry["training_s"] <= entry["wall_s"]


def test_an_entry_point_names_an_installed_method(plugin_dir: Path, tmp_path: Path):
    dist = plugin_dir / "recon_hover_plugin-0.1.dist-info"
    dist.mkdir()
    (dist / "METADATA").write_text(
        "Metadata-Version: 2.1\nName: recon-hover-plugin\nVersion: 0.1\n"
    )
    (dist / "entry_points.txt").write_text(
        f"[{ENTRY_POINT_GROUP}]\nhover = {MODULE}:HoverInPlace\n"
    )
    assert plugins()["hover"] == f"{MODULE}:HoverInPlace"
    assert "hover" in known_names()
    assert train_hook("hover") is not None
    suite = suite_from_dict(
        {"name": "e", "scenarios": [str(TINY)], "methods": ["hover", "sweep"], "seeds": 1,
         "keep_logs": 0},
        "e.yaml",
    )
    run_benchmark(suite, tmp_path / "ep", workers=2)
    rows = {r["method"]: r for r in read_results(tmp_path / "ep" / "results.csv")}
    assert set(rows) == {"hover", "sweep"}
    # hovering over the start sees no more ground than the sweep, which flies over it
    assert rows["hover"]["coverage"] < rows["sweep"]["coverage"]


@pytest.mark.parametrize(
    ("spec", "reason"),
    [
        ("no_such_module_xyz:Thing", "cannot import module 'no_such_module_xyz'"),
        (f"{MODULE}:Missing", f"module '{MODULE}' has no 'Missing'"),
        (f"{MODULE}:NoAct", "is not a Controller (no act method)"),
        (f"{MODULE}:math", "is not a class"),
        (":Thing", "is not of the form module:Class"),
        ("nosuch", "unknown method 'nosuch'"),
    ],
)
def test_a_bad_spec_is_a_located_error(plugin_dir: Path, spec: str, reason: str):
    with pytest.raises(SuiteError) as info:
        suite_from_dict({"name": "b", "scenarios": [str(TINY)], "methods": [spec], "seeds": 1},
                        "b.yaml")
    assert (info.value.file, info.value.field) == ("b.yaml", "methods.0.name")
    assert reason in info.value.reason
    with pytest.raises(ConfigError, match="--methods"):
        make_method(spec, "--methods")


def test_a_method_without_a_train_hook_cannot_be_trained(plugin_dir: Path):
    data = {"name": "t", "scenarios": [str(TINY)], "seeds": 1,
            "methods": [{"name": "sweep", "train": {"episodes": 1}}]}
    with pytest.raises(SuiteError, match="methods.0.train.*'sweep' has no train hook"):
        suite_from_dict(data, "t.yaml")


def test_constructor_arguments_are_checked(plugin_dir: Path, tmp_path: Path):
    with pytest.raises(ConfigError, match="cannot be built with the argument 'a'"):
        make_method(f"{MODULE}:Still=a", "--methods")
    path = tmp_path / "alt.json"
    path.write_text(json.dumps({"altitude": 4.5}))
    assert make_method(f"{MODULE}:HoverInPlace={path}").altitude == 4.5


@pytest.mark.parametrize("verb", ["compare", "show"])
def test_the_cli_reports_a_bad_plugin_in_one_line(plugin_dir, monkeypatch, capsys, tmp_path, verb):
    spec = f"{MODULE}:Missing"
    args = (["compare", "--methods", f"{spec},sweep", "--seeds", "1", "--out", "c"]
            if verb == "compare" else ["show", "--method", spec, "--out", "c.png"])
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "argv", ["recon", *args, "--scenario", str(TINY)])
    with pytest.raises(SystemExit) as info:
        main()
    err = capsys.readouterr().err
    assert info.value.code == 2
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err
    assert f"module '{MODULE}' has no 'Missing'" in err
    assert not (tmp_path / "c").exists()


def test_module_class_spec_runs_on_ray(plugin_dir: Path, tmp_path: Path):
    pytest.importorskip("ray")
    spec = f"{MODULE}:HoverInPlace"
    suite = suite_from_dict(
        {"name": "r", "scenarios": [str(TINY)], "seeds": 2, "keep_logs": 0,
         "methods": [spec, {"name": spec, "label": "hover-trained",
                            "train": {"episodes": 1, "seed": 2}}]},
        "r.yaml",
    )
    local = run_benchmark(suite, tmp_path / "local", workers=2, backend="local")
    remote = run_benchmark(suite, tmp_path / "ray", workers=2, backend="ray")
    assert local.ran == remote.ran == 4
    a, b = _scored(tmp_path / "local" / "results.csv"), _scored(tmp_path / "ray" / "results.csv")
    assert [r["method"] for r in b] == ["hover-trained"] * 2 + [spec, spec]
    # the hook ran once, in a Ray worker; its run folder came back to the driver
    train_dir = tmp_path / "ray" / "train" / "hover-trained" / "tiny"
    assert (train_dir / "calls.txt").read_text() == "x"
    assert json.loads((train_dir / "altitude.json").read_text()) == {"altitude": 4.0}
    for x, y in zip(a, b, strict=True):
        for k in x:
            assert x[k] == y[k] or (np.isnan(x[k]) and np.isnan(y[k])), k


def failing_episode(task: Task) -> dict:
    """A stand-in episode that fails."""
    raise ValueError(f"episode {task.seed} failed")


def test_a_failed_episode_stops_the_training_runs_beside_it(plugin_dir: Path, tmp_path: Path):
    """An episode that fails stops the benchmark at once: the training run beside it (which
    would wait 60 s for a gate no episode opens) is stopped, not waited for."""
    import time

    suite = suite_from_dict(
        {"name": "f", "scenarios": [str(TINY)], "methods": ["sweep", {"name":
         f"{MODULE}:Gated", "label": "gated", "train": {"episodes": 1, "seed": 1}}],
         "seeds": 1, "keep_logs": 0},
        "f.yaml",
    )
    start = time.perf_counter()
    with pytest.raises(ValueError, match="episode 0 failed"):
        run_benchmark(suite, tmp_path / "run", workers=2, fn=failing_episode)
    assert time.perf_counter() - start < 45.0
    assert not (tmp_path / "run" / "train" / "gated" / "tiny" / "trained.json").exists()
