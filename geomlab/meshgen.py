"""Deterministic mesh generators: the shapes used throughout the course (§1, §2).

Every generator returns ``(V, F)`` with ``V`` an (n, 3) float64 array and
``F`` an (m, 3) int64 array, triangles counter-clockwise seen from outside
(outward normals) wherever the surface is orientable.  The topology of each
output is documented (Euler characteristic :math:`\\chi = v - e + f`, genus,
number of boundary loops) and checked by ``tests/test_meshgen.py``.

========================== ====== ===== ========= =========== ===========
generator                   chi   genus boundary  orientable  manifold
========================== ====== ===== ========= =========== ===========
icosphere                     2     0       0        yes         yes
uv_sphere                     2     0       0        yes         yes
torus                         0     1       0        yes         yes
genus2                       -2     2       0        yes         yes
cube                          2     0       0        yes         yes
disk                          1     0       1        yes         yes
hemisphere                    1     0       1        yes         yes
mobius                        0     -       1        no          yes
bumpy_sphere                  2     0       0        yes         yes
noisy_scan (hole=False)       2     0       0        yes         yes
noisy_scan (hole=True)        1     0       1        yes         yes
defect_nonmanifold_edge       1     -       -        -           no (edge)
defect_nonmanifold_vertex     3     -       0        yes         no (vertex)
defect_flipped_face           2     0       0        no (1 face) yes
defect_hole                   1     0       1        yes         yes
defect_seam                   1     0       1        yes         yes
========================== ====== ===== ========= =========== ===========

For a closed orientable surface :math:`\\chi = 2 - 2g`; with :math:`b`
boundary loops :math:`\\chi = 2 - 2g - b` (Euler–Poincaré, course notes §2.1.8).
"""
from __future__ import annotations

import numpy as np

from ._triangle_geometry import vertex_normals
from ._validate import as_nonnegative_int, as_positive

__all__ = [
    "icosphere", "uv_sphere", "torus", "genus2", "cube", "disk", "hemisphere",
    "mobius", "bumpy_sphere", "noisy_scan", "scan_points", "scan_surface",
    "defect_nonmanifold_edge", "defect_nonmanifold_vertex", "defect_flipped_face",
    "defect_hole", "defect_seam",
]


def _out(V, F):
    return np.ascontiguousarray(V, dtype=np.float64), np.ascontiguousarray(F, dtype=np.int64)


def grid_faces(n_rows, n_cols, *, wrap_cols=False, wrap_rows=False):
    """Two triangles per cell of an ``n_rows x n_cols`` vertex grid (index ``i*n_cols + j``).

    Cell ``(i, j)`` spans rows ``i, i+1`` and columns ``j, j+1``; the
    triangles are CCW when row index grows along ``v`` and column index along
    ``u`` with ``s_u x s_v`` pointing outward.  Shared by the generators here and by
    the parametric grids of :mod:`geomlab.parametric` (§1.2); not in ``__all__``.

    Parameters
    ----------
    n_rows, n_cols : int
        Grid size in vertices.
    wrap_cols, wrap_rows : bool, keyword-only
        Join the last column (row) to the first one (a closed direction).

    Returns
    -------
    F : (2 * cells, 3) int64
    """
    ni = n_rows if wrap_rows else n_rows - 1
    nj = n_cols if wrap_cols else n_cols - 1
    i, j = np.meshgrid(np.arange(ni), np.arange(nj), indexing="ij")
    i, j = i.ravel(), j.ravel()
    i1, j1 = (i + 1) % n_rows, (j + 1) % n_cols
    a, b, c, d = i * n_cols + j, i * n_cols + j1, i1 * n_cols + j1, i1 * n_cols + j
    return np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)]).astype(np.int64)


# ----------------------------------------------------------------------------- spheres

_ICO_PHI = (1.0 + 5.0 ** 0.5) / 2.0


def _icosahedron():
    p = _ICO_PHI
    V = np.array([[-1, p, 0], [1, p, 0], [-1, -p, 0], [1, -p, 0],
                  [0, -1, p], [0, 1, p], [0, -1, -p], [0, 1, -p],
                  [p, 0, -1], [p, 0, 1], [-p, 0, -1], [-p, 0, 1]], dtype=float)
    F = np.array([[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11],
                  [1, 5, 9], [5, 11, 4], [11, 10, 2], [10, 7, 6], [7, 1, 8],
                  [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8], [3, 8, 9],
                  [4, 9, 5], [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1]], dtype=np.int64)
    return V / np.linalg.norm(V, axis=1, keepdims=True), F


def _subdivide_midpoint(V, F):
    """Split every triangle into four at edge midpoints (shared midpoints, CCW kept)."""
    E = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
    Es = np.sort(E, axis=1)
    uniq, inv = np.unique(Es, axis=0, return_inverse=True)
    inv = inv.ravel()
    mid = V.shape[0] + inv.reshape(3, -1).T          # (m, 3): midpoints of edges 01, 12, 20
    Vn = np.concatenate([V, 0.5 * (V[uniq[:, 0]] + V[uniq[:, 1]])])
    a, b, c = F.T
    ab, bc, ca = mid.T
    Fn = np.concatenate([np.stack([a, ab, ca], 1), np.stack([ab, b, bc], 1),
                         np.stack([ca, bc, c], 1), np.stack([ab, bc, ca], 1)])
    return Vn, Fn


