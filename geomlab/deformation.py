r"""Mesh deformation (chapter 12): space deformations, Laplacian editing, multiresolution, ARAP.

The user drags a **handle** region ``H`` (vertex indices, prescribed target
positions), keeps a **fixed** region ``C`` in place, and the remaining vertices
of the region of interest (the *free* vertices) follow (§12.3.1, the
ROI–handle metaphor; every vertex outside the ROI is simply put in ``fixed``).

Contents (course sections)
--------------------------
* §12.2 space deformations: :class:`FreeFormDeformation` (trivariate
  Bernstein lattice, Sederberg & Parry 1986) and :func:`rbf_deform`
  (triharmonic radial basis functions, Botsch & Kobbelt 2005).
* §12.4 differential coordinates :func:`differential_coordinates`
  :math:`\delta = L x`.
* §12.4.1–12.4.2 linear variational editing :class:`LaplacianEditor` /
  :func:`laplacian_deform`: the displacement ``d = x' - x`` minimizes
  :math:`d^T K_k d`, ``order=1`` membrane :math:`\Delta d = 0`
  (:math:`L x' = \delta` on the free vertices), ``order=2`` thin plate
  :math:`\Delta^2 d = 0` (the notes' :math:`\sum A_i\|\Delta x'_i - \delta_i\|^2`),
  ``order=3`` :math:`\Delta^3 d = 0`.
* §12.5 the invariance problem (linear editing does not rotate details) and
  §12.6 its fixes: :class:`MultiresEditor` (smooth base + details in local
  frames, Kobbelt et al. 1998) and :class:`ARAPDeformer` /
  :func:`arap_deform` / :func:`arap_energy` (Sorkine & Alexa 2007).
* Helpers: :func:`rotation_matrix`, :func:`transform`, :func:`complement`.

Non-manifold meshes and unreferenced vertices
---------------------------------------------
None of the methods needs a manifold: ``L_w``, ``M`` and the ARAP one-ring
edges are sums over faces, so a pinched vertex or an edge with three or
more faces just collects the terms of all its faces.  Vertices no face uses
stay where they are (they are treated as fixed and are not counted as a
component needing a constraint); every connected component that has faces
needs at least one handle or fixed vertex.

Every solver class validates its input once and keeps its sparse Cholesky
factorization (:class:`geomlab.linalg.SPDSolver`: the compiled LDL^T of
:mod:`geomlab.sparse_ldl`, else SuperLU), so ``deform`` only performs back-substitutions.

References
----------
M. Botsch, O. Sorkine, "On linear variational surface deformation methods",
IEEE TVCG 14(1), 2008.
M. Botsch, L. Kobbelt, M. Pauly, P. Alliez, B. Lévy, *Polygon Mesh Processing*,
AK Peters 2010, chapter 9.
O. Sorkine, D. Cohen-Or, Y. Lipman, M. Alexa, C. Rössl, H.-P. Seidel, "Laplacian
surface editing", SGP 2004.
"""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from ._validate import as_choice, as_indices, as_nonnegative_int, as_points, as_real, check_mesh
from .laplacian import laplacian_and_mass, uniform_laplacian

__all__ = [
    "METHODS",
    "rotation_matrix",
    "transform",
    "complement",
    "differential_coordinates",
    "LaplacianEditor",
    "laplacian_deform",
    "MultiresEditor",
    "multires_deform",
    "ARAPDeformer",
    "arap_deform",
    "arap_energy",
    "FreeFormDeformation",
    "rbf_deform",
]

#: surface-based methods (the widget's dropdown)
METHODS = ("laplacian", "bilaplacian", "multires", "arap")
_LAPLACIANS = ("cotan", "uniform")


def _spd_solver(A):
    from .linalg import SPDSolver
    return SPDSolver(A, method="cholesky")


# ----------------------------------------------------------------------------- helpers

def rotation_matrix(axis, angle: float) -> np.ndarray:
    r"""Rotation by ``angle`` (radians) about a unit ``axis`` (Rodrigues' formula).

    Parameters
    ----------
    axis : (3,) array_like of float, non-zero
    angle : float

    Returns
    -------
    R : (3, 3) ndarray, orthogonal with det 1

    Raises
    ------
    ValueError
        Zero, non-finite or wrongly shaped ``axis``; non-finite ``angle``.

    Notes
    -----
    :math:`R = I + \sin\theta\,[a]_\times + (1 - \cos\theta)[a]_\times^2`.

    Examples
    --------
    >>> rotation_matrix([0, 0, 1], np.pi / 2).round(12) @ [1, 0, 0]
    array([0., 1., 0.])
    """
    a = as_points(np.reshape(axis, (1, -1)), name="axis", dim=3)[0]
    nrm = np.linalg.norm(a)
    if not nrm > 0:
        raise ValueError("axis: is the zero vector; expected a non-zero direction")
    angle = as_real(angle, name="angle")
    a = a / nrm
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * (K @ K)


