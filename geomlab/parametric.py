"""Parametric curves and surfaces with analytic derivatives (§1.2.1–§1.2.3).

A parametric curve is a map :math:`s : I \\subset \\mathbb R \\to \\mathbb R^n`
(planar for ``n = 2``, a space curve for ``n = 3``); a parametric surface
is a map :math:`s : \\Omega \\subset \\mathbb R^2 \\to \\mathbb R^3`.  Each
object here evaluates the map, its first derivatives and, for surfaces, the
unit normal

.. math:: n(u, v) = \\frac{s_u \\times s_v}{\\|s_u \\times s_v\\|},

vectorized over arrays of parameters: ``curve.eval(t)`` has shape
``t.shape + (n,)``, ``surface.eval(u, v)`` has shape
``broadcast(u, v).shape + (3,)``.

Parametric representations make it easy to *generate* points (evaluate
``s``) but hard to *test* whether a given point lies on the shape (that
needs solving ``s(u, v) = x``) — the opposite of implicit representations
(:mod:`geomlab.implicit`).

References
----------
.. [1] do Carmo, *Differential Geometry of Curves and Surfaces*, 2nd ed.,
   Dover 2016, §1-3 and §2-4.
.. [2] Botsch, Kobbelt, Pauly, Alliez, Lévy, *Polygon Mesh Processing*,
   AK Peters 2010, §1.2.
"""
from __future__ import annotations

import numpy as np

from ._validate import as_nonnegative_int, as_params, as_points, as_positive

__all__ = [
    "ParametricCurve", "Circle", "Ellipse", "Helix",
    "ParametricSurface", "Sphere", "Torus", "Cylinder", "Plane",
    "sample_curve", "sample_surface",
]


def _as_param(t, name):
    return as_params(t, name=name)               # real (not bool/complex/str), finite, |t| <= 1e64


def _broadcast(u, v):
    u, v = _as_param(u, "u"), _as_param(v, "v")
    try:
        return np.broadcast_arrays(u, v)
    except ValueError:
        raise ValueError(f"u, v: shapes {u.shape} and {v.shape} do not broadcast; "
                         "expected arrays of the same (or broadcastable) shape") from None


def _central(fun, x, h):
    return (fun(x + h) - fun(x - h)) / (2 * h)


# ----------------------------------------------------------------------------- curves

