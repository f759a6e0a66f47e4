r"""Mesh parametrization (chapter 11): flattening a disk-like mesh onto the plane.

A parametrization of a triangle mesh ``(V, F)`` with the topology of a disk is
a per-vertex assignment ``UV`` (n, 2) such that the piecewise-linear map
:math:`U: S \to \Omega \subset \mathbb R^2` (and its inverse
:math:`P = U^{-1}` of the notes, §11.1) is a bijection: no triangle is
flipped and the boundary is a simple closed polygon.

Contents (course sections)
--------------------------
* §11.2 distortion: :func:`jacobians`, :func:`singular_values`,
  :func:`distortion` (conformal, area, isometric, Sander stretch, MIPS,
  symmetric Dirichlet), :func:`uv_signed_areas`, :func:`flipped`,
  :func:`is_bijective`.
* §11.3–11.4 fixed-boundary maps: :func:`map_boundary` (circle / square,
  uniform or chord-length spacing), :func:`parametrization_weights`
  (uniform = Tutte, cotan = harmonic, mean value = Floater 2003),
  :func:`tutte`, :func:`harmonic`.
* §11.5 free-boundary conformal maps: :func:`conformal_energy_matrix`,
  its complex form :func:`conformal_energy_hermitian`,
  :func:`conformal_energy`, :func:`lscm` (Lévy et al. 2002, two pinned
  vertices; solved as a complex Hermitian system), :func:`spectral_conformal` (Mullen et al. 2008).
* §11.6 cutting meshes into disks (closed or with holes, any genus, several
  components): :func:`cut_graph` (tree–cotree), :func:`cut_mesh`,
  :func:`cut_to_disk`, :func:`seam_edges`.

Every refusal names the repair: a non-manifold mesh
:func:`geomlab.mesh.make_manifold`, several components
:func:`geomlab.mesh.split_components`, a mesh that is not a disk
:func:`cut_to_disk`, inconsistent orientation :func:`geomlab.mesh.orient`,
split texture seams :func:`geomlab.io.merge_duplicate_vertices`.

Orientation
-----------
Faces are counter-clockwise seen from outside, the boundary loop of
:func:`geomlab.mesh.boundary_loops` runs with the surface on its left, and
every method here maps that loop counter-clockwise, so a valid
parametrization has *positive* signed UV areas (:func:`uv_signed_areas`).

Linear systems are solved with the shared sparse Cholesky helper
:class:`geomlab.linalg.SPDSolver` (the compiled LDL^T of :mod:`geomlab.sparse_ldl`, else SuperLU) when they are
symmetric, and with SuperLU (:func:`scipy.sparse.linalg.splu`) otherwise
(mean-value weights).

References
----------
M. Botsch, L. Kobbelt, M. Pauly, P. Alliez, B. Lévy, *Polygon Mesh
Processing*, AK Peters 2010, chapter 5.
K. Hormann, B. Lévy, A. Sheffer, "Mesh Parameterization: Theory and
Practice", SIGGRAPH 2007 course notes.
M. S. Floater, K. Hormann, "Surface Parameterization: a Tutorial and
Survey", in *Advances in Multiresolution for Geometric Modelling*, 2005.
"""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.sparse.csgraph import connected_components, dijkstra, minimum_spanning_tree

from ._validate import as_choice, as_indices, as_points, check_mesh
from ._triangle_geometry import face_geometry
from .accel import compiled, numba_available
from .laplacian import cotan_laplacian, uniform_laplacian

__all__ = [
    "DISTORTIONS",
    "WEIGHTS",
    "boundary_loop",
    "map_boundary",
    "parametrization_weights",
    "tutte",
    "harmonic",
    "conformal_energy_matrix",
    "conformal_energy_hermitian",
    "conformal_energy",
    "lscm",
    "spectral_conformal",
    "jacobians",
    "singular_values",
    "distortion",
    "uv_signed_areas",
    "flipped",
    "is_bijective",
    "cut_graph",
    "cut_mesh",
    "cut_to_disk",
    "seam_edges",
    "obtuse_disk",
]

#: the per-triangle distortion measures of :func:`distortion`
DISTORTIONS = ("conformal", "area", "isometric", "stretch", "mips", "dirichlet")
#: the edge weights of :func:`parametrization_weights`
WEIGHTS = ("uniform", "cotan", "mean_value")
_SHAPES = ("circle", "square")
_SPACINGS = ("uniform", "chord")


def _spd_solver(A):
    from .linalg import SPDSolver
    return SPDSolver(A, method="cholesky")


# ----------------------------------------------------------------------------- topology checks

def boundary_loop(F) -> np.ndarray:
    r"""The boundary loop of a disk-topology mesh, surface on its left (§11.1).

    Parameters
    ----------
    F : (m, 3) array_like of int

    Returns
    -------
    loop : (b,) ndarray of int64
        Boundary vertices in order (consecutive entries and last → first are
        boundary edges), traversed like the faces' half-edges.

    Raises
    ------
    ValueError
        If the mesh is not manifold (names :func:`geomlab.mesh.make_manifold`),
        has several components (names :func:`geomlab.mesh.split_components`),
        or is not a topological disk: closed, several boundary loops or
        :math:`\chi \ne 1` (names the counts and :func:`cut_to_disk`).

    Notes
    -----
    A connected manifold mesh is a disk iff it has one boundary loop and
    :math:`\chi = v - e + f = 1`.

    Examples
    --------
    >>> boundary_loop([[0, 1, 2], [0, 2, 3]]).tolist()
    [0, 1, 2, 3]
    """
    from .mesh import boundary_loops, check_manifold, connected_components as cc, euler_characteristic
    F = check_manifold(F)
    ncomp = cc(F)[0]
    if ncomp != 1:
        raise ValueError(f"F: the mesh has {ncomp} connected components; expected one topological disk; "
                         "parametrize each component separately: geomlab.mesh.split_components(V, F) "
                         "(cut them to disks first with geomlab.parametrization.cut_to_disk(V, F))")
    loops = boundary_loops(F)
    chi = euler_characteristic(F)
    if len(loops) != 1 or chi != 1:
        what = ("is closed (no boundary loop)" if not loops else f"has {len(loops)} boundary loops")
        g = (2 - chi - len(loops)) / 2
        g = int(g) if g == int(g) else g
        raise ValueError(f"F: the mesh {what} and Euler characteristic {chi} (genus {g}); expected a "
                         "topological disk (1 boundary loop, chi = 1); cut it into a disk with "
                         "geomlab.parametrization.cut_to_disk(V, F)")
    return loops[0]


def _seam_hint(V, F) -> str:
    """Extra advice when boundary vertices coincide with other vertices (a split texture seam)."""
    from .mesh import boundary_vertices
    used = np.unique(F)
    _, inv, cnt = np.unique(V[used], axis=0, return_inverse=True, return_counts=True)
    dup = used[(cnt[inv.ravel()] > 1) & boundary_vertices(F, n_vertices=V.shape[0])[used]]
    if dup.size == 0:
        return ""
    return (f"; {dup.size} boundary vertices (e.g. {dup[:5].tolist()}) sit at the same position as another "
            "vertex: if these are split texture seams, merge them first with "
            "geomlab.io.merge_duplicate_vertices(V, F) (or load_mesh(..., merge_seams=True))")


def _disk(V, F):
    """Validated ``V``, ``F`` of a consistently oriented manifold disk and its boundary loop."""
    return _disk_with_edge_map(V, F)[:3]


def _disk_with_edge_map(V, F):
    """:func:`_disk` and the edge map ``(E, fe)`` of :func:`geomlab.mesh.edge_map` it checked.

    One edge map serves all the checks (and the caller's boundary half-edges); any failure is
    reported by :func:`_disk_refusal`, whose checks (in this order) name the problem and its repair.
    """
    from .mesh import boundary_loops_from_edge_map as _loops_em
    from .mesh import components_from_edge_map as _components
    from .mesh import edge_map as _edge_map
    from .mesh import inconsistent_edges_from_edge_map as _inconsistent_em
    V, F = check_mesh(V, F)
    E, fe = _edge_map(F)
    # Only the edges are tested for manifoldness here: the vertices follow from the other checks.
    # Split every pinched vertex into its k_v fans (make_manifold): a connected orientable surface
    # with chi' = chi + sum(k_v - 1) = 2 - 2g - b', and boundary_loops counts the b' loops of that
    # split mesh; so chi = 1 with one loop forces g = 0 and no pinched vertex.
    if np.bincount(fe.ravel(), minlength=E.shape[0]).max() > 2:
        return (*_disk_refusal(V, F), E, fe)
    if _components(F, fe, E.shape[0])[0] != 1:
        return (*_disk_refusal(V, F), E, fe)
    used = np.bincount(F.ravel(), minlength=V.shape[0]) > 0
    chi = int(used.sum()) - E.shape[0] + F.shape[0]
    loops = _loops_em(F, E, fe) if chi == 1 else []
    if len(loops) != 1 or _inconsistent_em(F, E, fe).shape[0] or not used.all():
        return (*_disk_refusal(V, F), E, fe)
    return V, F, loops[0], E, fe


