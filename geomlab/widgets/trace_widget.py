"""Chapter 14/15 widget: trace a straightest geodesic from a double-clicked point (§14.4, §15.1)."""
from __future__ import annotations

import numpy as np

from .._validate import check_mesh
from ..ddg import face_normals
from ..geodesics.polyhedral import vertex_classes
from ..geodesics.tracing import Tracer
from ..meshpoint import MeshPoint
from ._params import MAX_ANGLE, EventWidget, event, event_number, event_pick

__all__ = ["TraceWidget"]

_CLASS_COLORS = {1: (0.95, 0.55, 0.45), 0: (0.85, 0.85, 0.85), -1: (0.45, 0.6, 0.95), 2: (0.6, 0.6, 0.6)}


class TraceWidget(EventWidget):
    """Double-click a start point, then turn the direction and length sliders (§15.1).

    The mesh is coloured by vertex class (red elliptic, grey Euclidean, blue
    hyperbolic); the traced straightest geodesic is a black polyline updated in
    place, its start a red point and its initial direction a blue arrow.

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        A manifold mesh.
    start : int or MeshPoint
        Initial start point (default: the centre of face 0).
    theta : float
        Initial direction angle (radians, in the start face's frame; see
        :func:`geomlab.geodesics.trace`).
    length : float, optional
        Initial length (default: half the bounding-box diagonal).
    width, height : int
        Viewer size.

    Attributes
    ----------
    start : MeshPoint or int
    theta : float
        In ``[0, 2 pi)``.
    length : float
        In ``[0, max_length]``.
    max_length : float
        Slider maximum (twice the bounding-box diagonal).
    path : TracedPath
        The current geodesic.
    refusal : str
        Why the last event was ignored ("" if it was accepted): a pick of an unknown
        face or with NaN barycentric coordinates, a non-finite or absurd angle
        (``|θ| > 1e6``), a length outside ``[0, max_length]``, a non-number.  A refused
        event traces nothing.
    view : geomlab.viz.MeshView
    widget : ipywidgets.VBox

    Examples
    --------
    >>> from geomlab.meshgen import icosphere
    >>> w = TraceWidget(*icosphere(3))
    >>> w.set_length(1.0); round(w.path.length, 9)
    1.0
    """

    def __init__(self, V, F, *, start=None, theta: float = 0.0, length: float | None = None,
                 width: int = 560, height: int = 400):
        import ipywidgets as W

        from ..viz import MeshView

        V, F = check_mesh(V, F)
        self.V, self.F = V, F
        self.tracer = Tracer(V, F)                     # topology + angles once
        diag = float(np.linalg.norm(V.max(0) - V.min(0)))
        self.max_length = 2.0 * diag
        self.start = MeshPoint(0, (1 / 3, 1 / 3, 1 / 3)) if start is None else start
        if isinstance(self.start, MeshPoint):
            self.start = event_pick(self.start, F.shape[0], name="start")
        self.theta = event_number(theta, name="theta", lo=-MAX_ANGLE, hi=MAX_ANGLE) % (2 * np.pi)
        self.length = float(np.clip(0.5 * diag if length is None else length, 0.0, self.max_length))
        self._lift = 2e-3 * diag
        self._fn = face_normals(V, F)
        cls = vertex_classes(V, F, tol=1e-6)
        colors = np.array([_CLASS_COLORS[int(c)] for c in cls])
        self.view = MeshView(V, F, colors=colors, pickable=True, legend=False, width=width, height=height)
        self.view.on_pick(self.handle_pick)
        self.path = self.tracer.trace(self.start, self.theta, self.length)
        P = self._lifted()
        self.view.add_polyline("geodesic", P, color="black")
        self.view.add_points("start", P[:1], color="red", size=0.03 * diag)
        self.view.add_vectors("direction", P[:1], self._direction_vector(), color="blue")
        self._theta_slider = W.FloatSlider(value=self.theta, min=0.0, max=2 * np.pi, step=0.01,
                                           description="direction", continuous_update=True)
        self._length_slider = W.FloatSlider(value=self.length, min=0.0, max=self.max_length,
                                            step=self.max_length / 400, description="length")
        self._syncing = False
        self._theta_slider.observe(lambda ch: None if self._syncing else self.set_direction(ch["new"]),
                                   names="value")
        self._length_slider.observe(lambda ch: None if self._syncing else self.set_length(ch["new"]),
                                    names="value")
        self._info = W.HTML()
        self._update_info()
        help_ = W.HTML("<i>Double-click the mesh to move the start point.</i>")
        self.widget = W.VBox([self.view.widget, W.HBox([self._theta_slider, self._length_slider]),
                              self._info, help_, self._make_refusal_line()])
        self._events_ready()

    def _ipython_display_(self):
        from IPython.display import display
        display(self.widget)

    # ------------------------------------------------------------- events
    @event
    def handle_pick(self, pick) -> None:
        """Move the start to a picked point (a :class:`geomlab.viz.Pick` or a MeshPoint); bad picks are refused."""
        self.start = event_pick(pick, self.F.shape[0])
        self._retrace()

    @event
    def set_direction(self, theta) -> None:
        """Set the direction angle (radians, wrapped to ``[0, 2 pi)``; non-finite or ``|θ| > 1e6`` refused)."""
        theta = event_number(theta, name="theta", lo=-MAX_ANGLE, hi=MAX_ANGLE)
        self.theta = theta % (2 * np.pi)
        self._sync(self._theta_slider, self.theta)
        self._retrace()

    @event
    def set_length(self, L) -> None:
        """Set the length, in ``[0, max_length]`` (other values are refused)."""
        self.length = event_number(L, name="length", lo=0.0, hi=self.max_length)
        self._sync(self._length_slider, self.length)
        self._retrace()

    # ------------------------------------------------------------- internals
    def _sync(self, slider, value):
        if abs(slider.value - value) > 1e-12:
            self._syncing = True                      # the observer must not re-enter the setter
            try:
                slider.value = value
            finally:
                self._syncing = False

    def _lifted(self):
        faces = np.array([mp.face for mp in self.path.points])
        P = self.path.positions + self._lift * self._fn[faces]
        return P if len(P) > 1 else np.vstack([P, P])

    def _direction_vector(self):
        P = self.path.positions
        scale = 0.15 * self.max_length / 2
        if len(P) < 2 or np.linalg.norm(P[1] - P[0]) == 0:
            T = self.tracer.trace(self.start, self.theta, 1e-3 * self.max_length).positions
            P = T if len(T) > 1 else P
        d = P[1] - P[0] if len(P) > 1 else np.zeros(3)
        nd = np.linalg.norm(d)
        return (d / nd * scale if nd > 0 else d)[None, :]

    def _retrace(self):
        self.path = self.tracer.trace(self.start, self.theta, self.length)
        P = self._lifted()
        self.view.update_polyline("geodesic", P)
        self.view.update_points("start", P[:1])
        self.view.update_vectors("direction", P[:1], self._direction_vector())
        self._update_info()

    def _update_info(self):
        p = self.path
        self._info.value = (f"length {p.length:.4f} &nbsp; points {len(p.points)} &nbsp; "
                            f"vertices passed {len(p.vertices)} &nbsp; stop: <b>{p.stop}</b>")
