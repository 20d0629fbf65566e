"""Two writers on one output folder, N times: one of them is refused with the holder's PID,
and no row of the one that ran is lost.

Each try starts ``recon bench --only sweep`` and ``recon bench --resume --only classical``
on one fresh folder (odd tries: both at once; even tries: the second once the first holds
the lock), then checks that every process exited 0 or was refused (exit 2, "in use by
PID"), that the rows of each process that exited 0 are all in results.csv, and that no
episode is there twice. With ``--train`` the pair is two ``recon train`` runs instead, and
the check is that the run folder holds one run's curve (no episode written twice).

    python scripts/two_writers.py [--tries 10] [--train]
"""

from __future__ import annotations

import argparse
import csv
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SUITE = """name: pair
scenarios: [tiny]
methods: [sweep, classical]
seeds: 3
keep_logs: 0
"""


def _recon(*args: str) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "toolkit.cli.app", *args], cwd=ROOT,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def _wait_for_lock(folder: Path, proc: subprocess.Popen) -> None:
    lock = folder / ".recon.lock"
    while proc.poll() is None and not (lock.is_file() and lock.read_text().strip()):
        time.sleep(0.05)


def _pair(first: list[str], second: list[str], folder: Path, at_once: bool
          ) -> list[tuple[int, str]]:
    a = _recon(*first)
    if not at_once:
        _wait_for_lock(folder, a)
    b = _recon(*second)
    return [(p.wait(), p.stderr.read() if p.stderr else "") for p in (a, b)]


def _refused(code: int, err: str) -> bool:
    return code == 2 and "in use by PID" in err


def bench_try(base: Path, at_once: bool) -> tuple[bool, str]:
    """One try of two benches; (ok, what happened)."""
    suite = base / "pair.yaml"
    suite.write_text(SUITE)
    out = base / "out"
    common = ["bench", "--suite", str(suite), "--out", str(out), "--no-figures"]
    results = _pair([*common, "--only", "sweep"], [*common, "--resume", "--only", "classical"],
                    out, at_once)
    rows = []
    if (out / "results.csv").is_file():
        with open(out / "results.csv", newline="") as fh:
            rows = [(r["method"], r["seed"]) for r in csv.DictReader(fh)]
    ok = len(rows) == len(set(rows))
    notes = []
    for label, (code, err) in zip(("sweep", "classical"), results, strict=True):
        if code == 0:
            kept = sum(1 for method, _ in rows if method == label)
            ok &= kept == 3
            notes.append(f"{label}: ran, {kept}/3 rows kept")
        elif _refused(code, err):
            notes.append(f"{label}: refused")
        elif code == 2 and "directory is not empty" in err:  # it came second, after the end
            notes.append(f"{label}: refused (folder not empty)")
        else:
            ok = False
            notes.append(f"{label}: exit {code}: {err.strip().splitlines()[-1:]}")
    ok &= any("refused" in n for n in notes)
    return ok, "; ".join(notes)


def train_try(base: Path, at_once: bool) -> tuple[bool, str]:
    """One try of two trainings into one folder; (ok, what happened)."""
    out = base / "run"
    args = ["train", "--scenario", "scenarios/tiny.yaml", "--episodes", "4", "--preset", "fast",
            "--set", "num_envs=1", "--out", str(out), "--no-progress"]
    results = _pair([*args, "--seed", "3"], [*args, "--seed", "4"], out, at_once)
    ran = [code == 0 for code, _ in results]
    # refused by the lock, or (it came second, after the end) by the finished run's files
    refused = [_refused(code, err) or (code == 2 and "holds a run already" in err)
               for code, err in results]
    with open(out / "curve.csv", newline="") as fh:
        episodes = [r["episode"] for r in csv.DictReader(fh)]
    ok = sum(ran) == 1 and sum(refused) == 1 and len(episodes) == len(set(episodes))
    said = [err.strip().splitlines()[-1][:120] if err.strip() else "" for code, err in results
            if code != 0]
    return ok, f"ran {ran}, refused {refused}, curve rows {len(episodes)} (unique " \
               f"{len(set(episodes))}); {said}"


def main() -> None:
    """Run the tries and print one line each, then the count."""
    parser = argparse.ArgumentParser()
    parser.add_argument("--tries", type=int, default=10)
    parser.add_argument("--train", action="store_true")
    args = parser.parse_args()
    passed = 0
    for i in range(args.tries):
        base = Path(tempfile.mkdtemp(prefix="two-writers-"))
        try:
            at_once = i % 2 == 0
            ok, what = (train_try if args.train else bench_try)(base, at_once)
        finally:
            shutil.rmtree(base, ignore_errors=True)
        passed += ok
        print(f"try {i + 1} ({'at once' if at_once else 'second after the lock'}): "
              f"{'ok' if ok else 'FAILED'}: {what}", flush=True)
    print(f"{passed} of {args.tries} tries: refused, with 0 rows lost")


if __name__ == "__main__":
    main()
