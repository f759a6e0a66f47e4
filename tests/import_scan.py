"""The imports of the ``geomlab`` package, read from the source (no module is imported).

One scanner for the tests that judge the package's structure (``test_layering.py``,
``test_imports.py``).  Every ``import``/``from ... import`` at any nesting level counts
(inside functions too: a function-level import is still a dependency), relative imports are
resolved against the module's package.  The import graph (:func:`scan`) leaves out the
imports under ``if TYPE_CHECKING:``, which never run.

``python tests/import_scan.py`` prints the import graph (module -> the geomlab modules it
imports) and any cycle or cross-module private name.
"""
from __future__ import annotations

import ast
import sys
from pathlib import Path

PKG = Path(__file__).resolve().parents[1] / "geomlab"


def module_name(path: Path, pkg: Path = PKG) -> str:
    """``geomlab/geodesics/strip.py`` -> ``geomlab.geodesics.strip``; a package's ``__init__`` -> the package."""
    parts = ["geomlab", *path.relative_to(pkg).with_suffix("").parts]
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _package_of(path: Path, pkg: Path) -> list[str]:
    """The package a relative import in ``path`` is resolved against (``level=1``)."""
    parts = ["geomlab", *path.relative_to(pkg).with_suffix("").parts]
    return parts[:-1]                    # a module's package; for __init__ the package itself


def _from_module(node: ast.ImportFrom, path: Path, pkg: Path) -> str:
    if not node.level:
        return node.module or ""
    base = _package_of(path, pkg)
    base = base[: len(base) - node.level + 1]
    return ".".join(base + ([node.module] if node.module else []))


def imported_names(path: Path, *, top_level_only=False, pkg: Path = PKG):
    """``(line, absolute name)`` of every import in ``path`` (``if TYPE_CHECKING:`` blocks included).

    ``from m import a`` yields both ``m`` and ``m.a`` (``a`` may be a submodule:
    ``from geomlab import viz``); ``__import__('x')`` and ``importlib.import_module('x')``
    with a literal argument count too.
    """
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    nodes = tree.body if top_level_only else ast.walk(tree)
    for node in nodes:
        if isinstance(node, ast.Import):
            for a in node.names:
                yield node.lineno, a.name
        elif isinstance(node, ast.ImportFrom):
            mod = _from_module(node, path, pkg)
            yield node.lineno, mod
            for a in node.names:
                yield node.lineno, f"{mod}.{a.name}"
        elif isinstance(node, ast.Call) and node.args and isinstance(node.args[0], ast.Constant) and (
                getattr(node.func, "id", None) == "__import__"
                or getattr(node.func, "attr", None) == "import_module"):
            yield node.lineno, str(node.args[0].value)


def package_modules(pkg: Path = PKG) -> dict[str, Path]:
    """``{module name: path}`` of every module of the package (packages by their ``__init__``)."""
    return {module_name(p, pkg): p for p in sorted(pkg.rglob("*.py"))}


def _private(name: str) -> bool:
    return name.startswith("_") and not (name.startswith("__") and name.endswith("__"))


