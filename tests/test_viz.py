"""Tests for geomlab.viz: MeshView state, in-place updates, overlays, picking, 2D helpers."""
import numpy as np
import pytest

from geomlab.meshpoint import MeshPoint
from geomlab.viz import MeshView, Pick, colormap_colors, plot_curve, plot_mesh_2d
from geomlab.viz.mesh_view import barycentric_in_triangle, face_normals, vertex_normals


def grid(n=4, seed=0):
    """A wavy (n x n) grid mesh in the xy-plane; returns V, F."""
    rng = np.random.default_rng(seed)
    x, y = np.meshgrid(np.linspace(0, 1, n), np.linspace(0, 1, n))
    V = np.c_[x.ravel(), y.ravel(), 0.1 * rng.standard_normal(n * n)]
    i = np.arange(n - 1)
    a = (i[:, None] * n + i[None, :]).ravel()
    F = np.r_[np.c_[a, a + 1, a + n + 1], np.c_[a, a + n + 1, a + n]]
    return V, F


def tetra():
    V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    return V, F


@pytest.fixture
def view():
    V, F = grid()
    return MeshView(V, F, scalars=V[:, 0], pickable=True)


def corner(view, name):
    return np.asarray(view.mesh.geometry.attributes[name].array)


# ----------------------------------------------------------------- construction
def test_buffers_are_float32_unindexed_corners(view):
    V, F = view.V, view.F
    for name in ("position", "normal", "color"):
        a = corner(view, name)
        assert a.dtype == np.float32 and a.shape == (3 * len(F), 3)
    np.testing.assert_allclose(corner(view, "position"), V[F].reshape(-1, 3), atol=1e-6)
    # colours are the colormap of the scalars, per corner
    C = colormap_colors(V[:, 0], "viridis")
    np.testing.assert_allclose(corner(view, "color"), C[F].reshape(-1, 3), atol=1e-6)
    assert view.legend_range == pytest.approx((V[:, 0].min(), V[:, 0].max()))
    assert view.picker is not None and view.picker.event == "dblclick"
    assert view.picker.controlling is view.mesh


def test_instances_registry(view):
    assert view in MeshView.instances
    assert "geomlab-meshview" in view.widget._dom_classes
    assert f"geomlab-mv-{view.renderer.model_id}" in view.widget._dom_classes


def test_widget_is_container_with_renderer(view):
    import ipywidgets as W
    import pythreejs as p3
    assert isinstance(view.widget, W.VBox)
    assert isinstance(view.widget.children[0], p3.Renderer)
    assert "0" in view.legend.value and "1" in view.legend.value


def test_camera_frames_bounding_box(view):
    c = (view.V.min(0) + view.V.max(0)) / 2
    np.testing.assert_allclose(view.controls.target, c)
    r = np.linalg.norm(view.V.max(0) - view.V.min(0)) / 2
    d = np.linalg.norm(np.asarray(view.camera.position) - c)
    assert 2 * r < d < 5 * r


def test_camera_looks_at_target():
    from scipy.spatial.transform import Rotation
    V, F = grid()
    for up in ([0, 1, 0], [0, 0, 1]):
        view = MeshView(V, F, up=up)
        R = Rotation.from_quat(view.camera.quaternion)      # (x, y, z, w) like three.js
        look = R.apply([0, 0, -1])
        to_target = np.asarray(view.controls.target) - np.asarray(view.camera.position)
        np.testing.assert_allclose(look, to_target / np.linalg.norm(to_target), atol=1e-9)
        assert R.apply([0, 1, 0]) @ np.asarray(up) > 0.5        # screen-up roughly along `up`


def test_normals_smooth_and_flat():
    V, F = tetra()
    view = MeshView(V, F, shading="flat")
    N = corner(view, "normal").reshape(-1, 3, 3)
    # each face's three corners share its outward unit normal
    centroid = V.mean(0)
    for f in range(len(F)):
        n = N[f, 0]
        assert np.allclose(N[f], n) and np.isclose(np.linalg.norm(n), 1, atol=1e-6)
        assert n @ (V[F[f]].mean(0) - centroid) > 0
    view.set_shading("smooth")
    N2 = corner(view, "normal")
    np.testing.assert_allclose(N2, vertex_normals(V, F)[F].reshape(-1, 3), atol=1e-6)
    # vertex 0 of the tetrahedron: normal along -(1,1,1)/sqrt(3) by symmetry
    np.testing.assert_allclose(vertex_normals(V, F)[0], -np.ones(3) / np.sqrt(3), atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(face_normals(V, F), axis=1), 1)