def transform(P, *, rotation=None, translation=None, center=None) -> np.ndarray:
    r"""Apply :math:`x \mapsto R(x - c) + c + t` to points ``P`` (k, 3).

    Parameters
    ----------
    P : (k, 3) array_like of float
    rotation : (3, 3) array_like, optional (identity)
    translation : (3,) array_like, optional (zero)
    center : (3,) array_like, optional
        Centre of the rotation (default: the centroid of ``P``).

    Returns
    -------
    Q : (k, 3) ndarray

    Examples
    --------
    >>> transform([[1., 0, 0], [3, 0, 0]], rotation=rotation_matrix([0, 0, 1], np.pi)).round(12) + 0.0
    array([[3., 0., 0.],
           [1., 0., 0.]])
    """
    P = as_points(P, name="P", dim=3)
    R = np.eye(3) if rotation is None else as_points(rotation, name="rotation", dim=3)
    if R.shape != (3, 3):
        raise ValueError(f"rotation: expected a (3, 3) matrix, got shape {R.shape}")
    t = np.zeros(3) if translation is None else as_points(np.reshape(translation, (1, -1)), name="translation", dim=3)[0]
    c = P.mean(axis=0) if center is None else as_points(np.reshape(center, (1, -1)), name="center", dim=3)[0]
    return (P - c) @ R.T + c + t


def complement(indices, n: int) -> np.ndarray:
    """Sorted vertex indices in ``[0, n)`` not in ``indices`` (e.g. everything outside the ROI).

    Examples
    --------
    >>> complement([1, 3], 5).tolist()
    [0, 2, 4]
    """
    idx = as_indices(indices, n, name="indices", allow_empty=True)
    mask = np.ones(n, dtype=bool)
    mask[idx] = False
    return np.flatnonzero(mask)


def _used(F, n):
    used = np.zeros(n, dtype=bool)
    used[F.ravel()] = True
    return used


def _operator(V, F, laplacian):
    """``(L_w, mass)``: cotan weights and mixed areas, or graph Laplacian and valences.

    Unreferenced vertices (zero rows of ``L_w``) get mass 1, so ``M^{-1}`` exists.
    """
    as_choice(laplacian, _LAPLACIANS, name="laplacian")
    if laplacian == "cotan":
        W, M = laplacian_and_mass(V, F)
        m = M.diagonal().copy()
    else:
        W = uniform_laplacian(F, n_vertices=V.shape[0])
        m = -W.diagonal()
    used = _used(F, V.shape[0])
    bad = np.flatnonzero(used & ~(m > 0))
    if bad.size:
        raise ValueError(f"V, F: vertex/vertices {bad[:10].tolist()} have zero dual area (only degenerate "
                         "faces); expected every referenced vertex in a non-degenerate face")
    m[~used] = 1.0
    return W.tocsr(), m


def differential_coordinates(V, F, *, laplacian: str = "cotan") -> np.ndarray:
    r"""Differential (Laplacian) coordinates :math:`\delta = L x` (§12.4).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    laplacian : {"cotan", "uniform"}
        :math:`L = M^{-1}L_w` with cotan weights and mixed areas
        (:math:`\delta_i = -2H_i n_i`, the mean-curvature normal) or the
        umbrella operator :math:`\delta_i = \frac1{|N_i|}\sum_j x_j - x_i`
        (average of the neighbours minus the vertex: "smooth − surface").

    Returns
    -------
    delta : (n, 3) ndarray
        0 at unreferenced vertices.

    Raises
    ------
    ValueError
        Bad mesh, a referenced vertex with zero dual area, bad option.

    Notes
    -----
    :math:`\delta` is invariant under translations and *rotates with* the
    surface (:math:`L(xR^T) = (Lx)R^T`), but a fixed :math:`\delta` does not:
    that is the invariance problem of §12.5.

    Examples
    --------
    >>> from geomlab.meshgen import disk
    >>> V, F = disk(3, 12)
    >>> bool(abs(differential_coordinates(V, F)[0]).max() < 1e-12)   # flat: no detail
    True
    """
    V, F = check_mesh(V, F)
    W, m = _operator(V, F, laplacian)
    return (W @ V) / m[:, None]


def _energy_matrix(W, m, order):
    """PSD :math:`K_k = (-L_w)(M^{-1}(-L_w))^{k-1}`."""
    K = -W
    Minv = sp.diags(1.0 / m)
    for _ in range(order - 1):
        K = (K @ Minv @ (-W)).tocsr()
    return K.tocsr()


