"""report.py: the numbers in its table are the metrics in the files, computed here independently."""

import math
import os

import h5py
import numpy as np
import pytest

import report
import synthetic

# Per stem: follower metrics written into the synthetic run file (and d_target).
FOLLOWER_METRICS = {
    "eight_distance.constant": dict(distance_error_abs_mean=0.1388, distance_error_mean=-0.0742,
                              distance_error_abs_mean_steady=0.0362, time_in_formation=0.901),
    "eight_distance_far.constant": dict(distance_error_mean_steady=0.6784,
                                  distance_error_abs_mean_steady=0.6808),
    "eight_offset": dict(distance_error_mean=-0.1678, distance_error_rms=0.1989,
                   time_in_formation=0.222, min_separation=0.7898, wait_time=0.0),
    "eight_offset.blocked": dict(min_separation=0.4004, wait_time=1.8),
    "eight_offset.blocked.no_safety": dict(min_separation=0.0612, wait_time=0.0),
    "eight_distance_amcl.constant": dict(distance_error_abs_mean=0.235, distance_error_mean=0.2333,
                                   localization_error_max=0.0512),
}
D_TARGET = {run_id: math.sqrt(2) for run_id in
            ("eight_offset", "eight_offset.blocked", "eight_offset.blocked.no_safety")}


def write_run(path, metrics, d_target=2.0):
    synthetic.write_run(path)
    with h5py.File(path, "a") as f:
        f["robots/dist"].attrs["d_target"] = d_target
        f.move("robots/dist", "robots/follower")
        f.move("metrics/dist", "metrics/follower")
        for name, value in metrics.items():
            if f"metrics/follower/{name}" in f:
                del f[f"metrics/follower/{name}"]
            f[f"metrics/follower/{name}"] = value
        f["metrics/leader/localization_error_max"] = 0.0594


@pytest.fixture
def outdir(tmp_path):
    for stem, metrics in FOLLOWER_METRICS.items():
        write_run(tmp_path / f"{stem}.h5", metrics, D_TARGET.get(stem, 2.0))
    columns = synthetic.write_sweep(tmp_path / "headmargin.h5")
    return tmp_path, columns


def row(rows, start):
    found = [r for r in rows if r[0].startswith(start)]
    assert len(found) == 1, start
    return found[0]


def test_table_numbers_equal_the_metrics(outdir):
    path, _ = outdir
    runs, sweep = report.load(str(path))
    rows = report.table_rows(runs, sweep)
    c = FOLLOWER_METRICS["eight_distance.constant"]
    claim = row(rows, "distance follower, P(0,0) start, constant")
    assert claim[1] == "0.137 m"
    assert f"{c['distance_error_abs_mean']:.3f} m abs mean" in claim[2]
    assert f"{c['distance_error_mean']:.3f} m signed" in claim[2]
    assert "distance_error_abs_mean" in claim[3]
    # The far start: d_target + steady signed mean.
    far = row(rows, "distance follower, far start, constant")
    expected = 2.0 + FOLLOWER_METRICS["eight_distance_far.constant"]["distance_error_mean_steady"]
    assert f"{expected:.3f} m mean" in far[2]
    # Offset: |O| + mean error, and the separations with and without safety.
    off = row(rows, "offset follower, O = (1 m, 1 m)")
    expected = math.sqrt(2) + FOLLOWER_METRICS["eight_offset"]["distance_error_mean"]
    assert f"{expected:.3f} m mean" in off[2]
    sep = row(rows, "offset follower starting in the leader's way")
    assert "0.400 m with, 0.061 m without" in sep[2]
    assert "waited 1.8 s / 0.0 s" in sep[2]
    amcl = row(rows, "AMCL position error")
    assert "follower 0.051" in amcl[2] and "leader 0.059" in amcl[2]
    # Runs not written are reported as n/a, not invented.
    hyst = row(rows, "distance follower, P(0,0) start, hysteresis")
    assert "n/a" in hyst[2]


def test_headmargin_statistics_match_numpy(outdir):
    path, columns = outdir
    _, sweep = report.load(str(path))
    rows = report.headmargin_rows(sweep)
    for r in rows:
        at = np.isclose(columns["head_margin"], r["x"])
        ok = at & (columns["status"] == "ok") & np.isfinite(columns["error"])
        assert r["runs"] == at.sum()
        assert r["broken"] == (at & (columns["status"] == "broken")).sum()
        if ok.sum():
            assert r["mean"] == pytest.approx(columns["error"][ok].mean())
        else:
            assert math.isnan(r["mean"])
        if ok.sum() > 1:
            assert r["std"] == pytest.approx(columns["error"][ok].std(ddof=1))
    # 0.20 has a broken run, so the thesis's procedure (lower until it breaks) stops at 0.25.
    last, clean = report.smallest_working(rows)
    assert last == pytest.approx(0.25)
    assert 0.30 in [round(x, 2) for x in clean] and 0.10 not in [round(x, 2) for x in clean]


def test_report_file_and_cli(outdir, script):
    path, _ = outdir
    import subprocess
    proc = subprocess.run(["/usr/bin/python3", script("report.py"), str(path), "--elapsed", "12"],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    text = (path / "report.md").read_text()
    assert "| claim | thesis | formsim | formsim metric shown |" in text
    assert "took 12 s" in text
    assert "| 0.25 | 3 | 3 | 0 | 0 |" in text
    assert "Missing run files" in text and "eight_distance.hysteresis.h5" in text
    # The runs section lists every reproduced thesis.yaml entry with its thesis reference.
    assert "| `eight_distance.constant` | distance follower from P(0,0), constant speed | " \
        "3.2.2, Figures 3.2 and 3.3; (3.5) error 0.137 m | yes |" in text
    assert "| `eight_offset_amcl` |" in text and "| `headmargin` |" in text
    assert "eight_offset.no_safety" not in text   # a regression-only case, not reproduced


def test_report_reads_its_runs_from_thesis_yaml(tmp_path):
    # Every id the table names is a reproduced thesis.yaml run: with no files at all the table
    # is built (all n/a) instead of failing on an id that is not in the file.
    runs, sweep = report.load(str(tmp_path))
    entries = report.thesis_entries()
    assert set(runs) == {k for k, e in entries.items() if e["kind"] == "run"}
    assert report.SWEEP in entries and entries[report.SWEEP]["kind"] == "sweep"
    assert all(run is None for run in runs.values()) and sweep is None
    rows = report.table_rows(runs, sweep)
    assert all("n/a" in r[2] for r in rows)


def test_missing_folder_is_a_clean_error(tmp_path, script):
    import subprocess
    proc = subprocess.run(["/usr/bin/python3", script("report.py"), str(tmp_path / "nope")],
                          capture_output=True, text=True)
    assert proc.returncode == 2
    assert "report.py: error:" in proc.stderr and "Traceback" not in proc.stderr