# ----------------------------------------------------------------- in-place updates
def test_update_positions_in_place(view):
    attrs = {k: view.mesh.geometry.attributes[k] for k in ("position", "normal", "color")}
    geom, children = view.mesh.geometry, tuple(view.scene.children)
    old_pos = corner(view, "position").copy()
    V2 = view.V + np.array([0.0, 0.0, 1.0])
    view.update_positions(V2)
    assert view.mesh.geometry is geom and tuple(view.scene.children) == children
    assert all(view.scene.children[i] is c for i, c in enumerate(children))
    for k, a in attrs.items():
        assert view.mesh.geometry.attributes[k] is a
    np.testing.assert_allclose(corner(view, "position"), old_pos + [0, 0, 1], atol=1e-6)
    wire = np.asarray(view._wire.geometry.attributes["position"].array)
    assert np.isclose(wire[:, 2].min(), V2[:, 2].min(), atol=1e-6)


def test_update_scalars_in_place_and_legend(view):
    attr = view.mesh.geometry.attributes["color"]
    s = view.V[:, 1] * 10 - 3
    view.update_scalars(s, cmap="coolwarm")
    assert view.mesh.geometry.attributes["color"] is attr
    assert view.legend_range == pytest.approx((-3.0, 7.0))
    np.testing.assert_allclose(corner(view, "color"),
                               colormap_colors(s, "coolwarm")[view.F].reshape(-1, 3), atol=1e-6)
    view.update_scalars(s, vmin=0.0, vmax=1.0)
    assert view.legend_range == (0.0, 1.0)
    assert "geomlab-legend-vmin'" in view.legend.value and ">0<" in view.legend.value
    # a fixed bound stays fixed for later updates
    view.update_scalars(2 * s)
    assert view.legend_range == (0.0, 1.0)


def test_update_colors_hides_legend(view):
    C = np.tile([1.0, 0.0, 0.0], (len(view.V), 1))
    view.update_colors(C)
    assert view.legend_range is None and view.legend.layout.display == "none"
    assert np.allclose(corner(view, "color"), [1, 0, 0])


def test_wireframe_toggle(view):
    assert view._wire.visible is False
    view.set_wireframe(True)
    assert view._wire.visible is True and view._wire_box.value is True
    view._wire_box.value = False          # the toolbar checkbox takes the same path
    assert view.wireframe is False and view._wire.visible is False
    E = np.asarray(view._wire.geometry.attributes["position"].array)
    n_edges = len(view._unique_edges(view.F))
    assert E.shape == (2 * n_edges, 3)
    # grid(4): 3*4*2 axis edges + 9 diagonals
    assert n_edges == 33


def test_set_mesh_changes_topology_keeps_overlays():
    V, F = grid(4)
    view = MeshView(V, F, scalars=V[:, 0])
    view.add_points("p", V[:2])
    cam = view.camera
    V2, F2 = tetra()
    view.set_mesh(V2, F2)
    assert corner(view, "position").shape == (12, 3)
    assert "p" in view.overlays and view.camera is cam and view.legend_range is None
    assert view.handle_pick(3, V2[[1, 2, 3]].mean(0)).face == 3


# ----------------------------------------------------------------- overlays
def test_overlays_add_update_remove(view):
    group_children = lambda: view._overlay_group.children
    P = view.V[:5]
    view.add_points("pts", P, color="red", size=0.05)
    obj = view.overlays["pts"]["object"]
    attr = obj.geometry.attributes["position"]
    np.testing.assert_allclose(attr.array, P, atol=1e-6)
    diag = np.linalg.norm(view.V.max(0) - view.V.min(0))
    assert obj.material.size == pytest.approx(0.05 * diag)
    view.update_points("pts", P + 1)
    assert obj.geometry.attributes["position"] is attr          # same count -> in place
    np.testing.assert_allclose(attr.array, P + 1, atol=1e-6)
    view.update_points("pts", view.V[:7])                      # new count -> new buffer, same object
    assert view.overlays["pts"]["object"] is obj and obj.geometry.attributes["position"].array.shape == (7, 3)
    view.update_points("pts", np.zeros((0, 3)))                # empty -> hidden
    assert obj.visible is False

    view.add_polyline("loop", P, color="black", closed=True)
    loop = view.overlays["loop"]["object"]
    assert loop.geometry.attributes["position"].array.shape == (6, 3)
    view.update_polyline("loop", P[::-1])
    np.testing.assert_allclose(loop.geometry.attributes["position"].array[-1], P[-1], atol=1e-6)

    view.add_segments("seg", P[:2], P[2:4], color="green")
    seg = np.asarray(view.overlays["seg"]["object"].geometry.attributes["position"].array)
    np.testing.assert_allclose(seg, [P[0], P[2], P[1], P[3]], atol=1e-6)
    view.update_segments("seg", P[:1], P[4:5])
    np.testing.assert_allclose(view.overlays["seg"]["object"].geometry.attributes["position"].array,
                               [P[0], P[4]], atol=1e-6)

    view.add_vectors("n", P[:2], np.ones((2, 3)), scale=0.5)
    vec = np.asarray(view.overlays["n"]["object"].geometry.attributes["position"].array)
    np.testing.assert_allclose(vec[1], P[0] + 0.5, atol=1e-6)
    view.update_vectors("n", P[:2], 2 * np.ones((2, 3)))
    np.testing.assert_allclose(view.overlays["n"]["object"].geometry.attributes["position"].array[1],
                               P[0] + 1.0, atol=1e-6)

    assert len(group_children()) == 4
    scene_children = tuple(view.scene.children)
    view.remove("seg")
    assert "seg" not in view.overlays and len(group_children()) == 3
    assert all(a is b for a, b in zip(view.scene.children, scene_children))
    view.add_points("pts", P)                                  # re-adding replaces
    assert len(group_children()) == 3


