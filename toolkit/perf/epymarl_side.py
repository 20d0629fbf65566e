"""EPyMARL beside recon on MPE2 ``simple_spread_v3``: VDN, the same env steps, interleaved.

An EPyMARL checkout (``RECON_EPYMARL=DIR``, with its own interpreter in
``RECON_EPYMARL_PYTHON``, default ``DIR/.venv/bin/python``, that has torch, sacred,
gymnasium, pettingzoo and mpe2) trains its ``vdn.yaml`` with ``gymma.yaml`` on the task;
recon trains the documented user command (``recon train --preset epymarl --set
t_max=N``). Both run whole episodes until ``t_env > t_max`` and test 100 greedy episodes
after the first episode and every 50,000 steps, so they play the same training and test
steps. Each run is a child process; its CPU seconds (user + system, every thread) come from
the kernel's accounting of children, startup and test episodes included, and its training
env steps are ``(t_max // 25 + 1) · 25``. Runs alternate (EPyMARL then recon, seed by
seed), so a change of load hits both sides alike; pin the whole command to one core
(``taskset -c 1 nice -n 15 recon perf --only mpe``) to compare like with like.

EPyMARL looks for PettingZoo's MPE in ``pettingzoo.mpe``, which moved to the ``mpe2``
package; a two-line module in a temporary folder makes its own wrapper
(``envs.pz_wrapper:PettingZooWrapper``) find ``mpe2`` there, and stands in for the
``smaclite`` package that its env registry imports (MPE never uses it). EPyMARL's code is
run as it is.
"""

from __future__ import annotations

import json
import os
import resource
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

TIME_LIMIT = 25
ENV_KEY = "recon_mpe2_alias:pz-mpe-simple-spread-v3"
_ALIAS = '''"""MPE2 under the name EPyMARL's PettingZoo wrapper imports."""
import sys
import gymnasium as gym
import mpe2
import mpe2.simple_spread_v3
sys.modules.setdefault("pettingzoo.mpe", mpe2)
sys.modules.setdefault("pettingzoo.mpe.simple_spread_v3", mpe2.simple_spread_v3)
gym.register("pz-mpe-simple-spread-v3", entry_point="envs.pz_wrapper:PettingZooWrapper",
             kwargs={"lib_name": "mpe", "env_name": "simple_spread_v3"})
'''
_SMACLITE = '"""Not needed for MPE."""\n'


@dataclass(frozen=True)
class SideRun:
    """One child run: its side, seed, training env steps and CPU and wall seconds."""

    side: str
    seed: int
    env_steps: int
    cpu_s: float
    wall_s: float
    test_return_but_last: float | None = None

    @property
    def steps_per_cpu_s(self) -> float:
        """Training env steps per CPU second of the whole process."""
        return self.env_steps / self.cpu_s


