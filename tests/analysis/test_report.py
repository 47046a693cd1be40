"""report.py on the files reproduce.sh writes (the thesis's runs at full length, its sweeps with
fewer seeds): the numbers in its table are the metrics in the files, read here independently."""

import functools
import math
import os
import shutil

import numpy as np
import pytest

import formsim
import report
from conftest import finish, run_script, start_script

HEAD_MARGIN = "robots.follower.controller.head_margin"


def num(value, digits=3):
    return "n/a" if math.isnan(value) else f"{value:.{digits}f}"


@functools.lru_cache(maxsize=None)
def opened(outdir, run_id):
    return formsim.open(os.path.join(outdir, f"{run_id}.h5"))


@pytest.fixture(scope="module")
def loaded(thesis_dir):
    """report.load and report.load_variants of the folder, read once for the module."""
    runs, sweep = report.load(str(thesis_dir))
    return runs, sweep, report.load_variants(str(thesis_dir))


def metric(outdir, run_id, name, robot="follower"):
    return opened(outdir, run_id).metrics[robot][name]


def scenario_d_target(outdir, run_id):
    """d_target as the run's scenario gave it (an offset follower's is |O|)."""
    params = opened(outdir, run_id).scene["robots"]["follower"]["controller_params"]
    return params["d_target"] if "d_target" in params else float(np.hypot(*params["offset"]))


def row(rows, start):
    found = [r for r in rows if r[0].startswith(start)]
    assert len(found) == 1, start
    return found[0]


def test_table_numbers_equal_the_metrics(thesis_dir, loaded):
    rows = report.table_rows(*loaded)
    m = lambda run_id, name, robot="follower": metric(thesis_dir, run_id, name, robot)  # noqa
    claim = row(rows, "distance follower, P(0,0) start, constant")
    assert claim[1] == "0.137 m"
    assert f"{num(m('eight_distance.constant', 'distance_error_abs_mean'))} m abs mean" in claim[2]
    assert f"{num(m('eight_distance.constant', 'distance_error_mean'))} m signed" in claim[2]
    assert "distance_error_abs_mean" in claim[3]
    # The far start: d_target + steady signed mean.
    far = row(rows, "distance follower, far start, constant")
    steady = scenario_d_target(thesis_dir, "eight_distance_far.constant") + m(
        "eight_distance_far.constant", "distance_error_mean_steady")
    assert f"{num(steady)} m mean" in far[2]
    # Offset: |O| + mean error, and the separations with and without safety.
    off = row(rows, "offset follower, O = (1 m, 1 m)")
    assert scenario_d_target(thesis_dir, "eight_offset") == pytest.approx(math.sqrt(2))
    assert f"{num(math.sqrt(2) + m('eight_offset', 'distance_error_mean'))} m mean" in off[2]
    sep = row(rows, "offset follower starting in the leader's way")
    assert (f"{num(m('eight_offset.blocked', 'min_separation'))} m with, "
            f"{num(m('eight_offset.blocked.no_safety', 'min_separation'))} m without") in sep[2]
    assert (f"waited {num(m('eight_offset.blocked', 'wait_time'), 1)} s / "
            f"{num(m('eight_offset.blocked.no_safety', 'wait_time'), 1)} s") in sep[2]
    amcl = row(rows, "AMCL position error")
    for robot in ("leader", "follower"):
        value = m("eight_distance_amcl.constant", "localization_error_max", robot)
        assert f"{robot} {num(value)}" in amcl[2]
    # The run not written is reported as n/a, not invented.
    assert "n/a" in row(rows, "distance follower, P(0,0) start, hysteresis")[2]
    # The variant sweeps were read: a statement per start of the radius sweep.
    wait = row(rows, "offset follower: wait for the leader")
    assert "radius sweep from P(0,0)" in wait[2] and "radius sweep from (-0.4, 1.2)" in wait[2]
    goal = row(rows, "headMargin sweep with formsim's end-of-path model")
    assert goal[2].startswith("end 0.05 m: ")


