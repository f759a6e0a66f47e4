"""Reference solutions of chapter 1's exercises (instructors only; not shipped to students).

Each ``my_…`` function has the name of the notebook's stub.  They use numpy
only, never the geomlab function an exercise re-implements
(``tests/test_exercise_registry.py`` checks that).
"""
import numpy as np


def my_sphere_normal(r, u, v):
    u, v = np.asarray(u, float), np.asarray(v, float)
    su = r * np.stack([-np.sin(u) * np.cos(v), np.cos(u) * np.cos(v), np.zeros_like(u)], -1)
    sv = r * np.stack([-np.cos(u) * np.sin(v), -np.sin(u) * np.sin(v), np.cos(v)], -1)
    n = np.cross(su, sv)
    return n / np.linalg.norm(n, axis=-1, keepdims=True)


def my_implicit_torus(X, R, r):
    X = np.asarray(X, float)
    q = (X ** 2).sum(1) + R ** 2 - r ** 2
    return q ** 2 - 4 * R ** 2 * (X[:, 0] ** 2 + X[:, 1] ** 2)


def my_knn(P, q, k):
    d = np.linalg.norm(np.asarray(P, float) - np.asarray(q, float), axis=1)
    return np.argsort(d, kind="stable")[:k]


def my_smooth_union(a, b, k):
    a, b = np.asarray(a, float), np.asarray(b, float)
    h = np.clip(0.5 + 0.5 * (b - a) / k, 0.0, 1.0)
    return b + (a - b) * h - k * h * (1 - h)


def _csg_eval(X, S, tree):
    """Value (k,) and gradient (k, d) of the CSG tree at X."""
    if not isinstance(tree, tuple):
        c, r = S[int(tree), :-1], S[int(tree), -1]
        D = X - c
        return (D ** 2).sum(1) - r ** 2, 2 * D
    op, left, right = tree
    fa, ga = _csg_eval(X, S, left)
    fb, gb = _csg_eval(X, S, right)
    if op == "union":
        take_a = fa <= fb
    elif op == "intersection":
        take_a = fa >= fb
    elif op == "difference":
        fb, gb = -fb, -gb
        take_a = fa >= fb
    else:
        raise ValueError(f"tree: unknown operation {op!r}; expected union, intersection or difference")
    return np.where(take_a, fa, fb), np.where(take_a[:, None], ga, gb)


def my_csg(X, spheres, tree):
    X, S = np.asarray(X, float), np.asarray(spheres, float)
    f, g = _csg_eval(X, S, tree)
    return np.sign(f).astype(np.int64), np.abs(f) / np.linalg.norm(g, axis=1)


def my_knn_brute_force(P, Q, k):
    P, Q = np.asarray(P, float), np.asarray(Q, float)
    D = np.sqrt(((Q[:, None, :] - P[None, :, :]) ** 2).sum(-1))        # (q, n)
    idx = np.argsort(D, axis=1, kind="stable")[:, :k]                     # stable: ties keep index order
    return np.take_along_axis(D, idx, 1), idx
