"""JupyterLab + Chromium (Playwright) machinery for the browser test suite.

* :class:`LabServer` starts ``jupyter lab`` on 127.0.0.1 (free port, random
  token, temporary root/settings/workspace dirs, notebook ``windowingMode``
  ``none``) and stops it by its pid.
* :class:`Lab` is one Chromium page showing that server; ``open(path)``
  returns a :class:`NotebookSession` that runs all cells, checks what a
  student would see (widget errors, widgets shown as text, blank 3D canvases,
  console errors) and drives real mouse interactions.
* ``session.python(code)`` executes code in the notebook's own kernel (not as
  a cell) and returns its stdout, so a test can read the Python-side state a
  front-end event changed.

The notebooks are always run from a temporary copy: JupyterLab autosaves
outputs that refer to dead widget models.
"""
from __future__ import annotations

import json
import os
import re
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request
from io import BytesIO
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
SCREENSHOTS = REPO / "screenshots"
FIXTURES = REPO / "tests" / "browser" / "fixtures"
BROKEN_FIXTURES = REPO / "tests" / "browser" / "fixtures_broken"


def notebook_sources() -> dict[str, Path]:
    """Every notebook the render test runs, keyed by its path relative to the lab root:
    ``notebooks/*.ipynb`` (picked up automatically) and the suite's own fixtures."""
    nbs = {f"notebooks/{p.name}": p for p in sorted((REPO / "notebooks").glob("*.ipynb"))}
    nbs.update({f"fixtures/{p.name}": p for p in sorted(FIXTURES.glob("*.ipynb"))})
    return nbs


def broken_sources() -> dict[str, Path]:
    """Deliberately broken notebooks: the checks must catch what is wrong in them."""
    return {f"broken/{p.name}": p for p in sorted(BROKEN_FIXTURES.glob("*.ipynb"))}

CHROMIUM_FLAGS = [
    "--headless=new", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
    "--disable-dev-shm-usage", "--use-gl=angle", "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",
]
# console messages that mean a widget did not work
CONSOLE_ERRORS = ("Failed to load model class", "is not registered", "Error creating WebGL context",
                  "Could not create a WebGL context", "Class jupyter")
# the text/plain repr of an ipywidget that was shown without the widget manager
WIDGET_AS_TEXT = r"^\s*(VBox|HBox|Box|GridBox|Tab|Accordion|Renderer|Canvas|Output|Play|Button|Checkbox|" \
                 r"\w*Slider|\w*Text|Dropdown|ToggleButtons?|Label|HTML|Image|AppLayout|" \
                 r"TwoByTwoLayout|\w+Widget|\w+View)\((children|layout|value|description|figure|" \
                 r"toolbar|options|camera|scene|_dom_classes|index)="

SETTINGS = {
    "@jupyterlab/notebook-extension/tracker.jupyterlab-settings": {"windowingMode": "none"},
    "@jupyterlab/docmanager-extension/plugin.jupyterlab-settings": {"autosave": False},
    "@jupyterlab/apputils-extension/notification.jupyterlab-settings":
        {"fetchNews": "false", "checkForUpdates": False},
    "@jupyterlab/apputils-extension/announcements.jupyterlab-settings": {"fetchNews": "false"},
}


def chromium_path() -> str | None:
    """Debian's Chromium (``GEOMLAB_CHROMIUM`` overrides), or None if absent."""
    for cand in (os.environ.get("GEOMLAB_CHROMIUM"), "/usr/bin/chromium", shutil.which("chromium"),
                 shutil.which("chromium-browser")):
        if cand and os.path.isfile(cand) and os.access(cand, os.X_OK):
            return cand
    return None


def _die_with_parent():
    """In the child: get SIGTERM if the test process dies (even by SIGKILL), Linux only."""
    try:
        import ctypes
        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGTERM)   # PR_SET_PDEATHSIG
    except Exception:
        pass


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


