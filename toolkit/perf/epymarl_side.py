"""EPyMARL beside recon on MPE2 ``simple_spread_v3``: one learner, the same env steps, interleaved.

An EPyMARL checkout (``RECON_EPYMARL=DIR``, with its own interpreter in
``RECON_EPYMARL_PYTHON``, default ``DIR/.venv/bin/python``, that has torch, sacred,
gymnasium, pettingzoo and mpe2) trains its ``ALG.yaml`` with ``gymma.yaml`` on the task;
recon trains the documented user command (``recon train --method ALG --preset epymarl --set
t_max=N``), for ``ALG`` one of :data:`METHODS` (``vdn``, ``mappo``, ``ippo``). Both run
whole episodes until ``t_env > t_max`` and test 100 episodes after the first episode and
every 50,000 steps, so they play the same training and test steps. Each run is a child
process; its CPU seconds (user + system, every thread) come from the kernel's accounting of
children, startup and test episodes included; its training env steps are EPyMARL's
``(t_max // 25B + 1) · 25B`` for B episodes at a time (1 for VDN, 10 for MAPPO and IPPO),
and recon's as its ``throughput.json`` counts them (``t_max // 25 + 1`` episodes). Runs
alternate (EPyMARL then recon, seed by seed), so a change of load hits both sides alike;
pin the whole command to one core (``taskset -c 1 nice -n 15 recon perf --only mpe``) to
compare like with like.

EPyMARL's tests of ``mappo`` and ``ippo`` sample their actions (its ``soft_policies``
selector ignores ``test_greedy``) and recon's tests take the most probable one; so after an
on-policy recon run, its final ``policy.pt`` also plays the 100 test episodes with sampled
actions (``recon evaluate --sampled``, a separate process outside the timing), and both of
recon's final test returns are kept. EPyMARL's returns count 24 of the 25 steps (its
PettingZoo wrapper drops the reward of the step on which the agents leave); recon's come
both ways.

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
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

TIME_LIMIT = 25
#: The learners run on both sides (recon's name and EPyMARL's config are the same).
METHODS = ("vdn", "mappo", "ippo")
#: Learners whose EPyMARL tests sample their actions.
SAMPLED_TESTS = frozenset({"mappo", "ippo"})
#: Episodes EPyMARL plays at once (its config's runner: parallel, batch_size_run 10, for
#: the on-policy learners; the episode runner for VDN).
EPYMARL_BATCH = {"vdn": 1, "mappo": 10, "ippo": 10}
#: Test episodes of each evaluation (gymma.yaml's test_nepisode, recon's preset).
TEST_EPISODES = 100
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
    """One child run: its side, seed, training env steps and CPU and wall seconds, and
    its final test returns (EPyMARL's own count, without each episode's last step; recon's
    also over every step, and sampled as well as deterministic for an on-policy learner)."""

    side: str
    seed: int
    env_steps: int
    cpu_s: float
    wall_s: float
    test_return_but_last: float | None = None
    test_return: float | None = None
    sampled_return_but_last: float | None = None
    sampled_return: float | None = None
    method: str = "vdn"

    @property
    def steps_per_cpu_s(self) -> float:
        """Training env steps per CPU second of the whole process."""
        return self.env_steps / self.cpu_s


def training_steps(t_max: int, batch: int = 1) -> int:
    """Env steps of a run to ``t_max`` in 25-step episodes played ``batch`` at a time
    (whole batches until ``t_env > t_max``, as EPyMARL's loop counts)."""
    per = TIME_LIMIT * batch
    return (t_max // per + 1) * per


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


def _method(method: str) -> str:
    """``method`` if both sides run it, else ValueError naming the known ones."""
    if method not in METHODS:
        raise ValueError(f"method {method!r}: the side-by-side runs {', '.join(METHODS)}")
    return method


def run_epymarl(root: Path, python: str, t_max: int, seed: int, work: Path,
                method: str = "vdn") -> SideRun:
    """EPyMARL's ``method`` (its ``algs/METHOD.yaml``) on simple_spread for ``t_max`` env
    steps, seed ``seed``."""
    method = _method(method)
    shim = work / "shim"
    shim.mkdir(parents=True, exist_ok=True)
    (shim / "recon_mpe2_alias.py").write_text(_ALIAS)
    (shim / "smaclite.py").write_text(_SMACLITE)
    env = {**os.environ, "PYTHONPATH": str(shim)}
    cmd = [python, "src/main.py", f"--config={method}", "--env-config=gymma", "with",
           f"env_args.time_limit={TIME_LIMIT}", f"env_args.key={ENV_KEY}", f"t_max={t_max}",
           f"seed={seed}", "use_cuda=False", "save_model=False",
           f"local_results_path={work / 'epymarl_results'}"]
    log = work / f"epymarl_{method}_s{seed}.log"
    cpu, wall = _timed(cmd, root, env, log)
    return SideRun("epymarl", seed, training_steps(t_max, EPYMARL_BATCH[method]), cpu, wall,
                   last_test_return(root, log.read_text(), method), method=method)


def last_test_return(root: Path, log_text: str, method: str = "vdn") -> float | None:
    """The mean return of the run's last test, from the ``info.json`` that sacred writes
    under ``DIR/results/sacred/METHOD/KEY/ID`` (the ID from the log's "Started run with ID"
    line; None when either is missing). EPyMARL's console print averages the last five
    tests instead."""
    run_id = None
    for line in log_text.splitlines():
        if "Started run with ID" in line:
            run_id = line.rsplit("ID", 1)[1].strip().strip('"')
    if run_id is None:
        return None
    info = root / "results" / "sacred" / method / ENV_KEY / run_id / "info.json"
    try:
        tests = json.loads(info.read_text())["test_return_mean"]
    except (OSError, KeyError, ValueError):
        return None
    last = tests[-1] if tests else None
    return float(last["value"] if isinstance(last, dict) else last) if last is not None else None


ENV_FACTORY = "mpe2.simple_spread_v3:parallel_env"
ENV_ARGS = ("N=3", f"max_cycles={TIME_LIMIT}", "continuous_actions=false")


def _env_flags() -> list[str]:
    """recon's ``--env`` and ``--env-arg`` flags for the task."""
    flags = ["--env", ENV_FACTORY]
    for arg in ENV_ARGS:
        flags += ["--env-arg", arg]
    return flags


def final_test(eval_csv: Path) -> tuple[float | None, float | None]:
    """The last row of a run's ``eval.csv``: its mean test return without each episode's
    last step and over every step (None, None when no evaluation ran)."""
    rows = eval_csv.read_text().splitlines()
    if len(rows) < 2:
        return None, None
    header, last = rows[0].split(","), rows[-1].split(",")
    return (float(last[header.index("eval_return_but_last")]),
            float(last[header.index("eval_return")]))


def run_recon(t_max: int, seed: int, work: Path, method: str = "vdn") -> SideRun:
    """recon's documented command for the same budget (``method``, ``--preset epymarl``);
    for an on-policy learner, then the sampled test of its final policy (untimed)."""
    method = _method(method)
    out = work / f"recon_{method}_s{seed}"
    cmd = [sys.executable, "-m", "toolkit.cli.app", "train", "--method", method,
           *_env_flags(), "--preset", "epymarl", "--set", f"t_max={t_max}",
           "--seed", str(seed), "--out", str(out), "--no-progress"]
    cpu, wall = _timed(cmd, Path.cwd(), dict(os.environ), work / f"recon_{method}_s{seed}.log")
    but_last, every = final_test(out / "eval.csv")
    steps = json.loads((out / "throughput.json").read_text())["env_steps"]
    run = SideRun("recon", seed, int(steps), cpu, wall, but_last, every, method=method)
    if method in SAMPLED_TESTS:
        sampled = out / "sampled_test.csv"
        cmd = [sys.executable, "-m", "toolkit.cli.app", "evaluate", *_env_flags(),
               "--checkpoint", str(out / "policy.pt"), "--episodes", str(TEST_EPISODES),
               "--seed", str(seed), "--sampled", "--out", str(sampled)]
        _timed(cmd, Path.cwd(), dict(os.environ), work / f"recon_{method}_s{seed}_sampled.log")
        every_s, but_last_s = sampled_means(sampled)
        run = SideRun(**{**run.__dict__, "sampled_return": every_s,
                         "sampled_return_but_last": but_last_s})
    return run


def sampled_means(csv_path: Path) -> tuple[float, float]:
    """Mean return over every step and without the last step of ``recon evaluate``'s CSV."""
    rows = csv_path.read_text().splitlines()
    header = rows[0].split(",")
    cells = [row.split(",") for row in rows[1:]]
    every = [float(c[header.index("return")]) for c in cells]
    but_last = [float(c[header.index("return_without_last_step")]) for c in cells]
    return sum(every) / len(every), sum(but_last) / len(but_last)


def side_by_side(root: Path, python: str, t_max: int, seeds: list[int],
                 work: Path | None = None, method: str = "vdn",
                 sides: tuple[str, ...] = ("epymarl", "recon"),
                 on_run: Callable[[SideRun], None] | None = None) -> list[SideRun]:
    """EPyMARL then recon (those of ``sides``) for every seed in turn, learner ``method``;
    ``on_run`` is handed each run as it ends."""
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(work) if work is not None else Path(tmp)
        folder.mkdir(parents=True, exist_ok=True)
        runs: list[SideRun] = []
        for seed in seeds:
            for side in sides:
                run = (run_epymarl(root, python, t_max, seed, folder, method)
                       if side == "epymarl" else run_recon(t_max, seed, folder, method))
                runs.append(run)
                if on_run is not None:
                    on_run(run)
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
    parser.add_argument("--method", choices=METHODS, default="vdn")
    parser.add_argument("--side", choices=("both", "epymarl", "recon"), default="both",
                        help="run one side only (its figures are then printed alone)")
    args = parser.parse_args(argv)
    python = args.python or epymarl_python(args.epymarl)
    sides = ("epymarl", "recon") if args.side == "both" else (args.side,)
    def show(run: SideRun) -> None:
        print(json.dumps({**run.__dict__, "steps_per_cpu_s": run.steps_per_cpu_s}), flush=True)

    runs = side_by_side(args.epymarl, python, args.t_max, args.seeds, args.work, args.method,
                        sides, on_run=show)
    if len(sides) == 2:
        from toolkit.perf.mpe_env import env_alone

        total = summary(runs)
        alone = env_alone()["env_steps_per_cpu_s"]
        # the ratio a learner that cost nothing beside the env would reach
        print(json.dumps({**total, "env_alone_steps_per_cpu_s": alone,
                          "ratio_bound": alone / total["epymarl_steps_per_cpu_s"]}))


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
