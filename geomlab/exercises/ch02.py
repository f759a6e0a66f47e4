"""Exercises of chapter 2 (meshes): topology, neighbourhoods, the half-edge structure, an edge flip.

Warm-ups: the Euler characteristic, the number of boundary loops, the
one-ring of a vertex and the sorted edge list, from ``F`` alone.
Core: build the half-edge arrays ``next, twin, vertex, face`` (boundary
half-edges included) from ``F`` (§2.3.4), and flip an edge on those arrays
(§2.2.3), both checked by relations rather than by one numbering.

References
----------
M. Botsch, L. Kobbelt, M. Pauly, P. Alliez, B. Lévy, *Polygon Mesh Processing*, AK Peters 2010, §2.2
(half-edge data structures) and §2.3 (edge flips).

Examples
--------
>>> from geomlab.mesh import euler_characteristic
>>> r = check_euler_characteristic(euler_characteristic)
>>> r.passed, r.points
(True, 1.0)
>>> cases("halfedge_arrays")[0].label
'one triangle'
"""
from __future__ import annotations

import numpy as np

from .. import meshgen
from ..adjacency import Adjacency
from ..editing import edge_swap
from ..halfedge import HalfEdgeMesh
from ..mesh import boundary_loops, edges, euler_characteristic
from ._checker import Case, Exercise, case_lookup, exact

__all__ = ["check_euler_characteristic", "check_boundary_loop_count", "check_one_ring", "check_edges",
           "check_halfedge_arrays", "check_edge_flip", "cases", "EXERCISES"]


def _meshes(hidden: bool = False):
    """Face arrays by name: closed, with boundary, non-orientable, with unused vertices; hidden: more."""
    _, Fs = meshgen.icosphere(1)
    _, Ft = meshgen.torus(n_major=10, n_minor=6)
    _, Fd = meshgen.disk(2, 8)
    _, Fh = meshgen.defect_hole(1)
    _, Fm = meshgen.mobius(12, 2)
    Fu = np.concatenate([Fs, Ft + Fs.max() + 4])           # two components, unreferenced vertices between
    Fa = Fd[~np.any(Fd == 0, axis=1)]                      # annulus: the disk without its centre fan
    out = {"icosphere (chi 2)": Fs, "torus (chi 0)": Ft, "disk (1 loop)": Fd,
           "sphere with a hole": Fh, "Möbius strip": Fm, "sphere + torus, unused vertices": Fu,
           "annulus (2 loops)": Fa}
    if hidden:
        rng = np.random.default_rng(202)
        _, Fc = meshgen.cube(2)
        _, Fe = meshgen.hemisphere(8, 3)
        _, F2 = meshgen.torus(n_major=7, n_minor=5)
        Fr = np.concatenate([Fd, Fd + Fd.max() + 1, Fd + 2 * Fd.max() + 2])[rng.permutation(3 * len(Fd))]
        out.update({"subdivided cube (chi 2)": Fc, "hemisphere (1 loop)": Fe,
                    "coarse torus (chi 0)": F2, "three disks, faces shuffled (3 loops)": Fr,
                    "annulus, rows rotated": np.roll(Fa, 1, axis=1)})
    return out


def _int_compare(got, expected):
    try:
        g = int(got)
    except Exception:
        return f"returned {type(got).__name__}; expected an int"
    if g != got:
        return f"returned {got!r}, which is not an integer"
    return None if g == expected else f"is {g}, expected {expected}"


# ----------------------------------------------------------------------------- warm-ups

def _euler_cases(hidden):
    return [Case(k, (F,)) for k, F in _meshes(hidden).items()]


EULER_CHARACTERISTIC = Exercise(
    chapter=2, name="euler_characteristic", kind="warm-up", points=1,
    summary=r"``my_euler_characteristic(F) -> int``: :math:`\chi = v - e + f` (§2.1.8); ``v`` counts only the "
            r"vertices that appear in ``F``, each undirected edge counts once.",
    reference=euler_characteristic, make_cases=_euler_cases, compare=_int_compare)


def _n_loops(F):
    return len(boundary_loops(F))


def _loop_cases(hidden):
    M = _meshes(hidden)
    names = ["icosphere (chi 2)", "disk (1 loop)", "annulus (2 loops)", "sphere with a hole", "Möbius strip",
             "torus (chi 0)"]
    if hidden:
        names += ["hemisphere (1 loop)", "three disks, faces shuffled (3 loops)", "annulus, rows rotated"]
    return [Case(k, (M[k],)) for k in names]


