"""formsim_h5.read_scene reads the /scene a real formsim writes; plot_run draws its world."""

import os
import subprocess

import numpy as np
import pytest

import formsim_h5
import plot_run

TOP = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
CLI = os.environ.get("FORMSIM_CLI", os.path.join(TOP, "build", "release", "src", "cli", "formsim"))
needs_cli = pytest.mark.skipif(not os.access(CLI, os.X_OK), reason=f"no formsim binary at {CLI}")


def _formsim(*args, cwd):
    subprocess.run([CLI, *args], cwd=cwd, check=True, capture_output=True, timeout=300)


@needs_cli
def test_run_scene_holds_bodies_lasers_controllers_and_the_map(tmp_path):
    _formsim("run", os.path.join(TOP, "scenarios", "eight_offset_amcl.yaml"),
             "--set", "duration=1", "--set", "robots.follower.body.length=0.7",
             "-o", "run.h5", cwd=tmp_path)
    scene = formsim_h5.read_scene(str(tmp_path / "run.h5"))
    assert list(scene.robots) == ["leader", "follower"]  # scenario order
    follower = scene.robots["follower"]
    assert follower["length"] == 0.7 and scene.robots["leader"]["length"] == 0.58
    assert follower["controller"] == "offset_follower"
    np.testing.assert_array_equal(follower["params"]["offset"], [1.0, 1.0])
    assert follower["laser"]["range_max"] > 0
    assert scene.grid["cells"].shape == (160, 280) and scene.grid["cells"].dtype == np.int8
    assert scene.grid["resolution"] == 0.05
    # The trajectory figure draws that grid under the robots.
    fig = plot_run.trajectory_figure(formsim_h5.read_run(str(tmp_path / "run.h5")),
                                     {"leader": "C0", "follower": "C1"}, [])
    assert len(fig.axes[0].images) == 1


@needs_cli
def test_each_series_has_its_own_world(tmp_path):
    (tmp_path / "x.yaml").write_text(
        f"name: x\nbase: {os.path.join(TOP, 'scenarios', 'eight_single.yaml')}\n"
        "set: {duration: 1}\nsweep:\n  grid:\n"
        "    world.boxes: [[{center: [5, 5], size: [1, 1]}], [{center: [-5, 4], size: [2, 1]}]]\n")
    _formsim("sweep", "x.yaml", "--series", "-q", "-o", "s.h5", cwd=tmp_path)
    first = formsim_h5.read_scene(str(tmp_path / "s.h5"), "/series/0")
    second = formsim_h5.read_scene(str(tmp_path / "s.h5"), "/series/1")
    np.testing.assert_array_equal(first.boxes[0][0], [5.0, 5.0])
    np.testing.assert_array_equal(second.boxes[0][1], [2.0, 1.0])
    # eight_single's arena: one closed wall of four corners, no map.
    assert first.grid is None and len(first.walls) == 1
    assert first.walls[0][1] and first.walls[0][0].shape == (4, 2)


def test_a_file_without_scene_has_none():
    old = os.path.join(TOP, "tests", "data", "invalid", "h5", "old_run.h5")
    assert formsim_h5.read_scene(old) is None