# --------------------------------------------------------------------------- the server
class LabServer:
    """A JupyterLab server on a temporary copy of the repository's notebooks."""

    def __init__(self, sources: dict[str, Path]):
        self.tmp = Path(tempfile.mkdtemp(prefix="geomlab-browser-"))
        self.root = self.tmp / "root"
        self.root.mkdir()
        for sub in ("data",):                      # notebooks may read ../data
            if (REPO / sub).is_dir():
                os.symlink(REPO / sub, self.root / sub)
        self.paths = {}
        for rel, src in sources.items():           # rel: "notebooks/01-x.ipynb"
            dst = self.root / rel
            dst.parent.mkdir(parents=True, exist_ok=True)
            nb = json.loads(src.read_text(encoding="utf-8"))
            nb.setdefault("metadata", {})["kernelspec"] = {
                "name": "python3", "display_name": "Python 3 (ipykernel)", "language": "python"}
            dst.write_text(json.dumps(nb), encoding="utf-8")
            self.paths[rel] = dst
        settings = self.tmp / "settings"
        for name, value in SETTINGS.items():
            f = settings / name
            f.parent.mkdir(parents=True, exist_ok=True)
            f.write_text(json.dumps(value))
        self.port = free_port()
        self.token = secrets.token_hex(16)
        self.url = f"http://127.0.0.1:{self.port}"
        self.log_path = self.tmp / "lab.log"
        env = {k: v for k, v in os.environ.items() if k not in ("MPLBACKEND", "JUPYTER_TOKEN")}
        env.update({
            "JUPYTERLAB_SETTINGS_DIR": str(settings),
            "JUPYTERLAB_WORKSPACES_DIR": str(self.tmp / "workspaces"),
            "JUPYTER_CONFIG_DIR": str(self.tmp / "config"),
            "JUPYTER_RUNTIME_DIR": str(self.tmp / "runtime"),
            "IPYTHONDIR": str(self.tmp / "ipython"),
            "PYTHONPATH": os.pathsep.join([str(REPO)] + ([env["PYTHONPATH"]] if env.get("PYTHONPATH") else [])),
            "PYDEVD_DISABLE_FILE_VALIDATION": "1",
        })
        cmd = [sys.executable, "-m", "jupyter", "lab", "--no-browser",
               "--ServerApp.ip=127.0.0.1", f"--ServerApp.port={self.port}", "--ServerApp.port_retries=0",
               f"--IdentityProvider.token={self.token}", f"--ServerApp.root_dir={self.root}",
               "--LabApp.expose_app_in_browser=True", "--LabApp.news_url=None",
               "--ServerApp.open_browser=False"]
        if hasattr(os, "geteuid") and os.geteuid() == 0:
            cmd.append("--allow-root")
        self._log = open(self.log_path, "wb")
        self.proc = subprocess.Popen(cmd, cwd=self.root, env=env, stdout=self._log, stderr=subprocess.STDOUT,
                                     stdin=subprocess.DEVNULL, start_new_session=True,
                                     preexec_fn=_die_with_parent if sys.platform.startswith("linux") else None)
        self.pid = self.proc.pid
        try:
            self._wait_ready()
        except BaseException:
            self.stop()
            raise

    def log_tail(self, n=3000) -> str:
        try:
            return self.log_path.read_text(errors="replace")[-n:]
        except OSError:
            return ""

    def _wait_ready(self, timeout=90.0):
        t0 = time.time()
        while time.time() - t0 < timeout:
            if self.proc.poll() is not None:
                raise RuntimeError(f"jupyter lab exited with code {self.proc.returncode}:\n{self.log_tail()}")
            try:
                with urllib.request.urlopen(f"{self.url}/api/status?token={self.token}", timeout=2) as r:
                    if r.status == 200:
                        return
            except OSError:
                pass
            time.sleep(0.3)
        raise RuntimeError(f"jupyter lab did not answer within {timeout:.0f} s:\n{self.log_tail()}")

    def prestart(self, rel_path: str) -> None:
        """Start the kernel of notebook ``rel_path`` now (REST session), so opening it is quick."""
        body = json.dumps({"path": rel_path, "name": Path(rel_path).name, "type": "notebook",
                           "kernel": {"name": "python3"}}).encode()
        req = urllib.request.Request(f"{self.url}/api/sessions", data=body, method="POST",
                                     headers={"Authorization": f"token {self.token}",
                                              "Content-Type": "application/json"})
        try:
            urllib.request.urlopen(req, timeout=10).close()
        except OSError:
            pass    # only an optimisation

    def stop(self):
        """Stop the server (SIGTERM, then SIGKILL to its process group) and delete the temp dir."""
        if self.proc.poll() is None:
            try:
                self.proc.send_signal(signal.SIGTERM)   # lab shuts its kernels down
                self.proc.wait(timeout=15)
            except subprocess.TimeoutExpired:
                pass
        # kernels and anything else the server started share its process group (= its pid)
        try:
            os.killpg(self.pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError, OSError):
            pass
        try:
            self.proc.wait(timeout=5)
        except subprocess.TimeoutExpired:
            pass
        self._log.close()
        shutil.rmtree(self.tmp, ignore_errors=True)