class ParametricCurve:
    """A parametric curve :math:`s(t)`, given by a function and optionally its derivative (§1.2.2).

    Parameters
    ----------
    func : callable
        ``func(t)`` for a float array ``t`` returns ``t.shape + (dim,)``.
    derivative : callable, optional
        ``s'(t)`` with the same shapes; if omitted, central differences
        with step ``h = 1e-6`` are used (error :math:`O(h^2)`).
    domain : (float, float)
        Parameter interval ``[t0, t1]`` (used by :func:`sample_curve`).
    dim : int
        2 (planar curve) or 3 (space curve).

    Examples
    --------
    >>> c = ParametricCurve(lambda t: np.stack([t, t**2], -1), domain=(-1, 1), dim=2)
    >>> np.round(c.tangent(0.5), 6).tolist()
    [1.0, 1.0]
    """

    dim = 2
    domain = (0.0, 2 * np.pi)

    def __init__(self, func=None, *, derivative=None, domain=(0.0, 1.0), dim=2):
        if func is not None and not callable(func):
            raise ValueError(f"func: expected a callable s(t), got {type(func).__name__}")
        if derivative is not None and not callable(derivative):
            raise ValueError(f"derivative: expected a callable s'(t), got {type(derivative).__name__}")
        if dim not in (2, 3):
            raise ValueError(f"dim: got {dim!r}; expected 2 (planar) or 3 (space curve)")
        t0, t1 = (float(x) for x in domain)
        if not (np.isfinite(t0) and np.isfinite(t1) and t0 < t1):
            raise ValueError(f"domain: got {domain!r}; expected a finite interval (t0, t1) with t0 < t1")
        self._func, self._deriv, self.domain, self.dim = func, derivative, (t0, t1), dim

    def _s(self, t):
        return np.asarray(self._func(t), dtype=np.float64)

    def _ds(self, t):
        if self._deriv is not None:
            return np.asarray(self._deriv(t), dtype=np.float64)
        return _central(self._s, t, 1e-6)

    def eval(self, t):
        """Points :math:`s(t)`, shape ``t.shape + (dim,)``."""
        return self._s(_as_param(t, "t"))

    __call__ = eval

    def tangent(self, t):
        """Derivative :math:`s'(t)` (not normalised), shape ``t.shape + (dim,)``."""
        return self._ds(_as_param(t, "t"))

    def unit_tangent(self, t):
        """Unit tangent :math:`s'/\\|s'\\|`; ValueError where :math:`s' = 0` (singular point)."""
        d = self.tangent(t)
        n = np.linalg.norm(d, axis=-1, keepdims=True)
        if np.any(n < 1e-12):
            raise ValueError("t: the curve is singular (s'(t) = 0) at some of the given parameters; "
                             "expected regular points")
        return d / n

    def normal(self, t):
        """Unit normal of a planar curve: the unit tangent rotated by +90 degrees (the *left* normal).

        For a closed curve traversed counter-clockwise (like :class:`Circle`)
        the left normal points inward; the outward normal is its negative.
        """
        if self.dim != 2:
            raise ValueError(f"normal: defined for planar curves (dim 2); this curve has dim {self.dim}")
        T = self.unit_tangent(t)
        return np.stack([-T[..., 1], T[..., 0]], -1)


class Circle(ParametricCurve):
    """Circle :math:`p(t) = c + r(\\cos t, \\sin t)`, ``t`` in ``[0, 2 pi]`` (§1.2.2).

    Parameters
    ----------
    radius : float, > 0
    center : (2,) array_like

    Notes
    -----
    :math:`p'(t) = r(-\\sin t, \\cos t)`; implicit form :math:`|x - c|^2 - r^2 = 0`.

    Examples
    --------
    >>> c = Circle(2.0)
    >>> (np.round(c.eval(np.pi / 2), 12) + 0.0).tolist(), (np.round(c.tangent(0.0), 12) + 0.0).tolist()
    ([0.0, 2.0], [0.0, 2.0])
    """

    def __init__(self, radius=1.0, *, center=(0.0, 0.0)):
        self.r = as_positive(radius, name="radius")
        self.c = as_points([center], name="center", dim=2)[0]
        self.domain, self.dim, self._deriv = (0.0, 2 * np.pi), 2, None

    def _s(self, t):
        return self.c + self.r * np.stack([np.cos(t), np.sin(t)], -1)

    def _ds(self, t):
        return self.r * np.stack([-np.sin(t), np.cos(t)], -1)


class Ellipse(ParametricCurve):
    """Ellipse :math:`p(t) = c + (a \\cos t, b \\sin t)`.

    Parameters
    ----------
    a, b : float, > 0
        Semi-axes along x and y.
    center : (2,) array_like

    Examples
    --------
    >>> (np.round(Ellipse(2.0, 1.0).tangent(0.0), 12) + 0.0).tolist()
    [0.0, 1.0]
    """

    def __init__(self, a=2.0, b=1.0, *, center=(0.0, 0.0)):
        self.a, self.b = as_positive(a, name="a"), as_positive(b, name="b")
        self.c = as_points([center], name="center", dim=2)[0]
        self.domain, self.dim, self._deriv = (0.0, 2 * np.pi), 2, None

    def _s(self, t):
        return self.c + np.stack([self.a * np.cos(t), self.b * np.sin(t)], -1)

    def _ds(self, t):
        return np.stack([-self.a * np.sin(t), self.b * np.cos(t)], -1)


