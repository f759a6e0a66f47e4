"""Exercises of chapter 15 (computational geodesics), notebook 15.

Warm-ups: step 2 of the heat method (normalise the gradient), the
fast-marching update of one corner, the distance inside an MMP window.
Core: Dijkstra's algorithm on the edge graph (§15.2.4) and the heat method's
three steps (§15.4.4), from ``V``, ``F`` and the sources alone.

Examples
--------
>>> import numpy as np
>>> def mine(G):
...     n = np.linalg.norm(G, axis=1, keepdims=True)
...     return -np.divide(G, n, out=np.zeros_like(G), where=n > 0)
>>> r = check_heat_normalize_gradient(mine)
>>> r.passed, r.cases_passed == r.n_cases, r.points
(True, True, 1.0)
>>> cases("dijkstra")[0].label
'icosphere(2), radial noise, source 0'
"""
from __future__ import annotations

import functools

import numpy as np

from .. import meshgen
from ..functions import face_gradient
from ..geodesics.exact import window_distance
from ..geodesics.fast_marching import fmm_update
from ..geodesics.graphs import dijkstra
from ..geodesics.heat import heat_distance
from ._checker import Case, Exercise, allclose, case_lookup

__all__ = ["check_heat_normalize_gradient", "check_fmm_update", "check_window_distance",
           "check_dijkstra", "check_heat_method", "cases", "EXERCISES"]


# ----------------------------------------------------------------------------- meshes

@functools.lru_cache(maxsize=None)
def _closed_meshes(hidden: bool):
    """(label, V, F, sources): closed connected meshes (the heat method's cases)."""
    rng = np.random.default_rng(15)
    Vs, Fs = meshgen.icosphere(2)
    Vt, Ft = meshgen.torus(n_major=16, n_minor=8)
    out = [("icosphere(2), radial noise, source 0",
            Vs * (1 + 0.05 * rng.standard_normal((len(Vs), 1))), Fs, np.array([0])),
           ("torus 16 x 8, source 3", Vt, Ft, np.array([3])),
           ("ellipsoid, two sources", Vs * [1.5, 1.0, 0.7], Fs, np.array([0, 97]))]
    if hidden:
        rng = np.random.default_rng(1515)
        V3, F3 = meshgen.icosphere(3)
        Vb = V3 * (1 + 0.08 * np.sin(4 * V3[:, :1]) * np.cos(3 * V3[:, 1:2]))
        Vk, Fk = meshgen.torus(2.0, 0.6, n_major=20, n_minor=10)
        out += [("icosphere(3), other noise, source 200",
                 V3 * (1 + 0.04 * rng.standard_normal((len(V3), 1))), F3, np.array([200])),
                ("bumpy sphere, three sources", Vb, F3, np.array([5, 300, 600])),
                ("thin torus 20 x 10 scaled by 10, source 0", 10 * Vk, Fk, np.array([0]))]
    return tuple(out)


@functools.lru_cache(maxsize=None)
def _graph_meshes(hidden: bool):
    """(label, V, F, sources): closed, with boundary, two components; hidden: unused vertex, repeated source."""
    rng = np.random.default_rng(150)
    Vs, Fs = meshgen.icosphere(2)
    Vt, Ft = meshgen.torus(n_major=12, n_minor=6)
    Vd, Fd = meshgen.disk(3, 12)
    V1, F1 = meshgen.icosphere(1)
    Vtwo = np.vstack([V1, V1 + [3.0, 0.0, 0.0]])
    Ftwo = np.vstack([F1, F1 + len(V1)])
    centre = int(np.argmin(np.linalg.norm(Vd, axis=1)))
    out = [("icosphere(2), radial noise, source 0",
            Vs * (1 + 0.1 * rng.standard_normal((len(Vs), 1))), Fs, np.array([0])),
           ("torus 12 x 6, two sources", Vt, Ft, np.array([0, 40])),
           ("disk with boundary, source at the centre", Vd, Fd, np.array([centre])),
           ("two spheres, source on the first (the second is unreachable)", Vtwo, Ftwo, np.array([3]))]
    if hidden:
        rng = np.random.default_rng(1500)
        V3, F3 = meshgen.icosphere(3)
        Vj, Fj = meshgen.disk(4, 14)
        Vj = Vj + 0.1 * rng.uniform(-1, 1, Vj.shape) * [1, 1, 0]
        rim = int(np.argmax(np.linalg.norm(Vj, axis=1)))
        out += [("icosphere(3), other noise, three sources",
                 V3 * (1 + 0.1 * rng.standard_normal((len(V3), 1))), F3, np.array([1, 100, 600])),
                ("torus plus an unused vertex", np.vstack([Vt, [[9.0, 9.0, 9.0]]]), Ft, np.array([7])),
                ("jittered disk, source on the boundary", Vj, Fj, np.array([rim])),
                ("two spheres, one source on each, listed twice", Vtwo, Ftwo, np.array([50, 3, 50]))]
    return tuple(out)


