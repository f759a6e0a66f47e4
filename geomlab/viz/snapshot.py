"""Static pictures of the 3D views: a PNG beside the live pythreejs widget.

A pythreejs view is stored in a notebook only as widget state, so every front
end without the widget (nbconvert HTML, GitHub's preview, nbviewer, a book)
shows nothing where the mesh should be.  This module renders a
:class:`~geomlab.viz.MeshView` in Python -- numpy z-buffer rasterization, no
browser, no GPU -- with the view's camera, colours, shading, light, wireframe
and overlays, and puts the picture as ``image/png`` into the MIME bundle of the
display, beside ``application/vnd.jupyter.widget-view+json``.  A front end
with the widget manager shows the live widget; one without it shows the PNG.

The picture is made **once, when the view is displayed** (an IPython
``image/png`` formatter registered for ``ipywidgets.Box``, so every widget of
``geomlab.widgets`` that contains a MeshView gets one too); the in-place
updates of the live widget never touch this module.  Cost, measured in CPU time
for a 600 x 420 view with 2 x 2 supersampling: 120 ms (1 280 faces), 170 ms
(14 k), 205 ms (25 k faces), 350 ms with the wireframe of 25 k faces drawn, plus
12-15 ms for the PNG (45-110 kB) -- once per display; an ``update_scalars`` of the
live widget stays at 1-4 ms.

Set ``GEOMLAB_SNAPSHOTS=0`` to switch the pictures off.

Rendering model (what three.js does for the MeshView's material): per-pixel
Gouraud-interpolated vertex colours times ``ambient + diffuse * max(0, n.l)``
(ambient 0.45, directional 0.65 from the light attached to the camera at
(1, 2, 3)), double-sided (the normal is flipped on back faces), flat or smooth
normals; lines are one pixel wide and depth-tested with a small offset (the
mesh's ``polygonOffset``), points are squares of ``size * height / (2 depth)``
pixels (three.js' size attenuation).
"""
from __future__ import annotations

import base64
import io
import os
import weakref

import numpy as np

from .._triangle_geometry import vertex_normals

__all__ = ["render", "to_png", "png", "views_in", "widget_png", "install_formatter", "enabled", "LIVE_VIEWS"]

#: every live :class:`~geomlab.viz.MeshView` (weak references; it is ``MeshView.instances``): the
#: views :func:`views_in` looks for inside a displayed widget.  Kept here so that this module needs
#: not import :mod:`geomlab.viz.mesh_view` (which imports this one).
LIVE_VIEWS: "weakref.WeakSet" = weakref.WeakSet()

_AMBIENT, _DIFFUSE = 0.45, 0.65
_LIGHT_OFFSET = np.array([1.0, 2.0, 3.0])      # the DirectionalLight's position in camera coordinates


def enabled() -> bool:
    """False when ``GEOMLAB_SNAPSHOTS`` is ``0``/``false``/``no``/``off``."""
    return os.environ.get("GEOMLAB_SNAPSHOTS", "1").strip().lower() not in ("0", "false", "no", "off")


# --------------------------------------------------------------------------- colours and camera
def _rgb(color) -> np.ndarray:
    """'#rrggbb' / '#rgb' / a CSS name matplotlib knows -> (3,) float in [0, 1]."""
    if isinstance(color, str) and color.startswith("#") and len(color) in (4, 7):
        h = color[1:]
        if len(h) == 3:
            h = "".join(c * 2 for c in h)
        return np.array([int(h[i:i + 2], 16) for i in (0, 2, 4)], dtype=float) / 255.0
    from matplotlib.colors import to_rgb
    return np.array(to_rgb(color), dtype=float)


def _rotation(q) -> np.ndarray:
    """Rotation matrix of the unit quaternion (x, y, z, w) (columns: the camera's axes in the world)."""
    x, y, z, w = np.asarray(q, dtype=float) / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


