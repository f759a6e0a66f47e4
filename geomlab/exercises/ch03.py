"""Exercises of chapter 3 (normal estimation: PCA planes and consistent orientation).

Warm-ups: centroid and scatter matrix, the normal of the least-squares plane,
orientation propagation along a given tree.
Core: PCA normals and surface variation of a whole cloud from k-nearest
neighbourhoods (§3.1), and the full pipeline of Hoppe et al. (1992): PCA
normals, the Riemannian graph, its minimum spanning tree and the propagation
(§3), checked per point up to one sign per connected component.

References
----------
H. Hoppe, T. DeRose, T. Duchamp, J. McDonald, W. Stuetzle, "Surface reconstruction from unorganized
points", SIGGRAPH 1992; M. Pauly, M. Gross, L. Kobbelt, "Efficient simplification of point-sampled
surfaces", IEEE Visualization 2002 (surface variation).

Examples
--------
>>> import numpy as np
>>> r = check_plane_normal(lambda X: np.linalg.eigh((X - X.mean(0)).T @ (X - X.mean(0)))[1][:, 0])
>>> r.passed, r.points
(True, 1.0)
>>> cases("oriented_normals")[0].label
'unit sphere, 400 points, k=10'
"""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from scipy.sparse import csgraph
from scipy.spatial import cKDTree

from ..normal_estimation import fit_plane, orient_normals, pca_normals
from ._checker import Case, Exercise, allclose, case_lookup

__all__ = ["check_centroid_and_scatter", "check_plane_normal", "check_propagation",
           "check_pca_normals", "check_oriented_normals", "cases", "EXERCISES"]


# ----------------------------------------------------------------------------- point clouds

def _sphere(n, seed, *, noise=0.0, center=(0.0, 0.0, 0.0), radius=1.0):
    rng = np.random.default_rng(seed)
    X = rng.normal(size=(n, 3))
    X /= np.linalg.norm(X, axis=1, keepdims=True)
    return np.asarray(center) + radius * X * (1 + noise * rng.standard_normal((n, 1)))


def _torus(n, seed, *, R=1.0, r=0.4):
    """Points on a torus, uniform in area (rejection sampling)."""
    rng = np.random.default_rng(seed)
    u, v, w = rng.uniform(0, 2 * np.pi, 8 * n), rng.uniform(0, 2 * np.pi, 8 * n), rng.uniform(0, 1, 8 * n)
    keep = np.flatnonzero(w < (R + r * np.cos(v)) / (R + r))[:n]
    u, v = u[keep], v[keep]
    return np.c_[(R + r * np.cos(v)) * np.cos(u), (R + r * np.cos(v)) * np.sin(u), r * np.sin(v)]


def _height_field(n, seed):
    rng = np.random.default_rng(seed)
    xy = rng.uniform(0, 2, (n, 2))
    return np.c_[xy, 0.3 * np.sin(2 * xy[:, 0]) * np.cos(2 * xy[:, 1])]


def _ellipse(n, seed):
    rng = np.random.default_rng(seed)
    t = rng.uniform(0, 2 * np.pi, n)
    return np.c_[2 * np.cos(t), np.sin(t)] + 0.005 * rng.standard_normal((n, 2))


def _box(n, seed):
    rng = np.random.default_rng(seed)
    X = rng.uniform(-1, 1, (n, 3))
    X[np.arange(n), rng.integers(0, 3, n)] = rng.choice([-1.0, 1.0], n)
    return X * [1.0, 0.6, 0.3]


def _clouds(hidden=False):
    rng = np.random.default_rng(3)
    plane = np.c_[rng.random((40, 2)), 0.02 * rng.standard_normal(40)]
    tilted = plane @ np.linalg.qr(rng.normal(size=(3, 3)))[0].T + [1.0, 2.0, -1.0]
    line2d = np.c_[np.linspace(0, 1, 30), 0.5 * np.linspace(0, 1, 30) + 0.01 * rng.standard_normal(30)]
    blob = rng.normal(size=(25, 3)) * [3.0, 1.0, 0.2]
    out = [("noisy plane", plane), ("tilted plane", tilted), ("2D line", line2d), ("flat blob", blob)]
    if hidden:
        rng = np.random.default_rng(303)
        far = np.c_[rng.random((50, 2)), 0.01 * rng.standard_normal(50)] + 1e3      # far from the origin
        out += [("plane far from the origin", far), ("3 points", rng.normal(size=(3, 3))),
                ("4D blob", rng.normal(size=(30, 4)) * [2.0, 1.5, 1.0, 0.1])]
    return out


