"""Exercise checkers for chapter 5 (curves)."""
from __future__ import annotations

import numpy as np

from .. import curves as C
from ._checker import Case, allclose, check_function

__all__ = ["check_signed_curvature", "check_circumcircle", "check_arc_length"]


def _ref_signed_curvature(d1, d2):
    return (d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]) / np.linalg.norm(d1, axis=1) ** 3


def check_signed_curvature(student):
    """``student(d1, d2) -> kappa``: signed curvature from p' and p'' (both (k, 2)), shape (k,)."""
    t = np.linspace(0.1, 6.0, 13)
    cases = [Case(c.name, (c.derivative(t), c.derivative(t, 2)))
             for c in (C.circle(2.0), C.ellipse(3.0, 1.0), C.parabola(0.7, half_width=6.0), C.limacon(1, 2))]
    cw = C.Curve(lambda s: np.c_[np.cos(-s), np.sin(-s)], (0, 7), lambda s: np.c_[-np.sin(-s), -np.cos(-s)],
                 lambda s: np.c_[-np.cos(-s), np.sin(-s)], "clockwise circle")
    cases.append(Case(cw.name, (cw.derivative(t), cw.derivative(t, 2))))
    return check_function(student, _ref_signed_curvature, cases, name="signed curvature")


def _ref_circumcenter(p, q, r):
    return C.circle_through_points(p, q, r)[0][0]


def check_circumcircle(student):
    """``student(p, q, r) -> center``: centre (2,) of the circle through three planar points."""
    rng = np.random.default_rng(5)
    cases = [Case("unit circle", (np.array([1.0, 0]), np.array([0.0, 1]), np.array([-1.0, 0])))]
    for k in range(4):
        p, q, r = rng.normal(size=(3, 2)) * (k + 1)
        cases.append(Case(f"random triangle {k}", (p, q, r)))
    e = C.ellipse(2, 1)
    cases.append(Case("three close points on an ellipse", tuple(e([0.4, 0.41, 0.42]))))
    return check_function(student, _ref_circumcenter, cases, name="circumcircle centre",
                          compare=allclose(atol=1e-8, rtol=1e-6))


def check_arc_length(student):
    """``student(curve) -> length`` of a :class:`geomlab.curves.Curve`, to relative 1e-6."""
    cases = [Case(c.name, (c,)) for c in (C.circle(1.5), C.ellipse(2.0, 0.5), C.helix(1.0, 0.3), C.cardioid(1.0))]
    return check_function(student, C.arc_length, cases, name="arc length", compare=allclose(atol=0, rtol=1e-6))
