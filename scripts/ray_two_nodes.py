"""Run a suite on a two-node Ray cluster of this machine, and on the local backend, and
compare the rows on every seed-fixed column (all but the wall-time columns).

    python scripts/ray_two_nodes.py --suite scenarios/suites/quick.yaml --out /tmp/quick2n \\
        [--seeds N] [--train-episodes N] [--cpus-per-node 1]

The two nodes (a head and one more, each with its own Ray temporary folder, started with
``ray.cluster_utils.Cluster``: separate raylets and object stores, as ``ray start --head`` and
``ray start --address`` would give) exist only while the script runs. Both runs are
``recon bench`` processes: ``OUT/local`` with ``--workers`` = the cluster's CPUs, and
``OUT/ray`` with ``--backend ray --address HEAD``. ``--seeds`` and ``--train-episodes``
shrink the suite (written to ``OUT/suite.yaml``) for a slow machine.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from toolkit.eval.metrics import TIMING_COLUMNS  # noqa: E402
from toolkit.eval.results import read_results, row_key  # noqa: E402
from toolkit.eval.suite import load_suite  # noqa: E402


def shrunk_suite(path: Path, out: Path, seeds: int | None, episodes: int | None) -> Path:
    """The suite as resolved, with fewer seeds or training episodes where asked."""
    data = load_suite(path).to_dict()
    if seeds is not None:
        data["seeds"] = seeds
    if episodes is not None:
        for method in data["methods"]:
            if "train" in method:
                method["train"]["episodes"] = episodes
    target = out / "suite.yaml"
    target.write_text(yaml.safe_dump(data, sort_keys=False))
    return target


def bench(args: list[str]) -> float:
    """Run ``recon bench ARGS`` from the repository root; return its wall time."""
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(
        p for p in (str(ROOT), os.environ.get("PYTHONPATH", "")) if p)}
    start = time.perf_counter()
    subprocess.run([sys.executable, "-m", "toolkit.cli.app", "bench", *args, "--no-figures"],
                   cwd=ROOT, env=env, check=True)
    return time.perf_counter() - start


def differences(a: Path, b: Path) -> tuple[int, list[str]]:
    """Rows compared, and each (key, column) whose seed-fixed value differs."""
    rows = {row_key(r): r for r in read_results(a)}
    other = {row_key(r): r for r in read_results(b)}
    diffs = [f"{k}: missing" for k in rows.keys() ^ other.keys()]
    for key in rows.keys() & other.keys():
        for col, value in rows[key].items():
            if col in TIMING_COLUMNS:
                continue
            want = other[key][col]
            nan = isinstance(value, float) and math.isnan(value) and math.isnan(want)
            if value != want and not nan:
                diffs.append(f"{key} {col}: {value} != {want}")
    return len(rows), diffs


def main() -> int:
    """Run both backends and print the comparison."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--suite", type=Path, required=True)
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--seeds", type=int)
    parser.add_argument("--train-episodes", type=int)
    parser.add_argument("--cpus-per-node", type=int, default=1)
    opts = parser.parse_args()
    opts.out.mkdir(parents=True, exist_ok=True)
    suite = shrunk_suite(opts.suite, opts.out, opts.seeds, opts.train_episodes)
    cpus = 2 * opts.cpus_per_node

    local_s = bench(["--suite", str(suite), "--out", str(opts.out / "local"),
                     "--workers", str(cpus)])

    from toolkit.eval.local_cluster import local_cluster

    start = time.perf_counter()
    with local_cluster(nodes=2, cpus_per_node=opts.cpus_per_node) as (cluster, _):
        up_s = time.perf_counter() - start
        ray_s = bench(["--suite", str(suite), "--out", str(opts.out / "ray"),
                       "--backend", "ray", "--address", cluster.address])

    n, diffs = differences(opts.out / "local" / "results.csv", opts.out / "ray" / "results.csv")
    nodes = json.loads((opts.out / "ray" / "versions.json").read_text())["ray"]["nodes"]
    print(f"suite {suite}: {n} rows")
    print(f"local backend, --workers {cpus}: {local_s:.1f} s")
    print(f"ray backend, 2 nodes x {opts.cpus_per_node} CPU: {ray_s:.1f} s "
          f"(cluster start {up_s:.1f} s before it)")
    for node_id, info in nodes.items():
        print(f"  node {node_id[:12]}: {info['episodes']} episodes, "
              f"{info['training_runs']} training runs")
    print(f"seed-fixed columns equal: {not diffs} ({len(diffs)} differences)")
    for line in diffs[:20]:
        print("  " + line)
    return 0 if not diffs else 1


if __name__ == "__main__":
    sys.exit(main())