def icosphere(subdivisions: int = 3, *, radius: float = 1.0):
    """Icosphere: a subdivided icosahedron projected onto a sphere (§2.1).

    Parameters
    ----------
    subdivisions : int, >= 0
        Number of 1-to-4 midpoint subdivisions.  ``n = 10 * 4**s + 2``
        vertices, ``m = 20 * 4**s`` faces.
    radius : float, > 0

    Returns
    -------
    V : (n, 3) float64
        Vertices, all at distance ``radius`` from the origin.
    F : (m, 3) int64
        Triangles, CCW seen from outside.

    Notes
    -----
    Topology: closed, orientable, genus 0, :math:`\\chi = 2`.

    References
    ----------
    .. [1] Botsch et al., *Polygon Mesh Processing*, AK Peters 2010, ch. 1.

    Examples
    --------
    >>> V, F = icosphere(1)
    >>> V.shape, F.shape
    ((42, 3), (80, 3))
    """
    s = as_nonnegative_int(subdivisions, name="subdivisions", maximum=8)
    r = as_positive(radius, name="radius")
    V, F = _icosahedron()
    for _ in range(s):
        V, F = _subdivide_midpoint(V, F)
        V = V / np.linalg.norm(V, axis=1, keepdims=True)
    return _out(r * V, F)


def uv_sphere(n_lon: int = 32, n_lat: int = 16, *, radius: float = 1.0):
    """Latitude–longitude sphere from the parametrization of §1.2.2.

    Parameters
    ----------
    n_lon : int, >= 3
        Number of meridians (samples in longitude ``u``).
    n_lat : int, >= 2
        Number of latitude bands (the poles are single vertices).
    radius : float, > 0

    Returns
    -------
    V : (n_lon * (n_lat - 1) + 2, 3) float64
    F : (2 * n_lon * (n_lat - 1), 3) int64

    Notes
    -----
    :math:`s(u, v) = r(\\cos u \\cos v, \\sin u \\cos v, \\sin v)`, sampled at
    ``u = 2 pi j / n_lon`` and ``v = -pi/2 + pi i / n_lat``.  Closed, genus 0,
    :math:`\\chi = 2`.

    Examples
    --------
    >>> V, F = uv_sphere(8, 4)
    >>> V.shape, F.shape
    ((26, 3), (48, 3))
    """
    n_lon = as_nonnegative_int(n_lon, name="n_lon", minimum=3)
    n_lat = as_nonnegative_int(n_lat, name="n_lat", minimum=2)
    r = as_positive(radius, name="radius")
    u = 2 * np.pi * np.arange(n_lon) / n_lon
    v = -np.pi / 2 + np.pi * np.arange(1, n_lat) / n_lat
    vv, uu = np.meshgrid(v, u, indexing="ij")
    ring = np.stack([np.cos(uu) * np.cos(vv), np.sin(uu) * np.cos(vv), np.sin(vv)], -1).reshape(-1, 3)
    V = np.concatenate([ring, [[0, 0, -1], [0, 0, 1]]]) * r
    F = [grid_faces(n_lat - 1, n_lon, wrap_cols=True)] if n_lat > 2 else []
    south, north = V.shape[0] - 2, V.shape[0] - 1
    j = np.arange(n_lon)
    j1 = (j + 1) % n_lon
    top = (n_lat - 2) * n_lon
    F.append(np.stack([np.full(n_lon, south), j1, j], 1))
    F.append(np.stack([np.full(n_lon, north), top + j, top + j1], 1))
    return _out(V, np.concatenate(F))


def hemisphere(n_lon: int = 32, n_lat: int = 8, *, radius: float = 1.0):
    """Upper hemisphere ``z >= 0`` with its boundary on the equator.

    Parameters
    ----------
    n_lon : int, >= 3
        Samples along each latitude circle.
    n_lat : int, >= 1
        Latitude bands between the equator and the north pole.
    radius : float, > 0

    Returns
    -------
    V : (n_lon * n_lat + 1, 3) float64
    F : (n_lon * (2 * n_lat - 1), 3) int64

    Notes
    -----
    Topology: a disk, :math:`\\chi = 1`, one boundary loop (the equator,
    ``n_lon`` vertices with ``z = 0``).

    Examples
    --------
    >>> V, F = hemisphere(8, 2)
    >>> V.shape, F.shape
    ((17, 3), (24, 3))
    """
    n_lon = as_nonnegative_int(n_lon, name="n_lon", minimum=3)
    n_lat = as_nonnegative_int(n_lat, name="n_lat", minimum=1)
    r = as_positive(radius, name="radius")
    u = 2 * np.pi * np.arange(n_lon) / n_lon
    v = 0.5 * np.pi * np.arange(n_lat) / n_lat
    vv, uu = np.meshgrid(v, u, indexing="ij")
    ring = np.stack([np.cos(uu) * np.cos(vv), np.sin(uu) * np.cos(vv), np.sin(vv)], -1).reshape(-1, 3)
    V = np.concatenate([ring, [[0, 0, 1]]]) * r
    F = [grid_faces(n_lat, n_lon, wrap_cols=True)] if n_lat > 1 else []
    j = np.arange(n_lon)
    top = (n_lat - 1) * n_lon
    F.append(np.stack([np.full(n_lon, V.shape[0] - 1), top + j, top + (j + 1) % n_lon], 1))
    return _out(V, np.concatenate(F))