def _disk_refusal(V, F):
    """The disk checks one by one, raising the first failure's message (see :func:`_disk`)."""
    from .mesh import inconsistent_edges
    try:
        loop = boundary_loop(F)
    except ValueError as exc:
        msg = str(exc)
        if "topological disk" in msg and "non-manifold" not in msg:
            raise ValueError(msg + _seam_hint(V, F)) from None
        raise
    bad = inconsistent_edges(F)
    if bad.shape[0]:
        raise ValueError(f"F: edge(s) {bad[:10].tolist()} are traversed in the same direction by both of their "
                         "faces (inconsistent orientation); expected consistently oriented faces; repair it "
                         "with geomlab.mesh.orient(F)")
    used = np.zeros(V.shape[0], dtype=bool)
    used[F.ravel()] = True
    if not used.all():
        bad = np.flatnonzero(~used)[:10].tolist()
        raise ValueError(f"V: vertices {bad} are not referenced by any face; expected every vertex in a face; "
                         "drop them with geomlab.mesh.split_components(V, F)[0][:2] "
                         "(or cut_to_disk(V, F), which keeps only the vertices the faces use)")
    return V, F, loop


# ----------------------------------------------------------------------------- boundary maps

def map_boundary(V, loop, *, shape: str = "circle", spacing: str = "chord") -> np.ndarray:
    r"""Place a boundary loop on a convex curve: unit circle or square (§11.3.3).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    loop : (b,) array_like of int, b >= 3
        Boundary vertices in order (e.g. :func:`boundary_loop`).
    shape : {"circle", "square"}
        Unit circle, or the square :math:`[-1, 1]^2` with the four loop
        vertices nearest to the parameters 0, ¼, ½, ¾ snapped to its corners.
    spacing : {"chord", "uniform"}
        Parameter of vertex k: cumulative chord length :math:`t_k = \sum_{l<k}
        \|x_{l+1} - x_l\| / L` (default), or :math:`t_k = k / b`.

    Returns
    -------
    UV : (b, 2) ndarray of float
        Positions in loop order, counter-clockwise, ``UV[0]`` at angle 0 /
        the corner (1, -1).

    Raises
    ------
    ValueError
        Bad ``V``, ``loop`` with fewer than 3 or out-of-range indices, bad option,
        or a loop of zero length with chord spacing.

    Notes
    -----
    Circle: :math:`u_k = (\cos 2\pi t_k, \sin 2\pi t_k)`.  A square is convex but
    not strictly convex: Tutte's theorem then needs that no triangle has its
    three vertices on one side (Floater 2003).

    Examples
    --------
    >>> V = np.array([[0., 0, 0], [2, 0, 0], [2, 1, 0], [0, 1, 0]])
    >>> map_boundary(V, [0, 1, 2, 3], spacing="uniform").round(12).tolist()
    [[1.0, 0.0], [0.0, 1.0], [-1.0, 0.0], [-0.0, -1.0]]
    """
    V = as_points(V, name="V")
    loop = as_indices(loop, V.shape[0], name="loop")
    if loop.size < 3:
        raise ValueError(f"loop: has {loop.size} vertices; expected at least 3")
    as_choice(shape, _SHAPES, name="shape")
    as_choice(spacing, _SPACINGS, name="spacing")
    b = loop.size
    if spacing == "uniform":
        t = np.arange(b) / b
    else:
        seg = np.linalg.norm(V[np.roll(loop, -1)] - V[loop], axis=1)
        L = seg.sum()
        if not L > 0:
            raise ValueError("loop: has zero length; expected distinct boundary positions for chord spacing")
        t = np.concatenate([[0.0], np.cumsum(seg)[:-1]]) / L
    if shape == "circle":
        return np.stack([np.cos(2 * np.pi * t), np.sin(2 * np.pi * t)], axis=1)
    if b < 4:
        raise ValueError(f"loop: has {b} vertices; a square boundary needs at least 4")
    # snap the vertices nearest to 0, 1/4, 1/2, 3/4 to the corners (keeping the order)
    t = t.copy()
    for c in (0.25, 0.5, 0.75):
        k = int(np.argmin(np.abs(t - c)))
        t[k] = c
    t = np.maximum.accumulate(t)                       # monotone after snapping
    s = 4.0 * t                                        # side index + fraction
    side = np.minimum(np.floor(s).astype(int), 3)
    f = s - side
    corners = np.array([[1.0, -1.0], [1.0, 1.0], [-1.0, 1.0], [-1.0, -1.0]])
    return corners[side] + f[:, None] * (corners[(side + 1) % 4] - corners[side])


# ----------------------------------------------------------------------------- weights

def parametrization_weights(V, F, *, kind: str = "uniform") -> sp.csr_matrix:
    r"""Edge-weight matrix ``W`` of a barycentric/harmonic map (§11.3–11.4).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    kind : {"uniform", "cotan", "mean_value"}
        * ``"uniform"``: :math:`w_{ij} = 1` (Tutte 1963), the graph Laplacian.
        * ``"cotan"``: :math:`w_{ij} = \tfrac12(\cot\alpha_{ij} + \cot\beta_{ij})`
          (harmonic map, Pinkall & Polthier 1993, Eck et al. 1995); **negative**
          when :math:`\alpha_{ij} + \beta_{ij} > \pi`.
        * ``"mean_value"``: :math:`w_{ij} = \frac{\tan(\gamma_{ij}/2) +
          \tan(\delta_{ij}/2)}{\|x_j - x_i\|}` with :math:`\gamma, \delta`
          the angles *at* :math:`x_i` of the two triangles on edge ij
          (Floater 2003); always positive, not symmetric.

    Returns
    -------
    W : (n, n) csr_matrix
        Off-diagonal weights on the edges, diagonal :math:`-\sum_j w_{ij}`
        (rows sum to zero; the same sign convention as ``L_w``).

    Raises
    ------
    ValueError
        Bad ``V``/``F`` or ``kind``.

    Notes
    -----
    The map solves :math:`\sum_j w_{ij}(u_j - u_i) = 0` at every interior
    vertex, i.e. :math:`u_i = \sum_j \lambda_{ij} u_j` with
    :math:`\lambda_{ij} = w_{ij}/\sum_k w_{ik}` — a convex combination iff the
    weights are positive.

    References
    ----------
    W. T. Tutte, "How to draw a graph", Proc. London Math. Soc. 13, 1963.
    M. Eck et al., "Multiresolution analysis of arbitrary meshes", SIGGRAPH 1995.
    M. S. Floater, "Mean value coordinates", CAGD 20(1), 2003.

    Examples
    --------
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]]); F = np.array([[0, 1, 2]])
    >>> W = parametrization_weights(V, F, kind="mean_value")
    >>> bool(abs(W.sum(axis=1)).max() < 1e-12 and (W.toarray()[~np.eye(3, dtype=bool)] > 0).all())
    True
    """
    V, F = check_mesh(V, F)
    as_choice(kind, WEIGHTS, name="kind")
    n = V.shape[0]
    if kind == "uniform":
        return uniform_laplacian(F, n_vertices=n)
    if kind == "cotan":
        return cotan_laplacian(V, F)
    from .ddg import corner_angles
    th = corner_angles(V, F)                              # (m, 3) angle at F[:, k]
    tn = np.tan(0.5 * th)
    I = np.concatenate([F[:, 0], F[:, 0], F[:, 1], F[:, 1], F[:, 2], F[:, 2]])
    J = np.concatenate([F[:, 1], F[:, 2], F[:, 2], F[:, 0], F[:, 0], F[:, 1]])
    T = np.concatenate([tn[:, 0], tn[:, 0], tn[:, 1], tn[:, 1], tn[:, 2], tn[:, 2]])
    length = np.linalg.norm(V[J] - V[I], axis=1)
    w = np.divide(T, length, out=np.zeros_like(T), where=length > 0)
    W = sp.coo_matrix((w, (I, J)), shape=(n, n)).tocsr()
    d = np.asarray(W.sum(axis=1)).ravel()
    return (W - sp.diags(d)).tocsr()


# ----------------------------------------------------------------------------- fixed-boundary maps

def _boundary_positions(V, loop, boundary, spacing):
    if isinstance(boundary, str):
        as_choice(boundary, _SHAPES, name="boundary")
        return map_boundary(V, loop, shape=boundary, spacing=spacing)
    B = as_points(boundary, name="boundary", dim=2)
    if B.shape[0] != loop.size:
        raise ValueError(f"boundary: has {B.shape[0]} rows; expected one (u, v) per boundary-loop vertex "
                         f"({loop.size}, in the order of boundary_loop(F))")
    return B


