r"""Discrete differential geometry of polylines (chapter 6).

A polyline is an ``(n, d)`` array of vertices ``P`` (d = 2 or 3); ``closed=True``
adds the edge from the last vertex back to the first.  Edge ``i`` joins
``P[i]`` and ``P[i+1]``.

Conventions
-----------
* Edge tangents are unit vectors along the edges; planar edge normals are
  the tangents rotated by +90° (``J t``), as for smooth curves (§5.4.2), so
  a counter-clockwise closed curve has inward-pointing normals.
* The turning angle :math:`\alpha_i \in (-\pi, \pi)` at an interior vertex is
  the signed angle from the incoming to the outgoing edge (positive = left
  turn).  Its sum is the total signed curvature (§6.1.5); for a closed
  planar polygon it equals :math:`2\pi` times the turning number.

References
----------
K. Crane, *Discrete Differential Geometry: An Applied Introduction*, 2020, ch. 1–2.
K. Crane, M. Wardetzky, "A Glimpse into Discrete Differential Geometry", Notices AMS 64(10), 2017
(the curvature normal as the gradient of length).
M. Botsch et al., *Polygon Mesh Processing*, AK Peters 2010, §3 (curve smoothing).
"""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from ._validate import as_choice, as_nonnegative_int, as_points, as_positive

__all__ = [
    "edge_vectors", "edge_lengths", "polyline_length", "edge_tangents", "edge_normals",
    "vertex_normals", "turning_angles", "total_signed_curvature", "turning_number",
    "vertex_curvature", "curvature_normals", "inscribed_polygon", "gauss_map", "curve_laplacian",
    "laplacian_flow", "curve_shortening_flow",
]


def _poly(P, closed, *, dim=None):
    P = as_points(P, name="P", dim=dim, min_count=3 if closed else 2)
    if P.shape[1] not in (2, 3):
        raise ValueError(f"P: expected points in 2D or 3D, got dimension {P.shape[1]}")
    return P


def edge_vectors(P, *, closed: bool = False) -> np.ndarray:
    """Edge vectors ``P[i+1] - P[i]``: (n-1, d) open, (n, d) closed."""
    P = _poly(P, closed)
    Q = np.vstack([P, P[:1]]) if closed else P
    return np.diff(Q, axis=0)


def edge_lengths(P, *, closed: bool = False) -> np.ndarray:
    """Length of every edge, shape (n-1,) or (n,)."""
    return np.linalg.norm(edge_vectors(P, closed=closed), axis=1)


def polyline_length(P, *, closed: bool = False) -> float:
    r""":math:`\mathrm{len}(p) = \sum_i \|p_{i+1} - p_i\|` (§6.1.3).

    Examples
    --------
    >>> polyline_length([[0, 0], [1, 0], [1, 1], [0, 1]], closed=True)
    4.0
    """
    return float(edge_lengths(P, closed=closed).sum())


def edge_tangents(P, *, closed: bool = False) -> np.ndarray:
    """Unit tangent of every edge (§6.1.1); ValueError for a zero-length edge."""
    E = edge_vectors(P, closed=closed)
    L = np.linalg.norm(E, axis=1)
    if np.any(L == 0):
        raise ValueError(f"P: edge {int(np.flatnonzero(L == 0)[0])} has zero length "
                         "(two consecutive vertices coincide); its tangent is undefined")
    return E / L[:, None]


def edge_normals(P, *, closed: bool = False) -> np.ndarray:
    """Unit normal of every edge of a planar polyline: the tangent rotated by +90°."""
    P = _poly(P, closed, dim=2)
    T = edge_tangents(P, closed=closed)
    return np.stack([-T[:, 1], T[:, 0]], axis=1)


