"""Exercises of chapter 13 (splines).

Warm-ups: a Bernstein polynomial (§13.1.2), de Casteljau's algorithm (§13.2),
one B-spline basis function by the Cox–de Boor recursion (§13.4), one Boehm
knot insertion (§13.6).

Core: **de Boor's algorithm end to end** (§13.5): find the knot span of every
parameter, then run the triangular recursion, for a B-spline curve of any
degree at many parameters (end of the domain and repeated knots included);
**knot refinement by repeated Boehm insertion** (§13.6), which must leave the
curve unchanged.

Examples
--------
>>> from geomlab.exercises import ch13
>>> def my_bernstein(n, i, t):
...     raise NotImplementedError
>>> print(ch13.check_bernstein(my_bernstein))
TODO bernstein: not implemented yet (the stub raises NotImplementedError)
>>> from geomlab.splines import bspline
>>> r = ch13.check_de_boor(lambda P, knots, p, t: bspline(P, knots, p, t))
>>> r.passed, r.points, r.forbidden_calls[0]
(False, 0.0, 'geomlab.splines.bspline')
>>> ch13.cases("de_boor")[2].label
'cubic, interior knots of multiplicity 2 and 3, t on the knots'
"""
from __future__ import annotations

import numpy as np

from .. import splines
from ._checker import Case, Exercise, allclose, case_lookup

__all__ = ["check_bernstein", "check_de_casteljau", "check_cox_de_boor", "check_insert_knot",
           "check_de_boor", "check_boehm_insertion", "cases", "EXERCISES"]


def _points(seed, n, d=2):
    return np.random.default_rng(seed).normal(size=(n, d))


# ----------------------------------------------------------------------------- warm-ups

def _bernstein_cases(hidden):
    triples = [(0, 0, 0.3), (1, 0, 0.25), (1, 1, 0.25), (3, 1, 0.5), (3, 3, 1.0),
               (3, 0, 0.0), (5, 2, 0.7), (10, 4, 0.31), (4, 2, 0.0)]
    if hidden:
        triples += [(7, 0, 0.5), (6, 6, 0.9), (12, 5, 0.42), (2, 1, 1.0), (4, 4, 0.0), (20, 10, 0.5)]
    return [Case(f"n={n}, i={i}, t={t}", (n, i, t)) for n, i, t in triples]


BERNSTEIN = Exercise(
    chapter=13, name="bernstein", kind="warm-up", points=1,
    summary=r"``my_bernstein(n, i, t) -> float``: the Bernstein polynomial "
            r":math:`B_{i,n}(t) = \binom{n}{i} t^i (1-t)^{n-i}` for a float ``t`` in [0, 1] (§13.1.2).",
    reference=lambda n, i, t: float(splines.bernstein(n, i, t)), make_cases=_bernstein_cases)


def _de_casteljau_cases(hidden):
    cases = [Case("segment, t=0.5", (np.array([[0.0, 0.0], [2.0, 4.0]]), 0.5)),
             Case("parabola, t=0.25", (np.array([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]]), 0.25)),
             Case("cubic in 3D, t=0.8", (_points(1, 4, 3), 0.8)),
             Case("cubic, t=0", (_points(2, 4), 0.0)),
             Case("cubic, t=1", (_points(3, 4), 1.0)),
             Case("degree 7, t=0.37", (_points(4, 8), 0.37))]
    if hidden:
        cases += [Case("a single point (degree 0)", (_points(31, 1, 3), 0.6)),
                  Case("degree 5 in 3D, t=0.5", (_points(32, 6, 3), 0.5)),
                  Case("degree 10, t=0.93", (_points(33, 11), 0.93)),
                  Case("quadratic, t=0.999", (_points(34, 3), 0.999))]
    return cases


DE_CASTELJAU = Exercise(
    chapter=13, name="de_casteljau", kind="warm-up", points=2,
    summary=r"``my_de_casteljau(P, t) -> (d,)``: the point :math:`s(t)` of the Bezier curve with control "
            r"points ``P`` (n+1, d) by repeated affine averages :math:`b_i^r = (1-t) b_i^{r-1} + t b_{i+1}^{r-1}` "
            r"(§13.2), no Bernstein polynomials.",
    reference=lambda P, t: splines.bezier(P, t), make_cases=_de_casteljau_cases)


def _cox_reference(knots, i, p, t):
    return float(splines.bspline_basis(knots, p, [t])[0, i])


