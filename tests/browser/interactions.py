"""Real mouse interactions per notebook, and the kernel-side checks that follow them.

``INTERACTIONS`` maps a notebook file name to a list of functions
``f(session) -> None`` (raise ``AssertionError`` on failure).  Adding a check
for a new widget is a few lines: use one of the generic helpers below

* :func:`dblclick_mesh`   -- double-click a pickable ``MeshView``; the kernel's
  view gets a :class:`~geomlab.viz.Pick` whose position matches the picker's point;
* :func:`drag_slider`     -- drag an ipywidgets slider by its handle; the slider
  value changes in the kernel (and, if asked, a mesh's colours/positions);
* :func:`drag_mpl_point`  -- press on a data point of an ipympl figure, move,
  release; a kernel expression (e.g. the control points) changes;
* :func:`choose_dropdown` -- pick another option of a Dropdown,

wrapped with the notebook-specific expectation (an expression evaluated in
the notebook's namespace that must change).
"""
from __future__ import annotations

import re
import time

import numpy as np

# --------------------------------------------------------------------------- kernel probes
_VIEWS_PROBE = r'''
import gc, hashlib, json
import numpy as np
from geomlab.viz import MeshView
def dig(a):
    return None if a is None else hashlib.sha1(np.ascontiguousarray(a).tobytes()).hexdigest()[:16]
out = []
views = list(getattr(MeshView, "instances", None) or [o for o in gc.get_objects() if isinstance(o, MeshView)])
for v in views:
    if True:
        p = v.last_pick
        out.append({"id": v.renderer.model_id, "pickable": v.pickable, "n_faces": int(len(v.F)),
                    "diag": float(np.linalg.norm(v.V.max(0) - v.V.min(0))),
                    "pick": None if p is None else {"face": p.face, "pos": p.position.tolist(),
                                                   "vertex": p.vertex, "bary": p.bary.tolist()},
                    "picker_point": None if v.picker is None else [float(x) for x in v.picker.point],
                    "picker_face": None if v.picker is None else v.picker.faceIndex,
                    "V": dig(v.V), "colors": dig(v.colors), "scalars": dig(v.scalars),
                    "overlays": {k: dig(o["object"].geometry.attributes["position"].array)
                                 for k, o in v.overlays.items()}})
print(json.dumps(out))
'''


_FIND = r'''
def find(type_name, i=0):
    """The i-th live instance of the class named type_name (widgets are often unnamed last expressions)."""
    import gc, weakref
    cache = ns.setdefault("_geomlab_probe_found", {})
    ref = cache.get((type_name, i))
    if ref is not None and ref() is not None:
        return ref()
    objs = [o for o in gc.get_objects() if type(o).__name__ == type_name]
    if len(objs) > i:
        try:
            cache[(type_name, i)] = weakref.ref(objs[i])
        except TypeError:
            pass
    if len(objs) <= i:
        raise LookupError(f"no live {type_name} instance #{i} in the kernel (found {len(objs)})")
    return objs[i]
'''


def _exec_probe(src: str) -> str:
    """Wrap probe source so it runs in a fresh namespace (``ns`` = the notebook's, plus ``find``)."""
    return (f"exec({(_FIND + src)!r}, {{'ns': get_ipython().user_ns, '__name__': '__geomlab_probe__'}})")


def mesh_views(session) -> list[dict]:
    """State digests of every MeshView alive in the kernel."""
    return session.python_json(_exec_probe(_VIEWS_PROBE))


def kernel_value(session, expr: str):
    """JSON of ``expr`` evaluated in the notebook namespace (arrays become lists)."""
    src = ("import json, numpy as np\n"
           f"val = eval({expr!r}, {{**ns, 'find': find}})\n"
           "val = np.asarray(val).tolist() if isinstance(val, (np.ndarray, np.generic)) else val\n"
           "print(json.dumps(val, default=lambda o: np.asarray(o).tolist()))")
    return session.python_json(_exec_probe(src))


def wait_until(fn, timeout=8.0, interval=0.25):
    """Poll ``fn()`` until it returns a truthy value (returned) or ``timeout`` (returns the last)."""
    t0 = time.time()
    while True:
        val = fn()
        if val or time.time() - t0 > timeout:
            return val
        time.sleep(interval)