def bumpy_sphere(subdivisions: int = 4, *, amplitude: float = 0.15, frequency: int = 3):
    """Icosphere with smooth radial bumps: a closed surface of varying curvature.

    Parameters
    ----------
    subdivisions : int, >= 0
        Icosphere level (``20 * 4**s`` faces).
    amplitude : float, >= 0, < 1
        Relative bump height.
    frequency : int, >= 1
        Bumps per axis.

    Returns
    -------
    V : (10 * 4**s + 2, 3) float64
    F : (20 * 4**s, 3) int64

    Notes
    -----
    Radius :math:`r(x) = 1 + a \\sin(k x)\\sin(k y)\\sin(k z)` for the unit
    direction :math:`x = (x, y, z)`.  Closed, genus 0, :math:`\\chi = 2`.

    Examples
    --------
    >>> V, F = bumpy_sphere(2)
    >>> V.shape, F.shape
    ((162, 3), (320, 3))
    """
    a = as_positive(amplitude, name="amplitude", allow_zero=True)
    if a >= 1:
        raise ValueError(f"amplitude: got {a}; expected a value in [0, 1) so the surface stays star-shaped")
    k = as_nonnegative_int(frequency, name="frequency", minimum=1)
    V, F = icosphere(subdivisions)
    r = 1.0 + a * np.prod(np.sin(k * V), axis=1)
    return _out(V * r[:, None], F)


# ----------------------------------------------------------------------------- tori

def torus(R: float = 1.0, r: float = 0.4, *, n_major: int = 48, n_minor: int = 24):
    """Torus of revolution sampled on a regular parameter grid (§1.2).

    Parameters
    ----------
    R : float, > r
        Distance from the centre of the tube to the z axis.
    r : float, > 0
        Tube radius.
    n_major, n_minor : int, >= 3
        Samples around the z axis and around the tube.

    Returns
    -------
    V : (n_major * n_minor, 3) float64
    F : (2 * n_major * n_minor, 3) int64

    Notes
    -----
    :math:`s(u, v) = ((R + r\\cos v)\\cos u, (R + r\\cos v)\\sin u, r \\sin v)`.
    Closed, orientable, genus 1, :math:`\\chi = 0`.

    Examples
    --------
    >>> V, F = torus(n_major=8, n_minor=4)
    >>> V.shape, F.shape
    ((32, 3), (64, 3))
    """
    R = as_positive(R, name="R")
    r = as_positive(r, name="r")
    if r >= R:
        raise ValueError(f"r: got {r} >= R = {R}; expected a tube radius smaller than R (a ring torus)")
    n_major = as_nonnegative_int(n_major, name="n_major", minimum=3)
    n_minor = as_nonnegative_int(n_minor, name="n_minor", minimum=3)
    u = 2 * np.pi * np.arange(n_major) / n_major
    v = 2 * np.pi * np.arange(n_minor) / n_minor
    vv, uu = np.meshgrid(v, u, indexing="ij")
    w = R + r * np.cos(vv)
    V = np.stack([w * np.cos(uu), w * np.sin(uu), r * np.sin(vv)], -1).reshape(-1, 3)
    return _out(V, grid_faces(n_minor, n_major, wrap_cols=True, wrap_rows=True))


# Kuhn (Freudenthal) split of the unit cube into 6 tetrahedra sharing the main diagonal;
# corner c has offset ((c >> 0) & 1, (c >> 1) & 1, (c >> 2) & 1).  The split is the same
# in every cube, so neighbouring cubes' tetrahedra meet face to face.
_KUHN_TETS = np.array([[0, 1, 3, 7], [0, 3, 2, 7], [0, 2, 6, 7],
                       [0, 6, 4, 7], [0, 4, 5, 7], [0, 5, 1, 7]])


