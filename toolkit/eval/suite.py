"""Benchmark suite files: scenarios × methods × seeds, validated into a :class:`Suite`.

A suite file (``scenarios/suites/*.yaml``)::

    name: quick                     # str, required
    description: "..."              # str [""]
    scenarios: [tiny, paper]        # scenario names (scenarios/NAME.yaml) or paths
                                    # relative to the suite file
    families:                       # draws of scenario families (toolkit.eval.family_suite)
      - {family: clutter, draws: 10, split: test}   # every sweep cell × 10 draws
    methods:                        # method names (toolkit.methods: built-ins, module:Class,
      - sweep                       # plug-ins of the recon.methods entry points)
      - classical
      - vdn=runs/vdn/checkpoint.pt  # name=ARG, ARG passed to the method
      - mypkg.mine:MyController     # any importable Controller class
      - {name: vdn, label: vdn-50, train: {episodes: 50}}   # train first, per scenario
      - {name: qmix, train: {episodes: 50, seeds: [0, 1, 2]}}  # one training run per seed
      - {name: qmix, checkpoint: runs/qmix/checkpoint.pt}
      - {name: vdn, label: vdn-paper, checkpoint: ck.pt, scenarios: [paper]}  # only there
                                    # (checkpoint: from here, the suite's folder or the repo)
    seeds: 5                        # int n (seeds 0..n-1) or an explicit list [0, 7, 9]
    keep_logs: 1                    # episode logs kept per (scenario, method) for figures [1]
    axis:                           # optional: scenarios as levels of one disturbance; the
      label: mean wind (m/s)        # report draws success, time to all detected and energy
      points: {calm: 0, windy: 4}   # against it, one line per method (by scenario name)

Labels (the ``method`` column of ``results.csv``) default to the method name and must be
unique within a suite; they name files, so they hold only letters, digits and ``_ . - + :``
(:mod:`toolkit.names`). A scenario listed twice and seeds outside ``0 .. 2**32 - 1`` are
refused. A bad file raises :class:`~toolkit.errors.SuiteError` naming the
file, the field and the reason.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import yaml
from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    ValidationError,
    field_validator,
    model_validator,
)

from toolkit.errors import ConfigError, SuiteError
from toolkit.eval.family_suite import FamilySpec, check_family_entries, relative_path
from toolkit.names import MAX_SEED, label_problem, seed_problem
from toolkit.resources import data_root, find_shipped

#: Most seeds a suite may ask for with ``seeds: N``.
MAX_SEEDS = 100_000


class TrainSpec(BaseModel):
    """Training a learned method before it is benchmarked: one run per scenario and training
    seed (``seed`` for one run, or ``seeds`` for several; each run is scored on every
    episode seed of the suite)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    episodes: int = Field(gt=0, description="Training episodes.")
    seed: int = Field(default=0, ge=0, le=MAX_SEED, description="Training seed of a single run.")
    seeds: tuple[int, ...] | None = Field(
        default=None, min_length=1,
        description="Training seeds, one run each (int n: seeds 0..n-1) [the one seed].",
    )
    options: dict[str, Any] = Field(
        default_factory=dict, description="Further learner config fields, passed through."
    )
    family: str | None = Field(
        default=None, min_length=1,
        description="Train once over this family (a file from the suite's folder or a "
        "shipped name: its train split, selected on validation) and fly that one policy on "
        "every scenario of the entry [none: one run per scenario].",
    )

    @field_validator("seeds", mode="before")
    @classmethod
    def _expand_train_seeds(cls, value: Any) -> Any:
        return expand_seeds(value)

    @field_validator("seeds")
    @classmethod
    def _check_train_seeds(cls, value: tuple[int, ...] | None) -> tuple[int, ...] | None:
        return None if value is None else check_seeds(value)

    @model_validator(mode="after")
    def _one_of_seed_seeds(self) -> TrainSpec:
        if self.seeds is not None and "seed" in self.model_fields_set:
            raise ValueError("give seed (one run) or seeds (one run per seed), not both")
        return self

    def train_seeds(self) -> tuple[int, ...]:
        """The training seeds, one run each."""
        return self.seeds if self.seeds is not None else (self.seed,)

    def for_seed(self, seed: int) -> TrainSpec:
        """The section of the one run with training seed ``seed``."""
        return TrainSpec(episodes=self.episodes, seed=seed, options=dict(self.options),
                         family=self.family)


