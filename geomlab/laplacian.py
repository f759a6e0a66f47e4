r"""Discrete Laplace–Beltrami operators, gradient and divergence (chapter 9).

Sign convention (used everywhere in geomlab, as in the course notes §9.7):
the weight matrix ``L_w`` returned by :func:`cotan_laplacian` and
:func:`uniform_laplacian` is symmetric **negative semi-definite**, with
``L_w @ ones == 0``; the Laplace–Beltrami operator is ``L = M^{-1} L_w`` with
the diagonal mass matrix ``M`` of :func:`mass_matrix`.  On a sphere of radius
r, ``L x = -2 H n`` with outward normal ``n`` and ``H = 1/r``.

Gradient and divergence
-----------------------
:func:`gradient` is the (3m, n) matrix ``G`` mapping vertex values of a
piecewise-linear (PL) function to its constant gradient on every face.  Rows
are **stacked by coordinate**: rows ``0..m-1`` are the x components of all
faces, ``m..2m-1`` the y components, ``2m..3m-1`` the z components (the same
layout as libigl's ``grad``); ``(G @ u).reshape(3, m).T`` is the (m, 3) array
of face gradients.  :func:`divergence` is the *integrated* divergence
``D = -G^T diag(A, A, A)`` (n, 3m), so that

.. math::  L_w = D\,G = -G^T \operatorname{diag}(A)\, G ,

i.e. the discrete version of :math:`\Delta = \operatorname{div}\nabla` and of
:math:`\int (\operatorname{div} X) u = -\int X\cdot\nabla u`.

Degenerate triangles
--------------------
No function here returns inf or NaN.  Zero-area faces get cotangent weight
0 and nearly degenerate faces have their three cotangents scaled together
below ``COT_CLAMP`` (exactly as :func:`geomlab.ddg.cotangents`), so ``L_w``
stays finite and negative semi-definite; the gradient of a PL function on a
zero-area face is defined as zero (such a face carries no area, so the
Dirichlet energy ignores it and ``L_w = -G^T A G`` holds; only scaled faces
deviate).  :func:`laplace_beltrami` needs ``M^{-1}`` and raises
``ValueError`` when a referenced vertex has zero dual area.

Non-manifold meshes and unreferenced vertices
---------------------------------------------
Manifoldness is not required by these assemblies: ``L_w``, ``M``, ``G`` and
``D`` are sums over faces, exactly like libigl's ``cotmatrix``,
``massmatrix`` and ``grad``, so a pinched vertex or an edge with three or
more faces (a fin, Suzanne's 4-face edge) collects the terms of all its
faces; ``L_w`` stays symmetric, negative semi-definite with ``L_w 1 = 0``.
Vertices no face uses have zero rows and columns in ``L_w`` and in
:func:`laplace_beltrami`, and zero mass.

Intrinsic Delaunay (beyond the notes)
-------------------------------------
``cotan_laplacian(V, F, intrinsic_delaunay=True)`` and
``laplacian_and_mass(..., intrinsic_delaunay=True)`` assemble the same
formulas on the intrinsic Delaunay triangulation of the surface
(:mod:`geomlab.intrinsic`): all interior weights become non-negative, the
surface and its area are unchanged.  Consumers choose it with
``laplacian="intrinsic_delaunay"`` (heat method, smoothing, the geodesic widget).
"""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from ._validate import as_choice, as_faces, check_mesh
from ._triangle_geometry import face_geometry, hat_gradients_and_areas, vertex_mass
from ._triangle_geometry import symmetric_from_faces as _symmetric_from_faces
from .intrinsic import intrinsic_delaunay_laplacian

__all__ = [
    "cotan_laplacian",
    "uniform_laplacian",
    "mass_matrix",
    "laplacian_and_mass",
    "laplace_beltrami",
    "gradient",
    "divergence",
    "mean_curvature_normal",
]

_KINDS = ("barycentric", "voronoi", "mixed")


# ----------------------------------------------------------------------------- assembly helpers

def _diag(d) -> sp.csr_matrix:
    n = d.shape[0]
    return sp.csr_matrix((d, np.arange(n), np.arange(n + 1)), shape=(n, n))


# ----------------------------------------------------------------------------- Laplacians

def _flag(x, name):
    if not isinstance(x, (bool, np.bool_)):
        raise ValueError(f"{name}: expected True or False, got {x!r}")
    return bool(x)


