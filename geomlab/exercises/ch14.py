r"""Exercises of chapter 14 (geodesics on surfaces).

Warm-ups: the total angle :math:`\Theta_i` and the vertex classes of §14.6,
Dijkstra on a sparse graph (a preview of §15.2.4), the geodesic curvature of
a circle of latitude (§14.4).

Core: **a straightest geodesic traced across faces** (§14.4, §14.6: one
straight segment per face, straight across every edge once the two faces
are unfolded; Polthier & Schmies 1998), from a point in a face, a tangent
direction and a length, returning the polyline; **the unfolding of a
vertex's 1-ring into the plane** (§14.6: the cut and unfolded 1-ring that
shows cones and saddles, and with rescaled angles the polar map of the
tangent plane used to start a geodesic at a vertex).

Examples
--------
>>> from geomlab.geodesics.polyhedral import total_angle
>>> r = check_total_angle(total_angle)
>>> r.passed, r.points
(True, 1.0)
>>> from geomlab.geodesics.polyhedral import unfold_one_ring
>>> r = check_unfold_one_ring(lambda V, F, v, rescale: unfold_one_ring(V, F, v, rescale=rescale))
>>> r.passed, r.points, r.forbidden_calls[0]
(False, 0.0, 'geomlab.geodesics.polyhedral.unfold_one_ring')
>>> cases("straightest_geodesic")[0].label
'flat disk, runs into the boundary'
"""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from .. import meshgen
from ..geodesics.graphs import dijkstra_graph, geodesic_graph
from ..geodesics.polyhedral import total_angle, unfold_one_ring, vertex_classes
from ..geodesics.tracing import trace
from ..meshpoint import MeshPoint
from ._checker import Case, Exercise, allclose, case_lookup, exact

__all__ = ["check_total_angle", "check_vertex_class", "check_dijkstra", "check_latitude_geodesic_curvature",
           "check_straightest_geodesic", "check_unfold_one_ring", "cases", "EXERCISES"]


def _fan(z):
    """A fan of len(z) triangles around vertex 0 at the origin, ring heights z: a cone or a saddle."""
    t = 2 * np.pi * np.arange(len(z)) / len(z)
    V = np.vstack([[0.0, 0.0, 0.0], np.c_[np.cos(t), np.sin(t), z]])
    return V, np.array([[0, 1 + i, 1 + (i + 1) % len(z)] for i in range(len(z))])


def _meshes(hidden=False):
    out = {"icosahedron": meshgen.icosphere(0), "bumpy sphere": meshgen.bumpy_sphere(2),
           "torus": meshgen.torus(n_major=12, n_minor=8), "disk (with boundary)": meshgen.disk(3, 12)}
    if hidden:
        rng = np.random.default_rng(1401)
        Vt, Ft = meshgen.torus(n_major=20, n_minor=10)
        Vd, Fd = meshgen.disk(2, 7)
        out.update({"bumpy sphere, larger bumps": meshgen.bumpy_sphere(3, amplitude=0.25),
                    "torus plus an unused vertex": (np.vstack([Vt, [[3.0, 3.0, 3.0]]]), Ft),
                    "jittered disk": (Vd + 0.05 * rng.standard_normal(Vd.shape), Fd),
                    "saddle fan": _fan(0.6 * (-1.0) ** np.arange(6))})
    return out


# ----------------------------------------------------------------------------- warm-ups

TOTAL_ANGLE = Exercise(
    chapter=14, name="total_angle", kind="warm-up", points=1,
    summary=r"``my_total_angle(V, F) -> (n,)``: the total angle :math:`\Theta_i = \sum_{ijk} \theta^i_{jk}` "
            r"at every vertex (§14.6), 0 for a vertex in no face.",
    reference=total_angle, make_cases=lambda hidden: [Case(k, m) for k, m in _meshes(hidden).items()])


def _classes(V, F, tol):
    return vertex_classes(V, F, tol=tol)