def vertex_normals(P, *, closed: bool = False, weighting: str = "uniform") -> np.ndarray:
    r"""Unit vertex normals of a planar polyline from the adjacent edge normals (§6.1.1).

    Parameters
    ----------
    P : (n, 2) array_like
    closed : bool
    weighting : {"uniform", "length"}
        Plain average of the two edge normals, or weighted by edge lengths.
        End vertices of an open polyline take their only edge's normal.

    Returns
    -------
    N : (n, 2) ndarray; a vertex where the two weighted normals cancel (a
        180° fold) gets the normal of its incoming edge.

    Examples
    --------
    >>> vertex_normals([[0, 0], [1, 0], [2, 1]])[1].round(4)
    array([-0.3827,  0.9239])
    """
    as_choice(weighting, ("uniform", "length"), name="weighting")
    P = _poly(P, closed, dim=2)
    En = edge_normals(P, closed=closed)
    w = edge_lengths(P, closed=closed) if weighting == "length" else np.ones(len(En))
    Wn = En * w[:, None]
    if closed:
        incoming, outgoing = np.roll(Wn, 1, axis=0), Wn
        fallback = np.roll(En, 1, axis=0)
    else:
        incoming = np.vstack([np.zeros((1, 2)), Wn])
        outgoing = np.vstack([Wn, np.zeros((1, 2))])
        fallback = np.vstack([En[:1], En])
    S = incoming + outgoing
    nrm = np.linalg.norm(S, axis=1, keepdims=True)
    return np.where(nrm > 1e-14 * max(1.0, w.max()), S / np.where(nrm > 0, nrm, 1), fallback)


def turning_angles(P, *, closed: bool = False) -> np.ndarray:
    r"""Signed turning angle at every vertex that joins two edges (§6.1.5).

    :math:`\alpha_i = \operatorname{atan2}(e_{i-1}\times e_i,\; e_{i-1}\cdot e_i)`
    (the 2D cross product), positive for a left turn.  Shape (n-2,) open, (n,)
    closed (``alpha[i]`` at vertex ``i``).  For 3D polylines the unsigned angle.

    Examples
    --------
    >>> np.degrees(turning_angles([[0, 0], [1, 0], [1, 1], [0, 1]], closed=True))
    array([90., 90., 90., 90.])
    """
    E = edge_vectors(P, closed=closed)
    if np.any(np.linalg.norm(E, axis=1) == 0):
        raise ValueError("P: two consecutive vertices coincide; the turning angle there is undefined")
    a, b = (np.roll(E, 1, axis=0), E) if closed else (E[:-1], E[1:])
    dot = np.einsum("ij,ij->i", a, b)
    if E.shape[1] == 2:
        cross = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
    else:
        cross = np.linalg.norm(np.cross(a, b), axis=1)
    return np.arctan2(cross, dot)


def total_signed_curvature(P, *, closed: bool = False) -> float:
    r""":math:`tsc(p) = \sum_i \alpha_i` (§6.1.5)."""
    return float(turning_angles(_poly(P, closed, dim=2), closed=closed).sum())


def turning_number(P) -> int:
    r"""Turning number of a closed planar polygon: :math:`\frac{1}{2\pi}\sum_i\alpha_i`, an integer (§6.1.6).

    Examples
    --------
    >>> turning_number([[0, 0], [1, 0], [1, 1], [0, 1]])
    1
    >>> turning_number([[0, 1], [1, 1], [1, 0], [0, 0]])
    -1
    """
    tsc = total_signed_curvature(P, closed=True)
    k = int(np.rint(tsc / (2 * np.pi)))
    if abs(tsc - 2 * np.pi * k) > 1e-6:
        raise ValueError("P: the total turning angle is not a multiple of 2π; a turning angle of "
                         "exactly ±π (a spike) is ambiguous")
    return k


def vertex_curvature(P, *, closed: bool = False) -> np.ndarray:
    r"""Discrete curvature at vertices: turning angle per unit length.

    :math:`\kappa_i = \alpha_i / \bar\ell_i` with :math:`\bar\ell_i = \tfrac12(\ell_{i-1} + \ell_i)`
    the dual length; on an inscribed regular n-gon of a circle of radius r it
    converges to 1/r as n grows.
    """
    L = edge_lengths(P, closed=closed)
    dual = 0.5 * (np.roll(L, 1) + L) if closed else 0.5 * (L[:-1] + L[1:])
    return turning_angles(P, closed=closed) / dual


