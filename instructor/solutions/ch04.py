"""Reference solutions of chapter 4's exercises (instructors only; not shipped to students).

Each ``my_…`` function has the name of the notebook's stub.  They use numpy
and scipy only, never the geomlab function an exercise re-implements
(``tests/test_exercise_registry.py`` checks that).
"""
import numpy as np
from scipy.spatial import cKDTree


def my_case_index(values, level):
    return int(sum(1 << c for c in range(4) if values[c] < level))


def my_edge_crossing(pa, pb, fa, fb, level):
    t = (level - fa) / (fb - fa)
    return np.asarray(pa, float) + t * (np.asarray(pb, float) - np.asarray(pa, float))


def my_tangent_plane_sdf(P, N, X):
    P, N, X = (np.asarray(A, float) for A in (P, N, X))
    _, j = cKDTree(P).query(X)
    return np.einsum("ij,ij->i", X - P[j], N[j])


#: corner offsets, counter-clockwise from (i, j); edge e joins corner e and corner e + 1
_CORNERS = np.array([[0, 0], [1, 0], [1, 1], [0, 1]])
#: the edge pairs cut in each of the 16 cases (one pair per run of consecutive inside corners);
#: the saddles 5 and 10 cut off each inside corner separately
_TABLE = {1: [(3, 0)], 2: [(0, 1)], 3: [(3, 1)], 4: [(1, 2)], 5: [(3, 0), (1, 2)], 6: [(0, 2)], 7: [(3, 2)],
          8: [(2, 3)], 9: [(2, 0)], 10: [(0, 1), (2, 3)], 11: [(2, 1)], 12: [(1, 3)], 13: [(1, 0)], 14: [(0, 3)]}


def my_marching_squares(values, level):
    A = np.asarray(values, float)
    nx, ny = A.shape
    f = [A[:-1, :-1], A[1:, :-1], A[1:, 1:], A[:-1, 1:]]                  # corner values of every cell
    case = sum((f[c] < level).astype(int) << c for c in range(4))

    def crossing(cells, e):
        a, b = _CORNERS[e], _CORNERS[(e + 1) % 4]
        fa, fb = f[e][tuple(cells.T)], f[(e + 1) % 4][tuple(cells.T)]
        t = (level - fa) / (fb - fa)
        return cells + a + t[:, None] * (b - a)

    segments = []
    for c, pairs in _TABLE.items():
        cells = np.argwhere(case == c)
        for e0, e1 in pairs:
            segments.append(np.stack([crossing(cells, e0), crossing(cells, e1)], axis=1))
    return np.concatenate(segments) if segments else np.zeros((0, 2, 2))


def my_rbf_fit(P, N, epsilon):
    P, N = np.asarray(P, float), np.asarray(N, float)
    d = P.shape[1]
    C = np.stack([P, P + epsilon * N, P - epsilon * N], axis=1).reshape(-1, d)   # c_3i, c_3i+1, c_3i+2
    target = np.tile([0.0, epsilon, -epsilon], len(P))
    Phi = np.linalg.norm(C[:, None, :] - C[None, :, :], axis=2) ** 3
    Q = np.c_[np.ones(len(C)), C]
    A = np.block([[Phi, Q], [Q.T, np.zeros((d + 1, d + 1))]])
    sol = np.linalg.solve(A, np.r_[target, np.zeros(d + 1)])
    return sol[:len(C)], sol[len(C):]
