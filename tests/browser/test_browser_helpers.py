"""Unit tests of the browser suite's own helpers (no browser needed)."""
import re

import numpy as np
import pytest

import interactions
from browser_lab import WIDGET_AS_TEXT, chromium_path, notebook_sources


@pytest.mark.parametrize("text, is_widget", [
    ("VBox(children=(Button(description='x', style=ButtonStyle()),))", True),
    ("Renderer(camera=PerspectiveCamera(...), scene=Scene(...))", True),
    ("Canvas(toolbar=Toolbar(toolitems=[...]))", True),
    ("FloatSlider(value=0.5, description='t')", True),
    ("HBox(children=(Dropdown(options=('a',), value='a'),))", True),
    ("(162, 3) float64 (320, 3) int64", False),
    ("TODO arc length: not implemented yet", False),
    ("Pick(face=3, bary=[0.3, 0.3, 0.4], position=[0, 0, 1], vertex=2)", False),
])
def test_widget_as_text_pattern(text, is_widget):
    assert bool(re.search(WIDGET_AS_TEXT, text)) is is_widget


def test_mesh_pixel_is_inside_the_shape():
    img = np.full((60, 80, 3), 255, np.uint8)
    yy, xx = np.mgrid[:60, :80]
    ring = (np.hypot(xx - 40, yy - 30) < 25) & (np.hypot(xx - 40, yy - 30) > 12)   # a torus-like annulus
    img[ring] = [60, 90, 200]
    x, y = interactions._mesh_pixel(img)
    assert ring[int(y), int(x)]                       # never the hole in the middle
    assert interactions._mesh_pixel(np.full((10, 10, 3), 7, np.uint8)) is None


def test_registry_and_sources():
    for name, funcs in interactions.INTERACTIONS.items():
        assert name.endswith(".ipynb") and funcs and all(callable(f) for f in funcs)
    assert interactions.for_notebook("no-such.ipynb") == []
    src = notebook_sources()
    assert any(k.startswith("fixtures/") for k in src)
    assert all(p.suffix == ".ipynb" and p.exists() for p in src.values())


def test_chromium_path_override(monkeypatch, tmp_path):
    fake = tmp_path / "chromium"
    fake.write_text("#!/bin/sh\n")
    fake.chmod(0o755)
    monkeypatch.setenv("GEOMLAB_CHROMIUM", str(fake))
    assert chromium_path() == str(fake)