# ----------------------------------------------------------------------------- warm-ups

def _ref_scatter(X):
    Y = X - X.mean(axis=0)
    return X.mean(axis=0), Y.T @ Y


def _compare_pairs(got, expected):
    try:
        c, S = got
    except Exception:
        return "should return a pair (centroid, S)"
    if np.shape(c) != np.shape(expected[0]) or np.shape(S) != np.shape(expected[1]):
        return f"returned shapes {np.shape(c)}, {np.shape(S)}; expected {np.shape(expected[0])}, {np.shape(expected[1])}"
    scale = max(1.0, float(np.abs(expected[0]).max()))
    if not np.allclose(c, expected[0], atol=1e-10 * scale, rtol=0):
        return "has the wrong centroid"
    if not np.allclose(S, expected[1], atol=1e-9 * max(1.0, float(np.abs(expected[1]).max())), rtol=0):
        return "has the wrong scatter matrix (did you subtract the centroid? S = Y^T Y, d x d)"
    return None


CENTROID_AND_SCATTER = Exercise(
    chapter=3, name="centroid_and_scatter", kind="warm-up", points=1,
    summary=r"``my_centroid_and_scatter(X) -> (m, S)``: the centroid m (d,) and the scatter matrix "
            r":math:`S = \sum_i y_i y_i^T` (d, d), :math:`y_i = x_i - m`, of points X (n, d) (§3.1.1).",
    reference=_ref_scatter, make_cases=lambda hidden: [Case(n, (X,)) for n, X in _clouds(hidden)],
    compare=_compare_pairs)


def _compare_up_to_sign(got, expected):
    g = np.asarray(got, dtype=float)
    if g.shape != expected.shape:
        return f"returned shape {g.shape}, expected {expected.shape}"
    if abs(np.linalg.norm(g) - 1) > 1e-8:
        return f"is not a unit vector (norm {np.linalg.norm(g):.6g})"
    if abs(abs(g @ expected) - 1) > 1e-8:
        return f"is not the plane normal ±{np.round(expected, 6).tolist()} (smallest eigenvalue!)"
    return None


PLANE_NORMAL = Exercise(
    chapter=3, name="plane_normal", kind="warm-up", points=1,
    summary=r"``my_plane_normal(X) -> n`` (d,): the unit normal of the least-squares plane through X (n, d), "
            r"the eigenvector of the scatter matrix with the smallest eigenvalue (§3.1.1); either sign.",
    reference=lambda X: fit_plane(X)[1], make_cases=lambda hidden: [Case(n, (X,)) for n, X in _clouds(hidden)],
    compare=_compare_up_to_sign)


def _tree_pairs(P, N, k, root):
    """BFS (parent, child) pairs of the MST of the k-NN graph with costs 1 - |n_i . n_j|."""
    n = len(P)
    _, idx = cKDTree(P).query(P, k + 1)
    rows = np.repeat(np.arange(n), k)
    G = sp.coo_matrix((1.0 - np.abs(np.einsum("ij,ij->i", N[rows], N[idx[:, 1:].ravel()])) + 1e-9,
                       (rows, idx[:, 1:].ravel())), shape=(n, n)).tocsr()
    T = csgraph.minimum_spanning_tree(G.maximum(G.T))
    order, pred = csgraph.breadth_first_order(T + T.T, root, directed=False)
    return [(int(pred[v]), int(v)) for v in order[1:]]


def _propagation_cases(hidden):
    out = []
    specs = [("sphere, 300 points", 300, 0), ("sphere, 800 points", 800, 1)]
    if hidden:
        specs += [("sphere, 500 points", 500, 2)]
    for label, n, seed in specs:
        rng = np.random.default_rng(seed)
        P = _sphere(n, seed)
        N = pca_normals(P, k=12)[0] * rng.choice([-1.0, 1.0], size=(n, 1))
        top = int(np.argmax(P[:, 2]))
        N[top] *= np.sign(N[top, 2])
        out.append(Case(label, (P, N, _tree_pairs(P, N, 8, top))))
    if hidden:
        rng = np.random.default_rng(33)
        P = _torus(600, 33)
        N = pca_normals(P, k=10)[0] * rng.choice([-1.0, 1.0], size=(600, 1))
        out.append(Case("torus, 600 points", (P, N, _tree_pairs(P, N, 10, int(np.argmax(P[:, 2]))))))
    return out


def _ref_propagation(P, N, pairs):
    out = N.copy()
    for p, c in pairs:
        if out[p] @ out[c] < 0:
            out[c] = -out[c]
    return out