class _Constraints:
    """Validated handles / fixed / free split of a mesh; checks solvability.

    ``constrained`` = handles, fixed, then the unreferenced vertices that are
    in neither (kept at rest; ``user`` = the first two groups).
    """

    def __init__(self, V, F, handles, fixed):
        V, F = check_mesh(V, F)
        n = V.shape[0]
        self.V, self.F, self.n = V, F, n
        self.handles = as_indices(handles, n, name="handles")
        self.fixed = as_indices([] if fixed is None else fixed, n, name="fixed", allow_empty=True)
        if np.unique(self.handles).size != self.handles.size:
            raise ValueError("handles: contains repeated vertex indices; expected distinct vertices")
        both = np.intersect1d(self.handles, self.fixed)
        if both.size:
            raise ValueError(f"handles, fixed: vertices {both[:10].tolist()} are in both; "
                             "expected disjoint handle and fixed sets")
        self.fixed = np.unique(self.fixed)
        self.user = np.concatenate([self.handles, self.fixed])
        used = _used(F, n)
        mask = np.zeros(n, dtype=bool)
        mask[self.user] = True
        self.unused = np.flatnonzero(~used & ~mask)       # never move
        self.constrained = np.concatenate([self.user, self.unused])
        mask[self.unused] = True
        self.free = np.flatnonzero(~mask)
        from scipy.sparse.csgraph import connected_components
        from .mesh import edges
        E = edges(F)
        G = sp.coo_matrix((np.ones(E.shape[0]), (E[:, 0], E[:, 1])), shape=(n, n))
        nc, lab = connected_components(G, directed=False)
        has = np.zeros(nc, dtype=bool)
        has[lab[self.user]] = True
        has[lab[~used]] = True                            # components made of unreferenced vertices only
        if not has.all():
            c = int(np.flatnonzero(~has)[0])
            members = np.flatnonzero(lab == c)
            raise ValueError(f"handles, fixed: connected component {c} (vertex {int(members[0])}, "
                             f"{members.size} vertices) has no handle or fixed vertex; expected at least one "
                             "per component with faces (otherwise the deformation is not unique): add one of "
                             "its vertices to `fixed` to keep it in place")

    def targets(self, handle_positions):
        H = as_points(handle_positions, name="handle_positions", dim=3)
        if H.shape[0] != self.handles.size:
            raise ValueError(f"handle_positions: has {H.shape[0]} rows; expected {self.handles.size} "
                             "(one target per handle vertex, in the order of `handles`)")
        return np.concatenate([H, self.V[self.fixed], self.V[self.unused]])


class LaplacianEditor:
    r"""Linear variational (Laplacian) surface editing with a kept factorization (§12.4).

    Parameters
    ----------
    V : (n, 3) ndarray of float
        The rest shape.
    F : (m, 3) ndarray of int
        Any triangle mesh (non-manifold edges and vertices are fine).
    handles : (h,) array_like of int
        Vertices that get prescribed targets in :meth:`deform`.
    fixed : (c,) array_like of int, optional
        Vertices that stay at their rest position (e.g. :func:`complement` of the ROI).
    order : {1, 2, 3}
        1 "laplacian": :math:`\Delta d = 0` (:math:`L x' = \delta` on the free
        vertices, membrane, C0 at the handle); 2 "bi-Laplacian": the notes'
        least squares :math:`\sum_i A_i\|\Delta x'_i - \delta_i\|^2`, i.e.
        :math:`\Delta^2 d = 0` (thin plate, C1); 3: :math:`\Delta^3 d = 0` (C2).
    laplacian : {"cotan", "uniform"}

    Attributes
    ----------
    delta : (n, 3) ndarray
        The differential coordinates :math:`\delta = Lx` of the rest shape.

    Raises
    ------
    ValueError
        Bad mesh, handle index out of range, handles and fixed
        overlapping, a connected component (with faces) without a handle or
        fixed vertex (the message names it), bad ``order``/``laplacian``.

    Notes
    -----
    With :math:`L = M^{-1}L_w` and :math:`K_k = (-L_w)(M^{-1}(-L_w))^{k-1}`,
    the notes' energy expands to
    :math:`E(x') = x'^T L_w M^{-1} L_w x' - 2x'^T L_w\delta + c = (x'-x)^T K_2 (x'-x) + c`
    (since :math:`L_w \delta = L_w M^{-1} L_w x`): Laplacian editing with
    fixed :math:`\delta` *is* the thin-plate energy of the displacement
    (Botsch & Sorkine 2008).  The free displacements solve
    :math:`(K_k)_{FF}\, d_F = -(K_k)_{FC}\, d_C`; the SPD matrix
    :math:`(K_k)_{FF}` is factorized once.

    References
    ----------
    Botsch & Sorkine, IEEE TVCG 2008; Sorkine et al., SGP 2004.

    Examples
    --------
    >>> from geomlab.meshgen import disk
    >>> V, F = disk(6, 24)
    >>> rim = np.flatnonzero(np.linalg.norm(V, axis=1) > 0.99); top = [0]
    >>> ed = LaplacianEditor(V, F, top, rim)
    >>> X = ed.deform(V[top] + [0, 0, 0.5])
    >>> bool(np.allclose(X[0], [0, 0, 0.5]) and np.allclose(X[rim], V[rim]))
    True
    """

    def __init__(self, V, F, handles, fixed=None, *, order: int = 2, laplacian: str = "cotan"):
        self._c = c = _Constraints(V, F, handles, fixed)
        self.V, self.F = c.V, c.F
        self.handles, self.fixed, self.free = c.handles, c.fixed, c.free
        self.order = as_nonnegative_int(order, name="order", minimum=1, maximum=3)
        self.laplacian = laplacian
        W, m = _operator(self.V, self.F, laplacian)
        self.delta = (W @ self.V) / m[:, None]
        K = _energy_matrix(W, m, self.order)
        Kf = K[self.free]
        self._Kfc = Kf[:, c.constrained].tocsr()
        self._solver = _spd_solver(Kf[:, self.free]) if self.free.size else None

    def displacement(self, constrained_displacement) -> np.ndarray:
        r"""Displacement (n, 3) of all vertices for displacements ``(h + c, 3)`` of the constrained ones.

        Rows follow ``handles`` then the sorted ``fixed``; unreferenced vertices do not move.
        """
        dC = np.asarray(constrained_displacement, dtype=float)
        if dC.ndim == 2 and dC.shape[0] == self._c.user.size and self._c.unused.size:
            dC = np.concatenate([dC, np.zeros((self._c.unused.size, dC.shape[1]))])
        d = np.zeros((self._c.n, 3))
        d[self._c.constrained] = dC
        if self._solver is not None:
            d[self.free] = self._solver.solve(-(self._Kfc @ dC))
        return d

    def deform(self, handle_positions) -> np.ndarray:
        r"""Deformed positions (n, 3) for handle targets ``handle_positions`` (h, 3).

        Handles are exactly at their targets, fixed vertices exactly at rest.

        Raises
        ------
        ValueError
            Wrong shape, NaN/inf targets.
        """
        T = self._c.targets(handle_positions)
        X = self.V + self.displacement(T - self.V[self._c.constrained])
        X[self._c.constrained] = T
        return X