def tutte(V, F, *, boundary="circle", weights: str = "uniform", spacing: str = "chord") -> np.ndarray:
    r"""Fixed-boundary (Tutte / harmonic / mean-value) parametrization of a disk (§11.3).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
        A topological disk (one boundary loop, :math:`\chi = 1`).
    boundary : {"circle", "square"} or (b, 2) array_like
        Convex shape for the boundary (see :func:`map_boundary`), or explicit
        positions of the vertices of :func:`boundary_loop` in its order.
    weights : {"uniform", "cotan", "mean_value"}
        See :func:`parametrization_weights`.
    spacing : {"chord", "uniform"}
        Boundary spacing when ``boundary`` is a shape name.

    Returns
    -------
    UV : (n, 2) ndarray of float

    Raises
    ------
    ValueError
        Bad or non-manifold mesh, not a disk, unreferenced vertices, bad options.

    Notes
    -----
    With boundary values :math:`u_B` fixed, the interior values solve
    :math:`W_{II}\,u_I = -W_{IB}\,u_B` (the notes' ":math:`L u = 0` with the
    boundary substituted").  **Tutte's theorem** (Tutte 1963; Floater 1997/2003
    for arbitrary positive weights): if the boundary is mapped homeomorphically
    to a convex polygon and every interior vertex is a *convex* combination of
    its neighbours (positive weights), the map is a bijection (no flipped
    triangles) — provided no triangle has its three vertices on one straight
    side of the polygon.  Uniform and mean-value weights are positive; cotan
    weights can be negative on meshes with obtuse triangles, and then the
    harmonic map may flip triangles.

    References
    ----------
    W. T. Tutte 1963; M. S. Floater, "Parametrization and smooth
    approximation of surface triangulations", CAGD 14, 1997; M. S. Floater,
    "One-to-one piecewise linear mappings over triangulations", Math. Comp. 72, 2003.

    Examples
    --------
    >>> from geomlab.meshgen import hemisphere
    >>> V, F = hemisphere(16, 4)
    >>> UV = tutte(V, F)
    >>> int(flipped(F, UV).sum()), bool(np.allclose(np.linalg.norm(UV[boundary_loop(F)], axis=1), 1))
    (0, True)
    """
    V, F, loop = _disk(V, F)
    as_choice(weights, WEIGHTS, name="weights")
    as_choice(spacing, _SPACINGS, name="spacing")
    UVb = _boundary_positions(V, loop, boundary, spacing)
    W = parametrization_weights(V, F, kind=weights)
    n = V.shape[0]
    interior = np.ones(n, dtype=bool)
    interior[loop] = False
    I = np.flatnonzero(interior)
    UV = np.zeros((n, 2))
    UV[loop] = UVb
    if I.size:
        WI = W[I]                                             # interior rows; boundary columns -> rhs
        rhs = -(WI[:, loop] @ UVb)
        A = WI[:, I]
        if weights == "mean_value":
            UV[I] = spla.splu(A.tocsc()).solve(rhs)
        else:
            UV[I] = _spd_solver(-A).solve(-rhs)
    return UV


def harmonic(V, F, *, boundary="circle", spacing: str = "chord") -> np.ndarray:
    r"""Discrete harmonic map of a disk (cotan weights), §11.4.

    Equal to ``tutte(V, F, boundary=boundary, weights="cotan", spacing=spacing)``.

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    boundary : {"circle", "square"} or (b, 2) array_like
    spacing : {"chord", "uniform"}

    Returns
    -------
    UV : (n, 2) ndarray

    Raises
    ------
    ValueError
        As :func:`tutte`.

    Notes
    -----
    Minimizes the Dirichlet ("spring") energy
    :math:`E_D = \tfrac12\int_S \|\nabla u\|^2 + \|\nabla v\|^2 = -\tfrac12(u^T L_w u + v^T L_w v)`
    with the boundary fixed; the cotangent weights are the spring constants.
    Linear functions are harmonic on a planar mesh, so a planar mesh with its
    own boundary positions is reproduced exactly.

    References
    ----------
    U. Pinkall, K. Polthier, Experimental Math. 2(1), 1993; Eck et al., SIGGRAPH 1995.

    Examples
    --------
    >>> from geomlab.meshgen import disk
    >>> V, F = disk(4, 12)
    >>> UV = harmonic(V, F, boundary=V[boundary_loop(F), :2])
    >>> bool(np.allclose(UV, V[:, :2], atol=1e-10))
    True
    """
    return tutte(V, F, boundary=boundary, weights="cotan", spacing=spacing)


# ----------------------------------------------------------------------------- free boundary (conformal)

def conformal_energy_matrix(V, F) -> sp.csr_matrix:
    r"""Matrix ``Q`` (2n, 2n) of the discrete conformal energy :math:`E_C = E_D - A` (§11.5).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
        Manifold, consistently oriented, with boundary.

    Returns
    -------
    Q : (2n, 2n) csr_matrix, symmetric positive semi-definite
        For ``x = UV.T.ravel()`` = :math:`(u_0..u_{n-1}, v_0..v_{n-1})`,
        :math:`E_C(UV) = x^T Q x`.  The real form ``[[Re H, -Im H], [Im H, Re H]]`` of
        :func:`conformal_energy_hermitian`.

    Raises
    ------
    ValueError
        Bad or non-manifold mesh.

    Notes
    -----
    :math:`E_D = \tfrac12 (u^T K u + v^T K v)` with :math:`K = -L_w` and the
    signed image area :math:`A = \tfrac12 \sum_{(i\to j) \in \partial S}
    (u_i v_j - u_j v_i)`.  Since :math:`E_D \ge A` with equality iff the map
    is conformal (Cauchy–Riemann), :math:`Q = \tfrac12\,\mathrm{diag}(K, K) - S`
    is PSD; it is the LSCM energy of Lévy et al. 2002 summed over triangles
    (Desbrun et al. 2002, Mullen et al. 2008).

    References
    ----------
    P. Mullen, Y. Tong, P. Alliez, M. Desbrun, "Spectral conformal
    parameterization", SGP 2008; M. Desbrun, M. Meyer, P. Alliez, "Intrinsic
    parameterizations of surface meshes", Eurographics 2002.

    Examples
    --------
    >>> from geomlab.meshgen import disk
    >>> V, F = disk(3, 10)
    >>> x = V[:, :2].T.ravel()                    # the identity map of a planar mesh is conformal
    >>> bool(abs(x @ (conformal_energy_matrix(V, F) @ x)) < 1e-12)
    True
    """
    H = conformal_energy_hermitian(V, F)
    # the complex entry a + ib acts on (u, v) as the rotation-scale block [[a, -b], [b, a]]
    Q = sp.bmat([[H.real, -H.imag], [H.imag, H.real]], format="csr")
    Q.eliminate_zeros()
    return Q


def conformal_energy_hermitian(V, F) -> sp.csr_matrix:
    r"""The conformal energy as a complex Hermitian form: :math:`E_C = z^H H z`, ``z = u + i v`` (§11.5).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
        Manifold, consistently oriented, with boundary.

    Returns
    -------
    H : (n, n) csr_matrix of complex128, Hermitian positive semi-definite
        :math:`H = \tfrac12 K + \tfrac{i}{4} B` with :math:`K = -L_w` (the cotangent weights of
        :func:`geomlab.laplacian.cotan_laplacian`) and :math:`B_{ab} = 1 = -B_{ba}` for every
        boundary half-edge :math:`a \to b` (surface on its left).

    Raises
    ------
    ValueError
        Bad or non-manifold mesh.

    Notes
    -----
    The real matrix :math:`Q` of :func:`conformal_energy_matrix` couples :math:`(u_i, v_i)` and
    :math:`(u_j, v_j)` only through blocks :math:`\begin{pmatrix} a & -b \\ b & a\end{pmatrix}`,
    which multiply like the complex number :math:`a + ib`: with :math:`z = u + iv`,
    :math:`Q x = y \iff H z = y_u + i y_v` and :math:`x^T Q x = z^H H z`.  This is how Lévy et al.
    write LSCM (complex :math:`U_j = u_j + i v_j`); the area term is
    :math:`\tfrac12\sum_{a\to b}(u_a v_b - u_b v_a) = \tfrac12\,\mathrm{Im}\sum_{a \to b} \bar z_a z_b`.
    An :math:`n \times n` Hermitian factorization has a quarter of the index work of the
    :math:`2n \times 2n` real one and half its multiply-adds (:func:`lscm` solves it).

    References
    ----------
    B. Lévy, S. Petitjean, N. Ray, J. Maillot, "Least squares conformal maps for automatic
    texture atlas generation", SIGGRAPH 2002 (§4, the complex form); P. Mullen et al., SGP 2008.

    Examples
    --------
    >>> from geomlab.meshgen import disk
    >>> V, F = disk(3, 10)
    >>> z = V[:, 0] + 1j * V[:, 1]                # the identity map of a planar mesh is conformal
    >>> H = conformal_energy_hermitian(V, F)
    >>> bool(abs(z.conj() @ (H @ z)) < 1e-12), bool(abs(H - H.conj().T).max() == 0)
    (True, True)
    """
    V, F, E, fe = _manifold_with_edge_map(V, F)
    n = V.shape[0]
    return _hermitian_system(V, F, E, fe, np.ones(n, dtype=bool), np.zeros(n))[0]


def _manifold_with_edge_map(V, F):
    """``check_mesh`` and the edge-manifold / orientation checks of the conformal energy, with the
    edge map ``(E, fe)`` they used."""
    from .mesh import check_manifold, edge_map
    V, F = check_mesh(V, F)
    check_manifold(F)
    return (V, F, *edge_map(F))


def _hermitian_system(V, F, E, fe, keep, z):
    """The conformal energy's Hermitian form restricted to the vertices ``keep`` (n,) bool: ``H_KK``
    as canonical CSR, and ``-H_KP z_P``, the other vertices ``P`` moved to the right-hand side
    with their values ``z`` (n,).

    ``V``, ``F`` validated (manifold, oriented); ``E, fe``: their :func:`geomlab.mesh.edge_map`.
    One pass over the corners and edges by :func:`_hermitian_system_arrays` (compiled when numba
    is there), the cotangents from :func:`geomlab._triangle_geometry.face_geometry`.
    """
    number = np.full(V.shape[0], -1, dtype=np.int64)
    kept = np.flatnonzero(keep)
    number[kept] = np.arange(kept.size)                    # increasing: E stays sorted, i < j
    kernel = compiled(_hermitian_system_arrays) if numba_available() else _hermitian_system_arrays
    indptr, cols, vals, rhs = kernel(face_geometry(V, F)[3], F, fe, E, number, kept.size,
                                     np.asarray(z, dtype=np.complex128))
    return sp.csr_matrix((vals, cols, indptr), shape=(kept.size, kept.size)), rhs


