r"""Exercises of chapter 6 (discrete differential geometry of curves).

Warm-ups: the length of a polyline (§6.1.3), the signed turning angles of a closed polygon
(§6.1.5), one step of the closed-curve Laplacian flow (§10.3.1).
Core: the discrete curvature of a polygon, turning angle over dual length (§6.1.5), and
the curve-shortening flow :math:`p \leftarrow p + h\,\kappa N` with the length-gradient
curvature normal.

Examples
--------
>>> from geomlab import discrete_curves as D
>>> r = check_turning_angles(lambda P: D.turning_angles(P, closed=True))
>>> r.passed, r.points
(True, 1.0)
>>> [c.label for c in cases("discrete_curvature")][:2]
['square, closed', 'clockwise square, closed']
"""
from __future__ import annotations

import numpy as np

from .. import curves as C
from .. import discrete_curves as D
from ._checker import Case, Exercise, allclose, case_lookup

__all__ = ["check_polyline_length", "check_turning_angles", "check_laplacian_step",
           "check_discrete_curvature", "check_curve_shortening_flow", "cases", "EXERCISES"]


def _polygons(hidden: bool = False):
    """(label, P) closed planar polygons; hidden: other shapes and seeds."""
    rng = np.random.default_rng(6)
    t = np.linspace(0, 2 * np.pi, 9, endpoint=False)
    star = np.c_[np.cos(t), np.sin(t)] * np.where(np.arange(9) % 2, 0.4, 1.0)[:, None]
    out = [("square", np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float)),
           ("clockwise square", np.array([[0, 1], [1, 1], [1, 0], [0, 0]], float)),
           ("star", star),
           ("inscribed limaçon", D.inscribed_polygon(C.limacon(1, 2), 40)),
           ("random polygon", rng.normal(size=(12, 2)))]
    if hidden:
        rng = np.random.default_rng(606)
        s = np.sort(rng.uniform(0, 2 * np.pi, 15))
        out += [("figure eight", D.inscribed_polygon(C.lemniscate(1.5), 30)),
                ("unevenly sampled ellipse", np.c_[3 * np.cos(s), np.sin(s)]),
                ("random polygon, other seed", 5 * rng.normal(size=(20, 2)) + [10.0, -4.0]),
                ("triangle", np.array([[0.0, 0.0], [4.0, 0.0], [1.0, 0.5]]))]
    return out


# ----------------------------------------------------------------------------- warm-ups

def _length_cases(hidden):
    return [Case(f"{name}, closed={c}", (P, c)) for name, P in _polygons(hidden) for c in (False, True)]


POLYLINE_LENGTH = Exercise(
    chapter=6, name="polyline_length", kind="warm-up", points=1,
    summary=r"``my_polyline_length(P, closed) -> float``: :math:`\sum_i\|p_{i+1}-p_i\|` of a polyline "
            r"``P`` (n, 2), plus the edge from the last vertex to the first when ``closed`` (§6.1.3).",
    reference=lambda P, closed: D.polyline_length(P, closed=closed), make_cases=_length_cases)


def _closed_cases(hidden):
    return [Case(name, (P,)) for name, P in _polygons(hidden)]


TURNING_ANGLES = Exercise(
    chapter=6, name="turning_angles", kind="warm-up", points=1,
    summary=r"``my_turning_angles(P) -> alpha`` (n,): the signed turning angle "
            r":math:`\alpha_i\in(-\pi,\pi)` from edge :math:`e_{i-1}` to :math:`e_i` at every vertex of a "
            r"closed polygon (§6.1.5), positive for a left turn; ``alpha[i]`` at vertex ``i``.",
    reference=lambda P: D.turning_angles(P, closed=True), make_cases=_closed_cases)


def _step_cases(hidden):
    lams = (0.25, 0.9, 0.6) if hidden else (0.25, 0.9)
    out = [Case(f"{name}, λ={lam}", (P, lam)) for name, P in _polygons(False) for lam in lams[:2]]
    if hidden:
        out += [Case(f"{name}, λ={lam}", (P, lam)) for name, P in _polygons(True)[5:] for lam in lams]
    return out


LAPLACIAN_STEP = Exercise(
    chapter=6, name="laplacian_step", kind="warm-up", points=1,
    summary=r"``my_laplacian_step(P, lam) -> P_new`` (n, 2): one step :math:`p + \lambda Lp` of the closed-curve "
            r"flow of §10.3.1, :math:`(Lp)_i = \tfrac12(p_{i-1}-p_i) + \tfrac12(p_{i+1}-p_i)`.",
    reference=lambda P, lam: D.laplacian_flow(P, step=lam, iterations=1), make_cases=_step_cases)


# ----------------------------------------------------------------------------- core

