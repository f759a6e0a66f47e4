"""Reference solutions of chapter 13's exercises (instructors only; not shipped to students).

Each ``my_…`` function has the name of the notebook's stub.  They use numpy
only, never :mod:`geomlab.splines` (the core ones must not, and the checks
detect it).
"""
from math import comb

import numpy as np


def my_bernstein(n, i, t):
    return comb(n, i) * t ** i * (1 - t) ** (n - i)


def my_de_casteljau(P, t):
    b = np.array(P, dtype=float)
    while len(b) > 1:                                   # one level of affine averages per pass
        b = (1 - t) * b[:-1] + t * b[1:]
    return b[0]


def my_cox_de_boor(knots, i, p, t):
    U = np.asarray(knots, dtype=float)
    if p == 0:
        return float(U[i] <= t < U[i + 1])
    left = U[i + p] - U[i]
    right = U[i + p + 1] - U[i + 1]
    a = (t - U[i]) / left if left > 0 else 0.0          # 0/0 = 0
    b = (U[i + p + 1] - t) / right if right > 0 else 0.0
    return a * my_cox_de_boor(U, i, p - 1, t) + b * my_cox_de_boor(U, i + 1, p - 1, t)


def _find_span(U, p, n, u):
    """k with U[k] <= u < U[k+1]; at u = U[n] the last non-empty span (largest k with U[k] < U[k+1] = U[n])."""
    last = max(k for k in range(p, n) if U[k] < U[k + 1])
    return np.minimum(np.searchsorted(U, u, side="right") - 1, last)


def _boehm_once(P, U, p, u):
    n = len(P)
    k = int(_find_span(U, p, n, u))
    Q = np.empty((n + 1, P.shape[1]))
    Q[:k - p + 1] = P[:k - p + 1]
    Q[k + 1:] = P[k:]
    for i in range(k - p + 1, k + 1):
        a = (u - U[i]) / (U[i + p] - U[i])
        Q[i] = (1 - a) * P[i - 1] + a * P[i]
    return Q, np.concatenate([U[:k + 1], [u], U[k + 1:]])


def my_insert_knot(P, knots, p, u):
    return _boehm_once(np.asarray(P, dtype=float), np.asarray(knots, dtype=float), p, float(u))


def my_de_boor(P, knots, p, t):
    P, U, t = np.asarray(P, dtype=float), np.asarray(knots, dtype=float), np.asarray(t, dtype=float)
    n = len(P)
    k = _find_span(U, p, n, t)                              # (N,) span of every parameter
    D = P[k[:, None] - p + np.arange(p + 1)]           # (N, p + 1, d): d_{k-p}^0 .. d_k^0
    for r in range(1, p + 1):
        for j in range(p, r - 1, -1):                  # i = k - p + j, downwards so d_{i-1}^{r-1} is still there
            i = k - p + j
            alpha = ((t - U[i]) / (U[i + p - r + 1] - U[i]))[:, None]
            D[:, j] = (1 - alpha) * D[:, j - 1] + alpha * D[:, j]
    return D[:, p]


def my_boehm_insertion(P, knots, p, new_knots):
    Q, U = np.asarray(P, dtype=float), np.asarray(knots, dtype=float)
    for u in np.asarray(new_knots, dtype=float).ravel():
        Q, U = _boehm_once(Q, U, p, float(u))
    return Q, U
