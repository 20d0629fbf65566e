"""``recon bench | compare | report``: run suites, compare methods, write reports."""

from __future__ import annotations

import threading
import time
from pathlib import Path
from typing import Any

import typer

from toolkit.errors import ConfigError

__all__ = ["register", "bench", "compare", "report"]

_WORKERS = typer.Option(1, "--workers", "-j", help="Episodes run at once (processes).")
_BACKEND = typer.Option("local", "--backend", help="local (process pool) or ray.")
_ADDRESS = typer.Option(
    None, "--address", help="Join the Ray cluster at HOST:PORT (--backend ray; default: start "
    "a local instance of --workers CPUs)."
)
_BATCH = typer.Option(
    None, "--batch", help="Episodes per Ray task (--backend ray; default: from the cluster size)."
)
_RESUME = typer.Option(False, "--resume", help="Keep finished episodes in DIR, run the rest.")
_ALLOW_CHANGED = typer.Option(
    False, "--allow-changed", help="With --resume: go on although a scenario file, checkpoint "
    "or the code changed since the folder's run began (the report says so)."
)
_FIGURES = typer.Option(True, "--figures/--no-figures", help="Draw the report's figures.")
_PROGRESS = typer.Option(
    True, "--progress/--no-progress", help="Show live training lines and the episode bar "
    "(--no-progress: plain notes only, for logs)."
)
_ONLY = typer.Option(
    None, "--only", help="Train and run only these method labels of the suite (comma-separated); "
    "a later --resume adds the rest."
)


class _Bar:
    """Live progress: one line per running training (episodes done of total, the last greedy
    evaluation's success, time left), then the episode bar: done / total, rate, time left.

    Training lines come from polling ``DIR/train`` (:mod:`toolkit.eval.training_progress`)
    every ``poll_s`` seconds on a background thread; ``enabled=False`` shows nothing and
    prints notes as plain lines (``--no-progress``).
    """

    def __init__(self, out: Path, enabled: bool = True, poll_s: float = 2.0) -> None:
        from rich.progress import (
            BarColumn,
            MofNCompleteColumn,
            Progress,
            TextColumn,
            TimeElapsedColumn,
            TimeRemainingColumn,
        )

        from toolkit.eval.training_progress import TrainingWatcher

        self.enabled = enabled
        self.progress = Progress(
            TextColumn("[bold]{task.description}"),
            BarColumn(),
            MofNCompleteColumn(),
            TextColumn("{task.fields[rate]}"),
            TimeElapsedColumn(),
            TextColumn("left"),
            TimeRemainingColumn(),
            transient=False,
        )
        self.task: Any = None
        self.start = time.perf_counter()
        self.first: int | None = None
        self.watcher = TrainingWatcher(out)
        self.training: dict[tuple[str, str], Any] = {}
        self.poll_s = poll_s
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._watch, daemon=True)

    def _watch(self) -> None:
        """Poll the training runs until stopped."""
        while not self._stop.wait(self.poll_s):
            self.poll_training()

    def poll_training(self) -> None:
        """Add or update one line per training run found under ``DIR/train``."""
        from toolkit.eval.training_progress import status_text

        for run in self.watcher.poll():
            key = (run.label, run.scenario)
            detail = status_text(run)
            if key not in self.training:
                self.training[key] = self.progress.add_task(
                    f"train {run.label} on {run.scenario}", total=max(run.total, 1),
                    completed=run.done, rate=detail)
            self.progress.update(self.training[key], completed=run.done, rate=detail)

    def __call__(self, done: int, total: int) -> None:
        """Update the bar (called by the runner as episodes end)."""
        if not self.enabled:
            return
        if self.task is None:  # the first call comes once training is done
            self.first = done
            self.start = time.perf_counter()
            self.task = self.progress.add_task("episodes", total=total, completed=done,
                                               rate="")
            return
        elapsed = time.perf_counter() - self.start
        rate = (done - (self.first or 0)) / elapsed if elapsed > 0 else 0.0
        self.progress.update(self.task, completed=done, rate=f"{rate:.2f} ep/s")

    def say(self, text: str) -> None:
        """Print a note above the bar."""
        if self.enabled:
            self.progress.console.print(text)
        else:
            typer.echo(text)

    def __enter__(self) -> _Bar:
        if self.enabled:
            self.progress.start()
            self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        if self.enabled:
            self._stop.set()
            self._thread.join()
            self.poll_training()
            self.progress.stop()


#: Exit code of a bench or compare in which some episodes failed or have invalid metrics.
EXIT_FLAGGED = 3


def _run(suite: Any, out: Path, workers: int, backend: str, address: str | None,
         resume: bool, figures: bool, batch: int | None = None,
         only: list[str] | None = None, allow_changed: bool = False,
         progress: bool = True) -> None:
    """Run a validated suite into ``out`` with a progress bar, then write the report; exit
    with :data:`EXIT_FLAGGED` when some rows are not ok."""
    from toolkit.eval.benchmark import run_benchmark
    from toolkit.eval.report import write_report

    if allow_changed and not resume:
        raise ConfigError("--allow-changed", "flag", "only goes with --resume")
    start = time.perf_counter()
    with _Bar(out, enabled=progress) as bar:
        run = run_benchmark(suite, out, workers=workers, backend=backend, address=address,
                            resume=resume, progress=bar, say=bar.say, batch=batch,
                            only=only, allow_changed=allow_changed)
    wall = time.perf_counter() - start
    path = write_report(out, figures=figures)
    typer.echo(
        f"{run.ran} episodes run, {run.skipped} already done, {wall:.1f} s; "
        f"results: {out / 'results.csv'}; report: {path}"
    )
    flagged = run.flagged
    if flagged:
        failed = sum(1 for row in flagged if row.get("status") == "failed")
        typer.echo(f"warning: {failed} episodes failed and {len(flagged) - failed} have "
                   f"invalid metrics (of {len(run.rows)}); listed in {path}", err=True)
        raise typer.Exit(EXIT_FLAGGED)