def cotan_laplacian(V, F, *, intrinsic_delaunay: bool = False) -> sp.csr_matrix:
    r"""Cotangent weight matrix ``L_w`` (§9.6), negative semi-definite.

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    intrinsic_delaunay : bool
        If True, the cotangent weights of the intrinsic Delaunay triangulation
        (Fisher et al. 2007; :func:`geomlab.intrinsic.intrinsic_delaunay_laplacian`):
        same surface, every interior weight :math:`\ge 0`.  Equal to the
        default on meshes whose edges are all Delaunay already.

    Returns
    -------
    L_w : (n, n) scipy.sparse.csr_matrix
        Off-diagonal :math:`(L_w)_{ij} = \tfrac12(\cot\alpha_{ij} + \cot\beta_{ij})`
        for every edge ij (one term on boundary edges), diagonal
        :math:`-\sum_{j} (L_w)_{ij}`.  The same matrix as libigl's ``cotmatrix``.

    Raises
    ------
    ValueError
        Bad ``V``/``F`` (shape, dtype, NaN, index out of range, repeated vertex in a face).

    Notes
    -----
    For a piecewise-linear function :math:`u`, :math:`u^T L_w u = -\int_S \|\nabla u\|^2`
    (twice the Dirichlet energy), hence symmetric and negative semi-definite;
    equivalently :math:`L_w = -G^T \operatorname{diag}(A) G` (see :func:`gradient`).
    Cotangents of degenerate faces are clamped (see :func:`geomlab.ddg.cotangents`).

    References
    ----------
    U. Pinkall, K. Polthier, "Computing Discrete Minimal Surfaces and Their
    Conjugates", Experimental Mathematics 2(1), 1993.

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]]); F = np.array([[0, 1, 2]])
    >>> cotan_laplacian(V, F).toarray().round(3)
    array([[-1. ,  0.5,  0.5],
           [ 0.5, -0.5,  0. ],
           [ 0.5,  0. , -0.5]])
    """
    if _flag(intrinsic_delaunay, "intrinsic_delaunay"):
        return intrinsic_delaunay_laplacian(V, F)[0]
    V, F = check_mesh(V, F)
    FT, sq, dbl, cot, dot = face_geometry(V, F)
    return _symmetric_from_faces(FT, 0.5 * cot, V.shape[0])


def uniform_laplacian(F, *, n_vertices: int | None = None, normalized: bool = False) -> sp.csr_matrix:
    r"""Uniform (graph) Laplacian (§9.5), negative semi-definite.

    Parameters
    ----------
    F : (m, 3) ndarray of int
    n_vertices : int, optional
        Number of vertices (default ``F.max() + 1``).
    normalized : bool
        If False (default) the symmetric graph Laplacian ``A - D`` (1 on every
        edge, minus the valence on the diagonal).  If True the umbrella
        operator :math:`D^{-1}(A - D)` of the notes,
        :math:`\Delta f_i = \frac1{|N_i|}\sum_{j\in N_i}(f_j - f_i)`
        (not symmetric; isolated vertices give zero rows).  In the
        ``L = M^{-1} L_w`` form the umbrella operator is ``L_w = A - D`` with
        the "mass" ``M = D`` (valences).

    Returns
    -------
    L : (n, n) scipy.sparse.csr_matrix

    Raises
    ------
    ValueError
        Bad ``F`` (not integer, wrong shape, negative or out-of-range index, repeated vertex).

    Notes
    -----
    It ignores the geometry: on a flat but irregular mesh :math:`L_u x \ne 0`
    although the surface has no curvature (course notes §9.5).

    References
    ----------
    G. Taubin, "A Signal Processing Approach to Fair Surface Design", SIGGRAPH 1995.

    Examples
    --------
    >>> import numpy as np
    >>> uniform_laplacian(np.array([[0, 1, 2]])).toarray()
    array([[-2.,  1.,  1.],
           [ 1., -2.,  1.],
           [ 1.,  1., -2.]])
    """
    F = as_faces(F, n_vertices=n_vertices)
    n = int(F.max()) + 1 if n_vertices is None else int(n_vertices)
    e = np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
    e = np.unique(e[:, 0] * n + e[:, 1])
    i, j = e // n, e % n
    A = sp.coo_matrix((np.ones(2 * len(e)), (np.concatenate([i, j]), np.concatenate([j, i]))),
                      shape=(n, n)).tocsr()
    deg = np.asarray(A.sum(axis=1)).ravel()
    L = (A - _diag(deg)).tocsr()
    if normalized:
        inv = np.divide(1.0, deg, out=np.zeros_like(deg), where=deg > 0)
        L = (_diag(inv) @ L).tocsr()
    return L


