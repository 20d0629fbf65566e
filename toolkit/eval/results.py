"""``results.csv``: append-only, crash-safe rows (one per episode) and reading them back.

Each row is written with one ``write`` call and then flushed and fsynced, so a killed run
leaves only whole rows, at most followed by one partial line without its newline, which
:func:`read_results` drops (and :class:`ResultsWriter` cuts off before appending).
Floats are written with ``repr`` (round-trip exact), NaN as an empty cell.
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

Key = tuple[str, str, int]


def row_key(row: Mapping[str, Any]) -> Key:
    """The identity of an episode: (scenario, method, seed)."""
    return (str(row["scenario"]), str(row["method"]), int(row["seed"]))


def _cell(name: str, value: Any) -> str:
    """One CSV cell: integers plain, floats round-trip exact, NaN/None empty."""
    if value is None:
        return ""
    if name in INTEGER_COLUMNS:
        return str(int(value))
    if isinstance(value, float):
        return "" if math.isnan(value) else repr(value)
    return str(value)


def format_row(row: Mapping[str, Any], columns: Iterable[str] = COLUMNS) -> str:
    """One CSV line (with its newline) for ``row``."""
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerow([_cell(c, row[c]) for c in columns])
    return buf.getvalue()


#: Family draws' columns read back as text (with :data:`TEXT_COLUMNS`).
_DRAW_TEXT = frozenset({"family"})


def _parse(name: str, text: str) -> Any:
    """Inverse of :func:`_cell`."""
    if name in TEXT_COLUMNS or name in _DRAW_TEXT:
        return text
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


def check_header(path: str | os.PathLike[str], columns: tuple[str, ...] = COLUMNS) -> None:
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


class ResultsWriter:
    """Appends rows to ``results.csv``, each durable on disk before ``write`` returns."""

    def __init__(self, path: str | os.PathLike[str], columns: tuple[str, ...] = COLUMNS) -> None:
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
                 columns: tuple[str, ...] = COLUMNS) -> None:
    """Rewrite ``results.csv`` atomically with ``rows`` sorted by (scenario, method, seed)."""
    path = Path(path)
    tmp = path.with_suffix(".csv.tmp")
    with open(tmp, "w", newline="") as fh:
        fh.write(",".join(columns) + "\n")
        for row in sorted(rows, key=row_key):
            fh.write(format_row(row, columns))
        fh.flush()
        os.fsync(fh.fileno())
    os.replace(tmp, path)
