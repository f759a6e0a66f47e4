"""API fuzz: every public function, called with valid and with generated bad arguments.

For each public name in the ``__all__`` of the algorithm modules there is a
*recipe* in :data:`RECIPES` (how to call it with small valid arguments) or an
entry in :data:`EXCLUDED` (why it is not fuzzed).  A recipe marks each argument
with its kind (:class:`Verts`, :class:`Faces`, :class:`Idx`, :class:`Field`,
:class:`Pos`, ...); every kind generates bad variants (NaN, inf, coordinates
scaled by 1e300 or 1e-300, boolean / complex / string arrays, wrong shapes,
negative or out-of-range indices, empty arrays, wrong types) and a mesh with an
unreferenced vertex is tried wherever a recipe has a mesh.

The contract, checked for every call (under ``simplefilter("error", RuntimeWarning)``
and a per-call alarm so that nothing hangs):

* the call returns a finite result (``inf`` only where a recipe says so:
  distances to unreached vertices), or
* it raises ``ValueError`` or ``TypeError`` with a non-empty message;
* a variant that is invalid by definition (NaN, inf, bool, wrong shape, index
  out of range, ...) must raise -- returning anything is "invalid input accepted";
* never another exception type, never a RuntimeWarning.

``python tests/test_api_fuzz.py`` prints the tally (calls tried, silent NaN,
invalid inputs accepted, other exception types) and every failure.
"""
from __future__ import annotations

import dataclasses
import importlib
import signal
import warnings

import numpy as np
import pytest
import scipy.sparse as sp

from geomlab import meshgen
from geomlab.meshpoint import MeshPoint

MODULES = ["mesh", "adjacency", "ddg", "laplacian", "curvature", "smoothing", "deformation",
           "parametrization", "normal_estimation", "reconstruction", "marching", "curves",
           "discrete_curves", "splines", "surfaces", "implicit", "parametric", "pointsets",
           "functions", "halfedge", "storage", "geodesics", "vector_graphics", "meshgen", "intrinsic"]
MOD = {m: importlib.import_module(f"geomlab.{m}") for m in MODULES}

CALL_SECONDS = 10          # a single tiny call taking longer than this is a hang


# ----------------------------------------------------------------------------- argument kinds

class Arg:
    """A tagged argument: ``value`` is passed as is; ``bad()`` yields (label, thunk, must_raise)."""

    def __init__(self, value, **opts):
        self.value, self.opts = value, opts

    def bad(self):
        return iter(())

    def with_unreferenced(self):
        return self.value


def _put(a, x):
    a = np.array(a, dtype=float)
    a.flat[a.size // 2] = x
    return a


class Pts(Arg):
    """Float coordinates (any shape; rows are points)."""

    def bad(self):
        a = np.asarray(self.value, dtype=float)
        yield "nan", lambda: _put(a, np.nan), self.opts.get("nan_strict", True)
        yield "inf", lambda: _put(a, np.inf), self.opts.get("inf_strict", True)
        yield "x1e300", lambda: a * 1e300, False
        yield "x1e-300", lambda: a * 1e-300, False
        yield "bool", lambda: a != 0, True
        yield "complex", lambda: a.astype(complex), True
        yield "str", lambda: a.astype(str), True
        if a.ndim >= 2:
            yield "ndim+1", lambda: a[..., None], True
        else:
            yield "len+2", lambda: np.r_[a, 1.0, 2.0], self.opts.get("len_strict", True)
        if self.opts.get("empty", True) and a.ndim >= 2:
            yield "empty", lambda: a[:0], False
        yield "None", lambda: None, self.opts.get("none_strict", True)


class Verts(Pts):
    """Vertex positions of the recipe's mesh (an unreferenced vertex may be appended)."""

    def with_unreferenced(self):
        a = np.asarray(self.value, dtype=float)
        return np.vstack([a, a.mean(axis=0) + 0.123])


class Faces(Arg):
    """An (m, 3) int face array into ``n`` vertices."""

    def bad(self):
        F = np.asarray(self.value)
        n = self.opts.get("n", int(F.max()) + 1)

        def setf(v):
            G = F.copy()
            G.flat[0] = v
            return G
        yield "neg", lambda: setf(-1), True
        yield "oob", lambda: setf(n), self.opts.get("oob_strict", True)
        yield "bool", lambda: F != 0, True
        yield "float", lambda: F.astype(float), True
        yield "ndim-1", lambda: F.ravel(), True
        yield "cols2", lambda: F[:, :2], True
        yield "empty", lambda: F[:0], False
        yield "repeat", lambda: np.vstack([F, [[F[0, 0], F[0, 0], F[0, 1]]]]), False
        yield "None", lambda: None, True


class Idx(Arg):
    """A vertex/face index (int) or index array into ``n`` elements."""

    def bad(self):
        n = self.opts["n"]
        v = self.value
        if np.ndim(v) == 0:
            yield "-1", lambda: -1, self.opts.get("neg_strict", True)
            yield "n", lambda: n, True
            yield "bool", lambda: True, True
            yield "1.5", lambda: 1.5, True
            yield "nan", lambda: float("nan"), True
            yield "str", lambda: "0", True
        else:
            a = np.asarray(v)
            yield "[-1]", lambda: np.r_[a[:-1], -1], self.opts.get("neg_strict", True)
            yield "[n]", lambda: np.r_[a[:-1], n], True
            yield "float", lambda: a.astype(float) + 0.5, True
            yield "2d", lambda: a[:, None][:, [0, 0]], self.opts.get("shape_strict", True)
            yield "empty", lambda: a[:0], False
            yield "str", lambda: a.astype(str), True


class Src(Idx):
    """Geodesic sources: a vertex index / list of them, or MeshPoints (face in [0, n_faces))."""

    def bad(self):
        yield from super().bad()
        m = self.opts["n_faces"]
        yield "mp-face-oob", lambda: MeshPoint(m, (1 / 3, 1 / 3, 1 / 3)), True
        yield "mp-face-neg", lambda: MeshPoint(-1, (1 / 3, 1 / 3, 1 / 3)), True


class Field(Arg):
    """A per-element float field (length ``n``, or (n, k))."""

    def bad(self):
        a = np.asarray(self.value, dtype=float)
        yield "nan", lambda: _put(a, np.nan), True
        yield "inf", lambda: _put(a, np.inf), self.opts.get("inf_strict", True)
        yield "x1e300", lambda: a * 1e300, False
        yield "bool", lambda: a != 0, True
        yield "complex", lambda: a.astype(complex), True
        yield "short", lambda: a[:-1], self.opts.get("len_strict", True)
        yield "None", lambda: None, self.opts.get("none_strict", True)


class VField(Field):
    """A per-vertex field (extended when an unreferenced vertex is appended)."""

    def with_unreferenced(self):
        a = np.asarray(self.value, dtype=float)
        return np.concatenate([a, a[:1]], axis=0)


class Real(Arg):
    """A real scalar."""

    def bad(self):
        yield "nan", lambda: float("nan"), True
        yield "inf", lambda: float("inf"), self.opts.get("inf_strict", True)
        yield "bool", lambda: True, True
        yield "str", lambda: "1", True
        yield "array", lambda: np.array([self.value, self.value]), self.opts.get("array_strict", False)


class Pos(Real):
    """A positive real scalar (step, radius, ...)."""

    def bad(self):
        yield from super().bad()
        yield "-1", lambda: -1.0, True
        yield "0", lambda: 0.0, self.opts.get("zero_strict", False)


class Count(Arg):
    """A non-negative integer (iterations, k, resolution, ...)."""

    def bad(self):
        yield "-1", lambda: -1, True
        yield "1.5", lambda: 1.5, True
        yield "bool", lambda: True, self.opts.get("bool_strict", True)
        yield "str", lambda: "3", True
        yield "0", lambda: 0, False


class Mask(Arg):
    """A boolean mask of length ``len(value)``."""

    def bad(self):
        a = np.asarray(self.value, dtype=bool)
        yield "int", lambda: a.astype(int), True
        yield "float", lambda: a.astype(float), True
        yield "short", lambda: a[:-1], True
        yield "2d", lambda: a[:, None], True


class Choice(Arg):
    """A string option."""

    def bad(self):
        yield "bogus", lambda: "bogus", True
        yield "int", lambda: 3, True


class Obj(Arg):
    """A geomlab object (curve, implicit function, graph ...): wrong types must be refused."""

    def bad(self):
        yield "int", lambda: 3, True
        yield "str", lambda: "x", True
        yield "None", lambda: None, self.opts.get("none_strict", True)


class R:
    """A call recipe: ``fn(*args, **kw)`` with tagged arguments; ``inf_ok``: +inf allowed in the result;
    ``warns``: a regex matching a documented RuntimeWarning of the function (e.g. an iteration bound
    the caller chose was reached), which is then not a failure."""

    def __init__(self, fn, *args, inf_ok=False, warns=None, **kw):
        self.fn, self.args, self.kw, self.inf_ok, self.warns = fn, list(args), dict(kw), inf_ok, warns

    def slots(self):
        return [(i, a) for i, a in enumerate(self.args) if isinstance(a, Arg)] + \
               [(k, a) for k, a in self.kw.items() if isinstance(a, Arg)]

    def build(self, override=None, unreferenced=False):
        def val(key, a):
            if not isinstance(a, Arg):
                return a
            if override is not None and key == override[0]:
                return override[1]()
            return a.with_unreferenced() if unreferenced else a.value
        args = [val(i, a) for i, a in enumerate(self.args)]
        kw = {k: val(k, a) for k, a in self.kw.items()}
        return args, kw

    def variants(self):
        """Yield (label, args-thunk, must_raise)."""
        yield "valid", lambda: self.build(), None
        for key, a in self.slots():
            for label, thunk, must in a.bad():
                yield f"{key}:{label}", (lambda key=key, thunk=thunk: self.build((key, thunk))), must
        if any(isinstance(a, Verts) for _, a in self.slots()):
            yield "unreferenced", lambda: self.build(unreferenced=True), False


# ----------------------------------------------------------------------------- result checks

def _nonfinite(x, inf_ok, depth=0, seen=None):
    """Return a description of the first non-finite number inside ``x`` (None if all finite)."""
    seen = set() if seen is None else seen
    if id(x) in seen or depth > 4:
        return None
    seen.add(id(x))
    if isinstance(x, (bool, np.bool_, str, bytes, type(None))):
        return None
    if isinstance(x, (float, complex, np.floating, np.complexfloating, int, np.integer)):
        x = np.asarray(x)
    if sp.issparse(x):
        x = x.tocoo().data
    if isinstance(x, np.ndarray):
        if x.dtype.kind in "fc":
            bad = ~np.isfinite(x)
            if inf_ok and x.dtype.kind == "f":
                bad &= ~(x == np.inf)
            if bad.any():
                return f"non-finite value {x[bad].ravel()[0]} in array of shape {x.shape}"
        elif x.dtype == object:
            for y in x.ravel()[:1000]:
                r = _nonfinite(y, inf_ok, depth + 1, seen)
                if r:
                    return r
        return None
    if isinstance(x, dict):
        x = list(x.values())
    if isinstance(x, (list, tuple)):
        for y in x[:1000]:
            r = _nonfinite(y, inf_ok, depth + 1, seen)
            if r:
                return r
        return None
    if dataclasses.is_dataclass(x) or type(x).__module__.startswith("geomlab"):
        d = {f.name: getattr(x, f.name) for f in dataclasses.fields(x)} if dataclasses.is_dataclass(x) \
            else getattr(x, "__dict__", {})
        for k, y in d.items():
            if callable(y) and not isinstance(y, np.ndarray) and not sp.issparse(y):
                continue
            r = _nonfinite(y, inf_ok, depth + 1, seen)
            if r:
                return f"{k}: {r}"
    return None


class _Timeout(BaseException):
    pass


def _alarm(signum, frame):
    raise _Timeout()


def run_variant(recipe, thunk, must_raise):
    """Run one call; return (outcome, detail): outcome in
    ok | refused | silent_nan | accepted_invalid | warning | other_exception | timeout | valid_failed."""
    old = signal.signal(signal.SIGALRM, _alarm)
    signal.alarm(CALL_SECONDS)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error", RuntimeWarning)
            if recipe.warns:
                warnings.filterwarnings("ignore", message=recipe.warns, category=RuntimeWarning)
            try:
                args, kw = thunk()
                res = recipe.fn(*args, **kw)
                bad = _nonfinite(res, recipe.inf_ok)
            except (ValueError, TypeError) as exc:
                if isinstance(exc, Warning):
                    raise
                if not str(exc).strip():
                    return "other_exception", f"{type(exc).__name__} with an empty message"
                if must_raise is None:
                    return "valid_failed", f"{type(exc).__name__}: {exc}"
                return "refused", str(exc)
            except RuntimeWarning as w:
                return "warning", f"RuntimeWarning: {w}"
            except _Timeout:
                return "timeout", f"took more than {CALL_SECONDS} s"
            except Exception as exc:      # noqa: BLE001 - the point of the test
                return "other_exception", f"{type(exc).__name__}: {exc}"
    except _Timeout:
        return "timeout", f"took more than {CALL_SECONDS} s"
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)
    if bad:
        return "silent_nan", bad
    if must_raise:
        return "accepted_invalid", "returned without raising"
    return "ok", ""