class Helix(ParametricCurve):
    """Circular helix :math:`s(t) = (r \\cos t, r \\sin t, h t / (2\\pi))`, a space curve.

    Parameters
    ----------
    radius : float, > 0
    pitch : float
        Rise ``h`` per turn (may be negative: left-handed).
    turns : float, > 0
        The domain is ``[0, 2 pi turns]``.

    Notes
    -----
    :math:`\\|s'\\| = \\sqrt{r^2 + (h / 2\\pi)^2}` is constant (arc length parametrization
    up to scale).

    Examples
    --------
    >>> h = Helix(1.0, pitch=2 * np.pi)
    >>> (np.round(h.tangent(0.0), 12) + 0.0).tolist()
    [0.0, 1.0, 1.0]
    """

    def __init__(self, radius=1.0, *, pitch=1.0, turns=3.0):
        self.r = as_positive(radius, name="radius")
        self.h = float(_as_param(pitch, "pitch"))
        self.domain = (0.0, 2 * np.pi * as_positive(turns, name="turns"))
        self.dim, self._deriv = 3, None

    def _s(self, t):
        return np.stack([self.r * np.cos(t), self.r * np.sin(t), self.h * t / (2 * np.pi)], -1)

    def _ds(self, t):
        return np.stack([-self.r * np.sin(t), self.r * np.cos(t),
                         np.full_like(t, self.h / (2 * np.pi))], -1)


# ----------------------------------------------------------------------------- surfaces

class ParametricSurface:
    """A parametric surface :math:`s(u, v) \\in \\mathbb R^3` with first derivatives (§1.2.3).

    Parameters
    ----------
    func : callable
        ``func(u, v)`` for broadcast float arrays returns ``u.shape + (3,)``.
    du, dv : callable, optional
        Partial derivatives :math:`s_u, s_v` (same signature); central
        differences (step 1e-6) if omitted.
    domain : ((u0, u1), (v0, v1))
        Parameter rectangle used by :func:`sample_surface`.

    Notes
    -----
    The tangent plane at :math:`s(u, v)` is spanned by :math:`s_u, s_v`;
    the unit normal is :math:`n = s_u \\times s_v / \\|s_u \\times s_v\\|`,
    defined where the parametrization is regular
    (:math:`s_u \\times s_v \\ne 0`).

    Examples
    --------
    >>> S = ParametricSurface(lambda u, v: np.stack([u, v, u * v], -1), domain=((0, 1), (0, 1)))
    >>> np.round(S.normal(0.0, 0.0), 6).tolist()
    [0.0, 0.0, 1.0]
    """

    domain = ((0.0, 2 * np.pi), (0.0, 2 * np.pi))

    def __init__(self, func=None, *, du=None, dv=None, domain=((0.0, 1.0), (0.0, 1.0))):
        for nm, f in (("func", func), ("du", du), ("dv", dv)):
            if f is not None and not callable(f):
                raise ValueError(f"{nm}: expected a callable of (u, v), got {type(f).__name__}")
        try:
            (u0, u1), (v0, v1) = domain
            u0, u1, v0, v1 = (float(x) for x in (u0, u1, v0, v1))
        except (TypeError, ValueError):
            raise ValueError(f"domain: got {domain!r}; expected ((u0, u1), (v0, v1))") from None
        if not (np.all(np.isfinite([u0, u1, v0, v1])) and u0 < u1 and v0 < v1):
            raise ValueError(f"domain: got {domain!r}; expected finite intervals with u0 < u1 and v0 < v1")
        self._func, self._du, self._dv = func, du, dv
        self.domain = ((u0, u1), (v0, v1))

    def _s(self, u, v):
        return np.asarray(self._func(u, v), dtype=np.float64)

    def _su(self, u, v):
        if self._du is not None:
            return np.asarray(self._du(u, v), dtype=np.float64)
        return (self._s(u + 1e-6, v) - self._s(u - 1e-6, v)) / 2e-6

    def _sv(self, u, v):
        if self._dv is not None:
            return np.asarray(self._dv(u, v), dtype=np.float64)
        return (self._s(u, v + 1e-6) - self._s(u, v - 1e-6)) / 2e-6

    def eval(self, u, v):
        """Points :math:`s(u, v)`, shape ``broadcast(u, v).shape + (3,)``."""
        return self._s(*_broadcast(u, v))

    __call__ = eval

    def s_u(self, u, v):
        """Partial derivative :math:`\\partial s / \\partial u`, shape ``(..., 3)``."""
        return self._su(*_broadcast(u, v))

    def s_v(self, u, v):
        """Partial derivative :math:`\\partial s / \\partial v`, shape ``(..., 3)``."""
        return self._sv(*_broadcast(u, v))

    def normal(self, u, v):
        """Unit normal :math:`s_u \\times s_v / \\|s_u \\times s_v\\|`, shape ``(..., 3)``.

        Raises ValueError at singular parameters (:math:`s_u \\times s_v = 0`,
        e.g. the poles of a latitude–longitude sphere) unless the subclass
        knows the limit (as :class:`Sphere` does).
        """
        u, v = _broadcast(u, v)
        n = np.cross(self._su(u, v), self._sv(u, v))
        ln = np.linalg.norm(n, axis=-1, keepdims=True)
        scale = np.linalg.norm(self._su(u, v), axis=-1, keepdims=True) * \
            np.linalg.norm(self._sv(u, v), axis=-1, keepdims=True)
        if np.any(ln <= 1e-12 * np.maximum(scale, 1e-300)) or np.any(ln == 0):
            i = np.unravel_index(int(np.argmin(ln[..., 0])), ln.shape[:-1]) if ln.ndim > 1 else ()
            raise ValueError(f"u, v: the parametrization is singular (s_u x s_v = 0) at "
                             f"(u, v) = ({float(u[i]):.6g}, {float(v[i]):.6g}); expected regular parameters")
        return n / ln


