"""Nasty, scan-like test meshes (seeded, deterministic) for the robustness tests.

Real scanned meshes have holes, texture seams (vertices duplicated along a
cut), pinched (non-manifold) vertices, non-manifold edges ("fins"), zero-area
and needle triangles, duplicated faces, unreferenced vertices and small
floating components.  Every function here takes ``(V, F)`` and returns a new
``(V, F)`` (inputs are never modified) plus, where useful, a dict ``info``
describing what was done, so that tests can assert the *exact* topology of
the result (which vertex is pinched, which edge carries the fin, ...).

Base shapes
-----------
``scan(n_points)``      the course's irregular noisy scan (geomlab.meshgen.noisy_scan,
                         closed, genus 0, spherical-Delaunay triangles with slivers)
``big_scan()``           the same with ~84k faces (scan of 42 000 points)
``bumpy(subdivisions)`` an icosphere with radial bumps and seeded noise (regular-ish)
``sliver_ellipsoid(n)``  convex hull of strongly non-uniform points on a sphere, stretched
                         into an ellipsoid: closed, ~2n faces, 10-25 % negative cotangent weights

Defects (each returns ``V, F, info``)
-------------------------------------
``punch_holes``      several holes of different sizes (manifold boundary loops)
``cut_seam``         a texture seam: an edge path whose vertices are duplicated
                     and re-indexed on one side (bit-identical copies)
``pinch``            a small closed tetrahedron touching the surface at one vertex
``pinch_boundary``   two triangular holes touching at one vertex (pinched boundary vertex)
``add_fin``          a triangle hanging on an existing edge (edge with 3 faces)
``degenerate``       zero-area "cap" triangles (vertex on the opposite edge), needles
                     (an edge of length ~1e-9) and coincident vertices (zero-length edge)
``duplicate_faces``  copies of some faces (their edges get 3 faces)
``add_unreferenced`` extra vertices no face uses
``add_floating``     a small closed icosphere far away (another component)
``all_defects``      everything at once (the "worst scan")

I/O helpers: ``write_textured_obj`` writes an OBJ whose faces use ``v/vt``
pairs with different ``vt`` on the two sides of a seam (what a real
textured scan looks like); ``roundtrip`` saves and reloads with geomlab.io.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import connected_components, dijkstra

from geomlab import meshgen
from geomlab.ddg import vertex_normals
from geomlab import mesh as gm

__all__ = [
    "scan", "big_scan", "bumpy", "sliver_ellipsoid", "punch_holes", "cut_seam", "pinch", "pinch_boundary", "add_fin",
    "degenerate", "duplicate_faces", "add_unreferenced", "add_floating", "all_defects",
    "compact", "write_textured_obj", "roundtrip", "variants",
]


# ----------------------------------------------------------------------------- base shapes

def scan(n_points: int = 2500, *, seed: int = 0, noise: float = 0.004):
    """Closed noisy scan (genus 0, ~2 n_points faces, irregular triangles)."""
    return meshgen.noisy_scan(n_points, noise=noise, hole=False, seed=seed)


def big_scan(*, seed: int = 1):
    """Closed noisy scan with 84k faces (42 000 vertices)."""
    return meshgen.noisy_scan(42000, noise=0.003, hole=False, seed=seed)


def bumpy(subdivisions: int = 4, *, amplitude: float = 0.1, noise: float = 0.005, seed: int = 0):
    """Icosphere with three radial bumps and seeded radial noise (closed, genus 0)."""
    rng = np.random.default_rng(seed)
    V, F = meshgen.icosphere(subdivisions)
    x, y, z = V.T
    r = 1 + amplitude * np.sin(3 * x) * np.cos(2 * y + z) + noise * rng.standard_normal(len(V))
    return V * r[:, None], F.copy()


# ----------------------------------------------------------------------------- helpers

def sliver_ellipsoid(n_points: int = 1000, *, seed: int = 0, axes=(1.0, 1.0, 0.3), clustering: float = 0.2):
    """Closed genus-0 mesh full of obtuse slivers (a badly shaped but valid triangulation).

    ``n_points`` directions with the x component scaled by ``clustering`` (so the
    points crowd around the great circle x = 0) are put on the unit sphere and
    triangulated by their convex hull (spherical Delaunay: fine on the sphere), then
    the sphere is stretched to the ellipsoid with semi-axes ``axes``: the triangles
    become long obtuse slivers and many edges get negative cotangent weights.
    Faces are oriented outward.
    """
    from scipy.spatial import ConvexHull
    rng = np.random.default_rng(seed)
    X = rng.normal(size=(n_points, 3))
    X[:, 0] *= clustering
    X /= np.linalg.norm(X, axis=1, keepdims=True)
    F = ConvexHull(X).simplices.astype(np.int64)
    nrm = np.cross(X[F[:, 1]] - X[F[:, 0]], X[F[:, 2]] - X[F[:, 0]])
    inward = np.einsum("ij,ij->i", nrm, X[F].mean(axis=1)) < 0
    F[inward] = F[inward][:, ::-1]
    return X * np.asarray(axes, dtype=float), F


def _edge_graph(V, F):
    E = gm.edges(F)
    w = np.linalg.norm(V[E[:, 0]] - V[E[:, 1]], axis=1)
    n = len(V)
    return sp.csr_matrix((np.r_[w, w], (np.r_[E[:, 0], E[:, 1]], np.r_[E[:, 1], E[:, 0]])), shape=(n, n))


def compact(V, F):
    """Drop unreferenced vertices; returns ``V2, F2, old_to_new`` (-1 for dropped)."""
    used = np.zeros(len(V), dtype=bool)
    used[F.ravel()] = True
    new = np.full(len(V), -1, dtype=np.int64)
    new[used] = np.arange(int(used.sum()))
    return V[used].copy(), new[F], new


def _boundary_mask(F, n):
    mask = np.zeros(n, dtype=bool)
    mask[gm.boundary_edges(F).ravel()] = True
    return mask


# ----------------------------------------------------------------------------- defects

def punch_holes(V, F, *, radii=(0.08, 0.15, 0.3), seed: int = 0):
    """Remove the faces within Euclidean balls of the given radii (one hole each).

    The centres are vertices chosen so that the balls are disjoint; faces at
    pinched boundary vertices are removed too (bounded loop) so the result is
    a manifold with ``len(radii)`` boundary loops and no unreferenced vertex.
    """
    rng = np.random.default_rng(seed)
    V = np.asarray(V, float)
    F = np.asarray(F, np.int64)
    centres = []
    order = rng.permutation(len(V))
    for r in radii:
        for c in order:
            if all(np.linalg.norm(V[c] - V[d]) > r + s + 0.1 for d, s in centres):
                centres.append((int(c), r))
                break
    C = F.copy()
    cen = V[F].mean(axis=1)
    remove = np.zeros(len(F), dtype=bool)
    for c, r in centres:
        remove |= np.linalg.norm(cen - V[c], axis=1) < r
    C = F[~remove]
    for _ in range(20):                      # clean pinched boundary vertices (a scan rim is a manifold)
        bad = gm.nonmanifold_vertices(C)
        if bad.size == 0:
            break
        C = C[~np.isin(C, bad).any(axis=1)]
    V2, F2, _ = compact(V, C)
    return V2, F2, dict(centres=centres, n_loops=len(gm.boundary_loops(F2)))


def cut_seam(V, F, *, start=None, end=None):
    """Cut a texture seam along the shortest edge path between two vertices.

    The interior vertices of the path are duplicated (bit-identical copies
    appended at the end of ``V``) and the faces on the left of the path are
    re-indexed to the copies.  A closed genus-0 surface becomes a disk
    (chi 1, one boundary loop of ``2 (k - 1)`` edges for a path of ``k``
    vertices); merging coincident vertices restores it exactly.
    """
    V = np.asarray(V, float)
    F = np.asarray(F, np.int64)
    n = len(V)
    bnd = _boundary_mask(F, n)
    interior = np.flatnonzero(~bnd & (np.bincount(F.ravel(), minlength=n) > 0))
    if start is None:
        start = int(interior[np.argmax(V[interior, 0])])
    if end is None:
        end = int(interior[np.argmax(V[interior, 1])])
    G = _edge_graph(V, F)
    # forbid boundary vertices on the path
    keep = sp.diags((~bnd).astype(float))
    _, pred = dijkstra(keep @ G @ keep, indices=start, return_predecessors=True)
    path = [end]
    while path[-1] != start:
        p = pred[path[-1]]
        if p < 0:
            raise RuntimeError("cut_seam: end not reachable")
        path.append(int(p))
    path = np.array(path[::-1], dtype=np.int64)
    F2 = F.copy()
    Vnew = [V]
    nxt = n
    copies = {}
    # vertex -> incident faces
    VF = sp.csr_matrix((np.ones(F.size), (F.ravel(), np.repeat(np.arange(len(F)), 3))), shape=(n, len(F)))
    for i in range(1, len(path) - 1):
        p, v, q = path[i - 1], path[i], path[i + 1]
        faces = VF[v].indices
        # union faces around v through edges (v, w), w not in {p, q}
        parent = {f: f for f in faces}

        def find(f):
            while parent[f] != f:
                parent[f] = parent[parent[f]]
                f = parent[f]
            return f
        by_w = {}
        for f in faces:
            for w in F[f]:
                if w != v:
                    by_w.setdefault(int(w), []).append(f)
        for w, fs in by_w.items():
            if w in (p, q) or len(fs) != 2:
                continue
            parent[find(fs[0])] = find(fs[1])
        # left face of the directed edge v -> q: contains v followed by q
        left = None
        for f in faces:
            k = int(np.flatnonzero(F[f] == v)[0])
            if F[f, (k + 1) % 3] == q:
                left = f
        side = [f for f in faces if find(f) == find(left)]
        F2[side] = np.where(F2[side] == v, nxt, F2[side])
        copies[int(v)] = nxt
        Vnew.append(V[v][None])
        nxt += 1
    V2 = np.concatenate(Vnew)
    return V2, F2, dict(path=path, copies=copies, n_duplicated=len(copies))


def pinch(V, F, *, vertex=None, size: float = 0.05):
    """Attach a small closed tetrahedron touching the surface only at ``vertex``.

    The vertex becomes non-manifold (two fans: the surface and the tetrahedron).
    ``chi`` increases by 1 (a sphere glued at a point), components stay edge-disjoint.
    """
    V = np.asarray(V, float)
    F = np.asarray(F, np.int64)
    n = len(V)
    if vertex is None:
        bnd = _boundary_mask(F, n)
        used = np.bincount(F.ravel(), minlength=n) > 0
        cand = np.flatnonzero(used & ~bnd)
        vertex = int(cand[np.argmax(V[cand, 2])])
    N = vertex_normals(V, F, weighting="area")[vertex]
    t1 = np.cross(N, [1.0, 0.0, 0.0] if abs(N[0]) < 0.9 else [0.0, 1.0, 0.0])
    t1 /= np.linalg.norm(t1)
    t2 = np.cross(N, t1)
    c = V[vertex] + 2 * size * N
    ang = 2 * np.pi * np.arange(3) / 3
    B = c + size * (np.cos(ang)[:, None] * t1 + np.sin(ang)[:, None] * t2)
    a, b, cc, d = vertex, n, n + 1, n + 2
    # outward orientation: base (b, c, d) is CCW around +N, so seen from outside (above) it is CCW
    T = np.array([[b, cc, d], [a, cc, b], [a, d, cc], [a, b, d]], dtype=np.int64)
    return np.concatenate([V, B]), np.concatenate([F, T]), dict(vertex=int(vertex), faces=np.arange(len(F), len(F) + 4))


def pinch_boundary(V, F, *, vertex=None):
    """Remove two non-adjacent faces of the fan of ``vertex``: two holes touching at it.

    The vertex gets 4 boundary edges (a pinched boundary vertex); the surface
    stays edge-manifold.
    """
    V = np.asarray(V, float)
    F = np.asarray(F, np.int64)
    n = len(V)
    val = np.bincount(F.ravel(), minlength=n)
    bnd = _boundary_mask(F, n)
    if vertex is None:
        cand = np.flatnonzero((val >= 5) & ~bnd)
        vertex = int(cand[np.argmin(V[cand, 2])])
    fan = np.flatnonzero((F == vertex).any(axis=1))
    f0 = fan[0]
    # a face of the fan sharing no edge with f0 (only the vertex)
    others = [f for f in fan[1:] if len(set(F[f]) & set(F[f0])) == 1]
    f1 = others[0]
    keep = np.ones(len(F), dtype=bool)
    keep[[f0, f1]] = False
    return V.copy(), F[keep], dict(vertex=int(vertex), removed=[int(f0), int(f1)])


def add_fin(V, F, *, edge=None, height: float = 0.05):
    """Add a triangle on an existing interior edge: that edge gets 3 faces."""
    V = np.asarray(V, float)
    F = np.asarray(F, np.int64)
    E = gm.edges(F)
    cnt = gm.edge_face_counts(F)
    if edge is None:
        cand = np.flatnonzero(cnt == 2)
        edge = E[cand[np.argmax(V[E[cand, 0], 0])]]
    i, j = int(edge[0]), int(edge[1])
    N = vertex_normals(V, F, weighting="area")
    p = 0.5 * (V[i] + V[j]) + height * (N[i] + N[j]) / 2
    n = len(V)
    return np.concatenate([V, p[None]]), np.concatenate([F, [[i, j, n]]]), dict(edge=(min(i, j), max(i, j)))


def degenerate(V, F, *, n_caps: int = 3, n_needles: int = 3, n_coincident: int = 1, seed: int = 0):
    """Insert degenerate triangles by moving vertices (connectivity unchanged).

    * cap: a vertex ``c`` of face ``(a, b, c)`` is moved exactly onto the
      midpoint of ``ab`` (the face has zero area and an angle pi),
    * needle: ``c`` is moved to ``a + 1e-9 (c - a)`` (edge length ~1e-9),
    * coincident: ``c`` is moved exactly onto ``a`` (a zero-length edge, two
      faces with two coincident corners: every angle there is 0/0).

    The moved vertices are interior and pairwise far apart (no two share a face).
    """
    rng = np.random.default_rng(seed)
    V = np.asarray(V, float).copy()
    F = np.asarray(F, np.int64)
    n = len(V)
    bnd = _boundary_mask(F, n)
    touched = np.zeros(n, dtype=bool)
    touched[bnd] = True
    info = dict(caps=[], needles=[], coincident=[])
    order = rng.permutation(len(F))
    kinds = ["caps"] * n_caps + ["needles"] * n_needles + ["coincident"] * n_coincident
    k = 0
    for f in order:
        if k == len(kinds):
            break
        a, b, c = F[f]
        ring = np.unique(F[(F == c).any(axis=1)])
        ring_a = np.unique(F[(F == a).any(axis=1)])
        if touched[ring].any() or touched[ring_a].any():
            continue
        kind = kinds[k]
        if kind == "caps":
            V[c] = 0.5 * (V[a] + V[b])
        elif kind == "needles":
            V[c] = V[a] + 1e-9 * (V[c] - V[a])
        else:
            V[c] = V[a]
        touched[ring] = True
        touched[ring_a] = True
        info[kind].append(dict(face=int(f), moved=int(c), onto=(int(a), int(b))))
        k += 1
    zero = np.flatnonzero(np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1) == 0)
    info["zero_area_faces"] = zero
    return V, F.copy(), info


def duplicate_faces(V, F, *, n: int = 5, seed: int = 0):
    """Append exact copies of ``n`` random faces (their edges get 3 faces)."""
    rng = np.random.default_rng(seed)
    F = np.asarray(F, np.int64)
    idx = np.sort(rng.choice(len(F), size=n, replace=False))
    return np.asarray(V, float).copy(), np.concatenate([F, F[idx]]), dict(duplicated=idx)


def add_unreferenced(V, F, *, n: int = 10, seed: int = 0):
    """Append ``n`` vertices (inside the bounding box) that no face references."""
    rng = np.random.default_rng(seed)
    V = np.asarray(V, float)
    lo, hi = V.min(axis=0), V.max(axis=0)
    P = lo + (hi - lo) * rng.random((n, 3))
    return np.concatenate([V, P]), np.asarray(F, np.int64).copy(), dict(unreferenced=np.arange(len(V), len(V) + n))


def add_floating(V, F, *, radius: float = 0.1, subdivisions: int = 1):
    """Append a small closed icosphere beside the mesh (a separate component)."""
    V = np.asarray(V, float)
    Vi, Fi = meshgen.icosphere(subdivisions, radius=radius)
    off = np.array([V[:, 0].max() + 3 * radius, 0.0, 0.0])
    n = len(V)
    return (np.concatenate([V, Vi + off]), np.concatenate([np.asarray(F, np.int64), Fi + n]),
            dict(vertices=np.arange(n, n + len(Vi)), faces=np.arange(len(F), len(F) + len(Fi))))


def all_defects(V, F, *, seed: int = 0):
    """Holes + seam + degenerate triangles + pinch + fin + duplicate faces + unreferenced + floating."""
    info = {}
    V, F, info["holes"] = punch_holes(V, F, seed=seed)
    V, F, info["seam"] = cut_seam(V, F)
    V, F, info["degenerate"] = degenerate(V, F, seed=seed)
    V, F, info["pinch"] = pinch(V, F)
    V, F, info["fin"] = add_fin(V, F)
    V, F, info["duplicates"] = duplicate_faces(V, F, n=3, seed=seed)
    V, F, info["floating"] = add_floating(V, F)
    V, F, info["unreferenced"] = add_unreferenced(V, F, n=7, seed=seed)
    return V, F, info


def variants(V, F, *, seed: int = 0):
    """Dict name -> (V, F, info) of every single defect applied to a closed base mesh."""
    out = {"clean": (np.asarray(V, float), np.asarray(F, np.int64), {})}
    out["holes"] = punch_holes(V, F, seed=seed)
    out["seam"] = cut_seam(V, F)
    out["pinch"] = pinch(V, F)
    out["pinch_boundary"] = pinch_boundary(*out["holes"][:2])
    out["fin"] = add_fin(V, F)
    out["degenerate"] = degenerate(V, F, seed=seed)
    out["duplicates"] = duplicate_faces(V, F, seed=seed)
    out["unreferenced"] = add_unreferenced(V, F, seed=seed)
    out["floating"] = add_floating(V, F)
    out["all"] = all_defects(V, F, seed=seed)
    return out


# ----------------------------------------------------------------------------- files

def write_textured_obj(path, V, F, seam_copies: dict):
    """Write a textured OBJ: unique ``v`` positions, faces as ``v/vt`` pairs.

    ``V, F`` is a seam-cut mesh whose duplicated vertices are listed in
    ``seam_copies`` (original index -> copy index, as from :func:`cut_seam`).
    The file stores every position once; the copy only differs in its ``vt``.
    A loader that splits vertices by (position, uv) pairs sees the seam again.
    """
    V = np.asarray(V, float)
    F = np.asarray(F, np.int64)
    n = len(V)
    pos = np.arange(n)
    for v, c in seam_copies.items():
        pos[c] = v
    uniq = np.flatnonzero(pos == np.arange(n))
    new = np.full(n, -1)
    new[uniq] = np.arange(len(uniq))
    vidx = new[pos[F]]
    # texture coordinate per (vertex or copy): a simple projection, the copies shifted by 1 in u
    uv = np.stack([np.arctan2(V[:, 1], V[:, 0]) / (2 * np.pi) + 0.5, 0.5 + 0.5 * V[:, 2]], 1)
    for v, c in seam_copies.items():
        uv[c, 0] += 1.0
    lines = ["# textured scan with a seam\n"]
    lines += [f"v {x!r} {y!r} {z!r}\n" for x, y, z in V[uniq].tolist()]
    lines += [f"vt {u!r} {w!r}\n" for u, w in uv.tolist()]
    lines += [f"f {a + 1}/{ta + 1} {b + 1}/{tb + 1} {c + 1}/{tc + 1}\n"
              for (a, b, c), (ta, tb, tc) in zip(vidx.tolist(), F.tolist())]
    Path(path).write_text("".join(lines))
    return Path(path)


def roundtrip(V, F, path, **load_options):
    """Save with :func:`geomlab.io.save_mesh` and load back with :func:`geomlab.io.load_mesh`."""
    from geomlab import io
    p = io.save_mesh(path, V, F)
    return io.load_mesh(p, **load_options)