# --------------------------------------------------------------------------- 3D: double-click pick
def _mesh_pixel(img: np.ndarray):
    """A pixel well inside the rendered mesh: the non-background pixel nearest the mask centroid."""
    from scipy.ndimage import binary_erosion
    border = np.concatenate([img[0], img[-1], img[:, 0], img[:, -1]])
    vals, counts = np.unique(border.reshape(-1, 3), axis=0, return_counts=True)
    bg = vals[counts.argmax()].astype(int)
    mask = np.abs(img.astype(int) - bg).max(axis=2) > 25
    inner = binary_erosion(mask, iterations=4)
    if inner.any():
        mask = inner
    ys, xs = np.nonzero(mask)
    if xs.size == 0:
        return None
    cx, cy = xs.mean(), ys.mean()
    k = np.argmin((xs - cx) ** 2 + (ys - cy) ** 2)
    return float(xs[k]) + 0.5, float(ys[k]) + 0.5


def dblclick_view(session, view_id: str):
    """Double-click the mesh of the MeshView whose renderer model id is ``view_id``; returns the pixel."""
    loc = session.page.locator(f".geomlab-mv-{view_id} .jupyter-threejs").first
    session.focus = loc
    session.revive(loc)
    img = session.element_image(loc)
    px = _mesh_pixel(img)
    assert px is not None, f"{session.name}: MeshView {view_id} shows no mesh pixels to double-click"
    box = loc.bounding_box()
    sx = box["width"] / img.shape[1]
    sy = box["height"] / img.shape[0]
    x, y = box["x"] + px[0] * sx, box["y"] + px[1] * sy
    session.page.mouse.move(x, y)
    session.page.mouse.dblclick(x, y)
    return x, y


_JS_VIEW_IDS = """() => [...window.__geomlab_panel.content.node.querySelectorAll('.geomlab-meshview')]
    .map(e => [...e.classList].find(c => c.startsWith('geomlab-mv-'))).filter(c => c)
    .map(c => c.slice('geomlab-mv-'.length))"""


def dblclick_mesh(*, view: str | None = None, watch: str | None = None, expect=None,
                  name="double-click pick"):
    """Interaction: double-click a pickable MeshView on the mesh.

    ``view``: Python expression of the MeshView (e.g. ``"find('TraceWidget').view"``);
    default the first pickable one shown in the notebook.  Checks that the
    kernel receives a Pick on the face the picker hit, at the picked point;
    ``watch`` (an expression) must change; ``expect(session, before, after)``
    adds checks on the :func:`mesh_views` digests.
    """
    def interaction(session):
        before = mesh_views(session)
        by_id = {v["id"]: v for v in before}
        if view is not None:
            vid = kernel_value(session, f"({view}).renderer.model_id")
        else:
            shown = [i for i in session.page.evaluate(_JS_VIEW_IDS) if by_id.get(i, {}).get("pickable")]
            assert shown, f"{session.name}: no pickable MeshView is shown"
            vid = shown[0]
        assert vid in by_id and by_id[vid]["pickable"], f"{session.name}: MeshView {view} is not pickable"
        target = by_id[vid]
        watched0 = kernel_value(session, watch) if watch else None
        dblclick_view(session, target["id"])

        def picked():
            now = {v["id"]: v for v in mesh_views(session)}
            v = now.get(target["id"])
            return now if v and v["pick"] and v["pick"] != target["pick"] else None

        after = wait_until(picked)
        assert after, f"{session.name}: double-click on MeshView {target['id']} did not reach the kernel"
        v = after[target["id"]]
        p = v["pick"]
        assert 0 <= p["face"] < v["n_faces"] and p["face"] == v["picker_face"], p
        assert abs(sum(p["bary"]) - 1) < 1e-9 and min(p["bary"]) >= 0, p
        # the picker's 3D point lies in the triangle F[faceIndex]: faceIndex maps to F's face
        err = np.linalg.norm(np.subtract(p["pos"], v["picker_point"]))
        assert err < 1e-4 * v["diag"] + 1e-6, (f"{session.name}: picked point {v['picker_point']} is "
                                               f"{err:.3g} away from face {p['face']}")
        if watch:
            assert wait_until(lambda: kernel_value(session, watch) != watched0, 5), \
                f"{session.name}: the pick did not change {watch} ({watched0})"
        if expect is not None:
            expect(session, by_id, after)
    interaction.__name__ = name
    return interaction


