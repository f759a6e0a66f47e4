r"""Exercises of chapter 7 (smooth parametric surfaces, notebook 07).

Warm-ups: the first fundamental form from :math:`s_u, s_v` (§7.5), the normal curvature in a
parameter direction (§7.8), the Gaussian and the mean curvature from the two fundamental forms
(§7.9, §7.13).
Core: the principal curvatures and 3D principal directions of a parametrised surface at given
(u, v), from its derivatives (§7.8, §7.9, §7.13), and the area of a parameter rectangle by
quadrature of :math:`\sqrt{EG-F^2}` (§7.6).

Sign convention (geomlab's, see :mod:`geomlab.surfaces`): :math:`n = s_u\times s_v/\|s_u\times s_v\|`
and :math:`L = -s_{uu}\cdot n`, :math:`M = -s_{uv}\cdot n`, :math:`N = -s_{vv}\cdot n`, so that a sphere
with outward normal has positive curvatures.

Examples
--------
>>> import numpy as np
>>> r = check_first_fundamental_form(lambda su, sv: (np.sum(su * su, -1), np.sum(su * sv, -1),
...                                                  np.sum(sv * sv, -1)))
>>> r.passed, r.points
(True, 1.0)
>>> cases("principal_curvatures")[0].label
'torus, 12 random (u, v)'
"""
from __future__ import annotations

import numpy as np

from .. import surfaces as S
from ._checker import Case, Exercise, allclose, case_lookup

__all__ = ["check_first_fundamental_form", "check_normal_curvature", "check_gaussian_curvature_from_forms",
           "check_mean_curvature_from_forms", "check_principal_curvatures", "check_surface_area",
           "cases", "EXERCISES"]


def _bumpy_graph():
    """A graph z = 0.3 sin(2u) cos(v) + 0.2 u v given by its map only (finite-difference derivatives)."""
    return S.ParametricSurface(lambda u, v: np.stack(np.broadcast_arrays(u, v, 0.3 * np.sin(2 * u) * np.cos(v)
                                                                          + 0.2 * u * v), -1),
                               domain=((-1.0, 1.0), (-1.5, 1.5)), name="bumpy graph (finite differences)")


def _surfaces(hidden: bool):
    out = [S.torus(2.0, 0.7), S.ellipsoid(1.5, 1.0, 0.6), S.saddle(0.8), S.helicoid(0.5)]
    if hidden:
        out += [S.catenoid(0.8), S.cylinder(0.5), S.monkey_saddle(), _bumpy_graph(), S.ellipsoid(2.0, 1.2, 0.5)]
    return out


def _samples(seed, n=20, hidden=False):
    """(label, surface, u, v) for the named surfaces at random interior parameters."""
    rng = np.random.default_rng(seed)
    out = []
    for surf in _surfaces(hidden):
        (a, b), (c, d) = surf.domain
        u = rng.uniform(a + 0.1 * (b - a), b - 0.1 * (b - a), n)
        v = rng.uniform(c + 0.1 * (d - c), d - 0.1 * (d - c), n)
        out.append((f"{surf.name}, {n} random (u, v)", surf, u, v))
    return out


# ----------------------------------------------------------------------------- warm-ups

def _ref_first(su, sv):
    return (np.einsum("...i,...i->...", su, su), np.einsum("...i,...i->...", su, sv),
            np.einsum("...i,...i->...", sv, sv))


def _first_cases(hidden):
    out = []
    for label, surf, u, v in _samples(70) + (_samples(700, hidden=True)[4:] if hidden else []):
        d = surf.derivatives(u, v)
        out.append(Case(label, (d["s_u"], d["s_v"])))
    return out


FIRST_FUNDAMENTAL_FORM = Exercise(
    chapter=7, name="first_fundamental_form", kind="warm-up", points=1,
    summary=r"``my_first_fundamental_form(s_u, s_v) -> (E, F, G)``: for tangent vectors of shape (k, 3), "
            r":math:`E = s_u\cdot s_u,\ F = s_u\cdot s_v,\ G = s_v\cdot s_v`, each of shape (k,) (§7.5).",
    reference=_ref_first, make_cases=_first_cases)