class Sphere(ParametricSurface):
    """Sphere :math:`s(u, v) = c + r(\\cos u \\cos v, \\sin u \\cos v, \\sin v)` (§1.2.2).

    ``(u, v)`` in ``[0, 2 pi] x [-pi/2, pi/2]`` (longitude, latitude).

    Parameters
    ----------
    radius : float, > 0
    center : (3,) array_like

    Notes
    -----
    :math:`s_u = r\\cos v(-\\sin u, \\cos u, 0)`,
    :math:`s_v = r(-\\cos u \\sin v, -\\sin u \\sin v, \\cos v)`,
    :math:`s_u \\times s_v = r^2 \\cos v \\,(s - c)/r`, so the outward unit
    normal is :math:`n = (s - c)/r`.  At the poles :math:`s_u = 0`; the
    normal is still defined there (as the limit) and returned.

    Examples
    --------
    >>> S = Sphere(2.0)
    >>> np.allclose(S.normal(0.3, 0.4), S.eval(0.3, 0.4) / 2.0)
    True
    """

    def __init__(self, radius=1.0, *, center=(0.0, 0.0, 0.0)):
        self.r = as_positive(radius, name="radius")
        self.c = as_points([center], name="center", dim=3)[0]
        self.domain = ((0.0, 2 * np.pi), (-np.pi / 2, np.pi / 2))
        self._du = self._dv = None

    def _dir(self, u, v):
        return np.stack([np.cos(u) * np.cos(v), np.sin(u) * np.cos(v), np.sin(v)], -1)

    def _s(self, u, v):
        return self.c + self.r * self._dir(u, v)

    def _su(self, u, v):
        return self.r * np.stack([-np.sin(u) * np.cos(v), np.cos(u) * np.cos(v), np.zeros_like(u)], -1)

    def _sv(self, u, v):
        return self.r * np.stack([-np.cos(u) * np.sin(v), -np.sin(u) * np.sin(v), np.cos(v)], -1)

    def normal(self, u, v):
        return self._dir(*_broadcast(u, v))


