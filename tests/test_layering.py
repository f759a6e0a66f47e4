"""Algorithm modules never depend on the GUI layer.

Every module of ``geomlab`` outside ``geomlab/viz`` and ``geomlab/widgets`` is
scanned (its AST, imports at any nesting level, including inside functions):
none may import ``geomlab.viz``, ``geomlab.widgets``, ``ipywidgets``,
``pythreejs``, ``ipympl`` or ``matplotlib`` (any submodule).  The viewer layer
itself must not import ``matplotlib.pyplot`` at module level (importing
``geomlab.viz`` must not choose a GUI backend).
"""
import ast
from pathlib import Path

import pytest

PKG = Path(__file__).resolve().parents[1] / "geomlab"
GUI_DIRS = ("viz", "widgets")
FORBIDDEN = ("geomlab.viz", "geomlab.widgets", "ipywidgets", "pythreejs", "ipympl", "matplotlib")


def modules(gui: bool):
    for p in sorted(PKG.rglob("*.py")):
        rel = p.relative_to(PKG)
        if (rel.parts[0] in GUI_DIRS) == gui:
            yield p


def imported_names(path: Path, *, top_level_only=False):
    """(line, absolute module name) of every import in ``path``; relative imports resolved."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    pkg_parts = ["geomlab", *path.relative_to(PKG).with_suffix("").parts]
    if pkg_parts[-1] == "__init__":
        pkg_parts = pkg_parts[:-1]
    else:
        pkg_parts = pkg_parts[:-1]            # the package containing the module
    nodes = tree.body if top_level_only else ast.walk(tree)
    for node in nodes:
        if isinstance(node, ast.Import):
            for a in node.names:
                yield node.lineno, a.name
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = pkg_parts[: len(pkg_parts) - node.level + 1]
                mod = ".".join(base + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            yield node.lineno, mod
            for a in node.names:                 # from geomlab import viz
                yield node.lineno, f"{mod}.{a.name}"
        elif isinstance(node, ast.Call) and getattr(node.func, "id", None) == "__import__" and node.args \
                and isinstance(node.args[0], ast.Constant):
            yield node.lineno, str(node.args[0].value)
        elif isinstance(node, ast.Call) and getattr(node.func, "attr", None) == "import_module" \
                and node.args and isinstance(node.args[0], ast.Constant):
            yield node.lineno, str(node.args[0].value)


def _bad(name: str, forbidden) -> bool:
    return any(name == f or name.startswith(f + ".") for f in forbidden)


ALGORITHM_MODULES = list(modules(gui=False))


def test_there_are_modules_to_check():
    assert any(p.name == "_validate.py" for p in ALGORITHM_MODULES)


@pytest.mark.parametrize("path", ALGORITHM_MODULES, ids=lambda p: str(p.relative_to(PKG)))
def test_algorithm_module_has_no_gui_imports(path):
    bad = [f"line {ln}: {name}" for ln, name in imported_names(path) if _bad(name, FORBIDDEN)]
    assert not bad, (f"geomlab/{path.relative_to(PKG)} imports the GUI layer ({'; '.join(bad)}); "
                     "algorithms must not depend on geomlab.viz/widgets, ipywidgets, pythreejs or matplotlib")


@pytest.mark.parametrize("path", list(modules(gui=True)), ids=lambda p: str(p.relative_to(PKG)))
def test_gui_modules_do_not_import_pyplot_at_module_level(path):
    bad = [f"line {ln}: {name}" for ln, name in imported_names(path, top_level_only=True)
           if _bad(name, ("matplotlib.pyplot",))]
    assert not bad, f"geomlab/{path.relative_to(PKG)} imports matplotlib.pyplot at module level: {bad}"


def test_scanner_catches_nested_and_relative_imports(tmp_path, monkeypatch):
    fake_pkg = tmp_path / "geomlab"
    (fake_pkg / "sub").mkdir(parents=True)
    f = fake_pkg / "sub" / "algo.py"
    f.write_text("import numpy\n"
                 "def g():\n"
                 "    from ..viz import MeshView\n"
                 "    import matplotlib.pyplot as plt\n"
                 "    from .. import widgets\n"
                 "    __import__('pythreejs')\n")
    monkeypatch.setattr(__import__(__name__), "PKG", fake_pkg)
    names = [n for _, n in imported_names(f)]
    assert "geomlab.viz" in names and "matplotlib.pyplot" in names and "geomlab.widgets" in names
    assert sum(_bad(n, FORBIDDEN) for n in names) >= 4
    assert not _bad("numpy", FORBIDDEN) and not _bad("geomlab.vizier", FORBIDDEN)