def _ref_normal_curvature(first, second, t):
    E, F, G = first
    L, M, N = second
    a, b = t
    return (L * a * a + 2 * M * a * b + N * b * b) / (E * a * a + 2 * F * a * b + G * b * b)


def _normal_curvature_cases(hidden):
    rng = np.random.default_rng(71)
    out = [Case("unit sphere, t = (1, 0)", ((1.0, 0.0, 1.0), (1.0, 0.0, 1.0), (1.0, 0.0)))]

    def add(samples, rng):
        for label, surf, u, v in samples:
            for i in range(3):
                first = tuple(float(x[i]) for x in surf.first_fundamental_form(u, v))
                second = tuple(float(x[i]) for x in surf.second_fundamental_form(u, v))
                t = tuple(float(x) for x in rng.normal(size=2))
                out.append(Case(f"{label.split(',')[0]} at (u, v) = ({u[i]:.3f}, {v[i]:.3f}), t = "
                                f"({t[0]:.2f}, {t[1]:.2f})", (first, second, t)))
    add(_samples(72, n=3), rng)
    # a non-unit direction: the quotient does not depend on |t|
    out.append(Case("E != G, long t (the denominator matters)", ((4.0, 1.0, 2.0), (1.0, -0.5, 3.0), (3.0, -2.0))))
    if hidden:
        add(_samples(720, n=3, hidden=True)[4:], np.random.default_rng(7200))
        out.append(Case("t = (0, 1) only (N / G)", ((2.0, 0.5, 3.0), (-1.0, 0.25, 1.5), (0.0, 1.0))))
    return out


NORMAL_CURVATURE = Exercise(
    chapter=7, name="normal_curvature", kind="warm-up", points=1,
    summary=r"``my_normal_curvature(first, second, t) -> kn``: ``first = (E, F, G)``, ``second = (L, M, N)`` "
            r"(floats) and a parameter direction ``t = (u_t, v_t)``; return "
            r":math:`\kappa_n = \frac{L u_t^2 + 2 M u_t v_t + N v_t^2}{E u_t^2 + 2 F u_t v_t + G v_t^2}` (§7.8).",
    reference=_ref_normal_curvature, make_cases=_normal_curvature_cases)


def _forms_cases(seed, hidden):
    samples = _samples(seed) + (_samples(seed * 10, hidden=True)[4:] if hidden else [])
    return [Case(label, (surf.first_fundamental_form(u, v), surf.second_fundamental_form(u, v)))
            for label, surf, u, v in samples]


def _ref_K(first, second):
    E, F, G = first
    L, M, N = second
    return (L * N - M * M) / (E * G - F * F)


GAUSSIAN_CURVATURE_FROM_FORMS = Exercise(
    chapter=7, name="gaussian_curvature_from_forms", kind="warm-up", points=1,
    summary=r"``my_gaussian_curvature_from_forms(first, second) -> K`` with ``first = (E, F, G)``, "
            r"``second = (L, M, N)`` arrays of shape (k,) (§7.9, §7.13): "
            r":math:`K = \det(\mathrm I^{-1}\mathrm{II}) = \frac{LN - M^2}{EG - F^2}`.",
    reference=_ref_K, make_cases=lambda hidden: _forms_cases(73, hidden))


def _ref_H(first, second):
    E, F, G = first
    L, M, N = second
    return (E * N - 2 * F * M + G * L) / (2 * (E * G - F * F))


MEAN_CURVATURE_FROM_FORMS = Exercise(
    chapter=7, name="mean_curvature_from_forms", kind="warm-up", points=1,
    summary=r"``my_mean_curvature_from_forms(first, second) -> H`` (§7.13): "
            r":math:`H = \tfrac12\operatorname{tr}(\mathrm I^{-1}\mathrm{II}) = \frac{EN - 2FM + GL}{2(EG - F^2)}`.",
    reference=_ref_H, make_cases=lambda hidden: _forms_cases(74, hidden))


# ----------------------------------------------------------------------------- core: principal curvatures

