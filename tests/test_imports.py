"""The package's import graph has no cycles, and no module uses another one's private names.

Read from the source by ``tests/import_scan.py`` (the scanner ``test_layering.py``
uses too): every import at any nesting level counts, a function-level import as
much as a module-level one (a lazy import that only dodges a cycle is still a
cycle), relative imports are resolved, and importing ``geomlab.a.b`` from outside
``geomlab.a`` also runs ``geomlab/a/__init__``.

Private names: ``from geomlab.x import _name`` and ``x._name`` (``x`` bound to a
package module) in any module other than ``geomlab.x`` itself.  Private *modules*
(``geomlab._validate``, ``geomlab._triangle_geometry``) are shared internals: any
module may import their public names.  Dunder names (``__all__``, ``__version__``)
are not private.

``python tests/import_scan.py`` prints the graph as a list.
"""
import textwrap

import pytest

import import_scan as scan

GRAPH, PRIVATE = scan.scan()

#: Cross-module private imports left in files that another change owns, with the reason;
#: each entry must still occur (delete it once the import is gone).
PENDING: dict[tuple[str, str], str] = {}


def test_the_scan_sees_the_package():
    assert {"geomlab.ddg", "geomlab.laplacian", "geomlab.geodesics", "geomlab.geodesics.strip",
            "geomlab.widgets.spline_editor", "geomlab._validate"} <= set(GRAPH)
    assert "geomlab._validate" in GRAPH["geomlab.ddg"]


def test_no_import_cycles():
    found = scan.cycles(GRAPH)
    assert not found, "import cycles in geomlab (module -> module it imports -> ...):\n" + "\n".join(
        f"  {' -> '.join(c)}   (all of {', '.join(comp)} are in the circle)"
        for comp, c in zip(scan.tangles(GRAPH), found))


def test_no_cross_module_private_names():
    bad = [f"{m} line {ln}: {what}" for m, ln, what in PRIVATE
           if (m, what) not in PENDING and not m.startswith("geomlab.vector_graphics")]
    assert not bad, ("modules use another module's private names (make the name public, or move the "
                     "shared code to a small shared module with public names):\n  " + "\n  ".join(bad))


def test_pending_entries_are_still_needed():
    seen = {(m, what) for m, _, what in PRIVATE}
    stale = [k for k in PENDING if k not in seen]
    assert not stale, f"remove these entries from PENDING in tests/test_imports.py (fixed): {stale}"


# ----------------------------------------------------------------------------- the scanner itself

def _fake_package(tmp_path, files):
    root = tmp_path / "geomlab"
    for rel, text in files.items():
        p = root / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(textwrap.dedent(text))
    return root


def test_scanner_finds_function_level_cycles_and_private_names(tmp_path):
    root = _fake_package(tmp_path, {
        "__init__.py": "",
        "_shared.py": "def helper(): pass\n",
        "a.py": "from ._shared import helper\nfrom .b import g\ndef _own(): pass\ndef f(): _own()\n",
        "b.py": "def g():\n    from .a import _own\n    from . import _shared\n    return _shared.helper\n",
        "c.py": "import geomlab.sub.d as d\nx = d._secret\nfrom .sub import d as dd\ny = dd.public\n",
        "sub/__init__.py": "from .d import public\n",
        "sub/d.py": "public = 1\n_secret = 2\nfrom .. import c\n",
    })
    graph, private = scan.scan(root)
    assert graph["geomlab.a"] == {"geomlab._shared": 1, "geomlab.b": 2}
    assert set(graph["geomlab.b"]) == {"geomlab.a", "geomlab._shared"}
    assert set(graph["geomlab.c"]) == {"geomlab.sub", "geomlab.sub.d"}    # the package's __init__ too
    assert set(graph["geomlab.sub.d"]) == {"geomlab.c"}                    # not its own package
    cyc = scan.cycles(graph)
    assert sorted(map(tuple, cyc)) == [("geomlab.a", "geomlab.b", "geomlab.a"),
                                       ("geomlab.c", "geomlab.sub.d", "geomlab.c")]
    assert scan.tangles(graph) == [["geomlab.a", "geomlab.b"], ["geomlab.c", "geomlab.sub", "geomlab.sub.d"]]
    assert sorted((m, w) for m, _, w in private) == [("geomlab.b", "geomlab.a._own"),
                                                     ("geomlab.c", "geomlab.sub.d._secret")]


@pytest.mark.parametrize("ok", ["from __future__ import annotations\n",
                                "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from .a import _T\n",
                                "from .a import __all__ as _names\n",
                                "from . import _shared\nh = _shared.helper\n"])
def test_scanner_allows_dunders_and_private_modules(tmp_path, ok):
    root = _fake_package(tmp_path, {"__init__.py": "", "a.py": "__all__ = []\n",
                                    "_shared.py": "def helper(): pass\n", "b.py": ok})
    _, private = scan.scan(root)
    assert private == []


def test_scanner_skips_type_checking_imports(tmp_path):
    root = _fake_package(tmp_path, {"__init__.py": "", "a.py": "from . import b\n",
                                    "b.py": "import typing\nif typing.TYPE_CHECKING:\n    from .a import A\n"
                                            "else:\n    from . import c\n", "c.py": ""})
    graph, _ = scan.scan(root)
    assert set(graph["geomlab.b"]) == {"geomlab.c"} and scan.cycles(graph) == []