def expand_seeds(value: Any) -> Any:
    """A seeds field as given: an int ``n`` (at most :data:`MAX_SEEDS`) becomes
    ``(0, ..., n-1)``; a list passes on."""
    if value is None:
        return None
    if isinstance(value, bool) or isinstance(value, (str, float)):
        raise ValueError("must be a positive integer or a list of integers")
    if isinstance(value, int):
        if value <= 0:
            raise ValueError("must be a positive integer or a list of integers")
        if value > MAX_SEEDS:
            raise ValueError(f"at most {MAX_SEEDS} seeds (got {value})")
        return tuple(range(value))
    return value


def check_seeds(value: tuple[int, ...]) -> tuple[int, ...]:
    """Seeds that are unique and each valid (:func:`toolkit.names.seed_problem`); raises
    ValueError naming the rule."""
    if len(set(value)) != len(value):
        raise ValueError("seeds repeat")
    for seed in value:
        problem = seed_problem(seed)
        if problem:
            raise ValueError(f"seed {seed}: {problem}")
    return value


class MethodEntry(BaseModel):
    """One method of a suite: a registry name, an optional argument, checkpoint or training."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    name: str = Field(
        min_length=1, description="Method name: a built-in, module:Class, or a plug-in."
    )
    label: str | None = Field(
        default=None, min_length=1,
        description="Column label [name]; letters, digits and _ . - + : (toolkit.names).",
    )
    arg: str | None = Field(default=None, description="Argument after '=' in name=ARG.")
    checkpoint: str | None = Field(default=None, description="Checkpoint path (learned).")
    train: TrainSpec | None = Field(default=None, description="Train first at this budget.")
    scenarios: tuple[str, ...] | None = Field(
        default=None, min_length=1,
        description="Run only on these of the suite's scenarios (names or paths) [all].",
    )

    @property
    def column(self) -> str:
        """The label written in the ``method`` column."""
        return self.label or self.name

    def runs_on(self, scenario_path: str) -> bool:
        """Whether the entry runs on the suite scenario at ``scenario_path`` (all, unless
        its ``scenarios`` names some)."""
        return self.scenarios is None or scenario_path in self.scenarios

    def spec(self, checkpoint: str | None = None) -> str:
        """The ``make_method`` spec string, with ``checkpoint`` overriding the stored one."""
        arg = checkpoint or self.checkpoint or self.arg
        return f"{self.name}={arg}" if arg else self.name


class AxisSpec(BaseModel):
    """A disturbance axis: some of the suite's scenarios are points along one level, and the
    report draws each method's metrics against it (degradation curves)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    label: str = Field(min_length=1, description="Axis label, e.g. 'mean wind (m/s)'.")
    points: dict[str, float] = Field(
        min_length=2, description="Level of each scenario on the axis, by scenario name."
    )


