"""Exercise checkers for chapter 15, computational geodesics (notebook 15).

Each ``check_…`` runs the student's function on several cases, compares it
with geomlab's reference and returns a :class:`~geomlab.exercises.CheckResult`
(prints ``PASS``, ``TODO`` for a stub raising NotImplementedError, or ``FAIL``
with the first counterexample).  Checkers never raise for a wrong answer.

>>> import numpy as np
>>> def mine(G):
...     n = np.linalg.norm(G, axis=1, keepdims=True)
...     return -np.divide(G, n, out=np.zeros_like(G), where=n > 0)
>>> print(check_heat_normalize_gradient(mine))
PASS my_heat_normalize_gradient: 4 case(s) agree with the reference
"""
from __future__ import annotations

import numpy as np

from ._checker import Case, CheckResult, check_function

__all__ = ["check_heat_normalize_gradient", "check_fmm_update", "check_window_distance"]


def _ref_normalize(G):
    G = np.asarray(G, dtype=float)
    n = np.linalg.norm(G, axis=1, keepdims=True)
    return -np.divide(G, n, out=np.zeros_like(G), where=n > 0)


def check_heat_normalize_gradient(student) -> CheckResult:
    r"""Check ``student(G) -> X``: step 2 of the heat method (§15.4.4),
    :math:`X_f = -\nabla u_f / |\nabla u_f|` for per-face gradients ``G`` (m, 3),
    with ``X_f = 0`` where the gradient vanishes (no NaN)."""
    from ..geodesics.heat import face_gradient
    from ..meshgen import icosphere
    rng = np.random.default_rng(150)
    V, F = icosphere(2)
    u = np.exp(-3 * np.linalg.norm(V - V[0], axis=1))
    cases = [Case("one vector (3, 4, 0)", (np.array([[3.0, 4.0, 0.0]]),)),
             Case("random vectors", (rng.normal(size=(20, 3)),)),
             Case("with zero rows", (np.vstack([rng.normal(size=(5, 3)), np.zeros((2, 3))]),)),
             Case("gradient of a heat-like field on an icosphere", (face_gradient(V, F, u),))]
    return check_function(student, _ref_normalize, cases, name="my_heat_normalize_gradient")


def _ref_fmm(a, b, TA, TB):
    from ..geodesics.fast_marching import fmm_update
    return fmm_update(a, b, TA, TB)


def check_fmm_update(student) -> CheckResult:
    r"""Check ``student(a, b, TA, TB) -> TC`` (k,): the fast marching update (§15.4.2) of the
    corner ``C`` of triangles with edge vectors ``a = A - C``, ``b = B - C`` (k, 2): the
    plane-wave value with :math:`|\nabla T| = 1` when it is upwind, else
    :math:`\min(T_A + |a|, T_B + |b|)`."""
    rng = np.random.default_rng(151)
    cases = [Case("symmetric wave", (np.array([[-1.0, 0.5]]), np.array([[-1.0, -0.5]]),
                                     np.array([0.0]), np.array([0.0])))]
    for label, k in (("12 random triangles", 12), ("40 random triangles", 40)):
        ang = rng.uniform(0.3, 1.4, k)
        base = rng.uniform(0, 2 * np.pi, k)
        la, lb = rng.uniform(0.5, 1.5, k), rng.uniform(0.5, 1.5, k)
        a = la[:, None] * np.stack([np.cos(base), np.sin(base)], 1)
        b = lb[:, None] * np.stack([np.cos(base + ang), np.sin(base + ang)], 1)
        TA = rng.uniform(0, 1, k)
        TB = TA + rng.uniform(-0.8, 0.8, k) * np.linalg.norm(a - b, axis=1)
        cases.append(Case(label, (a, b, TA, TB)))
    cases.append(Case("not upwind (fallback)", (np.array([[1.0, 0.0]]), np.array([[1.0, 0.1]]),
                                                 np.array([0.0]), np.array([5.0]))))
    return check_function(student, _ref_fmm, cases, name="my_fmm_update")


def _ref_window(x, b0, b1, d0, d1, sigma):
    from ..geodesics.exact import window_distance
    return window_distance(x, b0, b1, d0, d1, sigma=sigma)


def check_window_distance(student) -> CheckResult:
    r"""Check ``student(x, b0, b1, d0, d1, sigma) -> d`` (k,): the distance inside an MMP
    window (§15.3.3): locate the pseudo-source from the two circles
    :math:`(s_x - b_i)^2 + s_y^2 = d_i^2` and return
    :math:`\sigma + \sqrt{(x - s_x)^2 + s_y^2}` at the positions ``x`` (k,)."""
    rng = np.random.default_rng(152)
    cases = [Case("equilateral: source above the midpoint", (np.array([0.0, 0.5, 1.0]), 0.0, 1.0, 1.0, 1.0, 0.0))]
    for i in range(3):
        s = np.array([rng.uniform(-1, 3), rng.uniform(0.1, 2)])
        b0, b1 = sorted(rng.uniform(0, 2, 2))
        d0, d1 = np.hypot(b0 - s[0], s[1]), np.hypot(b1 - s[0], s[1])
        cases.append(Case(f"random window {i} (sigma={i * 0.7})",
                          (np.linspace(b0, b1, 9), b0, b1, d0, d1, i * 0.7)))
    return check_function(student, _ref_window, cases, name="my_window_distance")