def _exact_ints(got, expected):
    g = np.asarray(got)
    if g.shape != expected.shape:
        return f"returned shape {g.shape}, expected {expected.shape}"
    bad = np.flatnonzero(g != expected)
    if bad.size:
        return f"vertex {bad[0]} got class {g[bad[0]]!r}, expected {int(expected[bad[0]])}"
    return None


def _class_cases(hidden):
    g = np.linspace(0, 1, 5)
    X, Y = np.meshgrid(g, g)
    Vg = np.c_[X.ravel(), Y.ravel(), 0 * X.ravel()]
    a = (np.arange(4)[:, None] * 5 + np.arange(4)).ravel()
    Fg = np.r_[np.c_[a, a + 1, a + 6], np.c_[a, a + 6, a + 5]]
    out = [Case(k, m + (1e-8,)) for k, m in _meshes().items()] + [Case("flat grid", (Vg, Fg, 1e-8))]
    if hidden:
        out += [Case(k, m + (1e-8,)) for k, m in _meshes(True).items()
                if k not in _meshes() and "unused" not in k]           # an unused vertex has no class
        out.append(Case("cone fan, tolerance 0.1", _fan(-0.6 * np.ones(7)) + (0.1,)))
    return out


VERTEX_CLASS = Exercise(
    chapter=14, name="vertex_class", kind="warm-up", points=2,
    summary=r"``my_vertex_class(V, F, tol) -> (n,)`` int: 1 elliptic (:math:`\Theta_i < 2\pi - tol`), "
            r"0 Euclidean, -1 hyperbolic (:math:`\Theta_i > 2\pi + tol`), 2 for a boundary vertex "
            r"(on an edge with one face) whatever its angle (§14.6).",
    reference=_classes, make_cases=_class_cases, compare=_exact_ints)


def _graphs(hidden=False):
    rng = np.random.default_rng(0)
    out = {}
    V, F = meshgen.icosphere(1)
    out["icosphere edge graph"] = (geodesic_graph(V, F).graph, 0)
    V, F = meshgen.disk(3, 10)
    out["disk Steiner graph"] = (geodesic_graph(V, F, "steiner", steiner_points=2).graph, 0)
    A = sp.random(30, 30, density=0.1, random_state=rng, format="csr")
    A.data = rng.uniform(0.1, 2.0, A.nnz)
    out["random directed graph (unreachable nodes)"] = (A, 0)
    if hidden:
        rng = np.random.default_rng(1403)
        V, F = meshgen.bumpy_sphere(2)
        out["bumpy sphere edge graph, source 17"] = (geodesic_graph(V, F).graph, 17)
        B = sp.random(60, 60, density=0.06, random_state=rng, format="csr")
        B.data = rng.uniform(0.01, 5.0, B.nnz)
        out["random directed graph 60 nodes, source 7"] = (B, 7)
    return out


DIJKSTRA = Exercise(
    chapter=14, name="dijkstra", kind="warm-up", points=2,
    summary=r"``my_dijkstra(G, source) -> (N,)``: distances from ``source`` by Dijkstra's algorithm on a "
            r"scipy.sparse CSR graph, ``G[u, v]`` the length of the arc u → v, inf where unreachable "
            r"(preview of §15.2.4).",
    reference=lambda G, source: dijkstra_graph(G, source),
    make_cases=lambda hidden: [Case(k, g) for k, g in _graphs(hidden).items()])


def _kappa_g_latitude(theta, R):
    return np.cos(theta) / (np.sin(theta) * R)


def _latitude_cases(hidden):
    pairs = [(np.pi / 2, 1.0), (0.3, 1.0), (1.0, 2.0), (2.5, 0.5)]
    if hidden:
        pairs += [(0.1, 3.0), (np.pi / 3, 1.5), (2.0, 0.25)]
    return [Case(f"theta={t:.2f}, R={R}", (t, R)) for t, R in pairs]