# ----------------------------------------------------------------------------- warm-ups

def _ref_normalize(G):
    G = np.asarray(G, dtype=float)
    n = np.linalg.norm(G, axis=1, keepdims=True)
    return -np.divide(G, n, out=np.zeros_like(G), where=n > 0)


def _normalize_cases(hidden):
    rng = np.random.default_rng(150)
    V, F = meshgen.icosphere(2)
    u = np.exp(-3 * np.linalg.norm(V - V[0], axis=1))
    cases = [Case("one vector (3, 4, 0)", (np.array([[3.0, 4.0, 0.0]]),)),
             Case("random vectors", (rng.normal(size=(20, 3)),)),
             Case("with zero rows", (np.vstack([rng.normal(size=(5, 3)), np.zeros((2, 3))]),)),
             Case("gradient of a heat-like field on an icosphere", (face_gradient(V, F, u),))]
    if hidden:
        rng = np.random.default_rng(1501)
        Vt, Ft = meshgen.torus(n_major=10, n_minor=6)
        cases += [Case("tiny and huge vectors", (np.array([[1e-200, 0, 0], [0, 3e150, 4e150], [0, 0, -2.0]]),)),
                  Case("all rows zero", (np.zeros((4, 3)),)),
                  Case("gradient of a field on a torus", (face_gradient(Vt, Ft, np.sin(Vt[:, 0]) + Vt[:, 2]),)),
                  Case("random vectors, other seed", (rng.normal(size=(50, 3)),))]
    return cases


HEAT_NORMALIZE_GRADIENT = Exercise(
    chapter=15, name="heat_normalize_gradient", kind="warm-up", points=1,
    summary=r"``my_heat_normalize_gradient(G) -> X`` (m, 3): step 2 of the heat method (§15.4.4), "
            r":math:`X_f = -G_f / |G_f|` for per-face gradients ``G`` (m, 3), with :math:`X_f = 0` "
            r"where :math:`G_f = 0` (no NaN).",
    reference=_ref_normalize, make_cases=_normalize_cases, compare=allclose(atol=1e-12, rtol=1e-12))


def _triangles(rng, k):
    """k random triangles as edge vectors a = A - C, b = B - C and values TA, TB (a wave can come from AB)."""
    ang = rng.uniform(0.3, 1.4, k)
    base = rng.uniform(0, 2 * np.pi, k)
    la, lb = rng.uniform(0.5, 1.5, k), rng.uniform(0.5, 1.5, k)
    a = la[:, None] * np.stack([np.cos(base), np.sin(base)], 1)
    b = lb[:, None] * np.stack([np.cos(base + ang), np.sin(base + ang)], 1)
    TA = rng.uniform(0, 1, k)
    TB = TA + rng.uniform(-0.8, 0.8, k) * np.linalg.norm(a - b, axis=1)
    return a, b, TA, TB


def _fmm_cases(hidden):
    rng = np.random.default_rng(151)
    cases = [Case("symmetric wave", (np.array([[-1.0, 0.5]]), np.array([[-1.0, -0.5]]),
                                     np.array([0.0]), np.array([0.0])))]
    for label, k in (("12 random triangles", 12), ("40 random triangles", 40)):
        cases.append(Case(label, _triangles(rng, k)))
    cases.append(Case("not upwind (fallback)", (np.array([[1.0, 0.0]]), np.array([[1.0, 0.1]]),
                                                 np.array([0.0]), np.array([5.0]))))
    if hidden:
        rng = np.random.default_rng(1510)
        a, b, TA, TB = _triangles(rng, 60)
        cases += [Case("60 random triangles, other seed", (a, b, TA, TB)),
                  Case("the same triangles scaled by 1000", (1000 * a, 1000 * b, 1000 * TA, 1000 * TB)),
                  Case("obtuse angle at C (wave outside the angle: fallback)",
                       (np.array([[1.0, 0.05]]), np.array([[-1.0, 0.05]]), np.array([0.0]), np.array([1.9]))),
                  Case("3D triangles", (np.column_stack([a, 0.3 * a[:, 0]]), np.column_stack([b, -0.2 * b[:, 1]]),
                                        TA, TB))]
    return cases


