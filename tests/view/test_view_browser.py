"""formsim view's pages in headless Chromium: no console errors, the robots drawn where the file
says (page state and a screenshot pixel), playback, keyboard and hover, the sweep table's sorting
and filtering, and (marked perf) time-to-interactive and frame rate of large pages."""
import io
import math
import os
import subprocess
import time

import h5py
import numpy as np
import pytest
from PIL import Image
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys

from conftest import FORMSIM, SOURCE, formsim


def open_page(browser, path, timeout=30.0):
    """Opens a page and waits until it says it is ready; returns seconds until then."""
    start = time.monotonic()
    browser.get("file://" + str(path))
    while time.monotonic() - start < timeout:
        if browser.execute_script("return !!(window.formsimView && window.formsimView.ready)"):
            return time.monotonic() - start
        err = browser.execute_script("return window.formsimView && window.formsimView.error")
        assert not err, f"the page failed: {err}"
        time.sleep(0.02)
    raise AssertionError(f"{path} not ready within {timeout} s; log: {browser.get_log('browser')}")


def console_problems(browser):
    return [e for e in browser.get_log("browser") if e["level"] in ("SEVERE", "WARNING")]


def truth_at(h5file, robot, t):
    """The true pose of `robot` at time t, interpolated between records as the page does."""
    with h5py.File(h5file) as f:
        time_ = f["time"][:]
        truth = f[f"robots/{robot}/truth"][:]
    x = np.interp(t, time_, truth[:, 0])
    y = np.interp(t, time_, truth[:, 1])
    return x, y


def pixel(browser, x, y):
    img = Image.open(io.BytesIO(browser.get_screenshot_as_png())).convert("RGB")
    dpr = browser.execute_script("return window.devicePixelRatio")
    return img.getpixel((int(round(x * dpr)), int(round(y * dpr))))


def close_colour(a, b, tol=12):
    return all(abs(int(p) - int(q)) <= tol for p, q in zip(a, b))


@pytest.fixture(scope="module")
def offset_run(workdir):
    h5 = workdir / "offset.h5"
    formsim("run", SOURCE / "scenarios/eight_offset.yaml", "--set", "duration=20", "-o", h5)
    page = workdir / "offset.html"
    formsim("view", h5, "-o", page)
    return h5, page


def test_run_page_opens_without_console_errors(browser, offset_run):
    _, page = offset_run
    open_page(browser, page)
    state = browser.execute_script(
        "const v = window.formsimView; return {kind: v.kind, robots: v.robots, t0: v.t0, t1: v.t1}")
    assert state["kind"] == "run"
    assert state["robots"] == ["leader", "follower"]
    assert 19.9 < state["t1"] <= 20.0
    # Self-contained: the page loaded nothing beside itself.
    assert browser.execute_script("return performance.getEntriesByType('resource').length") == 0
    assert console_problems(browser) == []


def test_robots_are_drawn_where_the_file_says(browser, offset_run):
    h5, page = offset_run
    open_page(browser, page)
    for t in (3.337, 12.5):
        browser.execute_script("window.formsimView.setTime(arguments[0])", t)
        for robot in ("leader", "follower"):
            s = browser.execute_script("return window.formsimView.robotScreenPosition(arguments[0])", robot)
            x, y = truth_at(h5, robot, t)
            # The page's pose is the file's, interpolated as float32 values (about 1e-6 m).
            assert abs(s["pose"][0] - x) < 1e-4 and abs(s["pose"][1] - y) < 1e-4, (robot, t, s, x, y)
            colour = browser.execute_script("return window.formsimView.robotColor(arguments[0])", robot)
            got = pixel(browser, s["pageX"], s["pageY"])
            assert close_colour(got, colour), f"{robot} at t={t}: pixel {got}, robot colour {colour}"
    # Where the follower was at 3.337 s there is no robot at 12.5 s: the pixel check can fail.
    browser.execute_script("window.formsimView.setTime(3.337)")
    then = browser.execute_script("return window.formsimView.robotScreenPosition('follower')")
    browser.execute_script("window.formsimView.setTime(12.5)")
    colour = browser.execute_script("return window.formsimView.robotColor('follower')")
    assert not close_colour(pixel(browser, then["pageX"], then["pageY"]), colour)


