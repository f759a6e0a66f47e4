r"""Per-triangle geometry shared by the modules of chapters 8 and 9 (no input checks).

:mod:`geomlab.ddg` (chapter 8), :mod:`geomlab.laplacian` and
:mod:`geomlab.functions` (chapter 9), :mod:`geomlab.intrinsic`,
:mod:`geomlab.curvature`, :mod:`geomlab.geodesics.heat`, the mesh generators and
the 3D viewer all need the same few per-face quantities.  They are computed here,
once, so that no module imports another one's insides and ``ddg`` /
``laplacian`` / ``curvature`` do not import each other in a circle.

Every function takes arrays that are already valid (``V`` (n, 3) float64,
``F`` (m, 3) int64 with indices in range): the public functions of
:mod:`geomlab.ddg` and :mod:`geomlab.laplacian` check their inputs and then call
these.  Degenerate faces never give NaN or inf (see :mod:`geomlab.ddg`).
"""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp

__all__ = ["COT_CLAMP", "face_normals", "kahan_corner_angles", "vertex_normals", "face_geometry",
           "vertex_mass", "symmetric_from_faces", "hat_gradients_and_areas", "integrated_divergence"]

#: Largest absolute cotangent returned by :func:`geomlab.ddg.cotangents` (angle ~1e-6 rad).
COT_CLAMP = 1e6


def face_normals(V, F, *, unit: bool = True) -> np.ndarray:
    r"""Face normals (m, 3) by the counter-clockwise vertex order (§8.3).

    ``unit=False``: :math:`(v_1 - v_0)\times(v_2 - v_0)` (length twice the area);
    ``unit=True``: normalised, the zero vector for a zero-area face.
    """
    C = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    if not unit:
        return C
    nrm = np.linalg.norm(C, axis=1, keepdims=True)
    return np.divide(C, nrm, out=np.zeros_like(C), where=nrm > 0)


def kahan_corner_angles(V, F) -> np.ndarray:
    r"""Corner angles (m, 3) by Kahan's formula :math:`2\operatorname{atan2}(\|\hat a - \hat b\|, \|\hat a + \hat b\|)`.

    Accurate for tiny and near-straight angles and about twice as fast as
    :func:`geomlab.ddg.corner_angles` (coordinate-major arrays); each face's angles
    sum to pi even for degenerate faces (a zero-length edge splits pi as pi/2, pi/2, 0).
    ``theta[f, i]`` is the angle at vertex ``F[f, i]``.
    """
    Vt = np.ascontiguousarray(V.T)
    X = [Vt[:, F[:, k]] for k in range(3)]                 # (3, m) corner positions
    U = []
    for k in range(3):                                     # unit edge vectors P[k+1] - P[k]
        e = X[(k + 1) % 3] - X[k]
        ln = np.sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2])
        np.divide(e, ln, out=e, where=ln > 0)
        U.append(e)
    out = np.empty((F.shape[0], 3))
    for k in range(3):                                     # corner k sees u_k and -u_{k-1}
        s_ = U[k] + U[k - 1]
        d_ = U[k] - U[k - 1]
        out[:, k] = np.arctan2(np.sqrt(s_[0] * s_[0] + s_[1] * s_[1] + s_[2] * s_[2]),
                               np.sqrt(d_[0] * d_[0] + d_[1] * d_[1] + d_[2] * d_[2]))
    out *= 2.0
    return out


