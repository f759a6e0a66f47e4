"""Reading and writing triangle meshes: OBJ, PLY, OFF and STL (§2.3.2, indexed face sets).

Round-trip guarantees
---------------------
``save_mesh`` followed by ``load_mesh`` returns **exactly** the same arrays
for OBJ, PLY and OFF: the same vertex order, the same faces in the same
order, unreferenced vertices kept and every float64 coordinate bit for bit.
To get this, the writers are geomlab's own (OBJ and OFF in ASCII with
``repr`` — the shortest decimal string that parses back to the same
double — and PLY in binary little-endian with ``double`` coordinates;
trimesh's own exporters round to 8–10 digits or to float32), and the files
are read back with trimesh with ``process=False`` and
``maintain_order=True`` (no merging, reordering or dropping).

STL is different by design: it stores *unindexed* float32 triangles.  On
saving, coordinates are rounded to float32; on loading, corners with
bit-identical coordinates are merged (in order of first appearance, see
:func:`merge_duplicate_vertices`).  What survives an STL round trip is
therefore the triangle soup ``V[F]`` rounded to float32, face order and
corner order; vertex indices are renumbered in order of first use and
unreferenced vertices are lost.

Polygons
--------
Files with quads or larger polygons are accepted and triangulated on
loading (by trimesh): a quad ``a b c d`` becomes ``(a, b, c), (c, d, a)``,
an n-gon is fanned from its first vertex.  Both are exact for convex
planar polygons.

Seams
-----
Many exporters (and every format with per-vertex texture coordinates) write one
vertex per (position, uv) pair, so vertices along a texture seam are duplicated
and the mesh falls apart into charts.  ``load_mesh(path, merge_seams=True)``
merges vertices with bit-identical positions; :func:`merge_duplicate_vertices`
does the same on arrays and returns the index map (and hence how many were
merged).  An OBJ whose faces share ``v`` entries and differ only in their
``vt`` indices (``f 1/1 2/7 3/3``) is read with the shared positions, i.e.
already without seams; texture coordinates are not kept.
"""
from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from ._validate import as_faces, as_points, as_positive, check_mesh

__all__ = ["load_mesh", "save_mesh", "merge_duplicate_vertices", "FORMATS"]

FORMATS = (".obj", ".ply", ".off", ".stl")


def _ext(path, *, name="path") -> str:
    p = Path(path)
    ext = p.suffix.lower()
    if ext not in FORMATS:
        raise ValueError(f"{name}: unsupported file extension {p.suffix!r} in {str(p)!r}; "
                         f"expected one of {', '.join(FORMATS)}")
    return ext


def merge_duplicate_vertices(V, F, *, tol: float = 0.0):
    """Merge coincident vertices (texture seams, STL soups) and renumber faces.

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
    tol : float, >= 0
        ``0`` merges bit-identical positions only.  ``tol > 0`` merges every
        group of vertices connected by pairs closer than ``tol`` (transitively).

    Returns
    -------
    V2 : (k, 3) float64
        One vertex per group, at the position of the group's lowest-index
        vertex; groups are ordered by their lowest index, so vertices that
        are not merged keep their relative order.
    F2 : (m2, 3) int64
        ``index_map[F]`` with faces that became degenerate (two corners in
        one group) removed (only possible with ``tol > 0`` or if ``F``
        connects coincident vertices).
    index_map : (n,) int64
        New index of every old vertex; ``n - k`` vertices were merged away.

    Raises
    ------
    ValueError
        Invalid mesh or negative ``tol``.

    Notes
    -----
    Vertices :math:`i, j` are merged when :math:`\\|v_i - v_j\\| \\le tol`
    (union–find over the pairs found by a KD-tree), or when
    :math:`v_i = v_j` exactly if ``tol == 0``.

    Examples
    --------
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0], [1, 0, 0], [1, 1, 0]])
    >>> F = np.array([[0, 1, 2], [3, 4, 2]])
    >>> V2, F2, idx = merge_duplicate_vertices(V, F)
    >>> len(V) - len(V2), F2.tolist()
    (1, [[0, 1, 2], [1, 3, 2]])
    """
    V, F = check_mesh(V, F)
    tol = as_positive(tol, name="tol", allow_zero=True)
    n = V.shape[0]
    if tol == 0:
        _, first, inv = np.unique(V, axis=0, return_index=True, return_inverse=True)
        rep = first[inv.ravel()]                          # lowest index with the same position
    else:
        from scipy.sparse import coo_matrix
        from scipy.sparse.csgraph import connected_components
        from scipy.spatial import cKDTree
        pairs = cKDTree(V).query_pairs(tol, output_type="ndarray")
        A = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
        _, lab = connected_components(A, directed=False)
        low = np.full(lab.max() + 1, n)
        np.minimum.at(low, lab, np.arange(n))
        rep = low[lab]
    keep = rep == np.arange(n)
    new_of_rep = np.cumsum(keep) - 1
    index_map = new_of_rep[rep].astype(np.int64)
    F2 = index_map[F]
    S = np.sort(F2, axis=1)
    ok = np.all(S[:, 1:] != S[:, :-1], axis=1)
    return np.ascontiguousarray(V[keep]), np.ascontiguousarray(F2[ok]), index_map


