"""Scalar fields to colours (shared by the 3D legend and the 2D helpers).

Only :mod:`matplotlib.colormaps` and :mod:`matplotlib.colors` are used, never
``matplotlib.pyplot``, so importing this module does not pick a GUI backend.
"""
from __future__ import annotations

import numpy as np

from .._validate import as_field

__all__ = ["colormap_colors", "check_cmap", "value_range", "legend_html"]


def check_cmap(cmap):
    """Return the matplotlib ``Colormap`` named ``cmap`` (or ``cmap`` itself if it is one).

    Raises
    ------
    ValueError
        If ``cmap`` is not a registered colormap name.
    """
    import matplotlib
    from matplotlib.colors import Colormap

    if isinstance(cmap, Colormap):
        return cmap
    if not isinstance(cmap, str) or cmap not in matplotlib.colormaps:
        raise ValueError(f"cmap: unknown colormap {cmap!r}; expected a matplotlib colormap name "
                         "such as 'viridis', 'coolwarm', 'RdBu_r' or 'magma'")
    return matplotlib.colormaps[cmap]


def value_range(values, vmin=None, vmax=None) -> tuple[float, float]:
    """The colour range ``(vmin, vmax)``: the data range where not given.

    Raises
    ------
    ValueError
        If a bound is not finite or ``vmin > vmax``.
    """
    v = np.asarray(values, dtype=float)
    lo = float(v.min()) if vmin is None else vmin
    hi = float(v.max()) if vmax is None else vmax
    for name, x in (("vmin", lo), ("vmax", hi)):
        if isinstance(x, (bool, np.bool_)) or not np.isscalar(x) or not np.isfinite(float(x)):
            raise ValueError(f"{name}: got {x!r}; expected a finite number")
    lo, hi = float(lo), float(hi)
    if lo > hi:
        raise ValueError(f"vmin, vmax: got vmin={lo} > vmax={hi}; expected vmin <= vmax")
    return lo, hi


def colormap_colors(values, cmap="viridis", vmin=None, vmax=None) -> np.ndarray:
    """Map scalar values to RGB colours with a matplotlib colormap (course viewers, §0).

    Parameters
    ----------
    values : (n,) array_like of float
        Finite scalar values (one per vertex, say).
    cmap : str or matplotlib Colormap
        Colormap name (``matplotlib.colormaps``).
    vmin, vmax : float, optional
        Values mapped to the two ends of the colormap; default the data range.
        Values outside are clamped.

    Returns
    -------
    colors : (n, 3) ndarray of float64 in [0, 1]

    Raises
    ------
    ValueError
        For NaN/inf values, an unknown colormap or ``vmin > vmax``.

    Notes
    -----
    A value :math:`s` is mapped to :math:`\\mathrm{cmap}(t)` with
    :math:`t = \\mathrm{clip}((s - v_{min}) / (v_{max} - v_{min}), 0, 1)`;
    a constant field (:math:`v_{min} = v_{max}`) maps to the middle colour.

    References
    ----------
    Hunter, J. D. (2007). Matplotlib: A 2D graphics environment. *Computing in
    Science & Engineering* 9(3).

    Examples
    --------
    >>> c = colormap_colors([0.0, 0.5, 1.0], "gray")
    >>> c.shape, bool(c[0, 0] < c[1, 0] < c[2, 0])
    ((3, 3), True)
    """
    v = np.atleast_1d(np.asarray(values))
    if v.ndim != 1:
        raise ValueError(f"values: expected a 1-D array of scalars, got shape {v.shape}")
    v = as_field(v, v.shape[0], name="values")
    cm = check_cmap(cmap)
    if v.size == 0:
        return np.zeros((0, 3))
    lo, hi = value_range(v, vmin, vmax)
    t = np.full(v.shape, 0.5) if hi == lo else np.clip((v - lo) / (hi - lo), 0.0, 1.0)
    return np.asarray(cm(t), dtype=float)[:, :3]


def legend_html(cmap, vmin: float, vmax: float, *, label: str = "", width: int = 260) -> str:
    """HTML for a horizontal colour bar with the ``vmin``/``vmax`` labels."""
    cm = check_cmap(cmap)
    stops = []
    for t in np.linspace(0.0, 1.0, 11):
        r, g, b = (np.asarray(cm(t))[:3] * 255).round().astype(int)
        stops.append(f"rgb({r},{g},{b}) {t * 100:.0f}%")
    grad = ", ".join(stops)
    cap = f"<span style='margin-right:6px'>{label}</span>" if label else ""
    return (f"<div class='geomlab-legend' style='display:flex;align-items:center;"
            f"font-size:12px;font-family:sans-serif'>{cap}"
            f"<span class='geomlab-legend-vmin' style='margin-right:4px'>{vmin:.4g}</span>"
            f"<span style='display:inline-block;width:{width}px;height:12px;"
            f"border:1px solid #888;background:linear-gradient(to right, {grad})'></span>"
            f"<span class='geomlab-legend-vmax' style='margin-left:4px'>{vmax:.4g}</span></div>")