class _Scan(ast.NodeVisitor):
    """Edges to package modules and uses of other modules' private names, for one module."""

    def __init__(self, name: str, path: Path, mods: dict[str, Path], pkg: Path):
        self.name, self.path, self.mods, self.pkg = name, path, mods, pkg
        self.edges: dict[str, int] = {}              # target module -> first line
        self.private: list[tuple[int, str]] = []     # (line, "geomlab.x._name")
        self.aliases: dict[str, str] = {}            # local name -> geomlab module it is bound to

    def _edge(self, target: str, line: int):
        """An edge to ``target`` and to each package on the way that does not contain this module
        (importing ``geomlab.geodesics.heat`` from ``geomlab.ddg`` runs ``geomlab/geodesics/__init__``)."""
        parts = target.split(".")
        for i in range(2, len(parts) + 1):
            t = ".".join(parts[:i])
            if t != self.name and t in self.mods and not self.name.startswith(t + "."):
                self.edges.setdefault(t, line)

    def _use(self, module: str, attr: str, line: int):
        """``module.attr`` is used; ``module`` is a package module."""
        full = f"{module}.{attr}"
        if full in self.mods:                        # a submodule (private modules are fine)
            self._edge(full, line)
        elif _private(attr) and module != self.name:
            self.private.append((line, full))

    def visit_If(self, node):
        """``if TYPE_CHECKING:`` imports are for annotations only and never run: not edges."""
        t = node.test
        if getattr(t, "id", None) == "TYPE_CHECKING" or getattr(t, "attr", None) == "TYPE_CHECKING":
            for child in node.orelse:
                self.visit(child)
        else:
            self.generic_visit(node)

    def visit_Import(self, node):
        for a in node.names:
            if a.name.split(".")[0] != "geomlab":
                continue
            self._edge(a.name, node.lineno)
            if a.asname:
                self.aliases[a.asname] = a.name
            else:
                self.aliases["geomlab"] = "geomlab"

    def visit_ImportFrom(self, node):
        mod = _from_module(node, self.path, self.pkg)
        if mod.split(".")[0] != "geomlab":
            return
        self._edge(mod, node.lineno)
        for a in node.names:
            full = f"{mod}.{a.name}"
            if full in self.mods:
                self._edge(full, node.lineno)
                self.aliases[a.asname or a.name] = full
            elif a.name != "*":
                self._use(mod, a.name, node.lineno)

    def visit_Attribute(self, node):
        chain, n = [], node
        while isinstance(n, ast.Attribute):
            chain.append(n.attr)
            n = n.value
        if isinstance(n, ast.Name) and n.id in self.aliases:
            module = self.aliases[n.id]
            for attr in reversed(chain):
                if f"{module}.{attr}" in self.mods:
                    module = f"{module}.{attr}"
                    self._edge(module, node.lineno)
                    continue
                self._use(module, attr, node.lineno)
                break
            return                                   # the chain's inner Attributes are this one
        self.generic_visit(node)


def scan(pkg: Path = PKG):
    """``(graph, private)``: ``graph[m]`` = ``{imported package module: line}``;
    ``private`` = ``[(module, line, "other.module._name"), ...]``."""
    mods = package_modules(pkg)
    graph, private = {}, []
    for name, path in mods.items():
        s = _Scan(name, path, mods, pkg)
        s.visit(ast.parse(path.read_text(encoding="utf-8"), filename=str(path)))
        graph[name] = s.edges
        private += [(name, ln, what) for ln, what in s.private]
    return graph, private


def cycles(graph) -> list[list[str]]:
    """One cycle path ``[a, b, ..., a]`` through each of :func:`tangles`, shortest from its first module."""
    return [_cycle_path(graph, set(c)) for c in tangles(graph)]


def tangles(graph) -> list[list[str]]:
    """The strongly connected components of ``graph`` with more than one module (or a self-loop),
    each sorted: the sets of modules that import each other in a circle."""
    index, low, stack, on, comps, counter = {}, {}, [], set(), [], [0]

    def strong(v):                                   # Tarjan, recursive (the graph is small)
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in graph.get(v, ()):
            if w not in index:
                strong(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1 or v in graph.get(v, ()):
                comps.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            strong(v)
    return sorted(comps)


def _cycle_path(graph, comp: set[str]) -> list[str]:
    """A shortest cycle through the first module of a strongly connected component."""
    start = min(comp)
    prev, frontier = {start: None}, [start]
    while frontier:
        nxt = []
        for v in frontier:
            for w in sorted(graph[v]):
                if w == start:
                    path = [v]
                    while prev[path[-1]] is not None:
                        path.append(prev[path[-1]])
                    return [*reversed(path), start]
                if w in comp and w not in prev:
                    prev[w] = v
                    nxt.append(w)
        frontier = nxt
    return [start, start]


def main(argv=None) -> int:
    graph, private = scan()
    short = lambda m: m[len("geomlab."):] if m.startswith("geomlab.") else m  # noqa: E731
    print("# import graph of geomlab (module -> geomlab modules it imports, at any nesting level)")
    for m in sorted(graph):
        print(f"{short(m)} -> {', '.join(short(t) for t in sorted(graph[m])) or '-'}")
    found = cycles(graph)
    print(f"\n# cycles: {len(found)} (modules importing each other in a circle; one cycle through each)")
    for comp, c in zip(tangles(graph), found):
        print(f"{{{', '.join(short(m) for m in comp)}}}: {' -> '.join(short(m) for m in c)}")
    print(f"\n# imports of another module's private names: {len(private)}")
    for m, ln, what in private:
        print(f"{short(m)}:{ln}: {short(what)}")
    return 1 if found or private else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