def training_steps(t_max: int) -> int:
    """Env steps of a run to ``t_max`` in 25-step episodes (whole episodes until
    ``t_env > t_max``, as both loops count)."""
    return (t_max // TIME_LIMIT + 1) * TIME_LIMIT


def _timed(cmd: list[str], cwd: Path, env: dict[str, str], log: Path) -> tuple[float, float]:
    """Run ``cmd``; its CPU and wall seconds (RuntimeError with the log's tail if it fails)."""
    import time

    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    wall = time.perf_counter()
    with open(log, "w") as out:
        code = subprocess.call(cmd, cwd=cwd, env=env, stdout=out, stderr=subprocess.STDOUT)
    wall = time.perf_counter() - wall
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if code != 0:
        tail = log.read_text().splitlines()[-5:]
        raise RuntimeError(f"{cmd[0]} exited {code}: " + " | ".join(tail))
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return cpu, wall


def run_epymarl(root: Path, python: str, t_max: int, seed: int, work: Path) -> SideRun:
    """EPyMARL's VDN on simple_spread for ``t_max`` env steps, seed ``seed``."""
    shim = work / "shim"
    shim.mkdir(parents=True, exist_ok=True)
    (shim / "recon_mpe2_alias.py").write_text(_ALIAS)
    (shim / "smaclite.py").write_text(_SMACLITE)
    env = {**os.environ, "PYTHONPATH": str(shim)}
    cmd = [python, "src/main.py", "--config=vdn", "--env-config=gymma", "with",
           f"env_args.time_limit={TIME_LIMIT}", f"env_args.key={ENV_KEY}", f"t_max={t_max}",
           f"seed={seed}", "use_cuda=False", "save_model=False",
           f"local_results_path={work / 'epymarl_results'}"]
    log = work / f"epymarl_s{seed}.log"
    cpu, wall = _timed(cmd, root, env, log)
    return SideRun("epymarl", seed, training_steps(t_max), cpu, wall,
                   last_test_return(root, log.read_text()))


def last_test_return(root: Path, log_text: str) -> float | None:
    """The mean return of the run's last test, from the ``info.json`` that sacred writes
    under ``DIR/results/sacred/vdn/KEY/ID`` (the ID from the log's "Started run with ID"
    line; None when either is missing). EPyMARL's console print averages the last five
    tests instead."""
    run_id = None
    for line in log_text.splitlines():
        if "Started run with ID" in line:
            run_id = line.rsplit("ID", 1)[1].strip().strip('"')
    if run_id is None:
        return None
    info = root / "results" / "sacred" / "vdn" / ENV_KEY / run_id / "info.json"
    try:
        tests = json.loads(info.read_text())["test_return_mean"]
    except (OSError, KeyError, ValueError):
        return None
    last = tests[-1] if tests else None
    return float(last["value"] if isinstance(last, dict) else last) if last is not None else None


def run_recon(t_max: int, seed: int, work: Path) -> SideRun:
    """recon's documented command for the same budget (VDN, ``--preset epymarl``)."""
    out = work / f"recon_s{seed}"
    cmd = [sys.executable, "-m", "toolkit.cli.app", "train", "--method", "vdn",
           "--env", "mpe2.simple_spread_v3:parallel_env", "--env-arg", "N=3",
           "--env-arg", f"max_cycles={TIME_LIMIT}", "--env-arg", "continuous_actions=false",
           "--preset", "epymarl", "--set", f"t_max={t_max}", "--seed", str(seed),
           "--out", str(out), "--no-progress"]
    cpu, wall = _timed(cmd, Path.cwd(), dict(os.environ), work / f"recon_s{seed}.log")
    last = None
    evals = (out / "eval.csv").read_text().splitlines()
    if len(evals) > 1:
        header = evals[0].split(",")
        last = float(evals[-1].split(",")[header.index("eval_return_but_last")])
    return SideRun("recon", seed, training_steps(t_max), cpu, wall, last)


def side_by_side(root: Path, python: str, t_max: int, seeds: list[int],
                 work: Path | None = None) -> list[SideRun]:
    """EPyMARL then recon for every seed in turn."""
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(work) if work is not None else Path(tmp)
        folder.mkdir(parents=True, exist_ok=True)
        runs: list[SideRun] = []
        for seed in seeds:
            runs.append(run_epymarl(root, python, t_max, seed, folder))
            runs.append(run_recon(t_max, seed, folder))
        return runs


def epymarl_python(root: Path) -> str:
    """EPyMARL's interpreter: ``RECON_EPYMARL_PYTHON``, else ``DIR/.venv/bin/python``."""
    given = os.environ.get("RECON_EPYMARL_PYTHON")
    if given:
        return given
    venv = root / ".venv" / "bin" / "python"
    return str(venv) if venv.exists() else sys.executable


def main(argv: list[str] | None = None) -> None:
    """Run the side-by-side and print every run and the ratio as JSON."""
    import argparse

    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--epymarl", type=Path, required=True, help="EPyMARL checkout")
    parser.add_argument("--python", default=None, help="EPyMARL's interpreter")
    parser.add_argument("--t-max", type=int, default=20_000)
    parser.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    parser.add_argument("--work", type=Path, default=None, help="keep the runs' files here")
    args = parser.parse_args(argv)
    python = args.python or epymarl_python(args.epymarl)
    runs = side_by_side(args.epymarl, python, args.t_max, args.seeds, args.work)
    for run in runs:
        print(json.dumps({**run.__dict__, "steps_per_cpu_s": run.steps_per_cpu_s}), flush=True)
    print(json.dumps(summary(runs)))


def summary(runs: list[SideRun]) -> dict[str, float]:
    """Mean env steps per CPU second of each side and recon's ratio (total steps over
    total CPU seconds, per side)."""
    def rate(side: str) -> float:
        mine = [r for r in runs if r.side == side]
        return sum(r.env_steps for r in mine) / sum(r.cpu_s for r in mine)
    recon, epymarl = rate("recon"), rate("epymarl")
    return {"recon_steps_per_cpu_s": recon, "epymarl_steps_per_cpu_s": epymarl,
            "ratio": recon / epymarl}


if __name__ == "__main__":
    main()