class _Camera:
    """three.js PerspectiveCamera: world -> camera coordinates -> pixels of a (H, W) image."""

    def __init__(self, cam, W, H):
        self.eye = np.asarray(cam.position, dtype=float)
        self.R = _rotation(cam.quaternion)
        self.W, self.H = W, H
        self.f = 1.0 / np.tan(np.radians(float(cam.fov)) / 2)
        self.aspect = W / H
        self.near = max(float(cam.near), 1e-9)

    def to_camera(self, P):
        return (np.asarray(P, dtype=float) - self.eye) @ self.R       # rows: R^T (p - eye)

    def project(self, Pc):
        """Camera coordinates (k, 3) -> pixel x, pixel y, depth (positive in front)."""
        depth = -Pc[:, 2]
        d = np.where(depth > self.near, depth, np.nan)
        x = (self.f / self.aspect * Pc[:, 0] / d + 1) * 0.5 * self.W
        y = (1 - self.f * Pc[:, 1] / d) * 0.5 * self.H
        return x, y, depth


# --------------------------------------------------------------------------- rasterization
def _triangles(img, zinv, cam, V, F, colors, normals_v, flat, light_dir):
    """Z-buffered, perspective-correct triangle fill; writes ``img`` (H, W, 3) and ``zinv`` (H, W).

    Scanline spans: for every (triangle, pixel row) the covered pixel interval is
    computed exactly, so only covered pixels become candidates; ``1/depth`` and
    ``barycentric/depth`` are affine on the screen (perspective-correct
    interpolation); the z-buffer keeps the largest ``1/depth`` (``np.maximum.at``).
    """
    H, W = zinv.shape
    x, y, depth = cam.project(cam.to_camera(V))
    X, Y, Z = x[F], y[F], depth[F]                                       # (m, 3) each
    ok = np.all(np.isfinite(X) & np.isfinite(Y), axis=1)
    with np.errstate(invalid="ignore"):
        area = (X[:, 1] - X[:, 0]) * (Y[:, 2] - Y[:, 0]) - (X[:, 2] - X[:, 0]) * (Y[:, 1] - Y[:, 0])
        ok &= np.abs(area) > 1e-9
        ok &= (np.max(X, axis=1) >= 0) & (np.min(X, axis=1) <= W) & (np.max(Y, axis=1) >= 0) & (np.min(Y, axis=1) <= H)
    idx = np.flatnonzero(ok)
    if idx.size == 0:
        return
    X, Y, Z, area, Fi = X[idx], Y[idx], Z[idx], area[idx], F[idx]
    # barycentric b_i(px, py) = A[:, i] + Bx[:, i] px + By[:, i] py  (edge functions / area)
    j, k = [1, 2, 0], [2, 0, 1]
    A = (X[:, j] * Y[:, k] - X[:, k] * Y[:, j]) / area[:, None]
    Bx = (Y[:, j] - Y[:, k]) / area[:, None]
    By = (X[:, k] - X[:, j]) / area[:, None]
    # rows of pixel centres covered by each triangle
    r0 = np.clip(np.ceil(Y.min(axis=1) - 0.5), 0, H - 1).astype(np.int64)
    r1 = np.clip(np.floor(Y.max(axis=1) - 0.5), -1, H - 1).astype(np.int64)
    nr = np.maximum(r1 - r0 + 1, 0)
    t = np.repeat(np.arange(idx.size), nr)
    cy = (r0[t] + (np.arange(t.size) - np.repeat(np.cumsum(nr) - nr, nr))) + 0.5
    # on a row, b_i >= 0 is a half-line in x: intersect the three
    c0 = A[t] + By[t] * cy[:, None]                                      # b_i = c0_i + Bx_i px
    bx = Bx[t]
    with np.errstate(divide="ignore", invalid="ignore"):
        bound = -c0 / bx
    lo = np.max(np.where(bx > 0, bound, -np.inf), axis=1)
    hi = np.min(np.where(bx < 0, bound, np.inf), axis=1)
    inside_row = np.all((bx != 0) | (c0 >= 0), axis=1)
    lo = np.where(inside_row, lo, np.inf)
    p0 = np.clip(np.ceil(lo - 0.5 - 1e-9), 0, W).astype(np.int64)
    p1 = np.clip(np.floor(hi - 0.5 + 1e-9), -1, W - 1).astype(np.int64)
    npx = np.maximum(p1 - p0 + 1, 0)
    row = np.repeat(np.arange(t.size), npx)
    px = p0[row] + (np.arange(row.size) - np.repeat(np.cumsum(npx) - npx, npx))
    py = (cy[row] - 0.5).astype(np.int64)
    tt = t[row]
    # lit colour of every corner (per-vertex lighting, as Gouraud shading): the normal of a back face flips
    if flat:
        Vf = V[Fi]
        n = np.cross(Vf[:, 1] - Vf[:, 0], Vf[:, 2] - Vf[:, 0])[:, None, :]
    else:
        n = normals_v[Fi]
    # screen y points down: a triangle counter-clockwise for the camera has area < 0 here
    ndl = (n @ light_dir) * np.where(area < 0, 1.0, -1.0)[:, None]        # three.js DoubleSide
    nn = np.linalg.norm(n, axis=2)
    ndl = np.divide(ndl, nn, out=np.zeros_like(ndl), where=nn > 0)
    lit = colors[Fi] * (_AMBIENT + _DIFFUSE * np.maximum(ndl, 0.0))[:, :, None]   # (m, 3 corners, rgb)
    # affine coefficients [1, x, y] of 1/depth and of sum_i (b_i / Z_i) lit_i: (m, 4, 3)
    U = 1.0 / Z
    L = np.stack([A * U, Bx * U, By * U], axis=2)                        # (m, corner, [1, x, y])
    Kz = np.ascontiguousarray(L.sum(axis=1))                             # (m, 3): 1/depth
    Kc = np.ascontiguousarray(np.einsum("mic,mij->mcj", lit, L).reshape(-1, 9), dtype=np.float32)  # (m, rgb x 3)
    cx = (px + 0.5).astype(np.float32)
    cyy = (py + 0.5).astype(np.float32)
    Z3 = np.take(Kz, tt, axis=0)
    iz = Z3[:, 0] + Z3[:, 1] * cx + Z3[:, 2] * cyy
    pix = py * W + px
    zb = zinv.reshape(-1)
    np.maximum.at(zb, pix, iz)
    win = np.flatnonzero(iz >= zb[pix])
    if win.size == 0:
        return
    C = np.take(Kc, tt[win], axis=0).reshape(-1, 3, 3)
    xw, yw = cx[win, None], cyy[win, None]
    col = (C[:, :, 0] + C[:, :, 1] * xw + C[:, :, 2] * yw) / iz[win, None].astype(np.float32)
    img.reshape(-1, 3)[pix[win]] = np.clip(col, 0.0, 1.0)


