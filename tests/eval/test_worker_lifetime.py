"""A killed driver takes its pool workers with it: each worker checks that its parent runs."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
DRIVER = (
    "import time\n"
    "from toolkit.eval.workers import _pool\n"
    "pool = _pool(2)\n"
    "futures = [pool.submit(time.sleep, 120) for _ in range(2)]\n"
    "while len(pool._processes) < 2:\n"
    "    time.sleep(0.05)\n"
    "print(' '.join(str(p) for p in pool._processes), flush=True)\n"
    "time.sleep(120)\n"
)


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    try:  # a zombie (ended, not yet reaped by its new parent) has ended too
        return Path(f"/proc/{pid}/stat").read_text().split()[2] != "Z"
    except OSError:
        return False


def test_pool_workers_end_when_their_driver_is_killed():
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    driver = subprocess.Popen([sys.executable, "-c", DRIVER], stdout=subprocess.PIPE,
                              text=True, env=env)
    assert driver.stdout is not None
    workers = [int(p) for p in driver.stdout.readline().split()]
    assert len(workers) == 2 and all(_alive(p) for p in workers)
    driver.send_signal(signal.SIGKILL)
    driver.wait()
    deadline = time.monotonic() + 30  # a guard against a hang: the check runs every 0.5 s
    while any(_alive(p) for p in workers) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not any(_alive(p) for p in workers)
