"""plot_run.py on real run files: the plotted curves are the recorded series and the printed
numbers the file's metrics. Copies whose derived series and metrics were overwritten with values
no recomputation from the poses would give show that nothing is recomputed."""

import math

import h5py
import numpy as np
import pytest

import formsim
import plot_run
import plotting
from conftest import TOP, finish, run_script, start_script

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
OLD_RUN = f"{TOP}/tests/data/invalid/h5/old_run.h5"   # formsim 0.1.0: no /scene, no derived series
DERIVED = ("localization_error", "heading_error", "target_distance", "distance_error")


def figures(path, notes=None):
    return plot_run.make_figures(formsim.open(path), notes)


def xy(fig, label):
    line = plotting.line_by_label(fig.axes[0], label)
    return np.asarray(line.get_xdata(), float), np.asarray(line.get_ydata(), float)


def labels(fig):
    return [line.get_label() for line in fig.axes[0].get_lines()
            if not line.get_label().startswith("_")]


def overwrite(path, dataset, values):
    """Replace a dataset of a run file in place, keeping its attributes."""
    with h5py.File(path, "a") as f:
        attrs = dict(f[dataset].attrs)
        del f[dataset]
        f[dataset] = values
        f[dataset].attrs.update(attrs)


def test_trajectory_lines_are_the_series(trio_run):
    f = formsim.open(trio_run)
    fig = figures(trio_run)["trajectory"]
    drawn = 0
    for robot, names in f.series_names().items():
        for source, label in [("truth", "truth"), ("odom", "odom"), ("estimate", "estimate"),
                              ("path", "path"), ("formation_target", "formation target")]:
            if source in names:
                x, y = xy(fig, f"{robot} {label}")
                np.testing.assert_array_equal(x, f.series(robot, source)[:, 0])
                np.testing.assert_array_equal(y, f.series(robot, source)[:, 1])
                drawn += 1
    # Every robot's three poses, the leader's path and both followers' formation targets.
    assert drawn == 3 * 3 + 1 + 2
    ax = fig.axes[0]
    assert ax.get_aspect() == 1.0
    assert ax.get_xlabel() == "x [m]" and ax.get_ylabel() == "y [m]"
    title = ax.get_title()
    assert "trio" in title and "seed 3" in title and f.git_revision in title


def test_formation_distance_with_target_and_band(trio_run):
    f = formsim.open(trio_run)
    fig = figures(trio_run)["formation_distance"]
    ax = fig.axes[0]
    # d_target and band as the scenario (data/trio.yaml) gives them: the band is leader_margin.
    for name, d_target, band in [("dist", 1.5, 0.15), ("off", math.sqrt(2), 0.2)]:
        t, d = xy(fig, f"{name} d (to leader)")
        np.testing.assert_array_equal(t, f.time)
        np.testing.assert_array_equal(d, f.series(name, "formation_distance"))
        _, target = xy(fig, f"{name} d_target = {d_target:g} m")
        np.testing.assert_allclose(target, [d_target, d_target], rtol=1e-15)
        patch = next(c for c in ax.collections
                     if c.get_label() == f"{name} d_target ± {band:g} m")
        ys = patch.get_paths()[0].vertices[:, 1]
        assert ys.min() == pytest.approx(d_target - band)
        assert ys.max() == pytest.approx(d_target + band)
    assert ax.get_xlabel() == "time [s]" and ax.get_ylabel() == "distance [m]"