def laplacian_deform(V, F, handles, handle_positions, *, fixed=None, order: int = 2,
                     laplacian: str = "cotan") -> np.ndarray:
    r"""One-off Laplacian editing, ``LaplacianEditor(V, F, handles, fixed, ...).deform(handle_positions)``.

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    handles : (h,) array_like of int
    handle_positions : (h, 3) array_like of float
    fixed : (c,) array_like of int, optional
    order : {1, 2, 3}
    laplacian : {"cotan", "uniform"}

    Returns
    -------
    X : (n, 3) ndarray

    Raises
    ------
    ValueError
        As :class:`LaplacianEditor`.

    Examples
    --------
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(2)
    >>> X = laplacian_deform(V, F, [0, 1], V[[0, 1]] + 1.0)      # no fixed vertices: a rigid translation
    >>> bool(np.allclose(X, V + 1.0))
    True
    """
    return LaplacianEditor(V, F, handles, fixed, order=order, laplacian=laplacian).deform(handle_positions)


# ----------------------------------------------------------------------------- multiresolution

def _frames(X, F, nb):
    """Per-vertex orthonormal frames (n, 3, 3), rows (t, b, n): normal, tangent towards neighbour ``nb``."""
    from .ddg import vertex_normals
    N = vertex_normals(X, F, weighting="area")
    none = ~(np.einsum("ij,ij->i", N, N) > 0)           # no normal (unreferenced, cancelling faces)
    if none.any():
        N[none] = [0.0, 0.0, 1.0]                       # the world frame there
    d = X[nb] - X
    T = d - np.einsum("ij,ij->i", d, N)[:, None] * N
    ln = np.linalg.norm(T, axis=1)
    bad = ~(ln > 1e-12 * (np.linalg.norm(d, axis=1) + 1e-300))
    if bad.any():                                       # neighbour along the normal: any perpendicular
        alt = np.where(np.abs(N[bad, :1]) < 0.9, [[1.0, 0, 0]], [[0, 1.0, 0]])
        T[bad] = np.cross(N[bad], alt)
        ln[bad] = np.linalg.norm(T[bad], axis=1)
    T /= ln[:, None]
    return np.stack([T, np.cross(N, T), N], axis=1)


