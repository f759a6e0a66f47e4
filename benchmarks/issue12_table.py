"""The table of issue 12 ("Native speed where it is still missing"), every row with its peer in one run.

Each row times geomlab and the native peer in the same process, the two calls interleaved
``--repeat`` times (round-robin, so a load spike hits both), and prints the minimum and, in
brackets, the median; ratio = geomlab / peer (below 1: geomlab is faster).  The machine may be
shared, so the 1-minute load average is printed with every row and at the start and the end.

Rows (meshes: the course data sets of ``geomlab.data``, the icospheres of ``geomlab.meshgen`` and,
when ``../shared/meshes`` (or ``$GEOMLAB_SHARED_MESHES``) is there, cow and teapot repaired by
``geomlab.mesh.make_manifold``, as the peers refuse non-manifold input):

* exact geodesic (MMP) from one source, ``ExactGeodesics(V, F).propagate(s)`` (set-up included)
  against pygeodesic's ``PyGeodesicAlgorithmExact`` (construction + ``geodesicDistances``), on
  icospheres with 20k and 80k faces and on the real meshes;
* fast marching from one source, ``fast_marching(V, F, s)`` against potpourri3d's
  ``MeshFastMarchingDistanceSolver`` (construction + ``compute_distance``; geometry-central's
  fast marching: no unfolding of obtuse angles, so the distances differ where there are some);
* heat method set-up (``HeatSolver(V, F)``) and one solve (``.distance(s)``) against potpourri3d's
  ``MeshHeatMethodDistanceSolver`` (same ``t = h^2``; potpourri3d uses Neumann boundary conditions,
  geomlab their average with Dirichlet, so on meshes with boundary the distances differ and geomlab
  factorizes one matrix more);
* Dijkstra one-shot ``dijkstra(V, F, s)`` against scipy: the edge CSR built from the half-edge keys
  (sort + unique, ``csr_matrix`` from COO) + ``scipy.sparse.csgraph.dijkstra``; and the search alone
  (``dijkstra_graph`` against ``csgraph.dijkstra`` on the same prebuilt graph);
* marching cubes, harmonic map, LSCM and PCA normals: the rows of ``benchmarks/native_speed.py``.

A row whose peer is not installed is skipped with a message (``pip install "geomlab[bench]"``).
open3d (the normals peer) is a 400 MB wheel kept out of the main environment: with
``--other-python PATH`` (or ``$GEOMLAB_BENCH_PYTHON``) every bench whose peer is not installed here
runs in a subprocess of that interpreter (a venv with the peer, numpy, scipy, numba; this repository
on ``PYTHONPATH``), geomlab and the peer again in one process, and its rows join this table (marked
with the interpreter).  The numba kernels are loaded (or compiled) before timing.

    python benchmarks/issue12_table.py                         # everything (several minutes)
    python benchmarks/issue12_table.py --quick                 # smaller inputs, 3 rounds, no 80k exact
    python benchmarks/issue12_table.py --only fmm,heat,dijkstra --repeat 5
    python benchmarks/issue12_table.py --other-python /tmp/bench-o3d/bin/python   # + open3d, skimage rows
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

import native_speed  # noqa: E402
from geomlab import data, meshgen  # noqa: E402

MESHES = os.environ.get("GEOMLAB_SHARED_MESHES", str(ROOT.parent / "shared" / "meshes"))


def load1():
    return os.getloadavg()[0]


def interleaved(fs, repeat):
    """{name: (min, median, last result)} of the callables ``fs`` run round-robin ``repeat`` times."""
    return native_speed.interleaved(fs, repeat)


def peer(module):
    return native_speed.peer(module)


def max_diff(d, ref):
    """``max |d - ref|`` where both are finite, and whether they are unreached (inf) at the same vertices."""
    d, ref = np.asarray(d, float), np.asarray(ref, float)
    same = np.array_equal(np.isinf(d), np.isinf(ref))
    ok = np.isfinite(d) & np.isfinite(ref)
    return f"max |diff| = {np.abs(d - ref)[ok].max():.1e}" + ("" if same else " (unreached vertices differ)")


def add(rows, op, mesh, peer_name, r, check):
    (g, gm, _), (p, pm, _) = r["geomlab"], r["peer"]
    rows.append(dict(op=op, mesh=mesh, peer=peer_name, g=g, gm=gm, p=p, pm=pm, check=check, load=load1()))


def real_meshes(quick):
    """(name, V, F) of the real-mesh rows: course data (bumpy sphere, genus 2, scan) and the shared meshes."""
    out = [("bumpy sphere", *data.load("bumpy_sphere")), ("genus2", *data.load("genus2"))]
    if not quick:
        out.append(("course scan", *data.load("scan")))
    if os.path.isfile(os.path.join(MESHES, "cow.obj")):
        from geomlab.io import load_mesh
        from geomlab.mesh import make_manifold
        for name in ("cow", "teapot"):
            V, F = load_mesh(os.path.join(MESHES, f"{name}.obj"))[:2]
            V, F, _ = make_manifold(V, F)
            used = np.unique(F)                       # the peers refuse unreferenced vertices
            remap = np.full(len(V), -1)
            remap[used] = np.arange(used.size)
            out.insert(1, (f"{name} (make_manifold)", V[used], remap[F]))
    else:
        print(f"(no shared meshes in {MESHES}: cow and teapot rows skipped; set GEOMLAB_SHARED_MESHES)")
    return out


def _component_of(V, F, s):
    """The submesh (V, F, new index of s) of the component of vertex ``s`` (geomlab.mesh.split_components)."""
    from geomlab.mesh import split_components
    for Vi, Fi, vertices, _ in split_components(V, F):
        where = np.flatnonzero(vertices == s)
        if where.size:
            return Vi, Fi, int(where[0])
    raise ValueError(f"vertex {s} is on no face")


def _label(name, F):
    return f"{name} ({len(F)} faces)"


def _source(F):
    return int(F[0, 0])


# ----------------------------------------------------------------------------- geodesics

def bench_exact(rows, a):
    pyg = peer("pygeodesic.geodesic")
    if pyg is None:
        print("skip exact geodesics: pygeodesic is not installed (pip install pygeodesic)")
        return
    from geomlab.geodesics.exact import ExactGeodesics
    ExactGeodesics(*meshgen.icosphere(2), method="compiled").propagate(0)          # load the kernel
    cases = [("icosphere(5)", *meshgen.icosphere(5))]
    if not a.quick:
        cases.append(("icosphere(6)", *meshgen.icosphere(6)))
    cases += real_meshes(a.quick)

    def ours(V, F, s):
        g = ExactGeodesics(V, F)
        g.propagate(s)
        return g.distance

    def theirs(V, F, s):
        return pyg.PyGeodesicAlgorithmExact(V, F).geodesicDistances(np.array([s]), None)[0]
    for name, V, F in cases:
        s = _source(F)
        rep = 1 if len(F) > 50000 else a.exact_repeat
        try:
            theirs(V, F, s) if len(F) < 50000 else None
        except Exception as exc:
            # pygeodesic on several components: unreached vertices get an uninitialised source
            # index (an OverflowError some runs, not others); both then run on the source's component
            print(f"exact geodesics on {name}: pygeodesic fails ({type(exc).__name__}: {exc}); "
                  "both run on the component of the source")
            V, F, s = _component_of(V, F, s)
            name = f"{name}, the source's component"
        r = interleaved({"geomlab": lambda: ours(V, F, s), "peer": lambda: theirs(V, F, s)}, rep)
        d, ref = r["geomlab"][2], r["peer"][2]
        ok = np.isfinite(d) & (ref < 1e100)                     # pygeodesic: huge values where unreached
        add(rows, "exact geodesic (MMP), one source", _label(name, F), "pygeodesic", r,
            f"max |d - d_pyg| = {np.abs(d - ref)[ok].max():.1e}")


def bench_fmm(rows, a):
    pp3d = peer("potpourri3d")
    if pp3d is None:
        print("skip fast marching: potpourri3d is not installed (pip install potpourri3d)")
        return
    from geomlab.geodesics.fast_marching import FastMarching, fast_marching
    FastMarching(*meshgen.disk(4, 12), method="auto").distance(0)                 # load the kernels
    for name, V, F in real_meshes(a.quick):
        s = _source(F)
        r = interleaved({"geomlab": lambda: fast_marching(V, F, s),
                         "peer": lambda: pp3d.MeshFastMarchingDistanceSolver(V, F).compute_distance([[(s, [])]])},
                        a.repeat)
        d, ref = r["geomlab"][2], np.asarray(r["peer"][2])
        ok = np.isfinite(d) & np.isfinite(ref) & (ref > 0)
        rel = np.abs(d - ref)[ok] / ref[ok]
        add(rows, "fast marching, one source", _label(name, F), "potpourri3d FMM", r,
            f"median |d - d_pp3d| / d_pp3d = {np.median(rel):.1e} (geomlab unfolds obtuse angles)")


def bench_heat(rows, a):
    pp3d = peer("potpourri3d")
    if pp3d is None:
        print("skip heat method: potpourri3d is not installed (pip install potpourri3d)")
        return
    from geomlab.geodesics.heat import HeatSolver
    cases = real_meshes(a.quick) + ([] if a.quick else [("icosphere(6)", *meshgen.icosphere(6))])
    for name, V, F in cases:
        s = _source(F)
        r = interleaved({"geomlab": lambda: HeatSolver(V, F), "peer": lambda: pp3d.MeshHeatMethodDistanceSolver(V, F)},
                        a.repeat)
        H, P = r["geomlab"][2], r["peer"][2]
        bnd = bool(H._boundary_vertices.any())
        add(rows, "heat method: set-up", _label(name, F), "potpourri3d", r,
            f"backend {H.backend}; {'3 factorizations (boundary: average of Neumann and Dirichlet)' if bnd else '2 factorizations'}")
        r = interleaved({"geomlab": lambda: H.distance(s), "peer": lambda: P.compute_distance(s)}, a.repeat)
        d, ref = r["geomlab"][2], r["peer"][2]
        ok = np.isfinite(d) & (ref > 0.1 * ref.max())
        add(rows, "heat method: solve", _label(name, F), "potpourri3d", r,
            f"median relative difference {np.median(np.abs(d - ref)[ok] / ref[ok]):.1e}"
            + (" (boundary conditions differ)" if bnd else ""))


def _scipy_edge_graph(V, F):
    import scipy.sparse as sp
    n = len(V)
    a, b = F.ravel(), F[:, [1, 2, 0]].ravel()
    k = np.sort(np.minimum(a, b) * n + np.maximum(a, b))
    k = k[np.concatenate([[True], k[1:] != k[:-1]])]
    i, j = k // n, k % n
    w = np.linalg.norm(V[i] - V[j], axis=1)
    return sp.csr_matrix((np.r_[w, w], (np.r_[i, j], np.r_[j, i])), shape=(n, n))


def bench_dijkstra(rows, a):
    from scipy.sparse.csgraph import dijkstra as sp_dijkstra

    from geomlab.geodesics.graphs import dijkstra, dijkstra_graph
    dijkstra(*meshgen.icosphere(1), 0)                                              # load the kernels
    cases = real_meshes(a.quick) + [("icosphere(6)", *meshgen.icosphere(6))]
    if not a.quick:
        cases.append(("icosphere(7)", *meshgen.icosphere(7)))
    for name, V, F in cases:
        s = _source(F)
        r = interleaved({"geomlab": lambda: dijkstra(V, F, s),
                         "peer": lambda: sp_dijkstra(_scipy_edge_graph(V, F), indices=s)}, a.repeat)
        add(rows, "Dijkstra one-shot dijkstra(V, F, s)", _label(name, F), "scipy CSR build + csgraph.dijkstra", r,
            max_diff(r["geomlab"][2], r["peer"][2]))
        G = _scipy_edge_graph(V, F)
        r = interleaved({"geomlab": lambda: dijkstra_graph(G, s), "peer": lambda: sp_dijkstra(G, indices=s)},
                        a.repeat)
        add(rows, "Dijkstra search alone (prebuilt graph)", _label(name, F), "csgraph.dijkstra", r,
            max_diff(r["geomlab"][2], r["peer"][2]))


# ----------------------------------------------------------------------------- native_speed rows

def _native(bench):
    def run(rows, a):
        got = []
        bench(got, argparse.Namespace(repeat=a.repeat, small=a.quick))
        for op, mesh, pn, g, gm, p, pm, check in got:
            rows.append(dict(op=op, mesh=mesh, peer=pn, g=g, gm=gm, p=p, pm=pm, check=check, load=load1()))
    return run


def bench_normals(rows, a):
    from geomlab.normal_estimation import pca_normals
    pca_normals(meshgen.scan_points(500)[0], k=16)                                 # load the kernel
    _native(native_speed.bench_normals)(rows, a)


def elsewhere(name, a):
    """Rows of bench ``name`` run by the other interpreter (``--other-python``); None if there is none."""
    exe = a.other_python or os.environ.get("GEOMLAB_BENCH_PYTHON")
    if not exe:
        return None
    cmd = [exe, str(Path(__file__).resolve()), "--only", name, "--repeat", str(a.repeat),
           "--exact-repeat", str(a.exact_repeat), "--json"] + (["--quick"] if a.quick else [])
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(filter(None, [str(ROOT), os.environ.get("PYTHONPATH")])))
    out = subprocess.run(cmd, env=env, capture_output=True, text=True)
    if out.returncode:
        print(f"skip {name}: {exe} failed:\n{out.stderr[-2000:]}")
        return []
    got = json.loads(out.stdout.strip().splitlines()[-1])
    for r in got:
        r["check"] += f" [run by {exe}]"
    return got


#: the peer module of every bench (a bench whose peer is missing here runs in --other-python, if given)
PEERS = {"exact": "pygeodesic.geodesic", "fmm": "potpourri3d", "heat": "potpourri3d", "dijkstra": "scipy",
         "marching": "skimage.measure", "harmonic": "igl", "lscm": "igl", "normals": "open3d"}

BENCHES = {"exact": bench_exact, "fmm": bench_fmm, "heat": bench_heat, "dijkstra": bench_dijkstra,
           "marching": _native(native_speed.bench_marching), "harmonic": _native(native_speed.bench_harmonic),
           "lscm": _native(native_speed.bench_lscm), "normals": bench_normals}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeat", type=int, default=7, help="interleaved rounds per row (default 7)")
    ap.add_argument("--exact-repeat", type=int, default=3, help="rounds for the exact rows (1 above 50k faces)")
    ap.add_argument("--quick", action="store_true", help="smaller inputs (a smoke run)")
    ap.add_argument("--only", default=",".join(BENCHES), help="comma-separated subset of " + ",".join(BENCHES))
    ap.add_argument("--other-python", default=None,
                    help="interpreter (another venv, this repository on PYTHONPATH) that runs the rows whose peer "
                         "is not installed here, e.g. open3d and scikit-image")
    ap.add_argument("--json", action="store_true", help="print the rows as JSON (used for the open3d subprocess)")
    a = ap.parse_args(argv)
    if a.quick:
        a.repeat = min(a.repeat, 3)
    np.seterr(invalid="ignore")                      # inf - inf in the checks (unreached vertices) is masked
    l0 = os.getloadavg()
    t0 = time.perf_counter()
    rows = []
    for name in a.only.split(","):
        name = name.strip()
        got = None if a.json or peer(PEERS[name]) is not None else elsewhere(name, a)
        if got is None:
            BENCHES[name](rows, a)
        else:
            rows.extend(got)
    if a.json:
        print(json.dumps(rows))
        return
    l1 = os.getloadavg()
    import numpy
    import scipy
    print(f"\nissue 12 table: {time.strftime('%Y-%m-%d %H:%M')}, {os.cpu_count()} cores, python "
          f"{sys.version.split()[0]}, numpy {numpy.__version__}, scipy {scipy.__version__}; "
          f"load average (1/5/15 min) {l0[0]:.2f}/{l0[1]:.2f}/{l0[2]:.2f} at the start, "
          f"{l1[0]:.2f}/{l1[1]:.2f}/{l1[2]:.2f} at the end; {time.perf_counter() - t0:.0f} s; "
          f"min (median) of the interleaved rounds\n")
    print("| operation | mesh | peer | geomlab | peer | ratio | load | check |")
    print("|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['op']} | {r['mesh']} | {r['peer']} | {_ms(r['g'])} ({_ms(r['gm'])}) | {_ms(r['p'])} ({_ms(r['pm'])}) "
              f"| {r['g'] / r['p']:.2f}x ({r['gm'] / r['pm']:.2f}x) | {r['load']:.1f} | {r['check']} |")
    if "exact" in a.only and not a.quick:
        widget_note()


def widget_note():
    """The issue's closing note: the chapter 15 widget's response to one added source (exact, course scan)."""
    try:
        import exact_speed
        V, F = data.load("scan")
        t_setup, t_click, method = exact_speed.widget_response(V, F)
    except ImportError as exc:                      # ipywidgets / pythreejs missing
        print(f"(chapter 15 widget timing skipped: {exc})")
        return
    print(f"\nchapter 15 widget (GeodesicWidget, method 'exact', course scan {len(F)} faces, kernel {method}): "
          f"first exact update {t_setup:.2f} s, one added source {t_click:.2f} s (load {load1():.1f})")


def _ms(t):
    return f"{1e3 * t:.1f} ms" if t < 1 else f"{t:.2f} s"


if __name__ == "__main__":
    main()
