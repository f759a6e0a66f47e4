r"""The heat method for geodesic distance (§15.4.4).

Crane, Weischedel and Wardetzky's three steps, on a triangle mesh with the
cotangent Laplacian ``L_w`` (negative semi-definite, geomlab's convention)
and the lumped mass matrix ``M``:

1. integrate the heat flow for a time ``t``: :math:`(M - t L_w)\,u = \delta_\gamma`
   (one backward Euler step);
2. normalise the gradient, per face: :math:`X = -\nabla u / |\nabla u|`;
3. solve the Poisson equation :math:`L_w \phi = \nabla\cdot X` and shift
   :math:`\phi` so that it vanishes at the sources.

Both matrices are factorised once (sparse Cholesky, :mod:`cholespy`, falling
back to :func:`scipy.sparse.linalg.splu`) in :class:`HeatSolver`; every
:meth:`HeatSolver.distance` call is then two triangular solves plus two
vectorised per-face passes.
"""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from .._validate import as_choice, as_positive
from ..ddg import face_areas, face_normals
from ..laplacian import cotan_laplacian, mass_matrix
from ._support import prepare_mesh

__all__ = ["HeatSolver", "heat_distance", "face_gradient", "vertex_divergence"]


# ----------------------------------------------------------------------------- linear algebra

class _SPDSolver:
    """Sparse Cholesky factorisation of an SPD matrix (cholespy, else SuperLU)."""

    def __init__(self, A: sp.spmatrix):
        A = sp.csr_matrix(A)
        self.n = A.shape[0]
        try:
            from cholespy import CholeskySolverD, MatrixType
            A.sort_indices()
            self._chol = CholeskySolverD(self.n, A.indptr.astype(np.int32), A.indices.astype(np.int32),
                                         np.ascontiguousarray(A.data, dtype=np.float64), MatrixType.CSR)
            self.backend = "cholespy"
        except ImportError:  # pragma: no cover - cholespy is a dependency
            from scipy.sparse.linalg import splu
            self._lu = splu(sp.csc_matrix(A))
            self.backend = "scipy-splu"

    def solve(self, b: np.ndarray) -> np.ndarray:
        b = np.ascontiguousarray(b, dtype=np.float64)
        if self.backend == "cholespy":
            x = np.empty_like(b)
            self._chol.solve(b, x)
            return x
        return self._lu.solve(b)  # pragma: no cover


# ----------------------------------------------------------------------------- gradient / divergence

def _gradient_basis(V, F):
    """``G[f, i] = N_f x e_i / (2 A_f)``: the gradient of the hat function of corner i, (m, 3, 3)."""
    P = V[F]
    E = np.roll(P, -2, axis=1) - np.roll(P, -1, axis=1)       # edge opposite corner i, CCW
    N = face_normals(V, F)
    A = face_areas(V, F)
    inv = np.divide(1.0, 2.0 * A, out=np.zeros_like(A), where=A > 0)
    return np.cross(N[:, None, :], E) * inv[:, None, None], A


def face_gradient(V, F, u) -> np.ndarray:
    r"""Gradient of a piecewise-linear function, one vector per face (§15.4.4).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    u : (n,) ndarray of float
        Values at the vertices.

    Returns
    -------
    g : (m, 3) ndarray of float
        :math:`\nabla u|_f = \frac{1}{2A_f}\sum_i u_i\,(N_f \times e_i)` with
        :math:`e_i` the edge opposite corner i (counter-clockwise); zero on
        degenerate faces.

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]]); F = np.array([[0, 1, 2]])
    >>> face_gradient(V, F, V[:, 0])          # grad x = (1, 0, 0)
    array([[1., 0., 0.]])
    """
    from .._validate import as_field, check_mesh
    V, F = check_mesh(V, F)
    u = as_field(u, V.shape[0], name="u")
    G, _ = _gradient_basis(V, F)
    return np.einsum("fi,fic->fc", u[F], G)


