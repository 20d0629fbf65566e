"""Training the methods a suite asks for, before their episodes run.

A method entry with ``train: {episodes: E, seed: S, options: {...}}`` is trained once per
scenario of the suite by its method's train hook (:func:`toolkit.methods.train_hook`; this
module knows no method family), into ``DIR/train/LABEL/SCENARIO/`` (checkpoint and learning
curve). With ``seeds: [S0, S1, ...]`` instead of ``seed`` it is trained once per scenario
and training seed, into ``DIR/train/LABEL/SCENARIO/seedS/``: each run is its own job with
its own folder, marker and checkpoint, and its episodes carry its ``train_seed``. When a
run ends, the driver writes ``trained.json`` beside it (the train section
and the checkpoint the method is built from): a resumed benchmark reuses a marked run
without calling the hook, and calls the hook again for an unmarked one, which the learned
methods' hook resumes to its budget, so a killed local training run is not lost. The runs
execute on a local process pool or, through ``runner``, elsewhere (Ray tasks).

Entries whose hooks train the same thing share one run (:func:`toolkit.methods.trained_name`):
a shielded learner trains the bare learner, so ``vdn`` and ``vdn-shield`` with the same train
section on the same scenario are trained once, in the folder of the first; ``assign-vdn``
trains with the allocation in the loop, a run of its own, which ``assign-vdn-shield``
shares.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from toolkit.errors import ConfigError
from toolkit.eval.suite import MethodEntry, Suite
from toolkit.eval.workers import run_local
from toolkit.methods import TrainRequest, train_hook, trained_name

#: File name of the learning curve a training run writes beside its checkpoint.
CURVE_FILE = "curve.csv"
#: File the driver writes into a finished training run's folder.
TRAINED_FILE = "trained.json"


#: The key of a method spec: (label, scenario path, training seed or None if untrained).
SpecKey = tuple[str, str, int | None]


def train_dir(out_dir: Path, label: str, scenario: str, seed: int | None = None) -> Path:
    """Where the training run of ``label`` on ``scenario`` lives (``seed``: the run of one
    training seed of a ``seeds`` list, in its own subfolder)."""
    base = out_dir / "train" / label / scenario
    return base if seed is None else base / f"seed{seed}"


def run_entries(entry: MethodEntry) -> list[tuple[int | None, MethodEntry]]:
    """The runs of a suite entry: (training seed, the entry as that one run trains it).

    An untrained entry is one run without a training seed; a ``seed`` entry one run; a
    ``seeds`` entry one run per seed, each with ``train.seed`` set to its seed."""
    if entry.train is None:
        return [(None, entry)]
    return [(k, entry.model_copy(update={"train": entry.train.for_seed(k)}))
            for k in entry.train.train_seeds()]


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
        family=entry.train.family,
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
    """One training run: a suite entry on one scenario, into one folder; ``shared`` are the
    further entries that are built from the same run's checkpoint. ``entry.train.seed`` is
    the run's training seed (:func:`run_entries`)."""

    entry: MethodEntry
    scenario_path: str
    run_dir: str
    shared: tuple[MethodEntry, ...] = ()
    serves: tuple[str, ...] = ()
    """The suite scenarios the run's policy flies: a run over a family (``scenario_path``
    is then the family file) serves every scenario of its entries; empty: its own."""

    @property
    def served_paths(self) -> tuple[str, ...]:
        """The scenario paths whose episodes the run's checkpoint flies."""
        return self.serves or (self.scenario_path,)

    @property
    def entries(self) -> tuple[MethodEntry, ...]:
        """Every entry this run serves, its own first."""
        return (self.entry, *self.shared)

    @property
    def train_seed(self) -> int:
        """The run's training seed."""
        assert self.entry.train is not None
        return self.entry.train.seed


def run_train_job(job: TrainJob) -> tuple[str, str]:
    """Run (or finish, or reuse) one training job in a worker; return (run dir, checkpoint)."""
    ckpt = train_one(job.entry, job.scenario_path, Path(job.run_dir))
    return job.run_dir, str(ckpt.resolve())


#: Train-section keys that markers written before them lack; unset (None), they are left out.
_LATER_KEYS = ("family", "seeds")


def _without_unset(train: dict[str, Any]) -> dict[str, Any]:
    """``train`` without the :data:`_LATER_KEYS` it leaves unset, so that a run marked before
    a key existed (or with the key written as null) matches the same section today."""
    return {k: v for k, v in train.items() if not (k in _LATER_KEYS and v is None)}


