"""plot_sweep.py on a real sweep (data/headmargin_small.yaml): per-x statistics, plotted curve
and table equal pandas computations done here on the file's /runs."""

import h5py
import numpy as np
import pytest

import formsim
import plot_sweep
import plotting
from conftest import TOP, finish, formsim_cli, start_script

KEY = "robots.follower.controller.head_margin"
METRIC = "follower/formation_error_mean"
HEAD_MARGINS = [0.40, 0.30, 0.20, 0.10]   # the experiment's order


def expected(sweep, column="follower.formation_error_mean", key=KEY):
    """Per x value, over the ok runs with a finite metric, from the DataFrame."""
    runs = sweep.runs
    out = {}
    for x, at in runs.groupby(key, sort=False):
        v = at[at.status == "ok"][column].dropna().to_numpy()
        out[x] = dict(runs=len(at), n=len(v), mean=v.mean() if len(v) else np.nan,
                      std=v.std(ddof=1) if len(v) > 1 else np.nan,
                      min=v.min() if len(v) else np.nan, max=v.max() if len(v) else np.nan,
                      broken=int((at.status == "broken").sum()),
                      failed=int((at.status == "failed").sum()))
    return out


def test_the_sweep_has_every_kind_of_run(headmargin_sweep):
    # What the other tests rely on (data/headmargin_small.yaml says how each comes about).
    runs = formsim.open(headmargin_sweep).runs
    by_x = runs.groupby(KEY)
    assert (by_x.status.apply(lambda s: (s == "failed").sum())[0.10]) == 3
    assert (runs.status == "broken").sum() >= 2
    assert not (runs[runs[KEY] >= 0.30].status != "ok").any()
    ok = runs[runs.status == "ok"]
    assert ok["follower.time_to_formation"].isna().any()
    assert ok["follower.time_to_formation"].notna().any()


@pytest.mark.parametrize("metric", [METRIC, "follower/time_to_formation"])
def test_stats_per_x(headmargin_sweep, metric):
    sweep = formsim.open(headmargin_sweep)
    rows = plot_sweep.x_stats(plot_sweep.runs_in_order(sweep), KEY, metric)
    assert [r["x"] for r in rows] == HEAD_MARGINS   # the sweep's own order
    want = expected(sweep, metric.replace("/", "."))
    for row in rows:
        for key, value in want[row["x"]].items():
            assert row[key] == pytest.approx(value, nan_ok=True), (row["x"], key)


def test_rows_stored_out_of_order_are_taken_in_index_order(headmargin_sweep, copy):
    # A merge in progress or a shard need not store its rows by index.
    shuffled = copy(headmargin_sweep)
    with h5py.File(shuffled, "a") as f:
        order = np.random.default_rng(3).permutation(len(f["runs/index"]))
        f["runs"].visititems(lambda name, obj: obj.write_direct(obj[()][order])
                             if isinstance(obj, h5py.Dataset) else None)
    stored = formsim.open(shuffled)
    assert list(stored.runs.index) != sorted(stored.runs.index)
    rows = plot_sweep.x_stats(plot_sweep.runs_in_order(stored), KEY, METRIC)
    reference = plot_sweep.x_stats(plot_sweep.runs_in_order(formsim.open(headmargin_sweep)),
                                   KEY, METRIC)
    assert [r["x"] for r in rows] == HEAD_MARGINS
    for a, b in zip(rows, reference):
        np.testing.assert_array_equal(a["values"], b["values"])


def test_figure_shows_the_stats(headmargin_sweep):
    sweep = formsim.open(headmargin_sweep)
    fig = plot_sweep.sweep_figure(sweep, KEY, METRIC, plot_sweep.x_stats(
        plot_sweep.runs_in_order(sweep), KEY, METRIC))
    ax = fig.axes[0]
    want = expected(sweep)
    mean = plotting.line_by_label(ax, "mean")
    np.testing.assert_array_equal(mean.get_xdata(), HEAD_MARGINS)
    np.testing.assert_allclose(mean.get_ydata(), [want[x]["mean"] for x in HEAD_MARGINS])
    assert ax.xaxis_inverted()  # 0.40 -> 0.10 reads left to right
    runs = plotting.line_by_label(ax, "ok runs")
    assert len(runs.get_ydata()) == sum(w["n"] for w in want.values())
    bad = [x for x in HEAD_MARGINS if want[x]["broken"] or want[x]["failed"]]
    assert list(plotting.line_by_label(ax, "broken / failed runs").get_xdata()) == bad
    texts = sorted(t.get_text() for t in ax.texts)
    assert texts == sorted("\n".join(f"{want[x][k]} {k}" for k in ("broken", "failed")
                                     if want[x][k]) for x in bad)
    std = next(c for c in ax.collections if c.get_label() == "± std")
    top = std.get_paths()[0].vertices[:, 1].max()
    assert top == pytest.approx(max(w["mean"] + w["std"] for w in want.values() if w["n"] > 1))
    assert "headmargin_small.yaml" in ax.get_title() and sweep.git_revision in ax.get_title()


