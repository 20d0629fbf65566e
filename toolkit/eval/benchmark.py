"""Benchmark = scenarios × methods × seeds, run on local processes or a Ray cluster.

:func:`run_benchmark` trains what the suite asks for, expands the
:class:`~toolkit.eval.suite.Suite` into episode tasks, skips the ones already in
``DIR/results.csv`` (``resume``), runs the rest in parallel and appends each row as it
arrives (:class:`~toolkit.eval.results.ResultsWriter`), then sorts the file.
``suite.resolved.yaml`` and ``versions.json`` are written beside the results, and
``timing.json`` (:mod:`toolkit.eval.timing`) gains this invocation's wall times.

On the local backend training runs and episodes share one process pool: the training runs
are queued first, largest first, then every episode whose method is already known, and each
finished run queues its own episodes. A worker that no training run needs runs episodes,
so a suite's wall time is about its longest training run plus that run's episodes, not all
training and then all episodes.

On the Ray backend (:class:`~toolkit.eval.cluster.RayRunner`) training runs and episode
batches are Ray tasks that get their inputs as data and return rows, logs and run folders
as data: only this process writes ``DIR``, so the nodes need no shared file system.
"""

from __future__ import annotations

import json
import os
from collections import defaultdict
from collections.abc import Callable, Collection, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from toolkit.errors import ConfigError, ScenarioError
from toolkit.eval.family_suite import FamilyDraws, expand_families
from toolkit.eval.harness import unrun_row
from toolkit.eval.provenance import VERSIONED, versions
from toolkit.eval.results import (
    RESULT_COLUMNS,
    Key,
    ResultsWriter,
    check_header,
    read_results,
    row_key,
    sort_key,
    upgrade_header,
    with_train_seed,
    write_sorted,
)
from toolkit.eval.suite import Suite, resume_problem, suite_growth
from toolkit.eval.timing import RunClock
from toolkit.eval.training import (
    SpecKey,
    TrainingPlan,
    given_specs,
    plan_training,
    record_trained,
    run_entries,
    run_train_job,
    train_methods,
)
from toolkit.eval.validity import is_ok
from toolkit.eval.workers import (
    WORKER_DIED,
    Row,
    Task,
    Work,
    WorkerDiedError,
    check_options,
    run_local_growing,
    run_task,
)
from toolkit.folder_lock import folder_lock, visible_entries
from toolkit.input_digests import check_inputs
from toolkit.names import label_problem

__all__ = ["VERSIONED", "BenchmarkRun", "run_benchmark", "versions"]


def log_name(scenario: str, label: str, seed: int) -> str:
    """File name of a kept episode log."""
    return f"{scenario}__{label}__seed{seed}.npz"


def scenario_names(suite: Suite, known: dict[str, str] | None = None) -> dict[str, str]:
    """Map each scenario path of the suite to its scenario ``name``; a name that cannot name
    files (:mod:`toolkit.names`) or that two files share is refused. ``known`` names (the
    draws of family entries, not yet written) are not read."""
    from toolkit.scenario import load_scenario

    known = known or {}
    names: dict[str, str] = {}
    for path in suite.scenarios:
        name = known[path] if path in known else load_scenario(path).name
        problem = label_problem(name)
        if problem:
            raise ScenarioError(path, "name", f"names files and rows: {problem}")
        other = next((p for p, n in names.items() if n == name), None)
        if other is not None:
            raise ScenarioError(path, "name", f"{name!r} is also the name of {other}: rows "
                                "are keyed by scenario name, give each scenario its own")
        names[path] = name
    return names


def make_tasks(
    suite: Suite, out_dir: Path, specs: dict[SpecKey, str], names: dict[str, str],
    only: Collection[SpecKey] | None = None,
) -> list[Task]:
    """Expand the suite into tasks, in suite order: every method entry's runs (one per
    training seed; one for an untrained entry) × the suite's seeds.
    ``specs[(label, scenario_path, train_seed)]`` is the method spec. ``only`` keeps the
    keys it names. Episode logs are kept for an entry's first run only.

    Paths in tasks are absolute: a Ray worker need not share the driver's directory.
    """
    tasks = []
    logs = out_dir.resolve() / "logs"
    for path in suite.scenarios:
        for method in suite.methods:
            if not suite.runs_on(method, path):
                continue
            for r, (train_seed, _) in enumerate(run_entries(method)):
                key = (method.column, path, train_seed)
                if only is not None and key not in only:
                    continue
                for k, seed in enumerate(suite.seeds):
                    keep = r == 0 and k < suite.keep_logs
                    name = names[path]
                    log = str(logs / log_name(name, method.column, seed)) if keep else None
                    full = str(Path(path).resolve())
                    tasks.append(Task(full, name, method.column, specs[key], seed, log,
                                      train_seed))
    return tasks


