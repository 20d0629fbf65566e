"""Atomic file writes: a reader sees the old file or the whole new one."""

from __future__ import annotations

import pytest

from toolkit.atomic import atomic_file


def test_the_new_content_replaces_the_file_only_when_the_block_ends(tmp_path):
    path = tmp_path / "deep" / "rows.csv"
    with atomic_file(path) as fh:
        fh.write("a,b\n")
    assert path.read_text() == "a,b\n"
    with atomic_file(path) as fh:
        fh.write("c,d\n")
        assert path.read_text() == "a,b\n"  # still the old file while writing
    assert path.read_text() == "c,d\n"
    assert sorted(p.name for p in path.parent.iterdir()) == ["rows.csv"]


def test_a_failed_write_keeps_the_old_file_and_leaves_no_temporary(tmp_path):
    path = tmp_path / "log.npz"
    path.write_bytes(b"old")
    with pytest.raises(RuntimeError), atomic_file(path, "wb") as fh:
        fh.write(b"half")
        raise RuntimeError("killed")
    assert path.read_bytes() == b"old"
    assert [p.name for p in tmp_path.iterdir()] == ["log.npz"]
