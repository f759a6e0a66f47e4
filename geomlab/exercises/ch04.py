"""Exercises of chapter 4 (surface reconstruction: SDFs from points, RBFs, marching squares).

Warm-ups: the marching-squares case index of a cell, the crossing point on a
grid edge, the tangent-plane signed distance.
Core: marching squares on a whole grid (16 cases, the saddles resolved by one
stated rule, §4.3.1), and the RBF fit of the off-surface constraints with the
linear polynomial term (§4.1.2).

References
----------
W. E. Lorensen, H. E. Cline, "Marching cubes", SIGGRAPH 1987; J. C. Carr et al., "Reconstruction and
representation of 3D objects with radial basis functions", SIGGRAPH 2001 (the polynomial term).

Examples
--------
>>> r = check_case_index(lambda v, level: int(sum(1 << c for c in range(4) if v[c] < level)))
>>> r.passed, r.points
(True, 1.0)
>>> cases("marching_squares")[1].label
'one saddle cell, case 5'
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np
from scipy.spatial import cKDTree

from ..marching import marching_squares
from ..reconstruction import RBFImplicit, TangentPlaneSDF
from ._checker import Case, Exercise, allclose, case_lookup, exact

__all__ = ["check_case_index", "check_edge_crossing", "check_tangent_plane_sdf",
           "check_marching_squares", "check_rbf_fit", "cases", "EXERCISES"]


# ----------------------------------------------------------------------------- warm-ups

def _ref_case(values, level):
    return int(sum(1 << c for c in range(4) if values[c] < level))


def _case_index_cases(hidden):
    rng = np.random.default_rng(4)
    out = [Case(f"case {c}", (np.where([(c >> k) & 1 for k in range(4)], -1.0, 1.0), 0.0)) for c in range(16)]
    out += [Case("random values, level 0.3", (rng.normal(size=4), 0.3)),
            Case("a corner exactly on the level counts as outside", (np.array([0.0, -1, 1, 1]), 0.0))]
    if hidden:
        rng = np.random.default_rng(404)
        out += [Case(f"random values {k}, level {lv}", (rng.normal(size=4), lv)) for k, lv in enumerate((-0.5, 1.0, 0.0))]
        out.append(Case("all corners on the level", (np.full(4, 2.0), 2.0)))
    return out


CASE_INDEX = Exercise(
    chapter=4, name="case_index", kind="warm-up", points=1,
    summary=r"``my_case_index(values, level) -> int``: the marching-squares case of a cell whose corner values "
            r"``values[0..3]`` are given counter-clockwise from (0, 0); bit c is set when corner c is inside "
            r"(``values[c] < level``) (§4.3.1).",
    reference=_ref_case, make_cases=_case_index_cases, compare=exact())


def _ref_crossing(pa, pb, fa, fb, level):
    t = (level - fa) / (fb - fa)
    return pa + t * (pb - pa)


def _crossing_cases(hidden):
    rng = np.random.default_rng(5)
    out = []
    for k in range(5):
        pa, pb = rng.normal(size=(2, 3))
        fa, fb = -rng.random() - 0.01, rng.random() + 0.01
        out.append(Case(f"random edge {k}", (pa, pb, fa, fb, 0.0)))
    out.append(Case("level between positive values", (np.zeros(2), np.ones(2), 1.0, 3.0, 2.5)))
    out.append(Case("decreasing values", (np.zeros(2), np.array([2.0, 0]), 1.0, -1.0, 0.0)))
    if hidden:
        rng = np.random.default_rng(505)
        out += [Case(f"random 2D edge {k}, level 0.2", (rng.normal(size=2), rng.normal(size=2), -1.0 - k, 1.0 + 2 * k, 0.2))
                for k in range(3)]
    return out


EDGE_CROSSING = Exercise(
    chapter=4, name="edge_crossing", kind="warm-up", points=1,
    summary=r"``my_edge_crossing(pa, pb, fa, fb, level) -> point``: where the linear interpolant along the edge "
            r"from ``pa`` (value ``fa``) to ``pb`` (value ``fb``) crosses ``level``, "
            r":math:`p_a + t(p_b - p_a)`, :math:`t = (\mathrm{level} - f_a)/(f_b - f_a)` (§4.3.1).",
    reference=_ref_crossing, make_cases=_crossing_cases)


def _sdf_cases(hidden):
    rng = np.random.default_rng(6)
    S = rng.normal(size=(200, 3))
    S /= np.linalg.norm(S, axis=1, keepdims=True)
    X = rng.normal(size=(50, 3)) * 1.2
    plane = np.c_[rng.random((60, 2)), np.zeros(60)]
    out = [Case("unit sphere samples", (S, S, X)),
           Case("plane z = 0", (plane, np.tile([0, 0, 1.0], (60, 1)), X))]
    if hidden:
        rng = np.random.default_rng(606)
        T = rng.normal(size=(100, 2))
        T /= np.linalg.norm(T, axis=1, keepdims=True)
        out += [Case("circle samples in 2D, inward normals", (T, -T, rng.normal(size=(40, 2)))),
                Case("sphere of radius 3", (3 * S, S, 3 * X))]
    return out


TANGENT_PLANE_SDF = Exercise(
    chapter=4, name="tangent_plane_sdf", kind="warm-up", points=1,
    summary=r"``my_tangent_plane_sdf(P, N, X) -> (k,)``: the signed distance of each row of X to the tangent plane "
            r"of its closest sample, :math:`(x - p_j)\cdot n_j` with :math:`j = \arg\min_i |x - p_i|` (§4.1).",
    reference=lambda P, N, X: TangentPlaneSDF(P, N)(X), make_cases=_sdf_cases)


# ----------------------------------------------------------------------------- core: marching squares

class _Contour(NamedTuple):
    """The reference's segments, with the grid they came from (the comparison names the failing cell)."""

    segments: np.ndarray
    values: np.ndarray
    level: float


