r"""The heat method for geodesic distance (§15.4.4).

Crane, Weischedel and Wardetzky's three steps, on a triangle mesh with the
cotangent Laplacian ``L_w`` (negative semi-definite, geomlab's convention)
and the lumped mass matrix ``M``:

1. integrate the heat flow for a time ``t``: :math:`(M - t L_w)\,u = \delta_\gamma`
   (one backward Euler step);
2. normalise the gradient, per face: :math:`X = -\nabla u / |\nabla u|`;
3. solve the Poisson equation :math:`L_w \phi = \nabla\cdot X` and shift
   :math:`\phi` so that it vanishes at the sources.

Both matrices are factorised once in :class:`HeatSolver` (the sparse :math:`LDL^T` of
:mod:`geomlab.sparse_ldl`, sharing one ordering and symbolic analysis; without numba
:func:`scipy.sparse.linalg.splu`); every
:meth:`HeatSolver.distance` call is then two triangular solves plus two
vectorised per-face passes.
"""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from .._triangle_geometry import face_geometry, symmetric_from_faces, vertex_mass
from .._triangle_geometry import hat_gradients_and_areas as _hat_gradients
from .._triangle_geometry import integrated_divergence as _divergence
from .._validate import as_choice, as_positive
from ..accel import compiled, numba_available
from ..functions import face_gradient, vertex_divergence
from ..intrinsic import intrinsic_delaunay
from ..linalg import cholesky_analysis, spd_solvers
from ._support import prepare_mesh

__all__ = ["HeatSolver", "heat_distance", "face_gradient", "vertex_divergence"]


# ----------------------------------------------------------------------------- solver