def test_play_advances_time_and_the_keyboard_drives_it(browser, offset_run):
    _, page = offset_run
    open_page(browser, page)
    browser.execute_script("window.formsimView.setTime(1.0); window.formsimView.play()")
    time.sleep(1.0)
    t = browser.execute_script("return window.formsimView.time")
    assert 1.1 < t < 3.0, t  # 1 s of wall time at x1, give or take a loaded machine
    browser.execute_script("window.formsimView.pause()")
    t_paused = browser.execute_script("return window.formsimView.time")
    time.sleep(0.3)
    assert browser.execute_script("return window.formsimView.time") == t_paused

    body = browser.find_element(By.TAG_NAME, "body")
    body.send_keys("+")
    assert browser.execute_script("return window.formsimView.speed") == 2
    body.send_keys("-", "-", "-")
    assert browser.execute_script("return window.formsimView.speed") == 0.25
    before = browser.execute_script("return window.formsimView.time")
    body.send_keys(Keys.ARROW_RIGHT)
    after = browser.execute_script("return window.formsimView.time")
    assert 0 < after - before <= 0.0101, (before, after)
    body.send_keys(Keys.SPACE)
    assert browser.execute_script("return window.formsimView.playing")
    body.send_keys(Keys.SPACE)
    assert not browser.execute_script("return window.formsimView.playing")
    assert console_problems(browser) == []


def test_hover_shows_the_robot_and_a_click_follows_it(browser, offset_run):
    _, page = offset_run
    open_page(browser, page)
    browser.execute_script("window.formsimView.setTime(5)")
    s = browser.execute_script("return window.formsimView.robotScreenPosition('follower')")
    canvas = browser.find_element(By.CSS_SELECTOR, "canvas.world")
    rect = browser.execute_script("return arguments[0].getBoundingClientRect()", canvas)
    ActionChains(browser).move_to_element_with_offset(
        canvas, int(s["x"] - rect["width"] / 2), int(s["y"] - rect["height"] / 2)).perform()
    tip = browser.find_element(By.CSS_SELECTOR, ".world-box .tooltip")
    assert tip.is_displayed() and tip.text.startswith("follower"), tip.text
    ActionChains(browser).click().perform()
    assert browser.execute_script("return window.formsimView.follow") == "follower"
    # Zoom with the wheel about the cursor.
    scale = browser.execute_script("return window.formsimView.camera.scale")
    browser.execute_script(
        "arguments[0].dispatchEvent(new WheelEvent('wheel', {deltaY: -300, clientX: 200, clientY: 200, bubbles: true}))", canvas)
    assert browser.execute_script("return window.formsimView.camera.scale") > scale * 1.2


