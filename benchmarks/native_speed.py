"""Benchmark: geomlab against native peers (issue "Native speed where it is still missing").

Rows (ratio = geomlab / peer; below 1 means geomlab is faster), each measured in the
same process, the two calls interleaved ``--repeat`` times; the table gives the minimum
(and the median in brackets) and the load average during the run:

* marching cubes of a sphere SDF on a 256^3 grid (``--small``: 96^3) against
  ``skimage.measure.marching_cubes`` (same vertices; the ambiguous-case triangulation differs);
* harmonic map with the boundary on the circle, the 49k-face cap ``meshgen.hemisphere(256, 96)``
  against ``igl.harmonic`` (same boundary positions, k = 1);
* LSCM with 2 pinned vertices (the farthest boundary pair, as geomlab's default) on the cap and on
  the shared real meshes after ``cut_to_disk`` (the largest disk), against ``igl.lscm``;
* PCA normals with k = 16 of 100k noisy points ``meshgen.scan_points(100000)`` against open3d's
  ``PointCloud.estimate_normals(KDTreeSearchParamKNN(16))``.

A row whose peer is not installed is skipped with a message (``pip install "geomlab[bench]"``;
open3d 0.20 is a 400 MB wheel: install it into a separate venv with numpy, scipy, libigl,
scikit-image and run this script there with ``PYTHONPATH=<repo>``).

    python benchmarks/native_speed.py [--repeat 7] [--small] [--only marching,harmonic,lscm,normals]
"""
from __future__ import annotations

import argparse
import glob
import os
import time

import numpy as np

from geomlab import meshgen
from geomlab.marching import marching_cubes
from geomlab.normal_estimation import pca_normals
from geomlab.parametrization import _farthest_boundary_pair, boundary_loop, cut_to_disk, harmonic, lscm, map_boundary

MESHES = os.environ.get("GEOMLAB_SHARED_MESHES", "/work/shared/meshes")


def interleaved(fs, repeat):
    """Run the callables of ``fs`` round-robin ``repeat`` times: {name: (min, median, last result)}."""
    times = {k: [] for k in fs}
    out = {}
    for _ in range(repeat):
        for k, f in fs.items():
            t = time.perf_counter()
            out[k] = f()
            times[k].append(time.perf_counter() - t)
    return {k: (min(v), float(np.median(v)), out[k]) for k, v in times.items()}


def peer(module):
    try:
        return __import__(module, fromlist=["_"])
    except ImportError:
        return None


def row(rows, op, mesh, peer_name, r, check):
    (g, gm, _), (p, pm, _) = r["geomlab"], r["peer"]
    rows.append((op, mesh, peer_name, g, gm, p, pm, check))


def bench_marching(rows, a):
    skm = peer("skimage.measure")
    n = 96 if a.small else 256
    x = np.linspace(-1.0, 1.0, n)
    X, Y, Z = np.meshgrid(x, x, x, indexing="ij")
    A = np.sqrt(X ** 2 + Y ** 2 + Z ** 2) - 0.8
    h = x[1] - x[0]
    if skm is None:
        print("skip marching cubes: scikit-image is not installed (pip install scikit-image)")
        return
    r = interleaved({"geomlab": lambda: marching_cubes(A, spacing=h, origin=-1.0),
                     "peer": lambda: skm.marching_cubes(A, 0.0, spacing=(h, h, h))}, a.repeat)
    (V, F), (v, f) = r["geomlab"][2], r["peer"][2][:2]
    err = np.abs(np.sort(V + 1.0, axis=0) - np.sort(v, axis=0)).max() if len(V) == len(v) else np.inf
    row(rows, "marching cubes", f"sphere SDF {n}^3 ({len(F)} faces)", "skimage", r,
        f"sorted vertices differ by {err:.1e}")


def _cap(small):
    return meshgen.hemisphere(64, 24) if small else meshgen.hemisphere(256, 96)


def bench_harmonic(rows, a):
    igl = peer("igl")
    if igl is None:
        print("skip harmonic: libigl is not installed (pip install libigl)")
        return
    V, F = _cap(a.small)
    loop = boundary_loop(F)
    bc = map_boundary(V, loop)
    r = interleaved({"geomlab": lambda: harmonic(V, F),
                     "peer": lambda: igl.harmonic(V, F, loop, bc, 1)}, a.repeat)
    err = np.abs(r["geomlab"][2] - r["peer"][2]).max()
    row(rows, "harmonic map, circle", f"cap ({len(F)} faces)", "igl.harmonic", r, f"max |UV - UV_igl| = {err:.1e}")


