"""Chapter 10 widget: smooth a noisy scan live with five methods (§10.3–10.7).

Every slider event goes through :meth:`SmoothingWidget.set_param` /
:meth:`SmoothingWidget.set_method`.  Heavy work is done at most once and
cached: the Laplace operators per weight type, implicit factorizations per
(weights, dt), eigenbases per weights, optimization factorizations per
(weights, weight); iterates of the explicit / implicit / Taubin schemes are
cached too, so moving the iterations slider by one costs one step.
Expensive sliders (dt, data weight) use ``continuous_update=False``.
"""
from __future__ import annotations

import time

import numpy as np

from .. import smoothing as S
from .._validate import as_choice, check_mesh
from ._params import EventWidget, event, event_choice, event_param

__all__ = ["SmoothingWidget", "METHODS", "PARAMS"]

METHODS = ("explicit", "implicit", "taubin", "spectral", "optimization")

#: name -> (min, max, default); "step" is a multiple of the explicit stability limit 2/lambda_max.
PARAMS = {
    "step": (0.05, 1.5, 0.5),
    "dt": (1e-6, 1e-2, 1e-4),
    "iterations": (0, 100, 5),
    "lam": (0.05, 1.0, 0.5),
    "mu": (-1.0, -0.05, -0.53),
    "k": (1, None, 60),
    "weight": (1e2, 1e10, 1e6),
}


def _scan_noise(X):
    """RMS radial distance to the noise-free (star-shaped) scan surface."""
    from ..meshgen import scan_radius
    r = np.linalg.norm(X, axis=1)
    return float(np.sqrt(np.mean((r - scan_radius(X / np.where(r > 0, r, 1.0)[:, None])) ** 2)))


