"""The floor plan: which wing may import which (``docs/architecture.md``), read from every import statement of
the package, top-level and deferred alike.

Each wing of ``solvers``, ``modelgen`` and ``tools`` lists the wings it may import.  Nothing imports upward, no
module imports itself back through others (no loops), ``solvers`` never imports ``modelgen`` or sympy,
``solvers.wheelrail`` imports nothing else of railhunt (modelgen builds its tables on it), and a function-local
import is allowed only for the heavy optional libraries deferred on purpose."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PACKAGES = {"solvers": "railhunt.solvers", "modelgen": "railhunt.modelgen", "tools": "railhunt.tools"}

#: wing -> the wings it may import (its own always).  A wing is a subpackage, or a package's top-level modules
#: ("railhunt.modelgen" = registry and options, "railhunt.tools" = validate, output and the cli).
MAY_IMPORT: dict[str, set[str]] = {
    "railhunt.solvers": {"railhunt.solvers.runtime"},
    "railhunt.solvers.runtime": set(),
    "railhunt.solvers.wheelrail": set(),
    "railhunt.solvers.track": {"railhunt.solvers.runtime"},
    "railhunt.solvers.dynamics": {"railhunt.solvers", "railhunt.solvers.runtime", "railhunt.solvers.track"},
    "railhunt.solvers.ontrack": {"railhunt.solvers.runtime", "railhunt.solvers.track", "railhunt.solvers.dynamics"},
    "railhunt.solvers.control": {"railhunt.solvers.runtime", "railhunt.solvers.track", "railhunt.solvers.dynamics"},
    "railhunt.solvers.studies": {"railhunt.solvers", "railhunt.solvers.runtime", "railhunt.solvers.track",
                                 "railhunt.solvers.dynamics", "railhunt.solvers.ontrack",
                                 "railhunt.solvers.control"},
    "railhunt.modelgen": set(),
    "railhunt.modelgen.physics": {"railhunt.modelgen"},
    "railhunt.modelgen.tabulated": {"railhunt.modelgen", "railhunt.modelgen.physics", "railhunt.solvers.wheelrail"},
    "railhunt.modelgen.assembly": {"railhunt.modelgen", "railhunt.modelgen.physics", "railhunt.modelgen.tabulated",
                                   "railhunt.solvers.wheelrail"},
    "railhunt.modelgen.emit": {"railhunt.modelgen", "railhunt.modelgen.physics", "railhunt.modelgen.tabulated",
                               "railhunt.modelgen.assembly", "railhunt.solvers.runtime"},
    "railhunt.tools.figures": {"railhunt.solvers", "railhunt.solvers.runtime", "railhunt.solvers.wheelrail",
                               "railhunt.solvers.dynamics", "railhunt.solvers.ontrack", "railhunt.solvers.studies",
                               "railhunt.solvers.control"},
}
SOLVERS_WINGS = {w for w in MAY_IMPORT if w.startswith("railhunt.solvers")}
MAY_IMPORT["railhunt.tools"] = SOLVERS_WINGS | {"railhunt.tools.commands"}
MAY_IMPORT["railhunt.tools.commands"] = (SOLVERS_WINGS | {"railhunt.tools", "railhunt.tools.figures"}
                                         | {w for w in MAY_IMPORT if w.startswith("railhunt.modelgen")})

#: libraries a function may import where it is used (with a comment saying why): heavy and optional
DEFERRED_OK = ("matplotlib", "dask", "railhunt.tools.figures", "railhunt.modelgen", "sympy")


def _modules() -> dict[str, Path]:
    out = {}
    for top, pkg in PACKAGES.items():
        for path in (ROOT / top).rglob("*.py"):
            rel = path.relative_to(ROOT / top).with_suffix("").parts
            rel = rel[:-1] if rel[-1] == "__init__" else rel
            out[".".join((pkg, *rel))] = path
    return out


MODULES = _modules()


def _wing(module: str) -> str:
    """The wing a module belongs to: its subpackage, or its package for a top-level module."""
    if module in MODULES and MODULES[module].name == "__init__.py":
        return module
    parent = module.rpartition(".")[0]
    return parent if parent.count(".") >= 1 else module


def _imports(path: Path) -> list[tuple[str, int, bool]]:
    """(imported module, line, inside a function) for every railhunt and library import of ``path``."""
    tree = ast.parse(path.read_text())
    local = {id(n) for fn in ast.walk(tree) if isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef))
             for n in ast.walk(fn) if isinstance(n, (ast.Import, ast.ImportFrom))}
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out += [(a.name, node.lineno, id(node) in local) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            assert node.level == 0, f"{path}:{node.lineno}: relative import (railhunt uses absolute ones)"
            base = node.module or ""
            for a in node.names:  # `from pkg import module` imports the module
                full = f"{base}.{a.name}"
                out.append((full if full in MODULES else base, node.lineno, id(node) in local))
    return out


EDGES = {m: _imports(p) for m, p in MODULES.items()}


@pytest.mark.parametrize("module", sorted(MODULES))
def test_a_module_imports_only_the_wings_beneath_it(module):
    wing = _wing(module)
    assert wing in MAY_IMPORT, f"{module}: wing {wing} has no import rule in this test"
    allowed = MAY_IMPORT[wing] | {wing}
    bad = [f"{target} (line {line})" for target, line, _ in EDGES[module]
           if target.startswith("railhunt.") and _wing(target) not in allowed]
    assert not bad, f"{module} ({wing}) may import {sorted(allowed)}, but imports {bad}"


def test_solvers_never_import_modelgen_or_sympy_and_wheelrail_nothing_else():
    bad = [(m, t) for m, edges in EDGES.items() if m.startswith("railhunt.solvers")
           for t, _, _ in edges if t.startswith(("railhunt.modelgen", "sympy"))]
    assert not bad
    leaf = [(m, t) for m, edges in EDGES.items() if m.startswith("railhunt.solvers.wheelrail")
            for t, _, _ in edges if t.startswith("railhunt.") and not t.startswith("railhunt.solvers.wheelrail")]
    assert not leaf


def test_imports_are_at_the_top_of_files_unless_deferred_on_purpose():
    bad = [f"{m}:{line} {t}" for m, edges in EDGES.items() for t, line, local in edges
           if local and not t.startswith(DEFERRED_OK)]
    assert not bad, "function-local imports: " + ", ".join(bad)


def test_no_import_loops():
    graph = {m: {t for t, _, _ in edges if t in MODULES and t != m} for m, edges in EDGES.items()}
    # a package's __init__ re-exporting from its own modules is not a loop through the package
    for m in graph:
        graph[m] = {t for t in graph[m] if not (MODULES[t].name == "__init__.py" and m.startswith(t + "."))}
    state: dict[str, int] = {}
    loops = []

    def visit(m, stack):
        state[m] = 1
        for t in sorted(graph[m]):
            if state.get(t) == 1:
                loops.append(" -> ".join(stack[stack.index(t):] + [t]))
            elif t not in state:
                visit(t, stack + [t])
        state[m] = 2

    for m in sorted(graph):
        if m not in state:
            visit(m, [m])
    assert not loops, "import loops: " + "; ".join(loops)


def test_every_wing_is_a_package_with_a_docstring():
    for path in MODULES.values():
        if path.name == "__init__.py":
            assert ast.get_docstring(ast.parse(path.read_text())), f"{path}: say what the wing holds"
