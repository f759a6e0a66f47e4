"""Exercise checkers for chapter 13 (splines).

Each ``check_…`` runs the student's function on a few cases and compares it with
:mod:`geomlab.splines`; it returns a :class:`~geomlab.exercises.CheckResult` that
prints ``PASS``, ``TODO`` (stub still raises ``NotImplementedError``) or ``FAIL``
with the first counterexample, and never raises.

>>> from geomlab.exercises import ch13
>>> def my_bernstein(n, i, t):
...     raise NotImplementedError
>>> print(ch13.check_bernstein(my_bernstein))
TODO my_bernstein: not implemented yet (the stub raises NotImplementedError)
"""
from __future__ import annotations

import numpy as np

from .. import splines
from ._checker import Case, CheckResult, allclose, check_function

__all__ = ["check_bernstein", "check_de_casteljau", "check_cox_de_boor", "check_insert_knot"]


def _points(seed, n, d=2):
    return np.random.default_rng(seed).normal(size=(n, d))


def check_bernstein(student) -> CheckResult:
    """Check ``my_bernstein(n, i, t) -> float``: the Bernstein polynomial B_{i,n}(t) (§13.1.2).

    Examples
    --------
    >>> from math import comb
    >>> bool(check_bernstein(lambda n, i, t: comb(n, i) * t ** i * (1 - t) ** (n - i)))
    True
    """
    cases = [Case(f"n={n}, i={i}, t={t}", (n, i, t))
             for n, i, t in [(0, 0, 0.3), (1, 0, 0.25), (1, 1, 0.25), (3, 1, 0.5), (3, 3, 1.0),
                             (3, 0, 0.0), (5, 2, 0.7), (10, 4, 0.31), (4, 2, 0.0)]]
    return check_function(student, lambda n, i, t: float(splines.bernstein(n, i, t)), cases,
                          name=getattr(student, "__name__", "my_bernstein"))


def check_de_casteljau(student) -> CheckResult:
    """Check ``my_de_casteljau(P, t) -> (d,) point``: repeated affine averages (§13.2).

    Examples
    --------
    >>> import numpy as np
    >>> bool(check_de_casteljau(lambda P, t: splines.bezier(P, t)))
    True
    """
    cases = [Case("segment, t=0.5", (np.array([[0.0, 0.0], [2.0, 4.0]]), 0.5)),
             Case("parabola, t=0.25", (np.array([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]]), 0.25)),
             Case("cubic in 3D, t=0.8", (_points(1, 4, 3), 0.8)),
             Case("cubic, t=0", (_points(2, 4), 0.0)),
             Case("cubic, t=1", (_points(3, 4), 1.0)),
             Case("degree 7, t=0.37", (_points(4, 8), 0.37))]
    return check_function(student, lambda P, t: splines.bezier(P, t), cases,
                          name=getattr(student, "__name__", "my_de_casteljau"))


def _cox_reference(knots, i, p, t):
    return float(splines.bspline_basis(knots, p, [t])[0, i])


def check_cox_de_boor(student) -> CheckResult:
    """Check ``my_cox_de_boor(knots, i, p, t) -> float``: N_{i,p}(t) by the recursion (§13.4).

    ``t`` is always inside the domain ``[u_p, u_{m-p})`` and the convention ``0/0 = 0``
    is needed for the repeated-knot cases.

    Examples
    --------
    >>> bool(check_cox_de_boor(_cox_reference))
    True
    """
    uni = np.arange(9.0)
    clamped = np.array([0, 0, 0, 0, 0.5, 1, 1, 1, 1.0])
    double = np.array([0, 0, 0, 0.3, 0.3, 0.7, 1, 1, 1.0])
    cases = [Case("degree 0, uniform", (uni, 2, 0, 2.5)),
             Case("linear hat, uniform", (uni, 2, 1, 3.25)),
             Case("cubic, uniform knots 0..8", (uni, 2, 3, 4.2)),
             Case("cubic, uniform, other index", (uni, 4, 3, 4.2)),
             Case("cubic, clamped (0/0 terms), i=0", (clamped, 0, 3, 0.1)),
             Case("cubic, clamped, i=2", (clamped, 2, 3, 0.7)),
             Case("quadratic, double knot 0.3", (double, 2, 2, 0.3)),
             Case("quadratic, double knot, i=3", (double, 3, 2, 0.45))]
    return check_function(student, _cox_reference, cases,
                          name=getattr(student, "__name__", "my_cox_de_boor"))


def _compare_insert(got, expected):
    try:
        Q, U = got
    except (TypeError, ValueError):
        return f"returned {type(got).__name__}; expected a tuple (P_new, knots_new)"
    compare = allclose(atol=1e-10)
    for what, g, e in (("knots_new", U, expected[1]), ("P_new", Q, expected[0])):
        problem = compare(g, e)
        if problem is not None:
            return f"{what} {problem}"
    return None


def check_insert_knot(student) -> CheckResult:
    """Check ``my_insert_knot(P, knots, p, u) -> (P_new, knots_new)``: Boehm's algorithm (§13.6).

    Examples
    --------
    >>> bool(check_insert_knot(lambda P, k, p, u: splines.insert_knot(P, k, p, u)))
    True
    """
    P = _points(5, 6)
    cases = [Case("cubic, open uniform, u=0.4", (P, splines.open_uniform_knots(6, 3), 3, 0.4)),
             Case("cubic, at an existing knot", (P, splines.open_uniform_knots(6, 3), 3, 1 / 3)),
             Case("quadratic, uniform, u=0.1", (P, splines.uniform_knots(6, 2), 2, 0.1)),
             Case("linear, u=0.55", (P[:4], splines.open_uniform_knots(4, 1), 1, 0.55))]
    return check_function(student, lambda P, k, p, u: splines.insert_knot(P, k, p, u), cases,
                          name=getattr(student, "__name__", "my_insert_knot"),
                          compare=_compare_insert)
