"""The explorer in a real headless Chromium (Playwright driving Debian's ``chromium``).

One server (``rollplane explore --no-browser --port 0`` in a subprocess) serves every test; each
test opens its own page (its own Bokeh session). The values the page shows are compared with the
public API (``rollplane.simulate``) run here, not with numbers of our own. Skipped, with how to
install one, when no Chromium or no Playwright is available.
"""
from __future__ import annotations

import time

import pytest

import rollplane

pytest.importorskip("panel")
sync_api = pytest.importorskip(
    "playwright.sync_api", reason="Playwright is missing: pip install playwright (the test extra)")

from rollplane.explore import browser as rb  # noqa: E402

CHROMIUM = rb.find_chromium()
pytestmark = pytest.mark.skipif(CHROMIUM is None, reason=rb.INSTALL_HINT)

# Hang guards, not deadlines (rb.PAGE_READY_GUARD_MS, 10 min; rb.UPDATE_GUARD_MS, 2 min): the
# kernels are compiled and cached before any server starts (``compiled_kernels``), so a page is
# ready in seconds on any machine; they only end a test that hangs, far above what a 3x slower
# machine with both cores loaded needs.
PAGE_READY_GUARD_MS = rb.PAGE_READY_GUARD_MS
UPDATE_GUARD_MS = rb.UPDATE_GUARD_MS


@pytest.fixture(scope="module")
def compiled_kernels():
    """Compile (or load) every kernel the explorer's pages call, for both built-in models, in
    this process before a server starts: the servers then load them from Numba's on-disk cache
    instead of compiling while a page waits, so no wait below races a cold compile. The full
    vehicle's warm-up includes the handling model's kernel (a step steer: the steering tests);
    the run below states it."""
    from rollplane.explore.app import AppContext
    from rollplane.vehicle import load_vehicle

    for model in ("half", "full"):
        context = AppContext(load_vehicle(model=model), "")
        context.warm_up()
        assert context.warm_error is None, context.warm_error
    steered = rollplane.simulate(load_vehicle(model="full"), input="step-steer", steer=10.0,
                                 speed=20.0, duration=0.05)
    assert steered.ok and steered.metadata["model"] == "handling"


@pytest.fixture(scope="module")
def server(compiled_kernels):
    process = rb.ServerProcess()
    yield process
    process.stop()


@pytest.fixture(scope="module")
def chromium():
    with sync_api.sync_playwright() as playwright:
        browser = rb.launch(playwright, CHROMIUM)
        yield browser
        browser.close()


def _open(chromium, url):
    """A page with its console messages and requests recorded, after its first run."""
    messages, requests = [], []
    page = chromium.new_page(viewport={"width": 1600, "height": 1300})
    page.on("console", lambda m: messages.append((m.type, m.text)))
    page.on("pageerror", lambda e: messages.append(("pageerror", str(e))))
    page.on("request", lambda r: requests.append(r.url))
    page.set_default_timeout(UPDATE_GUARD_MS)   # every action and locator read: a hang guard
    page.goto(url)
    page.wait_for_selector("[data-run-count]", timeout=PAGE_READY_GUARD_MS,
                           state="attached")
    page.messages, page.requests = messages, requests
    return page


@pytest.fixture(scope="module")
def page(server, chromium):
    """One page (one session) for the tests in order; each test states the case it needs."""
    page = _open(chromium, server.url)
    yield page
    page.close()


def api_peak(page, measure="z_s_ddot", damper="A"):
    """The peak ``rollplane.simulate`` gives for the case the page shows (a bump on the right
    wheel, exact preset, bilinear damper): the fields' values, read from the page."""
    def value(key):
        return float(rb.field_text(page, key))

    result = rollplane.simulate(
        rollplane.load_vehicle(), input="bump", speed=value("speed"),
        amplitude=value("amplitude") * 1e-3, x_d=value("x_d"), wheel="right",
        duration=value("duration"), preset="exact", damper="bilinear",
        zeta_c=value(f"{damper}-zeta_c"), rho=value(f"{damper}-rho"))
    return result.peaks()[measure]