def _ref_marching_squares(values, level):
    V, E = marching_squares(values, level=level)
    return _Contour(V[E].reshape(-1, 2, 2), np.asarray(values, dtype=float), float(level))


def _cell_note(values, level, p, q):
    """'cell (i, j), case c' of the cell containing the segment p-q (and a hint for a saddle)."""
    i, j = (int(x) for x in np.clip(np.floor((np.asarray(p) + np.asarray(q)) / 2), 0, np.array(values.shape) - 2))
    c = _ref_case([values[i, j], values[i + 1, j], values[i + 1, j + 1], values[i, j + 1]], level)
    note = f"cell ({i}, {j}), case {c}"
    if c in (5, 10):
        note += " (a saddle: the inside corners are separated, each cut off by its own segment)"
    return note


def _seg_text(s):
    return f"({s[0, 0]:.6g}, {s[0, 1]:.6g})-({s[1, 0]:.6g}, {s[1, 1]:.6g})"


def _segment_classes(S, R):
    """For each segment of S, the index of the first segment of R equal to it (either direction), or -1."""
    out = np.full(len(S), -1)
    if len(S) and len(R):
        both = np.concatenate([R.reshape(-1, 4), R[:, ::-1].reshape(-1, 4)])
        tree = cKDTree(both)
        for i, hits in enumerate(tree.query_ball_point(S.reshape(-1, 4), 1e-9)):
            if hits:
                out[i] = min(h % len(R) for h in hits)
    return out


def _compare_segments(got, expected):
    """Equal as multisets of unordered segments (endpoints to 1e-9); the message names the first wrong cell."""
    values, level, e = expected.values, expected.level, expected.segments
    try:
        g = np.asarray(got, dtype=float)
    except (TypeError, ValueError):
        return f"is a {type(got).__name__}; expected an (s, 2, 2) array of segments"
    if g.size == 0:
        g = g.reshape(0, 2, 2)
    if g.ndim != 3 or g.shape[1:] != (2, 2):
        return f"has shape {g.shape}; expected (s, 2, 2): s segments, two endpoints (x, y) each"
    if not np.all(np.isfinite(g)):
        return "has NaN or inf endpoints"
    cls_g, cls_e = _segment_classes(g, e), _segment_classes(e, e)
    extra = np.flatnonzero(cls_g < 0)
    if extra.size:
        s = g[extra[0]]
        return (f"has {extra.size} segment(s) not in the reference; first: {_seg_text(s)} in "
                f"{_cell_note(values, level, s[0], s[1])}")
    n_g = np.bincount(cls_g, minlength=len(e))
    n_e = np.bincount(cls_e, minlength=len(e))
    too_many = np.flatnonzero(n_g > n_e)
    if too_many.size:
        k = too_many[0]
        return (f"has the segment {_seg_text(e[k])} {n_g[k]} times, the reference {n_e[k]} time(s) "
                f"({_cell_note(values, level, e[k, 0], e[k, 1])})")
    missing = np.flatnonzero(n_g < n_e)
    if missing.size:
        k = missing[0]
        return (f"misses {int((n_e - n_g).sum())} of the reference's {len(e)} segments; first: {_seg_text(e[k])} in "
                f"{_cell_note(values, level, e[k, 0], e[k, 1])}")
    return None