def curvature_normals(P, *, closed: bool = False) -> np.ndarray:
    r"""Discrete curvature normal :math:`(\kappa N)_i` at every vertex: the length gradient over the dual length.

    .. math:: (\kappa N)_i = \frac{T_i - T_{i-1}}{\bar\ell_i}, \qquad
              \bar\ell_i = \tfrac12(\ell_{i-1} + \ell_i),

    with :math:`T_i` the unit tangent of edge :math:`i` (from ``P[i]`` to ``P[i+1]``) and
    :math:`\ell_i` its length.  :math:`T_i - T_{i-1} = -\nabla_{p_i}\mathrm{len}(p)`, so it points
    to the inside of the turn and has length :math:`2\sin(\alpha_i/2)` (the turning angle of §6.1.5,
    to third order); divided by the dual length it tends to :math:`\kappa N = p_{ss}` (§5.4.3) on
    inscribed polygons.

    Parameters
    ----------
    P : (n, d) array_like, d = 2 or 3
    closed : bool
        Closed polygon (every vertex joins two edges), or open polyline whose two
        end vertices get zero rows (they stay fixed in :func:`curve_shortening_flow`).

    Returns
    -------
    KN : (n, d) ndarray of float

    Raises
    ------
    ValueError
        Bad ``P``, or two consecutive vertices that coincide (zero-length edge).

    Examples
    --------
    >>> square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    >>> curvature_normals(square, closed=True)[0]
    array([1., 1.])
    """
    P = _poly(P, closed)
    T = edge_tangents(P, closed=closed)
    L = edge_lengths(P, closed=closed)
    KN = np.zeros_like(P)
    if closed:
        KN[:] = (T - np.roll(T, 1, axis=0)) / (0.5 * (L + np.roll(L, 1)))[:, None]
    else:
        KN[1:-1] = (T[1:] - T[:-1]) / (0.5 * (L[1:] + L[:-1]))[:, None]
    return KN


def inscribed_polygon(curve, n: int, *, closed: bool | None = None) -> np.ndarray:
    """Vertices of a polygon inscribed in a :class:`geomlab.curves.Curve` (§6.1.2).

    ``n`` vertices at equally spaced parameters; for a closed (periodic) curve
    the end point (which equals the start) is not repeated.
    """
    n = as_nonnegative_int(n, name="n", minimum=2)
    if not (callable(curve) and hasattr(curve, "domain") and hasattr(curve, "periodic")):
        raise TypeError(f"curve: expected a geomlab.curves.Curve (e.g. circle(1.0)), got {type(curve).__name__}")
    n = as_nonnegative_int(n, name="n", minimum=2)
    closed = curve.periodic if closed is None else closed
    t = np.linspace(*curve.domain, n + 1 if closed else n)
    return curve(t[:-1] if closed else t)


def gauss_map(P, *, closed: bool = False):
    r"""Discrete Gauss map of a planar polyline (§6.1.6).

    Each edge maps to a point of the unit circle (the angle of its normal);
    each vertex maps to the arc between the normals of its two edges, of
    signed length the turning angle.

    Returns
    -------
    edge_angles : (k,) ndarray
        Angle of each edge normal, unwrapped so that consecutive differences
        are the turning angles.
    arcs : (j, 2) ndarray
        ``[start, end]`` angles of the arc of every vertex between two edges.
    """
    En = edge_normals(P, closed=closed)
    alpha = turning_angles(P, closed=closed)
    theta0 = np.arctan2(En[0, 1], En[0, 0])
    if closed:
        edge_angles = theta0 + np.concatenate([[0.0], np.cumsum(alpha[1:])])
        arcs = np.stack([np.roll(edge_angles, 1), np.roll(edge_angles, 1) + alpha], axis=1)
    else:
        edge_angles = theta0 + np.concatenate([[0.0], np.cumsum(alpha)])
        arcs = np.stack([edge_angles[:-1], edge_angles[1:]], axis=1)
    return edge_angles, arcs


def curve_laplacian(n: int, *, closed: bool = True) -> sp.csr_matrix:
    r"""The 1D Laplacian of §10.3.1: :math:`(Lp)_i = \tfrac12(p_{i-1} - p_i) + \tfrac12(p_{i+1} - p_i)`.

    For an open curve the two end vertices get zero rows (they stay fixed).

    Examples
    --------
    >>> curve_laplacian(4).toarray()
    array([[-1. ,  0.5,  0. ,  0.5],
           [ 0.5, -1. ,  0.5,  0. ],
           [ 0. ,  0.5, -1. ,  0.5],
           [ 0.5,  0. ,  0.5, -1. ]])
    """
    n = as_nonnegative_int(n, name="n", minimum=3)
    i = np.arange(n)
    rows = np.concatenate([i, i, i])
    cols = np.concatenate([(i - 1) % n, (i + 1) % n, i])
    vals = np.concatenate([np.full(n, 0.5), np.full(n, 0.5), np.full(n, -1.0)])
    L = sp.csr_matrix((vals, (rows, cols)), shape=(n, n))
    if not closed:
        keep = np.ones(n)
        keep[[0, -1]] = 0.0
        L = (sp.diags(keep) @ L).tocsr()
    return L


