"""Exercises and their checkers; the registry an instructor grades with.

Each chapter has a module ``geomlab.exercises.chNN`` with one ``check_<name>``
function per exercise, a tuple ``EXERCISES`` of :class:`Exercise` records and
``cases(name)``, which gives the inputs of a check (``ch09.cases("cotan_laplacian")[2]``).

A checker runs the student's function on every case, compares it with
geomlab's reference and returns a :class:`CheckResult`: ``PASS``, ``TODO``
(the stub still raises ``NotImplementedError``) or ``FAIL`` with the first
counterexample, how to reproduce it and how many cases pass.  It never raises
for a wrong answer; ``result.require()`` does, for a graded cell.  In a
*core* exercise, calling the geomlab function the exercise re-implements is
detected and scores zero.

Examples
--------
>>> from geomlab.exercises import registry
>>> ex = [e for e in registry() if e.chapter == 9]
>>> sorted({e.kind for e in ex})
['core', 'warm-up']
"""
from __future__ import annotations

import importlib

from ._checker import (Case, CaseOutcome, CheckResult, Exercise, allclose, check_function, exact,
                       sparse_allclose)

__all__ = ["Case", "CaseOutcome", "CheckResult", "Exercise", "allclose", "check_function", "exact", "sparse_allclose",
           "registry", "chapter_module", "grade", "CHAPTERS"]

CHAPTERS = tuple(range(1, 17))


def chapter_module(chapter: int):
    """The module ``geomlab.exercises.chNN`` of a chapter (1–16)."""
    if isinstance(chapter, bool) or not isinstance(chapter, int) or chapter not in CHAPTERS:
        raise ValueError(f"chapter: expected an integer from 1 to 16, got {chapter!r}")
    return importlib.import_module(f"{__name__}.ch{chapter:02d}")


def registry() -> tuple:
    """Every exercise of the course, chapter by chapter.

    Returns
    -------
    tuple of Exercise
        Records with the fields ``chapter``, ``name``, ``kind`` (``"warm-up"``
        or ``"core"``), ``points``, ``check`` (``check(student, *, hidden=False)
        -> CheckResult``), ``stub`` (the ``my_…`` name in the notebook) and
        ``reimplements`` (dotted names of the geomlab functions the student writes).
    """
    out = []
    for chapter in CHAPTERS:
        out.extend(getattr(chapter_module(chapter), "EXERCISES", ()))
    return tuple(out)


def grade(chapter: int, name: str, student) -> float:
    """Points the student's function earns on an exercise, hidden cases included.

    What an autograded cell calls (``geomlab.nbgrader_source``): it prints the
    verdict and returns the points, which nbgrader takes as partial credit.
    """
    mod = chapter_module(chapter)
    for ex in mod.EXERCISES:
        if ex.name == name:
            return ex.grade(student)
    raise ValueError(f"name: expected one of {[e.name for e in mod.EXERCISES]}, got {name!r}")
