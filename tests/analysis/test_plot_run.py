"""plot_run.py: the plotted curves are the recorded series and the printed numbers the file's
metrics. The synthetic file's derived series and metrics differ from what recomputing them from
the poses would give, so a plot_run.py that recomputes one fails here."""

import subprocess
import sys

import numpy as np
import pytest

import formsim_h5
import plot_run
import plotting
import synthetic

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def figures(path):
    return plot_run.make_figures(formsim_h5.read_run(path))


def ydata(fig, label):
    line = plotting.line_by_label(fig.axes[0], label)
    return np.asarray(line.get_xdata(), float), np.asarray(line.get_ydata(), float)


def test_trajectory_lines_are_the_datasets(run_file):
    path, data = run_file
    fig = figures(path)["trajectory"]
    for name, series in data["robots"].items():
        for source in ("truth", "odom", "estimate", "path"):
            if source in series:
                x, y = ydata(fig, f"{name} {source}")
                np.testing.assert_array_equal(x, series[source][:, 0])
                np.testing.assert_array_equal(y, series[source][:, 1])
    x, y = ydata(fig, "off formation target")
    np.testing.assert_array_equal(y, data["robots"]["off"]["formation_target"][:, 1])
    ax = fig.axes[0]
    assert ax.get_aspect() == 1.0
    assert ax.get_xlabel() == "x [m]" and ax.get_ylabel() == "y [m]"
    assert "eight_offset" in ax.get_title() and "seed 42" in ax.get_title()
    assert "abc1234def56" in ax.get_title()


def test_formation_distance_with_target_and_band(run_file):
    path, data = run_file
    fig = figures(path)["formation_distance"]
    ax = fig.axes[0]
    for name in ("dist", "off"):
        t, d = ydata(fig, f"{name} d (to leader)")
        np.testing.assert_array_equal(t, data["time"])
        np.testing.assert_array_equal(d, data["robots"][name]["formation_distance"])
        d_target, band = data["attrs"][name]["d_target"], data["attrs"][name]["band"]
        _, target = ydata(fig, f"{name} d_target = {d_target:g} m")
        np.testing.assert_array_equal(target, [d_target, d_target])
        patch = next(c for c in ax.collections
                     if c.get_label() == f"{name} d_target ± {band:g} m")
        ys = patch.get_paths()[0].vertices[:, 1]
        assert ys.min() == pytest.approx(d_target - band)
        assert ys.max() == pytest.approx(d_target + band)
    assert ax.get_xlabel() == "time [s]" and ax.get_ylabel() == "distance [m]"


def recomputed_target_distance(series):
    return np.hypot(*(series["truth"][:, :2] - series["formation_target"]).T)


def test_target_distance_is_the_recorded_series(run_file):
    path, data = run_file
    fig = figures(path)["target_distance"]
    labels = [line.get_label() for line in fig.axes[0].get_lines()]
    assert labels == ["dist", "off"]  # every follower records it; the leader does not
    for name in labels:
        series = data["robots"][name]
        t, d = ydata(fig, name)
        np.testing.assert_array_equal(t, data["time"])
        np.testing.assert_array_equal(d, series["target_distance"])
        if "formation_target" in series:
            # Not the recomputation from truth and formation_target.
            assert not np.allclose(d, recomputed_target_distance(series), equal_nan=True)


def test_localization_error_is_the_recorded_series(run_file):
    path, data = run_file
    fig = figures(path)["localization_error"]
    for name, series in data["robots"].items():
        localization = data["attrs"][name]["localization"]
        _, err = ydata(fig, f"{name} ({localization})")
        np.testing.assert_array_equal(err, series["localization_error"])
        recomputed = np.hypot(*(series["estimate"][:, :2] - series["truth"][:, :2]).T)
        assert not np.allclose(err, recomputed)


def test_old_file_leaves_out_the_derived_curves_and_says_so(tmp_path):
    path = tmp_path / "old.h5"
    synthetic.write_run(path, old=True)
    notes = []
    figs = plot_run.make_figures(formsim_h5.read_run(str(path)), notes)
    # Nothing recomputed: without the recorded series the panels are absent.
    assert figs["target_distance"] is None and figs["localization_error"] is None
    assert figs["trajectory"] is not None and figs["formation_distance"] is not None
    assert sorted(notes) == sorted(
        [f"{name}: the file records no localization_error (written by an older formsim); "
         f"its localization_error curve is left out" for name in ("leader", "dist", "off")]
        + ["off: the file records no target_distance (written by an older formsim); "
           "its target_distance curve is left out"])


