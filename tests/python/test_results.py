"""formsim.open, formsim.sweep and dict scenarios against what the CLI writes and prints: the
metrics of `formsim run --json`, the datasets as h5py reads them, the scenario the scene came
from, the CSV of `formsim export --csv`, and the hash of the same scenario given as a file."""

import csv
import io
import json
import math
import os
import subprocess

import h5py
import numpy as np
import pytest
import yaml

import formsim

TOP = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
AMCL = os.path.join(TOP, "scenarios", "eight_offset_amcl.yaml")
SINGLE = os.path.join(TOP, "scenarios", "eight_single.yaml")
SMOKE = os.path.join(TOP, "experiments", "smoke.yaml")
# Every optional series on: scans, particle clouds, contact times, waiting flags.
AMCL_SETS = ["duration=1.5", "robots.leader.amcl.record_particles=25", "record.events=true",
             "robots.leader.laser.record=true"]


def run_cli(cli, *args):
    return subprocess.run([cli, *args], check=True, capture_output=True, text=True).stdout


@pytest.fixture(scope="module")
def amcl_run(tmp_path_factory):
    """(run file, the metrics `formsim run --json` printed for it)."""
    import conftest

    path = str(tmp_path_factory.mktemp("run") / "amcl.h5")
    args = ["run", AMCL, "-o", path, "--json"]
    for s in AMCL_SETS:
        args += ["--set", s]
    printed = json.loads(run_cli(conftest.CLI, *args))
    return path, printed


@pytest.fixture(scope="module")
def smoke_sweep(tmp_path_factory):
    """(sweep file with series, the DataFrame formsim.sweep returned)."""
    path = str(tmp_path_factory.mktemp("sweep") / "smoke.h5")
    runs = formsim.sweep(SMOKE, jobs=2, output=path, series=True, quiet=True)
    return path, runs


def text(value):
    """An h5py string attribute (bytes for formsim's fixed-length strings) as str."""
    return value.decode() if isinstance(value, bytes) else value


def same(a, b):
    return a == b or (isinstance(a, float) and isinstance(b, float) and math.isnan(a)
                      and math.isnan(b))


def test_run_file_metrics_are_the_clis(amcl_run):
    path, printed = amcl_run
    f = formsim.open(path)
    assert isinstance(f, formsim.RunFile)
    assert set(f.metrics) == set(printed) == {"leader", "follower"}
    for robot, m in printed.items():
        assert set(f.metrics[robot]) == set(m)
        for k, v in m.items():
            assert same(f.metrics[robot][k], float("nan") if v is None else v), (robot, k)


def test_run_file_provenance(amcl_run, cli):
    path, _ = amcl_run
    f = formsim.open(path)
    with h5py.File(path) as h:
        assert f.seed == h.attrs["seed"] == 1
        assert f.dt == h.attrs["dt"] == 0.01
        assert f.ticks == h.attrs["ticks"] == 150
        assert f.end_reason == "duration"
        assert f.scenario == text(h.attrs["scenario"])
        assert f.git_revision == text(h.attrs["git_revision"])
    assert f.formsim_version == formsim.__version__
    assert f.scenario_name == "eight_offset_amcl"
    assert f.robots == ["leader", "follower"]
    assert "duration: 1.5" in f.scenario


def test_every_series_is_h5pys_dataset(amcl_run):
    path, _ = amcl_run
    f = formsim.open(path)
    names = f.series_names()
    # The opt-in series and the derived ones are all there to compare.
    for want in ("scan", "scan_time", "particle_pose", "particle_weight", "particle_offset",
                 "contact_time", "waiting", "localization_error", "heading_error"):
        assert want in names["leader"], want
    assert "target_distance" in names["follower"] and "distance_error" in names["follower"]
    with h5py.File(path) as h:
        np.testing.assert_array_equal(f.time, h["time"][()])
        compared = 0
        for robot, datasets in names.items():
            assert sorted(datasets) == sorted(h["robots"][robot])
            for name in datasets:
                mine, theirs = f.series(robot, name), h["robots"][robot][name][()]
                assert mine.dtype == theirs.dtype, (robot, name)
                assert mine.shape == theirs.shape, (robot, name)
                np.testing.assert_array_equal(mine, theirs, err_msg=f"{robot}/{name}")
                compared += 1
    assert compared >= 25
    with pytest.raises(KeyError, match="no series 'nope'"):
        f.series("leader", "nope")
    with pytest.raises(KeyError, match="no robot 'nobody'"):
        f.series("nobody", "truth")


