"""Committed notebooks carry no outputs, execution counts or widget state, and stay small.

Fix a failure with ``python3 course.py strip`` (= ``python -m geomlab.notebook_tools strip notebooks``).
"""
import json
from pathlib import Path

import pytest

from geomlab.notebook_tools import MAX_BYTES, main, notebook_files, notebook_violations, strip_notebook

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
FIXTURES = sorted((ROOT / "tests" / "browser").glob("fixtures*/*.ipynb"))


@pytest.mark.parametrize("path", NOTEBOOKS + FIXTURES, ids=lambda p: p.name)
def test_notebook_is_clean(path):
    import nbformat
    nb = nbformat.read(path, as_version=nbformat.NO_CONVERT)
    assert nb.nbformat == 4, f"{path.name}: nbformat {nb.nbformat}; expected 4"
    nbformat.validate(nb)
    assert path.stat().st_size < MAX_BYTES, f"{path.name}: {path.stat().st_size} bytes >= {MAX_BYTES}"
    assert notebook_violations(path) == [], "run `python3 course.py strip`"


def _dirty():
    return {"nbformat": 4, "nbformat_minor": 5,
            "metadata": {"widgets": {"application/vnd.jupyter.widget-state+json": {"state": {}}},
                         "kernelspec": {"name": "python3", "display_name": "Python 3", "language": "python"}},
            "cells": [{"cell_type": "code", "id": "c1", "source": "x = 1\nx", "execution_count": 7,
                       "metadata": {"execution": {"iopub.status.busy": "t"}, "scrolled": True},
                       "outputs": [{"output_type": "execute_result", "execution_count": 7,
                                    "data": {"text/plain": "1"}, "metadata": {}}]},
                      {"cell_type": "markdown", "id": "m1", "source": "# t", "metadata": {}}]}


def test_check_finds_every_violation(tmp_path):
    p = tmp_path / "dirty.ipynb"
    p.write_text(json.dumps(_dirty()))
    probs = notebook_violations(p)
    text = "\n".join(probs)
    assert "widget state" in text and "1 output(s)" in text and "execution_count 7" in text
    big = tmp_path / "big.ipynb"
    nb = strip_notebook(_dirty())
    nb["cells"][1]["source"] = "x" * MAX_BYTES
    big.write_text(json.dumps(nb))
    assert any("bytes" in q for q in notebook_violations(big))
    bad = tmp_path / "bad.ipynb"
    bad.write_text("{not json")
    assert "not valid JSON" in notebook_violations(bad)[0]
    assert main(["check", str(tmp_path)]) == 1


def test_strip_cleans_and_keeps_content(tmp_path, capsys):
    p = tmp_path / "sub" / "dirty.ipynb"
    p.parent.mkdir()
    p.write_text(json.dumps(_dirty()))
    assert main(["strip", str(tmp_path)]) == 0
    assert "stripped" in capsys.readouterr().out
    assert notebook_violations(p) == []
    nb = json.loads(p.read_text())
    assert nb["cells"][0]["source"] == "x = 1\nx" and nb["cells"][1]["source"] == "# t"
    assert nb["metadata"]["kernelspec"]["name"] == "python3"
    assert "execution" not in nb["cells"][0]["metadata"]
    before = p.read_text()
    main(["strip", str(p)])                  # idempotent: a clean notebook is not rewritten
    assert p.read_text() == before
    assert main(["check", str(p)]) == 0


def test_cli_errors(tmp_path):
    assert main([]) == 2
    assert main(["frobnicate", "x"]) == 2
    assert main(["check", str(tmp_path / "missing.ipynb")]) == 2
    (tmp_path / ".ipynb_checkpoints").mkdir()
    (tmp_path / ".ipynb_checkpoints" / "a-checkpoint.ipynb").write_text("{}")
    assert notebook_files(tmp_path) == []
