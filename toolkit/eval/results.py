"""``results.csv``: append-only, crash-safe rows (one per episode) and reading them back.

Each row is written with one ``write`` call and then flushed and fsynced, so a killed run
leaves only whole rows, at most followed by one partial line without its newline, which
:func:`read_results` drops (and :class:`ResultsWriter` cuts off before appending).
Floats are written with ``repr`` (round-trip exact), NaN as an empty cell.

Besides the metric columns (:data:`toolkit.eval.metrics.COLUMNS`) a row carries
``train_seed``: the training seed of the run that produced the method's network (a suite
entry with ``train``), empty for a method the suite did not train. An episode is identified
by (scenario, method, train_seed, seed). A file written before the column existed reads
with ``train_seed`` filled in from its suite (:func:`fill_train_seeds`).
"""

from __future__ import annotations

import csv
import io
import math
import os
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

from toolkit.errors import ConfigError
from toolkit.eval.metrics import COLUMNS, INTEGER_COLUMNS, KEY_COLUMNS, TEXT_COLUMNS

#: The column naming a row's training run.
TRAIN_SEED = "train_seed"

#: Columns of ``results.csv``, in order: the metrics with ``train_seed`` after ``method``.
RESULT_COLUMNS: tuple[str, ...] = (*COLUMNS[:2], TRAIN_SEED, *COLUMNS[2:])

Key = tuple[str, str, int | None, int]


def row_key(row: Mapping[str, Any]) -> Key:
    """The identity of an episode: (scenario, method, training seed or None, seed)."""
    train = row.get(TRAIN_SEED)
    train = None if train is None or (isinstance(train, float) and math.isnan(train)) else int(
        train)
    return (str(row["scenario"]), str(row["method"]), train, int(row["seed"]))


def with_train_seed(row: Mapping[str, Any], train_seed: int | None) -> dict[str, Any]:
    """An episode's row with the training seed of the task that ran it: the driver adds it,
    so any episode function (a stand-in too) gives rows keyed like their task."""
    return {**row, TRAIN_SEED: train_seed}


def sort_key(row: Mapping[str, Any]) -> tuple[str, str, int, int]:
    """The order of rows in a sorted file: :func:`row_key` with no training seed first."""
    scenario, method, train, seed = row_key(row)
    return (scenario, method, -1 if train is None else train, seed)


def fill_train_seeds(rows: list[dict[str, Any]], seeds: Mapping[str, int | None]
                     ) -> list[dict[str, Any]]:
    """Rows with ``train_seed`` set from ``seeds[method]`` where they have none (a file from
    before the column existed); methods not in ``seeds`` get None."""
    return [row if TRAIN_SEED in row else {**row, TRAIN_SEED: seeds.get(str(row["method"]))}
            for row in rows]


def _cell(name: str, value: Any) -> str:
    """One CSV cell: integers plain, floats round-trip exact, NaN/None empty."""
    if value is None:
        return ""
    if name in INTEGER_COLUMNS or name == TRAIN_SEED:
        return str(int(value))
    if isinstance(value, float):
        return "" if math.isnan(value) else repr(value)
    return str(value)


def format_row(row: Mapping[str, Any], columns: Iterable[str] = RESULT_COLUMNS) -> str:
    """One CSV line (with its newline) for ``row`` (no ``train_seed``: an untrained method)."""
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerow(
        [_cell(c, row.get(c) if c == TRAIN_SEED else row[c]) for c in columns])
    return buf.getvalue()


#: Family draws' columns read back as text (with :data:`TEXT_COLUMNS`).
_DRAW_TEXT = frozenset({"family"})


def _parse(name: str, text: str) -> Any:
    """Inverse of :func:`_cell`."""
    if name in TEXT_COLUMNS or name in _DRAW_TEXT:
        return text
    if name == TRAIN_SEED:
        return int(text) if text != "" else None
    if name in INTEGER_COLUMNS:
        return int(text)
    return float(text) if text != "" else math.nan


def _whole_text(path: Path) -> str:
    """The file's text up to and including its last newline."""
    text = path.read_text()
    cut = text.rfind("\n")
    return text[: cut + 1] if cut >= 0 else ""


