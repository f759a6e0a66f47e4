r"""Functions on triangle meshes (chapter 9, §9.4): barycentric coordinates,
piecewise-linear (PL) interpolation, hat functions and their gradients,
Dirichlet energy, and Laplace/Poisson solves with boundary values.

A PL function is given by its values ``u`` (n,) at the vertices and
interpolated linearly inside each triangle:
:math:`u(p) = B_i(p) u_i + B_j(p) u_j + B_k(p) u_k`, where the *hat
function* :math:`B_i` is 1 at vertex i, 0 at every other vertex and linear
on each triangle; inside a triangle the hat functions are the barycentric
coordinates.

Solving with the Laplacian
--------------------------
``L = M^{-1} L_w`` is not symmetric, so :func:`solve_poisson` solves
:math:`L x = b` as the symmetric system :math:`L_w x = M b` (course notes
§9.7.1) restricted to the free vertices, with Dirichlet values on the fixed
ones: :math:`(L_w)_{FF}\, x_F = (M b)_F - (L_w)_{FC}\, x_C`.
"""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.sparse.csgraph import connected_components

from ._validate import as_choice, as_field, as_indices, as_points, check_mesh
from .meshpoint import as_mesh_points
from ._triangle_geometry import hat_gradients_and_areas, integrated_divergence
from .laplacian import laplacian_and_mass, uniform_laplacian

__all__ = [
    "barycentric_coordinates",
    "interpolate",
    "hat_function",
    "hat_gradients",
    "face_gradient",
    "vertex_divergence",
    "dirichlet_energy",
    "solve_poisson",
    "harmonic",
]

#: Relative area below which :func:`barycentric_coordinates` calls a triangle degenerate.
DEGENERATE_TOL = 1e-12


def barycentric_coordinates(P, A, B, C) -> np.ndarray:
    r"""Barycentric coordinates of points with respect to triangles (§9.4.1).

    Parameters
    ----------
    P : (k, 3) array_like
        Points (one per triangle).  A point off the triangle's plane gets the
        coordinates of its orthogonal projection onto the plane.
    A, B, C : (k, 3) array_like
        Triangle corners.

    Returns
    -------
    W : (k, 3) ndarray
        ``W[:, 0] A + W[:, 1] B + W[:, 2] C`` is (the projection of) ``P``;
        rows sum to 1; all entries in [0, 1] iff the point is inside.

    Raises
    ------
    ValueError
        Wrong shapes, NaN/inf, mismatched lengths, or a degenerate triangle
        (twice its area at most ``DEGENERATE_TOL`` times its squared longest edge):
        barycentric coordinates are not defined there.

    Notes
    -----
    Ratios of signed areas: :math:`w_A = \frac{\operatorname{area}(P, B, C)}{\operatorname{area}(A, B, C)}`,
    computed as :math:`w_A = \frac{((C-B)\times(P-B))\cdot N}{\|N\|^2}` with
    :math:`N = (B-A)\times(C-A)`.

    Examples
    --------
    >>> import numpy as np
    >>> barycentric_coordinates([[0.25, 0.25, 0]], [[0., 0, 0]], [[1., 0, 0]], [[0., 1, 0]])
    array([[0.5 , 0.25, 0.25]])
    """
    P = as_points(P, name="P", dim=3)
    A = as_points(A, name="A", dim=3)
    B = as_points(B, name="B", dim=3)
    C = as_points(C, name="C", dim=3)
    k = P.shape[0]
    for name, X in (("A", A), ("B", B), ("C", C)):
        if X.shape[0] != k:
            raise ValueError(f"{name}: has {X.shape[0]} rows; expected {k} (one triangle per point of P)")
    N = np.cross(B - A, C - A)
    nn = np.einsum("ij,ij->i", N, N)
    scale = np.max([np.einsum("ij,ij->i", X, X) for X in (B - A, C - B, A - C)], axis=0)
    bad = ~(nn > (DEGENERATE_TOL * scale) ** 2)           # |N| = 2A <= tol * (longest edge)^2
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise ValueError(f"A, B, C: triangle {i} is degenerate (zero or near-zero area); "
                         "expected non-degenerate triangles (barycentric coordinates are undefined)")
    wa = np.einsum("ij,ij->i", np.cross(C - B, P - B), N) / nn
    wb = np.einsum("ij,ij->i", np.cross(A - C, P - C), N) / nn
    return np.stack([wa, wb, 1.0 - wa - wb], axis=1)