def test_string_parameter_is_categorical(headmargin_sweep):
    sweep = formsim.open(headmargin_sweep)
    key = "robots.follower.controller.speed_rule"
    rows = plot_sweep.x_stats(plot_sweep.runs_in_order(sweep), key, METRIC)
    want = expected(sweep, key=key)
    assert [r["x"] for r in rows] == ["thesis", "along_track"]
    for r in rows:
        assert (r["n"], r["broken"], r["failed"]) == tuple(want[r["x"]][k]
                                                           for k in ("n", "broken", "failed"))
    fig = plot_sweep.sweep_figure(sweep, key, METRIC, rows, ["iqr"])
    assert [t.get_text() for t in fig.axes[0].get_xticklabels()] == ["thesis", "along_track"]


def parse_table(stdout):
    rows = [line.strip("|").split("|") for line in stdout.splitlines()
            if line.startswith("| 0.")]
    return {float(r[0]): [float(c) for c in r[1:]] for r in rows}


def test_cli_table_and_images(headmargin_sweep, copy, tmp_path):
    path = copy(headmargin_sweep, "hm.h5")
    # --y as ROBOT/METRIC (as in /runs/metrics) and as the DataFrame's column name.
    slash = start_script("plot_sweep.py", path, "--x", KEY, "--y", METRIC, "-o", tmp_path / "o",
                         "--table")
    dot = start_script("plot_sweep.py", path, "--x", KEY, "--y", METRIC.replace("/", "."),
                       "-o", tmp_path / "dot", "--format", "png", "--table")
    result = finish(slash)
    assert result.returncode == 0, result.stderr
    stem = tmp_path / "o" / "hm_follower_formation_error_mean_vs_head_margin"
    assert stem.with_suffix(".png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert b"<svg" in stem.with_suffix(".svg").read_bytes()[:2000]
    assert "statistics pool over the other swept keys" in result.stderr
    table = parse_table(result.stdout)
    want = expected(formsim.open(path))
    assert list(table) == HEAD_MARGINS
    for x, (runs, n, mean, std, lo, hi, broken, failed) in table.items():
        w = want[x]
        assert (runs, n, broken, failed) == (w["runs"], w["n"], w["broken"], w["failed"])
        for got, key in [(mean, "mean"), (std, "std"), (lo, "min"), (hi, "max")]:
            assert got == pytest.approx(w[key], rel=1e-5, nan_ok=True), (x, key)
    same = finish(dot)
    assert same.returncode == 0, same.stderr
    assert same.stdout == result.stdout
    assert (tmp_path / "dot" / "hm_follower_formation_error_mean_vs_head_margin.png").exists()


def test_cli_bad_inputs(headmargin_sweep, trio_run, tmp_path):
    empty = tmp_path / "empty.h5"   # a shard that got none of the runs
    formsim_cli("sweep", f"{TOP}/tests/data/experiments/decimal_range.yaml", "--shard", "7/7",
                "-o", empty, "-q")
    cases = [
        ((headmargin_sweep, "--x", "head_margin", "--y", METRIC),
         ["unknown --x key 'head_margin'; valid: ", KEY]),
        ((headmargin_sweep, "--x", KEY, "--y", "follower/nope"),
         ["unknown --y metric 'follower/nope'", METRIC]),
        ((trio_run, "--x", KEY, "--y", METRIC), [f"{trio_run}: a run file, expected a sweep"]),
        ((tmp_path / "missing.h5", "--x", KEY, "--y", METRIC), ["missing.h5: no such file"]),
        ((empty, "--x", KEY, "--y", METRIC), [f"{empty}: the file holds no runs (of 6)"]),
    ]
    procs = [start_script("plot_sweep.py", *args, "-o", tmp_path / "o") for args, _ in cases]
    no_x = start_script("plot_sweep.py", headmargin_sweep, "--y", METRIC)
    for (args, messages), proc in zip(cases, procs):
        result = finish(proc)
        assert result.returncode == 2, (args, result.stderr)
        assert result.stderr.startswith("plot_sweep.py: error: ")
        assert all(m in result.stderr for m in messages), result.stderr
        assert "Traceback" not in result.stderr
    result = finish(no_x)
    assert result.returncode == 2 and "--x" in result.stderr
    assert not (tmp_path / "o").exists()