LATITUDE_GEODESIC_CURVATURE = Exercise(
    chapter=14, name="latitude_geodesic_curvature", kind="warm-up", points=1,
    summary=r"``my_latitude_geodesic_curvature(theta, R) -> float``: :math:`\kappa_g` of the circle at polar "
            r"angle ``theta`` on a sphere of radius ``R`` (§14.4), positive on the northern hemisphere.",
    reference=_kappa_g_latitude, make_cases=_latitude_cases)


# ----------------------------------------------------------------------------- core: straightest geodesic

#: the traced cases keep every edge crossing at least this far (edge parameter) from a vertex
VERTEX_MARGIN = 1e-3


def _trace_reference(V, F, face, bary, direction, length):
    return trace(V, F, MeshPoint(int(face), tuple(bary)), direction, length).positions


def _in_plane(V, F, f, angle, scale):
    """The vector of length ``scale`` at ``angle`` from edge F[f,0]->F[f,1] in the plane of face f."""
    P = V[F[f]]
    e1 = (P[1] - P[0]) / np.linalg.norm(P[1] - P[0])
    n = np.cross(P[1] - P[0], P[2] - P[0])
    e2 = np.cross(n / np.linalg.norm(n), e1)
    return scale * (np.cos(angle) * e1 + np.sin(angle) * e2)


def _geodesic_case(label, V, F, rng, length, *, want_stop=None):
    """A seeded start (face, bary, direction) whose path stays VERTEX_MARGIN away from every vertex."""
    for _ in range(200):
        f = int(rng.integers(len(F)))
        b = rng.dirichlet([4.0, 4.0, 4.0])
        d = _in_plane(V, F, f, rng.uniform(0, 2 * np.pi), rng.uniform(0.3, 3.0))
        path = trace(V, F, MeshPoint(f, tuple(b)), d, length)
        inner = [min(x for x in p.bary if x > 0) for p in path.points[1:-1]]
        last = np.asarray(path.points[-1].bary)
        end_ok = (last[last > 0].min() >= VERTEX_MARGIN) if path.stop == "boundary" else (last.min() >= 1e-6)
        if (not path.vertices and path.stop in ("length", "boundary") and all(s >= VERTEX_MARGIN for s in inner)
                and end_ok and (want_stop is None or path.stop == want_stop) and len(path.points) > 3):
            return Case(label, (V, F, f, b, d, float(length)))
    raise RuntimeError(f"no start found for the case {label!r}")          # pragma: no cover - seeded


def _straightest_cases(hidden):
    rng = np.random.default_rng(1404)
    Vd, Fd = meshgen.disk(4, 12)
    out = [_geodesic_case("flat disk, runs into the boundary", Vd, Fd, rng, 5.0, want_stop="boundary"),
           _geodesic_case("icosphere(2), length 2.5", *meshgen.icosphere(2), rng, 2.5),
           _geodesic_case("bumpy sphere (cone and saddle vertices), length 2", *meshgen.bumpy_sphere(2), rng, 2.0),
           _geodesic_case("torus, length 3", *meshgen.torus(n_major=16, n_minor=8), rng, 3.0)]
    if hidden:
        rng = np.random.default_rng(91404)
        out += [_geodesic_case("hemisphere, up to the boundary", *meshgen.hemisphere(16, 6), rng, 6.0,
                               want_stop="boundary"),
                _geodesic_case("cube (flat faces, sharp edges), length 4", *meshgen.cube(2), rng, 4.0),
                _geodesic_case("icosphere(3), once around (length 2 pi)", *meshgen.icosphere(3), rng, 2 * np.pi),
                _geodesic_case("bumpy sphere, larger bumps, length 3",
                               *meshgen.bumpy_sphere(3, amplitude=0.25), rng, 3.0),
                _geodesic_case("flat disk, short path inside", Vd, Fd, rng, 0.6, want_stop="length")]
    return out


