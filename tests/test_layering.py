"""Algorithm modules never depend on the GUI layer.

Every module of ``geomlab`` outside ``geomlab/viz`` and ``geomlab/widgets`` is
scanned (its AST, imports at any nesting level, including inside functions; the scanner is
``tests/import_scan.py``, shared with ``test_imports.py``):
none may import ``geomlab.viz``, ``geomlab.widgets``, ``ipywidgets``,
``pythreejs``, ``ipympl`` or ``matplotlib`` (any submodule).  The viewer layer
itself must not import ``matplotlib.pyplot`` at module level (importing
``geomlab.viz`` must not choose a GUI backend).
"""
import pytest

from import_scan import PKG, imported_names

GUI_DIRS = ("viz", "widgets")
FORBIDDEN = ("geomlab.viz", "geomlab.widgets", "ipywidgets", "pythreejs", "ipympl", "matplotlib")


def modules(gui: bool):
    for p in sorted(PKG.rglob("*.py")):
        rel = p.relative_to(PKG)
        if (rel.parts[0] in GUI_DIRS) == gui:
            yield p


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


def test_scanner_catches_nested_and_relative_imports(tmp_path):
    fake_pkg = tmp_path / "geomlab"
    (fake_pkg / "sub").mkdir(parents=True)
    f = fake_pkg / "sub" / "algo.py"
    f.write_text("import numpy\n"
                 "def g():\n"
                 "    from ..viz import MeshView\n"
                 "    import matplotlib.pyplot as plt\n"
                 "    from .. import widgets\n"
                 "    __import__('pythreejs')\n")
    names = [n for _, n in imported_names(f, pkg=fake_pkg)]
    assert "geomlab.viz" in names and "matplotlib.pyplot" in names and "geomlab.widgets" in names
    assert sum(_bad(n, FORBIDDEN) for n in names) >= 4
    assert not _bad("numpy", FORBIDDEN) and not _bad("geomlab.vizier", FORBIDDEN)
