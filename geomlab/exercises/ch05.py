r"""Exercises of chapter 5 (smooth curves: arc length, tangent, curvature).

Warm-ups: the signed curvature from :math:`p'` and :math:`p''`, the circle through three
points (§5.4.1), the arc length of a curve (§5.2.2).
Core: the Frenet frame and curvature of a space curve sampled at parameters ``t``
(§5.4, §5.4.3), and the arc-length reparametrisation :math:`t(s)` (§5.2.2).

Examples
--------
>>> import numpy as np
>>> r = check_signed_curvature(lambda d1, d2: (d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0])
...                            / np.linalg.norm(d1, axis=1) ** 3)
>>> r.passed, r.cases_passed == r.n_cases, r.points
(True, True, 1.0)
>>> cases("frenet_frame")[0].label
'helix(r=1, c=0.3), 25 parameters'
"""
from __future__ import annotations

import numpy as np

from .. import curves as C
from ._checker import Case, Exercise, allclose, case_lookup

__all__ = ["check_signed_curvature", "check_circumcircle", "check_arc_length",
           "check_frenet_frame", "check_arc_length_parameters", "cases", "EXERCISES"]


# ----------------------------------------------------------------------------- warm-ups

def _ref_signed_curvature(d1, d2):
    return (d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]) / np.linalg.norm(d1, axis=1) ** 3


def _clockwise_circle():
    return C.Curve(lambda s: np.c_[np.cos(-s), np.sin(-s)], (0, 7), lambda s: np.c_[-np.sin(-s), -np.cos(-s)],
                   lambda s: np.c_[-np.cos(-s), np.sin(-s)], "clockwise circle")


def _signed_curvature_cases(hidden):
    t = np.linspace(0.1, 6.0, 13)
    curves = [C.circle(2.0), C.ellipse(3.0, 1.0), C.parabola(0.7, half_width=6.0), C.limacon(1, 2),
              _clockwise_circle()]
    out = [Case(c.name, (c.derivative(t), c.derivative(t, 2))) for c in curves]
    if hidden:
        th = np.linspace(0.05, 6.2, 17)
        for c in (C.lemniscate(1.5), C.parabola(-1.2, half_width=6.5), C.cardioid(0.8), C.ellipse(0.5, 2.5)):
            out.append(Case(f"{c.name}, other parameters", (c.derivative(th), c.derivative(th, 2))))
    return out


SIGNED_CURVATURE = Exercise(
    chapter=5, name="signed_curvature", kind="warm-up", points=1,
    summary=r"``my_signed_curvature(d1, d2) -> kappa`` (k,): the signed curvature "
            r":math:`\kappa = (x'y'' - y'x'')/\|p'\|^3` from :math:`p'` and :math:`p''`, both (k, 2) (§5.4).",
    reference=_ref_signed_curvature, make_cases=_signed_curvature_cases)


def _ref_circumcenter(p, q, r):
    return C.circle_through_points(p, q, r)[0][0]


def _circumcircle_cases(hidden):
    rng = np.random.default_rng(5)
    out = [Case("unit circle", (np.array([1.0, 0]), np.array([0.0, 1]), np.array([-1.0, 0])))]
    for k in range(4):
        p, q, r = rng.normal(size=(3, 2)) * (k + 1)
        out.append(Case(f"random triangle {k}", (p, q, r)))
    e = C.ellipse(2, 1)
    out.append(Case("three close points on an ellipse", tuple(e([0.4, 0.41, 0.42]))))
    if hidden:
        rng = np.random.default_rng(505)
        for k in range(3):
            p, q, r = rng.normal(size=(3, 2)) * 10 + rng.normal(size=2) * 100
            out.append(Case(f"far from the origin {k}", (p, q, r)))
        out.append(Case("obtuse triangle (centre outside)", (np.array([0.0, 0]), np.array([4.0, 0]),
                                                             np.array([2.0, 0.3]))))
    return out


CIRCUMCIRCLE = Exercise(
    chapter=5, name="circumcircle", kind="warm-up", points=1, stub="my_circumcenter",
    summary=r"``my_circumcenter(p, q, r) -> c`` (2,): the centre of the circle through three planar "
            r"points (§5.4.1), solving :math:`\|c-p\|^2 = \|c-q\|^2 = \|c-r\|^2`.",
    reference=_ref_circumcenter, make_cases=_circumcircle_cases, compare=allclose(atol=1e-8, rtol=1e-6))


