"""Slider-parameter handling shared by the widgets."""
from __future__ import annotations

import numpy as np

from .._validate import as_choice

__all__ = ["clamped_param"]


def clamped_param(spec: dict, name: str, value, *, hi: float | None = None, integer: bool = False):
    """Validate a slider event: the value clamped to ``spec[name] = (lo, hi, step)``.

    Returns None for values that are not finite numbers (the event is ignored);
    an unknown ``name`` is a ValueError (a programming error, not a user event).
    """
    as_choice(name, tuple(spec), name="name")
    try:
        v = float(value)
    except (TypeError, ValueError):
        return None
    if not np.isfinite(v):
        return None
    lo, top, _ = spec[name]
    v = min(max(v, lo), top if hi is None else hi)
    return int(round(v)) if integer else v