def _cox_cases(hidden):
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
    if hidden:
        triple = np.array([0, 0, 0, 0, 0.4, 0.4, 0.4, 1, 1, 1, 1.0])
        nonuni = np.array([0, 0, 0, 0, 0, 0.1, 0.35, 0.4, 0.9, 1, 1, 1, 1, 1.0])
        cases += [Case("cubic, triple knot 0.4, t at the knot", (triple, 3, 3, 0.4)),
                  Case("cubic, triple knot, i=2 just below it", (triple, 2, 3, 0.3999)),
                  Case("quartic, non-uniform, i=4", (nonuni, 4, 4, 0.37)),
                  Case("quartic, non-uniform, outside the support (0)", (nonuni, 0, 4, 0.6)),
                  Case("cubic, clamped, i=4 near the end", (clamped, 4, 3, 0.95))]
    return cases


COX_DE_BOOR = Exercise(
    chapter=13, name="cox_de_boor", kind="warm-up", points=2,
    summary=r"``my_cox_de_boor(knots, i, p, t) -> float``: :math:`N_{i,p}(t)` by the Cox–de Boor recursion "
            r"(§13.4) with the convention 0/0 = 0; ``t`` is inside the domain :math:`[u_p, u_{m-p})`.",
    reference=_cox_reference, make_cases=_cox_cases)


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


def _insert_cases(hidden):
    P = _points(5, 6)
    cases = [Case("cubic, open uniform, u=0.4", (P, splines.open_uniform_knots(6, 3), 3, 0.4)),
             Case("cubic, at an existing knot", (P, splines.open_uniform_knots(6, 3), 3, 1 / 3)),
             Case("quadratic, uniform, u=0.1", (P, splines.uniform_knots(6, 2), 2, 0.1)),
             Case("linear, u=0.55", (P[:4], splines.open_uniform_knots(4, 1), 1, 0.55))]
    if hidden:
        Q = _points(55, 8, 3)
        Unu = np.array([0, 0, 0, 0, 0.2, 0.2, 0.5, 0.9, 1, 1, 1, 1.0])
        cases += [Case("cubic in 3D, non-uniform, u=0.7", (Q, Unu, 3, 0.7)),
                  Case("cubic, into a double knot (multiplicity 3)", (Q, Unu, 3, 0.2)),
                  Case("quartic, open uniform, u=0.05", (Q, splines.open_uniform_knots(8, 4), 4, 0.05)),
                  Case("quadratic, uniform, at the domain start", (P, splines.uniform_knots(6, 2), 2, 0.0))]
    return cases


INSERT_KNOT = Exercise(
    chapter=13, name="insert_knot", kind="warm-up", points=2,
    summary=r"``my_insert_knot(P, knots, p, u) -> (P_new, knots_new)``: Boehm's algorithm (§13.6), inserting "
            r"``u`` once: for :math:`u \in [u_k, u_{k+1})`, :math:`q_i = (1-a_i) p_{i-1} + a_i p_i` with "
            r":math:`a_i = (u - u_i)/(u_{i+p} - u_i)` for :math:`k-p+1 \le i \le k`.",
    reference=lambda P, k, p, u: splines.insert_knot(P, k, p, u), make_cases=_insert_cases,
    compare=_compare_insert)


# ----------------------------------------------------------------------------- core: de Boor

def _de_boor_cases(hidden):
    rng = np.random.default_rng(1305)
    t01 = np.linspace(0.0, 1.0, 41)
    Urep = np.array([0, 0, 0, 0, 0.3, 0.3, 0.6, 0.6, 0.6, 1, 1, 1, 1.0])
    Uu = splines.uniform_knots(6, 2)
    cases = [Case("cubic, open-uniform knots, 41 parameters from 0 to 1",
                  (rng.normal(size=(7, 2)), splines.open_uniform_knots(7, 3), 3, t01)),
             Case("quadratic, uniform (unclamped) knots, domain [u_2, u_6] = [0, 1]",
                  (rng.normal(size=(6, 2)), Uu, 2, np.linspace(Uu[2], Uu[6], 33))),
             Case("cubic, interior knots of multiplicity 2 and 3, t on the knots",
                  (rng.normal(size=(9, 2)), Urep, 3,
                   np.r_[0.0, 0.3, 0.6, 1.0, np.sort(rng.uniform(0, 1, 12))])),
             Case("linear in 3D (the control polygon itself)",
                  (rng.normal(size=(5, 3)), splines.open_uniform_knots(5, 1), 1, np.linspace(0, 1, 17)))]
    if hidden:
        rng = np.random.default_rng(91305)
        Ush = 1.0 + 2.5 * np.arange(14.0)                      # quartic, 9 points: domain [u_4, u_9] = [11, 23.5]
        Ump = np.array([0, 0, 0, 0, 0.25, 0.5, 0.5, 0.5, 0.75, 1, 1, 1, 1.0])
        cases += [Case("degree 5, non-uniform knots, 200 random parameters",
                       (rng.normal(size=(10, 3)), np.r_[np.zeros(6), [0.1, 0.15, 0.6, 0.8], np.ones(6)], 5,
                        rng.uniform(0, 1, 200))),
                  Case("degree 0 (piecewise constant), end of the domain included",
                       (rng.normal(size=(4, 2)), np.linspace(0, 1, 5), 0, np.array([0, 0.1, 0.25, 0.5, 0.99, 1.0]))),
                  Case("cubic, a knot of multiplicity p (curve through a control point), unsorted t",
                       (rng.normal(size=(9, 2)), Ump, 3, rng.permutation(np.r_[np.linspace(0, 1, 21), 0.5]))),
                  Case("quartic in 3D, uniform knots not starting at 0 (domain [11, 23.5])",
                       (rng.normal(size=(9, 3)), Ush, 4, np.linspace(Ush[4], Ush[9], 26))),
                  Case("quadratic, random non-uniform clamped knots, 1000 parameters",
                       (rng.normal(size=(7, 2)), np.r_[np.zeros(3), np.sort(rng.uniform(0, 1, 4)), np.ones(3)], 2,
                        np.linspace(0, 1, 1000)))]
    return cases