def _hermitian_system_arrays(cot, F, fe, E, number, n, z):
    """``(indptr, indices, data, rhs)`` of :func:`_hermitian_system` (plain Python, compiled when numba
    is there).

    1. Edge values ``h_e`` for the edges ``E`` (pairs ``i < j``, sorted): ``Re h_e = -w_e``, minus the
       sum of ``cot / 4`` over the corners facing edge e (``K / 2``, ``K = -L_w``); ``Im h_e = +-1/4``
       on a boundary edge, ``+`` when its half-edge runs from ``E[e, 0]`` to ``E[e, 1]`` (the area
       term); the diagonal ``d_v = sum_e w_e`` over the edges at v.  ``H`` has ``h_e`` at ``E[e]``,
       ``conj(h_e)`` at the transpose.
    2. Kept row ``r = number[v]`` holds, by increasing column, the edges with ``E[e, 1] = v`` (met
       in increasing ``E[e, 0]``, as ``E`` is sorted), the diagonal, then the edges with
       ``E[e, 0] = v``; an edge to a vertex not kept moves ``H[r, j] z_j`` to the right-hand side.
       Zero values (right angles: zero cotan weights) are left out.
    """
    m = F.shape[0]
    ne = E.shape[0]
    w = np.zeros(ne)
    sides = np.zeros(ne, dtype=np.int64)
    for f in range(m):
        for k in range(3):
            sides[fe[f, k]] += 1
            w[fe[f, (k + 1) % 3]] += 0.25 * cot[k, f]      # corner k faces edge (F[f, k+1], F[f, k+2])
    h = np.empty(ne, dtype=np.complex128)
    for e in range(ne):
        h[e] = -w[e]
    for f in range(m):
        for k in range(3):
            e = fe[f, k]
            if sides[e] == 1:                              # boundary half-edge F[f, k] -> F[f, k+1]
                h[e] += 0.25j if F[f, k] < F[f, (k + 1) % 3] else -0.25j
    d = np.zeros(number.size)
    for e in range(ne):
        d[E[e, 0]] += w[e]
        d[E[e, 1]] += w[e]
    indptr = np.zeros(n + 1, dtype=np.int64)
    rhs = np.zeros(n, dtype=np.complex128)
    for i in range(n):
        indptr[i + 1] = 1
    for e in range(ne):
        a = number[E[e, 0]]
        b = number[E[e, 1]]
        if a >= 0 and b >= 0:
            if h[e] != 0:
                indptr[a + 1] += 1
                indptr[b + 1] += 1
        elif a >= 0:                                       # H[i, j] z_j to the right-hand side
            rhs[a] -= h[e] * z[E[e, 1]]
        elif b >= 0:                                       # H[j, i] = conj(h)
            rhs[b] -= h[e].conjugate() * z[E[e, 0]]
    for i in range(n):
        indptr[i + 1] += indptr[i]
    cols = np.empty(indptr[n], dtype=np.int64)
    vals = np.empty(indptr[n], dtype=np.complex128)
    fill = indptr[:n].copy()
    for e in range(ne):                                    # below the diagonal: row E[e, 1]
        a = number[E[e, 0]]
        b = number[E[e, 1]]
        if a >= 0 and b >= 0 and h[e] != 0:
            cols[fill[b]] = a
            vals[fill[b]] = h[e].conjugate()
            fill[b] += 1
    for v in range(number.size):
        r = number[v]
        if r >= 0:
            cols[fill[r]] = r
            vals[fill[r]] = d[v]
            fill[r] += 1
    for e in range(ne):                                    # above: row E[e, 0]
        a = number[E[e, 0]]
        b = number[E[e, 1]]
        if a >= 0 and b >= 0 and h[e] != 0:
            cols[fill[a]] = b
            vals[fill[a]] = h[e]
            fill[a] += 1
    return indptr, cols, vals, rhs


def conformal_energy(V, F, UV) -> float:
    r"""Discrete conformal energy :math:`E_C = E_D - A \ge 0` of a map ``UV`` (§11.5).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    UV : (n, 2) ndarray of float

    Returns
    -------
    E : float
        Zero iff the piecewise-linear map is conformal (a similarity on every
        triangle, all with the same rotation-and-scale field being holomorphic).

    Raises
    ------
    ValueError
        Bad mesh or ``UV`` shape.

    Examples
    --------
    >>> from geomlab.meshgen import disk
    >>> V, F = disk(3, 10)
    >>> abs(conformal_energy(V, F, 2 * V[:, :2])) < 1e-12
    True
    """
    V, F = check_mesh(V, F)
    UV = as_points(UV, name="UV", dim=2)
    if UV.shape[0] != V.shape[0]:
        raise ValueError(f"UV: has {UV.shape[0]} rows; expected {V.shape[0]} (one per vertex)")
    x = UV.T.ravel()
    return float(x @ (conformal_energy_matrix(V, F) @ x))


def _farthest_boundary_pair(V, loop):
    P = V[loop]
    D = P - P[0]
    a = int(np.argmax(np.einsum("ij,ij->i", D, D)))
    D = P - P[a]
    b = int(np.argmax(np.einsum("ij,ij->i", D, D)))
    return int(loop[a]), int(loop[b])


def lscm(V, F, *, pinned=None, pinned_uv=None) -> np.ndarray:
    r"""Least-squares conformal map with two pinned vertices (§11.5).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
        A topological disk.
    pinned : (2,) array_like of int, optional
        The two vertices whose UV is prescribed (default: two boundary
        vertices far apart).
    pinned_uv : (2, 2) array_like of float, optional
        Their positions (default ``(0, 0)`` and ``(d, 0)`` with ``d`` their
        3D distance, so the map has roughly the scale of the surface).

    Returns
    -------
    UV : (n, 2) ndarray of float
        ``UV[pinned] == pinned_uv`` exactly.

    Raises
    ------
    ValueError
        Bad/non-manifold mesh, not a disk, pinned indices out of range or equal,
        coincident pinned positions.

    Notes
    -----
    Conformality of the inverse map means :math:`P_v = n \times P_u` on every
    triangle (the Cauchy–Riemann equations); LSCM minimizes the squared
    violation, which summed over triangles is :math:`E_C = x^T Q x`
    (:func:`conformal_energy_matrix`).  Pinning two vertices removes the
    4-dimensional kernel of similarities (translation, rotation, scale):
    :math:`Q_{FF}\,x_F = -Q_{FP}\,x_P`, a sparse SPD system, solved in its complex form
    :math:`H_{FF}\,z_F = -H_{FP}\,z_P` (:func:`conformal_energy_hermitian`, ``z = u + iv``:
    the same solution, half the factorization work).  The boundary is
    free; triangles rarely flip but the image may overlap globally.

    References
    ----------
    B. Lévy, S. Petitjean, N. Ray, J. Maillot, "Least squares conformal maps for
    automatic texture atlas generation", SIGGRAPH 2002.

    Examples
    --------
    >>> from geomlab.meshgen import hemisphere
    >>> V, F = hemisphere(16, 4)
    >>> UV = lscm(V, F)
    >>> int(flipped(F, UV).sum())
    0
    """
    V, F, loop, E, fe = _disk_with_edge_map(V, F)
    n = V.shape[0]
    if pinned is None:                                     # (distinct boundary vertices: no check)
        p = np.array(_farthest_boundary_pair(V, loop))
    else:
        p = as_indices(pinned, n, name="pinned")
        if p.size != 2 or p[0] == p[1]:
            raise ValueError(f"pinned: got {p.tolist()}; expected two distinct vertex indices")
    if pinned_uv is None:
        P = np.array([[0.0, 0.0], [np.linalg.norm(V[p[1]] - V[p[0]]), 0.0]])
    else:
        P = as_points(pinned_uv, name="pinned_uv", dim=2)
        if P.shape[0] != 2:
            raise ValueError(f"pinned_uv: has shape {P.shape}; expected (2, 2)")
    if not np.linalg.norm(P[1] - P[0]) > 0:
        raise ValueError("pinned_uv: the two positions coincide; expected distinct positions")
    # the Hermitian form H (n x n, z = u + iv) by edges; the pinned vertices P are eliminated:
    # H_FF z_F = -H_FP z_P over the free ones F
    free = np.ones(n, dtype=bool)
    free[p] = False
    z = np.zeros(n, dtype=np.complex128)
    z[p] = P[:, 0] + 1j * P[:, 1]
    Hff, rhs = _hermitian_system(V, F, E, fe, free, z)
    z[free] = _spd_solver(Hff).solve(rhs)
    return z.view(np.float64).reshape(n, 2)                # (u, v) = (Re z, Im z), no copy


