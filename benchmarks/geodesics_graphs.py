"""Benchmark: graph shortest paths of geomlab.geodesics.graphs against scipy.sparse.csgraph.dijkstra.

Prints, for icospheres of growing size, the best-of-N time of scipy's Dijkstra
(compiled, Fibonacci heap) on the edge graph and the ratio of every geomlab
variant (heap: textbook heapq; frontier: vectorised Dijkstra; deque:
SLF-LLL with collections.deque; batch: vectorised SLF-LLL; compiled: the
heap / deque algorithms compiled with numba, the optional fast path) to it, plus the
Steiner-graph accuracy on the unit sphere.  Target (issue 5): Dijkstra and
SLF-LLL <= 1.5x scipy on the edge graph.

    python benchmarks/geodesics_graphs.py [--sizes 4 5 6 7] [--repeat 7]
"""
from __future__ import annotations

import argparse
import time

import numpy as np
from scipy.sparse.csgraph import dijkstra as scipy_dijkstra

from geomlab.geodesics.graphs import dijkstra, dijkstra_graph, geodesic_graph, slf_lll_graph
from geomlab.meshgen import icosphere


def best(f, repeat):
    ts = []
    for _ in range(repeat):
        t = time.perf_counter()
        out = f()
        ts.append(time.perf_counter() - t)
    return min(ts), out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", type=int, nargs="+", default=[4, 5, 6, 7], help="icosphere subdivisions")
    ap.add_argument("--repeat", type=int, default=7)
    args = ap.parse_args(argv)
    print("ratios time / scipy; Dijkstra: heap, frontier, compiled; SLF-LLL: deque, batch, compiled")
    print(f"{'vertices':>9} {'scipy ms':>9} | {'heap':>6} {'front.':>6} {'compl':>6} | {'deque':>6} {'batch':>6} {'compl':>6}")
    for s in args.sizes:
        V, F = icosphere(s)
        G = geodesic_graph(V, F).graph
        ts, ref = best(lambda: scipy_dijkstra(G, indices=0), args.repeat)
        ratios = []
        for fn, method in ((dijkstra_graph, "heap"), (dijkstra_graph, "frontier"), (dijkstra_graph, "compiled"),
                           (slf_lll_graph, "deque"), (slf_lll_graph, "batch"), (slf_lll_graph, "compiled")):
            rep = max(1, args.repeat // 3) if method in ("heap", "deque") else args.repeat
            fn(G, 0, method=method)                      # warm-up (numba compilation)
            t, d = best(lambda: fn(G, 0, method=method), rep)
            assert np.allclose(d, ref, rtol=0, atol=1e-12), method
            ratios.append(t / ts)
        cells = [f"{r:>6.2f}" for r in ratios]
        print(f"{len(V):>9} {1e3 * ts:>9.2f} | " + " ".join(cells[:3]) + " | " + " ".join(cells[3:]))
    print("\nSteiner graphs on the unit icosphere(3), source vertex 0, vs great-circle distance")
    V, F = icosphere(3)
    ex = np.arccos(np.clip(V @ V[0], -1, 1))
    print(f"{'kind':>12} {'k':>3} {'nodes':>7} {'arcs':>8} {'mean rel err':>13} {'max rel err':>12} {'ms':>7}")
    for kind, k in [("edges", 0), ("dual", 0), ("primal_dual", 0), ("steiner", 1), ("steiner", 2),
                    ("steiner", 4), ("steiner", 8)]:
        Gg = geodesic_graph(V, F, kind, steiner_points=k)
        t, d = best(lambda: dijkstra(V, F, 0, graph=Gg), 3)
        rel = np.abs(d[1:] - ex[1:]) / ex[1:]
        print(f"{kind:>12} {k:>3} {Gg.n_nodes:>7} {Gg.n_arcs:>8} {rel.mean():>13.5f} {rel.max():>12.5f} {1e3 * t:>7.1f}")


if __name__ == "__main__":
    main()
