"""A first run says, in one line, that it compiles the kernels; a warm one says nothing."""

from __future__ import annotations

import importlib.util
import io
import sys

import pytest

from toolkit.sim import jitcache

KERNEL = "from numba import njit\n\n@njit(cache=True)\ndef twice(x):\n    return 2 * x\n"


@pytest.fixture
def fresh_kernel(tmp_path, monkeypatch):
    """A ``cache=True`` kernel in a new module, never compiled (its cache folder is empty)."""
    (tmp_path / "fresh_kernel_mod.py").write_text(KERNEL)
    spec = importlib.util.spec_from_file_location("fresh_kernel_mod",
                                                  tmp_path / "fresh_kernel_mod.py")
    module = importlib.util.module_from_spec(spec)
    monkeypatch.setitem(sys.modules, "fresh_kernel_mod", module)
    spec.loader.exec_module(module)
    monkeypatch.setattr(jitcache, "_announced", False)
    return module.twice


def test_a_kernel_is_cold_until_compiled_and_warm_after(fresh_kernel) -> None:
    assert not jitcache.compiled_for_this_machine(fresh_kernel)
    assert fresh_kernel(3) == 6
    assert jitcache.compiled_for_this_machine(fresh_kernel)
    assert jitcache.cache_folder(fresh_kernel).endswith("__pycache__")


def test_the_notice_is_one_line_once_and_only_when_cold(fresh_kernel) -> None:
    out = io.StringIO()
    assert jitcache.announce_compilation(fresh_kernel, out)
    assert not jitcache.announce_compilation(fresh_kernel, out)  # once per process
    lines = out.getvalue().splitlines()
    assert len(lines) == 1 and "compiling the flight kernels" in lines[0]
    assert jitcache.cache_folder(fresh_kernel) in lines[0] and "recon warmup" in lines[0]
    fresh_kernel(1)
    jitcache._announced = False
    quiet = io.StringIO()
    assert not jitcache.announce_compilation(fresh_kernel, quiet)  # warm: nothing to say
    assert quiet.getvalue() == ""
