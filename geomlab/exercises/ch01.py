"""Exercises of chapter 1 (shape representation: points, parametric and implicit shapes).

Warm-ups: the unit normal of the parametric sphere, the implicit torus, the
k nearest neighbours of one query, the polynomial smooth minimum.
Core: inside/outside and distance for a CSG combination of implicit
spheres (§1.1 queries on a §1.3 shape), and brute-force k nearest neighbours
of many queries with a stated tie rule (§1.1).

References
----------
J. Bloomenthal (ed.), *Introduction to Implicit Surfaces*, Morgan Kaufmann 1997 (CSG, distance
estimates); A. Ricci, "A constructive geometry for computer graphics", Comput. J. 16(2), 1973 (min/max CSG).

Examples
--------
>>> import numpy as np
>>> torus = lambda X, R, r: (np.sum(X**2, 1) + R**2 - r**2)**2 - 4*R**2*np.sum(X[:, :2]**2, 1)
>>> r = check_implicit_torus(torus)
>>> r.passed, r.points
(True, 1.0)
>>> cases("knn_brute_force")[0].label
'1D, ties at equal distance'
"""
from __future__ import annotations

import numpy as np

from ..implicit import Difference, Intersection, Sphere, Torus, Union, classify, smooth_min
from ..parametric import Sphere as ParametricSphere
from ..pointsets import distance_to_implicit, knn
from ._checker import Case, Exercise, allclose, case_lookup, exact

__all__ = ["check_sphere_normal", "check_implicit_torus", "check_knn", "check_smooth_union",
           "check_csg", "check_knn_brute_force", "cases", "EXERCISES"]


# ----------------------------------------------------------------------------- warm-ups

def _ref_sphere_normal(r, u, v):
    S = ParametricSphere(r)
    n = np.cross(S.s_u(u, v), S.s_v(u, v))
    return n / np.linalg.norm(n, axis=-1, keepdims=True)


def _sphere_normal_cases(hidden):
    rng = np.random.default_rng(10)
    out = [Case("r=1, u=v=0", (1.0, np.array([0.0]), np.array([0.0])))]
    for r in (1.0, 2.5, 0.3):
        out.append(Case(f"r={r}, 25 random (u, v)", (r, rng.uniform(0, 2 * np.pi, 25), rng.uniform(-1.5, 1.5, 25))))
    if hidden:
        rng = np.random.default_rng(1010)
        for r in (7.0, 0.05):
            out.append(Case(f"r={r}, 40 random (u, v), u outside [0, 2pi)",
                            (r, rng.uniform(-10, 10, 40), rng.uniform(-1.5, 1.5, 40))))
    return out


SPHERE_NORMAL = Exercise(
    chapter=1, name="sphere_normal", kind="warm-up", points=1,
    summary=r"``my_sphere_normal(r, u, v) -> (k, 3)``: the unit normal :math:`s_u \times s_v / |s_u \times s_v|` "
            r"of the sphere :math:`s(u, v) = r(\cos u \cos v, \sin u \cos v, \sin v)` (§1.2.3), vectorized "
            r"over parameter arrays ``u``, ``v`` of shape (k,), away from the poles.",
    reference=_ref_sphere_normal, make_cases=_sphere_normal_cases)


def _ref_torus(X, R, r):
    return Torus(R, r)(X)


def _rel_close(got, expected):
    scale = max(1.0, float(np.max(np.abs(expected))))
    return allclose(atol=1e-9 * scale, rtol=1e-9)(got, expected)


def _torus_cases(hidden):
    rng = np.random.default_rng(11)
    out = [Case("point on the tube", (np.array([[1.25, 0.0, 0.0]]), 1.0, 0.25))]
    for R, r in ((1.0, 0.25), (2.0, 0.7), (0.5, 0.1)):
        out.append(Case(f"R={R}, r={r}, 40 random points", (rng.uniform(-3, 3, (40, 3)), R, r)))
    if hidden:
        rng = np.random.default_rng(1111)
        for R, r in ((3.0, 1.5), (1.0, 0.9)):
            out.append(Case(f"R={R}, r={r}, 60 random points", (rng.uniform(-5, 5, (60, 3)), R, r)))
    return out


