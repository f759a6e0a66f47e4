r"""Discrete differential geometry of triangle meshes (chapter 8).

Per-face and per-vertex quantities computed from ``V`` (n, 3) and ``F`` (m, 3):
areas, normals, angles, cotangents, vertex (dual-cell) areas.

Chapter 8 adds vertex normals (uniform / area / angle weights), the
enclosed volume (divergence theorem), the angle defect and the discrete
Gaussian, mean and principal curvatures, and the dual cells drawn as segments.

Degenerate triangles
--------------------
Zero-area faces never produce NaN or inf: their normal is the zero vector,
their area 0 and their cotangent weights 0; a nearly degenerate face has its
three cotangents scaled together so that none exceeds ``COT_CLAMP`` (this keeps
the cotangent Laplacian negative semi-definite, see :func:`cotangents`).  Functions that must divide by
an area say how they guard it: :func:`gaussian_curvature` and
:func:`mean_curvature` raise a ``ValueError`` naming the vertex when a
vertex with non-zero curvature has a zero dual-cell area.

Boundary and non-manifold meshes
--------------------------------
A vertex is a boundary vertex iff it lies on an edge with a single face.
:func:`angle_defect` uses :math:`\pi - \sum\theta` there (the discrete
geodesic curvature of the boundary), so that
:math:`\sum_i \mathrm{defect}_i = 2\pi\chi` holds for every manifold
mesh, with or without boundary (discrete Gauss–Bonnet).

Nothing here needs a manifold: every quantity is a sum over faces (areas,
normals, angles, the cotangent Laplacian) or over a vertex neighbourhood
(the curvature fits), so meshes with pinched vertices or edges with three
or more faces (the cow, the teapot, Suzanne) are accepted as they are.
:func:`angle_defect` generalises the flat angle so that Gauss–Bonnet holds
on any triangle mesh; :func:`volume` needs only that the faces close up
(every edge traversed as often in each direction) and raises otherwise.
Unreferenced vertices get 0 (zero normal, zero area, zero curvature).
"""
from __future__ import annotations

import numpy as np

from . import _triangle_geometry as tg
from ._triangle_geometry import COT_CLAMP
from ._validate import as_choice, check_mesh
from .curvature import normal_curvature_fit, quadric_fit
from .laplacian import cotan_laplacian

__all__ = [
    "COT_CLAMP",
    "face_areas",
    "face_normals",
    "corner_angles",
    "cotangents",
    "vertex_areas",
    "surface_area",
    "vertex_normals",
    "volume",
    "boundary_vertices",
    "angle_defect",
    "gaussian_curvature",
    "mean_curvature",
    "principal_curvatures",
    "dual_cell_segments",
]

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
    return 0.5 * np.linalg.norm(tg.face_normals(V, F, unit=False), axis=1)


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
    return tg.face_normals(V, F, unit=unit)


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
    r"""Cotangent of every corner angle, bounded by ``COT_CLAMP`` (see Notes).

    Returns
    -------
    cot : (m, 3) ndarray of float
        ``cot[f, i] = cot(theta[f, i])``, the weight that corner ``i`` gives to
        the opposite edge ``(F[f, i+1], F[f, i+2])`` in the cotangent Laplacian.

    Notes
    -----
    :math:`\cot\theta = \frac{a\cdot b}{\|a\times b\|}`.  Degenerate faces never
    give inf/NaN: a face of zero area gets cotangents 0 (it contributes nothing,
    like its zero gradient), and a nearly degenerate face whose largest
    |cotangent| exceeds ``COT_CLAMP`` has all three scaled by one common factor,
    which keeps its Dirichlet form positive semi-definite (clamping each
    cotangent on its own would not).
    """
    V, F = check_mesh(V, F)
    return np.ascontiguousarray(tg.face_geometry(V, F)[3].T)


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
    return tg.vertex_mass(*tg.face_geometry(V, F), V.shape[0], kind)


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