class Torus(ParametricSurface):
    """Torus :math:`s(u, v) = ((R + r\\cos v)\\cos u, (R + r\\cos v)\\sin u, r\\sin v)`.

    ``(u, v)`` in ``[0, 2 pi]^2``; ``u`` goes around the z axis, ``v`` around the tube.

    Parameters
    ----------
    R : float, > r
    r : float, > 0

    Notes
    -----
    :math:`s_u \\times s_v = r(R + r\\cos v)\\,(\\cos u \\cos v, \\sin u \\cos v, \\sin v)`,
    so :math:`n = (\\cos u \\cos v, \\sin u \\cos v, \\sin v)`: the direction from
    the tube's core circle to the point.

    Examples
    --------
    >>> (np.round(Torus(2.0, 0.5).normal(0.0, 0.0), 12) + 0.0).tolist()
    [1.0, 0.0, 0.0]
    """

    def __init__(self, R=1.0, r=0.4):
        self.R, self.r = as_positive(R, name="R"), as_positive(r, name="r")
        if self.r >= self.R:
            raise ValueError(f"r: got {self.r} >= R = {self.R}; expected r < R (a ring torus)")
        self.domain = ((0.0, 2 * np.pi), (0.0, 2 * np.pi))
        self._du = self._dv = None

    def _s(self, u, v):
        w = self.R + self.r * np.cos(v)
        return np.stack([w * np.cos(u), w * np.sin(u), self.r * np.sin(v)], -1)

    def _su(self, u, v):
        w = self.R + self.r * np.cos(v)
        return np.stack([-w * np.sin(u), w * np.cos(u), np.zeros_like(u)], -1)

    def _sv(self, u, v):
        return self.r * np.stack([-np.sin(v) * np.cos(u), -np.sin(v) * np.sin(u), np.cos(v)], -1)


class Cylinder(ParametricSurface):
    """Cylinder :math:`s(u, v) = (r\\cos u, r\\sin u, v)`, ``(u, v)`` in ``[0, 2 pi] x [0, h]``.

    Parameters
    ----------
    radius : float, > 0
    height : float, > 0

    Notes
    -----
    :math:`n = (\\cos u, \\sin u, 0)` (outward).

    Examples
    --------
    >>> (np.round(Cylinder().normal(np.pi / 2, 0.3), 12) + 0.0).tolist()
    [0.0, 1.0, 0.0]
    """

    def __init__(self, radius=1.0, *, height=2.0):
        self.r, self.h = as_positive(radius, name="radius"), as_positive(height, name="height")
        self.domain = ((0.0, 2 * np.pi), (0.0, self.h))
        self._du = self._dv = None

    def _s(self, u, v):
        return np.stack([self.r * np.cos(u), self.r * np.sin(u), v], -1)

    def _su(self, u, v):
        return np.stack([-self.r * np.sin(u), self.r * np.cos(u), np.zeros_like(u)], -1)

    def _sv(self, u, v):
        z = np.zeros_like(u)
        return np.stack([z, z, np.ones_like(u)], -1)


class Plane(ParametricSurface):
    """Plane :math:`s(u, v) = o + u\\,a + v\\,b` through ``origin`` spanned by ``a``, ``b``.

    Parameters
    ----------
    origin, a, b : (3,) array_like
        ``a`` and ``b`` must be linearly independent.
    domain : ((u0, u1), (v0, v1))

    Examples
    --------
    >>> Plane().normal(0.2, 0.7).tolist()
    [0.0, 0.0, 1.0]
    """

    def __init__(self, origin=(0, 0, 0), a=(1, 0, 0), b=(0, 1, 0), *, domain=((-1.0, 1.0), (-1.0, 1.0))):
        self.o, self.a, self.b = as_points([as_params(x, name=nm) for x, nm in ((origin, "origin"), (a, "a"), (b, "b"))],
                                           name="origin, a, b", dim=3)
        cr = np.linalg.norm(np.cross(self.a, self.b))
        if cr <= 1e-12 * np.linalg.norm(self.a) * np.linalg.norm(self.b) or cr == 0:
            raise ValueError("a, b: are parallel (or zero); expected two linearly independent directions")
        ParametricSurface.__init__(self, None, domain=domain)

    def _s(self, u, v):
        return self.o + u[..., None] * self.a + v[..., None] * self.b

    def _su(self, u, v):
        return np.broadcast_to(self.a, u.shape + (3,)).copy()

    def _sv(self, u, v):
        return np.broadcast_to(self.b, u.shape + (3,)).copy()