def test_overlay_errors(view):
    with pytest.raises(ValueError, match="no overlay named 'nope'"):
        view.update_points("nope", view.V)
    view.add_points("pts", view.V[:2])
    with pytest.raises(ValueError, match="is a points overlay"):
        view.update_polyline("pts", view.V)
    with pytest.raises(ValueError, match="A, B: shapes"):
        view.add_segments("s", view.V[:2], view.V[:3])
    with pytest.raises(ValueError, match="color"):
        view.add_points("q", view.V[:2], color="not-a-colour")
    with pytest.raises(ValueError, match="P: expected an array of shape"):
        view.add_points("q", view.V[:, :2])
    with pytest.raises(ValueError, match="scale"):
        view.add_vectors("v", view.V[:2], view.V[:2], scale=-1)
    with pytest.raises(ValueError, match="no overlay"):
        view.remove("nope")


# ----------------------------------------------------------------- picking
def test_pick_callback_bary_position_vertex(view):
    got = []
    view.on_pick(got.append)
    f = 5
    T = view.V[view.F[f]]
    b = np.array([0.6, 0.3, 0.1])
    p = view.handle_pick(f, b @ T)
    assert got == [p] and isinstance(p, Pick)
    assert p.face == f
    np.testing.assert_allclose(p.bary, b, atol=1e-12)
    assert p.bary.sum() == pytest.approx(1.0)
    np.testing.assert_allclose(p.position, b @ T, atol=1e-12)
    assert p.vertex == view.F[f][0]
    assert p.mesh_point == MeshPoint(f, tuple(b)) or np.allclose(p.mesh_point.bary, b)
    assert isinstance(p.mesh_point, MeshPoint) and p.mesh_point.face == f


def test_pick_nearest_vertex_is_euclidean():
    # a long thin triangle: largest barycentric weight != nearest vertex
    V = np.array([[0., 0, 0], [10, 0, 0], [0, 1, 0]])
    view = MeshView(V, np.array([[0, 1, 2]]))
    b = np.array([0.2, 0.35, 0.45])   # position (3.5, 0.45): nearest corner is 0, max weight is 2
    p = view.handle_pick(0, b @ V)
    assert p.vertex == 0


def test_pick_point_off_triangle_is_clamped(view):
    f = 0
    T = view.V[view.F[f]]
    n = np.cross(T[1] - T[0], T[2] - T[0])
    n /= np.linalg.norm(n)
    p = view.handle_pick(f, T.mean(0) + 0.01 * n)          # slightly above the face
    np.testing.assert_allclose(p.bary, 1 / 3, atol=1e-9)
    q = view.handle_pick(f, T[0] + 5 * (T[0] - T[1]))      # far beyond corner 0
    assert q.bary.min() >= 0 and q.bary.sum() == pytest.approx(1)
    np.testing.assert_allclose(q.bary, [1, 0, 0], atol=1e-9)


def test_pick_via_picker_traits(view):
    got = []
    view.on_pick(got.append)
    f = 3
    pt = view.V[view.F[f]].mean(0)
    with view.picker.hold_trait_notifications():               # what a front-end message does
        view.picker.faceIndex = f
        view.picker.point = [float(x) for x in pt]
    assert len(got) == 1 and got[0].face == f
    np.testing.assert_allclose(got[0].position, pt, atol=1e-6)
    with view.picker.hold_trait_notifications():               # a miss
        view.picker.faceIndex = None
        view.picker.point = [0.0, 0.0, 0.0]
    assert len(got) == 1


@pytest.mark.parametrize("face, point", [
    (None, [0, 0, 0]), (-1, [0, 0, 0]), (10 ** 6, [0, 0, 0]), (0, [np.nan, 0, 0]),
    (0, [0, 0]), (True, [0, 0, 0]), (1.5, [0, 0, 0]), ("x", [0, 0, 0]), (0, None),
])
def test_pick_misses_ignored(view, face, point):
    got = []
    view.on_pick(got.append)
    assert view.handle_pick(face, point) is None and got == []