class HeatSolver:
    r"""Prefactored heat method (§15.4.4): build once, then ``.distance(sources)`` per query.

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
        Any triangle mesh, possibly with boundary, several connected
        components, unreferenced vertices and non-manifold edges or vertices
        (``L_w``, ``M``, gradient and divergence are sums over faces, so
        nothing needs a manifold; boundary vertices, for the Dirichlet part,
        are the ends of edges with exactly one face).
    t : float, optional
        Diffusion time, > 0.  Default :math:`h^2` with :math:`h` the mean
        edge length (Crane et al.'s recommendation, :math:`m = 1`).
    boundary : {"average", "neumann", "dirichlet"}
        Boundary condition of the heat step on meshes with boundary.
        Default ``"average"``: the mean of the Neumann and the Dirichlet
        (``u = 0`` on the boundary) solutions, which Crane et al. recommend
        (Neumann alone bends isolines towards the boundary, Dirichlet alone
        pulls them parallel to it).  The Poisson step always uses natural
        (Neumann) conditions.  Ignored on closed meshes.
    laplacian : {"cotan", "intrinsic_delaunay"}
        ``"intrinsic_delaunay"`` runs all three steps on the intrinsic Delaunay
        triangulation of the same surface (:func:`geomlab.intrinsic.intrinsic_delaunay`):
        its cotangent Laplacian, its barycentric mass, gradients and divergence on
        its triangles laid out in the plane.  Much more accurate on meshes with
        obtuse triangles (negative cotangent weights break the maximum
        principle, so the heat step has over- and undershoots); identical
        on meshes that are Delaunay already.  Sources (vertices or MeshPoints
        on the input faces) are unchanged.

    Attributes
    ----------
    t : float
    h : float
        Mean edge length.
    backend : str
        ``"ldl"`` (:mod:`geomlab.sparse_ldl`) or ``"scipy-splu"``.

    Raises
    ------
    ValueError
        Invalid mesh, ``t <= 0`` or an unknown ``boundary``.

    Notes
    -----
    Heat step :math:`(M - tL_w)u = \delta`, normalised field
    :math:`X = -\nabla u/|\nabla u|`, Poisson step :math:`L_w\phi = \nabla\cdot X`
    solved as :math:`(-L_w + \varepsilon M)\phi = -\nabla\cdot X` with a tiny
    :math:`\varepsilon` (the right-hand side has zero sum on every component,
    so the shift only fixes the additive constant).  Finally
    :math:`\phi \leftarrow \phi - \min_{s} c_s` per connected component, with
    :math:`c_s = \sum_i b_i\,(\phi(v_i) - |p_s - v_i|)` for a source
    :math:`p_s = \sum_i b_i v_i` in a face (:math:`c_s = \phi(s)` for a vertex
    source); components without a source get ``inf``.

    References
    ----------
    K. Crane, C. Weischedel, M. Wardetzky, "Geodesics in Heat: A New Approach to
    Computing Distance Based on Heat Flow", ACM Trans. Graph. 32(5), 2013.

    Examples
    --------
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(3)
    >>> d = HeatSolver(V, F).distance(0)
    >>> bool(abs(d.max() - np.pi) < 0.1)        # the antipode of vertex 0 is at distance pi
    True
    """

    def __init__(self, V, F, *, t=None, boundary: str = "average", laplacian: str = "cotan"):
        V, F, topo = prepare_mesh(V, F, edge_manifold=False)
        as_choice(boundary, ("average", "neumann", "dirichlet"), name="boundary")
        as_choice(laplacian, ("cotan", "intrinsic_delaunay"), name="laplacian")
        self.laplacian = laplacian
        self.V, self.F = V, F
        self.n = V.shape[0]
        self._topo = topo
        self.h = topo.h
        self.t = self.h ** 2 if t is None else as_positive(t, name="t")
        self.boundary = boundary
        if laplacian == "intrinsic_delaunay":
            T = intrinsic_delaunay(V, F)
            self._Fg = T.F                                   # faces of steps 2 and 3
            self._G, self._A = T.hat_gradients()
            self._Lw = T.laplacian()
            self._Mi = T.mass_matrix(kind="barycentric").diagonal()      # lumped: diagonal
        else:                     # (V, F) checked once by prepare_mesh: the unchecked per-face helpers
            self._Fg = F
            self._G, self._A = _hat_gradients(V, F)
            FT, sq, dbl, cot, dot = face_geometry(V, F)
            self._Lw = symmetric_from_faces(FT, 0.5 * cot, self.n)            # = cotan_laplacian(V, F)
            self._Mi = vertex_mass(FT, sq, dbl, cot, dot, self.n, "barycentric")
        self._labels = topo.labels
        self._single_component = bool(self.n) and not self._labels.any()   # every vertex in component 0
        self._boundary_vertices = topo.boundary_vertex
        self._Lw_diagonal = _diagonal_positions(self._Lw)
        Ld = self._Lw.diagonal() if self._Lw_diagonal is None else self._Lw.data[self._Lw_diagonal]
        lam = float(np.mean(-Ld) / max(np.mean(self._Mi), 1e-300))
        self._eps = 1e-10 * lam
        # unreferenced vertices have empty rows: a unit diagonal decouples them (distance inf)
        self._unreferenced = np.bincount(F.ravel(), minlength=self.n) == 0
        self._pad = self._unreferenced.astype(float)
        P = self._scaled_laplacian_plus_diagonal(-1.0, self._eps * self._Mi + self._pad)    # -L + eps M
        # M - tL_w and -L_w + eps M have one pattern: one ordering and symbolic analysis for both,
        # and the interior block keeps that order (geomlab.sparse_ldl)
        self._analysis = cholesky_analysis(P)
        self._poisson = None
        self._set_heat_solvers(poisson=P)

    def _scaled_laplacian_plus_diagonal(self, a, D):
        r"""``a L_w + diag(D)`` as a canonical CSR matrix: the entries of scipy's
        ``a * L_w + sp.diags(D)`` (exact zeros dropped), bit for bit.

        When ``L_w`` stores its whole diagonal (the cotangent Laplacian does), only its data
        array is scaled and shifted, in place of two or three scipy sums (each re-merging the
        patterns).
        """
        L, dpos = self._Lw, self._Lw_diagonal
        if dpos is None:
            return (a * L + sp.diags(D)).tocsr()
        data = a * L.data
        data[dpos] += D
        return _csr_drop_zeros(data, L.indices, L.indptr)

    # heat factorisation(s) depend on t only
    def _set_heat_solvers(self, poisson=None):
        A = self._scaled_laplacian_plus_diagonal(-self.t, self._Mi + self._pad)                  # M - t L
        bnd = self._boundary_vertices
        use_n = self.boundary in ("average", "neumann") or not bnd.any()
        use_d = self.boundary in ("average", "dirichlet") and bnd.any()
        shared = self._analysis
        if shared is not None and not shared.matches(A):
            shared = None
        jobs = {}                                        # factorized side by side (spd_solvers)
        if poisson is not None:
            jobs["poisson"] = (poisson, self._analysis)
        if use_n:
            jobs["neumann"] = (A, shared)
        if use_d:
            self._interior = np.flatnonzero(~bnd)
            if len(self._interior):
                Aii = _principal_submatrix(A, ~bnd)
                jobs["dirichlet"] = (Aii, None if shared is None else shared.submatrix(self._interior, Aii))
        built = dict(zip(jobs, spd_solvers([m for m, _ in jobs.values()], analyses=[a for _, a in jobs.values()])))
        if "poisson" in built:
            self._poisson = built["poisson"]
        self._heat_n = built.get("neumann")
        self._heat_d = built.get("dirichlet")
        self.backend = self._poisson.backend

    def set_t(self, t) -> None:
        """Change the diffusion time (refactors only the heat matrix)."""
        self.t = as_positive(t, name="t")
        self._set_heat_solvers()

    def heat(self, sources) -> np.ndarray:
        r"""Solution :math:`u` of the heat step :math:`(M - tL_w)u = \delta` (step 1), shape (n,).

        ``sources`` are vertex indices or MeshPoints; a MeshPoint spreads its
        unit of heat barycentrically over the corners of its face.
        """
        faces, bary, _ = self._topo.sources(sources, self.V, self.F)
        return self._heat(faces, bary)

    def _heat(self, faces, bary):
        delta = np.bincount(self.F[faces].ravel(), weights=bary.ravel(), minlength=self.n)
        parts = []
        if self._heat_n is not None:
            parts.append(self._heat_n.solve(delta))
        if self._heat_d is not None:
            ud = np.zeros(self.n)
            ud[self._interior] = self._heat_d.solve(delta[self._interior])
            parts.append(ud)
        return parts[0] if len(parts) == 1 else 0.5 * (parts[0] + parts[1])

    def distance(self, sources) -> np.ndarray:
        """Geodesic distance from ``sources`` at every vertex (steps 1–3), shape (n,).

        Parameters
        ----------
        sources : int, MeshPoint or sequence of them
            Vertex indices in ``[0, n)`` or MeshPoints (face, barycentric coordinates).

        Returns
        -------
        phi : (n,) ndarray of float
            Approximate distance to the nearest source; ``0`` at vertex sources,
            ``inf`` on connected components without a source (never NaN).
        """
        faces, bary, _ = self._topo.sources(sources, self.V, self.F)
        u = self._heat(faces, bary)
        u = u / max(float(np.abs(u).max()), 1e-300)     # only grad u / |grad u| is used: |u| ~ 1/h^2 must not overflow
        if numba_available():                           # steps 2 and 3's right-hand side in one pass
            div = compiled(_unit_gradient_divergence)(u, self._Fg, self._G, self._A, self.n)
        else:
            g = np.einsum("fi,fic->fc", u[self._Fg], self._G)
            nrm = np.linalg.norm(g, axis=1)
            X = -np.divide(g, nrm[:, None], out=np.zeros_like(g), where=nrm[:, None] > 0)
            div = _divergence(self._G, self._A, self._Fg, X, self.n)
        phi = self._shift(self._poisson.solve(-div), faces, bary)
        phi[self._unreferenced] = np.inf
        return phi

    def _shift(self, phi, faces, bary):
        # the constant makes phi agree (barycentric average) with the in-face Euclidean
        # distance |p - v_i| at the corners of each source face; for a vertex source it
        # is phi(source) itself
        P = self.V[self.F[faces]]
        pos = np.einsum("ki,kij->kj", bary, P)
        near = np.linalg.norm(P - pos[:, None, :], axis=2)
        at_src = np.einsum("ki,ki->k", bary, phi[self.F[faces]] - near)
        if self._single_component:                      # (the usual case: no masks)
            return phi - at_src.min()
        lab_src = self._labels[self.F[faces, 0]]
        out = np.full(self.n, np.inf)
        for c in np.unique(lab_src):
            mask = self._labels == c
            out[mask] = phi[mask] - at_src[lab_src == c].min()
        return out