def _depth_test(zinv, px, py, depth, tol):
    """Samples in front of the surface (within ``tol`` in depth: the mesh's polygon offset)."""
    H, W = zinv.shape
    ok = (px >= 0) & (px < W) & (py >= 0) & (py < H) & np.isfinite(depth)
    px, py, depth = px[ok], py[ok], depth[ok]
    zs = zinv[py, px]
    surface = np.divide(1.0, zs, out=np.full_like(zs, np.inf), where=zs > 0)
    vis = depth <= surface + tol
    return px[vis], py[vis]


def _segments(img, zinv, cam, A, B, rgb, tol, width):
    """Depth-tested lines ``A[i] -- B[i]`` of about ``width`` pixels."""
    if len(A) == 0:
        return
    xa, ya, da = cam.project(cam.to_camera(A))
    xb, yb, db = cam.project(cam.to_camera(B))
    ok = np.isfinite(xa) & np.isfinite(xb)
    xa, ya, da, xb, yb, db = xa[ok], ya[ok], da[ok], xb[ok], yb[ok], db[ok]
    n = np.clip(np.ceil(np.hypot(xb - xa, yb - ya)), 1, 4 * max(zinv.shape)).astype(np.int64) + 1
    seg = np.repeat(np.arange(n.size), n)
    s = (np.arange(seg.size) - np.repeat(np.cumsum(n) - n, n)) / (n[seg] - 1)
    x = xa[seg] + s * (xb - xa)[seg]
    y = ya[seg] + s * (yb - ya)[seg]
    depth = 1.0 / ((1 - s) / da[seg] + s / db[seg])                   # 1/depth is linear on the screen
    r = max(width / 2.0, 0.5)
    k = int(np.ceil(r))
    offs = [(i, j) for i in range(-k, k + 1) for j in range(-k, k + 1) if i * i + j * j <= r * r + 1e-9] or [(0, 0)]
    for i, j in offs:
        px, py = _depth_test(zinv, np.floor(x).astype(np.int64) + i, np.floor(y).astype(np.int64) + j, depth, tol)
        img[py, px] = rgb


