"""The course map (geomlab.course_map, notebooks/00-course-map.ipynb) and the chapters' navigation links."""
import importlib
import json
import re
from pathlib import Path

import pytest

from geomlab import course_map as cm

ROOT = Path(__file__).resolve().parents[1]
NB = ROOT / "notebooks"


def _cells(path):
    return [("".join(c["source"]), c["cell_type"]) for c in json.loads(path.read_text())["cells"]]


def test_sixteen_chapters_match_the_notebooks():
    chapters = sorted(p.name for p in NB.glob("[0-9][0-9]-*.ipynb") if p.name != cm.INDEX)
    assert [c.file for c in cm.CHAPTERS] == chapters
    assert [c.number for c in cm.CHAPTERS] == list(range(1, 17))
    assert (NB / cm.INDEX).is_file()
    for c in cm.CHAPTERS:
        title = _cells(NB / c.file)[0][0].splitlines()[0]
        # "# Chapter 7 — Smooth surfaces" or "# 9 · Functions on surfaces ..."
        assert re.sub(r"^#\s*(Chapter\s+)?\d+\s*[—·]\s*", "", title).lower() == c.title.lower(), (c.file, title)


def test_generated_cells_are_current():
    assert cm._sync(NB, write=False) == [], "run `python -m geomlab.course_map write notebooks`"


@pytest.mark.parametrize("c", cm.CHAPTERS, ids=lambda c: c.file)
def test_chapter_links_to_its_neighbours(c):
    cells = _cells(NB / c.file)
    head, tail = cells[1][0], cells[-1][0]
    n = c.number
    prev = cm.chapter(n - 1).file if n > 1 else cm.INDEX
    nxt = cm.chapter(n + 1).file if n < 16 else cm.INDEX
    assert head.startswith("**Prerequisites:**") and cells[1][1] == "markdown"
    for r in c.requires:
        assert f"]({cm.chapter(r).file})" in head.split("\n")[0], (n, r)
    nav = head.splitlines()[-1]
    targets = re.findall(r"\]\(([^)]+)\)", nav)
    assert targets == [prev, cm.INDEX, nxt] if n > 1 else targets == [cm.INDEX, cm.INDEX, nxt], targets
    assert "←" in nav and "→" in nav
    assert tail.startswith("**Next:**") and f"]({nxt})" in tail
    assert cm.link_problems(NB / c.file) == []


def test_index_links_resolve_and_reach_every_chapter():
    links = cm.markdown_links(NB / cm.INDEX)
    assert cm.link_problems(NB / cm.INDEX) == []
    assert {c.file for c in cm.CHAPTERS} <= set(links)


def test_link_problems_finds_a_broken_link_but_not_maths(tmp_path):
    p = tmp_path / "x.ipynb"
    p.write_text(json.dumps({"cells": [
        {"cell_type": "markdown", "source": "[a](missing.ipynb) [b](https://e.org) [c](#top) $[0, 1](x)$ `[d](y)`"},
        {"cell_type": "code", "source": "# [e](also-missing.ipynb)"}]}))
    assert cm.markdown_links(p) == ["missing.ipynb"]
    assert cm.link_problems(p) == ["x.ipynb: link to 'missing.ipynb' does not resolve"]


def test_graph_is_acyclic_and_points_backwards():
    order = cm.topological_order()
    assert sorted(order) == list(range(1, 17))
    seen = set()
    for n in order:
        assert set(cm.chapter(n).requires) <= seen
        seen.add(n)
    assert all(r < c.number for c in cm.CHAPTERS for r in c.requires)
    # the prerequisites the course notes make explicit
    for n, r in [(9, 8), (10, 9), (15, 14), (15, 9), (16, 15), (4, 3), (8, 7)]:
        assert r in cm.chapter(n).requires, (n, r)
    L = cm.layers()
    assert all(L[c.number] == 1 + max((L[r] for r in c.requires), default=-1) for c in cm.CHAPTERS)


def test_cycles_and_unknown_prerequisites_are_refused():
    a, b = cm.CHAPTERS[0], cm.CHAPTERS[1]
    cyc = [a.__class__(**{**a.__dict__, "requires": (2,)}), b]
    with pytest.raises(ValueError, match="cycle"):
        cm.topological_order(cyc)
    with pytest.raises(ValueError, match="unknown"):
        cm.topological_order([b])
    for bad in (0, 17, 1.0, True, "3"):
        with pytest.raises(ValueError, match="n: expected a chapter number"):
            cm.chapter(bad)