def _ref_principal(surface, u, v):
    return surface.principal_curvatures(u, v)


def _compare_principal(got, expected):
    """(k1, k2, d1, d2): curvatures within atol 1e-8 + rtol 1e-6; unit directions equal up to sign."""
    if not isinstance(got, (tuple, list)) or len(got) != 4:
        return (f"is a {type(got).__name__}" + (f" of length {len(got)}" if isinstance(got, (tuple, list)) else "")
                + "; expected a tuple (k1, k2, d1, d2)")
    close = allclose(atol=1e-8, rtol=1e-6)
    for part, g, e in zip(("k1", "k2"), got[:2], expected[:2]):
        problem = close(g, e)
        if problem is not None:
            return f"`{part}` {problem}"
    for part, g, e in zip(("d1", "d2"), got[2:], expected[2:]):
        try:
            g = np.asarray(g, dtype=float)
        except Exception:
            return f"`{part}` is a {type(g).__name__}, expected an array of shape {np.shape(e)}"
        if g.shape != e.shape:
            return f"`{part}` has shape {g.shape}, expected {e.shape} (3D unit vectors, one row per (u, v))"
        norms = np.linalg.norm(g, axis=-1)
        if not np.allclose(norms, 1.0, atol=1e-8):
            i = int(np.argmax(np.abs(norms - 1)))
            return f"`{part}` is not a unit vector at row {i} (length {norms[i]:.6g})"
        dots = np.abs(np.einsum("...i,...i->...", g, e))
        if not np.all(dots > 1 - 1e-6):
            i = int(np.argmin(dots))
            ang = np.degrees(np.arccos(min(1.0, dots[i])))
            return (f"`{part}` differs from the reference direction (up to sign) by {ang:.3g}° at row {i}: "
                    f"got {np.round(g[i], 6).tolist()}, expected ±{np.round(e[i], 6).tolist()}")
    return None


def _principal_cases(hidden):
    rng = np.random.default_rng(77)
    out = []
    for k, surf in enumerate(_surfaces(hidden)):
        (a, b), (c, d) = surf.domain
        u = rng.uniform(a + 0.1 * (b - a), b - 0.1 * (b - a), 40)
        v = rng.uniform(c + 0.1 * (d - c), d - 0.1 * (d - c), 40)
        k1, k2, _, _ = surf.principal_curvatures(u, v)
        keep = (k1 - k2) > 0.05 * (np.abs(k1) + np.abs(k2)) + 1e-3      # away from umbilics: directions defined
        u, v = u[keep][:12], v[keep][:12]
        out.append(Case(f"{surf.name}, {len(u)} random (u, v)", (surf, u, v)))
    return out


PRINCIPAL_CURVATURES = Exercise(
    chapter=7, name="principal_curvatures", kind="core", points=4,
    summary=r"``my_principal_curvatures(surface, u, v) -> (k1, k2, d1, d2)``: at the parameters ``u``, ``v`` "
            r"(k,) of a :class:`geomlab.surfaces.ParametricSurface`, from ``surface.derivatives(u, v)`` "
            r"(a dict of ``s_u, s_v, s_uu, s_uv, s_vv``, each (k, 3)): the unit normal "
            r":math:`n = s_u\times s_v/\|s_u\times s_v\|`, the forms :math:`\mathrm I` and "
            r":math:`\mathrm{II}` with :math:`L = -s_{uu}\cdot n,\ M = -s_{uv}\cdot n,\ N = -s_{vv}\cdot n`, the "
            r"eigenpairs of the shape operator :math:`\mathrm I^{-1}\mathrm{II}` (§7.13). Return the principal "
            r"curvatures ``k1 >= k2`` (k,) and the principal directions as 3D unit vectors "
            r":math:`d_i = J\bar w_i/\|J\bar w_i\|`, :math:`J = [s_u\ s_v]`, each (k, 3), compared up to sign. "
            r"The points are not umbilics. Tolerance atol 1e-8 + rtol 1e-6 (curvatures), 1e-6 (directions).",
    reference=_ref_principal, make_cases=_principal_cases, compare=_compare_principal,
    reimplements=("geomlab.surfaces.principal_from_forms", "geomlab.surfaces.ParametricSurface.principal_curvatures",
                  "geomlab.surfaces.ParametricSurface.shape_operator",
                  "geomlab.surfaces.ParametricSurface.first_fundamental_form",
                  "geomlab.surfaces.ParametricSurface.second_fundamental_form",
                  "geomlab.surfaces.ParametricSurface.normal_curvature",
                  "geomlab.surfaces.ParametricSurface.mean_curvature",
                  "geomlab.surfaces.ParametricSurface.gaussian_curvature",
                  "geomlab.surfaces.ParametricSurface.direction_at_angle"))