class MultiresEditor:
    r"""Multiresolution editing: smooth base + details in local frames (§12.6).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    handles : (h,) array_like of int
    fixed : (c,) array_like of int, optional
    order : {1, 2, 3}
        Order of the fairing that builds the base and deforms it (default 2).
    laplacian : {"cotan", "uniform"}

    Attributes
    ----------
    base : (n, 3) ndarray
        The smooth base surface :math:`B`: the free region faired
        (:math:`\Delta^k b = 0`) with the constrained vertices at rest.
    details : (n, 3) ndarray
        Detail vectors :math:`h_i = x_i - b_i` in the local frames
        :math:`(t_i, b_i, n_i)` of the base (zero on constrained vertices).

    Raises
    ------
    ValueError
        As :class:`LaplacianEditor`.

    Notes
    -----
    Decomposition → editing → reconstruction (the three operators of §12.1):
    :math:`B = \text{fair}(x_C)`, :math:`h_i = R_i^T(x_i - b_i)` with
    :math:`R_i = [t_i\,b_i\,n_i]`; the edited base :math:`B' = \text{fair}(x'_C)`
    (same factorization), then :math:`x'_i = b'_i + R'_i h_i`.  Details follow
    the rotation of the base's normals — the fix of §12.5 — but the base
    deformation itself is still linear, so large rotations of the handle bend
    the base less naturally than ARAP.

    References
    ----------
    L. Kobbelt, S. Campagna, J. Vorsatz, H.-P. Seidel, "Interactive
    multi-resolution modeling on arbitrary meshes", SIGGRAPH 1998;
    Botsch & Sorkine 2008, §4.

    Examples
    --------
    >>> from geomlab.meshgen import hemisphere
    >>> V, F = hemisphere(24, 8)
    >>> rim = np.flatnonzero(V[:, 2] < 1e-9); top = [V.shape[0] - 1]
    >>> ed = MultiresEditor(V, F, top, rim)
    >>> bool(np.allclose(ed.deform(V[top]), V, atol=1e-12))        # identity targets
    True
    """

    def __init__(self, V, F, handles, fixed=None, *, order: int = 2, laplacian: str = "cotan"):
        self._lin = LaplacianEditor(V, F, handles, fixed, order=order, laplacian=laplacian)
        self.V, self.F = self._lin.V, self._lin.F
        self.handles, self.fixed, self.free = self._lin.handles, self._lin.fixed, self._lin.free
        n = self.V.shape[0]
        nb = np.full(n, n, dtype=np.int64)
        for k in range(3):
            np.minimum.at(nb, self.F[:, k], self.F[:, (k + 1) % 3])
        lone = nb == n                                   # unreferenced: its own "neighbour"
        nb[lone] = np.flatnonzero(lone)
        self._nb = nb
        self.base = self._fair(self.V[self._lin._c.constrained])
        self._R = _frames(self.base, self.F, nb)
        self.details = np.einsum("nij,nj->ni", self._R, self.V - self.base)

    def _fair(self, XC):
        c = self._lin._c
        X = np.zeros((c.n, 3))
        X[c.constrained] = XC
        if self._lin._solver is not None:
            X[self.free] = self._lin._solver.solve(-(self._lin._Kfc @ XC))
        return X

    def deform(self, handle_positions) -> np.ndarray:
        r"""Deformed positions (n, 3): edited base plus rotated details.

        Raises
        ------
        ValueError
            Wrong shape, NaN/inf targets.
        """
        T = self._lin._c.targets(handle_positions)
        B = self._fair(T)
        R = _frames(B, self.F, self._nb)
        X = B + np.einsum("nji,nj->ni", R, self.details)
        X[self._lin._c.constrained] = T
        return X


def multires_deform(V, F, handles, handle_positions, *, fixed=None, order: int = 2) -> np.ndarray:
    r"""One-off multiresolution editing, ``MultiresEditor(V, F, handles, fixed).deform(handle_positions)``.

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    handles : (h,) array_like of int
    handle_positions : (h, 3) array_like of float
    fixed : (c,) array_like of int, optional
    order : {1, 2, 3}

    Returns
    -------
    X : (n, 3) ndarray

    Examples
    --------
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(2)
    >>> R = rotation_matrix([1, 1, 0], 0.7)
    >>> X = multires_deform(V, F, [0, 5, 9], V[[0, 5, 9]] @ R.T)   # rigid targets: a rigid rotation
    >>> bool(np.allclose(X, V @ R.T, atol=1e-10))
    True
    """
    return MultiresEditor(V, F, handles, fixed, order=order).deform(handle_positions)


# ----------------------------------------------------------------------------- ARAP

def _arap_edges(V, F, weights):
    """Directed edges (i, j) (both directions) and their weights w_ij; the weight matrix L_w."""
    as_choice(weights, ("cotan", "uniform"), name="weights")
    if weights == "cotan":
        from .laplacian import cotan_laplacian
        W = cotan_laplacian(V, F)
    else:
        W = uniform_laplacian(F, n_vertices=V.shape[0])
    C = sp.triu(W, k=1).tocoo()
    I = np.concatenate([C.row, C.col]).astype(np.int64)
    J = np.concatenate([C.col, C.row]).astype(np.int64)
    w = np.concatenate([C.data, C.data])
    return W.tocsr(), I, J, w


def best_rotations(S):
    r"""The ARAP local step (§12.6): rotations (n, 3, 3) maximizing tr(R S) for a stack S (n, 3, 3).

    With :math:`S = U \Sigma V^T`, :math:`R = V \operatorname{diag}(1, 1, \det(V U^T)) U^T`
    (a reflection is turned into the closest rotation; Sorkine & Alexa, SGP 2007, §3).  ``S`` is
    not checked; not in ``__all__``.
    """
    U, _, Vt = np.linalg.svd(S)
    Vm = np.swapaxes(Vt, 1, 2)
    d = np.sign(np.linalg.det(Vm @ np.swapaxes(U, 1, 2)))
    d[d == 0] = 1.0
    U = U.copy()
    U[:, :, 2] *= d[:, None]
    return Vm @ np.swapaxes(U, 1, 2)


def _local_step(V, X, I, J, w, n):
    e = V[I] - V[J]
    ep = X[I] - X[J]
    P = (w[:, None, None] * e[:, :, None] * ep[:, None, :]).reshape(-1, 9)
    S = np.stack([np.bincount(I, P[:, c], minlength=n) for c in range(9)], axis=1).reshape(n, 3, 3)
    return best_rotations(S)


