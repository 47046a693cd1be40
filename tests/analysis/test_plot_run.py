"""plot_run.py: the plotted curves and printed numbers equal numpy computed here."""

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


def test_target_distance_is_hypot_to_formation_target(run_file):
    path, data = run_file
    fig = figures(path)["target_distance"]
    off = data["robots"]["off"]
    expected = np.sqrt(((off["truth"][:, :2] - off["formation_target"]) ** 2).sum(axis=1))
    t, d = ydata(fig, "off")
    np.testing.assert_array_equal(t, data["time"])
    np.testing.assert_allclose(d, expected, equal_nan=True)
    assert np.isnan(d[:3]).all()  # undefined target: a gap, not a zero
    labels = [line.get_label() for line in fig.axes[0].get_lines()]
    assert labels == ["off"]  # the distance follower has no formation_target


def test_localisation_error_is_hypot_of_differences(run_file):
    path, data = run_file
    fig = figures(path)["localisation_error"]
    for name, series in data["robots"].items():
        for source in ("estimate", "odom"):
            dx = series[source][:, 0] - series["truth"][:, 0]
            dy = series[source][:, 1] - series["truth"][:, 1]
            _, err = ydata(fig, f"{name} |{source} - truth|")
            np.testing.assert_allclose(err, np.sqrt(dx ** 2 + dy ** 2), rtol=1e-12)


def test_minimal_file_skips_panels(tmp_path):
    path = tmp_path / "min.h5"
    synthetic.write_run(path, minimal=True)
    figs = figures(str(path))
    assert figs["formation_distance"] is None and figs["target_distance"] is None
    assert figs["localisation_error"] is None
    assert [line.get_label() for line in figs["trajectory"].axes[0].get_lines()
            if not line.get_label().startswith("_")] == ["leader truth"]


def expected_numbers(data, skip):
    keep = data["time"] >= skip
    out = {}
    d = data["robots"]["dist"]["formation_distance"][keep]
    e = d - 2.0
    out["dist.formation_distance.mean"] = d.mean()
    out["dist.formation_error.mean"] = e.mean()
    out["dist.formation_error.abs_mean"] = np.abs(e).mean()
    out["dist.formation_error.rms"] = np.sqrt((e ** 2).mean())
    out["dist.formation_error.in_band_fraction"] = (np.abs(e) <= 0.1).mean()
    off = data["robots"]["off"]
    td = np.linalg.norm(off["truth"][:, :2] - off["formation_target"], axis=1)[keep]
    t = data["time"][keep]
    ok = ~np.isnan(td)
    out["off.target_distance.mean"] = td[ok].mean()
    out["off.target_distance.sum"] = td[ok].sum()
    out["off.target_distance.integral"] = np.sum(
        (td[ok][1:] + td[ok][:-1]) / 2 * np.diff(t[ok]))
    lead = data["robots"]["leader"]
    err = np.linalg.norm(lead["estimate"][:, :2] - lead["truth"][:, :2], axis=1)[keep]
    out["leader.estimate_error.rms"] = np.sqrt((err ** 2).mean())
    out["leader.estimate_error.max"] = err.max()
    return out


@pytest.mark.parametrize("skip", [0.0, 5.0])
def test_summary_numbers(run_file, skip):
    path, data = run_file
    numbers = plot_run.summary(formsim_h5.read_run(path), skip)
    for key, value in expected_numbers(data, skip).items():
        assert numbers[key] == pytest.approx(value, rel=1e-12), key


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