def _largest_disk(V, F):
    from geomlab.mesh import split_components
    Vc, Fc, _ = cut_to_disk(V, F)
    parts = split_components(Vc, Fc)
    Vi, Fi = max(parts, key=lambda p: len(p[1]))[:2]
    return Vi, Fi, len(parts)


def bench_lscm(rows, a):
    igl = peer("igl")
    if igl is None:
        print("skip LSCM: libigl is not installed (pip install libigl)")
        return
    from geomlab.io import load_mesh
    cases = [("cap", *_cap(a.small), 1)]
    for path in sorted(glob.glob(os.path.join(MESHES, "*.obj"))):
        name = os.path.splitext(os.path.basename(path))[0]
        if a.small and name == "stanford-bunny":
            continue
        V, F = load_mesh(path)[:2]
        cases.append((name + " cut", *_largest_disk(V, F)))
    if len(cases) == 1:
        print(f"LSCM: no shared meshes in {MESHES} (set GEOMLAB_SHARED_MESHES); only the cap")
    for name, V, F, parts in cases:
        p = np.array(_farthest_boundary_pair(V, boundary_loop(F)))
        bc = np.array([[0.0, 0.0], [np.linalg.norm(V[p[1]] - V[p[0]]), 0.0]])
        r = interleaved({"geomlab": lambda: lscm(V, F), "peer": lambda: igl.lscm(V, F, p, bc)}, a.repeat)
        UV, UVi = r["geomlab"][2], r["peer"][2][0]
        err = np.abs(UV - UVi).max() / np.abs(UVi).max()
        where = f"{name} ({len(F)} faces" + (f", largest of {parts} disks)" if parts > 1 else ")")
        row(rows, "LSCM, 2 pins", where, "igl.lscm", r, f"max |UV - UV_igl| / max |UV| = {err:.1e}")


def bench_normals(rows, a):
    o3d = peer("open3d")
    n = 20000 if a.small else 100000
    P = meshgen.scan_points(n)[0]
    if o3d is None:
        print("skip PCA normals: open3d is not installed (pip install open3d, in a separate venv)")
        return

    def o3d_normals():
        pc = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(P))
        pc.estimate_normals(o3d.geometry.KDTreeSearchParamKNN(16))
        return np.asarray(pc.normals)
    r = interleaved({"geomlab": lambda: pca_normals(P, k=16), "peer": o3d_normals}, a.repeat)
    N, No = r["geomlab"][2][0], r["peer"][2]
    dev = float(np.degrees(np.arccos(np.clip(np.abs(np.einsum("ij,ij->i", N, No)), 0, 1))).max())
    row(rows, "PCA normals, k = 16", f"{n} noisy points", "open3d", r, f"max angle to open3d {dev:.1e} deg")


BENCHES = {"marching": bench_marching, "harmonic": bench_harmonic, "lscm": bench_lscm, "normals": bench_normals}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeat", type=int, default=7)
    ap.add_argument("--small", action="store_true", help="smaller inputs (a quick smoke run)")
    ap.add_argument("--only", default=",".join(BENCHES), help="comma-separated subset of " + ",".join(BENCHES))
    a = ap.parse_args(argv)
    load0 = os.getloadavg()
    rows = []
    for name in a.only.split(","):
        BENCHES[name.strip()](rows, a)
    load1 = os.getloadavg()
    print(f"\nload average (1 min) {load0[0]:.1f} at the start, {load1[0]:.1f} at the end; "
          f"{os.cpu_count()} cores; min (median) of {a.repeat} interleaved runs\n")
    print("| operation | mesh | peer | geomlab | peer | ratio | check |")
    print("|---|---|---|---|---|---|---|")
    for op, mesh, pn, g, gm, p, pm, check in rows:
        print(f"| {op} | {mesh} | {pn} | {1e3 * g:.0f} ms ({1e3 * gm:.0f}) | {1e3 * p:.0f} ms ({1e3 * pm:.0f}) "
              f"| {g / p:.2f}x ({gm / pm:.2f}x) | {check} |")


if __name__ == "__main__":
    main()
