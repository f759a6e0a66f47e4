"""Reference solutions of chapter 7's exercises (instructors only; not shipped to students).

numpy only, plus ``surface.derivatives`` (the input's own partial derivatives); the core
solutions never call the geomlab function they re-implement.
"""
import numpy as np


def _dot(a, b):
    return np.einsum("...i,...i->...", a, b)


def my_first_fundamental_form(s_u, s_v):
    return _dot(s_u, s_u), _dot(s_u, s_v), _dot(s_v, s_v)


def my_normal_curvature(first, second, t):
    (E, F, G), (L, M, N), (a, b) = first, second, t
    return (L * a * a + 2 * M * a * b + N * b * b) / (E * a * a + 2 * F * a * b + G * b * b)


def my_gaussian_curvature_from_forms(first, second):
    (E, F, G), (L, M, N) = first, second
    return (L * N - M * M) / (E * G - F * F)


def my_mean_curvature_from_forms(first, second):
    (E, F, G), (L, M, N) = first, second
    return (E * N - 2 * F * M + G * L) / (2 * (E * G - F * F))


def my_principal_curvatures(surface, u, v):
    d = surface.derivatives(np.asarray(u, float), np.asarray(v, float))
    su, sv = d["s_u"], d["s_v"]
    c = np.cross(su, sv)
    n = c / np.linalg.norm(c, axis=-1, keepdims=True)
    I = np.stack([np.stack([_dot(su, su), _dot(su, sv)], -1), np.stack([_dot(su, sv), _dot(sv, sv)], -1)], -2)
    L, M, N = -_dot(d["s_uu"], n), -_dot(d["s_uv"], n), -_dot(d["s_vv"], n)
    II = np.stack([np.stack([L, M], -1), np.stack([M, N], -1)], -2)
    Sh = np.linalg.solve(I, II)                       # shape operator I^-1 II (not symmetric)
    lam, W = np.linalg.eig(Sh)                        # real eigenvalues: I^-1 II is self-adjoint in I
    lam, W = lam.real, W.real
    order = np.argsort(-lam, axis=-1)                 # k1 >= k2
    k = np.take_along_axis(lam, order, -1)
    W = np.take_along_axis(W, order[..., None, :], -1)
    J = np.stack([su, sv], -1)                        # (..., 3, 2)
    D = np.einsum("...ij,...jk->...ik", J, W)         # columns: J w1, J w2
    D = D / np.linalg.norm(D, axis=-2, keepdims=True)
    return k[..., 0], k[..., 1], D[..., 0], D[..., 1]


def my_surface_area(surface, domain):
    (a, b), (c, e) = domain
    x, w = np.polynomial.legendre.leggauss(48)
    uu = 0.5 * (b - a) * x + 0.5 * (a + b)
    vv = 0.5 * (e - c) * x + 0.5 * (c + e)
    U, W = np.meshgrid(uu, vv, indexing="ij")
    d = surface.derivatives(U, W)
    E, F, G = _dot(d["s_u"], d["s_u"]), _dot(d["s_u"], d["s_v"]), _dot(d["s_v"], d["s_v"])
    dA = np.sqrt(np.maximum(E * G - F * F, 0.0))
    return float(0.25 * (b - a) * (e - c) * (w @ dA @ w))