FMM_UPDATE = Exercise(
    chapter=15, name="fmm_update", kind="warm-up", points=2,
    summary=r"``my_fmm_update(a, b, TA, TB) -> TC`` (k,): the fast marching update (§15.4.2) of the "
            r"corner ``C`` of triangles with edge vectors ``a = A - C``, ``b = B - C`` (k, d): the larger "
            r"root :math:`T_C` of :math:`|\nabla T| = 1` for the linear :math:`T` with :math:`T(A) = T_A, "
            r"T(B) = T_B`, when it is upwind (:math:`Q(t - T_C\mathbf 1) \le 0` componentwise, "
            r":math:`T_C \ge \max(T_A, T_B)`; never more than the fallback), else the fallback "
            r":math:`\min(T_A + |a|, T_B + |b|)`.",
    reference=fmm_update, make_cases=_fmm_cases, compare=allclose(atol=1e-9, rtol=1e-9))


def _ref_window(x, b0, b1, d0, d1, sigma):
    return window_distance(x, b0, b1, d0, d1, sigma=sigma)


def _random_window(rng, sigma):
    s = np.array([rng.uniform(-1, 3), rng.uniform(0.1, 2)])
    b0, b1 = sorted(rng.uniform(0, 2, 2))
    d0, d1 = np.hypot(b0 - s[0], s[1]), np.hypot(b1 - s[0], s[1])
    return np.linspace(b0, b1, 9), float(b0), float(b1), float(d0), float(d1), sigma


def _window_cases(hidden):
    rng = np.random.default_rng(152)
    cases = [Case("equilateral: source above the midpoint", (np.array([0.0, 0.5, 1.0]), 0.0, 1.0, 1.0, 1.0, 0.0))]
    for i in range(3):
        cases.append(Case(f"random window {i} (sigma={i * 0.7})", _random_window(rng, i * 0.7)))
    if hidden:
        rng = np.random.default_rng(1520)
        for i in range(3):
            cases.append(Case(f"random window, other seed {i}", _random_window(rng, 0.3 + i)))
        cases.append(Case("pseudo-source left of the window, far away",
                          (np.linspace(2.0, 3.0, 5), 2.0, 3.0, float(np.hypot(7.0, 0.5)),
                           float(np.hypot(8.0, 0.5)), 1.25)))
    return cases


WINDOW_DISTANCE = Exercise(
    chapter=15, name="window_distance", kind="warm-up", points=2,
    summary=r"``my_window_distance(x, b0, b1, d0, d1, sigma) -> d`` (k,): the distance inside an MMP "
            r"window (§15.3.3): locate the pseudo-source from the two circles "
            r":math:`(s_x - b_i)^2 + s_y^2 = d_i^2` (:math:`s_y \ge 0`) and return "
            r":math:`\sigma + \sqrt{(x - s_x)^2 + s_y^2}` at the positions ``x`` (k,).",
    reference=_ref_window, make_cases=_window_cases, compare=allclose(atol=1e-10, rtol=1e-10))


# ----------------------------------------------------------------------------- core

def _ref_dijkstra(V, F, sources):
    return dijkstra(V, F, [int(s) for s in sources], graph="edges", method="heap")


def _dijkstra_cases(hidden):
    return [Case(label, (V, F, s)) for label, V, F, s in _graph_meshes(hidden)]


