"""Reference solutions of chapter 6's exercises (instructors only; not shipped to students).

numpy only; the core solutions never call the geomlab function they re-implement.
"""
import numpy as np


def my_polyline_length(P, closed):
    P = np.asarray(P, float)
    if closed:
        P = np.vstack([P, P[:1]])
    return float(np.sqrt((np.diff(P, axis=0) ** 2).sum(axis=1)).sum())


def _angles(a, b):
    """Signed angle from the rows of a to the rows of b (planar)."""
    return np.arctan2(a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0], (a * b).sum(axis=1))


def my_turning_angles(P):
    P = np.asarray(P, float)
    E = np.roll(P, -1, axis=0) - P                   # E[i] = p_{i+1} - p_i
    return _angles(np.roll(E, 1, axis=0), E)


def my_laplacian_step(P, lam):
    P = np.asarray(P, float)
    return P + lam * (0.5 * (np.roll(P, 1, axis=0) - P) + 0.5 * (np.roll(P, -1, axis=0) - P))


def my_discrete_curvature(P, closed):
    P = np.asarray(P, float)
    if closed:
        E = np.roll(P, -1, axis=0) - P
        a, b = np.roll(E, 1, axis=0), E
    else:
        E = np.diff(P, axis=0)
        a, b = E[:-1], E[1:]
    dual = 0.5 * (np.linalg.norm(a, axis=1) + np.linalg.norm(b, axis=1))
    return _angles(a, b) / dual


def my_curve_shortening_flow(P, h, iterations):
    X = np.array(P, dtype=float)
    for _ in range(iterations):
        E = np.roll(X, -1, axis=0) - X
        ell = np.linalg.norm(E, axis=1)
        T = E / ell[:, None]
        dual = 0.5 * (ell + np.roll(ell, 1))
        X = X + h * (T - np.roll(T, 1, axis=0)) / dual[:, None]
    return X