def test_target_and_localization_error_are_the_recorded_series(trio_run, copy):
    f = formsim.open(trio_run)
    figs = figures(trio_run)
    assert labels(figs["target_distance"]) == ["dist", "off"]   # the followers
    for name in ("dist", "off"):
        t, d = xy(figs["target_distance"], name)
        np.testing.assert_array_equal(t, f.time)
        np.testing.assert_array_equal(d, f.series(name, "target_distance"))
    # The offset follower steers on the truth: no error of its own to plot.
    assert labels(figs["localization_error"]) == ["leader (odometry)", "dist (odometry)"]
    for name in ("leader", "dist"):
        _, e = xy(figs["localization_error"], f"{name} (odometry)")
        np.testing.assert_array_equal(e, f.series(name, "localization_error"))

    # A copy whose derived series are no function of its poses: the curves follow the file.
    tampered = copy(trio_run)
    n = len(f.time)
    fake_target = 3.0 + np.cos(np.arange(n) * 0.01)
    fake_error = 0.5 + 0.25 * np.sin(np.arange(n) * 0.007)
    overwrite(tampered, "robots/off/target_distance", fake_target)
    overwrite(tampered, "robots/leader/localization_error", fake_error)
    figs = figures(tampered)
    np.testing.assert_array_equal(xy(figs["target_distance"], "off")[1], fake_target)
    np.testing.assert_array_equal(xy(figs["localization_error"], "leader (odometry)")[1],
                                  fake_error)


def without_derived(path):
    """The run as formsim wrote it before it recorded derived series."""
    with h5py.File(path, "a") as f:
        for robot in f["robots"].values():
            for name in DERIVED:
                if name in robot:
                    del robot[name]
    return path


def test_old_file_leaves_out_the_derived_curves_and_says_so(trio_run, copy):
    notes = []
    figs = figures(without_derived(copy(trio_run, "old.h5")), notes)
    # Nothing recomputed: without the recorded series the panels are absent.
    assert figs["target_distance"] is None and figs["localization_error"] is None
    assert figs["trajectory"] is not None and figs["formation_distance"] is not None
    assert sorted(notes) == sorted(
        [f"{name}: the file records no localization_error (written by an older formsim); "
         f"its localization_error curve is left out" for name in ("leader", "dist")]
        + [f"{name}: the file records no target_distance (written by an older formsim); "
           f"its target_distance curve is left out" for name in ("dist", "off")])


def test_a_file_of_formsim_0_1_without_scene_or_followers(tmp_path):
    notes = []
    figs = figures(OLD_RUN, notes)
    assert figs["formation_distance"] is None and figs["target_distance"] is None
    assert figs["localization_error"] is None
    assert notes == ["solo: the file records no localization_error (written by an older "
                     "formsim); its localization_error curve is left out"]
    ax = figs["trajectory"].axes[0]
    assert labels(figs["trajectory"]) == ["solo path", "solo truth", "solo odom", "solo estimate"]
    assert not ax.images and not ax.patches   # no /scene: no world drawn


def expected_numbers(f, skip):
    """The metrics as the file holds them, and the statistics of the plotted d(t)."""
    out = {f"{robot}.{key}": value
           for robot, metrics in f.metrics.items() for key, value in metrics.items()}
    keep = f.time >= skip
    for name in ("dist", "off"):
        d = f.series(name, "formation_distance")[keep]
        out.update({f"{name}.formation_distance.mean": d.mean(),
                    f"{name}.formation_distance.min": d.min(),
                    f"{name}.formation_distance.max": d.max()})
    return out


@pytest.mark.parametrize("skip", [0.0, 5.0])
def test_summary_numbers(trio_run, skip):
    f = formsim.open(trio_run)
    numbers = plot_run.summary(f, skip)
    expected = expected_numbers(f, skip)
    assert set(numbers) == set(expected)
    for key, value in expected.items():
        assert numbers[key] == pytest.approx(value, rel=1e-12, nan_ok=True), key
    assert numbers["dist.formation_distance.min"] < 1.5 < numbers["dist.formation_distance.max"]


def test_summary_prints_the_metrics_of_the_file(trio_run, copy):
    # The formation errors are the file's metrics, not statistics of its records: a copy with
    # other values in /metrics prints those.
    tampered = copy(trio_run)
    with h5py.File(tampered, "a") as h:
        h["metrics/dist/distance_error_mean"][()] = 12.345
        h["metrics/off/formation_error_mean"][()] = -6.5
    numbers = plot_run.summary(formsim.open(tampered))
    assert numbers["dist.distance_error_mean"] == 12.345
    assert numbers["off.formation_error_mean"] == -6.5


