"""The package's layers: no import cycle between its subpackages (DESIGN.md, "Layout").

Every `import blendbench.x...` / `from blendbench.x... import` in a module, at any
depth (imports inside functions count too), is an edge from the module's
subpackage to `x`; the graph of subpackages must have no cycle. Top-level
modules (`blendbench/actions.py`, `errors.py`, ...) are nodes of their own.
"""

import ast
from pathlib import Path

import blendbench

PACKAGE = Path(blendbench.__file__).parent


def unit(module: str) -> str:
    """The subpackage (or top-level module) a dotted blendbench module belongs to."""
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else parts[0]


def is_unit(name: str) -> bool:
    """True when `name` is a subpackage or module of blendbench (not an attribute such as `__version__`)."""
    return (PACKAGE / name).is_dir() or (PACKAGE / f"{name}.py").is_file()


def import_edges() -> dict[str, set[str]]:
    edges: dict[str, set[str]] = {}
    for path in PACKAGE.rglob("*.py"):
        module = ".".join(("blendbench", *path.relative_to(PACKAGE).with_suffix("").parts))
        source = unit(module.removesuffix(".__init__")) if path.name != "__init__.py" or path.parent != PACKAGE else "blendbench"
        for node in ast.walk(ast.parse(path.read_text())):
            targets = []
            if isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                targets = [node.module] + [f"blendbench.{a.name}" for a in node.names if node.module == "blendbench" and is_unit(a.name)]
            for target in targets:
                if target.startswith("blendbench.") and unit(target) != source:
                    edges.setdefault(source, set()).add(unit(target))
    return edges


def find_cycle(edges: dict[str, set[str]]) -> list[str] | None:
    """A cycle of the graph as a list of nodes, or None."""
    state: dict[str, int] = {}  # 1 on the path, 2 done

    def visit(node, path):
        state[node] = 1
        for nxt in sorted(edges.get(node, ())):
            if state.get(nxt) == 1:
                return path[path.index(nxt):] + [nxt]
            if nxt not in state and (cycle := visit(nxt, path + [nxt])):
                return cycle
        state[node] = 2
        return None

    for start in sorted(edges):
        if start not in state and (cycle := visit(start, [start])):
            return cycle
    return None


def test_no_import_cycle_between_subpackages():
    edges = import_edges()
    edges.pop("blendbench", None)  # the package's __init__ imports what it re-exports
    cycle = find_cycle(edges)
    assert cycle is None, " -> ".join(cycle)


def test_the_cycle_finder_finds_one():
    assert find_cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert find_cycle({"a": {"b"}, "b": {"c"}}) is None
