r"""Bézier curves on surfaces (course notes §16.3): recursive geodesic de Casteljau subdivision.

On a surface there is no affine combination :math:`(1-t)a + tb`; the one
"affine" operation left is the point at a fraction of a shortest geodesic.
With geodesic midpoints, de Casteljau's construction becomes a subdivision
scheme (Morera, Velho & Carvalho 2008; Mancinelli et al., b/Surf, 2023).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._validate import as_nonnegative_int, as_positive
from ..meshpoint import MeshPoint  # noqa: F401 - the examples use it
from .base import CanvasBase
from .mesh_points import MeshCurve, concat_curves
from .segments import segment

__all__ = ["GeodesicBezier", "geodesic_bezier", "bezier"]


@dataclass
class GeodesicBezier:
    """A geodesic Bézier curve: control points, leaf control polygons, curve points, polyline."""

    control_points: list
    polygons: list
    points: list
    positions: np.ndarray
    curve: MeshCurve
    n_segments: int

    @property
    def length(self) -> float:
        """Length of the final polyline on the surface."""
        return self.curve.length


def bezier(cv: CanvasBase, control_points, *, depth: int = 4, tol: float = 1e-3) -> GeodesicBezier:
    """Geodesic Bézier curve by recursive de Casteljau subdivision on a canvas (§16.3).

    Parameters
    ----------
    cv : CanvasBase
        The mesh (a :class:`~geomlab.vector_graphics.SurfaceCanvas`).
    control_points, depth, tol
        As in :func:`geodesic_bezier`.

    Returns
    -------
    GeodesicBezier

    Raises
    ------
    ValueError
        Fewer than two control points, bad points, ``depth`` outside ``[0, 12]``, negative ``tol``.
    """
    P = [cv.as_point(p, name=f"control_points[{i}]") for i, p in enumerate(control_points)]
    if len(P) < 2:
        raise ValueError(f"control_points: got {len(P)}; expected at least 2 (degree >= 1)")
    depth = as_nonnegative_int(depth, name="depth", maximum=12)
    tol = as_positive(tol, name="tol", allow_zero=True)
    leaves = []
    stats = {"segments": 0}

    def seg(a, b):
        stats["segments"] += 1
        return segment(cv, a, b)

    def recurse(ctrl, level):
        chain = [seg(ctrl[i], ctrl[i + 1]) for i in range(len(ctrl) - 1)]
        chord = seg(ctrl[0], ctrl[-1]).length if len(ctrl) > 2 else chain[0].length
        L = sum(c.length for c in chain)
        if level >= depth or L <= (1 + tol) * chord + 1e-15:
            leaves.append((ctrl, chain))
            return
        levels = [ctrl]
        paths = chain
        for _ in range(len(ctrl) - 1):
            mids = [c.point_at(0.5, cv.V, cv.F) for c in paths]
            levels.append(mids)
            paths = [seg(mids[i], mids[i + 1]) for i in range(len(mids) - 1)]
        left = [lv[0] for lv in levels]
        right = [lv[-1] for lv in levels[::-1]]
        recurse(left, level + 1)
        recurse(right, level + 1)

    recurse(P, 0)
    junctions = [lf[0][0] for lf in leaves] + [leaves[-1][0][-1]]
    curve = concat_curves([c for _, chain in leaves for c in chain])
    return GeodesicBezier(P, [lf[0] for lf in leaves], junctions,
                          np.array([cv.position(j) for j in junctions]), curve, stats["segments"])


def geodesic_bezier(V, F, control_points, *, depth: int = 4, tol: float = 1e-3) -> GeodesicBezier:
    r"""Bézier curve on a surface by recursive geodesic de Casteljau subdivision (§16.3).

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
    control_points : sequence of int or MeshPoint
        ``n + 1`` control points (degree ``n``).
    depth : int, keyword-only
        Maximal recursion depth (at most :math:`2^{\text{depth}}` pieces).
    tol : float, keyword-only
        "Straight enough": stop when the control chain is at most
        ``(1 + tol)`` times the geodesic distance of its end points.

    Returns
    -------
    GeodesicBezier
        ``points``: curve points at the junctions of the leaf polygons (for a
        full-depth subdivision, the curve at :math:`t = k/2^{\text{depth}}`),
        ``positions`` their 3D positions, ``polygons`` the leaf control
        polygons, ``curve`` the surface polyline through the leaf control
        chains, ``n_segments`` the number of geodesic segments computed.

    Notes
    -----
    On a manifold there is no affine combination :math:`(1-t)a + tb`, so the
    Bernstein form :math:`\sum_i B_i^n(t)\,p_i` and the de Casteljau recursion
    cannot be translated literally (a 3D point computed that way is off the
    surface, and projecting it back depends on the embedding, not on the
    surface).  The only "affine" operation that survives is the geodesic
    point at fraction :math:`t` of a shortest geodesic.  Using it with
    :math:`t = \tfrac12` in de Casteljau's construction,

    .. math:: b_i^r = \operatorname{mid}(b_i^{r-1}, b_{i+1}^{r-1}),\qquad r = 1..n,

    splits the control polygon into the left polygon
    :math:`(b_0^0, b_0^1, \dots, b_0^n)` and the right polygon
    :math:`(b_0^n, b_1^{n-1}, \dots, b_n^0)`; recursing on both halves defines
    a subdivision scheme that converges to a :math:`C^1` curve [Morera et al.]
    (in the plane: exactly the Bézier curve, with :math:`b_0^n = s(1/2)`).  A
    cubic step computes :math:`3 + 2 + 1 = 6` geodesics (three of them
    are halved to give the new points) plus the straightness test.

    References
    ----------
    D. Morera, L. Velho, P. Carvalho, "Modeling on triangulations with geodesic
    curves", The Visual Computer 24 (2008); C. Mancinelli et al., "b/Surf:
    Interactive Bézier Splines on Surface Meshes", IEEE TVCG (2023).

    Examples
    --------
    >>> V = np.array([[0., 0, 0], [3, 0, 0], [3, 3, 0], [0, 3, 0]]); F = np.array([[0, 1, 2], [0, 2, 3]])
    >>> ctrl = [MeshPoint(0, (0.8, 0.1, 0.1)), MeshPoint(0, (0.1, 0.8, 0.1)), MeshPoint(1, (0.1, 0.1, 0.8))]
    >>> B = geodesic_bezier(V, F, ctrl, depth=2, tol=0)
    >>> from geomlab.splines import bezier as planar_bezier
    >>> P = np.array([[0.6, 0.3, 0], [2.7, 0.3, 0], [0.3, 2.7, 0]])
    >>> bool(np.allclose(B.positions, planar_bezier(P, np.linspace(0, 1, 5)), atol=1e-10))
    True
    """
    return bezier(CanvasBase(V, F), control_points, depth=depth, tol=tol)
