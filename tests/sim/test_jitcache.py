"""cache_depends_on: a cached kernel is recompiled when a module it inlines changes."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numba

from toolkit.sim import control, quadrotor
from toolkit.sim.jitcache import cache_depends_on

ROOT = Path(__file__).resolve().parents[2]

KERNEL = textwrap.dedent(
    """
    import os
    import numba as nb
    import dep
    from toolkit.sim.jitcache import cache_depends_on

    @nb.njit(cache=True)
    def run():
        return dep.value()

    if os.environ["DEPEND"] == "1":
        cache_depends_on(run, dep.__file__)
    print(run(), run.stats.cache_hits.most_common(1)[0][1] if run.stats.cache_hits else 0)
    """
)


def _dep(folder: Path, value: float) -> None:
    (folder / "dep.py").write_text(
        f"import numba as nb\n\n\n@nb.njit(inline='always')\ndef value():\n    return {value}\n"
    )


def _run(folder: Path, depend: bool) -> tuple[float, int]:
    """Import the kernel in a fresh interpreter; return (its result, cache hits)."""
    env = {**os.environ, "PYTHONPATH": f"{folder}{os.pathsep}{ROOT}",
           "NUMBA_CACHE_DIR": str(folder / "cache"), "DEPEND": "1" if depend else "0"}
    out = subprocess.run([sys.executable, str(folder / "kern.py")], env=env, cwd=folder,
                         capture_output=True, text=True, check=True).stdout.split()
    return float(out[0]), int(out[1])


def _project(folder: Path) -> Path:
    folder.mkdir()
    (folder / "kern.py").write_text(KERNEL)
    _dep(folder, 1.0)
    return folder


def test_without_the_stamp_numba_keeps_the_stale_kernel(tmp_path) -> None:
    # why the helper exists: numba's cache key ignores the inlined module's file
    folder = _project(tmp_path / "plain")
    assert _run(folder, depend=False) == (1.0, 0)
    _dep(folder, 2.0)
    assert _run(folder, depend=False) == (1.0, 1)


def test_with_the_stamp_a_changed_dependency_recompiles_and_is_cached_again(tmp_path) -> None:
    folder = _project(tmp_path / "stamped")
    assert _run(folder, depend=True) == (1.0, 0)
    assert _run(folder, depend=True) == (1.0, 1)  # unchanged: served from the cache
    _dep(folder, 2.0)
    assert _run(folder, depend=True) == (2.0, 0)  # changed: compiled afresh
    assert _run(folder, depend=True) == (2.0, 1)


def test_the_flight_kernels_are_stamped_and_an_uncached_kernel_is_left_alone() -> None:
    for kernel in (control.control_and_step_arrays, quadrotor.step_dynamics_arrays):
        assert isinstance(kernel._cache._cache_file._source_stamp[1], str)

    @numba.njit
    def plain() -> float:
        return 1.0

    assert cache_depends_on(plain, __file__) is False
