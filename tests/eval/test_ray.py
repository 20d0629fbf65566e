"""The Ray backend on a real two-node cluster (started and stopped here): a suite with
training gives the local backend's rows; workers get data, never the driver's paths; a
killed driver resumes with no row lost or repeated; a killed worker is retried; a method that
misbehaves gives the same failed rows and exit code as on the local backend."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml

from toolkit.cli.app import main
from toolkit.eval.benchmark import run_benchmark
from toolkit.eval.cluster import RayRunner, batch_size
from toolkit.eval.metrics import TIMING_COLUMNS
from toolkit.eval.results import read_results, row_key
from toolkit.eval.suite import load_suite
from toolkit.sim.log import EpisodeLog

ray = pytest.importorskip("ray")

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
TINY = ROOT / "scenarios" / "tiny.yaml"
SEEDS = 6
#: A few VDN updates on the tiny world: enough to make the policy differ from its start.
TRAIN = {"episodes": 3, "seed": 0, "options": {
    "preset": "fast", "num_envs": 1, "eval_episodes": 1, "eval_every": 3, "batch_size": 32,
    "learning_starts": 64, "train_every": 30, "updates_per_train": 1, "hidden": 16}}
MB = 1024 * 1024


def _write_suite(folder: Path, methods: list, seeds: int = SEEDS) -> Path:
    """A suite file on the tiny scenario (its path relative to the repository root)."""
    path = folder / "suite.yaml"
    path.write_text(yaml.safe_dump({"name": "r", "scenarios": [str(TINY)], "methods": methods,
                                    "seeds": seeds, "keep_logs": 1}))
    return path


def _scored(rows: list[dict]) -> dict:
    """Rows by key, without the wall-time columns (the seed fixes everything else)."""
    return {row_key(r): {k: v for k, v in r.items() if k not in TIMING_COLUMNS} for r in rows}


def _assert_same(rows: list[dict], reference: dict) -> None:
    got = _scored(rows)
    assert len(got) == len(rows)  # no key twice
    assert got.keys() <= reference.keys()
    for key, row in got.items():
        for column, value in row.items():
            want = reference[key][column]
            same = value == want or (isinstance(value, float) and np.isnan(value)
                                     and np.isnan(want))
            assert same, (key, column, value, want)


@pytest.fixture(scope="module")
def cluster():
    """A head and a second node, one CPU each, each with a temporary folder of its own."""
    from toolkit.eval.local_cluster import local_cluster

    path = os.environ.get("PYTHONPATH", "")
    os.environ["PYTHONPATH"] = os.pathsep.join(p for p in (str(HERE), path) if p)
    try:
        with local_cluster(nodes=2, cpus_per_node=1, object_store_mb=100) as (c, dirs):
            yield c, dirs
    finally:
        os.environ["PYTHONPATH"] = path


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The suite (sweep + VDN trained on the spot) on the local backend: rows by key, and
    the folder it wrote."""
    folder = tmp_path_factory.mktemp("local")
    suite = load_suite(_write_suite(folder, ["sweep", {"name": "vdn", "train": TRAIN}]))
    run = run_benchmark(suite, folder / "out", workers=2)
    return _scored(run.rows), folder / "out"


