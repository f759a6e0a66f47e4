r"""The mesh of a vector-graphics canvas and what every primitive needs (§16).

:class:`CanvasBase` builds, once per mesh, the topology (a non-manifold mesh
is made manifold first), the angles and normals, the strip machinery of
:class:`geomlab.geodesics.strip.StripGeodesics`, the Steiner graph for initial
paths and, on first use, the distance solvers.  The primitive families
(:mod:`.segments`, :mod:`.circles`, :mod:`.polygons`, :mod:`.constructions`,
:mod:`.bezier`) are functions of such a canvas; :class:`~.canvas.SurfaceCanvas`
adds them as methods.
"""
from __future__ import annotations

import numbers

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import dijkstra as _cs_dijkstra

from .._validate import as_choice, as_index, as_nonnegative_int, check_mesh
from ..ddg import face_areas
from ..geodesics.graphs import dijkstra, geodesic_graph
from ..geodesics.polyhedral import MeshTopology
from ..geodesics.strip import StripGeodesics
from ..meshpoint import MeshPoint

__all__ = ["CanvasBase", "DISTANCE_METHODS"]

#: Distance-field methods for circles: heat method, exact MMP windows, Steiner-graph Dijkstra.
DISTANCE_METHODS = ("heat", "exact", "graph")