def test_page_loads_without_console_errors_and_stays_on_the_loopback(page):
    time.sleep(1.0)   # let the first sweep arrive
    errors = [m for m in page.messages if m[0] in ("error", "pageerror")]
    assert errors == []
    outside = [u for u in page.requests
               if not u.startswith(("http://127.0.0.1:", "ws://127.0.0.1:", "blob:", "data:"))]
    assert outside == []
    assert page.locator("[data-peak='z_s_ddot'][data-damper='A']").count() == 1


def test_damper_slider_gives_the_peak_of_rollplane_simulate(page):
    value, _ = rb.peak(page, "z_s_ddot", "A")
    assert value == pytest.approx(api_peak(page), rel=1e-12)
    b_value, _ = rb.peak(page, "z_s_ddot", "B")
    zeta_c = rb.field_text(page, "A-zeta_c")
    before = rb.run_count(page)
    rb.drag_slider(page, "A-zeta_c", 0.4)
    rb.wait_for_run(page, before)
    assert rb.field_text(page, "A-zeta_c") != zeta_c
    value, text = rb.peak(page, "z_s_ddot", "A")
    expected = api_peak(page)
    assert value == pytest.approx(expected, rel=1e-12)
    assert text == f"{expected:.4g}"
    before = rb.run_count(page)
    rb.drag_slider(page, "A-rho", 0.2)
    rb.wait_for_run(page, before)
    assert rb.peak(page, "roll_deg", "A")[0] == pytest.approx(api_peak(page, "roll_deg"),
                                                              rel=1e-12)
    # damper B (linear) did not change
    assert rb.peak(page, "z_s_ddot", "B")[0] == b_value


def test_animation_advances(page):
    readout = page.locator("[data-time]").first
    page.locator(".rp-player button.play").first.click()
    page.wait_for_function(
        "() => { const f = (r) => { const e = r.querySelector('[data-time]'); if (e) return e;"
        " for (const x of r.querySelectorAll('*')) if (x.shadowRoot) { const g = f(x.shadowRoot);"
        " if (g) return g; } return null; }; const e = f(document);"
        " return e && Number(e.dataset.time) > 0.05; }", timeout=UPDATE_GUARD_MS)
    first = float(readout.get_attribute("data-time"))
    time.sleep(0.6)
    assert float(readout.get_attribute("data-time")) != first
    page.locator(".rp-player button.pause").first.click()


def test_peak_curve_arrives_in_the_background_and_matches_the_api(page):
    """The sweep of the last run (computed while the test clicked the player) is drawn; its point
    at the page's speed is |peak| of rollplane.simulate for that case."""
    runs = rb.run_count(page)
    page.wait_for_selector(f"[data-sweep='{runs}']", state="attached", timeout=UPDATE_GUARD_MS)
    curve = page.evaluate("() => { const d = Bokeh.documents[0].get_model_by_name('sweep_A')"
                          ".data; return [Array.from(d.x), Array.from(d.y)]; }")
    speed = float(rb.field_text(page, "speed"))
    y = dict(zip(*curve))[speed]
    assert y == pytest.approx(abs(api_peak(page)), rel=1e-12)


def test_bad_value_is_refused_with_a_message(page):
    runs = rb.run_count(page)
    peak = rb.peak(page, "z_s_ddot", "A")
    rb.type_value(page, "speed", "-3")
    message = page.locator(".rp-alert").first
    message.wait_for(state="visible", timeout=UPDATE_GUARD_MS)
    assert "speed [m/s]: must be between 0.5 and 40, got -3" in message.inner_text()
    time.sleep(0.5)
    assert rb.run_count(page) == runs and rb.peak(page, "z_s_ddot", "A") == peak
    # the model was never asked: a good value afterwards runs from the last good case
    rb.type_value(page, "speed", "6")
    rb.wait_for_run(page, runs)
    assert rb.field_text(page, "speed") == "6"
    assert rb.peak(page, "z_s_ddot", "A")[0] == pytest.approx(api_peak(page), rel=1e-12)
    assert not message.is_visible()