PROPAGATION = Exercise(
    chapter=3, name="propagation", kind="warm-up", points=2, stub="my_propagate",
    summary=r"``my_propagate(P, N, pairs) -> N'`` (n, d): ``pairs`` lists the tree edges (parent, child) in "
            r"breadth-first order from the root (whose normal is already right); flip each child whose normal "
            r"disagrees (negative dot product) with its parent's, already oriented, normal. Return a copy.",
    reference=_ref_propagation, make_cases=_propagation_cases)


# ----------------------------------------------------------------------------- core: PCA normals

def _ref_pca_normals(P, k):
    return pca_normals(P, k=k)


def _unit_rows(N, shape):
    try:
        N = np.asarray(N, dtype=float)
    except (TypeError, ValueError):
        return None, f"returned a {type(N).__name__} that is not an array of normals; expected shape {shape}"
    if N.shape != shape:
        return None, f"returned normals of shape {N.shape}, expected {shape} (one unit normal per point)"
    if not np.all(np.isfinite(N)):
        return None, "returned NaN or inf normals"
    norms = np.linalg.norm(N, axis=1)
    bad = np.flatnonzero(np.abs(norms - 1) > 1e-8)
    if bad.size:
        return None, f"normal {bad[0]} has length {norms[bad[0]]:.6g}; expected unit normals"
    return N, None


def _compare_pca(got, expected):
    try:
        N, var = got
    except Exception:
        return f"is a {type(got).__name__}; expected a pair (N (n, d), variation (n,))"
    N_e, var_e = expected
    N, problem = _unit_rows(N, N_e.shape)
    if problem:
        return problem
    dots = np.abs(np.einsum("ij,ij->i", N, N_e))
    bad = np.flatnonzero(dots < 1 - 1e-6)
    if bad.size:
        i = int(bad[0])
        return (f"has {bad.size} of {len(N)} normals off the PCA direction; first point {i}: |n . n_ref| = "
                f"{dots[i]:.6f} (the eigenvector of the smallest eigenvalue of the scatter matrix of the k "
                f"nearest points, the point itself included)")
    problem = allclose(atol=1e-9, rtol=1e-6)(var, var_e)
    if problem is not None:
        return f"variation {problem} (lambda_0 / (lambda_0 + ... + lambda_{{d-1}}))"
    return None


def _pca_cases(hidden):
    out = [Case("unit sphere, 300 points, k=10", (_sphere(300, 30), 10)),
           Case("noisy sphere, 400 points, k=15", (_sphere(400, 31, noise=0.02), 15)),
           Case("height field, 300 points, k=8", (_height_field(300, 32), 8)),
           Case("2D ellipse, 120 points, k=6", (_ellipse(120, 33), 6)),
           Case("box surface (sharp edges), 400 points, k=12", (_box(400, 34), 12))]
    if hidden:
        out += [Case("torus, 500 points, k=10", (_torus(500, 35), 10)),
                Case("sphere of radius 100 at (1000, 0, 0), k=9", (_sphere(300, 36, center=(1e3, 0, 0), radius=100), 9)),
                Case("noisy sphere, k = 3 (= d)", (_sphere(200, 37, noise=0.01), 3))]
    return out


PCA_NORMALS = Exercise(
    chapter=3, name="pca_normals", kind="core", points=3,
    summary=r"``my_pca_normals(P, k) -> (N, variation)``: for every point of P (n, d) the PCA normal of its "
            r"neighbourhood, the k nearest points of P (the point itself included): N (n, d) unit eigenvectors "
            r"of the smallest eigenvalue of the neighbourhood's scatter matrix (either sign, §3.1), and the "
            r"surface variation :math:`\lambda_0 / \sum_j \lambda_j` (n,) (Pauly et al. 2002). Vectorised "
            r"over all points; a k-d tree (scipy.spatial.cKDTree) or brute force for the neighbours.",
    reference=_ref_pca_normals, make_cases=_pca_cases, compare=_compare_pca,
    reimplements=("geomlab.normal_estimation.pca_normals", "geomlab.normal_estimation.scatter_matrices",
                  "geomlab.normal_estimation.fit_plane", "geomlab.normal_estimation.orient_normals"))


# ----------------------------------------------------------------------------- core: oriented normals