def laplacian_flow(P, *, step: float = 0.5, iterations: int = 10, closed: bool = True,
                   return_history: bool = False):
    r"""Explicit Laplacian smoothing of a polyline, :math:`\tilde p = p + \lambda L p` (§10.3.1).

    Parameters
    ----------
    P : (n, d) array_like
    step : float
        :math:`\lambda`; the flow is stable for :math:`0 < \lambda \le 1` (the
        eigenvalues of L lie in [-2, 0]); larger values raise ValueError.
    iterations : int
    closed : bool
        Closed curves shrink toward their centroid; open curves keep their end points.
    return_history : bool
        Also return every iterate, shape (iterations + 1, n, d).

    Examples
    --------
    >>> import numpy as np
    >>> t = np.linspace(0, 2 * np.pi, 50, endpoint=False)
    >>> Q = laplacian_flow(np.c_[np.cos(t), np.sin(t)], step=0.5, iterations=10)
    >>> bool(np.linalg.norm(Q, axis=1).max() < 1.0)   # the circle shrinks
    True
    """
    P = _poly(P, closed)
    step = as_positive(step, name="step")
    if step > 1.0:
        raise ValueError(f"step: got {step}; expected 0 < step <= 1 (the explicit flow is unstable beyond 1)")
    iterations = as_nonnegative_int(iterations, name="iterations", maximum=100_000)
    L = curve_laplacian(len(P), closed=closed)
    X = P.copy()
    hist = [X]
    for _ in range(iterations):
        X = X + step * (L @ X)
        if return_history:
            hist.append(X)
    return (X, np.stack(hist)) if return_history else X


def curve_shortening_flow(P, *, step: float, iterations: int = 1, closed: bool = True,
                          return_history: bool = False):
    r"""Explicit curve-shortening flow :math:`p_i \leftarrow p_i + h\,(\kappa N)_i` (§6.1.5, §10.3).

    The smooth flow :math:`\partial p/\partial t = \kappa N = p_{ss}` moves every point
    towards its centre of curvature and decreases the length fastest; the discrete
    velocity is :func:`curvature_normals`, recomputed at every iteration (it depends on
    the current edge lengths).  Unlike :func:`laplacian_flow` (uniform weights, a step
    in units of the neighbour spacing) the step ``h`` is a *time* (units of length²): a
    circle of radius :math:`r_0` shrinks as :math:`r(t) = \sqrt{r_0^2 - 2t}`.

    Parameters
    ----------
    P : (n, d) array_like
    step : float
        Time step :math:`h > 0`.  Explicit Euler: stable only for
        :math:`h \lesssim \ell_{\min}^2 / 2` (shortest edge); not enforced, because the edge
        lengths change along the flow.
    iterations : int
    closed : bool
        Open polylines keep their two end points.
    return_history : bool
        Also return every iterate, shape (iterations + 1, n, d).

    Returns
    -------
    Q : (n, d) ndarray (and the history when asked)

    Examples
    --------
    >>> t = np.linspace(0, 2 * np.pi, 200, endpoint=False)
    >>> Q = curve_shortening_flow(np.c_[np.cos(t), np.sin(t)], step=1e-4, iterations=1000)
    >>> round(float(np.linalg.norm(Q, axis=1).mean()), 3)      # sqrt(1 - 2 * 0.1)
    0.894
    """
    P = _poly(P, closed)
    step = as_positive(step, name="step")
    iterations = as_nonnegative_int(iterations, name="iterations", maximum=1_000_000)
    X = P.copy()
    hist = [X]
    for _ in range(iterations):
        X = X + step * curvature_normals(X, closed=closed)
        if return_history:
            hist.append(X)
    return (X, np.stack(hist)) if return_history else X