def vertex_normals(V, F, *, weighting: str = "angle") -> np.ndarray:
    r"""Unit vertex normals (n, 3): weighted sums of the face normals, normalised (§8.3).

    ``weighting`` is ``"angle"`` (corner angle times unit face normal),
    ``"area"`` (the cross product, twice the area times the unit normal) or
    ``"uniform"`` (unit face normal).  A vertex whose sum vanishes (no faces, or
    normals that cancel) gets the zero vector.  The documented, checked entry
    point is :func:`geomlab.ddg.vertex_normals`.
    """
    n = V.shape[0]
    Vt = np.ascontiguousarray(V.T)
    X = [Vt[:, F[:, k]] for k in range(3)]                 # (3, m) corner positions
    a, b = X[1] - X[0], X[2] - X[0]
    C = np.stack([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])
    if weighting != "area":                                # unit face normals (0 for degenerate faces)
        ln = np.sqrt(C[0] * C[0] + C[1] * C[1] + C[2] * C[2])
        np.divide(C, ln, out=C, where=ln > 0)
        C[:, ln == 0] = 0.0
    if weighting == "angle":
        theta = kahan_corner_angles(V, F)
        idx = F.ravel()
        S = np.stack([np.bincount(idx, weights=(theta * C[c][:, None]).ravel(), minlength=n)
                      for c in range(3)], axis=1)
    else:
        S = np.stack([sum(np.bincount(F[:, k], weights=C[c], minlength=n) for k in range(3))
                      for c in range(3)], axis=1)
    nrm = np.sqrt(np.einsum("ij,ij->i", S, S))[:, None]
    return np.divide(S, nrm, out=np.zeros_like(S), where=nrm > 1e-300)


def face_geometry(V, F):
    """Face geometry in corner-major layout, computed once from the edge vectors.

    Returns ``FT`` (3, m) (the transposed faces), ``sq`` (3, m) squared length
    of the edge opposite each corner, ``dbl`` (m,) twice the face area,
    ``cot`` (3, m) cotangent of each corner angle and ``dot`` (3, m) the dot
    product of the two edges at the corner.  ``cot_i = (l_j^2 + l_k^2 - l_i^2) / (4A)``
    (law of cosines over twice the area), clamped like :func:`geomlab.ddg.cotangents`.
    The coordinate-major layout keeps every operation on contiguous length-m arrays.
    """
    FT = np.ascontiguousarray(F.T)
    Q = np.take(np.ascontiguousarray(V.T), FT, axis=1)          # (3 coords, 3 corners, m)
    E = np.empty_like(Q)                                        # E[:, i] = edge opposite corner i
    np.subtract(Q[:, 2], Q[:, 1], out=E[:, 0])
    np.subtract(Q[:, 0], Q[:, 2], out=E[:, 1])
    np.subtract(Q[:, 1], Q[:, 0], out=E[:, 2])
    sq = E[0] * E[0] + E[1] * E[1] + E[2] * E[2]               # (3, m)
    a, b = E[:, 2], E[:, 1]
    cx = a[1] * b[2] - a[2] * b[1]
    cy = a[2] * b[0] - a[0] * b[2]
    cz = a[0] * b[1] - a[1] * b[0]
    dbl = np.sqrt(cx * cx + cy * cy + cz * cz)                  # |e2 x e1| = 2A
    dot = 0.5 * (sq[0] + sq[1] + sq[2]) - sq                     # a.b at each corner
    with np.errstate(divide="ignore", invalid="ignore"):
        cot = np.where(dbl > 0, dot / np.where(dbl > 0, dbl, 1.0), 0.0)
    # A face's three cotangents define its Dirichlet form (positive semi-definite);
    # clamping them one by one could make it indefinite, so nearly degenerate faces are
    # scaled by one common factor, and zero-area faces get weight 0.
    peak = np.abs(cot).max(axis=0)
    big = peak > COT_CLAMP
    if big.any():
        cot[:, big] *= COT_CLAMP / peak[big]
    return FT, sq, dbl, cot, dot


def vertex_mass(FT, sq, dbl, cot, dot, n, kind):
    """Dual-cell areas (n,) of the given kind (``"barycentric"``, ``"voronoi"``, ``"mixed"``)
    from the output of :func:`face_geometry` (§8.2; see :func:`geomlab.ddg.vertex_areas`)."""
    area = 0.5 * dbl
    if kind == "barycentric":
        corner = np.broadcast_to(area / 3.0, (3, area.shape[0]))
    else:
        # corner i touches the edges opposite corners i+1 and i+2
        c_sq = sq * cot
        corner = (c_sq[[1, 2, 0]] + c_sq[[2, 0, 1]]) / 8.0
        if kind == "mixed":
            obtuse = dot < 0                              # angle > pi/2
            any_obtuse = obtuse.any(axis=0)
            if any_obtuse.any():
                ob = obtuse[:, any_obtuse]
                a = area[any_obtuse]
                corner[:, any_obtuse] = np.where(ob, a / 2.0, a / 4.0)
    return np.bincount(FT.ravel(), weights=np.ravel(corner), minlength=n)