BOUNDARY_LOOP_COUNT = Exercise(
    chapter=2, name="boundary_loop_count", kind="warm-up", points=2,
    summary=r"``my_boundary_loop_count(F) -> int``: the number of boundary loops ``b`` (§2.1.2, §2.1.8): the "
            r"connected components of the graph of the boundary edges (edges with one face).",
    reference=_n_loops, make_cases=_loop_cases, compare=_int_compare)


def _vv(F, v):
    return Adjacency(F).vv(v)


def _set_compare(got, expected):
    try:
        g = np.asarray(got)
        if g.dtype.kind not in "iu" and not (g.dtype.kind == "f" and np.all(g == np.round(g))):
            return f"returned {g.dtype} values; expected vertex indices (integers)"
        g = g.astype(np.int64).ravel()
    except Exception:
        return f"returned {type(got).__name__}; expected an array of vertex indices"
    if g.size != np.unique(g).size:
        return f"{sorted(g.tolist())} contains a vertex twice"
    if sorted(g.tolist()) != sorted(np.asarray(expected).tolist()):
        return f"is {sorted(g.tolist())}, expected (in any order) {sorted(np.asarray(expected).tolist())}"
    return None


def _ring_cases(hidden):
    M = _meshes(hidden)
    Fd = M["disk (1 loop)"]
    out = [Case("icosphere, vertex 0 (valence 5)", (M["icosphere (chi 2)"], 0)),
           Case("icosphere, vertex 20 (valence 6)", (M["icosphere (chi 2)"], 20)),
           Case("disk, centre vertex", (Fd, 0)),
           Case("disk, boundary vertex", (Fd, int(Fd.max()))),
           Case("torus, vertex 7", (M["torus (chi 0)"], 7))]
    if hidden:
        out += [Case("Möbius strip, vertex 3", (M["Möbius strip"], 3)),
                Case("sphere + torus, a torus vertex", (M["sphere + torus, unused vertices"], 50)),
                Case("hemisphere, boundary vertex", (M["hemisphere (1 loop)"], int(M["hemisphere (1 loop)"].max())))]
    return out


ONE_RING = Exercise(
    chapter=2, name="one_ring", kind="warm-up", points=1,
    summary=r"``my_one_ring(F, v) -> array``: the neighbours of vertex ``v`` (the VV relation of §2.3.3), "
            r"in any order, each once.",
    reference=_vv, make_cases=_ring_cases, compare=_set_compare)


def _edges_compare(got, expected):
    try:
        g = np.asarray(got)
    except Exception:
        return f"returned {type(got).__name__}; expected an (e, 2) array"
    if g.shape != expected.shape:
        return f"has shape {g.shape}, expected {expected.shape} (each undirected edge once)"
    problem = exact()(g, expected)
    return None if problem is None else f"{problem} (rows must be (i, j) with i < j, sorted, unique)"


def _edge_cases(hidden):
    M = _meshes(hidden)
    names = ["disk (1 loop)", "icosphere (chi 2)", "Möbius strip"]
    if hidden:
        names += ["sphere + torus, unused vertices", "three disks, faces shuffled (3 loops)"]
    return [Case(k, (M[k],)) for k in names]


EDGES = Exercise(
    chapter=2, name="edges", kind="warm-up", points=1,
    summary=r"``my_edges(F) -> (e, 2)`` int: the unique undirected edges, rows ``(i, j)`` with ``i < j``, "
            r"in lexicographic order (§2.1.3).",
    reference=edges, make_cases=_edge_cases, compare=_edges_compare)


# ----------------------------------------------------------------------------- core: half-edge arrays

def _ref_halfedge_arrays(F):
    F = np.asarray(F, dtype=np.int64)
    hm = HalfEdgeMesh.from_faces(F, np.zeros((int(F.max()) + 1, 3)))
    return hm.next, hm.twin, hm.to, hm.face


