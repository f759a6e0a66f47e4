"""Exercise checkers for chapter 1, shape representation (notebook 01).

Each ``check_…`` runs the student's function on several cases, compares it
with geomlab's reference and returns a :class:`~geomlab.exercises.CheckResult`
(prints ``PASS``, ``TODO`` for a stub raising NotImplementedError, or ``FAIL``
with the first counterexample).  Checkers never raise for a wrong answer.

>>> import numpy as np
>>> print(check_implicit_torus(lambda X, R, r: (np.sum(X**2, 1) + R**2 - r**2)**2 - 4*R**2*np.sum(X[:, :2]**2, 1)))
PASS my_implicit_torus: 4 case(s) agree with the reference
"""
from __future__ import annotations

import numpy as np

from ._checker import Case, CheckResult, check_function

__all__ = ["check_sphere_normal", "check_implicit_torus", "check_knn", "check_smooth_union"]


def _rng(seed):
    return np.random.default_rng(seed)


def _ref_sphere_normal(r, u, v):
    from ..parametric import Sphere
    S = Sphere(r)
    n = np.cross(S.s_u(u, v), S.s_v(u, v))
    return n / np.linalg.norm(n, axis=-1, keepdims=True)


def check_sphere_normal(student) -> CheckResult:
    """Check ``student(r, u, v) -> (k, 3)``: the unit normal :math:`s_u \\times s_v / |s_u \\times s_v|`
    of the sphere :math:`s(u, v) = r(\\cos u \\cos v, \\sin u \\cos v, \\sin v)` (§1.2.3), vectorized
    over parameter arrays ``u``, ``v`` of shape (k,), away from the poles."""
    rng = _rng(10)
    cases = [Case("r=1, u=v=0", (1.0, np.array([0.0]), np.array([0.0])))]
    for r in (1.0, 2.5, 0.3):
        u = rng.uniform(0, 2 * np.pi, 25)
        v = rng.uniform(-1.5, 1.5, 25)
        cases.append(Case(f"r={r}, 25 random (u, v)", (r, u, v)))
    return check_function(student, _ref_sphere_normal, cases, name="my_sphere_normal")


def _ref_torus(X, R, r):
    from ..implicit import Torus
    return Torus(R, r)(X)


def check_implicit_torus(student) -> CheckResult:
    """Check ``student(X, R, r) -> (k,)``: the quartic implicit torus
    :math:`f(x) = (|x|^2 + R^2 - r^2)^2 - 4R^2(x^2 + y^2)` at points X (k, 3) (§1.3)."""
    rng = _rng(11)
    cases = [Case("point on the tube", (np.array([[1.25, 0.0, 0.0]]), 1.0, 0.25))]
    for R, r in ((1.0, 0.25), (2.0, 0.7), (0.5, 0.1)):
        cases.append(Case(f"R={R}, r={r}, 40 random points", (rng.uniform(-3, 3, (40, 3)), R, r)))
    return check_function(student, _ref_torus, cases, name="my_implicit_torus",
                          compare=_rel_close)


def _rel_close(got, expected):
    from ._checker import allclose
    scale = max(1.0, float(np.max(np.abs(expected))))
    return allclose(atol=1e-9 * scale, rtol=1e-9)(got, expected)


def _ref_knn(P, q, k):
    from ..pointsets import knn
    return knn(P, np.asarray(q)[None], k)[1][0]


def check_knn(student) -> CheckResult:
    """Check ``student(P, q, k) -> (k,)``: indices of the ``k`` points of P (n, d) nearest to
    the query q (d,), nearest first (§1.1; brute force is fine)."""
    rng = _rng(12)
    cases = [Case("1 of 3 points on a line", (np.array([[0.0], [1.0], [3.0]]), np.array([2.1]), 1))]
    for n, d, k in ((50, 2, 5), (200, 3, 10), (30, 3, 30)):
        cases.append(Case(f"n={n}, d={d}, k={k}", (rng.normal(size=(n, d)), rng.normal(size=d), k)))
    return check_function(student, _ref_knn, cases, name="my_knn")


def _ref_smooth_union(a, b, k):
    from ..implicit import smooth_min
    return smooth_min(a, b, k=k)[0]


def check_smooth_union(student) -> CheckResult:
    """Check ``student(a, b, k) -> array``: the polynomial smooth minimum
    :math:`b + (a - b)h - k h (1 - h)`, :math:`h = \\mathrm{clamp}(\\tfrac12 + \\tfrac{b - a}{2k}, 0, 1)`,
    applied elementwise to value arrays a, b (§1.3, CSG blends)."""
    rng = _rng(13)
    cases = [Case("a = b = 0, k = 1", (np.array([0.0]), np.array([0.0]), 1.0))]
    for k in (0.1, 0.5, 2.0):
        cases.append(Case(f"k={k}, 50 random values", (rng.normal(size=50), rng.normal(size=50), k)))
    return check_function(student, _ref_smooth_union, cases, name="my_smooth_union")
