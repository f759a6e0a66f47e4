#!/usr/bin/env python3
"""Set up and run the course with nothing but Python 3.10+ and pip.

    python3 course.py lab     # create .venv, install, open JupyterLab (localhost, token on)
    python3 course.py test    # create .venv, install with test extras, run the whole test suite
    python3 course.py strip   # remove outputs and widget state from notebooks/ (before committing)
    python3 course.py html    # execute every chapter into a static site (build/site, 3D views as pictures)
    python3 course.py link    # print the nbgitpuller link for a JupyterHub (see deploy/INSTRUCTOR.md)
    python3 course.py grade DIR --out grades.csv   # grade a class's submitted notebooks (instructor/README.md)

The virtual environment lives in ``.venv`` next to this file; it is created
once and reused (re-installed when ``pyproject.toml`` changes).
"""
from __future__ import annotations

import hashlib
import os
import subprocess
import sys
import venv
from pathlib import Path

ROOT = Path(__file__).resolve().parent
VENV = ROOT / ".venv"
BIN = VENV / ("Scripts" if os.name == "nt" else "bin")
PY = BIN / ("python.exe" if os.name == "nt" else "python")
FIRST_NOTEBOOK = "notebooks/00-course-map.ipynb"
#: what ``lab`` installs: the course with its compiled accelerators (numba)
LAB_EXTRAS = "accel"
#: what ``test`` installs: + the test tools and references, + JupyterHub and nbgitpuller (tests/test_hub.py),
#: + nbgrader (tests/test_nbgrader.py)
TEST_EXTRAS = "test,accel,hub,grading"
#: the tests run a second time with numba hidden (tests/hide_accelerators.py): the fallbacks
FALLBACK_TESTS = ("tests/test_fallbacks.py", "tests/test_linalg.py", "tests/test_sparse_ldl.py", "tests/test_geodesics_heat.py", "tests/test_smoothing.py",
                  "tests/test_geodesics_graphs.py", "tests/test_deformation.py", "tests/test_parametrization.py",
                  "tests/test_widgets_geodesic.py")


def run(*cmd, **kw) -> int:
    print("+", " ".join(map(str, cmd)), flush=True)
    return subprocess.call([str(c) for c in cmd], cwd=ROOT, **kw)


#: modules that must import in .venv for the course to work (the core dependencies)
CORE_MODULES = ("numpy", "scipy", "scipy.sparse.linalg", "matplotlib", "trimesh", "ipywidgets", "pythreejs", "jupyterlab", "geomlab")


def _broken_modules(modules=None) -> list[str]:
    """The modules of ``modules`` (default CORE_MODULES) that .venv's Python cannot import (empty: all fine)."""
    modules = CORE_MODULES if modules is None else modules
    # numpy and scipy are imported (their compiled parts are what breaks); the rest is looked up
    probe = ("import importlib.util, sys\n"
             "bad = []\n"
             "for m in sys.argv[1:]:\n"
             "    try:\n"
             "        ok = __import__(m) if m in ('numpy', 'scipy', 'scipy.sparse.linalg') \\\n"
             "            else importlib.util.find_spec(m)\n"
             "    except Exception:\n"
             "        ok = None\n"
             "    if ok is None:\n"
             "        bad.append(m)\n"
             "print(' '.join(bad))\n")
    try:
        out = subprocess.run([str(PY), "-c", probe, *modules], cwd=ROOT, capture_output=True, text=True,
                             timeout=300)
    except (OSError, subprocess.TimeoutExpired):
        return list(modules)
    if out.returncode != 0:
        return list(modules)
    return out.stdout.split()


