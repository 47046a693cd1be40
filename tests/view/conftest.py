"""Fixtures of the view page's browser tests: the formsim binary, a folder per test module and a
headless Chromium (Debian's chromium + chromium-driver, driven by python3-selenium)."""
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import pytest

SOURCE = Path(os.environ.get("FORMSIM_SOURCE_DIR", Path(__file__).resolve().parents[2]))
FORMSIM = os.environ.get("FORMSIM_CLI", str(SOURCE / "build/release/src/cli/formsim"))


def pytest_configure(config):
    config.addinivalue_line("markers", "perf: measures page timings (ctest view.browser_perf, label slow)")


def formsim(*args, timeout=900):
    """Runs formsim; fails the test with its output unless it exits 0."""
    r = subprocess.run([FORMSIM, *map(str, args)], capture_output=True, text=True, timeout=timeout)
    assert r.returncode == 0, f"formsim {' '.join(map(str, args))}: exit {r.returncode}\n{r.stdout}{r.stderr}"
    return r.stdout


@pytest.fixture(scope="module")
def workdir():
    # Under the build tree's test_tmp/ when ctest runs us (TEST_TMPDIR), kept when a test fails.
    base = os.environ.get("TEST_TMPDIR") or None
    if base:
        os.makedirs(base, exist_ok=True)
    d = Path(tempfile.mkdtemp(prefix="view_browser.", dir=base))
    yield d
    shutil.rmtree(d, ignore_errors=True)


@pytest.fixture(scope="module")
def browser():
    try:
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service
    except ImportError:
        pytest.fail("python3-selenium is missing: run scripts/setup.sh")
    driver_path = shutil.which("chromedriver") or "/usr/bin/chromedriver"
    if not os.path.exists(driver_path):
        pytest.fail("chromedriver is missing (Debian: chromium-driver): run scripts/setup.sh")
    options = webdriver.ChromeOptions()
    for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
              "--window-size=1400,900", "--force-device-scale-factor=1",
              "--disable-background-timer-throttling", "--disable-renderer-backgrounding"):
        options.add_argument(a)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    # Chromium makes its singleton folder (org.chromium.Chromium.XXXXXX) in TMPDIR and leaves it
    # there: a folder of this fixture's own, removed after. A short one, as the folder holds a
    # Unix socket, whose path may not exceed 107 bytes.
    chromium_tmp = tempfile.mkdtemp(prefix="fsv.")
    try:
        service = Service(driver_path, env={**os.environ, "TMPDIR": chromium_tmp})
        driver = webdriver.Chrome(service=service, options=options)
        try:
            driver.set_script_timeout(60)
            yield driver
        finally:
            driver.quit()
    finally:
        shutil.rmtree(chromium_tmp, ignore_errors=True)