def test_cli_writes_png_and_svg_and_prints(trio_run, copy, tmp_path):
    path = copy(trio_run, "eight.h5")
    out = tmp_path / "figs"
    result = run_script("plot_run.py", path, "-o", out, "--print")
    assert result.returncode == 0, result.stderr
    for name in plot_run.FIGURES:
        png, svg = out / f"eight_{name}.png", out / f"eight_{name}.svg"
        assert png.read_bytes()[:8] == PNG_MAGIC and png.stat().st_size > 1000
        assert b"<svg" in svg.read_bytes()[:2000]
    printed = dict(line.split() for line in result.stdout.splitlines())
    expected = expected_numbers(formsim.open(path), 0.0)
    assert set(printed) == set(expected)
    for key, value in expected.items():
        assert float(printed[key]) == pytest.approx(value, rel=1e-8, nan_ok=True), key
    assert "warning" not in result.stderr


def test_cli_old_files(trio_run, copy, tmp_path):
    old = start_script("plot_run.py", without_derived(copy(trio_run, "old.h5")),
                       "-o", tmp_path / "figs", "--format", "png")
    # formsim 0.1.0's file, into the default folder (the input's, not the working directory).
    v01 = copy(OLD_RUN, "eight.h5")
    default = start_script("plot_run.py", v01, "--format", "png", cwd="/")
    result = finish(old)
    assert result.returncode == 0, result.stderr
    assert ("plot_run.py: warning: off: the file records no target_distance (written by an "
            "older formsim)") in result.stderr
    assert "localization_error skipped" in result.stderr
    assert not (tmp_path / "figs" / "old_localization_error.png").exists()
    assert (tmp_path / "figs" / "old_trajectory.png").exists()
    result = finish(default)
    assert result.returncode == 0, result.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["eight.h5", "eight_trajectory.png",
                                                         "figs", "old.h5"]
    assert "formation_distance skipped" in result.stderr


def bad_files(tmp_path, trio_run, headmargin_sweep, copy):
    """(path, what the message must say) of inputs plot_run.py must refuse."""
    text = tmp_path / "notes.txt"
    text.write_text("hello\n")
    plain = tmp_path / "plain.h5"
    with h5py.File(plain, "w") as f:
        f["data"] = np.zeros(3)
    table = tmp_path / "table.h5"
    with h5py.File(table, "w") as f:
        f.attrs["kind"] = "table"
    truncated = copy(trio_run, "truncated.h5")
    with open(truncated, "r+b") as f:
        f.truncate(4096)
    short = copy(trio_run, "short.h5")
    overwrite(short, "robots/dist/formation_distance", np.zeros(5))
    return [(tmp_path / "nope.h5", "no such file"),
            (text, "not an HDF5 file"),
            (plain, "not a formsim file (no root attribute 'kind')"),
            (table, "unknown formsim file kind 'table'"),
            (headmargin_sweep, "a sweep file, expected a run file"),
            (truncated, "not a readable formsim run or sweep file"),
            (short, "/robots/dist/formation_distance has shape (5,), expected (2000,)")]


def test_cli_bad_inputs(tmp_path, trio_run, headmargin_sweep, copy):
    cases = bad_files(tmp_path, trio_run, headmargin_sweep, copy)
    procs = [start_script("plot_run.py", path, "-o", tmp_path / "figs") for path, _ in cases]
    fmt = start_script("plot_run.py", trio_run, "--format", "jpg")
    # An output folder that cannot be made: a runtime failure, exit 1.
    unwritable = tmp_path / "notes.txt" / "figs"
    write = start_script("plot_run.py", trio_run, "-o", unwritable)
    for (path, message), proc in zip(cases, procs):
        result = finish(proc)
        assert result.returncode == 2, (path, result.stderr)
        assert result.stderr.startswith(f"plot_run.py: error: {path}: "), result.stderr
        assert message in result.stderr and "Traceback" not in result.stderr
        assert len(result.stderr.strip().splitlines()) == 1, result.stderr
    result = finish(fmt)
    assert result.returncode == 2 and "unknown format jpg" in result.stderr
    result = finish(write)
    assert result.returncode == 1, result.stderr
    assert result.stderr.strip().splitlines()[-1] == \
        f"plot_run.py: error: {unwritable}: Not a directory"