def _write_obj(path, V, F):
    lines = ["# geomlab indexed face set (float64, repr digits)\n"]
    lines += [f"v {x!r} {y!r} {z!r}\n" for x, y, z in V.tolist()]
    lines += [f"f {a} {b} {c}\n" for a, b, c in (F + 1).tolist()]
    Path(path).write_text("".join(lines))


def _write_off(path, V, F):
    lines = [f"OFF\n{len(V)} {len(F)} 0\n"]
    lines += [f"{x!r} {y!r} {z!r}\n" for x, y, z in V.tolist()]
    lines += [f"3 {a} {b} {c}\n" for a, b, c in F.tolist()]
    Path(path).write_text("".join(lines))


def _write_ply(path, V, F):
    if len(V) > np.iinfo(np.int32).max:
        raise ValueError(f"V: {len(V)} vertices do not fit in a PLY int index; expected < 2**31")
    header = ("ply\nformat binary_little_endian 1.0\ncomment geomlab float64 mesh\n"
              f"element vertex {len(V)}\nproperty double x\nproperty double y\nproperty double z\n"
              f"element face {len(F)}\nproperty list uchar int vertex_indices\nend_header\n")
    fd = np.zeros(len(F), dtype=[("count", "u1"), ("index", "<i4", (3,))])
    fd["count"] = 3
    fd["index"] = F
    with open(path, "wb") as fh:
        fh.write(header.encode("ascii"))
        fh.write(V.astype("<f8").tobytes())
        fh.write(fd.tobytes())


_PLY_HEADER = re.compile(
    rb"ply\nformat binary_little_endian 1.0\ncomment geomlab float64 mesh\n"
    rb"element vertex (\d+)\nproperty double x\nproperty double y\nproperty double z\n"
    rb"element face (\d+)\nproperty list uchar int vertex_indices\nend_header\n")


def _read_geomlab_ply(path):
    """Fast path for PLY files written by :func:`save_mesh` (exactly our header); else None.

    Avoids importing trimesh (~0.7 s) for the course data sets; the result
    is identical to trimesh's reader (tested).
    """
    with open(path, "rb") as fh:
        head = fh.read(400)
        m = _PLY_HEADER.match(head)
        if m is None:
            return None
        n, k = int(m.group(1)), int(m.group(2))
        fh.seek(m.end())
        body = fh.read()
    if len(body) != 24 * n + 13 * k:
        return None
    V = np.frombuffer(body, dtype="<f8", count=3 * n).reshape(n, 3).astype(np.float64)
    fd = np.frombuffer(body, dtype=[("count", "u1"), ("index", "<i4", (3,))], offset=24 * n, count=k)
    if k and np.any(fd["count"] != 3):
        return None
    return V, fd["index"].astype(np.int64)


def _write_stl(path, V, F):
    import trimesh
    trimesh.Trimesh(V, F, process=False).export(str(path), file_type="stl")


