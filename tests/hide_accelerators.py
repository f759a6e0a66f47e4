"""pytest plugin: run the tests as if the optional accelerators were not installed.

``python3 course.py test`` runs a second, accelerator-free pass with
``-p hide_accelerators`` (and ``tests/`` on ``PYTHONPATH``): importing
``numba`` or ``llvmlite`` raises ``ModuleNotFoundError``, exactly
as in a base install (``pip install .`` without the ``accel`` extra), so the
scipy ``splu`` and pure-Python/numpy paths are the ones exercised.
``GEOMLAB_ACCELERATORS_HIDDEN=1`` tells the tests which pass they are in.  Importing this
file does nothing (``--doctest-modules`` imports it in the normal pass): only ``pytest_configure``
of the registered plugin hides the modules.
"""
from __future__ import annotations

import importlib.abc
import os
import sys

HIDDEN = ("numba", "llvmlite")


class _HideAccelerators(importlib.abc.MetaPathFinder):
    def find_spec(self, fullname, path=None, target=None):
        if fullname.partition(".")[0] in HIDDEN:
            raise ModuleNotFoundError(f"No module named {fullname!r} (hidden by tests/hide_accelerators.py)",
                                      name=fullname)
        return None


def pytest_configure(config):
    # installed here, not at import: ``--doctest-modules tests`` imports this file in the normal pass too
    already = sorted(m for m in sys.modules if m.partition(".")[0] in HIDDEN)
    if already:                                           # too late to hide them: fail loudly
        raise RuntimeError(f"hide_accelerators: {', '.join(already)} already imported; load this plugin with -p")
    if not any(isinstance(f, _HideAccelerators) for f in sys.meta_path):
        sys.meta_path.insert(0, _HideAccelerators())
    os.environ["GEOMLAB_ACCELERATORS_HIDDEN"] = "1"


def pytest_report_header(config):
    return f"accelerators hidden: {', '.join(HIDDEN)} (tests/hide_accelerators.py)"
