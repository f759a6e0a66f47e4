"""Exercises of chapter 16 (vector graphics on surfaces), notebook 16.

Warm-ups: the position of a point given by mesh coordinates, the point where
three linear distance fields agree, the area of a spherical triangle, one
midpoint de Casteljau split in the plane.
Core: the geodesic de Casteljau subdivision of §16.3 (the recursion; a
geodesic-midpoint function is given) and the geodesic circle of §16.2.2 as
the level set of a distance field (marching triangles).

Examples
--------
>>> from geomlab.splines import split_bezier
>>> r = check_midpoint_split(lambda P: split_bezier(P, 0.5))
>>> r.passed, r.points
(True, 2.0)
>>> cases("geodesic_circle")[0].label
'unit icosphere(2), centre vertex 0, r = 1.1'
"""
from __future__ import annotations

import functools

import numpy as np

from .. import meshgen
from ..geodesics.exact import exact_distance
from ..splines import split_bezier
from ..vector_graphics import SurfaceCanvas, distance_isolines, locate_points
from ._checker import Case, Exercise, allclose, case_lookup

__all__ = ["check_mesh_point_position", "check_agreement_point", "check_spherical_excess",
           "check_midpoint_split", "check_geodesic_de_casteljau", "check_geodesic_circle",
           "GeodesicMidpoint", "cases", "EXERCISES"]


# ----------------------------------------------------------------------------- warm-ups

def _position_ref(V, F, t, a, b):
    return np.array([a, b, 1.0 - a - b]) @ V[F[t]]


def _position_cases(hidden):
    rng = np.random.default_rng(16)
    meshes = [("icosphere", meshgen.icosphere(1)), ("torus", meshgen.torus(n_major=10, n_minor=6))]
    cases = []
    for label, (V, F) in meshes:
        for _ in range(3):
            b = rng.dirichlet([1, 1, 1])
            cases.append(Case(f"{label}, random point", (V, F, int(rng.integers(len(F))), float(b[0]), float(b[1]))))
        cases.append(Case(f"{label}, third corner (a = b = 0)", (V, F, 0, 0.0, 0.0)))
    if hidden:
        rng = np.random.default_rng(1616)
        V, F = meshgen.disk(3, 10)
        for _ in range(3):
            b = rng.dirichlet([0.5, 0.5, 0.5])
            cases.append(Case("disk, random point", (V, F, int(rng.integers(len(F))), float(b[0]), float(b[1]))))
        cases.append(Case("disk, last face, first corner (a = 1)", (V, F, len(F) - 1, 1.0, 0.0)))
    return cases


MESH_POINT_POSITION = Exercise(
    chapter=16, name="mesh_point_position", kind="warm-up", points=1,
    summary=r"``my_mesh_point_position(V, F, t, a, b) -> p`` (3,): the point with mesh coordinates "
            r":math:`(t, a, b)` (§16.1.2), :math:`p = a\,v_0 + b\,v_1 + (1 - a - b)\,v_2` with "
            r":math:`(v_0, v_1, v_2) = F[t]`.",
    reference=_position_ref, make_cases=_position_cases, compare=allclose(atol=1e-12))


def _agree_ref(D):
    D = np.asarray(D, dtype=float)
    A = np.vstack([D[0] - D[1], D[1] - D[2], np.ones(3)])
    return np.linalg.solve(A, [0.0, 0.0, 1.0])


def _agree_cases(hidden):
    rng = np.random.default_rng(3)
    cases = []
    n = 7 if hidden else 4
    for k in range(n):
        if k == 4:
            rng = np.random.default_rng(303)
        b = rng.dirichlet([2, 2, 2])
        G = rng.normal(size=(3, 3))
        D = G - (G @ b)[:, None] + 1.0 + k           # all three fields equal 1 + k at b
        cases.append(Case(f"random fields {k}", (D,)))
    return cases


AGREEMENT_POINT = Exercise(
    chapter=16, name="agreement_point", kind="warm-up", points=1,
    summary=r"``my_agreement_point(D) -> b`` (3,): barycentric coordinates where three linear fields "
            r"agree (§16.2.2).  ``D[i, c]`` is the distance from :math:`p_i` at corner :math:`c` of a "
            r"face; inside the face :math:`d_i(b) = \sum_c D_{ic} b_c`.  The centre of the circle "
            r"through :math:`p_1, p_2, p_3` satisfies :math:`d_1 = d_2 = d_3` and "
            r":math:`b_0 + b_1 + b_2 = 1`: a 3x3 linear system.",
    reference=_agree_ref, make_cases=_agree_cases, compare=allclose(atol=1e-9))


