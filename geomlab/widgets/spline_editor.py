"""Chapter 13 widget: drag the control points of a Bezier curve, a Bezier spline or a
B-spline; the curve, the control polygon, the de Casteljau / de Boor construction at
a parameter slider, the basis functions and the knot vector update live.

Dragging works under ipympl (``%matplotlib widget``): the figure canvas is an
ipywidget and matplotlib's ``button_press_event`` / ``motion_notify_event`` /
``button_release_event`` handlers call :meth:`SplineEditor.move_point`, the same method
tests call from Python.  Under any other backend (inline, Agg in tests) the editor
still constructs; the figure is shown as a PNG that is refreshed on every update.
The figure and the dragging are the 2D widgets' shared plumbing
(:class:`geomlab.widgets._mpl.FigureView`, :class:`~geomlab.widgets._mpl.PointDragger`).

For a browser test: :meth:`SplineEditor.control_point_canvas_coords` gives the CSS
pixel position of every control point relative to the top-left corner of the canvas
element; pressing there and moving the mouse drags the point (state in ``editor.P``).
"""
from __future__ import annotations

import numpy as np

from .. import splines as S
from .._validate import as_choice, as_nonnegative_int, as_points
from ._mpl import FigureView, PointDragger
from ._params import EventRefused, EventWidget, event, event_choice, event_index, event_number, event_point

__all__ = ["SplineEditor", "MODES", "KNOT_TYPES"]

MODES = ("bspline", "bezier", "bezier-spline")
KNOT_TYPES = ("open-uniform", "uniform", "periodic", "custom")
_N_SAMPLES = 200
_PICK_RADIUS = 12.0      # pixels


def _default_points(n=7):
    x = np.linspace(-1.0, 1.0, n)
    y = 0.6 * np.sin(2.4 * x + 0.4) + 0.25 * np.cos(5 * x)
    return np.c_[x, y]