def save_mesh(path, V, F) -> Path:
    """Write a triangle mesh to OBJ, PLY, OFF or STL (chosen by the extension).

    Parameters
    ----------
    path : str or Path
        Output file; its extension (case-insensitive) picks the format.
        The parent directory must exist.
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int

    Returns
    -------
    path : Path
        The written file.

    Raises
    ------
    ValueError
        Invalid mesh (shape, NaN, index range), unsupported extension or a
        missing parent directory.

    Notes
    -----
    OBJ/OFF: ASCII with ``repr`` floats; PLY: binary little-endian doubles.
    These three round-trip exactly through :func:`load_mesh`.  STL: binary
    float32 triangle soup (lossy, see the module docstring).

    Examples
    --------
    >>> import tempfile, os
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(1)
    >>> p = save_mesh(os.path.join(tempfile.mkdtemp(), "ico.ply"), V, F)
    >>> V2, F2 = load_mesh(p)
    >>> bool(np.array_equal(V, V2) and np.array_equal(F, F2))
    True
    """
    ext = _ext(path)
    V, F = check_mesh(V, F)
    p = Path(path)
    if not p.parent.is_dir():
        raise ValueError(f"path: directory {str(p.parent)!r} does not exist; expected an existing directory")
    {".obj": _write_obj, ".off": _write_off, ".ply": _write_ply, ".stl": _write_stl}[ext](p, V, F)
    return p


def load_mesh(path, *, merge_seams: bool = False):
    """Read a triangle mesh from OBJ, PLY, OFF or STL, exactly as stored.

    Parameters
    ----------
    path : str or Path
        Input file; its extension (case-insensitive) picks the format.
    merge_seams : bool
        Merge vertices with bit-identical positions (texture seams), see
        :func:`merge_duplicate_vertices`.  STL files are always merged this way.

    Returns
    -------
    V : (n, 3) float64
        Vertex positions in file order (no vertex is dropped or reordered).
    F : (m, 3) int64
        Triangles in file order; polygons are triangulated (module docstring).

    Raises
    ------
    ValueError
        Unsupported extension, missing file, unreadable file, a file with no
        vertices or no faces, NaN/inf coordinates, face indices out of range
        or faces repeating a vertex.

    Notes
    -----
    Read by ``trimesh.load(path, process=False, maintain_order=True)``.

    Examples
    --------
    >>> import tempfile, os
    >>> from geomlab.meshgen import defect_seam
    >>> V, F = defect_seam(8, 4)
    >>> p = save_mesh(os.path.join(tempfile.mkdtemp(), "seam.obj"), V, F)
    >>> len(load_mesh(p)[0]), len(load_mesh(p, merge_seams=True)[0])
    (29, 26)
    """
    ext = _ext(path)
    p = Path(path)
    if not p.is_file():
        raise ValueError(f"path: file {str(p)!r} does not exist; expected an existing {ext} file")
    fast = _read_geomlab_ply(p) if ext == ".ply" else None
    if fast is not None:
        V, F = fast
        V = as_points(V, name=f"vertices of {p.name}", dim=3)
        F = as_faces(F, n_vertices=V.shape[0], name=f"faces of {p.name}")
        return merge_duplicate_vertices(V, F)[:2] if merge_seams else (V, F)
    import trimesh
    try:
        mesh = trimesh.load(str(p), file_type=ext[1:], process=False, maintain_order=True, force="mesh")
    except Exception as exc:
        raise ValueError(f"path: could not read {str(p)!r} as {ext} ({type(exc).__name__}: {exc})") from None
    V = np.asarray(getattr(mesh, "vertices", np.zeros((0, 3))))
    F = np.asarray(getattr(mesh, "faces", np.zeros((0, 3), dtype=np.int64)))
    if V.size == 0:
        raise ValueError(f"path: {str(p)!r} contains no vertices; expected a triangle mesh")
    if F.size == 0:
        raise ValueError(f"path: {str(p)!r} contains no faces; expected a triangle mesh "
                         "(use numpy/np.load for point clouds)")
    V = as_points(V, name=f"vertices of {p.name}", dim=3)
    F = as_faces(F, n_vertices=V.shape[0], name=f"faces of {p.name}")
    if merge_seams or ext == ".stl":
        V, F, _ = merge_duplicate_vertices(V, F)
    return V, F
