"""Benchmark: discrete curvature of geomlab.ddg / geomlab.curvature against trimesh and libigl.

Two tables on ~320k-face meshes (the icosphere with 7 subdivisions: 163,842
vertices, 327,680 faces; and a 512 x 320 torus grid, 327,680 faces):

1. angle-defect Gaussian curvature: ``geomlab.ddg.angle_defect`` vs
   ``trimesh.Trimesh(V, F, process=False).vertex_defects`` (a fresh mesh each
   run, so trimesh's cache does not help).  Target: ratio <= 1.0.
2. principal curvatures by quadric fitting: ``geomlab.curvature.quadric_fit``
   (2-ring) and ``normal_curvature_fit`` vs ``igl.principal_curvature`` (default
   5-ring quadric fit), with the max error against the analytic curvatures.
   Target: ratio <= 1.0 at equal or lower error on the torus.

Reference libraries are optional: a missing one prints "not installed".

    python benchmarks/curvature.py [--repeat 3] [--small]
"""
from __future__ import annotations

import argparse
import time

import numpy as np

from geomlab import ddg
from geomlab.curvature import normal_curvature_fit, quadric_fit
from geomlab.surfaces import tessellate, torus

R, r = 2.0, 0.8


def best(f, repeat):
    ts, out = [], None
    for _ in range(repeat):
        t = time.perf_counter()
        out = f()
        ts.append(time.perf_counter() - t)
    return min(ts), out


def icosphere(sub):
    from geomlab.meshgen import icosphere as ico
    return ico(sub)


def torus_mesh(nu, nv):
    V, F = tessellate(torus(R, r), nu, nv)
    v = np.arctan2(V[:, 2], np.hypot(V[:, 0], V[:, 1]) - R)
    return V, F, np.full(len(V), 1 / r), np.cos(v) / (R + r * np.cos(v))


def err(k1, k2, e1, e2):
    return max(float(np.abs(k1 - e1).max()), float(np.abs(k2 - e2).max()))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--small", action="store_true", help="use ~20k-face meshes (a quick smoke run)")
    args = ap.parse_args(argv)
    sub, (nu, nv) = (5, (128, 80)) if args.small else (7, (512, 320))
    try:
        import trimesh
    except ImportError:
        trimesh = None
    try:
        import igl
    except ImportError:
        igl = None

    Vs, Fs = icosphere(sub)
    Vt, Ft, e1, e2 = torus_mesh(nu, nv)
    print(f"icosphere: {len(Vs)} vertices, {len(Fs)} faces; torus: {len(Vt)} vertices, {len(Ft)} faces\n")

    print("1. angle defect (Gaussian curvature x area)")
    print(f"{'mesh':>10} {'geomlab ms':>11} {'trimesh ms':>11} {'ratio':>7} {'max |diff|':>11}")
    for name, V, F in (("icosphere", Vs, Fs), ("torus", Vt, Ft)):
        t_g, d = best(lambda: ddg.angle_defect(V, F), args.repeat)
        if trimesh is None:
            print(f"{name:>10} {1e3 * t_g:11.1f} {'not installed':>11}")
            continue
        t_t, dt = best(lambda: trimesh.Trimesh(V, F, process=False).vertex_defects, args.repeat)
        print(f"{name:>10} {1e3 * t_g:11.1f} {1e3 * t_t:11.1f} {t_g / t_t:7.2f} {np.abs(d - dt).max():11.2e}")

    print("\n2. principal curvatures (max error vs analytic: sphere 1, torus 1/r and cos v/(R + r cos v))")
    print(f"{'mesh':>10} {'method':>22} {'ms':>9} {'ratio':>7} {'max error':>10}")
    meshes = (("icosphere", Vs, Fs, np.ones(len(Vs)), np.ones(len(Vs))), ("torus", Vt, Ft, e1, e2))
    for name, V, F, a1, a2 in meshes:
        t_i = None
        if igl is not None:
            t_i, P = best(lambda: igl.principal_curvature(V, F), args.repeat)
            print(f"{name:>10} {'igl (5-ring quadric)':>22} {1e3 * t_i:9.1f} {1.0:7.2f} {err(P[2], P[3], a1, a2):10.2e}")
        else:
            print(f"{name:>10} {'igl':>22} {'not installed':>9}")
        for label, fn in (("quadric_fit (2-ring)", lambda: quadric_fit(V, F)),
                          ("normal_curvature_fit", lambda: normal_curvature_fit(V, F))):
            t, (k1, k2, _, _) = best(fn, args.repeat)
            ratio = f"{t / t_i:7.2f}" if t_i else f"{'-':>7}"
            print(f"{name:>10} {label:>22} {1e3 * t:9.1f} {ratio} {err(k1, k2, a1, a2):10.2e}")


if __name__ == "__main__":
    main()
