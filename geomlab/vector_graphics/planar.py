r"""Planar vector primitives (course notes §16.1): segment, circle, circle through three points.

A *vector primitive* is a set of control points, a few parameters and the
maths that turns them into a curve.  In the plane the maths is affine: a
segment is :math:`p + \alpha(q - p)`, a circle :math:`|x - c| = r`.  These are
the references the surface primitives of the other modules generalise.
"""
from __future__ import annotations

import numpy as np

from .._validate import as_nonnegative_int, as_params, as_points, as_positive

__all__ = ["planar_segment", "planar_circle", "circumcircle"]


def planar_segment(p, q, alpha):
    r"""Points of the straight segment from ``p`` to ``q`` (§16.1).

    Parameters
    ----------
    p, q : (d,) array_like of float
        Control points.
    alpha : float or (k,) array_like of float
        Parameters in :math:`[0, 1]`.

    Returns
    -------
    X : (k, d) ndarray of float
        :math:`p + \alpha (q - p)`.

    Raises
    ------
    ValueError
        Non-finite or mismatched points, ``alpha`` outside ``[0, 1]``.

    Notes
    -----
    .. math:: s(\alpha) = p + \alpha\,(q - p) = (1-\alpha)\,p + \alpha\,q,\qquad \alpha\in[0,1],

    an affine combination: :math:`s(0) = p`, :math:`s(1) = q`.  (The course
    notes write :math:`p + \alpha(p - q)`, which runs *away* from ``q``.)

    References
    ----------
    J. Foley, A. van Dam et al., *Computer Graphics: Principles and Practice*, §3.

    Examples
    --------
    >>> planar_segment([0, 0], [2, 4], [0, 0.5, 1]).tolist()
    [[0.0, 0.0], [1.0, 2.0], [2.0, 4.0]]
    """
    P = as_points(np.atleast_2d(p), name="p")
    Q = as_points(np.atleast_2d(q), name="q", dim=P.shape[1])
    a = np.atleast_1d(as_params(alpha, name="alpha", lo=0.0, hi=1.0))
    if a.ndim != 1:
        raise ValueError(f"alpha: expected a number or a 1-D array of parameters in [0, 1], got shape {a.shape}")
    return P[0] + a[:, None] * (Q[0] - P[0])


def planar_circle(center, radius, n: int = 64):
    r"""``n`` points of the planar circle :math:`|x - c| = r` (§16.1).

    Parameters
    ----------
    center : (2,) array_like of float
    radius : float
        Positive radius.
    n : int
        Number of samples (>= 3).

    Returns
    -------
    X : (n, 2) ndarray of float
        :math:`c + r(\cos\theta_i, \sin\theta_i)`, :math:`\theta_i = 2\pi i/n`.

    Notes
    -----
    Implicit form :math:`|x - c|^2 = r^2`; parametric form as returned.

    References
    ----------
    Foley, van Dam et al., *Computer Graphics: Principles and Practice*, §3.

    Examples
    --------
    >>> X = planar_circle([1, 0], 2.0, 4)
    >>> np.round(X, 12).tolist()
    [[3.0, 0.0], [1.0, 2.0], [-1.0, 0.0], [1.0, -2.0]]
    """
    c = as_points(np.atleast_2d(center), name="center", dim=2)[0]
    r = as_positive(radius, name="radius")
    n = as_nonnegative_int(n, name="n", minimum=3)
    th = 2 * np.pi * np.arange(n) / n
    return c + r * np.column_stack([np.cos(th), np.sin(th)])


def circumcircle(p1, p2, p3):
    r"""Centre and radius of the planar circle through three points (§16.2.2, planar case).

    Parameters
    ----------
    p1, p2, p3 : (2,) or (3,) array_like of float
        Three non-collinear points (3D points must be coplanar; the circle is
        taken in their plane).

    Returns
    -------
    center : (d,) ndarray of float
    radius : float

    Raises
    ------
    ValueError
        Collinear (or coincident) points.

    Notes
    -----
    With :math:`a = p_1 - p_3`, :math:`b = p_2 - p_3`,

    .. math:: c = p_3 + \frac{(|a|^2 b - |b|^2 a)\times(a\times b)}{2\,|a\times b|^2}.

    References
    ----------
    Wikipedia, "Circumscribed circle", Cartesian coordinates from cross products.

    Examples
    --------
    >>> c, r = circumcircle([1, 0], [0, 1], [-1, 0])
    >>> np.round(c, 12).tolist(), round(r, 12)
    ([0.0, 0.0], 1.0)
    """
    pts = [as_points(np.atleast_2d(x), name=nm) for nm, x in (("p1", p1), ("p2", p2), ("p3", p3))]
    if any(x.shape != pts[0].shape for x in pts) or pts[0].shape[0] != 1:
        raise ValueError(f"p1, p2, p3: expected three points of one dimension, got shapes "
                         f"{[x.shape[1:] if x.shape[0] == 1 else x.shape for x in pts]}")
    P = as_points(np.vstack(pts), name="p1, p2, p3")
    d = P.shape[1]
    if d not in (2, 3):
        raise ValueError(f"p1, p2, p3: expected 2D or 3D points, got dimension {d}")
    Q = np.column_stack([P, np.zeros(3)]) if d == 2 else P
    a, b = Q[0] - Q[2], Q[1] - Q[2]
    axb = np.cross(a, b)
    den = 2.0 * float(axb @ axb)
    scale = max(float(a @ a), float(b @ b), 1e-300)
    if den <= 1e-24 * scale ** 2:
        raise ValueError("p1, p2, p3: the points are collinear; expected three non-collinear points")
    c = Q[2] + np.cross(float(a @ a) * b - float(b @ b) * a, axb) / den
    return c[:d], float(np.linalg.norm(c - Q[0]))