class SmoothingWidget(EventWidget):
    """Smooth a noisy mesh with explicit, implicit, Taubin, spectral or optimization smoothing.

    Parameters
    ----------
    V, F : arrays, optional
        The mesh; default the course's noisy scan ``geomlab.data.load("scan")``
        (about 25k faces, one boundary loop).
    method : str
        One of :data:`METHODS`.
    laplacian : {"cotan", "uniform"}
    k_max : int
        Size of the eigenbasis of the spectral method (computed when first needed).
    color : {"curvature", "displacement"}
        Colour by the mean curvature :math:`|H| = \\|Lx\\|/2` of the current
        positions (with the cotangent operator of the input mesh) or by the
        distance moved.
    noise : callable(X) -> float, optional
        Error measure shown in the status line (default for the scan: RMS
        distance to the noise-free surface).
    view : bool
        Build the 3D :class:`geomlab.viz.MeshView` (tests may switch it off).

    Attributes
    ----------
    current_V : (n, 3) ndarray
        The smoothed positions shown.
    params : dict
        Current parameter values (see :data:`PARAMS`).
    status : str
        Last message (e.g. "diverged at iteration 51" past the stability limit).
    timings : list of float
        Seconds of Python time of every handled event.
    refusal : str
        Why the last event was ignored ("" if it was accepted): a value outside the
        range of :data:`PARAMS`, NaN, inf, a non-number or non-integer count, an unknown
        method / weights / colour.  A refused event recomputes nothing.

    Examples
    --------
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(2)
    >>> w = SmoothingWidget(V * 1.01, F, method="taubin", view=False)
    >>> w.set_param("iterations", 3); w.current_V.shape
    (162, 3)
    """

    def __init__(self, V=None, F=None, *, method: str = "implicit", laplacian: str = "cotan",
                 k_max: int = 100, color: str = "curvature", noise=None, view: bool = True):
        if V is None and F is None:
            from .. import data
            V, F = data.load("scan")
            noise = _scan_noise if noise is None else noise
        V, F = check_mesh(V, F)
        self.V0, self.F = V, F
        self.method = as_choice(method, METHODS, name="method")
        self.laplacian = as_choice(laplacian, ("cotan", "uniform"), name="laplacian")
        self.color = as_choice(color, ("curvature", "displacement"), name="color")
        self.k_max = int(min(max(int(k_max), 2), V.shape[0]))
        self.params = {name: d for name, (_, _, d) in PARAMS.items()}
        self.params["k"] = min(self.params["k"], self.k_max)
        self.noise_fn = noise
        self.current_V = V.copy()
        self.status = ""
        self.timings: list[float] = []
        self._ops, self._limits, self._implicit, self._spectral, self._optim = {}, {}, {}, {}, {}
        self._iterates: dict = {}
        self._op(self.laplacian)                      # validates the mesh (manifold, areas) up front
        self.view = None
        self.widget = None
        self._syncing = False
        if view:
            self._build_ui()
        self._recompute()
        self._events_ready()

    # ----------------------------------------------------------------- cached machinery
    def _op(self, lap):
        if lap not in self._ops:
            self._ops[lap] = S.SmoothingOperator(self.V0, self.F, lap, "fixed")
        return self._ops[lap]

    def step_limit(self) -> float:
        """The explicit stability limit :math:`2/\\lambda_{\\max}` for the current weights (cached)."""
        if self.laplacian not in self._limits:
            self._limits[self.laplacian] = 2.0 / self._op(self.laplacian).lambda_max()
        return self._limits[self.laplacian]

    def taubin_scale(self) -> float:
        """Factor applied to the λ, μ sliders: 1 for uniform weights, :math:`1/\\lambda_{\\max}` for cotan.

        The umbrella operator has :math:`\\lambda_{\\max} \\le 2`, so Taubin's classic
        (0.5, -0.53) is stable; the cotangent operator's spectrum scales like
        1/edge², so its factors are given in units of :math:`1/\\lambda_{\\max}`.
        """
        return 1.0 if self.laplacian == "uniform" else 0.5 * self.step_limit()

    def _key(self):
        p, m = self.params, self.method
        if m == "explicit":
            return (m, self.laplacian, p["step"])
        if m == "implicit":
            return (m, self.laplacian, p["dt"])
        return (m, self.laplacian, p["lam"], p["mu"])

    def _iterate(self, n_it):
        """Positions after ``n_it`` iterations, extending the cached sequence as needed."""
        key = self._key()
        seq = self._iterates.setdefault(key, {"X": [self.V0], "diverged": None})
        if len(self._iterates) > 12:                  # keep memory bounded
            self._iterates.pop(next(iter(self._iterates)))
        op = self._op(self.laplacian)
        scale = S.mesh_scale(self.V0)
        if self.method == "implicit":
            if (self.laplacian, key[2]) not in self._implicit:
                self._implicit[(self.laplacian, key[2])] = S.ImplicitSmoother(
                    self.V0, self.F, dt=key[2], laplacian=self.laplacian, solver="cholesky")
            solver = self._implicit[(self.laplacian, key[2])]
            step = solver.step
        elif self.method == "explicit":
            h = self.params["step"] * self.step_limit()
            step = lambda X: X + h * op.apply_L(X)
        else:
            lam, mu = self.params["lam"] * self.taubin_scale(), self.params["mu"] * self.taubin_scale()

            def step(X):
                X = X + lam * op.apply_L(X)
                return X + mu * op.apply_L(X)
        X = seq["X"]
        while len(X) <= n_it and seq["diverged"] is None:
            Y = step(X[-1])
            if S.diverged(Y, scale):
                seq["diverged"] = len(X)
                break
            X.append(Y)
        if seq["diverged"] is not None and n_it >= seq["diverged"]:
            self.status = (f"diverged at iteration {seq['diverged']} (step beyond the stability limit "
                           f"2/λmax = {self.step_limit():.3g}); showing iteration {len(X) - 1}")
        return X[min(n_it, len(X) - 1)]

    def _spectral_basis(self):
        if self.laplacian not in self._spectral:
            self._spectral[self.laplacian] = S.SpectralBasis(self.V0, self.F, self.k_max, laplacian=self.laplacian)
        return self._spectral[self.laplacian]

    def _optimizer(self):
        if self.laplacian not in self._optim:
            self._optim[self.laplacian] = S.OptimizationSmoother(self.V0, self.F, laplacian=self.laplacian)
        return self._optim[self.laplacian]

    # ----------------------------------------------------------------- events
    @event
    def set_method(self, method: str) -> None:
        """Switch the smoothing method (one of :data:`METHODS`); unknown names are refused."""
        self.method = event_choice(method, METHODS, name="method")
        self._sync_ui()
        self._recompute()

    @event
    def set_laplacian(self, laplacian: str) -> None:
        """Switch between "cotan" and "uniform" weights."""
        self.laplacian = event_choice(laplacian, ("cotan", "uniform"), name="laplacian")
        self._sync_ui()
        self._recompute()

    @event
    def set_color(self, color: str) -> None:
        """Colour by "curvature" or "displacement"."""
        self.color = event_choice(color, ("curvature", "displacement"), name="color")
        self._sync_ui()
        self._recolor()

    @event
    def set_param(self, name: str, value) -> None:
        """Set a parameter of :data:`PARAMS`; out-of-range, non-finite or non-numeric values are refused.

        An unknown ``name`` is a ValueError (it names no control: a programming error).
        """
        v = event_param(PARAMS, name, value, hi=self.k_max if name == "k" else None,
                        integer=name in ("iterations", "k"))
        if name == "lam" and self.params["mu"] >= -v:      # keep 0 < lam < -mu
            self.params["mu"] = max(PARAMS["mu"][0], -v - 0.01)
        if name == "mu" and v >= -self.params["lam"]:
            v = -self.params["lam"] - 0.01
        self.params[name] = v
        self._sync_ui()
        self._recompute()

    def _recompute(self) -> None:
        t0 = time.perf_counter()
        self.status = ""
        p = self.params
        if self.method in ("explicit", "implicit", "taubin"):
            X = self._iterate(int(p["iterations"]))
        elif self.method == "spectral":
            X = self._spectral_basis().reconstruct(int(p["k"]))
        else:
            X = self._optimizer().solve(p["weight"])
        self.current_V = X
        self._recolor(update_positions=True)
        self.timings.append(time.perf_counter() - t0)

    def scalars(self) -> np.ndarray:
        """The per-vertex colour field (n,) of the current state."""
        X = self.current_V
        if self.color == "displacement":
            return np.linalg.norm(X - self.V0, axis=1)
        # |H| = |L x| / 2 with the cotangent operator of the input mesh (the one the
        # flows use; rebuilding it at every event would cost more than the event budget)
        op = self._op("cotan")
        H = 0.5 * np.linalg.norm(op.W @ X, axis=1) / op.m
        free = ~op.fixed
        H[~free] = np.median(H[free]) if free.any() else 0.0      # boundary: no mean curvature
        return H

    def _recolor(self, update_positions=False) -> None:
        if self.noise_fn is not None and not self.status:
            self.status = f"noise (RMS distance to the clean surface): {self.noise_fn(self.current_V):.3g}"
        if self.view is None:
            return
        if update_positions:
            self.view.update_positions(self.current_V)
        s = self.scalars()
        hi = float(np.percentile(s, 98)) if s.size else 1.0
        self.view.update_scalars(s, vmin=0.0, vmax=hi if hi > 0 else 1.0)
        self._status_label.value = f"<code>{self.method}: {self.status}</code>"

    # ----------------------------------------------------------------- UI
    def _build_ui(self) -> None:
        import ipywidgets as W

        from ..viz import MeshView

        self.view = MeshView(self.V0, self.F, scalars=np.zeros(len(self.V0)), cmap="magma", width=560, height=420)
        p = self.params
        self.sliders = {
            "method": W.ToggleButtons(options=list(METHODS), value=self.method, description="method"),
            "laplacian": W.ToggleButtons(options=["cotan", "uniform"], value=self.laplacian, description="weights"),
            "color": W.ToggleButtons(options=["curvature", "displacement"], value=self.color, description="colour"),
            "step": W.FloatSlider(value=p["step"], min=PARAMS["step"][0], max=PARAMS["step"][1], step=0.05,
                                  description="step ×2/λmax"),
            "dt": W.FloatLogSlider(value=p["dt"], min=-6, max=-2, step=0.25, description="dt",
                                   continuous_update=False),
            "iterations": W.IntSlider(value=p["iterations"], min=0, max=PARAMS["iterations"][1],
                                      description="iterations"),
            "lam": W.FloatSlider(value=p["lam"], min=0.05, max=1.0, step=0.01, description="λ"),
            "mu": W.FloatSlider(value=p["mu"], min=-1.0, max=-0.05, step=0.01, description="μ"),
            "k": W.IntSlider(value=p["k"], min=1, max=self.k_max, description="k eigvecs"),
            "weight": W.FloatLogSlider(value=p["weight"], min=2, max=10, step=0.5, description="data weight w",
                                       continuous_update=False),
        }
        for name, w in self.sliders.items():
            w.observe(self._on_slider(name), names="value")
        self._status_label = W.HTML()
        self._controls = W.VBox(list(self.sliders.values()) + [self._status_label, self._make_refusal_line()])
        self.widget = W.HBox([self.view.widget, self._controls])
        self._sync_ui()

    def _on_slider(self, name):
        def handler(change):
            if self._syncing:
                return
            if name == "method":
                self.set_method(change["new"])
            elif name == "laplacian":
                self.set_laplacian(change["new"])
            elif name == "color":
                self.set_color(change["new"])
            else:
                self.set_param(name, change["new"])
        return handler

    def _sync_ui(self) -> None:
        if self.widget is None:
            return
        self._syncing = True
        try:
            sl = self.sliders
            sl["method"].value, sl["laplacian"].value, sl["color"].value = self.method, self.laplacian, self.color
            for name in PARAMS:
                sl[name].value = self.params[name]
            used = {"explicit": {"step", "iterations"}, "implicit": {"dt", "iterations"},
                    "taubin": {"lam", "mu", "iterations"}, "spectral": {"k"}, "optimization": {"weight"}}
            for name in PARAMS:
                sl[name].layout.display = "" if name in used[self.method] else "none"
        finally:
            self._syncing = False

    def _ipython_display_(self):
        from IPython.display import display
        display(self.widget if self.widget is not None else repr(self))