def spectral_conformal(V, F) -> np.ndarray:
    r"""Spectral conformal parametrization (Mullen et al. 2008), §11.5.

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
        A topological disk.

    Returns
    -------
    UV : (n, 2) ndarray of float
        Centred at the origin and scaled so that the total UV area equals the
        surface area.  Defined up to a rotation.

    Raises
    ------
    ValueError
        Bad/non-manifold mesh, not a disk.

    Notes
    -----
    Instead of pinning, minimize :math:`x^T Q x` subject to
    :math:`x^T B x = 1` and :math:`x \perp_B` constants, with ``B`` the
    lumped boundary mass (half the incident boundary edge lengths): the
    Fiedler vector of :math:`Q x = \lambda B x`.  Since ``B`` lives on the
    boundary and :math:`Q_{II} = \tfrac12\mathrm{diag}(K_{II}, K_{II})`, the
    interior is the harmonic extension :math:`u_I = -K_{II}^{-1}K_{IB}u_B` and
    the problem reduces to a dense :math:`2b \times 2b` eigenproblem on the
    Schur complement :math:`K_{BB} - K_{BI}K_{II}^{-1}K_{IB}`
    (a Dirichlet-to-Neumann operator); cost :math:`O(b^3)`.

    References
    ----------
    P. Mullen, Y. Tong, P. Alliez, M. Desbrun, "Spectral conformal
    parameterization", Computer Graphics Forum 27(5) (SGP), 2008.

    Examples
    --------
    >>> from geomlab.meshgen import hemisphere
    >>> V, F = hemisphere(16, 4)
    >>> UV = spectral_conformal(V, F)
    >>> int(flipped(F, UV).sum())
    0
    """
    import scipy.linalg as sla
    V, F, loop = _disk(V, F)
    n = V.shape[0]
    K = (-cotan_laplacian(V, F)).tocsr()
    interior = np.setdiff1d(np.arange(n), loop)
    b = loop.size
    Kbb = K[loop][:, loop].toarray()
    Kbi = K[loop][:, interior]
    if interior.size:
        sol = _spd_solver(K[interior][:, interior])
        Hib = sol.solve(np.ascontiguousarray(Kbi.T.toarray()))        # K_II^{-1} K_IB
        Ks = Kbb - Kbi @ Hib
    else:
        Hib, Ks = None, Kbb
    Ks = 0.5 * (Ks + Ks.T)
    k = np.arange(b)
    S = np.zeros((2 * b, 2 * b))                                      # area form on the loop
    S[k, b + (k + 1) % b] += 0.25
    S[b + (k + 1) % b, k] += 0.25
    S[(k + 1) % b, b + k] -= 0.25
    S[b + k, (k + 1) % b] -= 0.25
    Qb = 0.5 * sla.block_diag(Ks, Ks) - S
    seg = np.linalg.norm(V[np.roll(loop, -1)] - V[loop], axis=1)
    mass = 0.5 * (seg + np.roll(seg, 1))
    Bm = np.concatenate([mass, mass])
    w, X = sla.eigh(Qb, np.diag(Bm), subset_by_index=[0, 2])
    xb = X[:, 2]
    UV = np.zeros((n, 2))
    UV[loop, 0], UV[loop, 1] = xb[:b], xb[b:]
    if Hib is not None:
        UV[interior] = -(Hib @ UV[loop])
    UV -= UV.mean(axis=0)
    from .ddg import face_areas
    a_uv = np.abs(uv_signed_areas(F, UV)).sum()
    UV *= np.sqrt(face_areas(V, F).sum() / a_uv) if a_uv > 0 else 1.0
    return UV


# ----------------------------------------------------------------------------- distortion

def _check_uv(V, F, UV):
    V, F = check_mesh(V, F)
    UV = as_points(UV, name="UV", dim=2)
    if UV.shape[0] != V.shape[0]:
        raise ValueError(f"UV: has {UV.shape[0]} rows; expected {V.shape[0]} (one (u, v) per vertex)")
    return V, F, UV


def uv_signed_areas(F, UV) -> np.ndarray:
    r"""Signed areas of the triangles in the parameter plane, (m,) (§11.1).

    Parameters
    ----------
    F : (m, 3) array_like of int
    UV : (n, 2) array_like of float

    Returns
    -------
    A : (m,) ndarray
        :math:`\tfrac12 \det(u_1 - u_0, u_2 - u_0)`: positive for
        counter-clockwise (correctly oriented) triangles, negative for flipped ones.

    Raises
    ------
    ValueError
        Bad ``F`` or ``UV``, indices out of range.

    Examples
    --------
    >>> uv_signed_areas([[0, 1, 2], [0, 2, 1]], [[0, 0], [1, 0], [0, 1]]).tolist()
    [0.5, -0.5]
    """
    UV = as_points(UV, name="UV", dim=2)
    from ._validate import as_faces
    F = as_faces(F, n_vertices=UV.shape[0])
    a = UV[F[:, 1]] - UV[F[:, 0]]
    b = UV[F[:, 2]] - UV[F[:, 0]]
    return 0.5 * (a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0])


def flipped(F, UV, *, tol: float = 0.0) -> np.ndarray:
    r"""Boolean mask (m,) of flipped or degenerate UV triangles (signed area <= tol).

    Parameters
    ----------
    F : (m, 3) array_like of int
    UV : (n, 2) array_like of float
    tol : float
        Areas ``<= tol`` count as flipped (default 0: degenerate triangles count).

    Returns
    -------
    mask : (m,) ndarray of bool

    Examples
    --------
    >>> flipped([[0, 1, 2], [0, 2, 1]], [[0, 0], [1, 0], [0, 1]]).tolist()
    [False, True]
    """
    return uv_signed_areas(F, UV) <= float(tol)


def _segments_cross(A, B):
    """(k, k) bool: segments A[i]-B[i] and A[j]-B[j] properly intersect or overlap (touching ends excluded)."""
    def orient(p, q, r):
        return (q[..., 0] - p[..., 0]) * (r[..., 1] - p[..., 1]) - (q[..., 1] - p[..., 1]) * (r[..., 0] - p[..., 0])
    a, b = A[:, None], B[:, None]
    c, d = A[None, :], B[None, :]
    o1, o2, o3, o4 = orient(a, b, c), orient(a, b, d), orient(c, d, a), orient(c, d, b)
    return (o1 * o2 < 0) & (o3 * o4 < 0)


def is_bijective(F, UV) -> bool:
    r"""True iff the PL map is a bijection onto its image: no flips, simple boundary (§11.1).

    Parameters
    ----------
    F : (m, 3) array_like of int
        A topological disk.
    UV : (n, 2) array_like of float

    Returns
    -------
    ok : bool

    Raises
    ------
    ValueError
        Bad input, or ``F`` not a disk.

    Notes
    -----
    A locally injective PL map of a disk (every triangle positively
    oriented, vertices interior to the mesh have total angle 2π — automatic
    for positively oriented fans mapping around a point once) whose boundary
    is a simple closed polygon is globally injective (a degree argument).  The
    boundary test is :math:`O(b^2)`; the interior winding is checked via the
    angle sum of each interior vertex's UV fan.

    References
    ----------
    M. S. Floater, "One-to-one piecewise linear mappings over triangulations",
    Math. Comp. 72, 2003.

    Examples
    --------
    >>> from geomlab.meshgen import disk
    >>> V, F = disk(3, 12)
    >>> is_bijective(F, V[:, :2]), is_bijective(F, V[:, :2] * [1, -1])
    (True, False)
    """
    UV = as_points(UV, name="UV", dim=2)
    loop = boundary_loop(F)
    F = np.asarray(F, dtype=np.int64)
    if F.max() >= UV.shape[0]:
        raise ValueError(f"UV: has {UV.shape[0]} rows; F references vertex {int(F.max())}")
    if flipped(F, UV).any():
        return False
    # interior vertices: UV angle sum must be 2 pi (fan covers a neighbourhood once)
    P = UV[F]
    a = np.roll(P, -1, axis=1) - P
    b = np.roll(P, -2, axis=1) - P
    ang = np.arctan2(a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0], np.einsum("fij,fij->fi", a, b))
    tot = np.bincount(F.ravel(), ang.ravel(), minlength=UV.shape[0])
    interior = np.ones(UV.shape[0], dtype=bool)
    interior[loop] = False
    interior &= np.bincount(F.ravel(), minlength=UV.shape[0]) > 0
    if np.any(np.abs(tot[interior] - 2 * np.pi) > 1e-6):
        return False
    A, B = UV[loop], UV[np.roll(loop, -1)]
    X = _segments_cross(A, B)
    return not X.any()


