"""Exercise checkers for chapter 3 (normal estimation)."""
from __future__ import annotations

import numpy as np

from ..normal_estimation import fit_plane, orient_normals, pca_normals
from ._checker import Case, check_function

__all__ = ["check_centroid_and_scatter", "check_plane_normal", "check_propagation"]


def _clouds():
    rng = np.random.default_rng(3)
    plane = np.c_[rng.random((40, 2)), 0.02 * rng.standard_normal(40)]
    tilted = plane @ np.linalg.qr(rng.normal(size=(3, 3)))[0].T + [1.0, 2.0, -1.0]
    line2d = np.c_[np.linspace(0, 1, 30), 0.5 * np.linspace(0, 1, 30) + 0.01 * rng.standard_normal(30)]
    blob = rng.normal(size=(25, 3)) * [3.0, 1.0, 0.2]
    return [("noisy plane", plane), ("tilted plane", tilted), ("2D line", line2d), ("flat blob", blob)]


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
    if not np.allclose(c, expected[0], atol=1e-10):
        return "has the wrong centroid"
    if not np.allclose(S, expected[1], atol=1e-9):
        return "has the wrong scatter matrix (did you subtract the centroid? S = Y^T Y, d x d)"
    return None


def check_centroid_and_scatter(student):
    """``student(X) -> (m, S)``: centroid (d,) and scatter matrix (d, d) of points X (n, d)."""
    return check_function(student, _ref_scatter, [Case(n, (X,)) for n, X in _clouds()],
                          name="centroid and scatter matrix", compare=_compare_pairs)


def _compare_up_to_sign(got, expected):
    g = np.asarray(got, dtype=float)
    if g.shape != expected.shape:
        return f"returned shape {g.shape}, expected {expected.shape}"
    if abs(np.linalg.norm(g) - 1) > 1e-8:
        return f"is not a unit vector (norm {np.linalg.norm(g):.6g})"
    if abs(abs(g @ expected) - 1) > 1e-8:
        return f"is not the plane normal ±{np.round(expected, 6).tolist()} (smallest eigenvalue!)"
    return None


def check_plane_normal(student):
    """``student(X) -> n``: unit normal of the least-squares plane through X (sign free)."""
    return check_function(student, lambda X: fit_plane(X)[1], [Case(n, (X,)) for n, X in _clouds()],
                          name="PCA plane normal", compare=_compare_up_to_sign)


def _sphere(n, seed):
    rng = np.random.default_rng(seed)
    X = rng.normal(size=(n, 3))
    X /= np.linalg.norm(X, axis=1, keepdims=True)
    N = pca_normals(X, k=12)[0] * rng.choice([-1.0, 1.0], size=(n, 1))
    return X, N


def check_propagation(student):
    """``student(P, N, parent_order)`` flips normals along a tree.

    ``parent_order`` is a list of ``(parent, child)`` pairs in BFS order from the
    root (whose normal is already correct). Return the oriented copy of N.
    """
    from scipy.sparse import csgraph
    from scipy.spatial import cKDTree
    import scipy.sparse as sp

    cases = []
    for n, seed in ((300, 0), (800, 1)):
        P, N = _sphere(n, seed)
        N[np.argmax(P[:, 2])] *= np.sign(N[np.argmax(P[:, 2]), 2])
        _, idx = cKDTree(P).query(P, 9)
        rows = np.repeat(np.arange(n), 8)
        G = sp.coo_matrix((1.0 - np.abs(np.einsum("ij,ij->i", N[rows], N[idx[:, 1:].ravel()])) + 1e-9,
                           (rows, idx[:, 1:].ravel())), shape=(n, n)).tocsr()
        T = csgraph.minimum_spanning_tree(G.maximum(G.T))
        order, pred = csgraph.breadth_first_order(T + T.T, int(np.argmax(P[:, 2])), directed=False)
        pairs = [(int(pred[v]), int(v)) for v in order[1:]]
        cases.append(Case(f"sphere, {n} points", (P, N, pairs)))

    def reference(P, N, pairs):
        out = N.copy()
        for p, c in pairs:
            if out[p] @ out[c] < 0:
                out[c] = -out[c]
        return out

    return check_function(student, reference, cases, name="orientation propagation")