class Suite(BaseModel):
    """A validated suite: scenario paths, method entries and seeds."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    name: str = Field(min_length=1, description="Suite name.")
    description: str = Field(default="", description="Free text.")
    scenarios: tuple[str, ...] = Field(default=(), description="Scenario file paths.")
    families: tuple[FamilySpec, ...] = Field(
        default=(), description="Family entries: draws of a family's split (family_suite)."
    )
    methods: tuple[MethodEntry, ...] = Field(min_length=1, description="Methods to run.")
    seeds: tuple[int, ...] = Field(min_length=1, description="Episode seeds.")
    keep_logs: int = Field(default=1, ge=0, description="Logs kept per (scenario, method).")
    axis: AxisSpec | None = Field(
        default=None, description="Disturbance axis over some scenarios (degradation curves)."
    )

    @field_validator("seeds", mode="before")
    @classmethod
    def _expand_seeds(cls, value: Any) -> Any:
        return expand_seeds(value)

    @field_validator("seeds")
    @classmethod
    def _unique_seeds(cls, value: tuple[int, ...]) -> tuple[int, ...]:
        return check_seeds(value)

    @field_validator("methods", mode="before")
    @classmethod
    def _parse_methods(cls, value: Any) -> Any:
        if not isinstance(value, Sequence) or isinstance(value, str):
            raise ValueError("must be a list of method names or mappings")
        return tuple(_method_item(v) for v in value)

    def only(self, labels: Sequence[str] | None) -> Suite:
        """The suite with only the method entries labelled ``labels`` (all when None): a
        staged run trains and runs these first, and a later ``--resume`` adds the rest."""
        if labels is None:
            return self
        known = [m.column for m in self.methods]
        if not labels:
            raise ConfigError("--only", "labels",
                              f"names no method label (suite {self.name!r} has: "
                              f"{', '.join(known)})")
        for label in labels:
            if label not in known:
                raise ConfigError(
                    "--only", label, f"not a method of suite {self.name!r} (it has: "
                    f"{', '.join(known)})"
                )
        return self.model_copy(update={"methods": tuple(
            m for m in self.methods if m.column in set(labels)
        )})

    def runs_on(self, method: MethodEntry, scenario_path: str) -> bool:
        """Whether ``method`` runs on the suite scenario at ``scenario_path``."""
        return method.runs_on(scenario_path)

    def single_train_seeds(self) -> dict[str, int | None]:
        """Per label, the training seed of an entry trained as one run (``seed``), None for
        an untrained one; entries with a ``seeds`` list are left out."""
        return {m.column: None if m.train is None else m.train.seed
                for m in self.methods if m.train is None or m.train.seeds is None}

    def labels(self) -> list[str]:
        """The method labels, in suite order."""
        return [m.column for m in self.methods]

    def to_dict(self) -> dict[str, Any]:
        """A plain dict (for ``suite.resolved.yaml``)."""
        return self.model_dump(mode="json", exclude_none=True)


def _entry_label(entry: Any) -> str:
    """The label of a method entry as ``suite.resolved.yaml`` holds it."""
    return str(entry.get("label") or entry.get("name")) if isinstance(entry, dict) else str(
        entry)


def resume_problem(before: Any, now: Suite) -> str | None:
    """Why a folder whose run began with the suite ``before`` (the mapping in its
    ``suite.resolved.yaml``) cannot go on with ``now``; None when it can. It can when ``now``
    is the same suite, or the same suite grown by method entries or scenarios: every entry
    run there is kept unchanged, so its rows stay valid and only the new work runs (the
    free-text ``description`` may change too). A field that ``before`` lacks (one added to
    the format since, such as ``families``) counts as its default."""
    if not isinstance(before, dict):
        return "its suite.resolved.yaml is not a mapping"
    new_dict = now.to_dict()
    defaults = Suite(name="-", scenarios=("-",), methods=(MethodEntry(name="-"),),
                     seeds=(0,)).to_dict()
    for key in sorted((set(before) | set(new_dict)) - {"methods", "scenarios", "description"}):
        old_value = before.get(key, defaults.get(key))
        if old_value != new_dict.get(key, defaults.get(key)):
            return f"{key} differs (run there: {old_value!r}, now: {new_dict.get(key)!r})"
    new_methods = {_entry_label(m): m for m in new_dict["methods"]}
    for entry in before.get("methods", []):
        label = _entry_label(entry)
        if label not in new_methods:
            return (f"method {label!r} was run there and is not in the suite now "
                    f"(its rows are in results.csv); --only runs part of a suite")
        if new_methods[label] != entry:
            return f"method {label!r} is not the entry run there"
    for scenario in before.get("scenarios", []):
        if scenario not in now.scenarios:
            return f"scenario {scenario!r} was run there and is not in the suite now"
    return None


def suite_growth(before: Any, now: Suite) -> list[str]:
    """The method labels and scenarios ``now`` adds to the suite ``before`` (a resumable
    pair, :func:`resume_problem`), for the note a resumed run prints."""
    old_labels = {_entry_label(m) for m in before.get("methods", [])}
    old_scenarios = set(before.get("scenarios", []))
    return ([f"method {m.column}" for m in now.methods if m.column not in old_labels]
            + [f"scenario {s}" for s in now.scenarios if s not in old_scenarios])


def _method_item(value: Any) -> Any:
    """Turn a ``name`` or ``name=ARG`` string into a mapping; pass mappings through."""
    if isinstance(value, str):
        name, sep, arg = value.partition("=")
        return {"name": name.strip(), "arg": arg.strip()} if sep else {"name": name.strip()}
    return value


def _resolve_scenario(entry: str, suite_dir: Path) -> Path | None:
    """Find a scenario file for a suite entry (bare name or relative path)."""
    candidates = []
    raw = Path(entry)
    if raw.suffix in {".yaml", ".yml"}:
        candidates += [raw if raw.is_absolute() else suite_dir / raw, Path.cwd() / raw]
    else:
        candidates += [suite_dir / f"{entry}.yaml", suite_dir.parent / f"{entry}.yaml"]
    for path in candidates:
        if path.is_file():
            return path.resolve()
    shipped = find_shipped(entry, "scenarios")
    return shipped.resolve() if shipped is not None else None


def _find_file(entry: str, suite_dir: Path) -> str:
    """A checkpoint path as given if it exists from here, else from the suite's folder or the
    repository root where it exists there (unchanged when found nowhere: the method says)."""
    raw = Path(entry)
    if raw.is_absolute() or raw.exists():
        return entry
    for base in (suite_dir, data_root()):
        if (base / raw).exists():
            return relative_path(base / raw)
    return entry


def _scenario_name(path: str) -> object:
    """The ``name`` a scenario file declares (read without validating the file)."""
    try:
        data = yaml.safe_load(Path(path).read_text())
    except (OSError, yaml.YAMLError):
        return None
    return data.get("name") if isinstance(data, dict) else None


def _field_of(error: dict[str, Any]) -> str:
    """A dotted field path for a pydantic error."""
    parts = [str(p) for p in error["loc"]]
    return ".".join(parts) if parts else "<root>"


def _check_method(method: MethodEntry, file: str, i: int) -> None:
    """The entry's name resolves to a Controller class, and a ``train`` section to a hook."""
    from toolkit.methods import (
        builtin,
        check_train_options,
        method_class,
        parse_spec,
        train_hook,
    )

    try:
        if builtin(method.name) is None:
            method_class(method.name, file)
        elif method.arg is not None:
            parse_spec(method.spec(), file)
        if method.train is not None and train_hook(method.name, file) is None:
            raise SuiteError(
                file, f"methods.{i}.train", f"method {method.name!r} has no train hook"
            )
    except ConfigError as exc:
        raise SuiteError(file, f"methods.{i}.name", exc.reason) from None
    if method.train is not None:
        try:
            check_train_options(method.name, dict(method.train.options))
        except ConfigError as exc:
            raise SuiteError(file, f"methods.{i}.train.options.{exc.field}", exc.reason
                             ) from None