def _arc_length_cases(hidden):
    curves = [C.circle(1.5), C.ellipse(2.0, 0.5), C.helix(1.0, 0.3), C.cardioid(1.0)]
    if hidden:
        curves += [C.limacon(1.0, 2.0), C.parabola(0.8, half_width=2.0), C.lemniscate(1.2),
                   C.helix(0.5, -0.4, turns=3.5)]
    return [Case(c.name, (c,)) for c in curves]


ARC_LENGTH = Exercise(
    chapter=5, name="arc_length", kind="warm-up", points=2,
    summary=r"``my_arc_length(curve) -> L``: the length :math:`\int_{t_0}^{t_1}\|p'(t)\|\,dt` of a "
            r":class:`geomlab.curves.Curve` over its whole domain (§5.2.2), to relative accuracy 1e-6.",
    reference=lambda c: C.arc_length(c), make_cases=_arc_length_cases, compare=allclose(atol=0, rtol=1e-6))


# ----------------------------------------------------------------------------- core: Frenet frame

def _ref_frenet(curve, t):
    T = C.unit_tangent(curve, t)
    N = C.unit_normal(curve, t)
    return C.curvature(curve, t), T, N, np.cross(T, N)


_FRENET_PARTS = ("kappa", "T", "N", "B")


def _compare_frenet(got, expected):
    """(kappa, T, N, B): a tuple of four arrays, each within atol 1e-8 + rtol 1e-6 of the reference."""
    if not isinstance(got, (tuple, list)) or len(got) != 4:
        return (f"is a {type(got).__name__}" + (f" of length {len(got)}" if isinstance(got, (tuple, list)) else "")
                + "; expected a tuple (kappa, T, N, B)")
    close = allclose(atol=1e-8, rtol=1e-6)
    for part, g, e in zip(_FRENET_PARTS, got, expected):
        problem = close(g, e)
        if problem is not None:
            return f"`{part}` {problem}"
    return None


def _twisted_cubic():
    return C.Curve(lambda t: np.c_[t, t ** 2, t ** 3], (-1.0, 1.0),
                   lambda t: np.c_[np.ones_like(t), 2 * t, 3 * t ** 2],
                   lambda t: np.c_[np.zeros_like(t), 2 + 0 * t, 6 * t], "twisted cubic (t, t², t³)")


def _tilted_ellipse(a=2.0, b=1.0):
    """An ellipse in the plane spanned by two orthonormal vectors (B is constant)."""
    e1 = np.array([1.0, 0.0, 1.0]) / np.sqrt(2)
    e2 = np.array([0.0, 1.0, 0.0])
    return C.Curve(lambda t: np.outer(a * np.cos(t), e1) + np.outer(b * np.sin(t), e2), (0.0, 2 * np.pi),
                   lambda t: np.outer(-a * np.sin(t), e1) + np.outer(b * np.cos(t), e2),
                   lambda t: np.outer(-a * np.cos(t), e1) + np.outer(-b * np.sin(t), e2),
                   f"tilted ellipse ({a:g}, {b:g})", True)


def _torus_knot(p=2, q=3, R=2.0, r=0.8):
    """A (p, q) torus knot, derivatives by central differences (no analytic d1, d2 given)."""
    def pos(t):
        rho = R + r * np.cos(q * t)
        return np.c_[rho * np.cos(p * t), rho * np.sin(p * t), r * np.sin(q * t)]
    return C.Curve(pos, (0.0, 2 * np.pi), name=f"({p}, {q}) torus knot, finite-difference derivatives",
                   periodic=True)


def _frenet_cases(hidden):
    out = []
    for curve, n in ((C.helix(1.0, 0.3), 25), (_twisted_cubic(), 21), (_tilted_ellipse(), 20)):
        lo, hi = curve.domain
        t = np.linspace(lo + 0.01 * (hi - lo), hi - 0.01 * (hi - lo), n)
        out.append(Case(f"{curve.name}, {n} parameters", (curve, t)))
    if hidden:
        rng = np.random.default_rng(55)
        for curve in (C.helix(2.0, -0.7, turns=1.5), _torus_knot(), _tilted_ellipse(1.0, 3.0)):
            lo, hi = curve.domain
            out.append(Case(f"{curve.name}, random parameters", (curve, np.sort(rng.uniform(lo, hi, 30)))))
    return out


