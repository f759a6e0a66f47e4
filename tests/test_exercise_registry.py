"""The exercise registry, the reference solutions and the notebooks' stubs agree.

For every exercise of ``geomlab.exercises.registry()``:
- the instructor's solution (``instructor/solutions/chNN.py``) passes its check, hidden cases included;
- a stub raising ``NotImplementedError`` reports TODO and scores 0;
- the visible cases are the first cases of the graded (hidden) run, which has more;
- in a core exercise the reference is off limits: the geomlab reference used as the
  "student" is caught, and the core solution neither calls nor imports what it reimplements;
- the chapter notebook has the stub cell and a check cell.
"""
from __future__ import annotations

import ast
import json
from pathlib import Path

import pytest

from geomlab.exercises import CHAPTERS, Exercise, chapter_module, registry

from exercise_support import SOLUTIONS, solution_module

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = ROOT / "notebooks"

#: the core exercises the classroom issue asks for by name (chapter -> names)
REQUIRED_CORE = {
    2: {"halfedge_arrays"}, 3: {"oriented_normals"}, 4: {"marching_squares"},
    8: {"mixed_voronoi_areas"}, 9: {"cotan_laplacian", "mass_matrix"},
    10: {"implicit_smoothing_step"}, 11: {"tutte_embedding"}, 12: {"arap"},
    13: {"de_boor"}, 15: {"dijkstra", "heat_method"}, 16: {"geodesic_de_casteljau"},
}

EXERCISES = registry()
IDS = [f"ch{e.chapter:02d}-{e.name}" for e in EXERCISES]


def notebook_sources(chapter: int) -> list[str]:
    path, = NOTEBOOKS.glob(f"{chapter:02d}-*.ipynb")
    nb = json.loads(path.read_text(encoding="utf-8"))
    return ["".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "code"]


def test_registry_records():
    assert len(EXERCISES) == len({(e.chapter, e.name) for e in EXERCISES})
    for e in EXERCISES:
        assert isinstance(e, Exercise)
        assert e.kind in ("warm-up", "core") and isinstance(e.points, int) and e.points > 0
        assert e.stub.startswith("my_") and callable(e.check)
        assert isinstance(e.reimplements, tuple)
        assert all(r.startswith("geomlab.") for r in e.reimplements)
    stubs = [(e.chapter, e.stub) for e in EXERCISES]
    assert len(stubs) == len(set(stubs))


@pytest.mark.parametrize("chapter", CHAPTERS)
def test_two_core_exercises_per_chapter(chapter):
    core = {e.name for e in EXERCISES if e.chapter == chapter and e.kind == "core"}
    assert len(core) >= 2, f"chapter {chapter} has core exercises {sorted(core)}"
    assert REQUIRED_CORE.get(chapter, set()) <= core


@pytest.mark.parametrize("chapter", CHAPTERS)
def test_cases_lookup(chapter):
    mod = chapter_module(chapter)
    for e in mod.EXERCISES:
        assert [c.label for c in mod.cases(e.name)] == [c.label for c in e.cases()]
        assert callable(getattr(mod, f"check_{e.name}"))
    with pytest.raises(ValueError, match="expected one of"):
        mod.cases("no such exercise")


@pytest.mark.parametrize("ex", EXERCISES, ids=IDS)
def test_hidden_cases_extend_the_visible_ones(ex):
    visible, graded = ex.cases(), ex.cases(hidden=True)
    assert len(graded) > len(visible) >= 1
    assert [c.label for c in graded[: len(visible)]] == [c.label for c in visible]


@pytest.mark.parametrize("ex", EXERCISES, ids=IDS)
def test_solution_passes_hidden_cases(ex):
    student = getattr(solution_module(ex.chapter), ex.stub)
    r = ex.check(student, hidden=True)
    assert r.passed, str(r)
    assert r.points == ex.points and r.cases_passed == r.n_cases == len(ex.cases(hidden=True))
    assert not r.forbidden_calls


@pytest.mark.parametrize("ex", EXERCISES, ids=IDS)
def test_stub_reports_todo(ex):
    def stub(*args, **kwargs):
        raise NotImplementedError
    r = ex.check(stub)
    assert not r and not r.implemented and str(r).startswith("TODO") and r.points == 0
    with pytest.raises(AssertionError, match="TODO"):
        r.require()


CORE = [e for e in EXERCISES if e.kind == "core"]


@pytest.mark.parametrize("ex", CORE, ids=[f"ch{e.chapter:02d}-{e.name}" for e in CORE])
def test_core_reference_is_off_limits(ex):
    """The geomlab reference itself, handed in as the answer, scores 0 and is named."""
    r = ex.check(lambda *a, **k: ex.reference(*a, **k))
    assert not r and r.points == 0 and r.forbidden_calls, str(r)
    assert "which is what this exercise asks you to write" in r.message


