r"""Discrete Laplace–Beltrami operators (chapter 9).

Sign convention (used everywhere in geomlab, as in the course notes §9.7):
the weight matrix ``L_w`` returned by :func:`cotan_laplacian` and
:func:`uniform_laplacian` is symmetric **negative semi-definite**, with
``L_w @ ones == 0``; the Laplace–Beltrami operator is ``L = M^{-1} L_w`` with
the diagonal mass matrix ``M`` of :func:`mass_matrix`.  On a sphere of radius
r, ``L x = -2 H n`` with outward normal ``n`` and ``H = 1/r``.
"""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from ._validate import as_choice, as_faces, check_mesh
from .ddg import cotangents, vertex_areas

__all__ = ["cotan_laplacian", "uniform_laplacian", "mass_matrix"]


def _assemble(rows, cols, w, n) -> sp.csr_matrix:
    """Symmetric matrix with off-diagonal weights ``w`` on (rows, cols) and rows summing to 0."""
    W = sp.coo_matrix((np.concatenate([w, w]), (np.concatenate([rows, cols]), np.concatenate([cols, rows]))),
                      shape=(n, n)).tocsr()
    W.sum_duplicates()
    d = np.asarray(W.sum(axis=1)).ravel()
    return (W - sp.diags(d)).tocsr()


def cotan_laplacian(V, F) -> sp.csr_matrix:
    r"""Cotangent weight matrix ``L_w`` (§9.6), negative semi-definite.

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int

    Returns
    -------
    L_w : (n, n) scipy.sparse.csr_matrix
        Off-diagonal :math:`(L_w)_{ij} = \tfrac12(\cot\alpha_{ij} + \cot\beta_{ij})`
        for every edge ij (one term on boundary edges), diagonal
        :math:`-\sum_{j} (L_w)_{ij}`.  The same matrix as libigl's ``cotmatrix``.

    Notes
    -----
    For a piecewise-linear function :math:`u`, :math:`u^T L_w u = -\int_S \|\nabla u\|^2`
    (the Dirichlet energy), hence symmetric and negative semi-definite.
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
    V, F = check_mesh(V, F)
    cot = cotangents(V, F)
    # corner i weights the opposite edge (F[:, i+1], F[:, i+2])
    rows = np.roll(F, -1, axis=1).ravel()
    cols = np.roll(F, -2, axis=1).ravel()
    return _assemble(rows, cols, 0.5 * cot.ravel(), V.shape[0])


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
        (not symmetric; isolated vertices give zero rows).

    Returns
    -------
    L : (n, n) scipy.sparse.csr_matrix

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
    e = np.unique(e, axis=0)
    L = _assemble(e[:, 0], e[:, 1], np.ones(len(e)), n)
    if normalized:
        deg = -L.diagonal()
        inv = np.divide(1.0, deg, out=np.zeros_like(deg), where=deg > 0)
        L = (sp.diags(inv) @ L).tocsr()
    return L


def mass_matrix(V, F, *, kind: str = "mixed") -> sp.csr_matrix:
    r"""Diagonal (lumped) mass matrix ``M = diag(A_i)`` (§9.7).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    kind : {"barycentric", "voronoi", "mixed"}
        Which dual-cell area (see :func:`geomlab.ddg.vertex_areas`); "mixed" is
        the default and is what libigl calls ``MASSMATRIX_TYPE_VORONOI``.

    Returns
    -------
    M : (n, n) scipy.sparse.csr_matrix, diagonal; its trace is the surface area.

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]]); F = np.array([[0, 1, 2]])
    >>> float(mass_matrix(V, F).diagonal().sum())
    0.5
    """
    V, F = check_mesh(V, F)
    as_choice(kind, ("barycentric", "voronoi", "mixed"), name="kind")
    return sp.diags(vertex_areas(V, F, kind=kind)).tocsr()
