"""Benchmark for chapter 13 (splines): prints a table of times and ratios.

    python benchmarks/splines.py

Rows
----
* ``bspline`` on 10^6 random parameters (cubic, 20 control points, 2D) against
  ``scipy.interpolate.BSpline.__call__`` on the same input (target ratio <= 2).
* ``bspline_basis`` against ``BSpline.design_matrix`` (dense result vs sparse).
* one ``SplineEditor`` drag event (cubic B-spline, 20 control points, 200 samples,
  de Boor construction lines): the update path without the canvas draw (target
  <= 5 ms) and with a full Agg ``canvas.draw()``.

Timings are the minimum over interleaved repeats (the machine may be shared).
"""
from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import matplotlib  # noqa: E402

matplotlib.use("Agg")
from scipy.interpolate import BSpline  # noqa: E402

from geomlab import splines as S  # noqa: E402


def best(f, repeats=7):
    ts = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        f()
        ts.append(time.perf_counter() - t0)
    return min(ts)


def paired(f, g, repeats=7):
    """min time of f, min time of g, median of the per-repeat ratios f/g (interleaved)."""
    tf, tg, r = [], [], []
    for _ in range(repeats):
        a = best(f, 1)
        b = best(g, 1)
        tf.append(a); tg.append(b); r.append(a / b)
    return min(tf), min(tg), float(np.median(r))


def main():
    rng = np.random.default_rng(0)
    rows = []
    n, p = 20, 3
    U = S.open_uniform_knots(n, p)
    P = rng.random((n, 2))
    t = rng.random(10 ** 6)
    ref = BSpline(U, P, p)
    err = np.abs(S.bspline(P, U, p, t) - ref(t)).max()
    a, b, r = paired(lambda: S.bspline(P, U, p, t), lambda: ref(t))
    rows.append(("bspline, 1e6 params, p=3, n=20, d=2", a, "scipy BSpline", b, r, f"max err {err:.1e}"))

    Un = np.sort(rng.random(n + p + 1))
    Pn = rng.random((n, 3))
    tn = rng.uniform(Un[p], Un[n], 10 ** 6)
    refn = BSpline(Un, Pn, p)
    a, b, r = paired(lambda: S.bspline(Pn, Un, p, tn), lambda: refn(tn))
    rows.append(("bspline, 1e6 params, random knots, d=3", a, "scipy BSpline", b, r, ""))

    ts = rng.random(2000)
    a, b, r = paired(lambda: S.bspline_basis(U, p, ts), lambda: BSpline.design_matrix(ts, U, p))
    rows.append(("bspline_basis, 2000 params (dense)", a, "design_matrix (sparse)", b, r, ""))

    from geomlab.widgets.spline_editor import SplineEditor
    x = np.linspace(-1, 1, 20)
    ed = SplineEditor(np.c_[x, 0.5 * np.sin(3 * x)], degree=3)
    ed.fig.canvas.draw()
    k = [0]

    def drag():
        k[0] += 1
        ed.move_point(7, (0.1 * np.sin(k[0]), 0.2 * np.cos(k[0])))

    def drag_and_draw():
        drag()
        ed.fig.canvas.draw()

    t_update = best(lambda: [drag() for _ in range(50)], 5) / 50
    t_artists = best(lambda: [ed.update_artists() for _ in range(50)], 5) / 50
    t_draw = best(drag_and_draw, 10)
    rows.append(("editor drag: move_point (no draw)", t_update, "5 ms budget", 5e-3, t_update / 5e-3,
                 f"update_artists {t_artists * 1e3:.2f} ms"))
    rows.append(("editor drag: move_point + Agg draw", t_draw, "5 ms budget", 5e-3, t_draw / 5e-3,
                 "draw is matplotlib's"))

    w = max(len(r[0]) for r in rows)
    print(f"{'case':<{w}}  {'time':>9}  {'reference':<24} {'ref time':>9}  {'ratio':>6}  notes")
    for name, a, rname, b, r, note in rows:
        print(f"{name:<{w}}  {a * 1e3:7.2f}ms  {rname:<24} {b * 1e3:7.2f}ms  {r:6.2f}  {note}")


if __name__ == "__main__":
    main()