def _marching_tetrahedra(f, lo, hi, shape):
    """Triangulate ``{f = 0}`` on a grid over the box [lo, hi]; returns welded (V, F).

    Vertices lie on grid edges (linear interpolation) and are shared between
    neighbouring tetrahedra, so the result is a manifold whenever no grid
    value is exactly 0.  Triangles are oriented so that their normal agrees
    with the gradient (outward, towards f > 0).
    """
    nx, ny, nz = shape
    axes = [np.linspace(lo[d], hi[d], shape[d]) for d in range(3)]
    X = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3)
    val = f(X)
    val = np.where(val == 0.0, 1e-12, val)
    ii, jj, kk = np.meshgrid(np.arange(nx - 1), np.arange(ny - 1), np.arange(nz - 1), indexing="ij")
    base = (ii * ny * nz + jj * nz + kk).ravel()
    off = np.array([((c >> 0) & 1) * ny * nz + ((c >> 1) & 1) * nz + ((c >> 2) & 1) for c in range(8)])
    T = (base[:, None, None] + off[_KUHN_TETS][None]).reshape(-1, 4)   # (t, 4) grid vertex ids
    inside = val[T] < 0
    cnt = inside.sum(1)
    keep = (cnt > 0) & (cnt < 4)
    T, inside, cnt = T[keep], inside[keep], cnt[keep]
    tris = []
    # one vertex separated from the other three: a single triangle
    for c, lone_val in ((1, True), (3, False)):
        sel = cnt == c
        Ts, ins = T[sel], inside[sel]
        lone = np.argmax(ins == lone_val, axis=1)
        others = np.array([[1, 2, 3], [0, 2, 3], [0, 1, 3], [0, 1, 2]])[lone]
        a = Ts[np.arange(len(Ts)), lone]
        o = np.take_along_axis(Ts, others, 1)
        tris.append(np.stack([np.stack([a, o[:, k]], 1) for k in range(3)], 1))
    # two and two: a quad split into two triangles
    sel = cnt == 2
    Ts, ins = T[sel], inside[sel]
    order = np.argsort(~ins, axis=1, kind="stable")                    # inside first
    P = np.take_along_axis(Ts, order, 1)
    a, b, c, d = P.T
    e_ac, e_ad, e_bd, e_bc = (np.stack(p, 1) for p in ((a, c), (a, d), (b, d), (b, c)))
    tris.append(np.stack([e_ac, e_ad, e_bd], 1))
    tris.append(np.stack([e_ac, e_bd, e_bc], 1))
    E = np.concatenate(tris)                                           # (m, 3, 2) grid edges
    Es = np.sort(E.reshape(-1, 2), axis=1)
    uniq, inv = np.unique(Es, axis=0, return_inverse=True)
    F = inv.reshape(-1, 3).astype(np.int64)
    f0, f1 = val[uniq[:, 0]], val[uniq[:, 1]]
    t = (f0 / (f0 - f1))[:, None]
    V = X[uniq[:, 0]] + t * (X[uniq[:, 1]] - X[uniq[:, 0]])
    return V, F


def _orient_by_gradient(V, F, grad):
    n = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    g = grad(V[F].mean(axis=1))
    flip = np.einsum("ij,ij->i", n, g) < 0
    F = F.copy()
    F[flip] = F[flip][:, [0, 2, 1]]
    return F


def _double_torus_sdf(X, *, R=1.0, r=0.35, sep=1.0, k=0.15, gradient=False):
    """Smooth union of two tori centred at (+-sep, 0, 0): genus 2 when R - r < sep < R.

    With ``gradient=True`` also returns the analytic gradient (k, 3).  Since
    the polynomial smooth minimum has :math:`\\nabla \\min_k(a, b) = h \\nabla a
    + (1 - h) \\nabla b`, no difference quotient is needed (a quotient would
    amplify the last-bit differences of the math library between CPUs).
    """
    def tor(c):
        q = X - np.array([c, 0.0, 0.0])
        rho = np.hypot(q[:, 0], q[:, 1])
        s = np.hypot(rho - R, q[:, 2])
        if not gradient:
            return s - r, None
        w = (rho - R) / np.maximum(s, 1e-300) / np.maximum(rho, 1e-300)
        return s - r, np.stack([w * q[:, 0], w * q[:, 1], q[:, 2] / np.maximum(s, 1e-300)], axis=1)
    (a, ga), (b, gb) = tor(-sep), tor(sep)
    h = np.clip(0.5 + 0.5 * (b - a) / k, 0, 1)
    f = b + (a - b) * h - k * h * (1 - h)
    if not gradient:
        return f
    return f, h[:, None] * ga + (1 - h)[:, None] * gb


def genus2(resolution: int = 8, *, smooth_iterations: int = 5):
    """Closed orientable genus-2 surface: a smoothly blended double torus (§2.1.7).

    The surface is the zero level set of the smooth union (polynomial
    smooth-min, blend radius 0.15) of two tori with ``R = 1``, ``r = 0.35``
    centred at ``(+-1, 0, 0)``; the two tubes merge in a single region around
    the origin.  It is triangulated by marching tetrahedra on a regular grid
    and then relaxed (tangential Laplacian smoothing followed by a Newton
    projection back onto the level set), which removes the slivers of
    marching tetrahedra.

    Parameters
    ----------
    resolution : int, >= 6
        Grid cells per unit length (the box is 4.9 x 2.9 x 1.0).
    smooth_iterations : int, >= 0
        Relaxation sweeps.

    Returns
    -------
    V : (n, 3) float64
    F : (m, 3) int64
        Outward oriented.

    Notes
    -----
    Closed, orientable, manifold, genus 2, :math:`\\chi = v - e + f = -2`.
    Smooth minimum: :math:`h = \\mathrm{clamp}(\\tfrac12 + \\tfrac{b-a}{2k}, 0, 1)`,
    :math:`\\min_k(a, b) = b + (a - b) h - k h (1 - h)`.

    References
    ----------
    .. [1] Doi & Koide, "An efficient method of triangulating equi-valued
       surfaces by using tetrahedral cells", IEICE Trans. E74(1), 1991.
    .. [2] Quilez, "Smooth minimum", iquilezles.org/articles/smin, 2013.

    Examples
    --------
    >>> V, F = genus2(6)
    >>> E = np.unique(np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), 1), axis=0)
    >>> len(V) - len(E) + len(F)
    -2
    """
    res = as_nonnegative_int(resolution, name="resolution", minimum=6, maximum=200)
    it = as_nonnegative_int(smooth_iterations, name="smooth_iterations", maximum=100)
    lo, hi = np.array([-2.45, -1.45, -0.5]), np.array([2.45, 1.45, 0.5])
    shape = tuple(int(np.ceil((hi[d] - lo[d]) * res)) + 1 for d in range(3))
    f = _double_torus_sdf
    V, F = _marching_tetrahedra(f, lo, hi, shape)
    F = _orient_by_gradient(V, F, lambda X: f(X, gradient=True)[1])
    # relaxation: uniform Laplacian (tangential part only) + projection onto f = 0
    E = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
    deg = np.bincount(E[:, 0], minlength=len(V)).astype(float)
    for _ in range(it):
        avg = np.zeros_like(V)
        np.add.at(avg, E[:, 0], V[E[:, 1]])
        avg = avg / deg[:, None]
        n = vertex_normals(V, F, weighting="area")
        d = avg - V
        V = V + 0.5 * (d - np.einsum("ij,ij->i", d, n)[:, None] * n)
        for _ in range(3):
            fv, g = f(V, gradient=True)
            V = V - (fv / np.maximum(np.einsum("ij,ij->i", g, g), 1e-12))[:, None] * g
    return _out(V, F)


