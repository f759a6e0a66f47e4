"""Shared matplotlib plumbing for the 2D widgets (one for all of them): a figure that is a
live widget under ipympl (``%matplotlib widget``) and a PNG image otherwise, plus a
press/motion/release point dragger."""
from __future__ import annotations

import io
from typing import Callable

import numpy as np

__all__ = ["FigureView", "PointDragger", "ipympl_backend_active"]

BACKENDS = ("auto", "ipympl", "agg")


def ipympl_backend_active() -> bool:
    """True when matplotlib's active backend is ipympl (``%matplotlib widget`` / ``ipympl``)."""
    import matplotlib
    b = matplotlib.get_backend().lower()
    return "ipympl" in b or b == "widget"


def _ipympl_canvas(fig, toolbar: bool):
    """An ipympl canvas (an ipywidget) for ``fig``, without pyplot (no figure manager is
    registered, so a later ``plt.show()`` does not show the widget's figure again)."""
    from ipympl.backend_nbagg import Canvas, FigureManager
    canvas = Canvas(fig)
    FigureManager(canvas, 0)
    canvas._closed = False                   # ipympl's flag "shown": the widget is displayed by its owner
    canvas.header_visible = False
    canvas.footer_visible = False
    if not toolbar:
        canvas.toolbar_visible = False
    canvas.resizable = False
    return canvas


class FigureView:
    """A matplotlib figure shown as an ipywidget.

    Under the ipympl backend the canvas itself is the widget and redraws are
    incremental (``draw_idle``).  Under any other backend (inline, Agg in
    tests) the figure is rendered to PNG into an ``ipywidgets.Image`` on every
    :meth:`redraw`, so the widget still updates.

    Parameters
    ----------
    figsize : (float, float)
        Figure size in inches.
    ncols : int, keyword-only
        Number of axes side by side (``axes`` is one Axes for 1, an array otherwise).
    width_ratios : sequence of float, optional, keyword-only
        Relative widths of the axes.
    gridspec : dict, optional, keyword-only
        Further options of the grid (``left``, ``right``, ``bottom``, ``top``, ``wspace``).
    backend : {"auto", "ipympl", "agg"}, keyword-only
        ``"auto"``: an ipympl canvas when the active matplotlib backend is ipympl, else
        Agg with a PNG view.  ``"ipympl"`` asks for the live canvas whatever the backend
        (Agg if ipympl cannot be imported).
    toolbar : bool, keyword-only
        Show ipympl's toolbar (pan/zoom).
    image_width : str, optional, keyword-only
        CSS width of the PNG image (e.g. ``"810px"``).
    lazy : bool, keyword-only
        PNG view only: render on :meth:`redraw` only after :meth:`displayed` (or with
        ``force=True``).  Nobody sees an undisplayed image, and a render costs ~50 ms.

    Attributes
    ----------
    fig : matplotlib.figure.Figure
    axes : Axes or ndarray of Axes
    widget : ipympl Canvas or ipywidgets.Image
    interactive : bool
        True for the live ipympl canvas.
    n_redraws : int
        Number of :meth:`redraw` calls.
    """

    def __init__(self, figsize=(6.0, 4.0), *, ncols: int = 1, width_ratios=None, gridspec=None,
                 backend: str = "auto", toolbar: bool = True, image_width=None, lazy: bool = False):
        import ipywidgets as W
        from matplotlib.figure import Figure

        from .._validate import as_choice
        as_choice(backend, BACKENDS, name="backend")
        self.fig = Figure(figsize=figsize)
        canvas = None
        if backend == "ipympl" or (backend == "auto" and ipympl_backend_active()):
            try:
                canvas = _ipympl_canvas(self.fig, toolbar)
            except Exception:            # ipympl missing or broken: fall back to Agg
                canvas = None
        if canvas is None:
            from matplotlib.backends.backend_agg import FigureCanvasAgg
            FigureCanvasAgg(self.fig)
        kw = dict(gridspec or {})
        if width_ratios is not None:
            kw["width_ratios"] = width_ratios
        if ncols > 1 or kw:
            self.axes = self.fig.subplots(1, ncols, gridspec_kw=kw or None)
        else:
            self.axes = self.fig.add_subplot(111)
        self.interactive = canvas is not None
        if self.interactive:
            self.widget = canvas
        else:
            self.widget = W.Image(format="png") if image_width is None else \
                W.Image(format="png", layout=W.Layout(width=image_width))
        self.lazy = lazy
        self._displayed = False
        self.n_redraws = 0

    def displayed(self) -> None:
        """Note that the view is on screen (a lazy PNG view renders from now on) and show it."""
        self._displayed = True
        self.redraw()

    def redraw(self, *, force: bool = False) -> None:
        """Show the current state of the figure (``draw_idle`` live, else a fresh PNG)."""
        self.n_redraws += 1
        if self.interactive:
            self.fig.canvas.draw_idle()
        elif force or not self.lazy or self._displayed:
            buf = io.BytesIO()
            self.fig.savefig(buf, format="png", dpi=72)
            self.widget.value = buf.getvalue()

    def close(self) -> None:
        """Release the live canvas (a PNG view holds nothing to release)."""
        if self.interactive:
            self.widget.close()


