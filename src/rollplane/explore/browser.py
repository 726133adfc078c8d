"""Driving the explorer in a real headless Chromium (the browser tests and the benchmark).

One definition of how a page is opened, how a slider is moved and how the time from slider
release to the redrawn plot is measured, shared by ``tests/test_explore_browser.py`` and
``benchmarks/run.py``. Needs Playwright (the ``test`` extra) and a Chromium executable; the
Debian ``chromium`` package is used (Playwright's own browser download is not needed).
"""
from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import time

# Hang guards (the waits below end a test or benchmark that hangs; they are no deadlines: the
# callers compile the kernels first, so a page is ready in seconds)
SERVER_START_GUARD_S = 600.0
PAGE_READY_GUARD_MS = 600_000
UPDATE_GUARD_MS = 120_000

INSTALL_HINT = ("no Chromium found: install Debian's package (apt-get install chromium) or set "
                "ROLLPLANE_CHROMIUM to a Chromium executable; and pip install playwright")


def find_chromium():
    """Path of a Chromium executable (``$ROLLPLANE_CHROMIUM``, ``chromium`` on the PATH,
    ``/usr/bin/chromium``), or None."""
    for candidate in (os.environ.get("ROLLPLANE_CHROMIUM"), shutil.which("chromium"),
                      shutil.which("chromium-browser"), "/usr/bin/chromium"):
        if candidate and os.path.isfile(candidate) and os.access(candidate, os.X_OK):
            return candidate
    return None


class ServerProcess:
    """``rollplane explore --no-browser --port 0`` in a subprocess; ``url`` once it listens."""

    def __init__(self, extra_args=(), timeout=SERVER_START_GUARD_S):
        self.process = subprocess.Popen(
            [sys.executable, "-m", "rollplane", "explore", "--no-browser", "--port", "0",
             *extra_args], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
            env=dict(os.environ, PYTHONUNBUFFERED="1"))
        deadline = time.monotonic() + timeout
        self.output = []
        self.url = None
        while time.monotonic() < deadline:
            line = self.process.stdout.readline()
            if not line:
                break
            self.output.append(line)
            match = re.search(r"serving (http://\S+/)", line)
            if match:
                self.url = match.group(1)
                break
        if self.url is None:
            self.stop()
            raise RuntimeError("the explorer did not start:\n" + "".join(self.output))

    @property
    def pid(self):
        return self.process.pid

    def stop(self):
        """Terminate the server (this process only)."""
        if self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
        if self.process.stdout:
            self.process.stdout.close()


def launch(playwright, executable=None):
    """A headless Chromium (the system executable; ``--no-sandbox`` for root in CI)."""
    return playwright.chromium.launch(executable_path=executable or find_chromium(),
                                      args=["--no-sandbox"], headless=True)


def open_page(browser, url, timeout_ms=PAGE_READY_GUARD_MS):
    """Open the explorer and wait for its first run (the loading screen may come first)."""
    page = browser.new_page(viewport={"width": 1600, "height": 1300})
    page.goto(url)
    page.wait_for_selector("[data-run-count]", timeout=timeout_ms, state="attached")
    return page


def run_count(page):
    """How many runs the page has drawn (0 before the first)."""
    node = page.locator("[data-run-count]")
    if node.count() == 0:
        return 0
    return int(node.first.get_attribute("data-run-count"))


def wait_for_run(page, after, timeout_ms=UPDATE_GUARD_MS):
    """Wait until the page has drawn a run after run number ``after``; returns its number."""
    page.wait_for_function(
        "(n) => { const probe = (root) => { const el = root.querySelector('[data-run-count]');"
        " if (el) return el; for (const e of root.querySelectorAll('*')) { if (e.shadowRoot) {"
        " const f = probe(e.shadowRoot); if (f) return f; } } return null; };"
        " const el = probe(document); return el && Number(el.dataset.runCount) > n; }",
        arg=after, timeout=timeout_ms, polling=100)   # not every frame: the probe walks the page
    return run_count(page)


def peak(page, measure, damper):
    """The signed peak the table shows: (exact value, displayed text)."""
    cell = page.locator(f"[data-peak='{measure}'][data-damper='{damper}']").first
    return float(cell.get_attribute("data-value")), cell.inner_text().strip()


def metric(page, key, damper):
    """A steering test's metric the page shows (``peak_yaw_rate``, ``yaw_ratio_1_75``, ...):
    (exact value or None, displayed text)."""
    cell = page.locator(f"[data-metric='{key}'][data-damper='{damper}']").first
    value = cell.get_attribute("data-value")
    return (float(value) if value else None), cell.inner_text().strip()


def field_text(page, key):
    """The value in a field's text box (``key``: ``speed``, ``A-zeta_c``, ...)."""
    return page.locator(f".rp-input-{key} input").first.input_value()


def type_value(page, key, text):
    """Type a value into a field's text box and press Enter."""
    box = page.locator(f".rp-input-{key} input").first
    box.fill(str(text))
    box.press("Enter")


def drag_slider(page, key, fraction):
    """Drag a field's slider handle to ``fraction`` (0..1) of its track and release it."""
    track = page.locator(f".rp-slider-{key} .noUi-base").first
    handle = page.locator(f".rp-slider-{key} .noUi-handle").first
    box_track = track.bounding_box()
    box_handle = handle.bounding_box()
    y = box_handle["y"] + box_handle["height"] / 2
    page.mouse.move(box_handle["x"] + box_handle["width"] / 2, y)
    page.mouse.down()
    target = box_track["x"] + fraction * box_track["width"]
    page.mouse.move(target, y, steps=4)
    page.mouse.up()


_INSTALL_TIMER = """() => {
  if (window.__rpTimer) return true;
  const doc = Bokeh.documents[0];
  const source = doc.get_model_by_name('history_A');
  window.__rpTimer = {up: [], drawn: []};
  document.addEventListener('pointerup', () => window.__rpTimer.up.push(performance.now()),
                            true);
  source.properties.data.change.connect(() => requestAnimationFrame(() =>
      requestAnimationFrame(() => window.__rpTimer.drawn.push(performance.now()))));
  return true;
}"""


def measure_update_latency(page, key="A-zeta_c", changes=20):
    """Times from slider release to the redrawn time-history plot [ms], over ``changes`` drags.

    The release is the ``pointerup`` event in the page; the redraw is two animation frames after
    BokehJS received the new data of damper A's history source (the frame after the one that
    painted it). Each drag moves the slider to a new value.
    """
    page.evaluate(_INSTALL_TIMER)
    times = []
    fractions = [0.05 + 0.9 * ((7 * k) % changes) / changes for k in range(changes)]
    for fraction in fractions:
        drawn_before = page.evaluate("() => window.__rpTimer.drawn.length")
        drag_slider(page, key, fraction)
        # a cheap condition, polled every 20 ms: the waiting must not load the page it times
        page.wait_for_function("(n) => window.__rpTimer.drawn.length > n", arg=drawn_before,
                               polling=20, timeout=UPDATE_GUARD_MS)
        time.sleep(0.2)   # let the change's other updates (sweep, texts) settle
        up, drawn = page.evaluate("() => [window.__rpTimer.up.at(-1), "
                                  "window.__rpTimer.drawn.at(-1)]")
        times.append(drawn - up)
    return times
