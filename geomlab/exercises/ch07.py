r"""Exercise checkers for chapter 7, smooth surfaces (notebook 07).

Each ``check_…`` runs the student's function on several cases, compares it
with :mod:`geomlab.surfaces` and returns a :class:`~geomlab.exercises.CheckResult`
(``PASS``, ``TODO`` for a stub raising NotImplementedError, or ``FAIL`` with
the first counterexample).  Checkers never raise for a wrong answer.

>>> import numpy as np
>>> print(check_first_fundamental_form(lambda su, sv: (np.sum(su * su, -1), np.sum(su * sv, -1), np.sum(sv * sv, -1))))
PASS my_first_fundamental_form: 4 case(s) agree with the reference
"""
from __future__ import annotations

import numpy as np

from ._checker import Case, CheckResult, check_function

__all__ = ["check_first_fundamental_form", "check_normal_curvature", "check_gaussian_curvature_from_forms",
           "check_mean_curvature_from_forms"]


def _samples(seed, n=20):
    """(label, surface, u, v) for a few named surfaces at random interior parameters."""
    from .. import surfaces as S
    rng = np.random.default_rng(seed)
    out = []
    for surf in (S.torus(2.0, 0.7), S.ellipsoid(1.5, 1.0, 0.6), S.saddle(0.8), S.helicoid(0.5)):
        (a, b), (c, d) = surf.domain
        u = rng.uniform(a + 0.1 * (b - a), b - 0.1 * (b - a), n)
        v = rng.uniform(c + 0.1 * (d - c), d - 0.1 * (d - c), n)
        out.append((f"{surf.name}, {n} random (u, v)", surf, u, v))
    return out


def _ref_first(su, sv):
    return (np.einsum("...i,...i->...", su, su), np.einsum("...i,...i->...", su, sv),
            np.einsum("...i,...i->...", sv, sv))


def check_first_fundamental_form(student) -> CheckResult:
    r"""Check ``student(s_u, s_v) -> (E, F, G)`` for tangent vectors of shape (k, 3) (§7.5).

    :math:`E = s_u\cdot s_u,\ F = s_u\cdot s_v,\ G = s_v\cdot s_v`, each of shape (k,).
    """
    cases = []
    for label, surf, u, v in _samples(70):
        d = surf.derivatives(u, v)
        cases.append(Case(label, (d["s_u"], d["s_v"])))
    return check_function(student, _ref_first, cases, name="my_first_fundamental_form")


def _ref_normal_curvature(first, second, t):
    E, F, G = first
    L, M, N = second
    a, b = t
    return (L * a * a + 2 * M * a * b + N * b * b) / (E * a * a + 2 * F * a * b + G * b * b)


def check_normal_curvature(student) -> CheckResult:
    r"""Check ``student(first, second, t) -> kn`` (§7.8).

    ``first = (E, F, G)`` and ``second = (L, M, N)`` are tuples of floats, ``t = (u_t, v_t)``
    a parameter-space direction; return
    :math:`\kappa_n = \frac{L u_t^2 + 2 M u_t v_t + N v_t^2}{E u_t^2 + 2 F u_t v_t + G v_t^2}`.
    """
    rng = np.random.default_rng(71)
    cases = [Case("unit sphere, t = (1, 0)", ((1.0, 0.0, 1.0), (1.0, 0.0, 1.0), (1.0, 0.0)))]
    for label, surf, u, v in _samples(72, n=3):
        for i in range(3):
            first = tuple(float(x[i]) for x in surf.first_fundamental_form(u, v))
            second = tuple(float(x[i]) for x in surf.second_fundamental_form(u, v))
            t = tuple(float(x) for x in rng.normal(size=2))
            cases.append(Case(f"{label.split(',')[0]} at (u, v) = ({u[i]:.3f}, {v[i]:.3f}), t = "
                              f"({t[0]:.2f}, {t[1]:.2f})", (first, second, t)))
    # a non-unit direction: the quotient does not depend on |t|
    cases.append(Case("E != G, long t (the denominator matters)", ((4.0, 1.0, 2.0), (1.0, -0.5, 3.0), (3.0, -2.0))))
    return check_function(student, _ref_normal_curvature, cases, name="my_normal_curvature")


def _forms_cases(seed):
    cases = []
    for label, surf, u, v in _samples(seed):
        cases.append(Case(label, (surf.first_fundamental_form(u, v), surf.second_fundamental_form(u, v))))
    return cases


def _ref_K(first, second):
    E, F, G = first
    L, M, N = second
    return (L * N - M * M) / (E * G - F * F)


def check_gaussian_curvature_from_forms(student) -> CheckResult:
    r"""Check ``student(first, second) -> K`` with ``first = (E, F, G)``, ``second = (L, M, N)``
    arrays of shape (k,) (§7.9, §7.13): :math:`K = \det(\mathrm I^{-1}\mathrm{II}) = \frac{LN - M^2}{EG - F^2}`."""
    return check_function(student, _ref_K, _forms_cases(73), name="my_gaussian_curvature_from_forms")


def _ref_H(first, second):
    E, F, G = first
    L, M, N = second
    return (E * N - 2 * F * M + G * L) / (2 * (E * G - F * F))


def check_mean_curvature_from_forms(student) -> CheckResult:
    r"""Check ``student(first, second) -> H`` (§7.13): :math:`H = \tfrac12\operatorname{tr}(\mathrm I^{-1}\mathrm{II})
    = \frac{EN - 2FM + GL}{2(EG - F^2)}`."""
    return check_function(student, _ref_H, _forms_cases(74), name="my_mean_curvature_from_forms")
