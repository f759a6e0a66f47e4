r"""Vector graphics on surfaces (course notes §16): segments, circles, triangles, Bézier curves.

A *vector primitive* is a set of control points, a few parameters and the
maths that turns them into a curve (§16.1).  In the plane the maths is affine:
a segment is :math:`p + \alpha(q - p)`, a circle :math:`|x - c| = r`, a Bézier
curve a sequence of affine combinations (de Casteljau).  On a surface mesh the
same primitives are redefined with the *geodesic* metric (§16.1.1): straight
lines become shortest geodesics, circles become isolines of a geodesic
distance field, and Bézier curves are obtained by a subdivision scheme that
only ever needs geodesic *midpoints* (§16.3).

================================  ===============================================
§16.1   planar primitives         :func:`planar_segment`, :func:`planar_circle`,
                                  :func:`circumcircle`
§16.1.2 mesh coordinates          :func:`to_mesh_coordinates`,
                                  :func:`from_mesh_coordinates`,
                                  :func:`mesh_points_to_positions`, :func:`locate_points`
§16.2.1 geodesic segment          :func:`geodesic_segment` (Dijkstra on a Steiner graph,
                                  straightened by strip unfolding, the funnel
                                  algorithm and vertex flips)
§16.2.2 geodesic circle           :func:`distance_isolines`, :func:`geodesic_circle`,
                                  :func:`circle_through_points`
§16.2.3 triangle (polygon)        :func:`geodesic_polygon`, :func:`geodesic_triangle`
                                  (area by winding numbers, angles, Gauss–Bonnet)
§16.2.4 isosceles / equilateral   :func:`apex_point`, :func:`isosceles_triangle`,
§16.2.5                           :func:`equilateral_triangle`
§16.2.6 rectangle                 :func:`rectangle_attempt`
§16.3   Bézier curves             :func:`geodesic_bezier` (recursive geodesic de Casteljau)
================================  ===============================================

All functions accept vertex indices or :class:`~geomlab.meshpoint.MeshPoint`
objects wherever they take points.  :class:`SurfaceCanvas` keeps the heavy
objects (topology, Steiner graph, heat-method factorisation) so that many
primitives on one mesh cost one set-up; the module-level functions build a
canvas per call.

One module per family of primitives:

==================  ==============================================================
``planar``          §16.1 the planar references
``mesh_points``     §16.1.2 mesh coordinates, :class:`MeshCurve`
``base``            the canvas' mesh data: topology, Steiner graph, distance solvers
``segments``        §16.2.1 geodesic segments (strip straightening from
                    :mod:`geomlab.geodesics.strip`)
``circles``         §16.2.2 isolines, circles, where distance fields agree
``polygons``        §16.2.3 polygons and triangles: winding numbers, angles
``constructions``   §16.2.4–6 apex, isosceles/equilateral triangles, rectangle
``bezier``          §16.3 geodesic de Casteljau subdivision
``canvas``          :class:`SurfaceCanvas`, every primitive as a method
==================  ==============================================================

References
----------
.. [1] C. Mancinelli, G. Nazzaro, F. Pellacini, E. Puppo, "b/Surf: Interactive
   Bézier Splines on Surface Meshes", IEEE TVCG 29(7), 2023.
.. [2] D. Morera, L. Velho, P. C. Carvalho, "Subdivision curves on triangular
   meshes" / "Modeling on triangulations with geodesic curves", The Visual
   Computer 24, 2008 (geodesic de Casteljau subdivision).
.. [3] D. T. Lee, F. P. Preparata, "Euclidean shortest paths in the presence of
   rectilinear barriers", Networks 14, 1984 (the funnel algorithm).
.. [4] N. Sharp, K. Crane, "You Can Find Geodesic Paths in Triangle Meshes by
   Just Flipping Edges", ACM Trans. Graph. 39(6), 2020 (straightening at vertices).
.. [5] M. do Carmo, *Differential Geometry of Curves and Surfaces*, §4-5
   (Gauss–Bonnet for geodesic triangles).
"""
from .base import DISTANCE_METHODS
from .bezier import GeodesicBezier, geodesic_bezier
from .canvas import SurfaceCanvas
from .circles import GeodesicCircle, circle_through_points, distance_isolines, geodesic_circle
from .constructions import apex_point, equilateral_triangle, isosceles_triangle, rectangle_attempt
from .mesh_points import (MeshCurve, from_mesh_coordinates, locate_points, mesh_points_to_positions,
                          to_mesh_coordinates)
from .planar import circumcircle, planar_circle, planar_segment
from .polygons import GeodesicPolygon, geodesic_polygon, geodesic_triangle
from .segments import geodesic_segment

__all__ = [
    "planar_segment", "planar_circle", "circumcircle",
    "to_mesh_coordinates", "from_mesh_coordinates", "mesh_points_to_positions", "locate_points",
    "MeshCurve", "SurfaceCanvas", "DISTANCE_METHODS",
    "geodesic_segment", "distance_isolines", "GeodesicCircle", "geodesic_circle",
    "circle_through_points", "GeodesicPolygon", "geodesic_polygon", "geodesic_triangle",
    "apex_point", "isosceles_triangle", "equilateral_triangle", "rectangle_attempt",
    "GeodesicBezier", "geodesic_bezier",
]