# ----------------------------------------------------------------------------- small inputs

V_ICO, F_ICO = meshgen.icosphere(1)               # 42 vertices, closed
V_IC0, F_IC0 = meshgen.icosphere(0)               # 12 vertices
V_DSK, F_DSK = meshgen.disk(2, 8)                 # 17 vertices, one boundary loop
V_HEM, F_HEM = meshgen.hemisphere(8, 3)           # 25 vertices
V_TOR, F_TOR = meshgen.torus(n_major=8, n_minor=4)
V_SQ = np.array([[0., 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
F_SQ = np.array([[0, 1, 2], [0, 2, 3]])
RIM = np.flatnonzero(np.linalg.norm(V_DSK, axis=1) > 0.99)
HRIM = np.flatnonzero(V_HEM[:, 2] < 1e-9)
_rng = np.random.default_rng(0)
P2 = _rng.random((20, 2))
P3 = np.c_[_rng.random((30, 2)), 0.02 * _rng.random(30)]
N3 = np.tile([0.0, 0.0, 1.0], (30, 1))
SPH_P = V_ICO.copy()                               # points on the unit sphere, normals = positions
CTRL = np.array([[0., 0], [1, 2], [2, 0], [3, 1]])
KNOTS = np.array([0, 0, 0, .5, 1, 1, 1.])


def ico(fn, *extra, **kw):
    return R(fn, Verts(V_ICO), Faces(F_ICO, n=42), *extra, **kw)


def dsk(fn, *extra, **kw):
    return R(fn, Verts(V_DSK), Faces(F_DSK, n=17), *extra, **kw)


def hem(fn, *extra, **kw):
    return R(fn, Verts(V_HEM), Faces(F_HEM, n=25), *extra, **kw)


def sq(fn, *extra, **kw):
    return R(fn, Verts(V_SQ), Faces(F_SQ, n=4), *extra, **kw)


def faces_only(fn, F=F_DSK, **kw):
    return R(fn, Faces(F, n=int(np.max(F)) + 1, oob_strict=False), **kw)   # n is implied by F


# ----------------------------------------------------------------------------- recipes

def _recipes():
    m, adj, ddg, lap, cur = MOD["mesh"], MOD["adjacency"], MOD["ddg"], MOD["laplacian"], MOD["curvature"]
    sm, de, pa, ne, rc = MOD["smoothing"], MOD["deformation"], MOD["parametrization"], \
        MOD["normal_estimation"], MOD["reconstruction"]
    mc, cv, dc, spl, su = MOD["marching"], MOD["curves"], MOD["discrete_curves"], MOD["splines"], MOD["surfaces"]
    im, pm, ps, fu, he = MOD["implicit"], MOD["parametric"], MOD["pointsets"], MOD["functions"], MOD["halfedge"]
    st, geo, vg, mg = MOD["storage"], MOD["geodesics"], MOD["vector_graphics"], MOD["meshgen"]
    it = MOD["intrinsic"]
    r = {}
    # ---- mesh (combinatorics of F)
    for name in m.__all__:
        r[f"mesh.{name}"] = faces_only(getattr(m, name))
    r["mesh.make_manifold"] = ico(m.make_manifold)
    r["mesh.split_components"] = ico(m.split_components)
    r["mesh.boundary_vertices"] = R(m.boundary_vertices, Faces(F_DSK, n=17), n_vertices=Count(17))
    # ---- adjacency
    r["adjacency.Adjacency"] = R(adj.Adjacency, Faces(F_DSK, n=17), n_vertices=Count(17))
    counts = {"v": 17, "e": len(m.edges(F_DSK)), "f": len(F_DSK)}
    for rel in adj.RELATIONS:
        r[f"adjacency.Adjacency.{rel}"] = R(lambda F, i, rel=rel: getattr(adj.Adjacency(F), rel)(i),
                                            Faces(F_DSK, n=17, oob_strict=False), Idx(3, n=counts[rel[0]]))
    r["adjacency.Adjacency.query"] = R(lambda F, rel, i: adj.Adjacency(F).query(rel, i),
                                       Faces(F_DSK, n=17, oob_strict=False), Choice("vv"), Idx(3, n=17))
    r["adjacency.Adjacency.matrix"] = R(lambda F, rel: adj.Adjacency(F).matrix(rel),
                                        Faces(F_DSK, n=17, oob_strict=False), Choice("vf"))
    r["adjacency.Adjacency.edge_index"] = R(lambda F, a, b: adj.Adjacency(F).edge_index(a, b),
                                            Faces(F_DSK, n=17, oob_strict=False), Idx(int(F_DSK[0, 0]), n=17), Idx(int(F_DSK[0, 1]), n=17))
    # ---- ddg
    for name in ["face_areas", "face_normals", "corner_angles", "cotangents", "vertex_areas", "surface_area",
                 "vertex_normals", "volume", "boundary_vertices", "angle_defect", "gaussian_curvature",
                 "mean_curvature", "principal_curvatures"]:
        r[f"ddg.{name}"] = ico(getattr(ddg, name))
    r["ddg.vertex_areas"] = ico(ddg.vertex_areas, kind=Choice("mixed"))
    r["ddg.vertex_normals"] = ico(ddg.vertex_normals, weighting=Choice("angle"))
    r["ddg.gaussian_curvature"] = ico(ddg.gaussian_curvature, area=Choice("mixed"))
    r["ddg.principal_curvatures"] = ico(ddg.principal_curvatures, method=Choice("quadric"))
    r["ddg.dual_cell_segments"] = ico(ddg.dual_cell_segments, kind=Choice("barycentric"))
    # ---- laplacian
    for name in ["cotan_laplacian", "mass_matrix", "laplacian_and_mass", "laplace_beltrami", "gradient",
                 "divergence", "mean_curvature_normal"]:
        r[f"laplacian.{name}"] = ico(getattr(lap, name))
    r["laplacian.mass_matrix"] = ico(lap.mass_matrix, kind=Choice("mixed"))
    r["laplacian.uniform_laplacian"] = R(lap.uniform_laplacian, Faces(F_ICO, n=42), n_vertices=Count(42))
    # ---- curvature
    r["curvature.neighborhoods"] = ico(cur.neighborhoods, rings=Count(2))
    r["curvature.neighborhoods.radius"] = ico(cur.neighborhoods, rings=None, radius=Pos(0.5))
    r["curvature.local_frames"] = R(cur.local_frames, Pts(V_ICO))
    r["curvature.quadric_fit"] = ico(cur.quadric_fit, rings=Count(2))
    r["curvature.quadric_fit.normals"] = ico(cur.quadric_fit, normals=Pts(V_ICO, empty=False, none_strict=False))
    r["curvature.normal_curvature_fit"] = ico(cur.normal_curvature_fit)
    # ---- smoothing
    r["smoothing.explicit"] = ico(sm.explicit, step=Pos(0.1), iterations=Count(2), laplacian=Choice("cotan"))
    r["smoothing.explicit_step_limit"] = ico(sm.explicit_step_limit, laplacian=Choice("cotan"))
    r["smoothing.implicit"] = ico(sm.implicit, dt=Pos(0.01), iterations=Count(2), solver=Choice("auto"))
    r["smoothing.implicit.disk"] = dsk(sm.implicit, dt=Pos(0.01), boundary=Choice("fixed"))
    r["smoothing.ImplicitSmoother"] = ico(sm.ImplicitSmoother, dt=Pos(0.01))
    r["smoothing.ImplicitSmoother.run"] = R(lambda V, F, X, it: sm.ImplicitSmoother(V, F, dt=0.01).run(X, iterations=it),
                                            Verts(V_ICO), Faces(F_ICO, n=42), Pts(V_ICO, empty=False, none_strict=False),
                                            Count(2))
    r["smoothing.taubin"] = ico(sm.taubin, lam=Pos(0.5), mu=Real(-0.53), iterations=Count(3))
    r["smoothing.spectral"] = ico(sm.spectral, k=Count(5))
    r["smoothing.SpectralBasis"] = ico(sm.SpectralBasis, Count(6))
    r["smoothing.SpectralBasis.filter"] = R(lambda V, F, g: sm.SpectralBasis(V, F, 6).filter(g),
                                            Verts(V_ICO), Faces(F_ICO, n=42), Field(np.linspace(1, 0, 6)))
    r["smoothing.optimize"] = ico(sm.optimize, weight=Pos(1.0), order=Count(2))
    r["smoothing.optimize.disk"] = dsk(sm.optimize, weight=Pos(1.0), boundary=Choice("fixed"))
    r["smoothing.OptimizationSmoother"] = ico(sm.OptimizationSmoother, order=Count(2))
    r["smoothing.OptimizationSmoother.solve"] = R(lambda V, F, w: sm.OptimizationSmoother(V, F).solve(w),
                                                  Verts(V_ICO), Faces(F_ICO, n=42), Pos(1.0))
    r["smoothing.fair"] = dsk(sm.fair, Idx(RIM, n=17), order=Count(2))
    # ---- deformation
    r["deformation.rotation_matrix"] = R(de.rotation_matrix, Pts(np.array([0., 0, 1])), Real(0.5))
    r["deformation.transform"] = R(de.transform, Pts(V_DSK), rotation=Pts(np.eye(3), empty=False, none_strict=False),
                                   translation=Pts(np.ones(3), none_strict=False))
    r["deformation.complement"] = R(de.complement, Idx(np.array([1, 3]), n=5), Count(5))
    r["deformation.differential_coordinates"] = dsk(de.differential_coordinates, laplacian=Choice("cotan"))
    top = np.array([0])
    r["deformation.LaplacianEditor"] = dsk(de.LaplacianEditor, Idx(top, n=17), Idx(RIM, n=17), order=Count(2))
    r["deformation.LaplacianEditor.deform"] = R(
        lambda V, F, h, X: de.LaplacianEditor(V, F, [0], RIM).deform(X),
        Verts(V_DSK), Faces(F_DSK, n=17), None, Pts(V_DSK[[0]] + [0, 0, 0.3], empty=False))
    r["deformation.laplacian_deform"] = dsk(de.laplacian_deform, Idx(top, n=17), Pts(V_DSK[top] + [0, 0, .3]),
                                            fixed=Idx(RIM, n=17))
    r["deformation.laplacian_deform.nofixed"] = ico(de.laplacian_deform, Idx(np.array([0, 1]), n=42),
                                                    Pts(V_ICO[[0, 1]] + 1.0))
    r["deformation.MultiresEditor"] = hem(de.MultiresEditor, Idx(np.array([24]), n=25), Idx(HRIM, n=25))
    r["deformation.multires_deform"] = ico(de.multires_deform, Idx(np.array([0, 5, 9]), n=42),
                                           Pts(V_ICO[[0, 5, 9]] + 0.1))
    r["deformation.multires_deform.flatdisk"] = dsk(de.multires_deform, Idx(top, n=17), Pts(V_DSK[top] + [0, 0, .3]))
    r["deformation.ARAPDeformer"] = hem(de.ARAPDeformer, Idx(np.array([24]), n=25), Idx(HRIM, n=25),
                                        weights=Choice("cotan"))
    r["deformation.ARAPDeformer.deform"] = R(
        lambda V, F, X, it: de.ARAPDeformer(V, F, [24], HRIM).deform(X, iterations=it),
        Verts(V_HEM), Faces(F_HEM, n=25), Pts(V_HEM[[24]] + [0, 0, 0.2], empty=False), Count(3))
    r["deformation.arap_deform"] = hem(de.arap_deform, Idx(np.array([24]), n=25), Pts(V_HEM[[24]] + [0, 0, .2]),
                                       fixed=Idx(HRIM, n=25), iterations=Count(3))
    r["deformation.arap_energy"] = hem(de.arap_energy, Pts(V_HEM * 1.1, empty=False))
    r["deformation.FreeFormDeformation"] = R(de.FreeFormDeformation, Pts(np.zeros(3)), Pts(np.ones(3)))
    ffd = de.FreeFormDeformation([0, 0, 0], [1, 1, 1], degree=(2, 2, 2))
    r["deformation.FreeFormDeformation.deform"] = R(ffd.deform, Pts(P3), Pts(ffd.control_points, empty=False))
    r["deformation.rbf_deform"] = R(de.rbf_deform, Pts(P3), Pts(P3[:5]), Pts(np.tile([0, 0, .5], (5, 1))),
                                    kernel=Choice("triharmonic"))
    # ---- parametrization
    r["parametrization.boundary_loop"] = faces_only(pa.boundary_loop)
    r["parametrization.map_boundary"] = R(pa.map_boundary, Verts(V_DSK), Idx(pa.boundary_loop(F_DSK), n=17),
                                          shape=Choice("circle"), spacing=Choice("chord"))
    r["parametrization.parametrization_weights"] = dsk(pa.parametrization_weights, kind=Choice("mean_value"))
    r["parametrization.tutte"] = hem(pa.tutte, weights=Choice("uniform"))
    r["parametrization.harmonic"] = hem(pa.harmonic)
    r["parametrization.conformal_energy_matrix"] = dsk(pa.conformal_energy_matrix)
    r["parametrization.conformal_energy_hermitian"] = dsk(pa.conformal_energy_hermitian)
    r["parametrization.conformal_energy"] = dsk(pa.conformal_energy, VField(V_DSK[:, :2]))
    r["parametrization.lscm"] = hem(pa.lscm)
    r["parametrization.spectral_conformal"] = hem(pa.spectral_conformal)
    for name in ["jacobians", "singular_values", "distortion"]:
        r[f"parametrization.{name}"] = dsk(getattr(pa, name), VField(V_DSK[:, :2] * [2, 1]))
    r["parametrization.uv_signed_areas"] = R(pa.uv_signed_areas, Faces(F_DSK, n=17), Pts(V_DSK[:, :2], empty=False))
    r["parametrization.flipped"] = R(pa.flipped, Faces(F_DSK, n=17), Pts(V_DSK[:, :2], empty=False))
    r["parametrization.is_bijective"] = R(pa.is_bijective, Faces(F_DSK, n=17), Pts(V_DSK[:, :2], empty=False))
    r["parametrization.cut_graph"] = R(pa.cut_graph, Verts(V_TOR), Faces(F_TOR, n=32))
    r["parametrization.cut_mesh"] = ico(pa.cut_mesh, Idx(F_ICO[:1, :2], n=42, shape_strict=False))
    r["parametrization.cut_to_disk"] = R(pa.cut_to_disk, Verts(V_TOR), Faces(F_TOR, n=32))
    Vc, Fc, parent = pa.cut_to_disk(V_TOR, F_TOR)
    r["parametrization.seam_edges"] = R(pa.seam_edges, Faces(Fc, n=len(Vc)), Idx(parent, n=32), n_vertices=Count(32))
    r["parametrization.obtuse_disk"] = R(pa.obtuse_disk, Count(20), stretch=Pos(30.0), seed=Count(2))
    # ---- normal estimation
    r["normal_estimation.fit_plane"] = R(ne.fit_plane, Pts(P3))
    r["normal_estimation.scatter_matrices"] = R(ne.scatter_matrices, Pts(P3), k=Count(6))
    r["normal_estimation.pca_normals"] = R(ne.pca_normals, Pts(P3), k=Count(6))
    r["normal_estimation.pca_normals.radius"] = R(ne.pca_normals, Pts(P3), k=None, radius=Pos(0.5))
    r["normal_estimation.orient_normals"] = R(ne.orient_normals, Pts(SPH_P), Pts(SPH_P * [1, -1, 1], empty=False),
                                              k=Count(6))
    r["normal_estimation.orient_towards"] = R(ne.orient_towards, Pts(P3), Pts(N3, empty=False), Pts(np.array([0, 0, 5.])))
    # ---- reconstruction
    r["reconstruction.range_image_mesh"] = R(rc.range_image_mesh, Pts(np.zeros((3, 4)) + _rng.random((3, 4)),
                                                 nan_strict=False, inf_strict=False),      # NaN: no measurement
                                             spacing=Pos(1.0))
    r["reconstruction.offset_constraints"] = R(rc.offset_constraints, Pts(SPH_P), Pts(SPH_P, empty=False), Pos(0.1))
    r["reconstruction.TangentPlaneSDF"] = R(lambda P, N, X: rc.TangentPlaneSDF(P, N)(X),
                                            Pts(SPH_P), Pts(SPH_P, empty=False), Pts(P3))
    r["reconstruction.RBFImplicit"] = R(lambda P, N, X: rc.RBFImplicit(P, N)(X), Pts(SPH_P), Pts(SPH_P, empty=False),
                                        Pts(P3))
    r["reconstruction.MLSImplicit"] = R(lambda P, N, X: rc.MLSImplicit(P, N)(X), Pts(SPH_P), Pts(SPH_P, empty=False),
                                        Pts(P3))
    r["reconstruction.wendland"] = R(rc.wendland, Pts(np.linspace(0, 2, 5), len_strict=False), Pos(1.0))
    r["reconstruction.reconstruct"] = R(rc.reconstruct, Pts(SPH_P), Pts(SPH_P, empty=False), method=Choice("mls"),
                                        resolution=Count(8))
    # ---- marching
    x = np.linspace(-1, 1, 9)
    g2 = np.hypot(*np.meshgrid(x, x, indexing="ij")) - 0.6
    g3 = np.sqrt(sum(c ** 2 for c in np.meshgrid(x, x, x, indexing="ij"))) - 0.6
    r["marching.marching_squares"] = R(mc.marching_squares, Pts(g2, empty=False), level=Real(0.0), spacing=Pos(0.25))
    r["marching.marching_cubes"] = R(mc.marching_cubes, Pts(g3, empty=False), level=Real(0.0), spacing=Pos(0.25))
    r["marching.sample_grid"] = R(mc.sample_grid, Obj(lambda X: (X ** 2).sum(-1) - 0.5), Pts(-np.ones(3)),
                                  Pts(np.ones(3)), (5, 5, 5))
    # ---- curves
    c1 = cv.circle(1.0)
    for name in ["circle", "ellipse", "helix", "parabola", "lemniscate", "cardioid", "limacon"]:
        r[f"curves.{name}"] = R(lambda a, f=getattr(cv, name): f(a).sample(9), Pos(1.0))
    r["curves.parabola"] = R(lambda a: cv.parabola(a).sample(9), Real(1.0))
    r["curves.secant_direction"] = R(cv.secant_direction, Obj(c1), Real(0.5), Real(0.1))
    r["curves.line"] = R(lambda p: cv.line(p).sample(9), Count(1))
    r["curves.Curve"] = R(lambda f, d: cv.Curve(f, d).sample(9),
                          Obj(lambda t: np.stack([np.cos(t), np.sin(t)], -1)), Pts(np.array([0.0, 1.0]), len_strict=True))
    for name in ["speed", "unit_tangent", "unit_normal", "curvature", "curvature_normal", "osculating_circle"]:
        r[f"curves.{name}"] = R(getattr(cv, name), Obj(c1), Pts(np.linspace(0, 6, 5), len_strict=False))
    r["curves.arc_length"] = R(cv.arc_length, Obj(c1), Real(0.0), Real(1.0))
    r["curves.arc_length_parameters"] = R(cv.arc_length_parameters, Obj(c1), Pts(np.array([0.5, 1.0]), len_strict=False))
    r["curves.reparametrize_by_arc_length"] = R(lambda c: cv.reparametrize_by_arc_length(c).sample(9), Obj(c1))
    r["curves.circle_through_points"] = R(cv.circle_through_points, Pts(np.array([1., 0])), Pts(np.array([0., 1])),
                                          Pts(np.array([-1., 0])), inf_ok=True)      # inf: collinear points
    # ---- discrete curves
    poly = np.c_[np.cos(np.linspace(0, 6, 12)), np.sin(np.linspace(0, 6, 12))]
    for name in ["edge_vectors", "edge_lengths", "polyline_length", "edge_tangents", "edge_normals", "vertex_normals",
                 "turning_angles", "total_signed_curvature", "turning_number", "vertex_curvature", "gauss_map"]:
        r[f"discrete_curves.{name}"] = R(getattr(dc, name), Pts(poly))
    r["discrete_curves.inscribed_polygon"] = R(dc.inscribed_polygon, Obj(c1), Count(8))
    r["discrete_curves.curve_laplacian"] = R(dc.curve_laplacian, Count(8))
    r["discrete_curves.laplacian_flow"] = R(dc.laplacian_flow, Pts(poly), step=Pos(0.5), iterations=Count(3))
    r["discrete_curves.curvature_normals"] = R(dc.curvature_normals, Pts(poly))
    r["discrete_curves.curve_shortening_flow"] = R(dc.curve_shortening_flow, Pts(poly), step=Pos(0.01),
                                                   iterations=Count(3))
    # ---- splines
    t = np.linspace(0, 1, 5)
    r["splines.bernstein"] = R(spl.bernstein, Count(3), Count(1), Pts(t, len_strict=False))
    r["splines.bernstein_derivative"] = R(spl.bernstein_derivative, Count(3), Count(1), Pts(t, len_strict=False))
    r["splines.bernstein_matrix"] = R(spl.bernstein_matrix, Count(3), Pts(t, len_strict=False))
    for name in ["bezier", "de_casteljau", "split_bezier"]:
        r[f"splines.{name}"] = R(getattr(spl, name), Pts(CTRL), Real(0.3))
    r["splines.bezier.array"] = R(spl.bezier, Pts(CTRL), Pts(t, len_strict=False))
    r["splines.bezier_derivative"] = R(spl.bezier_derivative, Pts(CTRL), order=Count(1))
    r["splines.subdivide_bezier"] = R(spl.subdivide_bezier, Pts(CTRL), levels=Count(2))
    r["splines.elevate_degree"] = R(spl.elevate_degree, Pts(CTRL), times=Count(1))
    seg_a = np.array([[0., 0], [1, 1], [2, 1], [3, 0]])
    seg_b = np.array([[3., 0], [3, -1], [5, -1], [6, 0]])
    r["splines.bezier_spline_enforce"] = R(lambda a, b, c: spl.bezier_spline_enforce([a, b], c),
                                           Pts(seg_a), Pts(seg_b), Choice("C1"))
    r["splines.bezier_spline_continuity"] = R(lambda a, b: spl.bezier_spline_continuity([a, b]), Pts(seg_a), Pts(seg_b))
    r["splines.rational_bezier"] = R(spl.rational_bezier, Pts(CTRL[:3]), Field(np.array([1, 2 ** -.5, 1])),
                                     Pts(t, len_strict=False))
    r["splines.bspline_basis"] = R(spl.bspline_basis, Pts(KNOTS, len_strict=False), Count(2), Pts(t, len_strict=False))
    r["splines.bspline"] = R(spl.bspline, Pts(CTRL), Pts(KNOTS), Count(2), Pts(t, len_strict=False))
    r["splines.de_boor"] = R(spl.de_boor, Pts(CTRL), Pts(KNOTS), Count(2), Real(0.3))
    r["splines.bspline_derivative"] = R(spl.bspline_derivative, Pts(CTRL), Pts(KNOTS), Count(2))
    for name in ["uniform_knots", "open_uniform_knots", "periodic_knots"]:
        r[f"splines.{name}"] = R(getattr(spl, name), Count(5), Count(2))
    r["splines.periodic_control_points"] = R(spl.periodic_control_points, Pts(CTRL), Count(2))
    r["splines.insert_knot"] = R(spl.insert_knot, Pts(CTRL), Pts(KNOTS), Count(2), Real(0.3))
    r["splines.insert_knots"] = R(spl.insert_knots, Pts(CTRL), Pts(KNOTS), Count(2), Pts(np.array([.3, .6]), len_strict=False))
    Pn, wn, Un, pn = spl.nurbs_circle()
    r["splines.nurbs"] = R(spl.nurbs, Pts(Pn), Field(wn), Pts(Un), Count(pn), Pts(t, len_strict=False))
    r["splines.nurbs_circle"] = R(spl.nurbs_circle, center=Pts(np.zeros(2)), radius=Pos(1.0))
    Ps = np.zeros((3, 3, 3))
    Ps[..., 0], Ps[..., 1] = np.meshgrid([0, 1, 2.], [0, 1, 2.], indexing="ij")
    Ps[1, 1, 2] = 1.0
    r["splines.bezier_surface"] = R(spl.bezier_surface, Pts(Ps, empty=False), Pts(t, len_strict=False),
                                    Pts(t, len_strict=False))
    k3 = np.array([0, 0, 0, 1, 1, 1.])
    r["splines.bspline_surface"] = R(spl.bspline_surface, Pts(Ps, empty=False), Pts(k3), Pts(k3), Count(2), Count(2),
                                     Pts(t, len_strict=False), Pts(t, len_strict=False))
    # ---- surfaces
    sph = su.sphere(1.0)
    r["surfaces.ParametricSurface"] = R(
        lambda f, u, v: su.ParametricSurface(f).gaussian_curvature(u, v),
        Obj(lambda u, v: np.stack([u, v, u * v], -1)), Pts(np.array([0.2, 0.5]), len_strict=False),
        Pts(np.array([0.3, 0.5]), len_strict=False))
    for meth in ["point", "derivatives", "jacobian", "normal", "gauss_map", "tangent_plane", "first_fundamental_form",
                 "area_element", "second_fundamental_form", "shape_operator", "principal_curvatures",
                 "mean_curvature", "gaussian_curvature"]:
        r[f"surfaces.ParametricSurface.{meth}"] = R(getattr(sph, meth), Pts(np.array([0.5, 1.0]), len_strict=False),
                                                    Pts(np.array([0.3, 0.6]), len_strict=False))
    r["surfaces.ParametricSurface.normal_curvature"] = R(sph.normal_curvature, Real(0.5), Real(0.3),
                                                         Pts(np.array([1.0, 0.0])))
    r["surfaces.ParametricSurface.area"] = R(lambda n: sph.area(n=n), Count(16))
    r["surfaces.principal_from_forms"] = R(su.principal_from_forms, Pos(1.0), Real(0.0), Pos(1.0), Real(2.0), Real(0.0),
                                           Real(-1.0))
    r["surfaces.tessellate"] = R(su.tessellate, Obj(sph), Count(8), Count(4))
    r["surfaces.names"] = R(su.names)
    r["surfaces.named"] = R(lambda n: su.named(n).point(0.3, 0.4), Choice("catenoid"))
    for name in ["sphere", "torus", "ellipsoid", "cylinder", "plane", "saddle", "monkey_saddle", "catenoid", "helicoid"]:
        r[f"surfaces.{name}"] = R(lambda a, f=getattr(su, name): f(a).gaussian_curvature(0.3, 0.4), Pos(1.5))
    r["surfaces.saddle"] = R(lambda a: su.saddle(a).gaussian_curvature(0.3, 0.4), Real(-1.5))
    # ---- implicit
    X3 = _rng.random((6, 3)) - 0.5
    X2 = _rng.random((6, 2)) - 0.5
    circ = im.Circle(1.0)
    r["implicit.Implicit"] = R(lambda X: im.Sphere(1.0).normal(X), Pts(X3))
    r["implicit.ImplicitFunction"] = R(lambda f, X: im.ImplicitFunction(f, dim=2).gradient(X),
                                       Obj(lambda X: X[:, 0] ** 2 + X[:, 1] ** 2 - 1), Pts(X2))
    r["implicit.Sphere"] = R(lambda rad, X: im.Sphere(rad)(X), Pos(1.0), Pts(X3))
    r["implicit.Sphere.project"] = R(lambda X: im.Sphere(1.0).project(X), Pts(X3 + 0.1))
    r["implicit.Circle"] = R(lambda rad, X: im.Circle(rad)(X), Pos(1.0), Pts(X2))
    r["implicit.Torus"] = R(lambda a, b, X: im.Torus(a, b)(X), Pos(1.0), Pos(0.3), Pts(X3))
    r["implicit.Plane"] = R(lambda n, X: im.Plane(n)(X), Pts(np.array([0, 0, 2.])), Pts(X3))
    r["implicit.Box"] = R(lambda h, X: im.Box(h)(X), Pts(np.array([1., 1, 1])), Pts(X3))
    for name in ["Union", "Intersection", "Difference", "SmoothBlend", "union", "intersection", "difference",
                 "smooth_union", "smooth_intersection", "smooth_difference"]:
        r[f"implicit.{name}"] = R(lambda a, b, X, f=getattr(im, name): f(a, b)(X), Obj(circ),
                                  Obj(im.Circle(1.0, center=(1.5, 0.0))), Pts(X2))
    r["implicit.smooth_min"] = R(im.smooth_min, Pts(np.zeros(3)), Pts(np.ones(3)), k=Pos(1.0))
    r["implicit.classify"] = R(im.classify, Obj(circ), Pts(X2), tol=Pos(0.0))
    r["implicit.numeric_gradient"] = R(im.numeric_gradient, Obj(lambda X: (X ** 2).sum(1)), Pts(X3), h=Pos(1e-6))
    # ---- parametric
    tt = np.linspace(0, 1, 5)
    r["parametric.ParametricCurve"] = R(lambda f, t: pm.ParametricCurve(f, domain=(-1, 1), dim=2).tangent(t),
                                        Obj(lambda t: np.stack([t, t ** 2], -1)), Pts(tt, len_strict=False))
    for name in ["Circle", "Ellipse", "Helix"]:
        r[f"parametric.{name}"] = R(lambda a, t, f=getattr(pm, name): f(a).unit_tangent(t), Pos(1.0),
                                    Pts(tt, len_strict=False))
    r["parametric.ParametricSurface"] = R(
        lambda f, u, v: pm.ParametricSurface(f).normal(u, v), Obj(lambda u, v: np.stack([u, v, u * v], -1)),
        Pts(tt, len_strict=False), Pts(tt, len_strict=False))
    for name in ["Sphere", "Cylinder"]:
        r[f"parametric.{name}"] = R(lambda a, u, v, f=getattr(pm, name): f(a).normal(u, v), Pos(1.0),
                                    Pts(tt + 0.2, len_strict=False), Pts(tt + 0.3, len_strict=False))
    r["parametric.Torus"] = R(lambda a, b, u, v: pm.Torus(a, b).normal(u, v), Pos(1.0), Pos(0.4),
                              Pts(tt, len_strict=False), Pts(tt, len_strict=False))
    r["parametric.Plane"] = R(lambda o, a, b: pm.Plane(o, a, b).normal(0.2, 0.3), Pts(np.zeros(3)),
                              Pts(np.array([1., 0, 0])), Pts(np.array([0., 1, 0])))
    r["parametric.sample_curve"] = R(pm.sample_curve, Obj(pm.Circle()), Count(5))
    r["parametric.sample_surface"] = R(pm.sample_surface, Obj(pm.Sphere()), Count(9), Count(5))
    # ---- pointsets
    r["pointsets.NeighborSearch"] = R(lambda P, Q, k: ps.NeighborSearch(P).knn(Q, k=k), Pts(P2), Pts(P2[:3]), Count(2))
    r["pointsets.NeighborSearch.ball"] = R(lambda P, Q, rr: ps.NeighborSearch(P).ball(Q, rr), Pts(P2), Pts(P2[:3]),
                                           Pos(0.3))
    r["pointsets.knn"] = R(ps.knn, Pts(P2), Pts(P2[:3]), Count(2))
    r["pointsets.ball"] = R(ps.ball, Pts(P2), Pts(P2[:3]), Pos(0.3))
    r["pointsets.distance_to_implicit"] = R(ps.distance_to_implicit, Obj(im.Sphere(1.0)), Pts(X3 + 2),
                                            method=Choice("first_order"), max_iter=Count(20))
    r["pointsets.project_to_implicit"] = R(ps.project_to_implicit, Obj(im.Sphere(1.0)), Pts(X3 + 2), max_iter=Count(20))
    r["pointsets.closest_point_triangles"] = R(ps.closest_point_triangles, Pts(X3), Pts(np.zeros((6, 3))),
                                               Pts(np.tile([1., 0, 0], (6, 1))), Pts(np.tile([0., 1, 0], (6, 1))))
    r["pointsets.distance_to_mesh"] = ico(ps.distance_to_mesh, Pts(X3 * 3))
    r["pointsets.MeshDistance"] = R(lambda V, F, X: ps.MeshDistance(V, F).query(X), Verts(V_ICO), Faces(F_ICO, n=42),
                                    Pts(X3 * 3))
    # ---- functions
    A, B, C = np.zeros((6, 3)), np.tile([1., 0, 0], (6, 1)), np.tile([0., 1, 0], (6, 1))
    r["functions.barycentric_coordinates"] = R(fu.barycentric_coordinates, Pts(X3), Pts(A), Pts(B), Pts(C))
    mp = [MeshPoint(0, (0.5, 0.25, 0.25)), MeshPoint(3, (0.2, 0.3, 0.5))]
    r["functions.interpolate"] = ico(fu.interpolate, VField(V_ICO[:, 0]), mp)
    r["functions.hat_function"] = ico(fu.hat_function, Idx(int(F_ICO[0, 0]), n=42), mp)
    r["functions.hat_gradients"] = ico(fu.hat_gradients)
    r["functions.face_gradient"] = ico(fu.face_gradient, VField(V_ICO[:, 0]))
    r["functions.vertex_divergence"] = ico(fu.vertex_divergence, Field(np.ones((80, 3))))
    r["functions.dirichlet_energy"] = ico(fu.dirichlet_energy, VField(V_ICO[:, 0]))
    r["functions.solve_poisson"] = dsk(fu.solve_poisson, VField(np.zeros(17)), Idx(RIM, n=17),
                                       Field(V_DSK[RIM, 0]), laplacian=Choice("cotan"))
    r["functions.harmonic"] = dsk(fu.harmonic, Idx(RIM, n=17), Field(V_DSK[RIM, 0]))
    # ---- halfedge
    r["halfedge.HalfEdgeMesh"] = R(lambda F, V: he.HalfEdgeMesh.from_faces(F, V).check(), Faces(F_DSK, n=17),
                                   Verts(V_DSK))
    for meth in ["one_ring", "outgoing", "vertex_faces", "is_boundary_vertex"]:
        r[f"halfedge.HalfEdgeMesh.{meth}"] = R(lambda i, meth=meth: getattr(he.HalfEdgeMesh.from_faces(F_DSK, V_DSK), meth)(i),
                                               Idx(3, n=17))
    for meth in ["face_vertices", "face_neighbors", "triangle_split"]:
        r[f"halfedge.HalfEdgeMesh.{meth}"] = R(lambda i, meth=meth: getattr(he.HalfEdgeMesh.from_faces(F_DSK, V_DSK), meth)(i),
                                               Idx(3, n=24))
    for meth in ["edge_split", "edge_collapse", "edge_swap", "is_boundary_edge"]:
        r[f"halfedge.HalfEdgeMesh.{meth}"] = R(lambda i, meth=meth: getattr(he.HalfEdgeMesh.from_faces(F_DSK, V_DSK), meth)(i),
                                               Idx(5, n=40))
    r["halfedge.HalfEdgeMesh.halfedge"] = R(lambda a, b: he.HalfEdgeMesh.from_faces(F_DSK, V_DSK).halfedge(a, b),
                                            Idx(int(F_DSK[0, 0]), n=17), Idx(int(F_DSK[0, 1]), n=17))
    # ---- storage
    r["storage.triangle_list"] = ico(st.triangle_list)
    r["storage.indexed_face_set"] = ico(st.indexed_face_set)
    r["storage.from_triangle_list"] = R(st.from_triangle_list, Pts(V_ICO[F_ICO], empty=False))
    r["storage.bytes_per_vertex"] = ico(st.bytes_per_vertex)
    r["storage.predicted_bytes_per_vertex"] = R(st.predicted_bytes_per_vertex, Choice("triangle_list"),
                                                faces_per_vertex=Pos(2.0))
    r["storage.storage_table"] = ico(st.storage_table)
    # ---- geodesics
    src = Src(0, n=42, n_faces=80)
    for name in ["total_angle", "angle_defect", "vertex_classes"]:
        r[f"geodesics.{name}"] = ico(getattr(geo, name))
    r["geodesics.boundary_vertices"] = R(geo.boundary_vertices, Faces(F_DSK, n=17), n_vertices=Count(17))
    r["geodesics.MeshTopology"] = R(lambda F, n, v: geo.MeshTopology(F, n).fan(v), Faces(F_ICO, n=42), Count(42),
                                    Idx(3, n=42))
    r["geodesics.unfold_one_ring"] = ico(geo.unfold_one_ring, Idx(0, n=42))
    r["geodesics.trace"] = ico(geo.trace, Src(MeshPoint(0, (0.5, 0.4, 0.1)), n=42, n_faces=80),
                               Pts(np.array([0., 1, 0]), len_strict=False), Pos(0.5), max_steps=Count(1000))
    r["geodesics.exponential_map"] = ico(geo.exponential_map, src, Count(4), Pos(0.5))
    r["geodesics.Tracer"] = R(lambda V, F, s, d, l: geo.Tracer(V, F).trace(s, d, l), Verts(V_ICO), Faces(F_ICO, n=42),
                              Src(MeshPoint(0, (1 / 3, 1 / 3, 1 / 3)), n=42, n_faces=80), Real(0.0), Pos(1.0))
    u_ico = np.arccos(np.clip(V_ICO @ V_ICO[0], -1, 1))
    # +inf in a distance field marks unreached vertices (documented): accepted by cut_locus, isolines, relative_errors
    r["geodesics.cut_locus"] = ico(geo.cut_locus, VField(u_ico, inf_strict=False), threshold=Pos(0.25))
    Vnm, Fnm = mg.defect_nonmanifold_edge()
    r["geodesics.cut_locus.nonmanifold"] = R(geo.cut_locus, Verts(Vnm), Faces(Fnm, n=5),
                                             VField(1.0 - np.hypot(Vnm[:, 0], Vnm[:, 1]), inf_strict=False))
    r["geodesics.face_gradients"] = ico(geo.face_gradients, VField(u_ico))
    r["geodesics.face_gradient"] = ico(geo.face_gradient, VField(u_ico))
    r["geodesics.vertex_divergence"] = ico(geo.vertex_divergence, Field(np.ones((80, 3))))
    r["geodesics.geodesic_graph"] = ico(geo.geodesic_graph, Choice("steiner"), steiner_points=Count(2))
    G_ico = geo.geodesic_graph(V_ICO, F_ICO)
    r["geodesics.graph_sources"] = R(geo.graph_sources, Obj(G_ico), src)
    Gs = sp.csr_matrix(([1., 1, 3], ([0, 1, 0], [1, 2, 2])), shape=(3, 3))
    for name in ["graph_relaxation", "dijkstra_graph", "slf_lll_graph"]:
        r[f"geodesics.{name}"] = R(getattr(geo, name), Obj(Gs), Idx(0, n=3), inf_ok=True)
    r["geodesics.graph_relaxation.sourcedists"] = R(geo.graph_relaxation, Obj(Gs), Idx(np.array([0, 1]), n=3),
                                                    Field(np.array([0.0, 0.5]), none_strict=False),   # None: 0
                                                    inf_ok=True)
    r["geodesics.shortest_path"] = R(geo.shortest_path, Idx(np.array([-1, 0, 1, 1]), n=4, neg_strict=False), Idx(3, n=4))
    for name in ["dijkstra", "slf_lll", "relaxation", "exact_distance", "fast_marching", "heat_distance"]:
        r[f"geodesics.{name}"] = ico(getattr(geo, name), src, inf_ok=True)
    r["geodesics.dijkstra.steiner"] = ico(geo.dijkstra, src, graph=Choice("steiner"), steiner_points=Count(2),
                                          inf_ok=True)
    r["geodesics.heat_distance.disk"] = dsk(geo.heat_distance, Src(0, n=17, n_faces=24), t=Pos(0.1),
                                            boundary=Choice("average"), inf_ok=True)
    r["geodesics.ExactGeodesics"] = R(lambda V, F, s: geo.ExactGeodesics(V, F).propagate(s).distance,
                                      Verts(V_ICO), Faces(F_ICO, n=42), src, inf_ok=True)
    r["geodesics.ExactGeodesics.path"] = R(lambda V, F, t: geo.ExactGeodesics(V, F).propagate(0).path(t),
                                           Verts(V_ICO), Faces(F_ICO, n=42), Src(7, n=42, n_faces=80))
    r["geodesics.window_distance"] = R(geo.window_distance, Pts(np.array([0.5])), Real(0.0), Real(1.0), Pos(1.0),
                                       Pos(1.0), sigma=Pos(0.0))
    r["geodesics.FastMarching"] = R(lambda V, F, s: geo.FastMarching(V, F).distance(s), Verts(V_ICO),
                                    Faces(F_ICO, n=42), src, inf_ok=True)
    r["geodesics.fmm_update"] = R(geo.fmm_update, Pts(np.array([[-1.0, 0.5]])), Pts(np.array([[-1.0, -0.5]])),
                                  Field(np.array([0.0])), Field(np.array([0.0])))
    r["geodesics.HeatSolver"] = R(lambda V, F, s: geo.HeatSolver(V, F).distance(s), Verts(V_ICO), Faces(F_ICO, n=42),
                                  src, inf_ok=True)
    r["geodesics.HeatSolver.set_t"] = R(lambda V, F, t: geo.HeatSolver(V, F).set_t(t), Verts(V_ICO),
                                        Faces(F_ICO, n=42), Pos(0.1))
    strip_V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 1]])
    strip_F = np.array([[0, 1, 2], [1, 3, 2]])
    r["geodesics.unfold_strip"] = R(geo.unfold_strip, Verts(strip_V), Faces(strip_F, n=4), Idx(np.array([0, 1]), n=2))
    r["geodesics.shortest_path_in_strip"] = R(geo.shortest_path_in_strip, Verts(strip_V), Faces(strip_F, n=4),
                                              Idx(np.array([0, 1]), n=2), Idx(0, n=4), Idx(3, n=4))
    r["geodesics.straighten_path"] = R(geo.straighten_path, Verts(strip_V), Faces(strip_F, n=4),
                                       Idx(np.array([0, 1]), n=2), Idx(0, n=4), Idx(3, n=4), max_flips=Count(5))
    r["geodesics.StripGeodesics"] = R(lambda V, F, f, s, t: geo.StripGeodesics(V, F).straighten(f, s, t),
                                      Verts(V_DSK), Faces(F_DSK, n=17), Idx(np.array([0]), n=len(F_DSK)),
                                      Src(int(F_DSK[0, 0]), n=17, n_faces=len(F_DSK)),
                                      Src(int(F_DSK[0, 1]), n=17, n_faces=len(F_DSK)))
    r["geodesics.StripGeodesics.walk_around"] = R(
        lambda V, F, v, fa, fb, w: geo.StripGeodesics(V, F).walk_around(v, fa, fb, w), Verts(V_DSK),
        Faces(F_DSK, n=17, oob_strict=False), Idx(int(F_DSK[0, 0]), n=17), Idx(0, n=len(F_DSK)),
        Idx(0, n=len(F_DSK)), Idx(int(F_DSK[0, 1]), n=17))
    r["geodesics.isolines"] = ico(geo.isolines, VField(V_ICO[:, 0], inf_strict=False),
                                  Pts(np.array([0.0, 0.5]), len_strict=False))
    r["geodesics.relative_errors"] = R(geo.relative_errors, Field(np.array([0.0, 1.1, 1.8]), inf_strict=False),
                                       Field(np.array([0.0, 1.0, 2.0]), inf_strict=False),
                                       inf_ok=True)                   # inf: d unreached where the reference is not
    r["geodesics.relative_errors.exclude"] = R(geo.relative_errors, np.array([0.0, 1.1, 1.8]),
                                               np.array([0.0, 1.0, 2.0]), exclude=Mask(np.array([False, True, False])))
    r["geodesics.DiscreteGeodesicGraph"] = R(lambda V, F, s, e: geo.DiscreteGeodesicGraph(V, F, eps=e).distance(s),
                                             Verts(V_ICO), Faces(F_ICO, n=42), src, Pos(0.1), inf_ok=True)
    r["geodesics.DiscreteGeodesicGraph.radius"] = R(
        lambda V, F, rad, me: geo.DiscreteGeodesicGraph(V, F, radius=rad, method=me).distance(0),
        Verts(V_IC0), Faces(F_IC0, n=12), Pos(0.8), Choice("python"), inf_ok=True)
    r["geodesics.dgg_distance"] = ico(geo.dgg_distance, src, eps=Pos(0.1), inf_ok=True)
    r["geodesics.run_method"] = ico(geo.run_method, src, Choice("dijkstra"), inf_ok=True)
    r["geodesics.compare_methods"] = R(geo.compare_methods, Verts(V_IC0), Faces(F_IC0, n=12), Src(0, n=12, n_faces=20),
                                       methods=("heat", "dijkstra"), inf_ok=True)
    r["geodesics.format_table"] = R(geo.format_table, [geo.MethodResult("heat", 0.01, 0.2, 0.5, np.zeros(1))],
                                    title="t")
    # ---- vector graphics
    r["vector_graphics.planar_segment"] = R(vg.planar_segment, Pts(np.zeros(2)), Pts(np.array([2., 4])),
                                            Pts(np.array([0, .5, 1]), len_strict=False))
    r["vector_graphics.planar_circle"] = R(vg.planar_circle, Pts(np.array([1., 0])), Pos(2.0), Count(8))
    r["vector_graphics.circumcircle"] = R(vg.circumcircle, Pts(np.array([1., 0])), Pts(np.array([0., 1])),
                                          Pts(np.array([-1., 0])))
    r["vector_graphics.to_mesh_coordinates"] = R(vg.to_mesh_coordinates, Obj(MeshPoint(4, (0.2, 0.3, 0.5))))
    r["vector_graphics.from_mesh_coordinates"] = R(vg.from_mesh_coordinates, Count(2), Real(0.25), Real(0.25),
                                                   n_faces=Count(5))
    r["vector_graphics.mesh_points_to_positions"] = ico(vg.mesh_points_to_positions, mp)
    r["vector_graphics.locate_points"] = ico(vg.locate_points, Pts(V_ICO[:3] * 1.01), candidates=Count(8))
    r["vector_graphics.MeshCurve"] = R(lambda V, F: vg.geodesic_segment(V, F, 0, 7).point_at(0.5, V, F),
                                       Verts(V_ICO), Faces(F_ICO, n=42))
    r["vector_graphics.SurfaceCanvas"] = R(lambda V, F, p, q: vg.SurfaceCanvas(V, F).segment(p, q),
                                           Verts(V_ICO), Faces(F_ICO, n=42), src, Src(7, n=42, n_faces=80))
    r["vector_graphics.SurfaceCanvas.midpoint"] = R(lambda V, F, p, q: vg.SurfaceCanvas(V, F).midpoint(p, q),
                                                    Verts(V_ICO), Faces(F_ICO, n=42), src, Src(7, n=42, n_faces=80))
    r["vector_graphics.geodesic_segment"] = ico(vg.geodesic_segment, src, Src(7, n=42, n_faces=80))
    r["vector_graphics.distance_isolines"] = ico(vg.distance_isolines, VField(V_ICO[:, 0], inf_strict=False),
                                                 Real(0.3))
    r["vector_graphics.geodesic_circle"] = ico(vg.geodesic_circle, src, Pos(0.8), method=Choice("heat"),
                                              inf_ok=True)
    r["vector_graphics.circle_through_points"] = ico(vg.circle_through_points, src, Src(7, n=42, n_faces=80),
                                                     Src(20, n=42, n_faces=80), refine=Count(1),
                                                     inf_ok=True)          # distance: inf on an unreferenced vertex
    r["vector_graphics.geodesic_polygon"] = ico(vg.geodesic_polygon, [0, 7, 20])
    r["vector_graphics.geodesic_triangle"] = ico(vg.geodesic_triangle, src, Src(7, n=42, n_faces=80),
                                                 Src(20, n=42, n_faces=80))
    r["vector_graphics.geodesic_triangle.square"] = sq(vg.geodesic_triangle, Src(0, n=4, n_faces=2),
                                                       Src(1, n=4, n_faces=2), Src(3, n=4, n_faces=2))
    r["vector_graphics.apex_point"] = ico(vg.apex_point, src, Src(7, n=42, n_faces=80), Pos(0.5), Pos(0.5),
                                          refine=Count(1))
    r["vector_graphics.isosceles_triangle"] = ico(vg.isosceles_triangle, src, Src(7, n=42, n_faces=80), leg=Pos(0.6))
    r["vector_graphics.equilateral_triangle"] = ico(vg.equilateral_triangle, src, Src(7, n=42, n_faces=80))
    r["vector_graphics.rectangle_attempt"] = ico(vg.rectangle_attempt, src, Src(7, n=42, n_faces=80), Pos(0.3))
    sqV = np.array([[0., 0, 0], [3, 0, 0], [3, 3, 0], [0, 3, 0]])
    ctrl = [MeshPoint(0, (0.8, 0.1, 0.1)), MeshPoint(0, (0.1, 0.8, 0.1)), MeshPoint(1, (0.1, 0.1, 0.8))]
    r["vector_graphics.geodesic_bezier"] = R(vg.geodesic_bezier, Verts(sqV), Faces(F_SQ, n=4), ctrl, depth=Count(2))
    # ---- meshgen
    r["meshgen.icosphere"] = R(mg.icosphere, Count(1), radius=Pos(1.0))
    r["meshgen.uv_sphere"] = R(mg.uv_sphere, Count(8), Count(4), radius=Pos(1.0))
    r["meshgen.torus"] = R(mg.torus, Pos(1.0), Pos(0.4), n_major=Count(8), n_minor=Count(4))
    r["meshgen.genus2"] = R(mg.genus2, Count(6), smooth_iterations=Count(1))
    r["meshgen.cube"] = R(mg.cube, Count(2), size=Pos(2.0))
    r["meshgen.disk"] = R(mg.disk, Count(2), Count(8), radius=Pos(1.0))
    r["meshgen.hemisphere"] = R(mg.hemisphere, Count(8), Count(3), radius=Pos(1.0))
    r["meshgen.mobius"] = R(mg.mobius, Count(12), Count(3), width=Pos(0.4))
    r["meshgen.bumpy_sphere"] = R(mg.bumpy_sphere, Count(1), amplitude=Pos(0.1), frequency=Count(3))
    r["meshgen.noisy_scan"] = R(mg.noisy_scan, Count(200), noise=Pos(0.004), seed=Count(0))
    r["meshgen.scan_points"] = R(mg.scan_points, Count(200), noise=Pos(0.004), seed=Count(0))
    r["meshgen.scan_surface"] = R(mg.scan_surface, Pts(_rng.random((8, 3)) - 0.5))
    for name in ["defect_nonmanifold_edge", "defect_nonmanifold_vertex", "defect_flipped_face", "defect_hole",
                 "defect_seam"]:
        r[f"meshgen.{name}"] = R(getattr(mg, name))
    r["meshgen.defect_flipped_face"] = R(mg.defect_flipped_face, Count(1), face=Count(0))
    r["meshgen.defect_hole"] = R(mg.defect_hole, Count(1), vertex=Count(0))
    # ---- intrinsic
    Vob, Fob = MOD["parametrization"].obtuse_disk(20)          # obtuse triangles: the flips happen
    r["intrinsic.intrinsic_delaunay"] = R(lambda V, F, mf, k, me: it.intrinsic_delaunay(
        V, F, mollify_factor=mf, max_flips=k, method=me).lengths, Verts(Vob), Faces(Fob, n=20), Pos(1e-5),
        Count(1000), Choice("python"), warns="intrinsic_delaunay: stopped after max_flips")
    r["intrinsic.intrinsic_delaunay.ico"] = ico(it.intrinsic_delaunay)
    r["intrinsic.intrinsic_delaunay_laplacian"] = R(it.intrinsic_delaunay_laplacian, Verts(Vob), Faces(Fob, n=20),
                                                     kind=Choice("mixed"), max_flips=Count(1000),
                                                     warns="intrinsic_delaunay: stopped after max_flips")
    r["intrinsic.IntrinsicTriangulation"] = R(lambda V, F, k: it.intrinsic_delaunay(V, F).mass_matrix(kind=k),
                                              Verts(Vob), Faces(Fob, n=20), Choice("voronoi"))
    r["intrinsic.IntrinsicTriangulation.hat_gradients"] = R(lambda V, F: it.intrinsic_delaunay(V, F).hat_gradients(),
                                                            Verts(Vob), Faces(Fob, n=20))
    r["intrinsic.edge_lengths_from_faces"] = R(it.edge_lengths_from_faces, Verts(Vob), Faces(Fob, n=20))
    r["intrinsic.cotangents_from_lengths"] = R(it.cotangents_from_lengths,
                                               Pts(it.edge_lengths_from_faces(Vob, Fob), empty=False), clamp=True)
    return r