def jacobians(V, F, UV) -> np.ndarray:
    r"""Per-triangle Jacobian (m, 2, 2) of the flattening map :math:`U: S \to \mathbb R^2` (§11.2.2).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    UV : (n, 2) ndarray of float

    Returns
    -------
    J : (m, 2, 2) ndarray
        ``J[f]`` maps tangent vectors of face f, written in the orthonormal
        frame :math:`(t, n \times t)` with :math:`t` along edge
        :math:`x_1 - x_0` and :math:`n` the outward unit normal, to the plane.
        :math:`\det J > 0` iff the UV triangle is not flipped.

    Raises
    ------
    ValueError
        Bad input, or a zero-area face in 3D (its Jacobian is undefined).

    Notes
    -----
    With local coordinates :math:`e_1 = (\|x_1-x_0\|, 0)`,
    :math:`e_2 = (t\cdot(x_2-x_0),\, 2A/\|x_1-x_0\|)`:
    :math:`J = [u_1 - u_0 \;\; u_2 - u_0]\,[e_1\;e_2]^{-1}`.  The notes'
    Jacobian of :math:`P = U^{-1}` is :math:`A = J^{-1}` (in the same frame);
    its first fundamental form is :math:`\mathbf I = A^T A = (J J^T)^{-1}`.

    Examples
    --------
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]]); F = np.array([[0, 1, 2]])
    >>> jacobians(V, F, 2 * V[:, :2]).round(12).tolist()
    [[[2.0, 0.0], [0.0, 2.0]]]
    """
    V, F, UV = _check_uv(V, F, UV)
    P = V[F]
    e1 = P[:, 1] - P[:, 0]
    e2 = P[:, 2] - P[:, 0]
    l1 = np.linalg.norm(e1, axis=1)
    dbl = np.linalg.norm(np.cross(e1, e2), axis=1)
    bad = ~(dbl > 1e-300 * np.maximum(l1, 1.0) ** 2)
    if bad.any():
        raise ValueError(f"V, F: face(s) {np.flatnonzero(bad)[:10].tolist()} have zero area in 3D; "
                         "expected non-degenerate triangles (the Jacobian is undefined)")
    x2 = np.einsum("ij,ij->i", e1, e2) / l1
    y2 = dbl / l1
    du1 = UV[F[:, 1]] - UV[F[:, 0]]
    du2 = UV[F[:, 2]] - UV[F[:, 0]]
    # [e1 e2]^{-1} = 1/(l1 y2) [[y2, -x2], [0, l1]]
    inv = np.zeros((F.shape[0], 2, 2))
    inv[:, 0, 0] = 1.0 / l1
    inv[:, 0, 1] = -x2 / (l1 * y2)
    inv[:, 1, 1] = 1.0 / y2
    D = np.stack([du1, du2], axis=2)                  # (m, 2, 2) columns du1, du2
    return D @ inv


def singular_values(V, F, UV) -> np.ndarray:
    r"""Singular values :math:`\sigma_1 \ge \sigma_2 \ge 0` of each Jacobian, (m, 2) (§11.2.2).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    UV : (n, 2) ndarray of float

    Returns
    -------
    S : (m, 2) ndarray
        Of :func:`jacobians` (the map surface → plane).  The notes' map
        :math:`P = U^{-1}` has singular values :math:`1/\sigma_2 \ge 1/\sigma_1`.

    Notes
    -----
    Closed form for :math:`J = \begin{pmatrix} a & b\\ c & d\end{pmatrix}`:
    :math:`\sigma_{1,2} = \tfrac12\left(\sqrt{(a+d)^2 + (c-b)^2} \pm \sqrt{(a-d)^2 + (b+c)^2}\right)`,
    equivalently the square roots of the eigenvalues
    :math:`\lambda_{1,2} = \tfrac12\big((E+G) \pm \sqrt{4F^2 + (E-G)^2}\big)` of
    the first fundamental form :math:`J^T J` of the notes (§11.2.1).

    Examples
    --------
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]]); F = np.array([[0, 1, 2]])
    >>> singular_values(V, F, V[:, :2] * [3, 1]).round(12).tolist()
    [[3.0, 1.0]]
    """
    J = jacobians(V, F, UV)
    a, b, c, d = J[:, 0, 0], J[:, 0, 1], J[:, 1, 0], J[:, 1, 1]
    p = np.hypot(a + d, c - b)
    q = np.hypot(a - d, b + c)
    return np.stack([0.5 * (p + q), 0.5 * np.abs(p - q)], axis=1)


def distortion(V, F, UV, *, kind: str = "conformal", normalize: bool = True) -> np.ndarray:
    r"""Per-triangle distortion of a parametrization (§11.2).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    UV : (n, 2) ndarray of float
    kind : {"conformal", "area", "isometric", "stretch", "mips", "dirichlet"}
        With :math:`\sigma_1 \ge \sigma_2` of :func:`singular_values`:

        ==============  ===========================================  ========  =========
        kind            formula                                      ideal     reference
        ==============  ===========================================  ========  =========
        ``conformal``   :math:`\sigma_1/\sigma_2`                     1         angle distortion
        ``area``        :math:`\sigma_1\sigma_2` (UV area / 3D area)  1
        ``isometric``   :math:`\max(\sigma_1, 1/\sigma_2)`            1         Sorkine et al. 2002
        ``stretch``     :math:`\sqrt{(\sigma_1^{-2}+\sigma_2^{-2})/2}` 1         Sander et al. 2001 (L2)
        ``mips``        :math:`\sigma_1/\sigma_2 + \sigma_2/\sigma_1` 2         Hormann & Greiner 2000
        ``dirichlet``   :math:`\sigma_1^2+\sigma_2^2+\sigma_1^{-2}+\sigma_2^{-2}`  4  symmetric Dirichlet
        ==============  ===========================================  ========  =========

        Sander's stretch is defined on the texture → surface map, whose
        singular values are :math:`1/\sigma_2, 1/\sigma_1`.
    normalize : bool
        First rescale ``UV`` uniformly so that its total area equals the
        surface area (scale-dependent measures — area, isometric, stretch,
        dirichlet — then measure distortion beyond a global scale).

    Returns
    -------
    D : (m,) ndarray
        ``inf`` on triangles collapsed to a segment or a point in the plane
        (:math:`\sigma_2 = 0`), where the distortion is unbounded (``area``
        gives 0 there).  Flipped triangles get the distortion of their mirror
        image; detect them with :func:`flipped`.

    Raises
    ------
    ValueError
        Bad input, unknown ``kind``, zero-area 3D faces, all UV triangles degenerate
        with ``normalize=True``.

    References
    ----------
    P. V. Sander, J. Snyder, S. J. Gortler, H. Hoppe, "Texture mapping progressive
    meshes", SIGGRAPH 2001; O. Sorkine, D. Cohen-Or, R. Goldenthal, D. Lischinski,
    "Bounded-distortion piecewise mesh parameterization", IEEE Vis 2002;
    K. Hormann, G. Greiner, "MIPS: an efficient global parametrization method", 2000;
    J. Smith, S. Schaefer, "Bijective parameterization with free boundaries", SIGGRAPH 2015.

    Examples
    --------
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]]); F = np.array([[0, 1, 2]])
    >>> distortion(V, F, V[:, :2] * [2, 1], kind="conformal").round(12).tolist()
    [2.0]
    """
    as_choice(kind, DISTORTIONS, name="kind")
    V, F, UV = _check_uv(V, F, UV)
    if normalize:
        from .ddg import face_areas
        a_uv = np.abs(uv_signed_areas(F, UV)).sum()
        if not a_uv > 0:
            raise ValueError("UV: every triangle is degenerate (total UV area 0); cannot normalize")
        UV = UV * np.sqrt(face_areas(V, F).sum() / a_uv)
    s1, s2 = singular_values(V, F, UV).T
    zero = ~(s2 > 0)
    with np.errstate(divide="ignore", invalid="ignore"):
        if kind == "conformal":
            D = s1 / s2
        elif kind == "area":
            D = s1 * s2
        elif kind == "isometric":
            D = np.maximum(s1, 1.0 / s2)
        elif kind == "stretch":
            D = np.sqrt(0.5 * (1.0 / s1 ** 2 + 1.0 / s2 ** 2))
        elif kind == "mips":
            D = s1 / s2 + s2 / s1
        else:
            D = s1 ** 2 + s2 ** 2 + 1.0 / s1 ** 2 + 1.0 / s2 ** 2
    if kind == "area":
        D[zero] = 0.0
    else:
        D[zero] = np.inf
    return D


# ----------------------------------------------------------------------------- cuts (global parametrization)

def _halfedge_pairs(F, n):
    """Interior edges as pairs of half-edge ids (h1, h2), and the edge key of every half-edge."""
    a = F.ravel()
    b = F[:, [1, 2, 0]].ravel()
    key = np.minimum(a, b) * n + np.maximum(a, b)
    order = np.argsort(key, kind="stable")
    ks = key[order]
    same = np.flatnonzero(ks[1:] == ks[:-1])
    return order[same], order[same + 1], key


def _edge_lengths(V, E):
    return np.linalg.norm(V[E[:, 1]] - V[E[:, 0]], axis=1)


def _prune_dangling(E, cut, n):
    """Remove, repeatedly, the cut edges having an endpoint of cut-degree 1 (the 2-core of the cut graph).

    Vectorized peeling: each round removes the current leaves' edges; O(k) work over all rounds
    for k cut edges (plus a few numpy calls per round, at most the depth of the dangling trees).
    """
    cut = cut.copy()
    ids = np.flatnonzero(cut)
    if ids.size == 0:
        return cut
    ends = E[ids]
    deg = np.bincount(ends.ravel(), minlength=n)
    # vertex -> incident cut edges (CSR)
    inc_v = ends.ravel()
    inc_e = np.repeat(ids, 2)
    order = np.argsort(inc_v, kind="stable")
    inc_v, inc_e = inc_v[order], inc_e[order]
    ptr = np.searchsorted(inc_v, np.arange(n + 1))
    leaves = np.flatnonzero(deg == 1)
    for _ in range(ids.size + 1):
        if leaves.size == 0:
            break
        cnt = ptr[leaves + 1] - ptr[leaves]
        pos = np.repeat(ptr[leaves] - np.cumsum(np.r_[0, cnt[:-1]]), cnt) + np.arange(cnt.sum())
        cand = inc_e[pos]
        drop = np.unique(cand[cut[cand]])
        cut[drop] = False
        ends = E[drop].ravel()
        np.subtract.at(deg, ends, 1)
        leaves = np.unique(ends[deg[ends] == 1])
    return cut