def mass_matrix(V, F, *, kind: str = "mixed") -> sp.csr_matrix:
    r"""Diagonal (lumped) mass matrix ``M = diag(A_i)`` (§9.7).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    kind : {"barycentric", "voronoi", "mixed"}
        Which dual-cell area (see :func:`geomlab.ddg.vertex_areas`):
        a third of each incident face; the pure circumcentric Voronoi cell
        (can be negative near obtuse triangles); Meyer et al.'s mixed cell
        (the default, what libigl calls ``MASSMATRIX_TYPE_VORONOI``).

    Returns
    -------
    M : (n, n) scipy.sparse.csr_matrix, diagonal; its trace is the surface area.
        Unreferenced vertices get 0.

    Raises
    ------
    ValueError
        Bad ``V``/``F``, or ``kind`` not one of the three names.

    Notes
    -----
    Voronoi corner area of corner i in face ijk:
    :math:`\tfrac18(\|e_{ij}\|^2\cot\gamma_k + \|e_{ik}\|^2\cot\gamma_j)`.

    References
    ----------
    M. Meyer, M. Desbrun, P. Schröder, A. H. Barr, "Discrete
    Differential-Geometry Operators for Triangulated 2-Manifolds", VisMath 2002.

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]]); F = np.array([[0, 1, 2]])
    >>> float(mass_matrix(V, F).diagonal().sum())
    0.5
    """
    V, F = check_mesh(V, F)
    as_choice(kind, _KINDS, name="kind")
    FT, sq, dbl, cot, dot = face_geometry(V, F)
    return _diag(vertex_mass(FT, sq, dbl, cot, dot, V.shape[0], kind))


def laplacian_and_mass(V, F, *, kind: str = "mixed",
                       intrinsic_delaunay: bool = False) -> tuple[sp.csr_matrix, sp.csr_matrix]:
    r"""Both ``L_w`` (cotangent) and ``M`` in one pass over the faces (§9.7).

    Equal to ``(cotan_laplacian(V, F), mass_matrix(V, F, kind=kind))`` but
    validates and computes the face geometry once.

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    kind : {"barycentric", "voronoi", "mixed"}
    intrinsic_delaunay : bool
        If True, both matrices of the intrinsic Delaunay triangulation (the
        mass of ``kind`` computed on the intrinsic triangles; same total area).

    Returns
    -------
    L_w : (n, n) csr_matrix
    M : (n, n) csr_matrix, diagonal

    Raises
    ------
    ValueError
        Bad ``V``/``F`` or ``kind``.

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]]); F = np.array([[0, 1, 2]])
    >>> Lw, M = laplacian_and_mass(V, F)
    >>> float(abs(Lw @ np.ones(3)).max()), float(M.sum())
    (0.0, 0.5)
    """
    as_choice(kind, _KINDS, name="kind")
    if _flag(intrinsic_delaunay, "intrinsic_delaunay"):
        return intrinsic_delaunay_laplacian(V, F, kind=kind)
    V, F = check_mesh(V, F)
    FT, sq, dbl, cot, dot = face_geometry(V, F)
    n = V.shape[0]
    return _symmetric_from_faces(FT, 0.5 * cot, n), _diag(vertex_mass(FT, sq, dbl, cot, dot, n, kind))


def laplace_beltrami(V, F, *, kind: str = "mixed") -> sp.csr_matrix:
    r"""The discrete Laplace–Beltrami operator ``L = M^{-1} L_w`` (§9.7).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    kind : {"barycentric", "voronoi", "mixed"}
        Mass matrix (see :func:`mass_matrix`).

    Returns
    -------
    L : (n, n) csr_matrix
        Not symmetric.  ``(L u)_i`` approximates :math:`\Delta u(v_i)`.
        Rows (and columns) of unreferenced vertices are zero.

    Raises
    ------
    ValueError
        Bad ``V``/``F``/``kind``; a referenced vertex with zero or negative
        dual area (surrounded only by degenerate faces, or a negative pure
        Voronoi cell): ``M^{-1}`` would be inf.

    Notes
    -----
    To *solve* :math:`L x = b` use the symmetric system :math:`L_w x = M b`
    (course notes §9.7.1) — see :func:`geomlab.functions.solve_poisson`.

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]]); F = np.array([[0, 1, 2]])
    >>> laplace_beltrami(V, F).toarray().round(2)
    array([[-4.,  2.,  2.],
           [ 4., -4.,  0.],
           [ 4.,  0., -4.]])
    """
    Lw, M = laplacian_and_mass(V, F, kind=kind)
    a = M.diagonal()
    bad = ~(a > 0)
    if bad.any():
        used = np.zeros(a.shape[0], dtype=bool)
        used[np.asarray(F, dtype=np.int64).ravel()] = True
        bad = np.flatnonzero(bad & used)
        if bad.size:
            raise ValueError(f"V, F: vertex/vertices {bad[:10].tolist()} have dual area {a[bad[:10]].tolist()} "
                             "(only degenerate faces, or a negative Voronoi cell); "
                             "expected positive vertex areas to form M^-1 L_w")
        a = np.where(used, a, 1.0)                      # unreferenced: zero rows of L_w stay zero
    return (_diag(1.0 / a) @ Lw).tocsr()


