"""Chapter 16 widget: draw vector primitives on a surface by double-clicking control points (§16.2–16.3).

Pick a primitive in the dropdown, double-click control points on the mesh:
a geodesic segment (2 points), a geodesic circle (centre + radius slider),
the circle through three points, a geodesic triangle (3 points: sides,
angles, area and the Gauss–Bonnet check) or a cubic geodesic Bézier curve
(4 points, recursive geodesic de Casteljau).  Curves are polylines on the
surface, updated in place.  The topology, the Steiner graph and the heat
method's factorisation are built once; a click costs a few geodesic paths.
"""
from __future__ import annotations

import numpy as np

from .._validate import as_choice, as_nonnegative_int, as_positive, check_mesh
from ..meshpoint import MeshPoint  # noqa: F401 (the doctest and users pass MeshPoints)
from ..vector_graphics import SurfaceCanvas
from ._params import EventRefused, EventWidget, event, event_choice, event_number, event_pick

__all__ = ["VectorGraphicsWidget", "PRIMITIVES"]

#: Primitive name -> number of control points.
PRIMITIVES = {"segment": 2, "circle": 1, "circle through 3 points": 3, "triangle": 3, "bezier": 4}
_COLORS = ["#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"]
_MAX_CURVES = 6


class VectorGraphicsWidget(EventWidget):
    """Geodesic vector graphics on a mesh (§16).

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        A manifold, consistently oriented triangle mesh.
    primitive : str
        A key of :data:`PRIMITIVES`.
    radius : float
        Radius of the geodesic circle.
    points : sequence of int or MeshPoint
        Initial control points.
    depth : int
        Subdivision depth of the Bézier curve.
    distance : {"heat", "exact", "graph"}
        Distance field of the circles (see :class:`~geomlab.vector_graphics.SurfaceCanvas`);
        ``"exact"`` runs the compiled window propagation when numba is installed.
    width, height : int
        Viewer size.

    Attributes
    ----------
    canvas : geomlab.vector_graphics.SurfaceCanvas
    points : list of MeshPoint
        Current control points.
    curves : list of (k, 3) ndarray
        The drawn polylines (sides, circle components, Bézier polyline, control polygon).
    result : object or None
        The last primitive (MeshCurve, GeodesicCircle, GeodesicPolygon or GeodesicBezier).
    message : str
        Summary shown under the viewer (lengths, angles, area, Gauss–Bonnet).
    refusal : str
        Why the last event was ignored ("" if it was accepted).
    view : geomlab.viz.MeshView
    widget : ipywidgets.VBox

    Notes
    -----
    Events: :meth:`handle_pick` (a double-click; what the viewer calls),
    :meth:`set_primitive`, :meth:`set_radius`, :meth:`clear`.  A pick beyond
    the primitive's number of control points starts a new primitive.  Bad
    events -- picks of unknown faces or vertices, NaN barycentric coordinates,
    unknown primitives, a radius outside the slider's range or not a number --
    are refused: nothing changes and :attr:`refusal` says why.  Degenerate
    input (coincident points) is kept and explained in :attr:`message`.

    Examples
    --------
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(2)
    >>> w = VectorGraphicsWidget(V, F, primitive="segment")
    >>> w.handle_pick(MeshPoint(0, (0.2, 0.3, 0.5))); w.handle_pick(MeshPoint(100, (0.3, 0.3, 0.4)))
    >>> len(w.curves), len(w.points)
    (1, 2)
    """

    def __init__(self, V, F, *, primitive: str = "triangle", radius: float = 0.5, points=(),
                 depth: int = 3, width: int = 600, height: int = 420, distance: str = "heat"):
        import ipywidgets as W

        from ..viz import MeshView

        V, F = check_mesh(V, F)
        as_choice(primitive, tuple(PRIMITIVES), name="primitive")
        self.canvas = SurfaceCanvas(V, F, distance=distance)
        self.canvas.distance(0)                       # factorise / set up the distance method now, not on a click
        self.V, self.F = V, F
        self.depth = as_nonnegative_int(depth, name="depth", maximum=6)
        self.radius = as_positive(radius, name="radius")
        self.primitive = primitive
        self.points: list = []
        self.curves: list = []
        self.result = None
        self.message = ""
        self._diag = float(np.linalg.norm(V.max(0) - V.min(0))) or 1.0
        self.view = MeshView(V, F, colors=np.full((len(V), 3), 0.85), width=width, height=height,
                             pickable=True)
        self.view.add_points("control", np.zeros((0, 3)), color="black", size=0.025)
        for k in range(_MAX_CURVES):
            self.view.add_polyline(f"curve{k}", np.zeros((0, 3)), color=_COLORS[k % len(_COLORS)])
        self.view.add_polyline("polygon", np.zeros((0, 3)), color="#7f7f7f")
        self.view.on_pick(self.handle_pick)
        self.primitive_dropdown = W.Dropdown(options=list(PRIMITIVES), value=primitive, description="primitive")
        hi = 0.5 * self._diag
        self.radius_slider = W.FloatSlider(value=min(self.radius, hi), min=0.01 * self._diag, max=hi,
                                           step=0.005 * self._diag, description="radius", readout_format=".3f")
        self.clear_button = W.Button(description="clear")
        self.label = W.HTML()
        self.primitive_dropdown.observe(lambda ch: self.set_primitive(ch["new"]), names="value")
        self.radius_slider.observe(lambda ch: self.set_radius(ch["new"]), names="value")
        self.clear_button.on_click(lambda _: self.clear())
        self.widget = W.VBox([W.HBox([self.primitive_dropdown, self.radius_slider, self.clear_button]),
                              self.view.widget, self.label, self._make_refusal_line()])
        for p in points:
            self.handle_pick(p)
        self._update()
        self._events_ready()

    def _ipython_display_(self):
        from IPython.display import display
        display(self.widget)

    # ---- events ---------------------------------------------------------------
    @event
    def handle_pick(self, pick) -> None:
        """Add a control point: a :class:`~geomlab.viz.Pick`, a MeshPoint or a vertex index.

        Invalid picks (None, off the mesh, out of range, NaN coordinates) are refused.
        """
        if hasattr(pick, "face") or hasattr(pick, "bary") or not isinstance(pick, (int, np.integer)) \
                or isinstance(pick, (bool, np.bool_)):
            pick = event_pick(pick, self.F.shape[0])
        try:
            p = self.canvas.as_point(pick, name="pick")
        except ValueError as exc:
            raise EventRefused(str(exc)) from None
        if len(self.points) >= PRIMITIVES[self.primitive]:
            self.points = []
        self.points.append(p)
        self._update()

    @event
    def set_primitive(self, name: str) -> None:
        """Switch the primitive (a key of :data:`PRIMITIVES`); keeps the control points that it can use."""
        name = event_choice(name, PRIMITIVES, name="primitive")
        self.primitive = name
        if self.primitive_dropdown.value != name:
            self.primitive_dropdown.value = name
        self.points = self.points[:PRIMITIVES[name]]
        self._update()

    @event
    def set_radius(self, r: float) -> None:
        """Radius of the geodesic circle, in the slider's range (other values are refused)."""
        self.radius = event_number(r, name="radius", lo=self.radius_slider.min, hi=self.radius_slider.max)
        if self.primitive == "circle":
            self._update()

    @event
    def clear(self) -> None:
        """Remove all control points and curves."""
        self.points = []
        self._update()

    # ---- drawing --------------------------------------------------------------
    def _lift(self, curve_points, positions):
        """Positions moved slightly off the surface along the face normals (no z-fighting)."""
        if len(positions) == 0:
            return positions
        faces = np.array([p.face for p in curve_points])
        return positions + 0.003 * self._diag * self.canvas.face_normals[faces]

    def _compute(self):
        cv, P, name = self.canvas, self.points, self.primitive
        need = PRIMITIVES[name]
        if len(P) < need:
            return None, [], f"{name}: double-click {need - len(P)} more point(s) on the mesh"
        if name == "segment":
            s = cv.segment(*P)
            return s, [s], f"geodesic segment: length {s.length:.4f} ({len(s.points)} mesh points)"
        if name == "circle":
            c = cv.circle(P[0], self.radius)
            return c, list(c.curves), (f"geodesic circle r = {self.radius:.3f}: length {c.length:.4f} "
                                       f"({len(c.curves)} component(s)); planar 2πr = {2 * np.pi * self.radius:.4f}")
        if name == "circle through 3 points":
            c = cv.circle_through(*P)
            return c, list(c.curves), f"circle through 3 points: radius {c.radius:.4f}, length {c.length:.4f}"
        if name == "triangle":
            T = cv.polygon(P)
            deg = np.degrees(T.angles)
            return T, list(T.sides), (f"triangle: sides {np.round(T.side_lengths, 4).tolist()}, angles "
                                      f"{np.round(deg, 2).tolist()}° (sum {deg.sum():.2f}°), area {T.area:.4f}; "
                                      f"excess {T.angle_excess:.4f} vs ∫K dA = {T.enclosed_curvature:.4f}")
        B = cv.bezier(P, depth=self.depth)
        return B, [B.curve], f"geodesic Bézier: length {B.length:.4f}, {B.n_segments} geodesic segments computed"

    def _update(self) -> None:
        try:
            self.result, curves, self.message = self._compute()
        except ValueError as exc:                       # coincident points etc.: keep the points, say why
            self.result, curves, self.message = None, [], f"cannot build the {self.primitive}: {exc}"
        self.curves = [np.vstack([c.positions, c.positions[:1]]) if c.closed else c.positions.copy()
                       for c in curves[:_MAX_CURVES]]
        for k in range(_MAX_CURVES):
            if k < len(curves):
                c = curves[k]
                pts = c.points + c.points[:1] if c.closed else c.points
                self.view.update_polyline(f"curve{k}", self._lift(pts, self.curves[k]))
            else:
                self.view.update_polyline(f"curve{k}", np.zeros((0, 3)))
        X = np.array([self.canvas.position(p) for p in self.points]).reshape(-1, 3)
        self.view.update_points("control", self._lift(self.points, X))
        poly = X if self.primitive == "bezier" and len(self.points) >= 2 else np.zeros((0, 3))
        self.view.update_polyline("polygon", self._lift(self.points[:len(poly)], poly))
        self.label.value = self.message
