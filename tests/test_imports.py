"""The import structure: no circles, and no layer reaches one it must not know.

The graph is read from the source with ``ast``: every ``import`` and ``from … import``
counts, also those inside functions, except those under ``if TYPE_CHECKING:`` (they never
run). An import of a package counts as an edge to its ``__init__`` module; ``from pkg import
name`` counts as an edge to ``pkg.name`` when that is a module.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("toolkit", "baselines")


def _module_name(path: Path) -> str:
    """Dotted module name of a source file under ROOT."""
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _modules() -> dict[str, Path]:
    """Every module of the packages, by dotted name."""
    return {
        _module_name(p): p for pkg in PACKAGES for p in sorted((ROOT / pkg).rglob("*.py"))
    }


def _is_type_checking(test: ast.expr) -> bool:
    """Whether an ``if`` test is ``TYPE_CHECKING`` or ``typing.TYPE_CHECKING``."""
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING"
    )


def _imported(tree: ast.AST, module: str, is_pkg: bool) -> set[str]:
    """Dotted names imported anywhere in a module, skipping ``if TYPE_CHECKING:`` bodies."""
    found: set[str] = set()

    def visit(node: ast.AST) -> None:
        if isinstance(node, ast.If) and _is_type_checking(node.test):
            for child in node.orelse:
                visit(child)
            return
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = module.split(".")
                base = base if is_pkg else base[:-1]
                base = base[: len(base) - node.level + 1]
                prefix = ".".join(base + ([node.module] if node.module else []))
            else:
                prefix = node.module or ""
            found.add(prefix)
            found.update(f"{prefix}.{alias.name}" for alias in node.names)
        for child in ast.iter_child_nodes(node):
            visit(child)

    visit(tree)
    return found


def import_graph() -> dict[str, set[str]]:
    """Module → the package modules it imports (its edges)."""
    modules = _modules()
    graph: dict[str, set[str]] = {}
    for name, path in modules.items():
        tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
        names = _imported(tree, name, path.name == "__init__.py")
        graph[name] = {n for n in names if n in modules and n != name}
    return graph


def find_cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components with more than one module (Tarjan's algorithm)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    out: list[list[str]] = []

    def strong(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                strong(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            strong(v)
    return out


def _violations(graph: dict[str, set[str]], src: str, dst: str) -> list[str]:
    """Edges from a module under ``src`` to one under ``dst``."""

    def under(mod: str, prefix: str) -> bool:
        return mod == prefix or mod.startswith(prefix + ".")

    return sorted(
        f"{a} -> {b}"
        for a, targets in graph.items()
        if under(a, src)
        for b in targets
        if under(b, dst)
    )


GRAPH = import_graph()


def test_the_graph_sees_function_local_imports_and_skips_type_checking_blocks() -> None:
    source = (
        "from typing import TYPE_CHECKING\n"
        "import toolkit.errors\n"
        "if TYPE_CHECKING:\n    from toolkit.sim import simulation\n"
        "def f():\n    from toolkit.eval import metrics\n    from . import suite\n"
    )
    names = _imported(ast.parse(source), "toolkit.eval.harness", is_pkg=False)
    assert {"toolkit.errors", "toolkit.eval.metrics", "toolkit.eval.suite"} <= names
    assert "toolkit.sim.simulation" not in names
    cycles = find_cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}})
    assert cycles == [["a", "b", "c"]]


def test_the_graph_covers_the_packages() -> None:
    assert "toolkit.scenario.loading" in GRAPH and "baselines.pipeline" in GRAPH
    assert "toolkit.scenario.models" in GRAPH["toolkit.scenario.loading"]


def test_no_import_circles() -> None:
    assert find_cycles(GRAPH) == []


@pytest.mark.parametrize(
    ("src", "dst"),
    [
        ("toolkit", "baselines"),
        ("toolkit.eval", "toolkit.learn"),
        ("toolkit.scenario", "toolkit.sim"),
    ],
)
def test_a_layer_never_imports_what_it_must_not_know(src: str, dst: str) -> None:
    assert _violations(GRAPH, src, dst) == []