DE_BOOR = Exercise(
    chapter=13, name="de_boor", kind="core", points=4,
    summary=r"``my_de_boor(P, knots, p, t) -> X`` (N, d): the B-spline curve "
            r":math:`s(t) = \sum_i N_{i,p}(t)\,p_i` with control points ``P`` (n, d), ``knots`` (n + p + 1,) "
            r"and degree ``p``, at the N parameters ``t`` (1-D, each in the domain :math:`[u_p, u_n]`), by de "
            r"Boor's algorithm (§13.5): find the span :math:`k` with :math:`u_k \le t < u_{k+1}` "
            r"(at :math:`t = u_n` the last non-empty span, the largest :math:`k` with :math:`u_k < u_{k+1} = u_n`), "
            r"set :math:`d_i^0 = p_i` for :math:`i = k-p..k`, then for :math:`r = 1..p`, :math:`i = k-p+r..k`: "
            r":math:`d_i^r = (1-\alpha_i^r) d_{i-1}^{r-1} + \alpha_i^r d_i^{r-1}`, "
            r":math:`\alpha_i^r = (t-u_i)/(u_{i+p-r+1}-u_i)`; :math:`s(t) = d_k^p`.  Tolerance 1e-9.",
    reference=lambda P, knots, p, t: splines.bspline(P, knots, p, t), make_cases=_de_boor_cases,
    compare=allclose(atol=1e-9, rtol=1e-9),
    reimplements=("geomlab.splines.bspline", "geomlab.splines.de_boor", "geomlab.splines.bspline_basis",
                  "geomlab.splines._de_boor_point", "geomlab.splines._de_boor_levels",
                  "geomlab.splines._basis_nonzero", "geomlab.splines._span"),
    forbids=("scipy.interpolate",))


# ----------------------------------------------------------------------------- core: knot refinement

def _compare_refinement(got, expected):
    """knots_new exactly (copies of given values), then the curve unchanged, then P_new."""
    try:
        Q, U = got
    except (TypeError, ValueError):
        return f"returned {type(got).__name__}; expected a tuple (P_new, knots_new)"
    Qe, Ue = (np.asarray(x, dtype=float) for x in expected)
    try:
        U = np.asarray(U, dtype=float)
        Q = np.asarray(Q, dtype=float)
    except (TypeError, ValueError):
        return "returned values that are not numeric arrays; expected (P_new (n + r, d), knots_new (n + p + 1 + r,))"
    if U.shape != Ue.shape:
        return (f"knots_new has shape {U.shape}, expected {Ue.shape} "
                f"(the old knots plus one entry per inserted knot)")
    if not np.array_equal(U, Ue):
        i = int(np.flatnonzero(U != Ue)[0])
        return (f"knots_new differs at index {i}: got {U[i]!r}, expected {Ue[i]!r} (the knot vector must stay "
                f"sorted; its values are copies of the given ones and are compared exactly)")
    if Q.shape != Qe.shape:
        return f"P_new has shape {Q.shape}, expected {Qe.shape} (one more control point per inserted knot)"
    if not np.all(np.isfinite(Q)):
        return "P_new contains NaN or inf (a 0/0 in a_i?)"
    p = Ue.size - Qe.shape[0] - 1
    t = np.linspace(Ue[p], Ue[Qe.shape[0]], 101)
    X, Xe = splines.bspline(Q, U, p, t), splines.bspline(Qe, Ue, p, t)
    moved = np.linalg.norm(X - Xe, axis=1)
    if moved.max() > 1e-9 * (1 + np.abs(Xe).max()):
        j = int(np.argmax(moved))
        return f"changes the curve: at t = {t[j]:.6g} the refined curve is {moved[j]:.3g} away from the original"
    problem = allclose(atol=1e-9, rtol=1e-9)(Q, Qe)
    return None if problem is None else f"P_new {problem}"


