r"""The polyhedral setting of geodesics (course notes §14.6).

On a triangle mesh a vertex :math:`v_i` is characterised by its *total angle*

.. math:: \Theta_i = \sum_{ijk \ni i} \theta^i_{jk},

the sum of the corner angles of the triangles around it, and by its
*angle defect* :math:`\Omega_i = 2\pi - \Theta_i` (the discrete Gaussian
curvature).  Interior vertices are

* **elliptic** (:math:`\Theta_i < 2\pi`, :math:`\Omega_i > 0`): like the apex of a cone;
  no shortest path passes through them;
* **Euclidean** (:math:`\Theta_i = 2\pi`): the 1-ring unfolds flat;
* **hyperbolic** / saddle (:math:`\Theta_i > 2\pi`): shortest paths may bend there.

Boundary vertices get their own class (their 1-ring is a half disk).

:class:`MeshTopology` (face neighbours across edges, ordered fans of faces around
vertices, with a manifold check) is importable from here; it is defined once in
:mod:`geomlab.geodesics._support`, beside the validation of the solvers, and is the
one topology of tracing, the graphs, the solvers and chapter 16.
"""
from __future__ import annotations

import numpy as np

from .._validate import as_index, as_positive, check_mesh
from ..ddg import angle_defect as _ddg_angle_defect
from ..ddg import corner_angles
from ._support import MeshTopology

__all__ = [
    "ELLIPTIC", "EUCLIDEAN", "HYPERBOLIC", "BOUNDARY", "CLASS_NAMES",
    "total_angle", "angle_defect", "boundary_vertices", "vertex_classes",
    "MeshTopology", "unfold_one_ring",
]

#: Class codes returned by :func:`vertex_classes`.
ELLIPTIC, EUCLIDEAN, HYPERBOLIC, BOUNDARY = 1, 0, -1, 2
#: Human-readable names of the class codes.
CLASS_NAMES = {ELLIPTIC: "elliptic", EUCLIDEAN: "Euclidean", HYPERBOLIC: "hyperbolic",
               BOUNDARY: "boundary"}


def total_angle(V, F) -> np.ndarray:
    r"""Total angle :math:`\Theta_i` at every vertex (§14.6).

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int

    Returns
    -------
    Theta : (n,) ndarray of float
        Sum of the corner angles at each vertex; 0 for unreferenced vertices.

    Notes
    -----
    :math:`\Theta_i = \sum_{ijk \ni i} \theta^i_{jk}` with corner angles from
    :func:`geomlab.ddg.corner_angles`.

    References
    ----------
    K. Polthier, M. Schmies, "Straightest geodesics on polyhedral surfaces",
    Mathematical Visualization, 1998.

    Examples
    --------
    >>> import numpy as np
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(0)               # icosahedron: 5 equilateral triangles per vertex
    >>> bool(np.allclose(total_angle(V, F), 5 * np.pi / 3))
    True
    """
    V, F = check_mesh(V, F)
    return np.bincount(F.ravel(), weights=corner_angles(V, F).ravel(), minlength=V.shape[0])


def boundary_vertices(F, *, n_vertices: int | None = None) -> np.ndarray:
    """Boolean mask of the vertices lying on a boundary edge (an edge with one face).

    Parameters
    ----------
    F : (m, 3) array_like of int
    n_vertices : int, optional
        Length of the mask (default ``F.max() + 1``).

    Returns
    -------
    mask : (n,) ndarray of bool

    Examples
    --------
    >>> boundary_vertices([[0, 1, 2], [0, 2, 3]]).tolist()
    [True, True, True, True]
    """
    from ..mesh import boundary_vertices as _mesh_boundary_vertices
    return _mesh_boundary_vertices(F, n_vertices=n_vertices)


def angle_defect(V, F) -> np.ndarray:
    r"""Angle defect :math:`\Omega_i = 2\pi - \Theta_i` (interior) or :math:`\pi - \Theta_i` (boundary).

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        Any triangle mesh.

    Returns
    -------
    Omega : (n,) ndarray of float
        The discrete Gaussian curvature (interior vertices) and the discrete
        geodesic curvature of the boundary (boundary vertices), so that
        :math:`\sum_i \Omega_i = 2\pi\chi` (discrete Gauss–Bonnet), per
        component, on every triangle mesh.  Identical to
        :func:`geomlab.ddg.angle_defect`.

    Notes
    -----
    The course notes call :math:`\Omega_i` the "total angle"; the total angle
    is :math:`\Theta_i` and :math:`\Omega_i` is the angle *defect*.  On an
    edge with :math:`k_e > 2` faces the flat angle :math:`2\pi` or :math:`\pi`
    is not defined; the flat angle
    :math:`\Theta^0_i = 2\pi - \frac{\pi}{2}\sum_{e \ni i}(2 - k_e)` of
    :func:`geomlab.ddg.angle_defect` agrees with it on manifold meshes and
    keeps Gauss–Bonnet exact on all others.

    Examples
    --------
    >>> import numpy as np
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(1)
    >>> round(float(angle_defect(V, F).sum() / (2 * np.pi)), 10)   # Euler characteristic 2
    2.0
    """
    return _ddg_angle_defect(V, F)