# names in __all__ that are not fuzzed, with the reason
EXCLUDED = {
    "geodesics.TracedPath": "result container (dataclass) returned by trace",
    "geodesics.CutLocus": "result container (dataclass) returned by cut_locus",
    "geodesics.GeodesicGraph": "result container (dataclass) returned by geodesic_graph",
    "geodesics.ExactWindow": "result container (dataclass) of the exact algorithm",
    "geodesics.MethodResult": "result container (dataclass) of compare_methods",
    "geodesics.StripPath": "result container (dataclass) of the strip functions",
    "vector_graphics.GeodesicCircle": "result container (dataclass)",
    "vector_graphics.GeodesicPolygon": "result container (dataclass)",
    "vector_graphics.GeodesicBezier": "result container (dataclass)",
}

RECIPES = _recipes()


def public_callables():
    out = []
    for m, M in MOD.items():
        for name in M.__all__:
            if callable(getattr(M, name)):
                out.append(f"{m}.{name}")
    return out


# ----------------------------------------------------------------------------- known failures

# Known failures, to be fixed in the modules named (listed, not failed: a fix elsewhere must not break
# this test; every entry must name a real recipe, and a new failure anywhere fails the test).
# recipe -> (reason, variant labels)
KNOWN: dict[str, tuple[str, tuple[str, ...]]] = {}


