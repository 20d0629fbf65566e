"""The Ray backend's driver side: training runs and episode batches as Ray tasks.

:class:`RayRunner` joins a cluster (``address``) or starts a local instance, then

- runs training jobs (:meth:`RayRunner.train`), one task per suite entry × scenario, and
  unpacks each returned run folder into the output folder;
- runs episodes (:meth:`RayRunner.episodes`) in batches of several seeds per task
  (:func:`batch_size`) and writes each returned episode log into the output folder before
  it yields the episode's row.

Workers get data, never paths of the driver (:mod:`toolkit.eval.remote`): the scenario as
its YAML text, a checkpoint as bytes put into the object store once. A worker that dies is
replaced and its task run again (``max_retries``); a task that fails, or dies more often
than that, stops the run with one line naming it, after every finished row came back.
What ran where is counted per node (:attr:`RayRunner.nodes`, written to ``versions.json``).
"""

from __future__ import annotations

import logging
import math
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path
from typing import Any

from toolkit.errors import ConfigError, ReconError, SuiteError
from toolkit.eval.live_training import PERIOD_S, Mirror, new_queue
from toolkit.eval.remote import (
    BatchResult,
    EpisodeBatch,
    NodeInfo,
    ScenarioData,
    TrainPayload,
    TrainResult,
    run_batch,
    run_training,
    scenario_where,
    unpack,
)
from toolkit.eval.results import Key, with_train_seed
from toolkit.eval.training import TrainJob
from toolkit.eval.workers import Row, Task, run_task, worker_pythonpath

#: Times Ray runs a task again after its worker process died.
MAX_RETRIES = 3
#: Every task: one CPU, retried when its worker dies, spread over the nodes (Ray's default
#: fills the driver's node first and leaves a small suite on it alone).
TASK_OPTIONS: dict[str, Any] = {
    "num_cpus": 1, "max_retries": MAX_RETRIES, "scheduling_strategy": "SPREAD",
}
#: Most episodes in one task (more would only spoil the balance between workers).
MAX_BATCH = 8
#: Aim at this many tasks per CPU of the cluster, so CPUs rarely idle at the end.
TASKS_PER_CPU = 3
#: What to install where Ray is missing.
RAY_EXTRA = "pip install 'recon-uav[ray]' -c constraints.txt"


class TaskError(ReconError):
    """A Ray task that failed: its one-line description and the reason."""


def need_ray() -> None:
    """Raise a one-line ConfigError when Ray is not installed."""
    try:
        import ray  # noqa: F401
    except ImportError:
        raise ConfigError(
            "--backend", "ray", f"Ray is not installed; install the extra: {RAY_EXTRA}"
        ) from None


def batch_size(episodes: int, cpus: int) -> int:
    """Seeds per task: about :data:`TASKS_PER_CPU` tasks per CPU, at most :data:`MAX_BATCH`."""
    return max(1, min(MAX_BATCH, math.ceil(episodes / (TASKS_PER_CPU * max(1, cpus)))))


def _write_atomic(path: Path, data: bytes) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_bytes(data)
    tmp.replace(path)


