"""Session fixtures for the browser suite: one JupyterLab server and one Chromium page.

Without Chromium (``/usr/bin/chromium``, or ``GEOMLAB_CHROMIUM``) or Playwright
the browser tests are skipped with a message saying so, unless
``GEOMLAB_REQUIRE_BROWSER=1`` (set by ``.ci/run``) turns that into a failure.
"""
from __future__ import annotations

import os

import pytest

from browser_lab import Lab, LabServer, broken_sources, chromium_path, notebook_sources


def pytest_configure(config):
    config.addinivalue_line("markers", "browser: runs notebooks in JupyterLab in Chromium (tests/browser)")


def pytest_collection_modifyitems(config, items):
    for item in items:
        if "tests/browser/" in str(item.fspath).replace(os.sep, "/"):
            item.add_marker(pytest.mark.browser)


def pytest_collection_finish(session):
    """Remember the order in which the notebooks will run (after -k/-m selection)."""
    order = [item.callspec.params["rel"] for item in session.items
             if hasattr(item, "callspec") and "rel" in item.callspec.params]
    session.config._geomlab_notebook_order = order


def _unavailable(reason: str):
    if os.environ.get("GEOMLAB_REQUIRE_BROWSER") == "1":
        pytest.fail(f"browser tests required (GEOMLAB_REQUIRE_BROWSER=1) but {reason}", pytrace=False)
    pytest.skip(f"browser tests skipped: {reason} (install Debian's chromium: "
                "`apt-get install chromium`; set GEOMLAB_REQUIRE_BROWSER=1 to make this an error)")


@pytest.fixture(scope="session")
def notebook_order(request) -> list[str]:
    return getattr(request.config, "_geomlab_notebook_order", sorted(notebook_sources()))


@pytest.fixture(scope="session")
def lab(notebook_order):
    chromium = chromium_path()
    if chromium is None:
        _unavailable("no Chromium at /usr/bin/chromium (or $GEOMLAB_CHROMIUM)")
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        _unavailable("the Python package 'playwright' is not installed (pip install -e '.[test]')")
    server = LabServer({**notebook_sources(), **broken_sources()})
    try:
        if notebook_order:
            server.prestart(notebook_order[0])
        browser = Lab(server, chromium)
        try:
            yield browser
        finally:
            browser.close()
    finally:
        server.stop()