def test_failed_run_shows_its_message_and_keeps_the_plots(page):
    runs = rb.run_count(page)
    rb.type_value(page, "speed", "10")
    rb.wait_for_run(page, runs)
    runs, peak = rb.run_count(page), rb.peak(page, "z_s_ddot", "A")
    rb.type_value(page, "amplitude", "500")
    message = page.locator(".rp-alert").first
    message.wait_for(state="visible", timeout=UPDATE_GUARD_MS)
    assert "cannot assemble" in message.inner_text()
    assert rb.run_count(page) == runs and rb.peak(page, "z_s_ddot", "A") == peak
    rb.type_value(page, "amplitude", "50")
    rb.wait_for_run(page, runs)
    message.wait_for(state="hidden", timeout=UPDATE_GUARD_MS)


def test_two_tabs_do_not_disturb_each_other(page, chromium, server):
    other = _open(chromium, server.url)
    try:
        runs_other, peak_other = rb.run_count(other), rb.peak(other, "z_s_ddot", "A")
        runs = rb.run_count(page)
        speed = "8" if rb.field_text(page, "speed") != "8" else "9"
        rb.type_value(page, "speed", speed)
        rb.wait_for_run(page, runs)
        assert rb.peak(page, "z_s_ddot", "A")[0] == pytest.approx(api_peak(page), rel=1e-12)
        time.sleep(0.5)
        assert rb.run_count(other) == runs_other
        assert rb.peak(other, "z_s_ddot", "A") == peak_other
        assert rb.field_text(other, "speed") == "3"
        assert peak_other[0] == pytest.approx(api_peak(other), rel=1e-12)
    finally:
        other.close()


def test_export_downloads_the_case(page, tmp_path):
    with page.expect_download() as info:
        page.get_by_text("Export vehicle (.toml)").first.click()
    path = tmp_path / info.value.suggested_filename
    info.value.save_as(path)
    vehicle = rollplane.load_vehicle(path)
    assert vehicle.damper == "explore_A"
    assert vehicle.dampers["explore_A"].parameters["zeta_c"] == float(
        rb.field_text(page, "A-zeta_c"))
    with page.expect_download() as info:
        page.get_by_text("Export command line (.sh)").first.click()
    script = open(info.value.path()).read()
    assert "rollplane simulate --vehicle rollplane_explore_vehicle.toml" in script
    assert "--damper explore_B" in script
    assert f"--speed {rb.field_text(page, 'speed')} " in script


def test_update_latency_is_measured(page):
    """The measurement of benchmarks/run.py over its 20 changes (reported, never asserted: the
    figures go to benchmarks/results.json)."""
    times = rb.measure_update_latency(page, changes=20)
    assert len(times) == 20 and all(t > 0 for t in times)
    print(f"explore: slider release to redrawn plot, median {sorted(times)[10]:.0f} ms")


def test_full_vehicle_page_braking_pitch_peak_is_the_api(chromium, compiled_kernels):
    """``rollplane explore --model full``: the page is the full vehicle's; a braking case shows
    the pitch peak of ``rollplane.simulate`` for the case read from the page."""
    server = rb.ServerProcess(("--model", "full"))
    try:
        page = _open(chromium, server.url)
        assert page.locator(".rp-vehicle[data-model='full']").count() == 1
        runs = rb.run_count(page)
        page.locator(".rp-input select").first.select_option(
            label="braking / acceleration step (A_x)")
        runs = rb.wait_for_run(page, runs)
        rb.type_value(page, "a_x", "-8")
        rb.wait_for_run(page, runs)
        value, text = rb.peak(page, "pitch_deg", "A")

        def field(key):
            return float(rb.field_text(page, key))

        expected = rollplane.simulate(
            rollplane.load_vehicle(model="full"), input="braking", a_x=field("a_x"),
            sigma=field("sigma"), duration=field("duration"), preset="exact",
            damper="bilinear", zeta_c=field("A-zeta_c"), rho=field("A-rho")).peaks()
        assert field("a_x") == -8.0
        assert value == pytest.approx(expected["pitch_deg"], rel=1e-12) and value > 0.5
        assert text == f"{expected['pitch_deg']:.4g}"
        # the rear view's readout shows the pitch angle at the animation's time
        assert page.locator("[data-pitch='A']").count() == 1
        # the built-in vehicles (no --vehicle file): the page switches to the half-car
        page.locator(".rp-model select").first.select_option(label="half-car (MODEL.md)")
        page.wait_for_selector(".rp-vehicle[data-model='half']", state="attached",
                               timeout=UPDATE_GUARD_MS)
        page.wait_for_selector("[data-peak='nlt'][data-damper='A']", state="attached")
        assert page.locator("[data-peak='pitch_deg']").count() == 0
        errors = [m for m in page.messages if m[0] in ("error", "pageerror")]
        assert errors == []
        page.close()
    finally:
        server.stop()