def interpolate(V, F, u, points) -> np.ndarray:
    r"""Evaluate a piecewise-linear function at points on the mesh (§9.4.2).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    u : (n,) or (n, d) array_like
        Values at the vertices.
    points : int, MeshPoint or sequence of them
        Vertex indices and/or :class:`geomlab.meshpoint.MeshPoint` objects.

    Returns
    -------
    values : (k,) or (k, d) ndarray
        :math:`u(p) = \sum_{c} b_c\, u_{F[f, c]}` for each point ``(f, b)``.

    Raises
    ------
    ValueError
        Bad mesh, ``u`` of the wrong length or non-finite, empty ``points``,
        out-of-range vertex or face index.

    Examples
    --------
    >>> import numpy as np
    >>> from geomlab.meshpoint import MeshPoint
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]]); F = np.array([[0, 1, 2]])
    >>> interpolate(V, F, V[:, 0], [MeshPoint(0, (0.5, 0.25, 0.25)), 1]).tolist()
    [0.25, 1.0]
    """
    V, F = check_mesh(V, F)
    u = as_field(u, V.shape[0], name="u", allow_matrix=True)
    faces, bary = as_mesh_points(points, V, F, name="points")
    vals = u[F[faces]]                                        # (k, 3) or (k, 3, d)
    if u.ndim == 1:
        return np.einsum("kc,kc->k", bary, vals)
    return np.einsum("kc,kcd->kd", bary, vals)


def hat_function(V, F, i, points) -> np.ndarray:
    r"""Value of the hat function :math:`B_i` at points on the mesh (§9.4.3).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    i : int
        Vertex of the hat function.
    points : int, MeshPoint or sequence of them

    Returns
    -------
    values : (k,) ndarray in [0, 1]
        The barycentric coordinate of vertex ``i`` if the point's face contains
        ``i``, else 0.

    Raises
    ------
    ValueError
        Bad mesh, ``i`` out of range or not an integer, bad ``points``.

    Examples
    --------
    >>> import numpy as np
    >>> from geomlab.meshpoint import MeshPoint
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]]); F = np.array([[0, 1, 2]])
    >>> hat_function(V, F, 0, [MeshPoint(0, (0.5, 0.25, 0.25)), 2]).tolist()
    [0.5, 0.0]
    """
    V, F = check_mesh(V, F)
    from ._validate import as_index
    i = as_index(i, V.shape[0], name="i")
    e = np.zeros(V.shape[0])
    e[i] = 1.0
    return interpolate(V, F, e, points)


def hat_gradients(V, F) -> np.ndarray:
    r"""Gradients of the three hat functions on every face (§9.4.4).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int

    Returns
    -------
    G : (m, 3, 3) ndarray
        ``G[f, c]`` is :math:`\nabla B_{F[f, c]}` on face ``f`` (a vector in
        the face plane).  Zero on zero-area faces (documented choice: such a
        face has no area, so it contributes nothing to integrals).

    Raises
    ------
    ValueError
        Bad ``V``/``F``.

    Notes
    -----
    :math:`\nabla B_i = \frac{w^\perp}{2A}` where :math:`w = v_k - v_j` is the
    edge opposite vertex i (counter-clockwise), :math:`\perp` the rotation by
    +90° in the triangle plane and A the area; it points from the opposite
    edge towards i with length 1/height.  The three gradients sum to zero.

    References
    ----------
    Botsch et al., *Polygon Mesh Processing*, 2010, §3.3, eq. (3.9).

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]]); F = np.array([[0, 1, 2]])
    >>> (hat_gradients(V, F)[0].round(3) + 0.0).tolist()
    [[-1.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]
    """
    V, F = check_mesh(V, F)
    G, _ = hat_gradients_and_areas(V, F)
    return G


def face_gradient(V, F, u) -> np.ndarray:
    r"""Gradient of a PL function on every face, (m, 3) (§9.4.2).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    u : (n,) array_like

    Returns
    -------
    grad : (m, 3) ndarray
        :math:`\nabla u|_f = \sum_c u_{F[f,c]} \nabla B_{F[f,c]}`; zero on zero-area faces.

    Raises
    ------
    ValueError
        Bad mesh, ``u`` of the wrong length or non-finite.

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]]); F = np.array([[0, 1, 2]])
    >>> face_gradient(V, F, 2 * V[:, 0] + 3 * V[:, 1]).round(12).tolist()
    [[2.0, 3.0, 0.0]]
    """
    V, F = check_mesh(V, F)
    u = as_field(u, V.shape[0], name="u")
    G, _ = hat_gradients_and_areas(V, F)
    return np.einsum("fcx,fc->fx", G, u[F])