def _curvature_cases(hidden):
    out = [Case(f"{name}, closed", (P, True)) for name, P in _polygons(False)]
    out.append(Case("open zig-zag", (np.array([[0.0, 0], [1, 0.5], [2, -0.2], [3.5, 0.8], [4, 0]]), False)))
    out.append(Case("open inscribed parabola", (D.inscribed_polygon(C.parabola(0.5), 9), False)))
    if hidden:
        out += [Case(f"{name}, closed", (P, True)) for name, P in _polygons(True)[5:]]
        rng = np.random.default_rng(6006)
        out.append(Case("open random walk", (np.cumsum(rng.normal(size=(15, 2)), axis=0), False)))
        out.append(Case("open, three points", (np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 2.0]]), False)))
    return out


DISCRETE_CURVATURE = Exercise(
    chapter=6, name="discrete_curvature", kind="core", points=3,
    summary=r"``my_discrete_curvature(P, closed) -> kappa``: the discrete curvature of a planar polyline "
            r"``P`` (n, 2) at every vertex joining two edges (§6.1.5): the signed turning angle "
            r":math:`\alpha_i = \operatorname{atan2}(e_{i-1}\times e_i,\ e_{i-1}\cdot e_i)` over the dual length "
            r":math:`\bar\ell_i = \tfrac12(\ell_{i-1}+\ell_i)`, :math:`\kappa_i = \alpha_i/\bar\ell_i`. "
            r"Closed: shape (n,), ``kappa[i]`` at vertex ``i`` (edge ``e_{n-1}`` joins ``P[n-1]`` to ``P[0]``); "
            r"open: shape (n-2,), the interior vertices 1 … n-2.",
    reference=lambda P, closed: D.vertex_curvature(P, closed=closed), make_cases=_curvature_cases,
    compare=allclose(atol=1e-9, rtol=1e-7),
    reimplements=("geomlab.discrete_curves.vertex_curvature", "geomlab.discrete_curves.turning_angles",
                  "geomlab.discrete_curves.total_signed_curvature", "geomlab.discrete_curves.gauss_map"))


def _flow_cases(hidden):
    t = np.linspace(0, 2 * np.pi, 40, endpoint=False)
    circle = np.c_[np.cos(t), np.sin(t)]
    rng = np.random.default_rng(66)
    noisy = circle * (1 + 0.05 * rng.standard_normal(40))[:, None]
    s = np.linspace(0, 2 * np.pi, 24, endpoint=False) + 0.1 * rng.uniform(-1, 1, 24)
    uneven = np.c_[2 * np.cos(s), np.sin(s)]
    out = [Case("circle (40 vertices), one step h=0.002", (circle, 0.002, 1)),
           Case("star, one step h=0.01", (_polygons()[2][1], 0.01, 1)),
           Case("noisy circle, 10 steps h=0.001", (noisy, 0.001, 10)),
           Case("unevenly sampled ellipse, 5 steps h=0.0005", (uneven, 0.0005, 5))]
    if hidden:
        rng = np.random.default_rng(6066)
        u = np.linspace(0, 2 * np.pi, 60, endpoint=False)
        blob = np.c_[np.cos(u), np.sin(u)] * (1 + 0.3 * np.cos(3 * u))[:, None]
        out += [Case("clockwise square, 3 steps h=0.01", (_polygons()[1][1], 0.01, 3)),
                Case("three-lobed blob, 25 steps h=0.0005", (blob, 0.0005, 25)),
                Case("limaçon, 4 steps h=0.0002", (_polygons()[3][1], 0.0002, 4)),
                Case("random polygon, one step", (rng.normal(size=(10, 2)), 0.003, 1))]
    return out


CURVE_SHORTENING_FLOW = Exercise(
    chapter=6, name="curve_shortening_flow", kind="core", points=3,
    summary=r"``my_curve_shortening_flow(P, h, iterations) -> P_new`` (n, 2): ``iterations`` explicit steps "
            r":math:`p_i \leftarrow p_i + h\,(\kappa N)_i` of the curve-shortening flow of a closed polygon, "
            r"with the discrete curvature normal :math:`(\kappa N)_i = (T_i - T_{i-1})/\bar\ell_i` "
            r"(:math:`T_i` the unit tangent of edge :math:`i` from ``P[i]`` to ``P[i+1]``, "
            r":math:`\bar\ell_i = \tfrac12(\ell_{i-1}+\ell_i)`), recomputed from the current polygon at every step. "
            r":math:`T_i - T_{i-1}` is minus the gradient of the length with respect to :math:`p_i`.",
    reference=lambda P, h, iterations: D.curve_shortening_flow(P, step=h, iterations=iterations),
    make_cases=_flow_cases, compare=allclose(atol=1e-9, rtol=1e-7),
    reimplements=("geomlab.discrete_curves.curve_shortening_flow", "geomlab.discrete_curves.curvature_normals"))

EXERCISES = (POLYLINE_LENGTH, TURNING_ANGLES, LAPLACIAN_STEP, DISCRETE_CURVATURE, CURVE_SHORTENING_FLOW)
cases = case_lookup(EXERCISES)
check_polyline_length = POLYLINE_LENGTH.checker()
check_turning_angles = TURNING_ANGLES.checker()
check_laplacian_step = LAPLACIAN_STEP.checker()
check_discrete_curvature = DISCRETE_CURVATURE.checker()
check_curve_shortening_flow = CURVE_SHORTENING_FLOW.checker()
