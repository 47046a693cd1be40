"""Python controllers in the formsim command: a scenario's `plugins: [x.py]` works in
`formsim run`, `sweep`, `regress`, `list controllers --plugin` and `view` as a C++ plugin does,
through the package's host library (cli/python_plugins.cpp, python/python_host.cpp)."""

import json
import os
import re
import shutil
import subprocess

import numpy as np
import pytest

import formsim

TOP = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
EXAMPLES = os.path.join(TOP, "examples", "python")
SINGLE = os.path.join(TOP, "scenarios", "eight_single.yaml")

# A controller that raises in some runs only: those with speed above 0.35 (a swept value).
PICKY = '''
import formsim

class Picky(formsim.Controller):
    needs_path = True
    params = formsim.params(speed=(0.3, "m/s", (0.0, 2.0), "forward speed"),
                            bad=("none", "", ("none", "raise", "nan"), "how to fail"))

    def command(self, obs):
        if obs.time > 0.5 and self.bad == "raise":
            raise ZeroDivisionError("picky at %.2f" % obs.time)
        if obs.time > 0.5 and self.bad == "nan":
            return float("nan"), 0.0
        return self.speed, 0.1

formsim.register_controller("picky", Picky)
'''


def run(cli, *args, timeout=300):
    return subprocess.run([cli, *args], capture_output=True, text=True, timeout=timeout)


def port_scenario(tmp_path, extra=""):
    """eight_single with the Giovanni port of examples/python in place of the built-in."""
    shutil.copy(os.path.join(EXAMPLES, "giovanni.py"), tmp_path / "giovanni.py")
    text = open(SINGLE).read().replace("type: giovanni\n", "type: giovanni_py\n")
    path = tmp_path / "port.yaml"
    path.write_text("plugins: [giovanni.py]\n" + extra + text)
    return str(path)


def picky_scenario(tmp_path, bad="none", duration=3):
    (tmp_path / "picky.py").write_text(PICKY)
    text = open(SINGLE).read()
    head, _, _ = text.partition("    controller:\n")
    head = head.replace("duration: 120", f"duration: {duration}")
    path = tmp_path / "picky.yaml"
    path.write_text("plugins: [picky.py]\n" + head +
                    f"    controller:\n      type: picky\n      bad: {bad}\n")
    return str(path)


def test_formsim_run_of_the_giovanni_port_is_the_builtins_run_bit_for_bit(tmp_path, cli):
    port = port_scenario(tmp_path)
    r = run(cli, "run", port, "-o", str(tmp_path / "port.h5"), "--json")
    assert r.returncode == 0, r.stderr
    b = run(cli, "run", SINGLE, "-o", str(tmp_path / "builtin.h5"), "--json")
    assert b.returncode == 0, b.stderr
    assert json.loads(r.stdout) == json.loads(b.stdout)
    ported, builtin = formsim.open(str(tmp_path / "port.h5")), formsim.open(str(tmp_path / "builtin.h5"))
    truth = ported.series("solo", "truth")
    assert truth.shape[0] > 5000
    names = ported.series_names()
    assert names == builtin.series_names() and "solo" in names
    for robot, series in names.items():
        for name in series:
            assert np.array_equal(ported.series(robot, name), builtin.series(robot, name),
                                  equal_nan=True), (robot, name)
    assert ported.metrics == builtin.metrics
    # ... and the run formsim.Simulation steps for the same scenario.
    sim = formsim.Simulation(port)
    sim.run()
    assert sim.metrics() == ported.metrics


def test_list_controllers_loads_a_python_plugin(tmp_path, cli):
    shutil.copy(os.path.join(EXAMPLES, "giovanni.py"), tmp_path / "giovanni.py")
    r = run(cli, "list", "controllers", "--plugin", str(tmp_path / "giovanni.py"), "--json")
    assert r.returncode == 0, r.stderr
    entries = {c["name"]: c for c in json.loads(r.stdout)}
    assert "giovanni" in entries and "giovanni_py" in entries
    params = {p["name"]: p for p in entries["giovanni_py"]["params"]}
    assert float(params["speed"]["default"]) == 0.3 and params["speed"]["unit"] == "m/s"


def test_an_exception_in_formsim_run_is_exit_1_with_the_traceback(tmp_path, cli):
    out = tmp_path / "run.h5"
    r = run(cli, "run", picky_scenario(tmp_path, bad="raise"), "-o", str(out))
    assert r.returncode == 1, (r.returncode, r.stderr)
    assert "robot 'solo', tick 51: the Python controller 'picky' command() raised" in r.stderr
    assert "Traceback (most recent call last)" in r.stderr
    assert "ZeroDivisionError: picky at 0.51" in r.stderr and "picky.py\", line" in r.stderr
    assert not out.exists()


def test_a_nan_command_in_formsim_run_is_exit_1_naming_robot_and_tick(tmp_path, cli):
    r = run(cli, "run", picky_scenario(tmp_path, bad="nan"), "-o", str(tmp_path / "run.h5"))
    assert r.returncode == 1, (r.returncode, r.stderr)
    assert "robot 'solo', tick 51" in r.stderr and "not finite" in r.stderr, r.stderr


def write_sweep(tmp_path, seeds=3):
    path = tmp_path / "sweep.yaml"
    path.write_text(f"base: picky.yaml\nseeds: {seeds}\nsweep:\n  grid:\n"
                    "    robots.solo.controller.bad: [none, raise, nan]\n")
    return str(path)