def mean_curvature_normal(V, F) -> np.ndarray:
    r"""Mean-curvature normal :math:`H\mathbf n = -\tfrac12 L\mathbf x` per vertex (§9.8).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int

    Returns
    -------
    Hn : (n, 3) ndarray of float
        :math:`|H| = \|L x\| / 2`; with outward normals ``H > 0`` on a sphere,
        so ``Hn`` points outward there (``L x`` points to the centre).
        Boundary vertices carry the boundary-curve term and are not meaningful.

    Raises
    ------
    ValueError
        As :func:`laplace_beltrami` (zero dual area).

    References
    ----------
    Meyer, Desbrun, Schröder, Barr 2002 (see :func:`mass_matrix`).

    Examples
    --------
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(3, radius=2.0)
    >>> import numpy as np
    >>> bool(abs(np.linalg.norm(mean_curvature_normal(V, F), axis=1).mean() - 0.5) < 0.01)
    True
    """
    L = laplace_beltrami(V, F)
    return -0.5 * (L @ np.asarray(V, dtype=float))


# ----------------------------------------------------------------------------- gradient / divergence

def gradient(V, F) -> sp.csr_matrix:
    r"""Gradient operator of piecewise-linear functions, (3m, n) sparse (§9.4.4).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int

    Returns
    -------
    G : (3m, n) csr_matrix
        Rows stacked by coordinate: ``(G @ u)[c*m + f]`` is component ``c``
        (x, y, z) of :math:`\nabla u` on face ``f``; use
        ``(G @ u).reshape(3, m).T`` for an (m, 3) array.  Same layout as
        libigl's ``grad``.  Rows of zero-area faces are zero.

    Raises
    ------
    ValueError
        Bad ``V``/``F``.

    Notes
    -----
    On face ijk, :math:`\nabla u = \sum_{l\in\{i,j,k\}} u_l \nabla B_l` with
    :math:`\nabla B_i = \frac{(v_k - v_j)^\perp}{2A}` where :math:`\perp` is
    the counter-clockwise rotation by 90° in the face plane
    (:math:`w^\perp = N\times w`).  Every row sums to zero (gradient of a constant).

    References
    ----------
    M. Botsch, L. Kobbelt, M. Pauly, P. Alliez, B. Lévy, *Polygon Mesh
    Processing*, AK Peters 2010, §3.3.

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]]); F = np.array([[0, 1, 2]])
    >>> (gradient(V, F) @ np.array([0., 1, 0])).tolist()    # u = x
    [1.0, 0.0, 0.0]
    """
    V, F = check_mesh(V, F)
    Ghat, _ = hat_gradients_and_areas(V, F)
    m, n = F.shape[0], V.shape[0]
    rows = (np.arange(3)[:, None, None] * m + np.arange(m)[None, :, None]) + np.zeros((1, 1, 3), dtype=np.int64)
    cols = np.broadcast_to(F[None, :, :], (3, m, 3))
    vals = np.moveaxis(Ghat, 2, 0)                                 # (3 coords, m, 3 corners)
    return sp.coo_matrix((vals.ravel(), (rows.ravel(), cols.ravel())), shape=(3 * m, n)).tocsr()


def divergence(V, F) -> sp.csr_matrix:
    r"""Integrated divergence of per-face vector fields, (n, 3m) sparse (§9.6).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int

    Returns
    -------
    D : (n, 3m) csr_matrix
        ``D = -G^T diag(A, A, A)``: for a face field ``X`` stacked like the
        output of :func:`gradient` (``X_stacked = X.T.ravel()``),
        :math:`(D X)_i = -\sum_{f \ni i} A_f\, X_f\cdot\nabla B_i`, the
        divergence *integrated* over the dual cell of vertex i (divide by the
        vertex areas for point values).  Hence ``D @ G == L_w``.

    Raises
    ------
    ValueError
        Bad ``V``/``F``.

    Notes
    -----
    Discrete divergence theorem / integration by parts:
    :math:`\int_S (\operatorname{div} X)\, B_i = -\int_S X\cdot\nabla B_i`
    for the hat function :math:`B_i` of an interior vertex.

    References
    ----------
    K. Crane, C. Weischedel, M. Wardetzky, "Geodesics in Heat", ACM TOG 2013 (eq. 6).

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]]); F = np.array([[0, 1, 2]])
    >>> bool(abs(divergence(V, F) @ gradient(V, F) - cotan_laplacian(V, F)).max() < 1e-12)
    True
    """
    V, F = check_mesh(V, F)
    G = gradient(V, F)
    A = 0.5 * np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1)
    return (-(G.T @ _diag(np.tile(A, 3)))).tocsr()