def test_scene_matches_the_scenario(amcl_run):
    path, _ = amcl_run
    scene = formsim.open(path).scene
    with open(AMCL) as fh:
        spec = yaml.safe_load(fh)
    assert scene["name"] == "eight_offset_amcl" and scene["dt"] == 0.01
    assert list(scene["robots"]) == list(spec["robots"])
    for name, r in spec["robots"].items():
        s = scene["robots"][name]
        np.testing.assert_array_equal(s["start"], r["start"])
        assert s["body"]["e_d"] == r["body"]["e_d"] and s["body"]["e_b"] == r["body"]["e_b"]
        assert s["encoders"]["noise_density"] == r["encoders"]["noise_density"]
        assert s["localization"] == "amcl"
        assert s["controller"] == r["controller"]["type"]
        assert s["controller_params"]["speed"] == r["controller"]["speed"]
        assert s["laser"]["beams"] == r["laser"]["beams"] == 271
        assert s["amcl"]["min_particles"] == r["amcl"]["min_particles"]
        assert s["leader"] == r.get("leader", "")
    np.testing.assert_array_equal(scene["robots"]["follower"]["controller_params"]["offset"],
                                  [1.0, 1.0])
    assert scene["network"]["latency"] == spec["network"]["latency"]
    grid = scene["world"]["map"]["cells"]
    assert grid.dtype == np.int8 and grid.ndim == 2 and grid.size > 1000
    assert set(np.unique(grid)) <= {-1, 0, 100} and (grid == 100).any()
    assert scene["world"]["map_file"].endswith("lab.yaml")


def test_scene_walls_and_boxes(tmp_path):
    path = str(tmp_path / "single.h5")
    sim = formsim.Simulation({
        "name": "walls", "duration": 0.1,
        "world": {"walls": [{"points": [[-6.5, -3.5], [6.5, -3.5], [6.5, 3.5]], "closed": False}],
                  "boxes": [{"center": [2.0, 1.0], "size": [0.5, 0.25], "angle": 0.5}]},
        "robots": {"solo": {"start": [0, 0, 0], "controller": {"type": "leader"},
                            "path": {"type": "eight", "radius": 1.5}}}})
    sim.run()
    sim.save(path)
    world = formsim.open(path).scene["world"]
    np.testing.assert_array_equal(world["walls"][0]["points"], [[-6.5, -3.5], [6.5, -3.5],
                                                                [6.5, 3.5]])
    assert world["walls"][0]["closed"] is False
    np.testing.assert_array_equal(world["boxes"], [[2.0, 1.0, 0.5, 0.25, 0.5]])
    assert world["map"] is None


def test_sweep_dataframe_is_the_exported_csv(smoke_sweep, cli):
    path, runs = smoke_sweep
    assert len(runs) == 12 and runs.index.name == "index"
    assert list(runs.index) == sorted(runs.index)
    text = run_cli(cli, "export", path, "--csv")
    rows = list(csv.DictReader(io.StringIO(text)))
    assert len(rows) == 12
    s = formsim.open(path)
    assert isinstance(s, formsim.SweepFile)
    assert s.runs.equals(runs)
    compared = set()
    for row in rows:
        i = int(row["index"])
        mine = runs.loc[i]
        for column, value in row.items():
            if column == "index":
                continue
            name = column
            for prefix in ("params/", "metrics/"):
                if column.startswith(prefix):
                    name = column[len(prefix):].replace("/", ".", 1)
            assert name in runs.columns, column
            got = mine[name]
            if isinstance(got, str):
                assert got == value, (i, column)
            elif value in ("", "nan", "NaN"):
                assert math.isnan(got), (i, column)
            else:
                assert float(value) == got, (i, column)
            compared.add(name)
    assert {"seed", "robots.solo.controller.speed", "status", "message",
            "solo.distance_travelled"} <= compared
    # Every DataFrame column but the derived cause is in the CSV.
    assert set(runs.columns) - compared <= {"cause"}
    broken = runs[runs.status == "broken"]
    assert len(broken) == 4 and (broken.cause == "metric_bound").all()
    assert (runs[runs.status == "ok"].cause == "").all()


