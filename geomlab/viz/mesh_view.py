"""A pythreejs viewer for triangle meshes with scalar fields, overlays and picking.

``MeshView(V, F, scalars=u)`` shows the mesh coloured by ``u`` with a colour
bar, lets the student orbit/zoom with the mouse, and -- with
``pickable=True`` -- reports double-clicks on the surface as :class:`Pick`
objects (face, barycentric coordinates, position, nearest vertex).
Everything is updated *in place*: new arrays are assigned to the existing
``BufferAttribute`` objects, the scene graph is not rebuilt, so animations
driven by sliders stay smooth.

Implementation notes
--------------------
The triangle geometry is stored *un-indexed*: corner ``3 f + k`` is vertex
``F[f, k]``.  This gives flat shading for free (per-corner face normals) and
keeps three.js' ``faceIndex`` of a ray hit equal to the row of ``F``.
"""
from __future__ import annotations

import weakref
from dataclasses import dataclass
from typing import Callable

import numpy as np

from .. import _triangle_geometry as triangle_geometry
from .._validate import as_choice, as_field, as_nonnegative_int, as_points, as_positive, check_mesh
from ..meshpoint import MeshPoint
from . import snapshot as _snapshot
from .colors import check_cmap, colormap_colors, legend_html, value_range

__all__ = ["MeshView", "Pick", "barycentric_in_triangle", "vertex_normals", "face_normals"]

_DEFAULT_RGB = np.array([0.72, 0.78, 0.86])   # light steel blue for an uncoloured mesh


# --------------------------------------------------------------------------- geometry helpers
def face_normals(V, F) -> np.ndarray:
    """Unit face normals, shape (m, 3); a degenerate face gets the zero vector.

    :func:`geomlab.ddg.face_normals` without its input checks (the view's mesh is checked once).
    """
    return triangle_geometry.face_normals(V, F)


def vertex_normals(V, F) -> np.ndarray:
    """Area-weighted unit vertex normals, shape (n, 3) (zero for isolated vertices).

    :func:`geomlab.ddg.vertex_normals` ``(weighting="area")`` without its input checks.
    """
    return triangle_geometry.vertex_normals(V, F, weighting="area")


def _closest_on_segment(p, a, b):
    d = b - a
    dd = float(d @ d)
    t = 0.0 if dd == 0.0 else float(np.clip((p - a) @ d / dd, 0.0, 1.0))
    return t, a + t * d


def barycentric_in_triangle(p, T) -> np.ndarray:
    """Barycentric coordinates of the point of triangle ``T`` closest to ``p``.

    Parameters
    ----------
    p : (3,) ndarray
        Query point (usually on or near the triangle).
    T : (3, 3) ndarray
        Triangle corners, one per row.

    Returns
    -------
    bary : (3,) ndarray
        Non-negative, summing to 1, with ``bary @ T`` the closest point of
        the (closed) triangle to ``p``.

    Notes
    -----
    The orthogonal projection onto the plane is solved from the 2x2 Gram
    system :math:`G (\\beta_1, \\beta_2)^T = ((p - t_0)\\cdot e_1, (p - t_0)\\cdot e_2)^T`
    with :math:`e_i = t_i - t_0`; if a coordinate is negative the closest
    point lies on an edge and the best of the three clamped edge projections
    is taken.

    References
    ----------
    Ericson, C. (2005). *Real-Time Collision Detection*, §5.1.5. Morgan Kaufmann.

    Examples
    --------
    >>> T = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]])
    >>> barycentric_in_triangle(np.array([0.25, 0.25, 0.3]), T).round(3)
    array([0.5 , 0.25, 0.25])
    """
    p = np.asarray(p, dtype=float)
    T = np.asarray(T, dtype=float)
    e1, e2, d = T[1] - T[0], T[2] - T[0], p - T[0]
    G = np.array([[e1 @ e1, e1 @ e2], [e1 @ e2, e2 @ e2]])
    det = G[0, 0] * G[1, 1] - G[0, 1] ** 2
    scale = max(G[0, 0] * G[1, 1], np.finfo(float).tiny)
    if det > 1e-12 * scale:
        b1, b2 = np.linalg.solve(G, [d @ e1, d @ e2])
        bary = np.array([1.0 - b1 - b2, b1, b2])
        if bary.min() >= 0.0:
            return bary / bary.sum()
    best, best_d = None, np.inf
    for i, j in ((0, 1), (1, 2), (2, 0)):
        t, q = _closest_on_segment(p, T[i], T[j])
        dist = float(np.sum((p - q) ** 2))
        if dist < best_d:
            best_d, best = dist, np.zeros(3)
            best[i], best[j] = 1.0 - t, t
    return best


