"""Benchmark: one implicit smoothing step, and the SmoothingWidget's event times.

1. One backward-Euler step :math:`(M - dt L_w) x' = M x` on the icosphere with
   7 subdivisions (327,680 faces, jittered), everything included (operators,
   solve): ``geomlab.smoothing.implicit`` with the warm-started conjugate
   gradient (the default for one step) and with the sparse Cholesky
   (geomlab.sparse_ldl), against scipy's ``splu`` on libigl's ``cotmatrix`` /
   ``massmatrix``.  Target: ratio <= 0.5.
2. ``SmoothingWidget`` on the course scan (~25k faces, no 3D view unless
   ``--view``): median and max Python time of a scripted sequence of slider
   events for every method (factorizations and eigenbases are created on the
   first event that needs them and reported separately).  Target: median <= 50 ms.

    python benchmarks/smoothing.py [--small] [--view] [--skip-step]
"""
from __future__ import annotations

import argparse
import time

import numpy as np

from geomlab import meshgen, smoothing as S


def implicit_step_table(small):
    V, F = meshgen.icosphere(5 if small else 7)
    V = V * (1 + 0.002 * np.random.default_rng(0).standard_normal((len(V), 1)))
    dt = 1e-3
    print(f"implicit step, dt = {dt}: {len(V)} vertices, {len(F)} faces")
    res = {}
    for solver in ("cg", "cholesky"):
        t = time.perf_counter()
        X = S.implicit(V, F, dt=dt, boundary="free", solver=solver)
        res[solver] = (time.perf_counter() - t, X)
    try:
        import igl
        import scipy.sparse.linalg as spla
        t = time.perf_counter()
        L = igl.cotmatrix(V, F)
        M = igl.massmatrix(V, F, igl.MASSMATRIX_TYPE_VORONOI)
        Xr = spla.splu((M - dt * L).tocsc()).solve(M @ V)
        t_ref = time.perf_counter() - t
    except ImportError:
        t_ref, Xr = None, None
    print(f"{'method':28s} {'s':>8s} {'ratio':>7s} {'max diff':>9s}")
    for solver, (t, X) in res.items():
        extra = f"{t / t_ref:7.2f} {abs(X - Xr).max():9.1e}" if t_ref else ""
        print(f"{'geomlab ' + solver:28s} {t:8.3f} {extra}")
    if t_ref:
        print(f"{'scipy splu on libigl':28s} {t_ref:8.3f} {1.0:7.2f}")


def widget_table(view):
    from geomlab.widgets.smoothing_widget import SmoothingWidget
    t = time.perf_counter()
    w = SmoothingWidget(view=view)
    print(f"\nSmoothingWidget: {len(w.F)} faces, constructed in {time.perf_counter() - t:.2f} s")
    first, events = [], []

    def ev(f, *args, setup=False):
        n = len(w.timings)
        f(*args)
        (first if setup else events).append(w.timings[n])

    ev(w.set_method, "implicit", setup=True)
    for it in list(range(1, 21)) + list(range(19, 0, -3)):
        ev(w.set_param, "iterations", it)
    ev(w.set_method, "taubin", setup=True)
    for it in range(1, 21):
        ev(w.set_param, "iterations", it)
    for lam in (0.4, 0.45, 0.5, 0.55, 0.6):
        ev(w.set_param, "lam", lam)
    w.set_laplacian("uniform")
    for mu in (-0.65, -0.7, -0.75, -0.8):
        ev(w.set_param, "mu", mu)
    w.set_laplacian("cotan")
    ev(w.set_method, "explicit", setup=True)
    for it in range(1, 21):
        ev(w.set_param, "iterations", it)
    ev(w.set_method, "spectral", setup=True)
    for k in range(10, 101, 5):
        ev(w.set_param, "k", k)
    ev(w.set_method, "optimization", setup=True)
    for wt in (1e5, 1e7):
        ev(w.set_param, "weight", wt, setup=True)
    ev(w.set_param, "weight", 1e5)
    ev(w.set_param, "weight", 1e7)
    ev(w.set_param, "weight", 1e6)
    ms = 1000 * np.asarray(events)
    print(f"{len(ms)} slider events: median {np.median(ms):.1f} ms, 90th percentile {np.percentile(ms, 90):.1f} ms, "
          f"max {ms.max():.1f} ms")
    print("first use (factorization / eigenbasis / limit): " + ", ".join(f"{1000 * x:.0f} ms" for x in first))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--small", action="store_true")
    ap.add_argument("--view", action="store_true", help="include the pythreejs view updates")
    ap.add_argument("--skip-step", action="store_true")
    a = ap.parse_args(argv)
    if not a.skip_step:
        implicit_step_table(a.small)
    widget_table(a.view)


if __name__ == "__main__":
    main()