# ----------------------------------------------------------------------------- flat / open

def cube(subdivisions: int = 4, *, size: float = 2.0):
    """Axis-aligned cube centred at the origin, each face an ``s x s`` grid.

    Parameters
    ----------
    subdivisions : int, >= 1
        Grid cells per edge of the cube.
    size : float, > 0
        Edge length.

    Returns
    -------
    V : (6 s^2 + 2, 3) float64
    F : (12 s^2, 3) int64
        Outward oriented.

    Notes
    -----
    Closed, genus 0, :math:`\\chi = 2`.  Vertices on shared cube edges are
    welded exactly (they are computed on an integer lattice).

    Examples
    --------
    >>> V, F = cube(2)
    >>> V.shape, F.shape
    ((26, 3), (48, 3))
    """
    s = as_nonnegative_int(subdivisions, name="subdivisions", minimum=1, maximum=200)
    size = as_positive(size, name="size")
    g = np.arange(s + 1)
    a, b = np.meshgrid(g, g, indexing="ij")
    a, b = a.ravel(), b.ravel()
    quad = grid_faces(s + 1, s + 1)
    Vs, Fs = [], []
    # for each axis and side: (u axis, v axis) chosen so that u x v = outward normal
    for axis in range(3):
        u_ax, v_ax = (axis + 1) % 3, (axis + 2) % 3
        for side in (0, s):
            P = np.zeros((len(a), 3), dtype=np.int64)
            P[:, axis] = side
            if side == s:
                P[:, u_ax], P[:, v_ax] = b, a      # rows along v, columns along u
            else:
                P[:, u_ax], P[:, v_ax] = a, b
            Fs.append(quad + sum(len(x) for x in Vs))
            Vs.append(P)
    P = np.concatenate(Vs)
    uniq, inv = np.unique(P, axis=0, return_inverse=True)
    F = inv.ravel()[np.concatenate(Fs)]
    V = (uniq / s - 0.5) * size
    return _out(V, F)


def disk(n_rings: int = 8, n_sectors: int = 32, *, radius: float = 1.0):
    """Flat unit disk in the plane z = 0 (a surface with boundary).

    Parameters
    ----------
    n_rings : int, >= 1
        Concentric rings of vertices around the centre.
    n_sectors : int, >= 3
        Vertices per ring.
    radius : float, > 0

    Returns
    -------
    V : (1 + n_rings * n_sectors, 3) float64
        ``V[0]`` is the centre; ``z = 0`` everywhere.
    F : (n_sectors * (2 n_rings - 1), 3) int64
        CCW seen from +z (normals +z).

    Notes
    -----
    Topology: disk, :math:`\\chi = 1`, one boundary loop (the outer ring).

    Examples
    --------
    >>> V, F = disk(2, 6)
    >>> V.shape, F.shape
    ((13, 3), (18, 3))
    """
    nr = as_nonnegative_int(n_rings, name="n_rings", minimum=1)
    ns = as_nonnegative_int(n_sectors, name="n_sectors", minimum=3)
    rad = as_positive(radius, name="radius")
    rho = np.arange(1, nr + 1) / nr
    th = 2 * np.pi * np.arange(ns) / ns
    rr, tt = np.meshgrid(rho, th, indexing="ij")
    ring = np.stack([rr * np.cos(tt), rr * np.sin(tt), 0 * rr], -1).reshape(-1, 3)
    V = np.concatenate([[[0.0, 0.0, 0.0]], ring]) * rad
    j = np.arange(ns)
    F = [np.stack([np.zeros(ns, dtype=np.int64), 1 + j, 1 + (j + 1) % ns], 1)]
    if nr > 1:
        F.append(1 + grid_faces(nr, ns, wrap_cols=True)[:, [0, 2, 1]])
    return _out(V, np.concatenate(F))