def check_methods(specs: dict[SpecKey, str]) -> None:
    """Build every method once here, so a bad name or checkpoint fails before any episode."""
    from toolkit.methods import make_method

    first = {spec: key[0] for key, spec in sorted(specs.items(), key=str, reverse=True)}
    for spec, label in sorted(first.items()):
        make_method(spec, f"method {label}")


def suite_inputs(suite: Suite) -> dict[str, str]:
    """The input files of a suite run, by what they are: each scenario file and each file
    a method entry names (a checkpoint)."""
    files = {f"scenario {path}": path for path in suite.scenarios}
    files.update({f"family {spec.family}": spec.family for spec in suite.families})
    for method in suite.methods:
        arg = method.checkpoint or method.arg
        if arg and Path(arg).is_file():
            files[f"checkpoint of {method.column}"] = arg
    return files


def prepare_out_dir(out_dir: Path, suite: Suite, resume: bool,
                    allow_changed: bool = False, family: FamilyDraws | None = None,
                    say: Callable[[str], None] | None = None) -> list[dict[str, str]]:
    """Create ``out_dir``; refuse a non-empty one unless resuming the same suite from the
    same inputs (:mod:`toolkit.input_digests`; ``allow_changed`` accepts changed ones and
    returns them). A suite grown by methods or scenarios resumes too
    (:func:`~toolkit.eval.suite.resume_problem`; ``say`` hears what it adds). The draws
    of ``family`` are written there before the inputs are read."""
    columns = RESULT_COLUMNS + (family.columns if family is not None else ())
    resolved = out_dir / "suite.resolved.yaml"
    if out_dir.exists() and visible_entries(out_dir):
        if not resume:
            raise ConfigError(
                str(out_dir), "--out", "directory is not empty; pass --resume or another --out"
            )
        if resolved.is_file():
            before = yaml.safe_load(resolved.read_text())
            problem = resume_problem(before, suite)
            if problem is not None:
                raise ConfigError(
                    str(out_dir), "--resume", f"the suite differs from the one run there: "
                    f"{problem}"
                )
            grown = suite_growth(before, suite)
            if grown and say:
                say("the suite grew since this folder's run began: " + ", ".join(grown))
        # a file from before train_seed gains the column; rows of another version are
        # refused before this run writes anything there
        upgrade_header(out_dir / "results.csv", suite.single_train_seeds())
        check_header(out_dir / "results.csv", columns)
    out_dir.mkdir(parents=True, exist_ok=True)
    if family is not None:
        family.write()
    changes = check_inputs(out_dir, suite_inputs(suite), resume=resume,
                           allow_changed=allow_changed)
    resolved.write_text(yaml.safe_dump(suite.to_dict(), sort_keys=False))
    (out_dir / "versions.json").write_text(json.dumps(versions(), indent=2) + "\n")
    return changes


def note_nodes(out_dir: Path, summary: dict[str, Any]) -> None:
    """Add the Ray backend's ``ray`` section (address, what ran on each node) to
    ``versions.json``."""
    path = out_dir / "versions.json"
    data = json.loads(path.read_text()) if path.is_file() else versions()
    data["ray"] = summary
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(json.dumps(data, indent=2) + "\n")
    tmp.replace(path)


@dataclass
class BenchmarkRun:
    """What a benchmark run did: the rows now in ``results.csv`` and how many it ran."""

    rows: list[Row]
    ran: int
    skipped: int

    @property
    def flagged(self) -> list[Row]:
        """The rows whose status is not ``ok`` (failed episodes, invalid metrics)."""
        return [row for row in self.rows if not is_ok(row)]