def _points(img, zinv, cam, P, rgb, size, tol):
    """Squares of three.js' attenuated point size ``size * (H / 2) / depth`` pixels."""
    if len(P) == 0:
        return
    H, W = zinv.shape
    x, y, depth = cam.project(cam.to_camera(P))
    ok = np.isfinite(x) & (x >= 0) & (x < W) & (y >= 0) & (y < H)
    x, y, depth = x[ok], y[ok], depth[ok]
    zs = zinv[y.astype(np.int64), x.astype(np.int64)]
    surface = np.divide(1.0, zs, out=np.full_like(zs, np.inf), where=zs > 0)
    half = np.clip(size * H / 2 / depth / 2, 0.5, 64)
    for p in np.flatnonzero(depth <= surface + tol):             # the centre is in front of the surface
        h = half[p]
        xs = slice(max(int(np.floor(x[p] - h)), 0), min(int(np.ceil(x[p] + h)), W))
        ys = slice(max(int(np.floor(y[p] - h)), 0), min(int(np.ceil(y[p] + h)), H))
        img[ys, xs] = rgb


def render(view, *, supersample: int = 2) -> np.ndarray:
    """Render ``view`` (a :class:`~geomlab.viz.MeshView`) as it is now; (height, width, 3) uint8.

    Parameters
    ----------
    view : MeshView
    supersample : int
        Each pixel is the mean of ``supersample**2`` samples (antialiasing).

    Examples
    --------
    >>> from geomlab import meshgen
    >>> from geomlab.viz import MeshView
    >>> V, F = meshgen.icosphere(2)
    >>> img = render(MeshView(V, F, scalars=V[:, 2], width=120, height=90))
    >>> img.shape, img.dtype
    ((90, 120, 3), dtype('uint8'))
    """
    s = int(supersample)
    W0, H0 = int(view.renderer.width), int(view.renderer.height)
    W, H = W0 * s, H0 * s
    cam = _Camera(view.camera, W, H)
    bg = _rgb(view.scene.background or "#ffffff")
    img = np.empty((H, W, 3))
    img[:] = bg
    zinv = np.zeros((H, W))
    V, F = np.asarray(view.V, dtype=float), np.asarray(view.F)
    light = cam.eye + cam.R @ _LIGHT_OFFSET                       # the light is a child of the camera
    light_dir = light / max(np.linalg.norm(light), 1e-300)       # towards the light from its target (origin)
    flat = view.shading == "flat"
    Nv = None if flat else vertex_normals(V, F, weighting="area")
    if view.mesh.visible:
        _triangles(img, zinv, cam, V, F, np.asarray(view.colors, dtype=float), Nv, flat, light_dir)
    diag = float(np.linalg.norm(V.max(axis=0) - V.min(axis=0))) or 1.0
    tol = 4e-3 * diag
    if view.wire.visible:
        E = view.edges
        _segments(img, zinv, cam, V[E[:, 0]], V[E[:, 1]], _rgb(view.wire.material.color), tol, s)
    for ov in view.overlays.values():
        obj = ov["object"]
        if not obj.visible:
            continue
        P = np.asarray(obj.geometry.attributes["position"].array, dtype=float).reshape(-1, 3)
        rgb = _rgb(obj.material.color)
        if ov["kind"] == "points":
            _points(img, zinv, cam, P, rgb, float(obj.material.size), tol)
        elif ov["kind"] == "polyline":
            _segments(img, zinv, cam, P[:-1], P[1:], rgb, tol, 1.5 * s)
        else:                                                     # segments, vectors: pairs
            _segments(img, zinv, cam, P[0::2], P[1::2], rgb, tol, 1.5 * s)
    img = img.reshape(H0, s, W0, s, 3).mean(axis=(1, 3))
    return np.round(img * 255).astype(np.uint8)


