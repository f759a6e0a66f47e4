"""Every notebook, run in JupyterLab in a real Chromium, looks right and reacts to the mouse.

nbval proves the Python side executes; this suite checks what a student sees:
no widget error boxes, no widget shown as text (``VBox(children=...)``), no
blank three.js canvas, no widget console errors, and that real mouse events
(double-click pick, slider drag, figure drag; ``interactions.py``) reach the
kernel and change the state they should.  Each notebook is run from a
temporary copy; a screenshot of each is saved to ``screenshots/<name>.png``.
"""
from __future__ import annotations

import time

import pytest

import interactions
from browser_lab import SCREENSHOTS, broken_sources, notebook_sources

SOURCES = notebook_sources()
ORDER = sorted(SOURCES)


@pytest.mark.parametrize("rel", ORDER, ids=lambda r: r.split("/")[-1].removesuffix(".ipynb"))
def test_notebook_in_browser(lab, notebook_order, rel):
    t0 = time.time()
    name = rel.split("/")[-1]
    stem = name.removesuffix(".ipynb")
    times = {}
    with lab.open(rel) as nb:
        times["open"] = time.time() - t0
        nxt = notebook_order.index(rel) + 1 if rel in notebook_order else len(notebook_order)
        if nxt < len(notebook_order):
            lab.server.prestart(notebook_order[nxt])      # the next notebook's kernel starts meanwhile
        nb.run_all()
        times["run"] = time.time() - t0 - sum(times.values())
        problems = nb.execution_problems()
        if problems:
            nb.screenshot(SCREENSHOTS / f"{stem}.png")
            pytest.fail("\n".join(problems), pytrace=False)
        problems += nb.render_problems()
        times["checks"] = time.time() - t0 - sum(times.values())
        nb.screenshot(SCREENSHOTS / f"{stem}.png")
        times["screenshot"] = time.time() - t0 - sum(times.values())
        for interaction in interactions.for_notebook(name):
            try:
                interaction(nb)
            except Exception as exc:       # an assertion, or a Playwright timeout: report and go on
                kind = "" if isinstance(exc, AssertionError) else f"{type(exc).__name__}: "
                problems.append(f"{name}: interaction '{interaction.__name__}' failed: {kind}{exc}")
        nb.screenshot_focus(SCREENSHOTS / f"{stem}-widget.png")
        times["interactions"] = time.time() - t0 - sum(times.values())
    times["close"] = time.time() - t0 - sum(times.values())
    print(f"{name}: {time.time() - t0:.1f} s (" + ", ".join(f"{k} {v:.1f}" for k, v in times.items()) + ")")
    assert not problems, "\n".join(problems)


def test_every_notebook_with_a_widget_has_an_interaction():
    """A notebook that builds a widget (geomlab.widgets) gets a registered mouse interaction."""
    import json
    missing = []
    for rel, path in SOURCES.items():
        if not rel.startswith("notebooks/"):
            continue
        src = "\n".join("".join(c["source"]) for c in json.loads(path.read_text())["cells"]
                        if c["cell_type"] == "code")
        if "geomlab.widgets" in src or "from geomlab import widgets" in src:
            if not interactions.for_notebook(path.name):
                missing.append(path.name)
    assert not missing, f"notebooks with widgets but no browser interaction in interactions.py: {missing}"


def test_checks_catch_broken_widgets(lab):
    """The render checks can fail: each defect of the broken fixture is reported."""
    (rel,) = broken_sources()
    with lab.open(rel) as nb:
        nb.run_all()
        assert not nb.execution_problems()
        probs = "\n".join(nb.render_problems(wait=3.0))
    assert "widget error" in probs or "Failed to load model class" in probs, probs
    assert "widget rendered as plain text" in probs and "VBox(children=" in probs, probs
    assert "3D view #0 is blank" in probs, probs
    assert "matplotlib figure #0 is blank" in probs, probs
