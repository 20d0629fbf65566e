"""Training the methods a suite asks for, before their episodes run.

A method entry with ``train: {episodes: E, seed: S, options: {...}}`` is trained once per
scenario of the suite by its method's train hook (:func:`toolkit.methods.train_hook`; this
module knows no method family), into ``DIR/train/LABEL/SCENARIO/`` (checkpoint and learning
curve). The learned methods' hook resumes an existing run there to its budget (a finished
one is reused as it is), so a resumed benchmark neither trains again nor loses a killed
training run.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from toolkit.errors import ConfigError
from toolkit.eval.suite import MethodEntry, Suite
from toolkit.eval.workers import run_local
from toolkit.methods import TrainRequest, train_hook

#: File name of the learning curve a training run writes beside its checkpoint.
CURVE_FILE = "curve.csv"


def train_dir(out_dir: Path, label: str, scenario: str) -> Path:
    """Where the training run of ``label`` on ``scenario`` lives."""
    return out_dir / "train" / label / scenario


def train_one(entry: MethodEntry, scenario_path: str, run_dir: Path) -> Path:
    """Train ``entry`` on one scenario into ``run_dir`` through its method's train hook;
    return the path the method is then built from (its checkpoint)."""
    assert entry.train is not None
    hook = train_hook(entry.name, f"method {entry.column}")
    if hook is None:
        raise ConfigError(f"method {entry.column}", "train", f"{entry.name!r} has no train hook")
    request = TrainRequest(
        method=entry.name,
        scenario_path=scenario_path,
        out_dir=run_dir,
        episodes=entry.train.episodes,
        seed=entry.train.seed,
        options=dict(entry.train.options),
    )
    return Path(hook(request))


def absolute_arg(spec: str) -> str:
    """``name=ARG`` with ARG made absolute when it names an existing file (for Ray workers)."""
    name, sep, arg = spec.partition("=")
    if sep and Path(arg).exists():
        return f"{name}={Path(arg).resolve()}"
    return spec


@dataclass(frozen=True)
class TrainJob:
    """One training run: a suite entry on one scenario, into one folder."""

    entry: MethodEntry
    scenario_path: str
    run_dir: str


def run_train_job(job: TrainJob) -> tuple[str, str]:
    """Run (or finish, or reuse) one training job in a worker; return (run dir, checkpoint)."""
    ckpt = train_one(job.entry, job.scenario_path, Path(job.run_dir))
    return job.run_dir, str(ckpt.resolve())


def given_specs(suite: Suite) -> dict[tuple[str, str], str]:
    """The method spec of every (label, scenario path) that needs no training."""
    return {
        (entry.column, path): absolute_arg(entry.spec())
        for entry in suite.methods if entry.train is None
        for path in suite.scenarios if suite.runs_on(entry, path)
    }


def train_methods(
    suite: Suite,
    out_dir: Path,
    names: dict[str, str],
    *,
    workers: int = 1,
    say: Callable[[str], None] | None = None,
) -> dict[tuple[str, str], str]:
    """Return the method spec for every (label, scenario path), training where asked.

    Training runs go to a spawn-started process pool of ``workers`` processes.
    """
    specs = given_specs(suite)
    jobs: dict[str, tuple[str, str]] = {}
    todo: list[TrainJob] = []
    for entry in suite.methods:
        for path in suite.scenarios:
            if entry.train is None or not suite.runs_on(entry, path):
                continue
            run_dir = str(train_dir(out_dir, entry.column, names[path]))
            jobs[run_dir] = (entry.column, path)
            todo.append(TrainJob(entry, path, run_dir))
    if todo and say:
        say(f"training {len(todo)} runs on {min(workers, len(todo))} processes")
    by_dir = {job.run_dir: job for job in todo}
    for run_dir, ckpt in run_local(run_train_job, todo, min(workers, max(1, len(todo)))):
        label, path = jobs[run_dir]
        specs[(label, path)] = by_dir[run_dir].entry.spec(checkpoint=ckpt)
        if say:
            say(f"trained {label} on {names[path]}: {ckpt}")
    return specs
