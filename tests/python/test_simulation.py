"""formsim.Simulation: robots, poses, metrics, scans, save, version, and bad input as
formsim.ConfigError with the file, line and key the CLI names."""

import math
import os
import subprocess

import numpy as np
import pytest

import formsim


def test_version_is_the_cli_version(cli):
    out = subprocess.run([cli, "--version"], check=True, capture_output=True, text=True).stdout
    assert formsim.__version__ in out.split()


def test_robots_and_their_arrays(scenario):
    sim = formsim.Simulation(scenario("eight_offset"), seed=2, set={"duration": 3})
    assert list(sim.robots) == ["leader", "follower"] == sim.names
    sim.step(100)
    follower = sim.robots["follower"]
    for attr in ("truth", "estimate", "odometry"):
        value = getattr(follower, attr)
        assert value.shape == (3,) and value.dtype == np.float64 and np.all(np.isfinite(value))
    assert follower.command.shape == (2,)
    assert follower.command[0] > 0  # driving after a second
    # A copy: stepping on does not change what was read.
    before = follower.truth.copy()
    held = follower.truth
    sim.step(50)
    np.testing.assert_array_equal(held, before)
    assert not np.array_equal(follower.truth, before)
    # Odometry drifts from the truth, but not far in 1.5 s.
    assert 0 < np.hypot(*(follower.truth - follower.odometry)[:2]) < 0.05
    with pytest.raises(KeyError, match="robots: leader, follower"):
        sim.robots["nobody"]


def test_poses_is_every_robots_truth(scenario):
    sim = formsim.Simulation(scenario("platoon_10"), set={"duration": 2})
    sim.step(77)
    poses = sim.poses()
    assert poses.shape == (10, 3) and poses.dtype == np.float64
    for i, name in enumerate(sim.robots):
        np.testing.assert_array_equal(poses[i], sim.robots[name].truth)
    # A new array each call.
    poses[:] = 0
    assert np.any(sim.poses() != 0)


def test_metrics_after_run_are_the_cli_metrics(tmp_path, scenario, cli):
    import json
    path = scenario("eight_distance")
    out = subprocess.run([cli, "run", path, "-o", str(tmp_path / "r.h5"), "--json",
                          "--set", "duration=20"], check=True, capture_output=True, text=True)
    sim = formsim.Simulation(path, set={"duration": 20})
    sim.run()
    expected = json.loads(out.stdout)
    got = sim.metrics()
    assert set(got) == {"leader", "follower"} and "formation_error_mean" in got["follower"]
    assert got.keys() == expected.keys()
    for robot, metrics in expected.items():
        assert metrics.keys() == got[robot].keys()
        for k, v in metrics.items():  # JSON null is NaN (a metric with no samples)
            assert (v is None and math.isnan(got[robot][k])) or v == got[robot][k], (robot, k)


def test_scan_where_there_is_a_laser(scenario):
    # Only AMCL reads this laser: the beams the filter does not read are not cast (NaN).
    sim = formsim.Simulation(scenario("eight_single_amcl"), set={"duration": 2})
    assert sim.robots["solo"].scan.shape == (0,)  # no scan before the first tick
    sim.step(10)
    ranges = sim.robots["solo"].scan
    assert ranges.ndim == 1 and len(ranges) > 100
    cast = ranges[~np.isnan(ranges)]
    assert 10 < len(cast) < len(ranges) and np.all(cast > 0)
    # Recorded scans cast every beam.
    recorded = formsim.Simulation(scenario("eight_single_amcl"),
                                  set={"duration": 2, "robots.solo.laser.record": True})
    recorded.step(10)
    every = recorded.robots["solo"].scan
    assert every.shape == ranges.shape and np.all(np.isfinite(every)) and np.all(every > 0)
    assert formsim.Simulation(scenario("eight_single"), set={"duration": 1}).robots["solo"].scan \
        is None


def test_run_ends_and_time_is_ticks_times_dt(scenario):
    sim = formsim.Simulation(scenario("eight_single"), set={"duration": 1.5})
    assert (sim.tick, sim.time, sim.done) == (0, 0.0, False)
    assert sim.run() == sim.max_ticks == 150
    assert sim.done and sim.time == 150 * sim.dt
    assert sim.step() == 0 and sim.step(10) == 0 and sim.run() == 0


def test_set_values_of_every_kind(scenario):
    # Floats keep every bit (repr), lists and booleans are YAML, a str is YAML text.
    sim = formsim.Simulation(scenario("eight_offset"), seed=4, set={
        "duration": 0.1 + 0.2, "robots.follower.start": (0.0, -0.4, 0.785),
        "record.events": True, "robots.follower.controller.speed": np.float64(0.25),
        "physics.rate": 100})
    assert sim.max_ticks == round((0.1 + 0.2) * 100) and sim.seed == 4
    assert "0.30000000000000004" in sim.scenario_yaml
    np.testing.assert_allclose(sim.robots["follower"].truth, [0.0, -0.4, 0.785], atol=1e-6)


def test_save_refuses_an_existing_file_unless_forced(tmp_path, scenario):
    sim = formsim.Simulation(scenario("eight_single"), set={"duration": 0.5})
    with pytest.raises(RuntimeError, match="call run"):
        sim.save(tmp_path / "run.h5")
    assert not os.path.exists(tmp_path / "run.h5")
    sim.run()
    target = tmp_path / "run.h5"
    target.write_bytes(b"keep me")
    with pytest.raises(formsim.ConfigError) as error:
        sim.save(target)
    assert target.read_bytes() == b"keep me" and str(target) in str(error.value)
    sim.save(target, force=True)
    assert target.read_bytes()[:8] == b"\x89HDF\r\n\x1a\n"