def test_a_sweep_of_a_python_controller_fails_only_the_runs_that_raise(tmp_path, cli):
    picky_scenario(tmp_path)
    experiment = write_sweep(tmp_path)
    tables = []
    for jobs in ("1", "2"):
        out = tmp_path / f"sweep{jobs}.h5"
        r = run(cli, "sweep", experiment, "-o", str(out), "-j", jobs)
        assert r.returncode == 0, r.stderr
        assert "3 ok, 0 broken, 6 failed" in r.stdout, r.stdout
        runs = formsim.open(str(out)).runs
        tables.append(runs)
        by_value = {v: g for v, g in runs.groupby("robots.solo.controller.bad")}
        assert (by_value["none"]["status"] == "ok").all()
        assert (by_value["raise"]["status"] == "failed").all()
        assert by_value["raise"]["message"].str.contains("ZeroDivisionError: picky at 0.51").all()
        assert by_value["raise"]["message"].str.contains("Traceback").all()
        assert by_value["nan"]["message"].str.contains("robot 'solo', tick 51").all()
    # The same rows whatever the worker count (the runs are processes either way).
    a, b = (t.drop(columns=[c for c in t.columns if "wall" in c]) for t in tables)
    assert a.equals(b)


def test_a_memory_limit_needs_no_isolate_when_the_runs_are_processes_anyway(tmp_path, cli):
    # A sweep of a Python controller runs each run in a child: the limit is that child's.
    picky_scenario(tmp_path)
    experiment = write_sweep(tmp_path)
    out = tmp_path / "limited.h5"
    r = run(cli, "sweep", experiment, "-o", str(out), "--memory-limit", "4000")
    assert r.returncode == 0, r.stderr
    assert "3 ok, 0 broken, 6 failed" in r.stdout, r.stdout
    # A sweep whose runs would be threads still needs --isolate for a limit.
    plain = tmp_path / "plain.yaml"
    plain.write_text(f"base: {os.path.join(TOP, 'scenarios', 'eight_single.yaml')}\nseeds: 2\n"
                     "set: {duration: 1}\n")
    r = run(cli, "sweep", str(plain), "-o", str(tmp_path / "plain.h5"), "--memory-limit", "4000")
    assert r.returncode == 2 and "needs --isolate" in r.stderr, r.stderr


def test_a_sweep_of_a_python_controller_from_python_runs_in_processes(tmp_path):
    picky_scenario(tmp_path)
    runs = formsim.sweep(write_sweep(tmp_path, seeds=2), jobs=2, output=str(tmp_path / "s.h5"))
    assert list(runs["status"].value_counts().sort_index().items()) == [("failed", 4), ("ok", 2)]


def test_regress_runs_a_case_with_a_python_controller(tmp_path, cli):
    port = port_scenario(tmp_path)
    cases = tmp_path / "cases.yaml"
    cases.write_text(
        "baselines: baselines\n"
        f"tolerances: {os.path.join(TOP, 'tests', 'regression', 'tolerances.yaml')}\n"
        "ensemble: {members: 4, k: 2, quantiles: [0.1, 0.5, 0.9], start_jitter: 0.01}\n"
        "cases:\n"
        f"  - {{id: port, what: the port, scenario: {port}, mode: deterministic}}\n"
        f"  - {{id: port_ensemble, what: the port, scenario: {port}, mode: ensemble}}\n")
    (tmp_path / "baselines").mkdir()
    r = run(cli, "regress", str(cases), "--update", "-j", "2")
    assert r.returncode == 0, r.stderr
    r = run(cli, "regress", str(cases), "-j", "2")
    assert r.returncode == 0, r.stderr
    assert "PASS port (deterministic)" in r.stdout and "PASS port_ensemble (ensemble)" in r.stdout
    # The port's baseline is the built-in's, value for value.
    (tmp_path / "builtin").mkdir()
    builtin = tmp_path / "builtin.yaml"
    builtin.write_text(open(cases).read().replace("baselines: baselines", "baselines: builtin")
                       .replace(f"scenario: {port}, mode: deterministic",
                                f"scenario: {SINGLE}, mode: deterministic"))
    r = run(cli, "regress", str(builtin), "--update", "-j", "2")
    assert r.returncode == 0, r.stderr

    def values(path):
        return [line for line in open(path) if not line.startswith("#")]
    assert values(tmp_path / "baselines" / "port.csv") == values(tmp_path / "builtin" / "port.csv")
    assert len(values(tmp_path / "builtin" / "port.csv")) > 10


def test_view_of_a_run_with_a_python_controller(tmp_path, cli):
    out = tmp_path / "run.h5"
    assert run(cli, "run", port_scenario(tmp_path), "-o", str(out)).returncode == 0
    r = run(cli, "view", str(out))
    assert r.returncode == 0, r.stderr
    page = (tmp_path / "run.html").read_text()
    assert "giovanni_py" in page


def test_a_run_without_python_plugins_does_not_start_python(tmp_path, cli):
    """The host is loaded only for a `.py` plugin: a plain run maps no libpython."""
    r = subprocess.run(["strace", "-f", "-e", "trace=openat", cli, "run", SINGLE, "-o",
                        str(tmp_path / "run.h5")], capture_output=True, text=True, timeout=120)
    if r.returncode != 0 and "strace" in r.stderr and "not found" in r.stderr:
        pytest.skip("no strace")
    assert r.returncode == 0, r.stderr[-2000:]
    assert not re.search(r"libpython|formsim_python_host", r.stderr)
    r = subprocess.run(["strace", "-f", "-e", "trace=openat", cli, "validate",
                        port_scenario(tmp_path)], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and re.search(r"formsim_python_host", r.stderr)