def test_two_nodes_run_the_suite_with_training_as_the_local_backend(
    cluster, reference, tmp_path, monkeypatch
):
    c, dirs = cluster
    rows, local_out = reference
    submitted: list[tuple] = []
    submit = RayRunner._submit

    def record(self, remote, *args):
        blobs = [ray.get(a) for a in args if isinstance(a, ray.ObjectRef)]
        submitted.append((args, blobs))
        return submit(self, remote, *args)

    monkeypatch.setattr(RayRunner, "_submit", record)
    suite = load_suite(_write_suite(tmp_path, ["sweep", {"name": "vdn", "train": TRAIN}]))
    out = tmp_path / "driver-only" / "out"
    run = run_benchmark(suite, out, backend="ray", address=c.address)

    assert run.ran == 2 * SEEDS and len(run.rows) == 2 * SEEDS
    _assert_same(read_results(out / "results.csv"), rows)
    assert _scored(run.rows).keys() == rows.keys()
    # the kept logs came back as bytes: the same episodes, bit for bit
    for label in ("sweep", "vdn"):
        name = f"tiny__{label}__seed0.npz"
        a, b = EpisodeLog.load(out / "logs" / name), EpisodeLog.load(local_out / "logs" / name)
        np.testing.assert_array_equal(a.pos, b.pos)
    marker = json.loads((out / "train" / "vdn" / "tiny" / "trained.json").read_text())
    assert (out / "train" / "vdn" / "tiny" / marker["checkpoint"]).is_file()

    # both nodes ran tasks, each in a folder under its own temporary folder
    nodes = json.loads((out / "versions.json").read_text())["ray"]["nodes"]
    assert len(nodes) == 2 and all(n["episodes"] > 0 for n in nodes.values())
    assert sum(n["episodes"] for n in nodes.values()) == 2 * SEEDS
    assert sum(n["training_runs"] for n in nodes.values()) == 1
    places = sorted(Path(n["tasks_dir"]).resolve() for n in nodes.values())
    assert [any(p.is_relative_to(d.resolve()) for p in places) for d in dirs] == [True, True]

    # tasks got data, never a path of the driver's output folder or scenario files
    assert len(submitted) == 1 + len(run.rows) // batch_size(2 * SEEDS, 2)
    for args, blobs in submitted:
        text = repr(args)
        assert str(out) not in text and str(tmp_path) not in text and str(TINY) not in text
        assert args[0].scenario.text == TINY.read_text()
        assert all(str(out).encode() not in blob for blob in blobs)
    assert sum(len(blobs) for _, blobs in submitted) == SEEDS // 2  # the vdn batches


def _rows_in(path: Path) -> int:
    return len(read_results(path)) if path.is_file() else 0


def test_a_killed_driver_resumes_without_losing_or_repeating_rows(cluster, reference, tmp_path):
    c, _ = cluster
    rows, _ = reference
    suite_file = _write_suite(tmp_path, ["sweep", {"name": "vdn", "train": TRAIN}])
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "toolkit.cli.app", "bench", "--suite", str(suite_file),
           "--out", str(out), "--backend", "ray", "--address", c.address, "--batch", "1",
           "--no-figures"]
    driver = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL)
    try:
        # a guard against a hang, not a speed limit: a loaded machine needs minutes
        deadline = time.monotonic() + 900
        while _rows_in(out / "results.csv") == 0 and driver.poll() is None:
            assert time.monotonic() < deadline, "no row within 900 s"
            time.sleep(0.05)
        driver.send_signal(signal.SIGKILL)
    finally:
        driver.wait()
    first = read_results(out / "results.csv")
    assert 0 < len(first) < 2 * SEEDS, len(first)
    ckpt_dir = out / "train" / "vdn" / "tiny"
    stamps = {p.name: p.stat().st_mtime_ns for p in ckpt_dir.iterdir()}

    notes: list[str] = []
    run = run_benchmark(load_suite(suite_file), out, backend="ray", address=c.address,
                        resume=True, say=notes.append)
    assert run.ran == 2 * SEEDS - len(first) and run.skipped == len(first)
    assert not [n for n in notes if n.startswith("training")], notes  # not trained again
    assert {p.name: p.stat().st_mtime_ns for p in ckpt_dir.iterdir()} == stamps
    final = read_results(out / "results.csv")
    assert _scored(final).keys() == rows.keys()
    _assert_same(final, rows)
    assert _scored(first).items() <= _scored(final).items()  # the first rows, kept as written


def test_a_killed_worker_is_retried_and_no_row_is_lost_or_doubled(cluster, reference, tmp_path):
    c, _ = cluster
    rows, _ = reference
    marker = tmp_path / "killed.pid"
    suite = load_suite(_write_suite(
        tmp_path, [{"name": "raymethods:DieOnce", "label": "sweep", "arg": str(marker)}]))
    run = run_benchmark(suite, tmp_path / "out", backend="ray", address=c.address, batch=3)
    assert run.ran == SEEDS
    final = read_results(tmp_path / "out" / "results.csv")
    assert sorted(row_key(r) for r in final) == [("tiny", "sweep", None, s) for s in range(SEEDS)]
    _assert_same(final, rows)
    with pytest.raises(ProcessLookupError):  # the worker really died
        os.kill(int(marker.read_text()), 0)


def _bench(monkeypatch, capsys, *args: str) -> tuple[int, list[str]]:
    monkeypatch.setattr(sys, "argv", ["recon", "bench", *args])
    with pytest.raises(SystemExit) as info:
        main()
    return int(info.value.code or 0), capsys.readouterr().err.splitlines()