def _ms_grid(f, nx, ny, lo=(-1.0, -1.0), hi=(1.0, 1.0)):
    x, y = np.linspace(lo[0], hi[0], nx), np.linspace(lo[1], hi[1], ny)
    X, Y = np.meshgrid(x, y, indexing="ij")
    return f(X, Y)


def _ms_cases(hidden):
    rng = np.random.default_rng(7)
    circle = _ms_grid(lambda X, Y: np.hypot(X, Y) - 0.7, 21, 21)
    blobs = _ms_grid(lambda X, Y: np.exp(-8 * ((X - 0.3) ** 2 + Y ** 2)) + np.exp(-8 * ((X + 0.35) ** 2 + (Y - 0.2) ** 2)),
                     30, 25)
    exact_grid = np.array([[1, 0, -1, 0], [0, -2, 0, 1], [-1, 0, 2, 0.0]])
    out = [Case("one cell, case 1", (np.array([[-1.0, 1.0], [1.0, 1.0]]), 0.0)),
           Case("one saddle cell, case 5", (np.array([[-1.0, 0.5], [0.5, -1.0]]), 0.0)),
           Case("one saddle cell, case 10", (np.array([[1.0, -0.5], [-0.5, 1.0]]), 0.0)),
           Case("circle of radius 0.7 on a 21 x 21 grid", (circle, 0.0)),
           Case("random 8 x 6 grid (many saddles), level 0.1", (rng.normal(size=(8, 6)), 0.1)),
           Case("two blobs on a 30 x 25 grid, level 0.5", (-blobs, -0.5)),
           Case("integer grid, values exactly at the level count as outside", (exact_grid, 0.0))]
    if hidden:
        rng = np.random.default_rng(707)
        waves = _ms_grid(lambda X, Y: np.sin(5 * X) * np.cos(4 * Y), 40, 33)
        out += [Case("random 15 x 12 grid, level -0.2", (rng.normal(size=(15, 12)), -0.2)),
                Case("waves on a 40 x 33 grid (saddles of both kinds)", (waves, 0.0)),
                Case("everything inside: no segment", (-np.ones((4, 5)), 0.0)),
                Case("random 3 x 40 strip, level 0", (rng.normal(size=(3, 40)), 0.0))]
    return out


MARCHING_SQUARES = Exercise(
    chapter=4, name="marching_squares", kind="core", points=4,
    summary=r"``my_marching_squares(values, level) -> segments`` (s, 2, 2): the contour ``values == level`` of a "
            r"grid (nx, ny) whose sample ``values[i, j]`` sits at the point (i, j) (§4.3.1). Cell (i, j) has the "
            r"corners c0 = (i, j), c1 = (i+1, j), c2 = (i+1, j+1), c3 = (i, j+1) (counter-clockwise), edge e joins "
            r"corner e and e+1 (mod 4); a corner is inside when its value is < level; the case index has bit c set "
            r"for an inside corner c. Cases 0 and 15: no segment; otherwise one segment per run of consecutive "
            r"inside corners, between the crossings on the two edges that leave the run, each at "
            r":math:`p_a + t(p_b - p_a)`, :math:`t = (\mathrm{level} - f_a)/(f_b - f_a)`. **Saddles** (cases 5 "
            r"and 10): the two inside corners are always separated (two segments, each cutting off one inside "
            r"corner), as if the cell centre were outside. Compared as a set of unordered segments (any order, "
            r"either direction), endpoints to 1e-9.",
    reference=_ref_marching_squares, make_cases=_ms_cases, compare=_compare_segments,
    reimplements=("geomlab.marching.marching_squares", "geomlab.marching.marching_cubes"))


# ----------------------------------------------------------------------------- core: RBF fit

def _ref_rbf_fit(P, N, epsilon):
    F = RBFImplicit(P, N, epsilon=epsilon, kernel="triharmonic")
    return F.weights, F.poly


