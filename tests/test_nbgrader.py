"""The nbgrader route: source notebook → generate_assignment → autograde gives the expected points.

Chapter 9's source notebook is written by ``geomlab.nbgrader_source``; nbgrader
releases it (solutions stripped, autograder cells locked), then autogrades two
submissions made from the release: one with the instructor's solutions (full
points) and one with a wrong cotangent Laplacian (twice the right matrix),
a mass matrix right on every other call (partial credit) and the rest left as stubs.
"""
from __future__ import annotations

import copy
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

nbgrader = pytest.importorskip("nbgrader", reason="nbgrader is the optional 'grading' extra")
import nbformat  # noqa: E402

from geomlab import nbgrader_source  # noqa: E402
from geomlab.exercises import chapter_module  # noqa: E402

EX9 = {e.stub: e for e in chapter_module(9).EXERCISES}
BIN = Path(sys.executable).parent


def nbg(*args, cwd):
    exe = shutil.which("nbgrader", path=str(BIN)) or "nbgrader"
    # nbgrader runs `alembic` (its database migrations) from PATH: the venv's bin must be on it
    env = dict(os.environ, MPLBACKEND="Agg", PATH=os.pathsep.join([str(BIN), os.environ.get("PATH", "")]))
    proc = subprocess.run([exe, *args], cwd=cwd, capture_output=True, text=True, timeout=900, env=env)
    assert proc.returncode == 0, f"nbgrader {' '.join(args)}:\n{proc.stdout}\n{proc.stderr}"
    return proc


def answer(release, source, stubs_answered, replace=None):
    """The release notebook with the given stubs answered from the source (and some replaced)."""
    nb = copy.deepcopy(release)
    src_by_id = {c.metadata.get("nbgrader", {}).get("grade_id"): c.source for c in source.cells}
    for cell in nb.cells:
        gid = cell.metadata.get("nbgrader", {}).get("grade_id")
        if gid in stubs_answered:
            cell.source = (replace or {}).get(gid, src_by_id[gid])
    return nb


@pytest.fixture(scope="module")
def course(tmp_path_factory):
    root = tmp_path_factory.mktemp("nbgrader-course")
    written = nbgrader_source.write_course(root, [9])
    nbg("generate_assignment", "ch09", "--force", cwd=root)
    name = written[0].name
    source = nbformat.read(str(written[0]), as_version=4)
    release = nbformat.read(str(root / "release" / "ch09" / name), as_version=4)
    return root, name, source, release


def test_release_strips_solutions_and_keeps_locked_tests(course):
    root, name, source, release = course
    solutions = [c for c in release.cells if c.metadata.get("nbgrader", {}).get("solution")]
    assert {c.metadata.nbgrader.grade_id for c in solutions} == set(EX9)
    for c in solutions:
        assert "BEGIN SOLUTION" not in c.source and "raise NotImplementedError" in c.source
        assert c.source.lstrip().startswith("def my_")
    tests = [c for c in release.cells if c.metadata.get("nbgrader", {}).get("grade")]
    assert sorted(c.metadata.nbgrader.points for c in tests) == sorted(e.points for e in EX9.values())
    assert all(c.metadata.nbgrader.locked for c in tests)


def test_autograde_correct_and_wrong(course, monkeypatch):
    root, name, source, release = course
    wrong_cotan = source.cells[[c.metadata.get("nbgrader", {}).get("grade_id") for c in source.cells]
                               .index("my_cotan_laplacian")].source.replace(
        "    ### END SOLUTION", "    ### END SOLUTION\n    return 2 * _right(V, F)").replace(
        "def my_cotan_laplacian(V, F):", "def _right(V, F):")
    wrong_cotan += "\n\ndef my_cotan_laplacian(V, F):\n    return 2 * _right(V, F)\n"
    ids = [c.metadata.get("nbgrader", {}).get("grade_id") for c in source.cells]
    half_mass = source.cells[ids.index("my_mass_matrix")].source.replace(
        "def my_mass_matrix(V, F):", "def _right_mass(V, F):")
    half_mass += ("\n\n_calls = [0]\n\ndef my_mass_matrix(V, F):   # right on every other call\n"
                  "    _calls[0] += 1\n    return _right_mass(V, F) if _calls[0] % 2 else None\n")
    subs = {
        "alice": answer(release, source, set(EX9)),
        "bob": answer(release, source, {"my_cotan_laplacian", "my_mass_matrix"},
                      replace={"my_cotan_laplacian": wrong_cotan, "my_mass_matrix": half_mass}),
    }
    for student, nb in subs.items():
        target = root / "submitted" / student / "ch09" / name
        target.parent.mkdir(parents=True)
        nbformat.write(nb, str(target))
    nbg("autograde", "ch09", "--force", "--create", cwd=root)
    from nbgrader.api import Gradebook
    monkeypatch.setenv("PATH", os.pathsep.join([str(BIN), os.environ.get("PATH", "")]))
    with Gradebook(f"sqlite:///{root / 'gradebook.db'}") as gb:
        scores = {s: gb.find_submission("ch09", s).score for s in subs}
        max_score = gb.find_assignment("ch09").max_score
    assert max_score == sum(e.points for e in EX9.values())
    assert scores["alice"] == pytest.approx(max_score)
    # cotangent Laplacian wrong everywhere (0), mass matrix right on half the graded cases, the rest stubs
    mass = EX9["my_mass_matrix"]
    n = len(mass.cases(hidden=True))
    assert scores["bob"] == pytest.approx(mass.points * ((n + 1) // 2) / n, abs=1e-3)
    assert 0 < scores["bob"] < mass.points