def test_sweep_provenance_and_series_view(smoke_sweep):
    path, runs = smoke_sweep
    s = formsim.open(path)
    assert s.run_count == 12 and s.experiment_file.endswith("smoke.yaml")
    assert "eight_single" in s.scenario and len(s.experiment_hash) == 16
    assert sorted(s.param_keys) == ["robots.solo.controller.h", "robots.solo.controller.speed"]
    assert sorted(s.with_series) == list(range(12))
    run = s.series(5)
    assert run.index == 5 and run.seed == runs.loc[5, "seed"]
    assert run.robots == ["solo"]
    assert run.metrics["solo"]["distance_travelled"] == runs.loc[5, "solo.distance_travelled"]
    # The row's simulated ticks are the run's (the benchmark's cost per robot-tick needs them).
    # (C++'s Sweep.ARowEqualsTheSingleRunOfItsScenario checks the value itself.)
    assert runs["ticks"].dtype == np.uint64 and (runs["ticks"] > 0).all()
    assert runs.loc[5, "ticks"] * 0.01 >= run.time[-1]
    assert run.scene["robots"]["solo"]["controller_params"]["speed"] == \
        runs.loc[5, "robots.solo.controller.speed"]
    with h5py.File(path) as h:
        g = h["series/5"]
        np.testing.assert_array_equal(run.time, g["time"][()])
        for name in run.series_names()["solo"]:
            np.testing.assert_array_equal(run.series("solo", name), g["robots/solo"][name][()])
    with pytest.raises(KeyError):
        s.series(12)


def test_sweep_without_output_leaves_nothing(tmp_path, monkeypatch):
    monkeypatch.setenv("TMPDIR", str(tmp_path))
    import tempfile

    monkeypatch.setattr(tempfile, "tempdir", None)
    runs = formsim.sweep(SMOKE, jobs=1, quiet=True, seeds=1, set={"duration": 1})
    assert len(runs) == 6 and (runs.seed == 1).all()
    assert os.listdir(tmp_path) == []


def test_sweep_shows_progress_on_stderr(tmp_path, capfd):
    formsim.sweep(SMOKE, jobs=1, output=str(tmp_path / "p.h5"), seeds=1, set={"duration": 0.5})
    err = capfd.readouterr().err
    assert "6" in err and err.strip() != ""


def test_dict_scenario_gives_the_files_hash():
    with open(SINGLE) as fh:
        d = yaml.safe_load(fh)
    d["duration"] = 3
    from_dict = formsim.Simulation(d, seed=4)
    from_file = formsim.Simulation(SINGLE, seed=4, set={"duration": 3})
    from_dict.run()
    from_file.run()
    assert from_dict.hash() == from_file.hash()
    assert from_dict.metrics() == from_file.metrics()
    assert from_dict.name == "eight_single"


def test_dict_scenario_paths_resolve_against_the_working_directory(monkeypatch):
    with open(AMCL) as fh:
        d = yaml.safe_load(fh)
    d["duration"] = 0.2
    monkeypatch.chdir(os.path.join(TOP, "scenarios"))
    sim = formsim.Simulation(d)  # world.map: maps/lab.yaml, relative to scenarios/
    assert sim.step(5) == 5
    monkeypatch.chdir(TOP)
    with pytest.raises(formsim.ConfigError) as e:
        formsim.Simulation(d)
    assert e.value.file == "<dict>" or "maps/lab.yaml" in str(e.value)
    assert "lab.yaml" in str(e.value)


def test_ctrl_c_stops_a_sweep_that_resume_finishes(tmp_path, python_handles_ctrl_c):
    # SIGINT during formsim.sweep ends it as it ends `formsim sweep`: the runs done are in the
    # file, KeyboardInterrupt follows, and resume=True runs the rest.
    import signal
    import threading
    import time

    path = str(tmp_path / "stopped.h5")
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        # 300 runs of 100 s: some seconds of work, so that the signal at 0.3 s comes mid-sweep
        # however fast the machine (600 runs of 4 s can all be done by then).
        formsim.sweep(SMOKE, jobs=2, output=path, quiet=True, seeds=50, set={"duration": 100})
    assert time.monotonic() - start < 3
    timer.join()
    done = len(formsim.open(path).runs)
    assert 0 < done < 300
    runs = formsim.sweep(SMOKE, jobs=2, output=path, quiet=True, seeds=50, set={"duration": 100},
                         resume=True)
    assert len(runs) == 300 and list(runs.index) == list(range(300))