def run_recipe(name):
    rec = RECIPES[name]
    results = []
    for label, thunk, must in rec.variants():
        outcome, detail = run_variant(rec, thunk, must)
        results.append((label, outcome, detail))
    return results


BAD_OUTCOMES = {"silent_nan", "accepted_invalid", "warning", "other_exception", "timeout", "valid_failed"}


# ----------------------------------------------------------------------------- tests

def test_every_public_function_has_a_recipe():
    missing = [n for n in public_callables() if n not in RECIPES and n not in EXCLUDED]
    assert not missing, f"public functions without a fuzz recipe (add one to RECIPES or EXCLUDED): {missing}"
    stale = [n for n in EXCLUDED if n not in public_callables()]
    assert not stale, f"EXCLUDED names that are no longer public: {stale}"
    assert all(k in RECIPES for k in KNOWN)


@pytest.mark.parametrize("name", sorted(RECIPES))
def test_fuzz(name):
    failures = [f"{label}: {outcome}: {detail}" for label, outcome, detail in run_recipe(name)
                if outcome in BAD_OUTCOMES and label not in KNOWN.get(name, ("", ()))[1]]
    assert not failures, f"{name}:\n  " + "\n  ".join(failures)


def test_the_fuzzer_can_fail():
    """The checks detect each kind of failure (so a passing fuzz run means something)."""
    rec = R(lambda x: np.asarray(x, float) / 0.0 if np.any(np.asarray(x, float) == 0) else x, Pts(np.zeros((2, 2))))
    assert run_variant(rec, lambda: rec.build(), None)[0] == "warning"
    rec = R(lambda x: np.array([np.nan]), Pts(np.ones((2, 2))))
    assert run_variant(rec, lambda: rec.build(), False)[0] == "silent_nan"
    rec = R(lambda x: [0][5], Pts(np.ones((2, 2))))
    assert run_variant(rec, lambda: rec.build(), False)[0] == "other_exception"
    rec = R(lambda x: 1.0, Pts(np.ones((2, 2))))
    assert run_variant(rec, lambda: rec.build(), True)[0] == "accepted_invalid"
    rec = R(lambda x: (_ for _ in ()).throw(ValueError("")), Pts(np.ones((2, 2))))
    assert run_variant(rec, lambda: rec.build(), True)[0] == "other_exception"
    rec = R(lambda x: warnings.warn("stopped after 3 sweeps", RuntimeWarning), Pts(np.ones((2, 2))), warns="other")
    assert run_variant(rec, lambda: rec.build(), None)[0] == "warning"
    rec = R(lambda x: warnings.warn("stopped after 3 sweeps", RuntimeWarning), Pts(np.ones((2, 2))), warns="stopped")
    assert run_variant(rec, lambda: rec.build(), None)[0] == "ok"


