"""Shared fixtures: the formsim package and binary of a build tree, and the real run and sweep
files the tests read, each written once per session by that binary or by the package.

FORMSIM_BUILD_DIR names the build tree (default build/release), as for tests/python, and
FORMSIM_CLI its binary (default: the tree's). The analysis scripts, run as subprocesses the way
a user runs them, find the tree's package through PYTHONPATH (analysis/cli.py)."""

import os
import shutil
import subprocess
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.normpath(os.path.join(HERE, "..", ".."))
ANALYSIS = os.path.join(TOP, "analysis")
DATA = os.path.join(HERE, "data")
BUILD = os.path.abspath(os.environ.get("FORMSIM_BUILD_DIR", os.path.join(TOP, "build", "release")))
PACKAGE_DIR = os.path.join(BUILD, "python")
CLI = os.environ.get("FORMSIM_CLI", os.path.join(BUILD, "src", "cli", "formsim"))

if not os.path.isfile(os.path.join(PACKAGE_DIR, "formsim", "__init__.py")):
    raise RuntimeError(f"no formsim package in {PACKAGE_DIR}: build it first (scripts/build.sh)")
if not os.access(CLI, os.X_OK):
    raise RuntimeError(f"no formsim binary at {CLI}: build it first (scripts/build.sh)")
sys.path.insert(0, PACKAGE_DIR)
sys.path.insert(0, ANALYSIS)
sys.path.insert(0, os.path.join(TOP, "scripts"))  # thesis_runs, as report.py finds it

import formsim  # noqa: E402
import thesis_runs  # noqa: E402

# An installed copy earlier on the path would be tested instead of this tree's: refuse that.
assert os.path.dirname(os.path.abspath(formsim.__file__)) == os.path.join(PACKAGE_DIR, "formsim"), \
    formsim.__file__

# The environment of a script run as a subprocess: this tree's package first on its path.
SCRIPT_ENV = dict(os.environ, PYTHONPATH=os.pathsep.join(
    [PACKAGE_DIR] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]))


def formsim_cli(*args, cwd=TOP):
    """Runs the formsim binary (in the top of the checkout: thesis.yaml's paths are relative to
    it); a failure shows its stderr."""
    args = [str(a) for a in args]
    proc = subprocess.run([CLI, *args], cwd=cwd, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, f"formsim {' '.join(args)}: {proc.stderr}"
    return proc


def start_script(name, *args, env=None, cwd=None):
    """Starts analysis/NAME as a user would (`/usr/bin/python3 analysis/NAME ...`); the caller
    waits for it with finish(), so that independent runs overlap on the cores."""
    return subprocess.Popen([sys.executable, os.path.join(ANALYSIS, name), *map(str, args)],
                            cwd=cwd, env=env or SCRIPT_ENV, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)


def finish(proc):
    out, err = proc.communicate(timeout=120)
    return subprocess.CompletedProcess(proc.args, proc.returncode, out, err)


def run_script(name, *args, **kwargs):
    return finish(start_script(name, *args, **kwargs))


@pytest.fixture(scope="session")
def files(tmp_path_factory):
    return tmp_path_factory.mktemp("files")


@pytest.fixture(scope="session")
def trio_run(files):
    """`formsim run` of data/trio.yaml: a leader, a distance and an offset follower, 20 s."""
    path = files / "trio.h5"
    formsim_cli("run", os.path.join(DATA, "trio.yaml"), "-o", path)
    return str(path)


@pytest.fixture(scope="session")
def amcl_run(files):
    """scenarios/eight_offset_amcl.yaml (AMCL on a map) for 1 s with a longer follower body,
    stepped and saved by the package (formsim.Simulation.save)."""
    path = files / "amcl.h5"
    sim = formsim.Simulation(os.path.join(TOP, "scenarios", "eight_offset_amcl.yaml"),
                             set={"duration": 1, "robots.follower.body.length": 0.7})
    sim.run()
    sim.save(str(path))
    return str(path)


@pytest.fixture(scope="session")
def headmargin_sweep(files):
    """`formsim sweep` of data/headmargin_small.yaml: 24 runs, ok, broken and failed ones."""
    path = files / "hm.h5"
    formsim_cli("sweep", os.path.join(DATA, "headmargin_small.yaml"), "-o", path, "-q",
                "-j", "2")
    return str(path)


@pytest.fixture(scope="session")
def thesis_dir(files):
    """What scripts/reproduce.sh writes for report.py: OUTDIR/<id>.h5 for every reproduced run
    of experiments/thesis.yaml, written by `formsim run` with thesis_runs.py's arguments, but
    eight_distance.hysteresis (the report must say that one is missing); the headMargin sweep
    with 2 seeds by `formsim sweep`, and the radius (2 seeds) and end-of-path (1 seed) sweeps by
    formsim.sweep."""
    out = files / "thesis"
    out.mkdir()
    for run_id, entry in thesis_runs.load().items():
        if not entry["reproduce"] or run_id == "eight_distance.hysteresis":
            continue
        args = thesis_runs.formsim_args(entry)
        if entry["kind"] == "run":
            formsim_cli(*args, "-o", out / f"{run_id}.h5")
        elif run_id == "headmargin":
            formsim_cli(*args, "--seeds", 2, "-o", out / f"{run_id}.h5", "-q", "-j", "2")
        else:
            formsim.sweep(os.path.join(TOP, entry["experiment"]), jobs=2,
                          output=str(out / f"{run_id}.h5"), seeds=2 if run_id == "radius" else 1,
                          quiet=True)
    return out


@pytest.fixture
def copy(tmp_path):
    """copy(path, name): a copy of a session file in this test's folder, to damage."""
    def make(path, name=None):
        target = tmp_path / (name or os.path.basename(path))
        shutil.copyfile(path, target)
        return str(target)
    return make


@pytest.fixture(autouse=True)
def close_figures():
    """Tests inspect figures without saving them; close them so they do not pile up."""
    yield
    import matplotlib.pyplot as plt
    plt.close("all")