# ----------------------------------------------------------------------------- chapter 8 additions

def _edge_keys(F, n):
    """Sorted undirected edge keys ``lo * n + hi`` of all 3m half-edges."""
    a = F.ravel()
    b = F[:, [1, 2, 0]].ravel()
    k = np.minimum(a, b) * n + np.maximum(a, b)
    k.sort()
    return k


def _edge_runs(F, n):
    """Unique undirected edges of all 3m half-edges: ``(keys lo*n+hi, face counts)``, keys sorted."""
    k = _edge_keys(F, n)
    if k.size == 0:
        return k, np.zeros(0, dtype=np.int64)
    first = np.ones(k.size, dtype=bool)
    first[1:] = k[1:] != k[:-1]
    start = np.flatnonzero(first)
    return k[start], np.diff(np.append(start, k.size))


def _boundary_mask(F, n):
    """Boolean (n,) mask of the vertices on an edge with exactly one face (any mesh)."""
    keys, cnt = _edge_runs(F, n)
    single = keys[cnt == 1]
    mask = np.zeros(n, dtype=bool)
    mask[single // n] = True
    mask[single % n] = True
    return mask


def _flat_angle(F, n):
    r"""The "flat" total angle :math:`\Theta^0_i` of every vertex (see :func:`angle_defect`).

    :math:`\Theta^0_i = 2\pi - 	frac{\pi}{2}\sum_{e 
i i}(2 - k_e)` with
    :math:`k_e` the number of faces of edge e: 2π inside, π at a manifold
    boundary vertex; one half-π less per further boundary edge, one more per
    extra face of a non-manifold edge.
    """
    keys, cnt = _edge_runs(F, n)
    w = (2 - cnt).astype(float)
    if not w.any():                                   # closed edge-manifold: 2 pi everywhere
        return np.full(n, 2.0 * np.pi)
    s = np.bincount(keys // n, weights=w, minlength=n) + np.bincount(keys % n, weights=w, minlength=n)
    return 2.0 * np.pi - 0.5 * np.pi * s


def boundary_vertices(V, F) -> np.ndarray:
    """Boolean mask of the vertices that lie on a boundary edge (an edge with one face) (§8.5).

    The definition needs no manifold: on a non-manifold mesh a vertex is a
    boundary vertex iff one of its edges has exactly one face (the free
    corner and the ends of a fin triangle are; the ends of an edge with three
    or more faces are not, unless another of their edges is a boundary edge).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int

    Returns
    -------
    mask : (n,) ndarray of bool
        False for unreferenced vertices.

    Raises
    ------
    ValueError
        Bad ``V``/``F``.

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [.5, .5, 0]])
    >>> boundary_vertices(V, np.array([[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]])).tolist()
    [True, True, True, True, False]
    """
    V, F = check_mesh(V, F)
    return _boundary_mask(F, V.shape[0])


def vertex_normals(V, F, *, weighting: str = "angle") -> np.ndarray:
    r"""Unit vertex normals as weighted averages of the incident face normals (§8.3).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    weighting : {"angle", "area", "uniform"}
        Weight :math:`\alpha_t` of face t at vertex v: the corner angle of t at
        v (Thürmer & Wüthrich; the default, independent of how the
        neighbourhood is triangulated), the face area (the notes' "area of the
        portion of the averaging region", up to the constant 1/3 of the
        barycentric cell), or 1.

    Returns
    -------
    N : (n, 3) ndarray of float
        :math:`n(v) = \sum_t \alpha_t n(t) / \|\sum_t \alpha_t n(t)\|`.  A vertex
        without (non-degenerate) faces, or whose weighted sum cancels, gets the
        zero vector (documented instead of NaN).

    Raises
    ------
    ValueError
        Bad ``V``/``F`` (shape, dtype, NaN, index out of range, repeated
        vertex in a face) or an unknown ``weighting``.

    References
    ----------
    G. Thürmer, C. A. Wüthrich, "Computing vertex normals from polygonal facets",
    Journal of Graphics Tools 3(1), 1998.  Botsch et al., *Polygon Mesh Processing*, §3.2.

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    >>> F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    >>> (vertex_normals(V, F)[0] * np.sqrt(3)).round(6).tolist()
    [-1.0, -1.0, -1.0]
    """
    V, F = check_mesh(V, F)
    as_choice(weighting, ("angle", "area", "uniform"), name="weighting")
    return tg.vertex_normals(V, F, weighting=weighting)


def _require_closed(F, n, *, name="F"):
    """Raise unless every edge is traversed as often in one direction as in the other.

    That is the closedness the divergence theorem needs (the faces form a
    2-cycle: their boundaries cancel); it holds on a watertight mesh with
    pinched vertices, and on non-manifold edges whose faces pair up with
    opposite orientations.
    """
    a = F.ravel()
    b = F[:, [1, 2, 0]].ravel()
    lo, hi = np.minimum(a, b), np.maximum(a, b)
    key = lo * n + hi
    sign = np.where(a < b, 1, -1)
    order = np.argsort(key, kind="stable")
    ks, ss = key[order], sign[order]
    first = np.ones(ks.size, dtype=bool)
    first[1:] = ks[1:] != ks[:-1]
    start = np.flatnonzero(first)
    net = np.add.reduceat(ss, start) if ks.size else ss
    cnt = np.diff(np.append(start, ks.size))
    bad = net != 0
    if not bad.any():
        return
    keys, cnt, net = ks[start][bad], cnt[bad], net[bad]
    E = np.stack([keys // n, keys % n], axis=1)
    one = cnt == 1
    if one.any():
        bv = np.unique(E[one])[:10].tolist()
        raise ValueError(f"{name}: the mesh has a boundary (boundary vertices {bv}, edges with one face); "
                         "expected a closed (watertight) mesh to enclose a volume")
    two = cnt == 2
    if two.any():
        i, j = E[two][0].tolist()
        raise ValueError(f"{name}: edge ({i}, {j}) is traversed in the same direction by two faces; "
                         "expected consistently oriented faces (see geomlab.mesh.orient)")
    raise ValueError(f"{name}: non-manifold edge(s) {E[:10].tolist()} (with {cnt[:10].tolist()} faces) whose "
                     "faces do not cancel (as many traversing each edge one way as the other); expected a "
                     "closed, consistently oriented surface to enclose a volume")


def volume(V, F) -> float:
    r"""Volume enclosed by a closed, consistently oriented triangle mesh (§8.4).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
        Closed and consistently oriented: every edge is traversed by as many
        faces in one direction as in the other (two faces, opposite, on a
        manifold).  Pinched vertices and non-manifold edges whose faces
        pair up like this are fine: the cow (a watertight mesh with one
        pinched vertex) has a volume.

    Returns
    -------
    vol : float
        Signed volume: positive when the faces are counter-clockwise seen from
        outside (outward normals), negative for inward orientation.
        Independent of the origin.

    Raises
    ------
    ValueError
        Bad ``V``/``F``; a mesh with boundary (an edge with one face), an
        edge traversed twice in the same direction (inconsistent
        orientation), or a non-manifold edge whose faces do not cancel (the
        divergence theorem needs a closed oriented surface, a 2-cycle).

    Notes
    -----
    With :math:`\mathbf F(x) = x/3`, :math:`\nabla\cdot\mathbf F = 1` and the
    divergence theorem gives
    :math:`V_M = \frac13\sum_f x_f\cdot n_f A_f = \frac16\sum_f v_0\cdot(v_1\times v_2)`
    (any point of face f has the same projection on :math:`n_f`).
    The vertices are first centred at their mean to reduce cancellation.

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    >>> F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    >>> round(volume(V, F), 12)
    0.166666666667
    """
    V, F = check_mesh(V, F)
    _require_closed(F, V.shape[0])
    P = V - V.mean(axis=0)
    return float(np.einsum("ij,ij->", P[F[:, 0]], np.cross(P[F[:, 1]], P[F[:, 2]])) / 6.0)


def angle_defect(V, F) -> np.ndarray:
    r"""Angle defect at every vertex (§8.5, discrete Gaussian curvature integrated over the cell).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int

    Returns
    -------
    d : (n,) ndarray of float
        :math:`d_i = \Theta^0_i - \sum_j \theta_j` with the "flat" angle
        :math:`\Theta^0_i = 2\pi` at an interior vertex and :math:`\pi` at
        a (manifold) boundary vertex (the discrete geodesic curvature of the
        boundary); unreferenced vertex: 0.  With these,
        :math:`\sum_i d_i = 2\pi\chi` (discrete Gauss–Bonnet), per
        connected component, on every triangle mesh (see Notes for
        non-manifold meshes).  For closed manifold meshes only the first
        case occurs.

    Raises
    ------
    ValueError
        Bad ``V``/``F`` (shape, dtype, NaN, index out of range, repeated vertex).

    Notes
    -----
    Non-manifold meshes need no repair: with :math:`k_e` the number of
    faces of edge e,

    .. math:: \Theta^0_i = 2\pi - \frac{\pi}{2}\sum_{e \ni i} (2 - k_e),

    which is :math:`2\pi` inside and :math:`\pi` at a manifold boundary
    vertex (two boundary edges), and in general gives each vertex half of
    :math:`\pi (k_e - 2)` for each of its edges.  Since
    :math:`\sum_e k_e = 3m` and the angles of a face sum to π,
    :math:`\sum_i d_i = 2\pi(n - e + m) = 2\pi\chi` holds exactly on any
    triangle mesh.  A pinched vertex (several fans) keeps :math:`2\pi`
    (its defect is about :math:`-2\pi` per extra closed fan, the curvature
    of the pinch); the vertex where two boundary loops touch gets 0; a
    vertex on an edge with 3 faces gets :math:`\pi/2` more.

    Angles use Kahan's formula, accurate near 0 and pi; a degenerate face still
    contributes exactly pi to the angle sum, so the total stays :math:`2\pi\chi`.

    References
    ----------
    Meyer, Desbrun, Schröder, Barr, "Discrete Differential-Geometry Operators
    for Triangulated 2-Manifolds", VisMath 2002.

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    >>> F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    >>> bool(np.isclose(angle_defect(V, F).sum(), 4 * np.pi))
    True
    """
    V, F = check_mesh(V, F)
    n = V.shape[0]
    full = _flat_angle(F, n)
    theta = tg.kahan_corner_angles(V, F)
    s = np.bincount(F.ravel(), weights=theta.ravel(), minlength=n)
    used = np.bincount(F.ravel(), minlength=n) > 0
    return np.where(used, full - s, 0.0)


def _safe_divide(num, den, what):
    """num / den for den > 0; 0 where both vanish; ValueError where only den does."""
    bad = (den <= 0) & (np.abs(num) > 0)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise ValueError(f"V, F: vertex {i} has zero dual-cell area (all its faces are degenerate, or a "
                         f"non-positive Voronoi area at obtuse triangles) but a non-zero {what}; expected "
                         "non-degenerate triangles around every vertex (or area='mixed')")
    return np.divide(num, den, out=np.zeros_like(num), where=den > 0)


def gaussian_curvature(V, F, *, area: str = "mixed") -> np.ndarray:
    r"""Discrete Gaussian curvature: angle defect divided by the vertex area (§8.5).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    area : {"mixed", "barycentric", "voronoi"}
        Dual cell used to turn the integrated curvature into a pointwise one
        (see :func:`vertex_areas`).

    Returns
    -------
    K : (n,) ndarray of float
        :math:`K_i = (2\pi - \sum_j\theta_j)/A_i`.  At boundary vertices the
        defect is :math:`\pi - \sum\theta_j` (geodesic curvature, see
        :func:`angle_defect`), which does **not** approximate K there; mask
        them with :func:`boundary_vertices`.  Unreferenced vertices get 0.

    Raises
    ------
    ValueError
        Bad input, or a vertex with zero area but
        non-zero defect (all incident faces degenerate) instead of inf.

    Notes
    -----
    Gauss–Bonnet: :math:`\sum_i K_i A_i = 2\pi\chi`.  On the torus grid the
    estimate converges to :math:`K = \cos v / (r(R + r\cos v))`.

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    >>> F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    >>> bool(np.isclose(gaussian_curvature(V, F) @ vertex_areas(V, F), 4 * np.pi))
    True
    """
    V, F = check_mesh(V, F)
    as_choice(area, ("mixed", "barycentric", "voronoi"), name="area")
    return _safe_divide(angle_defect(V, F), vertex_areas(V, F, kind=area), "angle defect")


def mean_curvature(V, F, *, area: str = "mixed") -> np.ndarray:
    r"""Discrete mean curvature from the cotangent Laplacian (§8.5, §9.8).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    area : {"mixed", "barycentric", "voronoi"}
        Mass matrix / dual cell (see :func:`vertex_areas`).

    Returns
    -------
    H : (n,) ndarray of float
        :math:`|H_i| = \|(\mathbf L x)_i\|/2` with :math:`\mathbf L = M^{-1}L_w`,
        signed by the angle-weighted vertex normal: positive where the surface
        bends away from the outward normal (a sphere of radius r: 1/r).
        At boundary vertices :math:`L x` contains the boundary term, so the
        value is not the mean curvature there (mask with :func:`boundary_vertices`).
        Unreferenced vertices get 0.

    Raises
    ------
    ValueError
        Bad input, or a vertex with zero area but a
        non-zero Laplacian.

    Notes
    -----
    :math:`\mathbf L x = -2H\mathbf n` (sign convention of geomlab), so
    :math:`H = -\tfrac12 (\mathbf L x)_i\cdot n_i` up to the tangential
    discretisation error; we use the norm and take the sign from the normal.

    References
    ----------
    Meyer, Desbrun, Schröder, Barr, VisMath 2002;
    Pinkall, Polthier, Experimental Mathematics 2(1), 1993.

    Examples
    --------
    >>> from geomlab.surfaces import sphere, tessellate
    >>> V, F = tessellate(sphere(2.0), 64, 32)
    >>> bool(abs(np.median(mean_curvature(V, F)) - 0.5) < 1e-2)
    True
    """
    V, F = check_mesh(V, F)
    as_choice(area, ("mixed", "barycentric", "voronoi"), name="area")
    LwX = cotan_laplacian(V, F) @ V
    A = vertex_areas(V, F, kind=area)
    mag = np.linalg.norm(LwX, axis=1)
    Hmag = 0.5 * _safe_divide(mag, A, "Laplacian")
    N = vertex_normals(V, F, weighting="angle")
    sign = np.where(np.einsum("ij,ij->i", -LwX, N) < 0, -1.0, 1.0)
    return sign * Hmag


def principal_curvatures(V, F, *, method: str = "quadric", **options):
    r"""Principal curvatures and directions at every vertex (§8.5).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    method : {"quadric", "normal_lsq", "hk"}
        ``"quadric"``: local quadric fit (§8.5.1, :func:`geomlab.curvature.quadric_fit`);
        ``"normal_lsq"``: least squares on the normal curvatures of the incident
        edges (§8.5.2, :func:`geomlab.curvature.normal_curvature_fit`);
        ``"hk"``: :math:`\kappa_{1,2} = H \pm\sqrt{\max(H^2 - K, 0)}` from
        :func:`mean_curvature` and :func:`gaussian_curvature`; H and K carry no
        direction, so the directions are those of the ``"normal_lsq"`` fit.
    **options
        Keyword options of the chosen method (e.g. ``rings=2``, ``radius=0.1``).

    Returns
    -------
    k1, k2 : (n,) ndarray of float
        ``k1 >= k2``; sign convention as :func:`mean_curvature`.
    d1, d2 : (n, 3) ndarray of float
        Unit principal directions, tangent to the vertex normal.

    Raises
    ------
    ValueError
        Bad input, unknown method or option, non-manifold edges, too few
        neighbours for a fit.

    Examples
    --------
    >>> from geomlab.surfaces import sphere, tessellate
    >>> V, F = tessellate(sphere(2.0), 48, 24)
    >>> k1, k2, d1, d2 = principal_curvatures(V, F)
    >>> bool(np.allclose(np.median(k1), 0.5, atol=0.02))
    True
    """
    V, F = check_mesh(V, F)
    as_choice(method, ("quadric", "normal_lsq", "hk"), name="method")
    if method == "quadric":
        return quadric_fit(V, F, **options)
    if method == "normal_lsq":
        return normal_curvature_fit(V, F, **options)
    if options:
        raise ValueError(f"options: method 'hk' takes no options, got {sorted(options)}")
    H = mean_curvature(V, F)
    K = gaussian_curvature(V, F)
    root = np.sqrt(np.maximum(H * H - K, 0.0))
    _, _, d1, d2 = normal_curvature_fit(V, F)
    return H + root, H - root, d1, d2


def dual_cell_segments(V, F, *, kind: str = "barycentric"):
    r"""Boundaries of the dual cells around the vertices (§8.2), as line segments for drawing.

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    kind : {"barycentric", "voronoi", "mixed"}
        Which point of each face the cell boundaries meet at: the barycenter;
        the circumcenter (outside obtuse triangles, where Voronoi areas turn
        negative); or Meyer et al.'s mixed choice (circumcenter for
        non-obtuse faces, else the midpoint of the edge opposite the obtuse angle).

    Returns
    -------
    A, B : (3m, 3) ndarray of float
        Segment ``k`` joins ``A[k]`` (the face point ``c_f``) to ``B[k]`` (the
        midpoint of one of the face's edges).  Cell i is bounded by the
        segments of its incident faces; its area is :func:`vertex_areas` ``(kind)``.
        Degenerate faces use their barycenter.

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0., 0, 0], [2, 0, 0], [0, 2, 0]]); F = np.array([[0, 1, 2]])
    >>> A, B = dual_cell_segments(V, F, kind="voronoi")
    >>> A[0].tolist(), B.tolist()
    ([1.0, 1.0, 0.0], [[1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]])
    """
    V, F = check_mesh(V, F)
    as_choice(kind, ("barycentric", "voronoi", "mixed"), name="kind")
    P = V[F]
    mids = 0.5 * (P + np.roll(P, -1, axis=1))          # midpoint of edge (i, i+1)
    center = P.mean(axis=1)
    if kind != "barycentric":
        a, b = P[:, 1] - P[:, 0], P[:, 2] - P[:, 0]
        axb = np.cross(a, b)
        den = 2.0 * np.einsum("ij,ij->i", axb, axb)
        num = np.cross(np.einsum("ij,ij->i", a, a)[:, None] * b - np.einsum("ij,ij->i", b, b)[:, None] * a, axb)
        ok = den > 1e-300 * np.maximum(1.0, np.abs(num).max(axis=1) if num.size else 1.0)
        cc = P[:, 0] + np.divide(num, den[:, None], out=np.zeros_like(num), where=ok[:, None])
        center = np.where(ok[:, None], cc, center)
        if kind == "mixed":
            theta = corner_angles(V, F)
            obt = theta > np.pi / 2
            k = np.argmax(obt, axis=1)                  # the obtuse corner (if any)
            opp = mids[np.arange(len(F)), (k + 1) % 3]  # midpoint of the edge opposite corner k
            center = np.where(obt.any(axis=1)[:, None], opp, center)
    A = np.repeat(center, 3, axis=0)
    return A, mids.reshape(-1, 3)