def _train_section(entry: MethodEntry) -> dict[str, Any]:
    assert entry.train is not None
    return {"method": trained_name(entry.name),
            "train": _without_unset(entry.train.model_dump(mode="json"))}


def trained_checkpoint(run_dir: Path, entry: MethodEntry) -> Path | None:
    """The checkpoint of a finished run of ``entry`` in ``run_dir`` (its ``trained.json``
    names the same method and train section), else None."""
    marker = Path(run_dir) / TRAINED_FILE
    try:
        data = json.loads(marker.read_text())
        same = {"method": data["method"], "train": _without_unset(dict(data["train"]))
                } == _train_section(entry)
        ckpt = Path(run_dir) / str(data["checkpoint"])
    except (OSError, ValueError, KeyError, TypeError):
        return None
    return ckpt if same and ckpt.is_file() else None


def mark_trained(run_dir: Path, entry: MethodEntry, checkpoint: Path) -> None:
    """Record in ``run_dir`` that the run of ``entry`` finished with ``checkpoint``."""
    run_dir = Path(run_dir)
    ckpt = Path(checkpoint).resolve()
    name = ckpt.relative_to(run_dir.resolve()) if ckpt.is_relative_to(run_dir.resolve()) else ckpt
    data = {**_train_section(entry), "checkpoint": str(name)}
    tmp = run_dir / (TRAINED_FILE + ".tmp")
    tmp.write_text(json.dumps(data, indent=2, sort_keys=True) + "\n")
    tmp.replace(run_dir / TRAINED_FILE)


def training_jobs(suite: Suite, out_dir: Path, names: dict[str, str]) -> list[TrainJob]:
    """Every training run the suite asks for, in suite order, one per trained method,
    scenario, training seed and train section."""
    jobs: dict[tuple[str, str], TrainJob] = {}
    for whole in suite.methods:
        if whole.train is None:
            continue
        several = whole.train.seeds is not None
        for seed, entry in run_entries(whole):
            key_train = json.dumps(_train_section(entry), sort_keys=True)
            if entry.train is not None and entry.train.family is not None:
                _add_family_job(jobs, suite, entry, key_train, out_dir,
                                seed if several else None)
                continue
            for path in suite.scenarios:
                if not suite.runs_on(entry, path):
                    continue
                key = (key_train, path)
                first = jobs.get(key)
                if first is None:
                    run_dir = str(train_dir(out_dir, entry.column, names[path],
                                            seed if several else None))
                    jobs[key] = TrainJob(entry, path, run_dir)
                else:
                    jobs[key] = TrainJob(first.entry, path, first.run_dir,
                                         (*first.shared, entry))
    return list(jobs.values())


def _add_family_job(jobs: dict[tuple[str, str], TrainJob], suite: Suite, entry: MethodEntry,
                    key_train: str, out_dir: Path, seed: int | None) -> None:
    """The one run of ``entry`` over its family (``DIR/train/LABEL/family-NAME/``), serving
    every suite scenario the entry runs on; an entry with the same train section shares it."""
    assert entry.train is not None and entry.train.family is not None
    family = entry.train.family
    key = (key_train, family)
    serves = tuple(p for p in suite.scenarios if suite.runs_on(entry, p))
    first = jobs.get(key)
    if first is None:
        run_dir = str(train_dir(out_dir, entry.column, f"family-{Path(family).stem}", seed))
        jobs[key] = TrainJob(entry, family, run_dir, serves=serves)
    else:
        both = tuple(dict.fromkeys((*first.serves, *serves)))
        jobs[key] = TrainJob(first.entry, family, first.run_dir, (*first.shared, entry), both)


#: Runs training jobs somewhere; yields each job with its checkpoint on the driver's disk.
TrainRunner = Callable[[Sequence[TrainJob]], Iterable[tuple[TrainJob, Path]]]


def local_runner(workers: int) -> TrainRunner:
    """Training jobs on a spawn-started pool of up to ``workers`` processes."""

    def run(jobs: Sequence[TrainJob]) -> Iterator[tuple[TrainJob, Path]]:
        by_dir = {job.run_dir: job for job in jobs}
        for run_dir, ckpt in run_local(run_train_job, jobs, min(workers, max(1, len(jobs)))):
            yield by_dir[run_dir], Path(ckpt)

    return run


def given_specs(suite: Suite) -> dict[SpecKey, str]:
    """The method spec of every (label, scenario path, None) that needs no training."""
    return {
        (entry.column, path, None): absolute_arg(entry.spec())
        for entry in suite.methods if entry.train is None
        for path in suite.scenarios if suite.runs_on(entry, path)
    }