IMPLICIT_TORUS = Exercise(
    chapter=1, name="implicit_torus", kind="warm-up", points=1,
    summary=r"``my_implicit_torus(X, R, r) -> (k,)``: the quartic implicit torus "
            r":math:`f(x) = (|x|^2 + R^2 - r^2)^2 - 4R^2(x^2 + y^2)` at points X (k, 3) (§1.3).",
    reference=_ref_torus, make_cases=_torus_cases, compare=_rel_close)


def _ref_knn(P, q, k):
    return knn(P, np.asarray(q)[None], k)[1][0]


def _knn_cases(hidden):
    rng = np.random.default_rng(12)
    out = [Case("1 of 3 points on a line", (np.array([[0.0], [1.0], [3.0]]), np.array([2.1]), 1))]
    for n, d, k in ((50, 2, 5), (200, 3, 10), (30, 3, 30)):
        out.append(Case(f"n={n}, d={d}, k={k}", (rng.normal(size=(n, d)), rng.normal(size=d), k)))
    if hidden:
        rng = np.random.default_rng(1212)
        for n, d, k in ((500, 3, 1), (80, 2, 79)):
            out.append(Case(f"n={n}, d={d}, k={k}", (rng.normal(size=(n, d)), rng.normal(size=d), k)))
    return out


KNN = Exercise(
    chapter=1, name="knn", kind="warm-up", points=1,
    summary=r"``my_knn(P, q, k) -> (k,)`` int: indices of the ``k`` points of P (n, d) nearest to the "
            r"query q (d,), nearest first (§1.1; brute force is fine; no ties in these cases).",
    reference=_ref_knn, make_cases=_knn_cases, compare=exact())


def _ref_smooth_union(a, b, k):
    return smooth_min(a, b, k=k)[0]


def _smooth_cases(hidden):
    rng = np.random.default_rng(13)
    out = [Case("a = b = 0, k = 1", (np.array([0.0]), np.array([0.0]), 1.0))]
    for k in (0.1, 0.5, 2.0):
        out.append(Case(f"k={k}, 50 random values", (rng.normal(size=50), rng.normal(size=50), k)))
    if hidden:
        rng = np.random.default_rng(1313)
        out.append(Case("k=0.01, values far apart and close", (rng.normal(size=40), rng.normal(size=40) * 1e-3, 0.01)))
        out.append(Case("k=10, large values", (10 * rng.normal(size=40), 10 * rng.normal(size=40), 10.0)))
    return out


SMOOTH_UNION = Exercise(
    chapter=1, name="smooth_union", kind="warm-up", points=1,
    summary=r"``my_smooth_union(a, b, k) -> array``: the polynomial smooth minimum "
            r":math:`b + (a - b)h - k h (1 - h)`, :math:`h = \mathrm{clamp}(\tfrac12 + \tfrac{b - a}{2k}, 0, 1)`, "
            r"applied elementwise to value arrays a, b (§1.3, CSG blends).",
    reference=_ref_smooth_union, make_cases=_smooth_cases)


# ----------------------------------------------------------------------------- core: CSG

_OPS = {"union": Union, "intersection": Intersection, "difference": Difference}


def _csg_implicit(spheres, tree):
    """The geomlab implicit of a CSG tree over algebraic spheres (rows (c_1..c_d, r))."""
    if isinstance(tree, (int, np.integer)):
        row = spheres[int(tree)]
        return Sphere(row[-1], center=row[:-1], dim=len(row) - 1)
    op, a, b = tree
    return _OPS[op](_csg_implicit(spheres, a), _csg_implicit(spheres, b))


def _ref_csg(X, spheres, tree):
    f = _csg_implicit(np.asarray(spheres, dtype=float), tree)
    return classify(f, X).astype(np.int64), distance_to_implicit(f, X)


def _compare_csg(got, expected):
    try:
        c, d = got
    except Exception:
        return f"is a {type(got).__name__}; expected a pair (classes (k,) int, distances (k,) float)"
    problem = exact()(c, expected[0])
    if problem is not None:
        return (f"classes (-1 inside, 0 on, +1 outside) {problem}; inside means f < 0 and "
                f"on means f == 0 exactly")
    problem = allclose(atol=1e-12, rtol=1e-9)(d, expected[1])
    if problem is not None:
        return (f"distances {problem}; the distance is |f| / |grad f|, with grad f the gradient of the "
                f"sphere that gives f its value (for a difference: minus the gradient of the subtracted one)")
    return None


