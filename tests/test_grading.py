"""``course.py grade``: a small synthetic class graded end to end, and its bad input.

The class (instructor/synthetic_class.py, chapter 9, the import cell and the
exercise cells only, to keep the test short): a correct submission, a partly
wrong one, the shipped stubs, one whose notebook raises above the exercises
and one with an exercise that loops forever.  Every student gets a row per
exercise; the points are what the checks give; the loop is stopped by the
exercise time limit and costs only that exercise; the raise is reported and
costs nothing.
"""
from __future__ import annotations

import csv
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "instructor"))
import synthetic_class  # noqa: E402

from geomlab import grading  # noqa: E402
from geomlab.exercises import chapter_module  # noqa: E402

EX9 = {e.name: e for e in chapter_module(9).EXERCISES}


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("class")
    made = dict(synthetic_class.build(tmp / "submitted", chapter=9, students=5, only_exercise_cells=True))
    (tmp / "submitted" / "notes.txt").write_text("not a notebook")
    out = tmp / "grades.csv"
    proc = subprocess.run([sys.executable, str(ROOT / "course.py"), "grade", str(tmp / "submitted"),
                           "--out", str(out), "--exercise-timeout", "3", "--cell-timeout", "6"],
                          capture_output=True, text=True, cwd=tmp, timeout=600)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    with open(out, newline="") as fh:
        rows = list(csv.DictReader(fh))
    with open(tmp / "grades.details.csv", newline="") as fh:
        details = list(csv.DictReader(fh))
    return made, rows, details, (tmp / "grades.summary.txt").read_text()


def by(rows, student):
    return {r["exercise"]: r for r in rows if r["student"] == student}


def test_csv_columns_and_one_row_per_student_and_exercise(graded):
    made, rows, details, _ = graded
    assert list(rows[0]) == ["student", "chapter", "exercise", "cases_passed", "cases", "points"]
    assert len(rows) == len(made) * len(EX9)
    assert {r["student"] for r in rows} == set(made)
    for r in rows:
        assert r["chapter"] == "9"
        assert int(r["cases"]) == len(EX9[r["exercise"]].cases(hidden=True))   # hidden cases graded


def test_points(graded):
    made, rows, details, summary = graded
    name = {kind: s for s, kind in made.items()}
    full = {n: float(e.points) for n, e in EX9.items()}
    assert {k: float(r["points"]) for k, r in by(rows, name["correct"]).items()} == full
    assert {k: float(r["points"]) for k, r in by(rows, name["stubs"]).items()} == dict.fromkeys(full, 0.0)
    assert {k: float(r["points"]) for k, r in by(rows, name["raises"]).items()} == full
    wrong = by(rows, name["partly-wrong"])
    core = wrong["cotan_laplacian"]               # right on every other call: partial credit
    assert 0 < int(core["cases_passed"]) < int(core["cases"])
    assert float(core["points"]) == pytest.approx(4 * int(core["cases_passed"]) / int(core["cases"]), abs=1e-3)
    assert float(wrong["uniform_laplacian"]["points"]) == 0.0
    loops = by(details, name["loops"])
    assert loops["mass_matrix"]["status"] == "timeout" and float(loops["mass_matrix"]["points"]) == 0
    assert all(float(loops[n]["points"]) == full[n] for n in full if n != "mass_matrix")
    assert "RuntimeError" in summary and "points per student" in summary
    assert by(details, name["stubs"])["cotan_laplacian"]["status"] == "todo"


def test_chapter_of(tmp_path):
    (tmp_path / "13-b-splines.ipynb").write_text("{}")
    assert grading.chapter_of(tmp_path / "13-b-splines.ipynb") == 13
    (tmp_path / "mine.ipynb").write_text('{"cells": [{"cell_type": "code", "source": ["from geomlab.exercises import ch07\\n"]}]}')
    assert grading.chapter_of(tmp_path / "mine.ipynb") == 7
    (tmp_path / "other.ipynb").write_text('{"cells": []}')
    subs, skipped = grading.find_submissions(tmp_path)
    assert [(s.student, s.chapter) for s in subs] == [("13-b-splines", 13), ("mine", 7)]
    assert len(skipped) == 1 and "other.ipynb" in skipped[0]


def test_bad_folder(tmp_path):
    with pytest.raises(ValueError, match="expected a folder"):
        grading.find_submissions(tmp_path / "missing")
    with pytest.raises(ValueError, match="jobs"):
        grading.grade_class(tmp_path, jobs=0)


def test_a_notebook_past_its_time_limit_keeps_the_points_it_reached(tmp_path):
    """The whole-notebook limit kills the kernel; every exercise still gets a row, none stops the others."""
    import nbformat
    from geomlab.exercises import chapter_module

    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell("from geomlab.exercises import ch09"),
                nbformat.v4.new_code_cell("import time\ntime.sleep(600)   # hangs before any answer")]
    path = tmp_path / "09-hang.ipynb"
    nbformat.write(nb, str(path))
    sub = grading.Submission("hang", path, 9)
    run = grading.grade_submission(sub, cell_timeout=900, notebook_timeout=10, exercise_timeout=5)
    assert [r["exercise"] for r in run.rows] == [e.name for e in chapter_module(9).EXERCISES]
    assert all(r["status"] == "timeout" and r["points"] == 0 for r in run.rows)
    assert any("time limit" in p for p in run.problems) and run.seconds < 60