def test_minimal_file_skips_panels(tmp_path):
    path = tmp_path / "min.h5"
    synthetic.write_run(path, minimal=True)
    figs = figures(str(path))
    assert figs["formation_distance"] is None and figs["target_distance"] is None
    assert figs["localization_error"] is None
    assert [line.get_label() for line in figs["trajectory"].axes[0].get_lines()
            if not line.get_label().startswith("_")] == ["leader truth"]


def expected_numbers(data, skip):
    # The metrics as the file holds them, whatever the records say.
    out = {f"{robot}.{key}": value
           for robot, metrics in data["metrics"].items() for key, value in metrics.items()}
    keep = data["time"] >= skip
    d = data["robots"]["dist"]["formation_distance"][keep]
    out["dist.formation_distance.mean"] = d.mean()
    out["dist.formation_distance.min"] = d.min()
    out["dist.formation_distance.max"] = d.max()
    return out


@pytest.mark.parametrize("skip", [0.0, 5.0])
def test_summary_numbers(run_file, skip):
    path, data = run_file
    numbers = plot_run.summary(formsim_h5.read_run(path), skip)
    expected = expected_numbers(data, skip)
    for key, value in expected.items():
        assert numbers[key] == pytest.approx(value, rel=1e-12), key
    # The formation errors are the metrics, not statistics of the records.
    e = data["robots"]["dist"]["formation_distance"] - 2.0
    assert numbers["dist.distance_error_mean"] != pytest.approx(e.mean(), rel=1e-3)
    assert numbers["dist.formation_error_mean"] != pytest.approx(
        data["robots"]["dist"]["target_distance"].mean(), rel=1e-3)
    assert set(numbers) == set(expected) | {"off.formation_distance.mean",
                                            "off.formation_distance.min",
                                            "off.formation_distance.max"}


def run_script(script, *args, cwd=None):
    return subprocess.run([sys.executable, script("plot_run.py"), *args], cwd=cwd,
                          capture_output=True, text=True, timeout=60)


def test_cli_writes_png_and_svg_and_prints(tmp_path, script):
    path = tmp_path / "eight.h5"
    data = synthetic.write_run(path)
    out = tmp_path / "figs"
    result = run_script(script, str(path), "-o", str(out), "--print")
    assert result.returncode == 0, result.stderr
    for name in plot_run.FIGURES:
        png, svg = out / f"eight_{name}.png", out / f"eight_{name}.svg"
        assert png.read_bytes()[:8] == PNG_MAGIC and png.stat().st_size > 1000
        assert b"<svg" in svg.read_bytes()[:2000]
    printed = dict(line.split() for line in result.stdout.splitlines())
    for key, value in expected_numbers(data, 0.0).items():
        assert float(printed[key]) == pytest.approx(value, rel=1e-8), key
    assert "warning" not in result.stderr


def test_cli_warns_about_an_old_file(tmp_path, script):
    path = tmp_path / "old.h5"
    synthetic.write_run(path, old=True)
    result = run_script(script, str(path), "-o", str(tmp_path / "figs"), "--format", "png")
    assert result.returncode == 0, result.stderr
    assert ("plot_run.py: warning: off: the file records no target_distance (written by an "
            "older formsim)") in result.stderr
    assert "localization_error skipped" in result.stderr
    assert not (tmp_path / "figs" / "old_localization_error.png").exists()


def test_cli_default_outdir_and_format(tmp_path, script):
    path = tmp_path / "eight.h5"
    synthetic.write_run(path, minimal=True)
    result = run_script(script, str(path), "--format", "png", cwd="/")
    assert result.returncode == 0, result.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["eight.h5", "eight_trajectory.png"]
    assert "formation_distance skipped" in result.stderr


def test_cli_bad_inputs(tmp_path, script):
    text = tmp_path / "notes.txt"
    text.write_text("hello\n")
    sweep = tmp_path / "sweep.h5"
    synthetic.write_sweep(sweep)
    cases = [(str(tmp_path / "nope.h5"), "no such file"),
             (str(text), "not an HDF5 file"),
             (str(sweep), "kind 'sweep', expected 'run'")]
    for path, message in cases:
        result = run_script(script, path)
        assert result.returncode != 0
        assert message in result.stderr and "Traceback" not in result.stderr
    result = run_script(script, str(sweep), "--format", "jpg")
    assert result.returncode != 0 and "unknown format jpg" in result.stderr