def test_headmargin_statistics_match_pandas(loaded):
    _, sweep, _ = loaded
    rows = report.headmargin_rows(sweep)
    runs = sweep.runs
    assert [r["x"] for r in rows] == [0.40, 0.35, 0.30, 0.25, 0.20, 0.15, 0.10]
    for r in rows:
        at = runs[runs[HEAD_MARGIN] == r["x"]]
        ok = at[at.status == "ok"]["follower.formation_error_mean"].dropna()
        assert r["runs"] == len(at) == 2
        assert r["broken"] == (at.status == "broken").sum()
        assert r["mean"] == pytest.approx(ok.mean(), nan_ok=True)
        if len(ok) > 1:
            assert r["std"] == pytest.approx(ok.std(ddof=1))
    # The thesis's procedure: lower headMargin until the experiment breaks.
    bad = {x for x, at in runs.groupby(HEAD_MARGIN) if (at.status != "ok").any()}
    assert bad, "the headMargin sweep has no broken run to stop at"
    last, clean = report.smallest_working(rows)
    walked = [x for x in (r["x"] for r in rows)]
    first_bad = next(i for i, x in enumerate(walked) if x in bad)
    assert last == (walked[first_bad - 1] if first_bad else None)
    assert clean == [x for x in walked if x not in bad]


def test_report_file_and_cli(thesis_dir, tmp_path):
    output = tmp_path / "report.md"
    proc = run_script("report.py", thesis_dir, "-o", output, "--elapsed", "12")
    assert proc.returncode == 0, proc.stderr
    text = output.read_text()
    assert "| claim | thesis | formsim | formsim metric shown |" in text
    assert "took 12 s" in text
    sweep = formsim.open(thesis_dir / "headmargin.h5")
    first = sweep.runs[sweep.runs[HEAD_MARGIN] == 0.40]
    ok = int((first.status == "ok").sum())
    assert (f"| 0.40 | {len(first)} | {ok} | {int((first.status == 'broken').sum())} | "
            f"{int((first.status == 'failed').sum())} |") in text
    assert "Missing run files" in text and "eight_distance.hysteresis.h5" in text
    # The runs section lists every reproduced thesis.yaml entry with its thesis reference.
    assert "| `eight_distance.constant` | distance follower from P(0,0), constant speed | " \
        "3.2.2, Figures 3.2 and 3.3; (3.5) error 0.137 m | yes |" in text
    assert "| `eight_offset_amcl` |" in text and "| `headmargin` |" in text
    assert "eight_offset.no_safety" not in text   # a regression-only case, not reproduced
    assert "## Radius sweep" in text and "## headMargin with the end-of-path model" in text
    assert f"formsim {formsim.__version__}, git {sweep.git_revision}" in text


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


def test_bad_folders_are_clean_errors(thesis_dir, tmp_path):
    damaged = tmp_path / "damaged"
    damaged.mkdir()
    (damaged / "eight_offset.h5").write_text("not hdf5\n")
    swapped = tmp_path / "swapped"   # a sweep file where a run file belongs
    swapped.mkdir()
    shutil.copyfile(thesis_dir / "headmargin.h5", swapped / "eight_single.h5")
    other = tmp_path / "other"   # another experiment's sweep under the radius sweep's name
    other.mkdir()
    shutil.copyfile(thesis_dir / "headmargin.h5", other / "radius.h5")
    cases = [(tmp_path / "nope", f"{tmp_path / 'nope'}: no such folder"),
             (damaged, f"{damaged / 'eight_offset.h5'}: not an HDF5 file"),
             (swapped, f"{swapped / 'eight_single.h5'}: a sweep file, expected a run file"),
             (other, f"{other / 'radius.h5'}: sweep has no parameter 'robots.follower.start'")]
    procs = [start_script("report.py", folder) for folder, _ in cases]
    for (folder, message), proc in zip(cases, procs):
        result = finish(proc)
        assert result.returncode == 2, result.stderr
        assert result.stderr.startswith("report.py: error: ") and message in result.stderr
        assert "Traceback" not in result.stderr
        assert not (folder / "report.md").exists()