def _energy(V, X, R, I, J, w):
    r = (X[I] - X[J]) - np.einsum("kij,kj->ki", R[I], V[I] - V[J])
    return float(np.sum(w * np.einsum("ki,ki->k", r, r)))


def arap_energy(V, F, X, *, rotations=None, weights: str = "cotan") -> float:
    r"""As-rigid-as-possible energy of deformed positions ``X`` (§12.6).

    Parameters
    ----------
    V : (n, 3) ndarray of float
        Rest positions.
    F : (m, 3) ndarray of int
    X : (n, 3) ndarray of float
        Deformed positions.
    rotations : (n, 3, 3) ndarray, optional
        Per-vertex rotations; default the optimal ones for ``X`` (local step).
    weights : {"cotan", "uniform"}

    Returns
    -------
    E : float
        :math:`\sum_i \sum_{j \in N(i)} w_{ij}\|(x'_i - x'_j) - R_i(x_i - x_j)\|^2`;
        0 for a rigid motion.

    Examples
    --------
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(1)
    >>> abs(arap_energy(V, F, V @ rotation_matrix([0, 1, 0], 1.0).T + 2)) < 1e-20
    True
    """
    V, F = check_mesh(V, F)
    X = as_points(X, name="X", dim=3)
    if X.shape != V.shape:
        raise ValueError(f"X: has shape {X.shape}; expected {V.shape} (one position per vertex)")
    _, I, J, w = _arap_edges(V, F, weights)
    R = _local_step(V, X, I, J, w, V.shape[0]) if rotations is None else np.asarray(rotations, dtype=float)
    if R.shape != (V.shape[0], 3, 3):
        raise ValueError(f"rotations: has shape {R.shape}; expected ({V.shape[0]}, 3, 3)")
    return _energy(V, X, R, I, J, w)


class ARAPDeformer:
    r"""As-rigid-as-possible surface deformation with a prefactored Laplacian (§12.6).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
        Any triangle mesh (the one-ring edges come from the per-face ``L_w``).
    handles : (h,) array_like of int
    fixed : (c,) array_like of int, optional
    weights : {"cotan", "uniform"}
        Edge weights :math:`w_{ij}` (Sorkine & Alexa use cotan).

    Attributes
    ----------
    energies : list of float
        ARAP energy after every local step of the last :meth:`deform` call
        (non-increasing).
    rotations : (n, 3, 3) ndarray
        The per-vertex rotations of the last iterate.

    Raises
    ------
    ValueError
        As :class:`LaplacianEditor`.

    Notes
    -----
    Alternate (Sorkine & Alexa 2007):

    * local: :math:`R_i = \arg\max_{R\in SO(3)} \operatorname{tr}(R S_i)`,
      :math:`S_i = \sum_j w_{ij} e_{ij} e'^T_{ij}` (SVD :math:`S_i = U\Sigma V^T`,
      :math:`R_i = V U^T` with the sign fixed to det 1);
    * global: :math:`\sum_j w_{ij}(x'_i - x'_j) = \sum_j \tfrac{w_{ij}}2 (R_i + R_j)(x_i - x_j)`,
      i.e. :math:`(-L_w)_{FF} x'_F = b_F - (-L_w)_{FC} x'_C` with the
      factorization computed once.

    Both steps minimize the energy exactly in their variables, so it never
    increases; the minimum is 0 (a rigid motion) when all constraints move rigidly.

    References
    ----------
    O. Sorkine, M. Alexa, "As-rigid-as-possible surface modeling", SGP 2007.

    Examples
    --------
    >>> from geomlab.meshgen import hemisphere
    >>> V, F = hemisphere(16, 5)
    >>> rim = np.flatnonzero(V[:, 2] < 1e-9); top = [V.shape[0] - 1]
    >>> arap = ARAPDeformer(V, F, top, rim)
    >>> X = arap.deform(V[top] + [0, 0, 0.3], iterations=5)
    >>> bool(np.all(np.diff(arap.energies) <= 1e-12 * arap.energies[0]))
    True
    """

    def __init__(self, V, F, handles, fixed=None, *, weights: str = "cotan"):
        self._c = c = _Constraints(V, F, handles, fixed)
        self.V, self.F = c.V, c.F
        self.handles, self.fixed, self.free = c.handles, c.fixed, c.free
        self.weights = weights
        W, self._I, self._J, self._w = _arap_edges(self.V, self.F, weights)
        K = (-W).tocsr()
        Kf = K[self.free]
        self._Kfc = Kf[:, c.constrained].tocsr()
        self._solver = _spd_solver(Kf[:, self.free]) if self.free.size else None
        n = self.V.shape[0]
        self._Bmat = sp.csr_matrix((0.5 * self._w, (self._I, np.arange(self._I.size))), shape=(n, self._I.size))
        self.energies: list[float] = []
        self.rotations = np.broadcast_to(np.eye(3), (n, 3, 3)).copy()

    def _global(self, R, T):
        c = self._c
        e = self.V[self._I] - self.V[self._J]
        Re = np.einsum("kij,kj->ki", R[self._I] + R[self._J], e)
        b = self._Bmat @ Re                                  # sum_j w_ij/2 (R_i + R_j) e_ij
        X = np.zeros_like(self.V)
        X[c.constrained] = T
        if self._solver is not None:
            X[self.free] = self._solver.solve(b[self.free] - self._Kfc @ T)
        return X

    def initial_guess(self, handle_positions) -> np.ndarray:
        """Membrane (order-1 Laplacian) editing with the same factorization: ``R_i = I`` in the global step."""
        T = self._c.targets(handle_positions)
        return self._global(np.broadcast_to(np.eye(3), (self.V.shape[0], 3, 3)), T)

    def deform(self, handle_positions, *, iterations: int = 10, X0=None, tol: float = 0.0) -> np.ndarray:
        r"""Run ``iterations`` local/global steps towards handle targets (h, 3).

        Parameters
        ----------
        handle_positions : (h, 3) array_like
        iterations : int, >= 0
        X0 : (n, 3) array_like, optional
            Starting positions (e.g. the previous frame of an interaction);
            default :meth:`initial_guess`.  Constrained rows are overwritten by the targets.
        tol : float, >= 0
            Stop early when the relative energy decrease of a step is below ``tol``.

        Returns
        -------
        X : (n, 3) ndarray, constrained vertices exactly at their targets.
        """
        T = self._c.targets(handle_positions)
        it = as_nonnegative_int(iterations, name="iterations", maximum=10000)
        if X0 is None:
            X = self.initial_guess(handle_positions)
        else:
            X = as_points(X0, name="X0", dim=3).copy()
            if X.shape != self.V.shape:
                raise ValueError(f"X0: has shape {X.shape}; expected {self.V.shape}")
            X[self._c.constrained] = T
        I, J, w, n = self._I, self._J, self._w, self.V.shape[0]
        self.energies = []
        for _ in range(it):
            R = _local_step(self.V, X, I, J, w, n)
            self.energies.append(_energy(self.V, X, R, I, J, w))
            X = self._global(R, T)
            self.rotations = R
            if tol and len(self.energies) > 1:
                e0, e1 = self.energies[-2], self.energies[-1]
                if e0 - e1 <= tol * max(abs(e0), 1e-300):
                    break
        return X