def _csg_points(rng, spheres, n):
    """Random points in the bounding box of the spheres, plus points exactly on each sphere."""
    S = np.asarray(spheres, dtype=float)
    lo, hi = (S[:, :-1] - S[:, -1:]).min(0) - 0.3, (S[:, :-1] + S[:, -1:]).max(0) + 0.3
    X = rng.uniform(lo, hi, (n, S.shape[1] - 1))
    on = S[:, :-1] + S[:, -1:] * np.eye(S.shape[1] - 1)[0]      # c + r e_1: f == 0 exactly for integer data
    X = np.vstack([X, on])
    far = np.min(np.linalg.norm(X[:, None, :] - S[None, :, :-1], axis=2), axis=1) > 1e-3
    return X[far]                                                # no point at a centre (grad f = 0 there)


def _random_tree(rng, leaves):
    nodes = list(leaves)
    while len(nodes) > 1:
        i = int(rng.integers(len(nodes) - 1))
        op = ("union", "intersection", "difference")[int(rng.integers(3))]
        nodes[i:i + 2] = [(op, nodes[i], nodes[i + 1])]
    return nodes[0]


def _csg_cases(hidden):
    rng = np.random.default_rng(14)
    two = np.array([[0.0, 0, 0, 1], [1.0, 0, 0, 1]])
    four = np.array([[0.0, 0, 0, 2], [1.0, 1, 0, 1], [3.0, 0, 0, 1], [3.0, 1, 0, 1]])
    disks = np.array([[0.0, 0, 1], [1.0, 0, 1], [0.5, 0.5, 0.5]])
    specs = [("one sphere", np.array([[0.0, 0, 0, 1]]), 0),
             ("union of two spheres", two, ("union", 0, 1)),
             ("intersection of two spheres (a lens)", two, ("intersection", 0, 1)),
             ("difference of two spheres (a bitten ball)", two, ("difference", 0, 1)),
             ("four spheres: (0 - 1) | (2 & 3)", four, ("union", ("difference", 0, 1), ("intersection", 2, 3))),
             ("2D: (disk 0 | disk 1) - disk 2", disks, ("difference", ("union", 0, 1), 2))]
    out = [Case(label, (_csg_points(rng, S, 60), S, tree)) for label, S, tree in specs]
    if hidden:
        rng = np.random.default_rng(1414)
        for d, s in ((3, 5), (3, 6), (2, 5)):
            S = np.c_[rng.integers(-3, 4, (s, d)).astype(float), rng.integers(1, 4, s).astype(float)]
            tree = _random_tree(rng, range(s))
            out.append(Case(f"random tree of {s} {'spheres' if d == 3 else 'disks'}", (_csg_points(rng, S, 80), S, tree)))
        S = np.array([[0.0, 0, 0, 2], [0.0, 0, 0, 1]])
        out.append(Case("a hollow ball, sphere 1 subtracted from sphere 0 and back", (
            _csg_points(rng, S, 50), S, ("difference", ("difference", 0, 1), ("difference", 1, 0)))))
    return out


CSG = Exercise(
    chapter=1, name="csg", kind="core", points=3,
    summary=r"``my_csg(X, spheres, tree) -> (classes, distances)``: points X (k, d), d = 2 or 3; ``spheres`` "
            r"(s, d + 1) rows (c, r) of the algebraic spheres :math:`f_i(x) = |x - c_i|^2 - r_i^2` (§1.3); "
            r"``tree`` a CSG tree: a leaf is a sphere index, a node is ``(op, left, right)`` with op "
            r"'union' (:math:`\min`), 'intersection' (:math:`\max`) or 'difference' (:math:`\max(f_a, -f_b)`). "
            r"Return ``classes`` (k,) int, the sign of f (-1 inside, 0 on, +1 outside), and ``distances`` (k,), "
            r"the first-order distance :math:`|f| / |\nabla f|` to the combined surface, where "
            r":math:`\nabla f` is the gradient of the operand that gives the min/max its value "
            r"(the left one on a tie; a subtracted sphere contributes :math:`-\nabla f_b`). "
            r"No point is at a sphere centre.",
    reference=_ref_csg, make_cases=_csg_cases, compare=_compare_csg,
    reimplements=("geomlab.implicit.Union", "geomlab.implicit.Intersection", "geomlab.implicit.Difference",
                  "geomlab.implicit.union", "geomlab.implicit.intersection", "geomlab.implicit.difference",
                  "geomlab.implicit.classify", "geomlab.pointsets.distance_to_implicit"))