def bench(
    suite: Path = typer.Option(..., "--suite", help="Suite file (scenarios/suites/*.yaml)."),
    out: Path = typer.Option(..., "--out", help="Output directory (must be new or empty)."),
    workers: int = _WORKERS,
    backend: str = _BACKEND,
    address: str | None = _ADDRESS,
    resume: bool = _RESUME,
    figures: bool = _FIGURES,
    batch: int | None = _BATCH,
    only: str | None = _ONLY,
    allow_changed: bool = _ALLOW_CHANGED,
    progress: bool = _PROGRESS,
) -> None:
    """Run a suite: scenarios × methods × seeds into DIR/results.csv, then the report (exit
    code 3 when some episodes failed or have invalid metrics)."""
    from toolkit.eval.suite import load_suite

    labels = [m.strip() for m in only.split(",") if m.strip()] if only is not None else None
    _run(load_suite(suite), out, workers, backend, address, resume, figures, batch, labels,
         allow_changed, progress)


def _labelled(specs: list[str]) -> list[dict[str, str]]:
    """Suite method entries for specs; a name given twice is labelled NAME-1, NAME-2, ..."""
    names = [s.partition("=")[0].strip() for s in specs]
    seen: dict[str, int] = {}
    out = []
    for spec, name in zip(specs, names, strict=True):
        entry = {"name": name}
        if "=" in spec:
            entry["arg"] = spec.partition("=")[2].strip()
        if names.count(name) > 1:
            seen[name] = seen.get(name, 0) + 1
            entry["label"] = f"{name}-{seen[name]}"
        out.append(entry)
    return out


def compare(
    scenario: Path = typer.Option(..., "--scenario", help="Scenario file."),
    methods: str = typer.Option(..., "--methods", help="Comma-separated specs: vdn=CKPT,sweep"),
    seeds: int = typer.Option(10, "--seeds", help="Episodes per method (seeds 0..n-1)."),
    out: Path = typer.Option(..., "--out", help="Output directory (must be new or empty)."),
    workers: int = _WORKERS,
    backend: str = _BACKEND,
    address: str | None = _ADDRESS,
    resume: bool = _RESUME,
    figures: bool = _FIGURES,
    batch: int | None = _BATCH,
    allow_changed: bool = _ALLOW_CHANGED,
    progress: bool = _PROGRESS,
) -> None:
    """Compare methods on one scenario (a one-scenario bench); a method named twice (two
    checkpoints) is labelled NAME-1, NAME-2 in order."""
    specs = _labelled([m.strip() for m in methods.split(",") if m.strip()])
    data = {
        "name": f"compare-{scenario.stem}",
        "scenarios": [str(scenario)],
        "methods": specs,
        "seeds": seeds,
    }
    _run(_compare_suite(data), out, workers, backend, address, resume, figures,
         batch, allow_changed=allow_changed, progress=progress)


#: The ``compare`` flag that gave each field of the suite it builds.
_COMPARE_FLAGS = {"scenarios": "--scenario", "seeds": "--seeds", "methods": "--methods"}


def _compare_suite(data: dict[str, Any]) -> Any:
    """The one-scenario suite of ``compare``; an error names the flag that gave the field."""
    from toolkit.errors import SuiteError
    from toolkit.eval.suite import suite_from_dict

    try:
        return suite_from_dict(data, "compare")
    except SuiteError as exc:
        head, _, rest = exc.field.partition(".")
        flag = _COMPARE_FLAGS.get(head, "compare")
        if head == "methods" and rest:  # methods.1.name → the second spec of --methods
            index = rest.partition(".")[0]
            if index.isdigit() and int(index) < len(data["methods"]):
                entry = data["methods"][int(index)]
                spec = entry["name"] + (f"={entry['arg']}" if "arg" in entry else "")
                raise ConfigError(flag, spec, exc.reason) from None
        raise ConfigError(flag, head, exc.reason) from None


def report(
    run_dir: Path = typer.Argument(..., metavar="DIR", help="A bench/compare output directory."),
    figures: bool = _FIGURES,
) -> None:
    """(Re)write DIR/report.md, DIR/summary.csv, the statistics files (verdict.csv,
    aggregate.csv, poi.csv, normalisation.csv, marl_eval.json) and DIR/figures/ from
    DIR/results.csv."""
    from toolkit.eval.report import write_report

    typer.echo(f"report: {write_report(run_dir, figures=figures)}")


def register(app: typer.Typer) -> None:
    """Add the ``bench``, ``compare`` and ``report`` verbs to the CLI."""
    app.command("bench")(bench)
    app.command("compare")(compare)
    app.command("report")(report)