def test_particles_contacts_and_waits_are_drawn(browser, offset_run, workdir):
    """The opt-in datasets of docs/hdf5_layout.md, added to a copy of the run: a particle set
    away from both robots is drawn in the leader's dark shade where the file puts it."""
    h5, _ = offset_run
    copy = workdir / "offset_particles.h5"
    copy.write_bytes(h5.read_bytes())
    with h5py.File(copy, "r+") as f:
        t = f["time"][:]
        lead, fol = f["robots/leader/truth"][:], f["robots/follower/truth"][:]
        k = int(np.searchsorted(t, 2.5))
        # A point at least 1.5 m from both robots at 2.5 s.
        spot = next(p for p in ([lead[k, 0] + dx, lead[k, 1] + dy] for dx in (-2, 2, 0) for dy in (-2, 2, 0))
                    if min(np.hypot(*(np.array(p) - lead[k, :2])), np.hypot(*(np.array(p) - fol[k, :2]))) > 1.5)
        g = f["robots/leader"]
        g["particle_time"] = np.array([1.0, 2.0, 3.0])
        g["particle_offset"] = np.array([0, 50, 100, 150], dtype=np.uint64)
        g["particle_pose"] = np.tile(np.array([spot[0], spot[1], 0.0], dtype=np.float32), (150, 1))
        g["particle_weight"] = np.ones(150, dtype=np.float32)
        g["contact_time"] = np.array([2.0])
        waiting = np.zeros(len(t), dtype=np.uint8)
        waiting[200:300] = 1
        g["waiting"] = waiting
    page = workdir / "offset_particles.html"
    formsim("view", copy, "-o", page)
    open_page(browser, page)
    while not browser.execute_script("return window.formsimView.complete"):
        time.sleep(0.02)
    browser.execute_script("window.formsimView.setTime(2.5)")
    at = browser.execute_script("return window.formsimView.worldToScreen(arguments[0], arguments[1])", *spot)
    dark = [round(v * 0.45) for v in browser.execute_script("return window.formsimView.robotColor('leader')")]
    got = pixel(browser, at["pageX"], at["pageY"])
    assert close_colour(got, dark), f"particle pixel {got}, expected {dark}"
    # Before the first set there is nothing there.
    browser.execute_script("window.formsimView.setTime(0.5)")
    assert not close_colour(pixel(browser, at["pageX"], at["pageY"]), dark)
    # The contact at 2 s and the wait (records 200 to 299) are in the page's data.
    robot = browser.execute_script("return window.formsimView.data.run.robots[0]")
    assert robot["contacts"] == [2.0]
    assert len(robot["waits"]) == 1 and abs(robot["waits"][0][1] - t[299]) < 1e-9
    assert console_problems(browser) == []


@pytest.fixture(scope="module")
def sweep_page(workdir):
    h5 = workdir / "smoke.h5"
    formsim("sweep", SOURCE / "experiments/smoke.yaml", "--set", "duration=1", "--series", "-q", "-o", h5)
    page = workdir / "smoke.html"
    formsim("view", h5, "-o", page)
    return h5, page


def test_sweep_page_sorts_and_filters(browser, sweep_page):
    h5, page = sweep_page
    open_page(browser, page)
    with h5py.File(h5) as f:
        seeds = dict(zip(f["runs/index"][:], f["runs/seed"][:]))
        status = dict(zip(f["runs/index"][:], [s.decode() for s in f["runs/status"][:]]))
    rows = browser.execute_script("return window.formsimView.rows()")
    assert sorted(rows) == sorted(seeds) and len(rows) == 12
    # Click the seed header: ascending by seed, ties by index; again: descending.
    browser.find_element(By.CSS_SELECTOR, "th[data-col='seed']").click()
    rows = browser.execute_script("return window.formsimView.rows()")
    assert rows == sorted(rows, key=lambda i: (seeds[i], i))
    browser.find_element(By.CSS_SELECTOR, "th[data-col='seed']").click()
    rows = browser.execute_script("return window.formsimView.rows()")
    assert [seeds[i] for i in rows] == sorted((seeds[i] for i in rows), reverse=True)
    # Typed into the filter box: only broken runs, and the table shows as many rows.
    box = browser.find_element(By.CSS_SELECTOR, "input.filter")
    box.send_keys("status=broken")
    rows = browser.execute_script("return window.formsimView.rows()")
    assert rows and sorted(rows) == sorted(i for i, s in status.items() if s == "broken")
    shown = browser.find_elements(By.CSS_SELECTOR, "table.runs tr.status-broken")
    assert len(shown) == len(rows)
    assert browser.find_elements(By.CSS_SELECTOR, "table.runs tr.status-ok") == []
    assert console_problems(browser) == []


def test_sweep_row_opens_its_replay(browser, sweep_page):
    h5, page = sweep_page
    open_page(browser, page)
    browser.find_element(By.CSS_SELECTOR, "tr[data-index='5'] button.open").click()
    t = browser.execute_script(
        "const r = window.formsimView.replay; r.setTime(0.5); return r.robotScreenPosition('solo').pose")
    with h5py.File(h5) as f:
        tt, truth = f["series/5/time"][:], f["series/5/robots/solo/truth"][:]
    assert abs(t[0] - np.interp(0.5, tt, truth[:, 0])) < 1e-4
    assert abs(t[1] - np.interp(0.5, tt, truth[:, 1])) < 1e-4
    assert console_problems(browser) == []


