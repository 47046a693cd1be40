"""plot_sweep.py: per-x statistics, plotted curve and table equal numpy computed here."""

import subprocess
import sys

import numpy as np
import pytest

import formsim_h5
import plot_sweep
import plotting
import synthetic

KEY = "robots.follower.controller.head_margin"
METRIC = "follower/formation_error_mean"


def expected(cols):
    """Independent per-x statistics over ok runs with finite metric, in sweep order."""
    out = {}
    for hm in synthetic.HEAD_MARGINS:
        at = cols["head_margin"] == hm
        v = cols["error"][at & (cols["status"] == "ok")]
        v = v[~np.isnan(v)]
        out[hm] = dict(n=len(v), mean=np.mean(v) if len(v) else np.nan,
                       std=np.std(v, ddof=1) if len(v) > 1 else np.nan,
                       min=np.min(v) if len(v) else np.nan,
                       max=np.max(v) if len(v) else np.nan,
                       broken=int(np.sum(at & (cols["status"] == "broken"))),
                       failed=int(np.sum(at & (cols["status"] == "failed"))))
    return out


def test_stats_per_x(sweep_file):
    path, cols = sweep_file
    rows = plot_sweep.x_stats(formsim_h5.read_sweep(path), KEY, METRIC)
    assert [r["x"] for r in rows] == synthetic.HEAD_MARGINS  # the sweep's own order
    want = expected(cols)
    for row in rows:
        for key, value in want[row["x"]].items():
            assert row[key] == pytest.approx(value, nan_ok=True), (row["x"], key)
    by_x = {r["x"]: r for r in rows}
    assert by_x[0.30]["n"] == 2 and by_x[0.30]["broken"] == by_x[0.30]["failed"] == 0
    assert by_x[0.10]["broken"] == 3 and by_x[0.10]["n"] == 0


def test_figure_shows_the_stats(sweep_file):
    path, cols = sweep_file
    sweep = formsim_h5.read_sweep(path)
    fig = plot_sweep.sweep_figure(sweep, KEY, METRIC, plot_sweep.x_stats(sweep, KEY, METRIC))
    ax = fig.axes[0]
    want = expected(cols)
    mean = plotting.line_by_label(ax, "mean")
    np.testing.assert_array_equal(mean.get_xdata(), synthetic.HEAD_MARGINS)
    np.testing.assert_allclose(mean.get_ydata(), [want[x]["mean"] for x in synthetic.HEAD_MARGINS])
    assert ax.xaxis_inverted()  # 0.40 -> 0.10 reads left to right
    runs = plotting.line_by_label(ax, "ok runs")
    assert len(runs.get_ydata()) == sum(w["n"] for w in want.values())
    bad = plotting.line_by_label(ax, "broken / failed runs")
    assert list(bad.get_xdata()) == [x for x in synthetic.HEAD_MARGINS
                                     if want[x]["broken"] or want[x]["failed"]]
    texts = sorted(t.get_text() for t in ax.texts)
    assert texts == ["1 broken", "1 failed", "3 broken"]
    std = next(c for c in ax.collections if c.get_label() == "± std")
    top = std.get_paths()[0].vertices[:, 1].max()
    assert top == pytest.approx(max(w["mean"] + w["std"] for w in want.values()
                                    if w["n"] > 1))


def test_string_parameter_is_categorical(tmp_path):
    path = tmp_path / "s.h5"
    synthetic.write_sweep(path)
    sweep = formsim_h5.read_sweep(str(path))
    key = "robots.follower.controller.speed_mode"
    rows = plot_sweep.x_stats(sweep, key, METRIC)
    assert [r["x"] for r in rows] == ["multistep"] and rows[0]["broken"] == 4
    fig = plot_sweep.sweep_figure(sweep, key, METRIC, rows, ["iqr"])
    assert [t.get_text() for t in fig.axes[0].get_xticklabels()] == ["multistep"]


def run_script(script, *args):
    return subprocess.run([sys.executable, script("plot_sweep.py"), *args],
                          capture_output=True, text=True, timeout=60)


def parse_table(stdout):
    rows = [line.strip("|").split("|") for line in stdout.splitlines()
            if line.startswith("| 0.")]
    return {float(r[0]): [float(c) for c in r[1:]] for r in rows}


def test_cli_table_and_images(tmp_path, script):
    path = tmp_path / "hm.h5"
    cols = synthetic.write_sweep(path, strings="fixed")
    result = run_script(script, str(path), "--x", KEY, "--y", METRIC, "-o", str(tmp_path / "o"),
                        "--table")
    assert result.returncode == 0, result.stderr
    stem = tmp_path / "o" / "hm_follower_formation_error_mean_vs_head_margin"
    assert stem.with_suffix(".png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert b"<svg" in stem.with_suffix(".svg").read_bytes()[:2000]
    table = parse_table(result.stdout)
    want = expected(cols)
    assert list(table) == synthetic.HEAD_MARGINS
    for x, (runs, n, mean, std, lo, hi, broken, failed) in table.items():
        w = want[x]
        assert runs == 3 and (n, broken, failed) == (w["n"], w["broken"], w["failed"])
        for got, key in [(mean, "mean"), (std, "std"), (lo, "min"), (hi, "max")]:
            assert got == pytest.approx(w[key], rel=1e-5, nan_ok=True), (x, key)


def test_cli_bad_inputs(tmp_path, script):
    path = tmp_path / "hm.h5"
    synthetic.write_sweep(path)
    result = run_script(script, str(path), "--x", "head_margin", "--y", METRIC)
    assert result.returncode != 0 and "Traceback" not in result.stderr
    assert "unknown --x key 'head_margin'" in result.stderr and KEY in result.stderr
    result = run_script(script, str(path), "--x", KEY, "--y", "follower/nope")
    assert result.returncode != 0 and METRIC in result.stderr
    run = tmp_path / "run.h5"
    synthetic.write_run(run)
    for bad, message in [(str(run), "expected 'sweep'"),
                         (str(tmp_path / "missing.h5"), "no such file")]:
        result = run_script(script, bad, "--x", KEY, "--y", METRIC)
        assert result.returncode != 0 and message in result.stderr
        assert "Traceback" not in result.stderr
    result = run_script(script, str(path), "--y", METRIC)
    assert result.returncode != 0 and "--x" in result.stderr