def vertex_divergence(V, F, X) -> np.ndarray:
    r"""Integrated divergence of a per-face vector field, one value per vertex (§15.4.4).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    X : (m, 3) ndarray of float
        One tangent vector per face.

    Returns
    -------
    div : (n,) ndarray of float
        :math:`(\nabla\cdot X)_i = \tfrac12\sum_{f\ni i}\big(\cot\theta_1\,(e_1\cdot X_f)
        + \cot\theta_2\,(e_2\cdot X_f)\big)`, the same as
        :math:`-\sum_{f\ni i} A_f\,\nabla\varphi_i\cdot X_f` (the negative adjoint of the
        gradient), so that ``vertex_divergence(face_gradient(u)) == cotan_laplacian @ u``.

    References
    ----------
    K. Crane, C. Weischedel, M. Wardetzky, "Geodesics in Heat", ACM TOG 32(5), 2013, §3.2.

    Examples
    --------
    >>> import numpy as np
    >>> from geomlab.laplacian import cotan_laplacian
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0.2]]); F = np.array([[0, 1, 2], [1, 3, 2]])
    >>> u = np.array([0., 1, 3, 2])
    >>> bool(np.allclose(vertex_divergence(V, F, face_gradient(V, F, u)), cotan_laplacian(V, F) @ u))
    True
    """
    from .._validate import as_points, check_mesh
    V, F = check_mesh(V, F)
    X = as_points(X, name="X", dim=3)
    if X.shape[0] != F.shape[0]:
        raise ValueError(f"X: expected one vector per face, shape ({F.shape[0]}, 3), got {X.shape}")
    G, A = _gradient_basis(V, F)
    return _divergence(G, A, F, X, V.shape[0])


def _divergence(G, A, F, X, n):
    w = -A[:, None] * np.einsum("fic,fc->fi", G, X)
    return np.bincount(F.ravel(), weights=w.ravel(), minlength=n)


# ----------------------------------------------------------------------------- solver

class HeatSolver:
    r"""Prefactored heat method (§15.4.4): build once, then ``.distance(sources)`` per query.

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
        A manifold triangle mesh (every edge in one or two faces), possibly
        with boundary and several connected components.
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

    Attributes
    ----------
    t : float
    h : float
        Mean edge length.
    backend : str
        ``"cholespy"`` (sparse Cholesky) or ``"scipy-splu"``.

    Raises
    ------
    ValueError
        Invalid mesh, non-manifold edge, ``t <= 0`` or an unknown ``boundary``.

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

    def __init__(self, V, F, *, t=None, boundary: str = "average"):
        V, F, topo = prepare_mesh(V, F)
        as_choice(boundary, ("average", "neumann", "dirichlet"), name="boundary")
        self.V, self.F = V, F
        self.n = V.shape[0]
        self._topo = topo
        self.h = topo.h
        self.t = self.h ** 2 if t is None else as_positive(t, name="t")
        self.boundary = boundary
        self._G, self._A = _gradient_basis(V, F)
        self._Lw = cotan_laplacian(V, F)
        self._M = mass_matrix(V, F, kind="barycentric")
        self._labels = topo.labels
        self._boundary_vertices = topo.boundary_vertex
        Mi = self._M.diagonal()
        lam = float(np.mean(-self._Lw.diagonal()) / max(np.mean(Mi), 1e-300))
        self._eps = 1e-10 * lam
        self._poisson = _SPDSolver(-self._Lw + self._eps * self._M)
        self._set_heat_solvers()

    # heat factorisation(s) depend on t only
    def _set_heat_solvers(self):
        A = (self._M - self.t * self._Lw).tocsr()
        bnd = self._boundary_vertices
        use_n = self.boundary in ("average", "neumann") or not bnd.any()
        use_d = self.boundary in ("average", "dirichlet") and bnd.any()
        self._heat_n = _SPDSolver(A) if use_n else None
        if use_d:
            self._interior = np.flatnonzero(~bnd)
            Aii = A[self._interior][:, self._interior]
            self._heat_d = _SPDSolver(Aii) if len(self._interior) else None
        else:
            self._heat_d = None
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
        g = np.einsum("fi,fic->fc", u[self.F], self._G)
        nrm = np.linalg.norm(g, axis=1)
        X = -np.divide(g, nrm[:, None], out=np.zeros_like(g), where=nrm[:, None] > 0)
        div = _divergence(self._G, self._A, self.F, X, self.n)
        phi = self._poisson.solve(-div)
        return self._shift(phi, faces, bary)

    def _shift(self, phi, faces, bary):
        # the constant makes phi agree (barycentric average) with the in-face Euclidean
        # distance |p - v_i| at the corners of each source face; for a vertex source it
        # is phi(source) itself
        P = self.V[self.F[faces]]
        pos = np.einsum("ki,kij->kj", bary, P)
        near = np.linalg.norm(P - pos[:, None, :], axis=2)
        at_src = np.einsum("ki,ki->k", bary, phi[self.F[faces]] - near)
        lab_src = self._labels[self.F[faces, 0]]
        out = np.full(self.n, np.inf)
        for c in np.unique(lab_src):
            mask = self._labels == c
            out[mask] = phi[mask] - at_src[lab_src == c].min()
        return out


def heat_distance(V, F, sources, *, t=None, boundary: str = "average") -> np.ndarray:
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
    return HeatSolver(V, F, t=t, boundary=boundary).distance(sources)
