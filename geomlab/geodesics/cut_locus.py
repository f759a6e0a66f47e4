r"""Approximating the cut locus from a distance field (course notes §14.2–14.3).

The cut locus of a source is the set of points reached by more than one
shortest path; the distance field is smooth everywhere except there, where it
has a *ridge*: the fronts coming from the two (or more) shortest paths meet
and the gradient jumps.

Method (works with any per-vertex distance field — graph, fast marching,
heat or exact): interpolate :math:`u` linearly on each face, so that each face
has a constant gradient :math:`\nabla u_f`.  For an interior edge :math:`e`
between faces :math:`f` and :math:`g`, let :math:`n_f` be the unit vector in
the plane of :math:`f`, perpendicular to :math:`e` and pointing out of
:math:`f` (across :math:`e`), and :math:`n_g` likewise for :math:`g`.  Both
fronts run *into* the edge exactly when

.. math:: s_e = \min\left(\frac{\nabla u_f\cdot n_f}{\|\nabla u_f\|},
                         \frac{\nabla u_g\cdot n_g}{\|\nabla u_g\|}\right) > 0,

i.e. the distance increases towards :math:`e` from both sides (on a smooth
part of the field one side decreases).  :math:`s_e` is the cosine of the
angle between each front's direction and the edge normal; edges with
:math:`s_e >` ``threshold`` are reported.  The cut locus is drawn through
them by the dual segments joining the two face centroids.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._validate import as_distance_field, as_positive, check_mesh
from ..functions import face_gradient
from ._support import edge_incidence, face_pairs

__all__ = ["CutLocus", "cut_locus", "face_gradients"]


@dataclass(frozen=True)
class CutLocus:
    """Edges crossed by the cut locus.

    Attributes
    ----------
    edges : (k, 2) ndarray of int64
        Mesh edges (sorted vertex pairs) crossed by the ridge.
    strength : (k,) ndarray of float
        :math:`s_e \\in (0, 1]` for those edges (1: fronts meet head on).
    segments : (k, 2, 3) ndarray of float
        Dual segments (centroid of one face to the centroid of the other) to draw.
    vertex_score : (n,) ndarray of float
        Largest strength of an incident reported edge (0 elsewhere), for colouring.
    """

    edges: np.ndarray
    strength: np.ndarray
    segments: np.ndarray
    vertex_score: np.ndarray


face_gradients = face_gradient      # the per-face gradient of geomlab.functions (kept under this name)




def cut_locus(V, F, u, *, threshold: float = 0.25) -> CutLocus:
    r"""Approximate the cut locus of a distance field as the edges where its fronts collide.

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        Any triangle mesh: an edge with more than two faces (non-manifold)
        is tested for every pair of its faces and reported once, with its
        strongest pair; pinched vertices, boundaries and inconsistent
        orientations need no preparation.
    u : (n,) array_like of float
        A distance field (any method).  ``+inf`` marks vertices the field did
        not reach (other components, unreferenced vertices, beyond a partial
        propagation): only faces whose three vertices are finite are used.
        NaN and ``-inf`` are refused.
    threshold : float, keyword-only
        Minimal strength :math:`s_e` in ``[0, 1)`` (see the module notes).
        Small values also report nearly parallel fronts (near the ends of
        cut-locus branches) and noise of inaccurate fields.

    Returns
    -------
    CutLocus
        Only edges between two reached faces can be reported; ``vertex_score``
        is 0 on unreached vertices.

    Raises
    ------
    ValueError
        Bad mesh, ``u`` of the wrong shape or containing NaN / ``-inf``, or a
        ``threshold`` outside ``[0, 1)``.

    Notes
    -----
    :math:`s_e = \min(\hat g_f\cdot n_f,\ \hat g_g\cdot n_g)` with
    :math:`\hat g = \nabla u/\|\nabla u\|`; for a field with a single
    smooth front through :math:`e`, :math:`\hat g_f \approx \hat g_g` (after
    unfolding) and :math:`n_f = -n_g`, so :math:`s_e \le 0`.

    References
    ----------
    Course notes §14.3; F.-E. Wolter, "Cut locus and medial axis in global
    shape interrogation and representation", MIT Sea Grant report, 1993.

    Examples
    --------
    >>> import numpy as np
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(3)
    >>> u = np.arccos(np.clip(V @ V[0], -1, 1))           # great-circle distance from vertex 0
    >>> cl = cut_locus(V, F, u)
    >>> bool(np.all(cl.segments.mean(axis=1) @ V[0] < -0.9))   # only near the antipode
    True
    """
    V, F = check_mesh(V, F)
    n = V.shape[0]
    u = as_distance_field(u, n)
    threshold = as_positive(threshold, name="threshold", allow_zero=True)
    if threshold >= 1:
        raise ValueError(f"threshold: got {threshold}; expected a number in [0, 1)")
    reached = np.isfinite(u)
    face_ok = reached[F].all(axis=1)
    G = face_gradients(V, F, np.where(reached, u, 0.0))
    G[~face_ok] = 0.0
    gn = np.linalg.norm(G, axis=1, keepdims=True)
    Gh = np.divide(G, gn, out=np.zeros_like(G), where=gn > 0)
    C = V[F].mean(axis=1)
    E, f, g = _face_pairs(F, n)
    ok = face_ok[f] & face_ok[g]
    E, f, g = E[ok], f[ok], g[ok]
    A, B = V[E[:, 0]], V[E[:, 1]]
    t = B - A
    tl = np.linalg.norm(t, axis=1, keepdims=True)
    t = np.divide(t, tl, out=np.zeros_like(t), where=tl > 0)

    def out_normal(face):
        r = A - C[face]                                 # from the face centroid to the edge
        nrm = r - np.einsum("ij,ij->i", r, t)[:, None] * t
        L = np.linalg.norm(nrm, axis=1, keepdims=True)
        return np.divide(nrm, L, out=np.zeros_like(nrm), where=L > 0)

    s = np.minimum(np.einsum("ij,ij->i", Gh[f], out_normal(f)),
                   np.einsum("ij,ij->i", Gh[g], out_normal(g)))
    keep = np.flatnonzero(s > threshold)
    # an edge with more than two faces has several pairs: report it once, with its strongest pair
    keep = keep[np.lexsort((-s[keep], E[keep, 1], E[keep, 0]))]
    first = np.r_[True, np.any(E[keep[1:]] != E[keep[:-1]], axis=1)] if keep.size else np.zeros(0, bool)
    keep = keep[first]
    score = np.zeros(n)
    np.maximum.at(score, E[keep].ravel(), np.repeat(s[keep], 2))
    return CutLocus(E[keep], s[keep], np.stack([C[f[keep]], C[g[keep]]], axis=1).reshape(-1, 2, 3), score)


def _face_pairs(F, n):
    """Every pair of distinct faces sharing an edge: ``(E (k, 2) sorted, f (k,), g (k,))``, sorted by edge.

    Any triangle mesh: an edge with ``c`` faces gives ``c (c - 1) / 2`` pairs
    (one on a manifold edge, none on a boundary edge); two copies of one
    triangle are not a pair.  From the geodesics' one edge incidence
    (:func:`geomlab.geodesics._support.face_pairs`).
    """
    E, _, count, faces, start = edge_incidence(F, n)
    e, f, g = face_pairs(count, faces, start)
    distinct = F[f].sum(axis=1) != F[g].sum(axis=1)      # the third vertices differ (the edge is shared)
    e, f, g = e[distinct], f[distinct], g[distinct]
    o = np.argsort(e, kind="stable")
    return E[e[o]], f[o].astype(np.int64), g[o].astype(np.int64)