class CanvasBase:
    r"""One surface mesh with its topology, graph and solvers, built once (§16).

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        See :class:`~geomlab.vector_graphics.SurfaceCanvas` (a non-manifold
        mesh is replaced by :func:`geomlab.mesh.make_manifold` ``(V, F)``).
    steiner_points : int, keyword-only
        Steiner points per edge of the graph used for initial shortest paths.
    distance : {"heat", "exact", "graph"}, keyword-only
        Default method for distance fields.

    Attributes
    ----------
    V, F : the mesh the canvas works on (the input or its manifold version).
    parent : (n2,) ndarray of int64 or None
        Input vertex of every vertex of ``V`` when the mesh was made manifold.
    topology : geomlab.geodesics.polyhedral.MeshTopology
    strips : geomlab.geodesics.strip.StripGeodesics
        Unfolding, funnel and straightening on ``(V, F)``.
    graph : geomlab.geodesics.graphs.GeodesicGraph
        The Steiner graph.
    corner_angles : (m, 3) ndarray of float
    face_areas : (m,) ndarray of float
    face_normals : (m, 3) ndarray of float
        Unit normals.
    total_angle : (n2,) ndarray of float
        :math:`\Theta_v`.
    angle_defect : (n2,) ndarray of float
        :math:`2\pi - \Theta_v` (:math:`\pi - \Theta_v` at the boundary).
    mean_edge_length : float

    Raises
    ------
    ValueError
        Invalid mesh, ``steiner_points`` outside ``[1, 16]``, unknown ``distance``.
    """

    def __init__(self, V, F, *, steiner_points: int = 2, distance: str = "heat"):
        V, F = check_mesh(V, F)
        self._n_input = V.shape[0]
        topology, V, F, self.parent = MeshTopology.of_any_mesh(V, F)   # non-manifold: the split mesh
        self.V, self.F = V, F
        self.n, self.m = V.shape[0], F.shape[0]
        self.topology = topology
        self.strips = StripGeodesics(V, F, topology=topology)
        self.distance_method = as_choice(distance, DISTANCE_METHODS, name="distance")
        self.steiner_points = as_nonnegative_int(steiner_points, name="steiner_points", minimum=1, maximum=16)
        self.corner_angles = self.strips.corner_angles
        self.face_areas = face_areas(V, F)
        self.total_angle = self.strips.total_angle
        self.angle_defect = np.where(topology.boundary, np.pi, 2 * np.pi) - self.total_angle
        e = topology.edges
        self.mean_edge_length = float(np.linalg.norm(V[e[:, 1]] - V[e[:, 0]], axis=1).mean())
        N = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
        self.face_normals = N / np.maximum(np.linalg.norm(N, axis=1, keepdims=True), 1e-300)
        self.graph = geodesic_graph(V, F, "steiner", steiner_points=self.steiner_points)
        G = self.graph.graph.tocsr()
        self._N = G.shape[0]
        # the graph with a virtual source node N whose row has _slots arcs, rewritten per query
        # (unused slots are self-loops of node N, harmless for Dijkstra)
        self._slots = 64
        indptr = np.concatenate([G.indptr, [G.indptr[-1] + self._slots]])
        self._Ga = sp.csr_matrix((np.concatenate([G.data, np.ones(self._slots)]),
                                  np.concatenate([G.indices, np.full(self._slots, self._N)]).astype(G.indices.dtype),
                                  indptr), shape=(self._N + 1, self._N + 1))
        self._slot0 = int(G.indptr[-1])
        self._heat = None
        self._exact = None                               # ExactGeodesics, built on first use
        order = np.argsort(F.ravel(), kind="stable")
        self._vf_ptr = np.searchsorted(F.ravel()[order], np.arange(self.n + 1))
        self._vfaces = order // 3

    # ------------------------------------------------------------------ points
    def as_point(self, p, *, name: str = "p") -> MeshPoint:
        """A vertex index or MeshPoint as a validated MeshPoint (vertices: a corner of a face)."""
        if isinstance(p, MeshPoint):
            as_index(p.face, self.m, name=f"{name}: MeshPoint.face")
            return p
        if isinstance(p, (bool, np.bool_)) or not isinstance(p, (numbers.Integral, np.integer)):
            raise ValueError(f"{name}: expected a vertex index or a MeshPoint, got {p!r}")
        v = as_index(p, self._n_input, name=f"{name}: vertex")
        if len(self.vertex_faces(v)) == 0:
            raise ValueError(f"{name}: vertex {v} is not referenced by any face")
        return self.vertex_point(v)

    def vertex_point(self, v: int) -> MeshPoint:
        """The MeshPoint of vertex ``v`` of the canvas' mesh, in the first face containing it."""
        f = int(self.vertex_faces(v)[0])
        return MeshPoint(f, tuple((self.F[f] == v).astype(float)))

    def position(self, p) -> np.ndarray:
        """3D position of a vertex index or MeshPoint, shape (3,)."""
        p = self.as_point(p)
        return np.asarray(p.bary) @ self.V[self.F[p.face]]

    def support(self, p: MeshPoint) -> np.ndarray:
        """Vertices with non-zero barycentric weight (1: vertex, 2: edge point, 3: face point)."""
        return self.strips.support(p)

    def vertex_of(self, p: MeshPoint) -> int:
        """The mesh vertex at ``p``, or -1 if ``p`` is not a vertex."""
        s = self.support(p)
        return int(s[0]) if len(s) == 1 else -1

    def faces_with(self, verts) -> np.ndarray:
        """Faces containing all of ``verts``."""
        mask = np.ones(self.m, dtype=bool)
        for v in verts:
            mask &= np.any(self.F == v, axis=1)
        return np.flatnonzero(mask)

    def vertex_faces(self, v) -> np.ndarray:
        """Faces containing vertex ``v`` (ascending)."""
        return self._vfaces[self._vf_ptr[v]:self._vf_ptr[v + 1]]

    def fan_walk(self, v, fa, fb) -> list:
        """Faces around ``v`` strictly between ``fa`` and ``fb``: one list per rotation not blocked by the boundary."""
        if fa == fb:
            return [[], []]
        c = int(np.flatnonzero(self.F[fa] == v)[0])
        walks = [self.strips.walk_around(v, fa, fb, int(self.F[fa, (c + 1 + k) % 3])) for k in (0, 1)]
        return [w for w in walks if w is not None]

    # ------------------------------------------------------------------ Steiner-graph paths
    def node_faces(self, node) -> set:
        """Faces containing a node of the Steiner graph (a vertex or a point inside an edge)."""
        n, k = self.n, self.steiner_points
        if node < n:
            return set(self.vertex_faces(node).tolist())
        e = (node - n) // k
        return {int(f) for f in self.topology.edge_faces[e] if f >= 0}

    def _point_nodes(self, p: MeshPoint):
        """Graph nodes of the face(s) containing p and their Euclidean distances to p."""
        sup = self.support(p)
        if len(sup) == 1:
            fs = self.vertex_faces(int(sup[0]))
        elif len(sup) == 2:
            fs = self.faces_with(sup)
        else:
            fs = [p.face]
        nodes = np.unique(self.graph.face_nodes[fs].ravel())
        return nodes, np.linalg.norm(self.graph.positions[nodes] - self.position(p), axis=1)

    def graph_path(self, p: MeshPoint, q: MeshPoint):
        """Nodes of the shortest Steiner-graph path from ``p`` to ``q`` (list), None if ``q`` is not reached."""
        sn, sd = self._point_nodes(p)
        tn, td = self._point_nodes(q)
        N = self._N
        if len(sn) > self._slots:                           # never for one point (at most ~3 + 9k nodes)
            raise RuntimeError("internal: too many source nodes")
        Ga, k0 = self._Ga, self._slot0
        Ga.data[k0:] = 1.0
        Ga.indices[k0:] = N
        Ga.data[k0:k0 + len(sn)] = sd + 1e-300
        Ga.indices[k0:k0 + len(sn)] = sn
        d_lin = float(np.linalg.norm(self.position(p) - self.position(q)))
        for limit in (4.0 * d_lin + 6.0 * self.mean_edge_length, np.inf):
            dist, pred = _cs_dijkstra(Ga, directed=True, indices=N, return_predecessors=True, limit=limit)
            tot = dist[tn] + td
            if np.isfinite(tot).any():
                break
        if not np.isfinite(tot).any():
            return None
        node = int(tn[np.argmin(tot)])
        path = [node]
        for _ in range(N + 1):
            node = int(pred[node])
            if node < 0 or node == N:
                break
            path.append(node)
        return path[::-1]

    # ------------------------------------------------------------------ distance fields
    def distance(self, source, *, method: str | None = None) -> np.ndarray:
        """Geodesic distance (n,) from a vertex index or MeshPoint with ``method`` (default: the canvas').

        One value per input vertex (the minimum over its copies when the mesh was made manifold).
        """
        return self.to_input(self.canvas_distance(source, method=method))

    def to_input(self, d) -> np.ndarray:
        """A field on the canvas' vertices (n2,) as one on the input vertices (n,): min over copies."""
        if self.parent is None:
            return d
        out = np.full(self._n_input, np.inf)
        np.minimum.at(out, self.parent, d)
        return out

    def canvas_distance(self, source, *, method: str | None = None) -> np.ndarray:
        """Distance on the canvas' own vertices (n2,) (the solvers are built on first use)."""
        method = self.distance_method if method is None else as_choice(method, DISTANCE_METHODS, name="method")
        s = self.as_point(source, name="source")
        if method == "heat":
            if self._heat is None:
                from ..geodesics.heat import HeatSolver
                self._heat = HeatSolver(self.V, self.F)
            return self._heat.distance(s)
        if method == "exact":
            if self._exact is None:                      # edge records built once (compiled with numba)
                from ..geodesics.exact import ExactGeodesics
                self._exact = ExactGeodesics(self.V, self.F)
            return self._exact.propagate(s).distance
        return dijkstra(self.V, self.F, s, graph=self.graph)