def some_view_changed(*fields):
    """``expect`` for :func:`dblclick_mesh`/:func:`drag_slider`: some MeshView's fields changed."""
    def expect(session, before, after):
        changed = [i for i, a in after.items() if i in before and
                   any(a[f] != before[i][f] for f in fields)]
        assert changed, f"{session.name}: no MeshView changed its {'/'.join(fields)} after the interaction"
    return expect


# --------------------------------------------------------------------------- ipywidgets slider
def slider_locator(session, description=None, index=0):
    sel = f"{session._panel_sel} .widget-slider"
    loc = session.page.locator(sel)
    if description is not None:
        exact = re.compile(rf"^\s*{re.escape(description)}\s*$")
        loc = loc.filter(has=session.page.locator(".widget-label", has_text=exact))
    return loc.nth(index)


def drag_slider(*, description=None, index=0, fraction=0.35, watch=None, expect=None,
                name="drag slider"):
    """Interaction: drag the handle of a slider (label ``description``) by ``fraction`` of its track.

    ``watch``: a Python expression (notebook namespace) whose value must change.
    ``expect(session, before, after)`` gets :func:`mesh_views` digests; use
    ``some_view_changed("colors", "V")`` for "the mesh colours or positions change".
    """
    def interaction(session):
        sl = slider_locator(session, description, index)
        assert sl.count() == 1, f"{session.name}: no slider {description or ''}#{index}"
        session.focus = sl
        sl.scroll_into_view_if_needed()
        handle = sl.locator(".noUi-handle").first
        track = sl.locator(".noUi-base, .noUi-target").first
        readout = sl.locator(".widget-readout").first
        value0 = readout.text_content() if readout.count() else None
        watched0 = kernel_value(session, watch) if watch else None
        before = {v["id"]: v for v in mesh_views(session)}
        hb, tb = handle.bounding_box(), track.bounding_box()
        x0, y0 = hb["x"] + hb["width"] / 2, hb["y"] + hb["height"] / 2
        dx = fraction * tb["width"]
        if x0 + dx > tb["x"] + tb["width"]:
            dx = -dx
        session.page.mouse.move(x0, y0)
        session.page.mouse.down()
        session.page.mouse.move(x0 + dx / 2, y0, steps=4)
        session.page.mouse.move(x0 + dx, y0, steps=4)
        session.page.mouse.up()
        if readout.count():
            assert wait_until(lambda: readout.text_content() != value0, 3), \
                f"{session.name}: the slider readout did not change ({value0})"
        if watch:
            changed = wait_until(lambda: kernel_value(session, watch) != watched0, 8)
            assert changed, f"{session.name}: dragging slider {description!r} did not change {watch}"
        if expect is not None:
            after = wait_until(lambda: _changed_views(session, before), 8) or \
                {v["id"]: v for v in mesh_views(session)}
            expect(session, before, after)
    interaction.__name__ = name
    return interaction


def choose_dropdown(*, description, watch=None, expect=None, name="choose a dropdown option"):
    """Interaction: pick another option of the ipywidgets Dropdown labelled ``description``.

    The ``<select>`` gets the browser's own input/change events (``select_option``);
    ``watch`` must change in the kernel, ``expect`` as in :func:`drag_slider`.
    """
    def interaction(session):
        exact = re.compile(rf"^\s*{re.escape(description)}\s*$")
        box = session.page.locator(f"{session._panel_sel} .widget-dropdown").filter(
            has=session.page.locator(".widget-label", has_text=exact))
        assert box.count() >= 1, f"{session.name}: no dropdown {description!r}"
        select = box.first.locator("select")
        session.focus = select
        select.scroll_into_view_if_needed()
        options = select.locator("option").all_text_contents()
        current = select.evaluate("s => s.selectedIndex")
        assert len(options) > 1, f"{session.name}: dropdown {description!r} has a single option"
        target = 1 if current != 1 else 0
        before = {v["id"]: v for v in mesh_views(session)} if expect else None
        watched0 = kernel_value(session, watch) if watch else None
        select.click()
        select.select_option(index=target)
        session.page.keyboard.press("Escape")
        if watch:
            assert wait_until(lambda: kernel_value(session, watch) != watched0, 10), \
                f"{session.name}: choosing {options[target]!r} in {description!r} did not change {watch}"
        if expect is not None:
            after = wait_until(lambda: _changed_views(session, before), 10) or \
                {v["id"]: v for v in mesh_views(session)}
            expect(session, before, after)
    interaction.__name__ = name
    return interaction