# ----------------------------------------------------------------------------- core: surface area

def _area_cases(hidden):
    def whole(s):
        return tuple(map(tuple, s.domain.tolist()))
    tor, ell = S.torus(2.0, 0.7), S.ellipsoid(1.5, 1.0, 0.6)
    out = [Case("torus(2, 0.7), whole domain", (tor, whole(tor))),
           Case("ellipsoid(1.5, 1, 0.6), whole domain", (ell, whole(ell))),
           Case("saddle(0.8), [-0.5, 1] x [-1, 0.3]", (S.saddle(0.8), ((-0.5, 1.0), (-1.0, 0.3)))),
           Case("helicoid(0.5), [0, π] x [-1, 1]", (S.helicoid(0.5), ((0.0, np.pi), (-1.0, 1.0))))]
    if hidden:
        cat = S.catenoid(1.0)
        out += [Case("catenoid(1), whole domain", (cat, whole(cat))),
                Case("monkey saddle, [0.2, 1] x [-0.9, 0.4]", (S.monkey_saddle(), ((0.2, 1.0), (-0.9, 0.4)))),
                Case("bumpy graph (finite differences), [-1, 0.5] x [-1.5, 1.5]",
                     (_bumpy_graph(), ((-1.0, 0.5), (-1.5, 1.5)))),
                Case("sphere(2), band [0, π/2] x [-0.5, 1]", (S.sphere(2.0), ((0.0, np.pi / 2), (-0.5, 1.0))))]
    return out


SURFACE_AREA = Exercise(
    chapter=7, name="surface_area", kind="core", points=3,
    summary=r"``my_surface_area(surface, domain) -> A``: the area "
            r":math:`\iint_U \sqrt{EG - F^2}\,du\,dv` of the image of the parameter rectangle "
            r"``domain = ((u0, u1), (v0, v1))`` (§7.6), by a quadrature rule of your choice on "
            r"``surface.derivatives(u, v)`` (vectorized over arrays ``u``, ``v``): e.g. tensor Gauss–Legendre "
            r"(``np.polynomial.legendre.leggauss``) with 30+ nodes per direction. Relative tolerance 1e-6.",
    reference=lambda surface, domain: surface.area(domain=domain, n=64), make_cases=_area_cases,
    compare=allclose(atol=0, rtol=1e-6),
    reimplements=("geomlab.surfaces.ParametricSurface.area", "geomlab.surfaces.ParametricSurface.area_element",
                  "geomlab.surfaces.ParametricSurface.first_fundamental_form", "geomlab.ddg.surface_area"))

EXERCISES = (FIRST_FUNDAMENTAL_FORM, NORMAL_CURVATURE, GAUSSIAN_CURVATURE_FROM_FORMS, MEAN_CURVATURE_FROM_FORMS,
             PRINCIPAL_CURVATURES, SURFACE_AREA)
cases = case_lookup(EXERCISES)
check_first_fundamental_form = FIRST_FUNDAMENTAL_FORM.checker()
check_normal_curvature = NORMAL_CURVATURE.checker()
check_gaussian_curvature_from_forms = GAUSSIAN_CURVATURE_FROM_FORMS.checker()
check_mean_curvature_from_forms = MEAN_CURVATURE_FROM_FORMS.checker()
check_principal_curvatures = PRINCIPAL_CURVATURES.checker()
check_surface_area = SURFACE_AREA.checker()