def _ref_oriented_normals(P, k):
    """geomlab's oriented normals and the connected components of the k-NN graph (signs free per component)."""
    P = np.asarray(P, dtype=float)
    N = orient_normals(P, pca_normals(P, k=k)[0], k=k)
    n = len(P)
    _, idx = cKDTree(P).query(P, k + 1)
    G = sp.coo_matrix((np.ones(n * k), (np.repeat(np.arange(n), k), idx[:, 1:].ravel())), shape=(n, n))
    _, labels = csgraph.connected_components(G, directed=False)
    return N, labels


def _compare_oriented(got, expected):
    N_e, labels = expected
    N, problem = _unit_rows(got, N_e.shape)
    if problem:
        return problem
    dots = np.einsum("ij,ij->i", N, N_e)
    bad = np.flatnonzero(np.abs(dots) < 1 - 1e-6)
    if bad.size:
        i = int(bad[0])
        return (f"has {bad.size} of {len(N)} normals off the PCA direction; first point {i}: |n . n_ref| = "
                f"{abs(dots[i]):.6f} (PCA of the k nearest points, the point itself included)")
    for c in range(int(labels.max()) + 1):
        members = np.flatnonzero(labels == c)
        s = 1.0 if dots[members].sum() >= 0 else -1.0
        wrong = members[dots[members] * s < 0]
        if wrong.size:
            comp = f"component {c} of {int(labels.max()) + 1}" if labels.max() > 0 else "the cloud"
            return (f"orients {wrong.size} of the {members.size} points of {comp} against the rest (first: point "
                    f"{int(wrong[0])}); one sign per connected component is free, the rest must follow the "
                    f"propagation along the minimum spanning tree of the Riemannian graph")
    return None


def _oriented_cases(hidden):
    rng = np.random.default_rng(40)
    flat = np.c_[rng.random((150, 2)) * 2, np.zeros(150)]
    out = [Case("unit sphere, 400 points, k=10", (_sphere(400, 41), 10)),
           Case("two spheres (two components), k=10",
                (np.vstack([_sphere(250, 42), _sphere(250, 43, center=(3.0, 0, 0), radius=0.7)]), 10)),
           Case("height field (open surface), 400 points, k=10", (_height_field(400, 44), 10)),
           Case("box surface, 800 points, k=10 (flat faces: zero costs need the + 1e-9)", (_box(800, 7), 10)),
           Case("2D ellipse, 150 points, k=6", (_ellipse(150, 45), 6)),
           Case("sparse thin torus, 300 points, k=8 (needs the minimum spanning tree)", (_torus(300, 2, r=0.3), 8))]
    if hidden:
        out += [Case("sparse torus, 250 points, k=7", (_torus(250, 1), 7)),
                Case("sparse thin torus, 350 points, k=8", (_torus(350, 2, r=0.3), 8)),
                Case("flat square", (flat, 8)),
                Case("box surface, 500 points, k=8", (_box(500, 12), 8)),
                Case("noisy sphere, 500 points, k=12", (_sphere(500, 46, noise=0.01), 12))]
    return out


ORIENTED_NORMALS = Exercise(
    chapter=3, name="oriented_normals", kind="core", points=4,
    summary=r"``my_oriented_normals(P, k) -> N`` (n, d): consistently oriented normals of the cloud P (n, d) "
            r"(§3, Hoppe et al. 1992). (1) PCA normals of the k nearest points (the point itself included); "
            r"(2) the Riemannian graph: every point joined to its k nearest *other* points, symmetrised, edge cost "
            r":math:`1 - |n_i \cdot n_j| + 10^{-9}`; (3) its minimum spanning tree; (4) in every connected "
            r"component, from a root of your choice, walk the tree breadth-first and flip a child whose normal "
            r"has a negative dot product with its (already oriented) parent's. Checked per point up to one sign "
            r"per connected component of the k-NN graph.",
    reference=_ref_oriented_normals, make_cases=_oriented_cases, compare=_compare_oriented,
    reimplements=("geomlab.normal_estimation.pca_normals", "geomlab.normal_estimation.orient_normals",
                  "geomlab.normal_estimation.scatter_matrices", "geomlab.normal_estimation.fit_plane",
                  "geomlab.normal_estimation.orient_towards"),
    forbids=("scipy.sparse.csgraph",))


EXERCISES = (CENTROID_AND_SCATTER, PLANE_NORMAL, PROPAGATION, PCA_NORMALS, ORIENTED_NORMALS)
cases = case_lookup(EXERCISES)
check_centroid_and_scatter = CENTROID_AND_SCATTER.checker()
check_plane_normal = PLANE_NORMAL.checker()
check_propagation = PROPAGATION.checker()
check_pca_normals = PCA_NORMALS.checker()
check_oriented_normals = ORIENTED_NORMALS.checker()