def arap_deform(V, F, handles, handle_positions, *, fixed=None, iterations: int = 10,
                weights: str = "cotan") -> np.ndarray:
    r"""One-off ARAP deformation, ``ARAPDeformer(V, F, handles, fixed).deform(handle_positions)``.

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    handles : (h,) array_like of int
    handle_positions : (h, 3) array_like of float
    fixed : (c,) array_like of int, optional
    iterations : int
    weights : {"cotan", "uniform"}

    Returns
    -------
    X : (n, 3) ndarray

    Examples
    --------
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(2)
    >>> X = arap_deform(V, F, [0], V[[0]] + [0.1, 0, 0])       # one handle: a translation
    >>> bool(np.allclose(X, V + [0.1, 0, 0]))
    True
    """
    return ARAPDeformer(V, F, handles, fixed, weights=weights).deform(handle_positions, iterations=iterations)


# ----------------------------------------------------------------------------- space deformations

def _bernstein(k, t):
    """Bernstein basis values (N, k+1) of degree k at t (N,)."""
    from math import comb
    i = np.arange(k + 1)
    c = np.array([comb(k, j) for j in i], dtype=float)
    return c * t[:, None] ** i * (1 - t[:, None]) ** (k - i)


class FreeFormDeformation:
    r"""Free-form deformation with a trivariate Bernstein lattice (§12.2).

    Parameters
    ----------
    lo, hi : (3,) array_like of float
        Corners of the lattice box (``hi > lo`` in every coordinate).
    degree : (3,) tuple of int >= 1
        Polynomial degree per axis; the lattice has ``prod(degree + 1)`` control points.

    Attributes
    ----------
    control_points : (l+1, m+1, k+1, 3) ndarray
        The undeformed lattice :math:`p_{ijk} = lo + (i/l, j/m, k/n)\odot(hi - lo)`.

    Notes
    -----
    A point with local coordinates :math:`(s, t, u) \in [0,1]^3` is
    :math:`x = \sum_{ijk} B_i^l(s) B_j^m(t) B_k^n(u)\, p_{ijk}` — exactly the
    notes' cage form :math:`x = \sum_i w_i(x) p_i` with weights that sum to 1
    and reproduce linear functions, so the undeformed lattice reproduces every
    point; moving the :math:`p_{ijk}` to :math:`p'_{ijk}` moves the points
    with the same weights.

    References
    ----------
    T. W. Sederberg, S. R. Parry, "Free-form deformation of solid geometric models",
    SIGGRAPH 1986.

    Examples
    --------
    >>> ffd = FreeFormDeformation([0, 0, 0], [1, 1, 1], degree=(2, 2, 2))
    >>> P = np.array([[0.2, 0.3, 0.4]])
    >>> bool(np.allclose(ffd.deform(P, ffd.control_points), P))
    True
    """

    def __init__(self, lo, hi, *, degree=(2, 2, 2)):
        lo = as_points(np.reshape(lo, (1, -1)), name="lo", dim=3)[0]
        hi = as_points(np.reshape(hi, (1, -1)), name="hi", dim=3)[0]
        if not np.all(hi > lo):
            raise ValueError(f"lo, hi: got lo={lo.tolist()}, hi={hi.tolist()}; expected hi > lo in every coordinate")
        if len(degree) != 3:
            raise ValueError(f"degree: got {degree!r}; expected three integers")
        self.degree = tuple(as_nonnegative_int(d, name="degree", minimum=1, maximum=10) for d in degree)
        self.lo, self.hi = lo, hi
        g = [np.linspace(0, 1, d + 1) for d in self.degree]
        S, T, U = np.meshgrid(*g, indexing="ij")
        self.control_points = lo + np.stack([S, T, U], axis=-1) * (hi - lo)

    def weights(self, P) -> np.ndarray:
        r"""Weights (N, #control points) of points ``P`` (N, 3) inside the box; rows sum to 1."""
        P = as_points(P, name="P", dim=3)
        st = (P - self.lo) / (self.hi - self.lo)
        eps = 1e-9
        out = np.any((st < -eps) | (st > 1 + eps), axis=1)
        if out.any():
            raise ValueError(f"P: point {int(np.flatnonzero(out)[0])} lies outside the lattice box; "
                             "expected points with lo <= p <= hi")
        st = np.clip(st, 0.0, 1.0)
        Bs = [_bernstein(d, st[:, a]) for a, d in enumerate(self.degree)]
        return np.einsum("ni,nj,nk->nijk", *Bs).reshape(P.shape[0], -1)

    def deform(self, P, control_points) -> np.ndarray:
        r"""Positions (N, 3) of ``P`` after moving the lattice to ``control_points`` (same shape as the lattice)."""
        C = np.asarray(control_points)
        if C.shape != self.control_points.shape:
            raise ValueError(f"control_points: has shape {C.shape}; expected finite values of shape "
                             f"{self.control_points.shape}")
        C = as_points(C.reshape(-1, 3), name="control_points", dim=3)
        return self.weights(P) @ C