def _compare_rbf(got, expected):
    try:
        w, a = got
    except Exception:
        return f"is a {type(got).__name__}; expected a pair (w (3n,), a (d + 1,))"
    w_e, a_e = expected
    scale = max(float(np.abs(w_e).max()), 1e-8)            # the solve is ill-conditioned: 1e-5 of the largest weight
    problem = allclose(atol=1e-5 * scale, rtol=0)(w, w_e)
    if problem is not None:
        return (f"w {problem} (centres interleaved c_3i = p_i, c_3i+1 = p_i + eps n_i, c_3i+2 = p_i - eps n_i, "
                f"targets 0, +eps, -eps; kernel r^3; side conditions sum w_j = 0, sum w_j c_j = 0)")
    problem = allclose(atol=1e-5 * max(1.0, float(np.abs(a_e).max())), rtol=0)(a, a_e)
    if problem is not None:
        return f"a {problem} (the polynomial a_0 + a . x: a = (a_0, a_1, ..., a_d))"
    return None


def _unit(A):
    return A / np.linalg.norm(A, axis=1, keepdims=True)


def _rbf_cases(hidden):
    rng = np.random.default_rng(8)
    S = _unit(rng.normal(size=(60, 3)))
    t = rng.uniform(0, 2 * np.pi, 40)
    E = np.c_[2 * np.cos(t), np.sin(t)]
    EN = _unit(np.c_[np.cos(t), 2 * np.sin(t)])                   # normals of the ellipse x^2/4 + y^2 = 1
    u, v = rng.uniform(0, 2 * np.pi, (2, 80))
    T = np.c_[(1 + 0.4 * np.cos(v)) * np.cos(u), (1 + 0.4 * np.cos(v)) * np.sin(u), 0.4 * np.sin(v)]
    TN = np.c_[np.cos(v) * np.cos(u), np.cos(v) * np.sin(u), np.sin(v)]
    out = [Case("two points in 2D, normals up", (np.array([[0.0, 0.0], [1.0, 0.0]]), np.array([[0.0, 1.0], [0.0, 1.0]]), 0.1)),
           Case("unit sphere, 60 points, eps 0.05", (S, S, 0.05)),
           Case("2D ellipse, 40 points, eps 0.02", (E, EN, 0.02)),
           Case("torus, 80 points, eps 0.03", (T, TN, 0.03))]
    if hidden:
        rng = np.random.default_rng(808)
        S2 = _unit(rng.normal(size=(120, 3)))
        out += [Case("sphere of radius 2 at (1, 2, 3), 120 points, eps 0.02", (2 * S2 + [1.0, 2.0, 3.0], S2, 0.02)),
                Case("2D circle, 30 points, inward normals, eps 0.1", (E[:30] / [2.0, 1.0], -_unit(E[:30] / [2.0, 1.0]), 0.1))]
    return out


RBF_FIT = Exercise(
    chapter=4, name="rbf_fit", kind="core", points=3,
    summary=r"``my_rbf_fit(P, N, epsilon) -> (w, a)``: the triharmonic RBF of §4.1.2 through the off-surface "
            r"constraints of points P (n, d) with unit normals N: centres interleaved "
            r":math:`c_{3i} = p_i,\ c_{3i+1} = p_i + \varepsilon n_i,\ c_{3i+2} = p_i - \varepsilon n_i` with targets "
            r":math:`0, +\varepsilon, -\varepsilon`; :math:`F(x) = \sum_j w_j |x - c_j|^3 + a_0 + a^T x`, solved with the "
            r"side conditions :math:`\sum_j w_j = 0,\ \sum_j w_j c_j = 0` as one symmetric system "
            r":math:`\begin{pmatrix}\Phi & Q\\ Q^T & 0\end{pmatrix}\begin{pmatrix}w\\ a\end{pmatrix} = "
            r"\begin{pmatrix}d\\ 0\end{pmatrix}`, :math:`Q_j = (1, c_j^T)`. Returns w (3n,) and a = (a_0, a_1..a_d).",
    reference=_ref_rbf_fit, make_cases=_rbf_cases, compare=_compare_rbf,
    reimplements=("geomlab.reconstruction.RBFImplicit", "geomlab.reconstruction.offset_constraints",
                  "geomlab.reconstruction.reconstruct"))


EXERCISES = (CASE_INDEX, EDGE_CROSSING, TANGENT_PLANE_SDF, MARCHING_SQUARES, RBF_FIT)
cases = case_lookup(EXERCISES)
check_case_index = CASE_INDEX.checker()
check_edge_crossing = EDGE_CROSSING.checker()
check_tangent_plane_sdf = TANGENT_PLANE_SDF.checker()
check_marching_squares = MARCHING_SQUARES.checker()
check_rbf_fit = RBF_FIT.checker()