FRENET_FRAME = Exercise(
    chapter=5, name="frenet_frame", kind="core", points=3,
    summary=r"``my_frenet_frame(curve, t) -> (kappa, T, N, B)``: the curvature (k,) and the Frenet frame "
            r"(three (k, 3) arrays of unit vectors) of a space curve at the parameters ``t`` (k,), "
            r"from ``curve.derivative(t)`` and ``curve.derivative(t, 2)`` (§5.4, §5.4.3): "
            r":math:`T = p'/\|p'\|`, :math:`\kappa = \|p'\times p''\|/\|p'\|^3`, "
            r":math:`B = p'\times p''/\|p'\times p''\|`, :math:`N = B\times T` (the unit curvature normal "
            r":math:`p_{ss}/\kappa`, pointing to the centre of the osculating circle). The parametrisation is "
            r"not by arc length; every sample has :math:`\kappa > 0`. Tolerance atol 1e-8 + rtol 1e-6.",
    reference=_ref_frenet, make_cases=_frenet_cases, compare=_compare_frenet,
    reimplements=("geomlab.curves.unit_tangent", "geomlab.curves.unit_normal", "geomlab.curves.curvature",
                  "geomlab.curves.curvature_normal", "geomlab.curves.osculating_circle"))


# ----------------------------------------------------------------------------- core: arc length parameters

def _lengths(curve, fractions):
    return C.arc_length(curve) * np.asarray(fractions, float)


def _limacon_fd():
    """The limaçon r = 1 + 2 cos t given by its positions only (derivatives by central differences)."""
    lim = C.limacon(1.0, 2.0)
    return C.Curve(lim.position, lim.domain, name="limaçon, finite-difference derivatives", periodic=True)


def _arc_params_cases(hidden):
    grid = np.linspace(0.0, 1.0, 9)
    out = [Case(f"{c.name}, s = L·{{0, 1/8, …, 1}}", (c, _lengths(c, grid)))
           for c in (C.circle(2.0), C.ellipse(2.0, 1.0), C.parabola(0.7, half_width=2.0),
                     C.helix(1.0, 0.3, turns=1.5))]
    if hidden:
        rng = np.random.default_rng(5005)
        out.append(Case("limaçon(1, 2), unsorted s", (C.limacon(1.0, 2.0), _lengths(C.limacon(1.0, 2.0),
                                                                                      rng.uniform(0, 1, 12)))))
        out.append(Case("ellipse(3, 0.5), one s", (C.ellipse(3.0, 0.5), _lengths(C.ellipse(3.0, 0.5), [0.37]))))
        out.append(Case("parabola(-1.5), descending s", (C.parabola(-1.5, half_width=1.0),
                                                         _lengths(C.parabola(-1.5, half_width=1.0),
                                                                  np.linspace(1, 0, 7)))))
        out.append(Case(_limacon_fd().name, (_limacon_fd(), _lengths(_limacon_fd(), rng.uniform(0, 1, 6)))))
    return out


ARC_LENGTH_PARAMETERS = Exercise(
    chapter=5, name="arc_length_parameters", kind="core", points=4,
    summary=r"``my_arc_length_parameters(curve, s) -> t`` (k,): the arc-length reparametrisation (§5.2.2): "
            r"for every length ``s[i]`` in :math:`[0, L]` (any order) the parameter :math:`t_i \in [t_0, t_1]` with "
            r":math:`\int_{t_0}^{t_i}\|p'(\tau)\|\,d\tau = s_i`, where ``(t0, t1) = curve.domain``. "
            r"Integrate the speed ``np.linalg.norm(curve.derivative(t), axis=1)`` accurately (Gauss–Legendre "
            r"panels, or ``scipy.integrate.quad``) and invert the increasing function :math:`s(t)` (Newton, "
            r"bisection, ``scipy.optimize.brentq``). Tolerance 1e-7 in t.",
    reference=lambda curve, s: C.arc_length_parameters(curve, s), make_cases=_arc_params_cases,
    compare=allclose(atol=1e-7, rtol=0),
    reimplements=("geomlab.curves.arc_length", "geomlab.curves.arc_length_parameters",
                  "geomlab.curves.reparametrize_by_arc_length"))

EXERCISES = (SIGNED_CURVATURE, CIRCUMCIRCLE, ARC_LENGTH, FRENET_FRAME, ARC_LENGTH_PARAMETERS)
cases = case_lookup(EXERCISES)
check_signed_curvature = SIGNED_CURVATURE.checker()
check_circumcircle = CIRCUMCIRCLE.checker()
check_arc_length = ARC_LENGTH.checker()
check_frenet_frame = FRENET_FRAME.checker()
check_arc_length_parameters = ARC_LENGTH_PARAMETERS.checker()