def rbf_deform(points, centers, displacements, *, kernel: str = "triharmonic") -> np.ndarray:
    r"""Radial-basis-function space deformation interpolating displacements at centres (§12.2).

    Parameters
    ----------
    points : (N, 3) array_like of float
        Points to move (e.g. all mesh vertices).
    centers : (k, 3) array_like of float, distinct, k >= 4 and not coplanar
        Where displacements are prescribed (e.g. handle and fixed vertices).
    displacements : (k, 3) array_like of float
    kernel : {"triharmonic", "biharmonic"}
        :math:`\varphi(r) = r^3` (minimizes the triharmonic energy, C2) or
        :math:`\varphi(r) = r` (biharmonic in 3D).

    Returns
    -------
    Q : (N, 3) ndarray
        ``points + d(points)``.

    Raises
    ------
    ValueError
        Bad shapes, NaN, fewer than 4 centres, coincident or coplanar centres
        (singular system).

    Notes
    -----
    :math:`d(x) = \sum_j w_j\,\varphi(\|x - c_j\|) + Ax + b`, with
    :math:`d(c_i) = \bar d_i` and :math:`\sum_j w_j = 0`, :math:`\sum_j w_j c_j^T = 0`;
    the linear part reproduces affine displacements exactly.

    References
    ----------
    M. Botsch, L. Kobbelt, "Real-time shape editing using radial basis functions",
    Computer Graphics Forum 24(3), 2005.

    Examples
    --------
    >>> C = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1]])
    >>> Q = rbf_deform(C, C, np.tile([0, 0, 0.5], (5, 1)))
    >>> bool(np.allclose(Q, C + [0, 0, 0.5]))
    True
    """
    P = as_points(points, name="points", dim=3)
    C = as_points(centers, name="centers", dim=3, min_count=4)
    D = as_points(displacements, name="displacements", dim=3)
    if D.shape != C.shape:
        raise ValueError(f"displacements: has shape {D.shape}; expected {C.shape} (one per centre)")
    as_choice(kernel, ("triharmonic", "biharmonic"), name="kernel")
    p = 3 if kernel == "triharmonic" else 1
    k = C.shape[0]
    Phi = np.linalg.norm(C[:, None] - C[None], axis=2) ** p
    Pm = np.c_[C, np.ones(k)]
    A = np.block([[Phi, Pm], [Pm.T, np.zeros((4, 4))]])
    rhs = np.vstack([D, np.zeros((4, 3))])
    try:
        sol = np.linalg.solve(A, rhs)
    except np.linalg.LinAlgError:
        sol = None
    if sol is None or not np.all(np.isfinite(sol)) or np.linalg.cond(A) > 1e14:
        raise ValueError("centers: the interpolation system is singular; expected at least 4 distinct, "
                         "non-coplanar centres")
    w, a = sol[:k], sol[k:]
    return P + (np.linalg.norm(P[:, None] - C[None], axis=2) ** p) @ w + np.c_[P, np.ones(P.shape[0])] @ a