class PointDragger:
    """Drag the points of a scatter/line artist with the mouse.

    Parameters
    ----------
    ax : matplotlib Axes
    get_points : callable() -> (k, 2) ndarray
        Current positions in data coordinates.
    on_move : callable(i, xy)
        Called during a drag with the point index and the new position; the
        widget's public ``move_point`` so that a drag and a call from Python
        share one code path.
    radius : float
        Pick radius in pixels.

    Notes
    -----
    A press of the left button picks the nearest point within ``radius`` pixels
    (ties: the lowest index, so coincident points stay draggable one at a time);
    presses while the toolbar's pan/zoom is active are left to the toolbar.  Motion
    outside the axes (``event.xdata is None``) is ignored; a release ends the drag.
    """

    def __init__(self, ax, get_points: Callable[[], np.ndarray], on_move: Callable, *, radius: float = 10.0):
        self.ax, self.get_points, self.on_move, self.radius = ax, get_points, on_move, radius
        self.active: int | None = None
        canvas = ax.figure.canvas
        self._cids = [canvas.mpl_connect("button_press_event", self.press),
                      canvas.mpl_connect("motion_notify_event", self.motion),
                      canvas.mpl_connect("button_release_event", self.release)]

    def display_coords(self) -> np.ndarray:
        """Pixel coordinates of the points (origin bottom-left of the figure)."""
        return self.ax.transData.transform(self.get_points())

    def canvas_coords(self) -> np.ndarray:
        """(k, 2) CSS pixel positions of the points, origin top-left of the canvas.

        Display pixels divided by the canvas' device pixel ratio, y flipped: add the
        bounding-box origin of the ``<canvas>`` element to get page coordinates.
        """
        fig = self.ax.figure
        ratio = float(getattr(fig.canvas, "device_pixel_ratio", 1.0) or 1.0)
        D = self.display_coords()
        return np.c_[D[:, 0], fig.bbox.height - D[:, 1]] / ratio

    def nearest(self, x_pixel, y_pixel) -> int | None:
        """Index of the point nearest to a display position (within ``radius`` pixels), or None."""
        if x_pixel is None or y_pixel is None or not np.isfinite([x_pixel, y_pixel]).all():
            return None
        P = self.display_coords()
        if len(P) == 0:
            return None
        d = np.hypot(P[:, 0] - x_pixel, P[:, 1] - y_pixel)
        i = int(np.argmin(d))                      # argmin: lowest index among ties
        return i if d[i] <= self.radius else None

    def press(self, event) -> None:
        """``button_press_event``: start dragging the nearest point."""
        if event.inaxes is not self.ax or event.x is None or getattr(event, "button", 1) not in (1, None):
            return
        toolbar = getattr(self.ax.figure.canvas, "toolbar", None)
        if toolbar is not None and getattr(toolbar, "mode", ""):
            return                                 # pan/zoom active
        self.active = self.nearest(event.x, event.y)

    def motion(self, event) -> None:
        """``motion_notify_event``: move the dragged point (ignored outside the axes)."""
        if self.active is None or event.inaxes is not self.ax or event.xdata is None or event.ydata is None:
            return
        self.on_move(self.active, (float(event.xdata), float(event.ydata)))

    def release(self, event) -> None:
        """``button_release_event``: end the drag."""
        self.active = None