def _compare_polyline(got, expected, atol=1e-7):
    try:
        X = np.asarray(got, dtype=float)
    except (TypeError, ValueError):
        return f"returned {type(got).__name__}; expected a (k, 3) array of polyline points"
    if X.ndim != 2 or X.shape[1] != 3:
        return f"returned shape {X.shape}; expected (k, 3) points (start, every edge crossing, end)"
    E = np.asarray(expected)
    n = min(len(X), len(E))
    off = np.linalg.norm(X[:n] - E[:n], axis=1)
    bad = np.flatnonzero(~(off <= atol))
    if bad.size:
        i = int(bad[0])
        what = "the start point" if i == 0 else ("the end point" if i == len(E) - 1 else f"edge crossing {i}")
        return (f"point {i} ({what}) is {off[i]:.3g} away from the reference: got {X[i].round(6).tolist()}, "
                f"expected {E[i].round(6).tolist()} (the first {i} points agree)")
    if len(X) != len(E):
        return (f"has {len(X)} points, expected {len(E)}: the first {n} agree, then the reference "
                + ("has more (stopped too early, or a crossing / the end point is missing)" if len(X) < len(E)
                   else "stops (the length is used up, or the geodesic left the mesh through a boundary edge)"))
    return None


STRAIGHTEST_GEODESIC = Exercise(
    chapter=14, name="straightest_geodesic", kind="core", points=5,
    summary=r"``my_straightest_geodesic(V, F, face, bary, direction, length) -> X`` (k, 3): trace the "
            r"straightest geodesic (§14.4, §14.6) from the point ``bary @ V[F[face]]`` (``bary`` (3,) "
            r"barycentric, strictly inside the face) in ``direction`` (3,), a vector in the plane of the face "
            r"(not necessarily unit), for arc length ``length``: a straight segment in each face, and across an "
            r"edge the direction keeps its angle with the edge once the next face is unfolded (rotated about "
            r"the edge) into the plane of the current one.  ``X[0]`` is the start, then one point per edge "
            r"crossing in order, then the end point; if the geodesic reaches a boundary edge first, the "
            r"crossing of that edge is the last point.  The cases never pass within a relative edge parameter "
            r"of 1e-3 of a vertex (no vertex rule is needed).  Points compared within 1e-7.",
    reference=_trace_reference, make_cases=_straightest_cases, compare=_compare_polyline,
    reimplements=("geomlab.geodesics.tracing.trace", "geomlab.geodesics.tracing.Tracer",
                  "geomlab.geodesics.tracing.exponential_map", "geomlab.geodesics.strip.unfold_strip",
                  "geomlab.geodesics.strip.StripGeodesics"))


# ----------------------------------------------------------------------------- core: unfolding a 1-ring

def _unfold_reference(V, F, v, rescale):
    return unfold_one_ring(V, F, v, rescale=rescale)


def _compare_ring(got, expected):
    try:
        ring, P = got
    except (TypeError, ValueError):
        return f"returned {type(got).__name__}; expected a tuple (ring, P)"
    problem = exact()(ring, expected[0])
    if problem is not None:
        hint = ""
        if np.shape(ring) != np.shape(expected[0]):
            hint = (" (k faces give k + 1 ring entries: an interior vertex repeats its first neighbour at the end, "
                    "a boundary vertex runs from one boundary neighbour to the other)")
        return f"ring {problem}{hint}"
    problem = allclose(atol=1e-9)(P, expected[1])
    return None if problem is None else f"P {problem}"


