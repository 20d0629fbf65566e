"""The W&B logger without an account: an offline run whose transaction log, decoded with
wandb's own record schema, holds every scalar of curve.csv and eval.csv at its episode."""

from __future__ import annotations

import json
import struct
from pathlib import Path

import pytest
from learn_helpers import logged_run

from toolkit.learn.loggers import WANDB_STEP

pytest.importorskip("wandb")
from wandb.proto import wandb_internal_pb2  # noqa: E402

#: The run file's framing (LevelDB's log format): a 7-byte file header, then 32 KiB blocks
#: of chunks, each a 7-byte header (crc32, length, kind) and its bytes; a block's last
#: bytes too few for a header are padding. Kinds: 1 a whole record, 2/3/4 its first,
#: middle and last pieces.
HEADER, BLOCK, CHUNK = 7, 32768, struct.Struct("<IHB")


def _records(path: Path) -> list[wandb_internal_pb2.Record]:
    data, pos, pieces, out = path.read_bytes(), HEADER, b"", []
    assert data[:4] == b":W&B"
    while pos + CHUNK.size <= len(data):
        left = BLOCK - pos % BLOCK
        if left < CHUNK.size:
            pos += left
            continue
        _, size, kind = CHUNK.unpack_from(data, pos)
        if kind == 0:
            break
        pieces += data[pos + CHUNK.size:pos + CHUNK.size + size]
        pos += CHUNK.size + size
        if kind in (1, 4):
            out.append(wandb_internal_pb2.Record.FromString(pieces))
            pieces = b""
    return out


def _history(run: Path) -> dict[str, list[tuple[int, float]]]:
    """Every logged scalar of the run's one offline W&B run, by key: (episode, value)."""
    [log] = (run / "wandb").glob("offline-run-*/run-*.wandb")
    got: dict[str, list[tuple[int, float]]] = {}
    for record in _records(log):
        if record.WhichOneof("record_type") != "history":
            continue
        row = {item.key or "/".join(item.nested_key): json.loads(item.value_json)
               for item in record.history.item}
        for key, value in row.items():
            if "/" in key:
                got.setdefault(key, []).append((row[WANDB_STEP], value))
    return got


def test_an_offline_wandb_run_holds_every_logged_scalar(tmp_path, tiny_scenario, monkeypatch):
    monkeypatch.delenv("WANDB_API_KEY", raising=False)
    for name in ("WANDB_CONFIG_DIR", "WANDB_CACHE_DIR", "WANDB_DATA_DIR"):
        monkeypatch.setenv(name, str(tmp_path / "wandb-home"))
    monkeypatch.setenv("WANDB_SILENT", "true")
    run = tmp_path / "run"
    expected = logged_run(run, tiny_scenario, "wandb")
    assert _history(run) == expected  # W&B keeps float64: the CSV's values exactly