def test_barycentric_in_triangle_matches_projection():
    rng = np.random.default_rng(1)
    for _ in range(20):
        T = rng.standard_normal((3, 3))
        b = rng.dirichlet(np.ones(3))
        n = np.cross(T[1] - T[0], T[2] - T[0])
        p = b @ T + 0.3 * rng.standard_normal() * n / np.linalg.norm(n)
        np.testing.assert_allclose(barycentric_in_triangle(p, T), b, atol=1e-9)
    # degenerate triangle: falls back to the closest edge point
    T = np.array([[0., 0, 0], [1, 0, 0], [2, 0, 0]])
    b = barycentric_in_triangle(np.array([0.5, 1, 0]), T)
    np.testing.assert_allclose(b @ T, [0.5, 0, 0], atol=1e-12)


# ----------------------------------------------------------------- bad input
def test_bad_input_raises(view):
    V, F = grid()
    with pytest.raises(ValueError, match="F: vertex index"):
        MeshView(V, F + len(V))
    with pytest.raises(ValueError, match="V: expected an array of shape"):
        MeshView(V[:, :2], F)
    with pytest.raises(ValueError, match="scalars: expected shape"):
        MeshView(V, F, scalars=np.ones(3))
    bad = V[:, 0].copy()
    bad[2] = np.nan
    with pytest.raises(ValueError, match="scalars: contains NaN"):
        MeshView(V, F, scalars=bad)
    with pytest.raises(ValueError, match="cmap: unknown colormap 'nope'"):
        MeshView(V, F, scalars=V[:, 0], cmap="nope")
    with pytest.raises(ValueError, match="shading"):
        MeshView(V, F, shading="phong")
    with pytest.raises(ValueError, match="both given"):
        MeshView(V, F, scalars=V[:, 0], colors=np.ones((len(V), 3)))
    with pytest.raises(ValueError, match="vmin"):
        MeshView(V, F, scalars=V[:, 0], vmin=2.0, vmax=1.0)
    with pytest.raises(ValueError, match="width"):
        MeshView(V, F, width=0)
    with pytest.raises(ValueError, match="V: has 3 vertices"):
        view.update_positions(V[:3])
    with pytest.raises(ValueError, match="cmap: unknown"):
        view.update_scalars(V[:, 0], cmap="nope")
    with pytest.raises(ValueError, match="scalars: contains NaN"):
        view.update_scalars(bad)
    with pytest.raises(ValueError, match=r"C: values range"):
        view.update_colors(2 * np.ones((len(V), 3)))
    with pytest.raises(ValueError, match="C: has 2 rows"):
        view.update_colors(np.ones((2, 3)))
    with pytest.raises(ValueError, match="callback"):
        view.on_pick(42)


# ----------------------------------------------------------------- colours and 2D helpers
def test_colormap_colors():
    import matplotlib
    v = np.array([0.0, 1.0, 2.0, 5.0])
    c = colormap_colors(v, "viridis", 0.0, 2.0)
    ref = np.asarray(matplotlib.colormaps["viridis"](np.array([0, 0.5, 1, 1])))[:, :3]
    np.testing.assert_allclose(c, ref)
    assert np.allclose(colormap_colors(np.ones(3), "viridis"),
                       matplotlib.colormaps["viridis"](0.5)[:3])     # constant field: middle colour
    with pytest.raises(ValueError, match="cmap"):
        colormap_colors(v, "nope")
    with pytest.raises(ValueError, match="values: contains NaN"):
        colormap_colors([0.0, np.nan], "viridis")
    with pytest.raises(ValueError, match="values: expected a 1-D"):
        colormap_colors(np.ones((2, 2)), "viridis")


def test_plot_helpers():
    from matplotlib.figure import Figure
    ax = Figure().subplots()
    t = np.linspace(0, 2 * np.pi, 20, endpoint=False)
    line = plot_curve(ax, np.c_[np.cos(t), np.sin(t)], closed=True, color="r")
    xy = line.get_xydata()
    assert xy.shape == (21, 2) and np.allclose(xy[0], xy[-1])
    V, F = grid()
    art = plot_mesh_2d(ax, V, F, scalars=V[:, 0], vmin=0, vmax=2)
    assert art.get_clim() == (0, 2)
    with pytest.raises(ValueError, match="P: expected"):
        plot_curve(ax, np.ones((3, 4)))
    with pytest.raises(ValueError, match="scalars"):
        plot_mesh_2d(ax, V, F, scalars=np.ones(2))
    with pytest.raises(ValueError, match="ax"):
        plot_curve(None, np.ones((3, 2)))


def test_import_does_not_load_pyplot():
    import subprocess
    import sys
    code = "import sys, geomlab.viz; print('matplotlib.pyplot' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"