class RayRunner:
    """A Ray session for one benchmark run (see the module doc)."""

    def __init__(
        self, workers: int = 1, address: str | None = None, batch: int | None = None
    ) -> None:
        self.workers = workers
        self.address = address
        self.batch = batch
        self.started = False
        self.nodes: dict[str, dict[str, Any]] = {}
        self._files: dict[str, Any] = {}
        self._scenarios: dict[str, ScenarioData] = {}
        self._nodes: list[str] | None = None  # the nodes tasks take in turn (_cpu_nodes)
        self._turn = 0

    # ------------------------------------------------------------------------- session
    def __enter__(self) -> RayRunner:
        need_ray()
        import ray

        if not ray.is_initialized():
            env = {"env_vars": {"PYTHONPATH": worker_pythonpath(), "OMP_NUM_THREADS": "1"}}
            quiet = {"log_to_driver": False, "logging_level": logging.WARNING}
            try:
                if self.address:
                    ray.init(address=self.address, runtime_env=env, **quiet)
                else:
                    # "local": a new instance, even where another cluster runs on this machine
                    ray.init(address="local", num_cpus=self.workers, include_dashboard=False,
                             runtime_env=env, **quiet)
            except (ConnectionError, RuntimeError, ValueError) as exc:
                where = self.address or "a local instance"
                raise ConfigError("--address", str(where),
                                  f"cannot start or join Ray: {' '.join(str(exc).split())}"
                                  ) from None
            self.started = True
        return self

    def __exit__(self, *exc: object) -> None:
        if self.started:
            import ray

            ray.shutdown()
            self.started = False

    def cpus(self) -> int:
        """CPUs of the cluster."""
        import ray

        return max(1, int(ray.cluster_resources().get("CPU", 1)))

    def summary(self) -> dict[str, Any]:
        """The ``ray`` section of ``versions.json``: address and what ran on each node."""
        return {"address": self.address or "local instance", "nodes": self.nodes}

    # ------------------------------------------------------------------------ payloads
    def scenario(self, path: str) -> ScenarioData:
        """The scenario at suite path ``path`` as data (read once)."""
        from toolkit.scenario import load_scenario

        key = str(Path(path).resolve())
        if key not in self._scenarios:
            text = Path(path).read_text(encoding="utf-8")
            self._scenarios[key] = ScenarioData(load_scenario(path).name, scenario_where(path),
                                                text)
        return self._scenarios[key]

    def file_ref(self, path: str) -> Any:
        """An object-store reference to a driver file's bytes (put once per file)."""
        import ray

        key = str(Path(path).resolve())
        if key not in self._files:
            self._files[key] = ray.put(Path(key).read_bytes())
        return self._files[key]

    def _shipped(self, spec: str) -> tuple[str | None, Any]:
        """For a spec ``name=FILE`` naming a driver file: the file name and its bytes' ref."""
        _, sep, arg = spec.partition("=")
        if sep and arg and Path(arg).is_file():
            return Path(arg).name, self.file_ref(arg)
        return None, None

    def _count(self, node: NodeInfo, key: str, n: int) -> None:
        entry = self.nodes.setdefault(
            node.node_id, {"hostname": node.hostname, "episodes": 0, "training_runs": 0,
                           "tasks_dir": str(Path(node.folder).parent),
                           "versions": node.versions}
        )
        entry[key] += n

    # --------------------------------------------------------------------------- tasks
    def _submit(self, remote: Any, *args: Any) -> Any:
        """Submit one task; every task's arguments pass here.

        Tasks take the nodes with CPUs in turn, with a soft affinity: a node that is gone or
        full lets Ray place the task elsewhere. SPREAD alone is best effort, and on a busy
        machine it left a small suite on the first node whose worker was up.
        """
        from ray.util.scheduling_strategies import NodeAffinitySchedulingStrategy

        nodes = self._cpu_nodes()
        if nodes:
            node = nodes[self._turn % len(nodes)]
            self._turn += 1
            remote = remote.options(
                scheduling_strategy=NodeAffinitySchedulingStrategy(node, soft=True))
        return remote.remote(*args)

    def _cpu_nodes(self) -> list[str]:
        """Ids of the alive nodes that offer CPUs, in a fixed order (read once)."""
        if self._nodes is None:
            import ray

            self._nodes = sorted(n["NodeID"] for n in ray.nodes()
                                 if n.get("Alive") and n.get("Resources", {}).get("CPU", 0) > 0)
        return self._nodes

    def _wait(
        self, pending: dict[Any, tuple[Any, Any]], meanwhile: Callable[[], Any] | None = None
    ) -> Iterator[tuple[Any, Any, Any]]:
        """Yield (payload, context, result) as tasks end, for ``pending``: ref → (payload,
        context), calling ``meanwhile`` every :data:`PERIOD_S` seconds and before each yield.
        A task Ray gave up on raises TaskError; the others are then cancelled."""
        import ray

        try:
            while pending:
                timeout = None if meanwhile is None else PERIOD_S
                done, _ = ray.wait(list(pending), num_returns=1, timeout=timeout)
                if meanwhile is not None:
                    meanwhile()
                if not done:
                    continue
                payload, context = pending.pop(done[0])
                try:
                    result = ray.get(done[0])
                except ray.exceptions.RayError as exc:
                    reason = " ".join(str(exc).split())[:300]
                    raise TaskError(f"Ray task {payload.describe()} failed: {reason}") from None
                yield payload, context, result
        finally:
            for ref in pending:
                ray.cancel(ref, force=True)

    def train(self, jobs: Sequence[TrainJob]) -> Iterator[tuple[TrainJob, Path]]:
        """Run training jobs as Ray tasks; unpack each run into its driver folder and yield
        (job, checkpoint there). An unmarked folder left by a killed run is replaced. While
        they train, their progress files are mirrored into those folders (:class:`Mirror`)."""
        import shutil

        import ray

        remote = ray.remote(**TASK_OPTIONS)(run_training)
        if any(job.serves for job in jobs):
            column = next(job for job in jobs if job.serves).entry.column
            raise SuiteError(column, "train.family", "training over a family runs on the local "
                             "backend only (--backend local)")
        queue = new_queue()
        mirror = Mirror(queue, {k: Path(job.run_dir) for k, job in enumerate(jobs)})
        pending: dict[Any, tuple[Any, Any]] = {}
        try:
            for run, job in enumerate(jobs):
                entry = job.entry.model_copy(update={"scenarios": None})  # driver paths stay
                payload = TrainPayload(entry, self.scenario(job.scenario_path), run)
                pending[self._submit(remote, payload, queue)] = (payload, job)
            for payload, job, result in self._wait(pending, mirror.drain):
                assert isinstance(result, TrainResult)
                mirror.close(payload.run)
                if result.error:
                    raise TaskError(result.error)
                run_dir = Path(job.run_dir)
                if run_dir.exists():
                    shutil.rmtree(run_dir)
                unpack(result.archive, run_dir)
                self._count(result.node, "training_runs", 1)
                yield job, run_dir / result.checkpoint
        finally:
            queue.shutdown(force=True)

    def batches(self, tasks: Sequence[Task]) -> list[tuple[EpisodeBatch, list[Task]]]:
        """Group tasks by (scenario, method, training run) into batches of :func:`batch_size`
        seeds."""
        size = self.batch or batch_size(len(tasks), self.cpus())
        groups: dict[tuple[str, str, str, int | None], list[Task]] = {}
        for task in tasks:
            groups.setdefault((task.scenario_path, task.label, task.spec, task.train_seed),
                              []).append(task)
        out = []
        for (path, label, spec, train_seed), group in groups.items():
            scenario = self.scenario(path)
            name, _ = self._shipped(spec)
            sent = f"{spec.partition('=')[0]}={name}" if name else spec  # no driver path
            for i in range(0, len(group), size):
                part = group[i:i + size]
                keep = frozenset(t.seed for t in part if t.log_path)
                seeds = tuple(t.seed for t in part)
                out.append((EpisodeBatch(scenario, label, sent, seeds, keep, name, train_seed),
                            part))
        return out

    def episodes(
        self, tasks: Sequence[Task], fn: Callable[[Task], Row] = run_task
    ) -> Iterator[Row]:
        """Run episodes as batched Ray tasks; yield rows as batches end (logs written first).

        ``fn`` runs one episode in the worker (the real one by default)."""
        import ray

        remote = ray.remote(**TASK_OPTIONS)(run_batch)
        pending: dict[Any, tuple[Any, Any]] = {}
        logs: dict[Key, str | None] = {t.key: t.log_path for t in tasks}
        for batch, part in self.batches(tasks):
            _, ref = self._shipped(part[0].spec)
            extra = (fn,) if fn is not run_task else ()
            pending[self._submit(remote, batch, ref, *extra)] = (batch, None)
        for batch, _, result in self._wait(pending):
            assert isinstance(result, BatchResult)
            for episode in result.episodes:
                key = (batch.scenario.name, batch.label, batch.train_seed,
                       int(episode.row["seed"]))
                target = logs.get(key)
                if target and episode.log is not None:
                    _write_atomic(Path(target), episode.log)
                yield with_train_seed(episode.row, batch.train_seed)
            self._count(result.node, "episodes", len(result.episodes))
            if result.error:
                raise TaskError(result.error)