def vertex_divergence(V, F, X) -> np.ndarray:
    r"""Integrated divergence of a per-face vector field, one value per vertex (§9.6, §15.4.4).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    X : (m, 3) ndarray of float
        One tangent vector per face.

    Returns
    -------
    div : (n,) ndarray of float
        :math:`(\nabla\cdot X)_i = -\sum_{f\ni i} A_f\,\nabla B_i\cdot X_f`
        (the negative adjoint of the gradient, equal to
        :math:`\tfrac12\sum_{f\ni i}(\cot\theta_1\,e_1\cdot X_f + \cot\theta_2\,e_2\cdot X_f)`),
        so that ``vertex_divergence(V, F, face_gradient(V, F, u)) == cotan_laplacian(V, F) @ u``.
        The array form of :func:`geomlab.laplacian.divergence`.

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
    V, F = check_mesh(V, F)
    X = as_points(X, name="X", dim=3)
    if X.shape[0] != F.shape[0]:
        raise ValueError(f"X: expected one vector per face, shape ({F.shape[0]}, 3), got {X.shape}")
    G, A = hat_gradients_and_areas(V, F)
    return integrated_divergence(G, A, F, X, V.shape[0])


def dirichlet_energy(V, F, u) -> float:
    r"""Dirichlet energy :math:`E(u) = \tfrac12\int_S \|\nabla u\|^2` of a PL function (§9.6).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    u : (n,) array_like

    Returns
    -------
    E : float
        Computed face by face, :math:`\tfrac12\sum_f A_f \|\nabla u|_f\|^2`;
        equals :math:`-\tfrac12 u^T L_w u` (the cotangent formula).

    Raises
    ------
    ValueError
        Bad mesh or ``u``.

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]]); F = np.array([[0, 1, 2]])
    >>> dirichlet_energy(V, F, V[:, 0])        # |grad x| = 1 on area 1/2
    0.25
    """
    V, F = check_mesh(V, F)
    u = as_field(u, V.shape[0], name="u")
    G, A = hat_gradients_and_areas(V, F)
    g = np.einsum("fcx,fc->fx", G, u[F])
    return float(0.5 * np.sum(A * np.einsum("fx,fx->f", g, g)))


def _operator(V, F, laplacian):
    """``(L_w, M diagonal (n,))`` for "cotan" (mixed mass) or "uniform" (A - D, valences)."""
    as_choice(laplacian, ("cotan", "uniform"), name="laplacian")
    if laplacian == "cotan":
        Lw, M = laplacian_and_mass(V, F)
        return Lw, M.diagonal()
    Lw = uniform_laplacian(F, n_vertices=V.shape[0])
    return Lw, -Lw.diagonal()


def _check_constraints(fixed, values, n, d_name="values"):
    fixed = as_indices(fixed, n, name="fixed")
    if np.unique(fixed).size != fixed.size:
        raise ValueError("fixed: contains repeated vertex indices; expected distinct vertices")
    values = np.asarray(values)
    if values.ndim == 0 or values.shape[0] != fixed.size:
        raise ValueError(f"{d_name}: expected shape ({fixed.size},) or ({fixed.size}, d) "
                         f"(one value per fixed vertex), got shape {values.shape}")
    values = as_field(values, fixed.size, name=d_name, allow_matrix=True)
    return fixed, values


def _check_reachable(Lw, free, fixed_mask, name="fixed"):
    """Every connected component containing free vertices must contain a fixed vertex."""
    ncomp, lab = connected_components(Lw, directed=False)
    has_fixed = np.zeros(ncomp, dtype=bool)
    has_fixed[lab[fixed_mask]] = True
    bad = ~has_fixed[lab[free]]
    if bad.any():
        v = int(free[np.flatnonzero(bad)[0]])
        raise ValueError(f"{name}: the connected component of vertex {v} has no fixed vertex, "
                         "so the solution is not unique; expected at least one fixed vertex per component")


def solve_poisson(V, F, b, fixed, values, *, laplacian: str = "cotan") -> np.ndarray:
    r"""Solve :math:`L x = b` with Dirichlet values, as :math:`L_w x = M b` (§9.7.1).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    b : (n,) or (n, d) array_like
        Desired Laplacian at every vertex (pointwise, not integrated).
    fixed : (k,) array_like of int, k >= 1
        Vertices with prescribed values (distinct).
    values : (k,) or (k, d) array_like
        Their values.
    laplacian : {"cotan", "uniform"}
        "cotan": ``L_w`` cotangent, ``M`` mixed Voronoi areas.
        "uniform": ``L_w = A - D``, ``M = D`` (the umbrella operator).

    Returns
    -------
    x : (n,) or (n, d) ndarray
        ``x[fixed] == values`` exactly; at free vertices ``(L_w x)_i = (M b)_i``.

    Raises
    ------
    ValueError
        Bad mesh/arrays; repeated fixed vertices; ``values`` of the wrong
        length; a connected component without fixed vertices (singular system);
        ``b`` and ``values`` with different numbers of columns.

    Notes
    -----
    Free vertices :math:`\mathcal F`, constrained :math:`\mathcal C`:
    :math:`(L_w)_{\mathcal F\mathcal F}\, x_{\mathcal F} = (M b)_{\mathcal F} - (L_w)_{\mathcal F\mathcal C}\, x_{\mathcal C}`,
    a symmetric negative definite system (solved as its negative, SPD).

    Examples
    --------
    >>> from geomlab.meshgen import disk
    >>> V, F = disk(4, 16)
    >>> import numpy as np
    >>> rim = np.flatnonzero(np.isclose(np.linalg.norm(V[:, :2], axis=1), 1))
    >>> x = solve_poisson(V, F, np.zeros(len(V)), rim, V[rim, 0])
    >>> bool(np.allclose(x, V[:, 0]))     # the harmonic extension of x|boundary is x
    True
    """
    V, F = check_mesh(V, F)
    n = V.shape[0]
    b = as_field(b, n, name="b", allow_matrix=True)
    fixed, values = _check_constraints(fixed, values, n)
    if b.ndim != values.ndim or (b.ndim == 2 and b.shape[1] != values.shape[1]):
        raise ValueError(f"b, values: b has shape {b.shape} but values {values.shape}; "
                         "expected the same number of columns")
    Lw, m = _operator(V, F, laplacian)
    mask = np.zeros(n, dtype=bool)
    mask[fixed] = True
    free = np.flatnonzero(~mask)
    x = np.empty(b.shape)
    x[fixed] = values
    if free.size == 0:
        return x
    _check_reachable(Lw, free, mask)
    A = -Lw[free][:, free]
    rhs = -(m[free, None] * b[free].reshape(free.size, -1)) + Lw[free][:, fixed] @ values.reshape(fixed.size, -1)
    sol = spla.splu(A.tocsc()).solve(np.ascontiguousarray(rhs))
    x[free] = sol.reshape(x[free].shape)
    return x


def harmonic(V, F, fixed, values, *, laplacian: str = "cotan") -> np.ndarray:
    r"""Harmonic function with prescribed values: :math:`\Delta x = 0` on the free vertices (§9.3.1).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    fixed : (k,) array_like of int, k >= 1
    values : (k,) or (k, d) array_like
    laplacian : {"cotan", "uniform"}

    Returns
    -------
    x : (n,) or (n, d) ndarray
        Minimiser of the Dirichlet energy with ``x[fixed] = values``.

    Raises
    ------
    ValueError
        As :func:`solve_poisson`.

    Notes
    -----
    With the cotangent Laplacian, linear boundary data on a *flat* mesh is
    reproduced exactly (linear precision: a linear function is PL and
    harmonic); the uniform Laplacian reproduces it only on regular meshes.

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.3, 0.6, 0]])
    >>> F = np.array([[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]])
    >>> float(harmonic(V, F, [0, 1, 2, 3], V[:4, 0])[4].round(12))
    0.3
    """
    V, F = check_mesh(V, F)
    fixed, values = _check_constraints(fixed, values, V.shape[0])
    return solve_poisson(V, F, np.zeros((V.shape[0],) + values.shape[1:]), fixed, values,
                         laplacian=laplacian)