def _excess_ref(a, b, c):
    a, b, c = (np.asarray(x, float) / np.linalg.norm(x) for x in (a, b, c))
    return 2.0 * np.arctan2(abs(a @ np.cross(b, c)), 1.0 + a @ b + b @ c + c @ a)


def _excess_cases(hidden):
    rng = np.random.default_rng(5)
    cases = [Case("octant", ([1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]))]
    for k in range(3):
        X = rng.normal(size=(3, 3))
        cases.append(Case(f"random triangle {k}", tuple(X / np.linalg.norm(X, axis=1, keepdims=True))))
    cases.append(Case("small triangle", ([1.0, 0, 0], [1.0, 0.01, 0], [1.0, 0, 0.01])))
    if hidden:
        rng = np.random.default_rng(505)
        for k in range(2):
            X = rng.normal(size=(3, 3))
            cases.append(Case(f"random triangle, other seed {k}", tuple(X / np.linalg.norm(X, axis=1, keepdims=True))))
        cases.append(Case("clockwise octant", ([1.0, 0, 0], [0, 0, 1.0], [0, 1.0, 0])))
        cases.append(Case("a large triangle (more than a hemisphere's quarter)",
                          ([1.0, 0, 0], [-0.5, 0.866, 0.1], [-0.5, -0.866, 0.1])))
    return cases


SPHERICAL_EXCESS = Exercise(
    chapter=16, name="spherical_excess", kind="warm-up", points=1,
    summary=r"``my_spherical_excess(a, b, c) -> float``: the area of the geodesic triangle on the unit "
            r"sphere (§16.2.3).  By Gauss–Bonnet with :math:`K = 1` the area is the angle excess "
            r":math:`\alpha + \beta + \gamma - \pi`; in closed form (Van Oosterom & Strackee 1983) "
            r":math:`\tan(E/2) = |a\cdot(b\times c)| / (1 + a\cdot b + b\cdot c + c\cdot a)`.",
    reference=_excess_ref, make_cases=_excess_cases, compare=allclose(atol=1e-10))


def _split_ref(P):
    L, R = split_bezier(P, 0.5)
    return np.stack([L, R])


def _split_cases(hidden):
    rng = np.random.default_rng(7)
    cases = [Case("quadratic", (np.array([[0.0, 0], [1, 2], [2, 0]]),)),
             Case("cubic, 2D", (rng.random((4, 2)),)),
             Case("quartic, 3D", (rng.random((5, 3)),))]
    if hidden:
        rng = np.random.default_rng(707)
        cases += [Case("a line segment (degree 1)", (np.array([[0.0, 0.0], [2.0, 1.0]]),)),
                  Case("degree 6, 3D", (rng.normal(size=(7, 3)),)),
                  Case("cubic, 2D, other seed", (rng.random((4, 2)),))]
    return cases


def _stacked(student):
    """Call ``student(P) -> (left, right)`` and stack the two polygons into one (2, n + 1, d) array."""
    @functools.wraps(student)
    def call(P):
        out = student(P)
        if out is None:
            return None
        L, R = out
        return np.stack([np.asarray(L, float), np.asarray(R, float)])
    return call


MIDPOINT_SPLIT = Exercise(
    chapter=16, name="midpoint_split", kind="warm-up", points=2,
    summary=r"``my_midpoint_split(P) -> (left, right)``, each (n + 1, d): de Casteljau at t = 1/2 using "
            r"midpoints only (§16.3), ``left = (b_0^0, b_0^1, ..., b_0^n)``, "
            r"``right = (b_0^n, b_1^{n-1}, ..., b_n^0)`` with :math:`b_i^r = (b_i^{r-1} + b_{i+1}^{r-1})/2`: "
            r"the step that geodesic subdivision repeats with geodesic midpoints.",
    reference=_split_ref, make_cases=_split_cases, compare=allclose(atol=1e-12), prepare=_stacked)


# ----------------------------------------------------------------------------- core: geodesic de Casteljau

