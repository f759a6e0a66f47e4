"""Exercise checkers for chapter 16 (vector graphics on surfaces).

Each ``check_…`` runs the student's function on several inputs and compares
with geomlab's reference; it returns a :class:`~geomlab.exercises.CheckResult`
(prints PASS / TODO / FAIL) and never raises for a wrong student function.

Examples
--------
>>> from geomlab.splines import split_bezier
>>> bool(check_midpoint_split(lambda P: split_bezier(P, 0.5)))
True
"""
from __future__ import annotations

import numpy as np

from .. import meshgen
from ..splines import split_bezier
from ._checker import Case, check_function

__all__ = ["check_mesh_point_position", "check_agreement_point", "check_spherical_excess",
           "check_midpoint_split"]


def _position_ref(V, F, t, a, b):
    return np.array([a, b, 1.0 - a - b]) @ V[F[t]]


def check_mesh_point_position(student):
    r"""Check ``student(V, F, t, a, b) -> (3,)``: the point with mesh coordinates :math:`(t, a, b)` (§16.1.2).

    :math:`p = a\,v_0 + b\,v_1 + (1 - a - b)\,v_2` with :math:`(v_0, v_1, v_2) = F[t]`.
    """
    rng = np.random.default_rng(16)
    cases = []
    for label, (V, F) in (("icosphere", meshgen.icosphere(1)), ("torus", meshgen.torus(n_major=10, n_minor=6))):
        for _ in range(3):
            b = rng.dirichlet([1, 1, 1])
            cases.append(Case(f"{label}, random point", (V, F, int(rng.integers(len(F))), float(b[0]), float(b[1]))))
        cases.append(Case(f"{label}, third corner (a = b = 0)", (V, F, 0, 0.0, 0.0)))
    return check_function(student, _position_ref, cases, name="mesh_point_position")


def _agree_ref(D):
    D = np.asarray(D, dtype=float)
    A = np.vstack([D[0] - D[1], D[1] - D[2], np.ones(3)])
    return np.linalg.solve(A, [0.0, 0.0, 1.0])


def check_agreement_point(student):
    r"""Check ``student(D) -> (3,)`` barycentric coordinates where three linear fields agree (§16.2.2).

    ``D[i, c]`` is the distance from point :math:`p_i` at corner :math:`c` of a
    face; inside the face :math:`d_i(b) = \sum_c D_{ic} b_c`.  The centre of
    the circle through :math:`p_1, p_2, p_3` satisfies :math:`d_1 = d_2 = d_3`
    and :math:`b_0 + b_1 + b_2 = 1`: a 3x3 linear system.
    """
    rng = np.random.default_rng(3)
    cases = []
    for k in range(4):
        b = rng.dirichlet([2, 2, 2])
        G = rng.normal(size=(3, 3))
        D = G - (G @ b)[:, None] + 1.0 + k           # all three fields equal 1 + k at b
        cases.append(Case(f"random fields {k}", (D,)))
    return check_function(student, _agree_ref, cases, name="agreement_point")


def _excess_ref(a, b, c):
    a, b, c = (np.asarray(x, float) / np.linalg.norm(x) for x in (a, b, c))
    return 2.0 * np.arctan2(abs(a @ np.cross(b, c)), 1.0 + a @ b + b @ c + c @ a)


def check_spherical_excess(student):
    r"""Check ``student(a, b, c) -> float``: the area of the geodesic triangle on the unit sphere (§16.2.3).

    By Gauss–Bonnet with :math:`K = 1` the area is the angle excess
    :math:`\alpha + \beta + \gamma - \pi`; in closed form (Van Oosterom &
    Strackee 1983) :math:`\tan(E/2) = |a\cdot(b\times c)| / (1 + a\cdot b + b\cdot c + c\cdot a)`.
    """
    rng = np.random.default_rng(5)
    cases = [Case("octant", ([1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]))]
    for k in range(3):
        X = rng.normal(size=(3, 3))
        cases.append(Case(f"random triangle {k}", tuple(X / np.linalg.norm(X, axis=1, keepdims=True))))
    cases.append(Case("small triangle", ([1.0, 0, 0], [1.0, 0.01, 0], [1.0, 0, 0.01])))
    return check_function(student, _excess_ref, cases, name="spherical_excess")


def _split_ref(P):
    L, R = split_bezier(P, 0.5)
    return np.stack([L, R])


def check_midpoint_split(student):
    r"""Check ``student(P) -> (left, right)``: de Casteljau at t = 1/2 using midpoints only (§16.3).

    ``left = (b_0^0, b_0^1, ..., b_0^n)``, ``right = (b_0^n, b_1^{n-1}, ..., b_n^0)``
    with :math:`b_i^r = (b_i^{r-1} + b_{i+1}^{r-1})/2`: the step that geodesic
    subdivision repeats with geodesic midpoints.
    """
    rng = np.random.default_rng(7)
    cases = [Case("quadratic", (np.array([[0.0, 0], [1, 2], [2, 0]]),)),
             Case("cubic, 2D", (rng.random((4, 2)),)),
             Case("quartic, 3D", (rng.random((5, 3)),))]

    def student_stacked(P):
        out = student(P)
        if out is None:
            return None
        L, R = out
        return np.stack([np.asarray(L, float), np.asarray(R, float)])

    student_stacked.__name__ = getattr(student, "__name__", "midpoint_split")
    return check_function(student_stacked, _split_ref, cases, name="midpoint_split")