def test_a_misbehaving_method_gives_the_same_rows_and_exit_code_on_both_backends(
    cluster, tmp_path, monkeypatch, capsys
):
    """Raises, sys.exit, os._exit, NaN, inf, level 17, None, an array, the wrong shape: each
    ends its episode with a failed row and its reason, the bench goes on, and it exits 3,
    in a local worker and in a Ray task alike."""
    from guests import AT, MODES, REASONS

    c, _ = cluster
    methods = ["sweep", *({"name": "guests:Misbehave", "label": f"bad-{m}", "arg": m}
                          for m in MODES)]
    suite_file = _write_suite(tmp_path, methods, seeds=2)
    got = {}
    for backend in ("local", "ray"):
        out = tmp_path / backend
        extra = ["--address", c.address] if backend == "ray" else []
        code, err = _bench(monkeypatch, capsys, "--suite", str(suite_file), "--out", str(out),
                           "--backend", backend, *extra, "--no-figures")
        got[backend] = code, _scored(read_results(out / "results.csv"))
        assert f"warning: {2 * len(MODES)} episodes failed and 0 have invalid metrics" \
            in "\n".join(err)
        assert "## Episodes flagged" in (out / "report.md").read_text()
    assert got["local"][0] == got["ray"][0] == 3
    assert got["local"][1] == got["ray"][1]
    rows = got["ray"][1]
    assert len(rows) == 2 * (1 + len(MODES))
    for (_, label, _, _), row in rows.items():
        if label == "sweep":
            assert (row["status"], row["reason"]) == ("ok", "")
            continue
        assert row["status"] == "failed" and row["steps"] == AT and row["success"] == 0
        assert REASONS[label.removeprefix("bad-")] in row["reason"]


def test_without_ray_the_backend_names_the_extra(monkeypatch, capsys, tmp_path):
    monkeypatch.setitem(sys.modules, "ray", None)  # import ray now fails, as without it
    suite_file = _write_suite(tmp_path, ["sweep"], seeds=1)
    monkeypatch.setattr(sys, "argv", ["recon", "bench", "--suite", str(suite_file), "--out",
                                      str(tmp_path / "out"), "--backend", "ray"])
    with pytest.raises(SystemExit) as info:
        main()
    err = capsys.readouterr().err.strip().splitlines()
    assert info.value.code == 2 and len(err) == 1 and "recon-uav[ray]" in err[0]
    assert not (tmp_path / "out").exists()


def test_batches_give_each_cpu_several_tasks():
    assert batch_size(12, 2) == 2  # 6 tasks: 3 per CPU
    assert batch_size(5, 2) == 1
    assert batch_size(10_000, 2) == 8  # capped: a long task only spoils the balance


def test_a_family_suite_draws_and_runs_the_same_worlds_on_both_backends(cluster, tmp_path):
    """The draws of a family entry are made by the driver and shipped as data: the Ray
    backend's workers fly the same worlds, row for row, as the local backend's."""
    c, _ = cluster
    family = tmp_path / "breeze.yaml"
    family.write_text(yaml.safe_dump({
        "name": "breeze", "base": str(TINY),
        "splits": {"train": [0, 10], "test": [10, 20]},
        "parameters": {"wind_speed": {"uniform": [0.0, 3.0]},
                       "wind_direction_deg": {"uniform": [0.0, 360.0]}}}))
    suite_file = tmp_path / "suite.yaml"
    suite_file.write_text(yaml.safe_dump({
        "name": "f", "families": [{"family": str(family), "draws": 3, "split": "test"}],
        "methods": ["sweep"], "seeds": 2, "keep_logs": 0}))
    suite = load_suite(suite_file)
    local = run_benchmark(suite, tmp_path / "local", workers=1)
    remote = run_benchmark(suite, tmp_path / "ray", backend="ray", address=c.address)
    assert local.ran == remote.ran == 6
    _assert_same(read_results(tmp_path / "ray" / "results.csv"),
                 _scored(read_results(tmp_path / "local" / "results.csv")))
    drawn = sorted((tmp_path / "local" / "draws").rglob("*.yaml"))
    assert len(drawn) == 3
    for path in drawn:
        twin = tmp_path / "ray" / path.relative_to(tmp_path / "local")
        assert twin.read_bytes() == path.read_bytes()
    winds = {r["p_wind_speed"] for r in read_results(tmp_path / "local" / "results.csv")}
    assert len(winds) == 3  # three different worlds, not one world three times