# ----------------------------------------------------------------------------- sampling

def sample_curve(curve, n: int = 100):
    """Sample ``n`` points uniformly in the parameter of a curve.

    Parameters
    ----------
    curve : ParametricCurve
    n : int, >= 2

    Returns
    -------
    t : (n,) float64
        Parameters, ``linspace(t0, t1, n)``.
    P : (n, dim) float64
        Points ``curve.eval(t)``.

    Examples
    --------
    >>> t, P = sample_curve(Circle(), 5)
    >>> P.shape
    (5, 2)
    """
    if not isinstance(curve, ParametricCurve):
        raise ValueError(f"curve: expected a ParametricCurve, got {type(curve).__name__}")
    n = as_nonnegative_int(n, name="n", minimum=2)
    t = np.linspace(*curve.domain, n)
    return t, curve.eval(t)


def sample_surface(surface, nu: int = 32, nv: int = 16):
    """Triangulate a parametric surface on a regular ``nu x nv`` parameter grid.

    Parameters
    ----------
    surface : ParametricSurface
    nu, nv : int, >= 2
        Grid points along ``u`` and ``v`` (both ends of the domain included).

    Returns
    -------
    V : (n, 3) float64
        Grid points, after merging points that coincide (within 1e-9 of the
        bounding-box diagonal): periodic seams (``u = 0`` and ``u = 2 pi``)
        and collapsed rows (the poles of a sphere) become single vertices.
    F : (m, 3) int64
        Two triangles per grid cell, oriented so that their normal points
        along :math:`s_u \\times s_v`; triangles that degenerate at a pole
        are removed.

    Notes
    -----
    Grid point ``(i, j)`` is :math:`s(u_j, v_i)`; cell ``(i, j)`` gives the
    triangles :math:`(p_{ij}, p_{i,j+1}, p_{i+1,j+1})` and
    :math:`(p_{ij}, p_{i+1,j+1}, p_{i+1,j})`, whose normal
    :math:`\\approx s_u \\times s_v`.  With the seams merged a sphere is a
    closed mesh with :math:`\\chi = 2` and a torus one with :math:`\\chi = 0`.

    Examples
    --------
    >>> V, F = sample_surface(Sphere(), 9, 5)
    >>> len(V) - len({tuple(sorted(e)) for f in F.tolist() for e in zip(f, f[1:] + f[:1])}) + len(F)
    2
    """
    if not isinstance(surface, ParametricSurface):
        raise ValueError(f"surface: expected a ParametricSurface, got {type(surface).__name__}")
    nu = as_nonnegative_int(nu, name="nu", minimum=2, maximum=4000)
    nv = as_nonnegative_int(nv, name="nv", minimum=2, maximum=4000)
    (u0, u1), (v0, v1) = surface.domain
    vv, uu = np.meshgrid(np.linspace(v0, v1, nv), np.linspace(u0, u1, nu), indexing="ij")
    P = surface.eval(uu, vv).reshape(-1, 3)
    if not np.all(np.isfinite(P)):
        raise ValueError("surface: evaluates to NaN or inf on its domain; expected finite points")
    from .meshgen import grid_faces
    from .io import merge_duplicate_vertices
    F = grid_faces(nv, nu)
    diag = float(np.linalg.norm(P.max(0) - P.min(0)))
    V, F, _ = merge_duplicate_vertices(P, F, tol=1e-9 * max(diag, 1e-300))
    return V, F
