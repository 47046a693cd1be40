"""formsim's robot_attrs() (added for plot_run.py and report.py): the attributes of each
/robots/<name> group, of a run file and of a sweep's stored run, as the scenario sets them."""

import math

import pytest

import formsim
from conftest import TOP, formsim_cli

OLD_RUN = f"{TOP}/tests/data/invalid/h5/old_run.h5"


def test_run_file(trio_run):
    attrs = formsim.open(trio_run).robot_attrs()
    assert attrs["leader"] == {"controller": "leader", "localization": "odometry"}
    assert attrs["dist"] == {"controller": "distance_follower", "localization": "odometry",
                             "leader": "leader", "formation_kind": "along_track",
                             "d_target": 1.5, "band": 0.15}
    off = attrs["off"]
    assert (off["formation_kind"], off["localization"], off["band"]) == ("offset", "truth", 0.2)
    assert off["d_target"] == pytest.approx(math.sqrt(2))
    assert (off["offset_x"], off["offset_y"]) == (1.0, 1.0)
    # formsim 0.1.0 wrote no formation attributes for a robot without a leader either.
    assert formsim.open(OLD_RUN).robot_attrs() == {
        "solo": {"controller": "giovanni", "localization": "odometry"}}


def test_stored_run_of_a_sweep(tmp_path):
    out = tmp_path / "s.h5"
    formsim_cli("sweep", f"{TOP}/tests/data/experiments/decimal_range.yaml", "--series",
                "-o", out, "-q")
    sweep = formsim.open(out)
    for index in (0, 5):
        follower = sweep.series(index).robot_attrs()["follower"]
        assert follower["leader"] == "leader" and follower["formation_kind"] == "offset"
        assert follower["d_target"] == pytest.approx(math.sqrt(2))