class GeodesicMidpoint:
    """``midpoint(p, q) -> MeshPoint``: the geodesic midpoint of two mesh points on one mesh (given, §16.2.1).

    The point at half the length of the shortest geodesic from ``p`` to
    ``q`` (:meth:`geomlab.vector_graphics.SurfaceCanvas.midpoint`: Dijkstra on
    a Steiner graph, straightened by strip unfolding).  ``p`` and ``q`` are
    :class:`~geomlab.meshpoint.MeshPoint` objects or vertex indices.

    Attributes
    ----------
    canvas : geomlab.vector_graphics.SurfaceCanvas
        The canvas of the mesh (``canvas.segment(p, q)`` is the whole geodesic).
    label : str

    Examples
    --------
    >>> from geomlab.meshgen import icosphere
    >>> mid = GeodesicMidpoint(*icosphere(1), label="icosphere(1)")
    >>> m = mid(0, 5)
    >>> bool(abs(mid.canvas.segment(0, m).length - mid.canvas.segment(m, 5).length) < 1e-9)
    True
    """

    def __init__(self, V, F, *, label: str = "a mesh"):
        self.canvas = SurfaceCanvas(V, F)
        self.label = label

    def __call__(self, p, q):
        return self.canvas.midpoint(p, q)

    def position(self, p) -> np.ndarray:
        """3D position (3,) of a MeshPoint or vertex index."""
        return self.canvas.position(p)

    def __deepcopy__(self, memo):           # shared by the check's calls (it holds no per-call state)
        return self

    def __repr__(self) -> str:
        return f"<geodesic midpoint on {self.label}>"


@functools.lru_cache(maxsize=None)
def _midpoint_on(name: str) -> GeodesicMidpoint:
    """The midpoint function of one of the check's meshes (built once per session)."""
    if name == "flat disk":
        V, F = meshgen.disk(4, 16)
    elif name == "unit icosphere(2)":
        V, F = meshgen.icosphere(2)
    elif name == "torus":
        V, F = meshgen.torus(1.0, 0.45, n_major=20, n_minor=10)
    elif name == "bumpy sphere":
        V, F = meshgen.icosphere(2)
        V = V * (1 + 0.1 * np.sin(3 * V[:, :1]) * np.cos(2 * V[:, 2:]))
    else:
        raise ValueError(f"name: unknown mesh {name!r}")
    return GeodesicMidpoint(V, F, label=name)


def _control_points(mid: GeodesicMidpoint, X) -> list:
    c = mid.canvas
    return locate_points(c.V, c.F, np.asarray(X, float))


def _casteljau_cases(hidden):
    specs = [("flat disk", "cubic", [[-0.7, -0.3, 0], [-0.3, 0.6, 0], [0.4, 0.7, 0], [0.6, -0.4, 0]], 2),
             ("unit icosphere(2)", "quadratic", [[1, 0, 0.2], [0.5, 0.8, 0.5], [-0.3, 0.9, -0.1]], 2),
             ("unit icosphere(2)", "cubic", [[1, -0.3, 0.2], [0.6, 0.5, 0.9], [-0.2, 1, 0.5], [-0.6, 0.6, -0.5]], 3)]
    if hidden:
        specs += [("flat disk", "quadratic", [[-0.6, 0.5, 0], [0.0, -0.6, 0], [0.7, 0.4, 0]], 3),
                  ("torus", "cubic", [[1.4, 0, 0.1], [1.0, 1.0, 0.4], [-0.3, 1.4, 0.2], [-1.2, 0.6, -0.2]], 2),
                  ("bumpy sphere", "quartic", [[1, 0, 0], [0.7, 0.7, 0.3], [0, 1, 0.6], [-0.6, 0.6, 0.6],
                                               [-0.9, 0, 0.2]], 2),
                  ("unit icosphere(2)", "cubic", [[0, 0, 1], [0.9, 0, 0.6], [0.6, 0.8, -0.1], [-0.2, 0.9, -0.5]], 1)]
    out = []
    for name, degree, X, depth in specs:
        mid = _midpoint_on(name)
        out.append(Case(f"{name}, {degree}, depth {depth}", (_control_points(mid, X), depth, mid)))
    return out


def _casteljau_ref(control_points, depth, midpoint):
    """``SurfaceCanvas.bezier`` to full depth (no straightness test)."""
    B = midpoint.canvas.bezier(list(control_points), depth=depth, tol=0.0)
    if len(B.positions) != 2 ** depth + 1:     # the subdivision stopped early: a bad case, not a student error
        raise RuntimeError(f"reference: {len(B.positions)} points, expected {2 ** depth + 1}")
    return B.positions