# ----------------------------------------------------------------------------- core: k nearest neighbours

def _ref_knn_brute_force(P, Q, k):
    P, Q = np.asarray(P, dtype=float), np.asarray(Q, dtype=float)
    d, i = knn(P, Q, len(P))                                 # every point, sorted by distance
    order = np.lexsort((i, d), axis=-1)[:, :k]               # ties: smaller index first
    return np.take_along_axis(d, order, 1), np.take_along_axis(i, order, 1)


def _compare_knn(got, expected):
    try:
        d, i = got
    except Exception:
        return f"is a {type(got).__name__}; expected a pair (dist (q, k) float, idx (q, k) int)"
    problem = allclose(atol=1e-12, rtol=1e-12)(d, expected[0])
    if problem is not None:
        return f"dist {problem} (Euclidean distances, ascending along each row)"
    problem = exact()(i, expected[1])
    if problem is not None:
        return (f"idx {problem}; the distances agree, so tied points are in the wrong order "
                f"(equal distances: the smaller index comes first)")
    return None


def _knn_bf_cases(hidden):
    rng = np.random.default_rng(15)
    line = np.array([[0.0], [2.0], [4.0], [1.0], [3.0]])
    g = np.arange(6.0)
    grid = np.stack(np.meshgrid(g, g, indexing="ij"), -1).reshape(-1, 2)
    perm = rng.permutation(len(grid))
    grid = grid[perm]                                      # ties between indices in no particular order
    Qg = np.vstack([grid[:6], grid[:6] + 0.5])
    dup = np.repeat(rng.integers(0, 4, (10, 3)).astype(float), 2, axis=0)[rng.permutation(20)]
    out = [Case("1D, ties at equal distance", (line, np.array([[2.0], [2.5], [0.0]]), 3)),
           Case("6 x 6 grid (shuffled), queries at nodes and cell centres, k=8", (grid, Qg, 8)),
           Case("random 3D, 200 points, 40 queries, k=7", (rng.normal(size=(200, 3)), rng.normal(size=(40, 3)), 7)),
           Case("grid, k = n (sort every point)", (grid, Qg[:3], len(grid))),
           Case("duplicated points, k=5", (dup, np.array([[0.0, 0, 0], [1.5, 1.5, 1.5]]), 5))]
    if hidden:
        rng = np.random.default_rng(1515)
        c = np.arange(4.0)
        cube = np.stack(np.meshgrid(c, c, c, indexing="ij"), -1).reshape(-1, 3)[rng.permutation(64)]
        out += [Case("4 x 4 x 4 lattice, k=12", (cube, np.vstack([cube[:5], cube[:5] + 0.5]), 12)),
                Case("random 2D, 300 points, k=1", (rng.normal(size=(300, 2)), rng.normal(size=(30, 2)), 1)),
                Case("integer points in 5D, k=9", (rng.integers(0, 3, (60, 5)).astype(float),
                                                  rng.integers(0, 3, (8, 5)).astype(float), 9))]
    return out


KNN_BRUTE_FORCE = Exercise(
    chapter=1, name="knn_brute_force", kind="core", points=3,
    summary=r"``my_knn_brute_force(P, Q, k) -> (dist, idx)``: for every query row of Q (q, d) the ``k`` "
            r"points of P (n, d) nearest to it, by brute force (§1.1): ``dist`` (q, k) Euclidean distances "
            r"ascending along each row, ``idx`` (q, k) int their indices into P; **ties** (equal distances) "
            r"list the **smaller index first**. A query that is a point of P finds itself (distance 0).",
    reference=_ref_knn_brute_force, make_cases=_knn_bf_cases, compare=_compare_knn,
    reimplements=("geomlab.pointsets.knn", "geomlab.pointsets.NeighborSearch", "geomlab.pointsets.ball"),
    forbids=("scipy.spatial",))


EXERCISES = (SPHERE_NORMAL, IMPLICIT_TORUS, KNN, SMOOTH_UNION, CSG, KNN_BRUTE_FORCE)
cases = case_lookup(EXERCISES)
check_sphere_normal = SPHERE_NORMAL.checker()
check_implicit_torus = IMPLICIT_TORUS.checker()
check_knn = KNN.checker()
check_smooth_union = SMOOTH_UNION.checker()
check_csg = CSG.checker()
check_knn_brute_force = KNN_BRUTE_FORCE.checker()
