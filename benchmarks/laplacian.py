"""Benchmark: cotangent Laplacian + mixed Voronoi mass matrix against libigl.

On the icosphere with 7 subdivisions (163,842 vertices, 327,680 faces,
jittered so that the triangles are irregular): ``cotan_laplacian(V, F)`` +
``mass_matrix(V, F)`` (two public calls, each validating), and the one-pass
``laplacian_and_mass(V, F)``, against ``igl.cotmatrix`` +
``igl.massmatrix(..., MASSMATRIX_TYPE_VORONOI)``.  Target: ratio <= 1.0.
Also the gradient operator against ``igl.grad``.  libigl is optional
(``pip install libigl``); without it only the times are printed.

    python benchmarks/laplacian.py [--repeat 5] [--small]
"""
from __future__ import annotations

import argparse
import time

import numpy as np

from geomlab import meshgen
from geomlab.laplacian import cotan_laplacian, gradient, laplacian_and_mass, mass_matrix


def best(f, repeat):
    ts, out = [], None
    for _ in range(repeat):
        t = time.perf_counter()
        out = f()
        ts.append(time.perf_counter() - t)
    return min(ts), out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--small", action="store_true", help="icosphere(5) instead of icosphere(7)")
    a = ap.parse_args(argv)
    V, F = meshgen.icosphere(5 if a.small else 7)
    V = V * (1 + 0.002 * np.random.default_rng(0).standard_normal((len(V), 1)))
    try:
        import igl
    except ImportError:
        igl = None
    print(f"mesh: {len(V)} vertices, {len(F)} faces, best of {a.repeat}")
    rows = []
    t_sep, (L, M) = best(lambda: (cotan_laplacian(V, F), mass_matrix(V, F)), a.repeat)
    t_one, _ = best(lambda: laplacian_and_mass(V, F), a.repeat)
    t_g, G = best(lambda: gradient(V, F), a.repeat)
    if igl is not None:
        Fi = F.astype(np.int64)
        t_ref, (Li, Mi) = best(lambda: (igl.cotmatrix(V, Fi), igl.massmatrix(V, Fi, igl.MASSMATRIX_TYPE_VORONOI)),
                               a.repeat)
        t_gref, Gi = best(lambda: igl.grad(V, Fi), a.repeat)
        err = max(abs(L - Li).max(), abs(M - Mi).max())
        rows += [("cotan_laplacian + mass_matrix", t_sep, t_ref, err),
                 ("laplacian_and_mass (one pass)", t_one, t_ref, err),
                 ("gradient", t_g, t_gref, abs(G - Gi).max())]
    else:
        rows += [("cotan_laplacian + mass_matrix", t_sep, None, None),
                 ("laplacian_and_mass (one pass)", t_one, None, None), ("gradient", t_g, None, None)]
    print(f"{'operation':34s} {'geomlab s':>10s} {'libigl s':>10s} {'ratio':>7s} {'max diff':>9s}")
    for name, t, tr, e in rows:
        ref = f"{tr:10.4f} {t / tr:7.2f} {e:9.1e}" if tr else f"{'n/a':>10s} {'':>7s} {'':>9s}"
        print(f"{name:34s} {t:10.4f} {ref}")


if __name__ == "__main__":
    main()