def test_full_vehicle_step_steer_shows_the_apis_peak_yaw_rate_and_a_top_view(
        chromium, compiled_kernels):
    """A step steer on ``rollplane explore --model full``: the page's peak yaw rate is
    ``rollplane.simulate``'s for the case read from the page, and the top view is drawn with the
    run's path."""
    server = rb.ServerProcess(("--model", "full"))
    try:
        page = _open(chromium, server.url)
        runs = rb.run_count(page)
        page.locator(".rp-input select").first.select_option(label="step steer (ISO 7401)")
        runs = rb.wait_for_run(page, runs)
        rb.type_value(page, "steer", "30")
        runs = rb.wait_for_run(page, runs)
        rb.type_value(page, "test_speed", "90")
        rb.wait_for_run(page, runs)

        def field(key):
            return float(rb.field_text(page, key))

        expected = rollplane.simulate(
            rollplane.load_vehicle(model="full"), input="step-steer", steer=field("steer"),
            steer_rate=field("steer_rate"), speed=field("test_speed") / 3.6,
            duration=field("duration"), preset="exact", damper="bilinear",
            zeta_c=field("A-zeta_c"), rho=field("A-rho"))
        assert expected.ok and field("steer") == 30.0 and field("test_speed") == 90.0
        value, text = rb.metric(page, "peak_yaw_rate", "A")
        assert value == pytest.approx(expected.peaks()["r_deg_s"], rel=1e-12) and value > 5.0
        assert text == f"{value:.4g}"
        assert rb.metric(page, "yaw_rate_response_time_s", "A")[0] > 0.0
        # the top view: a visible figure with the run's CG path (its last point: the API's)
        page.locator(".rp-top-view canvas").first.wait_for(state="visible")
        path = page.evaluate("() => { const d = Bokeh.documents[0].get_model_by_name("
                             "'top_path_A').data; return [Array.from(d.x), Array.from(d.y)]; }")
        assert path[0][-1] == pytest.approx(expected["X"][-1], rel=1e-12)
        assert path[1][-1] == pytest.approx(expected["Y"][-1], rel=1e-12)
        body = page.evaluate("() => Array.from(Bokeh.documents[0].get_model_by_name("
                             "'top_body_A').data.x)")
        assert len(body) == 4
        # the peak curve over the test speed (yaw rate first): its point at the page's speed is
        # |peak| of the API's run
        runs = rb.run_count(page)
        page.wait_for_selector(f"[data-sweep='{runs}']", state="attached",
                               timeout=UPDATE_GUARD_MS)
        curve = page.evaluate("() => { const d = Bokeh.documents[0].get_model_by_name("
                              "'sweep_A').data; return [Array.from(d.x), Array.from(d.y)]; }")
        near = min(range(len(curve[0])), key=lambda i: abs(curve[0][i] - 90.0))
        assert curve[0][near] == pytest.approx(90.0, rel=1e-12)
        assert curve[1][near] == pytest.approx(abs(expected.peaks()["r_deg_s"]), rel=1e-12)
        errors = [m for m in page.messages if m[0] in ("error", "pageerror")]
        assert errors == []
        page.close()
    finally:
        server.stop()