def ensure_env(extras: str) -> None:
    """Create .venv and install geomlab (editable) with ``extras``, if not already current.

    A ``.venv`` whose core packages no longer import (a half-finished install,
    a deleted package, a Python upgraded under it) is repaired by reinstalling;
    if that does not help, the user is told in one sentence to delete it.
    """
    if sys.version_info < (3, 10):
        sys.exit(f"geomlab needs Python >= 3.10, this is {sys.version.split()[0]}")
    if VENV.exists() and not PY.exists():
        sys.exit(f"{VENV} is broken (it has no {PY.relative_to(VENV)}): delete that folder and run this again")
    if not PY.exists():
        print(f"creating virtual environment in {VENV}", flush=True)
        venv.EnvBuilder(with_pip=True).create(VENV)
    stamp = VENV / f".installed-{extras or 'base'}"
    digest = hashlib.sha256((ROOT / "pyproject.toml").read_bytes()).hexdigest()
    current = stamp.exists() and stamp.read_text() == digest
    broken = _broken_modules() if current else []
    if current and not broken:
        return
    if broken:
        print(f"{VENV} cannot import {', '.join(broken)}: reinstalling", flush=True)
    spec = f".[{extras}]" if extras else "."
    pip = [PY, "-m", "pip", "install", "--disable-pip-version-check", "-q", "-e", spec]
    if broken:
        pip.insert(4, "--force-reinstall")
    if run(*pip) != 0:
        sys.exit(f"pip install failed (see above); if it keeps failing, delete {VENV} and run this again")
    broken = _broken_modules()
    if broken:
        sys.exit(f"{VENV} still cannot import {', '.join(broken)} after reinstalling: delete {VENV} and run this again")
    stamp.write_text(digest)
    # compile the numba kernels into their on-disk cache now, not in the first notebook that needs one
    if run(PY, "-m", "geomlab.warmup") != 0:
        print("warning: compiling the numba kernels failed; they will be compiled on first use", flush=True)


def lab(args) -> int:
    ensure_env(LAB_EXTRAS)
    # localhost only, token authentication left on (JupyterLab's default); root (containers) needs --allow-root
    extra = ["--allow-root"] if hasattr(os, "geteuid") and os.geteuid() == 0 else []
    return run(PY, "-m", "jupyter", "lab", "--ServerApp.ip=127.0.0.1",
               "--ServerApp.root_dir=" + str(ROOT), *extra, FIRST_NOTEBOOK, *args)


def test(args) -> int:
    """Every test: the package tests (with the browser and hub suites), the same algorithms with the
    accelerators hidden, every notebook under nbval, and (without pytest arguments) the static-site check."""
    ensure_env(TEST_EXTRAS)
    env = dict(os.environ, PYTHONHASHSEED="0", MPLBACKEND="Agg")
    # package tests + every docstring example + the browser suite (tests/browser) + the hub (tests/test_hub.py)
    rc = run(PY, "-m", "pytest", "--doctest-modules", "geomlab", "tests", *args, env=env)
    # the fallbacks a base install (no numba) runs: scipy splu, pure-Python graph searches
    env_fb = dict(env, PYTHONPATH=os.pathsep.join(filter(None, [str(ROOT / "tests"), env.get("PYTHONPATH")])))
    rc_fb = run(PY, "-m", "pytest", "-p", "no:cacheprovider", "-p", "hide_accelerators", *FALLBACK_TESTS, *args,
                env=env_fb)
    rc_nb = run(PY, "-m", "pytest", "--nbval-lax", "-p", "no:cacheprovider", "notebooks", *args, env=env)
    # the static site: every chapter executed and exported, every 3D view with its picture
    rc_site = 0 if args else run(PY, "-m", "geomlab.site", "build", "--check", "--out", "build/site", env=env)
    # pytest exit code 5 means "no tests collected": a failure for us
    return rc or rc_fb or rc_nb or rc_site


def html(args) -> int:
    """Execute every chapter and write the static site (default build/site; see geomlab/site.py)."""
    ensure_env(LAB_EXTRAS)
    return run(PY, "-m", "geomlab.site", "build", *args)


def link(args) -> int:
    """Print the nbgitpuller link that pulls the course into each student's home on a JupyterHub."""
    ensure_env(LAB_EXTRAS)
    return run(PY, str(ROOT / "deploy" / "nbgitpuller_link.py"), *args)


def strip(args) -> int:
    ensure_env(LAB_EXTRAS)
    return run(PY, "-m", "geomlab.notebook_tools", "strip", *(args or ["notebooks"]))


def grade(args) -> int:
    """Execute each submitted notebook in DIR headless and write the points (see geomlab/grading.py)."""
    ensure_env(LAB_EXTRAS)
    # DIR and --out are relative to where the instructor typed the command
    print("+", PY, "-m geomlab.grading", *args, flush=True)
    return subprocess.call([str(PY), "-m", "geomlab.grading", *args], cwd=os.getcwd())


def main(argv) -> int:
    cmds = {"lab": lab, "test": test, "strip": strip, "html": html, "link": link, "grade": grade}
    if not argv or argv[0] not in cmds:
        print(__doc__)
        return 2
    return cmds[argv[0]](argv[1:])


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