def _changed_views(session, before):
    now = {v["id"]: v for v in mesh_views(session)}
    keys = ("V", "colors", "scalars", "overlays")
    return now if any(i in before and any(v[k] != before[i][k] for k in keys) for i, v in now.items()) else None


# --------------------------------------------------------------------------- ipympl figures
_FIG_PROBE = r'''
import json, numpy as np
g = {**ns, 'find': find}
fig = eval(FIG, g)
ax = eval(AX, g) if AX else fig.axes[0]
pt = np.asarray(eval(PT, g), dtype=float).reshape(2)
x, y = ax.transData.transform(pt)
W, H = fig.bbox.width, fig.bbox.height
cls = "geomlab-fig-" + str(id(fig))
fig.canvas.add_class(cls)
print(json.dumps({"fx": float(x / W), "fy": float(1 - y / H), "cls": cls}))
'''


def drag_mpl_point(*, fig: str, point: str, watch: str, ax: str | None = None,
                   delta=(40, -30), steps=8, expect=None, name="drag figure point"):
    """Interaction: drag the data point ``point`` of the ipympl figure ``fig`` by ``delta`` pixels.

    ``fig``, ``ax``, ``point`` and ``watch`` are Python expressions evaluated in
    the notebook's namespace (e.g. ``"editor.fig"``, ``"editor.P[2]"``,
    ``"editor.P"``).  Asserts that ``watch`` changed in the kernel, then calls
    ``expect(session, before, after)`` with its values.
    """
    def interaction(session):
        src = (_FIG_PROBE.replace("FIG", repr(fig)).replace("AX", repr(ax) if ax else "None")
               .replace("PT", repr(point)))
        info = session.python_json(_exec_probe(src))
        before = kernel_value(session, watch)
        fig_loc = session.page.locator(f".{info['cls']}").first
        fig_loc.wait_for(timeout=10_000)
        canvas = fig_loc.locator("canvas").last            # ipympl's top (event) canvas
        session.focus = canvas
        canvas.scroll_into_view_if_needed()
        box = canvas.bounding_box()
        x, y = box["x"] + info["fx"] * box["width"], box["y"] + info["fy"] * box["height"]
        m = session.page.mouse
        m.move(x, y)
        time.sleep(0.2)
        m.down()
        for k in range(1, steps + 1):
            m.move(x + delta[0] * k / steps, y + delta[1] * k / steps)
            time.sleep(0.05)
        m.up()
        after = wait_until(lambda: (lambda v: v if v != before else None)(kernel_value(session, watch)), 8)
        assert after is not None, f"{session.name}: dragging {point} did not change {watch} in the kernel"
        if expect is not None:
            expect(session, before, after)
    interaction.__name__ = name
    return interaction


# --------------------------------------------------------------------------- the registry
def _fixture_pick_expect(session, before, after):
    # the fixture's callback appended the Pick to `picks`, and the view shows the distance to it
    picks = kernel_value(session, "[(p.face, p.position.tolist()) for p in picks]")
    assert len(picks) >= 1, "fixture: pick callback was not called"
    pos = np.asarray(picks[-1][1])
    assert abs(np.linalg.norm(pos) - 1) < 0.05, f"fixture: picked point {pos} is not on the unit sphere"
    some_view_changed("scalars")(session, before, after)


def _fixture_drag_expect(session, before, after):
    moved = np.linalg.norm(np.subtract(after, before), axis=1)
    assert moved[1] > 0.02 and moved[0] == 0 and moved[2] == 0, f"fixture: moved {moved}"


