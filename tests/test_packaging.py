"""The course as an installed package: the wheel carries the data, the accelerators are optional.

``pip install .`` (what Binder's repo2docker and any Docker image do) must give a
self-contained ``geomlab``: the course data as package data (``geomlab/_data``,
mapped from the top-level ``data/`` by ``hatch_build.py``), found from any
directory with no clone beside it.
"""
from __future__ import annotations

import hashlib
import importlib.util
import json
import os
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

try:                                   # Python 3.11+
    import tomllib
except ModuleNotFoundError:            # pragma: no cover - 3.10
    tomllib = None


def _pyproject():
    if tomllib is None:
        pytest.skip("tomllib needs Python 3.11")
    return tomllib.loads((ROOT / "pyproject.toml").read_text())


def test_accelerators_are_an_optional_extra():
    meta = _pyproject()["project"]
    names = [d.split(">")[0].split("=")[0].split("[")[0].strip().lower() for d in meta["dependencies"]]
    assert "numba" not in names
    accel = " ".join(meta["optional-dependencies"]["accel"])
    assert "numba" in accel


def test_course_installs_the_accelerators_and_runs_every_pass(monkeypatch):
    spec = importlib.util.spec_from_file_location("course_for_packaging", ROOT / "course.py")
    course = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(course)
    installed, calls = [], []
    monkeypatch.setattr(course, "ensure_env", installed.append)
    monkeypatch.setattr(course, "run", lambda *cmd, **kw: calls.append(([str(c) for c in cmd], kw)) or 0)
    assert course.test([]) == 0
    assert "accel" in installed[0].split(",") and "hub" in installed[0].split(",")
    cmds = [" ".join(c) for c, _ in calls]
    assert any("--doctest-modules geomlab tests" in c for c in cmds)
    fb = [(c, kw) for c, kw in calls if "hide_accelerators" in c]
    assert fb and str(ROOT / "tests") in fb[0][1]["env"]["PYTHONPATH"].split(os.pathsep)
    assert "tests/test_fallbacks.py" in fb[0][0]
    assert any("--nbval-lax" in c for c in cmds)
    assert any("geomlab.site build --check" in c for c in cmds)
    installed.clear()
    course.lab([])
    assert installed == ["accel"]


def _sha(path):
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


@pytest.fixture(scope="module")
def wheel(tmp_path_factory):
    """A wheel built from this tree (pip, build isolation: what `pip install .` does), unpacked."""
    tmp = tmp_path_factory.mktemp("wheel")
    out = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--disable-pip-version-check", "-q",
                          "-w", str(tmp / "dist"), str(ROOT)], capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stderr[-3000:]
    (whl,) = (tmp / "dist").glob("geomlab-*.whl")
    site = tmp / "site"
    with zipfile.ZipFile(whl) as z:
        z.extractall(site)
        names = z.namelist()
    return whl, site, names


@pytest.mark.packaging
def test_wheel_carries_the_course_data(wheel):
    _, site, names = wheel
    data = sorted(p.name for p in (ROOT / "data").iterdir() if p.is_file())
    assert data, "data/ is empty"
    for name in data:
        assert f"geomlab/_data/{name}" in names
        assert _sha(site / "geomlab" / "_data" / name) == _sha(ROOT / "data" / name)
    assert not any(n.startswith(("tests/", "notebooks/", "data/")) or "__pycache__" in n for n in names)
    assert "geomlab/viz/snapshot.py" in names and "geomlab/site.py" in names


@pytest.mark.packaging
def test_installed_package_reads_its_data_anywhere(wheel, tmp_path):
    """From a directory with no clone beside it, geomlab.data reads the package data, never the generators."""
    _, site, _ = wheel
    probe = r"""
import json, sys, numpy as np
import geomlab, geomlab.data as d
for name, (f, gen, info) in list(d.GENERATORS.items()):     # a missing file would call the generator: forbid it
    d.GENERATORS[name] = (f, None, info)
out = {"package": geomlab.__file__, "data_dir": str(d.DATA_DIR), "sums": {}}
for name in d.names():
    A, B = d.load(name)
    out["sums"][name] = [float(np.asarray(A, float).sum()), int(np.asarray(B).size)]
print(json.dumps(out))
"""
    env = {k: v for k, v in os.environ.items() if k not in ("GEOMLAB_DATA", "PYTHONPATH")}
    env["PYTHONPATH"] = str(site)
    out = subprocess.run([sys.executable, "-c", probe], cwd=tmp_path, env=env, capture_output=True, text=True,
                         timeout=300)
    assert out.returncode == 0, out.stderr[-3000:]
    got = json.loads(out.stdout.strip().splitlines()[-1])
    assert Path(got["package"]).resolve().is_relative_to(site.resolve())
    assert Path(got["data_dir"]).resolve() == (site / "geomlab" / "_data").resolve()
    from geomlab import data
    for name in data.names():
        A, B = data.load(name)
        assert got["sums"][name][1] == B.size
        assert got["sums"][name][0] == pytest.approx(float(A.sum()), rel=0, abs=1e-9)


@pytest.mark.packaging
def test_installed_package_runs_a_chapter_from_elsewhere(wheel, tmp_path):
    """Chapter 1, copied away from the clone, executes against the installed package (and has its pictures)."""
    _, site, _ = wheel
    nb = tmp_path / "nb" / "01-shape-representation.ipynb"
    nb.parent.mkdir()
    book = json.loads((ROOT / "notebooks" / nb.name).read_text())
    check = (f"import geomlab, geomlab.data, pathlib\n"
             f"assert pathlib.Path(geomlab.__file__).resolve().is_relative_to({str(site.resolve())!r}), geomlab.__file__\n"
             f"assert geomlab.data.DATA_DIR.name == '_data', geomlab.data.DATA_DIR")
    book["cells"].append({"cell_type": "code", "metadata": {}, "execution_count": None, "outputs": [],
                          "source": check})
    nb.write_text(json.dumps(book))
    env = {k: v for k, v in os.environ.items() if k not in ("GEOMLAB_DATA", "PYTHONPATH")}
    env["PYTHONPATH"] = str(site)
    out = subprocess.run([sys.executable, "-m", "geomlab.site", "build", "--check", "--jobs", "1",
                          "--out", str(tmp_path / "out"), str(nb)],
                         cwd=tmp_path, env=env, capture_output=True, text=True, timeout=900)
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    report = json.loads((tmp_path / "out" / "report.json").read_text())
    assert report["views"] >= 1 and report["pictures"] == report["views"]
    assert (tmp_path / "out" / "01-shape-representation.html").stat().st_size > 10_000