def _as_int_arrays(got, names):
    """The student's tuple as int64 arrays, or a message saying what is wrong."""
    try:
        parts = list(got)
    except Exception:
        return None, f"is a {type(got).__name__}; expected a tuple ({', '.join(names)})"
    if len(parts) != len(names):
        return None, f"has {len(parts)} entries; expected {len(names)}: ({', '.join(names)})"
    out = []
    for name, x in zip(names, parts):
        a = np.asarray(x)
        if a.ndim != 1:
            return None, f"{name} has shape {a.shape}; expected a 1-D array with one entry per half-edge"
        if a.dtype.kind not in "iu":
            if a.dtype.kind != "f" or not np.all(np.isfinite(a)) or np.any(a != np.round(a)):
                return None, f"{name} has {a.dtype} values; expected integer indices"
        out.append(a.astype(np.int64))
    if len({a.size for a in out}) != 1:
        return None, "the arrays have lengths " + ", ".join(f"{n} {a.size}" for n, a in zip(names, out)) + \
            "; expected one entry per half-edge in each"
    return out, None


_HE_NAMES = ("next", "twin", "vertex", "face")


def _compare_halfedges(got, expected):
    """Check the half-edge relations of ``got`` against the structure of ``expected`` (any numbering)."""
    arrays, problem = _as_int_arrays(got, _HE_NAMES)
    if problem:
        return problem
    nxt, twin, to, face = arrays
    nxt_e, twin_e, to_e, face_e = (np.asarray(x, dtype=np.int64) for x in expected)
    H, He = to.size, to_e.size
    m, n = int(face_e.max()) + 1, int(to_e.max()) + 1
    n_bnd = int(np.count_nonzero(face_e < 0))
    if H != He:
        return (f"has {H} half-edges; expected {He}: two per undirected edge, i.e. the {3 * m} sides of the {m} face(s) "
                f"plus {n_bnd} boundary half-edges (one per boundary edge, with face -1)")
    for name, a, lo, hi in (("next", nxt, 0, H), ("twin", twin, 0, H), ("vertex", to, 0, n), ("face", face, -1, m)):
        bad = np.flatnonzero((a < lo) | (a >= hi))
        if bad.size:
            return f"{name}[{bad[0]}] = {a[bad[0]]} is out of range [{lo}, {hi})"
    hs = np.arange(H)
    bad = np.flatnonzero(twin[twin] != hs)
    if bad.size:
        h = int(bad[0])
        return f"breaks twin(twin(h)) = h at half-edge {h}: twin({h}) = {twin[h]}, twin({twin[h]}) = {twin[twin[h]]}"
    bad = np.flatnonzero(twin == hs)
    if bad.size:
        return f"has twin({bad[0]}) = {bad[0]}: a half-edge is never its own twin"
    src = to[twin]
    bad = np.flatnonzero(src == to)
    if bad.size:
        h = int(bad[0])
        return (f"has half-edge {h} from vertex {to[h]} to itself (source(h) = vertex(twin(h)) = vertex(h)); "
                f"vertex[h] is the vertex h points to and twin(h) runs back")
    key = src * n + to
    order = np.argsort(key, kind="stable")
    dup = np.flatnonzero(np.diff(key[order]) == 0)
    if dup.size:
        h1, h2 = int(order[dup[0]]), int(order[dup[0] + 1])
        return f"has half-edges {h1} and {h2} both running {src[h1]} -> {to[h1]}; each directed edge occurs once"
    key_e = to_e[twin_e] * n + to_e
    order_e = np.argsort(key_e)
    pos = np.searchsorted(key_e[order_e], key)
    pos = np.minimum(pos, He - 1)
    found = key_e[order_e[pos]] == key
    if not found.all():
        h = int(np.flatnonzero(~found)[0])
        return (f"has half-edge {h} running {src[h]} -> {to[h]}, which is neither a side of a face of F "
                f"(faces run F[f, 0] -> F[f, 1] -> F[f, 2] -> F[f, 0]) nor the reverse of a boundary edge")
    pi = order_e[pos]                                      # student half-edge -> reference half-edge
    bad = np.flatnonzero(face != face_e[pi])
    if bad.size:
        h = int(bad[0])
        fe = int(face_e[pi[h]])
        if fe < 0:
            return (f"gives face[{h}] = {face[h]}, but half-edge {h} ({src[h]} -> {to[h]}) runs along the boundary "
                    f"(no face has the side {src[h]} -> {to[h]}): expected face -1")
        return f"gives face[{h}] = {face[h]}, but half-edge {h} ({src[h]} -> {to[h]}) is a side of face {fe}"
    bad = np.flatnonzero(pi[nxt] != nxt_e[pi])
    if bad.size:
        h = int(bad[0])
        want = int(to_e[nxt_e[pi[h]]])
        g = int(nxt[h])
        if face[h] >= 0:
            return (f"gives next({h}) = {g} ({src[g]} -> {to[g]}), but next of half-edge {h} ({src[h]} -> {to[h]}) "
                    f"must be the following side of face {face[h]}, {to[h]} -> {want} (next^3 = id on a face)")
        return (f"gives next({h}) = {g} ({src[g]} -> {to[g]}), but next of the boundary half-edge {h} "
                f"({src[h]} -> {to[h]}) must be the boundary half-edge leaving {to[h]}, {to[h]} -> {want}")
    return None