def _as_positions(student):
    """Call the student's function and turn the returned MeshPoints into 3D positions (k, 3)."""
    @functools.wraps(student)
    def call(control_points, depth, midpoint):
        out = student(control_points, depth, midpoint)
        if out is None:
            return None
        if isinstance(out, np.ndarray) and out.dtype != object:
            return out
        return np.array([midpoint.position(p) for p in out])
    return call


GEODESIC_DE_CASTELJAU = Exercise(
    chapter=16, name="geodesic_de_casteljau", kind="core", points=4,
    summary=r"``my_geodesic_de_casteljau(control_points, depth, midpoint) -> points``, a list of "
            r":math:`2^{depth} + 1` MeshPoints: the Bézier curve of §16.3 on a surface by recursive "
            r"midpoint subdivision.  ``control_points`` are n + 1 MeshPoints; ``midpoint(p, q)`` (given, "
            r"you may call it) returns the geodesic midpoint.  One step builds "
            r":math:`b_i^r = \mathrm{midpoint}(b_i^{r-1}, b_{i+1}^{r-1})`, r = 1..n, and splits the "
            r"polygon into ``left = (b_0^0, b_0^1, ..., b_0^n)`` and ``right = (b_0^n, b_1^{n-1}, ..., "
            r"b_n^0)``; recurse on both to the full ``depth`` (no straightness test) and return the end "
            r"points of the :math:`2^{depth}` leaf polygons in order, i.e. the curve at "
            r":math:`t = k/2^{depth}` (``depth = 0``: the two end control points).  Positions compared "
            r"to 1e-9 (the same midpoints, computed by the same code).",
    reference=_casteljau_ref, make_cases=_casteljau_cases, compare=allclose(atol=1e-9, rtol=0.0),
    prepare=_as_positions,
    reimplements=("geomlab.vector_graphics.geodesic_bezier", "geomlab.vector_graphics.SurfaceCanvas.bezier",
                  "geomlab.vector_graphics.bezier.bezier"))


# ----------------------------------------------------------------------------- core: geodesic circle

@functools.lru_cache(maxsize=None)
def _field(name: str):
    """(V, F, d): a mesh and an exact geodesic distance field on it."""
    rng = np.random.default_rng(160)
    if name == "unit icosphere(2), centre vertex 0":
        V, F = meshgen.icosphere(2)
        return V, F, exact_distance(V, F, 0)
    if name == "flat disk, centre off the middle":
        V, F = meshgen.disk(5, 18)
        c = int(np.argmin(np.linalg.norm(V - [0.25, 0.1, 0], axis=1)))
        return V, F, exact_distance(V, F, c)
    if name == "torus, centre vertex 0":
        V, F = meshgen.torus(1.0, 0.4, n_major=24, n_minor=12)
        return V, F, exact_distance(V, F, 0)
    if name == "noisy icosphere(3), centre vertex 7":
        V, F = meshgen.icosphere(3)
        V = V * (1 + 0.02 * rng.standard_normal((len(V), 1)))
        return V, F, exact_distance(V, F, 7)
    if name == "bumpy sphere, two centres":
        V, F = meshgen.icosphere(2)
        V = V * (1 + 0.1 * np.sin(3 * V[:, :1]) * np.cos(2 * V[:, 2:]))
        return V, F, np.minimum(exact_distance(V, F, 0), exact_distance(V, F, 100))
    raise ValueError(f"name: unknown field {name!r}")


def _circle_cases(hidden):
    specs = [("unit icosphere(2), centre vertex 0", 1.1), ("flat disk, centre off the middle", 0.45),
             ("torus, centre vertex 0", 2.3)]
    if hidden:
        specs += [("flat disk, centre off the middle", 0.93),        # cut by the boundary: open arcs
                  ("noisy icosphere(3), centre vertex 7", 2.6),
                  ("bumpy sphere, two centres", 0.55),
                  ("unit icosphere(2), centre vertex 0", 3.5)]        # beyond the antipode: empty
    out = []
    for name, r in specs:
        V, F, d = _field(name)
        gap = np.abs(d - r).min()
        if gap < 1e-6:                                              # keep the level off the vertices
            raise RuntimeError(f"case {name}, r = {r}: a vertex is at distance {gap:.1e} of the level")
        out.append(Case(f"{name}, r = {r:g}", (V, F, d, r)))
    return out


def _circle_ref(V, F, d, r):
    segs = []
    for c in distance_isolines(V, F, d, r):
        P = c.positions
        Q = np.vstack([P[1:], P[:1]]) if c.closed else P[1:]
        segs.append(np.stack([P[: len(Q)], Q], axis=1))
    return np.concatenate(segs) if segs else np.zeros((0, 2, 3))