def run_benchmark(
    suite: Suite,
    out_dir: str | os.PathLike[str],
    *,
    workers: int = 1,
    backend: str = "local",
    address: str | None = None,
    resume: bool = False,
    fn: Callable[[Task], Row] = run_task,
    progress: Callable[[int, int], None] | None = None,
    limit: int | None = None,
    say: Callable[[str], None] | None = None,
    batch: int | None = None,
    only: Sequence[str] | None = None,
    allow_changed: bool = False,
) -> BenchmarkRun:
    """Run ``suite`` into ``out_dir`` (see module doc).

    ``fn`` runs one episode in a worker (the real episode by default; tests and perf pass
    stand-ins). ``progress(done, total)`` is called as rows arrive; ``limit`` stops after
    that many new episodes (what a killed run leaves behind, for tests and tools); ``say``
    receives one-line notes (training runs). ``address`` joins a Ray cluster
    (``backend="ray"`` only; without it a local instance of ``workers`` CPUs is started);
    ``batch`` is the number of episodes per Ray task (default: from the cluster's size).
    ``only`` names the method labels to train and run now (:meth:`Suite.only`); the folder
    keeps the whole suite, so a later resumed run adds the others. ``allow_changed`` lets a
    resumed run go on from changed input files or code (:func:`prepare_out_dir`).
    """
    check_options(workers, backend)
    if address and backend != "ray":
        raise ConfigError("--address", address, "joins a Ray cluster: give --backend ray")
    if batch is not None and batch < 1:
        raise ConfigError("--batch", "batch", f"must be >= 1 (got {batch})")
    runner = None
    if backend == "ray":
        from toolkit.eval.cluster import RayRunner, need_ray

        need_ray()
        runner = RayRunner(workers, address, batch)
    out = Path(out_dir)
    # every draw of the family entries is made here, before the folder is touched
    family = expand_families(suite, out, say if fn is run_task else None)
    whole, suite = family.suite, family.suite.only(only)
    given = given_specs(suite)
    if fn is run_task:  # a bad name or checkpoint stops here, before anything is written
        check_methods(given)
    names = scenario_names(suite, family.names)  # a broken file stops here, before the folder
    with folder_lock(out, "--out"):
        changes = prepare_out_dir(out, whole, resume, allow_changed, family, say)
        if changes and say:
            say("inputs changed since this folder's run began: "
                + ", ".join(c["what"] for c in changes) + " (--allow-changed)")
        return _run_in(suite, out, names, given, runner, workers, fn, progress, limit, say,
                       family)


def _run_in(
    suite: Suite, out: Path, names: dict[str, str], given: dict[tuple[str, str], str],
    runner: Any, workers: int, fn: Callable[[Task], Row],
    progress: Callable[[int, int], None] | None, limit: int | None,
    say: Callable[[str], None] | None, family: FamilyDraws | None = None,
) -> BenchmarkRun:
    """Train and run ``suite`` into the prepared, locked ``out`` (locally without
    ``runner``, else as Ray tasks)."""
    clock = RunClock(out, workers, backend="local" if runner is None else "ray")
    clock.training_started()
    try:
        if runner is None:
            plan = plan_training(suite, out, names, say=say)
            if fn is run_task:
                check_methods({key: spec for key, spec in plan.specs.items()
                               if key not in given})
            return _local(suite, out, names, plan, workers, fn, progress, limit, clock, say,
                          family)
        with runner:
            try:
                specs = train_methods(suite, out, names, say=say, runner=runner.train,
                                      where=f"as Ray tasks on {runner.cpus()} CPUs",
                                      on_trained=clock.trained_one)
                clock.training_done()
                if fn is run_task:
                    check_methods({key: spec for key, spec in specs.items()
                                   if key not in given})
                tasks = make_tasks(suite, out, specs, names)
                clock.episodes_started()
                return _episodes(tasks, out / "results.csv",
                                 lambda todo: runner.episodes(todo, fn), progress, limit, clock,
                                 family)
            finally:
                note_nodes(out, runner.summary())
    finally:
        clock.close()