def _he_cases(hidden):
    M = _meshes(hidden)
    out = [Case("one triangle", (np.array([[0, 1, 2]]),)),
           Case("two triangles (a square)", (np.array([[0, 1, 2], [0, 2, 3]]),)),
           Case("icosphere (closed)", (M["icosphere (chi 2)"],)),
           Case("disk (one boundary loop)", (M["disk (1 loop)"],)),
           Case("annulus (two boundary loops)", (M["annulus (2 loops)"],)),
           Case("torus", (M["torus (chi 0)"],)),
           Case("sphere + torus, unused vertices", (M["sphere + torus, unused vertices"],))]
    if hidden:
        out += [Case(k, (M[k],)) for k in ("sphere with a hole", "hemisphere (1 loop)",
                                           "three disks, faces shuffled (3 loops)", "annulus, rows rotated")]
        out.append(Case("icosphere(3)", (meshgen.icosphere(3)[1],)))
    return out


HALFEDGE_ARRAYS = Exercise(
    chapter=2, name="halfedge_arrays", kind="core", points=5,
    summary=r"``my_halfedge_arrays(F) -> (next, twin, vertex, face)``, four (H,) int arrays, for a manifold, "
            r"consistently oriented F (m, 3) (§2.3.4): one half-edge per side of each face "
            r"(F[f, 0] -> F[f, 1] -> F[f, 2] -> F[f, 0]) plus one boundary half-edge per boundary edge, running "
            r"the other way; ``vertex[h]`` the vertex h points to, ``face[h]`` its face (-1 on the boundary), "
            r"``twin[h]`` the opposite half-edge, ``next[h]`` the next side of the same face or, on the boundary, "
            r"the boundary half-edge leaving ``vertex[h]``. Any numbering of the half-edges is accepted: the "
            r"check tests the relations.",
    reference=_ref_halfedge_arrays, make_cases=_he_cases, compare=_compare_halfedges,
    reimplements=("geomlab.halfedge.HalfEdgeMesh",))


# ----------------------------------------------------------------------------- core: edge flip

def _hm_from_arrays(nxt, twin, to, face):
    """A HalfEdgeMesh with exactly these arrays (numbering kept), positions zero."""
    H = to.size
    prev = np.empty(H, dtype=np.int64)
    prev[nxt] = np.arange(H)
    n, m = int(to.max()) + 1, int(face.max()) + 1
    src = to[twin]
    vh = np.full(n, -1, dtype=np.int64)
    vh[src] = np.arange(H)
    bnd = np.flatnonzero(face < 0)
    vh[src[bnd]] = bnd                                     # boundary vertices: a boundary half-edge
    fh = np.full(m, -1, dtype=np.int64)
    fh[face[face >= 0]] = np.flatnonzero(face >= 0)
    return HalfEdgeMesh(np.zeros((n, 3)), to.copy(), face.copy(), nxt.copy(), prev, twin.copy(), vh, fh)