class SplineEditor(EventWidget):
    """Interactive control-point editor for Bezier curves, Bezier splines and B-splines (§13).

    Parameters
    ----------
    P : (n, 2) array_like, optional
        Initial control points (default: 7 points on a wave).
    mode : {'bspline', 'bezier', 'bezier-spline'}, keyword-only
        B-spline with de Boor construction; one Bezier curve of degree ``n - 1`` with
        de Casteljau construction; or a spline of Bezier segments of degree ``degree``
        with continuity constraints between segments.
    degree : int, keyword-only
        Degree for the B-spline and Bezier-spline modes (ignored by 'bezier').
    knots : {'open-uniform', 'uniform', 'periodic'} or array_like, keyword-only
        Knot vector type, or explicit knots (``n + degree + 1`` values) for 'bspline'.
    t : float, keyword-only
        Construction parameter as a fraction of the domain, in ``[0, 1]``.
    continuity : {'C0', 'G1', 'C1', 'C2'}, keyword-only
        Initial constraint at every join of a Bezier spline.
    backend : {'auto', 'ipympl', 'agg'}, keyword-only
        Canvas: ipympl (draggable in JupyterLab) when the active matplotlib backend is
        ipympl, else Agg with a PNG view.

    Attributes
    ----------
    P : (n, 2) ndarray
        Control points (replaced, never mutated in place, on every change).
    X : (200, 2) ndarray
        Curve samples.
    levels : list of ndarray
        Construction at the current parameter: de Casteljau levels (Bezier modes) or
        de Boor levels (B-spline); ``levels[-1][0]`` is the curve point.
    basis : (200, n) ndarray
        Basis functions at the samples (``X = basis @ P``).
    knots : ndarray or None
        Knot vector (for 'periodic', the knots of the wrapped polygon).
    continuity : list of str
        Constraint at each join (Bezier-spline mode).
    widget : ipywidgets.VBox
        Controls, the figure and a status line.
    plot : geomlab.widgets._mpl.FigureView
        The figure (``fig``, axes ``ax`` and ``basis_ax``) and its widget ``view``: the
        ipympl canvas, or a PNG rendered once the editor is displayed.

    Notes
    -----
    Every event goes through a public method: :meth:`move_point`, :meth:`set_t`,
    :meth:`set_degree`, :meth:`set_mode`, :meth:`set_knot_type`, :meth:`set_knots`,
    :meth:`insert_knot`, :meth:`add_point`, :meth:`remove_point`, :meth:`set_continuity`;
    the mouse handlers :meth:`handle_press`, :meth:`handle_motion`, :meth:`handle_release`
    call :meth:`move_point`.  A drag updates the artists with ``set_data`` and requests
    ``canvas.draw_idle()``; the basis matrix is recomputed only when the structure
    (mode, degree, knots, number of points) changes.  A press picks the nearest control
    point within 12 pixels (ties: lowest index, so coincident points separate one at a
    time); motion outside the axes is ignored.

    Bad events never raise and change nothing: NaN / inf / out-of-range numbers,
    indices out of range, positions outside the axes, unknown modes, unreadable or
    invalid knot vectors, and actions the current structure does not allow (a degree
    too high for the points, removing too many points ...) are refused, and
    :attr:`refusal` (shown in the red status line) says why.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> ed = SplineEditor(degree=3)
    >>> ed.move_point(2, (0.0, 1.0)); ed.P[2].tolist()
    [0.0, 1.0]
    """

    def __init__(self, P=None, *, mode="bspline", degree=3, knots="open-uniform", t=0.5,
                 continuity="C1", backend="auto"):
        self.mode = as_choice(mode, MODES, name="mode")
        self.P = as_points(_default_points() if P is None else P, name="P", dim=2, min_count=2).copy()
        self.degree = as_nonnegative_int(degree, name="degree", minimum=1, maximum=9)
        self.t = event_number(t, name="t", lo=0.0, hi=1.0)
        self.status = ""
        self.knot_type = "open-uniform"
        self.knots = None
        self._custom_knots = None
        if isinstance(knots, str):
            self.knot_type = as_choice(knots, KNOT_TYPES[:3], name="knots")
        else:
            self._custom_knots = np.asarray(knots, dtype=float)
            self.knot_type = "custom"
        as_choice(continuity, S.CONTINUITIES, name="continuity")
        self._default_continuity = continuity
        self.continuity = []
        self._syncing = False
        self.n_updates = 0
        self._build_figure(as_choice(backend, ("auto", "ipympl", "agg"), name="backend"))
        self._build_controls()
        self._restructure()
        self._events_ready()

    # ------------------------------------------------------------------ construction
    def _build_figure(self, backend):
        self.plot = FigureView((9.0, 3.8), ncols=2, width_ratios=[1.25, 1.0],
                               gridspec=dict(left=0.06, right=0.98, bottom=0.12, top=0.9, wspace=0.18),
                               backend=backend, toolbar=False, image_width="810px", lazy=True)
        self.fig = self.plot.fig
        self.ax, self.basis_ax = self.plot.axes
        self.interactive = self.plot.interactive
        self.ax.set_aspect("equal", adjustable="box")
        self._set_limits()
        (self._curve,) = self.ax.plot([], [], "-", color="tab:blue", lw=2, zorder=3)
        (self._polygon,) = self.ax.plot([], [], "--", color="0.55", lw=1, zorder=2)
        (self._points,) = self.ax.plot([], [], "o", color="tab:red", ms=7, zorder=5)
        (self._tpoint,) = self.ax.plot([], [], "o", color="k", ms=6, zorder=6)
        self._level_lines = []
        self._basis_lines = []
        self._knot_marks = None
        (self._tline,) = self.basis_ax.plot([], [], "-", color="k", lw=1)
        self.basis_ax.set_ylim(-0.35, 1.08)
        self.basis_ax.set_title("basis functions and knots", fontsize=9)
        self.basis_ax.tick_params(labelsize=7)
        self.ax.tick_params(labelsize=7)
        self._dragger = PointDragger(self.ax, lambda: self.P, self.move_point, radius=_PICK_RADIUS)

    def _set_limits(self):
        lo, hi = self.P.min(0), self.P.max(0)
        c, r = (lo + hi) / 2, max(float((hi - lo).max()) / 2, 0.5) * 1.35
        self.ax.set_xlim(c[0] - r, c[0] + r)
        self.ax.set_ylim(c[1] - r, c[1] + r)

    def _build_controls(self):
        import ipywidgets as W

        lay = W.Layout(width="auto")
        self.mode_dropdown = W.Dropdown(options=[("B-spline", "bspline"), ("Bezier curve", "bezier"),
                                                 ("Bezier spline", "bezier-spline")],
                                        value=self.mode, description="mode", layout=W.Layout(width="200px"))
        self.degree_slider = W.IntSlider(value=min(self.degree, 12), min=1, max=12, description="degree",
                                         continuous_update=False, layout=W.Layout(width="230px"))
        self.knot_dropdown = W.Dropdown(options=list(KNOT_TYPES), value=self.knot_type,
                                        description="knots", layout=W.Layout(width="200px"))
        self.t_slider = W.FloatSlider(value=self.t, min=0.0, max=1.0, step=0.005, description="t",
                                      readout_format=".3f", layout=W.Layout(width="330px"))
        self.knot_text = W.Text(description="knot vector", continuous_update=False,
                                layout=W.Layout(width="560px"))
        self.add_button = W.Button(description="add point", layout=lay)
        self.remove_button = W.Button(description="remove point", layout=lay)
        self.insert_button = W.Button(description="insert knot at t", layout=lay)
        self.join_dropdown = W.Dropdown(options=[("all joins", -1)], value=-1, description="join",
                                        layout=W.Layout(width="170px"))
        self.continuity_buttons = W.ToggleButtons(options=list(S.CONTINUITIES),
                                                  value=self._default_continuity,
                                                  style={"button_width": "42px"})
        self.status_html = W.HTML()

        def guarded(f):
            def handler(change):
                if not self._syncing:
                    self._safely(f, change["new"])
            return handler

        self.mode_dropdown.observe(guarded(self.set_mode), "value")
        self.degree_slider.observe(guarded(self.set_degree), "value")
        self.knot_dropdown.observe(guarded(self.set_knot_type), "value")
        self.t_slider.observe(guarded(self.set_t), "value")
        self.knot_text.observe(guarded(self.set_knots_text), "value")
        self.continuity_buttons.observe(
            guarded(lambda c: self.set_continuity(None if self.join_dropdown.value < 0
                                                  else self.join_dropdown.value, c)), "value")
        self.add_button.on_click(lambda _: self._safely(self.add_point))
        self.remove_button.on_click(lambda _: self._safely(self.remove_point))
        self.insert_button.on_click(lambda _: self._safely(self.insert_knot))
        self.view = self.plot.widget                 # the live canvas, or the PNG image
        self.widget = W.VBox([
            W.HBox([self.mode_dropdown, self.degree_slider, self.knot_dropdown]),
            W.HBox([self.t_slider, self.add_button, self.remove_button, self.insert_button]),
            W.HBox([self.join_dropdown, self.continuity_buttons]),
            self.knot_text, self.view, self.status_html, self._make_refusal_line()])

    def _after_refusal(self):
        self._sync_controls()                    # e.g. the knot text box back to the current knots

    def _safely(self, f, *args):
        """Run a UI action; a ValueError becomes a status message instead of a traceback."""
        try:
            f(*args)
        except ValueError as exc:
            self._set_status(f"<span style='color:#cf222e'>{exc}</span>")
            self._sync_controls()

    def _ipython_display_(self):
        from IPython.display import display
        self.plot.displayed()
        display(self.widget)

    # ------------------------------------------------------------------ structure
    @property
    def n_segments(self) -> int:
        """Number of Bezier segments in 'bezier-spline' mode (else 1)."""
        return (len(self.P) - 1) // self.degree if self.mode == "bezier-spline" else 1

    def _fit_bezier_spline(self):
        """Make len(P) = k * degree + 1 by extending the last leg or dropping extra points."""
        p, n = self.degree, len(self.P)
        if n < p + 1:
            step = self.P[-1] - self.P[-2]
            extra = self.P[-1] + step * np.arange(1, p + 2 - n)[:, None]
            self.P = np.vstack([self.P, extra])
        else:
            self.P = self.P[:((n - 1) // p) * p + 1].copy()

    def _restructure(self):
        """Recompute everything that depends on mode / degree / knots / number of points."""
        n = len(self.P)
        if self.mode == "bezier":
            self.knots = None
            self.basis = S.bernstein_matrix(n - 1, np.linspace(0, 1, _N_SAMPLES))
            self._domain = (0.0, 1.0)
            self.continuity = []
        elif self.mode == "bezier-spline":
            self._fit_bezier_spline()
            k, p = self.n_segments, self.degree
            self.knots = None
            u = np.linspace(0, k, _N_SAMPLES)
            seg = np.minimum(u.astype(int), k - 1)
            B = S.bernstein_matrix(p, u - seg)
            self.basis = np.zeros((_N_SAMPLES, len(self.P)))
            np.add.at(self.basis, (np.arange(_N_SAMPLES)[:, None], seg[:, None] * p + np.arange(p + 1)), B)
            self._domain = (0.0, float(k))
            old = self.continuity
            self.continuity = [old[j] if j < len(old) else self._default_continuity for j in range(k - 1)]
            self._enforce(fixed=0)
        else:
            p = self.degree
            if p >= n:
                raise ValueError(f"degree: got {p} with {n} control points; expected degree <= {n - 1}")
            if self.knot_type == "custom":
                U = S.as_knots(self._custom_knots, p, n)
            elif self.knot_type == "periodic":
                U = S.periodic_knots(n, p)
            elif self.knot_type == "uniform":
                U = S.uniform_knots(n, p)
            else:
                U = S.open_uniform_knots(n, p)
            self.knots = U
            m = n + p if self.knot_type == "periodic" else n
            self._domain = (float(U[p]), float(U[m]))
            B = S.bspline_basis(U, p, np.linspace(*self._domain, _N_SAMPLES))
            if self.knot_type == "periodic":        # fold the wrapped copies back
                B[:, :p] += B[:, n:]
                B = B[:, :n]
            self.basis = B
            self.continuity = []
        self._rebuild_artists()
        self._sync_controls()
        self._update()

    def _rebuild_artists(self):
        for ln in self._level_lines + self._basis_lines:
            ln.remove()
        if self._knot_marks is not None:
            self._knot_marks.remove()
            self._knot_marks = None
        n_levels = (len(self.P) - 1 if self.mode == "bezier" else self.degree)
        cmap = __import__("matplotlib").colormaps["autumn"]
        self._level_lines = [self.ax.plot([], [], "-o", color=cmap(r / max(n_levels, 1)), lw=1, ms=3,
                                          zorder=4)[0] for r in range(1, n_levels)]
        s = np.linspace(*self._domain, _N_SAMPLES)
        tab = __import__("matplotlib").colormaps["tab10"]
        self._basis_lines = [self.basis_ax.plot(s, self.basis[:, i], color=tab(i % 10), lw=1.2)[0]
                             for i in range(self.basis.shape[1])]
        self.basis_ax.set_xlim(*self._domain)
        if self.knots is not None:
            K = self.knots
            rank = np.zeros(K.size)
            for j in range(1, K.size):
                rank[j] = rank[j - 1] + 1 if K[j] == K[j - 1] else 0
            inside = (K >= self._domain[0]) & (K <= self._domain[1])
            self._knot_marks = self.basis_ax.scatter(K[inside], -0.08 - 0.07 * rank[inside], marker="^",
                                                     s=22, color="k", zorder=5)
            self.basis_ax.set_title("basis functions; knots ▲ (stacked = multiplicity)", fontsize=9)
        else:
            joins = np.arange(1, self.n_segments) if self.mode == "bezier-spline" else np.array([])
            self._knot_marks = self.basis_ax.scatter(joins, np.full(joins.size, -0.08), marker="|",
                                                     s=60, color="k", zorder=5)
            self.basis_ax.set_title("Bernstein basis" + (" per segment" if joins.size else ""), fontsize=9)

    def _sync_controls(self):
        self._syncing = True
        try:
            self.mode_dropdown.value = self.mode
            shown = len(self.P) - 1 if self.mode == "bezier" else self.degree
            self.degree_slider.value = min(max(shown, 1), self.degree_slider.max)
            self.knot_dropdown.value = self.knot_type
            self.knot_dropdown.disabled = self.mode != "bspline"
            self.insert_button.disabled = self.mode != "bspline"
            self.knot_text.disabled = self.mode != "bspline"
            self.knot_text.value = ("" if self.knots is None else
                                    ", ".join(f"{k:.4g}" for k in self.knots))
            self.t_slider.value = self.t
            joins = [("all joins", -1)] + [(f"join {j}", j) for j in range(len(self.continuity))]
            self.join_dropdown.options = joins
            self.join_dropdown.value = -1
            if self.continuity:
                self.continuity_buttons.value = self._default_continuity
            self.join_dropdown.disabled = self.continuity_buttons.disabled = self.mode != "bezier-spline"
        finally:
            self._syncing = False

    # ------------------------------------------------------------------ per-event update
    def parameter(self) -> float:
        """Curve parameter corresponding to the slider fraction ``t``."""
        a, b = self._domain
        return a + self.t * (b - a)

    def _construction(self):
        u = self.parameter()
        if self.mode == "bezier":
            return self.P, S.de_casteljau(self.P, u)
        if self.mode == "bezier-spline":
            j = min(int(u), self.n_segments - 1)
            seg = self.P[j * self.degree:(j + 1) * self.degree + 1]
            return seg, S.de_casteljau(seg, min(u - j, 1.0))
        P = S.periodic_control_points(self.P, self.degree) if self.knot_type == "periodic" else self.P
        return P, S.de_boor(P, self.knots, self.degree, u)

    def update_artists(self) -> None:
        """Recompute curve and construction and update the artists (no canvas draw)."""
        self.X = self.basis @ self.P
        _, self.levels = self._construction()
        closed = self.mode == "bspline" and self.knot_type == "periodic"
        Q = np.vstack([self.P, self.P[:1]]) if closed else self.P
        self._curve.set_data(self.X[:, 0], self.X[:, 1])
        self._polygon.set_data(Q[:, 0], Q[:, 1])
        self._points.set_data(self.P[:, 0], self.P[:, 1])
        for ln, lv in zip(self._level_lines, self.levels[1:-1]):
            ln.set_data(lv[:, 0], lv[:, 1])
        pt = self.levels[-1][0]
        self._tpoint.set_data([pt[0]], [pt[1]])
        u = self.parameter()
        self._tline.set_data([u, u], [-0.3, 1.05])
        self.point = pt
        self.n_updates += 1

    def redraw(self, *, force=False) -> None:
        """Show the current state: ``draw_idle`` under ipympl, else refresh the PNG.

        The PNG fallback is rendered only once the editor has been displayed (or with
        ``force=True``): nobody sees an undisplayed image, and rendering costs ~50 ms.
        """
        self.plot.redraw(force=force)

    def _update(self):
        self.update_artists()
        self._set_status(None)
        self.redraw()

    def _set_status(self, message):
        if message is None:
            if self.mode == "bezier":
                what = f"Bezier curve of degree {len(self.P) - 1} (de Casteljau)"
            elif self.mode == "bezier-spline":
                what = (f"{self.n_segments} Bezier segment(s) of degree {self.degree}, "
                        f"joins: {', '.join(self.continuity) or '-'}")
            else:
                what = (f"{self.knot_type} B-spline of degree {self.degree}, {len(self.P)} control "
                        f"points, {len(self.knots)} knots (de Boor)")
            message = f"{what}; t = {self.parameter():.3f}"
        self.status = message
        self.status_html.value = message

    # ------------------------------------------------------------------ public events
    def _box(self):
        """The plotted region (where a mouse event can come from): ``(lo, hi)`` corners."""
        (x0, x1), (y0, y1) = self.ax.get_xlim(), self.ax.get_ylim()
        return (min(x0, x1), min(y0, y1)), (max(x0, x1), max(y0, y1))

    @event
    def move_point(self, i, xy) -> None:
        """Move control point ``i`` to ``xy``, a point inside the axes (the path a mouse drag takes).

        Malformed positions (wrong shape, NaN, outside the axes) are refused.  In
        'bezier-spline' mode a dragged anchor carries its two handles along, and the
        continuity constraints are re-enforced outwards from the segment of the dragged point.
        """
        i = event_index(i, len(self.P), name="i")
        xy = event_point(xy, name="xy", box=self._box())
        P = self.P.copy()
        if self.mode == "bezier-spline":
            p = self.degree
            if i % p == 0:                        # anchor: translate its handles too
                delta = xy - P[i]
                for h in (i - 1, i + 1):
                    if 0 <= h < len(P):
                        P[h] += delta
            P[i] = xy
            self.P = P
            self._enforce(fixed=min(i // p, self.n_segments - 1), keep=i)
        else:
            P[i] = xy
            self.P = P
        self._update()

    def _enforce(self, *, fixed=0, keep=None):
        if self.mode != "bezier-spline" or self.n_segments < 2:
            return
        p, k = self.degree, self.n_segments
        segs = [self.P[j * p:(j + 1) * p + 1] for j in range(k)]
        if self.continuity and "C2" in self.continuity and p < 2:
            self.continuity = ["C1" if c == "C2" else c for c in self.continuity]
        segs = S.bezier_spline_enforce(segs, self.continuity, fixed=fixed)
        self.P = np.vstack([segs[0]] + [s[1:] for s in segs[1:]])

    @event
    def set_t(self, t) -> None:
        """Set the construction parameter (fraction of the domain, in [0, 1])."""
        self.t = event_number(t, name="t", lo=0.0, hi=1.0)
        self._sync_controls()
        self._update()

    @event
    def set_mode(self, mode) -> None:
        """Switch between 'bspline', 'bezier' and 'bezier-spline' (keeps the points)."""
        self.mode = event_choice(mode, MODES, name="mode")
        if self.mode == "bspline" and self.degree >= len(self.P):
            self.degree = len(self.P) - 1               # a B-spline needs degree < n
        self._restructure()

    @event
    def set_degree(self, degree) -> None:
        """Change the degree (an integer in [1, 9]).  'bezier' mode: elevate (curve kept) or drop end points."""
        p = event_number(degree, name="degree", lo=1, hi=9, integer=True)
        if self.mode == "bspline" and p >= len(self.P):
            raise EventRefused(f"degree = {p} with {len(self.P)} control points; expected "
                               f"degree <= {len(self.P) - 1} (add points first)")
        if self.mode == "bezier":
            n = len(self.P) - 1
            self.P = S.elevate_degree(self.P, times=p - n) if p > n else self.P[:p + 1].copy()
        self.degree = p
        if self.knot_type == "custom":
            self.knot_type = "open-uniform"
        self._restructure()

    @event
    def set_knot_type(self, kind) -> None:
        """Choose 'open-uniform', 'uniform' or 'periodic' knots ('custom': keep current knots)."""
        kind = event_choice(kind, KNOT_TYPES, name="knot type")
        if kind == "periodic" and self.degree >= len(self.P):
            raise EventRefused("knot type = 'periodic': a periodic B-spline needs more control points "
                               "than the degree")
        if kind == "custom":
            if self.knots is not None and self.knot_type != "periodic":
                self._custom_knots = self.knots.copy()
            else:
                return
        self.knot_type = kind
        self._restructure()

    @event
    def set_knots(self, knots) -> None:
        """Use an explicit knot vector (values and multiplicities) in 'bspline' mode.

        Invalid knots (decreasing, wrong count ``n + degree + 1``, NaN) are refused: the
        previous knots are kept and :attr:`refusal` says why.
        """
        if self.mode != "bspline":
            raise EventRefused("knots: explicit knots are only used in 'bspline' mode")
        try:
            U = S.as_knots(knots, self.degree, len(self.P))
        except (ValueError, TypeError) as exc:
            raise EventRefused(str(exc)) from None
        self._custom_knots = U
        self.knot_type = "custom"
        self._restructure()

    @event
    def set_knots_text(self, text: str) -> None:
        """Parse a comma/space separated knot vector typed in the text box."""
        try:
            if not isinstance(text, str):
                raise ValueError
            vals = [float(s) for s in text.replace(",", " ").split()]
        except ValueError:
            raise EventRefused(f"knots: could not read {text!r}; expected numbers separated by commas") from None
        if self.knots is not None and len(vals) == len(self.knots) and np.allclose(vals, self.knots, atol=5e-5):
            return                                   # the text only echoes the current knots
        self.set_knots(vals)

    @event
    def insert_knot(self, u=None) -> None:
        """Insert a knot (Boehm) at ``u`` in the domain (default: the current parameter); the curve is unchanged."""
        if self.mode != "bspline" or self.knot_type == "periodic":
            raise EventRefused("insert knot: only for non-periodic B-splines (choose open-uniform, "
                               "uniform or custom knots)")
        u = self.parameter() if u is None else event_number(u, name="u", lo=self._domain[0], hi=self._domain[1])
        try:
            Q, U = S.insert_knot(self.P, self.knots, self.degree, u)
        except ValueError as exc:
            raise EventRefused(str(exc)) from None
        self.P, self._custom_knots, self.knot_type = Q, U, "custom"
        self._restructure()

    @event
    def add_point(self, xy=None) -> None:
        """Append a control point (default: continue the last leg; else ``xy``, inside the axes).

        'bezier-spline' mode adds a whole segment (``degree`` points); custom knots are
        replaced by open-uniform ones.
        """
        step = self.P[-1] - self.P[-2]
        count = self.degree if self.mode == "bezier-spline" else 1
        if xy is None:
            new = self.P[-1] + step * np.arange(1, count + 1)[:, None]
        else:
            xy = event_point(xy, name="xy", box=self._box()).reshape(1, 2)
            new = self.P[-1] + (xy - self.P[-1]) * (np.arange(1, count + 1)[:, None] / count)
        self.P = np.vstack([self.P, new])
        if self.knot_type == "custom":
            self.knot_type = "open-uniform"
        self._set_limits()
        self._restructure()

    @event
    def remove_point(self, i=None) -> None:
        """Remove control point ``i`` (default: the last; 'bezier-spline': the last segment).

        Refused if too few points would remain for the degree.
        """
        n = len(self.P)
        if self.mode == "bezier-spline":
            if self.n_segments < 2:
                raise EventRefused("remove point: a Bezier spline needs at least one segment")
            self.P = self.P[:-self.degree].copy()
        else:
            need = 2 if self.mode == "bezier" else self.degree + 1
            i = n - 1 if i is None else event_index(i, n, name="i")
            if n - 1 < need:
                raise EventRefused(f"remove point: {n - 1} points would be too few; expected at least {need}")
            self.P = np.delete(self.P, i, axis=0)
        if self.knot_type == "custom":
            self.knot_type = "open-uniform"
        self._restructure()

    @event
    def set_continuity(self, join, continuity) -> None:
        """Set the constraint at join ``join`` (None: every join) and enforce it."""
        c = event_choice(continuity, S.CONTINUITIES, name="continuity")
        if self.mode != "bezier-spline":
            raise EventRefused("continuity: only used in 'bezier-spline' mode")
        if c == "C2" and self.degree < 2:
            raise EventRefused("continuity: C2 needs Bezier segments of degree >= 2")
        j = None if join is None else event_index(join, len(self.continuity), name="join")
        if j is None:
            self.continuity = [c] * len(self.continuity)
            self._default_continuity = c
        else:
            self.continuity[j] = c
        self._enforce(fixed=0)
        self._update()

    # ------------------------------------------------------------------ mouse
    def control_point_display_coords(self) -> np.ndarray:
        """(n, 2) matplotlib display coordinates of the control points (pixels, origin bottom-left)."""
        return self._dragger.display_coords()

    def control_point_canvas_coords(self) -> np.ndarray:
        """(n, 2) CSS pixel positions of the control points, origin top-left of the canvas.

        Display pixels divided by the canvas' device pixel ratio, y flipped: add the
        bounding-box origin of the ``<canvas>`` element to get page coordinates.
        """
        return self._dragger.canvas_coords()

    def pick(self, x_pixel, y_pixel):
        """Index of the control point nearest to a display position (within 12 px), or None.

        Ties (coincident points) resolve to the lowest index.
        """
        return self._dragger.nearest(x_pixel, y_pixel)

    @property
    def _drag(self):
        """The control point being dragged, or None."""
        return self._dragger.active

    def handle_press(self, event) -> None:
        """matplotlib ``button_press_event``: start dragging the nearest control point."""
        self._dragger.press(event)

    def handle_motion(self, event) -> None:
        """matplotlib ``motion_notify_event``: move the dragged point (ignored outside the axes)."""
        self._dragger.motion(event)

    def handle_release(self, event) -> None:
        """matplotlib ``button_release_event``: end the drag."""
        self._dragger.release(event)
