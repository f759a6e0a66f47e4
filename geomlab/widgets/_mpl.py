"""Shared matplotlib plumbing for 2D widgets: a figure that is a live widget
under ipympl (``%matplotlib widget``) and a PNG image otherwise, plus a
press/motion/release point dragger."""
from __future__ import annotations

import io
from typing import Callable

import numpy as np

__all__ = ["FigureView", "PointDragger"]


class FigureView:
    """A matplotlib figure shown as an ipywidget.

    Under the ipympl backend the canvas itself is the widget and redraws are
    incremental (``draw_idle``).  Under any other backend (inline, Agg in
    tests) the figure is rendered to PNG into an ``ipywidgets.Image`` on every
    :meth:`redraw`, so the widget still updates.
    """

    def __init__(self, figsize=(6.0, 4.0), *, ncols: int = 1, width_ratios=None):
        import ipywidgets as W
        import matplotlib.pyplot as plt

        with plt.ioff():
            self.fig = plt.figure(figsize=figsize)
        self.axes = self.fig.subplots(1, ncols, gridspec_kw={"width_ratios": width_ratios}) if ncols > 1 \
            else self.fig.add_subplot(111)
        canvas = self.fig.canvas
        self.interactive = isinstance(canvas, W.DOMWidget)
        if self.interactive:
            canvas.header_visible = False
            canvas.footer_visible = False
            canvas.resizable = False
            self.widget = canvas
        else:
            self.widget = W.Image(format="png")
            plt.close(self.fig)          # rendered by savefig only: pyplot need not keep it alive
        self.n_redraws = 0

    def redraw(self) -> None:
        """Show the current state of the figure."""
        self.n_redraws += 1
        if self.interactive:
            self.fig.canvas.draw_idle()
        else:
            buf = io.BytesIO()
            self.fig.savefig(buf, format="png", dpi=72)
            self.widget.value = buf.getvalue()

    def close(self) -> None:
        import matplotlib.pyplot as plt
        plt.close(self.fig)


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
    A press picks the nearest point within ``radius`` pixels (ties: the lowest
    index, so coincident points stay draggable one at a time).  Motion outside
    the axes (``event.xdata is None``) is ignored; a release ends the drag.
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

    def nearest(self, x_pixel: float, y_pixel: float) -> int | None:
        P = self.display_coords()
        if len(P) == 0:
            return None
        d = np.hypot(P[:, 0] - x_pixel, P[:, 1] - y_pixel)
        i = int(np.argmin(d))                      # argmin: lowest index among ties
        return i if d[i] <= self.radius else None

    def press(self, event) -> None:
        if event.inaxes is not self.ax or event.x is None:
            return
        self.active = self.nearest(event.x, event.y)

    def motion(self, event) -> None:
        if self.active is None or event.inaxes is not self.ax or event.xdata is None:
            return
        self.on_move(self.active, (float(event.xdata), float(event.ydata)))

    def release(self, event) -> None:
        self.active = None