def _local(
    suite: Suite,
    out: Path,
    names: dict[str, str],
    plan: TrainingPlan,
    workers: int,
    fn: Callable[[Task], Row],
    progress: Callable[[int, int], None] | None,
    limit: int | None,
    clock: RunClock,
    say: Callable[[str], None] | None,
    family: FamilyDraws | None = None,
) -> BenchmarkRun:
    """Training runs and episodes on one local pool: the training runs are queued first,
    largest first, then the episodes whose method is known; each finished run queues its
    own. So a worker that no training run needs runs episodes, and a long run delays only
    its own episodes. No row depends on where or when it ran."""
    results_path = out / "results.csv"
    # a task's key does not depend on its spec, so any spec does here
    wanted = {task.key for task in make_tasks(suite, out, defaultdict(str), names)}
    done_rows = read_results(results_path)
    done = {row_key(r) for r in done_rows} & wanted
    budget = [len(wanted) if limit is None else limit]
    left = [len(plan.todo)]

    def episodes(keys: Collection[SpecKey]) -> list[Work]:
        todo = [t for t in make_tasks(suite, out, plan.specs, names, only=keys)
                if t.key not in done][:budget[0]]
        budget[0] -= len(todo)
        if todo:
            clock.episodes_started()
        return [(fn, t) for t in todo]

    def more(piece: Work, result: Any) -> list[Work]:
        if piece[0] is not run_train_job:
            return []
        _, ckpt = result
        keys = record_trained(piece[1], Path(ckpt), plan.specs, names, say=say)
        clock.trained_one()
        left[0] -= 1
        if not left[0]:
            clock.training_done()
        if fn is run_task:
            check_methods({key: plan.specs[key] for key in keys})
        return episodes(keys)

    if plan.todo and say:
        say(f"training {len(plan.todo)} runs on {min(workers, len(plan.todo))} processes; "
            "episodes alongside")
    work: list[Work] = [(run_train_job, job) for job in plan.todo]
    work += episodes(list(plan.specs))
    if not plan.todo:
        clock.training_done()
    def died(piece: Work) -> Row:
        if piece[0] is run_train_job:
            job = piece[1]
            raise WorkerDiedError(f"training {job.entry.column} on {job.scenario_path}: "
                                  f"{WORKER_DIED}; --resume continues it")
        task = piece[1]
        return unrun_row(task.scenario_path, task.label, task.seed, WORKER_DIED)

    ended = run_local_growing(work, workers, more, died) if work else iter(())
    rows = (with_train_seed(row, task.train_seed) for piece_fn, task, row in ended
            if piece_fn is not run_train_job)
    return _write_rows(rows, results_path, wanted, done_rows, progress, clock, family)


def _episodes(
    tasks: list[Task],
    results_path: Path,
    run: Callable[[list[Task]], Iterator[Row]],
    progress: Callable[[int, int], None] | None,
    limit: int | None,
    clock: RunClock | None = None,
    family: FamilyDraws | None = None,
) -> BenchmarkRun:
    """Run the tasks not yet in ``results_path``, appending each row as it arrives."""
    done_rows = read_results(results_path)
    wanted = {t.key for t in tasks}
    done = {row_key(r) for r in done_rows} & wanted
    todo = [t for t in tasks if t.key not in done]
    if limit is not None:
        todo = todo[:limit]
    return _write_rows(run(todo) if todo else iter(()), results_path, wanted, done_rows,
                       progress, clock, family)


def _write_rows(
    new_rows: Iterator[Row],
    results_path: Path,
    wanted: set[Key],
    done_rows: list[Row],
    progress: Callable[[int, int], None] | None,
    clock: RunClock | None,
    family: FamilyDraws | None = None,
) -> BenchmarkRun:
    """Append each of ``new_rows`` to ``results_path`` as it arrives (never one episode
    twice), with a family draw's columns; sort the file once every wanted episode is in it."""
    columns = RESULT_COLUMNS + (family.columns if family is not None else ())
    done = {row_key(r) for r in done_rows} & wanted
    total = len(wanted)
    if progress:
        progress(len(done), total)
    rows = list(done_rows)
    ran = 0
    with ResultsWriter(results_path, columns) as writer:
        for row in new_rows:
            if row_key(row) in done:
                continue
            if family is not None and family.draws:
                row = family.complete(row)
            writer.write(row)
            done.add(row_key(row))
            rows.append(row)
            ran += 1
            if clock:
                clock.episode_done()
            if progress:
                progress(len(done), total)
    if done >= wanted:
        write_sorted(results_path, rows, columns)
    return BenchmarkRun(rows=sorted(rows, key=sort_key), ran=ran, skipped=total - ran)