def mobius(n_u: int = 48, n_v: int = 6, *, width: float = 0.4):
    """Möbius strip: non-orientable, one boundary loop.

    Parameters
    ----------
    n_u : int, >= 3
        Samples around the strip.
    n_v : int, >= 2
        Samples across the strip.
    width : float, > 0, < 1
        Half-width of the strip.

    Returns
    -------
    V : (n_u * n_v, 3) float64
    F : (2 n_u (n_v - 1), 3) int64
        Consistently oriented except across the glued seam ``u = 0``, where
        no consistent orientation exists.

    Notes
    -----
    :math:`s(u, v) = ((1 + \\tfrac v2 \\cos\\tfrac u2)\\cos u,
    (1 + \\tfrac v2 \\cos\\tfrac u2)\\sin u, \\tfrac v2 \\sin\\tfrac u2)` with
    ``v`` in ``[-2w, 2w]``; the end ``u = 2 pi`` is glued to ``u = 0`` with
    ``v -> -v``.  :math:`\\chi = 0`, one boundary loop, non-orientable.

    Examples
    --------
    >>> V, F = mobius(8, 3)
    >>> V.shape, F.shape
    ((24, 3), (32, 3))
    """
    nu = as_nonnegative_int(n_u, name="n_u", minimum=3)
    nv = as_nonnegative_int(n_v, name="n_v", minimum=2)
    w = as_positive(width, name="width")
    if w >= 1:
        raise ValueError(f"width: got {w}; expected a half-width in (0, 1)")
    u = 2 * np.pi * np.arange(nu) / nu
    v = np.linspace(-2 * w, 2 * w, nv)
    uu, vv = np.meshgrid(u, v, indexing="ij")          # row = u index, column = v index
    rad = 1 + 0.5 * vv * np.cos(uu / 2)
    V = np.stack([rad * np.cos(uu), rad * np.sin(uu), 0.5 * vv * np.sin(uu / 2)], -1).reshape(-1, 3)
    i, j = np.meshgrid(np.arange(nu), np.arange(nv - 1), indexing="ij")
    i, j = i.ravel(), j.ravel()
    last = i == nu - 1
    i1 = np.where(last, 0, i + 1)
    j_next, j1_next = np.where(last, nv - 1 - j, j), np.where(last, nv - 2 - j, j + 1)
    a, b = i * nv + j, i * nv + j + 1
    c, d = i1 * nv + j1_next, i1 * nv + j_next
    F = np.concatenate([np.stack([a, d, c], 1), np.stack([a, c, b], 1)])
    return _out(V, F)


# ----------------------------------------------------------------------------- scans

def scan_radius(D):
    """Radius ``r(d)`` (k,) of the star-shaped 'scan' surface in the unit directions ``D`` (k, 3).

    The surface of :func:`scan_surface` is ``{r(d) d}``; the chapter 10 widget measures
    the noise of a smoothed scan as the radial distance to it.  ``D`` is not checked.
    """
    x, y, z = D.T
    return (1.0 + 0.18 * np.sin(3 * x + 1.0) * np.cos(2 * y - 0.5)
            + 0.12 * np.cos(4 * z + 2 * x) + 0.25 * np.exp(-8 * ((x - 0.6) ** 2 + (z - 0.5) ** 2)))


def _scan_grad_radius(D):
    """Analytic gradient of :func:`scan_radius` (k, 3).

    Written out term by term rather than by central differences: a difference
    quotient with h = 1e-6 divides the last-bit differences of ``np.exp`` and
    ``np.sin`` between CPUs (SVML on AVX-512, libm elsewhere) by 2h and would
    amplify them to about 1e-12 in the coordinates; the analytic form keeps
    them at the level of a few ulp.
    """
    x, y, z = D.T
    s1, c1 = np.sin(3 * x + 1.0), np.cos(3 * x + 1.0)
    s2, c2 = np.sin(2 * y - 0.5), np.cos(2 * y - 0.5)
    s3 = np.sin(4 * z + 2 * x)
    g = 0.25 * np.exp(-8 * ((x - 0.6) ** 2 + (z - 0.5) ** 2))
    return np.stack([0.54 * c1 * c2 - 0.24 * s3 - 16 * (x - 0.6) * g,
                     -0.36 * s1 * s2,
                     -0.48 * s3 - 16 * (z - 0.5) * g], axis=1)


def scan_surface(D):
    """Noise-free 'scan' surface: points ``r(d) d`` and unit outward normals for unit directions ``d``.

    Parameters
    ----------
    D : (k, 3) array_like
        Directions (normalised internally).

    Returns
    -------
    P : (k, 3) float64
        Surface points.
    N : (k, 3) float64
        Exact unit outward normals.

    Notes
    -----
    The surface is star-shaped, :math:`x = r(d)\\,d`, i.e. the zero set of
    :math:`f(x) = |x| - r(x/|x|)`; the normal is :math:`\\nabla f / |\\nabla f|`
    with :math:`\\nabla f = d - (I - d d^T)\\nabla r / |x|`.

    Examples
    --------
    >>> P, N = scan_surface(np.eye(3))
    >>> bool(np.allclose(np.linalg.norm(N, axis=1), 1))
    True
    """
    from ._validate import as_points
    D = as_points(D, name="D", dim=3)
    nrm = np.linalg.norm(D, axis=1, keepdims=True)
    if np.any(nrm == 0):
        raise ValueError("D: contains a zero vector; expected non-zero directions")
    D = D / nrm
    r = scan_radius(D)
    gr = _scan_grad_radius(D)
    gt = gr - np.einsum("ij,ij->i", gr, D)[:, None] * D        # tangential gradient of r
    G = D - gt / r[:, None]
    return r[:, None] * D, G / np.linalg.norm(G, axis=1, keepdims=True)