def largest_first(jobs: Sequence[TrainJob]) -> list[TrainJob]:
    """``jobs`` largest first by episodes × team size (the learners' cost grows with both;
    a run's cost is not known before it runs), suite order among equals: a pool with fewer
    workers than runs then does not start its longest runs last. No run's result depends on
    the order. Each scenario file is read once."""
    from toolkit.families import load_family
    from toolkit.families.draw import largest_team
    from toolkit.scenario import load_scenario

    def team_of(job: TrainJob) -> int:
        if job.serves:  # a run over a family: its largest team
            return largest_team(load_family(job.scenario_path))
        return load_scenario(job.scenario_path).n_uavs

    team = {job.scenario_path: team_of(job) for job in jobs}

    def size(job: TrainJob) -> int:
        assert job.entry.train is not None
        return job.entry.train.episodes * team[job.scenario_path]

    return sorted(jobs, key=lambda job: -size(job))


@dataclass
class TrainingPlan:
    """What a suite's training stands at: the method spec of every (label, scenario path,
    training seed) already known (no training asked for, or a finished run reused) and the
    runs still to train, largest first."""

    specs: dict[SpecKey, str]
    todo: list[TrainJob]


def plan_training(
    suite: Suite, out_dir: Path, names: dict[str, str], *,
    say: Callable[[str], None] | None = None,
) -> TrainingPlan:
    """Reuse every run marked finished in ``out_dir``; list the others largest first
    (:func:`largest_first`)."""
    specs = given_specs(suite)
    todo: list[TrainJob] = []
    for job in training_jobs(suite, out_dir, names):
        ckpt = trained_checkpoint(Path(job.run_dir), job.entry)
        if ckpt is None:
            todo.append(job)
            continue
        for entry in job.entries:
            for path in job.served_paths:
                if entry.runs_on(path):
                    specs[(entry.column, path, job.train_seed)] = entry.spec(
                        str(ckpt.resolve()))
        if say:
            say(f"reused {_served(job)} on {_trained_on(job, names)}: {ckpt}")
    return TrainingPlan(specs, largest_first(todo))


def record_trained(
    job: TrainJob, ckpt: Path, specs: dict[SpecKey, str], names: dict[str, str], *,
    say: Callable[[str], None] | None = None,
) -> list[SpecKey]:
    """Mark ``job``'s run finished with ``ckpt`` and add the specs of the entries it serves
    to ``specs``; return their (label, scenario path, training seed) keys."""
    mark_trained(Path(job.run_dir), job.entry, ckpt)
    keys = []
    for entry in job.entries:
        for path in job.served_paths:
            if not entry.runs_on(path):
                continue
            key = (entry.column, path, job.train_seed)
            specs[key] = entry.spec(str(ckpt.resolve()))
            keys.append(key)
    if say:
        say(f"trained {_served(job)} on {_trained_on(job, names)}: {ckpt}")
    return keys


def train_methods(
    suite: Suite,
    out_dir: Path,
    names: dict[str, str],
    *,
    workers: int = 1,
    say: Callable[[str], None] | None = None,
    runner: TrainRunner | None = None,
    where: str | None = None,
    on_trained: Callable[[], None] | None = None,
) -> dict[SpecKey, str]:
    """Return the method spec for every (label, scenario path, training seed), training
    where asked.

    A run marked finished is reused; the others go to ``runner`` (default: a spawn-started
    pool of ``workers`` processes; ``where`` says where, for the note), largest first
    (:func:`largest_first`); ``on_trained`` is called as each run finishes.
    """
    plan = plan_training(suite, out_dir, names, say=say)
    todo = plan.todo
    if todo and say:
        say(f"training {len(todo)} runs {where or f'on {min(workers, len(todo))} processes'}")
    run = runner or local_runner(workers)
    for job, ckpt in run(todo):
        record_trained(job, ckpt, plan.specs, names, say=say)
        if on_trained:
            on_trained()
    return plan.specs


def _trained_on(job: TrainJob, names: dict[str, str]) -> str:
    """What a run trained on, for a note: its scenario's name, or its family."""
    if job.serves:
        return f"family {Path(job.scenario_path).stem} (flown on {len(job.serves)} scenarios)"
    return names[job.scenario_path]


def _served(job: TrainJob) -> str:
    what = "/".join(entry.column for entry in job.entries)
    return f"{what} (training seed {job.train_seed})"