INTERACTIONS: dict[str, list] = {
    "01-shape-representation.ipynb": [
        drag_slider(description="level c",
                    watch="[find('ImplicitExplorer').level, find('ImplicitExplorer').inside_area]",
                    name="level slider moves the level set"),
    ],
    "02-meshes.ipynb": [
        dblclick_mesh(view="find('EditingPlayground').view",
                      watch="[find('EditingPlayground').element, find('EditingPlayground').message]",
                      name="dblclick selects an element to edit"),
        dblclick_mesh(view="find('HalfEdgeStepper').view", watch="find('HalfEdgeStepper').history",
                      expect=some_view_changed("overlays"), name="dblclick jumps to a half-edge"),
    ],
    "03-normal-estimation.ipynb": [
        drag_slider(description="k", watch="[find('NormalExplorer').k, find('NormalExplorer').mean_error_deg]",
                    name="k slider re-estimates the normals"),
    ],
    "04-surface-reconstruction.ipynb": [
        drag_slider(description="level",
                    watch="[find('MarchingSquaresExplorer').level, find('MarchingSquaresExplorer').V.tolist()]",
                    name="level slider re-runs marching squares"),
    ],
    "05-curves.ipynb": [
        drag_slider(description="t", watch="[explorer.t, explorer.point.tolist(), explorer.view.n_redraws]",
                    name="t slider moves the point"),
        drag_slider(description="secant h", watch="[explorer.h, explorer.secant_point.tolist()]",
                    name="h slider moves the secant"),
    ],
    "06-discrete-curves.ipynb": [
        drag_mpl_point(fig="editor.view.fig", ax="editor.ax", point="editor.P[0]", watch="editor.P.tolist()",
                       name="drag a polygon vertex"),
    ],
    "07-surfaces.ipynb": [
        drag_slider(description="u", fraction=0.2,
                    watch="[find('SurfaceExplorer').u, find('SurfaceExplorer').point.tolist()]",
                    expect=some_view_changed("overlays"), name="u slider moves the frame on the surface"),
    ],
    "10-smoothing.ipynb": [
        drag_slider(description="iterations", fraction=0.1,
                    watch="float(abs(find('SmoothingWidget').current_V).sum())",
                    expect=some_view_changed("V", "colors"), name="iterations slider smooths the mesh"),
    ],
    "11-parametrization.ipynb": [
        choose_dropdown(description="method",
                        watch="[find('ParametrizationWidget').method, find('ParametrizationWidget').UV.tolist()]",
                        expect=some_view_changed("colors"), name="method dropdown re-parametrizes"),
    ],
    "12-deformation.ipynb": [
        drag_slider(description="tz", fraction=0.2,
                    watch="[find('DeformationWidget').params['tz'], float(abs(find('DeformationWidget').X).sum())]",
                    expect=some_view_changed("V"), name="tz slider deforms the mesh"),
    ],
    "13-splines.ipynb": [
        drag_mpl_point(fig="find('SplineEditor').fig", ax="find('SplineEditor').ax",
                       point="find('SplineEditor').P[2]", watch="find('SplineEditor').P.tolist()",
                       name="drag a control point"),
    ],
    "14-geodesics.ipynb": [
        dblclick_mesh(view="find('TraceWidget').view",
                      watch="[find('TraceWidget').start.face, list(find('TraceWidget').start.bary)]",
                      expect=some_view_changed("overlays"), name="dblclick moves the trace start"),
    ],
    "15-computational-geodesics.ipynb": [
        dblclick_mesh(view="find('GeodesicWidget').view", watch="len(find('GeodesicWidget').sources)",
                      expect=some_view_changed("scalars"), name="dblclick adds a geodesic source"),
    ],
    "16-vector-graphics.ipynb": [
        dblclick_mesh(view="find('VectorGraphicsWidget').view",
                      watch="[(p.face, list(p.bary)) for p in find('VectorGraphicsWidget').points]",
                      name="dblclick adds a control point"),
    ],
    "fixture-meshview.ipynb": [
        dblclick_mesh(expect=_fixture_pick_expect, name="dblclick places a source"),
        drag_slider(description="blend", expect=some_view_changed("colors"), name="slider recolours"),
    ],
    "fixture-mpl-drag.ipynb": [
        drag_mpl_point(fig="fig", point="P[1]", watch="P.tolist()", expect=_fixture_drag_expect,
                       name="drag a point"),
    ],
}


def for_notebook(name: str) -> list:
    """The interactions registered for notebook file ``name`` (possibly none)."""
    return INTERACTIONS.get(name, [])
