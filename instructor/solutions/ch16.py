"""Reference solutions of chapter 16's exercises (instructors only; not shipped to students).

Each ``my_…`` function has the name of the notebook's stub.  The core
solutions use numpy and, for the Bézier curve, the ``midpoint`` function the
exercise hands in; never the geomlab function they re-implement.
"""
import numpy as np


def my_mesh_point_position(V, F, t, a, b):
    v0, v1, v2 = np.asarray(V, float)[np.asarray(F)[t]]
    return a * v0 + b * v1 + (1.0 - a - b) * v2


def my_agreement_point(D):
    D = np.asarray(D, float)
    A = np.array([D[0] - D[1], D[0] - D[2], [1.0, 1.0, 1.0]])
    return np.linalg.solve(A, np.array([0.0, 0.0, 1.0]))


def my_spherical_excess(a, b, c):
    a, b, c = (np.asarray(x, float) / np.linalg.norm(x) for x in (a, b, c))

    def angle(p, q, r):                                   # the angle at p between the great circles to q and r
        tq, tr = q - (p @ q) * p, r - (p @ r) * p
        return np.arctan2(np.linalg.norm(np.cross(tq, tr)), tq @ tr)

    return float(angle(a, b, c) + angle(b, c, a) + angle(c, a, b) - np.pi)


def my_midpoint_split(P):
    level = np.asarray(P, float)
    left, right = [level[0]], [level[-1]]
    while len(level) > 1:
        level = 0.5 * (level[:-1] + level[1:])
        left.append(level[0])
        right.append(level[-1])
    return np.array(left), np.array(right[::-1])


def my_geodesic_de_casteljau(control_points, depth, midpoint):
    ctrl = list(control_points)
    if depth == 0:
        return [ctrl[0], ctrl[-1]]
    left, right = [ctrl[0]], [ctrl[-1]]
    level = ctrl
    while len(level) > 1:
        level = [midpoint(level[i], level[i + 1]) for i in range(len(level) - 1)]
        left.append(level[0])
        right.append(level[-1])
    first = my_geodesic_de_casteljau(left, depth - 1, midpoint)
    second = my_geodesic_de_casteljau(right[::-1], depth - 1, midpoint)
    return first + second[1:]                            # the junction b_0^n once


def my_geodesic_circle(V, F, d, r):
    V, F, d = np.asarray(V, float), np.asarray(F), np.asarray(d, float)
    inside = d[F] < r                                    # (m, 3)
    crossed = inside.sum(axis=1) % 3 != 0                # some corners inside, some not
    f = np.flatnonzero(crossed)
    points = []
    for c in range(3):                                   # edge (c, c + 1) of every crossed face
        i, j = F[f, c], F[f, (c + 1) % 3]
        cut = inside[f, c] != inside[f, (c + 1) % 3]
        with np.errstate(invalid="ignore", divide="ignore"):
            lam = np.where(cut, (r - d[i]) / (d[j] - d[i]), np.nan)
        points.append((cut, V[i] + lam[:, None] * (V[j] - V[i])))
    cut = np.stack([p[0] for p in points], axis=1)        # (k, 3): exactly two True per row
    X = np.stack([p[1] for p in points], axis=1)          # (k, 3 edges, 3)
    order = np.argsort(~cut, axis=1, kind="stable")[:, :2]
    rows = np.arange(len(f))[:, None]
    return X[rows, order]                                 # (k, 2, 3)