def cut_graph(V, F) -> np.ndarray:
    r"""Interior edges to cut so that every component of a mesh opens into a disk (§11.6).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
        Manifold; any number of components, boundary loops and handles.

    Returns
    -------
    E : (k, 2) ndarray of int64
        Interior edges (sorted rows, in the order of :func:`geomlab.mesh.edges`).
        Cutting along them (:func:`cut_mesh`) leaves every connected component
        a topological disk.  Per component of genus ``g`` with ``b`` boundary
        loops: nothing for a disk; for a closed genus-0 component a shortest
        edge path between two far-apart vertices; otherwise the ``2g``
        tree–cotree loops and ``b - 1`` paths joining the boundary loops, all
        along shortest paths (from the boundary, or from a root vertex when
        the component is closed), with dangling branches pruned.

    Raises
    ------
    ValueError
        Bad or non-manifold mesh (the message names
        :func:`geomlab.mesh.make_manifold`; :func:`cut_to_disk` applies it
        itself).

    Notes
    -----
    The standard cut graph, generalized tree–cotree (Eppstein 2003; Erickson &
    Whittlesey 2005): a shortest-path forest :math:`T` of the vertices grown
    from all boundary vertices (and from one root per closed component), a
    spanning tree :math:`C` of the faces (dual graph) over the interior edges
    not in :math:`T` (maximal w.r.t. the length of the path each edge closes).
    Cutting along every edge not in :math:`C` leaves a tree of triangles, a
    disk; so does cutting along the edges left after repeatedly removing
    those with an endpoint of degree one (undoing a slit at its end keeps a
    disk).  Counting, :math:`1 - \chi = 2g + b - 1` edges are in neither
    :math:`T`, :math:`C` nor the boundary: each closes a loop (a handle) or
    joins two boundary loops.  Orientation is not needed.

    References
    ----------
    D. Eppstein, "Dynamic generators of topologically embedded graphs", SODA 2003;
    J. Erickson, K. Whittlesey, "Greedy optimal homotopy and homology generators", SODA 2005;
    J. Erickson, S. Har-Peled, "Optimally cutting a surface into a disk", SoCG 2002.

    Examples
    --------
    >>> from geomlab.meshgen import torus
    >>> V, F = torus(n_major=12, n_minor=6)
    >>> Vc, Fc, parent = cut_mesh(V, F, cut_graph(V, F))
    >>> from geomlab.mesh import euler_characteristic, boundary_loops
    >>> euler_characteristic(Fc), len(boundary_loops(Fc))
    (1, 1)
    """
    from .mesh import check_manifold
    V, F = check_mesh(V, F)
    return _cut_graph(V, check_manifold(F))


def _cut_graph(V, F):
    """:func:`cut_graph` of a validated manifold mesh."""
    from .mesh import connected_components as cc, edges, face_edges
    n, m = V.shape[0], F.shape[0]
    E, fe = edges(F), face_edges(F)
    ne = E.shape[0]
    cnt = np.bincount(fe.ravel(), minlength=ne)
    bnd = cnt == 1
    c, flab = cc(F)
    vlab = np.full(n, -1, dtype=np.int64)
    vlab[F.ravel()] = np.repeat(flab, 3)
    elab = vlab[E[:, 0]]
    # Euler characteristic and boundary edges per component
    used = vlab >= 0
    chi = (np.bincount(vlab[used], minlength=c) - np.bincount(elab, minlength=c)
           + np.bincount(flab, minlength=c))
    has_bnd = np.bincount(elab[bnd], minlength=c) > 0
    length = _edge_lengths(V, E)
    length = length + 1e-9 * max(float(length.mean()), 1e-300)          # zero-length edges stay edges
    G = sp.coo_matrix((np.concatenate([length, length]), (np.concatenate([E[:, 0], E[:, 1]]),
                                                          np.concatenate([E[:, 1], E[:, 0]]))),
                      shape=(n, n)).tocsr()
    _, first_face = np.unique(flab, return_index=True)
    roots = F[first_face[~has_bnd], 0]                                  # one root per closed component
    sources = np.unique(np.concatenate([E[bnd].ravel(), roots]))
    dist, pred, _ = dijkstra(G, indices=sources, min_only=True, return_predecessors=True)
    child = np.flatnonzero(pred >= 0)
    tk = np.minimum(child, pred[child]) * n + np.maximum(child, pred[child])
    kE = E[:, 0] * n + E[:, 1]
    in_tree = np.zeros(ne, dtype=bool)
    in_tree[np.searchsorted(kE, tk)] = True
    # dual graph over interior non-tree edges, weight = length of the path the edge closes (max spanning tree)
    side = np.arange(3 * m)
    order = np.argsort(fe.ravel(), kind="stable")
    es = fe.ravel()[order]
    pair = np.flatnonzero(es[1:] == es[:-1])
    e12 = es[pair]
    f1, f2 = side[order][pair] // 3, side[order][pair + 1] // 3
    loop_len = dist[E[e12, 0]] + dist[E[e12, 1]] + length[e12]
    keep = ~in_tree[e12]
    wmax = float(loop_len[keep].max()) + 1.0 if keep.any() else 1.0
    D = sp.coo_matrix((wmax - loop_len[keep] + 1e-9, (f1[keep], f2[keep])), shape=(m, m)).tocsr()
    C = minimum_spanning_tree(D).tocoo()
    ck = np.minimum(C.row, C.col).astype(np.int64) * m + np.maximum(C.row, C.col)
    fk = np.minimum(f1, f2) * m + np.maximum(f1, f2)
    in_cotree = np.zeros(ne, dtype=bool)
    in_cotree[e12[np.isin(fk, ck) & keep]] = True
    cut = _prune_dangling(E, ~in_cotree, n) & ~bnd                      # tree + generators, boundary left out
    # closed genus-0 components: nothing left; a slit along a long shortest path opens them
    sphere = np.flatnonzero(~has_bnd & (chi == 2))
    if sphere.size:
        comp_v = np.where(used, vlab, c)
        far = _farthest_per_component(dist, comp_v, sphere)
        da, pa, _ = dijkstra(G, indices=far, min_only=True, return_predecessors=True)
        other = _farthest_per_component(da, comp_v, sphere)
        pk = []
        for b in other.tolist():
            path = [b]
            while pa[path[-1]] >= 0:
                path.append(int(pa[path[-1]]))
            if len(path) == 2:                      # adjacent (a tetrahedron): one edge is no cut, take two
                nb = G.indices[G.indptr[path[1]]:G.indptr[path[1] + 1]]
                path.append(int(nb[nb != path[0]][0]))
            P = np.array(path)
            pk.append(np.minimum(P[:-1], P[1:]) * n + np.maximum(P[:-1], P[1:]))
        cut[np.searchsorted(kE, np.concatenate(pk))] = True
    return E[cut]


def _farthest_per_component(dist, comp_v, comps):
    """For each component in ``comps``, its vertex of largest (finite) ``dist`` (smallest index on ties)."""
    d = np.where(np.isfinite(dist), dist, -1.0)
    order = np.lexsort((np.arange(d.size), -d, comp_v))
    cs = comp_v[order]
    first = np.searchsorted(cs, comps)
    return order[first]


def cut_mesh(V, F, edges) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    r"""Cut a mesh open along a set of edges, duplicating the vertices on the cut (§11.6).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
        Manifold.
    edges : (k, 2) array_like of int
        Edges of the mesh to cut along (either orientation), e.g. a vertex
        path ``np.c_[path[:-1], path[1:]]`` or :func:`cut_graph`.

    Returns
    -------
    Vc : (n', 3) ndarray
        Positions; a vertex with ``c`` incident cut edges appears
        ``max(c, 1)`` times (once per wedge of faces between cut edges; an
        interior vertex).
    Fc : (m, 3) ndarray of int64
        The same faces (same order), re-indexed.
    parent : (n',) ndarray of int64
        Original vertex of every new vertex: ``Vc == V[parent]``.

    Raises
    ------
    ValueError
        Bad or non-manifold mesh, an entry of ``edges`` that is not an edge of ``F``.

    Notes
    -----
    Corners of the same vertex are glued across every interior edge that is
    not cut (connected components of a corner graph); each component becomes
    one new vertex.

    Examples
    --------
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(1)
    >>> Vc, Fc, parent = cut_mesh(V, F, [F[0, :2]])      # a single edge: a slit, ends not duplicated
    >>> Vc.shape[0] - V.shape[0]
    0
    >>> path = [F[0, 0], F[0, 1], F[0, 2]]                 # two edges: the middle vertex is duplicated
    >>> cut_mesh(V, F, np.c_[path[:-1], path[1:]])[0].shape[0] - V.shape[0]
    1
    """
    from .mesh import check_manifold
    V, F = check_mesh(V, F)
    return _cut_mesh(V, check_manifold(F), edges)