def _unfold_cases(hidden):
    Vb, Fb = meshgen.bumpy_sphere(2)
    cls = vertex_classes(Vb, Fb, tol=1e-6)
    saddle, cone = int(np.flatnonzero(cls == -1)[0]), int(np.flatnonzero(cls == 1)[3])
    Vd, Fd = meshgen.disk(3, 12)
    out = [Case("icosahedron, vertex 0 (a cone, total angle 5 pi / 3)", (*meshgen.icosphere(0), 0, False)),
           Case(f"bumpy sphere, saddle vertex {saddle}", (Vb, Fb, saddle, False)),
           Case("flat disk, boundary vertex 30", (Vd, Fd, 30, False)),
           Case(f"bumpy sphere, elliptic vertex {cone}, rescaled (polar map)", (Vb, Fb, cone, True))]
    if hidden:
        Vt, Ft = meshgen.torus(n_major=16, n_minor=8)
        inner = int(np.argmin(np.linalg.norm(Vt[:, :2], axis=1)))
        Vh, Fh = meshgen.hemisphere(16, 6)
        hb = int(np.flatnonzero(np.abs(Vh[:, 2]) < 1e-12)[5])
        V2, F2 = meshgen.icosphere(2)
        out += [Case(f"torus, inner-equator saddle vertex {inner}, rescaled", (Vt, Ft, inner, True)),
                Case("flat disk, boundary vertex 33, rescaled (angles times pi / Theta)", (Vd, Fd, 33, True)),
                Case("saddle fan of six triangles, apex", (*_fan(0.6 * (-1.0) ** np.arange(6)), 0, False)),
                Case("icosphere(2), vertex 100", (V2, F2, 100, False)),
                Case(f"hemisphere, boundary vertex {hb} on the equator", (Vh, Fh, hb, False))]
    return out


UNFOLD_ONE_RING = Exercise(
    chapter=14, name="unfold_one_ring", kind="core", points=3,
    summary=r"``my_unfold_one_ring(V, F, v, rescale) -> (ring, P)``: lay the 1-ring of vertex ``v`` out in "
            r"the plane (§14.6), cut along its first edge.  Walk the fan of faces around ``v`` (consistently "
            r"oriented mesh): every face ``(v, a, b)`` in its cyclic order contributes the wedge from ``a`` to ``b``, "
            r"and the next face is the one whose wedge starts at ``b``.  Start, for an interior vertex, at the "
            r"face of lowest index containing ``v`` (``ring[0]`` is the vertex that follows ``v`` in it) and go once "
            r"around, ending with ``ring[0]`` again; for a boundary vertex start at the boundary edge ``(v, a)`` "
            r"whose face has ``a`` following ``v``, and end at the other boundary neighbour.  ``ring`` (k + 1,) int "
            r"for k faces; ``P`` (k + 1, 2) with ``P[j] = |v r_j| (cos phi_j, sin phi_j)``, :math:`\varphi_0 = 0` "
            r"and :math:`\varphi_j` the sum of the first j corner angles at ``v``; with ``rescale`` the angles are "
            r"multiplied by :math:`2\pi/\Theta_v` (interior) or :math:`\pi/\Theta_v` (boundary).  ``ring`` compared "
            r"exactly, ``P`` within 1e-9.",
    reference=_unfold_reference, make_cases=_unfold_cases, compare=_compare_ring,
    reimplements=("geomlab.geodesics.polyhedral.unfold_one_ring", "geomlab.geodesics.polyhedral.MeshTopology.fan",
                  "geomlab.halfedge.HalfEdgeMesh.one_ring", "geomlab.halfedge.HalfEdgeMesh.outgoing"))

EXERCISES = (TOTAL_ANGLE, VERTEX_CLASS, DIJKSTRA, LATITUDE_GEODESIC_CURVATURE, STRAIGHTEST_GEODESIC,
             UNFOLD_ONE_RING)
cases = case_lookup(EXERCISES)
check_total_angle = TOTAL_ANGLE.checker()
check_vertex_class = VERTEX_CLASS.checker()
check_dijkstra = DIJKSTRA.checker()
check_latitude_geodesic_curvature = LATITUDE_GEODESIC_CURVATURE.checker()
check_straightest_geodesic = STRAIGHTEST_GEODESIC.checker()
check_unfold_one_ring = UNFOLD_ONE_RING.checker()