@dataclass(frozen=True, eq=False)
class Pick:
    """A double-click on the mesh surface.

    Attributes
    ----------
    face : int
        Row of ``F`` that was hit.
    bary : (3,) ndarray
        Barycentric coordinates in ``F[face]`` (non-negative, sum 1).
    position : (3,) ndarray
        ``bary @ V[F[face]]``.
    vertex : int
        The vertex of ``F[face]`` nearest to ``position``.
    """

    face: int
    bary: np.ndarray
    position: np.ndarray
    vertex: int

    @property
    def mesh_point(self) -> MeshPoint:
        """The pick as a :class:`geomlab.meshpoint.MeshPoint`."""
        return MeshPoint(self.face, tuple(self.bary))

    def __repr__(self) -> str:
        return (f"Pick(face={self.face}, bary={np.round(self.bary, 4).tolist()}, "
                f"position={np.round(self.position, 4).tolist()}, vertex={self.vertex})")


def _hex(color, name: str) -> str:
    from matplotlib.colors import to_hex
    try:
        return to_hex(color)
    except (ValueError, TypeError):
        raise ValueError(f"{name}: {color!r} is not a colour; expected a name ('red'), "
                         "a hex string ('#ff0000') or an RGB tuple in [0, 1]") from None


def _look_at_quaternion(eye, target, up) -> tuple:
    """Quaternion (x, y, z, w) turning a three.js camera (looking down -z, up +y) towards ``target``."""
    z = np.asarray(eye, float) - target
    z /= np.linalg.norm(z)
    x = np.cross(up, z)
    if np.linalg.norm(x) < 1e-9:                 # looking along ``up``
        x = np.cross([1.0, 0.0, 0.0] if abs(z[0]) < 0.9 else [0.0, 1.0, 0.0], z)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    R = np.column_stack([x, y, z])
    w = np.sqrt(max(1.0 + np.trace(R), 1e-12)) / 2
    if w > 1e-3:
        q = [(R[2, 1] - R[1, 2]) / (4 * w), (R[0, 2] - R[2, 0]) / (4 * w), (R[1, 0] - R[0, 1]) / (4 * w), w]
    else:                                        # rotation by ~180 degrees
        i = int(np.argmax(np.diag(R)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = np.sqrt(max(1.0 + R[i, i] - R[j, j] - R[k, k], 1e-12)) * 2
        q = [0.0, 0.0, 0.0, (R[k, j] - R[j, k]) / s]
        q[i], q[j], q[k] = s / 4, (R[j, i] + R[i, j]) / s, (R[k, i] + R[i, k]) / s
    q = np.asarray(q) / np.linalg.norm(q)
    return tuple(float(c) for c in q)


def _f32(a) -> np.ndarray:
    return np.ascontiguousarray(a, dtype=np.float32)


# --------------------------------------------------------------------------- the viewer
class MeshView:
    """Interactive 3D view of a triangle mesh (pythreejs), used by every 3D widget.

    Parameters
    ----------
    V : (n, 3) array_like of float
        Vertex positions.
    F : (m, 3) array_like of int
        Triangles.
    scalars : (n,) array_like, optional
        Per-vertex scalar field shown through ``cmap`` with a colour bar.
    colors : (n, 3) array_like, optional
        Per-vertex RGB colours in [0, 1] (instead of ``scalars``).
    cmap : str
        matplotlib colormap name.
    vmin, vmax : float, optional
        Colour range; default the range of ``scalars``.  Once given (here or in
        :meth:`update_scalars`) a bound stays fixed until changed again.
    shading : {"smooth", "flat"}
    wireframe : bool
        Draw the mesh edges on top of the surface.
    legend : bool
        Show the colour bar when ``scalars`` are shown.
    width, height : int
        Canvas size in pixels.
    background : colour
    pickable : bool
        If True, a double-click on the surface calls the :meth:`on_pick` callbacks.
    up : (3,) array_like
        Camera up direction (default ``+y``).

    Attributes
    ----------
    widget : ipywidgets.VBox
        Renderer, colour bar and a small toolbar; ``MeshView`` displays itself.
    V, F, scalars, colors : ndarray
        Current state (``scalars`` is None when colours are shown directly).
    overlays : dict
        ``name -> {"kind": ..., "object": pythreejs object}``.

    Examples
    --------
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    >>> F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    >>> view = MeshView(V, F, scalars=V[:, 2], pickable=True)
    >>> picks = []
    >>> view.on_pick(picks.append)
    >>> p = view.handle_pick(3, V[[1, 2, 3]].mean(axis=0))
    >>> p.face, p.bary.round(3).tolist()
    (3, [0.333, 0.333, 0.333])
    >>> view.handle_pick(-1, [0, 0, 0]) is None     # a miss is ignored
    True
    """

    #: every live MeshView (the browser tests inspect them from the kernel; the snapshot
    #: formatter finds the views of a displayed widget among them): :data:`geomlab.viz.snapshot.LIVE_VIEWS`
    instances: "weakref.WeakSet[MeshView]" = _snapshot.LIVE_VIEWS

    def __init__(self, V, F, *, scalars=None, colors=None, cmap="viridis", vmin=None, vmax=None,
                 shading="smooth", wireframe=False, legend=True, width=600, height=420,
                 background="#ffffff", pickable=False, up=(0.0, 1.0, 0.0)):
        import ipywidgets as W
        import pythreejs as p3

        V, F = check_mesh(V, F)
        self.V, self.F = V, F
        self.shading = as_choice(shading, ("smooth", "flat"), name="shading")
        check_cmap(cmap)
        self.cmap = cmap
        self._user_vmin, self._user_vmax = vmin, vmax
        self.show_legend = bool(legend)
        self.pickable = bool(pickable)
        width = as_nonnegative_int(width, name="width", minimum=50, maximum=4000)
        height = as_nonnegative_int(height, name="height", minimum=50, maximum=4000)
        bg = _hex(background, "background")
        up = as_points(np.reshape(np.asarray(up, dtype=float), (1, -1)), name="up", dim=3)[0]
        if not np.linalg.norm(up) > 0:
            raise ValueError("up: is the zero vector; expected a non-zero direction")
        self._up = up / np.linalg.norm(up)
        if scalars is not None and colors is not None:
            raise ValueError("scalars, colors: both given; expected at most one of them")
        self.scalars = None
        self.colors = np.tile(_DEFAULT_RGB, (V.shape[0], 1))
        self.vmin = self.vmax = None
        self._callbacks: list[Callable] = []
        self.overlays: dict[str, dict] = {}
        self.last_pick: Pick | None = None
        self._last_pick_key = None
        if scalars is not None:
            self._set_scalars(scalars, cmap=None, vmin=vmin, vmax=vmax)
        elif colors is not None:
            self.colors = self._check_colors(colors)

        # --- three.js objects
        self._geometry = self._mesh_geometry()
        self._material = p3.MeshStandardMaterial(vertexColors="VertexColors", side="DoubleSide",
                                                 roughness=0.85, metalness=0.0,
                                                 polygonOffset=True, polygonOffsetFactor=1.0,
                                                 polygonOffsetUnits=1.0)
        self.mesh = p3.Mesh(geometry=self._geometry, material=self._material)
        self._edges = self._unique_edges(F)
        self._wire = p3.LineSegments(
            geometry=p3.BufferGeometry(attributes={"position": p3.BufferAttribute(self._wire_positions())}),
            material=p3.LineBasicMaterial(color="#202020"), visible=bool(wireframe))
        self.wireframe = bool(wireframe)
        self._overlay_group = p3.Group()
        self._light = p3.DirectionalLight(color="white", intensity=0.65, position=[1.0, 2.0, 3.0])
        self.camera = p3.PerspectiveCamera(fov=40, aspect=width / height, up=list(map(float, self._up)),
                                           children=[self._light])
        self.scene = p3.Scene(children=[self.mesh, self._wire, self._overlay_group, self.camera,
                                        p3.AmbientLight(color="white", intensity=0.45)],
                              background=bg)
        self.controls = p3.OrbitControls(controlling=self.camera)
        controls = [self.controls]
        self.picker = None
        if self.pickable:
            self.picker = p3.Picker(controlling=self.mesh, event="dblclick")
            self.picker.observe(self._on_picker, names=["point", "faceIndex"])
            controls.append(self.picker)
        self.reset_camera()
        self.renderer = p3.Renderer(camera=self.camera, scene=self.scene, controls=controls,
                                    width=width, height=height, antialias=True)

        # --- legend and toolbar
        self.legend = W.HTML(layout=W.Layout(margin="0 0 0 12px"))
        self._wire_box = W.Checkbox(value=self.wireframe, description="wireframe", indent=False,
                                    layout=W.Layout(width="auto"))
        self._flat_box = W.Checkbox(value=self.shading == "flat", description="flat", indent=False,
                                    layout=W.Layout(width="auto"))
        self._reset_button = W.Button(description="reset view", layout=W.Layout(width="auto"))
        self._wire_box.observe(lambda ch: self.set_wireframe(ch["new"]), names="value")
        self._flat_box.observe(lambda ch: self.set_shading("flat" if ch["new"] else "smooth"), names="value")
        self._reset_button.on_click(lambda _b: self.reset_camera())
        self.toolbar = W.HBox([self._wire_box, self._flat_box, self._reset_button, self.legend],
                              layout=W.Layout(align_items="center"))
        self.widget = W.VBox([self.renderer, self.toolbar])
        # lets the browser tests find this view's canvas (tests/browser)
        self.widget.add_class("geomlab-meshview")
        self.widget.add_class(f"geomlab-mv-{self.renderer.model_id}")
        MeshView.instances.add(self)
        self._refresh_legend()
        # a static picture beside the live widget whenever a Box holding this view is displayed
        _snapshot.install_formatter()

    # ----------------------------------------------------------------- display
    def _ipython_display_(self):
        from IPython.display import display
        display(self.widget)          # the image/png formatter of geomlab.viz.snapshot adds the picture

    def _repr_mimebundle_(self, **kwargs):
        """The widget's bundle plus a static ``image/png`` of the view (see :mod:`geomlab.viz.snapshot`)."""
        bundle = self.widget._repr_mimebundle_(**kwargs)
        if _snapshot.enabled() and isinstance(bundle, dict):
            bundle = dict(bundle)
            bundle["image/png"] = _snapshot.png(self)
        return bundle

    def snapshot(self):
        """The view as it is now, rendered in Python: (height, width, 3) uint8 (:func:`geomlab.viz.snapshot.render`)."""
        return _snapshot.render(self)

    # ----------------------------------------------------------------- internal builders
    @staticmethod
    def _unique_edges(F) -> np.ndarray:
        E = np.sort(F[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1)
        return np.unique(E, axis=0)

    def _corner_positions(self):
        return _f32(self.V[self.F].reshape(-1, 3))

    def _corner_normals(self):
        if self.shading == "flat":
            N = np.repeat(face_normals(self.V, self.F), 3, axis=0)
        else:
            N = vertex_normals(self.V, self.F)[self.F].reshape(-1, 3)
        return _f32(N)

    def _corner_colors(self):
        return _f32(self.colors[self.F].reshape(-1, 3))

    def _wire_positions(self):
        return _f32(self.V[self._edges].reshape(-1, 3))

    def _mesh_geometry(self):
        import pythreejs as p3
        return p3.BufferGeometry(attributes={
            "position": p3.BufferAttribute(self._corner_positions()),
            "normal": p3.BufferAttribute(self._corner_normals()),
            "color": p3.BufferAttribute(self._corner_colors()),
        })

    def _attr(self, name):
        return self.mesh.geometry.attributes[name]

    # ----------------------------------------------------------------- validation
    def _check_colors(self, C) -> np.ndarray:
        C = as_points(C, name="C", dim=3)
        if C.shape[0] != self.V.shape[0]:
            raise ValueError(f"C: has {C.shape[0]} rows; expected one RGB colour per vertex "
                             f"({self.V.shape[0]} rows)")
        if C.min() < 0.0 or C.max() > 1.0:
            raise ValueError(f"C: values range over [{C.min():.3g}, {C.max():.3g}]; "
                             "expected RGB components in [0, 1]")
        return C

    def _set_scalars(self, s, *, cmap, vmin, vmax):
        s = as_field(s, self.V.shape[0], name="scalars")
        if cmap is not None:
            check_cmap(cmap)
            self.cmap = cmap
        else:
            check_cmap(self.cmap)
        if vmin is not None:
            self._user_vmin = vmin
        if vmax is not None:
            self._user_vmax = vmax
        lo, hi = value_range(s, self._user_vmin, self._user_vmax)
        self.scalars, self.vmin, self.vmax = s, lo, hi
        self.colors = colormap_colors(s, self.cmap, lo, hi)

    def _refresh_legend(self):
        show = self.show_legend and self.scalars is not None
        self.legend.value = legend_html(self.cmap, self.vmin, self.vmax) if show else ""
        self.legend.layout.display = None if show else "none"

    @property
    def wire(self):
        """The wireframe's ``pythreejs.LineSegments`` (visible when :attr:`wireframe` is on)."""
        return self._wire

    @property
    def edges(self) -> np.ndarray:
        """The unique edges (e, 2) of ``F`` that the wireframe draws (a copy)."""
        return self._edges.copy()

    @property
    def legend_range(self):
        """``(vmin, vmax)`` of the colour bar, or None when no scalars are shown."""
        return None if self.scalars is None else (self.vmin, self.vmax)

    # ----------------------------------------------------------------- public updates
    def update_positions(self, V) -> None:
        """Move the vertices (same count); normals, wireframe and attributes update in place.

        Raises
        ------
        ValueError
            If ``V`` is not a finite (n, 3) array with the current number of vertices.
        """
        V = as_points(V, name="V", dim=3)
        if V.shape[0] != self.V.shape[0]:
            raise ValueError(f"V: has {V.shape[0]} vertices; expected {self.V.shape[0]} "
                             "(use set_mesh to change the mesh)")
        self.V = V
        self._attr("position").array = self._corner_positions()
        self._attr("normal").array = self._corner_normals()
        self._wire.geometry.attributes["position"].array = self._wire_positions()

    def update_scalars(self, s, *, cmap=None, vmin=None, vmax=None) -> None:
        """Show per-vertex scalars ``s`` (n,) through the colormap; updates the legend.

        ``cmap``/``vmin``/``vmax`` left as None keep their current setting
        (an automatic bound follows the data range of ``s``).
        """
        self._set_scalars(s, cmap=cmap, vmin=vmin, vmax=vmax)
        self._attr("color").array = self._corner_colors()
        self._refresh_legend()

    def update_colors(self, C) -> None:
        """Show per-vertex RGB colours ``C`` (n, 3) in [0, 1]; hides the legend."""
        self.colors = self._check_colors(C)
        self.scalars = None
        self._attr("color").array = self._corner_colors()
        self._refresh_legend()

    def set_wireframe(self, on: bool) -> None:
        """Show or hide the edge overlay."""
        self.wireframe = bool(on)
        self._wire.visible = self.wireframe
        if self._wire_box.value != self.wireframe:
            self._wire_box.value = self.wireframe

    def set_shading(self, shading: str) -> None:
        """``"flat"`` (one normal per face) or ``"smooth"`` (area-weighted vertex normals)."""
        self.shading = as_choice(shading, ("smooth", "flat"), name="shading")
        self._attr("normal").array = self._corner_normals()
        if self._flat_box.value != (self.shading == "flat"):
            self._flat_box.value = self.shading == "flat"

    def set_mesh(self, V, F) -> None:
        """Replace the geometry (new topology allowed); overlays and camera are kept.

        Scalars/colours are reset to the default colour when the vertex count changes.
        """
        import pythreejs as p3
        V, F = check_mesh(V, F)
        same_n = V.shape[0] == self.V.shape[0]
        self.V, self.F = V, F
        if not same_n:
            self.scalars = None
            self.colors = np.tile(_DEFAULT_RGB, (V.shape[0], 1))
        self._edges = self._unique_edges(F)
        self._geometry = self._mesh_geometry()
        self.mesh.geometry = self._geometry
        self._wire.geometry = p3.BufferGeometry(
            attributes={"position": p3.BufferAttribute(self._wire_positions())})
        self._refresh_legend()

    def reset_camera(self) -> None:
        """Frame the bounding box of the mesh (and look at its centre)."""
        lo, hi = self.V.min(axis=0), self.V.max(axis=0)
        center = (lo + hi) / 2
        radius = float(np.linalg.norm(hi - lo)) / 2 or 1.0
        up = self._up
        side = np.cross(up, [0.0, 0.0, 1.0] if abs(up[2]) < 0.9 else [1.0, 0.0, 0.0])
        side /= np.linalg.norm(side)
        front = np.cross(side, up)
        direction = 0.85 * front + 0.45 * side + 0.35 * up
        direction /= np.linalg.norm(direction)
        position = center + 2.3 * radius * direction
        self.camera.position = tuple(float(x) for x in position)
        # OrbitControls only orients the camera on the first mouse event: look at the centre now
        self.camera.quaternion = _look_at_quaternion(position, center, up)
        self.camera.near = radius * 0.01
        self.camera.far = radius * 100.0
        self.controls.target = tuple(float(x) for x in center)

    # ----------------------------------------------------------------- overlays
    def _new_overlay(self, name, kind, obj):
        if not isinstance(name, str) or not name:
            raise ValueError(f"name: expected a non-empty string, got {name!r}")
        if name in self.overlays:
            self.remove(name)
        self.overlays[name] = {"kind": kind, "object": obj}
        self._overlay_group.children = tuple(self._overlay_group.children) + (obj,)

    def _overlay(self, name, kind):
        if name not in self.overlays:
            raise ValueError(f"name: no overlay named {name!r}; expected one of {sorted(self.overlays)}")
        ov = self.overlays[name]
        if ov["kind"] != kind:
            raise ValueError(f"name: overlay {name!r} is a {ov['kind']} overlay, not {kind}")
        return ov["object"]

    @staticmethod
    def _set_line_positions(obj, P):
        """Assign positions in place (or a new geometry when the count changes)."""
        import pythreejs as p3
        visible = P.shape[0] > 0
        if not visible:
            P = np.zeros((2, 3))   # three.js needs a non-empty buffer; hidden anyway
        P = _f32(P)
        attr = obj.geometry.attributes["position"]
        if attr.array.shape == P.shape:
            attr.array = P
        else:
            obj.geometry = p3.BufferGeometry(attributes={"position": p3.BufferAttribute(P)})
        obj.visible = visible

    def _line_object(self, kind, P, color, size=None):
        import pythreejs as p3
        cls = {"points": p3.Points, "polyline": p3.Line, "segments": p3.LineSegments,
               "vectors": p3.LineSegments}[kind]
        if kind == "points":
            mat = p3.PointsMaterial(color=color, size=size, sizeAttenuation=True)
        else:
            mat = p3.LineBasicMaterial(color=color)
        obj = cls(geometry=p3.BufferGeometry(attributes={"position": p3.BufferAttribute(_f32(np.zeros((2, 3))))}),
                  material=mat)
        self._set_line_positions(obj, P)
        return obj

    @property
    def _diag(self):
        return float(np.linalg.norm(self.V.max(axis=0) - self.V.min(axis=0))) or 1.0

    def add_points(self, name, P, *, color="red", size=0.02) -> None:
        """Overlay points ``P`` (k, 3); ``size`` is a fraction of the bounding-box diagonal."""
        P = as_points(P, name="P", dim=3, allow_empty=True)
        color = _hex(color, "color")
        size = as_positive(size, name="size") * self._diag
        self._new_overlay(name, "points", self._line_object("points", P, color, size))

    def update_points(self, name, P) -> None:
        """Move the points of overlay ``name`` (any count, in place when it is unchanged)."""
        obj = self._overlay(name, "points")
        self._set_line_positions(obj, as_points(P, name="P", dim=3, allow_empty=True))

    @staticmethod
    def _polyline_positions(P, closed):
        return np.vstack([P, P[:1]]) if closed and P.shape[0] > 0 else P

    def add_polyline(self, name, P, *, color="black", closed=False) -> None:
        """Overlay the polyline through ``P`` (k, 3), closed if asked."""
        P = as_points(P, name="P", dim=3, allow_empty=True)
        color = _hex(color, "color")
        obj = self._line_object("polyline", self._polyline_positions(P, bool(closed)), color)
        self._new_overlay(name, "polyline", obj)
        self.overlays[name]["closed"] = bool(closed)

    def update_polyline(self, name, P) -> None:
        """Replace the vertices of polyline overlay ``name``."""
        obj = self._overlay(name, "polyline")
        P = as_points(P, name="P", dim=3, allow_empty=True)
        self._set_line_positions(obj, self._polyline_positions(P, self.overlays[name]["closed"]))

    @staticmethod
    def _segment_positions(A, B, nameA="A", nameB="B"):
        A = as_points(A, name=nameA, dim=3, allow_empty=True)
        B = as_points(B, name=nameB, dim=3, allow_empty=True)
        if A.shape != B.shape:
            raise ValueError(f"{nameA}, {nameB}: shapes {A.shape} and {B.shape} differ; "
                             "expected one end point in each per segment")
        return A, B, np.stack([A, B], axis=1).reshape(-1, 3)

    def add_segments(self, name, A, B, *, color="black") -> None:
        """Overlay the segments ``A[i] -- B[i]`` (k, 3) each."""
        _, _, P = self._segment_positions(A, B)
        self._new_overlay(name, "segments", self._line_object("segments", P, _hex(color, "color")))

    def update_segments(self, name, A, B) -> None:
        """Replace the segments of overlay ``name``."""
        obj = self._overlay(name, "segments")
        self._set_line_positions(obj, self._segment_positions(A, B)[2])

    def add_vectors(self, name, origins, vectors, *, color="blue", scale=1.0) -> None:
        """Overlay arrows (line glyphs) from ``origins`` to ``origins + scale * vectors``."""
        scale = as_positive(scale, name="scale")
        O, Vec, _ = self._segment_positions(origins, vectors, "origins", "vectors")
        P = np.stack([O, O + scale * Vec], axis=1).reshape(-1, 3)
        self._new_overlay(name, "vectors", self._line_object("vectors", P, _hex(color, "color")))
        self.overlays[name]["scale"] = scale

    def update_vectors(self, name, origins, vectors) -> None:
        """Replace the glyphs of vector overlay ``name`` (same ``scale``)."""
        obj = self._overlay(name, "vectors")
        O, Vec, _ = self._segment_positions(origins, vectors, "origins", "vectors")
        s = self.overlays[name]["scale"]
        self._set_line_positions(obj, np.stack([O, O + s * Vec], axis=1).reshape(-1, 3))

    def remove(self, name) -> None:
        """Remove overlay ``name``."""
        if name not in self.overlays:
            raise ValueError(f"name: no overlay named {name!r}; expected one of {sorted(self.overlays)}")
        obj = self.overlays.pop(name)["object"]
        self._overlay_group.children = tuple(c for c in self._overlay_group.children if c is not obj)

    # ----------------------------------------------------------------- picking
    def on_pick(self, callback) -> None:
        """Register ``callback(pick: Pick)``, called for every double-click on the mesh."""
        if not callable(callback):
            raise ValueError(f"callback: expected a callable taking a Pick, got {callback!r}")
        self._callbacks.append(callback)

    def _on_picker(self, change) -> None:
        face, point = self.picker.faceIndex, self.picker.point
        key = (face, tuple(point) if point is not None else None)
        if key == self._last_pick_key:      # one pick changes several traits at once
            return
        self._last_pick_key = key
        self.handle_pick(face, point)

    def handle_pick(self, face, point) -> Pick | None:
        """Turn a hit (face index, 3D point) into a :class:`Pick` and call the callbacks.

        This is the path the browser's Picker takes; a miss (``face`` None,
        negative, out of range or not an integer; ``point`` not three finite
        numbers) is ignored and returns None.
        """
        if face is None or isinstance(face, (bool, np.bool_)):
            return None
        try:
            f = int(face)
            if f != face:
                return None
            p = np.asarray(point, dtype=float).reshape(-1)
        except (TypeError, ValueError):
            return None
        if not 0 <= f < self.F.shape[0] or p.shape != (3,) or not np.all(np.isfinite(p)):
            return None
        T = self.V[self.F[f]]
        bary = barycentric_in_triangle(p, T)
        pos = bary @ T
        vertex = int(self.F[f][np.argmin(np.linalg.norm(T - pos, axis=1))])
        pick = Pick(face=f, bary=bary, position=pos, vertex=vertex)
        self.last_pick = pick
        for cb in list(self._callbacks):
            cb(pick)
        return pick