def write(tmp_path, text):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    return str(path)


def test_config_error_names_file_line_and_key(tmp_path, scenario, cli):
    text = open(scenario("eight_single")).read().replace("speed:", "spede:", 1)
    path = write(tmp_path, text)
    with pytest.raises(formsim.ConfigError) as error:
        formsim.Simulation(path)
    e = error.value
    assert isinstance(e, ValueError)
    assert e.file == path and e.key.endswith("spede")
    assert e.line == text.splitlines().index(
        next(l for l in text.splitlines() if "spede:" in l)) + 1
    assert "did you mean 'speed'" in e.message
    # The CLI's message, word for word.
    out = subprocess.run([cli, "validate", path], capture_output=True, text=True)
    assert out.returncode == 2 and f"formsim: error: {e}" in out.stderr


@pytest.mark.parametrize("overrides,key,fragment", [
    ({"duration": "abc"}, "duration", ""),
    ({"duration": -1.0}, "duration", ""),
    ({"duration": float("nan")}, "duration", ""),
    ({"robots.follower.controller.speed": float("inf")}, "robots.follower.controller.speed", ""),
    ({"robots.follower.controller.nonsense": 1}, "robots.follower.controller.nonsense", ""),
    ({"network.jitter": [1, 2]}, "network.jitter", ""),
    ({"duration": {"a": 1}}, "duration", "not a YAML scalar or list"),
    ({"duration": None}, "duration", "not a YAML scalar or list"),
    ({"": 1}, "", "not a dotted key"),
    ({"a=b": 1}, "a=b", "not a dotted key"),
])
def test_bad_overrides_are_config_errors(scenario, cli, overrides, key, fragment):
    path = scenario("eight_offset")
    with pytest.raises(formsim.ConfigError) as error:
        formsim.Simulation(path, set=overrides)
    e = error.value
    assert e.key == key and fragment in str(e)
    assert e.file in ("--set", path)
    if not fragment:  # a value --set can spell: the CLI's very message
        value = next(iter(overrides.values()))
        text = value
        if isinstance(value, float) and not math.isfinite(value):
            text = ".nan" if math.isnan(value) else ".inf"
        if isinstance(value, list):
            text = "[" + ", ".join(map(str, value)) + "]"
        out = subprocess.run([cli, "validate", path, "--set", f"{key}={text}"],
                             capture_output=True, text=True)
        assert out.returncode == 2 and f"formsim: error: {e}" in out.stderr


def test_a_missing_scenario_is_a_config_error(tmp_path):
    with pytest.raises(formsim.ConfigError) as error:
        formsim.Simulation(tmp_path / "absent.yaml")
    assert "absent.yaml" in str(error.value)


def test_set_must_be_a_dict(scenario):
    with pytest.raises(TypeError):
        formsim.Simulation(scenario("eight_single"), set=["duration=1"])


def test_an_unloaded_simulation_raises_instead_of_crashing():
    # Simulation.__new__ without __init__ (as copy or pickle machinery might make one).
    sim = formsim.Simulation.__new__(formsim.Simulation)
    assert "not loaded" in repr(sim)
    for call in (lambda: sim.tick, lambda: sim.step(), lambda: sim.poses(), lambda: sim.save("x")):
        with pytest.raises(AttributeError):
            call()


def test_another_thread_cannot_touch_a_simulation_being_stepped(scenario):
    # step(n) releases the GIL; meanwhile every other call refuses instead of racing the state.
    import threading
    sim = formsim.Simulation(scenario("platoon_50"), set={"duration": 6})
    worker = threading.Thread(target=sim.run)
    worker.start()
    refused = 0
    while worker.is_alive():
        try:
            sim.poses()
        except RuntimeError as e:
            assert "another thread" in str(e)
            refused += 1
    worker.join()
    assert refused > 0 and sim.done
    alone = formsim.Simulation(scenario("platoon_50"), set={"duration": 6})
    alone.run()
    assert alone.hash() == sim.hash()


@pytest.mark.parametrize("seed", [-1, 2**53, 2**64, 1.0, "3", True])
def test_seed_in_the_range_of_dash_dash_seed(scenario, seed):
    with pytest.raises(formsim.ConfigError) as error:
        formsim.Simulation(scenario("eight_single"), seed=seed)
    assert error.value.key == "seed" and "2^53 - 1" in str(error.value)


def test_largest_seed_is_taken(scenario):
    assert formsim.Simulation(scenario("eight_single"), seed=2**53 - 1).seed == 2**53 - 1


def test_ctrl_c_stops_a_long_run_at_a_tick_boundary(scenario, python_handles_ctrl_c):
    # SIGINT during run() (which runs without the GIL) is a KeyboardInterrupt soon after, with
    # the simulation at a whole tick that can be stepped on.
    import signal
    import threading
    import time
    sim = formsim.Simulation(scenario("platoon_50"))
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        sim.run()
    elapsed = time.monotonic() - start
    timer.join()
    assert not sim.done and sim.tick > 0 and elapsed < 3
    tick = sim.tick
    assert sim.step(3) == 3 and sim.tick == tick + 3
