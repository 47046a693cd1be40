"""analysis/localization_success.py: its verdict on real runs of the lab (eight_single_amcl on a
short line) agrees with what the run files themselves hold — the robot's finish_time attribute
and its last truth and estimate rows, read here with h5py — for a run that succeeds, one that
completes its path on a wrong belief, and one localized but cut short; a sweep's stored runs
are judged as the same seeds' run files; and the Wilson interval."""

import json
import math
import os

import h5py
import pytest

import localization_success
from conftest import TOP, formsim_cli, run_script

LAB = os.path.join(TOP, "scenarios", "eight_single_amcl.yaml")
LINE = "robots.solo.path={type: line, from: [0, 0], to: [2.5, 2.5], spacing: 0.5}"
CASES = {
    # The filter starts on the true start pose (the default initial pose).
    "right": [],
    # A belief 4.5 m off with the true heading and no room for doubt, recovery off: the robot
    # drives the line in its belief, finishes, and ends where it does not think it is.
    "wrong": ["robots.solo.amcl.initial_pose=[-4.0, -2.0, 0.785]",
              "robots.solo.amcl.initial_cov=[0.0001, 0.0001, 0.0001]", "duration=30"],
    # Localized, but the run ends before the 3.5 m line does.
    "short": ["duration=4"],
}


@pytest.fixture(scope="module")
def lab_runs(tmp_path_factory):
    out = tmp_path_factory.mktemp("lab")
    paths = {}
    for name, sets in CASES.items():
        paths[name] = str(out / f"{name}.h5")
        args = ["run", LAB, "--set", LINE, "-o", paths[name]]
        for s in sets:
            args += ["--set", s]
        formsim_cli(*args)
    return paths


def own_numbers(path):
    """(finish_time or None, position error, wrapped heading error) of the robot 'solo' at the
    last record, from the file's truth and estimate."""
    with h5py.File(path) as f:
        g = f["/robots/solo"]
        finish = float(g.attrs["finish_time"]) if "finish_time" in g.attrs else None
        truth, est = g["truth"][-1], g["estimate"][-1]
    dh = math.remainder(est[2] - truth[2], 2 * math.pi)
    return finish, math.hypot(est[0] - truth[0], est[1] - truth[1]), dh


def verdicts(*paths):
    result = run_script("localization_success.py", *paths, "--json")
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout)


def test_the_verdict_is_the_run_files_own(lab_runs):
    out = verdicts(*lab_runs.values())
    rows = {os.path.basename(r["file"])[:-3]: r for r in out["rows"]}
    assert set(rows) == set(CASES)
    for name, path in lab_runs.items():
        finish, e_pos, e_head = own_numbers(path)
        r = rows[name]
        assert r["robot"] == "solo" and r["seed"] == 1
        assert r["finish_time"] == finish
        assert r["final_position_error"] == pytest.approx(e_pos, abs=1e-9)
        assert r["final_heading_error"] == pytest.approx(e_head, abs=1e-9)
        assert r["success"] == (finish is not None and e_pos <= 0.2 and abs(e_head) <= 0.1)
    # Each case is what it was made to be, so every branch of the verdict is exercised.
    assert rows["right"]["success"]
    assert rows["wrong"]["completed"] and not rows["wrong"]["localized_at_end"]
    assert rows["wrong"]["final_position_error"] > 2.0
    assert not rows["short"]["completed"] and rows["short"]["localized_at_end"]
    s = out["summary"]
    assert (s["runs"], s["successes"], s["completed"], s["localized_at_end"]) == (3, 1, 2, 2)
    assert s["wilson95"] == pytest.approx(list(localization_success.wilson(1, 3)))


def test_tolerances_and_a_directory(lab_runs, tmp_path):
    # Loose enough for the wrong belief: the completed runs succeed, the cut-short one does not.
    result = run_script("localization_success.py", os.path.dirname(lab_runs["right"]),
                        "--position-tol", "100", "--heading-tol", "4", "--json")
    assert result.returncode == 0, result.stderr
    rows = {os.path.basename(r["file"]): r["success"] for r in json.loads(result.stdout)["rows"]}
    assert rows == {"right.h5": True, "wrong.h5": True, "short.h5": False}
    text = run_script("localization_success.py", lab_runs["right"])
    assert text.returncode == 0 and "success: 1 of 1 = 100 %" in text.stdout


def test_bad_input_is_exit_2_naming_it(trio_run, tmp_path):
    result = run_script("localization_success.py", trio_run)
    assert result.returncode == 2
    assert result.stderr.startswith(f"localization_success.py: error: {trio_run}: no robot with "
                                    "localization: amcl")
    missing = tmp_path / "none.h5"
    result = run_script("localization_success.py", missing)
    assert result.returncode == 2 and str(missing) in result.stderr
    assert "Traceback" not in result.stderr
    result = run_script("localization_success.py", tmp_path)
    assert result.returncode == 2 and "without a single .h5 file" in result.stderr


def test_wilson_interval():
    # Closed forms: 0 of n gives [0, z^2 / (n + z^2)]; n of n its mirror image.
    z2 = localization_success.Z95 ** 2
    assert localization_success.wilson(0, 20) == pytest.approx((0.0, z2 / (20 + z2)))
    assert localization_success.wilson(20, 20) == pytest.approx((20 / (20 + z2), 1.0))
    lo, hi = localization_success.wilson(10, 20)
    assert lo + hi == pytest.approx(1.0) and lo == pytest.approx(0.2993, abs=1e-4)
    assert localization_success.wilson(0, 0) == (0.0, 1.0)


def test_a_sweeps_stored_runs_are_judged_as_the_same_runs_files(tmp_path):
    experiment = tmp_path / "exp.yaml"
    experiment.write_text(f"name: lab_line\nbase: {LAB}\nseeds: 2\nset:\n  duration: 14\n"
                          f"  robots.solo.path: {{type: line, from: [0, 0], to: [2.5, 2.5], "
                          f"spacing: 0.5}}\n")
    formsim_cli("sweep", experiment, "-o", tmp_path / "s.h5", "--series", "-q")
    for seed in (1, 2):
        formsim_cli("run", LAB, "--set", LINE, "--set", "duration=14", "--seed", seed, "-o",
                    tmp_path / f"{seed}.h5")
    swept = verdicts(tmp_path / "s.h5")["rows"]
    runs = verdicts(tmp_path / "1.h5", tmp_path / "2.h5")["rows"]
    assert [r["seed"] for r in swept] == [1, 2] and all(r["completed"] for r in swept)
    keys = ("seed", "finish_time", "final_position_error", "final_heading_error", "success")
    assert [[r[k] for k in keys] for r in swept] == [[r[k] for k in keys] for r in runs]
