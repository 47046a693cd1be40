"""Shared fixtures: synthetic run and sweep files, and import paths for analysis/."""

import os
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
ANALYSIS = os.path.join(HERE, "..", "..", "analysis")
sys.path.insert(0, ANALYSIS)
sys.path.insert(0, HERE)

import synthetic  # noqa: E402


@pytest.fixture(params=["vlen", "fixed"])
def run_file(tmp_path, request):
    """(path, arrays written) of a synthetic run file, with both string flavours."""
    path = tmp_path / "run.h5"
    return str(path), synthetic.write_run(path, strings=request.param)


@pytest.fixture(params=["vlen", "fixed"])
def sweep_file(tmp_path, request):
    path = tmp_path / "sweep.h5"
    return str(path), synthetic.write_sweep(path, strings=request.param)


@pytest.fixture
def script():
    """Path of an analysis script, for running it as a subprocess like a user would."""
    return lambda name: os.path.join(ANALYSIS, name)


@pytest.fixture(autouse=True)
def close_figures():
    """Tests inspect figures without saving them; close them so they do not pile up."""
    yield
    import matplotlib.pyplot as plt
    plt.close("all")
