"""The package's shape: imports flow one way (no cycle, function-level imports included), and no
function takes so many positional parameters that two of them could be swapped unnoticed."""

from __future__ import annotations

import ast
import pathlib
import subprocess
import sys

import pytest

import scara_course

PACKAGE = pathlib.Path(scara_course.__file__).parent
MODULES = {path.stem: path for path in sorted(PACKAGE.glob("*.py"))}
MAX_POSITIONAL = 20
# the heavy libraries a lazy import may keep out of `import scara_course`
# the checks team's modules (reported to the lead, not changed here: another branch edits them)
NOT_OURS = ()
HEAVY = ("numba", "sympy", "matplotlib", "ipywidgets", "tqdm", "nbformat", "nbgrader", "numpydoc", "IPython")


def _tree(name: str) -> ast.Module:
    return ast.parse(MODULES[name].read_text(encoding="utf-8"))


def _imported_modules(name: str) -> dict[str, list[int]]:
    """Package modules that module ``name`` imports anywhere (top level or inside functions), with lines."""
    found: dict[str, list[int]] = {}

    def add(target: str, line: int):
        if target in MODULES:
            found.setdefault(target, []).append(line)

    for node in ast.walk(_tree(name)):
        if isinstance(node, ast.ImportFrom):
            if node.level == 1 and node.module:
                add(node.module.split(".")[0], node.lineno)
            elif node.level == 1:  # from . import x: a submodule, or a name of the package's __init__
                for alias in node.names:
                    add(alias.name if alias.name in MODULES else "__init__", node.lineno)
            elif node.module and node.module.split(".")[0] == "scara_course":
                parts = node.module.split(".")
                if len(parts) > 1:
                    add(parts[1], node.lineno)
                else:
                    for alias in node.names:
                        add(alias.name if alias.name in MODULES else "__init__", node.lineno)
        elif isinstance(node, ast.Import):
            for alias in node.names:
                parts = alias.name.split(".")
                if parts[0] == "scara_course":
                    add(parts[1] if len(parts) > 1 else "__init__", node.lineno)
    found.pop(name, None)
    return found


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components with more than one module (Tarjan)."""
    index, low, stack, on_stack, out = {}, {}, [], set(), []
    counter = [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                out.append(sorted(component))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_the_cycle_finder_finds_a_cycle():
    assert _cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert _cycles({"a": {"b"}, "b": set()}) == []


def test_no_import_cycle_in_the_package():
    graph = {name: set(_imported_modules(name)) for name in MODULES}
    assert graph["planner"] and graph["batch"]  # the walk sees imports at all
    assert _cycles(graph) == []


def test_function_level_imports_of_the_package_keep_a_heavy_library_out():
    """A lazy import inside the package must be there for a reason: to keep a heavy library out
    of ``import scara_course``; otherwise it belongs at the top of the module."""
    loaded = subprocess.run([sys.executable, "-c", "import sys, scara_course; print(' '.join(sys.modules))"],
                            capture_output=True, text=True, check=True).stdout.split()
    eager = {m.split(".")[1] for m in loaded if m.startswith("scara_course.")}
    assert not {lib for lib in HEAVY if lib in loaded}, "import scara_course loads a heavy library"
    needless = []
    for name in MODULES:
        if name in NOT_OURS:
            continue
        tree = _tree(name)
        top_level = {id(node) for node in tree.body}
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom) and node.level == 1 and id(node) not in top_level:
                targets = [node.module] if node.module else [a.name for a in node.names]
                # an eager module (or a name of the package itself) is loaded already: no reason to wait
                if all(t.split(".")[0] in eager or t.split(".")[0] not in MODULES for t in targets):
                    needless.append(f"{name}.py:{node.lineno} imports {targets} lazily")
    assert needless == []


def _positional(function: ast.FunctionDef) -> int:
    return len(function.args.posonlyargs) + len(function.args.args)


@pytest.mark.parametrize("name", sorted(MODULES))
def test_no_function_has_more_than_twenty_positional_parameters(name):
    wide = [f"{node.name} ({_positional(node)})" for node in ast.walk(_tree(name))
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and _positional(node) > MAX_POSITIONAL]
    assert wide == []


def test_the_positional_count_sees_a_wide_function():
    wide = ast.parse("def f(" + ", ".join(f"a{i}" for i in range(21)) + ", *, b=1): pass").body[0]
    assert _positional(wide) == 21