def noisy_scan(n_points: int = 12500, *, noise: float = 0.004, hole: bool = True, seed: int = 0):
    """Scan-like closed organic shape with irregular triangles and normal noise.

    Directions are drawn with a strongly non-uniform density (denser on one
    side, as a scanner sees it), triangulated by their spherical Delaunay
    triangulation (the convex hull of points on the unit sphere), pushed
    onto the star-shaped surface of :func:`scan_surface` and displaced along
    the exact normal by Gaussian noise of standard deviation ``noise``.

    Parameters
    ----------
    n_points : int, >= 100
        Number of vertices before the hole is cut (faces ~ ``2 n_points``).
    noise : float, >= 0
        Standard deviation of the displacement along the normal.
    hole : bool
        Remove the faces around the direction (0, 0, -1) within 0.2 rad,
        leaving one boundary loop (a missing patch, as in a real scan).
    seed : int

    Returns
    -------
    V : (n, 3) float64
    F : (m, 3) int64
        Outward oriented; unreferenced vertices are removed.

    Notes
    -----
    Topology: ``hole=False``: closed genus 0, :math:`\\chi = 2`;
    ``hole=True``: disk, :math:`\\chi = 1`, one boundary loop.

    Examples
    --------
    >>> V, F = noisy_scan(500, seed=1, hole=False)
    >>> len(V) - len(F) // 2
    2
    """
    from scipy.spatial import ConvexHull
    n = as_nonnegative_int(n_points, name="n_points", minimum=100, maximum=200000)
    sigma = as_positive(noise, name="noise", allow_zero=True)
    rng = np.random.default_rng(as_nonnegative_int(seed, name="seed"))
    D = np.empty((0, 3))
    while len(D) < n:                                   # rejection sampling, density 0.15 .. 1
        C = rng.normal(size=(2 * n, 3))
        C /= np.linalg.norm(C, axis=1, keepdims=True)
        dens = 0.15 + 0.85 * (0.5 + 0.5 * C[:, 0]) ** 2
        D = np.concatenate([D, C[rng.random(2 * n) < dens]])
    D = D[:n]
    hull = ConvexHull(D)
    F = hull.simplices.astype(np.int64)
    F = _orient_by_gradient(D, F, lambda X: X)
    P, N = scan_surface(D)
    V = P + sigma * rng.normal(size=(n, 1)) * N
    if hole:
        c = D[F].mean(axis=1)
        c /= np.linalg.norm(c, axis=1, keepdims=True)
        F = F[c[:, 2] > -np.cos(0.2)]
        used = np.zeros(n, dtype=bool)
        used[F] = True
        remap = np.cumsum(used) - 1
        V, F = V[used], remap[F]
    return _out(V, F)


def scan_points(n_points: int = 5000, *, noise: float = 0.005, seed: int = 0):
    """Noisy point cloud with unit normals sampled from the 'scan' surface (§1.1, §3).

    Parameters
    ----------
    n_points : int, >= 1
    noise : float, >= 0
        Standard deviation of the isotropic Gaussian position noise.
    seed : int

    Returns
    -------
    P : (n_points, 3) float64
        Points (an unordered set, §1.1).
    N : (n_points, 3) float64
        Exact unit outward normals of the noise-free surface at the sample.

    Examples
    --------
    >>> P, N = scan_points(10)
    >>> P.shape, N.shape
    ((10, 3), (10, 3))
    """
    n = as_nonnegative_int(n_points, name="n_points", minimum=1, maximum=10 ** 7)
    sigma = as_positive(noise, name="noise", allow_zero=True)
    rng = np.random.default_rng(as_nonnegative_int(seed, name="seed"))
    D = rng.normal(size=(n, 3))
    D /= np.linalg.norm(D, axis=1, keepdims=True)
    P, N = scan_surface(D)
    return P + sigma * rng.normal(size=P.shape), N


# ----------------------------------------------------------------------------- defects

def defect_nonmanifold_edge():
    """Three triangles sharing the edge (0, 1): a non-manifold edge (§2.1.4).

    Returns
    -------
    V : (5, 3) float64
    F : (3, 3) int64
        Every face contains the edge between vertices 0 and 1.

    Notes
    -----
    ``v = 5``, ``e = 7``, ``f = 3``: :math:`\\chi = 1`.  Edge (0, 1) has three
    incident faces; a manifold edge has one or two.

    Examples
    --------
    >>> V, F = defect_nonmanifold_edge()
    >>> int(np.sum(np.all(np.isin(F, [0, 1]).reshape(3, 3).sum(1, keepdims=True) == 2, axis=1)))
    3
    """
    V = np.array([[0, 0, 0], [0, 0, 1], [1, 0, 0.5], [-0.5, 0.866, 0.5], [-0.5, -0.866, 0.5]])
    F = np.array([[0, 2, 1], [0, 3, 1], [1, 4, 0]])
    return _out(V, F)