def symmetric_from_faces(FT, w, n) -> sp.csr_matrix:
    """CSR matrix with ``w[i, f]`` on edge (F[f,i+1], F[f,i+2]) (both directions), rows summing to 0.

    One COO -> CSR conversion (which sums duplicate edge entries); the
    diagonal is computed with ``bincount`` and appended to the same COO.
    """
    idx = np.int32 if n < 2**31 - 1 else np.int64
    FT = FT.astype(idx, copy=False)
    I = FT[[1, 2, 0]].ravel()
    J = FT[[2, 0, 1]].ravel()
    wt = w.ravel()
    d = -(np.bincount(I, wt, n) + np.bincount(J, wt, n))
    ar = np.arange(n, dtype=idx)
    M = sp.coo_matrix((np.concatenate([wt, wt, d]),
                       (np.concatenate([I, J, ar]), np.concatenate([J, I, ar]))), shape=(n, n))
    return M.tocsr()


def hat_gradients_and_areas(V, F):
    r"""Per-face gradients of the three hat functions (m, 3, 3) and face areas (m,) (§9.4.4).

    :math:`\nabla B_i = (N \times e_i) / (2A)` with ``e_i`` the edge opposite
    corner i (counter-clockwise) and N the unit normal; zero on zero-area faces.
    """
    # coordinate-major (3 coords, 3 corners, m): every product below is on contiguous length-m
    # arrays, the arithmetic of np.cross and np.linalg.norm term by term (3.6x faster, same bits)
    Q = np.take(np.ascontiguousarray(V.T), np.ascontiguousarray(F.T), axis=1)
    E = np.empty_like(Q)                                        # E[:, i] = e_i = v_{i+2} - v_{i+1}
    np.subtract(Q[:, 2], Q[:, 1], out=E[:, 0])
    np.subtract(Q[:, 0], Q[:, 2], out=E[:, 1])
    np.subtract(Q[:, 1], Q[:, 0], out=E[:, 2])
    a, b = E[:, 2], Q[:, 2] - Q[:, 0]
    cx = a[1] * b[2] - a[2] * b[1]                              # C = (v1 - v0) x (v2 - v0) = 2A N
    cy = a[2] * b[0] - a[0] * b[2]
    cz = a[0] * b[1] - a[1] * b[0]
    dbl = np.sqrt(cx * cx + cy * cy + cz * cz)
    with np.errstate(divide="ignore", invalid="ignore"):
        s = np.where(dbl > 0, 1.0 / (dbl * dbl), 0.0)         # 1 / (2A)^2 ; N/(2A) = C/(2A)^2
    Ghat = np.empty((F.shape[0], 3, 3))
    for i in range(3):                                          # C x e_i, scaled
        ex, ey, ez = E[:, i]
        Ghat[:, i, 0] = (cy * ez - cz * ey) * s
        Ghat[:, i, 1] = (cz * ex - cx * ez) * s
        Ghat[:, i, 2] = (cx * ey - cy * ex) * s
    return Ghat, 0.5 * dbl


def integrated_divergence(G, A, F, X, n):
    r"""Integrated divergence (n,) of the face field ``X`` (m, 3) (§9.6).

    :math:`-\sum_{f \ni i} A_f\, X_f\cdot\nabla B_i` from the hat gradients ``G``
    (m, 3, 3) and face areas ``A`` (m,) of :func:`hat_gradients_and_areas`; the arithmetic of
    :func:`geomlab.functions.vertex_divergence`.
    """
    w = -A[:, None] * np.einsum("fic,fc->fi", G, X)
    return np.bincount(F.ravel(), weights=w.ravel(), minlength=n)