@pytest.mark.parametrize("ex", CORE, ids=[f"ch{e.chapter:02d}-{e.name}" for e in CORE])
def test_core_solution_does_not_import_what_it_reimplements(ex):
    tree = ast.parse((SOLUTIONS / f"ch{ex.chapter:02d}.py").read_text(encoding="utf-8"))
    banned = {r.rsplit(".", 1)[1] for r in ex.reimplements}
    fn, = [n for n in tree.body if isinstance(n, ast.FunctionDef) and n.name == ex.stub]
    used = {n.id for n in ast.walk(fn) if isinstance(n, ast.Name)} | \
           {n.attr for n in ast.walk(fn) if isinstance(n, ast.Attribute)}
    assert not (used & banned), f"{ex.stub} uses {sorted(used & banned)}"


@pytest.mark.parametrize("ex", EXERCISES, ids=IDS)
def test_notebook_has_stub_and_check_cell(ex):
    sources = notebook_sources(ex.chapter)
    stub = [s for s in sources if f"def {ex.stub}(" in s]
    assert len(stub) == 1, f"notebook {ex.chapter:02d}: {len(stub)} cells define {ex.stub}"
    assert "raise NotImplementedError" in stub[0]
    call = f"ch{ex.chapter:02d}.check_{ex.name}({ex.stub}"
    assert any(call in s and f"def {ex.stub}(" not in s for s in sources), \
        f"notebook {ex.chapter:02d}: no check cell of its own calling {call}…)"


def test_forbidden_call_detected_through_alias_and_when_it_raises():
    from geomlab.exercises import ch09
    from geomlab.laplacian import cotan_laplacian as cl
    sol = solution_module(9)

    def thrown_away(V, F):
        try:
            cl(V[:0], F)            # raises (F indexes past V), result never used
        except ValueError:
            pass
        return sol.my_cotan_laplacian(V, F)

    r = ch09.check_cotan_laplacian(thrown_away)
    assert not r and r.forbidden_calls == ("geomlab.laplacian.cotan_laplacian",) and r.points == 0
    assert r.cases_passed == r.n_cases          # the answers were right; the call is what fails


def test_fail_is_reproducible_and_partial():
    from geomlab.exercises import ch09
    sol = solution_module(9)

    def wrong_on_boundary(V, F, i, j):          # forgets that a boundary edge has one cotangent
        w = sol.my_cotan_weight(V, F, i, j)
        return w if sum((i in f) and (j in f) for f in F.tolist()) == 2 else 2 * w

    r = ch09.check_cotan_weight(wrong_on_boundary)
    assert not r and r.implemented
    assert 0 < r.cases_passed < r.n_cases and 0 < r.points < 1
    assert "case " in r.message and 'ch09.cases("cotan_weight")[' in r.message
    idx = int(r.message.split('ch09.cases("cotan_weight")[')[1].split("]")[0])
    case = ch09.cases("cotan_weight")[idx]
    V, F, i, j = case.args
    assert abs(wrong_on_boundary(V, F, i, j) - ch09.COTAN_WEIGHT.reference(V, F, i, j)) > 1e-3


def test_integer_results_compared_as_integers():
    from geomlab.exercises import exact
    cmp = exact()
    assert cmp([1, 2, 3], [1, 2, 3]) is None
    assert "non-integer" in cmp([1.0, 2.5, 3.0], [1, 2, 3])
    assert "1 of 3 entries wrong" in cmp([1, 2, 4], [1, 2, 3]) and "got 4, expected 3" in cmp([1, 2, 4], [1, 2, 3])


def test_time_limit_stops_a_loop():
    from geomlab.exercises import Case, check_function

    def forever(x):
        while True:
            pass

    r = check_function(forever, lambda x: x, [Case("a", (1,)), Case("b", (2,))], time_limit=0.2)
    assert not r and r.implemented and r.cases_passed == 0 and "time limit" in r.message


def test_switching_off_the_watch_is_caught():
    import sys
    from geomlab.exercises import ch09
    sol = solution_module(9)

    def sneaky(V, F):
        sys.setprofile(None)
        return sol.my_cotan_laplacian(V, F)

    r = ch09.check_cotan_laplacian(sneaky)
    assert not r and r.points == 0 and "switched off" in r.message
    assert sys.getprofile() is None


def test_library_shortcuts_are_caught():
    """scipy's csgraph Dijkstra and its B-splines would do the core exercises of chapters 15 and 13."""
    import numpy as np
    import scipy.interpolate as si
    import scipy.sparse as sp
    from scipy.sparse.csgraph import dijkstra as scipy_dijkstra
    from geomlab.exercises import ch13, ch15

    def via_scipy(V, F, sources):
        i, j = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]).T
        w = np.linalg.norm(V[i] - V[j], axis=1)
        G = sp.coo_matrix((w, (i, j)), shape=(len(V), len(V))).tocsr()
        return scipy_dijkstra(G, directed=False, indices=sources, min_only=True)

    r = ch15.check_dijkstra(via_scipy)
    assert not r and r.points == 0 and r.forbidden_calls == ("scipy.sparse.csgraph",), str(r)

    def via_bspline(P, knots, p, t):
        return si.BSpline(np.asarray(knots, float), np.asarray(P, float), p)(t)

    r = ch13.check_de_boor(via_bspline)
    assert not r and r.points == 0 and "scipy.interpolate" in r.forbidden_calls, str(r)