DIJKSTRA = Exercise(
    chapter=15, name="dijkstra", kind="core", points=4,
    summary=r"``my_dijkstra(V, F, sources) -> d`` (n,): the graph distance of §15.2.4 on the **edge "
            r"graph** (nodes = the n vertices, arcs = the mesh edges, arc length = the Euclidean edge "
            r"length :math:`|v_i - v_j|`) from the vertices ``sources`` (s,) int: "
            r":math:`d_v = \min_{s} \delta(s, v)`, 0 at every source, ``inf`` at vertices no source "
            r"reaches (another component, a vertex in no face).  Dijkstra's expansion: settle the node "
            r"with the smallest tentative distance (a heap, :mod:`heapq`), relax its arcs "
            r":math:`d_v \leftarrow \min(d_v, d_u + w_{uv})`.  Compared to 1e-10 (the same sums of "
            r"the same edge lengths; only the order of ties can differ).",
    reference=_ref_dijkstra, make_cases=_dijkstra_cases, compare=allclose(atol=1e-10, rtol=1e-10),
    reimplements=("geomlab.geodesics.graphs.dijkstra", "geomlab.geodesics.graphs.dijkstra_graph",
                  "geomlab.geodesics.graphs.slf_lll", "geomlab.geodesics.graphs.slf_lll_graph",
                  "geomlab.geodesics.graphs.relaxation", "geomlab.geodesics.graphs.graph_relaxation",
                  "geomlab.geodesics.graphs.geodesic_graph"),
    forbids=("scipy.sparse.csgraph",))


def _close_to_scale(tol: float):
    """allclose with ``atol = tol * max |expected|``: an error relative to the size of the distance field."""
    def compare(got, expected):
        e = np.asarray(expected, dtype=float)
        scale = float(np.abs(e[np.isfinite(e)]).max(initial=0.0)) or 1.0
        return allclose(atol=tol * scale, rtol=0.0)(got, expected)
    return compare


def _ref_heat(V, F, sources):
    return heat_distance(V, F, [int(s) for s in sources])


def _heat_cases(hidden):
    return [Case(label, (V, F, s)) for label, V, F, s in _closed_meshes(hidden)]


HEAT_METHOD = Exercise(
    chapter=15, name="heat_method", kind="core", points=5,
    summary=r"``my_heat_method(V, F, sources) -> phi`` (n,): the heat method of §15.4.4 on a closed "
            r"connected mesh, from the vertices ``sources`` (s,) int, with geomlab's conventions so that "
            r"the answer is unique: ``L`` = the cotangent Laplacian (negative semi-definite, "
            r"``geomlab.laplacian.cotan_laplacian``), ``M`` = the barycentric lumped mass "
            r"(``mass_matrix(V, F, kind='barycentric')``), :math:`t = h^2` with :math:`h` the mean "
            r"length of the mesh edges.  (1) solve :math:`(M - tL)u = \delta` with :math:`\delta_v = 1` "
            r"at the sources, 0 elsewhere; (2) per face :math:`X_f = -\nabla u_f/|\nabla u_f|`; "
            r"(3) the integrated divergence :math:`(\nabla\cdot X)_i = -\sum_{f\ni i} A_f\,\nabla B_i|_f "
            r"\cdot X_f` (so that div grad = L), solve :math:`L\phi = \nabla\cdot X` (singular: any "
            r"solution, e.g. pin one vertex) and shift so that :math:`\min_s \phi(s) = 0`.  Compared "
            r"to :math:`10^{-6}\max\phi`: geomlab regularises step 3 with :math:`10^{-10}\lambda M`, "
            r"which moves :math:`\phi` by less than :math:`10^{-8}\max\phi`; a wrong convention "
            r"(t, M, the sign of the divergence) moves it by more than :math:`10^{-3}\max\phi`.",
    reference=_ref_heat, make_cases=_heat_cases, compare=_close_to_scale(1e-6),
    reimplements=("geomlab.geodesics.heat.heat_distance", "geomlab.geodesics.heat.HeatSolver",
                  "geomlab.functions.vertex_divergence", "geomlab.laplacian.divergence"))

EXERCISES = (HEAT_NORMALIZE_GRADIENT, FMM_UPDATE, WINDOW_DISTANCE, DIJKSTRA, HEAT_METHOD)
cases = case_lookup(EXERCISES)
check_heat_normalize_gradient = HEAT_NORMALIZE_GRADIENT.checker()
check_fmm_update = FMM_UPDATE.checker()
check_window_distance = WINDOW_DISTANCE.checker()
check_dijkstra = DIJKSTRA.checker()
check_heat_method = HEAT_METHOD.checker()
