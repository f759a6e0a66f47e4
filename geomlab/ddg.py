"""Discrete differential geometry of triangle meshes (chapter 8).

Per-face and per-vertex quantities computed from ``V`` (n, 3) and ``F`` (m, 3):
areas, normals, angles, cotangents, vertex (dual-cell) areas.

Degenerate triangles
--------------------
Zero-area faces never produce NaN or inf: their normal is the zero vector,
their area 0, and cotangents are clamped to ``[-COT_CLAMP, COT_CLAMP]``
(angles within about 1e-6 rad of 0 or pi).  Functions that must divide by
an area say how they guard it.
"""
from __future__ import annotations

import numpy as np

from ._validate import as_choice, check_mesh

__all__ = [
    "COT_CLAMP",
    "face_areas",
    "face_normals",
    "corner_angles",
    "cotangents",
    "vertex_areas",
    "surface_area",
]

#: Largest absolute cotangent returned by :func:`cotangents` (angle ~1e-6 rad).
COT_CLAMP = 1e6


def _edge_vectors(V, F):
    """Edge vectors opposite each corner: ``E[:, i] = V[F[:, i+2]] - V[F[:, i+1]]``."""
    P = V[F]                                     # (m, 3, 3)
    return np.roll(P, -2, axis=1) - np.roll(P, -1, axis=1)


def face_areas(V, F) -> np.ndarray:
    r"""Area of every triangle (§8.2).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int

    Returns
    -------
    A : (m,) ndarray of float
        :math:`A_f = \tfrac12 \|(v_1 - v_0) \times (v_2 - v_0)\|`.

    Examples
    --------
    >>> import numpy as np
    >>> face_areas(np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]]), np.array([[0, 1, 2]]))
    array([0.5])
    """
    V, F = check_mesh(V, F)
    return 0.5 * np.linalg.norm(_face_cross(V, F), axis=1)


def _face_cross(V, F):
    return np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])


def face_normals(V, F, *, unit: bool = True) -> np.ndarray:
    r"""Normal of every triangle, oriented by the counter-clockwise vertex order (§8.3).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    unit : bool
        If True (default) unit normals; zero-area faces get the zero vector.
        If False the area-weighted normal :math:`(v_1-v_0)\times(v_2-v_0)`
        (length ``2 A_f``).

    Returns
    -------
    N : (m, 3) ndarray of float

    Examples
    --------
    >>> import numpy as np
    >>> face_normals(np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]]), np.array([[0, 1, 2]]))
    array([[0., 0., 1.]])
    """
    V, F = check_mesh(V, F)
    C = _face_cross(V, F)
    if not unit:
        return C
    nrm = np.linalg.norm(C, axis=1, keepdims=True)
    return np.divide(C, nrm, out=np.zeros_like(C), where=nrm > 0)


def corner_angles(V, F) -> np.ndarray:
    r"""Interior angle of every triangle at every corner.

    Returns
    -------
    theta : (m, 3) ndarray of float
        ``theta[f, i]`` is the angle at vertex ``F[f, i]``, in ``[0, pi]``;
        computed with ``atan2(|a x b|, a . b)`` which is accurate for tiny and
        near-straight angles.  The three angles of a face sum to pi
        (degenerate faces: 0, 0, pi or 0 where edges vanish).

    Examples
    --------
    >>> import numpy as np
    >>> np.degrees(corner_angles(np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]]), np.array([[0, 1, 2]]))).round(6)
    array([[90., 45., 45.]])
    """
    V, F = check_mesh(V, F)
    P = V[F]
    a = np.roll(P, -1, axis=1) - P               # to the next corner
    b = np.roll(P, -2, axis=1) - P               # to the previous corner
    return np.arctan2(np.linalg.norm(np.cross(a, b), axis=2), np.einsum("fij,fij->fi", a, b))


def cotangents(V, F) -> np.ndarray:
    r"""Cotangent of every corner angle, clamped to ``±COT_CLAMP``.

    Returns
    -------
    cot : (m, 3) ndarray of float
        ``cot[f, i] = cot(theta[f, i])``, the weight that corner ``i`` gives to
        the opposite edge ``(F[f, i+1], F[f, i+2])`` in the cotangent Laplacian.

    Notes
    -----
    :math:`\cot\theta = \frac{a\cdot b}{\|a\times b\|}`; faces of zero area
    give ``±COT_CLAMP`` (or 0 where an edge has zero length) instead of inf/NaN.
    """
    V, F = check_mesh(V, F)
    P = V[F]
    a = np.roll(P, -1, axis=1) - P
    b = np.roll(P, -2, axis=1) - P
    dot = np.einsum("fij,fij->fi", a, b)
    cross = np.linalg.norm(np.cross(a, b), axis=2)
    with np.errstate(divide="ignore", invalid="ignore"):
        cot = dot / cross
    cot = np.where(cross > 0, cot, np.sign(dot) * COT_CLAMP)
    return np.clip(cot, -COT_CLAMP, COT_CLAMP)


def vertex_areas(V, F, *, kind: str = "mixed") -> np.ndarray:
    r"""Area of the dual cell around each vertex (§8.2).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    kind : {"barycentric", "voronoi", "mixed"}
        ``"barycentric"``: a third of each incident face.
        ``"voronoi"``: the circumcentric Voronoi cell, per corner
        :math:`\tfrac18(\|e_{ij}\|^2\cot\gamma_k + \|e_{ik}\|^2\cot\gamma_j)`;
        negative contributions appear at obtuse triangles.
        ``"mixed"``: Meyer et al.'s mixed Voronoi cell: Voronoi for
        non-obtuse triangles, else half the face area to the obtuse corner and
        a quarter to the others. Always positive; the default.

    Returns
    -------
    A : (n,) ndarray of float
        Sums to the surface area (for all three kinds); 0 for unreferenced vertices.

    References
    ----------
    M. Meyer, M. Desbrun, P. Schröder, A. H. Barr, "Discrete
    Differential-Geometry Operators for Triangulated 2-Manifolds", VisMath 2002.

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]]); F = np.array([[0, 1, 2]])
    >>> vertex_areas(V, F, kind="barycentric").round(4)
    array([0.1667, 0.1667, 0.1667])
    """
    V, F = check_mesh(V, F)
    as_choice(kind, ("barycentric", "voronoi", "mixed"), name="kind")
    n = V.shape[0]
    area = face_areas(V, F)
    if kind == "barycentric":
        corner = np.repeat(area[:, None] / 3.0, 3, axis=1)
    else:
        E = _edge_vectors(V, F)
        sq = np.einsum("fij,fij->fi", E, E)      # squared length of the edge opposite corner i
        cot = cotangents(V, F)
        # corner i touches the edges opposite corners i+1 and i+2
        corner = (np.roll(sq, -1, axis=1) * np.roll(cot, -1, axis=1)
                  + np.roll(sq, -2, axis=1) * np.roll(cot, -2, axis=1)) / 8.0
        if kind == "mixed":
            theta = corner_angles(V, F)
            obtuse = theta > np.pi / 2
            any_obtuse = obtuse.any(axis=1)
            fallback = np.where(obtuse, area[:, None] / 2.0, area[:, None] / 4.0)
            corner = np.where(any_obtuse[:, None], fallback, corner)
    return np.bincount(F.ravel(), weights=corner.ravel(), minlength=n)


def surface_area(V, F) -> float:
    """Total area of the mesh, the sum of :func:`face_areas`.

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    >>> surface_area(V, np.array([[0, 1, 2], [0, 2, 3]]))
    1.0
    """
    return float(face_areas(V, F).sum())