# --------------------------------------------------------------------------- the browser page
_TIMEOUT = """const withTimeout = (p, ms, what) => Promise.race([p, new Promise((_, reject) =>
      setTimeout(() => reject(new Error(what + ' did not finish within ' + ms / 1000 + ' s')), ms))]);"""

_JS_OPEN = """async ({path}) => {
  """ + _TIMEOUT + """
  const app = window.jupyterapp;
  await withTimeout(app.serviceManager.sessions.refreshRunning(), 20000, 'listing sessions');
  const panel = await withTimeout(app.commands.execute('docmanager:open',
      {path, factory: 'Notebook', kernel: {name: 'python3'}}), 60000, 'opening ' + path);
  await withTimeout(panel.context.ready, 60000, 'loading ' + path);
  await withTimeout(panel.sessionContext.ready, 60000, 'the session of ' + path);
  app.shell.activateById(panel.id);
  window.__geomlab_panel = panel;
  let t0 = Date.now();
  while (!(panel.sessionContext.session && panel.sessionContext.session.kernel &&
           panel.sessionContext.session.kernel.connectionStatus === 'connected' &&
           panel.sessionContext.session.kernel.status === 'idle')) {
    if (Date.now() - t0 > 60000) throw new Error('kernel did not start within 60 s');
    await new Promise(r => setTimeout(r, 100));
  }
  return panel.id;
}"""

_JS_RUN_ALL = """async ({timeout}) => {
  """ + _TIMEOUT + """
  const app = window.jupyterapp, panel = window.__geomlab_panel;
  app.shell.activateById(panel.id);
  const t0 = Date.now();
  try { await withTimeout(app.commands.execute('notebook:run-all-cells'), timeout, 'run all'); }
  catch (e) { return {timeout: true, seconds: (Date.now() - t0) / 1000}; }
  const kernel = () => panel.sessionContext.session.kernel;
  const busy = () => panel.content.widgets.some(c => c.model.type === 'code' &&
      (c.promptNode && c.promptNode.textContent.includes('*')));
  while (busy() || kernel().status !== 'idle') {
    if (Date.now() - t0 > timeout) return {timeout: true, seconds: (Date.now() - t0) / 1000};
    await new Promise(r => setTimeout(r, 100));
  }
  const cells = panel.content.widgets.map((c, i) => {
    const m = c.model;
    if (m.type !== 'code') return null;
    const outs = m.outputs.toJSON();
    const err = outs.find(o => o.output_type === 'error');
    return {index: i, count: m.executionCount, empty: m.sharedModel.getSource().trim() === '',
            error: err ? (err.ename + ': ' + err.evalue + '\\n' + (err.traceback || []).join('\\n')) : null,
            n_widgets: outs.filter(o => o.data && o.data['application/vnd.jupyter.widget-view+json']).length};
  }).filter(c => c !== null);
  return {timeout: false, seconds: (Date.now() - t0) / 1000, cells};
}"""

_JS_PYTHON = """async ({code}) => {
  """ + _TIMEOUT + """
  const kernel = window.__geomlab_panel.sessionContext.session.kernel;
  const fut = kernel.requestExecute({code, silent: false, store_history: false});
  let out = '', err = null;
  fut.onIOPub = (msg) => {
    const t = msg.header.msg_type;
    if (t === 'stream') out += msg.content.text;
    else if (t === 'error') err = msg.content.ename + ': ' + msg.content.evalue + '\\n' +
                                  msg.content.traceback.join('\\n');
  };
  try { await withTimeout(fut.done, 60000, 'probe code'); }
  catch (e) { return {out, err: String(e)}; }
  return {out, err};
}"""

_JS_RENDER_REPORT = """({pattern}) => {
  const node = window.__geomlab_panel.content.node;
  const re = new RegExp(pattern);
  const W = '.jupyter-widgets, .jupyter-widget';
  const outs = [...node.querySelectorAll('.jp-OutputArea-output')];
  const errors = [...node.querySelectorAll('.jupyter-widgets-error-widget')].map(e => e.textContent.slice(0, 300));
  const asText = outs.filter(e => !e.querySelector(W) && re.test(e.textContent))
                     .map(e => e.textContent.slice(0, 200));
  const widgetOuts = outs.filter(e => e.querySelector(W));
  const loading = outs.filter(e => !e.querySelector(W) && e.textContent.includes('Loading widget')).length;
  return {errors, asText, n_widget_outputs: widgetOuts.length, loading, unrendered: 0,
          n_threejs: node.querySelectorAll('.jupyter-threejs').length,
          n_mpl: node.querySelectorAll('.jupyter-matplotlib').length};
}"""

