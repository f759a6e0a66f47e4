"""Exercise checkers for chapter 14 (geodesics on surfaces).

Each ``check_…`` runs the student's function on several inputs and compares
with geomlab's reference; it returns a :class:`~geomlab.exercises.CheckResult`
(prints PASS / TODO / FAIL) and never raises for a wrong student function.

Examples
--------
>>> from geomlab.geodesics.polyhedral import total_angle
>>> bool(check_total_angle(total_angle))
True
"""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from .. import meshgen
from ..geodesics.graphs import dijkstra_graph, geodesic_graph
from ..geodesics.polyhedral import total_angle, vertex_classes
from ._checker import Case, check_function

__all__ = ["check_total_angle", "check_vertex_class", "check_dijkstra", "check_latitude_geodesic_curvature"]


def _meshes():
    return {"icosahedron": meshgen.icosphere(0), "bumpy sphere": meshgen.bumpy_sphere(2),
            "torus": meshgen.torus(n_major=12, n_minor=8), "disk (with boundary)": meshgen.disk(3, 12)}


def check_total_angle(student):
    r"""Check ``student(V, F) -> (n,)`` total angle :math:`\Theta_i = \sum \theta^i_{jk}` (§14.6)."""
    cases = [Case(k, m) for k, m in _meshes().items()]
    return check_function(student, total_angle, cases, name="total_angle")


def _classes(V, F, tol):
    return vertex_classes(V, F, tol=tol)


def check_vertex_class(student):
    """Check ``student(V, F, tol) -> (n,)`` codes 1 elliptic, 0 Euclidean, -1 hyperbolic, 2 boundary (§14.6)."""
    g = np.linspace(0, 1, 5)
    X, Y = np.meshgrid(g, g)
    Vg = np.c_[X.ravel(), Y.ravel(), 0 * X.ravel()]
    a = (np.arange(4)[:, None] * 5 + np.arange(4)).ravel()
    Fg = np.r_[np.c_[a, a + 1, a + 6], np.c_[a, a + 6, a + 5]]
    cases = [Case(k, m + (1e-8,)) for k, m in _meshes().items()] + [Case("flat grid", (Vg, Fg, 1e-8))]
    return check_function(student, _classes, cases, name="vertex_class", compare=_exact_ints)


def _exact_ints(got, expected):
    g = np.asarray(got)
    if g.shape != expected.shape:
        return f"returned shape {g.shape}, expected {expected.shape}"
    bad = np.flatnonzero(g != expected)
    if bad.size:
        return f"vertex {bad[0]} got class {g[bad[0]]!r}, expected {int(expected[bad[0]])}"
    return None


def _graphs():
    rng = np.random.default_rng(0)
    out = {}
    V, F = meshgen.icosphere(1)
    out["icosphere edge graph"] = geodesic_graph(V, F).graph
    V, F = meshgen.disk(3, 10)
    out["disk Steiner graph"] = geodesic_graph(V, F, "steiner", steiner_points=2).graph
    A = sp.random(30, 30, density=0.1, random_state=rng, format="csr")
    A.data = rng.uniform(0.1, 2.0, A.nnz)
    out["random directed graph (unreachable nodes)"] = A
    return out


def _dijkstra_ref(G, source):
    return dijkstra_graph(G, source)


def check_dijkstra(student):
    """Check ``student(G, source) -> (N,)`` distances of Dijkstra on a CSR graph (inf if unreachable) (§15.2.4)."""
    cases = [Case(k, (G, 0)) for k, G in _graphs().items()]
    return check_function(student, _dijkstra_ref, cases, name="dijkstra")


def _kappa_g_latitude(theta, R):
    return np.cos(theta) / (np.sin(theta) * R)


def check_latitude_geodesic_curvature(student):
    r"""Check ``student(theta, R) -> float``: :math:`\kappa_g` of the circle at polar angle ``theta`` on a sphere of radius ``R`` (§14.4)."""
    cases = [Case(f"theta={t:.2f}, R={R}", (t, R)) for t, R in [(np.pi / 2, 1.0), (0.3, 1.0), (1.0, 2.0), (2.5, 0.5)]]
    return check_function(student, _kappa_g_latitude, cases, name="latitude_geodesic_curvature")