def _boehm_cases(hidden):
    rng = np.random.default_rng(1306)
    Uu = splines.uniform_knots(7, 3)                                   # domain [u_3, u_7] = [0, 1]
    cases = [Case("cubic, open-uniform, insert 0.25, 0.5, 0.75 (0.5 is already a knot)",
                  (rng.normal(size=(6, 2)), splines.open_uniform_knots(6, 3), 3, np.array([0.25, 0.5, 0.75]))),
             Case("cubic, insert an existing knot twice (multiplicity 3 = p)",
                  (rng.normal(size=(6, 2)), splines.open_uniform_knots(6, 3), 3, np.array([1 / 3, 1 / 3]))),
             Case("quadratic, uniform knots, new knots unsorted",
                  (rng.normal(size=(6, 2)), splines.uniform_knots(6, 2), 2, np.array([0.7, 0.1, 0.45]))),
             Case("clamp a uniform cubic: insert both domain ends u_3 and u_7 twice each",
                  (rng.normal(size=(7, 2)), Uu, 3, np.array([Uu[3], Uu[3], Uu[7], Uu[7]])))]
    if hidden:
        rng = np.random.default_rng(91306)
        Ud = np.array([0, 0, 0, 0, 0.4, 0.4, 0.8, 1, 1, 1, 1.0])
        cases += [Case("degree 5 in 3D, six random knots",
                       (rng.normal(size=(8, 3)), splines.open_uniform_knots(8, 5), 5, rng.uniform(0, 1, 6))),
                  Case("linear, three new knots", (rng.normal(size=(5, 2)), splines.open_uniform_knots(5, 1), 1,
                                                   np.array([0.1, 0.6, 0.9]))),
                  Case("cubic, a double knot raised to multiplicity 3",
                       (rng.normal(size=(7, 2)), Ud, 3, np.array([0.4]))),
                  Case("cubic, refine: insert the midpoint of every span",
                       (rng.normal(size=(9, 2)), splines.open_uniform_knots(9, 3), 3,
                        0.5 * (np.linspace(0, 1, 7)[:-1] + np.linspace(0, 1, 7)[1:]))),
                  Case("quadratic, non-uniform, repeated new knot 0.55 twice",
                       (rng.normal(size=(6, 2)), np.array([0, 0, 0, 0.2, 0.3, 0.9, 1, 1, 1.0]), 2,
                        np.array([0.55, 0.05, 0.55])))]
    return cases


BOEHM_INSERTION = Exercise(
    chapter=13, name="boehm_insertion", kind="core", points=3,
    summary=r"``my_boehm_insertion(P, knots, p, new_knots) -> (P_new, knots_new)``: insert every value of "
            r"``new_knots`` (any order, repeats allowed, each in the domain :math:`[u_p, u_n]`, final multiplicity "
            r":math:`\le p`) one at a time with Boehm's rule (§13.6): find the span :math:`k` of :math:`u` in the "
            r"*current* knot vector (at :math:`u = u_n` the last non-empty span), "
            r":math:`q_i = p_i` for :math:`i \le k-p`, :math:`q_i = (1-a_i)p_{i-1} + a_i p_i` with "
            r":math:`a_i = (u-u_i)/(u_{i+p}-u_i)` for :math:`k-p+1 \le i \le k`, :math:`q_i = p_{i-1}` for "
            r":math:`i > k`, and put :math:`u` into the knot vector after :math:`u_k`.  ``knots_new`` "
            r"(n + p + 1 + r,) is compared exactly (it is sorted and holds copies of the given values), the curve "
            r"must be unchanged and ``P_new`` (n + r, d) equal the reference within 1e-9.",
    reference=lambda P, knots, p, new: splines.insert_knots(P, knots, p, new), make_cases=_boehm_cases,
    compare=_compare_refinement,
    reimplements=("geomlab.splines.insert_knot", "geomlab.splines.insert_knots"))

EXERCISES = (BERNSTEIN, DE_CASTELJAU, COX_DE_BOOR, INSERT_KNOT, DE_BOOR, BOEHM_INSERTION)
cases = case_lookup(EXERCISES)
check_bernstein = BERNSTEIN.checker()
check_de_casteljau = DE_CASTELJAU.checker()
check_cox_de_boor = COX_DE_BOOR.checker()
check_insert_knot = INSERT_KNOT.checker()
check_de_boor = DE_BOOR.checker()
check_boehm_insertion = BOEHM_INSERTION.checker()