def vertex_classes(V, F, *, tol: float = 1e-8) -> np.ndarray:
    r"""Classify vertices as elliptic, Euclidean, hyperbolic or boundary (§14.6).

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
    tol : float, keyword-only
        Vertices with :math:`|\Theta_i - 2\pi| \le` ``tol`` are Euclidean.

    Returns
    -------
    cls : (n,) ndarray of int8
        :data:`ELLIPTIC` (1) if :math:`\Theta_i < 2\pi - tol`, :data:`EUCLIDEAN` (0),
        :data:`HYPERBOLIC` (-1) if :math:`\Theta_i > 2\pi + tol`, and
        :data:`BOUNDARY` (2) for boundary vertices (whatever their angle).
        Names: :data:`CLASS_NAMES`.

    Notes
    -----
    Equivalently by the sign of the angle defect :math:`\Omega_i = 2\pi - \Theta_i`:
    elliptic :math:`\Omega_i > 0`, Euclidean :math:`\Omega_i = 0`, hyperbolic :math:`\Omega_i < 0`.
    The classes are computed from :func:`angle_defect`, so on a vertex of an
    edge with more than two faces they follow its flat angle.

    References
    ----------
    K. Polthier, M. Schmies, "Straightest geodesics on polyhedral surfaces", 1998.

    Examples
    --------
    >>> import numpy as np
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(0)
    >>> set(vertex_classes(V, F).tolist()) == {ELLIPTIC}
    True
    """
    V, F = check_mesh(V, F)
    tol = as_positive(tol, name="tol", allow_zero=True)
    omega = angle_defect(V, F)        # 2 pi - Theta at interior vertices of a manifold mesh
    cls = np.where(omega > tol, ELLIPTIC, np.where(omega < -tol, HYPERBOLIC, EUCLIDEAN)).astype(np.int8)
    cls[boundary_vertices(F, n_vertices=V.shape[0])] = BOUNDARY
    return cls


def unfold_one_ring(V, F, v, *, rescale: bool = False):
    r"""Lay the 1-ring of vertex ``v`` out in the plane, cut along its first edge (§14.6, §15.1).

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        Any triangle mesh whose vertex ``v`` is manifold (one fan of faces).
        Non-manifold edges and vertices elsewhere are cut by
        :func:`geomlab.mesh.make_manifold` first (the ring is reported in the
        input's vertex indices).
    v : int
        The vertex.
    rescale : bool, keyword-only
        If True multiply the angles by :math:`2\pi/\Theta_v` (interior) or
        :math:`\pi/\Theta_v` (boundary): the polar map of the tangent plane
        used for tracing.  If False keep the true angles (an isometric
        unfolding: it overlaps itself at a saddle, leaves a gap at a cone).

    Returns
    -------
    ring : (k + 1,) ndarray of int64
        Ring vertices in fan order; for an interior vertex the first one is
        repeated at the end (the two copies of the cut edge).
    P : (k + 1, 2) ndarray of float
        Their positions, ``P[j] = |v r_j| (cos phi_j, sin phi_j)`` with
        :math:`\varphi_j` the (rescaled) cumulative corner angle; ``v`` is at the origin.

    Examples
    --------
    >>> import numpy as np
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(0)
    >>> ring, P = unfold_one_ring(V, F, 0)
    >>> len(ring), round(float(np.degrees(np.arctan2(P[-1, 1], P[-1, 0]) % (2 * np.pi))), 6)
    (6, 300.0)
    """
    V, F = check_mesh(V, F)
    v = as_index(v, V.shape[0], name="v")
    from ..mesh import make_manifold
    V2, F2, parent = make_manifold(V, F)
    if np.count_nonzero(parent == v) > 1:
        raise ValueError(f"v: vertex {v} is non-manifold (its faces form {np.count_nonzero(parent == v)} fans, "
                         "or it lies on an edge with more than two faces), so it has no one-ring; expected a "
                         "manifold vertex -- unfold a copy of it on geomlab.mesh.make_manifold(V, F)")
    topo = MeshTopology(F2, V2.shape[0])
    fan, closed = topo.fan(v)
    ang = corner_angles(V, F)
    th = np.array([ang[f][F[f] == v][0] for f, _, _ in fan])
    ring = parent[np.array([fan[0][1]] + [b for _, _, b in fan], dtype=np.int64)]
    phi = np.concatenate([[0.0], np.cumsum(th)])
    if rescale:
        total = th.sum()
        if not total > 0:
            raise ValueError(f"v: the faces around vertex {v} have zero total angle; expected a vertex "
                             "with a non-degenerate one-ring for rescale=True")
        phi *= (2 * np.pi if closed else np.pi) / total
    r = np.linalg.norm(V[ring] - V[v], axis=1)
    return ring, np.c_[r * np.cos(phi), r * np.sin(phi)]