def _diagonal_positions(A):
    """Positions (n,) of the diagonal entries in the data of the canonical CSR matrix ``A``, or
    None when some diagonal entry is not stored."""
    n = A.shape[0]
    rows = np.repeat(np.arange(n, dtype=A.indices.dtype), np.diff(A.indptr))
    pos = np.flatnonzero(A.indices == rows)
    return pos if len(pos) == n else None


def _csr_drop_zeros(data, indices, indptr):
    """The CSR matrix of these arrays (sorted, no duplicates) without its entries equal to 0."""
    n = len(indptr) - 1
    keep = data != 0
    if not keep.all():
        rows = np.repeat(np.arange(n), np.diff(indptr))
        ptr = np.zeros(n + 1, dtype=indptr.dtype)
        np.cumsum(np.bincount(rows[keep], minlength=n), out=ptr[1:])
        data, indices, indptr = data[keep], indices[keep], ptr
    out = sp.csr_matrix((data, indices.copy(), indptr.copy()), shape=(n, n))
    out.has_canonical_format = True                       # sorted, no duplicates: as given
    return out


def _principal_submatrix(A, keep):
    """``A[rows][:, rows]`` for the rows where the mask ``keep`` (n,) is true, of a canonical CSR ``A``,
    in one pass over its entries (as scipy's two fancy indexings, entry for entry)."""
    n, k = A.shape[0], int(np.count_nonzero(keep))
    new = np.full(n, -1, dtype=A.indices.dtype)
    new[keep] = np.arange(k, dtype=A.indices.dtype)
    col = new[A.indices]                                  # -1: a dropped column
    sel = np.repeat(keep, np.diff(A.indptr)) & (col >= 0)
    # entries kept before each kept row starts (dropped rows keep none), and in all
    before = np.concatenate([[0], np.cumsum(sel, dtype=A.indptr.dtype)])
    ptr = before[np.append(A.indptr[:-1][keep], A.nnz)]
    out = sp.csr_matrix((A.data[sel], col[sel], ptr), shape=(k, k))
    out.has_canonical_format = True                       # an order-preserving relabelling of a canonical A
    return out