@pytest.mark.parametrize("c", cm.CHAPTERS, ids=lambda c: c.file)
def test_exercises_and_widgets_exist(c):
    mod = importlib.import_module(f"geomlab.exercises.ch{c.number:02d}")
    names = cm.exercises(c.number)
    assert names and all(callable(getattr(mod, e)) for e in names)
    imports = _cells(NB / c.file)[2][0]             # the chapter's one import cell (after the navigation)
    for w in c.widgets:
        module, cls = w.rsplit(".", 1)
        assert hasattr(importlib.import_module(f"geomlab.widgets.{module}"), cls), w
        assert f"geomlab.widgets.{module}" in imports and cls in imports, (c.file, w)


def test_widgets_agree_with_the_readme_table():
    readme = (ROOT / "README.md").read_text()
    section = readme.split("## Widgets: what you can play with", 1)[1].split("\n## ", 1)[0]
    table = {}
    for line in section.splitlines():
        m = re.match(r"\|\s*(\d+)\s*\|(.*?)\|", line)
        if m:
            table[int(m.group(1))] = tuple(re.findall(r"`([\w.]+)`", m.group(2)))
    assert table == {c.number: c.widgets for c in cm.CHAPTERS if c.widgets}


@pytest.mark.parametrize("c", cm.CHAPTERS, ids=lambda c: c.file)
def test_time_estimates_follow_the_formula(c):
    from geomlab.exercises import chapter_module
    kinds = [e.kind for e in chapter_module(c.number).EXERCISES]      # the registry, imported
    assert sorted(k for _, k, _ in cm.exercise_kinds(c.number)) == sorted(kinds)   # = what the AST reads
    reading, ex = cm.estimate_minutes(NB / c.file, n_warmups=kinds.count("warm-up"), n_core=kinds.count("core"),
                                      n_widgets=len(c.widgets))
    assert ex == c.exercise_time == 10 * kinds.count("warm-up") + 30 * kinds.count("core")
    assert abs(reading - c.reading) <= max(10, 0.2 * reading), (c.file, reading, c.reading)


def test_goals_come_from_the_chapters():
    text = cm.goals_markdown(NB)
    assert text.count("### [Chapter ") == 16
    g9 = cm.notebook_goals(NB / "09-functions-on-surfaces.ipynb")
    assert g9.startswith("**Learning goals.**") and "Laplace" in g9 and not g9.startswith("#")
    assert "References:" not in cm.notebook_goals(NB / "01-shape-representation.ipynb")


def test_index_is_the_first_notebook_and_the_table_lists_every_chapter():
    course = (ROOT / "course.py").read_text()
    assert f'FIRST_NOTEBOOK = "notebooks/{cm.INDEX}"' in course
    table = cm.chapter_table()
    for c in cm.CHAPTERS:
        assert f"]({c.file})" in table
        for e in cm.exercises(c.number):
            assert f"`{e.removeprefix('check_')}`" in table
        for name, kind, points in cm.exercise_kinds(c.number):
            assert (f"**`{name}`** ({points} pt)" if kind == "core" else f"`{name}`") in table


def test_write_inserts_missing_navigation(tmp_path):
    import shutil
    for p in NB.glob("*.ipynb"):
        shutil.copy(p, tmp_path / p.name)
    f = tmp_path / "05-curves.ipynb"
    nb = json.loads(f.read_text())
    del nb["cells"][1]
    nb["cells"][-1]["source"] = "**Next:** stale"
    f.write_text(json.dumps(nb))
    assert cm.main(["check", str(tmp_path)]) == 1
    assert cm.main(["write", str(tmp_path)]) == 0
    assert cm.main(["check", str(tmp_path)]) == 0
    cells = _cells(f)
    assert cells[1][0] == cm.nav_header(5) and cells[-1][0] == cm.nav_footer(5)
    assert cm.main([]) == 2


def test_static_site_links_point_to_pages():
    from geomlab.site import static_copy
    nb = {"metadata": {}, "cells": [{"cell_type": "markdown", "metadata": {},
                                     "source": cm.nav_header(9) + " [x](10-smoothing.ipynb#top) [y](https://a.b/c.ipynb)"}]}
    src = static_copy(nb)["cells"][0]["source"]
    assert "](08-discrete-surfaces.html)" in src and "](00-course-map.html)" in src
    assert "](10-smoothing.html#top)" in src and "](https://a.b/c.ipynb)" in src and ".ipynb)" not in src.replace("c.ipynb)", "")