def to_png(img) -> bytes:
    """Encode an (h, w, 3) uint8 image as PNG bytes (Pillow, which matplotlib depends on)."""
    from PIL import Image
    buf = io.BytesIO()
    Image.fromarray(np.ascontiguousarray(img)).save(buf, format="PNG", compress_level=4)
    return buf.getvalue()


def png(view) -> str:
    """:func:`render` ``(view)`` as base64-encoded PNG (the form of ``image/png`` in a MIME bundle)."""
    return base64.b64encode(to_png(render(view))).decode("ascii")


# --------------------------------------------------------------------------- widgets and IPython
def views_in(widget) -> list:
    """The MeshViews whose widget (or renderer) is ``widget`` or inside it, in display order."""
    by_id = {}
    for v in list(LIVE_VIEWS):
        by_id[id(v.widget)] = v
        by_id[id(v.renderer)] = v
    found, stack, seen = [], [widget], set()
    while stack:
        w = stack.pop(0)
        if id(w) in seen:
            continue
        seen.add(id(w))
        v = by_id.get(id(w))
        if v is not None:
            if v not in found:
                found.append(v)
            continue
        layout = getattr(w, "layout", None)
        if layout is not None and getattr(layout, "display", None) == "none":
            continue
        stack[0:0] = list(getattr(w, "children", ()) or ())
    return found


def widget_png(widget):
    """PNG of the 3D views inside ``widget`` (side by side), or None when it has none."""
    views = views_in(widget)
    if not views:
        return None
    imgs = [render(v) for v in views]
    if len(imgs) == 1:
        return to_png(imgs[0])
    gap = 8
    h = max(i.shape[0] for i in imgs)
    w = sum(i.shape[1] for i in imgs) + gap * (len(imgs) - 1)
    out = np.full((h, w, 3), 255, dtype=np.uint8)
    x = 0
    for i in imgs:
        out[:i.shape[0], x:x + i.shape[1]] = i
        x += i.shape[1] + gap
    return to_png(out)


def view_alt(view) -> str:
    """Alt text of the static picture of one MeshView: what is drawn (mesh size, colouring, overlays)."""
    nv, nf = len(view.V), len(view.F)
    text = f"3D view of a triangle mesh with {nv} vertices and {nf} faces"
    if getattr(view, "scalars", None) is not None:
        text += (f", coloured by a per-vertex value from {view.vmin:.3g} to {view.vmax:.3g} "
                 f"({view.cmap} colour map)")
    if getattr(view, "wireframe", False):
        text += ", edges drawn"
    names = [f"{ov['kind']} '{name}'" for name, ov in getattr(view, "overlays", {}).items()]
    if names:
        text += "; overlays: " + ", ".join(names)
    return text + "."


def widget_alt(widget):
    """Alt text of :func:`widget_png` ``(widget)`` (the views side by side, left to right), or None."""
    views = views_in(widget)
    if not views:
        return None
    if len(views) == 1:
        return view_alt(views[0])
    return f"{len(views)} 3D views side by side, left to right: " + " ".join(view_alt(v) for v in views)


def _formatter(widget):
    if not enabled():
        return None
    try:
        data = widget_png(widget)
        if data is None:
            return None
        # (data, metadata): the alt text travels in the output metadata (geomlab.site puts it on the <img>)
        return base64.b64encode(data).decode("ascii"), {"alt": widget_alt(widget)}
    except Exception as exc:            # a picture must never break the live notebook
        import warnings
        warnings.warn(f"geomlab: no static picture of this 3D view ({type(exc).__name__}: {exc})",
                      RuntimeWarning, stacklevel=2)
        return None


def install_formatter(shell=None) -> bool:
    """Register the ``image/png`` formatter for ``ipywidgets.Box`` on the IPython ``shell`` (default: the
    running one).  Idempotent; False when there is no IPython shell (plain Python, the tests)."""
    if shell is None:
        try:
            from IPython import get_ipython
        except ImportError:
            return False
        shell = get_ipython()
    if shell is None:
        return False
    import ipywidgets as W
    shell.display_formatter.formatters["image/png"].for_type(W.Box, _formatter)
    return True