# pixel statistics of every pythreejs view (live <canvas> or frozen <img>) and ipympl figure
_JS_CANVAS_STATS = """() => {
  const node = window.__geomlab_panel.content.node;
  const stats = (src, W, H) => {
    const cv = document.createElement('canvas'); cv.width = W; cv.height = H;
    const ctx = cv.getContext('2d'); ctx.drawImage(src, 0, 0, W, H);
    const d = ctx.getImageData(0, 0, W, H).data;
    let n = 0, s = 0, s2 = 0;
    for (let k = 0; k < d.length; k += 4 * 7) {
      const y = d[k + 3] === 0 ? 255 : 0.299 * d[k] + 0.587 * d[k + 1] + 0.114 * d[k + 2];
      n++; s += y; s2 += y * y;
    }
    const mean = s / n;
    return {std: Math.sqrt(Math.max(s2 / n - mean * mean, 0)), mean};
  };
  const three = [...node.querySelectorAll('.jupyter-threejs')].map((el, i) => {
    const c = el.querySelector('canvas'), img = el.querySelector('img');
    const src = c || img;
    if (!src) return {kind: '3d', index: i, state: 'empty', std: 0};
    const W = c ? c.width : img.naturalWidth, H = c ? c.height : img.naturalHeight;
    if (!W || !H) return {kind: '3d', index: i, state: c ? 'live' : 'frozen', std: 0, w: W, h: H};
    return {kind: '3d', index: i, state: c ? 'live' : 'frozen', w: W, h: H, ...stats(src, W, H)};
  });
  const mpl = [...node.querySelectorAll('.jupyter-matplotlib')].map((el, i) => {
    const c = el.querySelector('.jupyter-matplotlib-canvas-div canvas') || el.querySelector('canvas');
    if (!c || !c.width || !c.height) return {kind: '2d', index: i, state: 'empty', std: 0};
    return {kind: '2d', index: i, state: 'live', w: c.width, h: c.height, ...stats(c, c.width, c.height)};
  });
  return three.concat(mpl);
}"""

_JS_CLOSE = """async () => {
  const panel = window.__geomlab_panel;
  if (!panel) return;
  const session = panel.sessionContext.session;
  panel.dispose();                         // removes the views: WebGL contexts go back to the pool
  window.__geomlab_panel = null;
  if (session) session.shutdown().catch(() => {});   // the kernel stops in the background
}"""


class Lab:
    """One Chromium page showing JupyterLab; opens notebooks one after another."""

    def __init__(self, server: LabServer, chromium: str):
        from playwright.sync_api import sync_playwright

        self.server = server
        self.user_data = Path(tempfile.mkdtemp(prefix="geomlab-chromium-"))
        self._pw = sync_playwright().start()
        try:
            self.context = self._pw.chromium.launch_persistent_context(
                str(self.user_data), executable_path=chromium, headless=True, args=CHROMIUM_FLAGS,
                viewport={"width": 1280, "height": 1000}, device_scale_factor=1)
            self.page = self.context.pages[0] if self.context.pages else self.context.new_page()
            self.page.set_default_timeout(30_000)
            self.console: list[tuple[str, str]] = []
            self.page.on("console", lambda m: self.console.append((m.type, m.text)))
            self.page.on("pageerror", lambda e: self.console.append(("pageerror", str(e))))
            self.page.goto(f"{server.url}/lab?token={server.token}", wait_until="domcontentloaded")
            self.page.wait_for_function("() => window.jupyterapp && window.jupyterapp.commands"
                                        " && document.querySelector('#jp-main-dock-panel')", timeout=60_000)
            self.page.evaluate("async () => { await window.jupyterapp.restored;"
                               " window.jupyterapp.shell.collapseLeft(); }")
        except BaseException:
            self.close()
            raise

    def open(self, rel_path: str, *, timeout: float = 120.0) -> "NotebookSession":
        return NotebookSession(self, rel_path, timeout=timeout)

    def close(self):
        try:
            self.context.close()
        except Exception:
            pass
        try:
            self._pw.stop()
        except Exception:
            pass
        shutil.rmtree(self.user_data, ignore_errors=True)


