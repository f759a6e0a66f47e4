"""matplotlib helpers for 2D pictures (curves, planar meshes) on a given ``Axes``.

They draw on an ``ax`` the caller created (``fig, ax = plt.subplots()`` in a
notebook), so this module never imports ``matplotlib.pyplot`` itself.
"""
from __future__ import annotations

import numpy as np

from .._validate import as_choice, as_field, as_points, check_mesh
from .colors import check_cmap, value_range

__all__ = ["plot_curve", "plot_mesh_2d"]


def _check_ax(ax):
    if not hasattr(ax, "plot") or not hasattr(ax, "add_collection"):
        raise ValueError(f"ax: expected a matplotlib Axes, got {type(ax).__name__}")


def plot_curve(ax, P, *, closed=False, points=False, **kw):
    """Draw the polyline through ``P`` on ``ax`` (the first two coordinates are used).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    P : (n, 2) or (n, 3) array_like of float
        Curve samples.
    closed : bool
        Join the last point to the first.
    points : bool
        Also mark the samples.
    **kw
        Passed to ``ax.plot`` (``color``, ``lw``, ``label``, ...).

    Returns
    -------
    line : matplotlib.lines.Line2D

    Raises
    ------
    ValueError
        If ``P`` is not a finite (n, 2)/(n, 3) array or ``ax`` is not an Axes.

    Notes
    -----
    Draws the piecewise-linear curve :math:`\\bigcup_i [p_i, p_{i+1}]`.

    References
    ----------
    Hunter, J. D. (2007). Matplotlib: A 2D graphics environment. *CiSE* 9(3).

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> ax = Figure().subplots()
    >>> t = np.linspace(0, 2 * np.pi, 50)
    >>> line = plot_curve(ax, np.c_[np.cos(t), np.sin(t)], closed=True)
    >>> line.get_xydata().shape
    (51, 2)
    """
    _check_ax(ax)
    P = as_points(P, name="P")
    if P.shape[1] not in (2, 3):
        raise ValueError(f"P: expected an (n, 2) or (n, 3) array, got shape {P.shape}")
    Q = np.vstack([P, P[:1]]) if closed else P
    if points:
        kw.setdefault("marker", "o")
        kw.setdefault("markersize", 3)
    (line,) = ax.plot(Q[:, 0], Q[:, 1], **kw)
    ax.set_aspect("equal", adjustable="datalim")
    return line


def plot_mesh_2d(ax, V, F, *, scalars=None, cmap="viridis", vmin=None, vmax=None,
                 edges=True, edgecolor="k", linewidth=0.4, colorbar=False, shading="gouraud"):
    """Draw a planar triangle mesh on ``ax``, optionally coloured by a vertex field.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    V : (n, 2) or (n, 3) array_like of float
        Vertex positions; only ``x, y`` are drawn.
    F : (m, 3) array_like of int
        Triangles.
    scalars : (n,) array_like, optional
        Per-vertex values shown with ``cmap``.
    cmap, vmin, vmax
        Colormap and range (default the data range).
    edges : bool
        Draw the triangle edges.
    colorbar : bool
        Add a colour bar (needs a figure).
    shading : {"gouraud", "flat"}

    Returns
    -------
    artist : the ``tripcolor`` collection if ``scalars`` are given, else the edge lines.

    Raises
    ------
    ValueError
        For malformed meshes, wrong-length or non-finite scalars, unknown colormaps.

    Notes
    -----
    With Gouraud shading the colour inside a triangle is the linear
    interpolation :math:`\\sum_k \\beta_k u_{i_k}` of the vertex values, i.e. the
    piecewise-linear (P1) finite-element function.

    References
    ----------
    Gouraud, H. (1971). Continuous shading of curved surfaces. *IEEE Trans. Computers* C-20(6).

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> ax = Figure().subplots()
    >>> V = np.array([[0., 0], [1, 0], [0, 1], [1, 1]]); F = np.array([[0, 1, 2], [1, 3, 2]])
    >>> art = plot_mesh_2d(ax, V, F, scalars=V[:, 0])
    >>> art.get_array().shape
    (4,)
    """
    import matplotlib.tri as mtri

    _check_ax(ax)
    Vp = as_points(V, name="V")
    if Vp.shape[1] not in (2, 3):
        raise ValueError(f"V: expected an (n, 2) or (n, 3) array, got shape {Vp.shape}")
    Vp, F = check_mesh(Vp, F, dim=Vp.shape[1])
    shading = as_choice(shading, ("gouraud", "flat"), name="shading")
    tri = mtri.Triangulation(Vp[:, 0], Vp[:, 1], F)
    artist = None
    if scalars is not None:
        s = as_field(scalars, Vp.shape[0], name="scalars")
        lo, hi = value_range(s, vmin, vmax)
        artist = ax.tripcolor(tri, s, cmap=check_cmap(cmap), vmin=lo, vmax=hi, shading=shading)
        if colorbar and ax.figure is not None:
            ax.figure.colorbar(artist, ax=ax, shrink=0.8)
    if edges:
        lines = ax.triplot(tri, color=edgecolor, lw=linewidth)
        artist = lines[0] if artist is None else artist
    ax.set_aspect("equal", adjustable="datalim")
    return artist