def _ref_edge_flip(nxt, twin, to, face, h):
    """geomlab's edge_swap, with the result written back into the input numbering."""
    nxt, twin, to, face = (np.asarray(x, dtype=np.int64) for x in (nxt, twin, to, face))
    h = int(h)
    hm = _hm_from_arrays(nxt, twin, to, face)
    F2 = edge_swap(hm, h // 2, check_convex=False).to_faces()       # same face indices, new rows
    n = int(to.max()) + 1
    t = int(twin[h])
    f0, f1 = int(face[h]), int(face[t])
    a, b = int(to[nxt[h]]), int(to[nxt[t]])
    src = to[twin]
    ids = {int(k): i for i, k in enumerate(src * n + to)}
    ids[b * n + a] = h                                     # h keeps its face f0 and runs b -> a
    ids[a * n + b] = t                                     # twin(h) keeps f1 and runs a -> b
    new_to, new_face, new_next = to.copy(), face.copy(), nxt.copy()
    new_to[h], new_to[t] = a, b
    for f, row in enumerate(F2.tolist()):
        if f not in (f0, f1):
            continue
        sides = [ids[row[k] * n + row[(k + 1) % 3]] for k in range(3)]
        for k in range(3):
            new_face[sides[k]] = f
            new_next[sides[k]] = sides[(k + 1) % 3]
    return new_next, twin.copy(), new_to, new_face


def _compare_flip(got, expected):
    arrays, problem = _as_int_arrays(got, _HE_NAMES)
    if problem:
        return problem
    for name, g, e in zip(_HE_NAMES, arrays, expected):
        problem = exact()(g, e)
        if problem is not None:
            return (f"{name} {problem} (an edge flip keeps every half-edge's number: only the six half-edges of "
                    f"the two triangles change)")
    return None


def _flip_case(label, F, a, b):
    """The half-edge a -> b of the mesh F, in the numbering of HalfEdgeMesh.from_faces."""
    hm = HalfEdgeMesh.from_faces(F, np.zeros((int(np.max(F)) + 1, 3)))
    h = hm.halfedge(a, b)
    return Case(label, (hm.next.copy(), hm.twin.copy(), hm.to.copy(), hm.face.copy(), h))


def _flip_cases(hidden):
    M = _meshes(hidden)
    Fs, Fd, Ft = M["icosphere (chi 2)"], M["disk (1 loop)"], M["torus (chi 0)"]
    out = [_flip_case("square [[0, 1, 2], [0, 2, 3]], half-edge 0 -> 2", np.array([[0, 1, 2], [0, 2, 3]]), 0, 2),
           _flip_case("square, the other half-edge 2 -> 0", np.array([[0, 1, 2], [0, 2, 3]]), 2, 0),
           _flip_case("icosphere, half-edge 0 -> 12", Fs, 0, 12),
           _flip_case("disk, an edge of the centre fan", Fd, 0, 1),
           _flip_case("disk, an edge next to the boundary", Fd, int(Fd[-1, 0]), int(Fd[-1, 1])),
           _flip_case("torus, half-edge 7 -> 8", Ft, 7, 8)]
    if hidden:
        Fc = M["subdivided cube (chi 2)"]
        out += [_flip_case("icosphere, half-edge 12 -> 0", Fs, 12, 0),
                _flip_case("torus, half-edge 13 -> 7", Ft, int(Ft[13, 0]), int(Ft[13, 1])),
                _flip_case("subdivided cube, an edge", Fc, int(Fc[5, 1]), int(Fc[5, 2])),
                _flip_case("hemisphere, an edge from the boundary", M["hemisphere (1 loop)"], 1, 9)]
    return out


EDGE_FLIP = Exercise(
    chapter=2, name="edge_flip", kind="core", points=3,
    summary=r"``my_edge_flip(next, twin, vertex, face, h) -> (next, twin, vertex, face)``: flip the interior edge "
            r"of half-edge h (§2.2.3) on the half-edge arrays, without rebuilding them. With h: u -> w in face "
            r"f0 = (u, w, a) and t = twin(h): w -> u in face f1 = (w, u, b), the result has the faces f0 = (u, b, a) "
            r"and f1 = (w, a, b): h keeps f0 and runs b -> a, t keeps f1 and runs a -> b, the side u -> b moves "
            r"to f0 and w -> a to f1; every other entry and all numbers stay. Return new arrays (do not modify "
            r"the inputs).",
    reference=_ref_edge_flip, make_cases=_flip_cases, compare=_compare_flip,
    reimplements=("geomlab.editing.edge_swap", "geomlab.halfedge.HalfEdgeMesh"))


EXERCISES = (EULER_CHARACTERISTIC, BOUNDARY_LOOP_COUNT, ONE_RING, EDGES, HALFEDGE_ARRAYS, EDGE_FLIP)
cases = case_lookup(EXERCISES)
check_euler_characteristic = EULER_CHARACTERISTIC.checker()
check_boundary_loop_count = BOUNDARY_LOOP_COUNT.checker()
check_one_ring = ONE_RING.checker()
check_edges = EDGES.checker()
check_halfedge_arrays = HALFEDGE_ARRAYS.checker()
check_edge_flip = EDGE_FLIP.checker()