def _with_train_family(method: MethodEntry, file: str, i: int, suite_dir: Path
                       ) -> MethodEntry:
    """The entry with its ``train.family`` resolved to the family file (checked: it loads,
    and has the train and validation splits training over a family needs)."""
    from toolkit.families import load_family, missing_training_split, resolve_family

    assert method.train is not None and method.train.family is not None
    path = resolve_family(method.train.family, suite_dir)
    if path is None:
        raise SuiteError(file, f"methods.{i}.train.family",
                         f"no family file or shipped family {method.train.family!r}")
    fam = load_family(path)
    split = missing_training_split(fam)
    if split is not None:
        raise SuiteError(file, f"methods.{i}.train.family", f"family {fam.name!r} has "
                         f"no {split!r} split, which training over a family needs")
    train = method.train.model_copy(update={"family": relative_path(path)})
    return method.model_copy(update={"train": train})


def suite_from_dict(data: Any, file: str | Path = "<suite>") -> Suite:
    """Validate a suite mapping; scenario entries resolve relative to ``file``'s folder."""
    file = str(file)
    if not isinstance(data, dict):
        raise SuiteError(file, "<root>", "a suite file must be a mapping")
    try:
        suite = Suite.model_validate(data)
    except ValidationError as exc:
        err = exc.errors()[0]
        raise SuiteError(file, _field_of(err), err["msg"].removeprefix("Value error, ")
                         ) from None

    if not suite.scenarios and not suite.families:
        raise SuiteError(file, "scenarios",
                         "needs at least 1 scenario (or an entry under families)")
    suite_dir = Path(file).parent if file != "<suite>" else Path.cwd()
    resolved = []
    for i, entry in enumerate(suite.scenarios):
        path = _resolve_scenario(entry, suite_dir)
        if path is None:
            raise SuiteError(file, f"scenarios.{i}", f"no scenario file found for {entry!r}")
        resolved.append(relative_path(path))
    families = check_family_entries(suite.families, file, suite_dir)

    if suite.axis is not None:
        names = {_scenario_name(path) for path in resolved}
        for key in suite.axis.points:
            if key not in names:
                raise SuiteError(file, f"axis.points.{key}",
                                 f"{key!r} is not the name of one of the suite's scenarios")
    for i, path in enumerate(resolved):
        if path in resolved[:i]:
            raise SuiteError(file, f"scenarios.{i}", f"{suite.scenarios[i]!r} repeats "
                             f"scenarios.{resolved.index(path)} (the same file)")
    seen: set[str] = set()
    for i, method in enumerate(suite.methods):
        _check_method(method, file, i)
        problem = label_problem(method.column)
        if problem:
            where = "label" if method.label is not None else "name"
            raise SuiteError(file, f"methods.{i}.{where}", f"as a label: {problem}")
        if method.column in seen:
            raise SuiteError(
                file, f"methods.{i}.label", f"label {method.column!r} repeats; give a label"
            )
        seen.add(method.column)
        given = [k for k in ("arg", "checkpoint", "train") if getattr(method, k) is not None]
        if len(given) > 1:
            raise SuiteError(
                file, f"methods.{i}", f"give at most one of arg, checkpoint, train (got {given})"
            )
    methods = []
    for i, method in enumerate(suite.methods):
        if method.train is not None and method.train.family is not None:
            method = _with_train_family(method, file, i, suite_dir)
        if method.checkpoint is not None:
            method = method.model_copy(
                update={"checkpoint": _find_file(method.checkpoint, suite_dir)}
            )
        if method.scenarios is not None:
            only = []
            for j, entry in enumerate(method.scenarios):
                path = _resolve_scenario(entry, suite_dir)
                rel = relative_path(path) if path is not None else None
                if rel not in resolved:
                    raise SuiteError(file, f"methods.{i}.scenarios.{j}",
                                     f"{entry!r} is not one of the suite's scenarios")
                only.append(rel)
            method = method.model_copy(update={"scenarios": tuple(only)})
        methods.append(method)
    return suite.model_copy(update={"scenarios": tuple(resolved), "methods": tuple(methods),
                                    "families": families})


def load_suite(path: str | Path) -> Suite:
    """Load and validate a suite file (raises :class:`SuiteError`)."""
    path = Path(path)
    if not path.exists():
        path = find_shipped(path, "scenarios/suites") or path  # a shipped suite's name
    if not path.is_file():
        raise SuiteError(str(path), "<file>", "no such file")
    try:
        data = yaml.safe_load(path.read_text())
    except yaml.YAMLError as exc:
        raise SuiteError(str(path), "<file>", f"not valid YAML: {exc}") from None
    return suite_from_dict(data, path)