def measure(browser, page, play_seconds=4.0, speed=1):
    """Seconds until ready (from the driver's get), the page's own ready and complete times (ms
    since navigation start: input answered; panels, scans and particles drawn too) and the frame
    rate while playing, from the page's frame timer, with the median draw call."""
    wall = open_page(browser, page)
    ready_ms = browser.execute_script("return window.formsimView.readyMs")
    while not browser.execute_script("return window.formsimView.complete"):
        time.sleep(0.02)
    complete_ms = browser.execute_script("return window.formsimView.completeMs")
    browser.execute_script(
        "const v = window.formsimView; v.setSpeed(arguments[0]); v.setTime(v.t0); v.resetFrameTimer(); v.play()", speed)
    time.sleep(play_seconds)
    fps, draw = browser.execute_script(
        "const v = window.formsimView; const f = v.fps(); const d = v.drawMs.slice().sort((a, b) => a - b);"
        "v.pause(); return [f, d.length ? d[Math.floor(d.length / 2)] : null]")
    return wall, ready_ms, complete_ms, fps, draw


@pytest.mark.perf
def test_amcl_page_size_and_time_to_interactive(browser, workdir):
    h5 = workdir / "eight_offset_amcl.h5"
    args = ["run", SOURCE / "scenarios/eight_offset_amcl.yaml", "-o", h5]
    for robot in ("leader", "follower"):
        args += ["--set", f"robots.{robot}.laser.record=true"]
    # Particle clouds at 25 Hz and contact/wait events where this formsim records them.
    recorded = args + ["--set", "record.events=true"] + [
        a for robot in ("leader", "follower") for a in ("--set", f"robots.{robot}.amcl.record_particles=25")]
    r = subprocess.run([FORMSIM, *map(str, recorded)], capture_output=True, text=True, timeout=900)
    if r.returncode != 0:
        assert "record_particles" in r.stderr or "events" in r.stderr, r.stderr
        formsim(*args)
    page = workdir / "eight_offset_amcl.html"
    start = time.monotonic()
    formsim("view", h5, "-o", page)
    view_s = time.monotonic() - start
    size = os.path.getsize(page)
    wall, ready_ms, complete_ms, fps, draw = measure(browser, page)
    with h5py.File(h5) as f:
        particles = "particle_time" in f["robots/leader"]
    print(f"\nVIEW eight_offset_amcl ({'scans and particles' if particles else 'scans'} at 25 Hz): "
          f"page {size / 1e6:.2f} MB, formsim view {view_s:.2f} s, "
          f"ready {ready_ms:.0f} ms after navigation start, complete {complete_ms:.0f} ms ({wall:.2f} s from get), "
          f"{fps:.1f} fps playing, median draw {draw:.1f} ms")
    assert size < 5e6
    if os.environ.get("FORMSIM_VIEW_TARGETS"):  # timings hold on an idle machine, not a loaded one
        assert ready_ms < 1000 and view_s < 1.0
    assert console_problems(browser) == []


@pytest.mark.perf
def test_thousand_robot_page_frame_rate(browser, workdir):
    scenario = workdir / "swarm_1000.yaml"
    formsim("generate", "swarm", "--robots", 1000, "--duration", 60, "-o", scenario)
    h5 = workdir / "swarm_1000.h5"
    # 25 records a second (the generated swarm records one): trails and interpolation as a
    # replay of a swarm would have them.
    formsim("run", scenario, "--set", "record.every=4", "-o", h5)
    page = workdir / "swarm_1000.html"
    start = time.monotonic()
    formsim("view", h5, "-o", page)
    view_s = time.monotonic() - start
    wall, ready_ms, complete_ms, fps, draw = measure(browser, page)
    print(f"\nVIEW swarm 1000 robots 60 s: page {os.path.getsize(page) / 1e6:.2f} MB, formsim view "
          f"{view_s:.2f} s, ready {ready_ms:.0f} ms, complete {complete_ms:.0f} ms, {fps:.1f} fps playing, median draw {draw:.1f} ms")
    assert fps > 0
    if os.environ.get("FORMSIM_VIEW_TARGETS"):
        assert fps >= 30
    assert console_problems(browser) == []