def read_results(path: str | os.PathLike[str]) -> list[dict[str, Any]]:
    """Read every whole row of a ``results.csv`` (a trailing partial line is ignored)."""
    path = Path(path)
    if not path.is_file():
        return []
    lines = _whole_text(path)
    if not lines:
        return []
    reader = csv.reader(io.StringIO(lines))
    header = next(reader)
    missing = [c for c in KEY_COLUMNS if c not in header]
    if missing:
        raise ConfigError(str(path), "header", f"missing columns {missing}")
    rows = []
    for cells in reader:
        if len(cells) != len(header):
            continue
        row = {**ROW_DEFAULTS, **{h: _checked(path, reader.line_num, h, v)
                                  for h, v in zip(header, cells, strict=True)}}
        rows.append(row)
    return rows


#: Cells that files of earlier versions lack, and their values there.
ROW_DEFAULTS: dict[str, Any] = {"status": "ok", "reason": ""}


def _checked(path: Path, line: int, name: str, text: str) -> Any:
    """:func:`_parse`, with a cell that is no number of its column reported as one
    ConfigError naming the file, the line and the column."""
    try:
        return _parse(name, text)
    except ValueError:
        kind = "an integer" if name in INTEGER_COLUMNS else "a number"
        raise ConfigError(str(path), f"line {line}, column {name}",
                          f"{text!r} is not {kind}") from None


def check_header(path: str | os.PathLike[str], columns: tuple[str, ...] = RESULT_COLUMNS
                 ) -> None:
    """Raise ConfigError when ``path`` holds rows with other columns than ``columns`` (a
    results file of another version); a missing or empty file passes."""
    path = Path(path)
    if not path.is_file() or path.stat().st_size == 0:
        return
    with open(path, newline="") as fh:
        header = next(csv.reader(fh), [])
    if tuple(header) != tuple(columns):
        raise ConfigError(
            str(path), "header", "columns differ from this version's; use a new --out directory"
        )


def upgrade_header(path: str | os.PathLike[str], seeds: Mapping[str, int | None]) -> bool:
    """Rewrite a ``results.csv`` from before ``train_seed`` existed with the column filled
    from ``seeds`` (:func:`fill_train_seeds`), any columns after the metrics (a family's)
    kept; return whether it did. Other files are left."""
    path = Path(path)
    if not path.is_file() or path.stat().st_size == 0:
        return False
    with open(path, newline="") as fh:
        header = tuple(next(csv.reader(fh), []))
    if TRAIN_SEED in header or header[:len(COLUMNS)] != tuple(COLUMNS):
        return False
    columns = (*RESULT_COLUMNS, *header[len(COLUMNS):])
    write_sorted(path, fill_train_seeds(read_results(path), seeds), columns)
    return True


class ResultsWriter:
    """Appends rows to ``results.csv``, each durable on disk before ``write`` returns."""

    def __init__(self, path: str | os.PathLike[str],
                 columns: tuple[str, ...] = RESULT_COLUMNS) -> None:
        self.path = Path(path)
        self.columns = columns
        if self.path.is_file():
            whole = _whole_text(self.path)
            if len(whole) != self.path.stat().st_size:
                with open(self.path, "r+") as fh:
                    fh.truncate(len(whole.encode()))
        new = not self.path.is_file() or self.path.stat().st_size == 0
        check_header(self.path, columns)
        self._fh = open(self.path, "a", newline="")
        if new:
            self._write(",".join(columns) + "\n")

    def _write(self, line: str) -> None:
        self._fh.write(line)
        self._fh.flush()
        os.fsync(self._fh.fileno())

    def write(self, row: Mapping[str, Any]) -> None:
        """Append one row and make it durable."""
        self._write(format_row(row, self.columns))

    def close(self) -> None:
        """Close the file."""
        self._fh.close()

    def __enter__(self) -> ResultsWriter:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def write_sorted(path: str | os.PathLike[str], rows: list[dict[str, Any]],
                 columns: tuple[str, ...] = RESULT_COLUMNS) -> None:
    """Rewrite ``results.csv`` atomically with ``rows`` sorted by (scenario, method,
    training seed, seed)."""
    path = Path(path)
    tmp = path.with_suffix(".csv.tmp")
    with open(tmp, "w", newline="") as fh:
        fh.write(",".join(columns) + "\n")
        for row in sorted(rows, key=sort_key):
            fh.write(format_row(row, columns))
        fh.flush()
        os.fsync(fh.fileno())
    os.replace(tmp, path)
