r"""The vector-graphics canvas (§16): one mesh, every primitive.

:class:`SurfaceCanvas` keeps the heavy objects of :class:`~.base.CanvasBase`
(topology, Steiner graph, heat-method factorisation) so that many primitives
on one mesh cost one set-up; each primitive is computed by its family's
module (:mod:`.segments`, :mod:`.circles`, :mod:`.polygons`, :mod:`.bezier`).
"""
from __future__ import annotations

from ..meshpoint import MeshPoint
from .base import CanvasBase
from .bezier import GeodesicBezier, bezier
from .circles import GeodesicCircle, circle, circle_through
from .mesh_points import MeshCurve
from .polygons import GeodesicPolygon, polygon
from .segments import midpoint, segment

__all__ = ["SurfaceCanvas"]


class SurfaceCanvas(CanvasBase):
    r"""Vector graphics on one surface mesh: builds topology, graph and solvers once (§16).

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        A consistently oriented triangle mesh (boundary allowed).  Walking
        across edges needs a manifold, so a non-manifold mesh (pinched
        vertices, edges with three or more faces) is replaced by
        :func:`geomlab.mesh.make_manifold` ``(V, F)``: the same faces in the
        same order, so every MeshPoint and curve refers to the input faces;
        vertex indices given by the user are input vertices (a pinched vertex
        stands for the fan that keeps its index), per-vertex results
        (:meth:`distance`, ``GeodesicCircle.distance``,
        ``GeodesicPolygon.interior_vertices``) are mapped back to the input
        vertices (a distance is the minimum over the copies).  Curves do not
        cross a cut non-manifold edge.
    steiner_points : int, keyword-only
        Steiner points per edge of the graph used for the initial shortest
        path of :meth:`segment` (before straightening).
    distance : {"heat", "exact", "graph"}, keyword-only
        Default method for distance fields (circles): the heat method
        (prefactored, fast), exact polyhedral distance (MMP windows, the
        numba-compiled propagation when numba is installed, see
        :class:`~geomlab.geodesics.exact.ExactGeodesics`) or Dijkstra on the
        Steiner graph.

    Attributes
    ----------
    V, F : the mesh the canvas works on: the validated input, or its
        manifold version (``n2 >= n`` vertices, see ``parent``).
    parent : (n2,) ndarray of int64 or None
        Input vertex of every vertex of ``V`` when the mesh was made
        manifold, else None.
    topology : geomlab.geodesics.polyhedral.MeshTopology
    strips : geomlab.geodesics.strip.StripGeodesics
        Unfolding, funnel and straightening, used by :meth:`segment`.
    total_angle : (n,) ndarray of float
        :math:`\Theta_v`, the sum of the corner angles at every vertex.
    angle_defect : (n,) ndarray of float
        :math:`2\pi - \Theta_v` (:math:`\pi - \Theta_v` at the boundary), the
        discrete Gaussian curvature :math:`\int K\,dA` of the vertex.
    face_normals : (m, 3) ndarray of float
    mean_edge_length : float
        See :class:`~.base.CanvasBase` for the rest.

    Raises
    ------
    ValueError
        Invalid mesh, unknown ``distance`` method.

    Examples
    --------
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(2)
    >>> canvas = SurfaceCanvas(V, F)
    >>> seg = canvas.segment(0, 5)
    >>> bool(abs(seg.length - canvas.segment(5, 0).length) < 1e-9)
    True
    """

    def segment(self, p, q, *, max_flips: int | None = None) -> MeshCurve:
        """Shortest geodesic from ``p`` to ``q`` as a polyline of mesh points (§16.2.1); see :func:`.segments.segment`."""
        return segment(self, p, q, max_flips=max_flips)

    def midpoint(self, p, q) -> MeshPoint:
        """Geodesic midpoint of ``p`` and ``q``: the point at half the length of :meth:`segment`."""
        return midpoint(self, p, q)

    def circle(self, center, radius, *, method: str | None = None) -> GeodesicCircle:
        """Geodesic circle :math:`\\{x : d_c(x) = r\\}` (§16.2.2); see :func:`geodesic_circle`."""
        return circle(self, center, radius, method=method)

    def circle_through(self, p1, p2, p3, *, method: str | None = None, refine: int = 3) -> GeodesicCircle:
        """Geodesic circle through three points (§16.2.2); see :func:`circle_through_points`."""
        return circle_through(self, p1, p2, p3, method=method, refine=refine)

    def polygon(self, points) -> GeodesicPolygon:
        """Closed geodesic polygon through ``points`` (§16.2.3); see :func:`geodesic_polygon`."""
        return polygon(self, points)

    def bezier(self, control_points, *, depth: int = 4, tol: float = 1e-3) -> GeodesicBezier:
        """Geodesic Bézier curve by recursive de Casteljau subdivision (§16.3); see :func:`geodesic_bezier`."""
        return bezier(self, control_points, depth=depth, tol=tol)
