"""A run stepped from Python is `formsim run`'s, bit for bit: every shipped scenario, stepped one
tick at a time, in stretches or to the end, saved and compared with the CLI's run file dataset by
dataset and attribute by attribute."""

import os
import re
import subprocess

import h5py
import numpy as np
import pytest

import formsim

TOP = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))

# Every shipped scenario (a new one fails test_every_shipped_scenario_is_covered until listed):
# (name, seed, overrides, how Python steps it). Long scenarios get a short duration here, which
# both sides apply the same way, so that the whole file stays a few seconds.
CASES = [
    ("eight_single", 1, {}, "tick"),
    ("eight_single_amcl", 2, {"duration": 20}, "tick"),
    ("eight_distance", 3, {"network.jitter": 2}, "stretch"),
    ("eight_distance_amcl", 1, {"duration": 20}, "run"),
    ("eight_distance_far", 5, {"robots.follower.controller.speed_control": "hysteresis"}, "tick"),
    ("eight_offset", 3, {}, "stretch"),
    ("eight_offset_amcl", 1, {"duration": 20}, "tick"),
    ("eight_offset_origin", 4, {}, "run"),
    ("eight_offset_r1", 1, {"duration": 90}, "tick"),
    ("platoon_10", 2, {"duration": 40}, "stretch"),
    ("platoon_50", 1, {"duration": 10}, "run"),
    ("v_formation", 6, {"duration": 40}, "tick"),
    ("eight_separation_bearing", 2, {"duration": 20}, "stretch"),
    ("wedge5_separation_separation", 1, {"duration": 20}, "run"),
    ("consensus4", 3, {"duration": 20}, "tick"),
    ("virtual_structure_wedge", 4, {"duration": 20}, "stretch"),
    ("wedge5", 2, {"duration": 30}, "tick"),
    ("warehouse_gap", 3, {"duration": 20}, "stretch"),
    ("swap8_barrier", 2, {"duration": 15}, "stretch"),
    ("swap8", 1, {"duration": 15}, "tick"),
    ("office20_global", 3, {"duration": 20}, "stretch"),
    ("office50_global", 2, {"duration": 20}, "tick"),
    ("office50_slam_global", 1, {"duration": 20}, "run"),
]


def cli_args(overrides):
    """The same overrides as --set text, written by hand: the CLI side must not share the
    package's conversion it checks."""
    out = []
    for key, value in overrides.items():
        out += ["--set", f"{key}={value}"]
    return out


# Where the build and the scenario came from: a binary and a module built at different commits
# differ there, and nowhere else.
PROVENANCE = {"git_revision", "scenario_file"}


def walk(f):
    """{path: object} of every group and dataset below the root."""
    found = {"/": f}
    f.visititems(lambda name, obj: found.__setitem__("/" + name, obj))
    return found


def assert_same_files(a_path, b_path):
    with h5py.File(a_path, "r") as a, h5py.File(b_path, "r") as b:
        objects_a, objects_b = walk(a), walk(b)
        assert sorted(objects_a) == sorted(objects_b)
        datasets = 0
        for name, obj in objects_a.items():
            other = objects_b[name]
            assert type(obj) is type(other), name
            assert sorted(obj.attrs) == sorted(other.attrs), name
            for attr in obj.attrs:
                if name == "/" and attr in PROVENANCE:
                    continue
                x, y = obj.attrs[attr], other.attrs[attr]
                assert np.asarray(x).tobytes() == np.asarray(y).tobytes(), f"{name} @{attr}"
            if isinstance(obj, h5py.Dataset):
                assert obj.dtype == other.dtype and obj.shape == other.shape, name
                # Bytes, not values: -0.0 and NaN payloads count.
                assert obj[()].tobytes() == other[()].tobytes(), name
                datasets += 1
        assert datasets >= 10


@pytest.mark.parametrize("name,seed,overrides,stepping", CASES, ids=[c[0] for c in CASES])
def test_python_run_is_the_cli_run(tmp_path, scenario, cli, name, seed, overrides, stepping):
    path = scenario(name)
    subprocess.run([cli, "run", path, "-o", str(tmp_path / "cli.h5"), "--seed", str(seed)]
                   + cli_args(overrides), check=True, capture_output=True)

    sim = formsim.Simulation(path, seed=seed, set=overrides)
    if stepping == "tick":
        ticks = 0
        while not sim.done:
            assert sim.step() == 1
            ticks += 1
        assert sim.step() == 0 and ticks == sim.tick
    elif stepping == "stretch":
        while sim.step(997) == 997:  # a prime: stretches end anywhere in the record cycle
            pass
    else:
        assert sim.run() == sim.tick
    assert sim.done
    sim.save(tmp_path / "py.h5")
    assert_same_files(tmp_path / "cli.h5", tmp_path / "py.h5")


def test_every_shipped_scenario_is_covered():
    shipped = {n[:-5] for n in os.listdir(os.path.join(TOP, "scenarios")) if n.endswith(".yaml")}
    assert shipped == {c[0] for c in CASES}


def test_hash_is_the_golden_hash_of_the_reference_run(scenario):
    # The value the C++ determinism test pins, read from it: this run is that run.
    text = open(os.path.join(TOP, "tests", "integration", "determinism_test.cpp")).read()
    golden = int(re.search(r"kGoldenEightSingle = (0x[0-9a-f]+)ULL", text).group(1), 16)
    sim = formsim.Simulation(scenario("eight_single"))
    while not sim.done:
        sim.step()
    assert sim.hash() == golden


def test_stepping_ways_agree_mid_run(scenario):
    # Tick by tick, in stretches and through run(): the same state at the same tick.
    a = formsim.Simulation(scenario("eight_offset"), seed=9, set={"duration": 5})
    b = formsim.Simulation(scenario("eight_offset"), seed=9, set={"duration": 5})
    for _ in range(250):
        a.step()
    assert b.step(250) == 250
    assert a.tick == b.tick == 250 and a.time == b.time == 250 * a.dt
    assert a.hash() == b.hash()
    np.testing.assert_array_equal(a.poses(), b.poses())
    a.run()
    b.run()
    assert a.hash() == b.hash() and a.metrics() == b.metrics()
