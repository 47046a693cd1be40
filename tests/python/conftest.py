"""The formsim package of a BUILD tree, never an installed copy, and the formsim binary of the
same tree. FORMSIM_BUILD_DIR names the tree (ctest sets it); the default is build/release."""

import os
import sys

import pytest

TOP = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
BUILD = os.path.abspath(os.environ.get("FORMSIM_BUILD_DIR", os.path.join(TOP, "build", "release")))
PACKAGE_DIR = os.path.join(BUILD, "python")
CLI = os.environ.get("FORMSIM_CLI", os.path.join(BUILD, "src", "cli", "formsim"))

if not os.path.isfile(os.path.join(PACKAGE_DIR, "formsim", "__init__.py")):
    raise RuntimeError(f"no formsim package in {PACKAGE_DIR}: build it first (scripts/build.sh)")
sys.path.insert(0, PACKAGE_DIR)

import formsim  # noqa: E402

# An installed copy earlier on the path would be tested instead of this tree's: refuse that.
assert os.path.dirname(os.path.abspath(formsim.__file__)) == os.path.join(PACKAGE_DIR, "formsim"), \
    formsim.__file__


@pytest.fixture
def scenario():
    return lambda name: os.path.join(TOP, "scenarios", name + ".yaml")


@pytest.fixture
def cli():
    return CLI


@pytest.fixture
def python_handles_ctrl_c():
    # A process started with SIGINT ignored (a background job of a non-interactive shell, as
    # `nohup cmd &` starts one) gets no KeyboardInterrupt: Python installs its handler only
    # where SIGINT is not ignored. Tests of what Ctrl-C does install it, as a terminal has it.
    import signal
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, previous)
