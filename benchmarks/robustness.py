"""Timings of the public geomlab functions on the 84k-face noisy scan, and agreement with references.

Run:  .venv/bin/python benchmarks/robustness.py [--quick]

Prints one table row per function: wall time on the clean 84k-face scan
(``tests/robust_meshes.big_scan``) and on its "open" variant (3 holes, a
texture seam, a floating component), the outcome on the worst scan
(``all_defects``: ok / ValueError / crash) and, where an independent library
is installed, its time and the max relative difference.  ``--quick`` uses the
21k-face scan instead.
"""
from __future__ import annotations

import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tests"))
import robust_meshes as rm  # noqa: E402

from geomlab import adjacency, ddg, halfedge, io, laplacian, smoothing  # noqa: E402
from geomlab import mesh as gm  # noqa: E402
from geomlab.geodesics import HeatSolver, dijkstra, trace  # noqa: E402


def timed(fn, *a, **k):
    t0 = time.perf_counter()
    try:
        out = fn(*a, **k)
        status = "ok"
    except ValueError as exc:
        out, status = None, "ValueError: " + str(exc)[:40]
    except Exception as exc:                          # noqa: BLE001 - this is what we report
        out, status = None, f"CRASH {type(exc).__name__}"
    return time.perf_counter() - t0, out, status


def main(quick=False):
    if quick:
        V, F = rm.scan(10500, seed=1)
    else:
        V, F = rm.big_scan(seed=1)
    Vh, Fh, _ = rm.punch_holes(V, F, radii=(0.05, 0.1, 0.2), seed=1)
    Vs, Fs, _ = rm.cut_seam(Vh, Fh)
    Vo, Fo, _ = rm.add_floating(Vs, Fs)
    Va, Fa, _ = rm.all_defects(V, F, seed=1)
    s = int(F[0, 0])
    try:
        import igl
    except ImportError:
        igl = None
    try:
        import potpourri3d as pp3d
    except ImportError:
        pp3d = None

    rows = []

    def bench(name, fn, ref=None, compare=None):
        t1, out, st1 = timed(fn, V, F)
        t2, _, st2 = timed(fn, Vo, Fo)
        _, _, st3 = timed(fn, Va, Fa)
        tr, diff = "", ""
        if ref is not None and out is not None:
            t0 = time.perf_counter()
            r = ref(V, F)
            tr = f"{time.perf_counter() - t0:7.3f}"
            diff = f"{compare(out, r):.1e}"
        rows.append((name, f"{t1:7.3f}" if st1 == "ok" else st1, f"{t2:7.3f}" if st2 == "ok" else st2, st3, tr, diff))

    def rel(a, b):
        a = a.toarray() if hasattr(a, "toarray") else np.asarray(a)
        b = b.toarray() if hasattr(b, "toarray") else np.asarray(b)
        return float(np.abs(a - b).max() / np.abs(b).max())

    def sparse_rel(a, b):
        return float(abs(a - b).max() / abs(b).max())

    bench("mesh.topology", lambda V, F: gm.topology(F))
    bench("mesh.boundary_loops", lambda V, F: gm.boundary_loops(F))
    bench("mesh.connected_components", lambda V, F: gm.connected_components(F))
    bench("mesh.orient", lambda V, F: gm.orient(F))
    bench("adjacency.Adjacency + vv", lambda V, F: adjacency.Adjacency(F, n_vertices=len(V)).matrix("vv"))
    bench("HalfEdgeMesh.from_faces", lambda V, F: halfedge.HalfEdgeMesh.from_faces(F, V))
    bench("ddg.vertex_normals", lambda V, F: ddg.vertex_normals(V, F),
          (lambda V, F: igl.per_vertex_normals(V, F, igl.PER_VERTEX_NORMALS_WEIGHTING_TYPE_ANGLE)) if igl else None, rel)
    bench("ddg.face_areas", lambda V, F: ddg.face_areas(V, F))
    bench("ddg.angle_defect", lambda V, F: ddg.angle_defect(V, F),
          (lambda V, F: igl.gaussian_curvature(V, F)) if igl else None, lambda a, b: float(np.abs(a - b).max()))
    bench("ddg.mean_curvature", lambda V, F: ddg.mean_curvature(V, F))
    bench("ddg.principal_curvatures", lambda V, F: ddg.principal_curvatures(V, F))
    bench("laplacian.cotan_laplacian", lambda V, F: laplacian.cotan_laplacian(V, F),
          (lambda V, F: igl.cotmatrix(V, F)) if igl else None, sparse_rel)
    bench("laplacian.mass_matrix", lambda V, F: laplacian.mass_matrix(V, F),
          (lambda V, F: igl.massmatrix(V, F, igl.MASSMATRIX_TYPE_VORONOI)) if igl else None, sparse_rel)
    bench("laplacian.gradient", lambda V, F: laplacian.gradient(V, F))
    bench("smoothing.taubin(10)", lambda V, F: smoothing.taubin(V, F, iterations=10))
    bench("smoothing.implicit(1)", lambda V, F: smoothing.implicit(V, F, dt=1e-5))
    bench("smoothing.spectral(k=30)", lambda V, F: smoothing.spectral(V, F, k=30))
    bench("HeatSolver(V,F)", lambda V, F: HeatSolver(V, F))
    bench("heat.distance(s)", lambda V, F: HeatSolver(V, F).distance(int(F[0, 0])),
          (lambda V, F: pp3d.MeshHeatMethodDistanceSolver(V, F).compute_distance(s)) if pp3d else None,
          lambda a, b: float(np.median(np.abs(a - b)[b > 0.1] / b[b > 0.1])))
    bench("geodesics.dijkstra", lambda V, F: dijkstra(V, F, int(F[0, 0])))
    bench("geodesics.trace(len 2)", lambda V, F: trace(V, F, int(F[0, 0]), 0.5, 2.0))
    bench("io.merge_duplicate_vertices", lambda V, F: io.merge_duplicate_vertices(V, F))

    head = ("function", "clean[s]", "open[s]", "worst scan", "ref[s]", "rel.diff")
    w = [max(len(str(r[i])) for r in rows + [head]) for i in range(len(head))]
    print(f"mesh: {len(F)} faces (clean), {len(Fo)} (open: holes+seam+floating), {len(Fa)} (all defects)")
    for r in [head] + rows:
        print("  ".join(str(x).ljust(w[i]) for i, x in enumerate(r)))


if __name__ == "__main__":
    main(quick="--quick" in sys.argv)
