"""geomlab: the algorithms of an interactive course on Geometric Modeling.

One module per topic, arrays in and arrays out (``V`` (n, 3) float64,
``F`` (m, 3) int64).  Viewers and widgets live in :mod:`geomlab.viz` and
:mod:`geomlab.widgets`; no algorithm module imports them.

Sign convention (stated once, used everywhere): the cotangent matrix
``L_w`` is negative semi-definite and the Laplace–Beltrami operator is
``L = M^{-1} L_w`` (course notes §9.7).
"""
__version__ = "0.1.0"