def _cut_mesh(V, F, edges):
    """:func:`cut_mesh` of a validated manifold mesh."""
    n, m = V.shape[0], F.shape[0]
    Ecut = np.asarray(edges)
    if Ecut.size == 0:
        Ecut = np.zeros((0, 2), dtype=np.int64)
    if Ecut.ndim != 2 or Ecut.shape[1] != 2:
        raise ValueError(f"edges: expected a (k, 2) integer array of vertex pairs, got shape {Ecut.shape}")
    Ecut = as_indices(Ecut.reshape(-1), n, name="edges", allow_empty=True).reshape(-1, 2)
    h1, h2, key = _halfedge_pairs(F, n)
    ck = np.minimum(Ecut[:, 0], Ecut[:, 1]) * n + np.maximum(Ecut[:, 0], Ecut[:, 1])
    known = np.isin(ck, key)
    if not known.all():
        bad = Ecut[~known][0].tolist()
        raise ValueError(f"edges: {bad} is not an edge of the mesh; expected pairs of adjacent vertices")
    glue = ~np.isin(key[h1], ck)
    h1, h2 = h1[glue], h2[glue]
    Fr = F.ravel()

    def corner(h, vert):
        c0 = h
        c1 = 3 * (h // 3) + (h % 3 + 1) % 3
        return np.where(Fr[c0] == vert, c0, c1)

    a = Fr[h1]
    b = F[:, [1, 2, 0]].ravel()[h1]
    rows = np.concatenate([corner(h1, a), corner(h1, b)])
    cols = np.concatenate([corner(h2, a), corner(h2, b)])
    G = sp.coo_matrix((np.ones(rows.size), (rows, cols)), shape=(3 * m, 3 * m))
    _, lab = connected_components(G, directed=False)
    # renumber: new vertices ordered by (original vertex, first corner)
    first = np.full(lab.max() + 1, 3 * m)
    np.minimum.at(first, lab, np.arange(3 * m))
    par = Fr[first]
    order = np.lexsort((first, par))
    new = np.empty_like(order)
    new[order] = np.arange(order.size)
    Fc = new[lab].reshape(m, 3).astype(np.int64)
    parent = par[order].astype(np.int64)
    return V[parent], Fc, parent


def cut_to_disk(V, F) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    r"""Cut a mesh into topological disks, one per connected component (§11.6).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
        Any triangle mesh: closed or with any number of boundary loops, any
        genus, several components, non-manifold edges or vertices (repaired
        first with :func:`geomlab.mesh.make_manifold`), unreferenced vertices.

    Returns
    -------
    Vc : (n', 3) ndarray of float64
        ``V[parent]``: only the vertices the faces use, a vertex on the cut
        once per side.
    Fc : (m, 3) ndarray of int64
        The same faces in the same order, re-indexed (``parent[Fc] == F``).
        Every connected component of ``Fc`` is a topological disk (one
        boundary loop, :math:`\chi = 1`); a single-component mesh gives a
        single disk that :func:`tutte`, :func:`lscm`... take directly, several
        components are parametrized one by one
        (:func:`geomlab.mesh.split_components`).  A disk whose vertices are
        all referenced is returned unchanged (``parent = arange(n)``).
    parent : (n',) ndarray of int64
        Original vertex of every vertex of ``Vc``.

    Raises
    ------
    ValueError
        If ``V`` or ``F`` is not a valid mesh (shape, dtype, indices).

    Notes
    -----
    ``make_manifold`` (if needed), then :func:`cut_mesh` along
    :func:`cut_graph`: per component, the boundary loops are joined by
    shortest paths and each handle is opened along its tree–cotree loops.
    Face orientation is kept as it is; an inconsistently oriented input
    gives inconsistently oriented disks (fix them with
    :func:`geomlab.mesh.orient`, which always succeeds on a disk).
    :math:`O(m \log m)`.

    Examples
    --------
    >>> from geomlab.meshgen import torus
    >>> V, F = torus(n_major=12, n_minor=6)
    >>> Vc, Fc, parent = cut_to_disk(V, F)
    >>> boundary_loop(Fc).size > 0 and bool(np.array_equal(Vc, V[parent]))
    True
    """
    from .mesh import make_manifold
    V1, F1, p1 = make_manifold(V, F)                 # validates; identity on a manifold mesh
    Vc, Fc, p2 = _cut_mesh(V1, F1, _cut_graph(V1, F1))
    return Vc, Fc, p1[p2]


def seam_edges(F, parent, *, n_vertices: int | None = None) -> np.ndarray:
    r"""Boundary edges of a cut mesh that were interior edges before the cut (the seams), §11.6.

    Parameters
    ----------
    F : (m, 3) array_like of int
        Faces of the cut mesh.
    parent : (n',) array_like of int
        Original vertex of every cut-mesh vertex (from :func:`cut_mesh`).
    n_vertices : int, optional, keyword-only
        Number of vertices of the original mesh; when given, ``parent`` is
        checked to lie in ``[0, n_vertices)`` (otherwise only ``>= 0``).

    Raises
    ------
    ValueError
        Bad ``F``; ``parent`` not an integer array with an entry per cut-mesh
        vertex, negative or out of range, or mapping a face onto a repeated
        original vertex.

    Returns
    -------
    S : (s, 2) ndarray of int64
        Seam edges in cut-mesh indices (each original cut edge appears twice,
        once per side).

    Examples
    --------
    >>> from geomlab.meshgen import torus
    >>> V, F = torus(n_major=12, n_minor=6)
    >>> Vc, Fc, parent = cut_to_disk(V, F)
    >>> S = seam_edges(Fc, parent)
    >>> S.shape[0] == 2 * cut_graph(V, F).shape[0]
    True
    """
    from .mesh import boundary_edges
    from ._validate import as_faces, as_nonnegative_int
    F = as_faces(F)
    parent = np.asarray(parent)
    if parent.dtype == bool or not np.issubdtype(parent.dtype, np.integer):
        raise ValueError(f"parent: expected integer vertex indices, got an array of dtype {parent.dtype}")
    if parent.ndim != 1 or parent.size <= F.max():
        raise ValueError(f"parent: expected a (n',) array with an entry for each of the {int(F.max()) + 1} vertices, "
                         f"got shape {parent.shape}")
    parent = parent.astype(np.int64)
    hi = None if n_vertices is None else as_nonnegative_int(n_vertices, name="n_vertices", minimum=1)
    bad = (parent < 0) if hi is None else (parent < 0) | (parent >= hi)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        want = "indices >= 0" if hi is None else f"indices in [0, {hi})"
        raise ValueError(f"parent: entry {i} is {int(parent[i])}; expected original vertex {want}")
    PF = parent[F]
    rep = (PF[:, 0] == PF[:, 1]) | (PF[:, 1] == PF[:, 2]) | (PF[:, 0] == PF[:, 2])
    if rep.any():
        f = int(np.flatnonzero(rep)[0])
        raise ValueError(f"parent: maps face {f} = {F[f].tolist()} onto {PF[f].tolist()}, which repeats a vertex; "
                         "expected the parent map of a cut (from cut_mesh / cut_to_disk)")
    B = boundary_edges(F)
    P = np.sort(parent[B], axis=1)
    n0 = int(parent.max()) + 1
    # an original edge is interior iff it is used by two faces of the cut mesh in total
    a, b = parent[F].ravel(), parent[F][:, [1, 2, 0]].ravel()
    k = np.minimum(a, b) * n0 + np.maximum(a, b)
    uk, cnt = np.unique(k, return_counts=True)
    pk = P[:, 0] * n0 + P[:, 1]
    interior = cnt[np.searchsorted(uk, pk)] == 2
    return B[interior]


# ----------------------------------------------------------------------------- example mesh

def obtuse_disk(n_points: int = 80, *, stretch: float = 30.0, seed: int = 2):
    r"""A planar disk triangulation full of obtuse triangles, where cotan weights go negative (§11.3).

    Parameters
    ----------
    n_points : int, >= 4
        Random points in the unit square (seeded).
    stretch : float, > 0
        The points are Delaunay-triangulated after scaling y by ``1/stretch``:
        the triangulation is far from Delaunay in the true metric, with long
        obtuse triangles.
    seed : int

    Returns
    -------
    V : (n_points, 3) ndarray, z = 0
    F : (m, 3) ndarray of int64, counter-clockwise (normals +z); a disk whose
        boundary is the convex hull.

    Notes
    -----
    With the defaults (80 points, stretch 30, seed 2) the harmonic map to the
    unit circle flips 3 triangles, while Tutte (uniform) and mean-value maps
    flip none — Tutte's theorem needs *positive* weights.

    Examples
    --------
    >>> V, F = obtuse_disk()
    >>> int(flipped(F, tutte(V, F, weights="cotan")).sum()) > 0, int(flipped(F, tutte(V, F)).sum())
    (True, 0)
    """
    from scipy.spatial import Delaunay
    from ._validate import as_nonnegative_int, as_positive
    k = as_nonnegative_int(n_points, name="n_points", minimum=4)
    s = as_positive(stretch, name="stretch")
    X = np.random.default_rng(as_nonnegative_int(seed, name="seed")).random((k, 2))
    T = Delaunay(X * [1.0, 1.0 / s]).simplices.astype(np.int64)
    T = np.where((uv_signed_areas(T, X) < 0)[:, None], T[:, [0, 2, 1]], T)
    return np.c_[X, np.zeros(k)], np.ascontiguousarray(T)