def _segments_out(student):
    """Call the student's function; an empty result of any shape counts as no segment (0, 2, 3)."""
    @functools.wraps(student)
    def call(V, F, d, r):
        out = student(V, F, d, r)
        if out is None:
            return None
        try:
            if np.size(out) == 0:
                return np.zeros((0, 2, 3))
        except Exception:
            pass
        return out
    return call


def _same_segments(tol: float):
    """Compare two sets of segments (k, 2, 3): same count, each matched by one within ``tol`` (either direction)."""
    def compare(got, expected):
        e = np.asarray(expected, float)
        try:
            g = np.asarray(got, float)
        except Exception:
            return f"returned {type(got).__name__}, expected a (k, 2, 3) array of segments"
        if g.ndim != 3 or g.shape[1:] != (2, 3):
            return f"returned shape {g.shape}, expected (k, 2, 3): k segments, two 3D end points each"
        if not np.all(np.isfinite(g)):
            return "contains NaN or inf"
        if len(g) != len(e):
            return (f"has {len(g)} segments, expected {len(e)} (one per face whose corners are on both "
                    f"sides of the level)")
        if len(e) == 0:
            return None
        same = np.maximum(np.abs(g[:, None, 0] - e[None, :, 0]).max(-1), np.abs(g[:, None, 1] - e[None, :, 1]).max(-1))
        swap = np.maximum(np.abs(g[:, None, 0] - e[None, :, 1]).max(-1), np.abs(g[:, None, 1] - e[None, :, 0]).max(-1))
        cost = np.minimum(same, swap)                               # (k got, k expected)
        best = cost.argmin(axis=0)
        missing = np.flatnonzero(cost[best, np.arange(len(e))] > tol)
        if missing.size:
            j = int(missing[0])
            return (f"misses {missing.size} of the {len(e)} reference segments (none of yours within {tol:g}); "
                    f"e.g. the one from {np.round(e[j, 0], 6).tolist()} to {np.round(e[j, 1], 6).tolist()}, "
                    f"your closest is {np.round(g[best[j]], 6).tolist()}")
        if np.unique(best).size != len(e):
            return "has the right number of segments, but some reference segments are matched twice (duplicates)"
        return None
    return compare


GEODESIC_CIRCLE = Exercise(
    chapter=16, name="geodesic_circle", kind="core", points=3,
    summary=r"``my_geodesic_circle(V, F, d, r) -> S`` (k, 2, 3): the geodesic circle of §16.2.2, the "
            r"level set :math:`d = r` of a distance field ``d`` (n,) (linear in every face), as one "
            r"segment per crossed face (marching triangles).  A vertex is *inside* when "
            r":math:`d_i < r`; an edge (i, j) with one end inside and one not is crossed at "
            r":math:`v_i + \lambda(v_j - v_i)`, :math:`\lambda = (r - d_i)/(d_j - d_i)`; a face has 0 or "
            r"2 crossed edges, and then one segment joining the two crossings.  The segments may come in "
            r"any order and either direction; ``k = 0`` when the circle misses the mesh.  End points "
            r"compared to 1e-9.",
    reference=_circle_ref, make_cases=_circle_cases, compare=_same_segments(1e-9), prepare=_segments_out,
    reimplements=("geomlab.vector_graphics.distance_isolines", "geomlab.vector_graphics.geodesic_circle",
                  "geomlab.vector_graphics.circle_through_points", "geomlab.vector_graphics.SurfaceCanvas.circle",
                  "geomlab.vector_graphics.SurfaceCanvas.circle_through", "geomlab.geodesics.compare.isolines",
                  "geomlab.vector_graphics.circles.circle", "geomlab.vector_graphics.circles.circle_through"))

EXERCISES = (MESH_POINT_POSITION, AGREEMENT_POINT, SPHERICAL_EXCESS, MIDPOINT_SPLIT,
             GEODESIC_DE_CASTELJAU, GEODESIC_CIRCLE)
cases = case_lookup(EXERCISES)
check_mesh_point_position = MESH_POINT_POSITION.checker()
check_agreement_point = AGREEMENT_POINT.checker()
check_spherical_excess = SPHERICAL_EXCESS.checker()
check_midpoint_split = MIDPOINT_SPLIT.checker()
check_geodesic_de_casteljau = GEODESIC_DE_CASTELJAU.checker()
check_geodesic_circle = GEODESIC_CIRCLE.checker()
