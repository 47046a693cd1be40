"""analysis/open_loop_amcl.py: the robot of an open-loop run drives exactly (the same bits) the
trajectory of a robot on `localization: truth`, so its filter sees the odometry and scans of a
correctly driven route, while its estimate is the filter's own (not the truth); a scenario it
cannot take is exit 2 naming it."""

import os

import h5py
import numpy as np

from conftest import DATA, TOP, formsim_cli, run_script

LAB = os.path.join(TOP, "scenarios", "eight_single_amcl.yaml")
LINE = "robots.solo.path={type: line, from: [0, 0], to: [2.5, 2.5], spacing: 0.5}"
# Far from the truth, no doubt and no recovery: in the loop the robot would drive its belief.
WRONG = ["robots.solo.amcl.initial_pose=[-4.0, -2.0, 0.785]",
         "robots.solo.amcl.initial_cov=[0.0001, 0.0001, 0.0001]", "duration=30"]


def test_the_robot_drives_the_truths_trajectory(tmp_path):
    sets = [a for s in [LINE] + WRONG for a in ("--set", s)]
    result = run_script("open_loop_amcl.py", LAB, "--seeds", "3", "-o", tmp_path / "ol", *sets)
    assert result.returncode == 0, result.stderr
    # The same robot on the truth: without its laser and filter.
    scenario = open(LAB).read()
    start, end = scenario.index("    laser:"), scenario.index("    path:")
    plain = tmp_path / "plain.yaml"
    plain.write_text((scenario[:start] + scenario[end:])
                     .replace("localization: amcl", "localization: truth")
                     .replace("map: maps/lab.yaml", f"map: {TOP}/scenarios/maps/lab.yaml"))
    formsim_cli("run", plain, "--seed", 3, "--set", LINE, "--set", "duration=30", "-o",
                tmp_path / "truth.h5")
    with h5py.File(tmp_path / "ol" / "3.h5") as a, h5py.File(tmp_path / "truth.h5") as b:
        ta, tb = a["/robots/solo/truth"][:], b["/robots/solo/truth"][:]
        assert ta.shape == tb.shape and np.array_equal(ta, tb)
        assert "finish_time" in a["/robots/solo"].attrs
        # The filter believed the wrong start and kept it: its estimate is not the truth.
        assert a["/robots/solo/localization_error"][-1] > 2.0
        assert a["/robots/solo"].attrs["localization"].decode() == "amcl"


def test_a_scenario_without_an_amcl_giovanni_robot_is_exit_2(tmp_path):
    result = run_script("open_loop_amcl.py", os.path.join(DATA, "trio.yaml"), "--seeds", "1",
                        "-o", tmp_path)
    assert result.returncode == 2
    assert "no robot with localization: amcl and a giovanni controller" in result.stderr
    assert os.listdir(tmp_path) == []
