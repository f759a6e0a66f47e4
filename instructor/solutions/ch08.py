"""Reference solutions of chapter 8's exercises (instructors only; not shipped to students).

numpy only; the core solutions never call the geomlab function they re-implement
(``my_mean_curvature_normal`` reuses ``my_mixed_voronoi_areas``, as a student would).
"""
import numpy as np


def _corners(V, F):
    """For every face and corner c: the vectors from corner c to the next two corners, (m, 3, 3) each."""
    P = np.asarray(V, float)[np.asarray(F)]                 # (m, 3 corners, 3 coords)
    a = np.roll(P, -1, axis=1) - P                          # to corner c+1
    b = np.roll(P, -2, axis=1) - P                          # to corner c+2
    return a, b


def my_angle_defect(V, F):
    a, b = _corners(V, F)
    theta = np.arctan2(np.linalg.norm(np.cross(a, b), axis=2), np.einsum("fci,fci->fc", a, b))
    total = np.bincount(np.asarray(F).ravel(), weights=theta.ravel(), minlength=len(V))
    return 2 * np.pi - total


def my_vertex_normals(V, F):
    V, F = np.asarray(V, float), np.asarray(F)
    C = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])       # 2 A n per face
    N = np.zeros_like(V)
    for c in range(3):
        np.add.at(N, F[:, c], C)
    return N / np.linalg.norm(N, axis=1, keepdims=True)


def my_volume(V, F):
    V, F = np.asarray(V, float), np.asarray(F)
    return float(np.einsum("ij,ij->", V[F[:, 0]], np.cross(V[F[:, 1]], V[F[:, 2]])) / 6.0)


def my_mixed_voronoi_areas(V, F):
    V, F = np.asarray(V, float), np.asarray(F)
    a, b = _corners(V, F)                                   # a: to corner c+1, b: to corner c+2
    dot = np.einsum("fci,fci->fc", a, b)                    # > 0 acute, < 0 obtuse at corner c
    area = 0.5 * np.linalg.norm(np.cross(a[:, 0], b[:, 0]), axis=1)     # (m,)
    cot = dot / (2 * area[:, None])                         # cot of the angle at each corner
    # Voronoi part of corner c: (|a|^2 cot(angle at c+2) + |b|^2 cot(angle at c+1)) / 8
    la2, lb2 = np.einsum("fci,fci->fc", a, a), np.einsum("fci,fci->fc", b, b)
    vor = (la2 * np.roll(cot, -2, axis=1) + lb2 * np.roll(cot, -1, axis=1)) / 8.0
    obtuse_face = (dot < 0).any(axis=1)
    rule = np.where(dot < 0, area[:, None] / 2, area[:, None] / 4)
    corner = np.where(obtuse_face[:, None], rule, vor)
    return np.bincount(F.ravel(), weights=corner.ravel(), minlength=len(V))


def my_mean_curvature_normal(V, F):
    V, F = np.asarray(V, float), np.asarray(F)
    a, b = _corners(V, F)
    dot = np.einsum("fci,fci->fc", a, b)
    cot = dot / np.linalg.norm(np.cross(a, b), axis=2)      # cot of the angle at corner c
    LX = np.zeros_like(V)                                   # sum_j (cot a + cot b)(x_i - x_j)
    for c in range(3):                                      # corner c faces the edge (c+1, c+2)
        i, j = F[:, (c + 1) % 3], F[:, (c + 2) % 3]
        d = cot[:, c, None] * (V[i] - V[j])
        np.add.at(LX, i, d)
        np.add.at(LX, j, -d)
    A = my_mixed_voronoi_areas(V, F)
    return np.divide(LX, 4 * A[:, None], out=np.zeros_like(LX), where=A[:, None] > 0)