if __name__ == "__main__":      # tally: python tests/test_api_fuzz.py [name-substring]
    import sys
    import collections
    sel = [n for n in sorted(RECIPES) if len(sys.argv) < 2 or sys.argv[1] in n]
    tally = collections.Counter()
    funcs = collections.defaultdict(set)
    for n in sel:
        for label, outcome, detail in run_recipe(n):
            tally[outcome] += 1
            if outcome in BAD_OUTCOMES:
                funcs[outcome].add(n)
                print(f"{n} [{label}] {outcome}: {detail[:200]}")
    print()
    print(f"calls tried: {sum(tally.values())} over {len(sel)} recipes")
    for k, v in sorted(tally.items()):
        print(f"  {k:18s} {v:5d}" + (f"   in {len(funcs[k])} recipes" if k in funcs else ""))


@pytest.mark.parametrize("s", [1e-60, 1e60])
def test_scale_covariance_near_the_validation_limits(s):
    """Accepted scales really work: the heat method and implicit smoothing (CG) at 1e+-60, no RuntimeWarning."""
    from geomlab.geodesics import heat_distance
    from geomlab.smoothing import implicit
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        d = heat_distance(V_ICO * s, F_ICO, 0)
        X = implicit(V_DSK * s, F_DSK, dt=0.01 * s * s, solver="cg")
    assert np.allclose(d / s, heat_distance(V_ICO, F_ICO, 0), atol=1e-12)
    assert np.allclose(X / s, implicit(V_DSK, F_DSK, dt=0.01, solver="cg"), atol=1e-8)