def defect_nonmanifold_vertex(n_sides: int = 8):
    """Two closed cones touching at their apex (vertex 0): a non-manifold vertex.

    Parameters
    ----------
    n_sides : int, >= 3

    Returns
    -------
    V : (2 n_sides + 3, 3) float64
        ``V[0]`` the shared apex at the origin; cone bases at ``z = +-1``.
    F : (4 n_sides, 3) int64
        Outward oriented.

    Notes
    -----
    Every edge has two faces, but the faces around vertex 0 form two
    separate fans (its link is two cycles).  :math:`\\chi = 3` (two spheres
    glued at a point: 2 + 2 - 1).

    Examples
    --------
    >>> V, F = defect_nonmanifold_vertex(4)
    >>> V.shape, F.shape
    ((11, 3), (16, 3))
    """
    k = as_nonnegative_int(n_sides, name="n_sides", minimum=3)
    th = 2 * np.pi * np.arange(k) / k
    ring = np.stack([0.5 * np.cos(th), 0.5 * np.sin(th), np.ones(k)], 1)
    low = ring * [1, 1, -1]
    V = np.concatenate([[[0, 0, 0]], ring, low, [[0, 0, 1]], [[0, 0, -1]]])
    j = np.arange(k)
    j1 = (j + 1) % k
    up, dn = 1 + j, 1 + k + j
    up1, dn1 = 1 + j1, 1 + k + j1
    zero = np.zeros(k, dtype=np.int64)
    F = np.concatenate([np.stack([zero, up1, up], 1),                        # upper mantle
                        np.stack([np.full(k, 2 * k + 1), up, up1], 1),      # upper cap
                        np.stack([zero, dn, dn1], 1),                        # lower mantle
                        np.stack([np.full(k, 2 * k + 2), dn1, dn], 1)])     # lower cap
    return _out(V, F)


def defect_flipped_face(subdivisions: int = 1, *, face: int = 0):
    """Icosphere with the orientation of one face reversed.

    Parameters
    ----------
    subdivisions : int, >= 0
    face : int
        Index of the flipped face.

    Returns
    -------
    V : (n, 3) float64
    F : (m, 3) int64
        ``F[face]`` is clockwise seen from outside; all other faces CCW.

    Notes
    -----
    Closed manifold, :math:`\\chi = 2`, but the orientation is inconsistent:
    the three edges of ``F[face]`` are traversed in the same direction by
    both of their faces.

    Examples
    --------
    >>> V, F = defect_flipped_face()
    >>> F.shape
    (80, 3)
    """
    V, F = icosphere(subdivisions)
    from ._validate import as_index
    face = as_index(face, F.shape[0], name="face")
    F = F.copy()
    F[face] = F[face, [0, 2, 1]]
    return _out(V, F)


def defect_hole(subdivisions: int = 2, *, vertex: int = 0):
    """Icosphere with the faces around one vertex removed (a hole).

    Parameters
    ----------
    subdivisions : int, >= 1
    vertex : int
        The vertex whose one-ring of faces (and the vertex itself) is removed.

    Returns
    -------
    V : (n - 1, 3) float64
    F : (m - valence, 3) int64

    Notes
    -----
    A disk: :math:`\\chi = 1`, one boundary loop of length ``valence``
    (5 for an original icosahedron vertex, 6 otherwise).

    Examples
    --------
    >>> V, F = defect_hole()
    >>> V.shape, F.shape
    ((161, 3), (315, 3))
    """
    s = as_nonnegative_int(subdivisions, name="subdivisions", minimum=1, maximum=8)
    V, F = icosphere(s)
    from ._validate import as_index
    v = as_index(vertex, V.shape[0], name="vertex")
    F = F[~np.any(F == v, axis=1)]
    keep = np.arange(V.shape[0]) != v
    remap = np.cumsum(keep) - 1
    return _out(V[keep], remap[F])


def defect_seam(n_lon: int = 24, n_lat: int = 12):
    """UV sphere whose vertices are duplicated along the meridian u = 0 (a texture seam).

    This is what a textured OBJ file looks like after loading it by
    (position, uv) pairs: the seam vertices appear twice, once with u = 0 and
    once with u = 1, and the faces on either side do not share them.

    Parameters
    ----------
    n_lon : int, >= 3
    n_lat : int, >= 3

    Returns
    -------
    V : (n_lon (n_lat - 1) + 2 + (n_lat - 1), 3) float64
        The last ``n_lat - 1`` vertices are exact copies of the seam vertices.
    F : (2 n_lon (n_lat - 1), 3) int64

    Notes
    -----
    As loaded: a disk, :math:`\\chi = 1`, one boundary loop running along the
    seam twice (length ``2 n_lat``).  After merging coincident vertices:
    the closed sphere, :math:`\\chi = 2`.

    Examples
    --------
    >>> V, F = defect_seam(8, 4)
    >>> V.shape
    (29, 3)
    """
    n_lon = as_nonnegative_int(n_lon, name="n_lon", minimum=3)
    n_lat = as_nonnegative_int(n_lat, name="n_lat", minimum=3)
    V, F = uv_sphere(n_lon, n_lat)
    n0 = V.shape[0]
    seam = np.arange(n_lat - 1) * n_lon                  # ring vertices with u = 0 (column 0)
    dup = n0 + np.arange(n_lat - 1)
    # faces of the last column (between u_{n-1} and u_0 = 2 pi) use the copies
    C = V[F].mean(axis=1)
    last_col = (np.arctan2(C[:, 1], C[:, 0]) < 0) & (np.arctan2(C[:, 1], C[:, 0]) > -np.pi / n_lon * 1.5)
    lut = np.arange(n0 + len(dup))
    lut[seam] = dup
    F = F.copy()
    F[last_col] = lut[F[last_col]]
    return _out(np.concatenate([V, V[seam]]), F)