class NotebookSession:
    """An open notebook in the page: run, inspect, interact, probe its kernel."""

    def __init__(self, lab: Lab, rel_path: str, *, timeout: float):
        self.lab, self.page, self.path = lab, lab.page, rel_path
        self.name = Path(rel_path).name
        self.timeout = timeout
        self._console_start = len(lab.console)
        self.page.evaluate(_JS_OPEN, {"path": rel_path})
        self.run_report = None
        self.focus = None          # the element an interaction used last (for a screenshot)

    # ----------------------------------------------------------------- context manager
    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self):
        try:
            self.page.evaluate(_JS_CLOSE)
        except Exception:
            pass

    # ----------------------------------------------------------------- running
    def run_all(self) -> dict:
        """Run all cells and wait until every one has finished; returns the per-cell report."""
        rep = self.page.evaluate(_JS_RUN_ALL, {"timeout": self.timeout * 1000})
        self.run_report = rep
        return rep

    def execution_problems(self) -> list[str]:
        rep = self.run_report
        if rep["timeout"]:
            return [f"{self.name}: cells still running after {rep['seconds']:.0f} s"]
        probs = []
        for c in rep["cells"]:
            if c["error"]:
                err = re.sub(r"\x1b\[[0-9;]*m", "", c["error"])
                probs.append(f"{self.name}: cell {c['index']} raised {err[-2500:]}")
                break
            if c["count"] is None and not c["empty"]:
                probs.append(f"{self.name}: cell {c['index']} was not executed")
                break
        return probs

    def python(self, code: str) -> str:
        """Execute ``code`` in this notebook's kernel (not as a cell); return stdout."""
        res = self.page.evaluate(_JS_PYTHON, {"code": code})
        if res["err"]:
            raise AssertionError(f"probe code failed in the kernel of {self.name}:\n{res['err']}\n--- code:\n{code}")
        return res["out"]

    def python_json(self, code: str):
        out = self.python(code).strip().splitlines()
        if not out:
            raise AssertionError(f"probe printed nothing:\n{code}")
        return json.loads(out[-1])

    def console_messages(self) -> list[tuple[str, str]]:
        return self.lab.console[self._console_start:]

    # ----------------------------------------------------------------- render checks
    def render_report(self) -> dict:
        return self.page.evaluate(_JS_RENDER_REPORT, {"pattern": WIDGET_AS_TEXT})

    def wait_widgets_rendered(self, timeout=20.0) -> dict:
        t0 = time.time()
        while True:
            rep = self.render_report()
            if (rep["loading"] == 0 and rep["unrendered"] == 0) or time.time() - t0 > timeout:
                return rep
            time.sleep(0.25)

    def canvas_stats(self) -> list[dict]:
        return self.page.evaluate(_JS_CANVAS_STATS)

    def threejs(self, index: int):
        return self.page.locator(f"{self._panel_sel} .jupyter-threejs").nth(index)

    @property
    def _panel_sel(self) -> str:
        return ".jp-NotebookPanel:not(.lm-mod-hidden)"

    def revive(self, locator):
        """Hover a pythreejs view so that it takes a live WebGL context (frozen views are images)."""
        locator.scroll_into_view_if_needed()
        box = locator.bounding_box()
        self.page.mouse.move(box["x"] + 5, box["y"] + 5)
        self.page.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2, steps=3)
        for _ in range(40):
            if locator.locator("canvas").count() > 0:
                break
            time.sleep(0.05)
        time.sleep(0.3)   # a frame or two

    def blank_canvas_problems(self, *, min_std=2.0, wait=10.0, revive_wait=5.0) -> list[str]:
        """Every pythreejs view and ipympl figure must show something (luminance std > ``min_std``).

        Live canvases are measured directly (polling up to ``wait`` seconds, as
        images arrive asynchronously); a 3D view frozen into an image by the
        8-context limit of pythreejs is revived by hovering it and re-measured.
        """
        t0 = time.time()
        stats = self.canvas_stats()
        while any(s["state"] == "empty" or (s["state"] == "live" and s["std"] <= min_std) for s in stats) \
                and time.time() - t0 < wait:
            time.sleep(0.4)
            stats = self.canvas_stats()
        probs = []
        for s in stats:
            if s["std"] > min_std:
                continue
            if s["kind"] == "2d":
                probs.append(f"{self.name}: matplotlib figure #{s['index']} is blank "
                             f"({s.get('w')}x{s.get('h')} px, luminance std {s['std']:.2f})")
                continue
            loc = self.threejs(s["index"])
            self.revive(loc)
            t1 = time.time()
            while True:
                s2 = [x for x in self.canvas_stats() if x["kind"] == "3d"][s["index"]]
                if s2["std"] > min_std or time.time() - t1 > revive_wait:
                    break
                time.sleep(0.3)
            if s2["std"] <= min_std:
                probs.append(f"{self.name}: 3D view #{s['index']} is blank ({s2['state']}, "
                             f"{s2.get('w')}x{s2.get('h')} px, luminance std {s2['std']:.2f})")
        return probs

    def render_problems(self, *, wait=10.0) -> list[str]:
        """Everything wrong with what the notebook shows (empty list if it looks right)."""
        rep = self.wait_widgets_rendered(timeout=2 * wait)
        probs = [f"{self.name}: widget error: {' '.join(e.split())}" for e in rep["errors"]]
        probs += [f"{self.name}: widget rendered as plain text: {t!r}" for t in rep["asText"]]
        if rep["loading"] or rep["unrendered"]:
            probs.append(f"{self.name}: {rep['loading'] + rep['unrendered']} widget output(s) never rendered")
        expected = sum(c["n_widgets"] for c in self.run_report["cells"])
        if rep["n_widget_outputs"] < expected:
            probs.append(f"{self.name}: {expected} widget outputs in the notebook, "
                         f"{rep['n_widget_outputs']} shown as widgets")
        for typ, text in self.console_messages():
            if any(k in text for k in CONSOLE_ERRORS):
                probs.append(f"{self.name}: console {typ}: {text[:300]}")
        probs += self.blank_canvas_problems(wait=wait, revive_wait=wait / 2)
        return probs

    # ----------------------------------------------------------------- screenshots
    _JS_SCROLLER = """() => {
      const node = window.__geomlab_panel.content.node;
      const cands = [node, ...node.querySelectorAll('.jp-WindowedPanel-outer')];
      return cands.map(e => e.scrollHeight).reduce((a, b) => Math.max(a, b), 0);
    }"""

    def screenshot(self, path: Path, *, max_height=12000):
        """Save a screenshot of the notebook to ``path``.

        By default the viewport is scrolled to the first widget output (quick);
        with ``GEOMLAB_FULL_SCREENSHOTS=1`` the viewport is made as tall as the
        whole notebook (slower on long notebooks).
        """
        path.parent.mkdir(parents=True, exist_ok=True)
        if os.environ.get("GEOMLAB_FULL_SCREENSHOTS") != "1":
            self.page.evaluate("""() => { const n = window.__geomlab_panel.content.node;
                const w = n.querySelector('.jupyter-threejs, .jupyter-matplotlib, .jp-OutputArea-output .jupyter-widgets');
                if (w) w.closest('.jp-Cell').scrollIntoView({block: 'start'}); }""")
            self.page.wait_for_timeout(150)
            self.page.screenshot(path=str(path))
            return
        vp = self.page.viewport_size
        h = self.page.evaluate(self._JS_SCROLLER)
        self.page.set_viewport_size({"width": vp["width"], "height": int(min(max(h + 200, vp["height"]), max_height))})
        try:
            self.page.evaluate("""() => { const n = window.__geomlab_panel.content.node;
                for (const e of [n, ...n.querySelectorAll('.jp-WindowedPanel-outer')]) e.scrollTop = 0; }""")
            self.page.wait_for_timeout(400)
            self.page.screenshot(path=str(path))
        finally:
            self.page.set_viewport_size(vp)

    def screenshot_focus(self, path: Path) -> bool:
        """Screenshot of the viewport with the cell of the last interacted element at the top."""
        if self.focus is None:
            return False
        try:
            self.focus.evaluate("e => (e.closest('.jp-Cell') || e).scrollIntoView({block: 'start'})")
            self.page.wait_for_timeout(200)
            self.page.screenshot(path=str(path))
            return True
        except Exception:
            return False

    def element_image(self, locator) -> np.ndarray:
        """RGB pixels (h, w, 3) uint8 of an element as shown on screen."""
        from PIL import Image
        png = locator.screenshot()
        return np.asarray(Image.open(BytesIO(png)).convert("RGB"))