def _unit_gradient_divergence(u, F, G, A, n):
    r"""Integrated divergence (n,) of :math:`X = -\nabla u / |\nabla u|` (steps 2-3), one loop over faces.

    The arithmetic of the numpy path of :meth:`HeatSolver.distance` (``face gradient``,
    normalisation, :func:`geomlab._triangle_geometry.integrated_divergence`) fused into one
    pass, for numba; zero gradients give zero vectors.
    """
    div = np.zeros(n)
    for f in range(F.shape[0]):
        gx = 0.0
        gy = 0.0
        gz = 0.0
        for i in range(3):
            ui = u[F[f, i]]
            gx += ui * G[f, i, 0]
            gy += ui * G[f, i, 1]
            gz += ui * G[f, i, 2]
        norm = np.sqrt(gx * gx + gy * gy + gz * gz)
        if norm > 0.0:
            xx, xy, xz = -gx / norm, -gy / norm, -gz / norm
            for i in range(3):
                div[F[f, i]] -= A[f] * (G[f, i, 0] * xx + G[f, i, 1] * xy + G[f, i, 2] * xz)
    return div


def heat_distance(V, F, sources, *, t=None, boundary: str = "average",
                  laplacian: str = "cotan") -> np.ndarray:
    r"""Geodesic distance by the heat method (§15.4.4), one-off version of :class:`HeatSolver`.

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    sources : int, MeshPoint or sequence of them
    t : float, optional
        Diffusion time (default :math:`h^2`, ``h`` the mean edge length).
    boundary : {"average", "neumann", "dirichlet"}
        See :class:`HeatSolver`.
    laplacian : {"cotan", "intrinsic_delaunay"}
        See :class:`HeatSolver`.

    Returns
    -------
    phi : (n,) ndarray of float
        ``inf`` on components not reached by any source.

    Notes
    -----
    See :class:`HeatSolver`; build the solver once when querying many sources.

    References
    ----------
    K. Crane, C. Weischedel, M. Wardetzky, "Geodesics in Heat", ACM TOG 32(5), 2013.

    Examples
    --------
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(3)
    >>> d = heat_distance(V, F, [0])
    >>> float(d[0])
    0.0
    """
    return HeatSolver(V, F, t=t, boundary=boundary, laplacian=laplacian).distance(sources)
